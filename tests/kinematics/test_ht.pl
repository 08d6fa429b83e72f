/*  Homogeneous transforms of prolog/kinematics.pl (thesis appendix A).
*/
:- use_module('../../prolog/kinematics').
:- use_module(library(plunit)).
:- use_module(library(apply)).
:- use_module(library(random)).

:- begin_tests(kinematics_ht).

close_(A, B) :-
    ht_distance(A, B, D),
    D < 1e-12.

v_close_(v(X1, Y1, Z1), v(X2, Y2, Z2)) :-
    maplist([P, Q]>>(abs(P - Q) < 1e-12), [X1, Y1, Z1], [X2, Y2, Z2]).

% A rigid transform with random rotation and translation.
random_ht_(T) :-
    random_between(-1000, 1000, X),
    random_between(-1000, 1000, Y),
    random_between(-1000, 1000, Z),
    random(R0), random(P0), random(W0),
    R is 360 * R0 - 180, P is 180 * P0 - 90, W is 360 * W0 - 180,
    xyzrpy_ht(xyzrpy(X, Y, Z, R, P, W), T).

test(identity) :-
    ht_identity(I),
    I == ht(v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0),
            v(0.0, 0.0, 0.0)).

test(trans_composes_by_adding, T == Expected) :-
    % A.1: Trans(a,b,c) Trans(d,e,f) = Trans(a+d, b+e, c+f)
    ht_trans(1, 2, 3, A),
    ht_trans(10, 20, 30, B),
    ht_compose(A, B, T),
    ht_trans(11, 22, 33, Expected).

test(rot_z_90_is_exact,
     T == ht(v(0.0, 1.0, 0.0), v(-1.0, 0.0, 0.0), v(0.0, 0.0, 1.0),
             v(0.0, 0.0, 0.0))) :-
    ht_rot(z, 90, T).

test(rot_x_matches_a2) :-
    ht_rot(x, 30, ht(N, O, A, P)),
    C is cos(pi / 6), S is sin(pi / 6),
    v_close_(N, v(1, 0, 0)),
    v_close_(O, v(0, C, S)),
    v_close_(A, v(0, -S, C)),
    P == v(0.0, 0.0, 0.0).

test(rot_y_matches_a2) :-
    ht_rot(y, 30, ht(N, O, A, _)),
    C is cos(pi / 6), S is sin(pi / 6),
    v_close_(N, v(C, 0, -S)),
    v_close_(O, v(0, 1, 0)),
    v_close_(A, v(S, 0, C)).

test(no_negative_zero, A == v(0.0, 0.0, -1.0)) :-
    ht_rot(x, 180, ht(_, _, A, _)).

test(rot_180_and_minus_90_exact) :-
    ht_rot(x, 180, ht(_, O, A, _)),
    O == v(0.0, -1.0, 0.0),
    A == v(0.0, 0.0, -1.0),
    ht_rot(y, -90, ht(N, _, _, _)),
    N == v(0.0, 0.0, 1.0).

test(rot_axis_equals_principal_rotation) :-
    ht_rot_axis(v(0, 0, 2), 37, T1),
    ht_rot(z, 37, T2),
    close_(T1, T2).

test(rpy_is_rz_ry_rx) :-
    ht_rpy(30, -20, 75, T),
    ht_rot(z, 30, Rz), ht_rot(y, -20, Ry), ht_rot(x, 75, Rx),
    ht_compose_list([Rz, Ry, Rx], T2),
    close_(T, T2).

test(xyzrpy_is_trans_then_rpy) :-
    xyzrpy_ht(xyzrpy(1, 2, 3, 10, 20, 30), T),
    ht_trans(1, 2, 3, Tr),
    ht_rpy(10, 20, 30, R),
    ht_compose(Tr, R, T2),
    close_(T, T2).

test(xyzrpy_round_trip,
     [X, Y, Z, R, P, W] == [100.0, -50.0, 25.0, 120.0, -35.0, 170.0]) :-
    xyzrpy_ht(xyzrpy(100, -50, 25, 120, -35, 170), T),
    ht_xyzrpy(T, xyzrpy(X0, Y0, Z0, R0, P0, W0)),
    maplist([A, B]>>(B is round(A * 1e9) / 1e9),
            [X0, Y0, Z0, R0, P0, W0], [X, Y, Z, R, P, W]).

test(xyzrpy_round_trip_random) :-
    set_random(seed(11)),
    forall(between(1, 500, _),
           ( random_ht_(T),
             ht_xyzrpy(T, Pose),
             xyzrpy_ht(Pose, T2),
             ht_distance(T, T2, D),
             D < 1e-9 )).

test(pitch_plus_90_is_deterministic, [R, P, W] == [40, 90, 0]) :-
    % Gimbal lock: roll 10 + yaw 30 about the same axis; yaw is set to 0.
    xyzrpy_ht(xyzrpy(0, 0, 0, 10, 90, -30), T),
    ht_xyzrpy(T, xyzrpy(_, _, _, R0, P0, W0)),
    maplist([A, B]>>(B is round(A)), [R0, P0, W0], [R, P, W]),
    xyzrpy_ht(xyzrpy(0, 0, 0, R, P, W), T2),
    ht_distance(T, T2, D),
    D < 1e-12.

test(pitch_minus_90_is_deterministic, [R, P, W] == [40, -90, 0]) :-
    % Rz(10) Ry(-90) Rx(30) = Rz(10 + 30) Ry(-90)
    xyzrpy_ht(xyzrpy(0, 0, 0, 10, -90, 30), T),
    ht_xyzrpy(T, xyzrpy(_, _, _, R0, P0, W0)),
    maplist([A, B]>>(B is round(A)), [R0, P0, W0], [R, P, W]),
    xyzrpy_ht(xyzrpy(0, 0, 0, R, P, W), T2),
    ht_distance(T, T2, D),
    D < 1e-12.

test(euler_is_rz_ry_rz) :-
    euler_ht(euler(30, 40, 50), T),
    ht_rot(z, 30, A), ht_rot(y, 40, B), ht_rot(z, 50, C),
    ht_compose_list([A, B, C], T2),
    close_(T, T2).

test(euler_round_trip_random) :-
    set_random(seed(12)),
    forall(between(1, 500, _),
           ( random_ht_(T0),
             T0 = ht(N, O, A, _),
             T = ht(N, O, A, v(0.0, 0.0, 0.0)),
             ht_euler(T, E),
             euler_ht(E, T2),
             ht_distance(T, T2, D),
             D < 1e-9 )).

test(euler_singular_theta_0, [F, Th, P] == [70, 0, 0]) :-
    euler_ht(euler(30, 0, 40), T),
    ht_euler(T, euler(F0, Th0, P0)),
    maplist([X, Y]>>(Y is round(X)), [F0, Th0, P0], [F, Th, P]).

test(euler_singular_theta_180) :-
    euler_ht(euler(30, 180, 40), T),
    ht_euler(T, euler(F, Th, P)),
    Th =:= 180, P =:= 0,
    euler_ht(euler(F, Th, P), T2),
    close_(T, T2).

test(inverse_composes_to_identity) :-
    set_random(seed(13)),
    ht_identity(I),
    forall(between(1, 200, _),
           ( random_ht_(T),
             ht_inverse(T, Inv),
             ht_compose(T, Inv, I1),
             ht_compose(Inv, T, I2),
             ht_distance(I1, I, D1), D1 < 1e-9,
             ht_distance(I2, I, D2), D2 < 1e-9 )).

test(inverse_is_a3, Inv == ht(v(0.0, -1.0, 0.0), v(1.0, 0.0, 0.0),
                              v(0.0, 0.0, 1.0), v(-2.0, 1.0, -3.0))) :-
    % T = Trans(1,2,3) Rot(z,90): -p.n = -2, -p.o = 1, -p.a = -3
    ht_trans(1, 2, 3, Tr),
    ht_rot(z, 90, R),
    ht_compose(Tr, R, T),
    ht_inverse(T, Inv).

test(compose_is_associative) :-
    set_random(seed(14)),
    random_ht_(A), random_ht_(B), random_ht_(C),
    ht_compose(A, B, AB), ht_compose(AB, C, ABC1),
    ht_compose(B, C, BC), ht_compose(A, BC, ABC2),
    ht_distance(ABC1, ABC2, D),
    D < 1e-9.

test(compose_list_empty_is_identity, T == I) :-
    ht_identity(I),
    ht_compose_list([], T).

test(compose_list_left_to_right) :-
    ht_trans(1, 0, 0, A), ht_rot(z, 90, B), ht_trans(1, 0, 0, C),
    ht_compose_list([A, B, C], T),
    ht_apply(T, v(0, 0, 0), P),
    v_close_(P, v(1, 1, 0)).

test(apply_point, P == v(1.0, 3.0, 3.0)) :-
    % Rot(z,90) takes (1,0,0) to (0,1,0); then add (1,2,3).
    ht_trans(1, 2, 3, Tr),
    ht_rot(z, 90, R),
    ht_compose(Tr, R, T),
    ht_apply(T, v(1, 0, 0), P).

test(integers_are_accepted) :-
    ht_compose(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(1, 2, 3)),
               ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(1, 1, 1)), T),
    T == ht(v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0),
            v(2.0, 3.0, 4.0)).

test(is_rigid) :-
    ht_rot(x, 33, T),
    ht_is_rigid(T).

test(is_rigid_fails_for_scaling, fail) :-
    ht_is_rigid(ht(v(2, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, 0))).

test(is_rigid_fails_for_reflection, fail) :-
    ht_is_rigid(ht(v(-1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, 0))).

% ---- bad input

test(compose_non_ht, error(type_error(ht, foo))) :-
    ht_identity(I),
    ht_compose(I, foo, _).

test(compose_unbound, error(instantiation_error)) :-
    ht_identity(I),
    ht_compose(_, I, _).

test(compose_non_number_inside, error(type_error(number, a))) :-
    ht_identity(I),
    ht_compose(I, ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(a, 0, 0)), _).

test(compose_short_column, error(type_error(ht, T))) :-
    T = ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0)),
    ht_identity(I),
    ht_compose(I, T, _).

test(compose_list_long) :-
    % 10,000 turns of 0.036 degree about z: one full turn.
    ht_rot(z, 0.036, R),
    length(Rs, 10000),
    maplist(=(R), Rs),
    ht_compose_list(Rs, T),
    ht_identity(I),
    ht_distance(T, I, D),
    D < 1e-9.

test(compose_list_not_a_list, error(type_error(list, [a|b]))) :-
    ht_compose_list([a|b], _).

test(compose_list_bad_element, error(type_error(ht, x))) :-
    ht_identity(I),
    ht_compose_list([I, x], _).

test(inverse_non_orthonormal, error(domain_error(orthonormal_ht, T))) :-
    T = ht(v(1, 0.1, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, 0)),
    ht_inverse(T, _).

test(xyzrpy_of_non_orthonormal, error(domain_error(orthonormal_ht, T))) :-
    T = ht(v(2, 0, 0), v(0, 2, 0), v(0, 0, 2), v(0, 0, 0)),
    ht_xyzrpy(T, _).

test(euler_of_reflection, error(domain_error(orthonormal_ht, T))) :-
    T = ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, -1), v(0, 0, 0)),
    ht_euler(T, _).

test(rot_bad_axis, error(domain_error(axis, w))) :-
    ht_rot(w, 10, _).

test(rot_non_number_angle, error(type_error(number, ten))) :-
    ht_rot(x, ten, _).

test(rot_axis_zero_vector, error(domain_error(non_zero_vector, v(0, 0, 0)))) :-
    ht_rot_axis(v(0, 0, 0), 10, _).

test(trans_unbound, error(instantiation_error)) :-
    ht_trans(1, _, 3, _).

test(trans_infinite, error(domain_error(finite_number, _))) :-
    X is inf,
    ht_trans(1, X, 3, _).

test(trans_huge_integer, error(domain_error(finite_number, X))) :-
    % a number, but no double holds it
    X is 10^400,
    ht_trans(X, 0, 0, _).

test(xyzrpy_wrong_arity, error(type_error(xyzrpy, xyzrpy(1, 2, 3)))) :-
    xyzrpy_ht(xyzrpy(1, 2, 3), _).

test(apply_bad_vector, error(type_error(vector, p(1, 2, 3)))) :-
    ht_identity(I),
    ht_apply(I, p(1, 2, 3), _).

test(distance_non_ht, error(type_error(ht, nope))) :-
    ht_identity(I),
    ht_distance(I, nope, _).

test(identity_is_identity) :-
    ht_identity(I),
    ht_is_identity(I).

test(identity_exactly, fail) :-
    ht_trans(0, 0, 1.0e-12, T),
    ht_is_identity(T).

test(identity_of_a_rotation, fail) :-
    ht_rot(z, 90, T),
    ht_is_identity(T).

test(identity_of_a_non_ht, error(type_error(ht, at), _)) :-
    ht_is_identity(at).

test(identity_of_an_unbound_ht, error(instantiation_error, _)) :-
    ht_is_identity(_).

% The foreign test of twelve numbers answers as the comparisons do:
% integers and floats, -0.0 as 0, a NaN as no identity; anything else
% (a big integer, a non-number) as the comparisons in Prolog decide.
test(identity_of_integers_and_negative_zeros) :-
    ht_is_identity(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, 0))),
    ht_is_identity(ht(v(1.0, -0.0, 0), v(0, 1.0, 0), v(0, 0, 1),
                      v(-0.0, 0, 0.0))).

test(identity_of_a_nan, fail) :-
    X is nan,
    ht_is_identity(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, X))).

test(identity_of_a_big_integer, fail) :-
    X is 2^100,
    ht_is_identity(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, X))).

test(identity_of_a_non_number, error(type_error(evaluable, foo/0), _)) :-
    ht_is_identity(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, foo))).

test(identity_fails_before_a_non_number, fail) :-
    ht_is_identity(ht(v(2, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, foo))).

:- end_tests(kinematics_ht).

/*  Closed-form inverse kinematics of prolog/kinematics.pl: round trips,
    configuration labels, limits, nearest solution, singularities and
    unreachable poses.
*/
:- use_module('../../prolog/kinematics').
:- use_module(library(plunit)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(random)).
:- use_module(library(readutil)).

puma_(R) :-
    robot_load('prolog/robots/puma560.pl', R).

excalibur_(R) :-
    robot_load('prolog/robots/excalibur.pl', R).

random_joints_(R, Q) :-
    robot_property(R, limits(L)),
    maplist([Lo-Hi, X]>>(random(U), X is Lo + (Hi - Lo) * U), L, Q).

% Equal modulo 360 degrees, within Tol.
angle_eq_(Tol, A, B) :-
    D is A - B,
    abs(D - 360 * round(D / 360)) =< Tol.

joints_eq_(Q1, Q2) :-
    maplist(angle_eq_(1e-6), Q1, Q2).

fk_close_(R, T, Q) :-
    robot_fk(R, Q, T2),
    ht_distance(T, T2, D),
    D =< 1e-9.

% The 10,000 seeded round trips of one robot: every solution returned
% reproduces the pose, and exactly one configuration reproduces q.
round_trips_(R, Seed, N) :-
    set_random(seed(Seed)),
    forall(between(1, N, _),
           ( random_joints_(R, Q),
             robot_fk(R, Q, T),
             robot_ik(R, T, Sols),
             forall(member(_-J, Sols), fk_close_(R, T, J)),
             findall(C, (member(C-J, Sols), joints_eq_(Q, J)), [_]),
             robot_check_all_(R, Sols)
           )).

robot_check_all_(R, Sols) :-
    forall(member(_-J, Sols), robot_check_joints(R, J)).

finite_joints_(Sols) :-
    forall(member(_-J, Sols),
           forall(member(X, J), (float(X), X =:= X, abs(X) =< 360))).

special_angle_(A) :-
    member(A, [0, 90, -90, 180]).

:- begin_tests(kinematics_ik).

test(round_trip_puma_10000) :-
    puma_(R),
    round_trips_(R, 101, 10000).

test(round_trip_excalibur_10000) :-
    excalibur_(R),
    round_trips_(R, 202, 10000).

test(all_eight_configurations_unlimited, Configs == Expected) :-
    puma_(R),
    robot_fk(R, [20, 30, -40, 50, 60, 70], T),
    robot_ik_all(R, T, Sols),
    pairs_keys(Sols, Configs),
    findall(config(S, E, W),
            ( member(S, [right, left]),
              member(E, [up, down]),
              member(W, [noflip, flip]) ),
            Expected),
    forall(member(_-J, Sols), fk_close_(R, T, J)).

test(unlimited_angles_are_principal) :-
    puma_(R),
    robot_fk(R, [150, 200, -200, 160, 90, 250], T),
    robot_ik_all(R, T, Sols),
    forall(member(_-J, Sols),
           forall(member(X, J), (X > -180, X =< 180))).

test(labels_puma_nominal, C == config(right, up, noflip)) :-
    % qn, the toolbox's nominal pose, is right-handed, elbow up, no flip.
    puma_(R),
    Q = [0, 45, 180, 0, 45, 0],
    robot_fk(R, Q, T),
    robot_ik(R, T, Sols),
    member(C-J, Sols),
    joints_eq_(Q, J),
    !.

test(labels_flip_is_wrist_negated,
     J2 == [0.0, 45.0, 180.0, 180.0, -45.0, 180.0]) :-
    puma_(R),
    robot_fk(R, [0, 45, 180, 0, 45, 0], T),
    robot_ik_all(R, T, Sols),
    memberchk(config(right, up, flip)-J, Sols),
    maplist([X, Y]>>(Y is round(X * 1e9) / 1e9), J, J2).

test(shift_by_360_into_limits, J3 =:= -180) :-
    % Joint 3 of the PUMA spans -225..45: the solution's 180 is out of
    % range, -180 is the same angle and in range.
    puma_(R),
    robot_fk(R, [0, 45, 180, 0, 45, 0], T),
    robot_ik(R, T, Sols),
    memberchk(config(right, up, noflip)-[_, _, J30|_], Sols),
    J3 is round(J30 * 1e9) / 1e9.

test(two_representations_nearest_wins, [Q6a, Q6b] == [-110, 250]) :-
    % Joint 6 of the PUMA spans -266..266: -110 and 250 are both in.
    puma_(R),
    robot_fk(R, [0, 45, 180, 0, 45, 250], T),
    robot_ik_nearest(R, T, [0, 45, -180, 0, 45, -100], Ja),
    robot_ik_nearest(R, T, [0, 45, -180, 0, 45, 240], Jb),
    last(Ja, A), last(Jb, B),
    Q6a is round(A), Q6b is round(B).

test(nearest_picks_closest_configuration,
     [C, J] == [config(right, up, flip), [0, 0, -90, 0, -90, 0]]) :-
    excalibur_(R),
    robot_property(R, home(H)),
    robot_fk(R, H, T),
    robot_ik_nearest(R, T, [1, 1, -89, 1, -89, 1], C, J0),
    maplist([X, Y]>>(Y is round(X)), J0, J).

test(nearest_other_wrist,
     [C, J] == [config(right, up, noflip), [0, 0, -90, 180, 90, 180]]) :-
    excalibur_(R),
    robot_property(R, home(H)),
    robot_fk(R, H, T),
    robot_ik_nearest(R, T, [0, 0, -90, 170, 80, 170], C, J0),
    maplist([X, Y]>>(Y is round(X)), J0, J).

test(nearest_random_is_the_original) :-
    % q is in limits, so from a start near q the nearest solution is q.
    excalibur_(R),
    set_random(seed(303)),
    forall(between(1, 1000, _),
           ( random_joints_(R, Q),
             robot_fk(R, Q, T),
             maplist([X, Y]>>(Y is X + 0.5), Q, Start),
             robot_ik_nearest(R, T, Start, J),
             maplist([A, B]>>(abs(A - B) < 1e-6), Q, J) )).

% ---- singularities

test(wrist_singular_q5_zero) :-
    % Only q4 + q6 is determined: robot_ik sets q4 = 0, and the wrist
    % flip/noflip pair collapses to one solution, labelled noflip.
    excalibur_(R),
    robot_fk(R, [10, 20, -30, 25, 0, 15], T),
    robot_ik(R, T, Sols),
    include([_-[_, _, _, _, Q5, _]]>>(abs(Q5) < 1e-9), Sols, Singular),
    memberchk(config(left, down, noflip)-[Q1, _, _, Q4, _, Q6], Singular),
    angle_eq_(1e-9, Q1, 10),
    abs(Q4) < 1e-9,
    angle_eq_(1e-9, Q6, 40),
    forall(member(config(S, E, W)-_, Singular),
           ( W == noflip,
             \+ memberchk(config(S, E, flip)-_, Sols) )),
    forall(member(_-J, Sols), fk_close_(R, T, J)).

test(wrist_singular_keeps_current_q4) :-
    excalibur_(R),
    Q = [10, 20, -30, 25, 0, 15],
    robot_fk(R, Q, T),
    robot_ik_nearest(R, T, [10, 20, -30, 25, 1, 10], J),
    maplist([A, B]>>(abs(A - B) < 1e-9), Q, J).

test(elbow_stretched) :-
    % q3 = 0: forearm in line with the upper arm; elbow up/down coincide
    % and are reported once, as up.
    excalibur_(R),
    robot_fk(R, [0, -30, 0, 0, 45, 0], T),
    robot_ik_all(R, T, Sols),
    pairs_keys(Sols, Configs),
    \+ memberchk(config(_, down, _), Configs),
    memberchk(config(right, up, noflip)-J, Sols),
    maplist([A, B]>>(abs(A - B) < 1e-6), [0, -30, 0, 0, 45, 0], J),
    forall(member(_-J1, Sols), fk_close_(R, T, J1)).

test(wrist_centre_on_shoulder_axis) :-
    % a2 = d4 = 450: q2 = -30, q3 = 60 puts the wrist centre on the axis
    % of joint 1, which is then free.  robot_ik takes q1 = 0 (and 180 for
    % the left arm, out of limits); the nearest solution keeps q1.
    excalibur_(R),
    Q = [30, -30, 60, 10, 40, 20],
    robot_fk(R, Q, T),
    robot_ik(R, T, Sols),
    Sols \== [],
    forall(member(config(S, _, _)-[Q1|_], Sols),
           ( S == right, abs(Q1) < 1e-9 )),
    forall(member(_-J, Sols), fk_close_(R, T, J)),
    robot_ik_nearest(R, T, [30, -29, 59, 11, 41, 21], J1),
    maplist([A, B]>>(abs(A - B) < 1e-6), Q, J1).

test(near_singular_poses_stay_exact) :-
    % Just off the singularities the solutions still reproduce the pose
    % within 1e-9; where branches merge, the merged one does too.
    excalibur_(R),
    forall(( member(E5, [1e-3, 1e-6, 1e-9, 1e-11, 0]),
             member(E3, [1e-3, 1e-5, 1e-7, 0]) ),
           ( robot_fk(R, [10, 20, E3, 25, E5, 15], T),
             robot_ik_all(R, T, Sols),
             forall(member(_-J, Sols), fk_close_(R, T, J)) )).

test(near_singular_wrist_keeps_its_q4) :-
    % q5 = 1e-9 degree is not treated as singular: q4 = 25 comes back (to
    % within what the pose determines, about 1e-16 / sin(q5) radians),
    % not the 0 that a singular wrist would be given.
    excalibur_(R),
    forall(member(E5, [1e-3, 1e-6, 1e-9]),
           ( Q = [10, 20, -30, 25, E5, 15],
             robot_fk(R, Q, T),
             robot_ik(R, T, Sols),
             once(( member(_-J, Sols), maplist(angle_eq_(1e-2), Q, J) )) )).

test(special_angles_clean) :-
    % Every joint at 0, 90, -90 or 180 (4096 vectors per robot): each
    % pose gives solutions, all finite, all reproducing the pose.
    forall(member(Load, [puma_, excalibur_]),
           ( call(Load, R),
             forall(( special_angle_(A1), special_angle_(A2),
                      special_angle_(A3), special_angle_(A4),
                      special_angle_(A5), special_angle_(A6) ),
                    ( Q = [A1, A2, A3, A4, A5, A6],
                      robot_fk(R, Q, T),
                      robot_ik_all(R, T, Sols),
                      Sols = [_|_],
                      finite_joints_(Sols),
                      forall(member(_-J, Sols), fk_close_(R, T, J)) )) )).

% ---- failures

test(far_pose_out_of_reach, error(tskmstr(out_of_reach(T)), _)) :-
    excalibur_(R),
    ht_trans(2000, 0, 500, T),
    robot_ik(R, T, _).

test(far_pose_out_of_reach_nearest, error(tskmstr(out_of_reach(T)), _)) :-
    excalibur_(R),
    ht_trans(0, 0, 1500, T),
    robot_ik_nearest(R, T, [0, 0, 0, 0, 0, 0], _).

test(inside_shoulder_cylinder, error(tskmstr(out_of_reach(T)), _)) :-
    % The PUMA's shoulder offset d3 = 0.15005 m: a wrist centre 5 cm from
    % the axis of joint 1 cannot be reached.
    puma_(R),
    ht_trans(0.05, 0, 1.0, T),
    robot_ik(R, T, _).

test(folded_elbow_too_close, error(tskmstr(out_of_reach(T)), _)) :-
    % PUMA: |a2 - l3| > 0 keeps the wrist away from the shoulder.
    puma_(R),
    ht_trans(0.0, -0.15005, 0.67183, T),
    robot_ik(R, T, _).

test(out_of_reach_message) :-
    excalibur_(R),
    ht_trans(2000, 0, 500, T),
    catch(robot_ik(R, T, _), E, true),
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(S), print_message_lines(current_output, '', Lines)),
    once(sub_string(S, _, _, _, "Out of reach")),
    once(sub_string(S, _, _, _, "x 2000.00 y 0.00 z 500.00")).

test(none_in_limits_names_the_joint) :-
    % Joint 5 limited to 10..30: the pose needs q5 = -60 or 60.
    excalibur_(R0),
    robot_property(R0, file(File)),
    once(narrow_q5_(File, R)),
    robot_fk(R, [0, 0, -90, 0, -60, 0], T),
    catch(robot_ik(R, T, _), error(tskmstr(E), _), true),
    E = out_of_joint_range(J, V, Lo, Hi),
    J == 5, Lo == 10, Hi == 30,
    abs(abs(V) - 60) < 1e-9.

test(nearest_none_in_limits) :-
    excalibur_(R0),
    robot_property(R0, file(File)),
    once(narrow_q5_(File, R)),
    robot_fk(R, [0, 0, -90, 0, -60, 0], T),
    catch(robot_ik_nearest(R, T, [0, 0, -90, 0, 20, 0], _),
          error(tskmstr(E), _), true),
    E = out_of_joint_range(5, _, 10, 30).

test(ik_non_orthonormal, error(domain_error(orthonormal_ht, T))) :-
    excalibur_(R),
    T = ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 2), v(500, 0, 500)),
    robot_ik(R, T, _).

test(ik_not_ht, error(type_error(ht, pose))) :-
    excalibur_(R),
    robot_ik(R, pose, _).

test(nearest_bad_current,
     error(domain_error(joint_vector_of_length_6, [0, 0]))) :-
    excalibur_(R),
    robot_property(R, home(H)),
    robot_fk(R, H, T),
    robot_ik_nearest(R, T, [0, 0], _).

test(ik_unbound_pose, error(instantiation_error)) :-
    excalibur_(R),
    robot_ik(R, _, _).

test(ik_not_a_robot, error(type_error(robot, 42))) :-
    ht_identity(T),
    robot_ik(42, T, _).

:- end_tests(kinematics_ik).

narrow_q5_(File, R) :-
    read_file_to_terms(File, Facts0, []),
    select(limit(5, _, _), Facts0, limit(5, 10, 30), Facts1),
    select(home(_), Facts1, home([0, 0, -90, 0, 20, 0]), Facts),
    tmp_file_stream(text, Tmp, Out),
    forall(member(F, Facts), portray_clause(Out, F)),
    close(Out),
    call_cleanup(robot_load(Tmp, R), delete_file(Tmp)).


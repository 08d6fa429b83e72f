/*  Points placed by an HT in one foreign call
    (kinematics:ht_points_world/3 and ht_corners_world/5, used by
    safety.pl's exact test): over many random HTs and points, floats and
    integers, each coordinate is the very float safety.pl's Prolog
    arithmetic (point_world_/3) gives, the sign of a zero included; an HT
    that is not of floats, a coordinate that is not a number and an
    overflow fail (the caller's Prolog code decides), and the exact test
    gives the verdicts it gives point by point.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/safety').

% A random rigid HT of floats, or one with exact zeros and negative ones
% (signs of zero in the products).
random_ht_(HT) :-
    random_between(0, 3, K),
    (   K =:= 0
    ->  HT = ht(v(1.0, 0.0, -0.0), v(0.0, -1.0, 0.0), v(-0.0, 0.0, -1.0),
                v(431.8, -0.0, 15.0))
    ;   random_number_(R), random_number_(P), random_number_(Yw),
        random_number_(X), random_number_(Y), random_number_(Z),
        Rd is R * 180, Pd is P * 180, Yd is Yw * 180,
        Xm is X * 500, Ym is Y * 500, Zm is Z * 500,
        xyzrpy_ht(xyzrpy(Xm, Ym, Zm, Rd, Pd, Yd), HT)
    ).

random_number_(X) :-
    X is random_float * 2 - 1.

random_coord_(C) :-
    random_between(0, 4, K),
    (   K =:= 0
    ->  random_between(-50, 50, C)          % an integer
    ;   K =:= 1
    ->  C = 0
    ;   K =:= 2
    ->  C = -0.0
    ;   C is (random_float * 2 - 1) * 80
    ).

random_point_(v(X, Y, Z)) :-
    random_coord_(X), random_coord_(Y), random_coord_(Z).

random_corner_(X-Y) :-
    random_coord_(X), random_coord_(Y).

float_ht_(ht(v(A, B, C), v(D, E, F), v(G, H, I), v(J, K, L)),
          ht(v(A1, B1, C1), v(D1, E1, F1), v(G1, H1, I1), v(J1, K1, L1))) :-
    maplist([X, Y]>>(Y is float(X)), [A, B, C, D, E, F, G, H, I, J, K, L],
            [A1, B1, C1, D1, E1, F1, G1, H1, I1, J1, K1, L1]).

:- begin_tests(points_world).

% Bit for bit: the same floats, == (so -0.0 \== 0.0).
test(points_are_the_prolog_arithmetic, Bad == []) :-
    set_random(seed(2718)),
    findall(HT-Ps, ( between(1, 500, _),
                     random_ht_(HT),
                     random_between(0, 12, N),
                     length(Ps, N),
                     maplist(random_point_, Ps) ),
            Cases),
    include([HT-Ps]>>( ht_points_world(HT, Ps, Ws),
                       maplist(safety:point_world_(HT), Ps, Ws1),
                       Ws \== Ws1
                     ; \+ ht_points_world(HT, Ps, _) ),
            Cases, Bad).

test(corners_are_the_prolog_arithmetic, Bad == []) :-
    set_random(seed(3141)),
    findall(HT-Poly-Z, ( between(1, 500, _),
                         random_ht_(HT),
                         random_between(0, 16, N),
                         length(Poly, N),
                         maplist(random_corner_, Poly),
                         random_coord_(Z) ),
            Cases),
    include([HT-Poly-Z]>>( ht_corners_world(HT, Poly, Z, Vs, [end]),
                           safety:corners_world_prolog_(Poly, HT, Z, Vs1,
                                                        [end]),
                           Vs \== Vs1
                         ; \+ ht_corners_world(HT, Poly, Z, _, _) ),
            Cases, Bad).

% The difference list ends in the given tail.
test(corners_tail, Vs == [v(1.0, 2.0, 3.0), v(2.0, 2.0, 3.0)|T]) :-
    ht_trans(1.0, 2.0, 3.0, HT0),
    float_ht_(HT0, HT),
    ht_corners_world(HT, [0-0, 1-0], 0, Vs, T).

% What the foreign code leaves to Prolog: it fails.
test(integer_ht_fails, fail) :-
    ht_points_world(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(0, 0, 0)),
                    [v(1, 2, 3)], _).

test(not_a_number_fails, fail) :-
    ht_trans(1.0, 2.0, 3.0, HT),
    ht_points_world(HT, [v(1, a, 3)], _).

test(not_an_ht_fails, fail) :-
    ht_points_world(foo, [v(1, 2, 3)], _).

test(overflow_fails, fail) :-
    ht_trans(1.0e308, 2.0, 3.0, HT),
    ht_points_world(HT, [v(1.0e308, 0, 0)], _).

test(partial_list_fails, fail) :-
    ht_trans(1.0, 2.0, 3.0, HT),
    ht_points_world(HT, [v(1, 2, 3)|_], _).

% safety.pl falls back to its own arithmetic: an HT of integers places
% the points as is/2 does (integers), an overflow is is/2's error.
test(prolog_fallback_integers, Ws == [v(1, 2, 3)]) :-
    safety:points_world_(ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1),
                            v(0, 0, 0)),
                         [v(1, 2, 3)], Ws).

test(prolog_fallback_overflow,
     [error(evaluation_error(float_overflow))]) :-
    ht_trans(1.0e308, 2.0, 3.0, HT),
    safety:points_world_(HT, [v(1.0e308, 0, 0)], _).

:- end_tests(points_world).

/*  Bench of prolog/kinematics.pl through Prolog: HT operations (foreign,
    compared with the same product in plain Prolog arithmetic) and FK/IK
    of each robot over a fixed seeded set of joint vectors.

        swipl tests/bench/bench_kinematics.pl      (make bench)

    Each figure is the best of several passes of CPU time, including the
    cost of the loop itself (printed as "empty loop").
*/
:- set_prolog_flag(optimise, true).   % for the plain-Prolog reference

:- use_module('../../prolog/kinematics').
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(lists)).

:- initialization(main, main).

main :-
    format("HT operations (~d calls per pass)~n", [20000]),
    ht_bench_,
    forall(member(File, ['prolog/robots/excalibur.pl',
                         'prolog/robots/puma560.pl']),
           robot_bench_(File)).

ht_bench_ :-
    xyzrpy_ht(xyzrpy(100, 200, 300, 10, 20, 30), A),
    xyzrpy_ht(xyzrpy(-40, 50, 60, 40, -50, 60), B),
    length(Items, 20000),
    maplist(=(A-B), Items),
    bench_(Items, nothing_, Empty),
    report_("empty loop", Empty, ""),
    bench_(Items, compose_, C),
    report_("ht_compose (foreign)", C, "called per arc by the world model"),
    bench_(Items, prolog_compose_, P),
    report_("same product in Prolog (-O)", P, "the alternative"),
    bench_(Items, inverse_, I),
    report_("ht_inverse", I, ""),
    bench_(Items, compose_list_, L),
    report_("ht_compose_list of 6", L, ""),
    bench_(Items, xyzrpy_ht_, XH),
    report_("xyzrpy_ht", XH, ""),
    bench_(Items, ht_xyzrpy_, HX),
    report_("ht_xyzrpy", HX, "").

% The goals timed, as plain predicates: a yall lambda would copy the
% robot term on every call and dominate the figures.
nothing_(_).
compose_(X-Y) :- ht_compose(X, Y, _).
prolog_compose_(X-Y) :- prolog_compose_(X, Y, _).
inverse_(X-_) :- ht_inverse(X, _).
compose_list_(X-Y) :- ht_compose_list([X, Y, X, Y, X, Y], _).
xyzrpy_ht_(_) :- xyzrpy_ht(xyzrpy(1, 2, 3, 10, 20, 30), _).
ht_xyzrpy_(X-_) :- ht_xyzrpy(X, _).
fk_(R, Q-_) :- robot_fk(R, Q, _).
ik_(R, _-T) :- robot_ik(R, T, _).
ik_all_(R, _-T) :- robot_ik_all(R, T, _).
ik_nearest_(R, Q-T) :- robot_ik_nearest(R, T, Q, _).

robot_bench_(File) :-
    robot_load(File, R),
    robot_property(R, name(Name)),
    robot_property(R, limits(Limits)),
    set_random(seed(20261213)),
    length(Qs, 10000),
    maplist(random_joints_(Limits), Qs),
    maplist([Q, Q-T]>>robot_fk(R, Q, T), Qs, Pairs),
    format("~w through Prolog (~d seeded joint vectors per pass)~n",
           [Name, 10000]),
    bench_(Pairs, fk_(R), Fk),
    report_("robot_fk", Fk, ""),
    bench_(Pairs, ik_(R), Ik),
    report_("robot_ik (in-limit solutions)", Ik, "target <= 5 us"),
    bench_(Pairs, ik_all_(R), IkA),
    report_("robot_ik_all (all 8)", IkA,
            "target <= 5 us; Robotics Toolbox ikine_a ~500 us"),
    bench_(Pairs, ik_nearest_(R), IkN),
    report_("robot_ik_nearest", IkN, "target <= 5 us").

random_joints_(Limits, Q) :-
    maplist([Lo-Hi, X]>>(random(U), X is Lo + (Hi - Lo) * U), Limits, Q).

% Best CPU time per call over 5 passes.
bench_(Items, Goal, PerCall) :-
    length(Items, N),
    findall(T,
            ( between(1, 5, _),
              garbage_collect,
              statistics(cputime, T0),
              forall(member(I, Items), call(Goal, I)),
              statistics(cputime, T1),
              T is (T1 - T0) / N ),
            Ts),
    min_list(Ts, PerCall).

report_(What, PerCall, Target) :-
    (   PerCall > 0
    ->  Rate is round(1 / PerCall)
    ;   Rate = inf
    ),
    Us is PerCall * 1e6,
    format("  ~w~t~36|~t~w~12+ calls/s  ~t~3f~8+ us/call   ~w~n",
           [What, Rate, Us, Target]).

prolog_compose_(ht(v(A11, A21, A31), v(A12, A22, A32), v(A13, A23, A33),
                   v(A14, A24, A34)),
                ht(v(B11, B21, B31), v(B12, B22, B32), v(B13, B23, B33),
                   v(B14, B24, B34)),
                ht(v(C11, C21, C31), v(C12, C22, C32), v(C13, C23, C33),
                   v(C14, C24, C34))) :-
    C11 is A11 * B11 + A12 * B21 + A13 * B31,
    C21 is A21 * B11 + A22 * B21 + A23 * B31,
    C31 is A31 * B11 + A32 * B21 + A33 * B31,
    C12 is A11 * B12 + A12 * B22 + A13 * B32,
    C22 is A21 * B12 + A22 * B22 + A23 * B32,
    C32 is A31 * B12 + A32 * B22 + A33 * B32,
    C13 is A11 * B13 + A12 * B23 + A13 * B33,
    C23 is A21 * B13 + A22 * B23 + A23 * B33,
    C33 is A31 * B13 + A32 * B23 + A33 * B33,
    C14 is A11 * B14 + A12 * B24 + A13 * B34 + A14,
    C24 is A21 * B14 + A22 * B24 + A23 * B34 + A24,
    C34 is A31 * B14 + A32 * B24 + A33 * B34 + A34.

/*  Bench: the geometric safety checks (issue 12, section 3) on the demo
    cell, with the disk found by vision.

    For targets the planner meets (the home pose, a gripper set onto
    the nut, the fingers round the disk, a bolt inserted into the plate,
    and two refusals), the time of one safety_pose/4 (scene and check),
    of one safety_scene_pose/3 on a scene made once (a waypoint of a
    path), and beside them the baselines: one world_location/3 of the
    gripper and the task equation of the move itself (task_equation/3).
    CPU time, the best of 5 passes.  Targets: a step's check (scene and
    pose) under 0.5 ms, a waypoint under 0.1 ms.

        swipl tests/bench/bench_safety.pl
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/taskeq').
:- use_module('../../prolog/world/safety').

:- initialization(main, main).

main :-
    format("== world model: geometric safety on the demo cell (targets: \c
            safety_pose <= 0.5 ms, a waypoint <= 0.1 ms) ==~n"),
    format("~w~t~34|~w~t~46|~w~t~58|~w~t~72|~w~t~86|~w~n",
           [target, 'pose us', 'waypoint us', 'location us',
            'taskeq us', verdict]),
    cases_(Cases),
    maplist(case_, Cases, Rows),
    findall(P-Wp, member(ok-P-Wp, Rows), Oks),
    pairs_keys_values(Oks, Poses, Waypoints),
    max_list(Poses, WorstPose),
    max_list(Waypoints, WorstWay),
    verdict_('safe safety_pose', WorstPose, 500),
    verdict_('safe waypoint', WorstWay, 100),
    findall(P-Wp, member(refused-P-Wp, Rows), Refs),
    pairs_keys_values(Refs, RPoses, RWays),
    max_list(RPoses, RP),
    max_list(RWays, RW),
    format("   a refusal (it ends the plan or the path) takes more: \c
            slowest ~1f us, ~1f us as a waypoint~n", [RP, RW]).

verdict_(What, Us, Target) :-
    (   Us =< Target
    ->  Met = met
    ;   Met = 'NOT met'
    ),
    format("   slowest ~w: ~1f us, target ~w us: ~w~n",
           [What, Us, Target, Met]).

case_(case(Name, W, P, Opts), Kind-Pose-Way) :-
    task_equation(W, P, taskeq(_, T6)),
    safety_gripper_ht(W, T6, G),
    safety_pose(W, G, Opts, V),
    best_us_(safety_pose(W, G, Opts, _), Pose),
    safety_scene(W, Opts, Scene),
    best_us_(safety_scene_pose(Scene, G, _), Way),
    best_us_(world_location(W, node(gripper, gripper), _), Loc),
    best_us_(task_equation(W, P, _), Eq),
    (   V = refused(R)
    ->  safety_reason_text(R, Text),
        Kind = refused
    ;   Text = ok,
        Kind = ok
    ),
    format("~w~t~34|~1f~t~46|~1f~t~58|~1f~t~72|~1f~t~86|~w~n",
           [Name, Pose, Way, Loc, Eq, Text]).

% Microseconds of one call of Goal: the best of 5 passes of N calls.
best_us_(Goal, Us) :-
    N = 300,
    findall(T, ( between(1, 5, _),
                 garbage_collect,
                 statistics(cputime, T0),
                 forall(between(1, N, _), once(Goal)),
                 statistics(cputime, T1),
                 T is (T1 - T0) * 1.0e6 / N ),
            Ts),
    min_list(Ts, Us).

cases_([ case('home, up 2 inches', W, translate(Gr, v(0, 0, 50.8)), []),
         case('onto the top of the nut', W, move(Gr, onto, Nut), []),
         case('fingers round the disk', W,
              move(Gr, to, node(grasp_point, disk)), [grasp(disk)]),
         case('bolt1 into hole1', WB,
              move(node(shaft, bolt1), into, node(hole1, plate)),
              [insert(plate)]),
         case('2 inches below the nut (refused)', WN,
              translate(Gr, v(0, 0, -50.8)), []),
         case('10 mm into the nut (refused)', WN,
              translate(Gr, v(0, 0, -10)), [])
       ]) :-
    Gr = node(gripper, gripper),
    Nut = node(top, nut),
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W0),
    world_insert_seen(W0, 2, object(1, 'DISK', 167.7, 80, -57.89),
                      disk, W),
    world_move(W, move(Gr, onto, node(head, bolt1)), _, WB0),
    world_affix(WB0, Gr, node(head, bolt1), WB),
    world_move(W, move(Gr, onto, Nut), _, WN).

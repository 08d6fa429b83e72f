/*  undo's way back when the arm is on none of the ways the command went
    (moved after a stop, then reconnect): one MOVETO, its sweep checked
    as a planned one is, before anything is sent (executor.pl,
    reverse_steps/4).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/tasks/executor').
:- use_module('../../prolog/tasks/frames').

demo_world(W) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W).

% The demo world with the gripper pointing down at X, Y, Z (mm).
world_gripper_at(W0, X, Y, Z, W, J) :-
    world_robot(W0, Robot),
    world_joints(W0, J0),
    xyzrpy_ht(xyzrpy(X, Y, Z, 0, 180, 0), G),
    robot_tool_t6(Robot, G, T6),
    robot_ik_nearest(Robot, T6, J0, J),
    world_set_t6(W0, T6, J, W).

% A MOVETO from the gripper at Before to (300, 100, 300), the arm now
% at (450, 0, 300), on none of its segment: the steps back.
back_from(BeforeZ, Steps) :-
    demo_world(W0),
    world_gripper_at(W0, 400, 0, BeforeZ, WB, _),
    world_gripper_at(W0, 300, 100, 300, _, J1),
    world_gripper_at(W0, 450, 0, 300, WA, _),
    frames_empty(Fr),
    executor_context(none, devices(offline, none, []), [], Ctx),
    SB = cell_state(WB, Fr, 0),
    reverse_steps(Ctx, [done(1, step([], moveto(J1, 0), SB), SB)],
                  cell_state(WA, Fr, 0), Steps).

:- begin_tests(undo_back).

test(back_to_a_safe_pose_is_one_moveto) :-
    back_from(200, Steps),
    assertion(Steps = [step(_, moveto(_, 0), _)]).

test(back_below_the_table_is_refused,
     [error(tskmstr(cannot("move the arm back (undo)",
                           path_unsafe(_, _, below_table(_, _)))))]) :-
    back_from(-20, _).

:- end_tests(undo_back).

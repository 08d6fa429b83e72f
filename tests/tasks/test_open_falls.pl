/*  An open lets go of the held part, and a part let go of in the air
    falls onto what is below it, in the cell as in the world model: the
    world model follows it down and the session says so; undo cannot
    take the fall back and says so, sending nothing.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/tasks/executor', [cell_state/4]).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

% Script on the demo cell (no vision), the simulator reset first: the
% output, the lines the controller received (but STATUS), the truth
% afterwards and the session's world model.
demo(Script, Out, Sent, Truth, W) :-
    demo_script(Script, Out, Sent, Session, Sim),
    sim_truth(Sim, Truth),
    session_state(Session, S),
    cell_state(S, W, _, _).

world_z(W, P, Z) :-
    world_location(W, node(P, P), HT),
    ht_xyzrpy(HT, xyzrpy(_, _, Z, _, _, _)).

truth_z(Truth, P, Z) :-
    memberchk(part(P, _, xyzrpy(_, _, Z, _, _, _)), Truth.parts).

:- begin_tests(open_falls, [cleanup(close_shared_cells)]).

% pick up lifts the bolt1 50 mm off slot1; an open there drops it back
% onto slot1: the world model says where the simulator has it.
test(an_open_in_the_air_lets_the_part_fall_in_the_world_model_too) :-
    demo("pick up the bolt1.\nopen the gripper.\n", Out, Sent, Truth, W),
    assertion(has(Out, "the bolt1 falls 50.0 mm onto the slot1 of the \c
                        pallet as the gripper lets go")),
    assertion(last(Sent, "OPEN 100")),
    assertion(Truth.held == none),
    truth_z(Truth, bolt1, TZ),
    world_z(W, bolt1, WZ),
    assertion(abs(TZ - WZ) < 0.5),
    assertion(abs(WZ - 15) < 0.5).

% What is fixed to the part falls with it; the next motion of the
% gripper leaves the part where it fell.
test(a_fallen_part_stays_when_the_gripper_moves_on) :-
    demo("pick up the bolt1.\nopen the gripper.\n\c
          move the gripper up 1 inch.\n", _, _, Truth, W),
    world_z(W, bolt1, WZ),
    truth_z(Truth, bolt1, TZ),
    assertion(abs(WZ - 15) < 0.5),
    assertion(abs(TZ - WZ) < 0.5).

% A part set down where it rests (put) falls no distance: no note, the
% world model as the put left it.
test(a_part_set_down_does_not_fall) :-
    demo("put the bolt1 on the slot4 of the pallet.\n", Out, _, Truth, W),
    assertion(\+ has(Out, "falls")),
    world_z(W, bolt1, WZ),
    truth_z(Truth, bolt1, TZ),
    assertion(abs(TZ - WZ) < 2.5).

% undo of the open would close the gripper on nothing: refused, named,
% nothing sent, the world model left as the fall made it.
test(undo_of_an_open_that_let_a_part_fall_sends_nothing) :-
    demo("pick up the bolt1.\nopen the gripper.\n", _, Sent0, _, _),
    demo("pick up the bolt1.\nopen the gripper.\nundo\n", Out, Sent, _, W),
    assertion(Sent == Sent0),
    assertion(has(Out, "the bolt1 fell 50.0 mm onto the slot1 of the \c
                        pallet when the gripper let go: closing the \c
                        gripper would not take it back; pick it up again")),
    assertion(has(Out, "cannot undo \"open the gripper.\": nothing was \c
                        sent")),
    world_z(W, bolt1, WZ),
    assertion(abs(WZ - 15) < 0.5).

% release refuses the same drop, before anything moves (must_rest_, on
% the same surface search).
test(release_in_the_air_is_still_refused) :-
    demo("pick up the bolt1.\n", _, Sent0, _, _),
    demo("pick up the bolt1.\nrelease the bolt1.\n", Out, Sent, _, _),
    assertion(Sent == Sent0),
    assertion(has(Out, "the bolt1 is 50.0 mm above the slot1 of the pallet: \c
                        letting go would drop it")).

:- end_tests(open_falls).

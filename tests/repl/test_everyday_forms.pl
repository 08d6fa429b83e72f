/*  Everyday forms of the primitives (issue 13): `home` (the robot
    description's home joints), `halfway` (the gripper at 50 units) and
    measure-first clauses after and (`5 cm forward and 2 cm up`), each
    sending exactly the bytes of the canonical wording.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/paths').
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/same_bytes').
:- use_module('../fixtures/repl_fixture').

:- begin_tests(repl_everyday_forms, [cleanup(close_shared_cells)]).

home_wording("move the gripper home.").
home_wording("go home.").
home_wording("move home.").
home_wording("move the robot home.").

% The demo's Excalibur has home([0, 0, -90, 0, -90, 0]).
test(home_is_the_robots_home_joints, [forall(home_wording(W))]) :-
    same_bytes("move the robot to joints(0,0,-9000,0,-9000,0).", W).

test(open_halfway) :-
    same_bytes("open the gripper 50 units.", "open the gripper halfway.").

test(close_halfway) :-
    same_bytes("close the gripper 50 units.", "close the gripper halfway.").

test(home_is_never_a_hole, [Sent == []]) :-
    cell_script_sent([vision(none)], "move the gripper home.\nn\n", [],
                     Out, _, Sent0),
    assertion(\+ has(Out, "did you mean")),
    exclude([L]>>sub_string(L, 0, _, _, "MOVETO"), Sent0, Sent).

% A clause with a measure before its direction after and/then takes
% the verb and object of the clause before it.
test(measure_first_clauses_after_and) :-
    same_bytes("move the gripper forward 5 cm and up 2 cm.",
               "move the gripper 5 cm forward and 2 cm up."),
    same_bytes("move the gripper up 1 inch and then down 1 inch.",
               "move the gripper 1 inch up and then 1 inch down.").

% A taught task said with again, please or a manner word runs the task
% (again only says it is done once more).
test(taught_task_with_again_and_please) :-
    Teach = "wiggle the gripper.\ny\ny\nn\nmove the gripper up 10 mm.\n\c
             move the gripper down 10 mm.\nend\nn\n",
    forall(member(W, ["wiggle the gripper again.",
                      "wiggle the gripper again please.",
                      "please wiggle the gripper."]),
           ( string_concat(Teach, W, Script),
             cell_script_sent([vision(none)], Script, [], Out, _, Sent),
             assertion(\+ has(Out, "Unknown Task: wiggle Do you wish to enter \c
                                   Teach mode?(y/n)\n")),
             assertion(length(Sent, 2)),
             assertion(has(Out, "task wiggle taught: 2 step(s)")) )).

% With (using) the gripper: the only tool, the phrase says nothing more.
test(with_the_gripper) :-
    same_bytes("move the gripper to the top of the nut.",
               "move to the top of the nut with the gripper."),
    same_bytes("open the gripper.", "open the gripper using the hand.").

test(with_another_tool_is_refused, [Sent == []]) :-
    cell_script_sent([vision(none)], "pick up the nut with the wrench.\n",
                     [], Out, _, Sent),
    assertion(has(Out, "Error: Unknown word 'wrench'")).

% The N in the middle of X is the middle N of X.
test(in_the_middle_of) :-
    same_bytes("move the gripper to the middle hole of the plate.",
               "move the gripper to the hole in the middle of the plate."),
    same_bytes("move the gripper 1 inch above the middle slot of the pallet.",
               "move the gripper 1 inch above the slot in the middle of the \c
                pallet.").

:- end_tests(repl_everyday_forms).

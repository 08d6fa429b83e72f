/*  Operator English end to end on the simulated cell (issue 13): the
    operator's wording sends exactly the controller bytes of a canonical
    wording that already works.  Each pair runs from the same joint
    position, in one session.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../dialogues/run_session').

:- use_module('../dialogues/same_bytes').

:- begin_tests(language_operator_cell, [cleanup(close_shared_cells)]).

test(polite_by_and_in) :-
    same_bytes("move the gripper up 1 inch.",
                "please move the gripper up by 1 in.").

test(then_keeps_each_direction) :-
    same_bytes("move the gripper up 1 inch and move the gripper down 1 inch.",
                "move the gripper up 1 inch and then down 1 inch.").

test(could_you_and_cm) :-
    same_bytes("move the gripper down 20 mm.",
                "could you move the gripper down 2 cm?").

test(to_the_left) :-
    same_bytes("move the gripper left 10 mm.",
                "move the gripper 10 mm to the left.").

test(hand_is_the_gripper) :-
    same_bytes("open the gripper 20 units.", "open the hand 20 units.").

test(semicolon_sequence) :-
    same_bytes("open the gripper 30 units and close the gripper 10 units.",
                "open the gripper 30 units; close the gripper 10 units").

:- end_tests(language_operator_cell).

/*  Operator reference end to end on the simulated demo cell (issue 13,
    section 1): each operator wording sends exactly the controller bytes
    of the canonical wording naming the part, from the same joint
    position, in one session.  The demo cell has bolt1 (slot1) and bolt2
    (slot2) on the pallet.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../dialogues/run_session').

:- use_module('../dialogues/same_bytes').

% script_out(+Script, -Out): the session's whole output.
script_out(Script, Out) :-
    shared_cell([vision(none)], Cell),
    script_session(Cell, Script, Out, _).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

:- begin_tests(tasks_reference_cell, [cleanup(close_shared_cells)]).

test(bolt_number_2) :-
    same_bytes("move the gripper to the shaft of the bolt2.",
                "move the gripper to the shaft of bolt number 2.").

test(second_bolt) :-
    same_bytes("move the gripper to the shaft of the bolt2.",
                "move the gripper to the shaft of the second bolt.").

test(last_bolt) :-
    same_bytes("move the gripper to the shaft of the bolt2.",
                "move the gripper to the shaft of the last bolt.").

test(bolt_in_slot2) :-
    same_bytes("move the gripper to the shaft of the bolt2.",
                "move the gripper to the shaft of the bolt in slot2.").

test(bolt_on_slot1) :-
    same_bytes("move the gripper to the shaft of the bolt1.",
                "move the gripper to the shaft of the bolt on slot1.").

test(a_bolt_is_free_one_and_said) :-
    same_bytes("move the gripper to the shaft of the bolt1.",
                "move the gripper to the shaft of a bolt."),
    script_out("move the gripper to the shaft of a bolt.\n", Out),
    assertion(has(Out, "bolt: taking the bolt1")).

% Asked first: once bolt2 is on the dialogue stack, `the bolt` is bolt2
% without a question (test the_bolt_after_bolt2).
test(the_bolt_asks) :-
    sent_per_command(["move the gripper to the shaft of the bolt.\nn\ny",
           "move the gripper to the shaft of the bolt2."], [A, B]),
    assertion(A \== []),
    assertion(A == B),
    script_out("move the gripper to the shaft of the bolt.\nn\ny\n", Out),
    assertion(has(Out, "Do you mean the bolt1?(y/n)")),
    assertion(has(Out, "Do you mean the bolt2?(y/n)")).

test(the_bolt_after_bolt2) :-
    same_bytes("move the gripper to the shaft of the bolt2.",
                "move the gripper to the shaft of the bolt."),
    script_out("find the bolt2.\nfind the bolt.\n", Out),
    assertion(\+ has(Out, "Do you mean")).

test(the_other_bolt) :-
    reset_line(R),
    format(string(S1), "~s~nfind the bolt1.~n~s~n\c
           move the gripper to the shaft of the bolt2.~n", [R, R]),
    format(string(S2), "~s~nfind the bolt1.~n~s~n\c
           move the gripper to the shaft of the other bolt.~n", [R, R]),
    maplist([S, IO]>>( script_out(S, Out),
                       split_string(Out, "\n", "", Ls),
                       script_commands(Ls, Cmds),
                       last(Cmds, _-IO) ), [S1, S2], [A, B]),
    assertion(A \== []),
    assertion(A == B).

test(the_nut_on_the_pallet) :-
    same_bytes("move the gripper to the nut.",
                "move the gripper to the nut on the pallet.").

test(find_second_bolt_reports_bolt2, [nondet]) :-
    script_out("find the bolt2.\n", A),
    script_out("find the second bolt.\n", B),
    sub_string(A, BA, _, _, "The bolt2 is at"),
    sub_string(A, BA, _, 0, RA),
    sub_string(B, BB, _, _, "The bolt2 is at"),
    sub_string(B, BB, _, 0, RB),
    assertion(RA == RB).

test(onto_the_nut_is_onto_its_top) :-
    same_bytes("move the gripper onto the top of the nut.",
                "move the gripper onto the nut.").

test(onto_a_bolt_is_onto_its_head_never_joint_error) :-
    script_out("move the gripper onto the bolt2.\n", Out),
    assertion(\+ has(Out, "Out of joint range")),
    same_bytes("move the gripper onto the head of the bolt2.",
                "move the gripper onto the bolt2.").

test(to_the_nut_keeps_its_frame) :-
    script_out("move the gripper to the nut.\n", Out),
    assertion(\+ has(Out, "nut.top")),
    assertion(has(Out, "pallet.slot3 . on^ . at^ . TOOL^")).

test(find_the_bolt_asks_and_reports) :-
    script_out("find the bolt.\ny\n", Out),
    assertion(has(Out, "Do you mean the bolt1?(y/n)")),
    assertion(has(Out, "The bolt1 is at")).

test(it_is_the_nut_not_the_gripper) :-
    reset_line(R),
    format(string(S1), "~s~nfind the nut.~n~s~nmove the gripper to the nut.~n",
           [R, R]),
    format(string(S2), "~s~nfind the nut.~n~s~nmove the gripper to it.~n",
           [R, R]),
    maplist([S, IO]>>( script_out(S, Out),
                       split_string(Out, "\n", "", Ls),
                       script_commands(Ls, Cmds),
                       last(Cmds, _-IO) ), [S1, S2], [A, B]),
    assertion(A \== []),
    assertion(A == B).

test(on_the_table_holds) :-
    same_bytes("open the gripper 10 units.",
                "if the plate is on the table, open the gripper 10 units.").

test(on_the_table_does_not_hold) :-
    script_out("if the nut is on the table, open the gripper 10 units.\n",
               Out),
    assertion(has(Out, "the condition does not hold")),
    assertion(\+ has(Out, "<open gripper")).

test(each_bolt_is_one_command_per_instance) :-
    sent_per_command(["move the gripper to the shaft of the bolt1 and \c
            move the gripper to the shaft of the bolt2.",
           "move the gripper to the shaft of each bolt."], [A, B]),
    assertion(A = [_, _]),
    assertion(A == B).

% The last device line of the command that ends Script.
last_move_(Script, IO) :-
    reset_line(R),
    format(string(S), "~s~n~s~n", [R, Script]),
    script_out(S, Out),
    split_string(Out, "\n", "", Ls),
    script_commands(Ls, Cmds),
    last(Cmds, _-IO).

test(mm_above_the_nut_is_to_the_nut_then_up) :-
    last_move_("move the gripper to the nut.\nmove the gripper up 50 mm.", A),
    last_move_("move the gripper 50 mm above the nut.", B),
    assertion(A \== []),
    assertion(A == B).

test(above_the_nut_default_clearance_50_mm) :-
    last_move_("move the gripper 50 mm above the nut.", A),
    last_move_("move the gripper above the nut.", B),
    assertion(A == B).

test(left_of_the_nut_is_to_the_nut_then_left) :-
    last_move_("move the gripper to the nut.\nmove the gripper up 50 mm.\n\c
                move the gripper left 20 mm.", A),
    last_move_("move the gripper to the nut.\nmove the gripper up 50 mm.\n\c
                move the gripper 20 mm to the left of the gripper.", B),
    assertion(A \== []),
    assertion(A == B).

% bolt1's goal (y 455) plans, bolt2's (y 385, where bolt1 stands) does
% not: nothing is sent.
test(plural_nothing_moves_unless_all_plan) :-
    script_out("move the gripper 70 mm to the left of all the bolts.\n",
               Out),
    assertion(has(Out, "inside the bolt1")),
    sub_string(Out, Bf, _, _, "> move the gripper 70 mm"),
    sub_string(Out, Bf, _, 0, After),
    assertion(\+ has(After, "MOVETO")).

test(bolts_in_slot2_narrowed) :-
    same_bytes("move the gripper to the shaft of the bolt2.",
                "move the gripper to the shaft of all the bolts in slot2.").

test(find_all_the_bolts_reports_each) :-
    script_out("find all the bolts.\n", Out),
    assertion(has(Out, "The bolt1 is at")),
    assertion(has(Out, "The bolt2 is at")).

test(both_needs_two) :-
    script_out("find both nuts.\n", Out),
    assertion(has(Out, "\"both\" needs two of the nut: there are 1")).

% 'them' in a goal distributes like the plural it refers to: one
% command per bolt, the bytes of the plural noun phrase.
test(them_in_a_relative_goal_is_each_bolt) :-
    sent_per_command(["move the gripper 2 inches above both bolts.",
                      "find both bolts.",
                      "move the gripper 2 inches above them."], [A, _, B]),
    assertion(A = [_, _|_]),
    assertion(A == B).

test(them_in_the_goal_of_one_part_refused) :-
    script_out("find both bolts.\nput the nut next to them.\n\c
                open the gripper 10 units.\n", Out),
    assertion(has(Out, "The one nut cannot go to each bolt: name one bolt \c
                        as its goal")),
    once(sub_string(Out, Bf, _, _, "> put the nut next to them.")),
    sub_string(Out, Bf, _, 0, After),
    once(sub_string(After, Of, _, _, "> open the gripper")),
    sub_string(After, 0, Of, _, Put),
    assertion(\+ has(Put, "MOVETO")),
    assertion(has(After, "<open gripper")).

% The respectively reading of a plural object and as many goals: each
% bolt to its slot in order, the bytes of naming each; a count that
% differs is refused naming both.
test(both_bolts_into_two_slots_respectively) :-
    last_move_("put the bolt1 into the slot4 and put the bolt2 into the \c
                slot5.", A),
    last_move_("put both bolts into slot4 and into slot5.", B),
    assertion(A \== []),
    assertion(A == B).

test(all_bolts_into_three_slots_refused) :-
    script_out("put all the bolts into slot1, into slot2 and into slot5.\n",
               Out),
    assertion(has(Out, "3 goals for the bolt, one for each in order, but \c
                        there are 2")),
    assertion(\+ has(Out, "MOVETO")).

test(declined_keeps_session) :-
    script_out("move the gripper to the shaft of the bolt.\nn\nn\n\c
                open the gripper 10 units.\n", Out),
    assertion(has(Out, "no reading of the bolt was accepted")),
    assertion(has(Out, "<open gripper")).

:- end_tests(tasks_reference_cell).

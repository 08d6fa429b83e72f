/*  Issue 12, the second acceptance audit's defects, each through the
    launcher's own path against the simulated cell, with the bytes the
    controller received.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/language/scanner').

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

% Script on the demo cell (no vision), the simulator reset first; Sent:
% the lines the controller received, but for its STATUS queries.
demo(Script, Out, Sent) :-
    demo_script(Script, Out, Sent, _, _).

% The output from the last occurrence of Prompt on, up to the next
% prompt.
after(Out, Prompt, Rest) :-
    aggregate_all(max(I), sub_string(Out, I, _, _, Prompt), I),
    sub_string(Out, I, _, 0, Rest0),
    string_length(Prompt, PL),
    sub_string(Rest0, PL, _, 0, Tail),
    (   sub_string(Tail, J, _, _, "\n> ")
    ->  K is PL + J + 1,
        sub_string(Rest0, 0, K, _, Rest)
    ;   Rest = Rest0
    ).

:- begin_tests(undo_offer, [cleanup(close_shared_cells)]).

% A command refused before its first byte has done nothing: it offers
% no undo, even when the command on top of the undo stack is the same
% line (undo would take back that earlier one).
test(refused_repeat_offers_no_undo) :-
    demo("pick up the bolt1.\npick up the bolt1.\n", Out, Sent0),
    demo("pick up the bolt1.\n", _, Sent1),
    assertion(Sent0 == Sent1),
    after(Out, "> pick up the bolt1.", Run),
    assertion(has(Run, "the gripper already holds the bolt1")),
    assertion(\+ has(Run, "type undo")),
    assertion(has(Run, "\nFailed\n")).

test(refused_again_offers_no_undo) :-
    demo("pick up the bolt1.\nagain\n", Out, _),
    after(Out, "> again", Run),
    assertion(has(Run, "the gripper already holds the bolt1")),
    assertion(\+ has(Run, "type undo")),
    assertion(has(Run, "\nFailed\n")).

% A command that failed half way still offers it (what it did).
test(failed_half_way_still_offers_undo) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    sim_fault(Sim, refuse_after(1)),
    script_session(Cell, "open the gripper and move the gripper onto the \c
                          head of bolt1 and close the gripper.\n", Out, _),
    assertion(has(Out, "type undo to take back what was done")).

:- end_tests(undo_offer).

:- begin_tests(teach_line_whole, [cleanup(close_shared_cells)]).

% A line of several commands is one group of steps in teach mode: when
% its last command is refused by the dry run (an occupied goal), the
% commands before it are not kept either, and the world the explanation
% is tried on is as it was (the nut is not held: the same line to a free
% slot is then added whole).  Nothing is sent.
test(refused_line_adds_none_of_its_commands, [Sent == []]) :-
    demo("settle the nut.\ny\ny\nn\n\c
          open the gripper.\n\c
          move the gripper onto the top of the nut and close the gripper \c
          and affix the gripper to the nut and move the nut onto the slot1 \c
          of the pallet.\n\c
          log\n\c
          move the gripper onto the top of the nut and close the gripper \c
          and affix the gripper to the nut and move the nut onto the slot4 \c
          of the pallet.\n\c
          end\nn\n", Out, Sent),
    assertion(has(Out, "the slot1 of the pallet is occupied by the bolt1")),
    assertion(has(Out, "go on\n    * nor the 3 command(s) before it on \c
                        this line: a line is added whole or not at all; \c
                        the task keeps its 1 step(s)\n")),
    assertion(has(Out, "explained so far:\n  open the gripper\nteach 0>")),
    assertion(has(Out, "task settle taught: 5 step(s)")).

% A refused one-command line says only what it always said.
test(refused_single_command_line_says_as_before) :-
    demo("settle the nut.\ny\ny\nn\n\c
          open the gripper 101 units.\n\c
          end\nn\n", Out, _),
    assertion(has(Out, "not added to the task; type it again or go on\n")),
    assertion(\+ has(Out, "nor the")),
    assertion(has(Out, "task settle taught: 0 step(s)")).

:- end_tests(teach_line_whole).

:- begin_tests(finger_gap_said, [cleanup(close_shared_cells)]).

% A finger gap in inches is said in mm rounded to a micrometre (3 inches
% is 76.2 mm), in the note and in a refusal; a gap in mm as typed.
test(gap_in_inches_said_rounded, [Sent == ["OPEN 95"]]) :-
    demo("open the gripper 3 inches.\n", Out, Sent),
    assertion(has(Out, "a finger gap of 76.2 mm: 95 gripper units \c
                        (76.0 mm)\n")),
    assertion(\+ has(Out, "76.19999")).

test(gap_out_of_range_in_inches_said_rounded, [Sent == []]) :-
    demo("open the gripper 4.1 inches.\n", Out, Sent),
    assertion(has(Out, "The gripper's fingers open from 0 to 80 mm apart: \c
                        104.14 mm is out of range (nothing sent)")).

test(gap_in_mm_said_as_typed, [Sent == ["OPEN 38"]]) :-
    demo("open the gripper 30 mm.\n", Out, Sent),
    assertion(has(Out, "a finger gap of 30 mm: 38 gripper units \c
                        (30.4 mm)\n")).

:- end_tests(finger_gap_said).

:- begin_tests(number_beyond_a_float, [cleanup(close_shared_cells)]).

% A number the reader cannot hold (beyond a float) is a syntax error
% naming the number and its column, not "Syntax error: float_overflow".
test(number_beyond_a_float_named_with_its_column, [Sent == []]) :-
    demo("open the gripper 1e400 units.\n\c
          move the gripper up -2.5e999 inches.\n", Out, Sent),
    assertion(has(Out, "Error: At column 17: the number 1e400 is too \c
                        large to be read (a number is at most about \c
                        1.8e308); nothing was sent\nFailed\n")),
    assertion(has(Out, "Error: At column 20: the number -2.5e999 is too \c
                        large")),
    assertion(\+ has(Out, "float_overflow")).

% The scanner's own error term (no session).
test(scanner_error_term,
     [throws(error(syntax_error(number_too_large('1e400', 17)), _))]) :-
    tokenize("open the gripper 1e400 units.", _).

% A number beyond a float the other way (1e-400) is read as 0.0, as
% before.
test(number_below_a_float_is_zero) :-
    tokenize("open the gripper 1e-400 units.", Ts),
    assertion(memberchk(t(real(0.0), 17), Ts)).

:- end_tests(number_beyond_a_float).

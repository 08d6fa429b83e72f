/*  Operator English end to end on the simulated cell (issue 13): the
    operator's wording sends exactly the controller bytes of a canonical
    wording that already works.  Each pair runs from the same joint
    position, in one session.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../prolog/paths').
:- use_module(dialogues/run_session).

:- multifile user:message_hook/3.
user:message_hook(tskmstr(robot_event(_, _)), warning, _).

reset_("move the robot to position(0,0,-9000,0,-9000,0,0).").

% The device lines (- <move command> MOVETO ..., <open gripper ...>) each
% command of Lines sent, one list per command.
sent_(Lines, PerCommand) :-
    reset_(R),
    foldl([L, S0, S]>>format(string(S), "~s~s~n~s~n", [S0, R, L]),
          Lines, "", Script),
    shared_cell([vision(none)], Cell),
    script_session(Cell, Script, Out, _),
    split_string(Out, "\n", "", Lines0),
    commands_(Lines0, Cmds),
    exclude([C-_]>>sub_string(C, _, _, _, "position("), Cmds, Ops),
    maplist([_-IO, IO]>>true, Ops, PerCommand).

% commands_(+Lines, -Commands): Command-IOLines for each line echoed after
% the prompt "> ".
commands_([], []).
commands_([L|Ls], Cmds) :-
    (   sub_string(L, 0, 2, _, "> ")
    ->  device_lines_(Ls, IO, Rest),
        Cmds = [L-IO|Cmds1],
        commands_(Rest, Cmds1)
    ;   commands_(Ls, Cmds)
    ).

device_lines_([], [], []).
device_lines_([L|Ls], IO, Rest) :-
    (   sub_string(L, 0, 2, _, "> ")
    ->  IO = [],
        Rest = [L|Ls]
    ;   split_string(L, "", " ", [T]),
        sub_string(T, 0, _, _, "- <")
    ->  IO = [T|IO1],
        device_lines_(Ls, IO1, Rest)
    ;   device_lines_(Ls, IO, Rest)
    ).

same_bytes_(Canonical, Operator) :-
    sent_([Canonical, Operator], [A, B]),
    assertion(A \== []),
    assertion(A == B).

:- begin_tests(language_operator_cell, [cleanup(close_shared_cells)]).

test(polite_by_and_in) :-
    same_bytes_("move the gripper up 1 inch.",
                "please move the gripper up by 1 in.").

test(then_keeps_each_direction) :-
    same_bytes_("move the gripper up 1 inch and move the gripper down 1 inch.",
                "move the gripper up 1 inch and then down 1 inch.").

test(could_you_and_cm) :-
    same_bytes_("move the gripper down 20 mm.",
                "could you move the gripper down 2 cm?").

test(to_the_left) :-
    same_bytes_("move the gripper left 10 mm.",
                "move the gripper 10 mm to the left.").

test(hand_is_the_gripper) :-
    same_bytes_("open the gripper 20 units.", "open the hand 20 units.").

test(semicolon_sequence) :-
    same_bytes_("open the gripper 30 units and close the gripper 10 units.",
                "open the gripper 30 units; close the gripper 10 units").

:- end_tests(language_operator_cell).

/*  The questions an operator types first at the cell (issue 13, 3),
    through the session on the simulated cell: the parts listed, what
    the cameras see (the vision station asked, nothing sent to the
    controller), show me the world (the world keyword's listing), the
    gripper's opening, where am I, the last command; and release with
    nothing held (the gripper opened, with a note).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').
:- use_module('../fixtures/repl_fixture').

run(Options, Script, Out, Sent) :-
    cell_script_sent(Options, Script, [], Out, _, Sent).

% The text the session says after the line "> Line" up to the next
% prompt.
answer_(Out, Line, Answer) :-
    format(string(P), "> ~s\n", [Line]),
    once(sub_string(Out, B, L, _, P)),
    S is B + L,
    sub_string(Out, S, _, 0, Rest),
    (   once(sub_string(Rest, E, _, _, "\n> "))
    ->  sub_string(Rest, 0, E, _, Answer0)
    ;   Answer0 = Rest
    ),
    split_string(Answer0, "", "\n", [Answer]).

% What the session said after the Syntax line.
said_(Answer, Said) :-
    once(sub_string(Answer, B, L, _, "* Syntax : ok\n")),
    S is B + L,
    sub_string(Answer, S, _, 0, Said).

:- begin_tests(repl_ask_cell, [cleanup(close_shared_cells)]).

test(the_parts_listed_nothing_sent) :-
    run([vision(none)],
        "what parts are there?\nlist the parts.\nwhat is in the cell?\n\c
         which parts are on the pallet?\n", Out, Sent),
    assertion(Sent == []),
    assertion(\+ has(Out, "Failed")),
    assertion(has(Out, "what parts are there?\n    * Syntax : ok\n\c
                        The world model knows 6 parts:\n  bolt1 (a bolt), \c
                        on the slot1 of the pallet, at X = 10.63in \c
                        Y = 15.16in Z = 0.59in\n")),
    answer_(Out, "what parts are there?", A1),
    answer_(Out, "list the parts.", A2),
    answer_(Out, "what is in the cell?", A3),
    assertion(sub_string(A2, _, _, 0, "t_section (a t_section), on the \c
                                        table, at X = 9.84in Y = -14.96in \c
                                        Z = 0.00in")),
    said_(A1, T1),
    said_(A2, T2),
    assertion(T1 == T2),
    assertion(sub_string(A3, _, _, _, "The world model knows 6 parts:")),
    assertion(has(Out, "\n3 parts are on the pallet:\n  bolt1 (a bolt)")).

% list with a word that is no file is English: the parts listed; with
% a file name it stays the keyword.
test(list_parts_is_english) :-
    run([vision(none)], "list parts\nlist bolts.\nlist nofile.pl\n", Out,
        Sent),
    assertion(Sent == []),
    answer_(Out, "list parts", A1),
    said_(A1, T1),
    assertion(sub_string(T1, 0, _, _, "The world model knows 6 parts:\n")),
    assertion(has(Out, "> list bolts.\n    * Imperative Command: list \c
                        bolts.\n    * Syntax : ok\nThe world model knows \c
                        2 bolts:\n")),
    assertion(has(Out, "> list nofile.pl\n    * Error: source_sink")).

test(what_do_you_see_asks_every_camera) :-
    run([], "what do you see?\nwhat can you see?\nwhat parts are there?\n",
        Out, Sent),
    assertion(Sent == []),
    answer_(Out, "what do you see?", A1),
    assertion(sub_string(A1, _, _, _, "<camera 1 : exposure 100 ms>")),
    assertion(sub_string(A1, _, _, _, "<camera 2 : exposure 100 ms>")),
    assertion(sub_string(A1, _, _, _, "\nCamera 1 sees a pallet at \c
                                        X = 13.78in Y = 13.78in Z = 0.00in: \c
                                        the pallet, already in the world \c
                                        model.\n")),
    assertion(sub_string(A1, _, _, _, "\nCamera 2 sees a disk at X = ")),
    assertion(sub_string(A1, _, _, _, "added to the world model as the \c
                                        disk.")),
    answer_(Out, "what can you see?", A2),
    assertion(sub_string(A2, _, _, _, "the disk, already in the world \c
                                        model.")),
    % the disk seen is in the world model
    answer_(Out, "what parts are there?", A3),
    assertion(sub_string(A3, _, _, _, "The world model knows 7 parts:")),
    assertion(sub_string(A3, _, _, _, "\n  disk (a disk), on the table")).

test(what_do_you_see_without_vision) :-
    run([vision(none)], "what does the camera see?\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "No vision station is connected: I cannot see; \c
                        what parts are there? says what the world model \c
                        knows.\n")),
    assertion(\+ has(Out, "Failed")).

test(show_me_the_world_is_the_world_keyword) :-
    run([vision(none)], "world\nshow me the world.\nshow the world\n\c
                         display the world model.\n", Out, Sent),
    assertion(Sent == []),
    answer_(Out, "world", W),
    answer_(Out, "show me the world.", A1),
    answer_(Out, "show the world", A2),
    answer_(Out, "display the world model.", A3),
    assertion(sub_string(W, 0, _, _, "The world model knows 6 part(s):")),
    Ok = "    * Syntax : ok\n",
    maplist([Line, A]>>( format(string(Cmd),
                                "    * Imperative Command: ~s\n~s~s",
                                [Line, Ok, W]),
                         assertion(A == Cmd) ),
            ["show me the world.", "show the world",
             "display the world model."], [A1, A2, A3]).

test(the_gripper_opening_from_the_session) :-
    run([vision(none)], "is the gripper open?\nopen the gripper.\n\c
                         how wide is the gripper open?\n\c
                         is the gripper closed?\n", Out, Sent),
    assertion(Sent == ["OPEN 100"]),
    assertion(has(Out, "\nNo: the gripper is closed (0 units, 0.0 mm \c
                        between the jaws).\n")),
    assertion(has(Out, "\nThe gripper is fully open (100 units, 80.0 mm \c
                        between the jaws); it holds nothing.\n")),
    assertion(has(Out, "\nNo: the gripper is fully open (100 units, \c
                        80.0 mm between the jaws).\n")).

test(where_am_i_is_where_is_the_gripper) :-
    run([vision(none)], "where is the gripper?\nwhere am I?\n\c
                         where are you?\n", Out, Sent),
    assertion(Sent == []),
    answer_(Out, "where is the gripper?", A0),
    answer_(Out, "where am I?", A1),
    answer_(Out, "where are you?", A2),
    said_(A0, R),
    assertion(sub_string(R, 0, _, _, "The gripper is at :\nX = ")),
    assertion(said_(A1, R)),
    assertion(said_(A2, R)).

test(the_last_command) :-
    run([vision(none)], "what was the last command?\n\c
                         move the gripper up 1 inch.\n\c
                         what did you just do?\nwhat was the last command?\n\c
                         what was your previous command?\n", Out, _),
    assertion(has(Out, "what was the last command?\n    * Syntax : ok\n\c
                        Nothing has been done yet.\n")),
    answer_(Out, "what did you just do?", A),
    assertion(said_(A, "The last command was: move the gripper up 1 \c
                        inch.\nIt was done (Ok).")),
    answer_(Out, "what was your previous command?", A2),
    assertion(said_(A2, "The last command was: move the gripper up 1 \c
                         inch.\nIt was done (Ok).")).

% The newest command of the log, also one that failed, with how it
% ended.
test(the_last_command_that_failed) :-
    run([vision(none)], "release the nut.\nwhat did you just do?\n\c
                         move the gripper to the nowhere.\n\c
                         what was the last command?\n", Out, Sent),
    assertion(Sent == []),
    answer_(Out, "what did you just do?", A1),
    assertion(said_(A1, "The last command was: release the nut.\n\c
                         It failed: the gripper does not hold the nut")),
    answer_(Out, "what was the last command?", A2),
    assertion(said_(A2, "The last command was: move the gripper to the \c
                         nowhere.\nIt failed: Unknown word 'nowhere' at \c
                         column 24")).

% release (let go, drop) with nothing held: the gripper is opened, and
% that said; the same bytes as open the gripper.  A named part not held
% is still refused.
test(release_with_nothing_held_opens_the_gripper) :-
    run([vision(none)], "open the gripper.\n", _, Open),
    assertion(Open == ["OPEN 100"]),
    forall(member(L, ["release", "let go", "drop.", "release."]),
           ( format(string(Cmd), "~s\n", [L]),
             run([vision(none)], Cmd, Out, Sent),
             assertion(Sent == Open),
             assertion(has(Out, "    * the gripper holds nothing: opening \c
                                 it anyway\n")),
             assertion(has(Out, "\nOk\n")) )),
    run([vision(none)], "release the nut.\n", Out2, Sent2),
    assertion(Sent2 == []),
    assertion(has(Out2, "Error: the gripper does not hold the nut\n\c
                         Failed\n")).

% Holding a part that rests on something, release lets it go as
% before (no note).
test(release_when_holding_releases_the_part) :-
    run([vision(none)], "pick up the nut.\nmove the gripper down 50 mm.\n\c
                         release.\nwhat is the gripper holding?\n", Out, _),
    assertion(\+ has(Out, "the gripper holds nothing: opening it anyway")),
    assertion(has(Out, "\nThe gripper is holding nothing.\n")).

:- end_tests(repl_ask_cell).

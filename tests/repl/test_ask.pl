/*  Issue 13, sections 3 and 4, and issue 17, 3, through the session on
    the simulated cell: questions answered without a byte to the
    controller, typos offered and corrected, manner words as the
    controller's SPEED (and refused without it), the Failed line after
    a syntax error, and the log in the session's words.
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
:- use_module('../dialogues/same_bytes', [reset_line/1]).

% run(+CellOptions, +Script, -Out, -Sent): Script on the shared cell of
% CellOptions; Sent the lines the controller received meanwhile, but
% for the link's read-only probes (MANIP, STATUS).
run(Options, Script, Out, Sent) :-
    cell_script_sent(Options, Script, [], Out, _, Sent).

speeds(Sent, Speeds) :-
    include([L]>>sub_string(L, 0, _, _, "SPEED"), Sent, Speeds).

:- begin_tests(repl_ask, [cleanup(close_shared_cells)]).

% Questions: answered on the command channel, nothing sent.
test(questions_answered_nothing_sent) :-
    run([vision(none)],
        "where is the bolt1?\nwhere's the bolt1?\nwhat is on the pallet?\n\c
         what is the gripper holding?\nwhat do you hold?\n\c
         is the bolt1 on the pallet?\nhow many bolts are there?\n\c
         what can you do?\nhow do you insert?\nwhat does insert mean?\n\c
         why?\n", Out, Sent),
    assertion(Sent == []),
    assertion(\+ has(Out, "command_template")),
    assertion(\+ has(Out, "Failed")),
    assertion(has(Out, "> where is the bolt1?\n    * Imperative Command: \c
                        where is the bolt1?\n    * Syntax : ok\n\c
                        The bolt1 is at :\nX = 10.63in Y = 15.16in \c
                        Z = 0.59in\n")),
    assertion(has(Out, "> where's the bolt1?\n    * Imperative Command: \c
                        where's the bolt1?\n    * Syntax : ok\n\c
                        The bolt1 is at :\n")),
    assertion(has(Out, "\nOn the pallet: the bolt1 (at slot1), the bolt2 \c
                        (at slot2) and the nut (at slot3).\n")),
    assertion(has(Out, "\nThe gripper is holding nothing.\n> what do you \c
                        hold?")),
    assertion(has(Out, "\nYes: the bolt1 is on the slot1 of the pallet.\n")),
    assertion(has(Out, "\nThere are 2 bolts: bolt1 and bolt2.\n")),
    assertion(has(Out, "\nI can move, affix, unfix, find, assign, roll, \c
                        pitch, yaw, open and close (the primitives).\n")),
    assertion(has(Out, "\nI do not know how to insert yet: it is not a \c
                        task I have been taught.\nTo teach me, type it as \c
                        a command (for example: insert the nut onto the \c
                        plate.), answer y to enter teach mode, type the \c
                        steps and then end.\n")),
    assertion(has(Out, "\nNothing has failed.\n")).

% why: the reason of the newest failure, in its message's words.
test(why_gives_the_last_failure) :-
    run([vision(none)],
        "move the gripper to the nowhere.\nwhy did that fail?\nwhy?\n",
        Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "why did that fail?\n    * Syntax : ok\n\c
                        The last command failed:\n\c
                        Unknown word 'nowhere' at column 24\n> why?")),
    assertion(\+ has(Out, "Nothing has failed.")).

% The grammar has no question joined to a command; a parse service
% that gives one (templates written as terms) is refused, nothing sent.
user:ask_terms_parser(Text, C, Templates, C) :-
    term_string(Templates, Text),
    is_list(Templates).

test(question_joined_to_a_command_refused) :-
    run([parse(user:ask_terms_parser), vision(none)],
        "[question(why), com(v(open,[]),nil,f(gripper,[]),nil)].\n\c
         [question(why)].\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "Error: A question cannot be joined to a command: \c
                        ask it on its own line\nFailed\n")),
    assertion(has(Out, "\nNothing has failed.\n")).

% A question about a part the world model does not know consults the
% vision station as find does; the controller still gets nothing.
test(where_is_an_unknown_part_consults_vision) :-
    run([], "where is the disk?\n", Out, Sent),
    assertion(Sent == []),
    assertion(before(Out, "<capture image>", "The disk is at :\nX = ")),
    assertion(has(Out, "disk added to the world model")).

test(where_without_vision_says_it_is_unknown) :-
    run([vision(none)], "where is the disk?\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "No vision station is connected\n\c
                        Cannot find the disk in the world model\n")).

% Features by state: how many free slots, is slot4 free, is anything in
% X; answered from the world model, vision not asked (slot names
% features, not a part).
test(features_by_state_answered) :-
    run([], "how many free slots are on the pallet?\n\c
             how many empty holes does the plate have?\n\c
             is slot4 free?\nis slot1 free?\nis slot1 occupied?\n\c
             is anything in hole1 of the plate?\nis anything on slot1?\n",
        Out, Sent),
    assertion(Sent == []),
    assertion(\+ has(Out, "consulting Vision")),
    assertion(\+ has(Out, "<capture image>")),
    assertion(has(Out, "There are 2 free slots on the pallet: slot4 and \c
                        slot5.")),
    assertion(has(Out, "The plate has 3 empty holes: hole1, hole2 and \c
                        hole3.")),
    assertion(has(Out, "Yes: nothing stands on the slot4 of the pallet.")),
    assertion(has(Out, "No: the bolt1 stands on the slot1 of the pallet.")),
    assertion(has(Out, "Yes: the bolt1 stands on the slot1 of the pallet.")),
    assertion(has(Out, "Nothing is in the hole1 of the plate.")),
    assertion(has(Out, "On the slot1 of the pallet: the bolt1.")).

test(how_many_parts_do_you_know, [Sent == []]) :-
    run([vision(none)], "how many parts do you know?\n\c
                         how many bolts do you have?\n", Out, Sent),
    assertion(has(Out, "There are 6 parts: pallet, bolt1, bolt2, nut, \c
                        plate and t_section.")),
    assertion(has(Out, "There are 2 bolts: bolt1 and bolt2.")).

% Typos: offered, and on y the corrected sentence runs (the same bytes
% as the sentence typed right); on n the error and Failed.
test(typo_accepted_runs_the_corrected_sentence) :-
    run([vision(none)], "move the gripper up 1 inch.\n", _, Right),
    run([vision(none)], "move the griper up 1 inch.\ny\n", Out, Sent),
    assertion(has(Out, "Unknown word 'griper' at column 9: did you mean \c
                        'gripper'?(y/n)y\n")),
    assertion(has(Out, "Imperative Command: move the gripper up 1 inch.\n")),
    assertion(Right = [_]),
    assertion(Sent == Right),
    assertion(has(Out, "\nOk\n")).

test(typo_declined_is_the_error) :-
    run([vision(none)], "move the griper up 1 inch.\nn\nlog\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "did you mean 'gripper'?(y/n)n\n    * Error: Unknown \c
                        word 'griper' at column 9; did you mean 'gripper'?\n\c
                        Failed\n")),
    assertion(has(Out, "1: move the griper up 1 inch.\n")).

% mvoe is offered as move before it is offered as a new verb.
test(misspelt_verb_offered_as_the_verb_first) :-
    run([vision(none)], "mvoe the gripper up 1 inch.\nn\nn\n", Out, Sent),
    assertion(Sent == []),
    assertion(before(Out, "did you mean 'move'?(y/n)n",
                     "Unknown word 'mvoe' at column 0: teach it as a new \c
                      verb?(y/n)n")),
    run([vision(none)], "mvoe the gripper up 1 inch.\ny\n", Out2, Sent2),
    run([vision(none)], "move the gripper up 1 inch.\n", _, Right),
    assertion(\+ has(Out2, "teach it as a new verb")),
    assertion(Sent2 == Right).

% A suggestion with which the line does not parse is not offered:
% 'wave' is not offered as 'have'; it is offered as a new verb.
test(suggestion_that_does_not_parse_not_offered) :-
    run([vision(none)], "wave the gripper.\nn\n", Out, Sent),
    assertion(Sent == []),
    assertion(\+ has(Out, "did you mean 'have'?(y/n)")),
    assertion(has(Out, "Unknown word 'wave' at column 0: teach it as a new \c
                        verb?(y/n)n\n")).

% Manner: the SPEED of each word around the same motion bytes as the
% plain command, and back to 100 after.
test(manner_words_set_the_speed) :-
    run([vision(none)], "move the gripper up 1 inch.\n", _, [Move]),
    forall(member(W-P, [slowly-25, gently-15, carefully-40]),
           ( format(string(Cmd), "move the gripper up 1 inch ~w.\n", [W]),
             run([vision(none)], Cmd, Out, Sent),
             format(string(Sp), "SPEED ~d", [P]),
             assertion(Sent == [Sp, Move, "SPEED 100"]),
             format(string(Note), "~w: SPEED ~d (~d% of full speed)",
                    [W, P, P]),
             assertion(has(Out, Note))
           )),
    run([vision(none)], "slowly move the gripper up 1 inch.\n", _, Sent1),
    assertion(Sent1 == ["SPEED 25", Move, "SPEED 100"]).

test(quickly_is_full_speed_and_said) :-
    run([vision(none)], "move the gripper up 1 inch.\n", _, Right),
    run([vision(none)], "quickly move the gripper up 1 inch.\n", Out, Sent),
    assertion(Sent == Right),
    assertion(has(Out, "quickly: at full speed (SPEED 100)")).

test(gently_applies_to_the_gripper) :-
    run([vision(none)], "gently close the gripper.\nopen the gripper.\n",
        _, Sent),
    assertion(Sent == ["SPEED 15", "CLOSE 0", "SPEED 100", "OPEN 100"]).

test(at_percent_and_mm_per_second) :-
    run([vision(none)], "move the gripper up 1 inch.\n", _, [Move]),
    run([vision(none)], "move the gripper up 1 inch at 50 percent.\n",
        _, Sent1),
    assertion(Sent1 == ["SPEED 50", Move, "SPEED 100"]),
    run([vision(none)], "move the gripper up 1 inch at 20 mm/s.\n", Out2,
        Sent2),
    Sent2 = [Sp, Move, "SPEED 100"],
    assertion(( split_string(Sp, " ", "", ["SPEED", PS]),
                number_string(P, PS), P >= 1, P < 100 )),
    assertion(has(Out2, "at 20 mm/s: SPEED")).

test(speed_out_of_range_refused) :-
    run([vision(none)], "move the gripper up 1 inch at 500 percent.\n",
        Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "Error: 'at 500 percent': a speed is 1 to 100 \c
                        percent")),
    assertion(has(Out, "\nFailed\n")).

test(firmly_and_two_speeds_refused) :-
    run([vision(none)], "firmly close the gripper.\n\c
                         slowly move the gripper quickly up 1 inch.\n",
        Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "Error: 'firmly' has no meaning for this cell")),
    assertion(has(Out, "Error: One speed a command: 'quickly' and 'slowly' \c
                        say different speeds")).

% A controller without SPEED refuses every manner, naming the word, and
% sends nothing; the same command without it runs.
test(no_speed_controller_refuses_naming_the_word) :-
    Opts = [vision(none), sim([features([])])],
    forall(member(W, [slowly, gently, carefully, quickly]),
           ( format(string(Cmd), "move the gripper up 1 inch ~w.\n", [W]),
             run(Opts, Cmd, Out, Sent),
             assertion(Sent == []),
             format(string(E), "Error: '~w': the controller has no SPEED",
                    [W]),
             assertion(has(Out, E)),
             assertion(has(Out, "\nFailed\n"))
           )),
    run(Opts, "move the gripper up 1 inch at 50 percent.\n", Out1, Sent1),
    assertion(Sent1 == []),
    assertion(has(Out1, "Error: 'at 50 percent': the controller has no \c
                         SPEED")),
    run(Opts, "move the gripper up 1 inch.\n", _, Sent2),
    assertion(( Sent2 = [M], sub_string(M, 0, _, _, "MOVETO") )).

% Issue 17, 3: a syntax error ends with Failed; the log says what the
% session said, not terms.
test(syntax_error_prints_failed) :-
    run([vision(none)], "the the.\nmove the gripper to the nowhere.\n",
        Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "Error: Syntax error at column 0: no verb in \c
                        'the ...'")),
    assertion(has(Out, "a question with where, what, how, why or is\n\c
                        Failed\n> move")),
    assertion(has(Out, "Unknown word 'nowhere' at column 24\nFailed\n")).

test(log_in_the_sessions_words) :-
    run([vision(none)], "move the gripper to the nowhere.\n\c
                         open the gripper.\nlog\n", Out, _),
    assertion(has(Out, "1: move the gripper to the nowhere.\n    \c
                        Failed\n    Error: Unknown word 'nowhere' at \c
                        column 24\n")),
    assertion(has(Out, "2: open the gripper.\n")),
    assertion(has(Out, "\n    Ok\n")),
    assertion(\+ has(Out, "outcome")),
    assertion(\+ has(Out, "error(")).

% Questions that measure, compare, look below and above, ask about the
% reach, an ordinal beyond the count and how a command is done: each
% answered on the command channel, nothing sent to the controller, no
% Failed, no verb offered.
test(measuring_questions_answered_nothing_sent) :-
    run([vision(none)],
        "how tall is the nut?\nhow far is the nut from the plate?\n\c
         how far apart are the bolts?\n\c
         what is the distance between bolt1 and bolt2?\n\c
         which bolt is closer to the plate?\n\c
         which part is nearest the gripper?\nwhat is under the gripper?\n\c
         what is below the nut?\nwhat is above the plate?\n\c
         can you reach the plate?\ncan you reach the t_section?\n\c
         how far can you reach?\nwhat is your reach?\n\c
         where is the second nut?\nhow do you put a bolt in a hole?\n",
        Out, Sent),
    assertion(Sent == []),
    assertion(\+ has(Out, "Failed")),
    assertion(\+ has(Out, "Error")),
    assertion(\+ has(Out, "new verb")),
    assertion(has(Out, "\nThe nut is 0.31 in (8 mm) tall; its top is 0.91 \c
                        in (23 mm) above the table.\n")),
    assertion(has(Out, "\nThe nut and the plate are ")),
    assertion(has(Out, "\nThe bolt1 and the bolt2 are 2.76 in (70 mm) \c
                        apart")),
    assertion(count(Out, "The bolt1 and the bolt2 are 2.76 in", 2)),
    assertion(has(Out, "\nThe bolt2 is closer to the plate: ")),
    assertion(has(Out, "\nNothing is straight below the gripper but the \c
                        table, 25.59 in (650 mm) below.\n")),
    assertion(has(Out, "\nStraight below the nut: the pallet, touching, \c
                        then the table")),
    assertion(has(Out, "\nNothing is straight above the plate.\n")),
    assertion(has(Out, "\nYes: I can reach the top of the plate (the \c
                        plate's approach feature), ")),
    assertion(has(Out, "\nYes: I can reach the top of the t_section")),
    assertion(count(Out, "\nThe excalibur reaches at most 43.31 in (1100 \c
                          mm) from its shoulder", 2)),
    assertion(has(Out, "\nThere is only one nut, the nut: it is on the \c
                        slot3 of the pallet (no second nut).\nThe nut is \c
                        at :\n")),
    assertion(has(Out, "\nTo put a bolt into a hole (a standard task):\n  \c
                        open the gripper.\n")).

% 'can you VERB ...?' for a command verb is still the dry run, and
% 'can you reach' a question: neither sends anything.
test(can_you_a_command_stays_a_dry_run) :-
    run([vision(none)],
        "can you pick up the plate?\ncan you reach the plate?\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "\nNo: the plate is fixed to the table: it cannot \c
                        be picked up\n")),
    assertion(has(Out, "\nYes: I can reach the top of the plate")).

% how do you VERB? for a word the session does not know: answered with
% how to teach it, nothing offered; the word is not learnt (a command
% with it afterwards is the unknown word as before).
test(how_do_you_an_unknown_verb) :-
    run([vision(none)],
        "how do you stack?\nhow do you stack the nut on the plate?\n\c
         stack the nut on the plate.\n", Out, Sent),
    assertion(Sent == []),
    assertion(has(Out, "> how do you stack?\n    * Imperative Command: how \c
                        do you stack?\n    * Syntax : ok\nI do not know how \c
                        to stack yet: it is not a task I have been \c
                        taught.\nTo teach me, type it as a command (for \c
                        example: stack the nut onto the plate.), answer y \c
                        to enter teach mode, type the steps and then \c
                        end.\n")),
    assertion(has(Out, "(for example: stack the nut on the plate.)")),
    assertion(has(Out, "> stack the nut on the plate.\n    * Imperative \c
                        Command: stack the nut on the plate.\n    * Unknown \c
                        word 'stack' at column 0: teach it as a new \c
                        verb?(y/n)")).

% wheres (no apostrophe) is where is; a question about a part the world
% model does not know consults the vision station first.
test(wheres_and_a_comparison_consult_vision) :-
    run([], "wheres the disk\nwhich part is closest to the disk?\n", Out,
        Sent),
    assertion(Sent == []),
    assertion(before(Out, "<capture image>", "The disk is at :\nX = ")),
    assertion(has(Out, "disk added to the world model")),
    assertion(has(Out, " is nearest to the disk: ")),
    assertion(\+ has(Out, "Failed")).

% The typos of the operator corpus (tests/dialogues/operator_corpus.txt,
% lines 118-125), each word asked about and answered y: the bytes of
% the sentence typed right.
typo_fixed("mvoe the griper up 1 inch.\ny\ny", "move the gripper up 1 inch.").
typo_fixed("opne the gripper.\ny", "open the gripper.").
typo_fixed("clsoe the gripper\ny", "close the gripper").
typo_fixed("move teh gripper to the nut.\ny", "move the gripper to the nut.").
typo_fixed("pick up the nutt.\ny", "pick up the nut.").
typo_fixed("mvoe the gripper down 2 inchs.\ny", "move the gripper down 2 inches.").
typo_fixed("move the gripper to the top of the pallette.\ny",
           "move the gripper to the top of the pallet.").

test(corpus_typos_answered_y_send_the_right_bytes,
     [forall(typo_fixed(Typed, Right))]) :-
    typo_sent_(Right, A),
    typo_sent_(Typed, B),
    assertion(A \== []),
    assertion(A == B).

% What a script sends after the arm is put at the reset position, each
% in a session of its own.
typo_sent_(Script, Sent) :-
    reset_line(R),
    run([vision(none)], R, _, _),
    format(string(S), "~s~n", [Script]),
    run([vision(none)], S, _, Sent).

:- end_tests(repl_ask).

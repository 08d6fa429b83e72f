/*  The questions an operator types first at the cell (issue 13, 3): the
    parts and where each is, what the cameras see, the world listing,
    the gripper's opening, where am I, the last command.  Templates of
    several wordings each, and the answers from the demo cell's world
    model (prolog/language/answers.pl).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/language/answers').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics', [ht_xyzrpy/2, xyzrpy_ht/2]).
:- use_module('../../prolog/repl/parse_service').

:- begin_tests(language_answers_cell).

dict_(D) :-
    cell_load('prolog/cells/demo.pl', C),
    cell_dictionary(C, D).

world_(W) :-
    cell_load('prolog/cells/demo.pl', C),
    cell_world(C, W).

ts_(S, Ts) :-
    dict_(D),
    sentence_templates(S, Ts, [dictionary(D)]).

ask_(S, Facts, Lines) :-
    ts_(S, [question(Q)]),
    world_(W),
    question_answer(Q, [world(W)|Facts], Lines).

wordings_(Pairs) :-
    forall(member(S-Q, Pairs),
           ( ts_(S, Ts),
             assertion(Ts == [question(Q)]) )).

test(the_parts_in_several_wordings) :-
    All = list(f(part, [all])),
    wordings_([ "what parts are there?"-All,
                "which parts are there?"-All,
                "what objects are there?"-All,
                "what parts do you know?"-list(f(part, [])),
                "what parts do you have?"-list(f(part, [])),
                "list the parts."-All,
                "list all parts."-All,
                "show me the parts."-All,
                "display the objects."-All,
                "what is in the cell?"-list(f(part, [])),
                "what is in the world model?"-list(f(part, [])),
                "what parts are in the cell?"-All,
                "which parts are on the pallet?"-
                    list(f(part, [all, loc(on, pallet, [])])),
                "which bolts are on the pallet?"-
                    list(f(bolt, [all, loc(on, pallet, [])])),
                "what parts are on the table?"-
                    list(f(part, [all, loc(on, table, [])])),
                "show me the bolts on the pallet."-
                    list(f(bolt, [all, loc(on, pallet, [])])),
                "which nuts are there?"-list(f(nut, [all])),
                "what is there?"-list(f(part, [])),
                "what things are there?"-All,
                "list bolts."-list(f(bolt, [all]))
              ]).

test(seeing_in_several_wordings) :-
    wordings_([ "what do you see?"-seen,
                "what can you see?"-seen,
                "what does the camera see?"-seen,
                "what do the cameras see?"-seen,
                "what can the camera see?"-seen,
                "what parts can you see?"-seen,
                "what parts do you see?"-seen
              ]).

test(the_world_in_several_wordings) :-
    wordings_([ "show me the world."-world,
                "show the world"-world,
                "show the world model."-world,
                "display the cell."-world,
                "list the world."-world,
                "list the tasks."-abilities
              ]).

test(the_gripper_opening_in_several_wordings) :-
    wordings_([ "how wide is the gripper open?"-gripper_opening,
                "how far is the gripper open?"-gripper_opening,
                "how wide is the gripper?"-gripper_opening,
                "how open is the gripper?"-gripper_opening,
                "what is the gripper opening?"-gripper_opening,
                "what is the opening of the gripper?"-gripper_opening,
                "what is the width of the gripper?"-gripper_opening,
                "is the gripper open?"-
                    check([s(gripper, is, [adj1(open)])]),
                "is the gripper closed?"-
                    check([s(gripper, is, [adj1(closed)])]),
                "how wide is the gripper opened?"-gripper_opening,
                "what is the gripper's opening?"-gripper_opening
              ]).

test(where_am_i_and_the_last_command) :-
    G = where(f(gripper, [])),
    wordings_([ "where am I?"-G,
                "where are you?"-G,
                "where is the gripper?"-G,
                "where are you now?"-G,
                "what did you just do?"-last_command,
                "what did you do?"-last_command,
                "what was the last command?"-last_command,
                "what was your last command?"-last_command,
                "what was the previous command?"-last_command
              ]).

test(a_display_verb_with_a_command_is_still_a_question) :-
    ts_("show the world and open the gripper.", Ts),
    assertion(Ts == [question(world),
                     com(v(open, []), nil, f(gripper, []), nil)]).

test(not_a_question_of_the_cell,
     error(tskmstr(unsupported(question(why))), _)) :-
    ts_("why are you?", _).

% The answers, from the world model.
test(every_part_one_line_each_with_where) :-
    ask_("what parts are there?", [], Lines),
    assertion(Lines ==
              [ "The world model knows 6 parts:",
                "  bolt1 (a bolt), on the slot1 of the pallet, at \c
                 X = 10.63in Y = 15.16in Z = 0.59in",
                "  bolt2 (a bolt), on the slot2 of the pallet, at \c
                 X = 10.63in Y = 12.40in Z = 0.59in",
                "  nut (a nut), on the slot3 of the pallet, at \c
                 X = 13.78in Y = 15.16in Z = 0.59in",
                "  pallet (a pallet), on the table, at \c
                 X = 13.78in Y = 13.78in Z = 0.00in",
                "  plate (a plate), on the table, at \c
                 X = 17.72in Y = -11.81in Z = 0.00in",
                "  t_section (a t_section), on the table, at \c
                 X = 9.84in Y = -14.96in Z = 0.00in"
              ]).

test(parts_narrowed_by_place) :-
    ask_("which bolts are on the pallet?", [], L1),
    assertion(L1 = ["2 bolts are on the pallet:",
                    "  bolt1 (a bolt), on the slot1 of the pallet, at \c
                     X = 10.63in Y = 15.16in Z = 0.59in", _]),
    ask_("which parts are on the table?", [], L2),
    assertion(L2 = ["3 parts are on the table:", _, _, _]),
    ask_("what parts are on the plate?", [], L3),
    assertion(L3 == ["No part is on the plate."]),
    ask_("which disks are there?", [], L4),
    assertion(L4 == ["The world model has no disk."]).

test(a_held_part_is_listed_as_held) :-
    world_(W0),
    world_affix(W0, node(gripper, gripper), node(nut, nut), W),
    question_answer(list(f(nut, [all])), [world(W)], Lines),
    assertion(Lines = ["The world model knows 1 nut:",
                       "  nut (a nut), held by the gripper, at X = 13.78in \c
                        Y = 15.16in Z = 0.59in"]).

test(the_list_names_parts_for_vision) :-
    world_(W),
    question_unknown_parts(list(f(disk, [all])), W, U1),
    assertion(U1 == [disk]),
    question_unknown_parts(list(f(part, [all, loc(on, pallet, [])])), W,
                           U2),
    assertion(U2 == []).

test(the_gripper_opening_in_units_and_mm) :-
    ask_("how wide is the gripper open?", [gripper(100)], L1),
    assertion(L1 == ["The gripper is fully open (100 units, 80.0 mm \c
                      between the jaws); it holds nothing."]),
    ask_("what is the gripper opening?", [gripper(25)], L2),
    assertion(L2 == ["The gripper is open 25 units of 100 (20.0 mm \c
                      between the jaws); it holds nothing."]),
    ask_("how open is the gripper?", [], L3),
    assertion(L3 == ["The gripper's opening is not known yet; it holds \c
                      nothing."]).

test(the_gripper_empty_full_opened) :-
    ask_("is the gripper empty?", [], L1),
    assertion(L1 == ["Yes: the gripper holds nothing."]),
    ask_("is the gripper full?", [], L2),
    assertion(L2 == ["No: the gripper holds nothing."]),
    ask_("is the gripper opened?", [gripper(100)], L3),
    assertion(L3 == ["Yes: the gripper is fully open (100 units, 80.0 mm \c
                      between the jaws)."]),
    world_(W0),
    world_affix(W0, node(gripper, gripper), node(nut, nut), W),
    ts_("is the gripper empty?", [question(Q)]),
    question_answer(Q, [world(W)], L4),
    assertion(L4 == ["No: the gripper holds the nut."]).

test(the_robot_is_the_gripper) :-
    ask_("where is the robot?", [], L1),
    ask_("where is the gripper?", [], L2),
    assertion(L1 == L2),
    world_(W),
    question_unknown_parts(where(f(robot, [])), W, U),
    assertion(U == []).

test(what_the_cameras_saw) :-
    xyzrpy_ht(xyzrpy(254, 0, 0, 0, 0, 0), HT),
    Looked = [ camera(1, [saw(pallet, pallet, HT, known)]),
               camera(2, [saw(disk, disk, HT, added),
                          saw('UNKNOWN', none, cam(150.0, 80.0), unknown)]),
               camera(3, []) ],
    ask_("what do you see?", [seen(Looked)], Lines),
    assertion(Lines ==
              [ "Camera 1 sees a pallet at X = 10.00in Y = 0.00in \c
                 Z = 0.00in: the pallet, already in the world model.",
                "Camera 2 sees a disk at X = 10.00in Y = 0.00in \c
                 Z = 0.00in: added to the world model as the disk.",
                "Camera 2 sees an object it cannot name (UNKNOWN) at \c
                 150.0, 80.0 in its picture: not added.",
                "Camera 3 sees nothing." ]).

test(nothing_seen_without_a_station) :-
    ask_("what can you see?", [], Lines),
    assertion(Lines == ["No vision station is connected: I cannot see; \c
                         what parts are there? says what the world model \c
                         knows."]).

test(the_last_command_answered) :-
    ask_("what was the last command?", [last("open the gripper.")], L1),
    assertion(L1 == ["The last command was: open the gripper."]),
    ask_("what did you just do?", [], L2),
    assertion(L2 == ["Nothing has been done yet."]),
    ask_("what did you do?", [last("x."), last_outcome(ok)], L3),
    assertion(L3 == ["The last command was: x.", "It was done (Ok)."]),
    ask_("what did you do?", [last("x."), last_outcome(failed(cancelled))],
         L4),
    assertion(L4 == ["The last command was: x.",
                     "It was not done: it was cancelled."]),
    E = error(tskmstr(not_held(nut)), _),
    ask_("what did you do?", [last("x."), last_outcome(failed(E))], L5),
    assertion(L5 == ["The last command was: x.",
                     "It failed: the gripper does not hold the nut"]),
    ask_("what did you do?", [last("stack it."),
                              last_outcome(unknown_task(stack, _))], L6),
    assertion(L6 == ["The last command was: stack it.",
                     "It was not done: stack is a task I have not been \c
                      taught."]).

:- end_tests(language_answers_cell).

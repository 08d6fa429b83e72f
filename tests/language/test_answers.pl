/*  Answering questions from the world model (issue 13, section 3), on the
    demo cell: prolog/language/answers.pl.  The questions are parsed as
    the session parses them (the cell's dictionary).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/language/answers').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics', [ht_xyzrpy/2]).
:- use_module('../../prolog/repl/parse_service').
:- use_module('../../prolog/tasks/task_library').

:- begin_tests(language_answers).

world_(W) :-
    cell_load('prolog/cells/demo.pl', C),
    cell_world(C, W).

ask_(S, Facts, Lines) :-
    cell_load('prolog/cells/demo.pl', C),
    cell_dictionary(C, D),
    sentence_templates(S, [question(Q)], [dictionary(D)]),
    world_(W),
    question_answer(Q, [world(W)|Facts], Lines).

% The three lines of the find report (figure 5.10) for Node.
report_(Words, Node, [L1, L2, L3]) :-
    world_(W),
    world_location(W, Node, HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, R, P, Yw)),
    maplist([Mm, In]>>(In is Mm / 25.4), [X, Y, Z], [Xi, Yi, Zi]),
    maplist([V, C]>>( abs(V) < 0.005 -> C = 0.0 ; C = V ),
            [Xi, Yi, Zi, R, P, Yw], [Xc, Yc, Zc, Rc, Pc, Wc]),
    format(string(L1), "~s is at :", [Words]),
    format(string(L2), "X = ~2fin Y = ~2fin Z = ~2fin", [Xc, Yc, Zc]),
    format(string(L3), "Roll = ~2f\u00B0 Pitch = ~2f\u00B0 Yaw = ~2f\u00B0",
           [Rc, Pc, Wc]).

test(where_is_the_find_report, Lines == Want) :-
    ask_("where is the nut?", [], Lines),
    report_("The nut", node(nut, nut), Want).

test(wheres_and_a_feature_by_ordinal, Lines == Want) :-
    ask_("where's the second hole of the plate?", [], Lines),
    report_("The hole2 of the plate", node(hole2, plate), Want).

test(where_are_the_bolts_reports_each, Lines == Want) :-
    ask_("where are the bolts?", [], Lines),
    report_("The bolt1", node(bolt1, bolt1), W1),
    report_("The bolt2", node(bolt2, bolt2), W2),
    append(W1, W2, Want).

test(where_is_an_unknown_part, Lines == ["Cannot find the disk in the \c
                                          world model"]) :-
    ask_("where is the disk?", [], Lines).

test(unknown_parts_are_named_for_vision, [U1, U2] == [[disk], []]) :-
    world_(W),
    question_unknown_parts(where(f(disk, [])), W, U1),
    question_unknown_parts(where(f(nut, [])), W, U2).

test(what_is_on, Lines == ["On the pallet: the bolt1 (at slot1), the bolt2 \c
                            (at slot2) and the nut (at slot3)."]) :-
    ask_("what is on the pallet?", [], Lines).

test(what_is_in_a_feature,
     Lines == ["In the slot3 of the pallet: the nut."]) :-
    ask_("what is in slot3 of the pallet?", [], Lines).

test(what_is_on_the_table,
     Lines == ["On the table: the pallet, the plate and the t_section."]) :-
    ask_("what is on the table?", [], Lines).

test(nothing_on, Lines == ["Nothing is on the plate."]) :-
    ask_("what is on the plate?", [], Lines).

test(what_a_part_is_on,
     Lines == ["The bolt1 is on the slot1 of the pallet."]) :-
    ask_("what is bolt1 on?", [], Lines).

test(what_the_plate_sits_on, Lines == ["The plate is at the table."]) :-
    ask_("what is the plate sitting on?", [], Lines).

test(what_a_held_part_is_on, Lines == ["The nut is held by the gripper."]) :-
    world_(W0),
    world_affix(W0, node(gripper, gripper), node(nut, nut), W),
    question_answer(support(f(nut, []), on), [world(W)], Lines).

test(what_a_feature_is_on,
     Lines == ["The top of the nut is a feature of the nut: it rests \c
                where the nut does."]) :-
    ask_("what is the top of the nut on?", [], Lines).

test(holding_nothing, Lines == ["The gripper is holding nothing."]) :-
    ask_("what is the gripper holding?", [], Lines).

test(holding_a_part, Lines == ["The gripper is holding nut."]) :-
    world_(W0),
    world_affix(W0, node(gripper, gripper), node(nut, nut), W),
    question_answer(holding(f(gripper, [])), [world(W)], Lines).

test(is_on_yes_with_the_relation,
     Lines == ["Yes: the nut is on the slot3 of the pallet."]) :-
    ask_("is the nut on the pallet?", [], Lines).

test(is_on_no_with_the_relation,
     Lines == ["No: the bolt1 is on the slot1 of the pallet."]) :-
    ask_("is bolt1 on the plate?", [], Lines).

test(is_not_on, Lines == ["No: the nut is on the slot3 of the pallet."]) :-
    ask_("is the nut not on the pallet?", [], Lines).

test(both_bolts, Lines == ["Yes: the bolt1 is on the slot1 of the pallet.",
                           "Yes: the bolt2 is on the slot2 of the pallet."]) :-
    ask_("are both bolts on the pallet?", [], Lines).

test(gripper_open_from_the_facts) :-
    ask_("is the gripper open?", [gripper(40)], L1),
    assertion(L1 == ["Yes: the gripper is open 40 units of 100 (32.0 mm \c
                      between the jaws)."]),
    ask_("is the gripper open?", [gripper(0)], L2),
    assertion(L2 == ["No: the gripper is closed (0 units, 0.0 mm between \c
                      the jaws)."]),
    ask_("is the gripper closed?", [gripper(100)], L4),
    assertion(L4 == ["No: the gripper is fully open (100 units, 80.0 mm \c
                      between the jaws)."]),
    ask_("is the gripper open?", [], L3),
    assertion(L3 == ["I do not know: the gripper's opening is not known \c
                      yet."]).

test(fixed_part, Lines == ["Yes: the plate is fixed to the table."]) :-
    ask_("is the plate fixed?", [], Lines).

test(how_many) :-
    ask_("how many bolts are there?", [], L1),
    assertion(L1 == ["There are 2 bolts: bolt1 and bolt2."]),
    ask_("how many holes does the plate have?", [], L2),
    assertion(L2 == ["The plate has 3 holes: hole1, hole2 and hole3."]),
    ask_("how many bolts are on the pallet?", [], L3),
    assertion(L3 == ["There are 2 bolts on the pallet: bolt1 and bolt2."]),
    ask_("how many nuts are on the plate?", [], L4),
    assertion(L4 == ["There are no nuts on the plate."]).

test(abilities_without_and_with_taught_tasks) :-
    ask_("what can you do?", [], L1),
    assertion(L1 == ["I can move, affix, unfix, find, assign, roll, pitch, \c
                      yaw, open and close (the primitives).",
                     "No task has been taught yet: a command I do not know \c
                      opens teach mode."]),
    lib_(Lib),
    ask_("what can you do?", [library(Lib)], [_, L2]),
    assertion(L2 == "Taught: grasp.").

lib_(Lib) :-
    task_library_empty(L0),
    Head = com(v(grasp, []), nil, f(X, []), nil),
    Body = [com(v(open, []), nil, f(gripper, []), nil),
            com(v(move, []), nil, f(gripper, []),
                tskpln(nil, nil, [gl(to, X, [])])),
            com(v(close, []), nil, f(gripper, []), nil)],
    task_library_add(task(Head, Body, ['Part' = X]), L0, Lib).

test(how_do_you_explains_the_taught_clauses,
     Lines == ["To grasp the PART:", "  open the gripper.",
               "  move the gripper to the PART.", "  close the gripper."]) :-
    lib_(Lib),
    ask_("how do you grasp?", [library(Lib)], Lines).

test(what_does_mean_is_the_same) :-
    lib_(Lib),
    ask_("what does grasp mean?", [library(Lib)], L1),
    ask_("how do you grasp?", [library(Lib)], L2),
    assertion(L1 == L2).

test(explain_a_primitive_and_an_unknown_verb) :-
    ask_("what does move mean?", [], L1),
    assertion(L1 == ["'move' is a primitive: I do it myself, no task \c
                      explains it."]),
    ask_("how do you insert?", [], L2),
    assertion(L2 == ["I do not know how to insert yet: it is not a task \c
                      I have been taught.",
                     "To teach me, type it as a command (for example: \c
                      insert the nut onto the plate.), answer y to enter \c
                      teach mode, type the steps and then end."]).

test(why_gives_the_reason_of_the_last_failure) :-
    ask_("why?", [], L1),
    assertion(L1 == ["Nothing has failed."]),
    E = error(tskmstr(unresolved_pronoun(it)), _),
    ask_("why did that fail?", [failure(E)], L2),
    assertion(L2 == ["The last command failed:",
                     "'it' does not refer to anything: name the object \c
                      first"]).

test(parts_features_describe) :-
    ask_("what parts do you know?", [], L1),
    ask_("what parts are there?", [], L1),
    assertion(L1 = ["The world model knows 6 parts:",
                    "  bolt1 (a bolt), on the slot1 of the pallet, at \c
                     X = 10.63in Y = 15.16in Z = 0.59in"|_]),
    assertion(length(L1, 7)),
    ask_("what features does the plate have?", [], L2),
    assertion(L2 == ["The plate has the features top, hole1, hole2 and \c
                      hole3."]),
    ask_("what is the nut?", [], L3),
    assertion(L3 == ["The nut is a nut, on the slot3 of the pallet."]).

test(last_command) :-
    ask_("what did you do?", [], L1),
    assertion(L1 == ["Nothing has been done yet."]),
    ask_("what did you do?", [last("open the gripper.")], L2),
    assertion(L2 == ["The last command was: open the gripper."]).

test(relative_places_are_refused_clearly,
     Lines == ["I can say what is on, in, at, below or above a part or a \c
                feature, not what is behind it."]) :-
    ask_("what is behind the plate?", [], Lines).

test(world_is_required, error(existence_error(option, world(_), []), _)) :-
    question_answer(why, [], _).

test(not_a_question, error(domain_error(tskmstr_question, hello), _)) :-
    world_(W),
    question_answer(hello, [world(W)], _).

test(template_english) :-
    template_english(com(v(move, [up]), f(disk, []), f(inches, [adj2(10)]),
                         nil), T1),
    assertion(T1 == "move up the disk 10 inches"),
    template_english(com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl(rel(above, dist(2, inches)),
                                              head, [loc(of, bolt1, [])])])),
                     T2),
    assertion(T2 == "move the gripper 2 inches above the head of the bolt1").

test(world_model_units_and_all_parts) :-
    ask_("is the disk in the world model?", [], L1),
    assertion(L1 == ["No: the disk is not in the world model yet."]),
    ask_("is the nut in the world model?", [], L2),
    assertion(L2 == ["Yes: the world model has the nut."]),
    ask_("how many parts are in the cell?", [], L3),
    assertion(L3 == ["There are 6 parts: pallet, bolt1, bolt2, nut, plate \c
                      and t_section."]),
    ask_("what units do you use?", [], [L4|_]),
    assertion(sub_string(L4, 0, _, _, "Lengths in mm")),
    world_(W),
    question_unknown_parts(how_many(f(part, [all])), W, U),
    assertion(U == []).

:- end_tests(language_answers).

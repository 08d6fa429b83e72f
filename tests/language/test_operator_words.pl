/*  Issue 13, sections 2 and 4: the everyday forms operators type, at the
    template level and end to end on the simulated cell.  Polite lead-ins
    (I'd like you to), never mind, a numbered feature after a possessive
    (the plate's hole 1), by its F, off Y and lift/remove X from Y, upright,
    between X and Y, through X, the gripper opening in mm, relative
    positions beside a large part, and a gripper frame brought `to` a frame
    whose z axis points up.  Byte equality with a canonical wording where
    one exists (same_bytes.pl); every refusal with nothing sent.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/tasks/primitive_forms').
:- use_module('../../prolog/language/templates_tool', [message_text/2]).
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/repl/parse_service').
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/same_bytes').

% ----------------------------------------------------------------------
% Template level

:- begin_tests(operator_words_templates).

dict_(D) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D).

ts_(S, Ts) :-
    dict_(D),
    sentence_templates(S, Ts, [dictionary(D)]).

same_templates_(Canonical, Operator) :-
    ts_(Canonical, A),
    ts_(Operator, B),
    assertion(A == B).

message_to_codes_(E, S) :-
    message_text(E, S).

test(polite_lead_ins) :-
    forall(member(T, ["I'd like you to open the gripper.",
                      "I would like you to open the gripper.",
                      "i want you to open the gripper",
                      "I need you to open the gripper.",
                      "could you please open the gripper?",
                      "please could you open the gripper?",
                      "I'd like you to please open the gripper."]),
           same_templates_("open the gripper.", T)).

test(polite_lead_in_after_then) :-
    same_templates_("open the gripper and then close the gripper.",
                    "open the gripper, then I want you to close the gripper.").

test(i_alone_is_not_dropped, error(syntax_error(_), _)) :-
    ts_("I open the gripper.", _).

test(possessive_numbered_feature) :-
    same_templates_("put bolt1 into hole1 of the plate.",
                    "put bolt1 into the plate's hole 1."),
    same_templates_("put bolt1 into hole1 of the plate.",
                    "put bolt1 into the plate's hole number 1."),
    same_templates_("put bolt1 into hole1 of the plate.",
                    "put bolt1 into hole number 1 of the plate."),
    same_templates_("find the plate and move the gripper to hole3 of it.",
                    "find the plate and move the gripper to its hole 3.").

test(bare_number_still_asks_the_unit) :-
    catch(ts_("move the gripper up 10.", _), E, true),
    assertion(nonvar(E)),
    message_to_codes_(E, S),
    assertion(sub_string(S, _, _, _, "10 what? mm, cm or inches")).

test(by_its_feature) :-
    same_templates_("pick up the grasp_point of the disk.",
                    "pick up the disk by its grasp point."),
    same_templates_("pick up the grasp_point of the disk.",
                    "pick up the disk by the grasp_point."),
    same_templates_("pick the grasp_point of the disk up.",
                    "pick the disk up by its grasp point."),
    same_templates_("grasp the grasp_point of the disk.",
                    "grasp the disk by its grasp point"),
    same_templates_("pick up the top of the blue box.",
                    "pick up the blue box by its top.").

test(by_without_article_stays_an_error,
     error(syntax_error(unexpected(by, 15, _)), _)) :-
    parse_command("grasp the disk by hand.", _, []).

test(off_is_a_source) :-
    same_templates_("lift the t_section from the table.",
                    "lift the t_section off the table"),
    same_templates_("take bolt1 from the pallet.",
                    "take bolt1 off the pallet."),
    % off before a measure or at the end stays the adverb
    ts_("move the gripper off.", Ts),
    assertion(Ts = [com(v(move, [off]), _, _, _)]).

test(upright_is_an_adverb) :-
    ts_("place bolt1 upright in slot 5.", Ts),
    assertion(Ts = [com(v(place, [upright]), nil, f(bolt1, _), _)]).

test(between_two_goals) :-
    ts_("move the gripper between the plate and the pallet.", Ts),
    assertion(Ts == [com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil,
                                [gl(rel(between, clearance), plate, []),
                                 gl(rel(between, clearance), pallet, [])]))]),
    % and a command after it stays a command of its own
    ts_("move the gripper between bolt1 and the nut and open the \c
         gripper.", Ts2),
    assertion(length(Ts2, 2)).

test(between_action) :-
    ts_("move the gripper between the plate and the pallet.", [T]),
    primitive_action(T, A),
    assertion(A == move_between(f(gripper, []), f(plate, []),
                                f(pallet, []), 50)).

test(through_refused_naming_the_frame,
     error(tskmstr(path_through('the pallet')), _)) :-
    ts_("move the gripper through the pallet.", [T]),
    primitive_action(T, _).

test(gripper_opening_in_mm) :-
    ts_("open the gripper 30 mm.", [T1]),
    primitive_action(T1, A1),
    assertion(A1 == gripper(open, width(30))),
    ts_("close the gripper 1 inch.", [T2]),
    primitive_action(T2, A2),
    assertion(A2 == gripper(close, width(25.4))).

test(gripper_opening_not_an_angle,
     error(tskmstr(bad_quantity(gripper_units(30, degree))), _)) :-
    ts_("open the gripper 30 degrees.", [T]),
    primitive_action(T, _).


% Issue 13, the third corpus: coordinates in words, on top of, chat
% spellings, a bare number for the gripper.

test(coordinates_in_words) :-
    forall(member(T, ["move the gripper to x 400 y -100 z 150 mm",
                      "move the gripper to x 400, y -100, z 150 mm.",
                      "move the gripper to x 400, y -100 and z 150 mm",
                      "move gripper to 400, -100, 150 mm",
                      "move the gripper to 400 -100 150 mm",
                      "move the gripper to position 400 -100 150 mm",
                      "move the gripper to xyz(400, -100, 150) mm",
                      "please move the gripper to (400,-100,150) mm"]),
           same_templates_("move the gripper to (400, -100, 150) mm.", T)),
    ts_("move the gripper to (400, -100, 150) mm.", Ts),
    assertion(Ts == [com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil,
                                [gl(to, mm, [dim3(400, -100, 150)])]))]).

test(coordinates_other_units) :-
    ts_("move the gripper to x 40 y 0 z 15 cm", Ts1),
    assertion(Ts1 = [com(_, _, _, tskpln(nil, nil,
                                         [gl(to, cm, [dim3(40, 0, 15)])]))]),
    ts_("move the gripper to x 0.5 y 0 z 0.25 m", Ts2),
    assertion(Ts2 = [com(_, _, _,
                         tskpln(nil, nil,
                                [gl(to, mm, [dim3(500.0, 0, 250.0)])]))]).

test(coordinates_without_unit,
     error(syntax_error(position_unit([500, 0, 300], 20)), _)) :-
    ts_("move the gripper to x 500 y 0 z 300", _).

test(coordinates_without_unit_message) :-
    forall(member(T, ["move the gripper to 400, 0, 150",
                      "move the gripper to position 400 0 150",
                      "move the gripper to 400 0 150"]),
           ( catch(ts_(T, _), E, true),
             assertion(E = error(syntax_error(position_unit([400, 0, 150],
                                                            _)), _)) )),
    catch(ts_("move the gripper to x 500 y 0 z 300", _), E, true),
    message_text(E, M),
    assertion(M == "At column 20: (500, 0, 300) in what unit? Say mm, cm \c
                    or inches after the numbers: x 400 y 0 z 300 mm, or \c
                    (400, 0, 300) mm").

test(coordinate_word_alone) :-
    catch(ts_("y", _), E1, true),
    assertion(E1 = error(syntax_error(coordinate_word(y, 0)), _)),
    catch(ts_("move the gripper to x 500 y", _), E2, true),
    assertion(E2 = error(syntax_error(coordinate_word(x, 20)), _)),
    message_text(E1, M),
    assertion(M == "At column 0: 'y' is a word of coordinates, as in move \c
                    the gripper to x 400 y 0 z 300 mm; it cannot stand \c
                    here").

test(bracketed_vector_keeps_inches) :-
    ts_("move the gripper to (20, 0, 12).", Ts),
    assertion(Ts == [com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl1(to, dim3(20, 0, 12))]))]),
    Ts = [T],
    primitive_action(T, A),
    assertion(A = move_pose(f(gripper, []),
                            xyzrpy(508.0, 0.0, _, 0, 180, 0), keep)),
    A = move_pose(_, xyzrpy(_, _, Z, _, _, _), _),
    assertion(abs(Z - 304.8) < 1.0e-9).

test(coordinates_action_points_down) :-
    ts_("move the gripper to x 500 y 0 z 300 mm", [T]),
    primitive_action(T, A),
    assertion(A == move_pose(f(gripper, []), xyzrpy(500, 0, 300, 0, 180, 0),
                             keep)).

test(table_at_coordinates) :-
    ts_("put the t_section on the table at x 600 y 100 mm", Ts),
    assertion(Ts == [com(v(put, []), nil,
                         f(t_section, [loc(on, table,
                                           [loc(at, mm, [dim2(600, 100)])])]),
                         nil)]).

test(reach_a_position) :-
    ts_("can you reach x 3000 y 0 z 100 mm?", Ts),
    assertion(Ts == [question(reach(f(mm, [dim3(3000, 0, 100)])))]).

test(numbers_elsewhere_unchanged) :-
    same_templates_("move the gripper to 10 mm above hole2.",
                    "move the gripper to 10 mm above hole2."),
    ts_("open and close the gripper 10 units and 20 units.", Ts),
    assertion(length(Ts, 4)).

test(gripper_bare_number_is_units) :-
    same_templates_("close the gripper 5 units.", "close gripper by 5"),
    same_templates_("open the gripper 30 units.", "open the gripper 30"),
    same_templates_("open the gripper 30 units.", "open the hand 30"),
    same_templates_("open and close the gripper 5 units.",
                    "open and close the gripper 5"),
    same_templates_("open the gripper 10 units and then close it 10 units.",
                    "open the gripper 10 units and then close it 10").

test(distance_bare_number_still_asks,
     error(syntax_error(missing_unit(30, 20, distance)), _)) :-
    ts_("move the gripper up 30", _).

test(bare_number_without_the_gripper_unchanged,
     error(tskmstr(unattached(adj2(5))), _)) :-
    ts_("close 5.", _).

test(chat_spellings) :-
    same_templates_("put bolt2 into slot3.", "can u put bolt2 into slot3"),
    same_templates_("open the gripper.", "pls open the gripper"),
    same_templates_("open the gripper.", "open the gripper plz"),
    same_templates_("open the gripper.", "open the gripper thx"),
    same_templates_("open the gripper.", "could u open the gripper?").

test(on_top_of_is_onto) :-
    same_templates_("put the nut onto bolt2.", "put the nut on top of bolt2"),
    same_templates_("move the gripper onto the nut.",
                    "move the gripper on top of the nut"),
    same_templates_("is the nut on bolt2?", "is the nut on top of bolt2?"),
    same_templates_("what is on the pallet?",
                    "what is on top of the pallet?"),
    same_templates_("if the nut is on bolt1, put the nut onto bolt2.",
                    "if the nut is on top of bolt1, put the nut on top of \c
                     bolt2.").

test(the_top_of_still_names_the_feature) :-
    ts_("put the nut on the top of bolt2", Ts),
    assertion(Ts == [com(v(put, []), nil,
                         f(nut, [loc(on, top, [loc(of, bolt2, [])])]), nil)]).

:- end_tests(operator_words_templates).

% ----------------------------------------------------------------------
% End to end on the simulated cell

:- begin_tests(operator_words_cell, [cleanup(close_shared_cells)]).

% out_(+Options, +Script, -Out): a session's output (Options of
% shared_cell/2: [vision(none)], or [] for the vision station).
out_(Options, Script, Out) :-
    shared_cell(Options, Cell),
    script_session(Cell, Script, Out, _).

has_(Out, S) :-
    sub_string(Out, _, _, _, S).

% The device lines of the last command of Script.
last_sent_(Options, Script, IO) :-
    out_(Options, Script, Out),
    split_string(Out, "\n", "", Lines),
    script_commands(Lines, Cmds),
    last(Cmds, _-IO).

% fresh_same_bytes_(+Options, +Canonical, +Operator): each in a session
% of its own from the cell's first state (a pick or a put changes the
% world), both send the same device lines, and some.
fresh_same_bytes_(Options, Canonical, Operator) :-
    sent_(Options, Canonical, A),
    sent_(Options, Operator, B),
    assertion(A \== []),
    assertion(A == B).

sent_(Options, Line, IO) :-
    string_concat(Line, "\n", Script),
    out_(Options, Script, Out),
    split_string(Out, "\n", "", Lines),
    script_commands(Lines, Cmds),
    pairs_values(Cmds, IOs),
    append(IOs, IO).

% Nothing reached the controller after the line Line.
nothing_sent_after_(Out, Line) :-
    once(sub_string(Out, B, _, _, Line)),
    sub_string(Out, B, _, 0, After),
    assertion(\+ has_(After, "MOVE")),
    assertion(\+ has_(After, "OPEN ")),
    assertion(\+ has_(After, "CLOSE ")).

test(polite_same_bytes) :-
    same_bytes("open the gripper.", "I'd like you to open the gripper."),
    same_bytes("close the gripper.", "I want you to close the gripper."),
    same_bytes("move the gripper up 1 inch.",
               "I need you to move the gripper up 1 inch.").

test(never_mind_at_the_prompt) :-
    out_([vision(none)], "never mind.\n", Out),
    assertion(has_(Out, "there is no question or explanation to cancel")),
    assertion(\+ has_(Out, "Unknown word")).

test(never_mind_at_a_question) :-
    out_([vision(none)], "grasp the nut.\nnever mind\nopen the gripper.\n",
         Out),
    assertion(has_(Out, "cancel: the question is abandoned")),
    assertion(\+ has_(Out, "Unknown word")),
    assertion(has_(Out, "OPEN 100")).

test(never_mind_in_teach_mode) :-
    out_([vision(none)], "grasp the nut.\ny\nopen the gripper.\nnever mind\n",
         Out),
    assertion(has_(Out, "teaching abandoned: nothing was added")),
    assertion(\+ has_(Out, "Unknown word 'never'")).

test(possessive_numbered_feature_same_bytes) :-
    fresh_same_bytes_([vision(none)], "put bolt1 into hole1 of the plate.",
                      "Could you put bolt1 in the plate's hole 1?").

test(by_its_grasp_point_same_bytes) :-
    fresh_same_bytes_([vision(none)],
                      "pick up the grasp_point of the t_section.",
                      "pick up the t_section by its grasp point.").

test(by_its_grasp_point_holds_the_part) :-
    out_([vision(none)], "pick up the t_section by its grasp point.\n\c
                          put it down.\n", Out),
    assertion(has_(Out, "the gripper affixed to the t_section")),
    assertion(has_(Out, "the gripper unfixed from the t_section")),
    assertion(\+ has_(Out, "Failed")).

test(lift_off_the_table_same_bytes) :-
    fresh_same_bytes_([vision(none)], "pick up the t_section.",
                      "lift the t_section off the table"),
    fresh_same_bytes_([vision(none)], "pick up bolt1.",
                      "take bolt1 off the pallet."),
    fresh_same_bytes_([vision(none)], "pick up bolt1.",
                      "remove bolt1 from slot1 of the pallet.").

test(source_not_where_the_part_is) :-
    out_([vision(none)], "take bolt1 off the plate.\n\c
                          remove bolt1 from slot2 of the pallet.\n\c
                          lift the t_section from the pallet.\n", Out),
    assertion(has_(Out, "the bolt1 is not on the plate: it is on slot1 of \c
                         the pallet")),
    assertion(has_(Out, "the bolt1 is not on the slot2: it is on slot1 of \c
                         the pallet")),
    assertion(has_(Out, "the t_section is not on the pallet: it is on the \c
                         table")),
    nothing_sent_after_(Out, "> take bolt1 off the plate.").

test(source_feature_named_alone) :-
    fresh_same_bytes_([vision(none)], "pick bolt1 up.",
                      "pick bolt1 up from slot 1"),
    out_([vision(none)], "pick bolt1 up from slot 2\n", Out),
    assertion(has_(Out, "the bolt1 is not on the slot2")).

test(remove_alone_is_still_a_task_to_teach) :-
    out_([vision(none)], "remove the nut.\n", Out),
    assertion(has_(Out, "Unknown Task: remove")),
    nothing_sent_after_(Out, "> remove the nut.").

test(upright_same_bytes) :-
    fresh_same_bytes_([vision(none)], "put bolt1 into slot5 of the pallet.",
                      "place bolt1 upright in slot 5").

test(upright_note_once) :-
    out_([vision(none)], "place bolt1 upright in slot 5\n", Out),
    findall(x, sub_string(Out, _, _, _, "upright: the bolt1 always stands"),
            Xs),
    assertion(Xs == [x]),
    assertion(\+ has_(Out, "did you mean")).

test(upright_refused_on_a_motion) :-
    out_([vision(none)], "move the gripper upright to the nut.\n", Out),
    assertion(has_(Out, "'upright' is said of a part placed or picked up")),
    nothing_sent_after_(Out, "> move the gripper upright").

test(between_the_midpoint) :-
    out_([vision(none)], "move the gripper between the plate and the \c
                          pallet.\n", Out),
    % plate (450, -300, 0), pallet (350, 350, 0): 50 mm above the higher
    assertion(has_(Out, "xyzrpy(400.0,25.0,50.0,")),
    assertion(has_(Out, "MOVETO")).

test(through_a_feature_names_its_part) :-
    out_([vision(none)], "move the gripper through hole2 of the plate.\n",
         Out),
    assertion(has_(Out, "Cannot move through hole2 of the plate")),
    nothing_sent_after_(Out, "> move the gripper through").

test(put_between_refused) :-
    out_([vision(none)], "put the nut between the plate and the pallet.\n",
         Out),
    assertion(has_(Out, "between two frames is a point above them")),
    assertion(\+ has_(Out, "Unknown Task")),
    nothing_sent_after_(Out, "> put the nut between").

test(through_refused_nothing_sent) :-
    out_([vision(none)], "move the gripper through the pallet.\n", Out),
    assertion(has_(Out, "Cannot move through the pallet: what moves would \c
                         collide with it")),
    assertion(\+ has_(Out, "Teach mode")),
    nothing_sent_after_(Out, "> move the gripper through").

test(gripper_mm_same_bytes) :-
    % 30 mm of 0..80 mm is 37.5 of 0..100 units: 38
    same_bytes("open the gripper 38 units.", "open the gripper 30 mm."),
    same_bytes("close the gripper 25 units.", "close the gripper 2 cm.").

test(gripper_mm_note) :-
    out_([vision(none)], "open the gripper 30 mm.\n", Out),
    assertion(has_(Out, "a finger gap of 30 mm: 38 gripper units (30.4 mm)")).

test(gripper_mm_out_of_range) :-
    out_([vision(none)], "open the gripper 90 mm.\n", Out),
    assertion(has_(Out, "The gripper's fingers open from 0 to 80 mm apart: \c
                         90 mm is out of range")),
    nothing_sent_after_(Out, "> open the gripper 90 mm.").

% Small parts keep the frame translated by the distance (the bytes of
% before): the nut's frame (350, 385, 15) 50 mm (the clearance) and 1
% inch to the left.
test(left_of_a_small_part_unchanged) :-
    out_([vision(none)], "move the gripper to the left of the nut.\n", O1),
    assertion(has_(O1, "xyzrpy(350.0,435.0,15.0,")),
    assertion(has_(O1, "MOVETO 5118 -5914 -9838 0 -2248 -12882 0")),
    out_([vision(none)], "move the gripper 1 inch to the left of the \c
                          nut.\n", O2),
    assertion(has_(O2, "xyzrpy(350.0,410.4,15.0,")).

% The plate (450, -300; 160 by 100 mm): its frame + 50 mm would be in it;
% the gripper's box (15 mm across y, 50 along x) goes the distance beyond
% the plate's edge.
test(beside_a_large_part_outside_it) :-
    forall(member(S-P, ["move the gripper to the left of the plate."
                        - "xyzrpy(450.0,-185.0,0.0,",
                        "move the gripper left of the plate."
                        - "xyzrpy(450.0,-185.0,0.0,",
                        "move the gripper right of the plate."
                        - "xyzrpy(450.0,-415.0,0.0,",
                        "move the gripper in front of the plate."
                        - "xyzrpy(270.0,-300.0,0.0,",
                        "move the gripper behind the plate."
                        - "xyzrpy(630.0,-300.0,0.0,",
                        "move the gripper 2 inches to the left of the plate."
                        - "xyzrpy(450.0,-184.2,0.0,",
                        % beside: towards the gripper (at x 450, y 0: +y)
                        "move the gripper 2 inches beside the plate."
                        - "xyzrpy(450.0,-184.2,0.0,",
                        "move the gripper beside the plate."
                        - "xyzrpy(450.0,-135.66"]),
           ( string_concat(S, "\n", Script),
             out_([vision(none)], Script, Out),
             assertion(has_(Out, P)),
             assertion(has_(Out, "MOVETO")),
             assertion(\+ has_(Out, "inside the plate")) )).

test(held_part_left_of_the_plate) :-
    out_([vision(none)], "pick up the t_section.\nrotate it 90 degrees.\n\c
                          move it 2 inches to the left of the plate.\n", Out),
    assertion(\+ has_(Out, "inside the plate")),
    once(sub_string(Out, B, _, _, "> move it 2 inches")),
    sub_string(Out, B, _, 0, After),
    assertion(has_(After, "MOVETO")),
    assertion(has_(After, "Ok")).

% A frame of the gripper brought to a frame whose z axis points up
% points down at it: to the top of the disk (seen by vision first) is
% onto it.
test(to_the_top_of_a_seen_part_is_onto) :-
    fresh_same_bytes_([], "move the gripper onto the top of the disk.",
                      "move the gripper to the top of the disk.").

test(to_the_top_of_the_nut_unchanged) :-
    same_bytes("move the gripper onto the top of the nut.",
               "move the gripper to the top of the nut.").

test(to_a_grasp_point_keeps_at) :-
    out_([vision(none)], "move the gripper to the grasp_point of the \c
                          t_section.\n", Out),
    assertion(has_(Out, "t_section.grasp_point . at^ . TOOL^")).

% The palm (40 mm back from the fingertips) pointed down at the nut's
% top: the fingertips would be 17 mm below the table, said so (before,
% the arm was asked to point up: joint 2 out of range).
test(palm_to_the_top_of_the_nut_refused_truly) :-
    out_([vision(none)], "move the palm to the top of the nut.\n", Out),
    assertion(has_(Out, "17.0 mm below the table")),
    assertion(\+ has_(Out, "Out of joint range")),
    nothing_sent_after_(Out, "> move the palm").


% Issue 13, the third corpus, end to end.

test(coordinates_same_bytes) :-
    % the thesis's xyzrpy form in inches, the gripper pointing down
    same_bytes("move the gripper to xyzrpy(20, 0, 12, 0, 180, 0).",
               "move the gripper to xyz(20, 0, 12)."),
    same_bytes("move the gripper to xyzrpy(20, 0, 12, 0, 180, 0).",
               "move the gripper to x 20 y 0 z 12 inches"),
    same_bytes("move the gripper to xyzrpy(20, 0, 12, 0, 180, 0).",
               "move the gripper to x 508 y 0 z 304.8 mm"),
    same_bytes("move the gripper to xyzrpy(20, 0, 12, 0, 180, 0).",
               "move the gripper to 50.8, 0, 30.48 cm"),
    same_bytes("move the gripper to xyzrpy(400, -100, 150, 0, 180, 0) mm.",
               "move gripper to 400, -100, 150 mm"),
    same_bytes("move the gripper to (400, 0, 150) mm.",
               "could you move the gripper to position 400 0 150 mm?").

test(coordinates_pose_sent) :-
    out_([vision(none)], "move the gripper to x 500 y 0 z 300 mm\n", Out),
    assertion(has_(Out, "xyzrpy(500,0,300,0,180,0) . at^ . TOOL^")),
    assertion(has_(Out, "MOVETO")).

test(coordinates_below_the_table_refused) :-
    out_([vision(none)], "move the gripper to x 400, y 0, z -50 mm\n", Out),
    assertion(has_(Out, "50.0 mm below the table")),
    nothing_sent_after_(Out, "> move the gripper to x 400").

test(coordinates_out_of_reach_refused) :-
    out_([vision(none)], "move the gripper to x 3000 y 0 z 100 mm\n", Out),
    assertion(has_(Out, "beyond the cell's extent")),
    nothing_sent_after_(Out, "> move the gripper to x 3000").

test(coordinates_without_unit_refused) :-
    out_([vision(none)], "move the gripper to x 500 y 0 z 300\n", Out),
    assertion(has_(Out, "(500, 0, 300) in what unit?")),
    assertion(\+ has_(Out, "Teach mode")),
    nothing_sent_after_(Out, "> move the gripper to x 500").

test(put_on_the_table_at_coordinates) :-
    fresh_same_bytes_([vision(none)],
                      "put the t_section on the table at (600, 100) mm.",
                      "put the t_section on the table at x 600 y 100 mm"),
    out_([vision(none)], "put the t_section on the table at x 60 y 10 cm\n\c
                          world\n", Out),
    assertion(has_(Out, "the t_section is at xyzrpy(600,100,0,")).

test(reach_a_position_answered) :-
    out_([vision(none)], "can you reach x 500 y 0 z 300 mm?\n\c
                          can you reach x 3000 y 0 z 100 mm?\n\c
                          can you reach x 400 y 0 z -50 mm?\n", Out),
    assertion(has_(Out, "Yes: I can reach x 500.0 y 0.0 z 300.0 mm, \c
                         pointing down")),
    assertion(has_(Out, "No: I cannot reach x 3000.0 y 0.0 z 100.0 mm")),
    assertion(has_(Out, "No: x 400.0 y 0.0 z -50.0 mm is below the table")),
    assertion(\+ has_(Out, "vision")),
    assertion(\+ has_(Out, "MOVE")).

test(gripper_bare_number_same_bytes) :-
    same_bytes("close the gripper 5 units.", "close gripper by 5"),
    same_bytes("open the gripper 30 units.", "open the gripper 30").

test(chat_spellings_same_bytes) :-
    fresh_same_bytes_([vision(none)], "put bolt2 into slot4.",
                      "can u put bolt2 into slot4 pls"),
    out_([vision(none)], "can u put bolt2 into slot3\n", Out),
    assertion(has_(Out, "the slot3 of the pallet is occupied by the nut")),
    nothing_sent_after_(Out, "> can u put").

test(on_top_of_same_bytes) :-
    fresh_same_bytes_([vision(none)], "put the nut on the head of bolt2.",
                      "put the nut on top of bolt2"),
    fresh_same_bytes_([vision(none)], "put the nut onto bolt2.",
                      "put the nut on top of bolt2").

test(put_on_itself_refused) :-
    out_([vision(none)], "put bolt1 on bolt1\nput bolt1 on the head of \c
                          bolt1.\n", Out),
    assertion(has_(Out, "a part cannot be put on, in or next to itself: \c
                         the bolt1 is both the part put and its goal")),
    assertion(\+ has_(Out, "moves with the gripper itself")),
    nothing_sent_after_(Out, "> put bolt1 on bolt1").

% A goal the resolver chooses (an ordinal on the last referent's noun)
% is not compared by name: 'the first' is bolt1 here, not bolt2.
test(put_next_to_the_first_not_on_itself) :-
    out_([vision(none)], "pick up a bolt.\nput it on the plate.\n\c
                          pick up the other one.\n\c
                          put it next to the first.\n", Out),
    assertion(\+ has_(Out, "cannot be put on, in or next to itself")),
    assertion(\+ has_(Out, "Failed")).

test(gripper_into_the_plate_refused) :-
    out_([vision(none)], "move the gripper into the plate\n\c
                          move the gripper into hole1 of the plate\n", Out),
    assertion(has_(Out, "The gripper cannot go into the plate: its box, \c
                         100 by 30 mm, does not fit the hole there (12 mm \c
                         across)")),
    assertion(has_(Out, "The gripper cannot go into the hole1 of the plate")),
    nothing_sent_after_(Out, "> move the gripper into the plate").

test(gripper_into_solid_refused) :-
    out_([vision(none)], "move the gripper into slot4 of the pallet\n", Out),
    assertion(has_(Out, "the pallet is solid there")),
    nothing_sent_after_(Out, "> move the gripper into slot4").

test(a_part_into_a_hole_unchanged) :-
    out_([vision(none)], "pick up bolt1.\n\c
                          move the shaft of bolt1 into hole1 of the plate.\n",
         Out),
    assertion(\+ has_(Out, "cannot go into")),
    assertion(\+ has_(Out, "Failed")).

:- end_tests(operator_words_cell).

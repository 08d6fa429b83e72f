/*  Questions that measure (issue 13, section 3): dimensions, distances,
    nearest and farthest, below and above, the arm's reach, an ordinal
    beyond the count, wheres, and how do you + a command, on the demo
    cell: the question terms the language gives (the cell's dictionary,
    as the session parses) and the answers of prolog/language/answers.pl
    and answers_measure.pl.  The expected figures are computed here from
    the world model and the cell file, not copied from the answers.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/language/answers').
:- use_module('../../prolog/language/answers_measure').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics', [ht_xyzrpy/2]).
:- use_module('../../prolog/repl/parse_service').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../../prolog/language/templates_tool', [message_text/2]).

:- begin_tests(language_answers_measure).

cell_(C) :-
    cell_load('prolog/cells/demo.pl', C).

world_(W) :-
    cell_(C),
    cell_world(C, W).

% The world with the disk (in the simulated scene, not in the world
% model until vision reports it).
scene_world_(W) :-
    cell_(C),
    cell_scene_world(C, W).

q_(S, Q) :-
    cell_(C),
    cell_dictionary(C, D),
    sentence_templates(S, [question(Q)], [dictionary(D)]).

ask_(S, Lines) :-
    world_(W),
    ask_(S, W, [], Lines).

ask_(S, W, Facts, Lines) :-
    q_(S, Q),
    question_answer(Q, [world(W)|Facts], Lines).

% The distance (mm) between the origins of two nodes' frames.
dist_(W, N1, N2, D) :-
    world_location(W, N1, H1),
    world_location(W, N2, H2),
    ht_xyzrpy(H1, xyzrpy(X1, Y1, Z1, _, _, _)),
    ht_xyzrpy(H2, xyzrpy(X2, Y2, Z2, _, _, _)),
    D is sqrt((X1-X2)**2 + (Y1-Y2)**2 + (Z1-Z2)**2).

lw_(Mm, T) :-
    length_words(Mm, T).

has_(Text, Sub) :-
    sub_string(Text, _, _, _, Sub),
    !.

% ---------------------------------------------------------------- templates

test(measure_templates) :-
    q_("how tall is the nut?", Q1),
    assertion(Q1 == measure(height, f(nut, []))),
    q_("how high is the gripper?", Q2),
    assertion(Q2 == measure(height, f(gripper, []))),
    q_("how long is the plate?", Q3),
    assertion(Q3 == measure(length, f(plate, []))),
    q_("how wide is the t_section?", Q4),
    assertion(Q4 == measure(width, f(t_section, []))),
    q_("how big is bolt1?", Q5),
    assertion(Q5 == measure(size, f(bolt1, []))),
    q_("what is the height of the nut?", Q6),
    assertion(Q6 == Q1),
    q_("how far is the nut?", Q7),
    assertion(Q7 == measure(far, f(nut, []))).

test(distance_templates_agree) :-
    q_("how far is the nut from the plate?", Q1),
    assertion(Q1 == distance(f(nut, []), f(plate, []))),
    q_("how far apart are the nut and the plate?", Q2),
    q_("what is the distance between the nut and the plate?", Q3),
    q_("what is the distance from the nut to the plate?", Q4),
    assertion(Q2 == Q1),
    assertion(Q3 == Q1),
    assertion(Q4 == Q1),
    q_("how far apart are the bolts?", Q5),
    assertion(Q5 == apart(f(bolt, [all]))).

test(comparison_templates) :-
    q_("which bolt is closer to the plate?", Q1),
    assertion(Q1 == nearest(min, f(bolt, []), f(plate, []))),
    q_("which bolt is farthest from the plate?", Q2),
    assertion(Q2 == nearest(max, f(bolt, []), f(plate, []))),
    q_("which part is nearest the gripper?", Q3),
    assertion(Q3 == nearest(min, f(part, []), f(gripper, []))),
    q_("which is further from the gripper?", Q4),
    assertion(Q4 == nearest(max, f(part, []), f(gripper, []))).

test(below_and_above_templates) :-
    q_("what is under the gripper?", Q1),
    assertion(Q1 == what_at(below, f(gripper, []))),
    q_("what is below the nut?", Q2),
    assertion(Q2 == what_at(below, f(nut, []))),
    q_("what is above the disk?", Q3),
    assertion(Q3 == what_at(above, f(disk, []))).

test(reach_templates) :-
    q_("can you reach the plate?", Q1),
    assertion(Q1 == reach(f(plate, []))),
    q_("how far can you reach?", Q2),
    assertion(Q2 == reach),
    q_("what is your reach?", Q3),
    assertion(Q3 == reach).

% The variants an operator types give the same question terms.
test(variants_give_the_same_terms) :-
    forall(member(A-B,
                  [ "how far away is the plate?"-"how far is the plate?",
                    "how far away is the nut from the plate?"-
                        "how far is the nut from the plate?",
                    "how far is it from the nut to the plate?"-
                        "how far is the nut from the plate?",
                    "what is underneath the gripper?"-
                        "what is under the gripper?",
                    "is there anything under the gripper?"-
                        "what is under the gripper?",
                    "which of the bolts is closer to the plate?"-
                        "which bolts are closer to the plate?",
                    "which bolt is the closest to the plate?"-
                        "which bolt is closest to the plate?",
                    "which bolt is closest?"-
                        "which bolt is closest to the gripper?",
                    "is the plate within reach?"-"can you reach the plate?",
                    "is the plate reachable?"-"can you reach the plate?",
                    "could you reach the plate?"-"can you reach the plate?",
                    "how would you put the nut onto the plate?"-
                        "how do you put the nut onto the plate?",
                    "how can you pick up the nut?"-
                        "how do you pick up the nut?",
                    "what is the reach of the robot?"-"how far can you reach?"
                  ]),
           ( q_(A, QA),
             q_(B, QB),
             assertion(QA-A == QB-A) )).

% can you + a command verb stays a command (the session's dry run):
% only 'reach' keeps can you as a question.
test(can_you_a_command_verb_stays_a_command,
     Ts == [com(v(pick, [up]), nil, f(plate, []), nil)]) :-
    cell_(C),
    cell_dictionary(C, D),
    sentence_templates("can you pick up the plate?", Ts, [dictionary(D)]).

test(wheres_is_where_is) :-
    q_("wheres the disk", Q1),
    q_("where's the disk?", Q2),
    assertion(Q1 == where(f(disk, []))),
    assertion(Q2 == Q1),
    q_("whats on the pallet?", Q3),
    assertion(Q3 == what_at(on, f(pallet, []))).

test(how_do_you_a_command_template) :-
    q_("how do you put a bolt in a hole?", Q),
    assertion(Q == explain_command([com(v(put, []), nil,
                                        f(bolt, [any, loc(in, hole, [any])]),
                                        nil)])).

% ---------------------------------------------------------------- dimensions

test(how_tall_is_the_nut, Lines == [Want]) :-
    ask_("how tall is the nut?", Lines),
    % its top: slot3 of the pallet (15 mm high) plus the nut's 8 mm
    format(string(Want), "The nut is 0.31 in (8 mm) tall; its top is \c
                          0.91 in (23 mm) above the table.", []).

test(how_big_long_wide) :-
    ask_("how big is the plate?", L1),
    assertion(L1 == ["The plate is 6.30 in long, 3.94 in wide and 0.39 in \c
                      tall (160 x 100 x 10 mm)."]),
    ask_("how long is the plate?", L2),
    assertion(L2 == ["The plate is 6.30 in (160 mm) long."]),
    ask_("how wide is the t_section?", L3),
    assertion(L3 == ["The t_section is 3.94 in (100 mm) wide."]),
    scene_world_(SW),
    ask_("how wide is the disk?", SW, [], L4),
    assertion(L4 == ["The disk is round: 3.15 in (80 mm) across."]).

test(how_high_is_the_gripper, Lines == [Want]) :-
    world_(W),
    world_location(W, node(gripper, gripper), HT),
    ht_xyzrpy(HT, xyzrpy(_, _, Z, _, _, _)),
    lw_(Z, ZW),
    format(string(Want), "The gripper is ~s above the table.", [ZW]),
    ask_("how high is the gripper?", Lines).

test(how_tall_is_a_feature_is_its_height) :-
    ask_("how high is the head of bolt1?", L),
    % bolt1 stands on the pallet (15 mm), its head 20 mm up
    assertion(L == ["The head of the bolt1 is 1.38 in (35 mm) above the \c
                     table."]).

test(dimension_of_an_unknown_part) :-
    ask_("how tall is the disk?", L),
    assertion(L == ["Cannot find the disk in the world model"]).

% ---------------------------------------------------------------- distances

test(how_far_is_x_from_y) :-
    world_(W),
    dist_(W, node(nut, nut), node(plate, plate), D),
    lw_(D, DW),
    ask_("how far is the nut from the plate?", [L]),
    assertion(has_(L, DW)),
    assertion(sub_string(L, 0, _, _, "The nut and the plate are ")),
    assertion(has_(L, "between their reference frames, on their bottoms")),
    assertion(has_(L, "0.59 in (15 mm) in height")).

test(how_far_apart_are_the_bolts, [L] == [Want]) :-
    % slot1 and slot2 of the pallet are 70 mm apart along y
    ask_("how far apart are the bolts?", [L]),
    Want = "The bolt1 and the bolt2 are 2.76 in (70 mm) apart, between \c
            their reference frames, on their bottoms; 2.76 in (70 mm) \c
            across the table, 0.00 in (0 mm) in height.".

test(distance_to_the_gripper_names_the_frames) :-
    world_(W),
    dist_(W, node(bolt1, bolt1), node(gripper, gripper), D),
    lw_(D, DW),
    ask_("what is the distance between bolt1 and the gripper?", [L]),
    assertion(has_(L, DW)),
    assertion(has_(L, "from the bolt1's reference frame (on its bottom) \c
                       to the gripper frame (between the fingertips)")).

test(distance_from_the_table_is_the_height) :-
    ask_("how far is the nut from the table?", [L]),
    assertion(L == "The nut is 0.59 in (15 mm) above the table top (its \c
                    reference frame, on its bottom).").

test(how_far_is_x_alone) :-
    world_(W),
    dist_(W, node(nut, nut), node(gripper, gripper), DG),
    lw_(DG, GW),
    ask_("how far is the nut?", [L]),
    assertion(has_(L, "from the robot base and ")),
    assertion(has_(L, GW)).

test(distance_with_an_unknown_part) :-
    ask_("how far is the disk from the nut?", L),
    assertion(L == ["Cannot find the disk in the world model"]).

% ---------------------------------------------------------------- comparison

test(which_bolt_is_closer_names_one_and_gives_both) :-
    world_(W),
    dist_(W, node(bolt1, bolt1), node(plate, plate), D1),
    dist_(W, node(bolt2, bolt2), node(plate, plate), D2),
    assertion(D2 < D1),
    lw_(D1, W1),
    lw_(D2, W2),
    ask_("which bolt is closer to the plate?", [L]),
    format(string(Want), "The bolt2 is closer to the plate: ~s; the bolt1 \c
                          ~s (between frames).", [W2, W1]),
    assertion(L == Want),
    ask_("which bolt is farther from the plate?", [L2]),
    assertion(sub_string(L2, 0, _, _, "The bolt1 is farther from the \c
                                       plate: ")).

test(which_part_is_nearest_the_gripper) :-
    world_(W),
    findall(D-P, ( world_part_type(W, P, _),
                   dist_(W, node(P, P), node(gripper, gripper), D) ),
            DPs0),
    keysort(DPs0, [_-Near|_]),
    ask_("which part is nearest to the gripper?", [L]),
    format(string(Start), "The ~w is nearest to the gripper: ", [Near]),
    assertion(sub_string(L, 0, _, _, Start)),
    % every part is in the list
    string_lower(L, LL),
    forall(member(_-P, DPs0),
           ( format(string(PW), "the ~w ", [P]),
             assertion(has_(LL, PW)) )).

test(which_bolt_without_bolts_in_the_model) :-
    ask_("which disk is closer to the plate?", L),
    assertion(L == ["Cannot find the disk in the world model"]).

% ---------------------------------------------------------------- below, above

test(under_the_nut_the_pallet_then_the_table) :-
    ask_("what is under the nut?", L),
    assertion(L == ["Straight below the nut: the pallet, touching, then \c
                     the table, 0.59 in (15 mm) below."]).

test(under_the_gripper_nothing_but_the_table) :-
    ask_("what is under the gripper?", L),
    assertion(L == ["Nothing is straight below the gripper but the table, \c
                     25.59 in (650 mm) below."]).

% The disk (in the scene) lies straight below the gripper at home
% (450, 0): within the disk's 40 mm radius of (431.8, 0).
test(under_and_above_with_the_disk) :-
    scene_world_(SW),
    ask_("what is under the gripper?", SW, [], L1),
    assertion(L1 == ["Straight below the gripper: the disk, 24.80 in \c
                      (630 mm) below, then the table, 25.59 in (650 mm) \c
                      below."]),
    ask_("what is above the disk?", SW, [], L2),
    assertion(L2 == ["Straight above the disk: the gripper, 24.80 in \c
                      (630 mm) above."]).

test(below_a_feature_and_above_nothing) :-
    ask_("what is below the head of bolt1?", L1),
    assertion(L1 == ["Straight below the head of the bolt1: the pallet, \c
                      0.79 in (20 mm) below, then the table, 1.38 in (35 mm) \c
                      below."]),
    ask_("what is above the plate?", L2),
    assertion(L2 == ["Nothing is straight above the plate."]),
    ask_("what is below the table?", L3),
    assertion(L3 == ["Nothing: the table top is the bottom of the cell."]),
    ask_("what is above the table?", L4),
    ask_("what is on the table?", L5),
    assertion(L4 == L5).

% A part the gripper holds moves with it: not below it.
test(a_held_part_is_not_below_the_gripper) :-
    scene_world_(SW0),
    world_affix(SW0, node(gripper, gripper), node(disk, disk), SW),
    ask_("what is under the gripper?", SW, [], L),
    assertion(L == ["Nothing is straight below the gripper but the table, \c
                     25.59 in (650 mm) below."]).

% ---------------------------------------------------------------- reach

test(can_you_reach_yes) :-
    ask_("can you reach the t_section?", [L1]),
    assertion(sub_string(L1, 0, _, _, "Yes: I can reach the top of the \c
                                       t_section (the t_section's approach \c
                                       feature), ")),
    assertion(has_(L1, "within the joint limits.")),
    ask_("can you reach the head of bolt1?", [L2]),
    assertion(sub_string(L2, 0, _, _, "Yes: I can reach the head of the \c
                                       bolt1, ")).

% The reasons the planner gives: no configuration reaches, a joint out
% of its range.
test(can_you_reach_no_with_the_reason) :-
    world_(W0),
    world_assign(W0, far_spot, xyzrpy(2000, 0, 0, 0, 0, 180), W1),
    world_assign(W1, low_spot, xyzrpy(100, 0, 0, 0, 0, 180), W),
    question_answer(reach(f(far_spot, [])), [world(W)], [L1]),
    assertion(sub_string(L1, 0, _, _, "No: I cannot reach the far_spot, \c
                                       78.74 in (2000 mm) from the robot \c
                                       base: Out of reach: ")),
    question_answer(reach(f(low_spot, [])), [world(W)], [L2]),
    assertion(has_(L2, "Out of joint range: joint 2 would be at")).

test(can_you_reach_an_unknown_part) :-
    ask_("can you reach the disk?", L),
    assertion(L == ["Cannot find the disk in the world model"]).

% The stretched-out reach from the robot description: shoulder 400 mm
% up; 450 + 450 + 100 mm of links and a 100 mm tool.
test(how_far_can_you_reach) :-
    ask_("how far can you reach?", [L1, L2]),
    Across is sqrt(1100**2 - 400**2),
    lw_(Across, AW),
    format(string(Want), "The excalibur reaches at most 43.31 in (1100 mm) \c
                          from its shoulder, which is 15.75 in (400 mm) \c
                          above the base (the arm and the gripper \c
                          stretched out); across the table top, at most ~s \c
                          from the base axis, less with the gripper \c
                          pointing down.", [AW]),
    assertion(L1 == Want),
    assertion(sub_string(L2, 0, _, _, "Joint limits (degrees): joint 1 \c
                                       -170 to 170, joint 2 -100 to 100")),
    ask_("what is your reach?", L3),
    assertion(L3 == [L1, L2]).

% ---------------------------------------------------------------- ordinals

test(the_second_of_one_is_answered) :-
    ask_("where is the second nut?", [L1|Report]),
    assertion(L1 == "There is only one nut, the nut: it is on the slot3 \c
                     of the pallet (no second nut)."),
    ask_("where is the nut?", Report0),
    assertion(Report == Report0).

test(the_third_of_two_names_both) :-
    ask_("where is the third bolt?", [L1|Reports]),
    assertion(L1 == "There are only 2 bolts (no third bolt): the bolt1, \c
                     on the slot1 of the pallet; the bolt2, on the slot2 of \c
                     the pallet."),
    length(Reports, 6),
    ask_("is the fifth bolt on the pallet?", [L2]),
    assertion(sub_string(L2, 0, _, _, "There are only 2 bolts (no fifth \c
                                       bolt)")),
    world_(W),
    question_unknown_parts(where(f(nut, [ord(2)])), W, U),
    assertion(U == []).

% ---------------------------------------------------------------- how

test(how_do_you_an_unknown_verb_says_how_to_teach) :-
    world_(W),
    question_answer(explain(stack), [world(W)], L),
    assertion(L == ["I do not know how to stack yet: it is not a task I \c
                     have been taught.",
                    "To teach me, type it as a command (for example: \c
                     stack the nut onto the plate.), answer y to enter \c
                     teach mode, type the steps and then end."]).

test(how_do_you_put_a_bolt_in_a_hole_the_standard_steps) :-
    ask_("how do you put a bolt in a hole?", L),
    assertion(L == ["To put a bolt into a hole (a standard task):",
                    "  open the gripper.",
                    "  move the gripper onto a bolt.",
                    "  close the gripper.",
                    "  affix the gripper to a bolt.",
                    "  move up the gripper 50 mm.",
                    "  move a bolt into a hole.",
                    "  open the gripper.",
                    "  unfix the gripper from a bolt.",
                    "  move up the gripper 50 mm."]).

test(how_do_you_pick_up_and_a_primitive) :-
    ask_("how do you pick up the nut?", [L1|_]),
    assertion(L1 == "To pick up the nut (a standard task):"),
    ask_("how do you move the gripper up 1 inch?", L2),
    assertion(L2 == ["To move up the gripper 1 inch: that is a primitive, \c
                      I do it in one step (nothing to explain)."]).

% A taught task of the verb comes first, as the interpreter runs it.
test(how_do_you_a_command_of_a_taught_verb) :-
    task_library_empty(L0),
    Head = com(v(put, []), nil, f(X, []), tskpln(nil, nil, [gl(into, Y, [])])),
    Body = [com(v(move, []), nil, f(X, []),
                tskpln(nil, nil, [gl(into, Y, [])]))],
    task_library_add(task(Head, Body, ['Part' = X, 'Hole' = Y]), L0, Lib),
    world_(W),
    ask_("how do you put bolt1 into hole1 of the plate?", W, [library(Lib)],
         L),
    assertion(L == ["To put the PART into the HOLE:",
                    "  move the PART into the HOLE."]).

% A standard task verb asked alone: its steps said of any part.
test(what_does_a_standard_verb_mean) :-
    ask_("what does pick up mean?", L1),
    assertion(L1 == ["To pick up a part (a standard task):",
                     "  open the gripper.",
                     "  move the gripper onto a part.",
                     "  close the gripper.",
                     "  affix the gripper to a part.",
                     "  move up the gripper 50 mm."]),
    ask_("how do you release?", L2),
    assertion(L2 == ["To release a part (a standard task):",
                     "  open the gripper.",
                     "  unfix the gripper from a part.",
                     "  move up the gripper 50 mm."]),
    ask_("how do you put?", [L3|_]),
    assertion(L3 == "To put a part onto a place (a standard task):").

% A command its standard task refuses as said: the reason, then the
% steps said of any part.
test(how_do_you_a_refused_command) :-
    ask_("how do you pick up the plate?", [L1, L2|_]),
    assertion(L1 == "As said, pick up the plate would be refused: the \c
                     plate is fixed to the table: it cannot be picked up"),
    assertion(L2 == "To pick up a part (a standard task):").

% The words of these questions in a command: refused naming the word and
% a question that uses it.
test(a_question_word_in_a_command) :-
    cell_(C),
    cell_dictionary(C, D),
    catch(sentence_templates("move the gripper tall the plate.", _,
                             [dictionary(D)]), E, true),
    message_text(E, T),
    assertion(T == "Syntax error at column 17: 'tall' is a word of \c
                    questions that measure or compare, as in how tall is \c
                    the nut?; a command cannot use it").
% (between X and Y is also a goal of a command: doc/templates.md.)

:- end_tests(language_answers_measure).

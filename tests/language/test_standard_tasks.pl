/*  Operator English end to end on the simulated cell (issue 13, second
    round): the standard tasks (pick up, put, release), the readings the
    session tries, the table as a goal, verb synonyms, `them` over
    several frames, `beside`, per-clause manners and `again` with its
    speed.  Byte equality: the operator's wording sends exactly the
    device lines of a canonical wording (or sequence of wordings) that
    already works, each run in a session of its own from the cell's
    first state and the reset position.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/same_bytes').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/tasks/standard_tasks').

:- begin_tests(language_standard_tasks, [cleanup(close_cells_)]).

% The device lines a script sends after the reset, in a fresh session;
% plain_(Goal): on the demo cell without its motion defaults (a standard
% task's primitives against the same primitives typed: the straight
% approach and depart of pick and put, which a typed move does not get,
% are tested in tests/tasks/test_motion.pl).
sent_(Lines, Sent) :-
    sent_([vision(none)], Lines, Sent).

sent_(Options, Lines, Sent) :-
    session_sent(Options, Lines, _, Out, _),
    split_string(Out, "\n", "", OutLines),
    foldl(device_, OutLines, [], Sent0),
    reverse(Sent0, Sent).

device_(L, S0, S) :-
    split_string(L, "", " ", [T]),
    (   sub_string(T, 0, _, _, "- <")
    ->  S = [T|S0]
    ;   S = S0
    ).

out_(Lines, Out) :-
    session_sent(Lines, _, Out, _).

same_seq_(Canonical, Operator) :-
    sent_(Canonical, A),
    sent_(Operator, B),
    assertion(A \== []),
    assertion(A == B).

:- dynamic plain_file_/1.

plain_same_seq_(Canonical, Operator) :-
    (   plain_file_(F)
    ->  true
    ;   no_motion_defaults_cell(F),
        assertz(plain_file_(F))
    ),
    sent_([vision(none), cell(F)], Canonical, A),
    sent_([vision(none), cell(F)], Operator, B),
    assertion(A \== []),
    assertion(A == B).

close_cells_ :-
    close_shared_cells,
    forall(retract(plain_file_(F)), delete_file(F)).

has(S, Sub) :-
    sub_string(S, _, _, _, Sub).

pick_nut_(["open the gripper.", "move the gripper onto the nut.",
           "close the gripper.", "affix the gripper to the nut.",
           "move the gripper up 50 mm."]).

test(pick_up_is_grasp_and_lift) :-
    pick_nut_(P),
    plain_same_seq_(P, ["pick up the nut."]).

test(pick_x_up_is_pick_up_x) :-
    same_seq_(["pick up the nut."], ["pick the nut up."]).

test(grasp_point_when_the_type_has_one) :-
    plain_same_seq_(["open the gripper.",
                     "move the gripper to the grasp_point of the t_section.",
                     "close the gripper.",
                     "affix the gripper to the t_section.",
                     "move the gripper up 50 mm."],
                    ["pick up the t_section."]).

test(put_in_is_pick_carry_release) :-
    pick_nut_(P),
    append(P, ["move the nut into slot4 of the pallet.",
               "open the gripper.", "unfix the gripper from the nut.",
               "move the gripper up 50 mm."], C),
    plain_same_seq_(C, ["put the nut in slot4 of the pallet."]).

test(put_held_part_does_not_pick_again) :-
    same_seq_(["pick up the nut.", "put the nut into slot4 of the pallet."],
              ["pick up the nut.", "put it in slot4."]).

test(on_the_pallet_is_its_first_free_slot) :-
    same_seq_(["put the nut into slot4 of the pallet."],
              ["put the nut on the pallet."]).

test(into_the_plate_is_a_free_hole_each) :-
    same_seq_(["put bolt1 into hole1 of the plate.",
               "put bolt2 into hole2 of the plate."],
              ["put both bolts in the plate."]).

test(put_down_onto_what_is_below) :-
    out_(["pick up the nut.", "put it down.", "is the nut on the pallet?"],
         Out),
    assertion(has(Out, "Yes: the nut is on the slot3 of the pallet.")).

test(pick_up_a_clamped_part_is_refused) :-
    out_(["pick up the plate."], Out),
    assertion(has(Out, "the plate is fixed to the table: it cannot be \c
                        picked up")),
    sent_(["pick up the plate."], Sent),
    assertion(Sent == []).

test(pick_up_the_table_is_refused) :-
    out_(["pick up the table."], Out),
    assertion(has(Out, "the table is not a part")).

test(grab_is_pick_up) :-
    same_seq_(["pick up the nut."], ["grab the nut."]),
    pick_nut_(P),
    plain_same_seq_(P, ["grab the nut."]).

% 'in slot 4' was read as the goal: it is then bolt1, not the bolt1 in
% slot4.  put it back: where bolt1 stood before it was last moved (the
% session's history, issue 13), the bytes of the place said.
test(put_back_is_where_it_was) :-
    same_seq_(["put bolt1 in slot 4.", "put bolt1 onto slot1 of the pallet."],
              ["put bolt1 in slot 4.", "put it back."]),
    out_(["put bolt1 in slot 4.", "put it back."], Out),
    assertion(has(Out, "back: put the bolt1 onto the slot1 of the pallet, \c
                        where it was before")).

test(put_back_held_goes_where_it_was_picked_up) :-
    same_seq_(["pick up bolt1.", "put bolt1 onto slot1 of the pallet."],
              ["pick up bolt1.", "put bolt1 back."]).

% No history: the part never moved in this session.
test(put_back_with_no_history_is_refused) :-
    out_(["put bolt1 back."], Out),
    assertion(has(Out, "where the bolt1 was before is not known to me")),
    sent_(["put bolt1 back."], Sent),
    assertion(Sent == []).

test(put_back_on_a_place_said_is_done) :-
    same_seq_(["pick up the nut.", "put the nut onto bolt1."],
              ["pick up the nut.", "put the nut back onto bolt1."]).

test(a_generic_noun_narrowed_by_place) :-
    same_seq_(["pick up the nut."], ["pick up the part in slot 3."]),
    out_(["find the object on slot1."], Out),
    assertion(has(Out, "The bolt1 is at")).

test(a_generic_noun_nowhere_is_refused) :-
    out_(["pick up the part in slot 5."], Out),
    assertion(has(Out, "part in the slot5")),
    sent_(["pick up the part in slot 5."], Sent),
    assertion(Sent == []).

test(a_clause_without_a_verb_end_to_end) :-
    same_seq_(["move above the nut.", "move straight down 15 mm."],
              ["move above the nut then straight down 15 mm."]).

test(pick_while_holding_is_refused) :-
    out_(["pick up the nut.", "pick up bolt2."], Out),
    assertion(has(Out, "the gripper already holds the nut")).

test(release_what_is_not_held_is_refused) :-
    out_(["release the nut."], Out),
    assertion(has(Out, "the gripper does not hold the nut")).

% release (drop) with no object and nothing held: the body opens the
% gripper, and the note says it held nothing; holding a part, the
% release body and no note.
test(release_nothing_held_opens_with_a_note) :-
    cell_load('prolog/cells/demo.pl', C),
    cell_world(C, W),
    T = com(v(release, []), nil, nil, nil),
    standard_task_body(T, T, W, Body),
    assertion(Body == [com(v(open, []), nil, f(gripper, []), nil)]),
    assertion(standard_task_note(T, W, "the gripper holds nothing: \c
                                        opening it anyway")),
    assertion(standard_task_note(com(v(drop, []), nil, nil, nil), W, _)),
    world_affix(W, node(gripper, gripper), node(nut, nut), W1),
    standard_task_body(T, T, W1, Body1),
    assertion(Body1 = [com(v(open, []), _, _, _),
                       com(v(unfix, []), nil, f(gripper, []), _), _]),
    assertion(\+ standard_task_note(T, W1, _)),
    assertion(\+ standard_task_note(com(v(release, []), nil, f(nut, []),
                                         nil), W, _)).

test(into_a_part_without_a_hole_is_refused) :-
    out_(["put the nut inside bolt1."], Out),
    assertion(has(Out, "the bolt1 has no hole, slot or bore")).

test(gripper_to_a_top_feature_reads_onto) :-
    same_bytes("move the gripper onto the top of the nut.",
               "move the gripper to the top of the nut.").

test(gripper_near_a_feature_points_down) :-
    out_(["move the gripper 1 inch above the head of bolt1."], Out),
    assertion(has(Out, "\nOk\n")).

test(table_goal_is_the_surface_below) :-
    out_(["move the gripper to the table.", "where is the gripper?"], Out),
    assertion(has(Out, "Z = 0.00in")).

test(table_goal_at_xyz) :-
    out_(["move the gripper to the table at xyz(15,-5,0).",
          "where is the gripper?"], Out),
    assertion(has(Out, "X = 15.00in Y = -5.00in Z = 0.00in")).

test(above_the_table) :-
    out_(["move the gripper 1 inch above the table.",
          "where is the gripper?"], Out),
    assertion(has(Out, "Z = 1.00in")).

test(below_the_table_is_refused) :-
    out_(["move the gripper below the table."], Out),
    assertion(has(Out, "below the table")),
    assertion(has(Out, "\nFailed\n")).

test(find_the_table) :-
    out_(["find the table."], Out),
    assertion(has(Out, "The table is at :")).

test(put_on_the_table_then_on_the_table) :-
    out_(["put the nut on the table at xyz(20,10,0).",
          "is the nut on the table?", "where is the nut?"], Out),
    assertion(has(Out, "Yes: the nut is at the table.")),
    assertion(has(Out, "X = 20.00in Y = 10.00in Z = 0.00in")).

test(raise_is_move_up) :-
    same_bytes("move the gripper up 1 inch.", "raise the gripper 1 inch.").

test(lower_is_move_down) :-
    same_bytes("move the gripper down 25 mm.", "lower the gripper 25 mm.").

test(rotate_is_roll) :-
    same_bytes("roll the gripper 90 degrees.",
               "rotate the gripper 90 degrees.").

test(move_by_without_object_moves_the_gripper) :-
    same_bytes("move the gripper up 2 inches.", "move up 2 inches."),
    same_bytes("move the gripper down 10 mm.", "go down 10 mm.").

test(each_clause_keeps_its_direction) :-
    same_seq_(["move the gripper up 1 inch.", "move the gripper down 2 inches."],
              ["move up 1 inch and down 2 inches."]).

test(them_over_several_frames_is_a_goal_each) :-
    same_seq_(["find bolt1 and bolt2.",
               "move the gripper 2 inches above bolt1 and move the \c
                gripper 2 inches above bolt2."],
              ["find bolt1 and bolt2.",
               "move the gripper 2 inches above them."]).

test(beside_is_clear_of_both) :-
    % the bolt's silhouette radius 9.24, the gripper 20, clearance 50
    same_bytes("move the gripper 79.24 mm beside bolt2.",
               "move the gripper next to bolt2.").

test(each_clause_keeps_its_speed) :-
    out_(["move the gripper up 1 inch slowly, then move it down 1 inch."],
         Out),
    sub_string(Out, A, _, _, "SPEED 25"),
    sub_string(Out, B, _, _, "back to full speed"),
    sub_string(Out, C, _, _, "MOVETO 0 0 -9000"),
    assertion(A < B),
    assertion(B < C).

test(again_keeps_at_n_percent) :-
    out_(["move the gripper up 1 inch at 50 percent.", "again"], Out),
    sub_string(Out, I, _, _, "again: "),
    sub_string(Out, I, _, 0, After),
    assertion(has(After, "SPEED 50")).

test(again_sets_the_same_speed, N == 2) :-
    out_(["move the gripper up 1 inch at 50 percent.", "again"], Out),
    aggregate_all(count,
                  sub_string(Out, _, _, _,
                             "at 50 percent: SPEED 50 (50% of full speed)"),
                  N).

test(can_you_is_asked_not_done_when_impossible) :-
    out_(["can you pick up the plate?"], Out),
    assertion(has(Out, "No: the plate is fixed to the table")),
    sent_(["can you pick up the plate?"], Sent),
    assertion(Sent == []).

test(can_you_asks_before_doing, Sent == []) :-
    out_(["can you pick up the nut?", "n"], Out),
    assertion(has(Out, "Yes: I can do that.")),
    assertion(has(Out, "Shall I do it now?(y/n)n")),
    sent_(["can you pick up the nut?", "n"], Sent).

test(can_you_then_yes_does_it) :-
    same_seq_(["pick up the nut."], ["can you pick up the nut?", "y"]).

test(can_you_please_is_a_request) :-
    same_seq_(["pick up the nut."], ["can you pick up the nut, please?"]).

% Teach mode from a batch file written without knowing how many words
% are asked about: a step where a word's question stands ends the
% questions (the rest meant generally) and is the first step; a command
% where Execute? stands is read as the next command; a step's reading
% (to: onto the head) is the one that plans.
test(teach_goes_on_when_a_step_answers_a_word_question) :-
    out_(["insert bolt1 into hole1 of the plate.", "y", "y",
          "open the gripper.", "move the gripper to the head of bolt1.",
          "end", "move the gripper up 1 inch."], Out),
    assertion(has(Out, "the other words taken as meant generally")),
    assertion(has(Out, "task insert taught: 2 step(s)")),
    assertion(has(Out, "> move the gripper up 1 inch.")),
    assertion(\+ has(Out, "not added to the task")).

test(the_second_of_one_is_said_so) :-
    out_(["where is the second nut?"], Out),
    assertion(has(Out, "There is only one nut, the nut: it is on the \c
                        slot3 of the pallet (no second nut).\n\c
                        The nut is at :")),
    assertion(\+ has(Out, "Failed")).

test(ordinal_feature_without_of) :-
    same_bytes("move the gripper onto hole2 of the plate.",
               "move the gripper to the second hole.").

test(let_go_releases_what_is_held) :-
    out_(["pick up the nut.", "move the gripper down 50 mm.", "let go.",
          "what is the gripper holding?"],
         Out),
    assertion(has(Out, "the gripper unfixed from the nut")),
    assertion(has(Out, "The gripper is holding nothing.")).

% Letting go of a part in the air would drop it: refused naming the gap
% and the surface below; nothing is sent and the part stays held.
test(let_go_in_the_air_is_refused) :-
    forall(member(L, ["let go.", "release the nut.", "drop it.",
                      "release."]),
           ( out_(["pick up the nut.", L, "what is the gripper holding?"],
                  Out),
             assertion(has(Out, "Error: the nut is 50.0 mm above the slot3 \c
                                 of the pallet: letting go would drop it")),
             assertion(has(Out, "The gripper is holding nut.")) )).

test(back_up_is_move_back) :-
    same_bytes("move the gripper back 25 mm.", "back up 25 mm.").

test(pitch_without_object_is_the_gripper) :-
    same_bytes("pitch the gripper -15 degrees.", "pitch by -15 degrees.").

test(move_with_no_object_to_a_goal_is_the_gripper) :-
    same_bytes("move the gripper 2 inches above bolt2.",
               "move 2 inches above bolt2.").

% The first parse reads 'open it' as an adjective and a pronoun (objects
% 'the gripper and open it'): it has no meaning, the other parse (two
% commands) is taken.
test(a_parse_without_meaning_gives_way_to_the_next) :-
    same_seq_(["close the gripper.", "open the gripper 15 units."],
              ["close the gripper and open it 15 units."]).

test(move_a_part_to_a_place_carries_it) :-
    same_seq_(["put bolt2 into slot5 of the pallet."],
              ["move bolt2 to slot5."]).

test(relative_clause_of_place) :-
    same_seq_(["pick up the bolt on slot2."],
              ["pick up the bolt that is on slot2."]).

test(verb_and_particle_written_as_one) :-
    same_seq_(["pick up bolt1."], ["pickup bolt1."]).

test(ordinal_in_figures) :-
    same_seq_(["put bolt2 into hole1 of the plate."],
              ["put bolt 2 into the 1st hole."]).

test(ordinal_in_figures_beyond_fifth_is_an_unknown_word) :-
    out_(["move the gripper to the 7th hole."], Out),
    assertion(has(Out, "Unknown word 'th'")).

test(which_slots_are_free) :-
    out_(["which slots of the pallet are empty?", "pick up the nut.",
          "put it in slot4.", "which slots are free?"], Out),
    assertion(has(Out, "Free on the pallet: slot4 and slot5.")),
    assertion(has(Out, "Free on the pallet: slot3 and slot5.")).

test(which_with_another_adjective_is_said) :-
    out_(["which slots are blue?"], Out),
    assertion(has(Out, "I can say which are free (empty) or full, not \c
                        which are blue.")).

:- end_tests(language_standard_tasks).

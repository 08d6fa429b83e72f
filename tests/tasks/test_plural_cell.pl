/*  Plurals to places, carrying, conjoined goals, gapping and narrowing
    by state and nearness end to end on the simulated demo cell (issue
    13, "Plurals and quantifiers"): each operator wording sends exactly
    the controller lines of the commands written out one by one, each
    script a session of its own from the cell's first state and the
    reset position; the world model afterwards is asked; every refusal
    sends nothing.  The demo cell: bolt1 on slot1, bolt2 on slot2, the
    nut on slot3 of the pallet; slot4 and slot5 free; the plate (hole1
    to hole3) clamped; the t_section on the table.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/same_bytes').

:- begin_tests(tasks_plural_cell, [cleanup(close_shared_cells)]).

% run_(+Lines, -Out, -Sent): a fresh session of Lines after the reset:
% its output and the device lines it sent, in order.
run_(Lines, Out, Sent) :-
    run_([vision(none)], Lines, Out, Sent).

% run_(+CellOptions, +Lines, -Out, -Sent)
run_(Options, Lines, Out, Sent) :-
    reset_line(R),
    shared_cell(Options, Cell),
    atomic_list_concat([R|Lines], '\n', S0),
    atom_concat(S0, '\n', Script),
    script_session(Cell, Script, Out, _),
    split_string(Out, "\n", "", OutLines),
    script_commands(OutLines, Cmds),
    exclude([C-_]>>sub_string(C, _, _, _, "position("), Cmds, Ops),
    pairs_values(Ops, PerCommand),
    append(PerCommand, Sent).

same_(Canonical, Operator) :-
    run_(Canonical, _, A),
    run_(Operator, _, B),
    assertion(A \== []),
    assertion(A == B).

has(S, Sub) :-
    sub_string(S, _, _, _, Sub).

% The output from the line that starts with "> Line" on.
after_(Out, Line, After) :-
    atom_concat('> ', Line, Echo),
    once(sub_string(Out, B, _, _, Echo)),
    sub_string(Out, B, _, 0, After).

% Nothing was sent for Line (the last line of the script).
nothing_sent_(Out, Line) :-
    after_(Out, Line, After),
    assertion(\+ has(After, "- <")).

% 1. Several parts to one goal part: the next free place that fits.

test(both_bolts_to_the_plate_a_hole_each) :-
    same_(["put bolt1 into hole1 of the plate.",
           "put bolt2 into hole2 of the plate."],
          ["move both bolts to the plate."]),
    run_(["move both bolts to the plate.",
          "is bolt1 in hole1 of the plate?",
          "is bolt2 in hole2 of the plate?"], Out, _),
    assertion(has(Out, "Yes: the bolt1 is in the hole1 of the plate.")),
    assertion(has(Out, "Yes: the bolt2 is in the hole2 of the plate.")).

test(the_bolts_into_the_holes_of_the_plate) :-
    same_(["put bolt1 into hole1 of the plate.",
           "put bolt2 into hole2 of the plate."],
          ["put the bolts into the holes of the plate."]).

test(them_to_the_plate) :-
    run_(["find both bolts.", "put bolt1 into hole1 of the plate.",
          "put bolt2 into hole2 of the plate."], _, A),
    run_(["find both bolts.", "move them to the plate."], _, B),
    assertion(A \== []),
    assertion(A == B).

test(them_on_the_pallet_to_its_free_slots) :-
    run_(["move both bolts to the plate.", "put bolt1 into slot1.",
          "put bolt2 into slot2."], _, A),
    run_(["move both bolts to the plate.", "put them on the pallet."], _, B),
    assertion(A \== []),
    assertion(A == B).

test(every_part_on_the_pallet_leaves_what_is_there) :-
    same_(["put the t_section into slot4 of the pallet."],
          ["put every part on the pallet."]),
    run_(["put every part on the pallet."], Out, _),
    assertion(has(Out, "the nut is already on the pallet: left where it is")),
    assertion(has(Out, "the plate is fixed to the table: left where it is")),
    assertion(has(Out, "the pallet is the goal: left where it is")).

test(a_plural_of_one_instance_is_the_goal_as_said) :-
    same_(["put the nut onto the plate."], ["put all the nuts on the plate."]).

% With the vision station: every part includes the disk vision sees;
% disk to slot4, then the t_section to slot5 would touch the disk:
% refused before anything moves.
test(every_part_includes_what_vision_sees) :-
    Line = "put every part on the pallet.",
    run_([], [Line], Out, _),
    assertion(has(Out, "disk added to the world model")),
    assertion(has(Out, "Cannot move the t_section into the slot5 of the \c
                        pallet: the held t_section would be")),
    after_(Out, Line, After),
    assertion(\+ has(After, "MOVETO")),
    assertion(\+ has(After, "<open gripper")).

test(both_bolts_on_the_pallet_already_there_refused) :-
    run_(["put both bolts on the pallet."], Out, _),
    assertion(has(Out, "the bolt1 and the bolt2 are already on the pallet: \c
                        nothing to move")),
    nothing_sent_(Out, "put both bolts on the pallet.").

test(not_all_fit_refused_naming_how_many) :-
    Line = "put both bolts into the plate.",
    run_(["put the nut into hole2 of the plate.",
          "put the t_section into hole3 of the plate.", Line], Out, _),
    assertion(has(Out, "only 1 of the 2 bolts fit: the plate has 1 free \c
                        place that fit (hole1); nothing was moved")),
    nothing_sent_(Out, Line).

test(no_place_fits_refused) :-
    Line = "put every part into the plate.",
    run_([Line], Out, _),
    assertion(has(Out, "no free place of the plate fits all")),
    nothing_sent_(Out, Line).

% 2. Conjoined goals after one preposition: respectively.

test(both_bolts_in_slots_4_and_5) :-
    same_(["put bolt1 into slot4.", "put bolt2 into slot5."],
          ["put both bolts in slots 4 and 5."]),
    run_(["put both bolts in slots 4 and 5.",
          "is bolt1 in slot4 of the pallet?",
          "is bolt2 in slot5 of the pallet?"], Out, _),
    assertion(has(Out, "Yes: the bolt1 is in the slot4 of the pallet.")),
    assertion(has(Out, "Yes: the bolt2 is in the slot5 of the pallet.")).

test(both_bolts_into_hole1_and_hole3_of_the_plate) :-
    same_(["put bolt1 into hole1 of the plate.",
           "put bolt2 into hole3 of the plate."],
          ["put both bolts into hole1 and hole3 of the plate."]).

test(three_slots_for_two_bolts_refused_naming_both_counts) :-
    Line = "put all the bolts in slots 3, 4 and 5.",
    run_([Line], Out, _),
    assertion(has(Out, "3 goals for the bolt, one for each in order, but \c
                        there are 2")),
    nothing_sent_(Out, Line).

test(one_part_two_slots_refused) :-
    Line = "put the nut in slots 4 and 5.",
    run_([Line], Out, _),
    assertion(has(Out, "one nut and 2 goals")),
    nothing_sent_(Out, Line).

% 3. Gapping: the verb of the clause before.

test(gapping_move_each_to_its_slot) :-
    same_(["move bolt1 to slot5.", "move bolt2 to slot4."],
          ["move bolt1 to slot5 and bolt2 to slot4."]),
    run_(["move bolt1 to slot5 and bolt2 to slot4.",
          "is bolt1 on slot5 of the pallet?",
          "is bolt2 on slot4 of the pallet?"], Out, _),
    assertion(has(Out, "Yes: the bolt1 is on the slot5 of the pallet.")),
    assertion(has(Out, "Yes: the bolt2 is on the slot4 of the pallet.")).

test(gapping_put_on_and_in) :-
    same_(["put the nut on bolt1.", "put bolt2 in slot4."],
          ["put the nut on bolt1 and bolt2 in slot4."]).

% 5. At once: refused before anything moves.

test(pick_up_both_bolts_at_once_refused) :-
    Line = "pick up both bolts at once.",
    run_([Line, "open the gripper 10 units."], Out, _),
    assertion(has(Out, "the gripper holds one part at a time: it cannot \c
                        pick up the bolts at once")),
    after_(Out, Line, After),
    once(sub_string(After, Of, _, _, "> open the gripper")),
    sub_string(After, 0, Of, _, Pick),
    assertion(\+ has(Pick, "- <")),
    assertion(has(After, "<open gripper")).  % the session goes on

% 4. Carrying with a relative move: a part not held is picked up, moved
% as said, and put down after a horizontal move (or when it is one of
% several); a vertical move of one part keeps it held.

test(shift_a_part_not_held_is_pick_move_put_down) :-
    same_(["pick up the t_section.",
           "move the t_section 2 inches to the left.",
           "put the t_section down."],
          ["move the t_section 2 inches to the left."]),
    run_(["move the t_section 2 inches to the left.",
          "where is the t_section?", "what is the gripper holding?"],
         Out, _),
    assertion(has(Out, "X = 9.84in Y = -12.96in Z = 0.00in")),
    assertion(\+ has(Out, "The gripper is holding t_section")).

% The pick's 50 mm lift counts: the nut ends 1 inch above its slot.
test(lift_a_part_not_held_keeps_it_held) :-
    same_(["pick up the nut.", "move the nut down 24.6 mm."],
          ["lift the nut 1 inch."]),
    run_(["lift the nut 1 inch.", "what is the gripper holding?",
          "where is the nut?"], Out, _),
    assertion(has(Out, "The gripper is holding nut.")),
    assertion(has(Out, "Z = 1.59in")).

test(up_more_than_the_lift) :-
    same_(["pick up the t_section.", "move the t_section up 204 mm."],
          ["move the t_section up 10 inches."]),
    same_(["pick up the nut."], ["raise the nut 50 mm."]).

test(each_bolt_up_is_lift_and_put_down_each) :-
    same_(["pick up bolt1.", "move bolt1 down 24.6 mm.", "put bolt1 down.",
           "pick up bolt2.", "move bolt2 down 24.6 mm.", "put bolt2 down."],
          ["move each bolt up 1 inch."]),
    run_(["move each bolt up 1 inch.", "is bolt1 on slot1 of the pallet?",
          "is bolt2 on slot2 of the pallet?"], Out, _),
    assertion(has(Out, "Yes: the bolt1 is on the slot1 of the pallet.")),
    assertion(has(Out, "Yes: the bolt2 is on the slot2 of the pallet.")).

test(a_held_part_moves_as_before) :-
    run_(["pick up the nut.", "move the gripper up 1 inch."], _, A),
    run_(["pick up the nut.", "move the nut up 1 inch."], _, B),
    assertion(A \== []),
    assertion(A == B).

test(a_fixed_part_is_refused_before_anything_moves) :-
    Line = "move the plate 1 inch to the left.",
    run_([Line], Out, _),
    assertion(has(Out, "the plate is fixed to the table: it cannot be \c
                        picked up")),
    nothing_sent_(Out, Line).

test(another_part_held_is_refused_before_anything_moves) :-
    Line = "move bolt1 up 1 inch.",
    run_(["pick up the nut.", Line], Out, _),
    assertion(has(Out, "the gripper already holds the nut")),
    nothing_sent_(Out, Line).

test(a_feature_not_carried_is_named_not_a_node_term) :-
    Line = "move the head of bolt1 up 1 inch.",
    run_([Line], Out, _),
    assertion(has(Out, "the head of the bolt1 does not move with the \c
                        gripper (affix it first)")),
    assertion(\+ has(Out, "node(")),
    nothing_sent_(Out, Line).

% 6. them as the place of one part: refused naming the parts and why.

test(the_nut_on_them_names_the_parts) :-
    Line = "put the nut on them.",
    run_(["find bolt1 and bolt2.", Line], Out, _),
    assertion(has(Out, "'them' names the bolt1 and the bolt2, several \c
                        places where one is needed (one part goes to one \c
                        place): name one of them")),
    nothing_sent_(Out, Line).

test(the_nut_into_them_names_the_parts) :-
    Line = "put the nut into them.",
    run_(["find bolt1 and bolt2.", Line], Out, _),
    assertion(has(Out, "'them' names the bolt1 and the bolt2, several goals \c
                        for the one nut")),
    nothing_sent_(Out, Line).

test(the_nut_on_them_after_a_plural) :-
    Line = "put the nut on them.",
    run_(["find both bolts.", Line], Out, _),
    assertion(has(Out, "The one nut cannot go to each bolt: name one bolt \c
                        as its goal")),
    nothing_sent_(Out, Line).

% 7. Narrowing by state and nearness.

test(the_empty_slot_asks_each_free_one) :-
    same_(["put bolt1 into slot4 of the pallet."],
          ["put bolt1 in the empty slot.", "y"]),
    same_(["put bolt1 into slot5 of the pallet."],
          ["put bolt1 in the empty slot.", "n", "y"]),
    run_(["put bolt1 in the empty slot.", "n", "y"], Out, _),
    assertion(has(Out, "Meaning Unclear: Do you mean the slot4 of the \c
                        pallet?(y/n)")),
    assertion(has(Out, "Meaning Unclear: Do you mean the slot5 of the \c
                        pallet?(y/n)")),
    assertion(\+ has(Out, "consulting Vision")).

test(a_free_slot_is_chosen_and_said) :-
    same_(["put bolt1 into slot4 of the pallet."],
          ["put bolt1 in a free slot."]),
    run_(["put bolt1 in a free slot.", "is bolt1 in slot4 of the pallet?"],
         Out, _),
    assertion(has(Out, "free slot: taking the slot4 of the pallet")),
    assertion(has(Out, "Yes: the bolt1 is in the slot4 of the pallet.")).

test(an_empty_hole_of_the_plate) :-
    same_(["put bolt1 into hole1 of the plate."],
          ["put bolt1 into an empty hole of the plate."]).

test(the_occupied_slot_asks_among_the_taken) :-
    run_(["find the occupied slot.", "n", "y"], Out, _),
    assertion(has(Out, "Do you mean the slot1 of the pallet?(y/n)")),
    assertion(has(Out, "Do you mean the slot2 of the pallet?(y/n)")),
    assertion(has(Out, "The slot2 of the pallet is at")).

test(no_feature_in_that_state_refused) :-
    Line = "move the gripper onto the occupied hole of the plate.",
    run_([Line], Out, _),
    assertion(has(Out, "there is no occupied hole: each hole of the plate \c
                        is free")),
    nothing_sent_(Out, Line).

test(the_empty_slot_declined_refused) :-
    Line = "put bolt1 in the empty slot.",
    run_([Line, "n", "n"], Out, _),
    assertion(has(Out, "no reading of the slot was accepted")),
    nothing_sent_(Out, Line).

test(the_bolt_next_to_the_nut_is_the_nearest) :-
    same_(["pick up bolt1."], ["pick up the bolt next to the nut."]),
    same_(["pick up bolt1."], ["pick up the bolt nearest to the nut."]),
    same_(["pick up bolt1."], ["pick up the bolt closest to the nut."]).

test(nearest_to_another_part) :-
    run_(["move bolt1 into hole3 of the plate.",
          "find the bolt closest to the plate."], Out, _),
    after_(Out, "find the bolt closest to the plate.", After),
    assertion(has(After, "The bolt1 is at")),
    assertion(\+ has(After, "Do you mean")).

% 8. Each indefinite of one command chooses afresh (issue 13, 1): a
% frame no earlier step of the plan chose or fills, free when the
% command began first; a pronoun for it means what it chose.

test(two_free_slots_in_one_command) :-
    Canonical = ["put bolt1 into slot4 of the pallet.",
                 "put bolt2 into slot5 of the pallet."],
    same_(Canonical, ["put bolt1 in a free slot and bolt2 in a free slot."]),
    same_(Canonical, ["put bolt1 into a free slot and put bolt2 into a \c
                       free slot."]),
    run_(["put bolt1 in a free slot and bolt2 in a free slot.",
          "is bolt1 in slot4 of the pallet?",
          "is bolt2 in slot5 of the pallet?"], Out, _),
    assertion(has(Out, "free slot: taking the slot4 of the pallet")),
    assertion(has(Out, "free slot: taking the slot5 of the pallet")),
    assertion(has(Out, "Yes: the bolt1 is in the slot4 of the pallet.")),
    assertion(has(Out, "Yes: the bolt2 is in the slot5 of the pallet.")).

test(a_bolt_twice_is_two_bolts) :-
    Line = "pick up a bolt and put it in a free slot, then pick up a \c
            bolt and put it in a free slot.",
    same_(["pick up bolt1.", "put bolt1 into slot4 of the pallet.",
           "pick up bolt2.", "put bolt2 into slot5 of the pallet."],
          [Line]),
    run_([Line, "is bolt1 in slot4 of the pallet?",
          "is bolt2 in slot5 of the pallet?"], Out, _),
    assertion(has(Out, "bolt: taking the bolt1")),
    assertion(has(Out, "bolt: taking the bolt2")),
    assertion(has(Out, "Yes: the bolt1 is in the slot4 of the pallet.")),
    assertion(has(Out, "Yes: the bolt2 is in the slot5 of the pallet.")).

test(it_after_a_bolt_in_the_next_command) :-
    same_(["pick up bolt1.", "put bolt1 into slot4 of the pallet."],
          ["pick up a bolt.", "put it in slot4."]).

test(both_bolts_in_a_free_slot_each) :-
    same_(["put bolt1 into slot4 of the pallet.",
           "put bolt2 into slot5 of the pallet."],
          ["put both bolts in a free slot."]).

test(a_third_bolt_refused) :-
    Line = "pick up a bolt and put it in slot4, then pick up a bolt and \c
            put it in slot5, then pick up a bolt.",
    run_([Line], Out, _),
    assertion(has(Out, "No free one of the bolt: every one is held or \c
                        already used")),
    nothing_sent_(Out, Line).

test(a_bolt_carried_is_one_bolt) :-
    % the pick, the move and the put down of a carry mean one bolt
    same_(["move bolt1 2 inches left."], ["move a bolt 2 inches left."]),
    same_(["move bolt1 2 inches left."],
          ["pick up a bolt, move it 2 inches left and put it down."]).

test(a_fourth_free_hole_refused) :-
    % the plate has three holes: a fourth indefinite finds none left
    Line = "find a free hole of the plate, a free hole of the plate, a \c
            free hole of the plate and a free hole of the plate.",
    run_([Line], Out, _),
    assertion(has(Out, "free hole: taking the hole2 of the plate")),
    assertion(has(Out, "No hole is left for the hole of the plate: each \c
                        one that fits is chosen earlier in this command")),
    nothing_sent_(Out, Line).

% 9. Nearness inside goals and locatives (issue 13, 1): the frame
% nearest to X (a feature: not the one X stands in or on).

test(onto_the_bolt_nearest_to_the_plate) :-
    same_(["put the nut onto bolt2."],
          ["put the nut on the bolt nearest to the plate."]),
    run_(["put the nut on the bolt nearest to the plate.",
          "is the nut on bolt2?"], Out, _),
    assertion(has(Out, "Yes: the nut is on the head of the bolt2.")).

test(gripper_to_the_slot_closest_to_the_nut) :-
    same_(["move the gripper to slot4."],
          ["move the gripper to the slot closest to the nut."]).

test(the_free_slot_nearest_to_the_nut) :-
    same_(["put bolt1 into slot4 of the pallet."],
          ["put bolt1 in the free slot nearest to the nut."]),
    run_(["put bolt1 in the free slot nearest to the nut.",
          "is bolt1 in slot4 of the pallet?"], Out, _),
    assertion(has(Out, "Yes: the bolt1 is in the slot4 of the pallet.")),
    assertion(\+ has(Out, "Do you mean")).

test(the_hole_next_to_a_part) :-
    same_(["put bolt1 into hole1 of the plate."],
          ["put bolt1 into the hole of the plate next to the t_section."]).

% 10. Parts named one by one to them (a plural): respectively.

test(two_parts_on_them_respectively) :-
    same_(["find both bolts.", "put the nut onto bolt1.",
           "put the t_section onto bolt2."],
          ["find both bolts.", "put the nut and the t_section on them."]),
    run_(["find both bolts.", "put the nut and the t_section on them.",
          "is the nut on bolt1?", "is the t_section on bolt2?"], Out, _),
    assertion(has(Out, "Yes: the nut is on the head of the bolt1.")),
    assertion(has(Out, "Yes: the t_section is on the head of the bolt2.")).

test(two_parts_onto_both_bolts) :-
    same_(["put the nut onto bolt1.", "put the t_section onto bolt2."],
          ["put the nut and the t_section onto both bolts."]).

test(three_parts_on_two_refused_naming_both_counts) :-
    Line = "put the nut, the t_section and the plate on them.",
    run_(["find both bolts.", Line], Out, _),
    assertion(has(Out, "3 parts, one to each bolt in order, but there are \c
                        2 of them")),
    nothing_sent_(Out, Line).

test(three_parts_onto_both_bolts_refused) :-
    Line = "put the nut, the t_section and the plate onto both bolts.",
    run_([Line], Out, _),
    assertion(has(Out, "3 parts, one to each bolt in order, but there are \c
                        2 of them")),
    nothing_sent_(Out, Line).

% 11. Spatial order words (world axes: left +y, right -y, front +x,
% back -x): the instance or numbered feature furthest that way; a tie
% is asked.

test(the_left_and_right_bolt) :-
    same_(["pick up bolt1."], ["pick up the left bolt."]),
    same_(["pick up bolt2."], ["pick up the right bolt."]),
    same_(["pick up bolt1."], ["pick up the leftmost bolt."]),
    same_(["pick up bolt2."], ["pick up the rightmost bolt."]).

test(the_front_and_back_hole) :-
    same_(["move the gripper onto hole3 of the plate."],
          ["move the gripper onto the front hole of the plate."]),
    same_(["move the gripper onto hole1 of the plate."],
          ["move the gripper onto the back hole of the plate."]).

test(the_right_free_slot_and_the_front_free_slot) :-
    same_(["put bolt1 into slot4 of the pallet."],
          ["put bolt1 in the right free slot."]),
    same_(["put bolt1 into slot5 of the pallet."],
          ["put bolt1 into the frontmost free slot."]).

test(a_tie_is_asked) :-
    same_(["pick up bolt2."], ["pick up the front bolt.", "n", "y"]),
    run_(["pick up the front bolt.", "n", "y"], Out, _),
    assertion(has(Out, "Do you mean the bolt1?(y/n)")),
    assertion(has(Out, "Do you mean the bolt2?(y/n)")),
    same_(["move the gripper onto hole2 of the plate."],
          ["move the gripper onto the left hole of the plate.", "n", "y"]),
    run_(["move the gripper onto the left hole of the plate.", "n", "y"],
         Out2, _),
    assertion(has(Out2, "Do you mean the hole1 of the plate?(y/n)")).

test(a_tie_declined_refused) :-
    Line = "move the gripper onto the left hole of the plate.",
    run_([Line, "n", "n", "n"], Out, _),
    assertion(has(Out, "no reading of the hole")),
    nothing_sent_(Out, Line).

% 13. Ordinals over a plural goal: the first (last) N features of a
% stem, in the state said, one to each instance respectively.

test(the_first_two_holes_of_the_plate) :-
    Canonical = ["put bolt1 into hole1 of the plate.",
                 "put bolt2 into hole2 of the plate."],
    same_(Canonical, ["put both bolts into the first two holes of the \c
                       plate."]),
    same_(Canonical, ["put the bolts in the first 2 holes of the plate."]).

test(the_last_two_free_slots) :-
    same_(["put bolt1 into slot4 of the pallet.",
           "put bolt2 into slot5 of the pallet."],
          ["put both bolts in the last two free slots."]),
    run_(["put both bolts in the last two free slots.",
          "is bolt1 in slot4 of the pallet?",
          "is bolt2 in slot5 of the pallet?"], Out, _),
    assertion(has(Out, "Yes: the bolt1 is in the slot4 of the pallet.")),
    assertion(has(Out, "Yes: the bolt2 is in the slot5 of the pallet.")).

test(the_first_two_slots) :-
    same_(["put bolt1 into slot1 of the pallet.",
           "put bolt2 into slot2 of the pallet."],
          ["put the bolts in the first two slots."]).

test(too_few_refused_naming_both_counts) :-
    Line = "put both bolts in the last three free slots.",
    run_([Line], Out, _),
    assertion(has(Out, "the last 3 free ones of the slot are asked for, \c
                        but there are 2")),
    nothing_sent_(Out, Line).

test(one_part_to_the_first_two_refused) :-
    Line = "put the nut in the first two slots.",
    run_([Line], Out, _),
    assertion(has(Out, "The one nut cannot go to each slot")),
    nothing_sent_(Out, Line).

:- end_tests(tasks_plural_cell).

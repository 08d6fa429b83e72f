/*  Plurals at the template level (issue 13, "Plurals and quantifiers"):
    conjoined goals after one preposition, a bare number after a plural
    feature noun, gapping, and the refusals naming both counts.  The
    demo cell's words are in the dictionary, as in a session.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/templates_tool').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/repl/parse_service').
:- use_module('../../prolog/tasks/frames').

:- begin_tests(language_plural_templates).

ts_(S, Ts) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D),
    sentence_templates(S, Ts, [dictionary(D)]).

same_(S, Canonical) :-
    ts_(S, T1),
    ts_(Canonical, T2),
    assertion(T1 == T2).

err_text_(S, Text) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D),
    catch(sentence_templates(S, _, [dictionary(D)]), E, true),
    nonvar(E),
    message_text(E, Text).

% 2. Conjoined goals after one preposition.

test(onto_two_slots_is_respectively) :-
    same_("put both bolts onto slot4 and slot5.",
          "put both bolts onto slot4 and onto slot5.").

test(plural_feature_noun_with_numbers) :-
    same_("put both bolts in slots 4 and 5.",
          "put both bolts into slot4 and into slot5.").

test(in_after_a_placement_verb_is_never_a_locative, Ts == Expected) :-
    ts_("put both bolts in slots 4 and 5.", Ts),
    Expected = [com(v(put, []), nil, f(bolt, [both, respectively(1, 2)]),
                    tskpln(nil, nil, [gl(into, slot4, [])])),
                com(v(put, []), nil, f(bolt, [both, respectively(2, 2)]),
                    tskpln(nil, nil, [gl(into, slot5, [])]))].

test(of_phrase_goes_to_each) :-
    same_("put both bolts into hole1 and hole3 of the plate.",
          "put both bolts into hole1 of the plate and into hole3 of the \c
           plate.").

test(three_numbers_with_commas) :-
    same_("put all the bolts in slots 3, 4 and 5.",
          "put all the bolts into slot3, into slot4 and into slot5.").

test(gripper_to_two_slots_are_stops) :-
    same_("move the gripper to slot4 and slot5.",
          "move the gripper to slot4 and to slot5.").

test(one_part_two_places_refused) :-
    err_text_("put the nut into slots 4 and 5.", T),
    assertion(sub_string(T, _, _, _, "one nut and 2 goals: a part goes to \c
                                       one place")).

test(objects_and_goals_counts_differ_named) :-
    err_text_("put bolt1 and bolt2 onto slot3, slot4 and slot5.", T),
    assertion(sub_string(T, _, _, _, "2 objects and 3 goals")).

test(a_number_that_is_no_feature_is_still_refused) :-
    err_text_("put both bolts in slots 4 and 9.", T),
    assertion(T \== "").

% 3. Gapping: a verbless clause with an object and a goal takes the verb
% of the clause before.

test(gapping_shared_verb) :-
    same_("move bolt1 to slot5 and bolt2 to slot4.",
          "move bolt1 to slot5 and move bolt2 to slot4.").

test(gapping_after_a_locative_reading) :-
    same_("put the nut on bolt1 and bolt2 in slot4.",
          "put the nut on bolt1 and put bolt2 in slot4.").

test(gapping_three_clauses) :-
    same_("move bolt1 to slot5, bolt2 to slot4 and the nut to slot1.",
          "move bolt1 to slot5, move bolt2 to slot4 and move the nut to \c
           slot1.").

test(conjoined_objects_unchanged) :-
    ts_("move bolt1 and bolt2 to slot5.", Ts),
    assertion(Ts = [_, _]),
    assertion(\+ (member(com(v(_, _), _, f(O, _), _), Ts), O == slot5)).

% 5. At once, together: the gripper holds one part.

test(at_once_is_refused_naming_the_gripper) :-
    err_text_("pick up both bolts at once.", T),
    assertion(sub_string(T, _, _, _, "the gripper holds one part at a \c
                                       time: it cannot pick up the bolts \c
                                       at once")).

test(together_with_two_objects_refused) :-
    err_text_("put bolt1 and bolt2 on the pallet together.", T),
    assertion(sub_string(T, _, _, _, "the gripper holds one part at a \c
                                       time: it cannot put the bolt1 and \c
                                       the bolt2 at once")).

test(simultaneously_refused) :-
    err_text_("take all the bolts simultaneously.", T),
    assertion(sub_string(T, _, _, _, "cannot take the bolts \c
                                       simultaneously")).

test(together_with_one_object_is_no_refusal) :-
    ts_("move the gripper up 1 inch at once.", Ts),
    assertion(Ts = [com(v(move, [up, together]), _, _, _)]).

% 7. Nearness: a verb that takes no goal reads `next to X` (nearest to,
% closest to, near) as the instance nearest to X.

test(next_to_has_the_nearness_reading, Rs == Expected) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D),
    sentence_readings("pick up the bolt nearest to the nut.", Rs,
                      [dictionary(D)]),
    Expected = [[com(v(pick, [up]), nil, f(bolt, []),
                     tskpln(nil, nil, [gl(rel(beside, clearance), nut, [])]))],
                [com(v(pick, [up]), nil, f(bolt, [loc(near, nut, [])]),
                     nil)]].

test(next_to_after_put_stays_a_goal) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D),
    sentence_readings("put the nut next to the bolt.", Rs, [dictionary(D)]),
    assertion(\+ ( member(R, Rs), member(com(_, _, f(_, A), _), R),
                   memberchk(loc(near, _, _), A) )).

test(state_adjectives_are_words) :-
    ts_("put bolt1 in the occupied slot.", [T1]),
    assertion(T1 = com(_, _, f(bolt1, [loc(in, slot, [adj1(occupied)])]),
                       nil)),
    ts_("put bolt1 into a vacant slot.", [T2]),
    G = gl(into, slot, [any, adj1(vacant)]),
    assertion(T2 = com(_, _, _, tskpln(nil, nil, [G]))).

% 8. Each indefinite afresh (issue 13, 1): a pronoun for an indefinite
% is marked again, so that it means what the indefinite chose.

test(it_for_an_indefinite_is_again, Ts == Expected) :-
    ts_("pick up a bolt and put it into slot4.", Ts),
    Expected = [com(v(pick, [up]), nil, f(bolt, [any]), nil),
                com(v(put, []), nil, f(bolt, [again, any]),
                    tskpln(nil, nil, [gl(into, slot4, [])]))].

test(it_for_a_definite_is_unmarked) :-
    ts_("pick up bolt1 and put it into slot4.", [_, T]),
    assertion(T = com(_, _, f(bolt1, []), _)).

test(occurrences_tag_each_template, Ts == Expected) :-
    frames_empty(Fr),
    T1 = com(v(put, []), nil, f(bolt1, []),
             tskpln(nil, nil, [gl(into, slot, [any, adj1(free)])])),
    T2 = com(v(put, []), nil, f(bolt2, []),
             tskpln(nil, nil, [gl(into, slot, [any, adj1(free)])])),
    T3 = com(v(put, []), nil, f(bolt, [again, any]), nil),
    frames_occurrences(Fr, [T1, T2, T3], Ts),
    Expected = [com(v(put, []), nil, f(bolt1, []),
                    tskpln(nil, nil, [gl(into, slot, [any, adj1(free),
                                                      occ(1)])])),
                com(v(put, []), nil, f(bolt2, []),
                    tskpln(nil, nil, [gl(into, slot, [any, adj1(free),
                                                      occ(2)])])),
                T3].

test(occurrences_kept_when_tagged) :-
    frames_empty(Fr),
    T = com(v(pick, [up]), nil, f(bolt, [any, occ(4)]), nil),
    frames_occurrences(Fr, [T], Ts),
    assertion(Ts == [T]).

% 9. Nearness in a goal: the goal's frame gets loc(near, X, _).

test(nearest_in_a_goal, Ts == Expected) :-
    ts_("put the nut on the bolt nearest to the plate.", Ts),
    Expected = [com(v(put, []), nil, f(nut, []),
                    tskpln(nil, nil, [gl(onto, bolt,
                                         [loc(near, plate, [])])]))].

test(closest_in_a_gripper_goal, Ts == Expected) :-
    ts_("move the gripper to the slot closest to the nut.", Ts),
    Expected = [com(v(move, []), nil, f(gripper, []),
                    tskpln(nil, nil, [gl(to, slot, [loc(near, nut, [])])]))].

test(nearest_free_slot_is_the_goal, Ts == Expected) :-
    ts_("put bolt1 in the free slot nearest to the nut.", Ts),
    Expected = [com(v(put, []), nil, f(bolt1, []),
                    tskpln(nil, nil, [gl(into, slot,
                                         [adj1(free),
                                          loc(near, nut, [])])]))].

test(next_to_on_the_table_stays_beside) :-
    ts_("set the disk down on the table next to the plate.", [T]),
    assertion(T = com(_, _, _, tskpln(nil, nil,
                                      [gl(rel(beside, clearance), plate,
                                          [])]))).

% 10. Parts named one by one to a plural goal: respectively.

test(two_parts_onto_both_bolts, Ts == Expected) :-
    ts_("put the nut and the t_section onto both bolts.", Ts),
    Expected = [com(v(put, []), nil, f(nut, []),
                    tskpln(nil, nil, [gl(onto, bolt,
                                         [both, respectively(1, 2)])])),
                com(v(put, []), nil, f(t_section, []),
                    tskpln(nil, nil, [gl(onto, bolt,
                                         [both, respectively(2, 2)])]))].

test(them_as_the_goal_of_two_parts) :-
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D),
    sentence_templates("put the nut and the t_section onto them.", Ts,
                       [dictionary(D), context([f(bolt, [both])])]),
    assertion(Ts = [com(_, _, f(nut, []),
                        tskpln(_, _, [gl(onto, bolt,
                                         [both, respectively(1, 2)])])),
                    com(_, _, f(t_section, []),
                        tskpln(_, _, [gl(onto, bolt,
                                         [both, respectively(2, 2)])]))]).

test(one_part_onto_both_bolts_unmarked) :-
    ts_("put the nut onto both bolts.", [T]),
    assertion(T = com(_, _, _, tskpln(_, _, [gl(onto, bolt, [both])]))).

% 11. Spatial order words are adjectives between the and a noun.

test(the_left_bolt) :-
    ts_("pick up the left bolt.", Ts),
    assertion(Ts == [com(v(pick, [up]), nil, f(bolt, [adj1(left)]), nil)]).

test(the_front_and_back_hole) :-
    ts_("move the gripper onto the front hole of the plate.", [T1]),
    assertion(T1 = com(_, _, _, tskpln(_, _, [gl(onto, hole,
                                                 [adj1(front),
                                                  loc(of, plate, [])])]))),
    ts_("move the gripper onto the back hole of the plate.", [T2]),
    assertion(T2 = com(_, _, _, tskpln(_, _, [gl(onto, hole,
                                                 [adj1(back),
                                                  loc(of, plate, [])])]))).

test(to_the_right_slot_is_a_goal) :-
    ts_("move the gripper to the right slot.", [T]),
    assertion(T = com(v(move, []), _, _,
                      tskpln(_, _, [gl(to, slot, [adj1(right)])]))).

test(leftmost_rightmost_are_words) :-
    ts_("pick up the leftmost bolt.", [T1]),
    assertion(T1 = com(_, _, f(bolt, [adj1(leftmost)]), _)),
    ts_("pick up the rightmost bolt.", [T2]),
    assertion(T2 = com(_, _, f(bolt, [adj1(rightmost)]), _)).

test(direction_words_unchanged) :-
    same_("move the gripper to the left.", "move the gripper left."),
    ts_("move the box left 5 inches.", [T]),
    assertion(T = com(v(move, [left]), f(box, []), f(inches, [adj2(5)]),
                      nil)),
    ts_("put the nut to the right of the plate.", [T2]),
    assertion(T2 = com(_, _, _, tskpln(_, _, [gl(rel(right_of, clearance),
                                                 plate, [])]))).

% 12. Ordinals over a plural goal: a count word after first/last is
% its number.

test(the_first_two_slots_is_a_counted_ordinal) :-
    same_("put the bolts into the first two slots.",
          "put the bolts into the first 2 slots."),
    ts_("put the bolts into the first two slots.", [T]),
    assertion(T == com(v(put, []), nil, f(bolt, [all]),
                       tskpln(nil, nil, [gl(into, slot,
                                            [all, ord(1), adj2(2)])]))).

test(the_last_three_free_holes) :-
    ts_("put both bolts into the last three free holes of the plate.",
        [T]),
    T = com(_, _, f(bolt, [both]), tskpln(_, _, [gl(into, hole, GA)])),
    assertion(GA == [all, ord(last), adj2(3), adj1(free),
                     loc(of, plate, [])]).

:- end_tests(language_plural_templates).

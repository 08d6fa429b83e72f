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

:- end_tests(language_plural_templates).

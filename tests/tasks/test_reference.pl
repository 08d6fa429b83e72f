/*  Operator English reference (issue 13, section 1) at the resolution
    level: part types, a/any, ordinals, other, narrowing by place, the
    table, plurals refused; on a stand-in cell with two bolts.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/tasks/frames').
:- use_module('../../prolog/tasks/port').
:- use_module('../fixtures/dialogue_fixture').
:- use_module('../../prolog/tasks/primitive_forms').

% w(Parts-Types, Feature-Part pairs, related facts, Held, OnTable, Seen)
world0(w([bolt1-bolt, bolt2-bolt, nut-nut, plate-plate, pallet-pallet,
          gripper-gripper],
         [head-bolt1, head-bolt2, top-nut, hole1-plate, hole2-plate,
          hole3-plate, slot1-pallet, slot2-pallet],
         [r(bolt1, in, node(slot1, pallet)), r(bolt2, in, node(slot2, pallet)),
          r(nut, on, node(top, pallet))],
         [],
         [plate, pallet],
         0)).

query(w(Ps, _, _, _, _, _), part(P)) :- memberchk(P-_, Ps).
query(w(_, Fs, _, _, _, _), feature(F, P)) :- member(F-P, Fs).
% As executor:world_query/2: node(P, P) stands for any feature of P.
query(w(_, _, Rs, _, _, _), related(Part, Prep, node(F, P))) :-
    member(r(Part, Prep, node(F1, P)), Rs),
    ( F == P -> true ; F1 == F ),
    !.
query(_, type(T)) :- memberchk(T, [bolt, nut, plate, pallet, disk]).
query(_, type_feature(F, T)) :- member(T-F, [bolt-head, nut-top]).
query(w(Ps, _, _, _, _, _), instance(P, T)) :- member(P-T, Ps).
query(w(_, _, _, H, _, _), held(P)) :- memberchk(P, H).
query(w(_, _, _, _, T, _), on_table(P)) :- memberchk(P, T).

% The camera sees nothing new (so an absent type stays absent).
vision(w(A, B, C, D, E, N0), w(A, B, C, D, E, N), []) :-
    N is N0 + 1.

resolve(Answers, W0, Fr0, F0, F, Fr, Out, W) :-
    with_dialogue(Answers, Out, D,
                  ( dialogue_port(D, P),
                    resolve_frame(resolver(P, query, vision, instances), F0,
                                  F, Fr0, Fr, W0-W) )).

% r(+Answers, +F0, -F, -Out)
r(Answers, F0, F, Out) :-
    world0(W0),
    frames_empty(Fr0),
    resolve(Answers, W0, Fr0, F0, F, _, Out, _).

r(F0, F) :-
    r("", F0, F, _).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

:- begin_tests(tasks_reference).

test(type_one_instance, [F == f(nut, [loc(of, nut, [])])]) :-
    r(f(nut, []), F).

test(type_several_asks, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    r("n\ny\n", f(bolt, []), F, Out),
    assertion(has(Out, "Do you mean the bolt1?(y/n)")),
    assertion(has(Out, "Do you mean the bolt2?(y/n)")).

test(type_several_first_yes, [F == f(bolt1, [loc(of, bolt1, [])])]) :-
    r("y\n", f(bolt, []), F, Out),
    assertion(\+ has(Out, "bolt2")).

test(type_several_all_declined,
     [error(tskmstr(frame_unclear("the bolt")))]) :-
    r("n\nn\n", f(bolt, []), _, _).

test(type_stack_first, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("", W0, Fr0, f(bolt2, []), _, Fr1, _, W1),
    frames_begin(Fr1, Fr2),
    resolve("", W1, Fr2, f(bolt, []), F, _, Out, _),
    assertion(\+ has(Out, "Do you mean")).

test(type_none_consults_vision,
     [error(tskmstr(no_frame("the disk")), seen([]))]) :-
    r(f(disk, []), _).

test(type_none_vision_once) :-
    world0(W0),
    frames_empty(Fr0),
    catch(resolve("", W0, Fr0, f(disk, []), _, _, _, _), _, true),
    % resolve/8 does not return W on error: count through a fresh run
    with_dialogue("", Out, D,
                  ( dialogue_port(D, P),
                    catch(resolve_frame(resolver(P, query, vision, instances),
                                        f(disk, []), _, Fr0, _, W0-_),
                          _, true) )),
    aggregate_all(count, sub_string(Out, _, _, _, "consulting Vision"), 1).

test(any_free_one_said, [F == f(bolt1, [loc(of, bolt1, [])])]) :-
    r("", f(bolt, [any]), F, Out),
    assertion(has(Out, "bolt: taking the bolt1")).

test(any_skips_held, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    world0(w(A, B, C, _, E, N)),
    frames_empty(Fr0),
    resolve("", w(A, B, C, [bolt1], E, N), Fr0, f(bolt, [any]), F, _, Out,
            _),
    assertion(has(Out, "taking the bolt2")).

test(any_skips_used_in_command, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("", W0, Fr0, f(bolt1, []), _, Fr1, _, W1),
    resolve("", W1, Fr1, f(bolt, [any]), F, _, _, _).

test(any_none_free, [error(tskmstr(no_free_instance("the bolt")))]) :-
    world0(w(A, B, C, _, E, N)),
    frames_empty(Fr0),
    resolve("", w(A, B, C, [bolt1, bolt2], E, N), Fr0, f(bolt, [any]), _,
            _, _, _).

test(ordinal_feature, [F == f(hole2, [loc(of, plate, [])])]) :-
    r(f(hole, [ord(2), loc(of, plate, [])]), F).

test(ordinal_feature_last, [F == f(hole3, [loc(of, plate, [])])]) :-
    r(f(hole, [ord(last), loc(of, plate, [])]), F).

test(ordinal_feature_missing,
     [error(tskmstr(no_ordinal(5, "the hole of the plate")))]) :-
    r(f(hole, [ord(5), loc(of, plate, [])]), _).

test(ordinal_instance, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    r(f(bolt, [ord(2)]), F).

test(ordinal_instance_first, [F == f(bolt1, [loc(of, bolt1, [])])]) :-
    r(f(bolt, [ord(1)]), F).

test(ordinal_instance_last, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    r(f(bolt, [ord(last)]), F).

test(ordinal_instance_missing,
     [error(tskmstr(no_ordinal(3, "the bolt")))]) :-
    r(f(bolt, [ord(3)]), _).

test(other_not_last_mentioned, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("", W0, Fr0, f(bolt1, []), _, Fr1, _, W1),
    frames_begin(Fr1, Fr2),
    resolve("", W1, Fr2, f(bolt, [other]), F, _, Out, _),
    assertion(\+ has(Out, "Do you mean")).

test(other_after_bolt2, [F == f(bolt1, [loc(of, bolt1, [])])]) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("", W0, Fr0, f(head, [loc(of, bolt2, [])]), _, Fr1, _, W1),
    frames_begin(Fr1, Fr2),
    resolve("", W1, Fr2, f(bolt, [other]), F, _, _, _).

test(other_single_instance, [error(tskmstr(no_other("the nut")))]) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("", W0, Fr0, f(nut, []), _, Fr1, _, W1),
    resolve("", W1, Fr1, f(nut, [other]), _, _, _, _).

test(narrow_in_slot,
     [F == f(bolt2, [loc(of, bolt2, [loc(in, slot2, [loc(of, pallet, [])])])])]) :-
    r("", f(bolt, [loc(in, slot2, [])]), F, Out),
    assertion(\+ has(Out, "Do you mean")).

test(narrow_feature_of_part_on_place,
     [F == f(head, [loc(of, bolt1, [loc(in, slot1, [loc(of, pallet, [])])])])]) :-
    r("", f(head, [loc(of, bolt, [loc(in, slot1, [])])]), F, Out),
    assertion(\+ has(Out, "Do you mean")).

test(narrow_nut_on_pallet,
     [F == f(nut, [loc(of, nut, [loc(on, pallet, [loc(of, pallet, [])])])])]) :-
    r(f(nut, [loc(on, pallet, [])]), F).

test(narrow_on_means_in,
     [F == f(bolt2, [loc(of, bolt2, [loc(in, slot2, [loc(of, pallet, [])])])])]) :-
    r(f(bolt, [loc(on, slot2, [])]), F).

test(narrow_none, [error(tskmstr(frame_disagrees(_)))]) :-
    r(f(bolt, [loc(on, plate, [])]), _).

test(on_the_table, [F == f(plate, [loc(of, plate, [loc(on, (table), [])])])]) :-
    r(f(plate, [loc(on, (table), [])]), F).

test(not_on_the_table, [error(tskmstr(frame_disagrees(_)))]) :-
    r(f(nut, [loc(on, (table), [])]), _).

test(plural_refused, [error(tskmstr(plural_reference("the bolt")))]) :-
    r(f(bolt, [all]), _).

test(both_refused, [error(tskmstr(plural_reference("the bolt")))]) :-
    r(f(bolt, [both]), _).

test(plural_message, [nondet]) :-
    message_to_codes(error(tskmstr(plural_reference("the bolt")), _), S),
    assertion(has(S, "the bolt: several parts cannot be meant here")).

test(named_part_unchanged, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    r(f(bolt2, []), F).

test(abstract_mode_keeps_types) :-
    world0(W0),
    frames_empty(Fr0),
    with_dialogue("", _, D,
                  ( dialogue_port(D, P),
                    resolve_frame(resolver(P, query, vision, abstract),
                                  f(nut, []), F, Fr0, _, W0-_) )),
    assertion(F == f(nut, [loc(of, nut, [])])).

test(distribute_direct_object,
     Ts == [com(v(find, []), nil, f(bolt1, []), nil),
            com(v(find, []), nil, f(bolt2, []), nil)]) :-
    world0(W0),
    distribute_template(resolver(none, query, vision, instances),
                        com(v(find, []), nil, f(bolt, [all]), nil), Ts, W0).

test(distribute_nested_goal,
     Ts == [com(v(move, []), nil, f(gripper, []),
                tskpln(nil, nil, [gl(to, head, [loc(of, bolt2, [])])]))]) :-
    world0(W0),
    distribute_template(resolver(none, query, vision, instances),
                        com(v(move, []), nil, f(gripper, []),
                            tskpln(nil, nil,
                                   [gl(to, head,
                                       [loc(of, bolt,
                                            [all, loc(in, slot2, [])])])])),
                        Ts0, W0),
    % narrowed to bolt2; the locative stays for the resolver to check
    Ts0 = [com(V, IO, DO, tskpln(nil, nil, [gl(to, head, [loc(of, P, _)])]))],
    Ts = [com(V, IO, DO, tskpln(nil, nil, [gl(to, head, [loc(of, P, [])])]))].

test(distribute_both_not_two, [error(tskmstr(not_two("the nut", 1)))]) :-
    world0(W0),
    distribute_template(resolver(none, query, vision, instances),
                        com(v(find, []), nil, f(nut, [both]), nil), _, W0).

% 'put the nut next to them' (them = both bolts): one nut cannot go to
% each bolt; the gripper can ('move the gripper 2 inches above them').
test(distribute_goal_of_one_part_refused,
     [error(tskmstr(one_part_many_goals(nut, bolt)))]) :-
    world0(W0),
    distribute_template(resolver(none, query, vision, instances),
                        com(v(put, []), nil, f(nut, []),
                            tskpln(nil, nil, [gl(rel(beside, clearance), bolt,
                                                 [both])])), _, W0).

test(distribute_goal_of_the_gripper,
     Ts == [com(V, nil, f(gripper, []), tskpln(nil, nil, [G1])),
            com(V, nil, f(gripper, []), tskpln(nil, nil, [G2]))]) :-
    world0(W0),
    V = v(move, []),
    G1 = gl(rel(above, dist(2, inches)), bolt1, []),
    G2 = gl(rel(above, dist(2, inches)), bolt2, []),
    distribute_template(resolver(none, query, vision, instances),
                        com(V, nil, f(gripper, []),
                            tskpln(nil, nil, [gl(rel(above, dist(2, inches)),
                                                 bolt, [both])])), Ts, W0).

test(distribute_respectively_kth,
     Ts == [com(v(put, []), nil, f(bolt2, []),
                tskpln(nil, nil, [gl(into, slot2, [])]))]) :-
    world0(W0),
    distribute_template(resolver(none, query, vision, instances),
                        com(v(put, []), nil,
                            f(bolt, [both, respectively(2, 2)]),
                            tskpln(nil, nil, [gl(into, slot2, [])])), Ts, W0).

test(distribute_respectively_count_differs,
     [error(tskmstr(not_respectively("the bolt", 2, 3)))]) :-
    world0(W0),
    distribute_template(resolver(none, query, vision, instances),
                        com(v(put, []), nil,
                            f(bolt, [all, respectively(1, 3)]),
                            tskpln(nil, nil, [gl(into, slot2, [])])), _, W0).

test(distribute_none_is_unchanged, Ts == [T]) :-
    world0(W0),
    T = com(v(find, []), nil, f(bolt2, []), nil),
    distribute_template(resolver(none, query, vision, instances), T, Ts, W0).

test(relative_goal_form,
     A == move_rel(f(gripper, []), f(nut, []), v(0, 0, 50))) :-
    primitive_action(com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl(rel(above, dist(50, mm)), nut,
                                              [])])), A).

test(relative_goal_inches_left,
     A =@= move_rel(f(gripper, []), f(nut, []), v(0, 25.4, 0))) :-
    primitive_action(com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl(rel(left_of, dist(1, inch)), nut,
                                              [])])), A0),
    A0 = move_rel(F, T, v(X, Y, Z)),
    X =:= 0, Z =:= 0,
    A = move_rel(F, T, v(0, Y, 0)),
    assertion(abs(Y - 25.4) < 1.0e-9).

test(relative_goal_default_clearance,
     A == move_rel(f(gripper, []), f(nut, []), v(0, 0, -50))) :-
    relative_clearance(50),
    primitive_action(com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl(rel(below, clearance), nut,
                                              [])])), A).

% beside: the direction is the executor's (towards the moving frame),
% the distance the clearance added to the sizes, or as said.
test(relative_goal_beside_default,
     A == move_rel(f(gripper, []), f(nut, []), beside(clearance))) :-
    primitive_action(com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl(rel(beside, clearance), nut,
                                              [])])), A).

test(relative_goal_beside_distance,
     A == move_rel(f(gripper, []), f(nut, []), beside(80))) :-
    primitive_action(com(v(move, []), nil, f(gripper, []),
                         tskpln(nil, nil, [gl(rel(beside, dist(80, mm)),
                                              nut, [])])), A).

:- end_tests(tasks_reference).

message_to_codes(E, S) :-
    message_to_codes(E, [], Codes),
    string_codes(S, Codes).

message_to_codes(E, _, Codes) :-
    phrase(prolog:message(E), Lines),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

% Issue 13, reference across a dialogue: a part named with a reference
% marker stands for its type (one-anaphora), and an answer to `Do you
% mean ...?(y/n)` may name or pick a candidate.
:- begin_tests(tasks_reference_discourse).

test(other_of_a_part_is_of_its_type, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    r(f(bolt1, [other]), F).

test(other_of_a_part_excludes_it_not_the_stack,
     [F == f(bolt1, [loc(of, bolt1, [])])]) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("", W0, Fr0, f(bolt1, []), _, Fr1, _, W1),
    resolve("", W1, Fr1, f(bolt2, [other]), F, _, _, _).

test(ordinal_of_a_part_is_of_its_type,
     [F == f(bolt1, [loc(of, bolt1, [])])]) :-
    r(f(bolt2, [ord(1)]), F).

test(a_part_without_marker_stays, [F == f(bolt2, [loc(of, bolt2, [])])]) :-
    r(f(bolt2, []), F).

test(answer_picks_a_candidate,
     [forall(member(A-P, ["bolt2\n"-bolt2, "the bolt2\n"-bolt2,
                          "the first one.\n"-bolt1, "the second\n"-bolt2,
                          "2\n"-bolt2, "the other one\n"-bolt2,
                          "bolt 2\n"-bolt2, "the last one\n"-bolt2])),
      F == f(P, [loc(of, P, [])])]) :-
    r(A, f(bolt, []), F, Out),
    assertion(\+ has(Out, "Do you mean the bolt2")),
    assertion(has(Out, "answer: the ")).

test(answer_picks_the_part_of_a_feature,
     [F == f(head, [loc(of, bolt2, [])])]) :-
    r("bolt2\n", f(head, []), F, Out),
    assertion(has(Out, "Do you mean the head of the bolt1?(y/n)")).

% The answer names a candidate but the question asked is about another:
% the choice is remembered as a confirmed reading, as a yes is.
test(answer_pick_is_confirmed) :-
    world0(W0),
    frames_empty(Fr0),
    resolve("bolt2\n", W0, Fr0, f(head, []), _, Fr1, _, W1),
    frames_begin(Fr1, Fr2),
    resolve("y\n", W1, Fr2, f(head, []), F, _, Out, _),
    assertion(F == f(head, [loc(of, bolt2, [])])),
    assertion(\+ has(Out, "Meaning Unclear")).

test(answer_not_a_candidate_abandons,
     [error(tskmstr(frame_unclear("the bolt")))]) :-
    % the port of a collector answers a choice it cannot read with no
    world0(W0),
    frames_empty(Fr0),
    port_collector([pick(nut), no], P),
    resolve_frame(resolver(P, query, vision, instances), f(bolt, []), _,
                  Fr0, _, W0-_).

% A port that does not answer choices is asked the y/n question.
test(choice_falls_back_to_yn, [A == yes]) :-
    port_ask_choice(plunit_tasks_reference_discourse:yn_only_port,
                    "Do you mean the bolt1?(y/n)", [bolt1, bolt2], bolt1, A).

yn_only_port(question(yn(_), yes)).

test(choice_answer_forms) :-
    Cs = [bolt1, bolt2],
    assertion(choice_answer("BOLT2.", Cs, bolt1, bolt2)),
    assertion(choice_answer("number 2", Cs, bolt1, bolt2)),
    assertion(choice_answer("the first", Cs, bolt2, bolt1)),
    assertion(choice_answer("the other", Cs, bolt2, bolt1)),
    assertion(\+ choice_answer("3", Cs, bolt1, _)),
    assertion(\+ choice_answer("the third one", Cs, bolt1, _)),
    assertion(\+ choice_answer("find the plate.", Cs, bolt1, _)),
    assertion(\+ choice_answer("the other", [a, b, c], a, _)),
    assertion(\+ choice_answer("", Cs, bolt1, _)).

:- end_tests(tasks_reference_discourse).

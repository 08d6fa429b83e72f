/*  Frame resolution (thesis 5.5): the four tests, the dialogue stack,
    Meaning Unclear and Assuming you mean, vision consultation; on a
    small stand-in world so each rule is seen alone.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/tasks/frames').
:- use_module('../../prolog/tasks/port').
:- use_module('../fixtures/dialogue_fixture').

% w(Parts, Feature-Part pairs, related(Part, Prep, Node) facts, Seen)
% Seen counts the vision consultations.
world0(w([box, pallet, bolt, bolt2, gripper],
         [top-box, bottom-box, top-pallet, head-bolt, head-bolt2,
          shaft-bolt, gripper-gripper],
         [r(box, on, node(top, pallet))],
         0)).

query(w(Ps, _, _, _), part(P)) :- memberchk(P, Ps).
query(w(_, Fs, _, _), feature(F, P)) :- member(F-P, Fs).
query(w(_, _, Rs, _), related(Part, Prep, Node)) :-
    memberchk(r(Part, Prep, Node), Rs).
% The object library: nails and screws have heads; no nail is in the cell.
query(_, type(T)) :- memberchk(T, [nail, screw]).
query(_, type_feature(F, T)) :- member(T-F, [nail-head, nail-tip, screw-head]).

% The camera sees a disk.
vision(w(Ps, Fs, Rs, N0), w([disk|Ps], [grasp_point-disk|Fs], Rs, N),
       [seen(2, object(1, 'DISK', 10, 20, 0), disk)]) :-
    N is N0 + 1.

% resolve(+Answers, +Frames0, +F0, -F, -Frames, -Out, -World)
resolve(Answers, Fr0, F0, F, Fr, Out, W) :-
    world0(W0),
    with_dialogue(Answers, Out, D,
                  ( dialogue_port(D, P),
                    resolve_frame(resolver(P, query, vision, instances), F0,
                                  F, Fr0, Fr, W0-W) )).

r(F0, F) :-
    frames_empty(Fr0),
    resolve("", Fr0, F0, F, _, _, _).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

:- begin_tests(tasks_frames).

test(part_alone, [F == f(box, [loc(of, box, [])])]) :-
    r(f(box, []), F).

test(part_with_locatives,
     [F == f(box, [loc(of, box, [loc(on, top, [loc(of, pallet, [])])])])]) :-
    r(f(box, [loc(on, top, [loc(of, pallet, [])])]), F).

test(resolution_is_idempotent) :-
    forall(member(F0, [f(box, []),
                       f(box, [loc(on, top, [loc(of, pallet, [])])]),
                       f(top, [loc(of, box, [])]),
                       f(bottom, [loc(of, box, [loc(on, top,
                                                    [loc(of, pallet, [])])])])]),
           ( r(F0, F1),
             r(F1, F2),
             assertion(F1 == F2) )).

test(part_with_wrong_locatives,
     [error(tskmstr(frame_disagrees(_)))]) :-
    r(f(box, [loc(on, head, [loc(of, bolt, [])])]), _).

test(feature_with_one_locative, [F == f(top, [loc(of, box, [])])]) :-
    r(f(top, [loc(of, box, [])]), F).

test(feature_on_part_preposition, [F == f(head, [loc(of, bolt2, [])])]) :-
    r(f(head, [loc(on, bolt2, [])]), F).

test(feature_with_successive_locatives,
     [F == f(bottom, [loc(of, box,
                          [loc(on, top, [loc(of, pallet, [])])])])]) :-
    r(f(bottom, [loc(of, box, [loc(on, top, [loc(of, pallet, [])])])]), F).

test(unique_feature_needs_no_question,
     [F-Out == f(shaft, [loc(of, bolt, [])])-""]) :-
    frames_empty(Fr0),
    resolve("", Fr0, f(shaft, []), F, _, Out, _).

test(adjectives_other_than_locatives_are_ignored,
     [F == f(box, [loc(of, box, [])])]) :-
    r(f(box, [adj1(red)]), F).

test(ambiguous_feature_asks_each_candidate_in_turn,
     [F == f(head, [loc(of, bolt2, [])])]) :-
    frames_empty(Fr0),
    resolve("n\ny\n", Fr0, f(head, []), F, _, Out, _),
    assertion(has(Out,
        "* Meaning Unclear: Do you mean the head of the bolt?(y/n)n")),
    assertion(has(Out,
        "* Meaning Unclear: Do you mean the head of the bolt2?(y/n)y")).

test(all_readings_declined, [error(tskmstr(frame_unclear(_)))]) :-
    frames_empty(Fr0),
    resolve("n\nn\n", Fr0, f(head, []), _, _, _, _).

test(confirmed_reading_then_assuming_you_mean,
     [F2 == f(head, [loc(of, bolt2, [])])]) :-
    frames_empty(Fr0),
    resolve("n\ny\n", Fr0, f(head, []), _, Fr1a, _, _),
    frames_begin(Fr1a, Fr1),            % the next command
    resolve("y\n", Fr1, f(head, []), F2, _, Out, _),
    assertion(has(Out, "* Assuming you mean the head of the bolt2?(y/n)y")),
    assertion(\+ has(Out, "Meaning Unclear")).

test(declined_assumption_asks_the_others,
     [F2 == f(head, [loc(of, bolt, [])])]) :-
    frames_empty(Fr0),
    resolve("n\ny\n", Fr0, f(head, []), _, Fr1a, _, _),
    frames_begin(Fr1a, Fr1),
    resolve("n\ny\n", Fr1, f(head, []), F2, _, Out, _),
    assertion(has(Out, "Assuming you mean the head of the bolt2?(y/n)n")),
    assertion(has(Out, "Meaning Unclear: Do you mean the head of the bolt?(y/n)y")).

test(dialogue_stack_resolves_without_question,
     [F-Out == f(head, [loc(of, bolt2, [])])-""]) :-
    frames_empty(Fr0),
    resolve("", Fr0, f(bolt2, []), _, Fr1, _, _),
    resolve("", Fr1, f(head, []), F, _, Out, _).

test(stack_holds_recent_frames_first,
     [Stack == [f(top, [loc(of, box, [])]), f(pallet, [loc(of, pallet, [])])]]) :-
    frames_empty(Fr0),
    resolve("", Fr0, f(pallet, []), _, Fr1, _, _),
    resolve("", Fr1, f(top, [loc(of, box, [])]), _, Fr2, _, _),
    frames_stack(Fr2, Stack).

test(unknown_noun_consults_vision_once,
     [F-N == f(grasp_point, [loc(of, disk, [])])-1]) :-
    frames_empty(Fr0),
    resolve("", Fr0, f(grasp_point, [loc(on, disk, [])]), F, _, Out, W),
    W = w(_, _, _, N),
    assertion(has(Out, "* consulting Vision System")).

test(known_noun_does_not_consult_vision, [N == 0]) :-
    frames_empty(Fr0),
    resolve("", Fr0, f(box, []), _, _, _, w(_, _, _, N)).

test(noun_nowhere_fails_after_vision, [error(tskmstr(no_frame("the widget")))]) :-
    r(f(widget, []), _).

% The part that is missing is named, not the whole phrase.
test(missing_part_is_named, [error(tskmstr(no_frame("the bolt9")))]) :-
    r(f(head, [loc(of, bolt9, [])]), _).

test(sightings_kept_in_frames, [Seen == [seen(2, object(1, 'DISK', 10, 20, 0),
                                              disk)]]) :-
    frames_empty(Fr0),
    resolve("", Fr0, f(disk, []), _, Fr, _, _),
    frames_seen(Fr, Seen).

% Once per command: the same frame again is not resolved (nor asked
% about) again; frames_begin starts a new command.
test(frame_resolved_once_per_command, [N-M == 1-0]) :-
    frames_empty(Fr0),
    resolve("n\ny\n", Fr0, f(head, []), F1, Fr1, _, _),
    resolve("", Fr1, f(head, []), F2, Fr2, Out, _),
    assertion(F1 == F2),
    assertion(\+ has(Out, "Meaning Unclear")),
    frames_resolutions(Fr2, N),
    frames_begin(Fr2, Fr3),
    frames_resolutions(Fr3, M).

% The event port with no REPL: the questions are events answered by the
% collector, the notes are events.
test(events_through_the_port) :-
    world0(W0),
    frames_empty(Fr0),
    port_collector([no, yes], P),
    resolve_frame(resolver(P, query, vision, instances), f(head, []), F,
                  Fr0, _, W0-_),
    assertion(F == f(head, [loc(of, bolt2, [])])),
    port_events(P, Es),
    % a question about one of several candidates: a choice (the answer
    % may name another: port_ask_choice/5), worded as the y/n question
    assertion(Es == [question(choice("Meaning Unclear: Do you mean the head \c
                                      of the bolt?(y/n)", [bolt, bolt2],
                                     bolt), no),
                     question(choice("Meaning Unclear: Do you mean the head \c
                                      of the bolt2?(y/n)", [bolt, bolt2],
                                     bolt2), yes)]).

% Teach time: no nail in the cell, the object library has nails.
test(abstract_frame_against_the_object_library) :-
    world0(W0),
    frames_empty(Fr0),
    port_collector([], P),
    resolve_frame(resolver(P, query, vision, abstract),
                  f(tip, [loc(of, nail, [])]), F, Fr0, _, W0-W),
    assertion(F == f(tip, [loc(of, nail, [])])),
    assertion(W == W0),
    port_events(P, Es),
    assertion(Es == [unverified("the tip of the nail")]).

test(abstract_feature_asks_among_types) :-
    world0(W0),
    frames_empty(Fr0),
    port_collector([no, yes], P),
    W1 = w([], [], [], 0),
    _ = W0,
    resolve_frame(resolver(P, query, vision, abstract), f(head, []), F,
                  Fr0, _, W1-_),
    assertion(F == f(head, [loc(of, screw, [])])),
    port_events(P, Es),
    assertion(memberchk(question(choice("Meaning Unclear: Do you mean the \c
                                         head of the nail?(y/n)",
                                         [nail, screw], nail), no), Es)).

test(instances_mode_does_not_use_the_library,
     [error(tskmstr(no_frame("the nail")))]) :-
    world0(W0),
    frames_empty(Fr0),
    port_collector([], P),
    resolve_frame(resolver(P, query, vision, instances),
                  f(tip, [loc(of, nail, [])]), _, Fr0, _, W0-_).

test(template_resolves_objects_and_goals_not_units,
     [T == com(v(move, []), f(box, [loc(of, box, [])]), f(inches, [adj2(5)]),
               tskpln([], [], [gl(to, top, [loc(of, pallet, [])])]))]) :-
    world0(W0),
    frames_empty(Fr0),
    with_dialogue("", _, _, resolve_template(
        frame_cell(none, query, vision),
        com(v(move, []), f(box, []), f(inches, [adj2(5)]),
            tskpln([], [], [gl(to, top, [loc(of, pallet, [])])])),
        T, Fr0, _, W0-_)).

test(assign_label_left_alone,
     [T == com(v(assign, []), nil, f(safe_place, []),
               tskpln([], [], [gl1(to, dim7(17, 0, 0, 0, 0, 0, 0))]))]) :-
    world0(W0),
    frames_empty(Fr0),
    T0 = com(v(assign, []), nil, f(safe_place, []),
             tskpln([], [], [gl1(to, dim7(17, 0, 0, 0, 0, 0, 0))])),
    with_dialogue("", _, _, resolve_template(
        frame_cell(none, query, vision), T0, T, Fr0, _, W0-_)).

:- end_tests(tasks_frames).

/*  Frame resolution (thesis 5.5): the four tests, the dialogue stack,
    Meaning Unclear and Assuming you mean, vision consultation; on a
    small stand-in world so each rule is seen alone.
*/
:- use_module(library(plunit)).
:- use_module(library(memfile)).
:- use_module('../prolog/repl/dialogue').
:- use_module('../prolog/tasks/frames').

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

% The camera sees a disk.
vision(w(Ps, Fs, Rs, N0), w([disk|Ps], [grasp_point-disk|Fs], Rs, N)) :-
    N is N0 + 1.

% resolve(+Answers, +Frames0, +F0, -F, -Frames, -Out, -World)
resolve(Answers, Fr0, F0, F, Fr, Out, W) :-
    world0(W0),
    with_dialogue(Answers, Out, D,
                  resolve_frame(frame_cell(D, query, vision), F0, F,
                                Fr0, Fr, W0-W)).

with_dialogue(Answers, Out, D, Goal) :-
    new_memory_file(M),
    setup_call_cleanup(
        ( open_string(Answers, In), open_memory_file(M, write, OutS) ),
        ( dialogue_open([in(In), out(OutS), mode(batch)], D),
          call(Goal)
        ),
        ( close(In), close(OutS) )),
    memory_file_to_string(M, Out),
    free_memory_file(M).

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
    resolve("n\ny\n", Fr0, f(head, []), _, Fr1, _, _),
    resolve("y\n", Fr1, f(head, []), F2, _, Out, _),
    assertion(has(Out, "* Assuming you mean the head of the bolt2?(y/n)y")),
    assertion(\+ has(Out, "Meaning Unclear")).

test(declined_assumption_asks_the_others,
     [F2 == f(head, [loc(of, bolt, [])])]) :-
    frames_empty(Fr0),
    resolve("n\ny\n", Fr0, f(head, []), _, Fr1, _, _),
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

test(template_resolves_objects_and_goals_not_units,
     [T == com(v(move, []), f(box, [loc(of, box, [])]), f(inches, [adj2(5)]),
               tskpln([], [], [gl(to, top, [loc(of, pallet, [])])]))]) :-
    world0(W0),
    frames_empty(Fr0),
    with_dialogue("", _, D, resolve_template(
        frame_cell(D, query, vision),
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
    with_dialogue("", _, D, resolve_template(
        frame_cell(D, query, vision), T0, T, Fr0, _, W0-_)).

:- end_tests(tasks_frames).

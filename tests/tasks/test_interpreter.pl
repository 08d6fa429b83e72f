/*  The meta-interpreter over a task library value (thesis 5.5), with
    stand-in primitives that record what they did in the state: the
    whole command is planned first (a raised error means nothing ran),
    then executed step by step.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/tasks/interpreter').
:- use_module('../../prolog/tasks/task_library').

% Stand-in primitives: `do X` appends X to the state (a list, newest
% first); `boom X` raises; `stop` fails logically (which a primitive
% must never do: the interpreter then treats it as an error path too).
prims(form, T, T) :-
    T = com(v(V, _), _, _, _),
    memberchk(V, [do, boom]).
prims(begin, S, S).
prims(resolve, T, T, S, S).
prims(plan, com(v(do, _), _, f(X, _), _), S0, [X|S0], do(X)).
prims(plan, com(v(boom, _), _, f(X, _), _), _, _, _) :-
    throw(error(tskmstr(exploded(X)), _)).
prims(run, do(X), S0, done([X|S0])).
prims(keep, S, _, S).

t(Verb, X, com(v(Verb, []), nil, f(X, []), tskpln([], [], []))).

task(Verb, X, Body, task(Head, Body, [])) :-
    t(Verb, X, Head).

lib(Tasks, Lib) :-
    task_library_empty(L0),
    foldl([T, A0, A]>>task_library_add(T, A0, A), Tasks, L0, Lib).

run(Tasks, Goal, S, Outcome) :-
    run(Tasks, Goal, S, Outcome, _).
run(Tasks, Goal, S, Outcome, Trace) :-
    lib(Tasks, Lib),
    interpreter_env(Lib, prims, [max_depth(50)], Env),
    interpret(Goal, Env, [], S, Outcome, Trace).

:- begin_tests(tasks_interpreter).

test(primitive_runs, [S-O == [a]-ok]) :-
    t(do, a, G),
    run([], G, S, O).

test(unknown_verb_is_a_result, [O == unknown_task(grasp, G)]) :-
    t(grasp, a, G),
    run([], G, _, O).

test(known_verb_without_matching_head_is_unknown_at_top,
     [O == unknown_task(grasp, G)]) :-
    t(do, x, D),
    task(grasp, bolt, [D], T),
    t(grasp, nut, G),
    run([T], G, _, O).

test(body_runs_in_order, [S-O == [c, b, a]-ok]) :-
    t(do, a, A), t(do, b, B), t(do, c, C),
    task(three, x, [A, B, C], T),
    t(three, x, G),
    run([T], G, S, O).

test(head_unification_binds_body, [S == [plate, bolt7]]) :-
    t(do, X, D1), t(do, plate, D2),
    task(grasp, X, [D1, D2], T),
    t(grasp, bolt7, G),
    run([T], G, S, ok).

test(nested_tasks_expand_depth_first, [S == [c, b, a]]) :-
    t(do, a, A), t(do, b, B), t(do, c, C),
    t(inner, x, I),
    task(inner, x, [B], TI),
    task(outer, x, [A, I, C], TO),
    t(outer, x, G),
    run([TO, TI], G, S, ok).

test(clauses_tried_in_order, [S == [first]]) :-
    t(do, first, D1), t(do, second, D2),
    task(pick, x, [D1], T1),
    task(pick, x, [D2], T2),
    t(pick, x, G),
    run([T1, T2], G, S, ok).

test(second_clause_when_first_head_differs, [S == [second]]) :-
    t(do, first, D1), t(do, second, D2),
    task(pick, a, [D1], T1),
    task(pick, b, [D2], T2),
    t(pick, b, G),
    run([T1, T2], G, S, ok).

% A clause whose body calls a task with no matching clause fails before
% anything moved; the next clause is tried, as Prolog would.
test(alternative_after_pure_failure, [S == [second]]) :-
    t(never, nomatch, N), t(never, other, NT),
    t(do, second, D2),
    task(never, other, [], TN),
    task(pick, x, [N], T1),
    task(pick, x, [D2], T2),
    t(pick, x, G),
    _ = NT,
    run([TN, T1, T2], G, S, ok).

test(cut_commits_to_clause, [S-O == []-failed(no_solution(G))]) :-
    t(never, nomatch, N), t(never, other, NT), t(do, second, D2),
    task(never, other, [], TN),
    task(pick, x, [!, N], T1),
    task(pick, x, [D2], T2),
    t(pick, x, G),
    _ = NT,
    run([TN, T1, T2], G, S, O).

test(cut_is_local_to_its_clause, [S == [second]]) :-
    % inner's cut commits inner, not outer: when outer's first clause
    % then fails (before anything moved), outer's second clause runs.
    t(never, nomatch, N), t(never, other, NT), t(do, second, D2),
    task(never, other, [], TN),
    t(inner, x, I),
    task(inner, x, [!], TI1),
    task(inner, x, [], TI2),
    task(outer, x, [I, N], TO1),
    task(outer, x, [D2], TO2),
    t(outer, x, G),
    _ = NT,
    run([TN, TI1, TI2, TO1, TO2], G, S, ok).

test(cut_prunes_alternatives_of_earlier_goals,
     [O == failed(no_solution(G))]) :-
    % outer: inner, !, never.  Without the cut, inner's second clause
    % and then outer's second clause would be tried.
    t(never, nomatch, N), t(never, other, NT), t(do, second, D2),
    task(never, other, [], TN),
    t(inner, x, I),
    task(inner, x, [], TI1),
    task(inner, x, [], TI2),
    task(outer, x, [I, !, N], TO1),
    task(outer, x, [D2], TO2),
    t(outer, x, G),
    _ = NT,
    run([TN, TI1, TI2, TO1, TO2], G, _, O).

% Recursion: count down a list held in the frame's adjective list; the
% base case comes first and cuts.
test(recursion_with_cut, [S == [c, b, a]]) :-
    Base = task(com(v(each, []), nil, f(list, []), tskpln([], [], [])),
                [!], []),
    Step = task(com(v(each, []), nil, f(list, [H|Tl]), tskpln([], [], [])),
                [ com(v(do, []), nil, f(H, []), tskpln([], [], [])),
                  com(v(each, []), nil, f(list, Tl), tskpln([], [], []))
                ], []),
    run([Base, Step],
        com(v(each, []), nil, f(list, [a, b, c]), tskpln([], [], [])),
        S, ok).

test(runaway_recursion_is_an_error,
     [O = failed(error(tskmstr(task_depth_exceeded(50, _)), _))]) :-
    t(loop, x, L),
    task(loop, x, [L], T),
    run([T], L, _, O).

% Planned first: the error of the third step means none ran.
test(first_error_stops_the_plan_nothing_runs,
     [S-O = []-failed(error(tskmstr(step_failed(3, _, in(four, 3),
                                        error(tskmstr(exploded(c)), _))),
                            _))]) :-
    t(do, a, A), t(do, b, B), t(boom, c, C), t(do, d, D),
    task(four, x, [A, B, C, D], T),
    t(four, x, G),
    run([T], G, S, O).

test(unknown_verb_inside_body_stops_before_anything_runs,
     [S-O == []-unknown_task(grasp, Gr)]) :-
    t(do, a, A), t(grasp, bolt, Gr), t(do, d, D),
    task(insert, x, [A, Gr, D], T),
    t(insert, x, G),
    run([T], G, S, O).

% The steps planned in a clause that then fails are dropped (nothing
% has moved): the next clause is planned instead, as Prolog would.
test(alternative_after_planned_step_drops_its_steps,
     [S-O == [b]-ok]) :-
    t(do, a, A), t(never, nomatch, N), t(never, other, NT), t(do, b, B),
    task(never, other, [], TN),
    task(pick, x, [A, N], T1),
    task(pick, x, [B], T2),
    t(pick, x, G),
    _ = NT,
    run([TN, T1, T2], G, S, O).

test(partial_state_from_primitive,
     [S-O == [half]-failed(jammed)]) :-
    task_library_empty(Lib),
    interpreter_env(Lib, partial_prims, [], Env),
    t(do, a, G),
    interpret(G, Env, [], S, O).

partial_prims(form, T, T).
partial_prims(begin, S, S).
partial_prims(resolve, T, T, S, S).
partial_prims(plan, T, S, S, T).
partial_prims(run, _, _, partial(jammed, [half])).
partial_prims(keep, S, _, S).

test(trace_lists_expansions, [Trace == [call(0, G), primitive(1, A)]]) :-
    t(do, a, A),
    task(one, x, [A], T),
    t(one, x, G),
    run([T], G, _, ok, Trace).

test(interrupt_stops_command_and_says_what_was_done,
     [S-O = [a]-failed(error(tskmstr(execution_failed(2, _, in(two, 2),
                                                      interrupted, [_], [_])),
                             _))]) :-
    t(do, a, A), t(stop, b, B),
    lib([task(com(v(two, []), nil, nil, tskpln([], [], [])), [A, B], [])],
        Lib),
    interpreter_env(Lib, int_prims, [], Env),
    interpret(com(v(two, []), nil, nil, tskpln([], [], [])), Env, [], S, O).

int_prims(form, T, T) :-
    T = com(v(V, _), _, _, _),
    memberchk(V, [do, stop]).
int_prims(begin, S, S).
int_prims(resolve, T, T, S, S).
int_prims(plan, T, S, S, T).
int_prims(run, com(v(do, _), _, f(X, _), _), S0, done([X|S0])).
int_prims(run, com(v(stop, _), _, _, _), _, _) :-
    throw(interrupted).
int_prims(keep, S, _, S).

test(non_template_is_a_type_error, [error(type_error(_, _))]) :-
    task_library_empty(Lib),
    interpreter_env(Lib, prims, [], Env),
    interpret(hello, Env, [], _, _).

test(unknown_verb_before_any_resolution, [O-R == unknown_task(grasp, G)-[]]) :-
    task_library_empty(Lib),
    nb_setval(resolved, []),
    interpreter_env(Lib, count_prims, [], Env),
    t(grasp, bolt, G),
    interpret(G, Env, [], _, O),
    nb_getval(resolved, R).

count_prims(form, T, T) :-
    T = com(v(do, _), _, _, _).
count_prims(begin, S, S).
count_prims(resolve, T, T, S, S) :-
    nb_getval(resolved, R),
    nb_setval(resolved, [T|R]).
count_prims(plan, T, S, S, T).
count_prims(run, _, S, done(S)).
count_prims(keep, S, _, S).

test(plan_only_runs_nothing, [S-O == [a]-ok]) :-
    lib([], Lib),
    interpreter_env(Lib, prims, [plan_only(true)], Env),
    t(do, a, G),
    nb_setval(ran, no),
    interpret(G, Env, [], S, O).

test(compound_planned_whole_before_first_step,
     [S-O = []-failed(error(tskmstr(step_failed(2, _, top, _)), _))]) :-
    lib([], Lib),
    interpreter_env(Lib, prims, [], Env),
    t(do, a, A), t(boom, b, B),
    interpret_command([A, B], Env, [], S, O, _).

test(execution_failure_names_done_and_not_done,
     [S-O = [a]-failed(error(tskmstr(execution_failed(2, _, top, jam, [_],
                                                      [_, _])), _))]) :-
    lib([], Lib),
    interpreter_env(Lib, jam_prims, [], Env),
    t(do, a, A), t(do, jam, J), t(do, c, C),
    interpret_command([A, J, C], Env, [], S, O, report(_, Steps, Done)),
    assertion(length(Steps, 3)),
    assertion(length(Done, 1)).

% A step that moved the arm before it failed counts as done.
test(partial_step_counts_as_done,
     [S-O = [half, a]-failed(error(tskmstr(execution_failed(2, _, top, jam,
                                                          [_, _], [_])),
                                   _))]) :-
    lib([], Lib),
    interpreter_env(Lib, half_prims, [], Env),
    t(do, a, A), t(do, half, H), t(do, c, C),
    interpret_command([A, H, C], Env, [], S, O, _).

half_prims(form, T, T).
half_prims(begin, S, S).
half_prims(resolve, T, T, S, S).
half_prims(plan, com(_, _, f(X, _), _), S, S, X).
half_prims(run, half, S, partial(jam, [half|S])) :- !.
half_prims(run, X, S, done([X|S])).
half_prims(keep, S, _, S).

jam_prims(form, T, T).
jam_prims(begin, S, S).
jam_prims(resolve, T, T, S, S).
jam_prims(plan, com(_, _, f(X, _), _), S, S, X).
jam_prims(run, jam, _, _) :-
    throw(jam).
jam_prims(run, X, S, done([X|S])).
jam_prims(keep, S, _, S).


% A plan made once (interpret_plan/4) runs as the command planned and
% run at once does, and only on the state it was made on.
test(plan_then_run_as_planned, [true(R1-S1-O1 =@= R2-S2-O2)]) :-
    t(do, a, A), t(do, b, B),
    task(two, x, [A, B], T),
    t(two, x, G),
    lib([T], Lib),
    interpreter_env(Lib, prims, [], Env),
    interpret_command([G], Env, [z], S1, O1, R1),
    interpret_plan([G], Env, [z], Plan),
    interpret_command(planned(Plan), Env, [z], S2, O2, R2),
    S2 == [b, a, z].

test(plan_of_another_state_is_refused,
     [error(domain_error(plan_of_state, _))]) :-
    t(do, a, G),
    lib([], Lib),
    interpreter_env(Lib, prims, [], Env),
    interpret_plan([G], Env, [z], Plan),
    interpret_command(planned(Plan), Env, [y], _, _, _).

test(plan_fails_for_what_does_not_plan, [fail]) :-
    t(boom, a, G),
    lib([], Lib),
    interpreter_env(Lib, prims, [], Env),
    interpret_plan([G], Env, [], _).

test(plan_fails_for_an_unknown_verb, [fail]) :-
    t(grasp, a, G),
    lib([], Lib),
    interpreter_env(Lib, prims, [], Env),
    interpret_plan([G], Env, [], _).

%   The optional `within`: a primitive of a task's body is planned as
%   within(Verbs, Action), Verbs the enclosing tasks' verbs innermost
%   first; one typed as the command is planned as it is.
test(body_primitive_planned_within_its_verbs,
     [S-O == [top(a), in([inner, outer], b)]-ok]) :-
    t(do, a, A), t(do, b, B),
    t(inner, x, GI),
    task(inner, x, [B], TI),
    task(outer, x, [GI], TO),
    t(outer, x, GO),
    lib([TI, TO], Lib),
    interpreter_env(Lib, within_prims, [], Env),
    interpret(GO, Env, [], S1, O1),
    assertion(O1 == ok),
    interpret(A, Env, S1, S, O).

within_prims(form, T, T) :-
    T = com(v(do, _), _, _, _).
within_prims(begin, S, S).
within_prims(resolve, T, T, S, S).
within_prims(plan, within(Vs, com(_, _, f(X, _), _)), S, S, in(Vs, X)).
within_prims(plan, com(_, _, f(X, _), _), S, S, top(X)).
within_prims(within, Vs, A, within(Vs, A)).
within_prims(run, Step, S0, done([Step|S0])).
within_prims(keep, S, _, S).

:- end_tests(tasks_interpreter).

:- begin_tests(tasks_library).

test(add_keeps_order_per_verb, [Heads == [a, b, c]]) :-
    task(pick, a, [], T1), task(pick, b, [], T2), task(pick, c, [], T3),
    lib([T1, T2, T3], Lib),
    task_library_verb_tasks(Lib, pick, Ts),
    findall(X, member(task(com(_, _, f(X, _), _), _, _), Ts), Heads).

test(verbs_in_order_of_first_task, [Vs == [pick, grasp]]) :-
    task(pick, a, [], T1), task(grasp, b, [], T2), task(pick, c, [], T3),
    lib([T1, T2, T3], Lib),
    task_library_verbs(Lib, Vs).

test(tasks_grouped_by_verb, [Xs == [a, c, b]]) :-
    task(pick, a, [], T1), task(grasp, b, [], T2), task(pick, c, [], T3),
    lib([T1, T2, T3], Lib),
    task_library_tasks(Lib, Ts),
    findall(X, member(task(com(_, _, f(X, _), _), _, _), Ts), Xs).

test(bad_task_refused, [error(type_error(task, _))]) :-
    task_library_empty(L0),
    task_library_add(task(com(v(pick, []), nil, nil, nil), [write(x)], []),
                     L0, _).

test(variable_head_refused, [error(type_error(task, _))]) :-
    task_library_empty(L0),
    task_library_add(task(_, [], []), L0, _).

test(unknown_verb_has_no_tasks, [Ts == []]) :-
    task_library_empty(L0),
    task_library_verb_tasks(L0, nothing, Ts).

:- end_tests(tasks_library).

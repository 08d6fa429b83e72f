/*  make bench-task-file: consulting large task files (issue 17).  The
    time must grow linearly with the clause count: before, 32,000 clauses
    took about 23 s (quadratic: each clause was checked against every
    clause of its verb, and each goal's verb against a list of all verbs).
*/
:- use_module(library(lists)).
:- use_module('../../prolog/tasks/task_file').
:- use_module('../../prolog/tasks/task_library').

:- initialization(main, main).

main :-
    forall(member(N, [8000, 16000, 32000]), bench_(N)).

bench_(N) :-
    tmp_file(bench_tasks, F),
    setup_call_cleanup(open(F, write, S), write_clauses_(S, N), close(S)),
    size_file(F, Size),
    task_library_empty(L0),
    statistics(cputime, T0),
    task_file_consult(F, [open, close], L0, _, Count),
    statistics(cputime, T1),
    delete_file(F),
    T is T1 - T0,
    PerK is 1000 * T / N,
    MB is Size / 1048576,
    format("bench-task-file: consult ~D clauses (~1f MB): ~2f s, ~3f s per \c
            1,000 (linear; before issue 17: 32,000 took about 23 s)~n",
           [Count, MB, T, PerK]).

write_clauses_(S, N) :-
    forall(between(1, N, I),
           ( format(atom(P), 'part~d', [I]),
             portray_clause(S,
                 (com(v(lift, []), nil, f(P, [loc(of, P, [])]), nil) :-
                     com(v(open, []), nil, f(gripper, []), nil),
                     com(v(close, []), nil, f(gripper, []), nil)))
           )).

/*  The task library value (prolog/tasks/task_library.pl): order of the
    tasks of a verb, and no second copy of a clause (issue 9: recovering
    a journal and teaching again must not duplicate tasks).
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/tasks/task_library').

lift(X, task(com(v(lift, []), nil, f(X, []), nil),
             [com(v(open, []), nil, f(gripper, []), nil)], [])).

:- begin_tests(tasks_library).

test(tasks_of_a_verb_in_the_order_added, [Heads == [plate, box]]) :-
    task_library_empty(L0),
    lift(plate, T1), lift(box, T2),
    task_library_add(T1, L0, L1),
    task_library_add(T2, L1, L2),
    task_library_verb_tasks(L2, lift, Ts),
    findall(X, member(task(com(_, _, f(X, _), _), _, _), Ts), Heads).

test(a_variant_is_not_added_again, [A-N == known-1]) :-
    task_library_empty(L0),
    % the same generalised clause, with other variables and names
    T1 = task(com(v(lift, []), nil, f(B1, L1), nil),
              [com(v(find, []), nil, f(B1, L1), nil)], ['BOX' = B1]),
    T2 = task(com(v(lift, []), nil, f(B2, L2), nil),
              [com(v(find, []), nil, f(B2, L2), nil)], ['PART' = B2]),
    task_library_add(T1, L0, Lib1, added),
    task_library_add(T2, Lib1, Lib2, A),
    assertion(Lib2 == Lib1),
    task_library_tasks(Lib2, Ts),
    length(Ts, N).

test(a_more_special_clause_is_another_task, [N == 2]) :-
    task_library_empty(L0),
    T1 = task(com(v(lift, []), nil, f(B1, L1), nil),
              [com(v(find, []), nil, f(B1, L1), nil)], []),
    lift(plate, T2),
    task_library_add(T1, L0, Lib1, added),
    task_library_add(T2, Lib1, Lib2, added),
    task_library_tasks(Lib2, Ts),
    length(Ts, N).

test(not_a_task, [error(type_error(task, _))]) :-
    task_library_empty(L0),
    task_library_add(foo, L0, _).

:- end_tests(tasks_library).

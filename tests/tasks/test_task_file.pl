/*  Task files (prolog/tasks/task_file.pl): saved and consulted back,
    and the reasons a file is refused; and under stress (issue 17): save
    never leaves FILE.saving behind and refuses a folder before writing;
    consult refuses a file over the size limit at once and a deeply
    nested term in the FILE:LINE form, reports progress on long loads,
    and adds each clause once (the linear task_library_add_all/4).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(library(process)).
:- use_module('../../prolog/tasks/task_file').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../tmpfs').

lift(N, task(com(v(lift, []), nil, f(P, [loc(of, P, [])]), nil),
             [com(v(open, []), nil, f(gripper, [loc(of, gripper, [])]),
                  nil)], [])) :-
    format(atom(P), 'part~d', [N]).

library_of(Ns, Lib) :-
    task_library_empty(L0),
    foldl([N, A, B]>>(lift(N, T), task_library_add(T, A, B)), Ns, L0, Lib).

write_file(F, Text) :-
    setup_call_cleanup(open(F, write, S), write(S, Text), close(S)).

read_only_folder(D) :-
    tmp_file(d, D),
    make_directory(D),
    chmod(D, -w).

% (plunit runs a condition before the setup.)
read_only_folders_refuse :-
    read_only_folder(D),
    format(atom(Probe), '~w/probe', [D]),
    (   catch(( open(Probe, write, S), close(S), delete_file(Probe) ),
              _, fail)
    ->  Refused = false
    ;   Refused = true
    ),
    delete_directory(D),
    Refused == true.

no_saving(F) :-
    atom_concat(F, '.saving', Tmp),
    \+ exists_file(Tmp).

:- begin_tests(tasks_task_file).

test(save_to_a_folder_refused_before_writing,
     [setup(tmp_file(d, D)), cleanup(delete_directory(D)),
      error(tskmstr(save_target_is_directory(D)))]) :-
    make_directory(D),
    library_of([1], Lib),
    call_cleanup(task_file_save(D, Lib), assertion(no_saving(D))).

test(save_to_a_folder_message) :-
    message_to_codes(error(tskmstr(save_target_is_directory(x)), _), C),
    assertion(sub_string(C, _, _, _, "it is a folder")).

test(save_into_a_missing_folder_leaves_nothing,
     [error(tskmstr(save_folder_missing(F, '/nonexistent-tskmstr')))]) :-
    library_of([1], Lib),
    F = '/nonexistent-tskmstr/tasks.pl',
    call_cleanup(task_file_save(F, Lib), assertion(no_saving(F))).

test(save_into_a_missing_folder_message) :-
    message_to_codes(error(tskmstr(save_folder_missing('/a/b.pl', '/a')), _),
                     C),
    assertion(sub_string(C, _, _, _,
                         "Cannot save to /a/b.pl: the folder /a does not")).

% Root writes into a read-only folder: the test runs where the folder
% really refuses (not as root).
test(save_into_a_read_only_folder,
     [setup(read_only_folder(D)), cleanup(delete_directory(D)),
      condition(read_only_folders_refuse),
      error(tskmstr(save_not_permitted(F, D)))]) :-
    format(atom(F), '~w/tasks.pl', [D]),
    library_of([1], Lib),
    call_cleanup(task_file_save(F, Lib), assertion(no_saving(F))).

% A full disk while saving (a real tmpfs): the error is raised,
% FILE.saving is gone and FILE is as it was.
test(save_on_a_full_disk_keeps_the_old_file,
     [condition(tmpfs_mount('32k', M)), cleanup(tmpfs_unmount(M))]) :-
    format(atom(F), '~w/tasks.pl', [M]),
    library_of([1], Lib1),
    task_file_save(F, Lib1),
    read_file_to_string(F, Before, []),
    numlist(1, 400, Ns),
    library_of(Ns, Big),
    tmpfs_fill(M),
    catch(task_file_save(F, Big), E, true),
    assertion(nonvar(E)),
    assertion(no_saving(F)),
    read_file_to_string(F, After, []),
    assertion(After == Before).

test(too_large_file_refused_at_once,
     [setup(tmp_file(big, F)), cleanup(delete_file(F))]) :-
    % a sparse file of 20 MB: refused on its size, without reading it
    process_create(path(truncate), ['-s', '20M', F], [process(P)]),
    process_wait(P, exit(0)),
    task_library_empty(L0),
    catch(task_file_consult(F, [open], L0, _, _), E, true),
    assertion(E = error(tskmstr(task_file_too_large(F, 20971520, _)), _)),
    message_to_codes(E, C),
    assertion(sub_string(C, _, _, _, "task file refused, nothing loaded")).

test(size_limit_option,
     [setup(tmp_file(t, F)), cleanup(delete_file(F)),
      error(tskmstr(task_file_too_large(F, _, 10)))]) :-
    write_file(F, "com(v(lift, []), nil, f(plate, []), nil).\n"),
    task_library_empty(L0),
    task_file_consult(F, [open], [max_bytes(10)], L0, _, _).

% Nested beyond the limit (but readable): the FILE:LINE form.
test(deep_term_refused_in_the_file_line_form,
     [setup(tmp_file(t, F)), cleanup(delete_file(F))]) :-
    nested_(5000, Text),
    format(string(All), "com(v(lift, []), nil, f(plate, []), nil).~n~n~s.~n",
           [Text]),
    write_file(F, All),
    task_library_empty(L0),
    catch(task_file_consult(F, [open], L0, _, _), E, true),
    assertion(E = error(tskmstr(bad_task_file(F, 3, too_deep)), _)),
    message_to_codes(E, C),
    format(string(Want), "~w:3: task file refused, nothing loaded: a term \c
                          nested deeper than", [F]),
    assertion(sub_string(C, 0, _, _, Want)).

% So deep that the reader itself runs out of C stack: still the
% FILE:LINE form, not a raw resource error.
test(c_stack_deep_term_refused_in_the_file_line_form,
     [setup(tmp_file(t, F)), cleanup(delete_file(F))]) :-
    nested_(400000, Text),
    format(string(All), "~n~s.~n", [Text]),
    write_file(F, All),
    task_library_empty(L0),
    catch(task_file_consult(F, [open], L0, _, _), E, true),
    assertion(E = error(tskmstr(bad_task_file(F, _, too_deep)), _)).

test(progress_reported_on_long_loads,
     [setup(tmp_file(t, F)), cleanup(delete_file(F))]) :-
    numlist(1, 8000, Ns),
    library_of(Ns, Lib),
    task_file_save(F, Lib),
    size_file(F, Size),
    assertion(Size > 1048576),
    task_library_empty(L0),
    task_file_consult(F, [open], [progress(user:note_)], L0, L, N),
    assertion(N == 8000),
    task_library_tasks(L, Ts),
    assertion(length(Ts, 8000)),
    findall(K, retract(user:progress_(K)), Ks),
    assertion(Ks == [2000, 4000, 6000, 8000]).

% Duplicates within a file and clauses the library has: each once, and
% the count is of the new ones; the order is kept.
test(add_all_adds_each_clause_once) :-
    library_of([1, 2], L0),
    lift(2, T2), lift(3, T3), lift(1, T1),
    task_library_add_all([T3, T2, T3, T1], L0, L, N),
    assertion(N == 1),
    task_library_tasks(L, Ts),
    findall(P, member(task(com(_, _, f(P, _), _), _, _), Ts), Ps),
    assertion(Ps == [part1, part2, part3]).

test(add_all_same_as_add_one_by_one) :-
    numlist(1, 50, Ns),
    library_of(Ns, L1),
    task_library_empty(E),
    findall(T, ( member(N, Ns), lift(N, T) ), Ts),
    task_library_add_all(Ts, E, L2, 50),
    task_library_tasks(L1, A), task_library_tasks(L2, B),
    assertion(A =@= B).

:- end_tests(tasks_task_file).

:- dynamic user:progress_/1.

user:note_(K, Bytes, Total) :-
    assertion(Bytes =< Total),
    assertz(user:progress_(K)).

nested_(N, Text) :-
    length(Os, N),
    maplist(=("f("), Os),
    length(Cs, N),
    maplist(=(")"), Cs),
    atomics_to_string(Os, O),
    atomics_to_string(Cs, C),
    atomics_to_string([O, "x", C], Text).

message_to_codes(E, S) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(S), print_message_lines(current_output, '', Lines)).

% The ordinary use: a library saved and consulted back, and the reasons
% a file is refused (each naming the file and the line).
:- begin_tests(tasks_task_file_basics).

tmp_(F) :- tmp_file_stream(text, F, S), close(S).

refusal_(Text, Reason) :-
    tmp_(F),
    write_file(F, Text),
    task_library_empty(L0),
    catch(task_file_consult(F, L0, _, _),
          error(tskmstr(bad_task_file(F, Line, Reason0)), _),
          Reason = Line-Reason0),
    delete_file(F).

test(save_then_consult_gives_the_tasks_back,
     [ setup(tmp_(F)), cleanup(delete_file(F)), [N, Ts] == [2, Ts0] ]) :-
    library_of([1, 2], Lib),
    task_file_save(F, Lib),
    task_library_empty(L0),
    task_file_consult(F, L0, Lib1, N),
    task_library_tasks(Lib, Ts0),
    task_library_tasks(Lib1, Ts).

test(listing_is_prolog_text_a_person_reads) :-
    library_of([1], Lib),
    task_library_listing(Lib, Text),
    once(sub_string(Text, _, _, _, "com(v(lift, [])")),
    term_string(_, Text).

test(a_directive_is_refused, R == 1-directive) :-
    refusal_(":- halt.\n", R).

test(an_unknown_verb_in_a_body_is_refused,
     R == 2-unknown_verb(juggle)) :-
    refusal_("\ncom(v(lift, []), nil, f(x, []), nil) :-\n    \c
              com(v(juggle, []), nil, f(x, []), nil).\n", R).

% A taught task may use the standard tasks and the primitives'
% synonyms in its body (a taught stack: pick up the nut, lower it):
% they are consulted, not refused as unknown verbs.
test(standard_tasks_and_synonyms_in_a_body_are_consulted,
     [ setup(tmp_(F)), cleanup(delete_file(F)), N == 1 ]) :-
    write_file(F, "com(v(stack, []), nil, f(X, []), nil) :-\n    \c
                   com(v(pick, [up]), nil, f(X, []), nil),\n    \c
                   com(v(lower, []), f(X, []), f(inch, [adj2(1)]), nil),\n    \c
                   com(v(put, [down]), nil, f(X, []), nil),\n    \c
                   com(v(release, []), nil, nil, nil).\n"),
    task_library_empty(L0),
    task_file_consult(F, L0, _, N).

test(a_variable_goal_is_refused, R == 1-variable_goal) :-
    refusal_("com(v(lift, []), nil, f(x, []), nil) :- G.\n", R).

test(a_clause_that_is_not_a_task_is_refused, R == 1-not_a_task_clause) :-
    refusal_("foo(bar).\n", R).

test(a_syntax_error_names_its_line, Line == 2) :-
    refusal_("\ncom(v(lift, []), nil, f(x, [], nil).\n",
             Line-syntax_error(_)).

test(a_missing_file, error(existence_error(source_sink, _), _)) :-
    task_library_empty(L0),
    task_file_consult('tests/no_such_tasks.pl', L0, _, _).

:- end_tests(tasks_task_file_basics).

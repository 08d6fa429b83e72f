/*  Task files: the task library written as, and read back from, plain
    Prolog clauses (thesis 5.5, 6.1.3: "writing user defined
    meta-clauses to external files as true PROLOG predicates").

    A saved file is ordinary Prolog a person can read and edit:

        com(v(grasp, []), nil, f(HEAD, [loc(of, BOLT, BOLT_LOC)]),
            tskpln([], [], [])) :-
            com(v(open, []), nil, f(gripper, [loc(of, gripper, [])]),
                tskpln([], [], [])),
            ...

    Reading never runs anything: the file is read term by term as data,
    and only task clauses whose body goals are command templates of known
    verbs (or the cut) are accepted.  One bad clause refuses the whole
    file, naming the file, the line and the reason.
*/
:- module(task_file,
          [ task_file_save/2,          % +File, +Library
            task_file_write_tasks/2,   % +Stream, +Tasks
            task_file_consult/4,       % +File, +Library0, -Library, -Count
            task_file_consult/5,       % +File, +KnownVerbs, +Library0,
                                       % -Library, -Count
            task_file_primitive_verbs/1 % -Verbs
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(listing)).
:- use_module(task_library).
:- use_module(primitive_forms, [primitive_verb/1]).

%!  task_file_save(+File, +Library) is det.
%
%   Write all tasks of Library to File, atomically: the text goes to a
%   file beside it which is then renamed over File, so a crash leaves
%   either the old file or the new one whole.

task_file_save(File, Lib) :-
    must_be(atom, File),
    task_library_tasks(Lib, Tasks),
    atom_concat(File, '.saving', Tmp),
    setup_call_cleanup(
        open(Tmp, write, Out, [encoding(utf8)]),
        ( format(Out, "% TSKMSTR task library: one clause per taught \c
                       task.~n~n", []),
          task_file_write_tasks(Out, Tasks)
        ),
        close(Out)),
    rename_file(Tmp, File).

%!  task_file_write_tasks(+Stream, +Tasks) is det.
%
%   Write each task as a clause `Head :- Goal, ...` (or `Head :- true`),
%   its variables named after the words they came from.

task_file_write_tasks(Out, Tasks) :-
    must_be(list, Tasks),
    forall(member(task(Head, Body, Names), Tasks),
           ( body_conj_(Body, Conj),
             portray_clause(Out, (Head :- Conj),
                            [variable_names(Names), quoted(true)])
           )).

body_conj_([], true).
body_conj_([G], G) :- !.
body_conj_([G|Gs], (G, C)) :-
    body_conj_(Gs, C).

%!  task_file_consult(+File, +Library0, -Library, -Count) is det.
%!  task_file_consult(+File, +KnownVerbs, +Library0, -Library, -Count) is det.
%
%   Library is Library0 with the Count task clauses of File after the
%   existing ones; a clause Library0 already has (a variant) is skipped
%   and not counted.  A body goal must be the cut or a command template
%   whose verb is in KnownVerbs, is taught in Library0 or has a clause
%   in File.  Default KnownVerbs: the primitive verbs of table 5.5.
%
%   @error tskmstr(bad_task_file(File, Line, Reason)) for the first
%   refused term; Library0 is then not changed at all.
%   @error existence_error(source_sink, File)

task_file_consult(File, Lib0, Lib, N) :-
    task_file_primitive_verbs(Verbs),
    task_file_consult(File, Verbs, Lib0, Lib, N).

task_file_consult(File, Known, Lib0, Lib, N) :-
    must_be(atom, File),
    must_be(list(atom), Known),
    setup_call_cleanup(
        open(File, read, In, [encoding(utf8)]),
        read_clauses_(In, File, Clauses),
        close(In)),
    maplist(clause_head_verb_, Clauses, HeadVerbs),
    task_library_verbs(Lib0, Taught),
    append([Known, Taught, HeadVerbs], AllVerbs),
    maplist(check_clause_(File, AllVerbs), Clauses, Tasks),
    foldl(add_counting_, Tasks, Lib0-0, Lib-N).

% A clause the library already has (a variant) is not added again and
% not counted (task_library_add/4).
add_counting_(Task, Lib0-N0, Lib-N) :-
    task_library_add(Task, Lib0, Lib, Added),
    (   Added == added
    ->  N is N0 + 1
    ;   N = N0
    ).

%!  task_file_primitive_verbs(-Verbs) is det.
%
%   The verbs of the primitives of table 5.5.

task_file_primitive_verbs(Verbs) :-
    findall(V, primitive_verb(V), Verbs).

read_clauses_(In, File, Clauses) :-
    catch(read_term(In, T, [variable_names(Names), syntax_errors(error),
                            term_position(Pos),
                            module(task_file_data_)]),
          error(syntax_error(What), Context),
          syntax_bad_(File, In, What, Context)),
    (   T == end_of_file
    ->  Clauses = []
    ;   stream_position_data(line_count, Pos, Line),
        Clauses = [c(Line, T, Names)|Rest],
        read_clauses_(In, File, Rest)
    ).

syntax_bad_(File, In, What, Context) :-
    (   Context = stream(_, Line, _, _)
    ->  true
    ;   line_count(In, Line)
    ),
    bad_(File, Line, syntax_error(What)).

clause_head_verb_(c(_, T, _), Verb) :-
    (   nonvar(T),
        T = (H :- _),
        catch(task_head_verb(H, Verb), error(type_error(_, _), _), fail)
    ->  true
    ;   nonvar(T),
        catch(task_head_verb(T, Verb), error(type_error(_, _), _), fail)
    ->  true
    ;   Verb = '$none'
    ).

check_clause_(File, Verbs, c(Line, T, Names), task(H, Body, Names)) :-
    (   var(T)
    ->  bad_(File, Line, not_a_task_clause)
    ;   T = (:- _)
    ->  bad_(File, Line, directive)
    ;   T = (H0 :- B)
    ->  H = H0,
        head_ok_(File, Line, H),
        conj_list_(File, Line, B, Body),
        maplist(goal_ok_(File, Line, Verbs), Body)
    ;   H = T,
        head_ok_(File, Line, H),
        Body = []
    ).

head_ok_(File, Line, H) :-
    (   catch(task_head_verb(H, _), error(type_error(_, _), _), fail)
    ->  true
    ;   bad_(File, Line, not_a_task_clause)
    ).

conj_list_(File, Line, B, _) :-
    var(B),
    !,
    bad_(File, Line, variable_goal).
conj_list_(_, _, true, []) :- !.
conj_list_(File, Line, (A, B), L) :-
    !,
    conj_list_(File, Line, A, LA),
    conj_list_(File, Line, B, LB),
    append(LA, LB, L).
conj_list_(_, _, G, [G]).

goal_ok_(File, Line, Verbs, G) :-
    (   var(G)
    ->  bad_(File, Line, variable_goal)
    ;   G == !
    ->  true
    ;   catch(task_head_verb(G, Verb), error(type_error(_, _), _), fail)
    ->  (   memberchk(Verb, Verbs)
        ->  true
        ;   bad_(File, Line, unknown_verb(Verb))
        )
    ;   bad_(File, Line, not_a_command(G))
    ).

bad_(File, Line, Reason) :-
    throw(error(tskmstr(bad_task_file(File, Line, Reason)), _)).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(bad_task_file(File, Line, Reason)), _)) -->
    [ '~w:~w: task file refused, nothing loaded: '-[File, Line] ],
    reason_(Reason).

reason_(directive) --> [ 'a directive (task files hold task clauses only)' ].
reason_(not_a_task_clause) -->
    [ 'not a task clause (head must be a command template)' ].
reason_(variable_goal) --> [ 'a variable as a goal' ].
reason_(unknown_verb(V)) -->
    [ 'the verb ~q is neither primitive nor taught'-[V] ].
reason_(not_a_command(G)) --> [ '~q is not a command template'-[G] ].
reason_(syntax_error(What)) --> [ 'syntax error: ~w'-[What] ].

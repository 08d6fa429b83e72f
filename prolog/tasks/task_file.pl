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
            task_library_listing/2,    % +Library, -Text
            task_file_consult/4,       % +File, +Library0, -Library, -Count
            task_file_consult/5,       % +File, +KnownVerbs, +Library0,
                                       % -Library, -Count
            task_file_consult/6,       % +File, +KnownVerbs, +Options,
                                       % +Library0, -Library, -Count
            task_file_consult_stream/7, % +In, +Name, +KnownVerbs, +Options,
                                       % +Library0, -Library, -Count
            task_file_max_bytes/1,     % -Bytes
            task_file_max_depth/1,     % -Depth
            task_file_primitive_verbs/1 % -Verbs
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(listing)).
:- use_module(library(assoc)).
:- use_module(library(option)).
:- use_module(task_library).
:- use_module(standard_tasks, [untaught_verb/1]).

%!  task_file_save(+File, +Library) is det.
%
%   Write all tasks of Library to File, atomically: the text goes to a
%   file beside it (`File.saving`) which is then renamed over File, so a
%   crash leaves either the old file or the new one whole.  A directory
%   as File is refused before anything is written; on any failure (a
%   full disk, a folder that cannot be written) `File.saving` is removed
%   and the error raised: File is as it was.
%
%   @error tskmstr(save_target_is_directory(File))
%   @error tskmstr(save_folder_missing(File, Folder)) when File's folder
%          does not exist
%   @error tskmstr(save_not_permitted(File, Folder)) when Folder cannot
%          be written
%   @error the file system's error (the rename or the write)

task_file_save(File, Lib) :-
    must_be(atom, File),
    (   exists_directory(File)
    ->  throw(error(tskmstr(save_target_is_directory(File)), _))
    ;   true
    ),
    task_library_tasks(Lib, Tasks),
    atom_concat(File, '.saving', Tmp),
    catch(( setup_call_cleanup(
                open(Tmp, write, Out, [encoding(utf8)]),
                ( format(Out, "% TSKMSTR task library: one clause per taught \c
                               task.~n~n", []),
                  task_file_write_tasks(Out, Tasks),
                  flush_output(Out)
                ),
                close(Out)),
            rename_file(Tmp, File)
          ),
          E0,
          ( catch(delete_file(Tmp), _, true),
            save_error_(E0, File, Tmp, E),
            throw(E)
          )).

% The errors of opening File.saving, said of File (the user never named
% File.saving).
save_error_(error(existence_error(source_sink, Tmp), _), File, Tmp, E) :-
    !,
    file_directory_name(File, Dir),
    E = error(tskmstr(save_folder_missing(File, Dir)), _).
save_error_(error(permission_error(open, source_sink, Tmp), _), File, Tmp,
            E) :-
    !,
    file_directory_name(File, Dir),
    E = error(tskmstr(save_not_permitted(File, Dir)), _).
save_error_(E, _, _, E).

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

%!  task_library_listing(+Library, -Text) is det.
%
%   What the `list` keyword shows: the taught tasks of Library as
%   task_file_write_tasks/2 writes them, or a line saying there are none.

task_library_listing(Lib, Text) :-
    task_library_tasks(Lib, Tasks),
    (   Tasks == []
    ->  Text = "No tasks have been taught."
    ;   with_output_to(string(Text),
                       task_file_write_tasks(current_output, Tasks))
    ).

body_conj_([], true).
body_conj_([G], G) :- !.
body_conj_([G|Gs], (G, C)) :-
    body_conj_(Gs, C).

%!  task_file_consult(+File, +Library0, -Library, -Count) is det.
%!  task_file_consult(+File, +KnownVerbs, +Library0, -Library, -Count) is det.
%!  task_file_consult(+File, +KnownVerbs, +Options, +Library0, -Library,
%!                    -Count) is det.
%
%   Library is Library0 with the Count task clauses of File after the
%   existing ones; a clause Library0 already has (a variant) is skipped
%   and not counted.  A body goal must be the cut or a command template
%   whose verb is in KnownVerbs, is taught in Library0 or has a clause
%   in File.  Default KnownVerbs: the primitive verbs of table 5.5.
%   Time is linear in the size of the file.  Options:
%
%     - progress(G): call(G, Clauses, Bytes, Total) every 2,000
%       clauses of a file larger than 1 MB (Bytes read of Total);
%     - max_bytes(M): refuse a larger file (default
%       task_file_max_bytes/1).
%
%   @error tskmstr(bad_task_file(File, Line, Reason)) for the first
%   refused term; Library0 is then not changed at all.  Reason
%   too_deep: a term nested deeper than task_file_max_depth/1.
%   @error tskmstr(task_file_too_large(File, Bytes, Max))
%   @error existence_error(source_sink, File)

task_file_consult(File, Lib0, Lib, N) :-
    task_file_primitive_verbs(Verbs),
    task_file_consult(File, Verbs, Lib0, Lib, N).

task_file_consult(File, Known, Lib0, Lib, N) :-
    task_file_consult(File, Known, [], Lib0, Lib, N).

task_file_consult(File, Known, Options, Lib0, Lib, N) :-
    must_be(atom, File),
    must_be(list(atom), Known),
    must_be(list, Options),
    (   exists_file(File)
    ->  true
    ;   existence_error(source_sink, File)
    ),
    size_file(File, Size),
    task_file_max_bytes(Max0),
    option(max_bytes(Max), Options, Max0),
    (   Size > Max
    ->  throw(error(tskmstr(task_file_too_large(File, Size, Max)), _))
    ;   true
    ),
    setup_call_cleanup(
        open(File, read, In, [encoding(utf8)]),
        task_file_consult_stream(In, File, Known, [size(Size)|Options],
                                 Lib0, Lib, N),
        close(In)).

%!  task_file_consult_stream(+In, +Name, +KnownVerbs, +Options, +Library0,
%!                           -Library, -Count) is det.
%
%   task_file_consult/6 on the text of stream In, its errors naming Name
%   (a journal's records are consulted so).  Option size(Bytes): the
%   size for progress reports.

task_file_consult_stream(In, File, Known, Options, Lib0, Lib, N) :-
    must_be(list(atom), Known),
    read_clauses_(In, File, Options, 0, Clauses),
    maplist(clause_head_verb_, Clauses, HeadVerbs),
    task_library_verbs(Lib0, Taught),
    append([Known, Taught, HeadVerbs], AllVerbs0),
    sort(AllVerbs0, AllVerbs1),
    findall(V-true, member(V, AllVerbs1), Pairs),
    list_to_assoc(Pairs, AllVerbs),
    maplist(check_clause_(File, AllVerbs), Clauses, Tasks),
    task_library_add_all(Tasks, Lib0, Lib, N).

%!  task_file_max_bytes(-Bytes) is det.
%
%   The largest task file consulted: 16 MB (about 50,000 clauses).

task_file_max_bytes(16777216).

%!  task_file_max_depth(-Depth) is det.
%
%   The deepest nesting of a term in a task file: 2,000 (a body of 2,000
%   steps is a conjunction 2,000 deep).

task_file_max_depth(2000).

%!  task_file_primitive_verbs(-Verbs) is det.
%
%   The verbs a task's body may use untaught (standard_tasks.pl,
%   untaught_verb/1): the primitives of table 5.5, their synonyms and
%   the standard tasks.

task_file_primitive_verbs(Verbs) :-
    findall(V, untaught_verb(V), Verbs0),
    sort(Verbs0, Verbs).

read_clauses_(In, File, Options, K, Clauses) :-
    line_count(In, Line0),
    catch(read_term(In, T, [variable_names(Names), syntax_errors(error),
                            term_position(Pos),
                            module(task_file_data_)]),
          Error,
          read_failed_(File, In, Line0, Error)),
    (   T == end_of_file
    ->  Clauses = []
    ;   stream_position_data(line_count, Pos, Line),
        (   task_file_max_depth(MaxD),
            depth_within_(T, MaxD)
        ->  true
        ;   bad_(File, Line, too_deep)
        ),
        Clauses = [c(Line, T, Names)|Rest],
        K1 is K + 1,
        progress_(In, Options, K1),
        read_clauses_(In, File, Options, K1, Rest)
    ).

read_failed_(File, In, _, error(syntax_error(What), Context)) :-
    !,
    syntax_bad_(File, In, What, Context).
read_failed_(File, _, Line0, error(resource_error(_), _)) :-
    !,
    Line is Line0 + 1,
    bad_(File, Line, too_deep).
read_failed_(_, _, _, E) :-
    throw(E).

progress_(In, Options, K) :-
    (   K mod 2000 =:= 0,
        option(progress(G), Options),
        option(size(Size), Options),
        Size > 1048576
    ->  character_count(In, C),
        call(G, K, C, Size)
    ;   true
    ).

% Whether T is nested at most D deep (without recursing deeper than D).
depth_within_(T, D) :-
    (   \+ compound(T)
    ->  true
    ;   D > 0,
        D1 is D - 1,
        compound_name_arity(T, _, A),
        args_within_(A, T, D1)
    ).

args_within_(0, _, _) :- !.
args_within_(I, T, D) :-
    arg(I, T, X),
    depth_within_(X, D),
    I1 is I - 1,
    args_within_(I1, T, D).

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
    ->  (   get_assoc(Verb, Verbs, _)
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
reason_(too_deep) -->
    { task_file_max_depth(D) },
    [ 'a term nested deeper than ~d levels'-[D] ].

prolog:message(error(tskmstr(task_file_too_large(File, Size, Max)), _)) -->
    { MB is Size / 1048576, MaxMB is Max // 1048576 },
    [ '~w: task file refused, nothing loaded: ~1f MB, more than the \c
       limit of ~d MB (split it into smaller files)'-[File, MB, MaxMB] ].
prolog:message(error(tskmstr(save_target_is_directory(File)), _)) -->
    [ 'Cannot save to ~w: it is a folder (give a file name)'-[File] ].
prolog:message(error(tskmstr(save_folder_missing(File, Dir)), _)) -->
    [ 'Cannot save to ~w: the folder ~w does not exist (nothing was \c
       written)'-[File, Dir] ].
prolog:message(error(tskmstr(save_not_permitted(File, Dir)), _)) -->
    [ 'Cannot save to ~w: no permission to write in the folder ~w \c
       (nothing was written)'-[File, Dir] ].

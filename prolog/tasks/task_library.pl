/*  The task library, a value (thesis 5.5).

    Taught tasks are Horn clauses over command templates.  They are held
    in a library value that the session threads from command to command;
    nothing is asserted, so a teach session can work on a copy and a
    failed consult leaves the old value untouched.
*/
:- module(task_library,
          [ task_library_empty/1,      % -Library
            task_library_add/3,        % +Task, +Library0, -Library
            task_library_add/4,        % +Task, +Library0, -Library, -Added
            task_library_add_all/4,    % +Tasks, +Library0, -Library, -Count
            task_library_tasks/2,      % +Library, -Tasks
            task_library_verb_tasks/3, % +Library, +Verb, -Tasks
            task_library_verbs/2,      % +Library, -Verbs
            task_library_has_verb/2,   % +Library, +Verb
            task_head_verb/2,          % +Head, -Verb
            must_be_task/1             % @Task
          ]).
:- use_module(library(assoc)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

/** <module> The task library value

A task is the term

    task(Head, Body, VarNames)

  - `Head` is a command template `com(v(Verb, Advs), IO, DO, TaskPlan)`
    (doc/templates.md), possibly with variables where teaching
    generalised a term;
  - `Body` is a list of goals, each a command template or the cut `!`;
  - `VarNames` is a list `Name = Var` naming the variables of the task
    after the words they came from (for `list` and `save`).

The library keeps, for each verb, its tasks in the order they were
added: the interpreter tries them in that order (alternatives, 5.5.1).
The value is `tasks(Verbs, ByVerb)`, Verbs the verbs in order of their
first task, ByVerb an assoc from verb to its tasks.
*/

%!  task_library_empty(-Library) is det.

task_library_empty(tasks([], Assoc)) :-
    empty_assoc(Assoc).

%!  task_library_add(+Task, +Library0, -Library) is det.
%!  task_library_add(+Task, +Library0, -Library, -Added) is det.
%
%   Library is Library0 with Task after the earlier tasks of its verb,
%   and Added is `added`; or, when the library already has a task whose
%   head and body are a variant of Task's (the same clause up to the
%   names of its variables), Library is Library0 and Added is `known`.
%   So recovering a journal, consulting a file twice or teaching the
%   same explanation again never makes a second copy of a clause.
%
%   @error type_error(task, Task) when Task is not a task term.

task_library_add(Task, Lib0, Lib) :-
    task_library_add(Task, Lib0, Lib, _).

task_library_add(Task, tasks(Verbs0, By0), Lib, Added) :-
    must_be_task(Task),
    Task = task(Head, Body, _),
    task_head_verb(Head, Verb),
    (   get_assoc(Verb, By0, Tasks0)
    ->  Verbs = Verbs0
    ;   Tasks0 = [],
        append(Verbs0, [Verb], Verbs)
    ),
    (   member(task(H1, B1, _), Tasks0),
        H1-B1 =@= Head-Body
    ->  Added = known,
        Lib = tasks(Verbs0, By0)
    ;   Added = added,
        append(Tasks0, [Task], Tasks),
        put_assoc(Verb, By0, Tasks, By),
        Lib = tasks(Verbs, By)
    ).

%!  task_library_add_all(+Tasks, +Library0, -Library, -Count) is det.
%
%   task_library_add/4 for each of Tasks in order, in time linear in the
%   number of tasks (a consulted file of 100,000 clauses): the clauses
%   already there are known by their variant_sha1/2, and each verb's
%   list is appended to once.  Count is the number added.
%
%   @error type_error(task, T) for the first T that is not a task.

task_library_add_all(Tasks, tasks(Verbs0, By0), tasks(Verbs, By), N) :-
    must_be(list, Tasks),
    maplist(must_be_task, Tasks),
    empty_assoc(Seen0),
    foldl(seen_verb_(By0), Verbs0, Seen0, Seen1),
    foldl(add_new_, Tasks, Seen1-New0, _-[]),
    new_by_verb_(New0, Groups),
    foldl(append_group_, Groups, Verbs0-By0, Verbs-By),
    foldl([_-Ts, N0, N1]>>(length(Ts, L), N1 is N0 + L), Groups, 0, N).

seen_verb_(By, Verb, S0, S) :-
    get_assoc(Verb, By, Ts),
    foldl(seen_task_, Ts, S0, S).

seen_task_(task(H, B, _), S0, S) :-
    variant_sha1(H-B, K),
    put_assoc(K, S0, true, S).

add_new_(Task, S0-New0, S-New) :-
    Task = task(H, B, _),
    variant_sha1(H-B, K),
    (   get_assoc(K, S0, _)
    ->  S = S0, New0 = New
    ;   put_assoc(K, S0, true, S),
        task_head_verb(H, Verb),
        New0 = [Verb-Task|New]
    ).

% The new tasks grouped by verb, verbs in order of their first new
% task, each group's tasks in order.
new_by_verb_(Pairs, Groups) :-
    findall(V, member(V-_, Pairs), Vs0),
    list_to_set(Vs0, Vs),
    empty_assoc(A0),
    foldl([V-T, B0, B1]>>( (get_assoc(V, B0, L0) -> true ; L0 = []),
                           put_assoc(V, B0, [T|L0], B1) ),
          Pairs, A0, A),
    findall(V-Ts, ( member(V, Vs), get_assoc(V, A, R), reverse(R, Ts) ),
            Groups).

append_group_(Verb-New, Verbs0-By0, Verbs-By) :-
    (   get_assoc(Verb, By0, Old)
    ->  Verbs = Verbs0
    ;   Old = [],
        append(Verbs0, [Verb], Verbs)
    ),
    append(Old, New, All),
    put_assoc(Verb, By0, All, By).

%!  task_library_tasks(+Library, -Tasks) is det.
%
%   All tasks, grouped by verb (verbs in order of first teaching), each
%   verb's tasks in their order.

task_library_tasks(tasks(Verbs, By), Tasks) :-
    foldl(verb_tasks_(By), Verbs, Tasks, []).

verb_tasks_(By, Verb, Tasks0, Tasks) :-
    get_assoc(Verb, By, VerbTasks),
    append(VerbTasks, Tasks, Tasks0).

%!  task_library_verb_tasks(+Library, +Verb, -Tasks) is det.
%
%   Tasks is the list of tasks for Verb in order ([] when none).

task_library_verb_tasks(tasks(_, By), Verb, Tasks) :-
    must_be(atom, Verb),
    (   get_assoc(Verb, By, Tasks0)
    ->  Tasks = Tasks0
    ;   Tasks = []
    ).

%!  task_library_verbs(+Library, -Verbs) is det.

task_library_verbs(tasks(Verbs, _), Verbs).

%!  task_library_has_verb(+Library, +Verb) is semidet.

task_library_has_verb(tasks(_, By), Verb) :-
    must_be(atom, Verb),
    get_assoc(Verb, By, _).

%!  task_head_verb(+Head, -Verb) is det.
%
%   @error type_error(command_template, Head) when Head is not a
%   command template whose verb is an atom.

task_head_verb(Head, Verb) :-
    (   nonvar(Head),
        Head = com(V, _, _, _),
        nonvar(V),
        V = v(Verb, _),
        atom(Verb)
    ->  true
    ;   type_error(command_template, Head)
    ).

%!  must_be_task(@Task) is det.
%
%   @error type_error(task, Task) unless Task is
%   task(Head, Body, VarNames) with a template head, a proper list of
%   template-or-cut goals and a list of Name=Var.

must_be_task(Task) :-
    (   nonvar(Task),
        Task = task(Head, Body, Names),
        catch(task_head_verb(Head, _), error(type_error(_, _), _), fail),
        is_list(Body),
        maplist(body_goal_, Body),
        is_list(Names),
        maplist(var_name_, Names)
    ->  true
    ;   type_error(task, Task)
    ).

body_goal_(G) :-
    nonvar(G),
    (   G == !
    ->  true
    ;   catch(task_head_verb(G, _), error(type_error(_, _), _), fail)
    ).

var_name_(Name = Var) :-
    atom(Name),
    var(Var).

/*  The command interpreter (thesis 5.5): a meta-interpreter over the
    task library value.

    A command template is matched by unification against the heads of
    the primitives and then of the taught tasks, and executed top-down,
    depth-first, clauses in order, with recursion and cut, exactly as
    Prolog would run the same clauses.  The thesis used a meta-Prolog
    because its compiler could not add clauses at run time; we keep the
    meta-interpreter because it keeps the library a value and because it
    is where the safety rules of a robot live:

      - a primitive either succeeds or raises; the first error stops the
        whole command, and the state handed back is the one after the
        last primitive that did run, so the world model stays true to
        what the robot actually did;
      - backtracking into an alternative clause after a primitive has
        run (the robot cannot be un-moved) is refused with an error
        rather than silently forgetting what was done;
      - an unknown verb is a result for the REPL to act on (teach mode),
        not a question the interpreter asks.
*/
:- module(interpreter,
          [ interpreter_env/4,         % +Library, +Primitives, +Options, -Env
            interpret/5,               % +Template, +Env, +State0, -State,
                                       % -Outcome
            interpret/6                % +Template, +Env, +State0, -State,
                                       % -Outcome, -Trace
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(task_library, [task_library_verb_tasks/3, task_head_verb/2]).

:- meta_predicate
    interpreter_env(+, :, +, -).

/** <module> Meta-interpreter over the task library

The environment is `env(Library, Primitives, MaxDepth)`:

  - `Library`, a task library value (task_library.pl);
  - `Primitives`, a module-qualified closure called as
    `call(Primitives, form, Template)` (semidet: Template has the form
    of a primitive, table 5.5; no side effect) and
    `call(Primitives, run, Template, State0, State)` (det: execute it;
    raise on failure).  A primitive that fails after it has changed the
    cell raises `partial(Error, State1)`, State1 telling what it did.
  - `MaxDepth`, the deepest nesting of tasks allowed (runaway recursion
    is an error, not a crash).

The outcome of interpret/5,6 is one of

  - `ok`
  - `unknown_task(Verb, Template)`: no primitive and no taught task
    head unifies with Template (at the top), or a task body calls a verb
    that has neither;
  - `failed(Error)`: a primitive raised Error, an alternative was needed
    after the robot moved, the depth limit was reached, or
    `no_solution(Template)`: the tasks exist but none succeeded.

The trace is a list of `call(Depth, Template)` and
`primitive(Depth, Template)` in the order the tasks were expanded
(the `log` keyword shows it).
*/

%!  interpreter_env(+Library, :Primitives, +Options, -Env) is det.
%
%   Options: max_depth(N) (default 200).

interpreter_env(Library, Primitives, Options, env(Library, Primitives, Max)) :-
    must_be(list, Options),
    option(max_depth(Max), Options, 200),
    must_be(positive_integer, Max).

%!  interpret(+Template, +Env, +State0, -State, -Outcome) is det.
%!  interpret(+Template, +Env, +State0, -State, -Outcome, -Trace) is det.
%
%   Execute one command template.  State is State0 advanced by every
%   primitive that ran (also when Outcome is not `ok`).
%
%   An interrupt (the ball `interrupted`, thrown by the REPL's signal
%   handler) stops the command like an error: Outcome is
%   `failed(interrupted)`.

interpret(Template, Env, S0, S, Outcome) :-
    interpret(Template, Env, S0, S, Outcome, _).

interpret(Template, Env, S0, S, Outcome, Trace) :-
    must_be(compound, Template),
    Env = env(_, _, _),
    Run = run(0, S0, []),          % effects so far, last state, trace
    catch(top_(Template, Env, Run, S0, Outcome0),
          Ball,
          ball_outcome_(Ball, Run, Outcome0)),
    arg(2, Run, S),
    arg(3, Run, RevTrace),
    reverse(RevTrace, Trace),
    Outcome = Outcome0.

top_(T, Env, Run, S0, Outcome) :-
    Env = env(Lib, Prims, _),
    (   call(Prims, form, T)
    ->  solve_(T, 0, Env, Run, S0, _),
        Outcome = ok
    ;   template_verb_(T, Verb),
        task_library_verb_tasks(Lib, Verb, Tasks),
        \+ some_head_unifies_(Tasks, T)
    ->  Outcome = unknown_task(Verb, T)
    ;   solve_(T, 0, Env, Run, S0, _)
    ->  Outcome = ok
    ;   Outcome = failed(no_solution(T))
    ).

some_head_unifies_(Tasks, T) :-
    member(task(H, _, _), Tasks),
    unifiable(H, T, _),
    !.

ball_outcome_(partial(E, S1), Run, failed(E)) :-
    !,
    nb_setarg(2, Run, S1).
ball_outcome_(unknown_task_(Verb, T), _, unknown_task(Verb, T)) :-
    !.
ball_outcome_(E, _, failed(E)).

template_verb_(T, Verb) :-
    (   catch(task_head_verb(T, Verb), error(type_error(_, _), _), fail)
    ->  true
    ;   type_error(command_template, T)
    ).

% solve_(+Goal, +Depth, +Env, +Run, +S0, -S)
solve_(T, D, Env, Run, S0, S) :-
    Env = env(Lib, Prims, Max),
    (   D > Max
    ->  throw(error(tskmstr(task_depth_exceeded(Max, T)), _))
    ;   true
    ),
    (   call(Prims, form, T)
    ->  trace_(Run, primitive(D, T)),
        call(Prims, run, T, S0, S),
        !,
        commit_effect_(Run, S)
    ;   template_verb_(T, Verb),
        (   task_library_verb_tasks(Lib, Verb, Tasks),
            Tasks \== []
        ->  solve_user_(T, Tasks, D, Env, Run, S0, S)
        ;   throw(unknown_task_(Verb, T))
        )
    ).

% 5.5: top-down, depth-first, clauses in order.  The cut of a clause
% body prunes back to the choice point taken before its clause was
% selected (prolog_cut_to/1), which is Prolog's own cut.
solve_user_(T, Tasks, D, Env, Run, S0, S) :-
    arg(1, Run, Effects0),
    D1 is D + 1,
    prolog_current_choice(Choice),
    member(Task, Tasks),
    no_effect_since_(Run, Effects0, T),
    copy_term(Task, task(T, Body, _)),
    trace_(Run, call(D, T)),
    solve_body_(Body, Choice, D1, Env, Run, S0, S).

solve_body_([], _, _, _, _, S, S).
solve_body_([G|Gs], Choice, D, Env, Run, S0, S) :-
    (   G == !
    ->  prolog_cut_to(Choice),
        solve_body_(Gs, Choice, D, Env, Run, S0, S)
    ;   solve_(G, D, Env, Run, S0, S1),
        solve_body_(Gs, Choice, D, Env, Run, S1, S)
    ).

% Trying another clause once a primitive has run since the call began
% would replay the cell from a state it is no longer in.
no_effect_since_(Run, Effects0, T) :-
    arg(1, Run, Effects),
    (   Effects =:= Effects0
    ->  true
    ;   throw(error(tskmstr(backtrack_after_motion(T)), _))
    ).

commit_effect_(Run, S) :-
    arg(1, Run, N0),
    N is N0 + 1,
    nb_setarg(1, Run, N),
    nb_setarg(2, Run, S).

trace_(Run, Entry) :-
    arg(3, Run, Trace0),
    nb_setarg(3, Run, [Entry|Trace0]).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(task_depth_exceeded(Max, T)), _)) -->
    [ 'Task nesting deeper than ~d levels (runaway recursion?) at ~p'-
      [Max, T] ].
prolog:message(error(tskmstr(backtrack_after_motion(T)), _)) -->
    [ 'Task ~p failed after the robot had moved; not trying an '-[T],
      'alternative from a state the cell is no longer in' ].
prolog:message(no_solution(T)) -->
    [ 'No taught task for ~p succeeded'-[T] ].
prolog:message(interrupted) -->
    [ 'Interrupted: the rest of the command was not executed' ].

/*  The command interpreter (thesis 5.5): a meta-interpreter over the
    task library value, and the one place where a command is resolved,
    planned and executed.

    A command (the templates of one sentence) is handled in two passes:

      1. Planning, on a copy of the cell's state.  Each goal is selected
         top-down, depth-first, clauses in order, with recursion and cut,
         exactly as Prolog would run the same clauses.  A goal is looked
         up among the primitives and the taught tasks first: an unknown
         verb is a result (`unknown_task`) before any frame is resolved
         or vision consulted.  Only then are the goal's frames resolved
         (the goal is about to run), and a primitive is planned: its
         task equation solved, its joints checked, its geometry checked.
         A raised error stops the plan, naming the step.  A goal with no
         matching clause fails as in Prolog, and the next clause is
         tried: the steps planned on the way are values, dropped on
         backtracking, since nothing has moved.
      2. Execution, only when the whole plan succeeded: each planned step
         in turn, the state following each acknowledged step.  When a
         step fails, the rest is not executed and the outcome says which
         steps were done and which were not.
*/
:- module(interpreter,
          [ interpreter_env/4,         % +Library, +Primitives, +Options, -Env
            interpret/5,               % +Template, +Env, +State0, -State,
                                       % -Outcome
            interpret/6,               % +Template, +Env, +State0, -State,
                                       % -Outcome, -Trace
            interpret_command/6,       % +Templates, +Env, +State0, -State,
                                       % -Outcome, -Report
            interpret_plan/4,          % +Templates, +Env, +State0, -Plan
            interpret_steps/5          % +Steps, +Env, +State0, -State,
                                       % -Outcome
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(task_library, [task_library_verb_tasks/3, task_head_verb/2]).
:- use_module(frames, [template_words/2]).
:- use_module(port, [port_note/3, port_emit/2]).

:- meta_predicate
    interpreter_env(+, :, +, -).

/** <module> Meta-interpreter, planner and executor loop

The environment is `env(Library, Primitives, MaxDepth, Flags)`
(interpreter_env/4's options: max_depth(N), plan_only(B), fresh(B),
port(Port), the event port for the interpreter's own notes):

  - `Library`, a task library value (task_library.pl);
  - `Primitives`, a module-qualified closure over the state, called as
      - `call(Primitives, form, Template, Action)` semidet, pure:
        Template has the form of a primitive (table 5.5), asking for
        Action (unresolved frames);
      - `call(Primitives, begin, S0, S)`: a new command begins;
      - `call(Primitives, distribute, T, S0, Ts)` (optional; semidet):
        a top-level template over several parts (`all the bolts`) as
        one template per part, planned in its place with the rest of
        the command (a closure without it: T as it is);
      - `call(Primitives, expand, T0-T, S0, Body)` (optional;
        semidet): a template of a verb the library has no task of, as
        the body of a standard task (pick up, put, release:
        standard_tasks.pl); T0 as said, T with its frames resolved
        (asked first with check(T0), whether T0 is one: nothing is
        said, then with T0-T after resolving);
      - `call(Primitives, resolve, T0, T, S0, S)`: resolve the frames of
        the template T0 (a task goal about to be matched);
      - `call(Primitives, task, T, Body, S0)` (optional): a taught
        task's clause T :- Body about to be tried on S0; raises to
        refuse it whole (a plan error naming the goal), fails or
        succeeds to let it be tried;
      - (resolve and plan may raise `plan_state(Error, S1)`: Error,
        with S1 the state to keep, such as what vision saw);
      - `call(Primitives, plan, Action, S0, S, Step)`: plan Action on
        S0 (the copy; its frames were resolved by `resolve` on its
        template just before), giving the state after it and the Step
        to execute; raises when it cannot be done;
      - `call(Primitives, within, Verbs, Action0, Action)` (optional;
        semidet): Action0, a primitive of a task's body, as the Action
        to plan there, Verbs the verbs of the tasks it is in, innermost
        first (the executor's `within(Verbs, Action0)`: the cell file's
        motion defaults per verb, doc/kinematics.md "Paths in the
        planner"); a closure without it, and a primitive the operator
        typed, plan Action0 as it is;
      - `call(Primitives, run, Step, S0, Result)`: execute a planned
        step; Result `done(S)`, `failed(Error)` (nothing changed) or
        `partial(Error, S1)` (it failed after it changed the cell, S1
        telling what it did); an exception counts as `failed`;
      - `call(Primitives, report, S, _)` (optional; the session calls
        it after a failure during execution): what is held, where;
      - `call(Primitives, keep, SReal, SPlan, S)`: the state after a
        plan that is not executed in full: SReal with what planning
        learnt that stays true (what vision saw, the dialogue stack);
  - `MaxDepth`, the deepest nesting of tasks allowed;
  - `Flags`, `flags(PlanOnly, Fresh, Port)`: PlanOnly `true`: teach
    mode's dry run, where the primitives' run op reports each step and
    sends nothing (executor.pl's dry devices); nothing is recorded as
    done; Fresh `false` does not call `begin` (the `again` keyword:
    the frames resolved for the last command are used again).

The outcome is one of

  - `ok`
  - `unknown_task(Verb, Template)`: no primitive and no taught task
    head unifies with Template (at the top), or a task body calls a verb
    that has neither;
  - `failed(Error)`: the plan failed (Error names the step when the
    command has more than one: tskmstr(step_failed(...))), a step
    failed during execution (tskmstr(execution_failed(...)) when there
    were several), the depth limit was reached, or `no_solution(T)`:
    the tasks exist but none succeeded.

The report of interpret_command/6 is
`report(Trace, Steps, Done)`: the trace (`call(Depth, Template)` and
`primitive(Depth, Template)` in the order the tasks were expanded), the
planned steps `planned(N, Goal, Where, Step)` (Where the task clauses
it came from, innermost first, `Verb-Index`), and the steps executed
`done(N, Step, StateBefore)` in order.
*/

%!  interpreter_env(+Library, :Primitives, +Options, -Env) is det.
%
%   Options: max_depth(N) (default 200), plan_only(Bool) (default
%   false), fresh(Bool) (default true).

interpreter_env(Library, Primitives, Options,
                env(Library, Primitives, Max, flags(PlanOnly, Fresh, Port))) :-
    must_be(list, Options),
    env_options_(Options, MaxS, PlanOnlyS, FreshS, PortS),
    env_option_value_(MaxS, max_depth, Options, 200, Max),
    must_be(positive_integer, Max),
    env_option_value_(PlanOnlyS, plan_only, Options, false, PlanOnly),
    must_be_boolean_(PlanOnly),
    env_option_value_(FreshS, fresh, Options, true, Fresh),
    must_be_boolean_(Fresh),
    env_option_value_(PortS, port, Options, none, Port).

% env_options_(+Options, ?Max, ?PlanOnly, ?Fresh, ?Port): one pass over
% Options, each slot v(Value) of the first Name(Value) option of its
% name (the one option/3 takes), left unbound when there is none.
env_options_([], _, _, _, _).
env_options_([O|Os], M, P, F, Pt) :-
    env_option_(O, M, P, F, Pt),
    env_options_(Os, M, P, F, Pt).

env_option_(max_depth(X), M, _, _, _) :- !, env_first_(M, X).
env_option_(plan_only(X), _, P, _, _) :- !, env_first_(P, X).
env_option_(fresh(X), _, _, F, _) :- !, env_first_(F, X).
env_option_(port(X), _, _, _, Pt) :- !, env_first_(Pt, X).
env_option_(_, _, _, _, _).

env_first_(Slot, X) :-
    (   var(Slot)
    ->  Slot = v(X)
    ;   true
    ).

% The value of an option: its slot, else (Name = Value options, which
% option/3 also reads) option/3, else the default.
env_option_value_(Slot, Name, Options, Default, Value) :-
    (   nonvar(Slot)
    ->  Slot = v(Value)
    ;   memberchk(_ = _, Options)
    ->  Opt =.. [Name, Value],
        option(Opt, Options, Default)
    ;   Value = Default
    ).

must_be_boolean_(B) :-
    (   B == true
    ->  true
    ;   B == false
    ->  true
    ;   must_be(boolean, B)
    ).

%!  interpret(+Template, +Env, +State0, -State, -Outcome) is det.
%!  interpret(+Template, +Env, +State0, -State, -Outcome, -Trace) is det.
%
%   Plan and execute one command template.

interpret(Template, Env, S0, S, Outcome) :-
    interpret(Template, Env, S0, S, Outcome, _).

interpret(Template, Env, S0, S, Outcome, Trace) :-
    must_be(compound, Template),
    (   Template = cond(_, _, _)
    ->  true
    ;   template_verb_(Template, _)
    ),
    interpret_command([Template], Env, S0, S, Outcome, report(Trace, _, _)).

%!  interpret_command(+Templates, +Env, +S0, -S, -Outcome, -Report) is det.
%
%   Plan the whole command Templates (the templates of one sentence,
%   `cond/3` among them) on a copy of S0, then execute it.  S is S0 when
%   nothing was executed (with what planning learnt, see `keep`), else
%   the state after the last step that ran.
%
%   An interrupt (the ball `interrupted`) stops the command like an
%   error.
%
%   Templates may be planned(Plan), a Plan of interpret_plan/4 made on
%   S0 itself: it is executed as planned (the command is not planned
%   again).
%   @error domain_error(plan_of_state, Plan) for a plan made on another
%          state.

interpret_command(Templates, Env, S0, S, Outcome,
                  report(Trace, Steps, Done)) :-
    (   Templates = planned(Plan)
    ->  (   Plan = plan(PS0, S1, Planned, Trace),
            PS0 == S0
        ->  true
        ;   domain_error(plan_of_state, Plan)
        )
    ;   plan_command_(Templates, Env, S0, S1, Planned, Trace)
    ),
    Env = env(_, Prims, _, flags(PlanOnly, _, _)),
    (   Planned = planned(SP1, Rev)
    ->  reverse(Rev, Steps),
        execute_(Steps, Env, S1, SP1, S, Done0, Outcome),
        (   PlanOnly == true
        ->  Done = []
        ;   Done = Done0
        )
    ;   Steps = [], Done = [],
        planning_outcome_(Planned, Templates, Outcome, SPlan),
        (   var(SPlan)
        ->  S = S1
        ;   once(call(Prims, keep, S1, SPlan, S))
        )
    ).

%!  interpret_plan(+Templates, +Env, +S0, -Plan) is semidet.
%
%   Plan the whole command Templates as interpret_command/6 does,
%   executing nothing; Plan is for interpret_command/6 (planned(Plan))
%   on the same S0 with an environment of the same primitives.  Fails
%   when the command does not plan (it has no solution, is unknown or a
%   step cannot be planned).

interpret_plan(Templates, Env, S0, plan(S0, S1, Planned, Trace)) :-
    plan_command_(Templates, Env, S0, S1, Planned, Trace),
    Planned = planned(_, _).

plan_command_(Templates, Env, S0, S1, Planned, Trace) :-
    must_be(list, Templates),
    Env = env(_, Prims, _, flags(_, Fresh, _)),
    (   Fresh == true
    ->  once(call(Prims, begin, S0, S1))
    ;   S1 = S0
    ),
    length(Templates, NT),
    Run = run(0, []),                     % steps so far, trace
    catch(( plan_templates_(Templates, NT, Env, Run, S1, SP, [], RevSteps)
          ->  Planned = planned(SP, RevSteps)
          ;   Planned = no_solution
          ),
          Ball,
          Planned = ball(Ball)),
    arg(2, Run, RevTrace),
    reverse(RevTrace, Trace).

planning_outcome_(no_solution, [T|_], failed(no_solution(T)), _).
planning_outcome_(ball(B), _, Outcome, SPlan) :-
    ball_outcome_(B, Outcome, SPlan).

ball_outcome_(unknown_task_(Verb, T), unknown_task(Verb, T), _) :- !.
ball_outcome_(plan_failed(E, SPlan), failed(E), SPlan) :- !.
ball_outcome_(E, failed(E), _).

% plan_templates_(+Ts, +NT, +Env, +Run, +S0, -S, +Steps0, -Steps)
plan_templates_([], _, _, _, S, S, Steps, Steps).
plan_templates_([T|Ts], NT, Env, Run, S0, S, Steps0, Steps) :-
    (   T = cond(SubConj, Checks, CondTs)
    ->  condition_(SubConj, Checks, Env, S0, S1, Holds),
        (   Holds == true
        ->  append(CondTs, Ts, Ts1),
            plan_templates_(Ts1, NT, Env, Run, S1, S, Steps0, Steps)
        ;   plan_templates_(Ts, NT, Env, Run, S1, S, Steps0, Steps)
        )
    ;   distribute_(Env, T, S0, TsT),
        TsT \== [T]
    ->  append(TsT, Ts, Ts1),
        plan_templates_(Ts1, NT, Env, Run, S0, S, Steps0, Steps)
    ;   top_(T, NT, Env, Run, S0, S1, Steps0, Steps1),
        plan_templates_(Ts, NT, Env, Run, S1, S, Steps1, Steps)
    ).

% A template over several parts (`all the bolts`): once per instance,
% all planned with the rest of the command (frames.pl,
% distribute_template/4, through the primitives' optional `distribute`).
distribute_(env(_, Prims, _, _), T, S0, Ts) :-
    catch(once(call(Prims, distribute, T, S0, Ts)),
          error(existence_error(_, _), _),
          fail).

% A standard task (pick up, put, release: standard_tasks.pl) through
% the primitives' optional `expand`, for a verb the library has no task
% of; a closure without it has none.
standard_(Prims, T, S, Body) :-
    catch(once(call(Prims, expand, T, S, Body)),
          error(existence_error(_, _), _),
          fail).

% The goal at the top: a primitive, else a taught task; a verb with
% neither is unknown before anything of the world is looked at.
top_(T0, NT, Env, Run, S0, S, Steps0, Steps) :-
    solve_(T0, 0, top(NT), Env, Run, S0, S, Steps0, Steps),
    !.
top_(T0, _, _, _, S0, _, _, _) :-
    throw(plan_failed(no_solution(T0), S0)).

template_verb_(T, Verb) :-
    (   catch(task_head_verb(T, Verb), error(type_error(_, _), _), fail)
    ->  true
    ;   type_error(command_template, T)
    ).

% solve_(+Goal, +Depth, +Where, +Env, +Run, +S0, -S, +Steps0, -Steps)
% Where: top(NTemplates) or in(Verb, Index, Outer) for a body goal.
solve_(T0, D, Where, Env, Run, S0, S, Steps0, Steps) :-
    Env = env(Lib, Prims, Max, _),
    (   D > Max
    ->  throw(error(tskmstr(task_depth_exceeded(Max, T0)), _))
    ;   true
    ),
    (   call(Prims, form, T0, Action)
    ->  resolve_goal_(Prims, T0, Where, Steps0, T, S0, S1),
        trace_(Run, primitive(D, T)),
        length(Steps0, N0),
        N is N0 + 1,
        where_verbs_(Where, Verbs),
        (   Verbs \== [],
            within_(Prims, Verbs, Action, Action0)
        ->  Action1 = Action0
        ;   Action1 = Action
        ),
        plan_step_(Prims, N, T, Where, Action1, S1, S, Step),
        Steps = [planned(N, T, Where, Step)|Steps0]
    ;   template_verb_(T0, Verb),
        task_library_verb_tasks(Lib, Verb, Tasks),
        (   Tasks == [],
            standard_(Prims, check(T0), S0, _)
        ->  resolve_goal_(Prims, T0, Where, Steps0, T, S0, S1),
            (   standard_(Prims, T0-T, S1, Body)
            ->  true
            ;   throw(unknown_task_(Verb, T))
            ),
            trace_(Run, call(D, T)),
            D1 is D + 1,
            prolog_current_choice(Choice),
            solve_body_(Body, 1, Verb-Where, Choice, D1, Env, Run, S1, S,
                        Steps0, Steps)
        ;   Tasks == []
        ->  throw(unknown_task_(Verb, T0))
        ;   resolve_goal_(Prims, T0, Where, Steps0, T, S0, S1),
            (   D =:= 0,
                \+ some_head_unifies_(Tasks, T)
            ->  throw(unknown_task_(Verb, T))
            ;   true
            ),
            solve_user_(T, Tasks, D, Where, Env, Run, S1, S, Steps0, Steps)
        )
    ).

plan_step_(Prims, N, T0, Where, Action, S0, S, Step) :-
    catch(once(call(Prims, plan, Action, S0, S, Step)), E,
          plan_error_(E, N, T0, Where, S0)).

resolve_goal_(Prims, T0, Where, Steps0, T, S0, S) :-
    length(Steps0, N0),
    N is N0 + 1,
    catch(once(call(Prims, resolve, T0, T, S0, S)), E,
          plan_error_(E, N, T0, Where, S0)).

% A step that cannot be planned: nothing moves.  The error names the
% step when there is more than one goal (a task, or a compound
% sentence); the planned state so far is kept for `keep`.
plan_error_(E, _, _, _, _) :-
    (   E == interrupted
    ;   E == cancelled
    ;   E = unknown_task_(_, _)
    ),
    !,
    throw(E).
plan_error_(plan_state(E, SK), N, T0, Where, _) :-
    !,
    plan_error_(E, N, T0, Where, SK).
plan_error_(E, N, T0, Where, S0) :-
    (   Where == top(1)
    ->  E1 = E
    ;   E = error(tskmstr(step_failed(_, _, _, _)), _)
    ->  E1 = E
    ;   where_words_(Where, WW),
        E1 = error(tskmstr(step_failed(N, T0, WW, E)), _)
    ),
    throw(plan_failed(E1, S0)).

where_words_(top(_), top).
where_words_(in(Verb, I, _), in(Verb, I)).

some_head_unifies_(Tasks, T) :-
    member(task(H, _, _), Tasks),
    unifiable(H, T, _),
    !.

% 5.5: top-down, depth-first, clauses in order.  The cut of a clause
% body prunes back to the choice point taken before its clause was
% selected (prolog_cut_to/1), which is Prolog's own cut.
solve_user_(T, Tasks, D, Where, Env, Run, S0, S, Steps0, Steps) :-
    D1 is D + 1,
    prolog_current_choice(Choice),
    member(Task, Tasks),
    copy_term(Task, task(T, Body, _)),
    trace_(Run, call(D, T)),
    task_guard_(Env, T, Body, Where, Steps0, S0),
    T = com(v(Verb, _), _, _, _),
    solve_body_(Body, 1, Verb-Where, Choice, D1, Env, Run, S0, S, Steps0,
                Steps).

% A taught task's clause about to be tried, through the primitives'
% optional `task` op (call(Prims, task, Goal, Body, S0)): it may refuse
% the clause as a whole, raising an error, as a step's plan would (the
% executor: a clause that opens the gripper on a part it holds and then
% grasps, issue 12); it fails, or is not there, for no objection.
task_guard_(env(_, Prims, _, _), T, Body, Where, Steps0, S0) :-
    catch(( call(Prims, task, T, Body, S0)
          ->  true
          ;   true
          ),
          E,
          task_guard_error_(E, T, Where, Steps0, S0)).

task_guard_error_(error(existence_error(procedure, _), _), _, _, _, _) :-
    !.
task_guard_error_(E, T, Where, Steps0, S0) :-
    length(Steps0, N0),
    N is N0 + 1,
    plan_error_(E, N, T, Where, S0).

% A body primitive's action with the verbs it is in, through the
% primitives' optional `within`.
within_(Prims, Verbs, Action0, Action) :-
    catch(once(call(Prims, within, Verbs, Action0, Action)),
          error(existence_error(_, _), _),
          fail).

% The verbs of the tasks a goal is in, innermost first.
where_verbs_(top(_), []).
where_verbs_(in(Verb, _, Outer), [Verb|Verbs]) :-
    where_verbs_(Outer, Verbs).

solve_body_([], _, _, _, _, _, _, S, S, Steps, Steps).
solve_body_([G|Gs], I, Verb, Choice, D, Env, Run, S0, S, Steps0, Steps) :-
    (   G == !
    ->  prolog_cut_to(Choice),
        solve_body_(Gs, I, Verb, Choice, D, Env, Run, S0, S, Steps0, Steps)
    ;   Verb = V-Outer,
        solve_(G, D, in(V, I, Outer), Env, Run, S0, S1, Steps0, Steps1),
        I1 is I + 1,
        solve_body_(Gs, I1, Verb, Choice, D, Env, Run, S1, S, Steps1, Steps)
    ).

trace_(Run, Entry) :-
    arg(2, Run, Trace0),
    nb_setarg(2, Run, [Entry|Trace0]).

% 5.5.2: "If the box is on the pallet, grasp the box." is treated as
% "grasp the box on the pallet": each check s(Subject, is|not, Adjs) is
% whether the frame Subject with those locatives agrees with the world
% model as planned so far.  Conditions on other adjectives, and other
% conjunctions than `if`, are not supported.
condition_(SubConj, Checks, Env, S0, S, Holds) :-
    (   SubConj \== if
    ->  throw(plan_failed(error(tskmstr(unsupported_condition(SubConj)), _),
                          S0))
    ;   true
    ),
    Env = env(_, Prims, _, flags(_, _, Port)),
    foldl(check_(Prims), Checks, S0-true, S-Holds),
    (   Holds == true
    ->  true
    ;   port_note(Port, "the condition does not hold: nothing done", [])
    ).

check_(Prims, s(Subject, Decl, Adjs), S0-H0, S-H) :-
    (   member(A, Adjs), A \= loc(_, _, _)
    ->  throw(plan_failed(error(tskmstr(unsupported_condition(A)), _), S0))
    ;   true
    ),
    T = com(v(check, []), nil, f(Subject, Adjs), nil),
    (   catch(once(call(Prims, resolve, T, _, S0, S1)),
              error(tskmstr(frame_disagrees(_)), _),
              fail)
    ->  True = true,
        S = S1
    ;   True = false,
        S = S0
    ),
    (   Decl == not
    ->  negate_(True, Value)
    ;   Value = True
    ),
    (   H0 == true, Value == true
    ->  H = true
    ;   H = false
    ).

negate_(true, false).
negate_(false, true).

%!  interpret_steps(+Steps, +Env, +S0, -S, -Outcome) is det.
%
%   Execute steps that were planned elsewhere (the reverse motions of
%   `undo`): Steps is a list of steps of the primitives' plan op.

interpret_steps(Steps0, Env, S0, S, Outcome) :-
    must_be(list, Steps0),
    findall(planned(I, com(v(undo, []), nil, nil, nil), top(1), St),
            nth1(I, Steps0, St), Steps),
    exec_steps_(Steps, Env, S0, S, [], _, Result),
    (   Result == ok
    ->  Outcome = ok
    ;   Result = failed_at(_, E),
        Outcome = failed(E)
    ).

% Execution: every planned step in turn.
execute_(Steps, Env, S0, SPlan, S, Done, Outcome) :-
    Env = env(_, Prims, _, _),
    length(Steps, NS),
    exec_steps_(Steps, Env, S0, S1, [], RevDone, Result),
    reverse(RevDone, Done),
    (   Result == ok
    ->  once(call(Prims, keep, S1, SPlan, S)),
        Outcome = ok
    ;   Result = failed_at(K, E),
        once(call(Prims, keep, S1, SPlan, S)),
        (   NS =:= 1
        ->  Outcome = failed(E)
        ;   exec_words_(Steps, Done, K, E, Outcome)
        )
    ).

% Between two steps the port is polled: `stop` typed ahead (a batch
% file's next line) stops the command there, as Ctrl-C does.
exec_steps_([], _, S, S, Done, Done, ok).
exec_steps_([planned(N, _, _, Step)|Ps], Env, S0, S, Done0, Done, Result) :-
    Env = env(_, Prims, _, flags(_, _, Port)),
    (   Done0 \== [],
        catch(port_emit(Port, poll(Poll)), interrupted, Poll = stop),
        Poll == stop
    ->  Ball = stopped
    ;   catch(( once(call(Prims, run, Step, S0, R))
              ->  true
              ;   R = failed(error(tskmstr(step_not_run(N)), _))
              ),
              Ball, R = failed(Ball))
    ),
    (   nonvar(Ball)
    ->  S = S0, Done = Done0,
        Result = failed_at(N, Ball)
    ;   R = done(S1)
    ->  exec_steps_(Ps, Env, S1, S, [done(N, Step, S0)|Done0], Done,
                    Result)
    ;   R = partial(E, S2)
    ->  S = S2, Done = [done(N, Step, S0)|Done0],
        Result = failed_at(N, E)
    ;   R = failed(E)
    ->  S = S0, Done = Done0,
        Result = failed_at(N, E)
    ;   type_error(step_result, R)
    ).

% Done: the steps executed, the failed one among them when it moved the
% arm before it failed (partial); Not done: the others.
exec_words_(Steps, Done, K, E,
            failed(error(tskmstr(execution_failed(K, T, WW, E, DoneTs,
                                                  NotTs)), _))) :-
    memberchk(planned(K, T, Where, _), Steps),
    where_words_(Where, WW),
    findall(Tk, ( member(done(I, _, _), Done),
                  memberchk(planned(I, Tk, _, _), Steps) ), DoneTs),
    findall(Tk, ( member(planned(I, Tk, _, _), Steps),
                  I >= K,
                  \+ memberchk(done(I, _, _), Done) ), NotTs).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(task_depth_exceeded(Max, T)), _)) -->
    [ 'Task nesting deeper than ~d levels (runaway recursion?) at ~p'-
      [Max, T] ].
prolog:message(error(tskmstr(step_failed(N, T, Where, E)), _)) -->
    { template_words(T, Words) },
    (   { Where = in(Verb, I) }
    ->  [ 'step ~d of ~w (~s), step ~d of the plan: '-[I, Verb, Words, N] ]
    ;   [ 'step ~d (~s): '-[N, Words] ]
    ),
    '$messages':translate_message(E),
    [ nl, 'Nothing was sent: the command was planned first' ].
prolog:message(error(tskmstr(execution_failed(K, T, Where, E, DoneTs,
                                              NotTs)), _)) -->
    { template_words(T, Words) },
    (   { Where = in(Verb, I) }
    ->  [ 'step ~d of ~w (~s), step ~d of the plan, failed: '-
          [I, Verb, Words, K] ]
    ;   [ 'step ~d (~s) failed: '-[K, Words] ]
    ),
    '$messages':translate_message(E),
    [ nl ],
    steps_words_('Done', DoneTs),
    [ nl ],
    steps_words_('Not done', NotTs).
prolog:message(error(tskmstr(step_not_run(N)), _)) -->
    [ 'step ~d could not be run'-[N] ].
prolog:message(no_solution(T)) -->
    [ 'No taught task for ~p succeeded'-[T] ].
prolog:message(interrupted) -->
    [ 'Interrupted: the rest of the command was not executed' ].
prolog:message(stopped) -->
    [ 'stopped (stop was typed): the rest of the command was not executed' ].
prolog:message(error(tskmstr(unsupported_condition(teach)), _)) -->
    !,
    [ 'Conditions ("if ...") are not supported inside a task explanation: \c
       a taught task is a list of commands; teach each case as an \c
       alternative (teach the command again for the other case)' ].
prolog:message(error(tskmstr(unsupported_condition(What)), _)) -->
    [ 'Conditions with ~p are not supported (thesis 5.5.2): only "if" \c
       and where a frame is'-[What] ].

steps_words_(Label, []) -->
    !,
    [ '~w: nothing'-[Label] ].
steps_words_(Label, Ts) -->
    { maplist(template_words, Ts, Ws),
      atomic_list_concat(Ws, '; ', Text) },
    [ '~w: ~w'-[Label, Text] ].

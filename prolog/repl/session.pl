/*  The TSKMSTR session: the read-execute loop of thesis 5.1.

    A line is either one of the keywords of 5.1 (world, log, list, save,
    consult, end, exit, and help) or an English command.  An English
    command is parsed into command templates, and each template in turn
    is resolved to frames and run by the interpreter; the first that
    does not succeed stops the rest.  Every outcome is reported, and the
    session goes on: only `exit` and the end of input end it.

    The session owns the dialogue (every question is asked through it)
    and threads all state: the cell's state (world model, dialogue
    stack), the task library and the log.  What it knows of the cell and
    the language comes in a services term, so tests can run the loop on
    stand-ins and the launcher wires the real components.
*/
:- module(session,
          [ session_new/4,             % +Dialogue, +Services, +Options, -S
            session_run/2,             % +Session0, -Session
            session_line/4,            % +Line, +Session0, -Session, -Go
            session_state/2,           % +Session, -State
            session_library/2,         % +Session, -Library
            session_log/2,             % +Session, -Log
            services/2,                % -Services, +Parts
            session_service/3,         % +Session, +Name, -Closure
            session_dialogue/2,        % +Session, -Dialogue
            session_lang/2,            % +Session, -LangCtx
            session_update/3,          % +Session0, +Changes, -Session
            session_execute/3,         % +Template, +Session0, -Session
            session_parse/5,           % +Session, +Line, +LangCtx0,
                                       % -Templates, -LangCtx
            session_option/2,          % +Session, ?Option
            session_journal_task/2     % +Session, +Task
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(dialogue).
:- use_module('../tasks/interpreter').
:- use_module('../tasks/task_library').
:- use_module('../tasks/task_file').
:- use_module(recovery).

/** <module> The session: keywords, English commands, outcomes

Services, built with services/2 from a list of `Name(Closure)`:

  - `parse(P)`: `call(P, Text, Context0, Templates, Context)`, raising
    a syntax error; Context is the language's memory of what pronouns
    refer to (`none` at the start);
  - `resolve(R)`: `call(R, Dialogue, Template0, State0, State, Template)`,
    frame resolution (5.5), may ask questions and consult vision;
  - `primitives(Pr)`: `call(Pr, Dialogue, Op, ...)`, the primitives for
    the interpreter, given the dialogue to report through;
  - `describe(W)`: `call(W, Dialogue, State)`, the `world` keyword;
  - `teach(T)`: `call(T, Session0, Verb, Template, Session)`: what
    answering y to `Unknown Task` does (issue 9; until then a note
    that teaching is not available);
  - `shutdown(X)`: `call(X, State)` at exit;
  - `new_verb(V)`: `call(V, Word, Context0, Context)`, the language
    context with Word also a verb (teaching a verb the dictionary does
    not know; the verbs of consulted tasks); `none` (the default): no
    new verbs.

The session value is
`session(Dialogue, Services, Library, State, Log, Options, LangCtx)`,
LangCtx the language's context (what pronouns refer to), Log a list
of `entry(N, Text, Templates, Trace, Outcome)`, newest first.
*/

%!  services(-Services, +Parts) is det.
%
%   Services from a list of parse(P), resolve(R), primitives(Pr),
%   describe(W), teach(T), shutdown(X), primitive_verbs(Verbs); all
%   but parse and primitives have defaults.
%
%   @error existence_error(service, Name) when parse or primitives is
%   missing.

services(services(All), Parts) :-
    must_be(list, Parts),
    required_(parse(_), Parts),
    required_(primitives(_), Parts),
    (   option(primitive_verbs(Vs), Parts)
    ->  must_be(list(atom), Vs)
    ;   task_file_primitive_verbs(Vs)
    ),
    Defaults = [ resolve(session:no_resolution_),
                 describe(session:no_world_),
                 teach(session:no_teach_),
                 shutdown(session:no_shutdown_),
                 dry_primitives(none),
                 new_verb(none),
                 primitive_verbs(Vs)
               ],
    merge_options(Parts, Defaults, All).

%!  session_service(+Session, +Name, -Closure) is det.
%
%   The service Name of the session (see services/2).

session_service(session(_, Sv, _, _, _, _, _), Name, Closure) :-
    service_(Sv, Name, Closure).

service_(services(All), Name, Closure) :-
    Opt =.. [Name, Closure],
    option(Opt, All).

required_(Opt, Parts) :-
    (   option(Opt, Parts)
    ->  true
    ;   functor(Opt, Name, _),
        existence_error(service, Name)
    ).

no_resolution_(_, T, S, S, T).
no_world_(D, _) :-
    dialogue_note(D, "No world model is loaded.", []).
no_teach_(S, _, _, S) :-
    session_dialogue_(S, D),
    dialogue_note(D, "Teach mode is not yet available in this version.", []).
no_shutdown_(_).

%!  session_new(+Dialogue, +Services, +Options, -Session) is det.
%
%   Options: state(State) (the cell's state, default `none`),
%   library(Library) (default empty), tasks(File) (consulted at start),
%   templates(Bool) (show each command's templates in the system
%   messages), max_depth(N) for the interpreter, journal(J) (a journal
%   of journal_open/2: each taught task is written to it) and
%   recover(ask|yes|no) (what to do with the journaled tasks of
%   sessions no longer running; default no).

session_new(D, Services, Options, Session) :-
    must_be(list, Options),
    option(state(State), Options, none),
    (   option(library(Lib0), Options)
    ->  true
    ;   task_library_empty(Lib0)
    ),
    Session0 = session(D, Services, Lib0, State, [], Options, none),
    (   option(tasks(File), Options)
    ->  consult_file_(File, Session0, Session1)
    ;   Session1 = Session0
    ),
    recover_journal_(Session1, Session).

%!  session_option(+Session, ?Option) is semidet.
%
%   An option the session was made with (session_new/4).

session_option(session(_, _, _, _, _, Opts, _), Opt) :-
    option(Opt, Opts).

% Issue 9, 17: every task is written to the session's journal (option
% journal(J), a journal of prolog/tasks/journal.pl) as soon as its teach
% session ends; `save` clears this session's entries.  At the start, the
% tasks journaled by sessions no longer running are offered back
% (option recover(ask|yes|no), default no: prolog/repl/recovery.pl).
recover_journal_(S0, S) :-
    (   session_option(S0, journal(J))
    ->  S0 = session(D, Sv, Lib0, St, Log, Opts, LC),
        service_(Sv, primitive_verbs, Verbs),
        option(recover(Mode), Opts, no),
        recovery_offer(J, D, Mode, Verbs, Lib0, Lib),
        new_verbs_(Sv, Lib, LC, LC1),
        S = session(D, Sv, Lib, St, Log, Opts, LC1)
    ;   S = S0
    ).

%!  session_journal_task(+Session, +Task) is det.
%
%   Append Task to the journal, if the session has one, synced to the
%   disk before going on; a write that fails is reported and the session
%   goes on (the task stays in the library).

session_journal_task(S, Task) :-
    (   session_option(S, journal(J))
    ->  session_dialogue_(S, D),
        recovery_journal_task(J, D, Task)
    ;   true
    ).

%!  session_state(+Session, -State) is det.
%!  session_library(+Session, -Library) is det.
%!  session_log(+Session, -Log) is det.
%
%   Log is oldest first.

session_state(session(_, _, _, State, _, _, _), State).
session_library(session(_, _, Lib, _, _, _, _), Lib).
session_log(session(_, _, _, _, Log, _, _), Entries) :-
    reverse(Log, Entries).

session_dialogue_(session(D, _, _, _, _, _, _), D).

%!  session_dialogue(+Session, -Dialogue) is det.
%!  session_lang(+Session, -LangCtx) is det.

session_dialogue(S, D) :-
    session_dialogue_(S, D).

session_lang(session(_, _, _, _, _, _, LC), LC).

%!  session_update(+Session0, +Changes, -Session) is det.
%
%   Changes is a list of library(L), state(S), lang(LC).

session_update(S0, Changes, S) :-
    must_be(list, Changes),
    foldl(change_, Changes, S0, S).

change_(library(L), session(D, Sv, _, St, Log, O, LC),
        session(D, Sv, L, St, Log, O, LC)).
change_(state(St), session(D, Sv, L, _, Log, O, LC),
        session(D, Sv, L, St, Log, O, LC)).
change_(lang(LC), session(D, Sv, L, St, Log, O, _),
        session(D, Sv, L, St, Log, O, LC)).

%!  session_execute(+Template, +Session0, -Session) is det.
%
%   Run one command template (frames resolved again, interpreter,
%   outcome reported as for a typed command).  Used by teach mode's
%   `Execute?`.

session_execute(T, S0, S) :-
    run_templates_([T], S0, S1, [], _, Outcome),
    outcome_(Outcome, S1, S).

%!  session_run(+Session0, -Session) is det.
%
%   Read and execute lines until `exit` or the end of input, then shut
%   the cell down.  An interrupt while reading or executing stops that
%   command only.

session_run(S0, S) :-
    session_dialogue_(S0, D),
    catch(dialogue_read_command(D, "> ", Line), interrupted,
          Line = interrupted_),
    (   Line == end_of_file
    ->  dialogue_note(D, "end of input", []),
        shutdown_(S0),
        S = S0
    ;   Line == interrupted_
    ->  dialogue_note(D, "Interrupted", []),
        session_run(S0, S)
    ;   session_line(Line, S0, S1, Go),
        (   Go == exit
        ->  shutdown_(S1),
            S = S1
        ;   session_run(S1, S)
        )
    ).

shutdown_(S) :-
    S = session(D, Sv, _, State, _, _, _),
    service_(Sv, shutdown, X),
    catch(call(X, State), E, dialogue_message(D, error, E)).

%!  session_line(+Line, +Session0, -Session, -Go) is det.
%
%   Execute one input line; Go is `continue` or `exit`.

session_line(Line, S0, S, Go) :-
    must_be(string, Line),
    session_dialogue_(S0, D),
    split_string(Line, " \t", " \t", Words0),
    exclude(==(""), Words0, Words),
    (   Words == []
    ->  S = S0,
        Go = continue
    ;   Words = [W0|Args],
        string_lower(W0, W1),
        atom_string(Keyword, W1),
        keyword_(Keyword, Arity),
        length(Args, N),
        N =< Arity
    ->  catch(keyword_run_(Keyword, Args, S0, S, Go), Ball,
              ( keyword_failed_(D, Ball), S = S0, Go = continue ))
    ;   catch(command_(Line, S0, S), interrupted,
              ( dialogue_message(D, informational, interrupted), S = S0 )),
        Go = continue
    ).

keyword_failed_(D, interrupted) :-
    !,
    dialogue_note(D, "Interrupted", []).
keyword_failed_(D, E) :-
    dialogue_message(D, error, E).

% keyword_(Word, MaxArgs): a line is a keyword when its first word is
% one and at most MaxArgs words follow (else it is English, such as
% "list the tasks" would be if a verb `list` were taught).
keyword_(world, 0).
keyword_(log, 0).
keyword_(list, 1).
keyword_(save, 1).
keyword_(consult, 1).
keyword_(end, 0).
keyword_(exit, 0).
keyword_(help, 0).

keyword_run_(exit, [], S, S, exit) :-
    session_dialogue_(S, D),
    dialogue_note(D, "Shutting down the cell.", []).
keyword_run_(help, [], S, S, continue) :-
    session_dialogue_(S, D),
    forall(help_line_(L), dialogue_say(D, "~w", [L])).
keyword_run_(end, [], S, S, continue) :-
    session_dialogue_(S, D),
    dialogue_note(D, "end: finishes a task explanation in teach mode; \c
                      there is no teach session open.", []).
keyword_run_(world, [], S, S, continue) :-
    S = session(D, Sv, _, State, _, _, _),
    service_(Sv, describe, W),
    call(W, D, State).
keyword_run_(log, [], S, S, continue) :-
    session_dialogue_(S, D),
    session_log(S, Entries),
    (   Entries == []
    ->  dialogue_say(D, "The log is empty.", [])
    ;   forall(member(E, Entries), log_entry_(D, E))
    ).
keyword_run_(list, Args, S, S, continue) :-
    session_dialogue_(S, D),
    (   Args = [File]
    ->  list_file_(D, File)
    ;   session_library(S, Lib),
        task_library_listing(Lib, Text),
        dialogue_say_text(D, Text)
    ).
keyword_run_(save, Args, S, S, continue) :-
    session_dialogue_(S, D),
    file_argument_(D, Args, "Save the tasks to which file?", File),
    (   File == none
    ->  true
    ;   session_library(S, Lib),
        task_file_save(File, Lib),
        task_library_tasks(Lib, Tasks),
        length(Tasks, N),
        dialogue_note(D, "saved ~d task clause(s) to ~w", [N, File]),
        (   session_option(S, journal(J))
        ->  recovery_clear(J, D)
        ;   true
        )
    ).
keyword_run_(consult, Args, S0, S, continue) :-
    session_dialogue_(S0, D),
    file_argument_(D, Args, "Consult which task file?", File),
    (   File == none
    ->  S = S0
    ;   consult_file_(File, S0, S)
    ).

help_line_("Type an English command ending in a full stop, or a keyword:").
help_line_("  world          the parts, features and affixments of the cell").
help_line_("  log            the commands so far, templates, expanded tasks").
help_line_("  list [FILE]    the taught tasks as Prolog clauses, or FILE").
help_line_("  save [FILE]    save the taught tasks to FILE").
help_line_("  consult [FILE] load tasks from FILE (read as data, never run)").
help_line_("  end            finish a task explanation in teach mode").
help_line_("  exit           leave TSKMSTR and shut the cell down").
help_line_("  help           this list").

file_argument_(_, [File0], _, File) :-
    !,
    atom_string(File, File0).
file_argument_(D, [], Question, File) :-
    dialogue_ask_line(D, Question, Line),
    (   ( Line == end_of_file ; Line == "" )
    ->  dialogue_note(D, "no file given", []),
        File = none
    ;   atom_string(File, Line)
    ).

list_file_(D, File0) :-
    atom_string(File, File0),
    read_file_to_string(File, Text, []),
    dialogue_say_text(D, Text).

consult_file_(File, S0, S) :-
    S0 = session(D, Sv, Lib0, State, Log, Opts, LC),
    service_(Sv, primitive_verbs, Verbs),
    task_file_consult(File, Verbs, [progress(session:consult_progress_(D))],
                      Lib0, Lib, N),
    dialogue_note(D, "consulted ~w: ~d task clause(s)", [File, N]),
    new_verbs_(Sv, Lib, LC, LC1),
    S = session(D, Sv, Lib, State, Log, Opts, LC1).

consult_progress_(D, K, Bytes, Total) :-
    P is 100 * Bytes // max(1, Total),
    dialogue_note(D, "reading: ~d clause(s), ~d%", [K, P]).

% Every verb of the library a word of the language context.
new_verbs_(Sv, Lib, LC, LC1) :-
    service_(Sv, new_verb, NewVerb),
    task_library_verbs(Lib, Taught),
    (   NewVerb == none
    ->  LC1 = LC
    ;   foldl(NewVerb, Taught, LC, LC1)
    ).

% (The verbs of a task file are its heads' verbs: each becomes a word
% of the language, so a file of tasks for verbs the dictionary lacks
% works in a fresh session.)

log_entry_(D, entry(N, Text, Templates, Trace, Outcome)) :-
    dialogue_say(D, "~d: ~s", [N, Text]),
    forall(member(T, Templates), dialogue_say(D, "    template ~q", [T])),
    forall(member(E, Trace), log_trace_(D, E)),
    dialogue_say(D, "    outcome ~q", [Outcome]).

log_trace_(D, call(Depth, T)) :-
    Indent is 4 + 2 * Depth,
    dialogue_say(D, "~t~*|task ~q", [Indent, T]).
log_trace_(D, primitive(Depth, T)) :-
    Indent is 4 + 2 * Depth,
    dialogue_say(D, "~t~*|primitive ~q", [Indent, T]).

% An English command: parse, then resolve and interpret each template
% in order, stopping at the first that does not succeed.
command_(Line, S0, S) :-
    S0 = session(D, Sv, Lib, State0, Log0, Opts, LC0),
    dialogue_note(D, "Imperative Command: ~s", [Line]),
    catch(session_parse(S0, Line, LC0, Templates, LC1), E, true),
    (   E == interrupted
    ->  throw(E)
    ;   true
    ),
    length(Log0, N0),
    N is N0 + 1,
    (   nonvar(E)
    ->  dialogue_message(D, error, E),
        Entry = entry(N, Line, [], [], failed(E)),
        S = session(D, Sv, Lib, State0, [Entry|Log0], Opts, LC0)
    ;   dialogue_note(D, "Syntax : ok", []),
        (   option(templates(true), Opts)
        ->  forall(member(T, Templates), dialogue_note(D, "template ~q", [T]))
        ;   true
        ),
        S1 = session(D, Sv, Lib, State0, Log0, Opts, LC1),
        run_templates_(Templates, S1, S2, [], Trace, Outcome),
        S2 = session(_, _, Lib2, State2, Log2, _, LC2),
        Entry = entry(N, Line, Templates, Trace, Outcome),
        S3 = session(D, Sv, Lib2, State2, [Entry|Log2], Opts, LC2),
        outcome_(Outcome, S3, S)
    ).

%!  session_parse(+Session, +Line, +LangCtx0, -Templates, -LangCtx) is det.
%
%   Parse Line with the session's parse service.  When the only thing
%   wrong is that the verb is a word the dictionary does not know (the
%   line parses once that word is a verb, and it is the verb of a
%   template), ask `Unknown word 'stack' at column 1: teach it as a new
%   verb?(y/n)`; yes makes it a verb for the session (service new_verb)
%   and gives the templates, so the command goes on to `Unknown Task`
%   and teach mode.
%
%   @error the parse service's error (a no, or anything else wrong);
%   tskmstr(no_meaning(Line)) when the parse service fails

session_parse(S, Line, LC0, Templates, LC) :-
    session_service(S, parse, Parse),
    (   catch(call(Parse, Line, LC0, Templates0, LC1), E, true)
    ->  true
    ;   E = error(tskmstr(no_meaning(Line)), _)
    ),
    (   var(E)
    ->  Templates = Templates0,
        LC = LC1
    ;   E = error(syntax_error(unknown_word(W0, Col, _)), _),
        session_service(S, new_verb, NewVerb),
        NewVerb \== none,
        atom_string(W, W0),
        \+ memberchk(W, [y, yes, n, no]),     % a stray answer, not a verb
        call(NewVerb, W, LC0, LCv),
        catch(call(Parse, Line, LCv, Ts, LC2), _, fail),
        sub_term(com(v(V, _), _, _, _), Ts),
        V == W
    ->  session_dialogue_(S, D),
        format(string(Q), "Unknown word '~w' at column ~w: teach it as a \c
                           new verb?(y/n)", [W, Col]),
        dialogue_ask_yn(D, Q, Answer),
        (   Answer == yes
        ->  Templates = Ts,
            LC = LC2
        ;   throw(E)
        )
    ;   throw(E)
    ).

run_templates_([], S, S, Trace, Trace, ok).
run_templates_([T0|Ts], S0, S, Trace0, Trace, Outcome) :-
    (   T0 = cond(SubConj, Checks, CondTs)
    ->  condition_(SubConj, Checks, S0, S1, Holds, Outcome1),
        (   Outcome1 \== ok
        ->  S = S1, Trace = Trace0, Outcome = Outcome1
        ;   Holds == true
        ->  append(CondTs, Ts, Ts1),
            run_templates_(Ts1, S1, S, Trace0, Trace, Outcome)
        ;   run_templates_(Ts, S1, S, Trace0, Trace, Outcome)
        )
    ;   run_template_(T0, S0, S1, Trace0, Trace1, Outcome1),
        (   Outcome1 == ok
        ->  run_templates_(Ts, S1, S, Trace1, Trace, Outcome)
        ;   S = S1,
            Trace = Trace1,
            Outcome = Outcome1
        )
    ).

run_template_(T0, S0, S, Trace0, Trace, Outcome) :-
    S0 = session(D, Sv, Lib, State0, Log, Opts, LC),
    service_(Sv, resolve, Resolve),
    service_(Sv, primitives, Prims),
    (   catch(call(Resolve, D, T0, State0, State1, T), E, true)
    ->  true
    ;   E = error(tskmstr(unresolved(T0)), _)
    ),
    (   nonvar(E)
    ->  S = S0,
        Trace = Trace0,
        Outcome = failed(E)
    ;   interpreter_options_(Opts, IOpts),
        interpreter_env(Lib, call(Prims, D), IOpts, Env),
        interpret(T, Env, State1, State2, Outcome, Trace1),
        append(Trace0, Trace1, Trace),
        S = session(D, Sv, Lib, State2, Log, Opts, LC)
    ).

% 5.5.2: "If the box is on the pallet, grasp the box." is treated as
% "grasp the box on the pallet": each check s(Subject, is|not, Adjs) is
% whether the frame Subject with those locatives agrees with the world
% model.  Conditions on other adjectives, and other conjunctions than
% `if`, are not supported.
condition_(SubConj, Checks, S0, S, Holds, Outcome) :-
    (   SubConj \== if
    ->  S = S0,
        Outcome = failed(error(tskmstr(unsupported_condition(SubConj)), _))
    ;   catch(foldl(check_, Checks, S0-true, S-Holds), E, true)
    ->  (   var(E)
        ->  Outcome = ok,
            (   Holds == true
            ->  true
            ;   session_dialogue_(S0, D),
                dialogue_note(D, "the condition does not hold: nothing \c
                                  done", [])
            )
        ;   S = S0,
            Outcome = failed(E)
        )
    ).

check_(s(Subject, Decl, Adjs), S0-H0, S-H) :-
    (   member(A, Adjs), A \= loc(_, _, _)
    ->  throw(error(tskmstr(unsupported_condition(A)), _))
    ;   true
    ),
    S0 = session(D, Sv, Lib, State0, Log, Opts, LC),
    service_(Sv, resolve, Resolve),
    T = com(v(check, []), nil, f(Subject, Adjs), nil),
    (   catch(call(Resolve, D, T, State0, State1, _),
              error(tskmstr(frame_disagrees(_)), _),
              fail)
    ->  True = true,
        S = session(D, Sv, Lib, State1, Log, Opts, LC)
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

interpreter_options_(Opts, IOpts) :-
    (   option(max_depth(M), Opts)
    ->  IOpts = [max_depth(M)]
    ;   IOpts = []
    ).

outcome_(ok, S, S) :-
    session_dialogue_(S, D),
    dialogue_say(D, "Ok", []).
outcome_(failed(E), S, S) :-
    session_dialogue_(S, D),
    dialogue_message(D, error, E),
    dialogue_say(D, "Failed", []).
outcome_(unknown_task(Verb, T), S0, S) :-
    session_dialogue_(S0, D),
    format(string(Q), "Unknown Task: ~w Do you wish to enter Teach mode?(y/n)",
           [Verb]),
    dialogue_ask_yn(D, Q, Answer),
    (   Answer == yes
    ->  session_service(S0, teach, Teach),
        call(Teach, S0, Verb, T, S)
    ;   S = S0
    ).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(no_meaning(Line)), _)) -->
    [ 'No command could be understood in "~s"'-[Line] ].
prolog:message(error(tskmstr(unsupported_condition(teach)), _)) -->
    !,
    [ 'Conditions ("if ...") are not supported inside a task explanation: \c
       a taught task is a list of commands; teach each case as an \c
       alternative (teach the command again for the other case)' ].
prolog:message(error(tskmstr(unsupported_condition(What)), _)) -->
    [ 'Conditions with ~p are not supported (thesis 5.5.2): only "if" \c
       and where a frame is'-[What] ].
prolog:message(error(tskmstr(unresolved(T)), _)) -->
    [ 'The frames of ~p could not be resolved'-[T] ].

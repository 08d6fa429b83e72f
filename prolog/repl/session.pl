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
            session_port/2,            % +Session, -Port
            session_interpreter/4,     % +Session, +Which, +Options, -Env
            session_journal_task/2,    % +Session, +Task
            session_keyword_phrase/2,  % ?Words, ?Keyword
            manner_speed/2             % ?Word, ?Percent
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(record)).
:- use_module(library(dcg/basics)).
:- use_module(dialogue).
:- use_module('../tasks/port', [port_ask_yn/3, port_note/3]).
:- use_module('../tasks/interpreter').
:- use_module('../tasks/task_library').
:- use_module('../tasks/task_file').
:- use_module('../tasks/frames', [template_words/2, frame_part/2]).
:- use_module('../language/answers', [question_answer/3,
                                       template_english/2]).
:- use_module('../language/semantics', [manner_adverb/1,
                                          template_first_reading/2,
                                          template_readings/2,
                                          placement_verb/1]).
:- use_module('../language/templates_tool', [message_text/2]).
:- use_module(recovery).
:- use_module('../language/input_guard', [input_guard_text/2]).

/** <module> The session: keywords, English commands, outcomes

Services, built with services/2 from a list of `Name(Closure)`:

  - `parse(P)`: `call(P, Text, Context0, Templates, Context)`, raising
    a syntax error; Context is the language's memory of what pronouns
    refer to (`none` at the start);
  - `primitives(Pr)`: `call(Pr, Port, Op, ...)`, the primitives closure
    of the interpreter (interpreter.pl) given the event port to report
    through; the interpreter resolves, plans and executes with it;
  - `dry_primitives(Pr)`: the same for teach mode's dry run (nothing
    sent; frames in the abstract), or `none`;
  - `describe(W)`: `call(W, Dialogue, State)`, the `world` keyword;
  - `teach(T)`: `call(T, Session0, Verb, Template, Session)`: what
    answering y to `Unknown Task` does (issue 9), or `none` (the
    default): the session has no teach mode, and an unknown task is
    reported and not done without the question;
  - `shutdown(X)`: `call(X, State)` at exit;
  - `new_verb(V)`: `call(V, Word, Context0, Context)`, the language
    context with Word also a verb (teaching a verb the dictionary does
    not know; the verbs of consulted tasks); `none` (the default): no
    new verbs.

The session value is `session(Config, State)`, two records
(library(record)): the fixed configuration

    session_config(dialogue, services, options)

and the state that changes from line to line

    session_state(library, cell, log, lang, undo, last)

`cell` the interpreter's state of the cell (executor.pl's cell_state),
`log` a list of `entry(N, Text, Templates, Trace, Outcome)`, newest
first, `lang` the language's context (what pronouns refer to), `undo`
the stack of `undo(Text, StateBefore, Done, Affixes)` (newest first;
Done the steps the command executed, Affixes the affix/unfix goals
among them) and `last` the last English command as `last(Text, Templates,
Phrase)` (Phrase its `at N percent` manner, or `none`)
or `none` (the `again` keyword).
*/

:- record session_config(dialogue, services, options = []).
:- record session_state(library, cell = none, log = [], lang = none,
                        undo = [], last = none).

%!  services(-Services, +Parts) is det.
%
%   Services from a list of parse(P), primitives(Pr), dry_primitives(D),
%   describe(W), teach(T), shutdown(X), new_verb(V),
%   reconnect(R) (call(R, Dialogue, State0, State): open the robot link
%   again and take the arm's state from the controller),
%   primitive_verbs(Verbs); all but parse and primitives have defaults.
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
    Defaults = [ describe(session:no_world_),
                 picture(session:no_picture_),
                 observe(none),
                 teach(none),
                 shutdown(session:no_shutdown_),
                 reconnect(session:no_reconnect_),
                 dry_primitives(none),
                 new_verb(none),
                 primitive_verbs(Vs)
               ],
    merge_options(Parts, Defaults, All).

%!  session_service(+Session, +Name, -Closure) is det.
%
%   The service Name of the session (see services/2).

session_service(session(C, _), Name, Closure) :-
    session_config_services(C, Sv),
    service_(Sv, Name, Closure).

service_(services(All), Name, Closure) :-
    Opt =.. [Name, Closure0],           % (All is merge_options/3's: one
    memberchk(Opt, All),                % Name(Value) of each name)
    Closure = Closure0.

required_(Opt, Parts) :-
    (   option(Opt, Parts)
    ->  true
    ;   functor(Opt, Name, _),
        existence_error(service, Name)
    ).

no_world_(D, _) :-
    dialogue_note(D, "No world model is loaded.", []).
no_shutdown_(_).
no_picture_(_, _) :-
    throw(error(tskmstr(no_picture), _)).

no_reconnect_(D, State, State) :-
    dialogue_note(D, "reconnect: there is no robot controller to \c
                      reconnect to", []).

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
    make_session_config([dialogue(D), services(Services), options(Options)],
                        C),
    make_session_state([library(Lib0), cell(State)], St),
    Session0 = session(C, St),
    (   option(tasks(File), Options)
    ->  consult_file_(File, Session0, Session1)
    ;   Session1 = Session0
    ),
    recover_journal_(Session1, Session).

%!  session_option(+Session, ?Option) is semidet.
%
%   An option the session was made with (session_new/4).

session_option(session(C, _), Opt) :-
    session_config_options(C, Opts),
    option(Opt, Opts).

% Issue 9, 17: every task is written to the session's journal (option
% journal(J), a journal of prolog/tasks/journal.pl) as soon as its teach
% session ends; `save` clears this session's entries.  At the start, the
% tasks journaled by sessions no longer running are offered back
% (option recover(ask|yes|no), default no: prolog/repl/recovery.pl).
recover_journal_(S0, S) :-
    (   session_option(S0, journal(J))
    ->  session_dialogue(S0, D),
        session_library(S0, Lib0),
        session_service(S0, primitive_verbs, Verbs),
        (   session_option(S0, recover(Mode))
        ->  true
        ;   Mode = no
        ),
        catch(recovery_offer(J, D, Mode, Verbs, Lib0, Lib), cancelled,
              Lib = Lib0),
        session_lang(S0, LC),
        new_verbs_(S0, Lib, LC, LC1),
        session_update(S0, [library(Lib), lang(LC1)], S)
    ;   S = S0
    ).

%!  session_journal_task(+Session, +Task) is det.
%
%   Append Task to the journal, if the session has one, synced to the
%   disk before going on; a write that fails is reported and the session
%   goes on (the task stays in the library).

session_journal_task(S, Task) :-
    (   session_option(S, journal(J))
    ->  session_dialogue(S, D),
        recovery_journal_task(J, D, Task)
    ;   true
    ).

%!  session_state(+Session, -State) is det.
%!  session_library(+Session, -Library) is det.
%!  session_log(+Session, -Log) is det.
%
%   State is the cell's state (the interpreter's); Log is oldest first.

session_state(session(_, St), State) :-
    session_state_cell(St, State).
session_library(session(_, St), Lib) :-
    session_state_library(St, Lib).
session_log(session(_, St), Entries) :-
    session_state_log(St, Log),
    reverse(Log, Entries).

%!  session_dialogue(+Session, -Dialogue) is det.
%!  session_lang(+Session, -LangCtx) is det.
%!  session_port(+Session, -Port) is det.
%
%   Port: the event port (tasks/port.pl) rendering on the dialogue.

session_dialogue(session(C, _), D) :-
    session_config_dialogue(C, D).

session_lang(session(_, St), LC) :-
    session_state_lang(St, LC).

session_port(S, Port) :-
    session_dialogue(S, D),
    dialogue_port(D, Port).

%!  session_update(+Session0, +Changes, -Session) is det.
%
%   Changes is a list of library(L), state(S), lang(LC).

session_update(S0, Changes, S) :-
    must_be(list, Changes),
    foldl(change_, Changes, S0, S).

change_(library(L), session(C, St0), session(C, St)) :-
    set_library_of_session_state(L, St0, St).
change_(state(X), session(C, St0), session(C, St)) :-
    set_cell_of_session_state(X, St0, St).
change_(lang(LC), session(C, St0), session(C, St)) :-
    set_lang_of_session_state(LC, St0, St).
change_(log(L), session(C, St0), session(C, St)) :-
    set_log_of_session_state(L, St0, St).
change_(undo(U), session(C, St0), session(C, St)) :-
    set_undo_of_session_state(U, St0, St).
change_(last(L), session(C, St0), session(C, St)) :-
    set_last_of_session_state(L, St0, St).

%!  session_interpreter(+Session, +Which, +Options, -Env) is det.
%
%   The interpreter's environment over the session's task library and
%   primitives, reporting through the session's port.  Which is `run`
%   (the primitives service) or `dry` (dry_primitives: teach mode's
%   plan-only dry run; the primitives' forms only when there is none).

session_interpreter(S, Which, Options00, Env) :-
    S = session(_, St),
    session_state_library(St, Lib),
    (   selectchk(port(Port), Options00, Options0)
    ->  true
    ;   session_port(S, Port),
        Options0 = Options00
    ),
    interpreter_options_(S, IOpts0),
    (   Which == dry
    ->  session_service(S, dry_primitives, Dry),
        (   Dry == none
        ->  session_service(S, primitives, Prims),
            Closure = session:forms_only_(call(Prims, Port))
        ;   Closure = call(Dry, Port)
        ),
        IOpts1 = [plan_only(true)|IOpts0]
    ;   session_service(S, primitives, Prims),
        Closure = call(Prims, Port),
        IOpts1 = IOpts0
    ),
    (   selectchk(manner(M), Options0, Options)
    ->  Closure1 = session:manner_prims_(M, Closure)
    ;   Options = Options0,
        Closure1 = Closure
    ),
    Closure2 = session:back_prims_(St, Port, Closure1),
    append(Options, [port(Port)|IOpts1], IOpts),
    interpreter_env(Lib, Closure2, IOpts, Env).

% (The options of session_interpreter/4 are the session's own terms,
% port(P) and manner(M): selectchk/3 takes them out as select_option/3
% would.)

% `put X back` (issue 13): X goes back to what it stood on before it
% was last moved.  The history is the session's own: the cell's state
% now and the states before each command on the undo stack, newest
% first (History: back_history_/2, made from the session state the
% closure carries, only when a `put X back` is planned).  Planning `put
% X back` with no goal (the standard task, the primitives' `expand`),
% X's support (the primitives'
% `support`: held, rests(Label, Node), table(X, Y), none) is looked up
% in the plan's state, then in each state of History in turn: the
% first place (not held, not none) that differs from where X is now is
% the goal, said in a note (`back: the bolt1 onto the slot1 of the
% pallet, where it was before`).  No such place: the standard task's
% refusal (where X was before is not known).
back_history_(St, [State0|Befores]) :-
    session_state_cell(St, State0),
    session_state_undo(St, U),
    undo_befores_(U, Befores).          % the states themselves, not copies

undo_befores_([], []).
undo_befores_([undo(_, B, _, _)|U], [B|Bs]) :-
    undo_befores_(U, Bs).

back_prims_(_, _, P, expand, check(T0), S, Body) :-
    !,
    (   back_form_(T0)
    ->  Body = []       % the interpreter's check before resolving: a task
    ;   call(P, expand, check(T0), S, Body)
    ).
back_prims_(St, Port, P, expand, T0-T, S, Body) :-
    !,
    (   back_form_(T0),
        T == T0
    ->  Body = []       % the interpreter's check before resolving: a task
    ;   back_form_(T0),
        back_history_(St, H),
        back_goal_(H, P, T0, T, S, Goal, Words)
    ->  T0 = com(V, IO, DO, _),
        port_note(Port, "back: ~s, where it was before", [Words]),
        call(P, expand, com(V, IO, DO, tskpln(nil, nil, [Goal]))-T, S, Body)
    ;   call(P, expand, T0-T, S, Body)
    ).
back_prims_(_, _, P, Op, A1, A2, A3) :-
    call(P, Op, A1, A2, A3).
back_prims_(_, _, P, Op, A1, A2) :-
    call(P, Op, A1, A2).
back_prims_(_, _, P, Op, A1, A2, A3, A4) :-
    call(P, Op, A1, A2, A3, A4).

% back_goal_(+History, +P, +T0, +T, +S, -Goal, -Words): T0 is `put X
% back` (put, place, set; no goal), T its frames resolved; Goal the
% place X stood on before, Words the command in words.
back_form_(com(v(Verb, Advs), nil, F, nil)) :-
    memberchk(Verb, [put, place, set]),
    nonvar(F),
    F = f(N, _),
    N \== gripper,
    exclude([A]>>memberchk(A, [again, straight]), Advs, [back]).

back_goal_(H, P, T0, T, S, Goal, Words) :-
    back_form_(T0),
    T0 = com(v(Verb, _), _, _, _),
    T = com(_, nil, F, _),
    nonvar(F),
    frame_part(F, Part),
    maplist(part_support_(P, Part), [S|H], [Now|Before]),
    member(Sup, Before),
    Sup \== Now,
    \+ memberchk(Sup, [held, none]),
    !,
    support_goal_(Sup, Goal),
    (   Sup = table(X, Y)
    ->  format(string(Words), "~w the ~w onto the table at (~1f, ~1f) mm",
               [Verb, Part, X, Y])
    ;   template_words(com(v(Verb, []), nil, f(Part, []),
                           tskpln(nil, nil, [Goal])), Words)
    ).

part_support_(P, Part, St, Sup) :-
    (   catch(once(call(P, support, Part, St, Sup0)),
              error(existence_error(_, _), _), fail)
    ->  Sup = Sup0
    ;   Sup = none
    ).

support_goal_(rests(L, node(F, Y)), gl(G, F, [loc(of, Y, [])])) :-
    (   L == in
    ->  G = into
    ;   L == at
    ->  G = to
    ;   G = onto
    ).
support_goal_(table(X, Y),
              gl(onto, (table), [loc(at, dim3(Xi, Yi, 0), [])])) :-
    Xi is X / 25.4,
    Yi is Y / 25.4.

% Without dry-run primitives (a session on stand-ins), an explanation
% is only checked for being known, not planned.
forms_only_(Prims, form, T, A) :-
    call(Prims, form, T, A).
forms_only_(Prims, begin, S0, S) :-
    call(Prims, begin, S0, S).
forms_only_(_, resolve, T, T, S, S).
forms_only_(_, plan, _, S, S, step([], none, S)).
forms_only_(_, run, _, S, done(S)).
forms_only_(_, keep, S, _, S).

interpreter_options_(S, IOpts) :-
    (   session_option(S, max_depth(M))
    ->  IOpts = [max_depth(M)]
    ;   IOpts = []
    ).

%!  session_execute(+Template, +Session0, -Session) is det.
%
%   Run one command template (planned, executed, the outcome reported
%   as for a typed command).  Used by teach mode's `Execute?`.

session_execute(T, S0, S) :-
    session_log(S0, Entries),
    (   last(Entries, entry(_, Text, _, _, _))
    ->  true
    ;   Text = ""
    ),
    run_command_(Text, [T], [], S0, S1, Report, Outcome),
    outcome_(Outcome, Report, S1, S).

%!  session_run(+Session0, -Session) is det.
%
%   Read and execute lines until `exit` or the end of input, then shut
%   the cell down.  An interrupt while reading or executing stops that
%   command only.

session_run(S0, S) :-
    session_dialogue(S0, D),
    observe_(S0),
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

% The observe service (the cell view) is shown the task library before
% each line is read.
observe_(S) :-
    session_service(S, observe, O),
    (   O == none
    ->  true
    ;   session_library(S, Lib),
        catch(call(O, Lib), _, true)
    ).

shutdown_(S) :-
    session_dialogue(S, D),
    session_service(S, shutdown, X),
    session_state(S, State),
    catch(call(X, State), E, dialogue_message(D, error, E)).

%!  session_line(+Line, +Session0, -Session, -Go) is det.
%
%   Execute one input line; Go is `continue` or `exit`.

session_line(Line, S0, S, Go) :-
    must_be(string, Line),
    session_dialogue(S0, D),
    split_string(Line, " \t", " \t", Words0),
    (   memberchk("", Words0)               % two blanks together
    ->  exclude(==(""), Words0, Words)
    ;   Words = Words0
    ),
    (   Words == []
    ->  S = S0,
        Go = continue
    ;   phrase_keyword_(Words, Keyword)
    ->  catch(keyword_run_(Keyword, [], S0, S, Go), Ball,
              ( keyword_failed_(D, Ball), S = S0, Go = continue ))
    ;   Words = [W0|Args],
        string_lower(W0, W1),
        atom_string(Keyword, W1),
        keyword_(Keyword, Arity),
        length(Args, N),
        N =< Arity,
        \+ english_argument_(Keyword, Args)
    ->  catch(keyword_run_(Keyword, Args, S0, S, Go), Ball,
              ( keyword_failed_(D, Ball), S = S0, Go = continue ))
    ;   catch(command_(Line, S0, S), interrupted,
              ( dialogue_message(D, informational, interrupted), S = S0 )),
        Go = continue
    ).

keyword_failed_(D, interrupted) :-
    !,
    dialogue_note(D, "Interrupted", []).
keyword_failed_(D, cancelled) :-
    !,
    dialogue_note(D, "cancelled", []).
keyword_failed_(D, E) :-
    dialogue_message(D, error, E),
    dialogue_say(D, "Failed", []).         % every error ends so (repl.md)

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
keyword_(reconnect, 0).
keyword_(picture, 1).

% english_argument_(+Keyword, +Args): `list parts`, `list bolts.`: the
% argument of list is a word (no file of that name, no dot or slash
% inside), so the line is English (the question list the parts).
english_argument_(list, [A0]) :-
    split_string(A0, "", ".", [A]),
    A \== "",
    \+ exists_file(A),
    \+ sub_string(A, _, _, _, "."),
    \+ sub_string(A, _, _, _, "/").

%!  session_keyword_phrase(?Words, ?Keyword) is nondet.
%
%   The English forms of the session keywords undo, again, stop and
%   cancel (lower case, without the full stop): `undo`, `undo that`,
%   `again`, `do it again`, `repeat that` ...; and `quit`, `bye`,
%   `goodbye` (leave: exit).  They are keywords, never
%   offered as new verbs.

session_keyword_phrase([undo], undo).
session_keyword_phrase([undo, that], undo).
session_keyword_phrase([undo, it], undo).
session_keyword_phrase([again], again).
session_keyword_phrase([do, it, again], again).
session_keyword_phrase([do, that, again], again).
session_keyword_phrase([repeat], again).
session_keyword_phrase([repeat, that], again).
session_keyword_phrase([repeat, it], again).
session_keyword_phrase([stop], stop).
session_keyword_phrase([stop, the, robot], stop).
session_keyword_phrase([stop, it], stop).
session_keyword_phrase([cancel], cancel).
session_keyword_phrase([cancel, that], cancel).
session_keyword_phrase([never, mind], cancel).
session_keyword_phrase([quit], leave).
session_keyword_phrase([bye], leave).
session_keyword_phrase([goodbye], leave).

% (The first word first: a line whose first word begins no keyword
% phrase is not one, and its other words are not looked at.)
phrase_keyword_(Words, Keyword) :-
    Words = [W0|_],
    keyword_word_(W0, A0),
    (   A0 == ''
    ->  true
    ;   once(session_keyword_phrase([A0|_], _))
    ),
    maplist(keyword_word_, Words, As0),
    exclude(==(''), As0, As),
    session_keyword_phrase(As, Keyword).

keyword_word_(W, A) :-
    string_lower(W, L0),
    split_string(L0, "", ".!", [L]),
    atom_string(A, L).

keyword_run_(undo, [], S0, S, continue) :-
    undo_(S0, S).
keyword_run_(again, [], S0, S, continue) :-
    again_(S0, S).
keyword_run_(stop, [], S, S, continue) :-
    session_dialogue(S, D),
    dialogue_note(D, "stop: nothing is moving (during a motion, stop \c
                      or Ctrl-C stops the arm at once)", []).
keyword_run_(cancel, [], S, S, continue) :-
    session_dialogue(S, D),
    dialogue_note(D, "cancel: there is no question or explanation to \c
                      cancel", []).
keyword_run_(leave, [], S, S, exit) :-
    % quit, bye: exit by another name
    session_dialogue(S, D),
    dialogue_note(D, "Shutting down the cell (exit).", []).
keyword_run_(exit, [], S, S, exit) :-
    session_dialogue(S, D),
    dialogue_note(D, "Shutting down the cell.", []).
keyword_run_(help, [], S, S, continue) :-
    session_dialogue(S, D),
    forall(help_line_(L), dialogue_say(D, "~w", [L])).
keyword_run_(end, [], S, S, continue) :-
    session_dialogue(S, D),
    dialogue_note(D, "end: finishes a task explanation in teach mode; \c
                      there is no teach session open.", []).
keyword_run_(reconnect, [], S0, S, continue) :-
    session_dialogue(S0, D),
    session_service(S0, reconnect, X),
    session_state(S0, State0),
    call(X, D, State0, State),
    session_update(S0, [state(State)], S).
keyword_run_(world, [], S, S, continue) :-
    session_dialogue(S, D),
    session_service(S, describe, W),
    session_state(S, State),
    call(W, D, State).
keyword_run_(log, [], S, S, continue) :-
    session_dialogue(S, D),
    session_log(S, Entries),
    (   Entries == []
    ->  dialogue_say(D, "The log is empty.", [])
    ;   forall(member(E, Entries), log_entry_(D, E))
    ).
keyword_run_(list, Args, S, S, continue) :-
    session_dialogue(S, D),
    (   Args = [File]
    ->  list_file_(D, File)
    ;   session_library(S, Lib),
        task_library_listing(Lib, Text),
        dialogue_say_text(D, Text)
    ).
keyword_run_(save, Args, S, S, continue) :-
    session_dialogue(S, D),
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
keyword_run_(picture, Args, S, S, continue) :-
    session_dialogue(S, D),
    file_argument_(D, Args, "Write the picture to which file (.svg or \c
                             .png)?", File),
    (   File == none
    ->  true
    ;   session_service(S, picture, P),
        session_state(S, State),
        call(P, File, State),
        dialogue_note(D, "picture of the cell written to ~w", [File])
    ).
keyword_run_(consult, Args, S0, S, continue) :-
    session_dialogue(S0, D),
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
help_line_("  picture FILE   the top and side views to FILE (.svg, .png)").
help_line_("  undo           undo the last command (world model and arm)").
help_line_("  again          do the last command again (same frames)").
help_line_("  stop           stop the robot (typed or Ctrl-C during a \c
            motion: at once)").
help_line_("  reconnect      open the robot controller's line again and take \c
            the arm's pose from it").
help_line_("  cancel         at a question: abandon the command").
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
    read_file_to_string(File, Text0, []),
    input_guard_text(Text0, Text),          % no raw control bytes shown
    dialogue_say_text(D, Text).

consult_file_(File, S0, S) :-
    session_dialogue(S0, D),
    session_library(S0, Lib0),
    session_service(S0, primitive_verbs, Verbs),
    task_file_consult(File, Verbs, [progress(session:consult_progress_(D))],
                      Lib0, Lib, N),
    dialogue_note(D, "consulted ~w: ~d task clause(s)", [File, N]),
    session_lang(S0, LC),
    new_verbs_(S0, Lib, LC, LC1),
    session_update(S0, [library(Lib), lang(LC1)], S).

consult_progress_(D, K, Bytes, Total) :-
    P is 100 * Bytes // max(1, Total),
    dialogue_note(D, "reading: ~d clause(s), ~d%", [K, P]).

% Every verb of the library a word of the language context.
new_verbs_(S, Lib, LC, LC1) :-
    session_service(S, new_verb, NewVerb),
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
    outcome_words_(Outcome, Words),
    forall(member(W, Words), dialogue_say(D, "    ~s", [W])).

% The outcome in the words the session said it in (issue 17, 3): Ok,
% Failed with the error's message, Not done.
outcome_words_(ok, ["Ok"]) :- !.
outcome_words_(failed(cancelled), ["Not done (cancelled)"]) :- !.
outcome_words_(failed(E), ["Failed"|Ls]) :-
    !,
    message_text(E, Text),
    split_string(Text, "\n", "", Ls0),
    maplist([L0, L]>>format(string(L), "Error: ~s", [L0]), Ls0, Ls).
outcome_words_(unknown_task(Verb, _), [L]) :-
    !,
    format(string(L), "Unknown Task: ~w (not done)", [Verb]).
outcome_words_(O, [L]) :-
    format(string(L), "~q", [O]).

log_trace_(D, call(Depth, T)) :-
    Indent is 4 + 2 * Depth,
    dialogue_say(D, "~t~*|task ~q", [Indent, T]).
log_trace_(D, primitive(Depth, T)) :-
    Indent is 4 + 2 * Depth,
    dialogue_say(D, "~t~*|primitive ~q", [Indent, T]).

% An English command: parse, then plan the templates together and
% execute them (interpreter.pl), stopping at the first that does not
% succeed.
command_(Line0, S0, S) :-
    session_dialogue(S0, D),
    string_concat("Imperative Command: ", Line0, Said),
    dialogue_note(D, "~s", [Said]),
    session_lang(S0, LC0),
    manner_phrase_(Line0, LineP, Phrase),
    catch(session_parse(S0, LineP, LC0, Templates, LC1, Used), E, true),
    (   ( var(Used) ; Used == LineP )
    ->  Line = Line0
    ;   split_string(Used, "", " ", [Line])
    ),
    (   E == interrupted
    ->  throw(E)
    ;   E == cancelled
    ->  dialogue_note(D, "cancelled: the command was abandoned", []),
        add_log_(S0, Line, [], [], failed(cancelled), S1),
        dialogue_say(D, "Not done", []),
        S = S1
    ;   nonvar(E),
        E = error(syntax_error(no_verb(_, _)), _),
        follow_up_(S0, LineP, LC0, Follow, LCF, Words)
    ->  dialogue_note(D, "Syntax : ok", []),
        dialogue_note(D, "~s", [Words]),
        S0 = session(_, St0),
        session_state_last(St0, last(_, _, Phrase0)),
        session_update(S0, [lang(LCF), last(last(Line, Follow, Phrase0))],
                       S1),
        run_command_(Line, Follow, [phrase(Phrase0)], S1, S2, Report,
                     Outcome),
        referents_resolved_(S2, S3),
        outcome_(Outcome, Report, S3, S)
    ;   nonvar(E)
    ->  dialogue_message(D, error, E),
        add_log_(S0, Line, [], [], failed(E), S),
        dialogue_say(D, "Failed", [])
    ;   memberchk(question(Q), Templates)
    ->  dialogue_note(D, "Syntax : ok", []),
        question_(Templates, Q, LC1, S0, S)
    ;   dialogue_note(D, "Syntax : ok", []),
        (   session_option(S0, templates(true))
        ->  forall(member(T, Templates), dialogue_note(D, "template ~q", [T]))
        ;   true
        ),
        catch(reading_(Templates, LineP, LC0, Phrase, S0, Reading, Plan),
              Ball,
              (   Ball == cancelled
              ->  Reading = cancelled
              ;   throw(Ball)
              )),
        (   Reading == cancelled
        ->  outcome_(failed(cancelled), report([], [], []), S0, S)
        ;   ability_question_(Line0),
            \+ ability_go_(S0, Reading)
        ->  S = S0
        ;   (   Plan = plan(_, _, _)        % the first reading: the
            ->  LC2 = LC1                   % context as the parse left it
            ;   reading_context_(Templates, Reading, LC1, LC2)
            ),
            session_update(S0, [lang(LC2),
                                last(last(Line, Reading, Phrase))], S1),
            run_command_(Line, Reading, [phrase(Phrase), plan(Plan)], S1,
                         S2, Report, Outcome),
            referents_resolved_(S2, S3),
            outcome_(Outcome, Report, S3, S)
        )
    ).

% A verbless follow-up (issue 13): `now the other bolt.`, `and bolt2.`,
% `now the nut` after a command is that command again (the `again`
% command, its templates as said) with one frame replaced by the noun
% phrase: the goal when the command moves the gripper (`move the gripper
% to the bolt`), or when the noun is of the goal's part type and not of
% the object's; else the object (`pick up bolt1`: `and bolt2`).  Where
% the frame is a feature of that part (`the head of bolt1`), its part is
% replaced (`the head of bolt2`).  Said before it runs: `now: move the
% gripper to the other bolt`.  Fillers before it: now, and, then, also,
% next, ok.  Fails (the syntax error stands) when the line is not a noun
% phrase or there is no command to follow.
follow_up_(S, Line, LC0, Templates, LC, Words) :-
    S = session(_, St),
    session_state_last(St, last(_, Last, _)),
    split_string(Line, " \t", " \t", Ws0),
    exclude(==(""), Ws0, Ws1),
    follow_fillers_(Ws1, Ws),
    Ws \== [],
    atomic_list_concat(["find"|Ws], ' ', Find),
    session_service(S, parse, Parse),
    catch(call(Parse, Find, LC0, Fs0, LC), _, fail),
    Fs0 = [com(v(find, []), nil, New, nil)],
    New = f(NN, _),
    atom(NN),
    follow_slot_(S, Last, New, Old),
    maplist(follow_swap_(Old, New), Last, Templates),
    Templates \== Last,
    maplist(follow_words_(New), Templates, Ws2),
    atomic_list_concat(Ws2, ', then ', W0),
    format(string(Words), "now: ~w", [W0]).

follow_fillers_([W|Ws0], Ws) :-
    string_lower(W, L),
    memberchk(L, ["now", "and", "then", "also", "next", "ok", "okay"]),
    !,
    follow_fillers_(Ws0, Ws).
follow_fillers_(Ws, Ws).

% follow_slot_(+S, +Templates, +New, -Old): the frame of Templates that
% New replaces (a part: f(P, Adjs) standing for itself and for the `of`
% part of a feature).
follow_slot_(S, Ts, New, Old) :-
    (   member(com(_, _, DO, _), Ts),
        nonvar(DO),
        DO = f(O, _),
        atom(O),
        \+ agent_noun_(O),
        \+ frames:unit_noun(O, _)
    ->  Obj = DO
    ;   Obj = none
    ),
    (   member(com(_, _, _, tskpln(_, _, Gs)), Ts),
        is_list(Gs),
        member(G, Gs),
        compound(G),
        compound_name_arguments(G, _, [_, X, XA]),
        atom(X),
        X \== (table)
    ->  goal_part_frame_(S, New, f(X, XA), Goal)
    ;   Goal = none
    ),
    (   Obj == none
    ->  Goal \== none,
        Old = Goal
    ;   Goal == none
    ->  Old = Obj
    ;   New = f(NN, _),
        Goal = f(GN, _),
        Obj = f(ON, _),
        follow_type_(S, NN, T),
        follow_type_(S, GN, T),
        \+ follow_type_(S, ON, T)
    ->  Old = Goal
    ;   Old = Obj
    ).

agent_noun_(N) :-
    memberchk(N, [gripper, robot, hand, tool, arm, palm]).

% A goal frame on a feature of a part (the head of bolt1) stands for
% that part when the new noun has that feature too (and bolt2: the head
% of bolt2); else (now the nut) the whole frame is replaced, as a part
% or a type is.
goal_part_frame_(S, f(NN, _), f(X, XA), F) :-
    (   follow_type_(S, X, _)
    ->  F = f(X, XA)
    ;   memberchk(loc(of, P, PA), XA),
        atom(P),
        follow_prim_(S, feature_of, X-NN, yes)
    ->  F = f(P, PA)
    ;   F = f(X, XA)
    ).

follow_type_(S, N, T) :-
    follow_prim_(S, part_type, N, T).

follow_prim_(S, Op, A, R) :-
    session_service(S, primitives, Prims),
    session_state(S, State),
    session_port(S, Port),
    catch(once(call(Prims, Port, Op, A, State, R)),
          error(existence_error(_, _), _), fail).

% Old replaced by New: as a frame, as the object of a plan item or of an
% `of` locative.
follow_swap_(Old, New, T0, T) :-
    Old = f(ON, OA),
    New = f(NN, NA),
    mapsubterms([X, Y]>>( X == Old
                        ->  Y = New
                        ;   compound(X),
                            X \= f(_, _),
                            compound_name_arguments(X, Nm, [P, ON1, OA1]),
                            ON1 == ON, OA1 == OA,
                            ( Nm \== loc ; P == of )
                        ->  compound_name_arguments(Y, Nm, [P, NN, NA])
                        ), T0, T).

% The template in words, the new frame as typed (a bolt, the other bolt,
% the second bolt).
follow_words_(New, T, Words) :-
    New = f(N, A),
    (   memberchk(any, A)
    ->  format(atom(NW), "a ~w", [N])
    ;   memberchk(other, A)
    ->  format(atom(NW), "other ~w", [N])
    ;   memberchk(ord(K), A),
        ord_word_(K, OW)
    ->  format(atom(NW), "~w ~w", [OW, N])
    ;   NW = N
    ),
    mapsubterms([X, Y]>>( X == New, Y = f(NW, []) ), T, T1),
    mapsubterms([X, Y]>>( compound(X),
                          compound_name_arguments(X, Nm, [P, N1, A1]),
                          Nm \== f,
                          N1 == N, A1 == A,
                          compound_name_arguments(Y, Nm, [P, NW, []]) ),
                T1, T2),
    template_words(T2, Words).

ord_word_(1, first).
ord_word_(2, second).
ord_word_(3, third).
ord_word_(4, fourth).
ord_word_(5, fifth).
ord_word_(last, last).

% referents_resolved_(+S0, -S): the referents of pronouns are the
% instances the command chose (issue 13): after `pick up a bolt` (bolt1
% taken), `it` is bolt1, not `a bolt` chosen again; after `pick up the
% other bolt`, `it` is the bolt taken, not the other one again.  A
% referent is replaced by what it resolved to (the primitives'
% `resolved` operation, frames_resolved/2) when it named a part by its
% type, a marker (a, other, an ordinal) or the type of an `of` part; a
% bare feature (`the head`) stays as said, so its reading is confirmed
% again (`Assuming you mean ...`, chapter 5).
referents_resolved_(S0, S) :-
    session_state(S0, State),
    session_service(S0, primitives, Prims),
    session_port(S0, Port),
    (   catch(once(call(Prims, Port, resolved, State, Pairs)),
              error(existence_error(_, _), _), fail),
        Pairs \== []
    ->  session_lang(S0, LC0),
        foldl(referent_pair_, Pairs, LC0, LC),
        session_update(S0, [lang(LC)], S)
    ;   S = S0
    ).

referent_pair_(F0-F, LC0, LC) :-
    (   referent_chosen_(F0, F, R)
    ->  mapsubterms([X, Y]>>( X == F0, Y = R ), LC0, LC)
    ;   LC = LC0
    ).

referent_chosen_(F0, F, R) :-
    F0 = f(N0, A0),
    F = f(N, [loc(of, P, _)|_]),
    atom(P),
    (   N0 \== N
    ->  true
    ;   member(M, A0), memberchk(M, [any, other])
    ->  true
    ;   memberchk(ord(_), A0)
    ->  true
    ;   memberchk(loc(of, X, _), A0),
        X \== P
    ),
    (   N == P
    ->  R = f(P, [])
    ;   R = f(N, [loc(of, P, [])])
    ).

% Multiple readings (thesis 6.1.1, 6.3.1; doc/templates.md "Readings"):
% the first reading is the fast path; when Templates have other
% readings (template_readings/2: 'put the nut on the plate', the nut
% that is on the plate, or onto the plate) and the first does not plan,
% each other is planned on a dry run (nothing moves), and the ones that
% plan are kept: one is taken, several are asked between (`Do you mean
% put the nut onto the plate?(y/n)`, in order), none leaves the first
% (whose error is then said).  The first reading is planned first as it
% will be run (first_plan_/4); when that plans, saying and asking
% nothing, it is the reading, and Plan (else none) is that plan and its
% environment, run as it is (run_command_/7's option plan/1 of
% plan(Templates, Plan, Env)): the sentence is planned once.
%
% A command with no manner (run_command_/7 runs its plan as it is) is
% planned first, before its other readings are looked for: when that
% plans, the first reading is the reading whatever the others are, so
% the parse trees of the other readings (parse_readings_/4) are made
% only when it does not (a refusal, a question, vision: the words and
% bytes are those of the real run, which plans again).  The bench's
% time to the first byte (doc/repl.md, "Speed").
reading_(Templates, Line, LC0, Phrase, S, Reading, Plan) :-
    template_first_reading(Templates, First),
    (   Phrase == none,
        \+ ( member(T, First), template_manner_(T, _, [], [_|_]) )
    ->  (   first_plan_(S, First, Plan1, Env1)
        ->  Tried = planned(Plan1, Env1)
        ;   Tried = failed
        )
    ;   Tried = untried
    ),
    (   Tried = planned(Plan0, Env)
    ->  Reading = First,
        Plan = plan(First, Plan0, Env)
    ;   template_readings(Templates, [_|Others0]),
        (   Templates = [com(_, _, _, _)|_]
        ->  parse_readings_(S, Line, LC0, PRs)
        ;   PRs = []
        ),
        append(Others0, PRs, Others1),
        exclude(==(First), Others1, Others2),
        list_to_set(Others2, Others),
        (   Others == []
        ->  Reading = First,
            Plan = none
        ;   Tried == untried,
            first_plan_(S, First, Plan0, Env)
        ->  Reading = First,
            Plan = plan(First, Plan0, Env)
        ;   Plan = none,
            dry_outcome_(S, First, O1),
            reading_among_(S, First, O1, Others, Reading)
        )
    ).

% first_plan_(+S, +Templates, -Plan, -Env): Templates planned on the
% session's state with the primitives of the real run (interpreter.pl,
% interpret_plan/4), nothing executed; fails when they do not plan or
% the planning says or asks anything (a question, a note, the vision
% station consulted): the dry runs then choose the reading, and the
% real run plans it again, saying what it says.  Env is the environment
% of the run (session_interpreter/4 with no options) that runs the plan
% (run_command_/7): its port stopped the planning at the first event
% (plan_port_/3, Guard `planning`); once the plan is made, it is the
% session's port (Guard `running`), so the environment is built once.
first_plan_(S, Templates, Plan, Env) :-
    session_state(S, State0),
    session_port(S, Port),
    Guard = plan_guard(planning),
    session_interpreter(S, run, [port(session:plan_port_(Guard, Port))],
                        Env),
    catch(interpret_plan(Templates, Env, State0, Plan), plan_said_, fail),
    setarg(1, Guard, running).

plan_port_(Guard, Port, Event) :-
    (   arg(1, Guard, planning)
    ->  throw(plan_said_)
    ;   call(Port, Event)
    ).

% reading_context_(+Templates, +Reading, +LC0, -LC): when a reading
% other than the first is taken ('put bolt1 in slot 4': in slot4 read
% as the goal), the pronouns refer to its objects (it: bolt1, not the
% bolt1 in slot4, which it no longer is).
reading_context_(Templates, Reading, LC0, LC) :-
    (   template_readings(Templates, [First|_]),
        First \== Reading,
        same_length(First, Reading)
    ->  foldl(reading_object_, First, Reading, LC0, LC)
    ;   LC = LC0
    ).

reading_object_(T1, T2, LC0, LC) :-
    (   T1 = com(_, _, F1, _),
        T2 = com(_, _, F2, _)
    ->  mapsubterms([X, Y]>>( X == F1, Y = F2 ), LC0, LC)
    ;   LC = LC0
    ).

% 'can you pick up the plate?' (can you ... ?, without please or
% kindly) asks whether it can be done: the command is planned on a dry
% run and the answer said; when it can, `Shall I do it now?(y/n)`, and
% y does it.  (could you / would you ... ? and a request with please are
% requests, done at once.)
ability_question_(Line) :-
    \+ \+ sub_string(Line, _, _, _, "?"), % (a line without them is not
    string_lower(Line, L0),                % one: not normalised)
    \+ \+ sub_string(L0, _, _, _, "can"),
    normalize_space(string(L), L0),
    sub_string(L, 0, _, _, "can you "),
    sub_string(L, _, 1, 0, "?"),
    \+ sub_string(L, _, _, _, "please"),
    \+ sub_string(L, _, _, _, "kindly").

% ability_go_(+S, +Templates): succeeds when the command is to be run
% (it can be done and the user says y); else says why not, or Not done.
ability_go_(S, Templates) :-
    session_dialogue(S, D),
    dry_outcome_(S, Templates, O),
    (   O == ok
    ->  dialogue_say(D, "Yes: I can do that.", []),
        catch(dialogue_ask_yn(D, "Shall I do it now?(y/n)", A), cancelled,
              A = no),
        (   A == yes
        ->  true
        ;   dialogue_say(D, "Not done", []),
            fail
        )
    ;   O = unknown_task(V, _)
    ->  dialogue_say(D, "No: ~w is not a task I know (teach it: type \c
                         the command)", [V]),
        fail
    ;   O = failed(E),
        message_text(E, M),
        dialogue_say(D, "No: ~s", [M]),
        fail
    ).

% All-parses mode (thesis 6.1.1): the readings of the other parse trees
% (the parse service's readings(Text); none from a parser without it).
parse_readings_(S, Line, LC0, Readings) :-
    session_service(S, parse, Parse),
    (   catch(call(Parse, readings(Line), LC0, Readings0, _), _, fail),
        is_list(Readings0)
    ->  Readings = Readings0
    ;   Readings = []
    ).

reading_among_(S, First, O1, Others, Reading) :-
    (   O1 == ok
    ->  Reading = First
    ;   maplist(dry_outcome_(S), Others, Os),
        pairs_keys_values(Pairs, Others, Os),
        include([_-ok]>>true, Pairs, OkPairs),
        pairs_keys(OkPairs, Kept),
        (   Kept = [Reading0]
        ->  Reading = Reading0
        ;   Kept = [_, _|_]
        ->  ask_reading_(S, Kept, First, Reading)
        ;   O1 = unknown_task(_, _),
            most_goals_failed_(Pairs, R)
        ->  Reading = R                 % its error, not Unknown Task
        ;   O1 = unknown_task(_, _),
            member(R-unknown_task(_, _), Pairs),
            placement_goal_reading_(First, R)
        ->  Reading = R                 % taught as it is meant: a goal
        ;   Reading = First
        )
    ).

% most_goals_failed_(+Pairs, -R): of the readings that failed, the first
% with the most templates that have a goal (its error says most of what
% was meant: 'put the nut, the t_section and the plate on them', them
% two bolts, names the three parts and the two bolts).
most_goals_failed_(Pairs, R) :-
    findall(NG-R0, ( member(R0-failed(_), Pairs),
                     aggregate_all(count,
                                   ( member(com(_, _, _, P), R0),
                                     P \== nil ), N),
                     NG is -N ), Cands),
    Cands \== [],
    keysort(Cands, [_-R|_]).

% placement_goal_reading_(+First, +Reading): Reading is First with the
% locative 'on X' of a placement verb's object read as its goal 'onto
% X' (template_readings/2).  An unknown placement verb ('stack the nut
% on the disk') is taught with that reading: stack X onto Y, not stack
% the X that is on Y.
placement_goal_reading_(First, Reading) :-
    same_length(First, Reading),
    First \== Reading,
    maplist(goal_or_same_, First, Reading).

goal_or_same_(T, T) :-
    !.
goal_or_same_(com(v(V, A), IO, f(O, _), nil),
              com(v(V, A), IO, f(O, _), tskpln(nil, nil, [_]))) :-
    placement_verb(V).

% The outcome of a reading planned on a dry run: ok, failed(E) or
% unknown_task(V, T).
dry_outcome_(S, Templates, Outcome) :-
    session_state(S, State0),
    session_interpreter(S, dry, [port(session:reading_port_)], Env),
    catch(interpret_command(Templates, Env, State0, _, Outcome, _), E,
          Outcome = failed(E)).

% The dry run of a reading says nothing; a question it would ask (which
% bolt?) is answered yes, so the reading plans with the first choice:
% the real run asks it.
reading_port_(question(_, yes)) :-
    !.
reading_port_(_).

ask_reading_(S, [R|Rs], First, Reading) :-
    session_dialogue(S, D),
    maplist(template_english, R, Es),
    atomic_list_concat(Es, ', then ', E),
    format(string(Q), "Meaning Unclear: Do you mean ~w?(y/n)", [E]),
    dialogue_ask_yn(D, Q, Answer),
    (   Answer == yes
    ->  Reading = R
    ;   Rs == []
    ->  Reading = First
    ;   ask_reading_(S, Rs, First, Reading)
    ).

% A question (issue 13, 3): the parts it names that the world model
% does not know are looked for by the vision station (the primitives'
% `question` operation, as find does), then answers.pl answers it from
% the world model, the task library, the last failure, the gripper and
% the last command.  The answer is said on the command channel; nothing
% moves, and the question is not logged, not the `again` command and
% not on the undo stack (what vision saw stays in the world model).
% A question joined to a command is refused.
question_([question(world)], world, _, S0, S) :-
    !,
    % show me the world, list the world model: the world keyword's
    % listing
    keyword_run_(world, [], S0, S, _).
question_(Templates, Q, LC, S0, S) :-
    session_dialogue(S0, D),
    (   Templates \= [_]
    ->  E = error(tskmstr(question_with_command), _)
    ;   session_state(S0, State0),
        session_service(S0, primitives, Prims),
        session_port(S0, Port),
        question_facts_(S0, Facts1),
        catch(( once(call(Prims, Port, question, Q, State0, State, Facts0)),
                append(Facts0, Facts1, Facts),
                question_answer(Q, Facts, Lines) ), E, true)
    ),
    (   var(E)
    ->  forall(member(L, Lines), dialogue_say(D, "~s", [L])),
        question_mentions_(S0, Q, State, State1),
        session_update(S0, [state(State1), lang(LC)], S)
    ;   dialogue_message(D, error, E),
        dialogue_say(D, "Failed", []),
        S = S0
    ).

% The parts a question names go on the dialogue stack (the primitives'
% `mention`), as a command's resolved frames do: `where is the bolt2?`
% then `move the gripper to the other bolt` is bolt1.
question_mentions_(S, Q, State0, State) :-
    findall(N, ( sub_term(F, Q), compound(F), F = f(N, _), atom(N) ), Ns),
    session_service(S, primitives, Prims),
    session_port(S, Port),
    (   Ns \== [],
        catch(once(call(Prims, Port, mention, Ns, State0, State1)),
              error(existence_error(_, _), _), fail)
    ->  State = State1
    ;   State = State0
    ).

% What the session knows for answers.pl besides the cell: the task
% library, the newest failure, the last command.
question_facts_(S, [library(Lib), failure(Failure), last(Last),
                    last_outcome(LastO)]) :-
    S = session(_, St),
    session_state_library(St, Lib),
    session_state_log(St, Log),
    (   member(entry(_, _, _, _, failed(E)), Log),
        E \== cancelled
    ->  Failure = E
    ;   Failure = none
    ),
    % the newest command of the log (one that failed too) and how it
    % ended
    session_state_last(St, L),
    (   Log = [entry(_, Text, _, _, LastO)|_]
    ->  Last = Text
    ;   L = last(Text, _, _)
    ->  Last = Text,
        LastO = none
    ;   Last = none,
        LastO = none
    ).

add_log_(S0, Line, Templates, Trace, Outcome, S) :-
    S0 = session(_, St),
    session_state_log(St, Log0),
    length(Log0, N0),
    N is N0 + 1,
    session_update(S0, [log([entry(N, Line, Templates, Trace, Outcome)|Log0])],
                   S).

% Plan and execute the templates of one command; log it and push what
% undo needs.  Option plan(plan(Templates, Plan, Env)): Templates
% already planned (reading_/7) in the environment Env, run as planned
% (in Env, when there are no other options) when they are the command's
% and it has no manner.
run_command_(Line, Templates0, IOpts00, S0, S, Report, Outcome) :-
    option(phrase(none), IOpts00, none),
    % (templates without manner adverbs are one group)
    \+ \+ ( member(T1, Templates0),
            template_manner_(T1, _, [], [_|_]) ),
    manner_groups_(Templates0, [_, _|_]),
    !,
    select_option(plan(_), IOpts00, IOpts0, none),
    manner_groups_(Templates0, Groups),
    maplist([T0, T]>>template_manner_(T0, T, [], _), Templates0, Plain),
    dry_outcome_(S0, Plain, Dry),
    (   Dry == ok
    ->  groups_run_(Groups, Line, IOpts0, S0, S, Report, Outcome)
    ;   run_command_(Line, Plain, IOpts0, S0, S, Report, Outcome)
    ).
run_command_(Line, Templates0, IOpts0, S0, S, Report, Outcome) :-
    session_state(S0, State0),
    select_run_option_(phrase(Phrase), IOpts0, IOpts2, none),
    select_run_option_(plan(Plan), IOpts2, IOpts1, none),
    catch(command_manner_(S0, Templates0, Phrase, Templates, Manner), EM,
          true),
    (   nonvar(EM)
    ->  State = State0,
        Outcome = failed(EM),
        Templates = Templates0,
        Report = report([], [], [])
    ;   (   Manner == none,
            IOpts1 == [],
            Plan = plan(PlannedTs, Planned, Env),
            PlannedTs == Templates
        ->  Input = planned(Planned)        % as planned, in the plan's
        ;   (   Manner == none              % environment (first_plan_/4)
            ->  IOpts = IOpts1
            ;   IOpts = [manner(Manner)|IOpts1]
            ),
            session_interpreter(S0, run, IOpts, Env),
            (   Manner == none,
                Plan = plan(PlannedTs, Planned, _),
                PlannedTs == Templates
            ->  Input = planned(Planned)
            ;   Input = Templates
            )
        ),
        catch(interpret_command(Input, Env, State0, State, Outcome0,
                                Report),
              Ball,
              (   Ball == cancelled
              ->  State = State0, Outcome0 = failed(cancelled),
                  Report = report([], [], [])
              ;   manner_reset_(S0, Manner, State0, ok, _),
                  throw(Ball)
              )),
        manner_reset_(S0, Manner, State, Outcome0, Outcome)
    ),
    Report = report(Trace, Steps, Done),
    add_log_(S0, Line, Templates, Trace, Outcome, S1),
    session_update(S1, [state(State)], S2),
    (   (   Steps == [], Done == []
        ;   read_only_steps_(Steps)
        )
    ->  S = S2
    ;   findall(T, ( member(planned(N, T, _, _), Steps),
                     T = com(v(V, _), _, _, _),
                     memberchk(V, [affix, unfix]),
                     memberchk(done(N, _, _), Done) ), Affixes0),
        ( Done == [] -> Affixes = [] ; Affixes = Affixes0 ),
        S2 = session(_, St2),
        session_state_undo(St2, U0),
        session_update(S2, [undo([undo(Line, State0, Done, Affixes)|U0])], S)
    ).

% select_run_option_(?Opt, +Options0, -Options, +Default): as
% select_option/4 for the options of run_command_/7 (the session's own
% terms, Name(Value)).
select_run_option_(Opt, Options0, Options, Default) :-
    (   selectchk(Opt, Options0, Options1)
    ->  Options = Options1
    ;   arg(1, Opt, Default),
        Options = Options0
    ).

% A command of finds only changes nothing that undo could take back
% (what vision saw stays in the world model): it is not on the stack.
read_only_steps_(Steps) :-
    Steps = [_|_],
    forall(member(planned(_, T, _, _), Steps),
           T = com(v(find, _), _, _, _)).

                 /*******************************
                 *   MANNER: SLOWLY, AT N %     *
                 *******************************/

% Issue 13, 4 and issue 18, 5: the manner of a command is the speed of
% its motions, the controller's SPEED (doc/repl.md, "Manner").  The
% manner adverbs stay in the templates the parser gives
% (`v(move, [slowly, up])`) and are taken out here, so a task is
% matched and planned as without them; `at N percent` and `at N mm/s`
% are taken out of the line before it is parsed (blanked, so columns
% stay).  One manner a command; it applies to every motion of it.

%!  manner_speed(?Word, ?Percent) is nondet.
%
%   The SPEED percent each manner adverb means.
manner_speed(slowly, 25).
manner_speed(carefully, 40).
manner_speed(gently, 15).
manner_speed(quickly, 100).

% manner_phrase_(+Line0, -Line, -Phrase): `at N percent` (per cent, %)
% or `at N mm/s` (mm per second) taken out of Line0 (blanked); Phrase
% percent(N, Text), mm_s(N, Text) or none.
manner_phrase_(Line0, Line, Phrase) :-
    string_lower(Line0, Low),
    (   sub_string(Low, B, _, _, "at"),    % each `at`, left to right
        (   B =:= 0
        ->  true
        ;   B0 is B - 1,
            sub_string(Low, B0, 1, _, Before0),
            string_code(1, Before0, C0),
            code_type(C0, space)
        ),
        sub_string(Low, B, _, 0, Rest0),
        string_codes(Rest0, Rest),
        phrase(at_speed_(Kind, N), Rest, After),
        (   After = []
        ->  true
        ;   After = [C1|_],
            \+ code_type(C1, alnum)
        )
    ->  length(Rest, RL),
        length(After, AL),
        Len is RL - AL,
        sub_string(Line0, B, Len, _, Text),
        sub_string(Line0, 0, B, _, Before),
        E is B + Len,
        sub_string(Line0, E, _, 0, Tail),
        length(Bl, Len),
        maplist(=(0' ), Bl),
        string_codes(Blank, Bl),
        atomics_to_string([Before, Blank, Tail], Line),
        Phrase =.. [Kind, N, Text]
    ;   Line = Line0,
        Phrase = none
    ).

at_speed_(Kind, N) -->
    "at", blank, blanks, number(N), blanks, speed_unit_(Kind).

speed_unit_(percent) --> "percent".
speed_unit_(percent) --> "per cent".
speed_unit_(percent) --> "%".
speed_unit_(mm_s) --> "mm/s".
speed_unit_(mm_s) --> "mm per second".
speed_unit_(mm_s) --> "millimetres per second".
speed_unit_(mm_s) --> "millimeters per second".

% command_manner_(+S, +Templates0, +Phrase, -Templates, -Manner):
% Templates0 without their manner adverbs; Manner none,
% speed(percent(P), Word) or speed(mm_s(V), Word), checked against the
% controller (its SPEED) before anything is planned.
command_manner_(S, Templates0, Phrase, Templates, Manner) :-
    foldl(template_manner_, Templates0, Templates, [], Ws0),
    (   Phrase == none
    ->  Ws = Ws0
    ;   Ws = [Phrase|Ws0]
    ),
    sort(Ws, Ms),
    (   Ms == []
    ->  Manner = none
    ;   Ms = [M]
    ->  manner_(M, Manner),
        session_service(S, primitives, Prims),
        session_port(S, Port),
        Manner = speed(_, Word),
        (   catch(call(Prims, Port, speed, check(Word), none, none),
                  error(existence_error(procedure, _), _), fail)
        ->  true
        ;   throw(error(tskmstr(no_speed(Word)), _))
        )
    ;   maplist(manner_word_, Ms, Words),
        throw(error(tskmstr(manner_conflict(Words)), _))
    ).

% Issue 13, per-clause manners: 'move up 1 inch slowly and then down 1
% inch quickly' keeps each clause's speed.  The templates are grouped,
% in order, by their manner words; a command of several groups is
% planned whole first (a dry run, without the manners: nothing moves
% unless all of it plans), then each group runs as a command of its
% own at its speed, stopping at the first that does not succeed (each
% is logged and undone on its own).
manner_groups_(Templates, Groups) :-
    maplist([T, Ms-T]>>( template_manner_(T, _, [], Ms0), sort(Ms0, Ms) ),
            Templates, Keyed),
    group_runs_(Keyed, Groups).

group_runs_([], []).
group_runs_([K-T|KTs], [[T|Ts]|Gs]) :-
    same_key_run_(KTs, K, Ts, Rest),
    group_runs_(Rest, Gs).

same_key_run_([K1-T|KTs], K, [T|Ts], Rest) :-
    K1 == K,
    !,
    same_key_run_(KTs, K, Ts, Rest).
same_key_run_(Rest, _, [], Rest).

groups_run_([G|Gs], Line, IOpts, S0, S, Report, Outcome) :-
    run_command_(Line, G, IOpts, S0, S1, Report1, Outcome1),
    (   Outcome1 == ok,
        Gs \== []
    ->  groups_run_(Gs, Line, IOpts, S1, S, Report, Outcome)
    ;   S = S1,
        Report = Report1,
        groups_not_done_(Outcome1, Gs, Outcome)
    ).

% A group that failed as it ran names what it did and did not do: the
% groups after it are not done either.
groups_not_done_(Outcome0, Gs, Outcome) :-
    (   Gs \== [],
        Outcome0 = failed(error(tskmstr(execution_failed(K, T, WW, E, DoneTs,
                                                         NotTs0)), C))
    ->  append([NotTs0|Gs], NotTs),
        Outcome = failed(error(tskmstr(execution_failed(K, T, WW, E, DoneTs,
                                                        NotTs)), C))
    ;   Outcome = Outcome0
    ).

% `again` in a command (pick it up again, wiggle the gripper again) only
% says it is done once more: it is left out, so a taught task's head
% (wiggle the gripper) matches.  (The keyword again is another thing.)
template_manner_(T0, T, Ws0, Ws) :-
    (   T0 = com(v(_, Advs00), _, _, _),
        Advs00 == []                    % no adverbs: no manner
    ->  T = T0,
        Ws = Ws0
    ;   T0 = com(v(V, Advs00), O, X, P),
        is_list(Advs00)
    ->  exclude(==(again), Advs00, Advs0),
        partition(manner_adverb, Advs0, Ms, Advs),
        T = com(v(V, Advs), O, X, P),
        append(Ws0, Ms, Ws)
    ;   T = T0,
        Ws = Ws0
    ).

manner_(percent(N, Text), speed(percent(P), Text)) :-
    !,
    (   integer(N), between(1, 100, N)
    ->  P = N
    ;   throw(error(tskmstr(bad_speed(Text)), _))
    ).
manner_(mm_s(N, Text), speed(mm_s(N), Text)) :-
    !,
    (   N > 0
    ->  true
    ;   throw(error(tskmstr(bad_speed(Text)), _))
    ).
manner_(W, speed(percent(P), W)) :-
    (   manner_speed(W, P)
    ->  true
    ;   throw(error(tskmstr(manner_unsupported(W)), _))
    ).

manner_word_(percent(_, T), T) :- !.
manner_word_(mm_s(_, T), T) :- !.
manner_word_(W, W).

% The primitives with a manner: before each step is run, the
% controller's speed for it (the primitives' speed operation).
manner_prims_(M, P, run, Step, S0, R) :-
    !,
    call(P, speed, M, Step, S0),
    call(P, run, Step, S0, R).
manner_prims_(_, P, Op, A1, A2, A3) :-
    call(P, Op, A1, A2, A3).
manner_prims_(_, P, Op, A1, A2) :-
    call(P, Op, A1, A2).
manner_prims_(_, P, Op, A1, A2, A3, A4) :-
    call(P, Op, A1, A2, A3, A4).

% After a command with a manner, the controller back at full speed; a
% reset that fails is the command's failure if it had none.
manner_reset_(_, none, _, O, O) :- !.
manner_reset_(S, _, State, O0, O) :-
    session_service(S, primitives, Prims),
    session_port(S, Port),
    catch(once(call(Prims, Port, speed, reset, none, State)), E, true),
    (   var(E)
    ->  O = O0
    ;   O0 == ok
    ->  O = failed(E)
    ;   session_dialogue(S, D),
        dialogue_message(D, error, E),
        O = O0
    ).

%!  session_parse(+Session, +Line, +LangCtx0, -Templates, -LangCtx) is det.
%
%   Parse Line with the session's parse service.  When the only thing
%   wrong is that the verb is a word the dictionary does not know (the
%   line parses once that word is a verb, and it is the verb of a
%   template), ask `Unknown word 'stack' at column 1: teach it as a new
%   verb?(y/n)`; yes makes it a verb for the session (service new_verb)
%   and gives the templates, so the command goes on to `Unknown Task`
%   and teach mode.  The session's keywords (undo, again, stop, cancel,
%   exit, save, world, log, help ...) are never offered as verbs.
%
%   @error the parse service's error (a no, or anything else wrong);
%   tskmstr(no_meaning(Line)) when the parse service fails

session_parse(S, Line, LC0, Templates, LC) :-
    session_parse(S, Line, LC0, Templates, LC, _).

%!  session_parse(+Session, +Line, +LangCtx0, -Templates, -LangCtx,
%!                -Used) is det.
%
%   As session_parse/5; Used is the line that was parsed: Line, or
%   Line with a misspelt word replaced by the suggestion the user
%   accepted.  An unknown word with a suggestion that makes the line
%   parse (but for other unknown words) is offered first
%   (`did you mean 'move'?(y/n)`, a question through the session's
%   port; y: the corrected line, which may be offered again for another
%   word); only when that is declined is it offered as a new verb.

session_parse(S, Line, LC0, Templates, LC, Used) :-
    session_service(S, parse, Parse),
    (   catch(call(Parse, Line, LC0, Templates0, LC1), E, true)
    ->  true
    ;   E = error(tskmstr(no_meaning(Line)), _)
    ),
    (   nonvar(E),
        E = error(syntax_error(unknown_word(W0, Col, Sugg)), _),
        Sugg \== none,
        corrected_line_(Line, W0, Col, Sugg, Line1),
        parses_but_for_typos_(Parse, Line1, LC0)
    ->  session_port(S, Port),
        format(string(Q), "Unknown word '~w' at column ~w: did you mean \c
                           '~w'?(y/n)", [W0, Col, Sugg]),
        port_ask_yn(Port, Q, Answer),
        (   Answer == yes
        ->  session_dialogue(S, D),
            dialogue_note(D, "Imperative Command: ~s", [Line1]),
            session_parse(S, Line1, LC0, Templates, LC, Used)
        ;   Used = Line,
            offer_new_verb_(S, Line, LC0, E, Templates, LC)
        )
    ;   nonvar(E),
        unknown_verb_question_(S, Line, LC0, E, Templates0)
    ->  Used = Line,
        Templates = Templates0,
        LC = LC0
    ;   nonvar(E)
    ->  Used = Line,
        offer_new_verb_(S, Line, LC0, E, Templates, LC)
    ;   Used = Line,
        Templates = Templates0,
        LC = LC1
    ).

% A suggestion is offered only when the corrected line parses, or
% fails only on another unknown word (offered next): 'wave the gripper'
% is not offered as 'have the gripper'.
parses_but_for_typos_(Parse, Line, LC0) :-
    (   catch(call(Parse, Line, LC0, _, _), E, true)
    ->  (   var(E)
        ->  true
        ;   E = error(syntax_error(unknown_word(_, _, _)), _)
        )
    ;   fail
    ).

% corrected_line_(+Line, +Word, +Col, +Suggestion, -Line1): Word at
% column Col of Line replaced by Suggestion.
corrected_line_(Line, W0, Col, Sugg, Line1) :-
    atom_length(W0, Len),
    sub_string(Line, Col, Len, _, Typed),
    string_lower(Typed, TL),
    atom_string(W0, WS),
    string_lower(WS, TL),
    sub_string(Line, 0, Col, _, Before),
    End is Col + Len,
    sub_string(Line, End, _, 0, After),
    atomics_to_string([Before, Sugg, After], Line1).

% A question about a verb the session does not know ('how do you
% stack?', 'how do you stack the nut on the plate?'): the question, the
% word read as a verb for it alone (the answer says it is not known yet
% and how to teach it); nothing is offered or learnt.
unknown_verb_question_(S, Line, LC0, E, Templates) :-
    E = error(syntax_error(unknown_word(W0, _, _)), _),
    session_service(S, new_verb, NewVerb),
    NewVerb \== none,
    session_service(S, parse, Parse),
    atom_string(W, W0),
    \+ reserved_word_(W),
    call(NewVerb, W, LC0, LCv),
    catch(call(Parse, Line, LCv, Templates, _), _, fail),
    Templates = [question(Q)],
    (   Q = explain(V)
    ;   Q = explain_command(Ts),
        sub_term(com(v(V, _), _, _, _), Ts)
    ),
    V == W,
    !.

offer_new_verb_(S, Line, LC0, E, Templates, LC) :-
    session_service(S, parse, Parse),
    (   E = error(syntax_error(unknown_word(W0, Col, _)), _),
        session_service(S, new_verb, NewVerb),
        NewVerb \== none,
        atom_string(W, W0),
        \+ memberchk(W, [y, yes, n, no]),     % a stray answer, not a verb
        \+ reserved_word_(W),
        call(NewVerb, W, LC0, LCv),
        catch(call(Parse, Line, LCv, Ts, LC2), _, fail),
        sub_term(com(v(V, _), _, _, _), Ts),
        V == W
    ->  session_dialogue(S, D),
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

reserved_word_(W) :-
    downcase_atom(W, L),
    (   session_keyword_phrase([L|_], _)
    ;   keyword_(L, _)
    ;   memberchk(L, [repeat, cut])
    ),
    !.

% undo: the newest command on the stack, its world model restored and
% its motions reversed (planned and checked before anything is sent).
undo_(S0, S) :-
    session_dialogue(S0, D),
    S0 = session(_, St0),
    session_state_undo(St0, U0),
    (   U0 == []
    ->  dialogue_note(D, "Nothing to undo.", []),
        S = S0
    ;   U0 = [undo(Line, Before, Done, Affixes)|U1],
        (   Affixes == []
        ->  Go = yes
        ;   maplist(template_words, Affixes, Ws),
            atomic_list_concat(Ws, '; ', WT),
            format(string(Q), "Undo \"~s\": it did ~w; the world model will \c
                               say it was not done: go on?(y/n)", [Line, WT]),
            dialogue_ask_yn(D, Q, Go)
        ),
        (   Go == no
        ->  dialogue_note(D, "not undone", []),
            S = S0
        ;   undo_command_(Line, Before, Done, S0, U1, S)
        )
    ).

undo_command_(Line, Before, Done, S0, U1, S) :-
    session_dialogue(S0, D),
    session_state(S0, Now),
    session_service(S0, primitives, Prims),
    session_port(S0, Port),
    (   Done == []
    ->  Steps = []
    ;   catch(once(call(Prims, Port, reverse, Done, Now, Steps)), E, true)
    ),
    (   nonvar(E)
    ->  dialogue_message(D, error, E),
        dialogue_note(D, "cannot undo \"~s\": nothing was sent", [Line]),
        dialogue_say(D, "Failed", []),
        S = S0
    ;   session_interpreter(S0, run, [], Env),
        interpret_steps(Steps, Env, Now, State1, Outcome),
        (   Outcome == ok
        ->  once(call(Prims, Port, keep, Before, State1, State)),
            dialogue_note(D, "undone: ~s", [Line]),
            session_update(S0, [state(State), undo(U1)], S),
            dialogue_say(D, "Ok", [])
        ;   Outcome = failed(E2),
            dialogue_message(D, error, E2),
            dialogue_note(D, "undo of \"~s\" did not finish", [Line]),
            session_update(S0, [state(State1)], S),
            dialogue_say(D, "Failed", [])
        )
    ).

% again: the last English command, planned again on the world as it is
% now, with the frames it was resolved to (the same answers).
again_(S0, S) :-
    session_dialogue(S0, D),
    S0 = session(_, St0),
    session_state_last(St0, Last),
    (   Last = last(Line, Templates, Phrase)
    ->  dialogue_note(D, "again: ~s", [Line]),
        run_command_(Line, Templates, [fresh(false), phrase(Phrase)], S0,
                     S1, Report, Outcome),
        outcome_(Outcome, Report, S1, S)
    ;   dialogue_note(D, "Nothing to do again: no command yet.", []),
        S = S0
    ).

% outcome_(+Outcome, +Report, +Session0, -Session): the outcome line
% of a command; Report is its run_command_/7 report.
outcome_(ok, _, S, S) :-
    session_dialogue(S, D),
    dialogue_say(D, "Ok", []).
outcome_(failed(cancelled), _, S, S) :-
    !,
    session_dialogue(S, D),
    dialogue_note(D, "cancelled: the command was abandoned, nothing sent", []),
    dialogue_say(D, "Not done", []).
outcome_(failed(E), Report, S, S) :-
    session_dialogue(S, D),
    dialogue_message(D, error, E),
    (   undo_offer_(Report, S)
    ->  session_service(S, primitives, Prims),
        session_port(S, Port),
        session_state(S, State),
        catch(once(call(Prims, Port, report, State, _)),
              error(existence_error(procedure, _), _), true),
        dialogue_note(D, "type undo to take back what was done", [])
    ;   true
    ),
    dialogue_say(D, "Failed", []).
outcome_(unknown_task(Verb, T), _, S0, S) :-
    session_dialogue(S0, D),
    session_service(S0, teach, Teach),
    (   Teach == none
    ->  dialogue_note(D, "Unknown Task: ~w (this session has no teach mode)",
                      [Verb]),
        Answer = no
    ;   format(string(Q),
               "Unknown Task: ~w Do you wish to enter Teach mode?(y/n)",
               [Verb]),
        catch(dialogue_ask_yn(D, Q, Answer), cancelled, Answer = no)
    ),
    (   Answer == yes
    ->  call(Teach, S0, Verb, T, S)
    ;   S = S0,
        dialogue_say(D, "Not done", [])
    ).

% A command that failed after it had sent something is on the undo stack
% with the steps it did: its own report says something was done (a
% command refused before its first byte is not, and the entry on top
% of the stack is then an earlier command's, perhaps of the same line).
undo_offer_(report(_, _, Done), session(_, St)) :-
    Done \== [],
    session_state_undo(St, [undo(_, _, Done, _)|_]).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(no_picture), _)) -->
    [ 'Pictures of the cell are not available in this session' ].
prolog:message(error(tskmstr(no_meaning(Line)), _)) -->
    [ 'No command could be understood in "~s"'-[Line] ].
prolog:message(error(tskmstr(manner_conflict(Ws)), _)) -->
    { atomic_list_concat(Ws, '\' and \'', T) },
    [ 'One speed a command: \'~w\' say different speeds; nothing was \c
       sent'-[T] ].
prolog:message(error(tskmstr(manner_unsupported(W)), _)) -->
    [ '\'~w\' has no meaning for this cell (only the speed can be \c
       set: slowly, carefully, gently, quickly, at N percent, at N mm/s); \c
       nothing was sent'-[W] ].
prolog:message(error(tskmstr(bad_speed(T)), _)) -->
    [ '\'~s\': a speed is 1 to 100 percent, or more than 0 mm/s; \c
       nothing was sent'-[T] ].
prolog:message(error(tskmstr(no_speed(W)), _)) -->
    [ '\'~w\': the controller has no SPEED (it moves at its one speed), \c
       so it cannot move ~w; say it without \'~w\'; nothing was sent'-
      [W, W, W] ].
prolog:message(error(tskmstr(question_with_command), _)) -->
    [ 'A question cannot be joined to a command: ask it on its own line' ].

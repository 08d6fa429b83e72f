/*  TSKMSTR launcher: `make run ARGS="..."` or `swipl prolog/tskmstr.pl ...`

    Starts the simulated cell (controller, scene and vision station)
    unless real devices are given, connects to both, and runs the
    session on the terminal or on a --batch script.
*/
:- module(tskmstr, []).
:- use_module(library(main)).
:- use_module(library(option)).
:- use_module(library(error)).
:- use_module(library(apply)).
:- use_module(paths).
:- use_module(repl/dialogue).
:- use_module(repl/session).
:- use_module(composition_root).
:- use_module(repl/parse_service).
:- use_module(language/templates_tool).
:- use_module(world/cell).
:- use_module(repl/lifetime).
:- use_module(tasks/journal).
:- use_module(tasks/task_file).
:- use_module(tasks/task_library).
:- use_module(tasks/executor, [executor_interrupt/0]).
:- use_module(view/view_server).
:- use_module(view/view_input).
:- use_module(library(lists)).

:- initialization(main, main).

opt_type(help,      help,      boolean).
opt_type(h,         help,      boolean).
opt_type(batch,     batch,     file(read)).
opt_type(cell,      cell,      file(read)).
opt_type(robot,     robot,     atom).
opt_type(vision,    vision,    atom).
opt_type(tasks,     tasks,     atom).
opt_type(templates, templates, boolean).
opt_type(journal,   journal,   atom).
opt_type(recover,   recover,   oneof([ask, yes, no])).
opt_type(view,      view,      nonneg).
opt_type(no_view,   no_view,   boolean).
opt_type(view_commands, view_commands, boolean).

opt_help(help(header),
         "TSKMSTR: English commands for a robotic work cell (after the \c
          1989 thesis).").
opt_help(help(usage), " [option ...]").
opt_help(help,      "Show this help and exit").
opt_help(batch,     "Read commands and answers from FILE instead of the \c
                     terminal (same output; for tests and demos)").
opt_help(cell,      "The cell file (default prolog/cells/demo.pl)").
opt_help(robot,     "The robot controller link: a serial device \c
                     (/dev/ttyS0), pty:/dev/pts/N or tcp:HOST:PORT \c
                     (default: the simulated controller)").
opt_help(vision,    "The vision station link, as --robot, or none \c
                     (default: a station on the simulated cell's cameras)").
opt_help(tasks,     "A task file to consult at start (a missing or \c
                     refused file ends the launcher with status 2 \c
                     before the cell starts)").
opt_help(journal,   "The journal folder: each session writes each task \c
                     there as soon as it is taught, until saved \c
                     (default ~/.tskmstr/journal; none: no journal)").
opt_help(recover,   "The journaled tasks of sessions no longer running: \c
                     ask (default on a terminal; needs one), yes (take \c
                     them), no (default otherwise: leave them in the \c
                     journal)").
opt_help(templates, "Do not run anything: read sentences (standard input \c
                     or --batch FILE) and print each one's command \c
                     templates, one per line (syntax errors, with their \c
                     column, on standard error)").
opt_help(view,      "Serve the cell view (a live drawing of the cell) on \c
                     http://127.0.0.1:PORT/ (0: any free port); the URL \c
                     with its token is printed at the start.  Default: \c
                     on, any free port, at a terminal; off with --batch").
opt_help(no_view,   "Do not serve the cell view").
opt_help(view_commands, "The cell view's page gets a command box feeding \c
                     this session (as if typed; a question is answered \c
                     by the page or the terminal, whichever is first); \c
                     each line read is echoed after its prompt").
opt_help(help(footer),
         "Keywords at the prompt: world log list save consult undo \c
          again stop cancel end exit help.").

opt_meta(batch, 'FILE').
opt_meta(cell,  'FILE').
opt_meta(tasks, 'FILE').
opt_meta(journal, 'DIR').
opt_meta(recover, 'ask|yes|no').
opt_meta(robot, 'DEV').
opt_meta(vision, 'DEV').
opt_meta(view, 'PORT').

main(Argv) :-
    utf8_terminal_,
    argv_options(Argv, Positional, Options),
    (   option(help(true), Options)
    ->  argv_usage(debug)
    ;   Positional \== []
    ->  format(user_error, "tskmstr: unexpected arguments ~w (try --help)~n",
               [Positional]),
        halt(2)
    ;   option(templates(true), Options)
    ->  templates_(Options)
    ;   run_(Options)
    ).

% The REPL speaks UTF-8 (the degree sign of find reports) whatever the
% locale says: under LANG=C SWI-Prolog would write it as an escape.
utf8_terminal_ :-
    forall(member(S, [user_input, user_output, user_error]),
           set_stream(S, encoding(utf8))).

% --templates: the language tool of the semantics issue
% (prolog/language/templates_tool.pl), with the cell's nouns.  Exit status
% 1 when a line gave an error.
templates_(Options) :-
    option(cell(CellFile), Options, tskmstr(cells/demo)),
    cell_load(CellFile, Cell),
    cell_dictionary(Cell, Dict),
    (   option(batch(File), Options)
    ->  open(File, read, In, [encoding(utf8)])
    ;   In = user_input
    ),
    templates_tool(In, user_output, user_error, [dictionary(Dict)], Errors),
    (   Errors =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

run_(Options) :-
    (   option(batch(File), Options)
    ->  catch(open(File, read, In, [encoding(utf8)]), E0,
              usage_error_(E0)),
        Mode = batch
    ;   In = user_input,
        (   stream_property(user_input, tty(true))
        ->  Mode = terminal,
            use_editline_
        ;   Mode = batch
        )
    ),
    recover_mode_(Options, Mode, Recover),
    check_tasks_(Options),
    view_(Options, Mode, View, ViewOpts, Cmds),
    (   View == none
    ->  Subs = []
    ;   view_subscriber(View, Sub),       % the transcript (doc/view.md)
        Subs = [Sub]
    ),
    (   Cmds == none
    ->  DIn = In, DMode = Mode
    ;   view_input_open(In, Cmds, DIn),   % the page's lines too
        DMode = batch
    ),
    dialogue_open([in(DIn), out(user_output), mode(DMode),
                   subscribers(Subs)], D),
    on_signal(int, _, tskmstr:interrupt_),
    lifetime_on_terminate,
    at_halt(lifetime_remove_own_frames),
    lifetime_sweep_frames(_),
    append([live(true)|ViewOpts], Options, CellOptions),
    catch(cell_open(D, CellOptions, Services, State), E, true),
    (   View == none
    ->  true
    ;   view_url(View, URL),
        dialogue_note(D, "cell view: ~w", [URL])
    ),
    (   nonvar(E)
    ->  dialogue_message(D, error, E),
        dialogue_note(D, "The cell could not be started.", []),
        halt(1)
    ;   journal_(D, Options, Journal),
        session_options_(Options, State, Journal, Recover, SOpts),
        catch(session_new(D, Services, SOpts, S0), E2, true),
        (   nonvar(E2)
        ->  dialogue_message(D, error, E2),
            session_new(D, Services, [state(State)], S0)
        ;   true
        ),
        session_run(S0, _),
        exit_status_(Mode, Status),
        halt(Status)
    ).

% A --batch run (or input that is not a terminal) exits 1 when any
% error was reported (a command failed, a line was refused, a keyword
% failed); a terminal session exits 0.
exit_status_(Mode, Status) :-
    lifetime_error_count(N),
    (   Mode == batch,
        N > 0
    ->  Status = 1
    ;   Status = 0
    ).

% --recover: ask only on a terminal (in batch mode the questions would
% take the script's lines as answers); the default there is no.
recover_mode_(Options, Mode, Recover) :-
    (   option(recover(R), Options)
    ->  (   R == ask,
            Mode \== terminal
        ->  format(user_error, "tskmstr: --recover ask needs a terminal \c
                                (the question would take a line of the \c
                                input as its answer); use --recover yes \c
                                or --recover no~n", []),
            halt(2)
        ;   Recover = R
        )
    ;   Mode == terminal
    ->  Recover = ask
    ;   Recover = no
    ).

% --tasks FILE: a missing file and a refused file are both fatal, before
% the cell starts (a script run without its tasks would take its lines
% as answers to `Unknown Task` questions).
check_tasks_(Options) :-
    (   option(tasks(File), Options)
    ->  task_file_primitive_verbs(Verbs),
        task_library_empty(L0),
        catch(task_file_consult(File, Verbs, L0, _, _), E, true),
        (   var(E)
        ->  true
        ;   message_to_codes_(E, Text),
            format(user_error, "tskmstr: --tasks ~w: ~s~n", [File, Text]),
            halt(2)
        )
    ;   true
    ).

message_to_codes_(E, Text) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  with_output_to(codes(Text),
                       print_message_lines(current_output, '', Lines))
    ;   format(codes(Text), "~q", [E])
    ).

usage_error_(E) :-
    message_to_codes_(E, Text),
    format(user_error, "tskmstr: ~s~n", [Text]),
    halt(2).

% The session's journal (a folder, prolog/tasks/journal.pl), or none
% when it cannot be opened: the session goes on, and says so.
journal_(D, Options, Journal) :-
    (   option(journal(none), Options)
    ->  Journal = none
    ;   (   option(journal(Dir0), Options)
        ->  true
        ;   expand_file_name('~/.tskmstr/journal', [Dir0]),
            old_journal_(D)
        ),
        catch(journal_open(Dir0, J), E, true),
        (   var(E)
        ->  Journal = J,
            at_halt(journal_close(J))
        ;   dialogue_message(D, warning, E),
            dialogue_note(D, "no journal (~w): taught tasks are kept in \c
                              this session only; save them with save \c
                              FILE", [Dir0]),
            Journal = none
        )
    ).

% The single journal file of before issue 17 is not read any more; its
% tasks are not lost: say where they are.
old_journal_(D) :-
    expand_file_name('~/.tskmstr_journal.pl', [Old]),
    (   exists_file(Old),
        size_file(Old, Size),
        Size > 0
    ->  dialogue_note(D, "~w, the journal of an older version, may hold \c
                          tasks taught and not saved: `consult ~w`, then \c
                          `save FILE`, then remove it", [Old, Old])
    ;   true
    ).

% The cell view (doc/view.md): on at a terminal unless --no-view, in
% batch mode only with --view PORT; with --view-commands, Cmds is the
% queue of the page's command lines (else none).
view_(Options, Mode, View, [view_server(View)], Cmds) :-
    \+ option(no_view(true), Options),
    (   option(view(Port), Options)
    ->  true
    ;   Mode == terminal
    ->  Port = 0
    ),
    !,
    option(cell(CellFile), Options, tskmstr(cells/demo)),
    cell_load(CellFile, Cell),
    cell_table(Cell, _, Area),
    (   option(view_commands(true), Options)
    ->  message_queue_create(Cmds)
    ;   Cmds = none
    ),
    view_start([port(Port), table(Area), commands(Cmds)], View).
view_(Options, _, none, [], none) :-
    (   option(view_commands(true), Options)
    ->  format(user_error, "tskmstr: --view-commands needs the cell view \c
                            (--view PORT); ignored~n", [])
    ;   true
    ).

session_options_(Options, State, Journal, Recover,
                 [state(State), recover(Recover)|More]) :-
    (   Journal == none
    ->  More = More1
    ;   More = [journal(Journal)|More1]
    ),
    findall(O, ( member(O, Options), session_option_(O) ), More1).

session_option_(tasks(_)).

% Ctrl-C: during a motion STOP goes to the controller first (issue 18).
interrupt_(_Signal) :-
    executor_interrupt.

use_editline_ :-
    catch(use_module(library(editline)), _, true).

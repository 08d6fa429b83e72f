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
opt_type(tasks,     tasks,     file(read)).
opt_type(templates, templates, boolean).
opt_type(journal,   journal,   file(write)).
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
opt_help(tasks,     "A task file to consult at start").
opt_help(journal,   "Where each taught task is written as soon as it is \c
                     taught, until saved (default ~/.tskmstr_journal.pl)").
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
opt_meta(journal, 'FILE').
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
    ->  open(File, read, In, [encoding(utf8)]),
        Mode = batch
    ;   In = user_input,
        (   stream_property(user_input, tty(true))
        ->  Mode = terminal,
            use_editline_
        ;   Mode = batch
        )
    ),
    view_(Options, Mode, View, ViewOpts, Cmds),
    (   View == none
    ->  Out = user_output
    ;   view_tee_output(View, user_output, Out)
    ),
    (   Cmds == none
    ->  DIn = In, DMode = Mode
    ;   view_input_open(In, Cmds, DIn),   % the page's lines too
        DMode = batch
    ),
    dialogue_open([in(DIn), out(Out), mode(DMode)], D),
    on_signal(int, _, tskmstr:interrupt_),
    append(ViewOpts, Options, CellOptions),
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
    ;   session_options_(Options, State, SOpts),
        catch(session_new(D, Services, SOpts, S0), E2, true),
        (   nonvar(E2)
        ->  dialogue_message(D, error, E2),
            session_new(D, Services, [state(State)], S0)
        ;   true
        ),
        session_run(S0, _),
        halt(0)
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

session_options_(Options, State, [state(State), journal(J)|More]) :-
    (   option(journal(J0), Options)
    ->  J = J0
    ;   expand_file_name('~/.tskmstr_journal.pl', [J])
    ),
    findall(O, ( member(O, Options), session_option_(O) ), More).

session_option_(tasks(_)).

interrupt_(_Signal) :-
    throw(interrupted).

use_editline_ :-
    catch(use_module(library(editline)), _, true).

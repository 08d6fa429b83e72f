/*  Running scripted sessions in tests (tests/repl/test_*.pl): one cell (the
    simulated controller, and the station if asked) shared by the tests
    of a file, each script a session of its own from the cell's first
    state, its output captured.
*/
:- module(run_session,
          [ shared_cell/2,             % +Options, -Cell
            close_shared_cells/0,
            script_session/4,          % +Cell, +Script, -Out, -Session
            script_session/5,          % +Cell, +Script, +Options, -Out,
                                       % -Session
            session_lines/2,           % +Session0, -Session
            demo_script/5,             % +Script, -Out, -Sent, -Session,
                                       % -Sim
            no_motion_defaults_cell/1  % -File
          ]).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/sim/sim_cell', [sim_reset/1, sim_log/2]).

:- dynamic cell_/3.

%!  no_motion_defaults_cell(-File) is det.
%
%   The demo cell without its motion_default/3 facts, as a temporary
%   file (every motion then joint-interpolated unless said straight).

no_motion_defaults_cell(File) :-
    absolute_file_name(tskmstr('cells/demo.pl'), Demo, [access(read)]),
    read_file_to_string(Demo, Text, []),
    split_string(Text, "\n", "", Lines),
    exclude([L]>>sub_string(L, 0, _, _, "motion_default("), Lines, Kept),
    atomic_list_concat(Kept, '\n', Text1),
    tmp_file_stream(text, File, S),
    write(S, Text1),
    close(S).

%!  shared_cell(+Options, -Cell) is det.
%
%   The cell opened with Options (cell_open/5 plus time_scale(0)), opened
%   on first use.  Cell is cell(Services, State0, Handles).

shared_cell(Options, cell(Sv, S0, H)) :-
    (   cell_(Options, Sv0-S00, H0)
    ->  Sv = Sv0, S0 = S00, H = H0
    ;   open_null_stream(Null),
        open_string("", In),
        dialogue_open([in(In), out(Null), mode(batch)], D),
        cell_open(D, [time_scale(0)|Options], Sv, S0, H),
        assertz(cell_(Options, Sv-S0, H))
    ).

%!  close_shared_cells is det.

close_shared_cells :-
    forall(retract(cell_(_, _, H)), cell_close(H)).

%!  demo_script(+Script, -Out, -Sent, -Session, -Sim) is det.
%
%   Script as a session on the shared demo cell without vision, the
%   simulator Sim reset first: Out its output, Sent the lines the
%   controller received but its STATUS queries (the first session on a
%   shared cell asks the controller what it has), Session the last
%   session.

demo_script(Script, Out, Sent, Session, Sim) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    script_session(Cell, Script, Out, Session),
    sim_log(Sim, Log),
    findall(L, ( member(host(L), Log),
                 \+ sub_string(L, 0, _, _, "STATUS") ), Sent).

%!  script_session(+Cell, +Script, -Out, -Session) is det.
%
%   Run Script (a string of lines) as a session on Cell, without the
%   shutdown at its end, and give its output and last session.

script_session(Cell, Script, Out, Session) :-
    script_session(Cell, Script, [], Out, Session).

%!  script_session(+Cell, +Script, +Options, -Out, -Session) is det.
%
%   As script_session/4, with more options of session_new/4 (such as
%   journal(File)).

script_session(cell(Sv, S0, _), Script, Options, Out, Session) :-
    new_memory_file(M),
    setup_call_cleanup(
        ( open_string(Script, In), open_memory_file(M, write, OutS) ),
        ( dialogue_open([in(In), out(OutS), mode(batch)], D),
          session_new(D, Sv, [state(S0)|Options], Se0),
          session_lines(Se0, Session)
        ),
        ( close(In), close(OutS) )),
    memory_file_to_string(M, Out),
    free_memory_file(M).

%!  session_lines(+Session0, -Session) is det.
%
%   Read and run the session's lines until `exit` or the end of input
%   (no shutdown).

session_lines(S0, S) :-
    session_dialogue(S0, D),
    dialogue_read_command(D, "> ", Line),
    (   Line == end_of_file
    ->  S = S0
    ;   session_line(Line, S0, S1, Go),
        (   Go == exit
        ->  S = S1
        ;   session_lines(S1, S)
        )
    ).

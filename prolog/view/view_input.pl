/*  The session's input with --view-commands: the lines of the terminal
    (or the --batch file) and the lines typed in the cell view's command
    box, in the order they come, as one input stream for the dialogue.
    A question is answered by whichever line comes first.
*/
:- module(view_input,
          [ view_input_open/3          % +In0, +Queue, -In
          ]).
:- use_module(library(error)).
:- use_module(library(readutil)).
:- use_module(library(prolog_stream)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).

%!  view_input_open(+In0, +Queue, -In) is det.
%
%   In is a text stream giving, line by line, what a thread reads from
%   In0 (sent to Queue as typed(Line), then eof) and the page's lines
%   (page(Line) on Queue, view_server.pl's commands(Queue)).  The end of
%   In0 is the end of In.

:- dynamic input_queue_/2.      % Stream, Queue: the open merged inputs

view_input_open(In0, Queue, In) :-
    must_be(stream, In0),
    open_prolog_stream(view_input, read, In, []),
    assertz(input_queue_(In, Queue)),
    thread_create(read_lines_(In0, Queue), _, [detached(true)]).

% Read as codes (issue 17): read_line_to_string/2 ends a line at a NUL,
% and the first half ran (`open the gripper` NUL ` 10 units.` sent
% OPEN 100).  The NUL is passed on, and the session's input guard
% (prolog/language/input_guard.pl) refuses the whole line.
read_lines_(In0, Queue) :-
    catch(read_line_to_codes(In0, Cs), _, Cs = end_of_file),
    (   Cs == end_of_file
    ->  thread_send_message(Queue, eof)
    ;   string_codes(L, Cs),
        thread_send_message(Queue, typed(L)),
        read_lines_(In0, Queue)
    ).

% page_line_(+Line0, -Line): a page's line is one line.  A line break at
% its end is dropped; one inside it becomes NEL (U+0085, a C1 control),
% so that the input guard refuses the whole line rather than the first
% half running as a command of its own.
page_line_(Line0, Line) :-
    string_codes(Line0, Cs0),
    (   append(Cs1, [0'\n], Cs0)
    ->  true
    ;   Cs1 = Cs0
    ),
    (   append(Cs2, [0'\r], Cs1)
    ->  true
    ;   Cs2 = Cs1
    ),
    maplist([C0, C]>>( memberchk(C0, [0'\n, 0'\r]) -> C = 0x85 ; C = C0 ),
            Cs2, Cs),
    string_codes(Line, Cs).

stream_read(S, Text) :-
    (   input_queue_(S, Q)
    ->  thread_get_message(Q, M),
        (   M = typed(L)
        ->  string_concat(L, "\n", Text)
        ;   M = page(L0)
        ->  page_line_(L0, L),
            string_concat(L, "\n", Text)
        ;   thread_send_message(Q, eof),   % stays at the end
            Text = ""
        )
    ;   Text = ""
    ).
stream_write(_, _).
stream_close(S) :-
    retractall(input_queue_(S, _)).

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

read_lines_(In0, Queue) :-
    catch(read_line_to_string(In0, L), _, L = end_of_file),
    (   L == end_of_file
    ->  thread_send_message(Queue, eof)
    ;   thread_send_message(Queue, typed(L)),
        read_lines_(In0, Queue)
    ).

stream_read(S, Text) :-
    (   input_queue_(S, Q)
    ->  thread_get_message(Q, M),
        (   M = typed(L)
        ->  string_concat(L, "\n", Text)
        ;   M = page(L)
        ->  string_concat(L, "\n", Text)
        ;   thread_send_message(Q, eof),   % stays at the end
            Text = ""
        )
    ;   Text = ""
    ).
stream_write(_, _).
stream_close(S) :-
    retractall(input_queue_(S, _)).

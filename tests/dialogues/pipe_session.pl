/*  A session whose input is a pipe written from another thread while
    the session runs (issue 18: lines typed during a motion), for the
    tests and the bench.
*/
:- module(pipe_session,
          [ pipe_session/5             % +Cell, +Items, -Out, -Session, -Marks
          ]).
:- use_module(library(unix), [pipe/2]).
:- use_module(library(memfile)).
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module(run_session, [session_lines/2]).

%!  pipe_session(+Cell, +Items, -Out, -Session, -Marks) is det.
%
%   Run a session on Cell (`cell(Services, State0, Handles)`, as
%   run_session.pl's) whose input is a pipe; another thread writes
%   Items to it in turn, then closes it: line(Text), sleep(Seconds),
%   mark(Key) (the time now, get_time/1, kept as Key-Time in Marks).
%   Out is the session's output.

pipe_session(Cell, Items, Out, Session, Marks) :-
    Cell = cell(Sv, S0, _),
    pipe(In, W),
    set_stream(In, encoding(utf8)),
    set_stream(W, encoding(utf8)),
    message_queue_create(Q),
    thread_create(feed_(Items, W, Q), Th, []),
    new_memory_file(M),
    open_memory_file(M, write, OutS),
    call_cleanup(
        ( dialogue_open([in(In), out(OutS), mode(batch)], D),
          session_new(D, Sv, [state(S0)], Se0),
          session_lines(Se0, Session)
        ),
        ( close(OutS), close(In), thread_join(Th) )),
    findall(K-T, thread_get_message(Q, K-T, [timeout(0)]), Marks),
    message_queue_destroy(Q),
    memory_file_to_string(M, Out),
    free_memory_file(M).

feed_([], W, _) :-
    close(W).
feed_([I|Is], W, Q) :-
    (   I = line(L)
    ->  format(W, "~s~n", [L]),
        flush_output(W)
    ;   I = sleep(S)
    ->  sleep(S)
    ;   I = mark(K)
    ->  get_time(T),
        thread_send_message(Q, K-T)
    ),
    feed_(Is, W, Q).

/*  make bench, the REPL (issue 8): from the Enter key to the first byte of
    the controller command, for the commands of figures 5.2 to 5.10 once
    the parts are known.

    The clock starts when the session is handed the line and stops when
    the command line for the controller is written to the session's
    output, which the primitives do immediately before handing the same
    line to the link (so the link's own transfer time is excluded).  The
    dialogue runs against the simulated cell (time_scale 0) with the
    vision station; the disk is found once by vision first, then every
    command runs Runs times, each time from the same session state (the
    state is a value), and the median over all timed commands is taken.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(prolog_stream)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').

:- initialization(main, main).

runs(20).
target_ms(2.0).

% The script of tests/dialogues/executable.txt (the figures' commands);
% the lines that send something to the controller are timed.
script_lines(Lines) :-
    read_file_to_string('tests/dialogues/executable.txt', Text, []),
    split_string(Text, "\n", " ", All),
    exclude([L]>>( L == "" ; sub_string(L, 0, 1, _, "%") ; L == "exit" ),
            All, Lines).

sends(Line) :-
    \+ sub_string(Line, 0, _, _, "assign"),
    \+ sub_string(Line, 0, _, _, "affix"),
    \+ sub_string(Line, 0, _, _, "unfix"),
    \+ sub_string(Line, 0, _, _, "find").

% The output stream: lines go nowhere, but the first controller line
% after the clock started stops it.
stream_write(_, String) :-
    (   nb_getval(bench_t1, none),
        ( sub_string(String, _, _, _, "<move command> ")
        ; sub_string(String, _, _, _, " gripper ")
        ),
        sub_string(String, 0, _, _, "      - <")
    ->  get_time(T),
        nb_setval(bench_t1, T)
    ;   true
    ).
stream_close(_).

main(_) :-
    nb_setval(bench_t1, done),
    open_prolog_stream(user, write, Out, []),
    set_stream(Out, buffer(line)),
    open_string("", In),
    dialogue_open([in(In), out(Out), mode(batch)], D),
    cell_open(D, [time_scale(0)], Sv, S0, Handles),
    session_new(D, Sv, [state(S0)], Se0),
    nb_setval(bench_t1, done),
    script_lines(Lines),
    % the first run finds the disk by vision: not timed
    lines_(Lines, Se0, Se1),
    runs(Runs),
    foldl(timed_run_(Lines), Rs, Se1, _),
    length(Rs, Runs),
    append(Rs, All),
    cell_close(Handles),
    length(All, N),
    msort(All, Sorted),
    nth1_median_(Sorted, Median),
    last(Sorted, Max),
    target_ms(Target),
    format("repl: Enter to first controller byte, figures 5.2-5.10 \c
            (parts known): median ~3f ms, max ~3f ms over ~d commands \c
            (target: median <= ~1f ms)~n", [Median, Max, N, Target]).

timed_run_(Lines, Ms, S0, S) :-
    foldl(timed_line_, Lines, Mss, S0, S),
    append(Mss, Ms).

timed_line_(Line, Ms, S0, S) :-
    (   sends(Line)
    ->  nb_setval(bench_t1, none),
        get_time(T0),
        session_line(Line, S0, S, _),
        nb_getval(bench_t1, T1),
        (   number(T1)
        ->  Ms0 is (T1 - T0) * 1000,
            Ms = [Ms0]
        ;   format(user_error, "no controller command for: ~s~n", [Line]),
            Ms = []
        )
    ;   nb_setval(bench_t1, done),
        session_line(Line, S0, S, _),
        Ms = []
    ).

lines_([], S, S).
lines_([L|Ls], S0, S) :-
    session_line(L, S0, S1, _),
    lines_(Ls, S1, S).

nth1_median_(Sorted, M) :-
    length(Sorted, N),
    (   N mod 2 =:= 1
    ->  I is N // 2 + 1,
        nth1(I, Sorted, M)
    ;   I is N // 2,
        nth1(I, Sorted, A),
        J is I + 1,
        nth1(J, Sorted, B),
        M is (A + B) / 2
    ).

/*  make bench, the REPL (issues 8 and 12): from the Enter key to the
    first byte of the controller command, for the commands of figures 5.2
    to 5.10 once the parts are known, and how often one sentence resolves
    frames, checks joint limits, formats a controller request and
    rebuilds the world index.

    Two children run the same measurement in one `make bench`: on the
    code before issue 12 (the commit baseline_commit/1, extracted with
    git archive into a temporary folder that shares this build's foreign
    libraries) and on this checkout; the parent prints them side by side.

    The clock starts when the session is handed the line and stops when
    the device I/O line of the controller command is written to the
    session's output, which happens immediately before the same line goes
    to the link.  The dialogue runs against the simulated cell
    (time_scale 0) with the vision station; the disk is found once by
    vision first (not timed), then every command runs Runs times, each
    time from the same session state (the state is a value), and the
    median over all timed commands is taken.  The counts come from one
    more pass, with the predicates wrapped (library(prolog_wrap)).
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(prolog_stream)).
:- use_module(library(prolog_wrap)).
:- use_module(library(process)).
:- use_module(library(filesex)).

:- initialization(main, main).

runs(20).
target_ms(2.0).
baseline_commit('97d94ba').              % main before issue 12

main(Argv) :-
    (   Argv = ['--child', Root]
    ->  child(Root)
    ;   parent
    ).

% ----------------------------------------------------------------------
% The parent: both children, side by side.

parent :-
    baseline_commit(C),
    tmp_file(bench_base, Dir),
    make_directory(Dir),
    format(atom(Cmd), "git archive ~w prolog tests grammar vision | \c
                       tar -x -C ~w", [C, Dir]),
    shell(Cmd, Status),
    (   Status =:= 0
    ->  working_directory(Here, Here),
        atom_concat(Here, build, Build),
        directory_file_path(Dir, build, Link),
        link_file(Build, Link, symbolic),
        child_result(Dir, Before)
    ;   Before = none
    ),
    child_result('.', After),
    catch(delete_directory_and_contents(Dir), _, true),
    report(C, Before, After).

child_result(Root, Result) :-
    process_create(path(swipl), ['tests/bench/bench_repl.pl', '--child', Root],
                   [stdout(pipe(Out)), stderr(null), cwd('.')]),
    read_string(Out, _, Text),
    close(Out),
    (   sub_string(Text, B, _, _, "RESULT "),
        sub_string(Text, B, _, 0, R0),
        sub_string(R0, 7, _, 0, R1),
        term_string(Result, R1)
    ->  true
    ;   Result = none
    ).

report(C, Before, After) :-
    target_ms(Target),
    format("repl: Enter to first controller byte, figures 5.2-5.10 (parts \c
            known), median / max ms over the timed commands \c
            (target: median <= ~1f ms, no worse than before)~n", [Target]),
    line_("before issue 12", C, Before),
    line_("after", 'this checkout', After),
    format("repl: for each sentence that sends: frames resolved, \c
            joint-limit checks, requests formatted, world index builds, \c
            primitive_action/2 calls (target: once per frame, motion, \c
            request and goal)~n"),
    counts_("before issue 12", Before),
    counts_("after", After).

line_(Label, Where, result(Median, Max, N, _)) :-
    !,
    format("  ~w (~w): median ~3f ms, max ~3f ms over ~d commands~n",
           [Label, Where, Median, Max, N]).
line_(Label, Where, _) :-
    format("  ~w (~w): not measured~n", [Label, Where]).

counts_(Label, result(_, _, _, Counts)) :-
    !,
    format("  ~w:~n", [Label]),
    forall(member(c(Line, Fr, Lim, Fmt, Idx, Ac), Counts),
           format("    ~w~t~56|frames ~d  limits ~d  formats ~d  \c
                   index ~d  actions ~d~n", [Line, Fr, Lim, Fmt, Idx, Ac])).
counts_(Label, _) :-
    format("  ~w: not measured~n", [Label]).

% ----------------------------------------------------------------------
% A child: the code of Root.

child(Root) :-
    working_directory(_, Root),
    use_module(prolog/paths),
    use_module(prolog/repl/dialogue),
    use_module(prolog/repl/session),
    (   exists_file('prolog/composition_root.pl')
    ->  use_module(prolog/composition_root)
    ;   use_module(prolog/repl/cell)
    ),
    measure(Result),
    format("RESULT ~q~n", [Result]).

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
:- public stream_write/2, stream_close/1.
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

measure(result(Median, Max, N, Counts)) :-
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
    counted_run_(Lines, Se1, Counts),
    cell_close(Handles),
    length(All, N),
    msort(All, Sorted),
    nth1_median_(Sorted, Median),
    last(Sorted, Max).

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

% One more pass with the predicates wrapped: per sentence that sends,
% c(Line, Frames, Limits, Formats, IndexBuilds).
counted_run_(Lines, S0, Counts) :-
    frame_pred_(FrameHead),
    wrap_counter_(frames, FrameHead),
    wrap_counter_(limits, kinematics:robot_check_joints(_, _)),
    wrap_counter_(formats, excalibur_protocol:request_line(_, _)),
    wrap_counter_(index, world:make_world_(_, _, _)),
    wrap_counter_(actions, primitive_forms:primitive_action(_, _)),
    nb_setval(bench_t1, done),
    foldl(counted_line_, Lines, Counts0, S0, _),
    exclude(==(none), Counts0, Counts).

frame_pred_(frames:resolve_frame_(_, _, _, _, _, _, _, _)) :-
    current_predicate(frames:resolve_frame_/8),
    !.
frame_pred_(frames:resolve_frame(_, _, _, _, _, _)).

wrap_counter_(Name, Head) :-
    flag(Name, _, 0),
    wrap_predicate(Head, bench_count, W, ( flag(Name, C, C + 1), W )).

counted_line_(Line, C, S0, S) :-
    Flags = [frames, limits, formats, index, actions],
    forall(member(F, Flags), flag(F, _, 0)),
    session_line(Line, S0, S, _),
    (   sends(Line)
    ->  maplist([F, V]>>flag(F, V, V), Flags, [Fr, Li, Fo, Ix, Ac]),
        C = c(Line, Fr, Li, Fo, Ix, Ac)
    ;   C = none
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

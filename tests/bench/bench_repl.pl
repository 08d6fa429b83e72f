/*  make bench, the REPL (issues 8 and 12): from the Enter key to the
    first byte of the controller command, for the commands of figures 5.2
    to 5.10 once the parts are known, and how often one sentence resolves
    frames, checks joint limits, formats a controller request and
    rebuilds the world index.

    Two children run the same measurement in one `make bench`: on the
    code before issue 12 (the commit baseline_commit/1, extracted with
    git archive into a temporary folder with its own generated parser and
    this build's foreign libraries) and on this checkout.  Both run on
    the demo cell with the disk known (a copy of prolog/cells/demo.pl),
    no vision station: the commands are timed once the parts are known,
    and the old code's vision would not load this build's vision library.

    Both children are started first and stay up; the parent then asks
    them in turn for one timed pass of the dialogue each, rounds(N)
    times, the order swapped every round (before, after; after, before),
    so that the load of a shared machine falls on both alike.  It prints
    both medians, their ratio, and the median of the per-round ratios
    (each round's two passes ran within a fraction of a second of each
    other), and the median per command.

    The clock starts when the session is handed the line and stops when
    the device I/O line of the first controller command (a MOVETO, a
    MOVEL or a gripper command) is written to the session's output,
    which happens immediately before the same line goes to the link.
    The dialogue runs against the simulated cell (time_scale 0); it runs
    once untimed, then each pass runs every command from the same
    session state (the state is a value).  The counts come from one more
    pass, with the predicates wrapped (library(prolog_wrap)).
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(prolog_stream)).
:- use_module(library(prolog_wrap)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(pairs)).

:- initialization(main, main).

rounds(30).
target_ms(2.0).
baseline_commit('97d94ba').              % main before issue 12

main(Argv) :-
    (   Argv = ['--child', Root, CellFile]
    ->  child(Root, CellFile)
    ;   parent
    ).

% ----------------------------------------------------------------------
% The parent: both children, interleaved.

parent :-
    baseline_commit(C),
    working_directory(Here, Here),
    tmp_file(bench_base, Dir),
    make_directory(Dir),
    format(atom(Cmd), "git archive ~w prolog tests grammar vision | \c
                       tar -x -C ~w", [C, Dir]),
    shell(Cmd, Status),
    (   Status =:= 0,
        baseline_build_(Here, Dir)
    ->  child_start(Dir, Before)
    ;   Before = none
    ),
    child_start(Here, After),
    rounds(N),
    numlist(1, N, Rounds),
    foldl(round_(Before, After), Rounds, Pairs, [], _),
    pairs_keys_values(Pairs, BeforePasses, AfterPasses),
    child_counts(Before, BeforeCounts),
    child_counts(After, AfterCounts),
    child_stop(Before),
    child_stop(After),
    catch(delete_directory_and_contents(Dir), _, true),
    report(C, BeforePasses, AfterPasses, BeforeCounts, AfterCounts).

% One round: a pass of each child, the first of the last round second.
round_(Before, After, I, B-A, S, S) :-
    (   I mod 2 =:= 1
    ->  child_pass(Before, B),
        child_pass(After, A)
    ;   child_pass(After, A),
        child_pass(Before, B)
    ).

% The demo cell (of the code measured) with the disk known.
bench_cell_(Root, File) :-
    directory_file_path(Root, 'prolog/cells/demo.pl', Demo),
    read_file_to_string(Demo, Text0, []),
    Unknown = "table(431.8, 0, 57.89),   unknown).",
    (   sub_string(Text0, B, _, A, Unknown)
    ->  sub_string(Text0, 0, B, _, Pre),
        sub_string(Text0, _, A, 0, Post),
        atomics_to_string([Pre, "table(431.8, 0, 57.89),   known).", Post],
                          Text)
    ;   Text = Text0
    ),
    tmp_file_stream(text, File0, S),
    close(S),
    atom_concat(File0, '.pl', File),
    setup_call_cleanup(open(File, write, O), write(O, Text), close(O)).

% The baseline's build: this build's foreign libraries, its own parser
% generated from its own grammar.
baseline_build_(Here, Dir) :-
    directory_file_path(Here, 'build/lib', Lib),
    directory_file_path(Dir, build, B),
    make_directory(B),
    directory_file_path(B, lib, BLib),
    link_file(Lib, BLib, symbolic),
    directory_file_path(B, gen, Gen),
    make_directory(Gen),
    forall(member(Flag-Mod, [''-tskmstr_parser,
                             '--plain'-tskmstr_parser_plain,
                             '--tabled'-tskmstr_parser_tabled]),
           ( format(atom(G), "cd ~w && swipl grammar/bnf2dcg.pl ~w \c
                              --module=~w grammar/tskmstr.bnf \c
                              build/gen/~w.pl", [Dir, Flag, Mod, Mod]),
             shell(G, 0) )).

% A child: a process on the code of Root, its cell file, its pipes.
child_start(Root, child(Pid, In, Out, CellFile)) :-
    bench_cell_(Root, CellFile),
    process_create(path(swipl), ['tests/bench/bench_repl.pl', '--child', Root,
                                 CellFile],
                   [stdin(pipe(In)), stdout(pipe(Out)), stderr(null),
                    cwd('.'), process(Pid)]),
    (   child_reply_(child(Pid, In, Out, CellFile), ready)
    ->  true
    ;   format(user_error, "bench child on ~w did not start~n", [Root])
    ).

child_ask_(child(_, In, Out, _), Request, Reply) :-
    format(In, "~q.~n", [Request]),
    flush_output(In),
    child_reply_(child(_, In, Out, _), Reply).

child_reply_(child(_, _, Out, _), Reply) :-
    read_line_to_string(Out, Line),
    (   Line == end_of_file
    ->  Reply = none
    ;   sub_string(Line, 0, _, _, "RESULT ")
    ->  sub_string(Line, 7, _, 0, R),
        term_string(Reply, R)
    ;   child_reply_(child(_, _, Out, _), Reply)
    ).

% A pass: [Line-Ms, ...] for the lines that send, or none.
child_pass(none, none) :- !.
child_pass(Child, Pass) :-
    (   catch(child_ask_(Child, pass, Pass0), _, fail),
        is_list(Pass0)
    ->  Pass = Pass0
    ;   Pass = none
    ).

child_counts(none, none) :- !.
child_counts(Child, Counts) :-
    (   catch(child_ask_(Child, counts, C), _, fail)
    ->  Counts = C
    ;   Counts = none
    ).

child_stop(none) :- !.
child_stop(child(Pid, In, Out, CellFile)) :-
    catch(( format(In, "quit.~n", []), close(In) ), _, true),
    catch(read_string(Out, _, _), _, true),
    close(Out, [force(true)]),
    process_wait(Pid, _),
    catch(delete_file(CellFile), _, true).

report(C, BeforePasses, AfterPasses, BeforeCounts, AfterCounts) :-
    target_ms(Target),
    length(AfterPasses, Rounds),
    format("repl: Enter to first controller byte, figures 5.2-5.10 (parts \c
            known), ~d interleaved rounds, median / 90th percentile / max \c
            ms over the timed commands (target: median <= ~1f ms, no worse \c
            than before)~n", [Rounds, Target]),
    passes_ms_(BeforePasses, BMs),
    passes_ms_(AfterPasses, AMs),
    line_("before issue 12", C, BMs, BMed),
    line_("after", 'this checkout', AMs, AMed),
    (   number(BMed), number(AMed)
    ->  Ratio is AMed / BMed,
        round_ratios_(BeforePasses, AfterPasses, Rs),
        median_(Rs, RMed),
        (   AMed =< Target, RMed =< 1.0
        ->  Met = met
        ;   AMed =< Target
        ->  Met = 'NOT met (slower than before)'
        ;   Met = 'NOT met'
        ),
        format("  after / before: ~2f (medians), ~2f (median of the \c
                per-round ratios); target: ~w~n", [Ratio, RMed, Met])
    ;   true
    ),
    format("  median ms per command, before / after:~n"),
    per_line_(BeforePasses, AfterPasses),
    format("repl: for each sentence that sends: frames resolved, \c
            joint-limit checks, requests formatted, world index builds, \c
            primitive_action/2 calls (target: once per frame, motion, \c
            request and goal)~n"),
    counts_("before issue 12", BeforeCounts),
    counts_("after", AfterCounts).

passes_ms_(Passes, Ms) :-
    findall(M, ( member(P, Passes), is_list(P), member(_-M, P) ), Ms).

line_(Label, Where, Ms, Median) :-
    Ms \== [],
    !,
    msort(Ms, Sorted),
    length(Sorted, N),
    median_(Sorted, Median),
    I90 is max(1, ceiling(N * 0.9)),
    nth1(I90, Sorted, P90),
    last(Sorted, Max),
    format("  ~w (~w): median ~3f ms, 90% ~3f ms, max ~3f ms over ~d \c
            commands~n", [Label, Where, Median, P90, Max, N]).
line_(Label, Where, _, none) :-
    format("  ~w (~w): not measured~n", [Label, Where]).

% The ratio of the two passes' medians in each round.
round_ratios_(Bs, As, Rs) :-
    findall(R, ( nth1(I, As, A), nth1(I, Bs, B),
                 is_list(A), is_list(B),
                 pairs_values(A, AM), pairs_values(B, BM),
                 median_(AM, MA), median_(BM, MB), MB > 0,
                 R is MA / MB ),
            Rs0),
    msort(Rs0, Rs).

per_line_(Bs, As) :-
    (   member(P, As), is_list(P)
    ->  pairs_keys(P, Lines0),
        list_to_set(Lines0, Lines),
        forall(member(L, Lines),
               ( line_median_(Bs, L, MB),
                 line_median_(As, L, MA),
                 format("    ~w~t~56| ~w / ~w~n", [L, MB, MA]) ))
    ;   true
    ).

line_median_(Passes, L, Text) :-
    findall(M, ( member(P, Passes), is_list(P), member(L-M, P) ), Ms),
    (   Ms == []
    ->  Text = '-'
    ;   median_(Ms, Med),
        format(atom(Text), "~3f", [Med])
    ).

counts_(Label, Counts) :-
    is_list(Counts),
    !,
    format("  ~w:~n", [Label]),
    forall(member(c(Line, Fr, Lim, Fmt, Idx, Ac), Counts),
           format("    ~w~t~56| frames ~d  limits ~d  formats ~d  \c
                   index ~d  actions ~d~n", [Line, Fr, Lim, Fmt, Idx, Ac])).
counts_(Label, _) :-
    format("  ~w: not measured~n", [Label]).

% ----------------------------------------------------------------------
% A child: the code of Root.

child(Root, CellFile) :-
    working_directory(_, Root),
    nb_setval(bench_cell, CellFile),
    use_module(prolog/paths),
    use_module(prolog/repl/dialogue),
    use_module(prolog/repl/session),
    (   exists_file('prolog/composition_root.pl')
    ->  use_module(prolog/composition_root)
    ;   use_module(prolog/repl/cell)
    ),
    prompt(_, ''),
    child_open_(Lines, Se1, Handles),
    reply_(ready),
    child_loop_(Lines, Se1),
    cell_close(Handles).

reply_(Term) :-
    format("RESULT ~q~n", [Term]),
    flush_output.

child_loop_(Lines, Se1) :-
    read_term(user_input, Request, []),
    (   Request == pass
    ->  timed_run_(Lines, Ms, Se1, _),
        reply_(Ms),
        child_loop_(Lines, Se1)
    ;   Request == counts
    ->  counted_run_(Lines, Se1, Counts),
        reply_(Counts),
        child_loop_(Lines, Se1)
    ;   true                                % quit, end_of_file
    ).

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
% after the clock started stops it: a MOVETO (`<move command>`), a
% MOVEL (`<straight line, N waypoints>`: the straight depart or approach
% of the cell's motion defaults, which comes before the MOVETO of the
% rest of the motion) or a gripper command (dialogue.pl,
% request_label_/2).
:- public stream_write/2, stream_close/1.
stream_write(_, String) :-
    (   nb_getval(bench_t1, none),
        ( sub_string(String, _, _, _, "<move command> ")
        ; sub_string(String, _, _, _, "<straight line, ")
        ; sub_string(String, _, _, _, " gripper ")
        ),
        sub_string(String, 0, _, _, "      - <")
    ->  get_time(T),
        nb_setval(bench_t1, T)
    ;   true
    ).
stream_close(_).

child_open_(Lines, Se1, Handles) :-
    nb_setval(bench_t1, done),
    open_prolog_stream(user, write, Out, []),
    set_stream(Out, buffer(line)),
    open_string("", In),
    dialogue_open([in(In), out(Out), mode(batch)], D),
    nb_getval(bench_cell, CellFile),
    cell_open(D, [time_scale(0), cell(CellFile), vision(none)], Sv, S0,
              Handles),
    session_new(D, Sv, [state(S0)], Se0),
    nb_setval(bench_t1, done),
    script_lines(Lines),
    lines_(Lines, Se0, Se1).                % the first run is not timed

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
            Ms = [Line-Ms0]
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

median_(Xs, M) :-
    msort(Xs, Sorted),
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

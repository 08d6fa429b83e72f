/*  make bench-startup (issue 16): how long the two commands take to start
    and do one small job, run from the checkout's sources and from the
    saved states of packaging/install.mk (build/state/), beside bare
    swipl (the floor: starting SWI-Prolog and halting).

        tskmstr --templates    one sentence on standard input
        visys features IMAGE   a 512x128 frame with two parts

    Each is run Runs times as a process of its own (wall clock, from
    process_create/3 to process_wait/2); the best and the median are
    printed, the state's beside the target.
*/
:- use_module(library(process)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module('../../vision/vision').

:- initialization(main, main).

runs(15).
target_s(0.100).

main(_) :-
    tmp_file(startup, Dir),
    make_directory(Dir),
    directory_file_path(Dir, 'frame.pgm', Image),
    vision_render(512, 128, [circle(100, 64, 30), rect(300, 60, 80, 30, 20)],
                  Image),
    runs(N),
    format("Start-up, wall clock, best and median of ~d runs \c
            (one sentence / one image)~n", [N]),
    Sentence = "move the disk up 10 inches.\n",
    row_("swipl -g halt (the floor)", path(swipl), ['-g', halt], "", ""),
    row_("tskmstr --templates, source", path(swipl),
         ['prolog/tskmstr.pl', '--templates'], Sentence, ""),
    row_("tskmstr --templates, saved state", 'build/state/tskmstr',
         ['--templates'], Sentence, target),
    row_("visys features, source", path(swipl),
         ['vision/visys.pl', features, Image], "", ""),
    row_("visys features, saved state", 'build/state/visys',
         [features, Image], "", target),
    delete_directory_and_contents(Dir).

row_(Label, Exe, Args, Input, Target) :-
    runs(N),
    numlist(1, N, Is),
    maplist(run_once_(Exe, Args, Input), Is, Ts),
    min_list(Ts, Best),
    msort(Ts, Sorted),
    M is (N + 1) // 2,
    nth1(M, Sorted, Median),
    (   Target == target
    ->  target_s(T),
        format(string(Note), "target < ~3f s", [T])
    ;   Note = ""
    ),
    format("  ~w~t~42|~3f s  ~3f s   ~s~n", [Label, Best, Median, Note]).

run_once_(Exe, Args, Input, _, T) :-
    get_time(T0),
    process_create(Exe, Args,
                   [stdin(pipe(In)), stdout(null), stderr(null),
                    process(Pid)]),
    format(In, "~s", [Input]),
    close(In),
    process_wait(Pid, Status),
    get_time(T1),
    (   Status == exit(0)
    ->  T is T1 - T0
    ;   throw(error(tskmstr(bench_command_failed(Exe, Args, Status)), _))
    ).

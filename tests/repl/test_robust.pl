/*  The launcher under the faults of issue 17, as processes on the
    simulated cell: a NUL line sends nothing, the batch exit status,
    --tasks and --recover, the journal of two concurrent sessions (one
    killed), a journal on a full disk, the camera-frame folders at
    SIGTERM and after a kill, and README's demo lines, twice.
*/
% (first: the modules it loads compile before library(yall) is here)
:- use_module('../fixtures/repl_fixture').
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(filesex)).
:- use_module('../../prolog/tasks/journal').
:- use_module('../../prolog/repl/lifetime').
:- use_module('../tmpfs').

% run(+Args, +Input, -Out, -Status): the launcher with Args, Input on
% its standard input, its output and error streams together.
run(Args, Input, Out, Status) :-
    launcher_run(Args, Input, Out, Status).

run(Args, Input, Env, Out, Status) :-
    launcher_run(Args, Input, Env, Out, Status).

batch_file(Text, F) :-
    tmp_file(script, F),
    setup_call_cleanup(open(F, write, S), write(S, Text), close(S)).


% The controller lines (the robot link's device lines: MOVETO, OPEN,
% CLOSE ...) in order.
controller_lines(Out, Lines) :-
    split_string(Out, "\n", "", All),
    findall(L, ( member(A, All),
                 string_concat("      - <", R, A),
                 once(sub_string(R, B, _, _, "> ")),
                 B2 is B + 2,
                 sub_string(R, B2, _, 0, L),
                 split_string(L, " ", "", [K|_]),
                 memberchk(K, ["MOVETO", "OPEN", "CLOSE", "MANIP"]) ),
            Lines).

rm(D) :- catch(delete_directory_and_contents(D), _, true).

fresh_dir(D) :- tmp_file(robust, D), make_directory(D).

% Text of the entry files of journal folder D.
journal_text(D, Text) :-
    format(atom(P), '~w/*.jnl', [D]),
    expand_file_name(P, Fs),
    maplist([F, T]>>read_file_to_string(F, T, []), Fs, Ts),
    atomics_to_string(Ts, Text).

wait_for(Goal, N) :-
    (   call(Goal)
    ->  true
    ;   N > 0,
        sleep(0.1),
        N1 is N - 1,
        wait_for(Goal, N1)
    ).

journal_has(D, Sub) :-
    journal_text(D, T),
    sub_string(T, _, _, _, Sub).

journal_is(D, Text) :-
    journal_text(D, T),
    T == Text.

% A launcher on a pipe (its output to File), for the tests that kill it.
start(Args, Out, In, Pid) :-
    start_env(Args, [], Out, In, Pid).

file_has(F, Sub) :-
    exists_file(F),
    read_file_to_string(F, T, []),
    sub_string(T, _, _, _, Sub).

dir_has_lock(D) :-
    exists_directory(D),
    directory_files(D, Fs),
    member(F, Fs),
    file_name_extension(_, lock, F),
    !.

lift_teach("lift the plate.\ny\nn\nopen the gripper.\nend\nn\n").

:- begin_tests(repl_robust).

% Issue 17: `open the gripper` NUL ` 10 units.` sent OPEN 100.
test(nul_line_sends_nothing) :-
    batch_file("open the gripper\u0000 10 units.\n", F),
    run(['--vision', none, '--journal', none, '--batch', F], "", Out, St),
    delete_file(F),
    controller_lines(Out, Lines),
    assertion(\+ (member(L, Lines), sub_string(L, 0, _, _, "OPEN"))),
    assertion(has(Out, "a control character \\x00 at column 16")),
    assertion(has(Out, "units.\"\nFailed\n")),    % an error like any other
    assertion(St == exit(1)).

% doc/repl.md: every error ends with Failed, a keyword's too.
test(keyword_error_ends_with_failed) :-
    batch_file("consult /nonexistent-tskmstr.pl\n", F),
    run(['--vision', none, '--journal', none, '--batch', F], "", Out, St),
    delete_file(F),
    assertion(has(Out, "does not exist\nFailed\n")),
    assertion(St == exit(1)).

test(batch_exit_status_one_after_a_failed_command) :-
    batch_file("find the plate.\nmove the gripper to the wibble.\n\c
                find the plate.\n", F),
    run(['--vision', none, '--journal', none, '--batch', F], "", Out, St),
    delete_file(F),
    assertion(has(Out, "Unknown word 'wibble'")),
    assertion(St == exit(1)).

test(batch_exit_status_zero_when_all_succeed) :-
    batch_file("find the plate.\n", F),
    run(['--vision', none, '--journal', none, '--batch', F], "", _, St),
    delete_file(F),
    assertion(St == exit(0)).

% --tasks: a missing file and a refused file are both fatal (status 2),
% before the cell starts.
test(tasks_missing_file_is_fatal) :-
    run(['--vision', none, '--journal', none, '--tasks',
         '/nonexistent/tasks.pl'], "", Out, St),
    assertion(St == exit(2)),
    assertion(has(Out, "--tasks /nonexistent/tasks.pl")),
    assertion(\+ has(Out, "starting the simulated cell")).

test(tasks_refused_file_is_fatal) :-
    batch_file(":- shell('echo hi').\n", F),
    run(['--vision', none, '--journal', none, '--tasks', F], "", Out, St),
    delete_file(F),
    assertion(St == exit(2)),
    assertion(has(Out, ":1: task file refused, nothing loaded: a directive")),
    assertion(\+ has(Out, "starting the simulated cell")).

test(recover_ask_needs_a_terminal) :-
    run(['--vision', none, '--recover', ask], "", Out, St),
    assertion(St == exit(2)),
    assertion(has(Out, "--recover ask needs a terminal")).

% Issue 17's first defect: after a teach run, the next --batch run took
% the script's lines as answers to the recovery question.  Now the
% journal is left untouched, said in one line, and the script runs.
test(batch_leaves_the_journal_untouched_and_runs_the_script,
     [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    lift_teach(Teach),
    batch_file(Teach, F1),
    run(['--vision', none, '--journal', D, '--batch', F1], "", _, _),
    delete_file(F1),
    journal_text(D, Before),
    assertion(has(Before, "com(v(lift")),
    batch_file("open the gripper 30 units.\nlist\n", F2),
    run(['--vision', none, '--journal', D, '--batch', F2], "", Out, St),
    delete_file(F2),
    assertion(St == exit(0)),
    controller_lines(Out, Lines),
    assertion(memberchk("OPEN 30", Lines)),
    assertion(count(Out, "left untouched", 1)),
    assertion(has(Out, "No tasks have been taught.")),
    journal_text(D, After),
    assertion(After == Before).

% Two sessions at once, each with its own journal in one folder.  A is
% killed after teaching `lift`; B teaches `check` and saves: B's save
% clears B's entries only.  The next session is offered A's task, not
% B's.
test(two_sessions_one_killed_the_other_saves,
     [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    tmp_file(outa, OA), tmp_file(outb, OB), tmp_file(saved, Saved),
    start(['--vision', none, '--journal', D], OA, InA, PidA),
    start(['--vision', none, '--journal', D], OB, InB, PidB),
    lift_teach(Teach),
    format(InA, "~s", [Teach]), flush_output(InA),
    assertion(wait_for(journal_has(D, "com(v(lift"), 300)),
    process_kill(PidA, kill),
    process_wait(PidA, _),
    catch(close(InA), _, true),
    lifetime_frames_of(PidA, FA),
    forall(member(X, FA), rm(X)),
    journal_text(D, AfterKill),
    format(InB, "check the plate.~ny~nn~nfind the plate.~nend~nn~n", []),
    flush_output(InB),
    assertion(wait_for(journal_has(D, "com(v(check"), 300)),
    format(InB, "save ~w~n", [Saved]), flush_output(InB),
    assertion(wait_for(file_has(OB, "saved 1 task clause(s)"), 300)),
    % (the note is said before the session clears its journal entries)
    assertion(wait_for(journal_is(D, AfterKill), 300)),
    journal_text(D, AfterSave),
    assertion(AfterSave == AfterKill),
    assertion(\+ has(AfterSave, "com(v(check")),
    batch_file("list\n", F),
    run(['--vision', none, '--journal', D, '--recover', yes, '--batch', F],
        "", Out, _),
    delete_file(F),
    assertion(has(Out, "1 task clause(s) were taught in 1 session(s) no \c
                        longer running")),
    assertion(has(Out, "com(v(lift, [])")),
    assertion(\+ has(Out, "com(v(check, [])")),
    format(InB, "exit~n", []), close(InB),
    process_wait(PidB, _),
    read_file_to_string(Saved, SavedText, []),
    assertion(has(SavedText, "com(v(check")),
    maplist([X]>>catch(delete_file(X), _, true), [OA, OB, Saved]).

% The journal on a full disk (a real tmpfs when it can be mounted, else
% the journal4pl.c hook): the disk fills once the session runs; the
% session goes on, says the task is taught but not journaled, and has
% it (list, save).
test(journal_write_failure_keeps_the_session,
     [setup(journal_mount(M, D, Env)), cleanup(unmount_(M))]) :-
    tmp_file(out, O), tmp_file(saved, Saved),
    start_env(['--vision', none, '--journal', D], Env, O, In, Pid),
    assertion(wait_for(file_has(O, "arm at the controller's joints"), 600)),
    % The journal is opened after the cell is up: fill the disk only
    % once the session's lock is there (under load it came later).
    assertion(wait_for(dir_has_lock(D), 600)),
    tmpfs_fill(M),
    lift_teach(Teach),
    format(In, "~slist~nsave ~w~nexit~n", [Teach, Saved]),
    close(In),
    process_wait(Pid, _),
    read_file_to_string(O, Out, []),
    assertion(has(Out, "task lift taught")),
    assertion(has(Out, "NOT journaled")),
    assertion(has(Out, "save FILE")),
    assertion(has(Out, "com(v(lift, [])")),
    assertion(has(Out, "Shutting down")),
    delete_file(O),
    catch(delete_file(Saved), _, true).

% The single-file journal of older versions is pointed out, not lost.
test(old_journal_file_pointed_out, [setup(fresh_dir(H)), cleanup(rm(H))]) :-
    format(atom(Old), '~w/.tskmstr_journal.pl', [H]),
    setup_call_cleanup(open(Old, write, S),
                       format(S, "com(v(lift, []), nil, f(plate, []), \c
                                  nil).~n", []),
                       close(S)),
    run(['--vision', none], "exit\n", ['HOME'=H], Out, _),
    assertion(has(Out, "the journal of an older version")),
    assertion(has(Out, "`consult ")).

% A journal folder that cannot be made: the session runs without one.
test(journal_that_cannot_be_opened_is_not_fatal) :-
    batch_file("find the plate.\n", F),
    run(['--vision', none, '--journal', '/proc/tskmstr-journal',
         '--batch', F], "", Out, St),
    delete_file(F),
    assertion(has(Out, "no journal (/proc/tskmstr-journal)")),
    assertion(has(Out, "The plate is at :")),
    assertion(St == exit(0)).

% SIGTERM: the frame folder and the journal lock are removed.
test(sigterm_removes_the_frame_folder_and_the_lock,
     [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    tmp_file(out, O),
    start(['--journal', D], O, In, Pid),
    assertion(wait_for(file_has(O, "arm at the controller's joints"), 600)),
    % The journal takes its lock as the session starts, which may be just
    % after the note.
    assertion(wait_for(dir_has_lock(D), 600)),
    lifetime_frames_of(Pid, Dirs),
    assertion(Dirs = [_]),
    format(atom(LP), '~w/*.lock', [D]),
    expand_file_name(LP, Locks),
    assertion(Locks = [_]),
    process_kill(Pid, term),
    process_wait(Pid, St),
    catch(close(In), _, true),
    assertion(St == exit(143)),
    lifetime_frames_of(Pid, Left),
    assertion(Left == []),
    expand_file_name(LP, Locks2),
    assertion(Locks2 == []),
    delete_file(O).

% The folder of a process that no longer runs is swept at the start.
test(dead_process_frame_folders_swept_at_start) :-
    tmp_file(probe, P),
    file_directory_name(P, Tmp),
    format(atom(Dead), '~w/swipl_tskmstr_frames_4194000_0', [Tmp]),
    make_directory_path(Dead),
    run(['--vision', none, '--journal', none], "exit\n", _, _),
    assertion(\+ exists_directory(Dead)).

% README's `make run ARGS="--batch ..."` lines, in README's order, twice,
% with the default journal (a fresh HOME): every run sends the same
% controller lines as the same script's first run, and the teach run's
% lines are those of figures 5.11-5.15.
test(readme_make_run_lines_twice, [setup(fresh_dir(H)), cleanup(rm(H))]) :-
    readme_batch_args(ArgsList),
    assertion(ArgsList = [_, _|_]),
    maplist(run_readme_(H), ArgsList, First),
    maplist(run_readme_(H), ArgsList, Second),
    assertion(First == Second),
    nth1(2, First, TeachLines),
    maplist([L, K]>>split_string(L, " ", "", [K|_]), TeachLines, Kinds),
    exclude(==("MANIP"), Kinds, Kinds1),
    assertion(Kinds1 == ["OPEN", "MOVETO", "CLOSE", "MOVETO", "OPEN",
                         "MOVETO",
                         "OPEN", "MOVETO", "CLOSE", "MOVETO", "OPEN"]),
    nth1(1, First, ExecLines),
    assertion(memberchk("OPEN 10", ExecLines)).

% README's sample session was made by a real run: its lines appear in
% the run of its commands in the same order (system messages may be
% left out), and its controller lines are exactly the run's, twice.
test(readme_sample_session_is_a_real_run) :-
    readme_sample(Sample),
    include([L]>>string_concat("> ", _, L), Sample, Prompts),
    assertion(Prompts = [_|_]),
    findall(C, ( member(P, Prompts), string_concat("> ", C, P) ), Cmds),
    atomic_list_concat(Cmds, '\n', Script0),
    atom_concat(Script0, '\n', Script),
    batch_file(Script, F),
    run(['--journal', none, '--batch', F], "", Out1, St1),
    run(['--journal', none, '--batch', F], "", Out2, _),
    delete_file(F),
    assertion(St1 == exit(0)),
    split_string(Out1, "\n", "", RunLines),
    assertion(subsequence_(Sample, RunLines)),
    atomic_list_concat(Sample, '\n', SampleText),
    controller_lines(SampleText, SC),
    controller_lines(Out1, C1),
    controller_lines(Out2, C2),
    assertion(SC == C1),
    assertion(C1 == C2).

:- end_tests(repl_robust).

run_readme_(Home, Args, Lines) :-
    run(Args, "", ['HOME'=Home], Out, St),
    assertion(St == exit(0)),
    assertion(\+ has(Out, "recover them?")),
    controller_lines(Out, Lines).

% The ARGS of README's `make run ARGS="--batch ..."` lines, in order.
readme_batch_args(ArgsList) :-
    read_file_to_string('README.md', Text, []),
    split_string(Text, "\n", "", Lines),
    findall(Args,
            ( member(L, Lines),
              sub_string(L, B, _, _, "make run ARGS=\"--batch "),
              B0 is B + 15,
              sub_string(L, B0, _, 0, R),
              once(sub_string(R, E, _, _, "\"")),
              sub_string(R, 0, E, _, ArgText),
              split_string(ArgText, " ", " ", Parts),
              maplist([S, A]>>atom_string(A, S), Parts, Args) ),
            ArgsList0),
    ArgsList = ArgsList0.

% The lines of README's sample session (the indented block after "A
% short session"), without their indentation.
readme_sample(Sample) :-
    read_file_to_string('README.md', Text, []),
    once(sub_string(Text, B, _, _, "A short session")),
    sub_string(Text, B, _, 0, From),
    split_string(From, "\n", "", Lines),
    block_start_(Lines, Rest),
    block_(Rest, Sample).

block_start_([L|Ls], Rest) :-
    (   sub_string(L, 0, _, _, "    > ")
    ->  Rest = [L|Ls]
    ;   block_start_(Ls, Rest)
    ).

block_([L|Ls], [S|Ss]) :-
    string_concat("    ", S, L),
    !,
    block_(Ls, Ss).
block_(_, []).

subsequence_([], _) :- !.
subsequence_([S|Ss], [R|Rs]) :-
    (   S == R
    ->  subsequence_(Ss, Rs)
    ;   subsequence_([S|Ss], Rs)
    ).

% A journal folder on a small tmpfs (M the mount point), or, without
% mount, on a normal folder with the hook making every write fail.
journal_mount(M, D, Env) :-
    (   tmpfs_mount('64k', M)
    ->  Env = []
    ;   tmp_file(tfs, M),
        make_directory(M),
        Env = ['TSKMSTR_JOURNAL_FAIL_AFTER'='0']
    ),
    format(atom(D), '~w/journal', [M]).

start_env(Args, Env, Out, In, Pid) :-
    (   Env == []
    ->  EnvOpt = []
    ;   environ_(Env, E),
        EnvOpt = [environment(E)]
    ),
    append([[stdin(pipe(In)), process(Pid)], EnvOpt], Opts),
    format(atom(Cmd), 'exec swipl prolog/tskmstr.pl "$@" >~w 2>/dev/null',
           [Out]),
    process_create(path(sh), ['-c', Cmd, sh|Args], Opts).

unmount_(M) :-
    tmpfs_unmount(M).

/*  The launcher, prolog/tskmstr.pl, as a process: --help, --templates,
    bad arguments, and an interrupt (SIGINT) that stops what the REPL
    is doing, not the REPL.
*/
% (first: the modules it loads compile before library(yall) is here)
:- use_module('../fixtures/repl_fixture').
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).
:- use_module(library(filesex)).


run(Args, Input, Out, Status) :-
    launcher_run(Args, Input, Out, Status).

:- begin_tests(repl_launcher).

test(help_lists_every_option, [Status == exit(0)]) :-
    run(['--help'], "", Out, Status),
    forall(member(O, ["--batch", "--cell", "--robot", "--vision", "--tasks",
                      "--templates", "--journal", "--help"]),
           assertion(has(Out, O))).

% The cell's nouns are words (plate); output reads back as Prolog terms;
% an error names its line and the exit status says a line failed.
test(templates_tool, [Status == exit(1)]) :-
    run(['--templates'], "move the disk up 10 inches.\nfoo bar.\nfind the plate.\n",
        Out, Status),
    assertion(has(Out, "com(v(move,[up]),f(disk,[]),f(inches,[adj2(10)]),nil).\n")),
    assertion(has(Out, "Line 2: Unknown word 'foo'")),
    assertion(has(Out, "com(v(find,[]),nil,f(plate,[]),nil).\n")).

test(templates_tool_all_lines_good, [Status == exit(0)]) :-
    run(['--templates'], "find the plate.\n", Out, Status),
    assertion(has(Out, "com(v(find,[]),nil,f(plate,[]),nil).\n")).

% Under LANG=C the find report still shows the degree sign, as UTF-8
% bytes (C2 B0), not an escape.
test(degree_sign_is_utf8_whatever_the_locale) :-
    tmp_file(journal, J),
    process_create(path(swipl),
                   ['prolog/tskmstr.pl', '--vision', none, '--journal', J],
                   [stdin(pipe(In)), stdout(pipe(O)), stderr(null),
                    environment(['LANG'='C', 'LC_ALL'='C']),
                    process(Pid)]),
    set_stream(O, encoding(octet)),
    format(In, "find the plate.~nexit~n", []),
    close(In),
    read_string(O, _, Bytes),
    close(O),
    process_wait(Pid, _),
    catch(delete_directory_and_contents(J), _, true),
    assertion(sub_string(Bytes, _, _, _, "Roll = 0.00\xC2\\xB0\")),
    assertion(\+ sub_string(Bytes, _, _, _, "\\u00B0")).

test(unexpected_argument, [Status == exit(2)]) :-
    run([stray], "", Out, Status),
    assertion(has(Out, "unexpected arguments")).

test(interrupt_while_waiting_keeps_the_session) :-
    interrupted_session(['--vision', none], process, "find the plate.",
                        Rest),
    assertion(has(Rest, "The plate is at :")).

% A Ctrl-C at the terminal goes to the terminal's foreground process
% group.  The launcher is put in a group of its own, as a shell would,
% and the whole group gets SIGINT: the simulated controller and its
% vision station (in a session of their own) must still answer, so
% the disk is found by vision and the gripper moves to it.
test(interrupt_to_the_process_group_leaves_the_cell_running) :-
    interrupted_session([], group,
                        "move the gripper to the grasp_point on the disk.",
                        Rest),
    assertion(has(Rest, "disk added to the world model")),
    assertion(has(Rest, "<move command> MOVETO")),
    assertion(has(Rest, "\nOk\n")).

% interrupted_session(+Args, +Target, +Command, -Rest): start the
% launcher (in a process group of its own), wait for its prompt, send
% SIGINT to the launcher (process) or to its whole group (group), check
% that it says Interrupted, then type Command and the end of input; Rest
% is the output after the interrupt.  The launcher must end with 0.
interrupted_session(Args, Target, Command, Rest) :-
    tmp_file(journal, J),
    append(['prolog/tskmstr.pl', '--journal', J], Args, All),
    process_create(path(swipl), All,
                   [stdin(pipe(In)), stdout(pipe(O)), process(Pid),
                    detached(true)]),
    read_line_to_string(O, L1),
    assertion(has(L1, "starting the simulated cell")),
    wait_prompt_(O),
    (   Target == group
    ->  format(atom(Group), '-~w', [Pid]),
        process_create(path(kill), ['-INT', '--', Group], [process(K)]),
        process_wait(K, exit(0))
    ;   process_kill(Pid, int)
    ),
    read_line_to_string(O, L2),
    assertion(has(L2, "Interrupted")),
    format(In, "~s~n", [Command]),
    close(In),
    read_string(O, _, Rest),
    close(O),
    process_wait(Pid, Status),
    catch(delete_directory_and_contents(J), _, true),
    assertion(Status == exit(0)).

% The acceptance scripts as the issues ask for them: the launcher with
% --batch, as a process, on the simulated cell.  The device lines
% ("      - <label> LINE") are the lines the controller was sent.
batch(Script, Extra, Out) :-
    tmp_file(journal, J),
    append(['--batch', Script, '--journal', J], Extra, Args),
    run(Args, "", Out, Status),
    catch(delete_directory_and_contents(J), _, true),
    assertion(Status == exit(0)).

device_lines(Out, Lines) :-
    split_string(Out, "\n", "", All),
    findall(L, ( member(A, All),
                 string_concat("      - <", R, A),
                 once(sub_string(R, B, _, _, "> ")),
                 B2 is B + 2,
                 sub_string(R, B2, _, 0, L) ),
            Lines).

test(batch_executable_dialogue_of_figures_5_2_to_5_10) :-
    batch('tests/dialogues/executable.txt', [], Out),
    assertion(\+ has(Out, "Failed")),
    assertion(\+ has(Out, "Error")),
    count(Out, "consulting Vision System", V),
    assertion(V == 1),
    assertion(has(Out, "disk added to the world model")),
    assertion(has(Out, "The disk is at :\nX = 17.00in Y = 0.00in Z = 0.00in")),
    device_lines(Out, Lines),
    assertion(memberchk("OPEN 10", Lines)),
    assertion(memberchk("CLOSE 20", Lines)).

% Issue 9's first test: figures 5.11-5.15 with --batch; the executed
% insert and the insert for bolt2/hole2 send these controller commands
% (nothing is sent while teaching).  Then save, a new process that
% consults the file at start (--tasks): the same commands as before.
test(batch_teach_dialogue_then_save_restart_consult,
     [setup(tmp_file(tasks, F)), cleanup(catch(delete_file(F), _, true))]) :-
    batch('tests/dialogues/teach.txt', [], Out),
    assertion(\+ has(Out, "Error")),
    assertion(has(Out, "----- Teach Interface 1 -----")),
    count(Out, "\nOk\n", Oks),
    assertion(Oks == 3),
    device_lines(Out, Lines),
    maplist([L, K]>>split_string(L, " ", "", [K|_]), Lines, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO", "CLOSE", "MOVETO", "OPEN",
                        "MOVETO",
                        "OPEN", "MOVETO", "CLOSE", "MOVETO", "OPEN"]),
    length(First, 5),
    append(First, _, Lines),
    read_file_to_string('tests/dialogues/teach.txt', Script, []),
    once(sub_string(Script, B, _, _, "% Execute?")),
    sub_string(Script, 0, B, _, Teach),
    tmp_file(script, S1),
    setup_call_cleanup(open(S1, write, O1),
                       format(O1, "~sn~nsave ~w~n", [Teach, F]),
                       close(O1)),
    batch(S1, [], Out1),
    delete_file(S1),
    device_lines(Out1, []),
    assertion(has(Out1, "saved 2 task clause(s)")),
    tmp_file(script, S2),
    setup_call_cleanup(open(S2, write, O2),
                       format(O2, "insert the shaft of bolt1 into hole1 on \c
                                   the plate.~n", []),
                       close(O2)),
    batch(S2, ['--tasks', F], Out2),
    delete_file(S2),
    assertion(has(Out2, "consulted")),
    device_lines(Out2, Lines2),
    assertion(Lines2 == First).

% The session is waiting once the arm is in step (the last start-up line).
wait_prompt_(O) :-
    read_line_to_string(O, L),
    (   ( L == end_of_file ; has(L, "arm at the controller's joints") )
    ->  sleep(0.3)
    ;   wait_prompt_(O)
    ).

:- end_tests(repl_launcher).

/*  The launcher, prolog/tskmstr.pl, as a process: --help, --templates,
    bad arguments, and an interrupt (SIGINT) that stops what the REPL
    is doing, not the REPL.
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).

run(Args, Input, Out, Status) :-
    process_create(path(swipl), ['prolog/tskmstr.pl'|Args],
                   [stdin(pipe(In)), stdout(pipe(O)), stderr(pipe(E)),
                    process(Pid)]),
    format(In, "~s", [Input]),
    close(In),
    read_string(O, _, Out0),
    read_string(E, _, Err),
    close(O), close(E),
    process_wait(Pid, Status),
    string_concat(Out0, Err, Out).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

:- begin_tests(repl_launcher).

test(help_lists_every_option, [Status == exit(0)]) :-
    run(['--help'], "", Out, Status),
    forall(member(O, ["--batch", "--cell", "--robot", "--vision", "--tasks",
                      "--templates", "--journal", "--help"]),
           assertion(has(Out, O))).

test(templates_tool, [Status == exit(0)]) :-
    run(['--templates'], "move the disk up 10 inches.\nfoo bar.\nfind the plate.\n",
        Out, Status),
    assertion(has(Out, "com(v(move,[up]),f(disk,[]),f(inches,[adj2(10)]),nil)")),
    assertion(has(Out, "Unknown word 'foo'")),
    assertion(has(Out, "com(v(find,[]),nil,f(plate,[]),nil)")).

test(unexpected_argument, [Status == exit(2)]) :-
    run([stray], "", Out, Status),
    assertion(has(Out, "unexpected arguments")).

test(interrupt_while_waiting_keeps_the_session) :-
    tmp_file(journal, J),
    process_create(path(swipl),
                   ['prolog/tskmstr.pl', '--vision', none, '--journal', J],
                   [stdin(pipe(In)), stdout(pipe(O)), process(Pid)]),
    read_line_to_string(O, L1),
    assertion(has(L1, "starting the simulated cell")),
    wait_prompt_(O),
    process_kill(Pid, int),
    read_line_to_string(O, L2),
    assertion(has(L2, "Interrupted")),
    format(In, "find the plate.~n", []),
    close(In),
    read_string(O, _, Rest),
    close(O),
    process_wait(Pid, Status),
    catch(delete_file(J), _, true),
    assertion(Status == exit(0)),
    assertion(has(Rest, "The plate is at :")).

% A Ctrl-C at the terminal goes to the terminal's foreground process
% group.  The launcher is put in a group of its own, as a shell would,
% and the whole group gets SIGINT: the simulated controller and its
% vision station (in a session of their own) must still answer, so
% the disk is found by vision and the gripper moves to it.
test(interrupt_to_the_process_group_leaves_the_cell_running) :-
    tmp_file(journal, J),
    process_create(path(swipl), ['prolog/tskmstr.pl', '--journal', J],
                   [stdin(pipe(In)), stdout(pipe(O)), process(Pid),
                    detached(true)]),
    wait_prompt_(O),
    format(atom(Group), '-~w', [Pid]),
    process_create(path(kill), ['-INT', '--', Group], [process(K)]),
    process_wait(K, exit(0)),
    read_line_to_string(O, L2),
    assertion(has(L2, "Interrupted")),
    format(In, "move the gripper to the grasp_point on the disk.~n", []),
    close(In),
    read_string(O, _, Rest),
    close(O),
    process_wait(Pid, Status),
    catch(delete_file(J), _, true),
    assertion(Status == exit(0)),
    assertion(has(Rest, "disk added to the world model")),
    assertion(has(Rest, "<move command> MOVETO")),
    assertion(has(Rest, "\nOk\n")).

% The session is waiting once the arm is in step (the last start-up line).
wait_prompt_(O) :-
    read_line_to_string(O, L),
    (   ( L == end_of_file ; has(L, "arm at the controller's joints") )
    ->  sleep(0.3)
    ;   wait_prompt_(O)
    ).

:- end_tests(repl_launcher).

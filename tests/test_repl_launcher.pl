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

% The session is waiting once the arm is in step (the last start-up line).
wait_prompt_(O) :-
    read_line_to_string(O, L),
    (   ( L == end_of_file ; has(L, "arm at the controller's joints") )
    ->  sleep(0.3)
    ;   wait_prompt_(O)
    ).

:- end_tests(repl_launcher).

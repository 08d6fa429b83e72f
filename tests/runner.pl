/*  Run the plunit tests of one file and print one summary line:

        TSKMSTR-SUMMARY passed=P failed=F skipped=S

    used by tests/run_all, which runs every test file in its own process
    and adds the lines up.  A file that does not load counts as one
    failure, so a broken test file can never pass unnoticed.
*/

:- use_module(library(plunit)).
:- use_module(library(main)).

:- initialization(main, main).

:- dynamic summary_/1.

:- multifile user:message_hook/3.
user:message_hook(plunit(Summary), silent, _) :-
    is_dict(Summary),
    retractall(summary_(_)),
    assertz(summary_(Summary)),
    fail.
% plunit 9.0 counts neither a unit whose setup raises or fails (its tests
% never run) nor a test whose own setup fails: count each as a failure.
user:message_hook(Message, error, _) :-
    setup_failure_message_(Message),
    nb_getval(tskmstr_setup_failures, N0),
    N is N0 + 1,
    nb_setval(tskmstr_setup_failures, N),
    fail.

setup_failure_message_(plunit(error(_Where, _Context, _Exception))).
setup_failure_message_(error(goal_failed(_Setup), _)).

main([File]) :-
    !,
    set_test_options([silent(false)]),
    (   catch(load_test_file_(File), E, (print_message(error, E), fail))
    ->  run_tests_(Passed, Failed, Skipped)
    ;   format(user_error, "Could not load ~w~n", [File]),
        Passed = 0, Failed = 1, Skipped = 0
    ),
    format("TSKMSTR-SUMMARY passed=~d failed=~d skipped=~d~n",
           [Passed, Failed, Skipped]),
    (   Failed =:= 0
    ->  halt(0)
    ;   halt(1)
    ).
main(_) :-
    format(user_error, "usage: swipl tests/runner.pl -- TESTFILE~n", []),
    halt(2).

% Loading warnings and errors are failures: a test file that half-loads
% would otherwise run fewer tests and still pass.
load_test_file_(File) :-
    setup_call_cleanup(
        asserta((user:message_hook(_, Kind, _) :-
                    memberchk(Kind, [error, warning]),
                    nb_setval(tskmstr_load_problem, true),
                    fail), Ref),
        ( nb_setval(tskmstr_load_problem, false),
          load_files(File, [if(true)])
        ),
        erase(Ref)),
    nb_getval(tskmstr_load_problem, false).

run_tests_(Passed, Failed, Skipped) :-
    retractall(summary_(_)),
    nb_setval(tskmstr_setup_failures, 0),
    ignore(catch(run_tests, E, (print_message(error, E)))),
    nb_getval(tskmstr_setup_failures, SetupFailed),
    (   summary_(S)
    ->  Passed = S.passed,
        Failed is S.failed + S.failed_assertions + S.sto + SetupFailed,
        Skipped = S.blocked
    ;   Passed = 0, Failed is max(1, SetupFailed), Skipped = 0
    ).

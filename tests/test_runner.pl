/*  The test runner itself: what `make test` counts must be what ran.
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).

:- begin_tests(runner).

runner_output_(Fixture, Summary, Status) :-
    process_create(path(swipl), ['tests/runner.pl', '--', Fixture],
                   [stdout(pipe(Out)), stderr(null), process(Pid)]),
    read_string(Out, _, Text),
    close(Out),
    process_wait(Pid, exit(Status)),
    split_string(Text, "\n", "", Lines),
    include(string_concat("TSKMSTR-SUMMARY", _), Lines, [Summary|_]).

test(counts_passed_failed_skipped,
     [Summary, Status] == ["TSKMSTR-SUMMARY passed=2 failed=1 skipped=1", 1]) :-
    runner_output_('tests/fixtures/runner_sample.pl', Summary, Status).

test(unloadable_file_is_a_failure,
     [Summary, Status] == ["TSKMSTR-SUMMARY passed=0 failed=1 skipped=0", 1]) :-
    runner_output_('tests/fixtures/runner_broken.pl', Summary, Status).

test(failing_setups_are_failures,
     [Summary, Status] == ["TSKMSTR-SUMMARY passed=1 failed=2 skipped=0", 1]) :-
    runner_output_('tests/fixtures/runner_setup.pl', Summary, Status).

:- end_tests(runner).

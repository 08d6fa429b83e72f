/*  The operator corpus (issue 13): every line the parser reads is judged
    (tests/dialogues/operator_corpus_judged.pl) on its present result, so
    a change to the grammar, the normalisation or the slot-filler that
    changes what an operator's sentence means is seen and judged again.
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(aggregate)).
:- use_module('../dialogues/operator_corpus_judged').
:- use_module('../dialogues/operator_corpus_outcomes', []).
:- use_module('../dialogues/operator_corpus2_outcomes', []).
:- use_module('../dialogues/operator_corpus3_outcomes', []).
:- use_module('../dialogues/corpus_session', [corpus_units/2,
                                              unit_printed/2]).
:- use_module('../dialogues/run_session', [close_shared_cells/0]).

:- begin_tests(language_corpus, [cleanup(close_shared_cells)]).

test(every_line_judged_on_its_present_result, Status-Err == exit(0)-"") :-
    process_create(path(swipl), ['tests/bench/corpus_language.pl', '--check'],
                   [stderr(pipe(E)), stdout(null), process(Pid)]),
    read_string(E, _, Err),
    close(E),
    process_wait(Pid, Status).

test(at_least_200_sentences) :-
    aggregate_all(count, judged(_, _, _), N),
    assertion(N >= 200).

test(outcomes_are_the_four_kinds) :-
    forall(judged(_, O, _),
           assertion(memberchk(O, [as_meant, refused_clearly,
                                   refused_unhelpfully, wrong]))).

% End to end (tests/bench/corpus_outcomes.pl): every line of the
% corpora judged on what the session printed for it, and each canonical
% wording's device bytes equal to its line's.
test(every_line_judged_end_to_end_and_canonical_bytes_equal,
     Status-Err == exit(0)-"") :-
    process_create(path(swipl), ['tests/bench/corpus_outcomes.pl',
                                 '--check'],
                   [stderr(pipe(E)), stdout(null), process(Pid)]),
    read_string(E, _, Err),
    close(E),
    process_wait(Pid, Status).

test(none_wrong_end_to_end) :-
    forall(member(M, [operator_corpus_outcomes, operator_corpus2_outcomes,
                      operator_corpus3_outcomes]),
           assertion(\+ M:outcome(_, wrong, _))).

test(end_to_end_outcomes_are_the_four_kinds) :-
    forall(( member(M, [operator_corpus_outcomes,
                        operator_corpus2_outcomes,
                        operator_corpus3_outcomes]),
             M:outcome(_, O, _) ),
           assertion(memberchk(O, [as_meant, refused_clearly,
                                   refused_unhelpfully, wrong]))).

test(second_corpus_kept_whole, N == 160) :-
    aggregate_all(count, operator_corpus2_outcomes:outcome(_, _, _), N).

% The third corpus (160 lines, 8 of them answers read by the question
% before them), written code-blind like the second.
test(third_corpus_kept_whole, N == 152) :-
    aggregate_all(count, operator_corpus3_outcomes:outcome(_, _, _), N).

% A standalone line whose meaning names the context it assumes runs
% after that context (tests/dialogues/corpus_session.pl).
test(context_a_meaning_names_runs_first) :-
    File = 'tests/dialogues/operator_corpus2.txt',
    corpus_units(File, Us),
    % (Right after "pick up bolt1"): the quoted command
    assertion(memberchk(unit([ctx(22)-"pick up bolt1", 22-"set it down"]),
                        Us)),
    % (Holding the nut): pick it up first
    assertion(memberchk(unit([ctx(31)-"pick up the nut",
                              31-"put the nut down"]), Us)),
    % (Holding bolt2 standing in a slot or hole): no context run
    assertion(memberchk(unit([24-"release the bolt"]), Us)),
    % (After working with bolt1): nothing quoted, no context run
    assertion(memberchk(unit([38-"now pick up the other bolt"]), Us)).

test(context_lines_are_not_judged) :-
    corpus_units('tests/dialogues/operator_corpus2.txt', Us),
    member(unit(Ls), Us),
    Ls = [ctx(22)-_|_],
    !,
    unit_printed(unit(Ls), Printed),
    assertion(pairs_keys(Printed, [22])).

:- end_tests(language_corpus).

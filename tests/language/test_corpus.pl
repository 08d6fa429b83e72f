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

:- begin_tests(language_corpus).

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

% End to end (tests/bench/corpus_outcomes.pl): every line of both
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
    forall(member(M, [operator_corpus_outcomes, operator_corpus2_outcomes]),
           assertion(\+ M:outcome(_, wrong, _))).

test(end_to_end_outcomes_are_the_four_kinds) :-
    forall(( member(M, [operator_corpus_outcomes,
                        operator_corpus2_outcomes]),
             M:outcome(_, O, _) ),
           assertion(memberchk(O, [as_meant, refused_clearly,
                                   refused_unhelpfully, wrong]))).

test(second_corpus_kept_whole, N == 160) :-
    aggregate_all(count, operator_corpus2_outcomes:outcome(_, _, _), N).

:- end_tests(language_corpus).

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

:- end_tests(language_corpus).

/*  The operator_corpus2 judged end to end (make corpus; tests/bench/corpus_outcomes.pl):
    outcome(Line, Class, Why) for line Line of operator_corpus2.txt, judged by
    reading what a real session on the simulated cell printed and sent
    for it against the line's MEANING column; printed(Line, Hash), the
    variant_sha1/2 of that print (a line printed otherwise is reported
    for judging again); canonical(Line, Wording), a wording that already
    works whose device bytes the line must send.  Class: as_meant (done,
    answered, or refused or asked where the meaning says so),
    refused_clearly (nothing done, the message names the word, frame,
    value or task), refused_unhelpfully, wrong (something else done).
*/
:- module(operator_corpus2_outcomes, [outcome/3, printed/2, canonical/2]).
:- discontiguous outcome/3, printed/2, canonical/2.

canonical(0, "") :- fail.


/*  The operator corpus judged at the template level (make corpus):
    judged(Line, Outcome, Why) for line Line of operator_corpus.txt, and
    seen(Line, Sentence, Result), the result it was judged on (a line
    whose result changes is reported for re-judging).  Outcome: as_meant,
    refused_clearly, refused_unhelpfully or wrong.
*/
:- module(operator_corpus_judged, [judged/3, seen/3]).
:- discontiguous judged/3, seen/3.

judged(_, _, _) :- fail.
seen(_, _, _) :- fail.

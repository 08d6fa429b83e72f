/*  make corpus, end to end: each operator corpus through real sessions
    on the simulated cell (tests/dialogues/corpus_session.pl), and each
    line classified by what the session printed and sent for it.

        swipl tests/bench/corpus_outcomes.pl [--check|--propose] [CORPUS]

    CORPUS is operator_corpus or operator_corpus2 (default: both).  The
    judgement of each line is data beside its corpus,
    tests/dialogues/CORPUS_outcomes.pl:

        outcome(Line, Class, Why)   as_meant, refused_clearly,
                                    refused_unhelpfully or wrong
        printed(Line, Hash)         variant_sha1/2 of what the session
                                    printed for the line when judged
        canonical(Line, Wording)    the line must send exactly the device
                                    lines Wording sends in its place (the
                                    same lines before it in its block),
                                    and some

    Prints the four counts and, for each line, what changed since it
    was judged.  A line the session read as the answer to the question
    of the line before it is counted apart.  --check exits 1 when a
    line is not judged, its print changed, or a canonical wording does
    not send the same bytes (tests/language/test_corpus.pl).  --propose
    prints, for each line not judged or changed, a proposed outcome/3
    (by the rules in propose_/5, to be read and corrected by hand), its
    printed/2 and the print itself as a comment.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(main)).
:- use_module(library(aggregate)).
:- use_module('../dialogues/corpus_session').
:- use_module('../dialogues/run_session').

:- initialization(main, main).

corpora([operator_corpus, operator_corpus2, operator_corpus3]).

main(Argv) :-
    exclude([A]>>sub_atom(A, 0, _, _, '--'), Argv, Names0),
    (   Names0 == []
    ->  corpora(Names)
    ;   Names = Names0
    ),
    (   memberchk('--check', Argv)
    ->  Mode = check
    ;   memberchk('--propose', Argv)
    ->  Mode = propose
    ;   Mode = report
    ),
    maplist(corpus_(Mode), Names, Oks),
    close_shared_cells,
    close_corpus_scratch,
    (   Mode == check, memberchk(false, Oks)
    ->  halt(1)
    ;   true
    ).

corpus_(Mode, Name, Ok) :-
    format(atom(File), 'tests/dialogues/~w.txt', [Name]),
    format(atom(Judged), 'tests/dialogues/~w_outcomes', [Name]),
    use_module(Judged, []),
    corpus_units(File, Units),
    corpus_printed(File, Printed),
    lines_(File, Lines),
    atom_concat(Name, '_outcomes', M),
    (   Mode == propose
    ->  propose_all_(M, Printed, Lines),
        Ok = true
    ;   judge_all_(M, Name, Units, Printed, Lines, Mode, Ok)
    ).

lines_(File, Lines) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "\r", Lines).

line_fields_(Lines, N, S, Kind, Meaning) :-
    nth1(N, Lines, L),
    split_string(L, "\t", "", [S, Kind|Rest]),
    (   Rest = [Meaning|_]
    ->  true
    ;   Meaning = ""
    ).

% ------------------------------------------------------------ judging

judge_all_(M, Name, Units, Printed, Lines, Mode, Ok) :-
    exclude([_-answer]>>true, Printed, Judgeable),
    include([_-answer]>>true, Printed, Answers),
    findall(N, ( member(N-P, Judgeable),
                 \+ current_(M, N, P) ),
            Stale),
    findall(N-C, ( member(N-P, Judgeable),
                   current_(M, N, P),
                   M:outcome(N, C, _) ),
            Cur),
    findall(N, ( M:canonical(N, W),
                 \+ canonical_same_(Units, N, W, Printed) ),
            NotSame),
    length(Judgeable, NJ),
    length(Answers, NA),
    format("~w (end to end): ~d lines, ~d more read as answers~n",
           [Name, NJ, NA]),
    forall(member(O, [as_meant, refused_clearly, refused_unhelpfully,
                      wrong]),
           ( aggregate_all(count, member(_-O, Cur), K),
             format("  ~w: ~d~n", [O, K]) )),
    length(Cur, NC),
    (   NC > 0
    ->  aggregate_all(count, member(_-as_meant, Cur), AM),
        Pct is 100*AM/NC,
        format("  as meant ~1f% of ~d~n", [Pct, NC])
    ;   true
    ),
    aggregate_all(count, M:canonical(_, _), NCan),
    length(NotSame, NNot),
    format("  byte equality with a canonical wording: ~d lines, ~d differ~n",
           [NCan, NNot]),
    forall(( member(N-wrong, Cur), nth1(N, Lines, L) ),
           format("  WRONG ~d: ~s~n", [N, L])),
    (   Stale == []
    ->  true
    ;   format("  not judged, or printed otherwise since judged: ~w~n",
               [Stale])
    ),
    (   NotSame == []
    ->  true
    ;   format("  not the canonical wording's bytes: ~w~n", [NotSame])
    ),
    (   Mode == check, ( Stale \== [] ; NotSame \== [] )
    ->  Ok = false
    ;   Ok = true
    ).

current_(M, N, P) :-
    M:outcome(N, _, _),
    M:printed(N, H),
    variant_sha1(P, H).

% The line's device lines equal those of its canonical wording said in
% its place (the lines before it in its block run first), and are some.
canonical_same_(Units, N, W, Printed) :-
    member(unit(Ls), Units),
    append(Before, [N-_|_], Ls),
    !,
    memberchk(N-P, Printed),
    printed_sent(P, Sent),
    Sent \== [],
    append(Before, [N-W], Ls1),
    unit_printed(unit(Ls1), P1),
    memberchk(N-Q, P1),
    printed_sent(Q, Sent1),
    Sent1 == Sent.

% ------------------------------------------------------------ proposing

propose_all_(M, Printed, Lines) :-
    forall(( member(N-P, Printed),
             P \== answer,
             \+ current_(M, N, P) ),
           ( line_fields_(Lines, N, _S, Kind, Meaning),
             line_status(P, Status),
             propose_(Kind, Meaning, P, Status, Class-Why),
             variant_sha1(P, H),
             split_string(P, "\n", "", PL),
             forall(member(X, PL), format("% ~s~n", [X])),
             format("%   meant: ~s~n", [Meaning]),
             portray_clause(outcome(N, Class, Why)),
             portray_clause(printed(N, H)) )).

% First proposals, read and corrected by hand: an ok command did what
% was meant; a refusal is meant when the meaning says it should refuse;
% an Unknown Task offer is a clear refusal (the verb named, teaching
% offered) unless teaching was meant; a syntax error that names no
% cause is unhelpful.
propose_(Kind, Meaning, P, Status, C-W) :-
    (   sub_string(P, _, _, _, "Syntax error"),
        sub_string(P, _, _, _, "unexpected")
    ->  C = refused_unhelpfully, W = "a syntax error that names no cause"
    ;   sub_string(P, _, _, _, "Unknown Task:")
    ->  (   meant_(Meaning, ["teach", "Teach", "unknown task",
                             "new verb", "offer"])
        ->  C = as_meant, W = "the teach-mode offer, as meant"
        ;   C = refused_clearly,
            W = "the verb is a task to teach: the offer names it"
        )
    ;   Status == ok
    ->  C = as_meant, W = "done as meant"
    ;   Status == none, Kind == "question"
    ->  C = as_meant, W = "answered as meant"
    ;   memberchk(Status, [failed, not_done]),
        meant_(Meaning, ["refuse", "impossible", "should say", "unsafe",
                         "not a part", "nonsense", "there is no",
                         "say so", "should not", "ask"])
    ->  C = as_meant, W = "refused (or asked) as meant"
    ;   C = refused_clearly, W = "the message names what is wrong"
    ).

meant_(Meaning, Words) :-
    member(Wd, Words),
    sub_string(Meaning, _, _, _, Wd),
    !.

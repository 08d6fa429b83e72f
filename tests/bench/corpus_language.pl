/*  make corpus: the operator corpus (tests/dialogues/operator_corpus.txt,
    SENTENCE<TAB>KIND<TAB>WHAT I MEAN, written without the code) through
    scan, parse and templates with the demo cell's dictionary, as the
    session's parse service does.

    Prints how many lines give templates, how many a clear refusal, and
    lists the rest; then the judged outcomes kept beside the corpus
    (tests/dialogues/operator_corpus_judged.pl: as meant, refused
    clearly, refused unhelpfully, wrong), and every line whose result
    changed since it was judged.

        swipl tests/bench/corpus_language.pl [--write-seen|--check]

    --write-seen prints, for each line, the seen/3 fact of its present
    result (to re-judge after a change); --check exits 1 when a line is
    not judged or its result changed.  Pronouns refer back within a
    `# dialogue:` block; each sentence before the first block stands
    alone.  Lines the session reads before the parser (its keywords and
    y/n answers) are counted apart.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(main)).
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/templates_tool').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/repl/parse_service').
:- use_module('../dialogues/operator_corpus_judged').

:- initialization(main, main).

corpus_file('tests/dialogues/operator_corpus.txt').

main(Argv) :-
    corpus_file(File),
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "\r", Lines0),
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, Dict),
    numbered_(Lines0, 1, Lines),
    foldl(line_result_(Dict), Lines, s(standalone, [], []), s(_, _, Rs0)),
    reverse(Rs0, Rs),
    (   memberchk('--write-seen', Argv)
    ->  forall(member(r(N, S, _, R), Rs),
               portray_clause(seen(N, S, R)))
    ;   memberchk('--check', Argv)
    ->  check_(Rs)
    ;   report_(Rs)
    ).

% --check: exit 1 when a line for the parser is not judged or its result
% is not the one judged (the corpus test, tests/language/test_corpus.pl).
check_(Rs) :-
    findall(N, ( member(r(N, S, _, R), Rs),
                 R \== session,
                 \+ ( judged(N, _, _), seen(N, S, R) ) ),
            Off),
    (   Off == []
    ->  halt(0)
    ;   format(user_error, "operator corpus lines to judge again: ~w~n",
               [Off]),
        halt(1)
    ).

numbered_([], _, []).
numbered_([L|Ls], N, [N-L|Ns]) :-
    N1 is N+1,
    numbered_(Ls, N1, Ns).

% line_result_(+Dict, +N-Line, +State0, -State): State is s(Block,
% Context, Results); a result is r(Line, Sentence, Kind, Result), Result
% templates(Ts), error(Text, Clear) or session.
line_result_(Dict, N-Line, s(B0, C0, Rs0), s(B, C, Rs)) :-
    (   Line == ""
    ->  B = B0, C = C0, Rs = Rs0
    ;   sub_string(Line, 0, _, _, "#")
    ->  B = dialogue, C = [], Rs = Rs0
    ;   split_string(Line, "\t", "", [S0, Kind0|_])
    ->  S = S0,
        atom_string(Kind, Kind0),
        (   B0 == standalone
        ->  Ctx0 = []
        ;   Ctx0 = C0
        ),
        B = B0,
        (   session_line_(S)
        ->  R = session,
            C = Ctx0
        ;   catch(command_templates([dictionary(Dict)], S, Ctx0, Ts, C1),
                  E, true),
            (   var(E)
            ->  R = templates(Ts),
                C = C1
            ;   message_text(E, M),
                clear_error_(E, Clear),
                R = error(M, Clear),
                C = Ctx0
            )
        ),
        Rs = [r(N, S, Kind, R)|Rs0]
    ;   B = B0, C = C0, Rs = Rs0
    ).

% What the session reads before the parser: its keywords (doc/repl.md)
% and the answers to its questions.
session_line_(S) :-
    split_string(S, " ", " .!", [W0|_]),
    string_lower(W0, W),
    memberchk(W, ["world", "log", "list", "save", "consult", "end",
                  "exit", "help", "y", "n"]).

% A refusal is clear when it names what is wrong and what would do: an
% unknown word (with or without a suggestion), a missing unit, a
% question or construct it cannot take, a pronoun with nothing to refer
% to.  A bare syntax error listing the token classes is not.
clear_error_(error(syntax_error(unexpected(_, _, _)), _), false) :- !.
clear_error_(_, true).

report_(Rs) :-
    length(Rs, NL),
    include([r(_, _, _, session)]>>true, Rs, Sess),
    exclude([r(_, _, _, session)]>>true, Rs, Parsed),
    length(Sess, NS),
    length(Parsed, NP),
    include([r(_, _, _, templates(_))]>>true, Parsed, Ok),
    include([r(_, _, _, error(_, true))]>>true, Parsed, Clear),
    include([r(_, _, _, error(_, false))]>>true, Parsed, Rest),
    maplist(length, [Ok, Clear, Rest], [NO, NC, NR]),
    format("operator corpus: ~d lines; ~d for the parser, ~d read by the \c
            session first (keywords, y/n)~n", [NL, NP, NS]),
    format("  templates ~d   clear refusal ~d   other ~d~n", [NO, NC, NR]),
    (   Rest == []
    ->  true
    ;   format("  the rest (a syntax error that names no cause):~n"),
        forall(member(r(N, S, _, error(M, _)), Rest),
               format("    ~d: ~s~n        ~s~n", [N, S, M]))
    ),
    judged_report_(Rs).

% The judged outcomes (as meant, refused clearly, refused unhelpfully,
% wrong) of the lines whose result is still the one judged.
judged_report_(Rs) :-
    findall(N-O, ( member(r(N, S, _, R), Rs),
                   R \== session,
                   judged(N, O, _),
                   seen(N, S, R) ),
            Same),
    findall(N, ( member(r(N, S, _, R), Rs),
                 R \== session,
                 judged(N, _, _),
                 \+ seen(N, S, R) ),
            Changed),
    findall(N, ( member(r(N, _, _, R), Rs),
                 R \== session,
                 \+ judged(N, _, _) ),
            Unjudged),
    forall(member(O, [as_meant, refused_clearly, refused_unhelpfully,
                      wrong]),
           ( aggregate_all(count, member(_-O, Same), K),
             format("  judged ~w: ~d~n", [O, K]) )),
    length(Same, NJ),
    (   NJ > 0
    ->  aggregate_all(count, member(_-as_meant, Same), AM),
        P is 100*AM/NJ,
        format("  as meant ~1f% of ~d judged~n", [P, NJ])
    ;   true
    ),
    (   Changed == []
    ->  true
    ;   format("  changed since judged (re-judge): ~w~n", [Changed])
    ),
    (   Unjudged == []
    ->  true
    ;   format("  not judged: ~w~n", [Unjudged])
    ),
    forall(( member(N-wrong, Same), member(r(N, S, _, R), Rs) ),
           format("  WRONG ~d: ~s~n        ~q~n", [N, S, R])).

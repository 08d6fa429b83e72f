/*  make fuzz (language): 100,000 random token sequences drawn from the
    dictionary (words, numbers, punctuation, 1 to 20 tokens).  Every one
    must end, within a time bound, in templates, a syntax error, or a
    documented semantic error (tskmstr(...)); anything else, or a
    timeout, is a failure.  Exit status 1 on any failure.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/dictionary').

:- initialization(main, main).

bound_seconds_(2.0).

main :-
    argv_count_(Count),
    set_random(seed(1989)),
    default_dictionary(D),
    dictionary_words(D, Words),
    append(Words, ['5', '-1.5', '.5', '90', ',', ',', '.', '<', '>', '(', ')',
                   '{', '}', and, the, to, on], Pool0),
    Pool =.. [pool|Pool0],
    functor(Pool, _, PN),
    statistics(cputime, T0),
    fuzz_(Count, Pool, PN, r(0, 0, 0, 0, 0.0), r(Trees, Syn, Sem, Bad, Max)),
    statistics(cputime, T1),
    Secs is T1-T0,
    format("language fuzz: ~d random sequences in ~1f s: ~d templates, ~d syntax errors, ~d semantic errors, ~d failures; slowest ~3f s (bound ~w s)~n",
           [Count, Secs, Trees, Syn, Sem, Bad, Max, 2.0]),
    (   Bad =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

argv_count_(Count) :-
    current_prolog_flag(argv, Argv),
    (   member(A, Argv), atom_number(A, Count)
    ->  true
    ;   Count = 100000
    ).

fuzz_(0, _, _, R, R) :- !.
fuzz_(N, Pool, PN, R0, R) :-
    random_between(1, 20, Len),
    length(Toks, Len),
    maplist([T]>>( random_between(1, PN, I), arg(I, Pool, T) ), Toks),
    atomic_list_concat(Toks, ' ', Text),
    one_(Text, R0, R1),
    N1 is N-1,
    fuzz_(N1, Pool, PN, R1, R).

one_(Text, r(T0, S0, M0, B0, X0), r(T, S, M, B, X)) :-
    bound_seconds_(Bound),
    get_time(W0),
    catch(call_with_time_limit(Bound, outcome_(Text, O)), E, O = exception(E)),
    get_time(W1),
    X is max(X0, W1-W0),
    (   O == templates
    ->  T is T0+1, S = S0, M = M0, B = B0
    ;   O == syntax
    ->  T = T0, S is S0+1, M = M0, B = B0
    ;   O == semantic
    ->  T = T0, S = S0, M is M0+1, B = B0
    ;   T = T0, S = S0, M = M0, B is B0+1,
        format(user_error, "FAIL: ~q -> ~q~n", [Text, O])
    ).

outcome_(Text, O) :-
    catch(( sentence_templates(Text, Ts)
          ->  (   is_list(Ts)
              ->  O = templates
              ;   O = not_a_list(Ts)
              )
          ;   O = failed
          ),
          E,
          classify_(E, O)).

classify_(error(syntax_error(What), _), syntax) :-
    memberchk(What, [unknown_word(_, _, _), illegal_character(_, _),
                     unexpected(_, _, _)]),
    !.
classify_(error(tskmstr(_), _), semantic) :- !.
classify_(E, exception(E)).

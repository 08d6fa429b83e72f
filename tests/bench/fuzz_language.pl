/*  make fuzz (language): 100,000 random token sequences drawn from the
    dictionary (words, numbers, punctuation, 1 to 20 tokens).  Every one
    must end, within a time bound, in templates, a syntax error, or a
    documented semantic error (tskmstr(...)); anything else, or a
    timeout, is a failure.

    Then 20,000 random sentences derived from grammar/tskmstr.bnf itself
    (each word drawn from the dictionary by its class): every one must
    parse (a syntax error there means the parser misses part of its own
    grammar) and end in templates or a documented semantic error (or
    no_numbered: 'hole 5' is hole5, which may not exist).

    Exit status 1 on any failure.  An optional argument sets the first
    count (the second is a fifth of it).
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/semantics').
:- use_module('../../prolog/language/dictionary').
:- use_module('../../grammar/bnf2dcg').
:- use_module(library(pairs)).
:- use_module(library(aggregate)).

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
    get_time(T0),
    fuzz_(Count, Pool, PN, r(0, 0, 0, 0, 0.0), r(Trees, Syn, Sem, Bad, Max)),
    get_time(T1),
    Secs is T1-T0,
    format("language fuzz: ~d random token sequences in ~1f s (wall): ~d templates, ~d syntax errors, ~d semantic errors, ~d failures; slowest ~3f s (bound ~w s)~n",
           [Count, Secs, Trees, Syn, Sem, Bad, Max, 2.0]),
    Count2 is max(1, Count // 5),
    derived_(Count2, D, Bad2),
    (   Bad =:= 0, Bad2 =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

% ---------------------------------------------------------------- derived

derived_(Count, Dict, Bad) :-
    bnf_read_file('grammar/tskmstr.bnf', grammar(Rules0)),
    base_last_(Rules0, Rules),
    Rules = [rule(Start, _, _)|_],
    class_words_(Dict, ClassWords),
    get_time(T0),
    derived_loop_(Count, Rules, Start, ClassWords, c(0, 0, 0, 0.0),
                  c(Ok, Sem, Bad, Max)),
    get_time(T1),
    Secs is T1-T0,
    format("language fuzz: ~d sentences derived from the grammar in ~1f s (wall): ~d templates, ~d semantic errors, ~d failures; slowest ~3f s~n",
           [Count, Secs, Ok, Sem, Bad, Max]).

class_words_(Dict, ClassWords) :-
    dictionary_words(Dict, Words),
    findall(C-W, ( member(W, Words),
                   % words some rewrite of the parser's normalisation
                   % may take (left of, the first.): not derived
                   \+ memberchk(W, [left, right, first, second, third,
                                    fourth, fifth, last, other, next]),
                   dictionary_word_classes(Dict, W, Cs),
                   member(C0, Cs),
                   (   Cs = [_]
                   ->  C = C0
                   ;   C = dual(C0)
                   ) ),
            Pairs0),
    keysort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    findall(C-Arr, ( member(C-Ws, Groups), Arr =.. [w|Ws] ), ClassWords).

derived_loop_(0, _, _, _, C, C) :- !.
derived_loop_(N, Rules, Start, CW, c(O0, S0, B0, X0), C) :-
    derive_(nt(Start, _), Rules, CW, 0, Toks, []),
    atomic_list_concat(Toks, ' ', Text),
    bound_seconds_(Bound),
    get_time(W0),
    catch(call_with_time_limit(Bound, derived_outcome_(Text, O)), E,
          O = exception(E)),
    get_time(W1),
    X is max(X0, W1-W0),
    (   O == templates
    ->  O1 is O0+1, S1 = S0, B1 = B0
    ;   O == semantic
    ->  O1 = O0, S1 is S0+1, B1 = B0
    ;   O1 = O0, S1 = S0, B1 is B0+1,
        format(user_error, "FAIL (derived): ~q -> ~q~n", [Text, O])
    ),
    N1 is N-1,
    derived_loop_(N1, Rules, Start, CW, c(O1, S1, B1, X), C).

% base_last_(+Rules0, -Rules): each rule's alternatives with the one of
% least derivation height (then fewest symbols) moved last (the grammar's
% order does not say which alternative ends a recursion: D-OBJECT's single
% noun phrase comes first).  Heights: a terminal 0, an alternative 1 + the highest of its
% nonterminals, a rule its lowest alternative; found by iterating to a
% fixpoint from "unknown" (the grammar has no unproductive rule).
base_last_(Rules0, Rules) :-
    heights_(Rules0, [], Hs),
    maplist(rule_base_last_(Hs), Rules0, Rules).

heights_(Rules, Hs0, Hs) :-
    findall(N-H,
            ( member(rule(N, _, Alts), Rules),
              aggregate_all(min(AH), ( member(A, Alts),
                                       alt_height_(Hs0, A, AH) ), H) ),
            Hs1),
    (   Hs1 == Hs0
    ->  Hs = Hs0
    ;   heights_(Rules, Hs1, Hs)
    ).

alt_height_(Hs, alt(_, Syms, _), H) :-
    foldl(sym_height_(Hs), Syms, 0, H0),
    H is H0+1.

sym_height_(Hs, nt(N, _), H0, H) :-
    !,
    memberchk(N-HN, Hs),
    H is max(H0, HN).
sym_height_(_, _, H, H).

rule_base_last_(Hs, rule(N, L, Alts0), rule(N, L, Alts)) :-
    map_list_to_pairs(alt_height_or_inf_(Hs), Alts0, Keyed),
    findall(K-Len-I, ( nth1(I, Keyed, K-alt(_, Syms, _)),
                       length(Syms, Len) ),
            KIs),
    msort(KIs, [_-_-Base|_]),           % lowest, then shortest
    nth1(Base, Alts0, B, Rest),
    append(Rest, [B], Alts).

alt_height_or_inf_(Hs, A, H) :-
    (   alt_height_(Hs, A, H0)
    ->  H = H0
    ;   H = inf
    ).

% Random derivation; beyond depth 6 the last alternative (the lowest, by
% base_last_/2) is taken, so every derivation ends.
derive_(nt(Name, _), Rules, CW, Depth, T0, T) :-
    memberchk(rule(Name, _, Alts), Rules),
    length(Alts, NA),
    (   Depth > 6
    ->  last(Alts, alt(_, Syms, _))
    ;   random_between(1, NA, I),
        nth1(I, Alts, alt(_, Syms, _))
    ),
    D1 is Depth+1,
    foldl(derive_sym_(Rules, CW, D1), Syms, T0, T).
derive_(t(real, _), _, _, _, [N|T], T) :-
    !,
    random_member(N, ['5', '-1.5', '.5', '90', '17', '0']).
derive_(t(plural, _), _, _, _, [W|T], T) :-
    !,
    random_member(W, [bolts, boxes, holes, plates, pegs]).
derive_(t(fixed, _), _, _, _, [W|T], T) :-
    !,
    % the fixed words that no rewrite of the parser takes (doc/language.md)
    random_member(W, [many, there, anything, something]).
derive_(t(Class, _), _, CW, _, [W|T], T) :-
    random_word_(Class, CW, W).
derive_(dual(Class, _), _, CW, _, [W|T], T) :-
    (   random_word_(dual(Class), CW, W0)
    ->  W = W0
    ;   random_word_(Class, CW, W)
    ).
derive_(lit(Tok, _), _, _, _, [C|T], T) :-
    lit_text_(Tok, C).

derive_sym_(Rules, CW, D, Sym, T0, T) :-
    derive_(Sym, Rules, CW, D, T0, T).

random_word_(Class, CW, W) :-
    memberchk(Class-Arr, CW),
    functor(Arr, _, N),
    random_between(1, N, I),
    arg(I, Arr, W).

lit_text_(comma, ',') :- !.
lit_text_(period, '.') :- !.
lit_text_(question, '?') :- !.
lit_text_(semicolon, ';') :- !.
lit_text_(C, C).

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

% A derived sentence: as outcome_/2, but the documented refusals of a
% sentence the grammar derives and operator English reads otherwise count
% as semantic: no_numbered (NOUN N is the numbered noun NOUNN, 'hole 5'
% is hole5, and there is no hole5: doc/language.md).
derived_outcome_(Text, O) :-
    catch(( sentence_templates(Text, Ts)
          ->  (   is_list(Ts)
              ->  O = templates
              ;   O = not_a_list(Ts)
              )
          ;   O = failed
          ),
          E,
          (   E = error(syntax_error(no_numbered(_, _, _)), _)
          ->  O = semantic
          ;   classify_(E, O)
          )).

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

% The documented syntax errors: parser:syntax_error_kind/2, their one
% list (each with its message).
classify_(error(syntax_error(What), _), syntax) :-
    syntax_error_kind(What, _),
    !.
classify_(error(tskmstr(_), _), semantic) :- !.
classify_(E, exception(E)).

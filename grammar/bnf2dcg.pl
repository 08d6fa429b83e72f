/*  bnf2dcg: the TSKMSTR parser generator (thesis 5.3.4).

    Reads a grammar in the BNF text format of grammar/tskmstr.bnf (described
    in doc/language.md), checks it, and writes a Prolog module of DCG rules:
    the parser.  Two forms:

      factored (default)  alternatives of a rule that share a leading prefix
                          are parsed once: the prefix is parsed, then a
                          sub-rule name__K chooses among the rests (the
                          thesis's s_com_verb_phr / s_com_verb_phr1 pattern);
                          runs of terminals are matched by one unification
                          (the thesis's `expect` look-ahead).
      plain               one clause per alternative, for measuring what
                          factoring buys.
      tabled              the plain clauses, each rule tabled keeping the
                          first parse per span (SWI moded tabling), every
                          terminal a call that records the furthest token
                          it failed on: a polynomial parser used for
                          syntax errors and as the fallback for sentences
                          whose depth-first search explodes.

    Both build the same parse tree: an alternative labelled @label gives
    label(A1, ..., An), one argument per symbol; in a grammar without
    labels alternative K of rule NAME gives name_K(A1, ..., An) (see
    doc/language.md).

    Command line:
        swipl grammar/bnf2dcg.pl [--plain|--tabled] [--module=M] IN.bnf OUT.pl
    exits 1, printing FILE:LINE: message for each problem, when the grammar
    has errors.
*/
:- module(bnf2dcg,
          [ bnf_read_file/2,          % +File, -Grammar
            bnf_parse/2,              % +Text, -Grammar
            bnf_problems/3,           % +Grammar, +Options, -Problems
            bnf_clauses/3,            % +Grammar, +Options, -Clauses
            bnf_write_parser/3        % +InFile, +OutFile, +Options
          ]).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(ugraphs)).
:- use_module(library(main)).
:- use_module('../prolog/language/dictionary', [dictionary_class/1]).

:- initialization(main, main).

/** <module> BNF to DCG parser generator

A Grammar is grammar(Rules), Rules a list of rule(Name, Line, Alts) in file
order, the first rule being the start symbol.  An alternative is
alt(Line, Symbols, Label), Label the atom after `@` or `none`; a symbol is
one of

    nt(Name, Line)      a nonterminal, Name an atom such as 'COM-VERB-PHR'
    t(Class, Line)      one word of the scanner's token class Class
    dual(Class, Line)   an ambiguous (dual) word readable as Class
    lit(Token, Line)    a punctuation token: comma, period, '<', ...
*/

%!  bnf_read_file(+File, -Grammar) is det.
%
%   Read and parse a BNF file.
%   @error syntax_error(bnf(Line, What)) on text that is not BNF.
bnf_read_file(File, Grammar) :-
    must_be(atomic, File),
    read_file_to_codes(File, Codes, []),
    bnf_parse(Codes, Grammar).

%!  bnf_parse(+Text, -Grammar) is det.
%
%   Parse BNF text (string, atom or codes).
%   @error syntax_error(bnf(Line, What)) on text that is not BNF;
%          type_error(text, Text).
bnf_parse(Text, grammar(Rules)) :-
    text_codes_(Text, Codes),
    phrase(bnf_tokens_(Toks, 1), Codes),
    bnf_rules_(Toks, Rules).

text_codes_(Text, Codes) :-
    (   is_list(Text)
    ->  Codes = Text
    ;   must_be(text, Text),
        atom_codes(Text, Codes)
    ).

% ---------------------------------------------------------------- lexing
% Tokens: name(Atom, Line) for NAME, word(Atom, Line) for a terminal,
% dualw(Atom, Line), lit(Token, Line), label(Atom, Line), defines(Line),
% bar(Line).

bnf_tokens_(Toks, L) --> [C], { C == 0'\n }, !, { L1 is L+1 },
    bnf_tokens_(Toks, L1).
bnf_tokens_(Toks, L) --> [C], { code_type(C, space) }, !, bnf_tokens_(Toks, L).
bnf_tokens_(Toks, L) --> "#", !, skip_line_, bnf_tokens_(Toks, L).
bnf_tokens_([defines(L)|Toks], L) --> "::=", !, bnf_tokens_(Toks, L).
bnf_tokens_([bar(L)|Toks], L) --> "|", !, bnf_tokens_(Toks, L).
bnf_tokens_([label(A, L)|Toks], L) --> "@", !,
    (   [C], { code_type(C, lower) }, label_rest_(Cs)
    ->  { atom_codes(A, [C|Cs]) }
    ;   { throw(error(syntax_error(bnf(L, bad_label)), _)) }
    ),
    bnf_tokens_(Toks, L).
bnf_tokens_([lit(T, L)|Toks], L) --> "\"", !,
    (   string_without_(`"\n`, Cs), "\""
    ->  { literal_token_(Cs, L, T) }
    ;   { throw(error(syntax_error(bnf(L, unterminated_literal)), _)) }
    ),
    bnf_tokens_(Toks, L).
bnf_tokens_([Tok|Toks], L) --> [C], { name_start_(C) }, !,
    name_rest_(Cs),
    { atom_codes(A, [C|Cs]), classify_name_(A, L, Tok) },
    bnf_tokens_(Toks, L).
bnf_tokens_(_, L) --> [C], !,
    { char_code(Ch, C),
      throw(error(syntax_error(bnf(L, unexpected_character(Ch))), _)) }.
bnf_tokens_([], _) --> [].

skip_line_ --> [C], { C \== 0'\n }, !, skip_line_.
skip_line_ --> [].

string_without_(Stop, [C|Cs]) --> [C], { \+ memberchk(C, Stop) }, !,
    string_without_(Stop, Cs).
string_without_(_, []) --> [].

label_rest_([C|Cs]) --> [C], { code_type(C, csym) }, !, label_rest_(Cs).
label_rest_([]) --> [].

name_start_(C) :- code_type(C, alpha), C \== 0'_.
name_rest_([C|Cs]) --> [C], { code_type(C, csym) ; C == 0'- ; C == 0': },
    !, name_rest_(Cs).
name_rest_([]) --> [].

classify_name_(A, L, Tok) :-
    (   sub_atom(A, 0, _, _, 'dual:')
    ->  sub_atom(A, 5, _, 0, Class),
        Tok = dualw(Class, L)
    ;   upcase_atom(A, A)
    ->  Tok = name(A, L)
    ;   Tok = word(A, L)
    ).

literal_token_(Cs, L, T) :-
    atom_codes(A, Cs),
    (   punctuation_token_(A, T0)
    ->  T = T0
    ;   throw(error(syntax_error(bnf(L, unknown_literal(A))), _))
    ).

% The scanner's punctuation tokens (prolog/language/scanner.pl).
punctuation_token_(',', comma).
punctuation_token_('.', period).
punctuation_token_(C, C) :- memberchk(C, ['<', '(', '{', '>', ')', '}']).
punctuation_token_('?', question).
punctuation_token_(';', semicolon).

% ---------------------------------------------------------------- rules

bnf_rules_([], []).
bnf_rules_([name(N, L), defines(_)|Toks0], [rule(N, L, Alts)|Rules]) :-
    !,
    rule_alts_(Toks0, L, Alts, Toks),
    bnf_rules_(Toks, Rules).
bnf_rules_([Tok|_], _) :-
    tok_line_(Tok, L),
    throw(error(syntax_error(bnf(L, expected_rule_head)), _)).

rule_alts_(Toks0, L0, [alt(L, Syms, Label)|Alts], Toks) :-
    alt_symbols_(Toks0, Syms, Toks1a),
    (   Syms = [S|_]
    ->  sym_line_(S, L)
    ;   throw(error(syntax_error(bnf(L0, empty_alternative)), _))
    ),
    (   Toks1a = [label(Label, _)|Toks1]
    ->  true
    ;   Label = none,
        Toks1 = Toks1a
    ),
    (   Toks1 = [bar(L1)|Toks2]
    ->  rule_alts_(Toks2, L1, Alts, Toks)
    ;   Alts = [],
        Toks = Toks1
    ).

alt_symbols_([name(N, L), defines(_)|T], [], [name(N, L), defines(L)|T]) :- !.
alt_symbols_([Tok|Toks0], [Sym|Syms], Toks) :-
    tok_symbol_(Tok, Sym),
    !,
    alt_symbols_(Toks0, Syms, Toks).
alt_symbols_(Toks, [], Toks).

tok_symbol_(name(N, L), nt(N, L)).
tok_symbol_(word(C, L), t(C, L)).
tok_symbol_(dualw(C, L), dual(C, L)).
tok_symbol_(lit(T, L), lit(T, L)).

tok_line_(Tok, L) :- arg(_, Tok, L), integer(L), !.
sym_line_(S, L) :- arg(2, S, L).

% ---------------------------------------------------------------- checks

%!  bnf_problems(+Grammar, +Options, -Problems) is det.
%
%   Problems is the list of problem(Line, What), sorted by line, where What
%   is one of
%     undefined(Name)        a nonterminal used but not defined
%     unused(Name)           a rule not reachable from the start rule
%     left_recursive(Name)   a rule that can reach itself leftmost
%     never_matches(Name)    a rule that derives no finite token sequence
%     duplicate_rule(Name)   a second definition of Name
%     unknown_class(Class)   a terminal that is no token class
%     missing_label(Name)    an alternative of Name without a label in a
%                            grammar that labels others
%     shared_label(Label)    a label used in more than one rule
%   Options: classes(List), the token classes (default: those of the
%   dictionary plus comma, period and the brackets).
%   @error type_error(list, Options).
bnf_problems(grammar(Rules), Options, Problems) :-
    must_be(list, Options),
    option(classes(Classes), Options, []),
    (   Classes == []
    ->  findall(C, dictionary_class(C), Known)
    ;   Known = Classes
    ),
    duplicate_problems_(Rules, [], P1),
    undefined_problems_(Rules, P2),
    class_problems_(Rules, Known, P3),
    unused_problems_(Rules, P4),
    left_recursion_problems_(Rules, P5),
    productive_problems_(Rules, P6),
    label_problems_(Rules, P7),
    append([P1, P2, P3, P4, P5, P6, P7], Ps),
    sort(Ps, Problems).

duplicate_problems_([], _, []).
duplicate_problems_([rule(N, L, _)|Rs], Seen, Ps) :-
    (   memberchk(N, Seen)
    ->  Ps = [problem(L, duplicate_rule(N))|Ps1]
    ;   Ps = Ps1
    ),
    duplicate_problems_(Rs, [N|Seen], Ps1).

defined_(Rules, N) :- memberchk(rule(N, _, _), Rules).

rule_symbol_(Rules, N, Sym) :-
    member(rule(N, _, Alts), Rules),
    member(alt(_, Syms, _), Alts),
    member(Sym, Syms).

undefined_problems_(Rules, Ps) :-
    findall(problem(L, undefined(M)),
            ( rule_symbol_(Rules, _, nt(M, L)),
              \+ defined_(Rules, M) ),
            Ps).

class_problems_(Rules, Known, Ps) :-
    findall(problem(L, unknown_class(C)),
            ( rule_symbol_(Rules, _, S),
              ( S = t(C, L) ; S = dual(C, L) ),
              \+ memberchk(C, Known) ),
            Ps).

rule_graph_(Rules, Leftmost, Graph) :-
    findall(N, member(rule(N, _, _), Rules), Ns0),
    sort(Ns0, Ns),
    findall(N-M,
            ( member(rule(N, _, Alts), Rules),
              member(alt(_, Syms, _), Alts),
              (   Leftmost == true
              ->  Syms = [nt(M, _)|_]
              ;   member(nt(M, _), Syms)
              ),
              defined_(Rules, M) ),
            Edges0),
    sort(Edges0, Edges),
    vertices_edges_to_ugraph(Ns, Edges, Graph).

unused_problems_([], []).
unused_problems_(Rules, Ps) :-
    Rules = [rule(Start, _, _)|_],
    rule_graph_(Rules, false, G),
    reachable(Start, G, Reach),
    findall(problem(L, unused(N)),
            ( member(rule(N, L, _), Rules),
              \+ memberchk(N, Reach) ),
            Ps).

left_recursion_problems_(Rules, Ps) :-
    rule_graph_(Rules, true, G),
    transitive_closure(G, C),
    findall(problem(L, left_recursive(N)),
            ( member(rule(N, L, _), Rules),
              neighbours(N, C, Ns),
              memberchk(N, Ns) ),
            Ps0),
    sort(Ps0, Ps).

% A rule is productive when one of its alternatives has only terminals and
% productive nonterminals; the rest never match anything.
productive_problems_(Rules, Ps) :-
    productive_fix_(Rules, [], Prod),
    findall(problem(L, never_matches(N)),
            ( member(rule(N, L, _), Rules),
              \+ memberchk(N, Prod) ),
            Ps).

productive_fix_(Rules, Prod0, Prod) :-
    findall(N,
            ( member(rule(N, _, Alts), Rules),
              \+ memberchk(N, Prod0),
              member(alt(_, Syms, _), Alts),
              forall(member(nt(M, _), Syms), memberchk(M, Prod0)) ),
            New0),
    sort(New0, New),
    (   New == []
    ->  Prod = Prod0
    ;   append(Prod0, New, Prod1),
        productive_fix_(Rules, Prod1, Prod)
    ).

% Labels are all or nothing, and each belongs to one rule (so that the
% slot-filler, matching a label, knows the rule it came from).
label_problems_(Rules, Ps) :-
    (   \+ ( member(rule(_, _, Alts), Rules),
              member(alt(_, _, Lab), Alts),
              Lab \== none )
    ->  Ps = []
    ;   findall(problem(L, missing_label(N)),
                ( member(rule(N, _, Alts), Rules),
                  member(alt(L, _, none), Alts) ),
                Ps1),
        foldl(rule_labels_, Rules, []-[], _-Ps2r),
        reverse(Ps2r, Ps2),
        append(Ps1, Ps2, Ps)
    ).

% rule_labels_(+Rule, +Seen0-Ps0, -Seen-Ps): a label of Rule already
% seen in an earlier rule is a problem at Rule's line.
rule_labels_(rule(N, L, Alts), Seen0-Ps0, Seen-Ps) :-
    findall(Lab, ( member(alt(_, _, Lab), Alts), Lab \== none ), Labs0),
    sort(Labs0, Labs),
    foldl(rule_label_(N, L), Labs, Seen0-Ps0, Seen-Ps).

rule_label_(N, L, Lab, Seen0-Ps0, Seen-Ps) :-
    (   member(Lab-N0, Seen0), N0 \== N
    ->  Seen = Seen0,
        Ps = [problem(L, shared_label(Lab))|Ps0]
    ;   Seen = [Lab-N|Seen0],
        Ps = Ps0
    ).

% ---------------------------------------------------------------- codegen

%!  bnf_clauses(+Grammar, +Options, -Clauses) is det.
%
%   The DCG clauses of the parser, (Head --> Body) terms.  Options:
%   factored(Bool) (default true), tabled(Bool) (default false; implies
%   plain clauses whose terminals are calls tok_//2 and dual_tok_//2).
%   Rule NAME becomes nonterminal s_name//1 (s_com_verb_phr//1), its
%   argument the parse tree.
%   @error type_error(list, Options), type_error(boolean, B) for a
%          factored(B) or tabled(B) that is not a boolean.
bnf_clauses(grammar(Rules), Options, Clauses) :-
    must_be(list, Options),
    option(tabled(Tabled), Options, false),
    must_be(boolean, Tabled),
    (   Tabled == true
    ->  Factored = false,
        Mode = calls
    ;   option(factored(Factored), Options, true),
        must_be(boolean, Factored),
        Mode = inline
    ),
    foldl(rule_clauses_(Factored, Mode), Rules, Clauses0, []),
    contiguous_(Clauses0, Clauses).

% Order the clauses by predicate (sub-rules are made depth first, so their
% clauses interleave), keeping the order within each predicate.
contiguous_(Clauses0, Clauses) :-
    map_list_to_pairs(clause_key_, Clauses0, Keyed),
    pairs_keys(Keyed, Keys0),
    list_to_set(Keys0, Keys),
    findall(C, ( member(K, Keys), member(K-C, Keyed) ), Clauses).

clause_key_((Head --> _), Name/Arity) :-
    functor(Head, Name, Arity).

rule_clauses_(Factored, Mode, rule(Name, _, Alts), Cs0, Cs) :-
    rule_pred_(Name, Pred),
    rule_functor_base_(Name, Base),
    named_alts_(Alts, Base, 1, Named),
    (   Factored == true
    ->  factor_(Named, Pred, [], Pred, 0, _, Cs0, Cs)
    ;   foldl(plain_clause_(Mode, Pred), Named, Cs0, Cs)
    ).

% named_alts_(+Alts, +Base, +K, -Named): F-Symbols, F the constructor of
% the alternative: its label, else Base with its number appended.
named_alts_([], _, _, []).
named_alts_([alt(_, Syms, Lab)|As], Base, K, [F-Syms|Ns]) :-
    (   Lab == none
    ->  atom_concat(Base, K, F)
    ;   F = Lab
    ),
    K1 is K+1,
    named_alts_(As, Base, K1, Ns).

rule_pred_(Name, Pred) :-
    rule_functor_base_(Name, Base),
    atom_concat(s_, Base, Pred).

rule_functor_base_(Name, Base) :-
    downcase_atom(Name, Lower),
    atomic_list_concat(Parts, '-', Lower),
    atomic_list_concat(Parts, '_', Base).

plain_clause_(Mode, Pred, F-Syms, [(Head --> Body)|Cs], Cs) :-
    symbols_body_(Mode, Syms, Vals, Body),
    Tree =.. [F|Vals],
    Head =.. [Pred, Tree].

% factor_(+Alts, +Pred, +Prefix, +Root, +N0, -N, -Cs0, ?Cs)
% Alts are F-RestSymbols (F the constructor), all sharing the already
% parsed Prefix (tree values).  Contiguous alternatives with the same first symbol are grouped
% (order is kept, so the first parse is the plain parser's first parse for
% a prefix-unambiguous grammar); a group of more than one alternative
% parses its longest common prefix once, then calls a fresh sub-rule.
factor_([], _, _, _, N, N, Cs, Cs).
factor_([K-Syms|Alts0], Pred, Prefix, Root, N0, N, Cs0, Cs) :-
    same_first_(Syms, Alts0, Group, Alts1),
    (   Group == []
    ->  symbols_body_(inline, Syms, Vals, Body),
        append(Prefix, Vals, All),
        Tree =.. [K|All],
        append(Prefix, [Tree], Args),
        Head =.. [Pred|Args],
        Cs0 = [(Head --> Body)|Cs1],
        N1 = N0
    ;   Members = [K-Syms|Group],
        common_prefix_(Members, Common),
        length(Common, Len),
        strip_prefix_(Members, Len, Rests),
        N2 is N0+1,
        format(atom(Sub), '~w__~d', [Root, N2]),
        symbols_body_(inline, Common, Vals, Body0),
        append(Prefix, Vals, Prefix1),
        append(Prefix, [Tree], Args),
        Head =.. [Pred|Args],
        append(Prefix1, [Tree], SubArgs),
        SubCall =.. [Sub|SubArgs],
        Cs0 = [(Head --> Body0, SubCall)|Cs2],
        factor_(Rests, Sub, Prefix1, Root, N2, N1, Cs2, Cs1)
    ),
    factor_(Alts1, Pred, Prefix, Root, N1, N, Cs1, Cs).

same_first_([], Alts, [], Alts) :- !.
same_first_([S|_], Alts0, Group, Alts) :-
    take_same_(Alts0, S, Group, Alts).

take_same_([K-[S1|R]|As0], S, [K-[S1|R]|G], As) :-
    same_symbol_(S, S1),
    !,
    take_same_(As0, S, G, As).
take_same_(As, _, [], As).

same_symbol_(S1, S2) :-
    S1 =.. [F, A|_],
    S2 =.. [F, A|_].

common_prefix_([_-Syms|Members], Common) :-
    foldl(lcp_, Members, Syms, Common).

lcp_(_-Syms, Common0, Common) :-
    lcp2_(Common0, Syms, Common).

lcp2_([S|Ss], [T|Ts], [S|Cs]) :-
    same_symbol_(S, T),
    !,
    lcp2_(Ss, Ts, Cs).
lcp2_(_, _, []).

strip_prefix_([], _, []).
strip_prefix_([K-Syms|Ms], Len, [K-Rest|Rs]) :-
    length(Pre, Len),
    append(Pre, Rest, Syms),
    strip_prefix_(Ms, Len, Rs).

% symbols_body_(+Mode, +Symbols, -TreeValues, -Body): in mode inline,
% consecutive terminals are matched by one list (look-ahead), dual checks
% follow the list; in mode calls every terminal is a call of tok_//2 or
% dual_tok_//2 (the tabled parser records its failures).
symbols_body_(_, [], [], []) :- !.
symbols_body_(Mode, [nt(N, _)|Ss], [V|Vs], Body) :-
    !,
    rule_pred_(N, P),
    Call =.. [P, V],
    symbols_body_(Mode, Ss, Vs, Body1),
    conj_(Call, Body1, Body).
symbols_body_(calls, [S|Ss], [V|Vs], Body) :-
    !,
    terminal_call_(S, Call, V),
    symbols_body_(calls, Ss, Vs, Body1),
    conj_(Call, Body1, Body).
symbols_body_(inline, Ss0, Vs, Body) :-
    terminal_run_(Ss0, Items, Checks, Vs0, Ss),
    Items = [_|_],
    append(Vs0, Vs1, Vs),
    checks_goal_(Checks, Items, Tail),
    symbols_body_(inline, Ss, Vs1, Body1),
    conj_(Tail, Body1, Body).

terminal_call_(t(C, _), tok_(C, t(V, _)), V) :- V =.. [C, _].
terminal_call_(dual(C, _), dual_tok_(C, W), V) :- V =.. [C, W].
terminal_call_(lit(T, _), tok_(T, t(T, _)), T).

terminal_run_([S|Ss0], [Item|Items], Checks, [V|Vs], Ss) :-
    terminal_item_(S, Item, Check, V),
    !,
    (   Check == true
    ->  Checks = Checks1
    ;   Checks = [Check|Checks1]
    ),
    terminal_run_(Ss0, Items, Checks1, Vs, Ss).
terminal_run_(Ss, [], [], [], Ss).

terminal_item_(t(C, _), t(V, _), true, V) :- V =.. [C, _].
terminal_item_(dual(C, _), t(dual(W, Cs), _), memberchk(C, Cs), V) :-
    V =.. [C, W].
terminal_item_(lit(T, _), t(T, _), true, T).

checks_goal_([], Items, Items).
checks_goal_([C|Cs], Items, (Items, {G})) :-
    list_conj_([C|Cs], G).

list_conj_([G], G) :- !.
list_conj_([G|Gs], (G, C)) :- list_conj_(Gs, C).

conj_(G, B, G) :- B == [], !.
conj_(G, B, (G, B)).

% ---------------------------------------------------------------- output

%!  bnf_write_parser(+InFile, +OutFile, +Options) is det.
%
%   Read InFile, check it and write the parser module to OutFile.
%   Options: factored(Bool), module(Name) (default tskmstr_parser).
%   The module exports tokens_tree/2: tokens_tree(+Tokens, -Tree) is
%   nondet, the parses of the start rule in order.
%   @error tskmstr(grammar_errors(File, Problems)) when the grammar has
%   problems (nothing is written).
%   @error the errors of bnf_read_file/2; type_error(list, Options).
bnf_write_parser(In, Out, Options) :-
    must_be(list, Options),
    must_be(atomic, Out),
    bnf_read_file(In, Grammar),
    bnf_problems(Grammar, Options, Problems),
    (   Problems == []
    ->  true
    ;   throw(error(tskmstr(grammar_errors(In, Problems)), _))
    ),
    option(module(Module), Options, tskmstr_parser),
    bnf_clauses(Grammar, Options, Clauses),
    Grammar = grammar(Rules),
    Rules = [rule(Start, _, _)|_],
    rule_pred_(Start, StartPred),
    StartCall =.. [StartPred, Tree],
    setup_call_cleanup(
        open(Out, write, S),
        (   option(tabled(true), Options)
        ->  write_tabled_module_(S, Module, In, Rules, StartCall, Tree,
                                 Clauses)
        ;   write_module_(S, Module, In, Options, StartCall, Tree, Clauses)
        ),
        close(S)).

write_module_(S, Module, In, Options, StartCall, Tree, Clauses) :-
    option(factored(F), Options, true),
    format(S, "/*  Generated by grammar/bnf2dcg.pl from ~w~n", [In]),
    format(S, "    (factored: ~w).  Do not edit: run make.~n*/~n", [F]),
    portray_clause(S, (:- module(Module, [tokens_tree/2]))),
    portray_clause(S, (:- use_module(library(lists), [memberchk/2]))),
    nl(S),
    portray_clause(S, (tokens_tree(Tokens, Tree) :-
                          phrase(StartCall, Tokens))),
    nl(S),
    forall(member(C, Clauses), portray_clause(S, C)).

% The tabled parser: tokens_parse_tabled(+Tokens, -Result), Result
% tree(Tree) or failure(Suffix, Expected): Suffix the tokens from the
% furthest one any derivation failed on, Expected the classes tried there.
% The nonterminals thread token positions (integers, so that a table is
% keyed by two small numbers, not by a list), the tokens being a term in a
% global variable; the furthest failure is another.  Both live for one
% call (run it in a thread of its own: see prolog/language/parser.pl).
write_tabled_module_(S, Module, In, Rules, StartCall, Tree, Clauses) :-
    format(S, "/*  Generated by grammar/bnf2dcg.pl from ~w~n", [In]),
    format(S, "    (tabled).  Do not edit: run make.~n*/~n", []),
    portray_clause(S, (:- module(Module, [tokens_parse_tabled/2]))),
    portray_clause(S, (:- use_module(library(lists),
                                      [memberchk/2, append/3]))),
    nl(S),
    forall(member(rule(N, _, _), Rules),
           ( rule_pred_(N, P),
             Spec =.. [P, first, _, _],
             portray_clause(S, (:- table Spec)) )),
    nl(S),
    StartCall =.. [SP, Tree],
    Call =.. [SP, Tree, 1, End],
    Toks = '$tskmstr_tokens',
    Far = '$tskmstr_furthest',
    forall(member(C,
                  [ (tokens_parse_tabled(Tokens, Result) :-
                        TokTerm =.. [tokens|Tokens],
                        length(Tokens, N0),
                        N1 is N0+1,
                        setup_call_cleanup(
                            ( nb_setval(Toks, TokTerm),
                              nb_setval(Far, f(0, [])) ),
                            tabled_result_(Tokens, N1, Result),
                            ( abolish_module_tables(Module),
                              nb_delete(Toks),
                              nb_delete(Far) ))),
                    (tabled_result_(Tokens, N1, Result) :-
                        (   Call,
                            (   End =:= N1
                            ->  true
                            ;   note_fail_(End, end_of_sentence),
                                fail
                            )
                        ->  Result = tree(Tree)
                        ;   nb_getval(Far, f(At, Cs)),
                            Skip is At-1,
                            length(Before, Skip),
                            append(Before, Suffix, Tokens),
                            sort(Cs, Expected),
                            Result = failure(Suffix, Expected)
                        )),
                    (tok_(Class, P, I0, I) :-
                        nb_getval(Toks, T),
                        (   arg(I0, T, P)
                        ->  I is I0+1
                        ;   note_fail_(I0, Class),
                            fail
                        )),
                    (dual_tok_(Class, W, I0, I) :-
                        nb_getval(Toks, T),
                        (   arg(I0, T, t(dual(W, Cs), _)),
                            memberchk(Class, Cs)
                        ->  I is I0+1
                        ;   note_fail_(I0, Class),
                            fail
                        )),
                    (note_fail_(I, Class) :-
                        nb_getval(Far, f(I1, Cs0)),
                        (   I > I1
                        ->  nb_setval(Far, f(I, [Class]))
                        ;   I =:= I1,
                            \+ memberchk(Class, Cs0)
                        ->  nb_setval(Far, f(I1, [Class|Cs0]))
                        ;   true
                        ))
                  ]),
           portray_clause(S, C)),
    nl(S),
    forall(member(C, Clauses), portray_clause(S, C)).

% ---------------------------------------------------------------- messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(grammar_errors(File, Problems)), _)) -->
    problems_lines_(Problems, File).
prolog:message(error(syntax_error(bnf(Line, What)), _)) -->
    [ 'BNF line ~w: '-[Line] ], bnf_syntax_(What).

problems_lines_([], _) --> [].
problems_lines_([problem(L, What)|Ps], File) -->
    [ '~w:~w: '-[File, L] ], problem_text_(What),
    (   { Ps == [] }
    ->  []
    ;   [ nl ], problems_lines_(Ps, File)
    ).

problem_text_(undefined(N)) --> [ 'undefined nonterminal ~w'-[N] ].
problem_text_(unused(N)) -->
    [ 'unused nonterminal ~w (not reachable from the start rule)'-[N] ].
problem_text_(left_recursive(N)) --> [ 'left recursion in ~w'-[N] ].
problem_text_(never_matches(N)) -->
    [ 'rule ~w can never match (no finite derivation)'-[N] ].
problem_text_(duplicate_rule(N)) --> [ 'rule ~w is defined twice'-[N] ].
problem_text_(unknown_class(C)) -->
    [ 'unknown terminal class ~w (not a token class)'-[C] ].
problem_text_(missing_label(N)) -->
    [ 'an alternative of ~w has no @label'-[N] ].
problem_text_(shared_label(Lab)) -->
    [ 'label @~w is used by more than one rule'-[Lab] ].

bnf_syntax_(unterminated_literal) --> [ 'unterminated "literal"' ].
bnf_syntax_(unknown_literal(A)) --> [ 'unknown literal token "~w"'-[A] ].
bnf_syntax_(unexpected_character(C)) --> [ 'unexpected character ~q'-[C] ].
bnf_syntax_(expected_rule_head) --> [ 'expected NAME ::=' ].
bnf_syntax_(empty_alternative) --> [ 'empty alternative' ].
bnf_syntax_(bad_label) --> [ '@ must be followed by a lower-case label' ].

% ---------------------------------------------------------------- main

main(Argv) :-
    argv_options(Argv, Positional, Opts),
    (   Positional = [In, Out]
    ->  true
    ;   format(user_error, "usage: bnf2dcg [--plain|--tabled] ~w~n",
               ['[--module=M] IN.bnf OUT.pl']),
        halt(2)
    ),
    (   option(plain(true), Opts)
    ->  F = false
    ;   F = true
    ),
    option(tabled(T), Opts, false),
    option(module(M), Opts, tskmstr_parser),
    catch(bnf_write_parser(In, Out, [factored(F), tabled(T), module(M)]), E,
          ( print_message(error, E), halt(1) )).

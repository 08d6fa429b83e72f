/*  Parsing a command line: scanner + the parser generated from
    grammar/tskmstr.bnf, with syntax errors that name the column.
*/
:- module(parser,
          [ parse_command/2,          % +Text, -Tree
            parse_command/3,          % +Text, -Tree, +Options
            parse_command_all/3,      % +Text, -Trees, +Options
            tokens_parse/3,           % +Tokens, -Tree, +Options
            normalise_tokens/3,       % +Tokens0, +Dict, -Tokens
            sentence_tokens/3,        % +Text, +Options, -Tokens
            word_suggestion/4,        % +Text, +Options, -Word, -Suggestion
            verbs_unit_kind/2,        % +Verbs, -Kind
            syntax_error_kind/2       % ?Error, ?Column
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(apply)).
:- use_module('../paths').
:- use_module(scanner).
:- use_module(dictionary).
:- use_module(tskmstr_gen(tskmstr_parser), []).
:- use_module(tskmstr_gen(tskmstr_parser_plain), []).
:- use_module(tskmstr_gen(tskmstr_parser_tabled), []).

/** <module> Command parser

The parse tree is built by the generated parser: alternative K of rule
NAME of grammar/tskmstr.bnf gives the term name_K(A1, ..., An) (lower case,
`-` as `_`), one argument per symbol; a word terminal gives its token kind
with the class the parser chose (`verb(open)` for the dual word open),
punctuation gives its token (`comma`, `period`, `'<'`).  See
doc/language.md.
*/

%!  parse_command(+Text, -Tree) is det.
%
%   As parse_command(Text, Tree, []).
%   @error as parse_command/3.
parse_command(Text, Tree) :-
    parse_command(Text, Tree, []).

%!  parse_command(+Text, -Tree, +Options) is det.
%
%   Scan and parse one command line.  The first parse of the depth-first
%   parser is taken (5.3.4: the thesis's parser also gave only the
%   first).  A missing final period is accepted.  Options:
%     dictionary(Dict)   the dictionary (default: default_dictionary/1)
%     parser(Which)      factored (default) or plain (unfactored)
%     search_limit(N)    inferences the depth-first parser may use
%                        (default 200000, about 10 ms; or infinite)
%
%   Depth-first search is exponential on some long sentences (a dozen
%   prepositional phrases followed by a mistake: 6.1 notes the same of
%   the thesis's parser).  When the search limit is reached, and to find
%   the column of a syntax error, the tabled parser generated from the
%   same grammar is used: polynomial, it gives a parse (not necessarily
%   the depth-first one) or the furthest token any derivation failed on.
%
%   The operator-English rewrites (normalise_tokens/3) come first; when
%   the rewritten sentence is a syntax error, the scanner's tokens as
%   written are parsed (a sentence of the grammar a rewrite spoils, say
%   'grab large, unfix'), and the rewritten sentence's error is raised
%   if that fails too.
%
%   @error syntax_error(unknown_word(Word, Column, Suggestion)),
%          syntax_error(illegal_character(Char, Column)) from the scanner
%   Columns are 0-based character offsets, as in the thesis's
%   t(verb(affix), 11).
%
%   @error type_error(list, Options), the errors of tokenize/3
%   @error syntax_error(unexpected(Found, Column, Expected)) when the
%          sentence is not in the grammar: Found is the word (or
%          punctuation token, or `end_of_sentence`) at Column, the first
%          token no derivation could consume, and Expected the ordered
%          set of token classes (and punctuation tokens, and
%          end_of_sentence) that could have stood there.
parse_command(Text, Tree, Options) :-
    sentence_tokens_(Text, Options, Raw, Tokens),
    catch(tokens_parse(Tokens, Tree, Options), E,
          grammar_tokens_parse_(E, Raw, Tokens, Tree, Options)).

% grammar_tokens_parse_(+Error, +Raw, +Tokens, -Tree, +Options): the
% operator-English rewrites (normalise_tokens/3) made a syntax error of
% Tokens; a sentence of the grammar as written (Raw, the scanner's
% tokens, say 'grab large, unfix ...' with grab an adjective's verb, 'roll
% off a jug then ...' with off a particle) is parsed as the grammar says.
% Otherwise Error, the error of the rewritten sentence, stands.
% Only the depth-first parser, within its search limit, reads Raw (not
% the tabled parser nor the repairs of tokens_parse/3: they are for the
% error of the rewritten sentence).
grammar_tokens_parse_(E, Raw, Tokens, Tree, _Options) :-
    (   E = error(syntax_error(_), _),
        Raw \== Tokens,
        catch(call_with_inference_limit(
                  tskmstr_parser:tokens_tree(Raw, Tree0), 200000, R),
              _, fail),
        R \== inference_limit_exceeded
    ->  Tree = Tree0
    ;   throw(E)
    ).

%!  sentence_tokens(+Text, +Options, -Tokens) is det.
%
%   The tokens the parser reads for Text: tokenize/3 with the dictionary
%   of Options, normalise_tokens/3, and a final period when the sentence
%   ends with neither `.` nor `?`.  An unknown word is the error of
%   tokenize/3 with a suggestion that fits the sentence (word_suggestion/4)
%   or `none`.
%   @error as parse_command/3 (the scanner's errors).
sentence_tokens(Text, Options, Tokens) :-
    sentence_tokens_(Text, Options, _, Tokens).

% sentence_tokens_(+Text, +Options, -Raw, -Tokens): Raw the tokens
% before normalise_tokens/3 (with the final period).
sentence_tokens_(Text, Options, Raw, Tokens) :-
    must_be(list, Options),
    options_dictionary_(Options, Dict),
    catch(tokenize_joined_(Text, Dict, Tokens0), E,
          unknown_word_(E, Text, Options)),
    normalise_(Tokens0, Dict, Tokens1),
    text_length_(Text, Len),
    final_period_(Tokens1, Len, Tokens),
    (   Tokens1 == Tokens0
    ->  Raw = Tokens
    ;   final_period_(Tokens0, Len, Raw)
    ).

options_dictionary_(Options, Dict) :-
    (   Options = [dictionary(Dict0)]   % the parse service's options
    ->  Dict = Dict0
    ;   option(dictionary(Dict), Options)
    ->  true
    ;   default_dictionary(Dict)
    ).

% The scanner's unknown-word error, its suggestion replaced by one that
% fits where the word stands.
unknown_word_(E, Text0, Options) :-
    (   E = error(syntax_error(unknown_word(W, Col, _)), Ctx)
    ->  (   Ctx = tokenized(Text)
        ->  true
        ;   Text = Text0
        ),
        (   catch(word_suggestion(Text, Options, W, S), _, fail)
        ->  true
        ;   S = none
        ),
        throw(error(syntax_error(unknown_word(W, Col, S)), _))
    ;   E = error(Formal, tokenized(_))
    ->  throw(error(Formal, _))
    ;   throw(E)
    ).

% tokenize_joined_(+Text, +Dict, -Tokens): tokenize/3, joining two words
% written apart that are one dictionary word (grasp point, t section,
% T-section: grasp_point, t_section) when the scanner stops at one of
% them.  The separator becomes `_`, so columns stay.
% The scanner runs leniently (an unknown word is a token), so that no
% suggestion is looked for before the words are joined.
tokenize_joined_(Text, Dict, Tokens) :-
    catch(tokenize_lenient(Text, Dict, Tokens0), E, true),
    (   var(E),
        memberchk(t(unknown(W), Col), Tokens0)
    ->  E1 = error(syntax_error(unknown_word(W, Col, none)), _)
    ;   var(E)
    ->  Tokens = Tokens0,
        E1 = none
    ;   E = error(syntax_error(illegal_character(Ch, _)), _),
        Ch \== '-'
    ->  % the first error in the text: an unknown word may come first
        catch(tokenize(Text, Dict, _), E2, true),
        (   var(E2)
        ->  E1 = E
        ;   E1 = E2
        )
    ;   E1 = E
    ),
    (   E1 == none
    ->  true
    ;   ( E1 = error(syntax_error(unknown_word(W1, Col1, _)), _)
        ; E1 = error(syntax_error(illegal_character('-', Col1)), _),
          W1 = '-'
        ),
        text_string_(Text, S),
        join_at_(S, Dict, W1, Col1, S1)
    ->  tokenize_joined_(S1, Dict, Tokens)
    ;   E1 = error(Formal, _)
    ->  throw(error(Formal, tokenized(Text)))
    ;   throw(E1)
    ).

text_string_(Text, S) :-
    (   is_list(Text)
    ->  atom_codes(A, Text),
        atom_string(A, S)
    ;   atom_string(Text, S)
    ).

% join_at_(+S, +Dict, +Word, +Col, -S1): the separator before or after
% Word (at Col; for '-', the hyphen itself) replaced by `_`, when the two
% words around it make a dictionary word.
join_at_(S, Dict, '-', Col, S1) :-
    !,
    sep_join_(S, Dict, Col, S1).
join_at_(S, Dict, W, Col, S1) :-
    split_at_(S, Dict, W, Col, S1),
    !.
join_at_(S, Dict, W, Col, S1) :-
    atom_length(W, L),
    (   Sep is Col-1
    ;   Sep is Col+L
    ),
    Sep >= 0,
    sub_string(S, Sep, 1, _, Sp),
    ( Sp == " " ; Sp == "-" ),
    sep_join_(S, Dict, Sep, S1),
    !.

reach_kind_(verb(reach)).
reach_kind_(dual(reach, _)).

% Two words written as one: a verb and its particle (pickup, putdown:
% pick up, put down), and an ordinal in figures (1st ... 5th: first ...
% fifth).  The words after move by the characters added.
split_at_(S, Dict, W, Col, S1) :-
    (   atom_concat(V, P, W),
        V \== '', P \== '',
        get_dict(V, Dict, VCs), memberchk(verb, VCs),
        get_dict(P, Dict, PCs), memberchk(adverb, PCs)
    ->  format(string(New), "~w ~w", [V, P]),
        atom_length(W, L),
        Start = Col
    ;   % wheres, whats: where is, what is (where's without the
        % apostrophe)
        atom_concat(Wh, s, W),
        get_dict(Wh, Dict, WhCs), memberchk(wh, WhCs)
    ->  format(string(New), "~w is", [Wh]),
        atom_length(W, L),
        Start = Col
    ;   memberchk(W, [st, nd, rd, th]),
        Col > 0,
        D is Col - 1,
        sub_string(S, D, 1, _, Digit),
        ordinal_figure_(Digit, Word),
        ( D =:= 0 -> true ; D0 is D - 1, sub_string(S, D0, 1, _, Sp),
                            \+ sub_atom('0123456789', _, _, _, Sp) ),
        atom_length(W, L0),
        L is L0 + 1,
        Start = D,
        New = Word
    ),
    sub_string(S, 0, Start, _, Pre),
    End is Start + L,
    sub_string(S, End, _, 0, Post),
    atomics_to_string([Pre, New, Post], S1).

ordinal_figure_("1", first).
ordinal_figure_("2", second).
ordinal_figure_("3", third).
ordinal_figure_("4", fourth).
ordinal_figure_("5", fifth).

sep_join_(S, Dict, Sep, S1) :-
    word_before_(S, Sep, A),
    Start is Sep+1,
    word_after_(S, Start, B),
    atomic_list_concat([A, '_', B], J0),
    downcase_atom(J0, J),
    get_dict(J, Dict, _),
    sub_string(S, 0, Sep, _, Pre),
    sub_string(S, Start, _, 0, Post),
    string_concat(Pre, "_", P1),
    string_concat(P1, Post, S1).

word_before_(S, End, W) :-
    End > 0,
    sub_string(S, 0, End, _, Pre),
    string_codes(Pre, Cs0),
    reverse(Cs0, Rs),
    word_prefix_(Rs, WRs),
    WRs \== [],
    reverse(WRs, WCs),
    atom_codes(W, WCs).

word_after_(S, Start, W) :-
    sub_string(S, Start, _, 0, Post),
    string_codes(Post, Cs),
    word_prefix_(Cs, WCs),
    WCs \== [],
    atom_codes(W, WCs).

word_prefix_([C|Cs], [C|Ws]) :-
    ( code_type(C, alnum) ; C == 0'_ ),
    !,
    word_prefix_(Cs, Ws).
word_prefix_(_, []).

text_length_(Text, Len) :-
    (   is_list(Text)
    ->  length(Text, Len)
    ;   string_length(Text, Len)
    ).

% A missing final period is supplied, at the column after the text; it
% is marked synthetic so that an error there reads "end of sentence".
final_period_(Tokens0, Len, Tokens) :-
    (   last(Tokens0, t(P, _)),
        ( P == period ; P == question )
    ->  Tokens = Tokens0
    ;   append(Tokens0, [t(period, end(Len))], Tokens)
    ).

%!  normalise_tokens(+Tokens0, +Dict, -Tokens) is det.
%
%   The operator-English rewrites done before parsing (doc/language.md,
%   "Operator English"), each keeping the column of its first word:
%
%     please, kindly, now, just            dropped (fillers)
%     can/could/would/will you             dropped at the start of a clause
%     ? after a polite request             the final period
%     after that, ;                        then (seq)
%     by before a number                   dropped (up by 2 inches)
%     N in (not before a noun phrase)      N inches
%     NOUN number N, NOUN N                the noun NOUNN (bolt number 2,
%                                          bolt 2: bolt2; the second only
%                                          when bolt2 is a word and no noun
%                                          follows: 'the bolt 2 inches')
%     left of, right of, in front of,      relpos(left_of), relpos(right_of),
%     to the left of, to the right of      relpos(in_front_of)
%     over, under, beneath                 relpos(above), relpos(below)
%     next to, nearest to, closest to,     relpos(beside)
%       near
%     to the left, to the right            left, right (directions)
%     to N mm above X                      N mm above X
%     N more inches, half an inch          N inches, 0.5 inch
%     a quarter turn, N turn               90 degrees, N*360 degrees
%     the first, the other (no noun)       the first one, the other one
%     X's Y, its Y                         the Y of X, the Y of it
%     's (otherwise)                       is (where's)
%     inside, let go of                    in, release
%     at once                              together (an adverb)
%     in a straight line                   straight (an adverb)
%     hand, disc, deg, rad                 gripper, disk, degrees, radians
%     grab                                 pick up
%     N m (metre, metres, meter, meters)   N*1000 mm
%     do it/that again                     error no_repeat(Col)
%     then at the end; a period inside     dropped; then
%       the line; first before a verb
%     a comma before the final . or ?      dropped
%   @error type_error(list, Tokens0), type_error(dict, Dict).
normalise_tokens(Tokens0, Dict, Tokens) :-
    must_be(list, Tokens0),
    must_be(dict, Dict),
    normalise_(Tokens0, Dict, Tokens).

% The tokens are looked at once (pass_mask_/3) for the phrase passes
% they trigger (phrase_pass/2).
normalise_(Tokens00, Dict, Tokens) :-
    pass_mask_(Tokens00, 0, Mask),
    (   Mask == 0                       % no phrase pass triggered
    ->  Tokens0 = Tokens00
    ;   run_passes_(Mask, Tokens00, Tokens0)
    ),
    (   Tokens0 = [t(comma, _)|_]
    ->  norm_(Tokens0, Dict, sentence, false, Tokens1),
        by_feature_(Tokens1, Tokens)
    ;   has_special_(Tokens0)
    ->  norm_(Tokens0, Dict, sentence, false, Tokens1),
        by_feature_(Tokens1, Tokens)
    ;   Tokens = Tokens0                % nothing to rewrite: the fast path
    ).

% coordinates_(+Tokens0, -Tokens): a position in words (issue 13) is
% the vector with its unit (the template f(mm, [dim3(X, Y, Z)]),
% doc/templates.md):
%   x X [,] y Y [,] [and] z Z UNIT    (also x X y Y: a point of the table)
%   X, Y, Z UNIT and X Y Z UNIT       after to, into, onto, at
%   position X Y Z UNIT
%   xyz(X, Y, Z) UNIT, (X, Y, Z) UNIT the vector with its unit
% UNIT a length: mm, cm, inches (metres: the numbers in mm); each
% becomes `coord(UNIT) ( X , Y , Z )` (NOUN ::= coord VECTOR).  Without a
% unit the words forms are refused, syntax_error(position_unit(Numbers,
% Col)): "(500, 0, 300) in what unit? ..." (a vector in brackets without
% a unit keeps the thesis's inches).
coordinates_(Tokens0, Tokens) :-
    (   (   memberchk(t(fixed(x), _), Tokens0)
        ;   memberchk(t(coord(_), _), Tokens0)
        ;   memberchk(t(real(_), _), Tokens0),
            coordinate_likely_(Tokens0)
        )
    ->  coords_(Tokens0, none, Tokens)
    ;   Tokens = Tokens0
    ).

% coordinate_likely_(+Tokens): a coordinate phrase may start in Tokens:
% x, a coord word (position), or a number followed by a number or by a
% comma and a number (one scan; most sentences pass at once).
coordinate_likely_([t(K, _)|Ts]) :-
    (   coordinate_start_(K, Ts)
    ->  true
    ;   coordinate_likely_(Ts)
    ).

coordinate_start_(fixed(x), _).
coordinate_start_(coord(_), _).
coordinate_start_(real(_), [t(real(_), _)|_]).
coordinate_start_(real(_), [t(comma, _), t(real(_), _)|_]).

coords_([], _, []).
coords_([T|Ts0], Prev, Tokens) :-
    (   coordinate_phrase_(T, Ts0, Prev, C, Ns, Rest0)
    ->  (   position_unit_(Rest0, Unit, Factor, Rest)
        ->  maplist([N, M]>>(M is N * Factor), Ns, Ms),
            vector_tokens_(Ms, C, Vec),
            Unit = t(noun(U), _),
            append([t(coord(U), C)|Vec], Rest1, Tokens),
            coords_(Rest, none, Rest1)
        ;   throw(error(syntax_error(position_unit(Ns, C)), _))
        )
    ;   (   T = t(coord(_), C),
            Ts0 = [t(LP, _)|_],
            VTs0 = Ts0
        ;   T = t(LP, C),
            VTs0 = [T|Ts0]
        ),
        memberchk(LP, ['(', '<', '{']),
        append(VecTs, [t(RP, _)|Rest0], VTs0),
        memberchk(RP, [')', '>', '}']),
        \+ ( member(t(K, _), VecTs), \+ vector_kind_(K) ),
        position_unit_(Rest0, t(noun(U), _), Factor, Rest)
    ->  % xyz(400, 0, 300) mm, (400, 0, 300) mm: the vector with its
        % unit, the unit's coordinate word before it
        include([t(real(_), _)]>>true, VecTs, NTs),
        findall(M, (member(t(real(N), _), NTs), M is N * Factor), Ms),
        vector_tokens_(Ms, C, Vec),
        coords_(Rest, none, Rest1),
        append([t(coord(U), C)|Vec], Rest1, Tokens)
    ;   Tokens = [T|Tokens1],
        T = t(K, _),
        coords_(Ts0, K, Tokens1)
    ).

vector_kind_(real(_)).
vector_kind_(comma).
vector_kind_('(').
vector_kind_('<').
vector_kind_('{').

% coordinate_phrase_(+Token, +Rest0, +PrevKind, -Col, -Numbers, -Rest)
coordinate_phrase_(t(fixed(x), C), Ts0, _, C, Ns, Rest) :-
    Ts0 = [t(real(X), _)|Ts1],
    coord_sep_(Ts1, [t(fixed(y), _), t(real(Y), _)|Ts2]),
    (   coord_sep_(Ts2, [t(fixed(z), _), t(real(Z), _)|Rest])
    ->  Ns = [X, Y, Z]
    ;   Ns = [X, Y],
        Rest = Ts2
    ).
coordinate_phrase_(t(coord(position), C), [t(real(X), _)|Ts1], _, C,
                   [X, Y, Z], Rest) :-
    three_numbers_(Ts1, X, Y, Z, Rest, _).
coordinate_phrase_(t(real(X), C), Ts1, Prev, C, [X, Y, Z], Rest) :-
    ( Prev = goal(_) ; Prev == locative(at) ),
    three_numbers_(Ts1, X, Y, Z, Rest, _).

three_numbers_(Ts1, _, Y, Z, Rest, Commas) :-
    (   Ts1 = [t(comma, _), t(real(Y), _)|Ts2]
    ->  Ts2 = [t(comma, _), t(real(Z), _)|Rest],
        Commas = true
    ;   Ts1 = [t(real(Y), _), t(real(Z), _)|Rest],
        Commas = false
    ).

coord_sep_([t(comma, _), t(coordconj(and), _)|Ts], Ts) :- !.
coord_sep_([t(comma, _)|Ts], Ts) :- !.
coord_sep_([t(coordconj(and), _)|Ts], Ts) :- !.
coord_sep_(Ts, Ts).

% position_unit_(+Tokens, -UnitToken, -Factor, -Rest): a length unit
% first in Tokens (metres given in mm).
position_unit_([t(noun(U), C)|Rest], Unit, Factor, Rest) :-
    (   metre_(U)
    ->  Unit = t(noun(mm), C),
        Factor = 1000
    ;   length_unit_word_(U)
    ->  Unit = t(noun(U), C),
        Factor = 1
    ).

length_unit_word_(U) :-
    memberchk(U, [mm, millimetre, millimetres, millimeter, millimeters, cm,
                  centimetre, centimetres, centimeter, centimeters, inch,
                  inches]).

vector_tokens_([N|Ns], C, [t('(', C), t(real(N), C)|Ts]) :-
    foldl([M, T0, T]>>(T0 = [t(comma, C), t(real(M), C)|T]), Ns, Ts, Tail),
    Tail = [t(')', C)].

% on_top_of_(+Tokens0, -Tokens): `on top of X` (top without an article)
% is the idiom for onto X (issue 13: put the nut on top of bolt2; X's
% approach feature, doc/world.md, the top when X's type has one), and
% after is, are or not (is the nut on top of bolt2?, if ... is on top
% of X) the locative on X.  `the top of X` still names the feature.
on_top_of_(Tokens0, Tokens) :-
    (   memberchk(t(noun(top), _), Tokens0)
    ->  top_of_(Tokens0, false, Tokens)
    ;   Tokens = Tokens0
    ).

% Be: the clause so far has is, are ... or a wh word (a condition or a
% question), until a comma, a period or then.
top_of_([], _, []).
top_of_([T|Ts0], Be, [T1|Ts]) :-
    T = t(K, C),
    (   memberchk(K, [locative(on), goal(onto), goal(to)]),
        Ts0 = [t(noun(top), _), t(locative(of), _)|Ts1]
    ->  (   Be == true
        ->  T1 = t(locative(on), C)
        ;   T1 = t(goal(onto), C)
        ),
        top_of_(Ts1, Be, Ts)
    ;   T1 = T,
        (   be_kind_(K)
        ->  Be1 = true
        ;   memberchk(K, [comma, period, seq(_), semicolon])
        ->  Be1 = false
        ;   Be1 = Be
        ),
        top_of_(Ts0, Be1, Ts)
    ).

be_kind_(auxverb(_)).
be_kind_(dual(_, Cs)) :- memberchk(auxverb, Cs).
be_kind_(wh(_)).

% gripper_units_(+Tokens0, -Tokens): the gripper's only unit is its
% units (issue 13): a number with no unit after open or close (the
% clause's verb) is that many units, `close gripper by 5`, `open the
% gripper 30` (a distance keeps asking `10 what?`).
gripper_units_(Tokens0, Tokens) :-
    (   memberchk(t(real(_), _), Tokens0),
        (   memberchk(t(verb(close), _), Tokens0)
        ;   memberchk(t(dual(open, _), _), Tokens0)
        )
    ->  grip_units_(Tokens0, none, Tokens)
    ;   Tokens = Tokens0
    ).

% Verb: the clause's verb is open or close; Prev the token kind before
% (by skipped): the number must follow the gripper (or it, them).
grip_units_(Ts0, Verb, Ts) :-
    grip_units_(Ts0, Verb, none, Ts).

grip_units_([], _, _, []).
grip_units_([T|Ts0], Verb, Prev, [T|Ts]) :-
    T = t(K, C),
    (   gripper_verb_token_(K, V)
    ->  Verb1 = V
    ;   verb_token_(T)
    ->  Verb1 = none
    ;   Verb1 = Verb
    ),
    (   K = real(_),
        Verb1 \== none,
        gripper_word_(Prev),
        \+ ( Ts0 = [t(NK, _)|_], unit_follows_(NK) )
    ->  Ts = [t(noun(units), C)|Ts1]
    ;   Ts = Ts1
    ),
    (   K == fixed(by)
    ->  Prev1 = Prev
    ;   Prev1 = K
    ),
    grip_units_(Ts0, Verb1, Prev1, Ts1).

gripper_word_(noun(W)) :- memberchk(W, [gripper, hand, jaws, jaw, tool]).
gripper_word_(pronoun(P)) :- memberchk(P, [it, them]).
gripper_word_(dual(W, Cs)) :-
    memberchk(noun, Cs),
    gripper_word_(noun(W)).

gripper_verb_token_(verb(close), close).
gripper_verb_token_(dual(open, Cs), open) :-
    memberchk(verb, Cs).

unit_follows_(noun(_)).
unit_follows_(plural(_)).
unit_follows_(dual(_, Cs)) :- memberchk(noun, Cs).
unit_follows_(fixed(_)).
unit_follows_(locative(in)).

%!  phrase_pass(?Pass, ?Triggers) is nondet.
%
%   The table of the rewrites of whole phrases that come before the
%   token rewrites (norm_/5), in the order they run: the position in
%   words (coordinates_/2), the gripper's units, on top of, the
%   instrument, in the middle of, then nearness and between in a
%   command.  Pass names a predicate Pass(+Tokens0, -Tokens) of this
%   module.  Triggers is a list of groups of token kinds: Pass can
%   change the tokens only when they hold a kind of each group (its own
%   guard tests for them, and may ask more: coordinates_/2 a number
%   next to another).
%
%   normalise_/3 looks at the tokens once (pass_mask_/3: each token's
%   kind looked up in pass_trigger_/2, the groups it is in as the bits
%   of an integer) and runs only the passes triggered, in the table's
%   order.  Most sentences trigger none.  No pass puts in a kind that
%   triggers a pass after it and was not there before (coordinates_/2
%   writes numbers only where there were numbers; the others add units,
%   onto, on, relpos words or take tokens out), so the tokens are
%   looked at once for all; tests/language/test_operator.pl compares
%   the dispatch with every pass run (phrase_pass_/2).
%
%   pass_trigger_/2 (one clause a kind: the bits of the groups it is
%   in) and phrase_pass_at_/3 (the bit of a pass's first group, the
%   pass, the bits of its other groups) are compiled from this table
%   when the module loads; two trigger kinds that unify without being
%   variants are refused then (a token would set the bits of one only).

phrase_pass(coordinates_,   [[fixed(x), coord(_), real(_)]]).
phrase_pass(gripper_units_, [[real(_)], [verb(close), dual(open, _)]]).
phrase_pass(on_top_of_,     [[noun(top)]]).
phrase_pass(instrument_,    [[fixed(with), fixed(using)]]).
phrase_pass(in_the_middle_, [[adjective(middle)]]).
phrase_pass(nearness_,      [[fixed(near), fixed(nearest), fixed(closest),
                              fixed(between)]]).

% Bit I (0-based, the table's order) is pass I's first group; the other
% groups take the bits after them.
phrase_pass_clauses_(Clauses) :-
    findall(P-Gs, phrase_pass(P, Gs), PGs),
    length(PGs, N),
    foldl(pass_bits_, PGs, Passes, s(0, N, []), s(_, _, KBs0)),
    findall(phrase_pass_at_(I, P, Need), member(p(I, P, Need), Passes),
            At),
    reverse(KBs0, KBs),
    trigger_clauses_(KBs, Triggers),
    mask_clauses_(Triggers, Walk),
    LeadMask is (1 << N) - 1,
    append([[pass_lead_mask_(LeadMask)], At, Triggers, Walk], Clauses).

mask_clauses_(Triggers, Walk) :-
    findall((pass_mask_([t(K, _)|Ts], M0, M) :-
                 !,
                 pass_mask_(Ts, M0 \/ B, M)),
            member(pass_trigger_(K, B), Triggers),
            Hits),
    append([[pass_mask_([], M, M)], Hits,
            [(pass_mask_([_|Ts], M0, M) :- pass_mask_(Ts, M0, M))]], Walk).

% pass_bits_(+Pass-Groups, -p(I, Pass, Need), +S0, -S): S is
% s(Index, NextBit, KindBits): the pass's first group has bit Index,
% each other group the next free bit above the lead bits (Need, or-ed).
pass_bits_(P-[G|Gs], p(I, P, Need), s(I, Next0, KBs0), s(I1, Next, KBs)) :-
    I1 is I + 1,
    B is 1 << I,
    group_kinds_(G, B, KBs0, KBs1),
    foldl(group_bits_, Gs, n(0, Next0, KBs1), n(Need, Next, KBs)).

group_bits_(G, n(Need0, Next0, KBs0), n(Need, Next, KBs)) :-
    B is 1 << Next0,
    Need is Need0 \/ B,
    Next is Next0 + 1,
    group_kinds_(G, B, KBs0, KBs).

group_kinds_([], _, KBs, KBs).
group_kinds_([K|Ks], B, KBs0, KBs) :-
    group_kinds_(Ks, B, [K-B|KBs0], KBs).

% trigger_clauses_(+KindBits, -Clauses): one pass_trigger_(Kind, Mask)
% a kind (variants merged, their bits or-ed); kinds that unify but are
% not variants are an error.
trigger_clauses_([], []).
trigger_clauses_([K-B0|KBs0], [pass_trigger_(K, B)|Cs]) :-
    same_kind_(KBs0, K, B0, B, KBs),
    (   member(K2-_, KBs),
        K2 = K
    ->  domain_error(separate_trigger_kinds, K-K2)
    ;   true
    ),
    trigger_clauses_(KBs, Cs).

% same_kind_(+KindBits0, +Kind, +Bits0, -Bits, -KindBits): Bits0 or-ed
% with the bits of Kind's variants in KindBits0, KindBits the others.
same_kind_([], _, B, B, []).
same_kind_([K1-B1|KBs0], K, B0, B, KBs) :-
    (   K1 =@= K
    ->  B2 is B0 \/ B1,
        same_kind_(KBs0, K, B2, B, KBs)
    ;   KBs = [K1-B1|KBs1],
        same_kind_(KBs0, K, B0, B, KBs1)
    ).

:- phrase_pass_clauses_(Clauses),
   compile_aux_clauses(Clauses).

% pass_mask_(+Tokens, +Mask0, -Mask): Mask0 or-ed with the bits of the
% groups the kinds of Tokens are in, as an expression (0 when no token
% triggers anything; evaluated once, by run_passes_/3).  Its clauses
% are made from pass_trigger_/2 (mask_clauses_/2): one a trigger kind,
% the token in its head, before the one for any other token (or
% anything not t/2), so that a token costs one call.

% run_passes_(+Mask, +Tokens0, -Tokens): the passes whose groups all
% have a bit in Mask, in the table's order (the lowest lead bit first).
run_passes_(M0, Ts0, Ts) :-
    M is M0,
    pass_lead_mask_(L),
    Leads is M /\ L,
    run_passes_(Leads, M, Ts0, Ts).

run_passes_(0, _, Ts, Ts) :-
    !.
run_passes_(Leads, M, Ts0, Ts) :-
    I is lsb(Leads),
    phrase_pass_at_(I, P, Need),
    (   M /\ Need =:= Need
    ->  call(P, Ts0, Ts1)
    ;   Ts1 = Ts0
    ),
    Leads1 is Leads /\ \ (1 << I),
    run_passes_(Leads1, M, Ts1, Ts).

% phrase_pass_(+Tokens0, -Tokens): every pass of the table, in order,
% each whether triggered or not (what normalise_/3's dispatch must
% equal; tests/language/test_operator.pl compares them).
phrase_pass_(Tokens0, Tokens) :-
    findall(P, phrase_pass(P, _), Ps),
    foldl(call_pass_, Ps, Tokens0, Tokens).

call_pass_(P, Tokens0, Tokens) :-
    call(P, Tokens0, Tokens).

% in_the_middle_(+Tokens0, -Tokens): the N in the middle of X is the
% middle N of X (the hole in the middle of the plate: the middle hole of
% the plate, doc/templates.md "Spatial order").
in_the_middle_(Tokens0, Tokens) :-
    (   memberchk(t(adjective(middle), _), Tokens0),
        append(Before, [t(article(A), CA), t(NK, CN), t(locative(in), _),
                        t(article(the), _), t(adjective(middle), CM),
                        t(locative(of), CO)|After], Tokens0),
        noun_token_(t(NK, CN))
    ->  in_the_middle_(After, After1),
        append(Before, [t(article(A), CA), t(adjective(middle), CM),
                        t(NK, CN), t(locative(of), CO)|After1], Tokens)
    ;   Tokens = Tokens0
    ).

% instrument_(+Tokens0, -Tokens): with (using) the gripper, its hand,
% the robot, the arm: the gripper is the only tool, so the phrase says
% nothing more and is left out (pick up the nut with the gripper).  With
% anything else it stays, and the sentence does not parse at `with`.
instrument_(Tokens0, Tokens) :-
    (   instrument_word_(Tokens0),
        append(Before, [t(fixed(W), _)|After0], Tokens0),
        memberchk(W, [with, using]),
        instrument_np_(After0, After)
    ->  instrument_(After, After1),
        append(Before, After1, Tokens)
    ;   Tokens = Tokens0
    ).

instrument_word_(Ts) :-
    (   memberchk(t(fixed(with), _), Ts)
    ->  true
    ;   memberchk(t(fixed(using), _), Ts)
    ).

instrument_np_(Ts0, Ts) :-
    (   Ts0 = [t(article(_), _)|Ts1]
    ->  true
    ;   Ts1 = Ts0
    ),
    Ts1 = [t(K, _)|Ts],
    (   K = noun(N) ; K = dual(N, Cs), memberchk(noun, Cs) ),
    memberchk(N, [gripper, hand, robot, arm, tool]).

% nearness_(+Tokens0, -Tokens): in a command, nearest to, closest to
% and near (the fixed words of the measuring questions: which bolt is
% closest to the plate?) are relpos(beside): 'pick up the bolt nearest
% to the nut' (semantics.pl reads it as the bolt nearest to the nut).
% A question (its first word a wh word or is, are ...) keeps them.
% Also between X and Y (what is the distance between X and Y? keeps
% it): the goals `between X` `between Y`, one after the other (GOALS ::=
% ONEGOAL GOALS: one plan, not one command per goal); the executor takes
% their midpoint (doc/templates.md).
nearness_(Tokens0, Tokens) :-
    (   Tokens0 = [t(K, _)|_],
        ( K = wh(_) ; K = auxverb(_) ; K = dual(_, [auxverb|_]) )
    ->  Tokens = Tokens0
    ;   (   memberchk(t(fixed(near), _), Tokens0)
        ;   memberchk(t(fixed(nearest), _), Tokens0)
        ;   memberchk(t(fixed(closest), _), Tokens0)
        ;   memberchk(t(fixed(between), _), Tokens0)
        )
    ->  nearness_tokens_(Tokens0, Tokens)
    ;   Tokens = Tokens0
    ).

nearness_tokens_([], []).
nearness_tokens_([T|Ts0], [T1|Ts]) :-
    (   T = t(fixed(between), C),
        Ts0 = [First|_],
        np_start_(First),
        append(NP1, [t(coordconj(and), CA)|Rest], Ts0),
        NP1 \== [],
        \+ ( member(t(K, _), NP1), ends_noun_phrase_(K) ),
        Rest = [Second|_],
        np_start_(Second)
    ->  T1 = t(relpos(between), C),
        append(NP1, [t(relpos(between), CA)|Rest], Ts1),
        nearness_tokens_(Ts1, Ts)
    ;   T = t(fixed(W), C),
        memberchk(W, [nearest, closest]),
        Ts0 = [t(goal(to), _)|Ts1]
    ->  T1 = t(relpos(beside), C),
        nearness_tokens_(Ts1, Ts)
    ;   T = t(fixed(near), C),
        \+ Ts0 = [t(goal(to), _)|_]
    ->  T1 = t(relpos(beside), C),
        nearness_tokens_(Ts0, Ts)
    ;   T1 = T,
        nearness_tokens_(Ts0, Ts)
    ).

% by_feature_(+Tokens0, -Tokens): X by its F, X by the F (pick up the
% disk by its grasp point; its F is already the F of it): the F of X,
% the noun phrase X moved after `of` (a particle between X and by
% stays after it: pick the disk up by its grasp point).
by_feature_(Tokens0, Tokens) :-
    (   memberchk(t(fixed(by), _), Tokens0),
        append(Before, [t(fixed(by), CB), t(article(the), _), t(FK, CF)
                        |After0], Tokens0),
        noun_token_(t(FK, CF)),
        (   After0 = [t(locative(of), _), t(pronoun(it), _)|After]
        ->  true
        ;   After = After0
        ),
        append(Pre0, Particles, Before),
        forall(member(t(PK, _), Particles), PK = adverb(_)),
        noun_phrase_end_(Pre0, Pre, NP),
        NP = [t(_, CN)|_]
    ->  by_feature_(After, After1),
        append([Pre, [t(article(the), CN), t(FK, CN), t(locative(of), CB)],
                NP, Particles, After1], Tokens)
    ;   Tokens = Tokens0
    ).

% noun_phrase_end_(+Tokens, -Pre, -NP): Tokens end with the noun phrase
% NP (an article or quantifier, adjectives, a noun): Pre ++ NP.
noun_phrase_end_(Tokens, Pre, NP) :-
    append(Pre1, [N], Tokens),
    (   noun_token_(N)
    ->  true
    ;   N = t(pronoun(_), _)
    ),
    np_lead_(Pre1, Pre, Lead),
    append(Lead, [N], NP).

np_lead_(Tokens, Pre, Lead) :-
    (   append(Pre1, [T], Tokens),
        T = t(K, _),
        ( K = adjective(_) ; K = dual(_, Cs), memberchk(adjective, Cs) )
    ->  np_lead_(Pre1, Pre, Lead1),
        append(Lead1, [T], Lead)
    ;   append(Pre, [T], Tokens),
        T = t(K, _),
        ( K = article(_) ; K = quant(_) )
    ->  Lead = [T]
    ;   Pre = Tokens,
        Lead = []
    ).

% has_special_(+Tokens): a rewrite may start somewhere in Tokens (a
% superset of the places norm_/5 rewrites, looking two tokens ahead).
has_special_([t(K, _)|Ts]) :-
    (   Ts = [t(NK, _)|Ts1]
    ->  (   Ts1 = [t(NNK, _)|_]
        ->  true
        ;   NNK = none
        )
    ;   NK = none,
        NNK = none
    ),
    (   special_(K, NK),
        likely_(K, NK, NNK)
    ->  true
    ;   has_special_(Ts)
    ).

% likely_(+Kind, +Next, +NextNext): refines special_/2 for the common
% tokens, so that most sentences take the fast path ('to the hole',
% 'the box 5 inches', 'the blue box' rewrite nothing).
likely_(goal(to), article(the), NNK) :-
    !,
    NNK = adverb(_).
likely_(locative(in), article(a), NNK) :-
    !,
    NNK = adverb(straight).
likely_(noun(W), real(_), NNK) :-
    !,
    (   synonym_(noun(W), _)
    ->  true
    ;   \+ noun_kind_next_(NNK)
    ).
likely_(dual(_, _), real(_), NNK) :-
    !,
    \+ noun_kind_next_(NNK).
likely_(article(the), adjective(A), _) :-
    !,
    memberchk(A, [first, second, third, fourth, fifth, last, other]).
likely_(relpos(W), _, _) :-
    !,
    relpos_synonym_(W, _).
likely_(_, _, _).

noun_kind_next_(noun(_)).
noun_kind_next_(plural(_)).
noun_kind_next_(dual(_, Cs)) :- memberchk(noun, Cs).

% norm_(+Tokens0, +Dict, +Start, +Polite, -Tokens): Start is `sentence`
% at the first word, `seq` after a then, `clause` at the start of another
% clause, else `false`.
norm_([], _, _, _, []).
norm_([T|Ts0], D, Start, Polite, Tokens) :-
    T = t(K, C),
    (   Ts0 = [t(NK, _)|_]
    ->  true
    ;   NK = none
    ),
    (   (   special_(K, NK)
        ->  true
        ;   K == comma,
            ( Start == seq ; Start == sentence )
        ),
        norm_step_(K, C, Ts0, D, Start, Polite, Ts1, Polite1)
    ->  norm_(Ts1, D, Start, Polite1, Tokens)
    ;   Tokens = [T|Tokens1],
        clause_start_(T, Start1),
        norm_(Ts0, D, Start1, Polite, Tokens1)
    ).

% special_(?Kind, ?NextKind): a rewrite may start at a token of Kind
% followed by one of NextKind (`none` at the end).  Indexed, so the
% other tokens pass at once.
special_(filler(_), _).
special_(modal(_), addressee(_)).
special_(seq(_), _).
special_(comma, period).
special_(comma, question).
special_(comma, filler(_)).
special_(comma, fixed(thank)).
special_(adjective(first), _).
special_(adjective(next), goal(to)).
special_(question, none).
special_(period, NK) :- NK \== none.
special_(fixed(_), _).
special_(semicolon, _).
special_(apostrophe_s, _).
special_(relpos(_), _).
special_(adverb(left), _).
special_(adverb(right), _).
special_(adverb(back), adverb(_)).
special_(adverb(off), NK) :- NK \== none.
special_(pronoun(that), auxverb(_)).
special_(wh(which), auxverb(_)).
special_(pronoun(that), dual(_, _)).
special_(pronoun(that), noun(one)).
special_(wh(which), dual(_, _)).
special_(goal(to), article(the)).
special_(article(a), fixed(quarter)).
special_(article(the), adjective(_)).
special_(article(the), adverb(_)).
special_(adjective(first), fixed(_)).
special_(adjective(last), fixed(_)).
special_(real(_), verb(turn)).
special_(goal(to), real(_)).
special_(real(_), locative(in)).
special_(real(_), fixed(_)).
special_(noun(_), NK) :- noun_next_(NK).
special_(noun(W), _) :- synonym_(noun(W), _).
special_(verb(W), _) :- synonym_(verb(W), _).
special_(verb(W), _) :- phrasal_synonym_(W, _, _).
special_(real(_), noun(U)) :- metre_(U).
special_(dual(_, _), NK) :- noun_next_(NK).
special_(locative(in), fixed(front)).
special_(wh(which), locative(of)).
special_(article(the), fixed(_)).
special_(locative(in), article(a)).
special_(auxverb(do), pronoun(_)).
special_(auxverb(_), fixed(anything)).
special_(auxverb(_), fixed(something)).
special_(dual(_, _), fixed(anything)).
special_(dual(_, _), fixed(something)).
special_(locative(at), adverb(once)).

% A token after which a noun phrase has ended.
ends_noun_phrase_(period).
ends_noun_phrase_(question).
ends_noun_phrase_(coordconj(_)).
ends_noun_phrase_(seq(_)).
ends_noun_phrase_(locative(_)).
ends_noun_phrase_(goal(_)).
ends_noun_phrase_(relpos(_)).

% Words the rest of the system knows by another name; metres are
% millimetres (2 m: 2000 mm).
synonym_(noun(hand), noun(gripper)).
synonym_(noun(disc), noun(disk)).
synonym_(noun(deg), noun(degrees)).
synonym_(noun(degs), noun(degrees)).
synonym_(noun(rad), noun(radians)).
synonym_(noun(rads), noun(radians)).

% Verbs that mean a verb and its particle: grab X is pick up X (the
% gripper takes the part and lifts it, not grasp alone).
phrasal_synonym_(grab, pick, up).

metre_(m).
metre_(metre).
metre_(metres).
metre_(meter).
metre_(meters).

noun_next_(apostrophe_s).
noun_next_(real(_)).
noun_next_(fixed(number)).

% norm_step_(+Kind, +Col, +Rest0, +Dict, +Start, +Polite0, -Rest,
% -Polite): the tokens to go on with, from this one.
norm_step_(filler(_), _, Ts, _, _, _, Ts, true) :-
    !.
norm_step_(fixed(thank), _, [t(addressee(_), _)|Ts], _, _, _, Ts, true) :-
    !.
% 'can you reach X?' asks whether the arm reaches X (a question, not a
% polite command): can you is kept before reach.
norm_step_(modal(_), _, [t(addressee(_), _), t(V, _)|_], _, _, _, _, _) :-
    reach_kind_(V),
    !,
    fail.
norm_step_(modal(_), _, [t(addressee(_), _)|Ts], _, Start, _, Ts, true) :-
    Start \== false,
    !.
% I'd like you to, I would like you to, I want you to, I need you to at
% the start of a clause: dropped (a polite request, as please).
norm_step_(fixed(i), _, Ts0, _, Start, _, Ts, true) :-
    Start \== false,
    polite_lead_(Ts0, Ts),
    !.
norm_step_(seq(_), _, Ts, _, Start, P, Ts, P) :-
    ( Start == sentence ; Start == seq ),
    !.
norm_step_(comma, _, Ts, _, Start, P, Ts, P) :-
    (   ( Start == seq ; Start == sentence )
    ->  true
    ;   skip_fillers_(Ts, [t(F, _)]),
        ( F == period ; F == question )
    ),
    !.
norm_step_(adjective(first), _, Ts, _, Start, P, Ts, P) :-
    Start \== false,
    Ts = [Next|_],
    verb_token_(Next),
    !.
norm_step_(question, C, [], _, _, true, [t(period, C)], true) :-
    !.
% A relative clause of place: 'the bolt that is in slot 2', 'the bolts
% which are on the pallet': the locative describes the noun (that is,
% which are ... dropped).
norm_step_(K, _, [t(BeK, _), Next|Ts], _, Start, P, [Next|Ts], P) :-
    Start == false,
    ( K == pronoun(that) ; K == wh(which) ),
    ( BeK = auxverb(Be) ; BeK = dual(Be, _) ),
    memberchk(Be, [is, are]),
    Next = t(NK, _),
    ( NK = locative(_) ; NK = relpos(_) ),
    !.
% 'back up 25 mm', 'back off 2 inches' at the start of a clause: move
% back (towards the robot).
norm_step_(adverb(back), C, [t(adverb(U), _)|Ts], D, Start, P,
           [t(Kind, C), t(adverb(back), C)|Ts], P) :-
    Start \== false,
    memberchk(U, [up, off]),
    word_kind_(D, move, Kind),
    !.
norm_step_(period, C, Ts, _, _, P, [t(seq(then), C)|Ts], P) :-
    Ts = [_|_],
    !.
norm_step_(K, C, Ts0, D, _, P, [T1|Ts1], P) :-
    rewrite_(K, C, Ts0, D, T1, Ts1).

polite_lead_([t(modal(would), _), t(fixed(like), _), t(addressee(_), _),
              t(goal(to), _)|Ts], Ts).
polite_lead_([t(fixed(W), _), t(addressee(_), _), t(goal(to), _)|Ts],
             Ts) :-
    memberchk(W, [want, need]).

skip_fillers_([t(filler(_), _)|Ts0], Ts) :-
    !,
    skip_fillers_(Ts0, Ts).
skip_fillers_([t(fixed(thank), _), t(addressee(_), _)|Ts0], Ts) :-
    !,
    skip_fillers_(Ts0, Ts).
skip_fillers_(Ts, Ts).

clause_start_(t(K, _), S) :-
    (   start_kind_(K, S0)
    ->  S = S0
    ;   S = false
    ).

start_kind_(comma, clause).
start_kind_(period, clause).
start_kind_(semicolon, clause).
start_kind_(coordconj(_), clause).
start_kind_(seq(_), seq).

% scaled_(+N, +Factor, +Unit, -R): R is N * Factor; a product beyond a
% float (1.0e308 m) is refused naming the number (issue 17: it was an
% evaluation_error(float_overflow)); the message is primitive_forms.pl's.
scaled_(N, F, _Unit, R) :-
    catch(R is N * F, error(evaluation_error(_), _), fail),
    !.
scaled_(N, _, Unit, _) :-
    throw(error(tskmstr(bad_quantity(too_large(N, Unit))), _)).

verb_token_(t(verb(_), _)).
verb_token_(t(dual(_, Cs), _)) :- memberchk(verb, Cs).

% rewrite_(+Kind, +Col, +Rest0, +Dict, -Token1, -Rest): one rewrite at the
% token t(Kind, Col) (clauses indexed on Kind).
rewrite_(fixed(after), C, [t(pronoun(that), _)|Ts], _, t(seq(then), C),
         Ts).
% 'that one' (issue 13, one-anaphora) is the pronoun that.
rewrite_(pronoun(that), C, [t(noun(one), _)|Ts], _, t(pronoun(that), C),
         Ts).
rewrite_(semicolon, _, [t(seq(S), C)|Ts], _, t(seq(S), C), Ts).
rewrite_(semicolon, C, Ts, _, t(seq(then), C), Ts).
rewrite_(fixed(by), _, [t(real(N), C)|Ts], _, t(real(N), C), Ts).
rewrite_(real(N), C, [t(fixed(more), _)|Ts], _, t(real(N), C), Ts).
rewrite_(real(N), C, [t(noun(U), C1)|Ts], _, t(real(MM), C),
         [t(noun(mm), C1)|Ts]) :-
    metre_(U),
    scaled_(N, 1000, metres, MM).
rewrite_(noun(W), C, Ts, _, t(K, C), Ts) :-
    synonym_(noun(W), K).
rewrite_(verb(W), C, Ts, _, t(K, C), Ts) :-
    synonym_(verb(W), K).
rewrite_(verb(W), C, Ts, D, t(Kind, C), [t(adverb(P), C)|Ts]) :-
    phrasal_synonym_(W, V, P),
    word_kind_(D, V, Kind).
rewrite_(fixed(half), C, [t(article(A), _)|Ts], _, t(real(0.5), C), Ts) :-
    memberchk(A, [a, an]).
rewrite_(article(a), C, [t(fixed(quarter), _), t(verb(turn), C2)|Ts], _,
         t(real(90), C), [t(noun(degrees), C2)|Ts]).
rewrite_(real(N), C, [t(verb(turn), C2)|Ts], _, t(real(D), C),
         [t(noun(degrees), C2)|Ts]) :-
    scaled_(N, 360, turns, D).
rewrite_(article(the), C, [t(adjective(A), C1), Next|Ts], _,
         t(article(the), C),
         [t(adjective(A), C1), t(noun(one), C1), Next|Ts]) :-
    memberchk(A, [first, second, third, fourth, fifth, last, other]),
    Next = t(NK, _),
    ends_noun_phrase_(NK).
% 'the first two slots', 'the last three free holes': a count word
% after an ordinal is its number (the first 2 slots).
rewrite_(adjective(O), C, [t(fixed(Nw), C1)|Ts], _, t(adjective(O), C),
         [t(real(N), C1)|Ts]) :-
    memberchk(O, [first, last]),
    count_word_(Nw, N).
% 'the left bolt', 'the right slot', 'the front hole', 'the back hole':
% a direction word between `the` and a noun is an adjective (spatial
% order, frames.pl).
rewrite_(article(the), C, [t(K, C1), Next|Ts], _, t(article(the), C),
         [t(adjective(A), C1), Next|Ts]) :-
    (   K = adverb(A)
    ->  memberchk(A, [left, right, back])
    ;   K == fixed(front)
    ->  A = front
    ),
    (   noun_token_(Next)
    ->  true
    ;   Next = t(adjective(_), _)       % the right free slot
    ).
rewrite_(goal(to), _, [t(real(N), C), U, R|Ts], _, t(real(N), C),
         [U, R|Ts]) :-
    noun_token_(U),
    R = t(relpos(_), _).
rewrite_(seq(_), _, [t(P, C)], _, t(P, C), []) :-
    P == period.
rewrite_(fixed(inside), C, Ts, _, t(locative(in), C), Ts).
% The measuring questions: how far away (far), which of the bolts (which
% bolts), the closest (closest).
rewrite_(fixed(far), C, [t(adverb(away), _)|Ts], _, t(fixed(far), C), Ts).
rewrite_(wh(which), C, [t(locative(of), _)|Ts], _, t(wh(which), C), Ts).
rewrite_(article(the), _, [t(fixed(W), C1)|Ts], _, t(fixed(W), C1), Ts) :-
    memberchk(W, [nearest, closest, farthest, furthest]).
% X off Y (lift the t_section off the table, take bolt1 off the pallet):
% the source from Y.
rewrite_(adverb(off), C, [Next|Ts], _, t(source(from), C), [Next|Ts]) :-
    Next = t(NK, _),
    (   NK = article(_)
    ;   noun_token_(Next)
    ).
% its N 1, its hole number 1: the N1 of it (as X's N 1 below).
rewrite_(fixed(its), C, Ts0, D, t(K, C), [t(locative(of), C1),
                                          t(pronoun(it), C1)|Ts]) :-
    Ts0 = [t(K0, C1)|_],
    noun_token_(t(K0, C1)),
    numbered_noun_(Ts0, D, K, Ts).
rewrite_(locative(in), C, [t(article(a), _), t(adverb(straight), _),
                           t(fixed(line), _)|Ts], _,
         t(adverb(straight), C), Ts).
% is anything on X: is there anything on X.
rewrite_(K, C, [t(fixed(A), C1)|Ts], _, t(K, C),
         [t(fixed(there), C1), t(fixed(A), C1)|Ts]) :-
    memberchk(A, [anything, something]),
    (   K = auxverb(Be)
    ;   K = dual(Be, Cs), memberchk(auxverb, Cs)
    ),
    memberchk(Be, [is, are]).
rewrite_(auxverb(do), C, [t(pronoun(_), _), t(adverb(again), _)|_], _, _, _) :-
    throw(error(syntax_error(no_repeat(C)), _)).
rewrite_(fixed(let), C, [t(verb(go), _), t(locative(of), _)|Ts], D,
         t(Kind, C), Ts) :-
    word_kind_(D, release, Kind).
rewrite_(fixed(let), C, [t(verb(go), _)|Ts], D, t(Kind, C), Ts) :-
    word_kind_(D, release, Kind).
rewrite_(fixed(its), C, [t(K, C1)|Ts], _, t(article(the), C),
         [t(K, C1), t(locative(of), C1), t(pronoun(it), C1)|Ts]) :-
    noun_token_(t(K, C1)).
rewrite_(apostrophe_s, C, Ts, D, t(Kind, C), Ts) :-
    word_kind_(D, is, Kind).
rewrite_(real(N), C, [t(locative(in), C1)|Ts], _, t(real(N), C),
         [t(noun(inches), C1)|Ts]) :-
    \+ ( Ts = [Next|_], np_start_(Next) ).
rewrite_(noun(W), C, Ts0, D, T, Ts) :-
    noun_rewrite_(Ts0, t(noun(W), C), W, C, D, T, Ts).
rewrite_(dual(W, Cs), C, Ts0, D, T, Ts) :-
    memberchk(noun, Cs),
    noun_rewrite_(Ts0, t(dual(W, Cs), C), W, C, D, T, Ts).
rewrite_(adverb(Side), C, [t(locative(of), _)|Ts], _, t(relpos(R), C),
         Ts) :-
    side_(Side, R).
rewrite_(goal(to), C, [t(article(the), _), t(adverb(Side), _),
                          t(locative(of), _)|Ts], _, t(relpos(R), C), Ts) :-
    side_(Side, R).
rewrite_(goal(to), C, [t(article(the), _), t(adverb(Side), _)|Ts], _,
         t(adverb(Side), C), Ts) :-
    side_(Side, _),
    \+ ( Ts = [Next|_],                         % to the right slot
         ( noun_token_(Next) ; Next = t(adjective(_), _) ) ).
rewrite_(adjective(next), C, [t(goal(to), _)|Ts], _, t(relpos(beside), C),
         Ts).

rewrite_(locative(in), C, [t(fixed(front), _), t(locative(of), _)|Ts], _,
         t(relpos(in_front_of), C), Ts).
rewrite_(relpos(W), C, Ts, _, t(relpos(R), C), Ts) :-
    relpos_synonym_(W, R).
rewrite_(locative(at), C, [t(adverb(once), _)|Ts], _, t(adverb(together), C),
         Ts).

% noun_rewrite_(+Rest0, +Token, +Word, +Col, +Dict, -Token1, -Rest): after
% a noun: X's Y (the Y of X), bolt number 2, bolt 2 (bolt2).
% X's N 1, X's N number 1 (the plate's hole 1): the N1 of X.
noun_rewrite_([t(apostrophe_s, C1)|Ts0], Tok, _, C, D, t(K2, C),
              [t(locative(of), C1), Tok1|Ts]) :-
    Ts0 = [T2|_],
    noun_token_(T2),
    numbered_noun_(Ts0, D, K2, Ts),
    !,
    Tok = t(K, _),
    Tok1 = t(K, C1).
noun_rewrite_([t(apostrophe_s, C1), t(K2, C2)|Ts], Tok, _, C, _, t(K2, C),
              [t(locative(of), C1), Tok1|Ts]) :-
    noun_token_(t(K2, C2)),
    Tok = t(K, _),
    Tok1 = t(K, C1).
noun_rewrite_([t(fixed(number), _), t(real(N), _)|Ts], _, W, C, D,
              t(Kind, C), Ts) :-
    integer(N), N >= 0,
    atom_concat(W, N, WN),
    no_numbered_(D, W, WN, C),
    word_kind_(D, WN, Kind).
noun_rewrite_([t(real(N), _)|Ts], _, W, C, D, t(Kind, C), Ts) :-
    integer(N), N >= 0,
    \+ ( Ts = [Next|_], noun_token_(Next) ),
    atom_concat(W, N, WN),
    get_dict(WN, D, Classes),
    memberchk(noun, Classes),
    word_kind_(D, WN, Kind).
% NOUN N where NOUN names numbered features or parts (slot1 ... slot5)
% but NOUNN is none of them: refused naming it, not read as a measure.
noun_rewrite_([t(real(N), _)|Ts], _, W, C, D, _, _) :-
    integer(N), N >= 0,
    \+ ( Ts = [Next|_], noun_token_(Next) ),
    atom_concat(W, N, WN),
    \+ no_numbered_(D, W, WN, C).

% numbered_noun_(+Tokens0, +Dict, -Kind, -Tokens): Tokens0 starts with a
% noun N and a number K (N K, N number K) and NK is a noun of Dict (hole
% 1: hole1): Kind is NK's token kind, Tokens the rest.
numbered_noun_([t(K0, _)|Ts0], D, Kind, Ts) :-
    (   K0 = noun(W)
    ->  true
    ;   K0 = dual(W, _)
    ),
    (   Ts0 = [t(fixed(number), _), t(real(N), _)|Ts]
    ->  true
    ;   Ts0 = [t(real(N), _)|Ts],
        \+ ( Ts = [Next|_], noun_token_(Next) )
    ),
    integer(N), N >= 0,
    atom_concat(W, N, WN),
    get_dict(WN, D, Classes),
    memberchk(noun, Classes),
    word_kind_(D, WN, Kind).

% no_numbered_(+Dict, +Word, +WordN, +Col): true when WordN is a word,
% or no WordK is; else the error naming WordN.
no_numbered_(D, W, WN, C) :-
    (   get_dict(WN, D, _)
    ->  true
    ;   numbered_words_(D, W, Known),
        Known = [_|_]
    ->  throw(error(syntax_error(no_numbered(WN, C, Known)), _))
    ;   true
    ).

% numbered_words_(+Dict, +Word, -Known): the nouns WordK of Dict, K an
% integer, in order of K.
numbered_words_(D, W, Known) :-
    findall(K-Key,
            ( get_dict(Key, D, Cs),
              memberchk(noun, Cs),
              atom_concat(W, KA, Key),
              atom_number(KA, K),
              integer(K)
            ),
            Ps0),
    keysort(Ps0, Ps),
    pairs_values(Ps, Known).

% The token kind of a word made by a rewrite: its classes in the
% dictionary, else a noun.
word_kind_(D, W, Kind) :-
    (   get_dict(W, D, Classes)
    ->  (   Classes = [Class]
        ->  Kind =.. [Class, W]
        ;   Kind = dual(W, Classes)
        )
    ;   Kind = noun(W)
    ).

side_(left, left_of).
side_(right, right_of).

relpos_synonym_(over, above).
relpos_synonym_(under, below).
relpos_synonym_(beneath, below).
relpos_synonym_(underneath, below).

np_start_(t(K, _)) :-
    (   atom(K)
    ->  memberchk(K, ['<', '(', '{'])
    ;   functor(K, F, _),
        memberchk(F, [article, noun, dual, pronoun, adjective, real, coord,
                      quant, plural])
    ).

count_word_(two, 2).
count_word_(three, 3).
count_word_(four, 4).
count_word_(five, 5).

noun_token_(t(noun(_), _)).
noun_token_(t(plural(_), _)).
noun_token_(t(dual(_, Cs), _)) :- memberchk(noun, Cs).

%!  tokens_parse(+Tokens, -Tree, +Options) is det.
%
%   Parse a token list (from tokenize/3, with its final period).  Options
%   and errors as parse_command/3 (only the syntax_error(unexpected(...))
%   error).
%   @error type_error(list, Tokens), type_error(list, Options).
tokens_parse(Tokens, Tree, Options) :-
    must_be(list, Tokens),
    must_be(list, Options),
    (   Options = [dictionary(_)]       % the parse service's options
    ->  Which = factored,
        Limit = 200000
    ;   option(parser(Which), Options, factored),
        option(search_limit(Limit), Options, 200000)
    ),
    (   parser_module_(Which, M)
    ->  true
    ;   domain_error(oneof([factored, plain]), Which)
    ),
    (   Limit == infinite
    ->  (   M:tokens_tree(Tokens, Tree0)
        ->  Result = tree(Tree0)
        ;   Result = failed
        )
    ;   must_be(positive_integer, Limit),
        call_with_inference_limit(
            (   M:tokens_tree(Tokens, Tree0)
            ->  Result = tree(Tree0)
            ;   Result = failed
            ),
            Limit, Outcome),
        (   Outcome == inference_limit_exceeded
        ->  Result = exceeded
        ;   true
        )
    ),
    (   Result = tree(Tree1)
    ->  Tree = Tree1
    ;   tabled_parse_(Tokens, Tabled),
        (   Tabled = tree(Tree1)
        ->  Tree = Tree1
        ;   options_dictionary_(Options, Dict),
            conjoined_goals_(Tokens, Dict, Tokens1),
            catch(tokens_parse(Tokens1, Tree1, Options), _, fail)
        ->  Tree = Tree1
        ;   continued_(Tokens, Tokens1),
            catch(tokens_parse(Tokens1, Tree1, Options), _, fail)
        ->  Tree = Tree1
        ;   gapped_(Tokens, Tokens1),
            catch(tokens_parse(Tokens1, Tree1, Options), _, fail)
        ->  Tree = Tree1
        ;   Tabled = failure(Suffix, Expected),
            failure_error_(Suffix, Expected, Tokens, Error),
            throw(error(syntax_error(Error), _))
        )
    ).

% continued_(+Tokens0, -Tokens): a clause with no verb after then or and
% ('move above the nut then straight down 15 mm', 'up 1 inch slowly and
% then down 1 inch', '5 cm forward and 2 cm up'), when the sentence does not parse, gets the verb and
% object of the clause before it (move, move the gripper), at the column
% of its first word; the first such clause only (tokens_parse/3 repairs
% the next one if need be).
continued_(Tokens0, Tokens) :-
    append(Before, [Conj|After0], Tokens0),
    Conj = t(CK, _),
    ( CK = seq(_) ; CK = coordconj(_) ),
    (   After0 = [t(seq(S), SC)|After]
    ->  Lead = [t(seq(S), SC)]
    ;   After = After0,
        Lead = []
    ),
    After = [t(K, C)|_],
    continuation_start_(K),
    last_verb_phrase_(Before, VerbPhrase),
    !,
    maplist([t(VK, _), t(VK, C)]>>true, VerbPhrase, Copied),
    append([Before, [Conj|Lead], Copied, After], Tokens).

% gapped_(+Tokens0, -Tokens): gapping, when the sentence does not
% parse: a clause after `and` (or a comma) with no verb, an object and
% then a goal or locative phrase ('move bolt1 to slot5 and bolt2 to
% slot4', 'put the nut on bolt1 and bolt2 in slot4') takes the verb of
% the clause before (which has a goal or locative phrase too), at the
% column of its first word.
gapped_(Tokens0, Tokens) :-
    append(Before, [Conj|After], Tokens0),
    Conj = t(CK, _),
    ( CK = coordconj(and) ; CK == comma ),
    After = [t(K1, C)|_],
    K1 \= locative(_),
    object_prefix_(After, Object),
    Object \== [],
    append(Object, [t(PK, _)|_], After),
    ( PK = goal(_) ; PK = relpos(_) ; PK = locative(L), L \== of ),
    \+ ( member(t(OK, _), Object), OK = pronoun(_) ),
    append(_, [V|Rest], Before),
    verb_token_(V),
    \+ ( member(T, Rest), verb_token_(T) ),
    member(t(BK, _), Rest),
    ( BK = goal(_) ; BK = relpos(_) ; BK = locative(BL), BL \== of ),
    !,
    V = t(VK, _),
    append([Before, [Conj, t(VK, C)], After], Tokens).

% conjoined_goals_(+Tokens0, +Dict, -Tokens): several objects after one
% goal preposition, when the sentence does not parse (tried before the
% continued clause, which would read 'and 5' as a measure): 'onto slot4 and
% slot5', 'into hole1 and hole3 of the plate', 'in slots 4 and 5' (a
% bare number after a plural feature noun is that feature's number:
% slot4 and slot5) are one goal each, the preposition said again before
% each ('onto slot4 and onto slot5'), a trailing `of` phrase copied to
% each; `in` and `on` after a placement verb are the goals into and
% onto (never a locative here).  The semantic processor then pairs them
% (respectively) or refuses naming both counts.
conjoined_goals_(Tokens0, D, Tokens) :-
    append(Before, [t(PK0, PC)|After], Tokens0),
    conj_goal_prep_(PK0, Before, PK),
    conj_items_(After, D, Items, Rest0),
    Items = [_, _|_],
    !,
    (   Rest0 = [t(locative(of), OC)|Rest1],
        object_prefix_(Rest1, OfNP),
        OfNP \== [],
        append(OfNP, Rest, Rest1)
    ->  Of = [t(locative(of), OC)|OfNP]
    ;   Of = [],
        Rest = Rest0
    ),
    conj_goal_tokens_(Items, PK, PC, Of, Goals),
    append([Before, Goals, Rest], Tokens).

conj_goal_prep_(goal(G), _, goal(G)).
conj_goal_prep_(locative(L), Before, goal(G)) :-
    placing_locative_(L, G),
    append(_, [V|Rest], Before),
    verb_token_(V),
    \+ ( member(T, Rest), verb_token_(T) ),
    !,
    V = t(VK, _),
    ( VK = verb(W) ; VK = dual(W, _) ),
    placing_verb_(W).

placing_locative_(in, into).
placing_locative_(on, onto).

% The verbs after which `in`/`on` before several objects are goals (the
% placement verbs of semantics.pl).
placing_verb_(put).
placing_verb_(place).
placing_verb_(set).
placing_verb_(drop).
placing_verb_(stack).
placing_verb_(lay).
placing_verb_(stand).

% conj_items_(+Tokens, +Dict, -Items, -Rest): two or more objects
% joined by `and` or commas: plural N1 and N2 (the nouns plural<N>), or
% noun phrases, the last followed by the end, `of` or then.
conj_items_([t(plural(S), C), t(real(N1), C1)|Ts0], D, [[T1]|Items], Rest) :-
    !,
    numbered_noun_(D, S, N1, C1, T1),
    conj_numbers_(Ts0, D, S, Items, Rest),
    Items \== [],
    ignore(C = C).
conj_items_(Ts0, _, [NP|Items], Rest) :-
    conj_np_(Ts0, NP, Ts1),
    conj_nps_(Ts1, Items, Rest),
    Items \== [],
    Rest = [t(RK, _)|_],
    memberchk(RK, [period, question, locative(of), seq(then)]).

conj_numbers_([t(Sep, _), t(real(N), C)|Ts0], D, S, [[T]|Items], Rest) :-
    ( Sep = coordconj(and) ; Sep == comma ),
    !,
    numbered_noun_(D, S, N, C, T),
    conj_numbers_(Ts0, D, S, Items, Rest).
conj_numbers_(Ts, _, _, [], Ts).

numbered_noun_(D, S, N, C, t(Kind, C)) :-
    integer(N), N >= 0,
    atom_concat(S, N, SN),
    get_dict(SN, D, Cs),
    memberchk(noun, Cs),
    word_kind_(D, SN, Kind).

conj_nps_([t(Sep, _)|Ts0], [NP|Items], Rest) :-
    ( Sep = coordconj(and) ; Sep == comma ),
    conj_np_(Ts0, NP, Ts1),
    !,
    conj_nps_(Ts1, Items, Rest).
conj_nps_(Ts, [], Ts).

% One object: an optional article, then a noun (no adjectives, no
% number: what a goal names).
conj_np_(Ts0, NP, Ts) :-
    (   Ts0 = [A|Ts1], A = t(article(_), _)
    ->  NP = [A, N]
    ;   Ts1 = Ts0,
        NP = [N]
    ),
    Ts1 = [N|Ts],
    N = t(NK, _),
    ( NK = noun(_) ; NK = dual(_, Cs), memberchk(noun, Cs) ).

conj_goal_tokens_([Item|Items], PK, PC, Of, [t(PK, PC)|Goal]) :-
    append(Item, Of, G1),
    (   Items == []
    ->  Goal = G1
    ;   Items = [[t(_, NC)|_]|_],
        conj_goal_tokens_(Items, PK, NC, Of, More),
        append(G1, [t(coordconj(and), NC)|More], Goal)
    ).

continuation_start_(adverb(_)).
continuation_start_(relpos(_)).
continuation_start_(goal(_)).
continuation_start_(real(_)).           % and 2 cm up

% The last verb of Tokens and the object noun phrase right after it.
last_verb_phrase_(Tokens, [V|Object]) :-
    append(_, [V|Rest], Tokens),
    verb_token_(V),
    \+ ( member(T, Rest), verb_token_(T) ),
    !,
    object_prefix_(Rest, Object).

object_prefix_([T|Ts], [T|Os]) :-
    T = t(K, _),
    (   K = article(_) ; K = adjective(_) ; K = noun(_) ; K = plural(_)
    ;   K = pronoun(_) ; K = quant(_) ; K = locative(of)
    ;   K = dual(_, Cs), memberchk(noun, Cs)
    ),
    !,
    object_prefix_(Ts, Os).
object_prefix_(_, []).

% A number where a measure should have followed (the failure is right
% after a number, and a noun could have stood there): missing_unit;
% otherwise the furthest failure.
failure_error_(Suffix, Expected, Tokens, Error) :-
    (   member(t(fixed(W), C0), Tokens),
        memberchk(W, [x, y, z])
    ->  % a coordinate word the coordinates pass did not read (y alone,
        % a stray answer; x 400 y with no number)
        column_(C0, C),
        Error = coordinate_word(W, C)
    ;   memberchk(noun, Expected),
        append(Before, Suffix, Tokens),
        last(Before, t(real(N), NCol))
    ->  tokens_unit_kind_(Before, Kind),
        Error = missing_unit(N, NCol, Kind)
    ;   append(Before0, Suffix, Tokens),
        append(_, [t(article(a), ACol), t(adjective(little), _)], Before0)
    ->  tokens_unit_kind_(Before0, Kind),
        Error = vague_measure(ACol, Kind)
    ;   Tokens = [t(K, Col0)|_],
        K \== period,
        \+ ( member(T, Tokens), sentence_head_(T) )
    ->  column_(Col0, Col),
        token_found_(t(K, Col0), Found, _),
        Error = no_verb(Found, Col)
    ;   failure_found_(Suffix, Tokens, Found, Col),
        (   Suffix = [t(fixed(Word), _)|_],
            question_word_(Word, Example)
        ->  Error = question_word(Word, Col, Example)
        ;   Tokens = [t(wh(how), _)|_],
            Found \== end_of_sentence
        ->  Error = how_question(Found, Col)
        ;   Error = unexpected(Found, Col, Expected)
        )
    ).

% The words of the measuring questions (fixed words that no command
% has), with a question that uses the word.
question_word_(W, Ex) :-
    (   memberchk(W, [tall, high, wide, deep, thick])
    ->  format(string(Ex), "how ~w is the nut?", [W])
    ;   memberchk(W, [far, apart])
    ->  Ex = "how far is the nut from the plate?"
    ;   W == between
    ->  Ex = "what is the distance between the nut and the plate?"
    ;   memberchk(W, [near, nearer, nearest, closer, closest, farther,
                      farthest, further, furthest])
    ->  format(string(Ex), "which bolt is ~w to the plate?", [W])
    ).

% A token a command or question can be built on.
sentence_head_(T) :- verb_token_(T).
sentence_head_(t(wh(_), _)).
sentence_head_(t(auxverb(_), _)).

tokens_unit_kind_(Tokens, Kind) :-
    findall(V, ( member(t(K, _), Tokens),
                 ( K = verb(V) ; K = dual(V, Cs), memberchk(verb, Cs) ) ),
            Vs),
    verbs_unit_kind(Vs, Kind).

%!  verbs_unit_kind(+Verbs, -Kind) is det.
%
%   The kind of measure a number after Verbs needs: `angle` for roll,
%   pitch, yaw, rotate and turn, else `distance`.
verbs_unit_kind(Vs, Kind) :-
    (   member(V, Vs),
        memberchk(V, [roll, pitch, yaw, rotate, turn])
    ->  Kind = angle
    ;   Kind = distance
    ).

%!  parse_command_all(+Text, -Trees, +Options) is det.
%
%   All-parses mode (thesis 6.1.1, 6.3.1): every parse tree of Text, in
%   the factored parser's search order (the first is parse_command/3's),
%   without duplicates.  The search stops after max_parses(N) trees
%   (default 64) or search_limit(L) inferences (default 2,000,000); the
%   trees found by then are given.  A sentence with no parse raises the
%   errors of parse_command/3.
%   @error as parse_command/3; type_error(positive_integer, N).
parse_command_all(Text, Trees, Options) :-
    sentence_tokens_(Text, Options, Raw, Tokens),
    option(max_parses(Max), Options, 64),
    must_be(positive_integer, Max),
    option(search_limit(Limit), Options, 2000000),
    findall(T, limit_parses_(Tokens, Max, Limit, T), Trees0),
    (   Trees0 == []
    ->  catch(tokens_parse(Tokens, Tree, Options), E,
              grammar_tokens_parse_(E, Raw, Tokens, Tree, Options)),
        Trees = [Tree]
    ;   list_to_set(Trees0, Trees)
    ).

limit_parses_(Tokens, Max, Limit, T) :-
    (   Limit == infinite
    ->  limit(Max, tskmstr_parser:tokens_tree(Tokens, T))
    ;   must_be(positive_integer, Limit),
        call_with_inference_limit(
            limit(Max, tskmstr_parser:tokens_tree(Tokens, T)), Limit, R),
        R \== inference_limit_exceeded
    ).

%!  word_suggestion(+Text, +Options, -Word, -Suggestion) is semidet.
%
%   Word is the first word of Text the dictionary does not know, and
%   Suggestion the nearest known word (dictionary_near_words/3: within a
%   third of its length in edits) that the parser accepts where Word
%   stands: with Suggestion in its place the sentence parses, or fails
%   only after it.  So 'mvoe the gripper up' suggests 'move', and a
%   word is never offered as a class that cannot stand there.  Fails
%   when every word is known or nothing fits.  Options as
%   parse_command/3.
%   @error type_error(list, Options); the scanner's illegal_character
%          error.
word_suggestion(Text, Options, Word, Suggestion) :-
    must_be(list, Options),
    options_dictionary_(Options, Dict),
    tokenize_lenient(Text, Dict, Toks0),
    append(Before, [t(unknown(Word), Col)|After], Toks0),
    !,
    dictionary_near_words(Dict, Word, Near),
    text_length_(Text, Len),
    member(Suggestion, Near),
    word_kind_(Dict, Suggestion, Kind),
    append(Before, [t(Kind, Col)|After], Toks1),
    normalise_tokens(Toks1, Dict, Toks2),
    final_period_(Toks2, Len, Toks),
    (   After = [t(_, Next0)|_]
    ->  column_(Next0, Next)
    ;   Next = Len
    ),
    accepted_past_(Toks, Next),
    !.

% The parser accepts the word and the token after it (at column Next):
% the sentence parses, or its furthest failure is after Next.
accepted_past_(Toks, Next) :-
    (   catch(call_with_inference_limit(tskmstr_parser:tokens_tree(Toks, _),
                                        200000, R), _, fail),
        R \== inference_limit_exceeded
    ->  true
    ;   tabled_parse_(Toks, failure(Suffix, _)),
        (   Suffix = [t(_, C)|_]
        ->  column_(C, C1),
            C1 > Next
        ;   true
        )
    ).

% The token where the furthest derivation failed; `end_of_sentence` at the
% column of the last token when it failed after it (only for a token list
% given without its final period).
failure_found_([Bad|_], _, Found, Col) :-
    token_found_(Bad, Found, Col).
failure_found_([], Tokens, end_of_sentence, Col) :-
    (   last(Tokens, t(_, Col0))
    ->  column_(Col0, Col)
    ;   Col = 0
    ).

parser_module_(factored, tskmstr_parser).
parser_module_(plain, tskmstr_parser_plain).

% The tabled parser runs in a thread of its own: its tables and its record
% of the furthest failure are that thread's, and go with it (SWI-Prolog
% 9.0's abolish_module_tables/1 does not give all their memory back, so
% tables kept in the caller's thread would slow every later call).
tabled_parse_(Tokens, Result) :-
    message_queue_create(Q),
    thread_create(tabled_post_(Tokens, Q), Id, []),
    call_cleanup(
        thread_get_message(Q, Msg),
        ( stop_thread_(Id),
          message_queue_destroy(Q) )),
    (   Msg = result(Result0)
    ->  Result = Result0
    ;   Msg = exception(E)
    ->  throw(E)
    ).

tabled_post_(Tokens, Q) :-
    catch(( tskmstr_parser_tabled:tokens_parse_tabled(Tokens, R),
            Msg = result(R)
          ),
          E,
          Msg = exception(E)),
    thread_send_message(Q, Msg).

% Joined when done; aborted first when the caller gave up waiting (a time
% limit or an interrupt while it ran).
stop_thread_(Id) :-
    (   catch(thread_property(Id, status(running)), _, fail)
    ->  catch(thread_signal(Id, abort), _, true)
    ;   true
    ),
    thread_join(Id, _).

token_found_(t(Kind, Col0), Found, Col) :-
    column_(Col0, Col),
    (   Col0 = end(_)
    ->  Found = end_of_sentence
    ;   Kind = dual(W, _)
    ->  Found = W
    ;   compound(Kind)
    ->  arg(1, Kind, Found)
    ;   Found = Kind
    ).

column_(end(C), C) :- !.
column_(C, C).

%!  syntax_error_kind(?Error, ?Column) is nondet.
%
%   Error is a syntax error the language front end (scanner, parser,
%   session) raises as error(syntax_error(Error), _), Column the column
%   it names.  The one list of them: each has its prolog:message//1
%   below, naming the column (and the word or number where it has one);
%   a new kind is added here with its message (tests/language/
%   test_parser.pl checks every kind's message, make fuzz accepts
%   exactly these).
syntax_error_kind(unknown_word(_Word, Col, _Suggestion), Col).
syntax_error_kind(illegal_character(_Char, Col), Col).
syntax_error_kind(number_too_large(_Number, Col), Col).
syntax_error_kind(unexpected(_Found, Col, _Expected), Col).
syntax_error_kind(missing_unit(_Number, Col, _Kind), Col).
syntax_error_kind(vague_measure(Col, _Kind), Col).
syntax_error_kind(no_verb(_Found, Col), Col).
syntax_error_kind(no_repeat(Col), Col).
syntax_error_kind(coordinate_word(_Word, Col), Col).
syntax_error_kind(position_unit(_Numbers, Col), Col).
syntax_error_kind(no_numbered(_Word, Col, _Known), Col).
syntax_error_kind(question_word(_Word, Col, _Example), Col).
syntax_error_kind(how_question(_Found, Col), Col).

:- multifile prolog:message//1.

prolog:message(error(syntax_error(unknown_word(W, Col, Sugg)), _)) -->
    [ 'Unknown word \'~w\' at column ~w'-[W, Col] ],
    (   { Sugg == none }
    ->  []
    ;   [ '; did you mean \'~w\'?'-[Sugg] ]
    ).
prolog:message(error(syntax_error(coordinate_word(W, Col)), _)) -->
    [ 'At column ~w: \'~w\' is a word of coordinates, as in move the \c
       gripper to x 400 y 0 z 300 mm; it cannot stand here'-[Col, W] ].
prolog:message(error(syntax_error(position_unit(Ns, Col)), _)) -->
    { atomic_list_concat(Ns, ', ', Nums) },
    [ 'At column ~w: (~w) in what unit? Say mm, cm or inches after the \c
       numbers: x 400 y 0 z 300 mm, or (400, 0, 300) mm'-[Col, Nums] ].
prolog:message(error(syntax_error(missing_unit(N, Col, Kind)), _)) -->
    [ 'At column ~w: ~w what? '-[Col, N] ],
    unit_choices_(Kind).
prolog:message(error(syntax_error(no_numbered(W, Col, Known)), _)) -->
    { atomic_list_concat(Known, ', ', Ks) },
    [ 'At column ~w: there is no ~w; known: ~w'-[Col, W, Ks] ].
prolog:message(error(syntax_error(no_repeat(Col)), _)) -->
    [ 'At column ~w: I cannot repeat a command: type it again'-[Col] ].
prolog:message(error(syntax_error(vague_measure(Col, Kind)), _)) -->
    [ 'At column ~w: \'a little\' is not a measure: say how much, in '-[Col]
    ],
    unit_choices_(Kind).
prolog:message(error(syntax_error(no_verb(Found, Col)), _)) -->
    [ 'Syntax error at column ~w: no verb in \'~w ...\'; a command starts \c
       with a verb (move, open, grasp ...), a question with where, what, \c
       how, why or is'-[Col, Found] ].
prolog:message(error(syntax_error(number_too_large(N, Col)), _)) -->
    [ 'At column ~w: the number ~w is too large to be read (a number \c
       is at most about 1.8e308); nothing was sent'-[Col, N] ].
prolog:message(error(syntax_error(illegal_character(C, Col)), _)) -->
    [ 'Illegal character \'~w\' at column ~w'-[C, Col] ].
prolog:message(error(syntax_error(unexpected(Found, Col, Expected)), _)) -->
    [ 'Syntax error at column ~w: '-[Col] ],
    found_(Found),
    { expected_names_(Expected, Names) },
    (   { Names == [] }
    ->  []
    ;   { length(Names, L), L > 8, Found \== end_of_sentence }
    ->  % almost any word could go on there: the list would name every
        % class, so say what was read and what was not
        { found_text_(Found, Text) },
        [ ': the words before column ~w make sense, but ~w cannot \c
           go on from them'-[Col, Text] ]
    ;   [ '; expected ' ], expected_list_(Names)
    ).
prolog:message(error(syntax_error(question_word(Word, Col, Ex)), _)) -->
    [ 'Syntax error at column ~w: \'~w\' is a word of questions that \c
       measure or compare, as in ~s; a command cannot use it'-
      [Col, Word, Ex] ].
prolog:message(error(syntax_error(how_question(Found, Col)), _)) -->
    [ 'Syntax error at column ~w: unexpected \'~w\'; a how question \c
       asks about a verb or task, as in how do you insert?, or a \c
       command, as in how do you put bolt1 into hole1 of the plate?, \c
       or a measure, as in how tall is the nut?'-
      [Col, Found] ].

% The three opening brackets read as one expectation; a plural noun is
% a noun.
expected_names_(Expected0, Names) :-
    (   memberchk(plural, Expected0)
    ->  subtract(Expected0, [plural], E1),
        (   memberchk(noun, E1)
        ->  Expected = E1
        ;   ord_add_element_(E1, noun, Expected)
        )
    ;   Expected = Expected0
    ),
    (   memberchk('<', Expected)
    ->  subtract(Expected, ['<', '(', '{'], Rest),
        append(Rest, [vector], Names)
    ;   Names = Expected
    ).

ord_add_element_(Set0, E, Set) :-
    sort([E|Set0], Set).

found_text_(F, Text) :-
    (   class_words_(F, W)
    ->  Text = W
    ;   format(atom(Text), '\'~w\'', [F])
    ).

found_(end_of_sentence) --> !, [ 'the sentence ends too early' ].
found_(F) --> { class_words_(F, W) }, !, [ 'unexpected ~w'-[W] ].
found_(F) --> [ 'unexpected \'~w\''-[F] ].

unit_choices_(angle) --> [ 'degrees or radians' ].
unit_choices_(distance) --> [ 'mm, cm or inches' ].

expected_list_([E]) --> !, class_name_(E).
expected_list_([E1, E2]) --> !, class_name_(E1), [ ' or ' ], class_name_(E2).
expected_list_([E|Es]) --> class_name_(E), [ ', ' ], expected_list_(Es).

class_name_(C) --> { class_words_(C, W) }, !, [ '~w'-[W] ].
class_name_(C) --> [ '"~w"'-[C] ].

class_words_(verb, 'a verb').
class_words_(adverb, 'an adverb').
class_words_(noun, 'a noun').
class_words_(coord, 'a coordinate space (xyzrpyg, position)').
class_words_(adjective, 'an adjective').
class_words_(real, 'a number').
class_words_(source, '"from"').
class_words_(path, 'a path preposition (via, through)').
class_words_(goal, 'a goal preposition (to, into, onto)').
class_words_(locative, 'a locative preposition (at, in, on, of)').
class_words_(article, 'an article').
class_words_(subconj, 'a subordinating conjunction (if, until)').
class_words_(coordconj, '"and"').
class_words_(auxverb, 'an auxiliary verb').
class_words_(pronoun, 'a pronoun').
class_words_(quant, 'a quantifier (all, both, every, each)').
class_words_(relpos, 'a relative position (above, below, left of ...)').
class_words_(seq, '"then"').
class_words_(wh, 'a question word (where, what, how, why)').
class_words_(modal, 'can, could or would').
class_words_(addressee, '"you"').
class_words_(fixed, 'many or there').
class_words_(question, '"?"').
class_words_(comma, '","').
class_words_(period, '"."').
class_words_(vector, 'a vector such as (1,2,3)').
class_words_(end_of_sentence, 'the end of the sentence').

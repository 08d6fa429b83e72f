/*  The TSKMSTR scanner (thesis 5.3.4): a line of text to tokens that carry
    their word class and column, e.g. t(verb(affix), 11).
*/
:- module(scanner,
          [ tokenize/2,            % +Text, -Tokens
            tokenize/3,            % +Text, +Dict, -Tokens
            tokenize_lenient/3     % +Text, +Dict, -Tokens
          ]).
:- use_module(library(error)).
:- use_module(dictionary).

% Compile the arithmetic of the character tests inline.
:- set_prolog_flag(optimise, true).

/** <module> Scanner

A token is t(Kind, Column), Column the 0-based character offset of its
first character in the line, and Kind one of

    Class(Word)          a word of exactly one class, e.g. verb(move),
                         noun(grasp_point); Word folded to lower case
    dual(Word, Classes)  a word of several classes (ordered set), e.g.
                         dual(open, [adjective, verb]); the parser chooses
    real(Number)         a signed integer or real: 5, -20, -1.5, .5 (0.5),
                         1e1 (10.0), 1/2 (0.5)
    plural(Noun)         an unknown word that is the plural of a noun
                         (bolts, boxes, assemblies): plural(bolt)
    comma  period        , and the final .
    question semicolon   ? and ;
    '<' '(' '{' '>' ')' '}'   vector brackets

The degree sign (U+00B0) is the word `degrees`; `'s` is the token
`apostrophe_s` (the parser reads it as `is`, or as a possessive after a
noun); `!` is a period.

Words are a letter followed by letters, digits and underscores
(grasp_point, bolt1).  A `.` followed by a digit starts a number; a `-` or
`+` directly before a digit (or before `.digit`) is its sign.
*/

%!  tokenize(+Text, -Tokens) is det.
%
%   Tokens of Text (string, atom or code list), with the built-in
%   dictionary.  As tokenize/3.
tokenize(Text, Tokens) :-
    default_dictionary(Dict),
    tokenize(Text, Dict, Tokens).

%!  tokenize(+Text, +Dict, -Tokens) is det.
%
%   Tokens of Text, classifying words with the dictionary Dict (see
%   dictionary.pl).  A missing final period is not added here (the parser
%   accepts a sentence without it).
%
%   @error syntax_error(unknown_word(Word, Column, Suggestion)) for a word
%          that is not in Dict; Suggestion is the nearest known word or
%          `none`.
%   @error syntax_error(illegal_character(Char, Column)) for a character
%          that starts no token.
%   @error type_error(text, Text) when Text is not text.
tokenize(Text, Dict, Tokens) :-
    text_codes_(Text, Codes),
    must_be(dict, Dict),
    scan_(Codes, 0, Dict-strict, Tokens).

%!  tokenize_lenient(+Text, +Dict, -Tokens) is det.
%
%   As tokenize/3, but an unknown word is the token t(unknown(Word), Col)
%   instead of an error (to look for corrections: parser.pl).
%   @error syntax_error(illegal_character(Char, Column)); type_error(text,
%          Text).
tokenize_lenient(Text, Dict, Tokens) :-
    text_codes_(Text, Codes),
    must_be(dict, Dict),
    scan_(Codes, 0, Dict-lenient, Tokens).

text_codes_(Text, Codes) :-
    (   string(Text)
    ->  string_codes(Text, Codes)
    ;   atom(Text)
    ->  atom_codes(Text, Codes)
    ;   is_list(Text)
    ->  (   catch(atom_codes(A, Text), _, fail)
        ->  atom_codes(A, Codes)           % codes or chars
        ;   type_error(text, Text)
        )
    ;   type_error(text, Text)
    ).

scan_([], _, _, []).
scan_([C|Cs], Col, Dict, Tokens) :-
    scan_code_(C, Cs, Col, Dict, Tokens).

% The character tests are inline arithmetic (no calls): the scanner is
% half of the time of a scan and parse.
scan_code_(C, Cs, Col, Dict, Tokens) :-
    (   ( C =:= 0' ; C =:= 0'\t ; C =:= 0'\n ; C =:= 0'\r )
    ->  Col1 is Col+1,
        scan_(Cs, Col1, Dict, Tokens)
    ;   (   C >= 0'a, C =< 0'z
        ->  C1 = C
        ;   C >= 0'A, C =< 0'Z
        ->  C1 is C+32
        )
    ->  word_codes_(Cs, WCs, Rest, 1, Len),
        atom_codes(Word, [C1|WCs]),
        Tokens = [t(Kind, Col)|Tokens1],
        word_kind_(Dict, Word, Col, Kind),
        Col1 is Col+Len,
        scan_(Rest, Col1, Dict, Tokens1)
    ;   C =:= 0'\', Cs = [S|Rest], ( S =:= 0's ; S =:= 0'S ),
        \+ ( Rest = [C2|_], word_code_(C2) )
    ->  Tokens = [t(apostrophe_s, Col)|Tokens1],
        Col1 is Col+2,
        scan_(Rest, Col1, Dict, Tokens1)
    ;   C =:= 0'\', Cs = [S|Rest], ( S =:= 0'd ; S =:= 0'D ),
        \+ ( Rest = [C2|_], word_code_(C2) )
    ->  % I'd: the word would (issue 13: I'd like you to ...)
        Tokens = [t(Kind, Col)|Tokens1],
        word_kind_(Dict, would, Col, Kind),
        Col1 is Col+2,
        scan_(Rest, Col1, Dict, Tokens1)
    ;   C =:= 0xB0
    ->  Tokens = [t(Kind, Col)|Tokens1],
        word_kind_(Dict, degrees, Col, Kind),
        Col1 is Col+1,
        scan_(Cs, Col1, Dict, Tokens1)
    ;   number_start_(C, Cs)
    ->  number_codes_(C, Cs, NCs, Rest0, Len0),
        number_read_(NCs, Col, N0),
        fraction_(Rest0, N0, Len0, N, Rest, Len),
        Tokens = [t(real(N), Col)|Tokens1],
        Col1 is Col+Len,
        scan_(Rest, Col1, Dict, Tokens1)
    ;   punct_(C, Kind)
    ->  Tokens = [t(Kind, Col)|Tokens1],
        Col1 is Col+1,
        scan_(Cs, Col1, Dict, Tokens1)
    ;   char_code(Ch, C),
        throw(error(syntax_error(illegal_character(Ch, Col)), _))
    ).

% word_codes_(+Codes, -WordCodes, -Rest, +Len0, -Len): the rest of a word,
% folded to lower case.
word_codes_([C|Cs], [C1|Ws], Rest, L0, L) :-
    (   C >= 0'a, C =< 0'z
    ->  C1 = C
    ;   C >= 0'A, C =< 0'Z
    ->  C1 is C+32
    ;   C >= 0'0, C =< 0'9
    ->  C1 = C
    ;   C =:= 0'_
    ->  C1 = C
    ),
    !,
    L1 is L0+1,
    word_codes_(Cs, Ws, Rest, L1, L).
word_codes_(Rest, [], Rest, L, L).

word_code_(C) :-
    (   C >= 0'a, C =< 0'z
    ;   C >= 0'A, C =< 0'Z
    ;   C >= 0'0, C =< 0'9
    ;   C =:= 0'_
    ),
    !.

word_kind_(Dict-Mode, Word, Col, Kind) :-
    (   get_dict(Word, Dict, Classes)
    ->  (   Classes = [Class]
        ->  Kind =.. [Class, Word]
        ;   Kind = dual(Word, Classes)
        )
    ;   plural_noun_(Dict, Word, Noun)
    ->  Kind = plural(Noun)
    ;   Mode == lenient
    ->  Kind = unknown(Word)
    ;   (   dictionary_nearest_word(Dict, Word, Near)
        ->  Suggestion = Near
        ;   Suggestion = none
        ),
        throw(error(syntax_error(unknown_word(Word, Col, Suggestion)), _))
    ).

% plural_noun_(+Dict, +Word, -Noun): Word is a plural of the noun Noun
% (bolts, boxes, assemblies), Word itself not being a word.
plural_noun_(Dict, Word, Noun) :-
    (   sub_atom(Word, B, 3, 0, ies),
        sub_atom(Word, 0, B, _, Stem),
        atom_concat(Stem, y, Noun)
    ;   sub_atom(Word, B, 2, 0, es),
        sub_atom(Word, 0, B, _, Noun)
    ;   sub_atom(Word, B, 1, 0, s),
        sub_atom(Word, 0, B, _, Noun)
    ),
    Noun \== '',
    get_dict(Noun, Dict, Classes),
    memberchk(noun, Classes),
    !.

digit_(C) :- C >= 0'0, C =< 0'9.

% fraction_(+Rest0, +N0, +Len0, -N, -Rest, -Len): 1/2 is one number (0.5);
% the denominator is a positive integer.
fraction_([0'/, D|Cs], N0, Len0, N, Rest, Len) :-
    digit_(D),
    digits_([D|Cs], Ds, Rest, 0, DLen),
    number_codes(Den, Ds),
    Den > 0,
    !,
    N is N0/Den,
    Len is Len0+1+DLen.
fraction_(Rest, N, Len, N, Rest, Len).

number_start_(C, _) :- digit_(C), !.
number_start_(0'., [D|_]) :- digit_(D), !.
number_start_(S, [D|_]) :- sign_(S), digit_(D), !.
number_start_(S, [0'., D|_]) :- sign_(S), digit_(D).

sign_(0'-).
sign_(0'+).

% number_codes_(+C, +Cs, -NumberCodes, -Rest, -Length)
number_codes_(C, Cs0, [C|Ns], Rest, Len) :-
    (   sign_(C)
    ->  Cs0 = [C1|Cs1],
        Ns = [C1|Ns1],
        (   C1 == 0'.
        ->  digits_(Cs1, Ns1, Rest, 2, Len)
        ;   int_frac_(Cs1, Ns1, Rest, 2, Len)
        )
    ;   C == 0'.
    ->  digits_(Cs0, Ns, Rest, 1, Len)
    ;   int_frac_(Cs0, Ns, Rest, 1, Len)
    ).

int_frac_(Cs0, Ns, Rest, L0, L) :-
    digits_(Cs0, Ns0, Cs1, L0, L1),
    (   Cs1 = [0'., D|Cs2], digit_(D)
    ->  L2 is L1+2,
        digits_(Cs2, Fs, Cs3, L2, L3),
        append_(Ns0, [0'., D|Fs], Ns1)
    ;   Ns1 = Ns0,
        Cs3 = Cs1,
        L3 = L1
    ),
    exponent_(Cs3, Es, Rest, L3, L),
    append_(Ns1, Es, Ns).

% An exponent (1e1, 2.5E-3) goes on the number; without one, nothing.
exponent_([E|Cs], Ns, Rest, L0, L) :-
    ( E =:= 0'e ; E =:= 0'E ),
    (   Cs = [D|_], digit_(D)
    ->  Ns = [0'e|Ds],
        L1 is L0+1,
        digits_(Cs, Ds, Rest, L1, L)
    ;   Cs = [S, D|Cs1], sign_(S), digit_(D)
    ->  Ns = [0'e, S, D|Ds],
        L1 is L0+3,
        digits_(Cs1, Ds, Rest, L1, L)
    ),
    !.
exponent_(Rest, [], Rest, L, L).

digits_([C|Cs], [C|Ds], Rest, L0, L) :-
    digit_(C),
    !,
    L1 is L0+1,
    digits_(Cs, Ds, Rest, L1, L).
digits_(Rest, [], Rest, L, L).

append_([], L, L).
append_([H|T], L, [H|R]) :- append_(T, L, R).

% number_read_(+Codes, +Col, -N): the number the codes say; one beyond
% a float (1e400) is a syntax error naming it and its column (number_
% codes/2 says only float_overflow).
number_read_(NCs, Col, N) :-
    catch(number_value_(NCs, N), error(syntax_error(float_overflow), _),
          ( atom_codes(Number, NCs),
            throw(error(syntax_error(number_too_large(Number, Col)), _)) )).

% .5 -> 0.5, -.5 -> -0.5, +5 -> 5: forms number_codes/2 reads.
number_value_([0'+|Cs], N) :- !, number_value_(Cs, N).
number_value_([0'-|Cs], N) :- !, number_value_(Cs, N0), N is -N0.
number_value_([0'.|Cs], N) :- !, number_codes(N, [0'0, 0'.|Cs]).
number_value_(Cs, N) :- number_codes(N, Cs).

punct_(0',, comma).
punct_(0'., period).
punct_(0'<, '<').
punct_(0'(, '(').
punct_(0'{, '{').
punct_(0'>, '>').
punct_(0'), ')').
punct_(0'}, '}').
punct_(0'?, question).
punct_(0'!, period).
punct_(0';, semicolon).

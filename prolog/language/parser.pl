/*  Parsing a command line: scanner + the parser generated from
    grammar/tskmstr.bnf, with syntax errors that name the column.
*/
:- module(language_parser,
          [ parse_command/2,          % +Text, -Tree
            parse_command/3,          % +Text, -Tree, +Options
            tokens_parse/3            % +Tokens, -Tree, +Options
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
    must_be(list, Options),
    (   option(dictionary(Dict), Options)
    ->  true
    ;   default_dictionary(Dict)
    ),
    tokenize(Text, Dict, Tokens0),
    text_length_(Text, Len),
    final_period_(Tokens0, Len, Tokens),
    tokens_parse(Tokens, Tree, Options).

text_length_(Text, Len) :-
    (   is_list(Text)
    ->  length(Text, Len)
    ;   string_length(Text, Len)
    ).

% A missing final period is supplied, at the column after the text; it
% is marked synthetic so that an error there reads "end of sentence".
final_period_(Tokens0, Len, Tokens) :-
    (   last(Tokens0, t(period, _))
    ->  Tokens = Tokens0
    ;   append(Tokens0, [t(period, end(Len))], Tokens)
    ).

%!  tokens_parse(+Tokens, -Tree, +Options) is det.
%
%   Parse a token list (from tokenize/3, with its final period).  Options
%   and errors as parse_command/3 (only the syntax_error(unexpected(...))
%   error).
%   @error type_error(list, Tokens), type_error(list, Options).
tokens_parse(Tokens, Tree, Options) :-
    must_be(list, Tokens),
    must_be(list, Options),
    option(parser(Which), Options, factored),
    (   parser_module_(Which, M)
    ->  true
    ;   domain_error(oneof([factored, plain]), Which)
    ),
    option(search_limit(Limit), Options, 200000),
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
        ;   Tabled = failure(Suffix, Expected),
            failure_found_(Suffix, Tokens, Found, Col),
            throw(error(syntax_error(unexpected(Found, Col, Expected)), _))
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

:- multifile prolog:message//1.

prolog:message(error(syntax_error(unknown_word(W, Col, Sugg)), _)) -->
    [ 'Unknown word \'~w\' at column ~w'-[W, Col] ],
    (   { Sugg == none }
    ->  []
    ;   [ '; did you mean \'~w\'?'-[Sugg] ]
    ).
prolog:message(error(syntax_error(illegal_character(C, Col)), _)) -->
    [ 'Illegal character \'~w\' at column ~w'-[C, Col] ].
prolog:message(error(syntax_error(unexpected(Found, Col, Expected)), _)) -->
    [ 'Syntax error at column ~w: '-[Col] ],
    found_(Found),
    (   { Expected == [] }
    ->  []
    ;   { expected_names_(Expected, Names) },
        [ '; expected ' ], expected_list_(Names)
    ).

% The three opening brackets read as one expectation.
expected_names_(Expected, Names) :-
    (   memberchk('<', Expected)
    ->  subtract(Expected, ['<', '(', '{'], Rest),
        append(Rest, [vector], Names)
    ;   Names = Expected
    ).

found_(end_of_sentence) --> !, [ 'the sentence ends too early' ].
found_(F) --> { class_words_(F, W) }, !, [ 'unexpected ~w'-[W] ].
found_(F) --> [ 'unexpected \'~w\''-[F] ].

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
class_words_(comma, '","').
class_words_(period, '"."').
class_words_(vector, 'a vector such as (1,2,3)').
class_words_(end_of_sentence, 'the end of the sentence').

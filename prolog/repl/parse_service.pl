/*  The language as the session's parse service: the scanner, parser and
    semantic processor of prolog/language/, with a dictionary that knows
    the cell's words (its parts, part types, features and labels).
*/
:- module(parse_service,
          [ language_parser/2,         % +Cell, -Parser
            language_add_verb/3,       % +Word, +Context0, -Context
            cell_dictionary/2          % +Cell, -Dictionary
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../world/cell').
:- use_module('../language/dictionary').
:- use_module('../language/semantics').

%!  language_parser(+Cell, -Parser) is det.
%
%   Parser is the session's parse service (session.pl):
%   `call(Parser, Text, Context0, Templates, Context)`, Context the
%   words assigned as labels and the referents of pronouns (`none` at
%   the start of a session).  An unknown word in an `assign` command is
%   taken as the name of the new label.
%
%   @error as command_templates/5 (the syntax errors of the parser, the
%   errors of tree_templates/4).

language_parser(Cell, parse_service:parse_(Dict)) :-
    cell_dictionary(Cell, Dict).

% The session's context is lctx(Labels, Referents, Verbs): the words
% the user made nouns by assigning them, the referents of pronouns, and
% the words the user made verbs by teaching them.
parse_(Dict0, Text, C0, Templates, lctx(Labels, Refs, Verbs)) :-
    context_(C0, Labels0, Refs0, Verbs),
    dictionary_add_words(noun, Labels0, Dict0, Dict1),
    dictionary_add_words(verb, Verbs, Dict1, Dict),
    catch(command_templates([dictionary(Dict)], Text, Refs0, Templates,
                            Refs),
          E,
          new_label_(E, Text, Dict, Labels0, Labels, Refs0, Templates, Refs)),
    (   var(Labels)
    ->  Labels = Labels0
    ;   true
    ).

context_(none, [], [], []).
context_(lctx(Labels, Refs, Verbs), Labels, Refs, Verbs).

%!  language_add_verb(+Word, +Context0, -Context) is det.
%
%   The session's new_verb service: Context is Context0 (a context of
%   parse_/5, or `none`) where Word is also a verb, for the rest of the
%   session (teach mode's verbs the dictionary did not have, and the
%   verbs of consulted tasks).

language_add_verb(Word, C0, lctx(Labels, Refs, Verbs)) :-
    must_be(atom, Word),
    context_(C0, Labels, Refs, Verbs0),
    (   memberchk(Word, Verbs0)
    ->  Verbs = Verbs0
    ;   Verbs = [Word|Verbs0]
    ).

% `assign NAME to ...` names a new frame: an unknown word there becomes
% a noun (once), and stays one for the rest of the session.
new_label_(E, Text, Dict, Labels0, Labels, Refs0, Templates, Refs) :-
    (   E = error(syntax_error(unknown_word(Word, _, _)), _),
        split_string(Text, " \t", " \t", [First|_]),
        string_lower(First, "assign"),
        \+ memberchk(Word, Labels0)
    ->  dictionary_add_words(noun, [Word], Dict, Dict1),
        command_templates([dictionary(Dict1)], Text, Refs0, Templates, Refs),
        Labels = [Word|Labels0]
    ;   throw(E)
    ).

%!  cell_dictionary(+Cell, -Dictionary) is det.
%
%   The default dictionary with the nouns of Cell (cell_nouns/2: part
%   names, part types, their features, labels and the gripper's frames).
%   @error type_error(cell, C) if Cell is not a cell

cell_dictionary(Cell, Dict) :-
    default_dictionary(D0),
    cell_nouns(Cell, Ws),
    dictionary_add_words(noun, Ws, D0, Dict).

/*  The language as the session's parse service: the scanner, parser and
    semantic processor of prolog/language/, with a dictionary that knows
    the cell's words (its parts, part types, features and labels).
*/
:- module(repl_language,
          [ language_parser/2,         % +Cell, -Parser
            cell_dictionary/2          % +Cell, -Dictionary
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module('../world/cell').
:- use_module('../language/dictionary').
:- use_module('../language/parser').
:- use_module('../language/semantics').

%!  language_parser(+Cell, -Parser) is det.
%
%   Parser is the session's parse service (session.pl):
%   `call(Parser, Text, Context0, Templates, Context)`, Context the
%   words assigned as labels and the referents of pronouns (`none` at
%   the start of a session).  An unknown word in an `assign` command is
%   taken as the name of the new label.
%
%   @error the syntax errors of parse_command/3 and the errors of
%   tree_templates/4.

language_parser(Cell, repl_language:parse_(Dict)) :-
    cell_dictionary(Cell, Dict).

% The session's context is lctx(Labels, Referents): the words the user
% made nouns by assigning them, and the referents of pronouns.
parse_(Dict0, Text, C0, Templates, lctx(Labels, Refs)) :-
    (   C0 = lctx(Labels0, Refs0)
    ->  true
    ;   Labels0 = [],
        Refs0 = []
    ),
    dictionary_add_words(noun, Labels0, Dict0, Dict),
    catch(parse_command(Text, Tree, [dictionary(Dict)]), E,
          new_label_(E, Text, Dict, Labels0, Labels, Tree)),
    (   var(Labels)
    ->  Labels = Labels0
    ;   true
    ),
    tree_templates(Tree, Refs0, Templates, Refs).

% `assign NAME to ...` names a new frame: an unknown word there becomes
% a noun (once), and stays one for the rest of the session.
new_label_(E, Text, Dict, Labels0, Labels, Tree) :-
    (   E = error(syntax_error(unknown_word(Word, _, _)), _),
        split_string(Text, " \t", " \t", [First|_]),
        string_lower(First, "assign"),
        \+ memberchk(Word, Labels0)
    ->  dictionary_add_words(noun, [Word], Dict, Dict1),
        parse_command(Text, Tree, [dictionary(Dict1)]),
        Labels = [Word|Labels0]
    ;   throw(E)
    ).

%!  cell_dictionary(+Cell, -Dictionary) is det.
%
%   The default dictionary with the nouns of Cell: part names, part
%   types, their features, labels and the gripper's frames.

cell_dictionary(Cell, Dict) :-
    default_dictionary(D0),
    findall(W, cell_word_(Cell, W), Ws0),
    sort(Ws0, Ws),
    dictionary_add_words(noun, Ws, D0, Dict).

cell_word_(Cell, W) :-
    cell_part(Cell, W, _, _, _).
cell_word_(Cell, W) :-
    cell_part_type(Cell, W, _).
cell_word_(Cell, W) :-
    cell_part_type(Cell, _, Props),
    option(features(Fs), Props),
    member(W-_, Fs).
cell_word_(Cell, W) :-
    cell_label(Cell, W, _).
cell_word_(Cell, W) :-
    cell_tool_feature(Cell, W, _).

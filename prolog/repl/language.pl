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
%   referents of pronouns (`none` at the start of a session).
%
%   @error the syntax errors of parse_command/3 and the errors of
%   tree_templates/4.

language_parser(Cell, repl_language:parse_(Dict)) :-
    cell_dictionary(Cell, Dict).

parse_(Dict, Text, C0, Templates, C) :-
    (   C0 == none
    ->  Ctx0 = []
    ;   Ctx0 = C0
    ),
    parse_command(Text, Tree, [dictionary(Dict)]),
    tree_templates(Tree, Ctx0, Templates, C).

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

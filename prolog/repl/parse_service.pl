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
:- use_module('../language/parser').
:- use_module('../language/semantics').

%!  language_parser(+Cell, -Parser) is det.
%
%   Parser is the session's parse service (session.pl):
%   `call(Parser, Text, Context0, Templates, Context)`, Context the
%   words assigned as labels and the referents of pronouns (`none` at
%   the start of a session).  An unknown word in an `assign` command is
%   taken as the name of the new label.  `call(Parser, readings(Text),
%   Context0, Readings, Context0)` gives every reading of Text
%   (sentence_readings/3: all parses, each with its template readings),
%   for the session to try when the first does not resolve.
%
%   @error the syntax errors of parse_command/3 and the errors of
%   tree_templates/4.

language_parser(Cell, parse_service:parse_(Dict)) :-
    cell_dictionary(Cell, Dict).

% The session's context is lctx(Labels, Referents, Verbs): the words
% the user made nouns by assigning them, the referents of pronouns, and
% the words the user made verbs by teaching them.
parse_(Dict0, readings(Text), C0, Readings, C0) :-
    !,
    context_(C0, Labels, Refs, Verbs),
    dictionary_add_words(noun, Labels, Dict0, Dict1),
    dictionary_add_words(verb, Verbs, Dict1, Dict),
    sentence_readings(Text, Readings, [dictionary(Dict), context(Refs)]).
parse_(Dict0, Text, C0, Templates, lctx(Labels, Refs, Verbs)) :-
    context_(C0, Labels0, Refs0, Verbs),
    context_dictionary_(Labels0, Verbs, Dict0, Dict),
    catch(parse_command(Text, Tree, [dictionary(Dict)]), E,
          new_label_(E, Text, Dict, Labels0, Labels, Tree)),
    (   var(Labels)
    ->  Labels = Labels0
    ;   true
    ),
    catch(tree_templates(Tree, Refs0, Templates, Refs), E2,
          other_tree_(Text, Dict, Refs0, E2, Templates, Refs)).

% The first parse has no meaning (a pronoun with nothing to refer to,
% 'open it' read as an adjective of it): the first other parse that has
% one (thesis 6.1.1), else the first parse's error.
other_tree_(Text, Dict, Refs0, E, Templates, Refs) :-
    (   catch(parse_command_all(Text, [_|Trees], [dictionary(Dict)]), _,
              fail),
        member(Tree, Trees),
        catch(tree_templates(Tree, Refs0, Templates, Refs), _, fail)
    ->  true
    ;   throw(E)
    ).

% The dictionary with the context's labels (nouns) and verbs: Dict0
% itself when there are none (most sessions: nothing to add).
context_dictionary_(Labels, Verbs, Dict0, Dict) :-
    (   Labels == [],
        Verbs == []
    ->  Dict = Dict0
    ;   dictionary_add_words(noun, Labels, Dict0, Dict1),
        dictionary_add_words(verb, Verbs, Dict1, Dict)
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
new_label_(E, Text, Dict, Labels0, Labels, Tree) :-
    (   (   E = error(syntax_error(unknown_word(Word, _, _)), _),
            split_string(Text, " \t", " \t", [First|_])
        ;   % a word of the measuring questions (far, high): no noun yet
            E = error(syntax_error(question_word(Word, _, _)), _),
            split_string(Text, " \t", " \t", [First, Second|_]),
            string_lower(Second, S2),
            atom_string(Word, S2)
        ),
        string_lower(First, "assign"),
        \+ memberchk(Word, Labels0)
    ->  dictionary_add_words(noun, [Word], Dict, Dict1),
        parse_command(Text, Tree, [dictionary(Dict1)]),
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

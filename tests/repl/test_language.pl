/*  The language as the session's parse service (prolog/repl/parse_service.pl):
    the cell's nouns, labels named by assign, pronouns across commands.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/repl/parse_service').

parser(P) :-
    cell_load(tskmstr(cells/demo), Cell),
    language_parser(Cell, P).

:- begin_tests(repl_language).

test(cell_nouns_known, [T == [com(v(find, []), nil, f(t_section, []), nil)]]) :-
    parser(P),
    call(P, "find the t_section.", none, T, _).

test(assign_makes_a_new_label_a_noun) :-
    parser(P),
    call(P, "assign my_spot to xyzrpyg(15,2,3,0,180,0).", none, T1, C1),
    assertion(T1 = [com(v(assign, []), nil, f(my_spot, []), _)]),
    call(P, "move the gripper to my_spot.", C1, T2, _),
    assertion(T2 = [com(v(move, []), nil, f(gripper, []),
                        tskpln(nil, nil, [gl(to, my_spot, [])]))]).

test(unknown_word_outside_assign_is_an_error,
     [error(syntax_error(unknown_word(zork, _, _)))]) :-
    parser(P),
    call(P, "move zork to the plate.", none, _, _).

test(pronoun_refers_to_previous_command,
     [T == [com(v(find, []), nil, f(plate, []), nil)]]) :-
    parser(P),
    call(P, "find the plate.", none, _, C),
    call(P, "find it.", C, T, _).

:- end_tests(repl_language).

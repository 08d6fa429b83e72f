/*  Tests of prolog/world/taskeq.pl's task_equation_string/2: the text of
    taskeq_text//1 (the thesis's notation), made without the grammar
    (a motion says its equation before its first byte).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/world/taskeq').

% Every label form taskeq_text//1 knows, plain and inverted.
label_(E) :- member(E, ['E', 'T6old', 'TOOL', at, on, in, affix]).
label_(feat(disk, grasp_point)).
label_(feat(bolt1, head)).
label_(w(disk)).
label_(u(spot)).
label_(position([0, 1.5, -90, 0, 90.25, 3])).
label_(trans(0.0, 0.0, 76.19999999999999)).
label_(trans(1, 0.0, 254.0)).
label_(xyzrpy(431.8, 0, 57.89, 0, 180, 12.000000001)).
label_(roll(90)).
label_(pitch(-12.5)).
label_(yaw(0.1)).
label_("a string").
label_(12).

factor_(L) :- label_(L).
factor_(inv(L)) :- label_(L).

grammar_text_(Fs, S) :-
    phrase(taskeq_text(Fs), Cs),
    string_codes(S, Cs).

:- begin_tests(taskeq_string).

test(empty_is_identity, S == "T6 = i") :-
    task_equation_string([], S).

test(one_factor_each_form_is_the_grammar_text, Bad == []) :-
    findall(F-S, ( factor_(F),
                   task_equation_string([F], S),
                   \+ grammar_text_([F], S) ), Bad).

test(pairs_of_factors_are_the_grammar_text, Bad == []) :-
    findall(Fs-S, ( factor_(F1), factor_(F2),
                    Fs = [F1, F2, inv(feat(disk, grasp_point))],
                    task_equation_string(Fs, S),
                    \+ grammar_text_(Fs, S) ), Bad).

test(thesis_example,
     S == "T6 = T6old . TOOL . (disk.grasp_point)^ . roll(90) \c
           . disk.grasp_point . TOOL^") :-
    task_equation_string(['T6old', 'TOOL', inv(feat(disk, grasp_point)),
                          roll(90), feat(disk, grasp_point), inv('TOOL')],
                         S).

test(not_a_list, error(type_error(list, foo))) :-
    task_equation_string(foo, _).

:- end_tests(taskeq_string).

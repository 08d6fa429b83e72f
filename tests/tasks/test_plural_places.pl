/*  standard_places/5 and standard_carry/4 at the template level on the
    demo cell's world model (issue 13, "Plurals and quantifiers"): the
    templates a plural placement and a relative move of a part not held
    become, and the refusals.  End to end: test_plural_cell.pl.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/world/cell', [cell_load/2]).
:- use_module('../../prolog/world/world', [cell_world/2]).
:- use_module('../../prolog/tasks/standard_tasks').

:- begin_tests(tasks_plural_places).

demo_(W) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W).

put_(P, Goal, com(v(put, []), nil, f(P, []), tskpln(nil, nil, [Goal]))).

test(both_bolts_into_the_plate_a_hole_each, Ts-Left == Expected-[]) :-
    demo_(W),
    put_(bolt, gl(into, plate, []), T0a),
    T0a = com(V, IO, _, Plan),
    T0 = com(V, IO, f(bolt, [both]), Plan),
    put_(bolt1, gl(into, plate, []), T1),
    put_(bolt2, gl(into, plate, []), T2),
    standard_places(T0, [T1, T2], W, Ts, Left),
    put_(bolt1, gl(into, hole1, [loc(of, plate, [])]), E1),
    put_(bolt2, gl(into, hole2, [loc(of, plate, [])]), E2),
    Expected = [E1, E2].

test(holes_of_the_plate_stem_said, Ts == [E1, E2]) :-
    demo_(W),
    T0 = com(v(put, []), nil, f(bolt, [all]),
             tskpln(nil, nil, [gl(into, hole, [all, loc(of, plate, [])])])),
    put_(bolt1, gl(into, hole, [all, loc(of, plate, [])]), T1),
    put_(bolt2, gl(into, hole, [all, loc(of, plate, [])]), T2),
    standard_places(T0, [T1, T2], W, Ts, _),
    put_(bolt1, gl(into, hole1, [loc(of, plate, [])]), E1),
    put_(bolt2, gl(into, hole2, [loc(of, plate, [])]), E2).

test(parts_on_the_goal_left_out, Left == [bolt1-already_on(pallet),
                                          bolt2-already_on(pallet)]) :-
    demo_(W),
    T0 = com(v(put, []), nil, f(bolt, [both]),
             tskpln(nil, nil, [gl(onto, pallet, [])])),
    put_(bolt1, gl(onto, pallet, []), T1),
    put_(bolt2, gl(onto, pallet, []), T2),
    catch(standard_places(T0, [T1, T2], W, _, Left), E, true),
    assertion(E = error(tskmstr(already_on([bolt1, bolt2], pallet)), _)),
    Left = [bolt1-already_on(pallet), bolt2-already_on(pallet)].

test(one_part_not_plural_unchanged, Ts == [T1]) :-
    demo_(W),
    put_(nut, gl(onto, plate, []), T1),
    standard_places(T1, [T1], W, Ts, []).

test(vertical_lift_counts_the_pick, Ts == Expected) :-
    demo_(W),
    T = com(v(lift, []), f(nut, []), f(inch, [adj2(1)]), nil),
    standard_carry([T], false, W, Ts),
    Expected = [com(v(pick, [up]), nil, f(nut, []), nil),
                com(v(move, [down]), f(nut, []), f(mm, [adj2(D)]), nil)],
    D is 50 - 25.4.

test(horizontal_shift_puts_down, Ts == Expected) :-
    demo_(W),
    T = com(v(move, [left]), f(t_section, []), f(inches, [adj2(2)]), nil),
    standard_carry([T], false, W, Ts),
    Expected = [com(v(pick, [up]), nil, f(t_section, []), nil), T,
                com(v(put, [down]), nil, f(t_section, []), nil)].

test(plural_vertical_puts_down, Ts = [_, _, com(v(put, [down]), _, _, _)]) :-
    demo_(W),
    T = com(v(move, [up]), f(bolt1, []), f(mm, [adj2(80)]), nil),
    standard_carry([T], true, W, Ts).

test(gripper_and_turns_unchanged) :-
    demo_(W),
    T1 = com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil),
    T2 = com(v(roll, []), f(nut, []), f(degrees, [adj2(90)]), nil),
    T3 = com(v(move, [up]), f(head, [loc(of, bolt1, [])]),
             f(inch, [adj2(1)]), nil),
    standard_carry([T1, T2, T3], false, W, Ts),
    assertion(Ts == [T1, T2, T3]).

:- end_tests(tasks_plural_places).

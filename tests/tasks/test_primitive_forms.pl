/*  Table 5.5: which templates are primitive and what they ask for.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/tasks/primitive_forms').

b(box, f(box, [loc(of, box, [])])).
g(f(gripper, [loc(of, gripper, [])])).
pl(G, tskpln([], [], G)).

:- begin_tests(tasks_primitive_forms).

test(move_to_frame, [A == move_to(G, at, f(grasp_point, [loc(of, disk, [])]))]) :-
    g(G),
    primitive_action(com(v(move, []), nil, G,
                         tskpln([], [], [gl(to, grasp_point, [loc(of, disk, [])])])),
                     A).

test(move_onto_into, [Cs == [on, in]]) :-
    b(_, B),
    findall(C, ( member(P, [onto, into]),
                 primitive_action(com(v(move, []), nil, B,
                                      tskpln([], [], [gl(P, top, [])])),
                                  move_to(_, C, _)) ),
            Cs).

test(move_up_inches) :-
    b(_, B),
    primitive_action(com(v(move, [up]), B, f(inches, [adj2(10)]),
                         tskpln([], [], [])), A),
    A = move_by(B, v(0.0, 0.0, Z)),
    assertion(abs(Z - 254.0) < 1e-9).

test(move_left_cm, [A = move_by(_, v(0, 50, 0))]) :-
    b(_, B),
    primitive_action(com(v(move, [left]), B, f(cm, [adj2(5)]),
                         tskpln([], [], [])), A).

test(move_up_degrees_is_an_error, [error(tskmstr(bad_quantity(length(5, degree))))]) :-
    b(_, B),
    primitive_action(com(v(move, [up]), B, f(degrees, [adj2(5)]),
                         tskpln([], [], [])), _).

test(move_to_xyzrpyg_seven) :-
    b(_, B),
    primitive_action(com(v(move, []), nil, B,
                         tskpln([], [], [gl1(to, dim7(17, 0, 0, 0, 180, 0, 20))])), A),
    A = move_pose(B, xyzrpy(X, 0.0, 0.0, 0, 180, 0), 20),
    assertion(abs(X - 431.8) < 1e-9).

test(move_robot_to_position, [A == move_joints([90, 0, 0, 30, 0, 0], 0)]) :-
    primitive_action(com(v(move, []), nil, f(robot, []),
                         tskpln([], [], [gl1(to, dim7(9000, 0, 0, 3000, 0, 0, 0))])), A).

test(affix_unfix, [A-U == affix(G, B)-unfix(G, B)]) :-
    g(G), b(_, B),
    primitive_action(com(v(affix, []), nil, G, tskpln([], [], [gl(to, box, [loc(of, box, [])])])), A),
    primitive_action(com(v(unfix, []), nil, G, tskpln([src(from, box, [loc(of, box, [])])], [], [])), U).

test(find, [A == find(B)]) :-
    b(_, B),
    primitive_action(com(v(find, []), nil, B, tskpln([], [], [])), A).

test(assign) :-
    primitive_action(com(v(assign, []), nil, f(safe_place, []),
                         tskpln([], [], [gl1(to, dim6(17, 0, 0, 0, 0, 0))])), A),
    A = assign(safe_place, xyzrpy(X, 0.0, 0.0, 0, 0, 0)),
    assertion(abs(X - 431.8) < 1e-9).

test(roll_anticlockwise_and_clockwise, [As == [turn(z, B, 90), turn(z, B, -90)]]) :-
    b(_, B),
    findall(A, ( member(Adv, [anticlockwise, clockwise]),
                 primitive_action(com(v(roll, [Adv]), B, f(degrees, [adj2(90)]),
                                      tskpln([], [], [])), A) ),
            As).

test(pitch_yaw_axes, [Axes == [y, x]]) :-
    b(_, B),
    findall(Ax, ( member(V, [pitch, yaw]),
                  primitive_action(com(v(V, []), B, f(degrees, [adj2(12)]),
                                       tskpln([], [], [])), turn(Ax, _, 12)) ),
            Axes).

test(roll_radians, [D =:= 90]) :-
    b(_, B),
    R is pi / 2,
    primitive_action(com(v(roll, []), B, f(radians, [adj2(R)]), tskpln([], [], [])),
                     turn(z, _, D0)),
    D is round(D0).

test(open_close_units, [As == [gripper(open, 10), gripper(close, 20)]]) :-
    g(G),
    primitive_action(com(v(open, []), G, f(units, [adj2(10)]), tskpln([], [], [])), A1),
    primitive_action(com(v(close, []), G, f(units, [adj2(20)]), tskpln([], [], [])), A2),
    As = [A1, A2].

test(open_the_gripper_fully, [A == gripper(open, full)]) :-
    g(G),
    primitive_action(com(v(open, []), nil, G, tskpln([], [], [])), A).

test(open_box_is_not_primitive, [fail]) :-
    b(_, B),
    primitive_action(com(v(open, []), nil, B, tskpln([], [], [])), _).

test(taught_verb_not_primitive, [fail]) :-
    b(_, B),
    primitive_action(com(v(grasp, []), nil, B, tskpln([], [], [])), _).

test(move_without_goal_not_primitive, [fail]) :-
    b(_, B),
    primitive_action(com(v(move, []), nil, B, tskpln([], [], [])), _).

:- end_tests(tasks_primitive_forms).

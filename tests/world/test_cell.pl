/*  Cell files: the demo cell and the checks made while reading one.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/world/cell').

:- begin_tests(world_cell).

demo_(Cell) :-
    cell_load(tskmstr(cells/demo), Cell).

minimal_(Extra, Terms) :-
    append([ cell_format(1),
             units(mm, degrees),
             robot(tskmstr(robots/excalibur)),
             base(xyzrpy(0,0,0,0,0,0)),
             tool(xyzrpy(0,0,100,0,0,0)),
             table(z(0), area(0,0,100,100)),
             part_type(box, [height(10), silhouette([rect(0,0,10,10,0)]),
                             features([top-xyzrpy(0,0,-10,0,0,180)])])
           ], Extra, Terms).

bad_(Extra, Reason) :-
    minimal_(Extra, Terms),
    catch(cell_from_terms(test, Terms, _), E, true),
    E = error(tskmstr(bad_cell(test, _, Reason)), _).

test(demo_has_the_dialogue_parts, Names == [bolt1, bolt2, disk, nut,
                                            pallet, plate, t_section]) :-
    demo_(Cell),
    findall(N, cell_part(Cell, N, _, _, _), Ns),
    msort(Ns, Names).

test(demo_disk_only_in_the_scene, Status == unknown) :-
    demo_(Cell),
    cell_part(Cell, disk, disk, table(X, _, _), Status),
    X =:= 431.8.

test(demo_disk_has_grasp_point) :-
    demo_(Cell),
    cell_part_type(Cell, disk, Props),
    memberchk(features(Fs), Props),
    memberchk(grasp_point-_, Fs).

test(demo_cameras_are_512_by_128, Images == [image(512,128),
                                             image(512,128)]) :-
    demo_(Cell),
    findall(I, ( cell_camera(Cell, _, P), memberchk(image(W,H), P),
                 I = image(W,H) ), Images).

test(demo_robot_is_excalibur_with_its_own_base,
     [Spec, Base] == [tskmstr(robots/excalibur), default]) :-
    demo_(Cell),
    cell_robot(Cell, Spec, Base).

test(base_override, Base == xyzrpy(0,0,0,0,0,0)) :-
    minimal_([], Terms),
    cell_from_terms(test, Terms, Cell),
    cell_robot(Cell, _, Base).

test(duplicate_tool, Reason = duplicate(tool(_))) :-
    bad_([tool(xyzrpy(0,0,1,0,0,0)), tool(xyzrpy(0,0,2,0,0,0))], Reason).

test(demo_straight_within_50_mm_of_a_grasp,
     Paths == [approach-straight(50), depart-straight(50)]) :-
    demo_(Cell),
    findall(P-X, cell_motion_default(Cell, pick, P, X), Paths).

%   Per verb: every standard-task verb approaches and departs straight;
%   the thesis's taught verbs (grasp, insert, stack) have no default.
test(demo_defaults_per_verb) :-
    demo_(Cell),
    forall(member(V, [pick, take, grab, get, put, place, set, drop,
                      release]),
           assertion(cell_motion_default(Cell, V, approach, straight(50)))),
    forall(member(V, [grasp, insert, stack]),
           assertion(\+ cell_motion_default(Cell, V, _, _))).

test(demo_travel_is_joint_interpolated, X == joint) :-
    demo_(Cell),
    once(cell_motion_default(Cell, move, travel, X)).

test(bad_motion_default, Reason = domain_error(motion_path, curved)) :-
    bad_([motion_default(grasp, approach, curved)], Reason).

test(bad_approach_feature,
     Reason = domain_error(approach_feature(wedge), bottom)) :-
    bad_([part_type(wedge, [height(5), silhouette([rect(0,0,5,5,0)]),
                            features([top-xyzrpy(0,0,-5,0,0,180)]),
                            approach(bottom)])], Reason).

test(demo_nut_approach_top) :-
    demo_(Cell),
    cell_part_type(Cell, nut, Props),
    assertion(memberchk(approach(top), Props)).

test(bad_motion_phase, Reason = type_error(oneof(_), sideways)) :-
    bad_([motion_default(grasp, sideways, joint)], Reason).

test(minimal_cell_loads) :-
    minimal_([], Terms),
    cell_from_terms(test, Terms, Cell),
    cell_table(Cell, 0, area(0,0,100,100)).

test(directive_is_refused, Reason == directive) :-
    bad_([(:- writeln(hello))], Reason).

test(rule_is_refused, Reason == rule) :-
    bad_([(part(a, box, table(0,0,0), known) :- true)], Reason).

test(unknown_fact_is_refused, Reason == unknown_fact) :-
    bad_([colour(red)], Reason).

test(missing_robot_is_named, Reason == missing(robot/1)) :-
    minimal_([], Terms0),
    exclude([T]>>(T = robot(_)), Terms0, Terms),
    catch(cell_from_terms(test, Terms, _), E, true),
    E = error(tskmstr(bad_cell(test, _, Reason)), _).

test(unknown_part_type, Reason == unknown_type(crate)) :-
    bad_([part(a, crate, table(0,0,0), known)], Reason).

test(unknown_support, Reason == unknown_support(shelf)) :-
    bad_([part(a, box, onto(top, shelf, 0), known)], Reason).

test(unknown_support_feature, Reason == unknown_feature(side, b)) :-
    bad_([part(a, box, onto(side, b, 0), known),
          part(b, box, table(0,0,0), known)], Reason).

test(support_cycle, Reason = support_cycle(_)) :-
    bad_([part(a, box, onto(top, b, 0), known),
          part(b, box, onto(top, a, 0), known)], Reason).

test(unknown_part_must_be_on_table, Reason == unknown_part_not_on_table(a)) :-
    bad_([part(b, box, table(0,0,0), known),
          part(a, box, onto(top, b, 0), unknown)], Reason).

test(duplicate_part, Reason == duplicate(a)) :-
    bad_([part(a, box, table(0,0,0), known),
          part(a, box, table(5,0,0), known)], Reason).

test(bad_shape, Reason = type_error(shape, triangle(1))) :-
    bad_([part_type(wedge, [height(1), silhouette([triangle(1)]),
                            features([])])], Reason).

test(bad_status, Reason == domain_error(part_status, lost)) :-
    bad_([part(a, box, table(0,0,0), lost)], Reason).

test(nonground_fact, Reason == not_ground) :-
    bad_([part(_, box, table(0,0,0), known)], Reason).

test(missing_file, error(existence_error(source_sink, _), _)) :-
    cell_load('tests/no_such_cell.pl', _).

test(demo_nouns_include_what_vision_finds) :-
    demo_(Cell),
    cell_nouns(Cell, Nouns),
    forall(member(N, [disk, grasp_point, bolt1, head, shaft, hole1, plate,
                      gripper, pallet, t_section, nut]),
           memberchk(N, Nouns)).

test(part_named_gripper, Reason == domain_error(part_name, gripper)) :-
    bad_([part(gripper, box, table(0,0,0), known)], Reason).

test(not_a_cell, error(type_error(cell, demo), _)) :-
    cell_part(demo, _, _, _, _).

test(unbound_cell, error(instantiation_error, _)) :-
    cell_camera(_, 1, _).

:- end_tests(world_cell).

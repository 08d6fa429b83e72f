/*  The world model of a cell (prolog/world/world_build.pl): the arcs
    of the robot, the parts and the labels, and assigned labels.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/world_build').
:- use_module('../fixtures/world_fixture').

:- begin_tests(world_build).
test(cell_world_leaves_out_unknown_parts, fail) :-
    blocks_world(W),
    world_node(W, node(stray, stray)).

test(cell_scene_has_unknown_parts) :-
    cell_load('tests/world/blocks_cell.pl', Cell),
    cell_scene_world(Cell, W),
    world_location(W, node(stray, stray), HT),
    ht_p(HT, v(X, Y, Z)),
    abs(X - 600) < 1.0e-9, abs(Y - 100) < 1.0e-9, abs(Z) < 1.0e-9.

test(block_a_rests_on_block_b) :-
    blocks_world(W),
    world_location(W, node(block_a, block_a), A),
    world_location(W, node(top, block_b), BTop),
    ht_rot(x, 180, On),
    ht_compose(A, On, ATurned),
    near_ht(ATurned, BTop),
    ht_p(A, v(500.0, Y, 40.0)),
    abs(Y) < 1.0e-9.

test(figure_5_18_flags, [FA, FB] == [unfixed, fixed]) :-
    blocks_world(W),
    world_arc_between(W, node(block_a, block_a), node(top, block_b),
                      arc(node(block_a, block_a), FA, _, FB, _)).

test(demo_bolt_head_on_the_pallet) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    world_location(W, node(head, bolt1), H),
    ht_xyzrpy(H, xyzrpy(X, Y, Z, _, _, _)),
    abs(X - 270) < 1.0e-9, abs(Y - 385) < 1.0e-9, abs(Z - 35) < 1.0e-9.

test(assign_makes_a_labelled_world_feature) :-
    blocks_world(W0),
    world_assign(W0, safe_place, xyzrpy(431.8, 0, 0, 0, 0, 0), W),
    world_location(W, node(safe_place, world), HT),
    xyzrpy_ht(xyzrpy(431.8, 0, 0, 0, 0, 0), HT0),
    near_ht(HT, HT0),
    world_path(W, node(world, world), node(safe_place, world), Steps),
    steps_labels(Steps, [u(safe_place)]).

test(reassign_replaces) :-
    blocks_world(W0),
    world_assign(W0, spot, xyzrpy(1, 2, 3, 0, 0, 0), W1),
    world_assign(W1, spot, xyzrpy(4, 5, 6, 0, 0, 0), W),
    world_location(W, node(spot, world), HT),
    ht_p(HT, v(X, _, _)),
    X =:= 4.

test(assign_world_is_refused, error(domain_error(label, world), _)) :-
    blocks_world(W0),
    world_assign(W0, world, xyzrpy(1, 2, 3, 0, 0, 0), _).

test(robot_arcs_of_a_cell, Labels == ['E', 'T6', 'TOOL']) :-
    blocks_world(W),
    world_path(W, node(world, world), node(gripper, gripper), Steps),
    steps_labels(Steps, Labels).

test(world_feature_arcs_hold_a_frame_at_w) :-
    ht_trans(1, 2, 3, HT),
    world_feature_arcs(p, node(top, p), HT, fixed, Arcs),
    Arcs = [arc(node(world, world), fixed, t(w(p), HT), fixed,
                node(w(p), world)),
            arc(node(w(p), world), fixed, t(at, I), fixed, node(top, p))],
    ht_identity(I),
    empty_meta(M),
    world_from_arcs(M, Arcs, W),
    world_location(W, node(top, p), HT1),
    near_ht(HT, HT1).

test(part_feature_arcs_of_a_type,
     Labels == [feat(p, top), feat(p, grasp_point)]) :-
    cell_load('tests/world/blocks_cell.pl', Cell),
    cell_part_type(Cell, block, Props),
    part_feature_arcs(p, Props, Arcs),
    findall(L, member(arc(node(p, p), fixed, t(L, _), fixed, _), Arcs),
            Labels).

test(part_feature_arcs_without_features, Arcs == []) :-
    part_feature_arcs(p, [features([])], Arcs).

test(assign_an_ill_formed_pose, error(type_error(xyzrpy, at(1, 2)), _)) :-
    blocks_world(W0),
    world_assign(W0, spot, at(1, 2), _).

test(assign_a_non_atom_label, error(type_error(atom, 3), _)) :-
    blocks_world(W0),
    world_assign(W0, 3, xyzrpy(1, 2, 3, 0, 0, 0), _).

:- end_tests(world_build).

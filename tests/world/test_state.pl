/*  What the world model knows beside its arcs
    (prolog/world/world_state.pl): robot, joints, parts, object library,
    cameras, table; the arm's T6; snapshots.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module(library(pairs)).
:- use_module('../../prolog/world/world_state').
:- use_module('../../prolog/world/world_build', [world_feature_arcs/5]).
:- use_module('../fixtures/world_fixture').

:- begin_tests(world_state).
% world_set_t6/5: the arm's arc and more arcs in one update, the same
% world as world_set_t6/4 and then world_update_arcs/4.
test(set_t6_with_arcs_is_set_t6_then_update) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W0),
    world_t6(W0, T6a),
    ht_trans(0, 0, 5, Up),
    ht_compose(T6a, Up, T6),
    Arcs = [arc(node(gripper, gripper), unfixed, t(at, Up), unfixed,
                node(xyzrpy(1,2,3,0,0,0), world))],
    world_set_t6(W0, T6, [1, 2, 3, 4, 5, 6], Arcs, W),
    world_set_t6(W0, T6, [1, 2, 3, 4, 5, 6], W1),
    world_update_arcs(W1, [], Arcs, W2),
    W == W2,
    world_joints(W, [1, 2, 3, 4, 5, 6]).

test(demo_gripper_is_where_the_arm_is) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    world_robot(W, Robot),
    world_joints(W, J),
    robot_fk_tool(Robot, J, G),
    world_location(W, node(gripper, gripper), G1),
    near_ht(G, G1).

test(snapshot_and_restore_leave_no_trace) :-
    blocks_world(W0),
    world_snapshot(W0, Snap),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W1),
    world_isolate_tool(W1, W2),
    world_assign(W2, spot, xyzrpy(1, 2, 3, 0, 0, 0), W3),
    world_restore(W3, Snap, W),
    findall(A, world_arc(W, A), Arcs),
    findall(A, world_arc(W0, A), Arcs0),
    Arcs == Arcs0,
    \+ world_node(W, node(spot, world)),
    world_node(W, node(w(block_b), world)).

test(restore_needs_a_snapshot, error(type_error(world, snap), _)) :-
    blocks_world(W0),
    world_restore(W0, snap, _).

test(features_of_a_part, Fs == [top, grasp_point]) :-
    blocks_world(W),
    world_part_features(W, block_a, Fs).

test(features_of_unknown_part, error(tskmstr(unknown_part(stray)), _)) :-
    blocks_world(W),
    world_part_features(W, stray, _).

test(cameras_and_table_of_a_cell, [Ids, Z] == [[1], 0]) :-
    blocks_world(W),
    world_cameras(W, Cameras),
    pairs_keys(Cameras, Ids),
    Cameras = [_-Props],
    memberchk(image(512, 128), Props),
    world_table_z(W, Z).

test(world_from_arcs_keeps_its_meta,
     [R, J, P, Ty, C, Z] == [none, [1, 2], [p-t], [t-[]], [], 5]) :-
    world_from_arcs(meta(none, [1, 2], [p-t], [t-[]], [], 5), [], W),
    world_robot(W, R),
    world_joints(W, J),
    world_parts(W, P),
    findall(T-Ps, world_object_type(W, T, Ps), Ty),
    world_cameras(W, C),
    world_table_z(W, Z).

% The configuration's key: equal configurations (however made) give the
% same atom, another robot, library, camera list or table height
% another; the joints and parts (what changes) do not count.
test(config_key_is_the_configurations) :-
    world_from_arcs(meta(none, [1, 2], [p-t], [t-[]], [], 5), [], W1),
    world_from_arcs(meta(none, [3, 4], [q-t], [t-[]], [], 5), [], W2),
    world_from_arcs(meta(none, [1, 2], [p-t], [t-[h(1)]], [], 5), [], W3),
    world_from_arcs(meta(none, [1, 2], [p-t], [t-[]], [], 6), [], W4),
    world_from_arcs(meta(r, [1, 2], [p-t], [t-[]], [], 5), [], W5),
    world_from_arcs(meta(none, [1, 2], [p-t], [t-[]], [1-[]], 5), [], W6),
    maplist(world_config_key, [W1, W2, W3, W4, W5, W6],
            [K1, K2, K3, K4, K5, K6]),
    assertion(atom(K1)),
    assertion(K1 == K2),
    sort([K1, K3, K4, K5, K6], Distinct),
    assertion(length(Distinct, 5)),
    duplicate_term(W1, W1c),
    world_config_key(W1c, K1c),
    assertion(K1c == K1).

test(config_key_of_a_non_world, error(type_error(world, w), _)) :-
    world_config_key(w, _).

test(object_types_are_the_library, Types == Types0) :-
    blocks_world(W),
    world_object_types(W, Types),
    findall(T-Ps, world_object_type(W, T, Ps), Types0),
    Types = [block-_, plate-_].

test(object_types_of_a_non_world, error(type_error(world, w), _)) :-
    world_object_types(w, _).

test(cameras_of_a_non_world, error(type_error(world, w), _)) :-
    world_cameras(w, _).

test(table_of_an_unbound_world, error(instantiation_error, _)) :-
    world_table_z(_, _).

test(add_part_makes_it_known) :-
    blocks_world(W0),
    ht_trans(10, 20, 0, HT),
    world_feature_arcs(p, node(p, p), HT, unfixed, Arcs),
    world_add_part(W0, p, block, Arcs, W),
    world_part_type(W, p, block),
    world_location(W, node(p, p), HT1),
    near_ht(HT, HT1),
    \+ world_part_type(W0, p, _).

test(add_a_known_part, error(tskmstr(part_exists(block_a)), _)) :-
    blocks_world(W0),
    world_add_part(W0, block_a, block, [], _).

test(add_a_part_of_an_unknown_type,
     error(tskmstr(unknown_part_type(gear)), _)) :-
    blocks_world(W0),
    world_add_part(W0, g, gear, [], _).

test(add_a_part_named_by_a_number, error(type_error(atom, 7), _)) :-
    blocks_world(W0),
    world_add_part(W0, 7, block, [], _).

:- end_tests(world_state).

/*  The affixment graph: paths, locations, cycles, affixment and
    isolate_tool (thesis 5.6.1), on hand-made graphs and on cells.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../prolog/kinematics').
:- use_module('../prolog/world/cell').
:- use_module('../prolog/world/world').

:- begin_tests(world_graph).

meta_(meta(none, [], [], [], [], 0)).

tr_(X, Y, Z, T) :- ht_trans(X, Y, Z, T).

near_(A, B) :-
    ht_distance(A, B, D),
    D < 1.0e-6.

p_(HT, v(X, Y, Z)) :- HT = ht(_, _, _, v(X, Y, Z)).

% world -a-> a -b-> b -c-> c, and a short cut world -> c.
ring_(W) :-
    tr_(1, 0, 0, T1), tr_(0, 2, 0, T2), tr_(0, 0, 3, T3), tr_(5, 5, 5, T4),
    meta_(M),
    world_from_arcs(M,
        [ arc(node(world,world), fixed, t(a, T1), fixed, node(a,a)),
          arc(node(a,a), fixed, t(b, T2), fixed, node(b,b)),
          arc(node(b,b), fixed, t(c, T3), fixed, node(c,c)),
          arc(node(c,c), fixed, t(d, T4), fixed, node(world,world))
        ], W).

test(path_is_shortest_through_a_cycle, Labels == [inv(d)]) :-
    ring_(W),
    world_path(W, node(world,world), node(c,c), Steps),
    steps_factors(Steps, Labels).

test(location_along_arcs) :-
    ring_(W),
    world_location(W, node(b,b), HT),
    p_(HT, v(X, Y, Z)),
    X =:= 1, Y =:= 2, Z =:= 0.

test(location_against_an_arc, [X, Y, Z] =@= [-5.0, -5.0, -5.0]) :-
    ring_(W),
    world_location(W, node(c,c), HT),
    p_(HT, v(X0, Y0, Z0)),
    maplist([A, B]>>(B is float(A)), [X0, Y0, Z0], [X, Y, Z]).

test(locate_there_and_back_is_identity) :-
    ring_(W),
    world_locate(W, node(a,a), node(c,c), AC),
    world_locate(W, node(c,c), node(a,a), CA),
    ht_compose(AC, CA, I),
    ht_identity(I0),
    near_(I, I0).

test(same_frame_is_identity, Steps == []) :-
    ring_(W),
    world_path(W, node(b,b), node(b,b), Steps).

test(unknown_frame_is_named,
     error(tskmstr(unknown_frame(node(hole9, plate))), _)) :-
    ring_(W),
    world_location(W, node(hole9, plate), _).

test(no_path_between_components,
     error(tskmstr(no_path(node(world,world), node(y,y))), _)) :-
    ring_(W0),
    tr_(0, 0, 1, T),
    world_update_arcs(W0, [], [arc(node(x,x), fixed, t(xy, T), fixed,
                                   node(y,y))], W),
    world_location(W, node(y,y), _).

% world_locations/4: one search, the very terms world_locate/4 gives
% (same path, same product), from the world and from another frame.
test(locations_are_those_of_locate) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    findall(N, world_node(W, N), Nodes),
    forall(member(From, [node(world, world), node(gripper, gripper)]),
           ( world_locations(W, From, Nodes, HTs),
             maplist([N, HT]>>world_locate(W, From, N, HT), Nodes, HTs0),
             HTs == HTs0,
             % one node at a time: the search stops once it is found
             forall(nth1(I, Nodes, N),
                    ( nth1(I, HTs0, HT0),
                      world_locations(W, From, [N], [HT1]),
                      HT1 == HT0 )) )).

test(locations_of_no_nodes, HTs == []) :-
    ring_(W),
    world_locations(W, node(nowhere, x), [], HTs).

test(locations_name_an_unknown_frame,
     error(tskmstr(unknown_frame(node(hole9, plate))), _)) :-
    ring_(W),
    world_locations(W, node(world,world), [node(a,a), node(hole9, plate)],
                    _).

test(locations_name_the_first_node_without_one,
     error(tskmstr(no_path(node(a,a), node(y,y))), _)) :-
    ring_(W0),
    tr_(0, 0, 1, T),
    world_update_arcs(W0, [], [arc(node(x,x), fixed, t(xy, T), fixed,
                                   node(y,y))], W),
    world_locations(W, node(a,a), [node(y,y), node(hole9, plate)], _).

test(locations_name_the_node_without_a_path,
     error(tskmstr(no_path(node(a,a), node(y,y))), _)) :-
    ring_(W0),
    tr_(0, 0, 1, T),
    world_update_arcs(W0, [], [arc(node(x,x), fixed, t(xy, T), fixed,
                                   node(y,y))], W),
    world_locations(W, node(a,a), [node(c,c), node(y,y)], _).

% world_set_t6/5: the arm's arc and more arcs in one update, the same
% world as world_set_t6/4 and then world_update_arcs/4.
test(set_t6_with_arcs_is_set_t6_then_update) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W0),
    world_t6(W0, T6a),
    tr_(0, 0, 5, Up),
    ht_compose(T6a, Up, T6),
    Arcs = [arc(node(gripper, gripper), unfixed, t(at, Up), unfixed,
                node(xyzrpy(1,2,3,0,0,0), world))],
    world_set_t6(W0, T6, [1, 2, 3, 4, 5, 6], Arcs, W),
    world_set_t6(W0, T6, [1, 2, 3, 4, 5, 6], W1),
    world_update_arcs(W1, [], Arcs, W2),
    W == W2,
    world_joints(W, [1, 2, 3, 4, 5, 6]).

% An arc replaced in place (the arm's T6 arc) keeps the index without
% rebuilding it: the world is the very term a full rebuild makes (that
% of world_from_arcs/3 on the same arcs), and replacing an arc by one in
% the other direction is a full rebuild with the adjacency turned.
test(arc_replaced_in_place_is_a_rebuilt_world) :-
    ring_(W0),
    tr_(0, 7, 0, T),
    New = arc(node(a,a), fixed, t(b2, T), unfixed, node(b,b)),
    world_update_arcs(W0, [], [New], W),
    findall(A, world_arc(W, A), Arcs),
    meta_(M),
    world_from_arcs(M, Arcs, W1),
    W == W1,
    world_location(W, node(b,b), HT),
    p_(HT, v(1.0, 7.0, 0.0)).

% world_arcs/2: the arcs of world_arc/2, in its order, in one list.
test(arcs_in_one_list, Arcs-N == All-4) :-
    ring_(W),
    findall(A, world_arc(W, A), All),
    world_arcs(W, Arcs),
    length(Arcs, N).

test(arcs_of_a_non_world, [error(type_error(world, foo))]) :-
    world_arcs(foo, _).

test(arc_reversed_is_a_rebuilt_world) :-
    ring_(W0),
    tr_(0, -2, 0, T),
    New = arc(node(b,b), fixed, t(b2, T), fixed, node(a,a)),
    world_update_arcs(W0, [], [New], W),
    findall(A, world_arc(W, A), Arcs),
    meta_(M),
    world_from_arcs(M, Arcs, W1),
    W == W1,
    world_path(W, node(world,world), node(b,b), [fwd(_), bwd(_)]).

test(empty_update_is_the_same_world) :-
    ring_(W0),
    world_update_arcs(W0, [], [], W),
    W == W0.

% A beam resting on two posts: two paths of equal length from the world,
% and a long way round through a chain; the search ends and takes the
% fewest arcs.
test(part_resting_on_two_others, Len == 3) :-
    tr_(0, 0, 10, T), tr_(100, 0, 0, T100), tr_(0, 0, -10, Tdown),
    meta_(M),
    findall(arc(node(chain, I0), fixed, t(l, T), fixed, node(chain, I1)),
            ( between(1, 20, I0), I1 is I0 + 1 ), Chain),
    world_from_arcs(M,
        [ arc(node(world,world), fixed, t(p1, T), fixed, node(post1,post1)),
          arc(node(world,world), fixed, t(p2, T100), fixed,
              node(post2,post2)),
          arc(node(post1,post1), fixed, t(on1, T), unfixed, node(beam,beam)),
          arc(node(post2,post2), fixed, t(on2, Tdown), unfixed,
              node(beam,beam)),
          arc(node(world,world), fixed, t(l, T), fixed, node(chain, 1)),
          arc(node(chain, 21), fixed, t(l, T), fixed, node(top, beam)),
          arc(node(beam,beam), fixed, t(top, T), fixed, node(top, beam))
        | Chain ], W),
    world_path(W, node(world,world), node(top,beam), Steps),
    length(Steps, Len).

test(arc_between_two_nodes_is_replaced, Labels == [b2]) :-
    ring_(W0),
    tr_(0, 9, 0, T),
    world_update_arcs(W0, [], [arc(node(b,b), fixed, t(b2, T), fixed,
                                   node(a,a))], W),
    world_arc_between(W, node(a,a), node(b,b), arc(_, _, t(L, _), _, _)),
    Labels = [L].

test(bad_flag_is_refused, error(domain_error(affixment_flag, sticky), _)) :-
    meta_(M),
    tr_(0, 0, 0, T),
    world_from_arcs(M, [arc(node(world,world), sticky, t(a, T), fixed,
                            node(a,a))], _).

test(arc_to_itself_is_refused,
     error(domain_error(arc_between_two_frames, _), _)) :-
    meta_(M),
    tr_(0, 0, 0, T),
    world_from_arcs(M, [arc(node(a,a), fixed, t(a, T), fixed, node(a,a))],
                    _).

% ----------------------------------------------------------------------
% Cells

blocks_(W) :-
    cell_load('tests/world/blocks_cell.pl', Cell),
    cell_world(Cell, W).

test(cell_world_leaves_out_unknown_parts, fail) :-
    blocks_(W),
    world_node(W, node(stray, stray)).

test(cell_scene_has_unknown_parts) :-
    cell_load('tests/world/blocks_cell.pl', Cell),
    cell_scene_world(Cell, W),
    world_location(W, node(stray, stray), HT),
    p_(HT, v(X, Y, Z)),
    abs(X - 600) < 1.0e-9, abs(Y - 100) < 1.0e-9, abs(Z) < 1.0e-9.

test(block_a_rests_on_block_b) :-
    blocks_(W),
    world_location(W, node(block_a, block_a), A),
    world_location(W, node(top, block_b), BTop),
    ht_rot(x, 180, On),
    ht_compose(A, On, ATurned),
    near_(ATurned, BTop),
    p_(A, v(500.0, Y, 40.0)),
    abs(Y) < 1.0e-9.

test(figure_5_18_flags, [FA, FB] == [unfixed, fixed]) :-
    blocks_(W),
    world_arc_between(W, node(block_a, block_a), node(top, block_b),
                      arc(node(block_a, block_a), FA, _, FB, _)).

test(demo_gripper_is_where_the_arm_is) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    world_robot(W, Robot),
    world_joints(W, J),
    robot_fk_tool(Robot, J, G),
    world_location(W, node(gripper, gripper), G1),
    near_(G, G1).

test(demo_bolt_head_on_the_pallet) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    world_location(W, node(head, bolt1), H),
    ht_xyzrpy(H, xyzrpy(X, Y, Z, _, _, _)),
    abs(X - 270) < 1.0e-9, abs(Y - 385) < 1.0e-9, abs(Z - 35) < 1.0e-9.

test(tool_assembly_is_the_gripper_at_first, Carried == [gripper, palm]) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    world_tool_assembly(W, A),
    findall(F, ( member(F, [gripper, palm]),
                 world_tool_path(A, node(F, gripper), _) ), Carried).

test(affix_makes_the_held_frame_carried) :-
    blocks_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W),
    world_tool_assembly(W, A),
    world_tool_path(A, node(block_a, block_a), _),
    world_tool_assembly(W0, A0),
    \+ world_tool_path(A0, node(block_a, block_a), _).

test(isolate_keeps_what_rests_on_the_held_block) :-
    blocks_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W1),
    world_isolate_tool(W1, W),
    % block B no longer rests on the table; block A still on block B
    \+ world_node(W, node(w(block_b), world)),
    world_arc_between(W, node(block_a, block_a), node(top, block_b), _),
    world_path(W, node(gripper, gripper), node(block_a, block_a), _).

test(isolate_leaves_block_b_when_a_is_held) :-
    blocks_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_a), W1),
    world_isolate_tool(W1, W),
    \+ world_arc_between(W, node(block_a, block_a), node(top, block_b), _),
    world_location(W0, node(block_b, block_b), B0),
    world_location(W, node(block_b, block_b), B),
    near_(B0, B).

test(unfix_then_isolate_leaves_the_part_in_place) :-
    blocks_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_a), W1),
    world_unfix(W1, node(gripper, gripper), node(grasp_point, block_a), W2),
    world_isolate_tool(W2, W),
    world_location(W0, node(block_a, block_a), A0),
    world_location(W, node(block_a, block_a), A),
    near_(A0, A),
    world_tool_assembly(W, Tool),
    \+ world_tool_path(Tool, node(block_a, block_a), _).

test(clamped_part_cannot_be_carried,
     error(tskmstr(fixed_to_world(node(clamp, clamp))), _)) :-
    blocks_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, clamp), W),
    world_isolate_tool(W, _).

test(unfix_without_arc, error(tskmstr(not_affixed(_, _)), _)) :-
    blocks_(W0),
    world_unfix(W0, node(gripper, gripper), node(grasp_point, block_a), _).

test(affix_a_frame_to_itself, error(domain_error(distinct_frames, _), _)) :-
    blocks_(W0),
    world_affix(W0, node(gripper, gripper), node(gripper, gripper), _).

test(assign_makes_a_labelled_world_feature) :-
    blocks_(W0),
    world_assign(W0, safe_place, xyzrpy(431.8, 0, 0, 0, 0, 0), W),
    world_location(W, node(safe_place, world), HT),
    xyzrpy_ht(xyzrpy(431.8, 0, 0, 0, 0, 0), HT0),
    near_(HT, HT0),
    world_path(W, node(world, world), node(safe_place, world), Steps),
    steps_factors(Steps, [u(safe_place)]).

test(reassign_replaces) :-
    blocks_(W0),
    world_assign(W0, spot, xyzrpy(1, 2, 3, 0, 0, 0), W1),
    world_assign(W1, spot, xyzrpy(4, 5, 6, 0, 0, 0), W),
    world_location(W, node(spot, world), HT),
    p_(HT, v(X, _, _)),
    X =:= 4.

test(assign_world_is_refused, error(domain_error(label, world), _)) :-
    blocks_(W0),
    world_assign(W0, world, xyzrpy(1, 2, 3, 0, 0, 0), _).

test(snapshot_and_restore_leave_no_trace) :-
    blocks_(W0),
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
    blocks_(W0),
    world_restore(W0, snap, _).

% A thing that is not a world model is an error, not a failure (a failed
% location query would read as "no such frame").
test(location_in_a_non_world, error(type_error(world, demo), _)) :-
    world_location(demo, node(world, world), _).

test(nodes_of_an_unbound_world, error(instantiation_error, _)) :-
    world_node(_, _).

test(affix_in_a_non_world, error(type_error(world, [a]), _)) :-
    world_affix([a], node(gripper, gripper), node(top, block_a), _).

test(identity_of_a_non_ht, error(type_error(ht, at), _)) :-
    ht_is_identity(at).

test(factors_of_a_non_list, error(type_error(list, path), _)) :-
    steps_factors(path, _).

test(tool_path_in_a_non_assembly, error(type_error(tool_assembly, w), _)) :-
    world_tool_path(w, node(gripper, gripper), _).

test(features_of_a_part, Fs == [top, grasp_point]) :-
    blocks_(W),
    world_part_features(W, block_a, Fs).

test(features_of_unknown_part, error(tskmstr(unknown_part(stray)), _)) :-
    blocks_(W),
    world_part_features(W, stray, _).

:- end_tests(world_graph).

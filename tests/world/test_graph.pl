/*  The arc graph of the world model (prolog/world/world_graph.pl):
    paths, locations, cycles, updates and the index, the reach along
    fixed flags, on hand-made graphs and on cells (thesis 5.6.1).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/world_graph').
:- use_module('../fixtures/world_fixture').

:- begin_tests(world_graph).
test(path_is_shortest_through_a_cycle, Labels == [inv(d)]) :-
    ring_world(W),
    world_path(W, node(world,world), node(c,c), Steps),
    steps_labels(Steps, Labels).

test(location_along_arcs) :-
    ring_world(W),
    world_location(W, node(b,b), HT),
    ht_p(HT, v(X, Y, Z)),
    X =:= 1, Y =:= 2, Z =:= 0.

test(location_against_an_arc, [X, Y, Z] =@= [-5.0, -5.0, -5.0]) :-
    ring_world(W),
    world_location(W, node(c,c), HT),
    ht_p(HT, v(X0, Y0, Z0)),
    maplist([A, B]>>(B is float(A)), [X0, Y0, Z0], [X, Y, Z]).

test(locate_there_and_back_is_identity) :-
    ring_world(W),
    world_locate(W, node(a,a), node(c,c), AC),
    world_locate(W, node(c,c), node(a,a), CA),
    ht_compose(AC, CA, I),
    ht_identity(I0),
    near_ht(I, I0).

test(same_frame_is_identity, Steps == []) :-
    ring_world(W),
    world_path(W, node(b,b), node(b,b), Steps).

test(unknown_frame_is_named,
     error(tskmstr(unknown_frame(node(hole9, plate))), _)) :-
    ring_world(W),
    world_location(W, node(hole9, plate), _).

test(no_path_between_components,
     error(tskmstr(no_path(node(world,world), node(y,y))), _)) :-
    ring_world(W0),
    ht_trans(0, 0, 1, T),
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
    ring_world(W),
    world_locations(W, node(nowhere, x), [], HTs).

test(locations_name_an_unknown_frame,
     error(tskmstr(unknown_frame(node(hole9, plate))), _)) :-
    ring_world(W),
    world_locations(W, node(world,world), [node(a,a), node(hole9, plate)],
                    _).

test(locations_name_the_first_node_without_one,
     error(tskmstr(no_path(node(a,a), node(y,y))), _)) :-
    ring_world(W0),
    ht_trans(0, 0, 1, T),
    world_update_arcs(W0, [], [arc(node(x,x), fixed, t(xy, T), fixed,
                                   node(y,y))], W),
    world_locations(W, node(a,a), [node(y,y), node(hole9, plate)], _).

test(locations_name_the_node_without_a_path,
     error(tskmstr(no_path(node(a,a), node(y,y))), _)) :-
    ring_world(W0),
    ht_trans(0, 0, 1, T),
    world_update_arcs(W0, [], [arc(node(x,x), fixed, t(xy, T), fixed,
                                   node(y,y))], W),
    world_locations(W, node(a,a), [node(c,c), node(y,y)], _).

% An arc replaced in place (the arm's T6 arc) keeps the index without
% rebuilding it: the world is the very term a full rebuild makes (that
% of world_from_arcs/3 on the same arcs), and replacing an arc by one in
% the other direction is a full rebuild with the adjacency turned.
test(arc_replaced_in_place_is_a_rebuilt_world) :-
    ring_world(W0),
    ht_trans(0, 7, 0, T),
    New = arc(node(a,a), fixed, t(b2, T), unfixed, node(b,b)),
    world_update_arcs(W0, [], [New], W),
    findall(A, world_arc(W, A), Arcs),
    empty_meta(M),
    world_from_arcs(M, Arcs, W1),
    W == W1,
    world_location(W, node(b,b), HT),
    ht_p(HT, v(1.0, 7.0, 0.0)).

% world_arcs/2: the arcs of world_arc/2, in its order, in one list.
test(arcs_in_one_list, Arcs-N == All-4) :-
    ring_world(W),
    findall(A, world_arc(W, A), All),
    world_arcs(W, Arcs),
    length(Arcs, N).

test(arcs_of_a_non_world, [error(type_error(world, foo))]) :-
    world_arcs(foo, _).

test(arc_reversed_is_a_rebuilt_world) :-
    ring_world(W0),
    ht_trans(0, -2, 0, T),
    New = arc(node(b,b), fixed, t(b2, T), fixed, node(a,a)),
    world_update_arcs(W0, [], [New], W),
    findall(A, world_arc(W, A), Arcs),
    empty_meta(M),
    world_from_arcs(M, Arcs, W1),
    W == W1,
    world_path(W, node(world,world), node(b,b), [fwd(_), bwd(_)]).

test(empty_update_is_the_same_world) :-
    ring_world(W0),
    world_update_arcs(W0, [], [], W),
    W == W0.

% A beam resting on two posts: two paths of equal length from the world,
% and a long way round through a chain; the search ends and takes the
% fewest arcs.
test(part_resting_on_two_others, Len == 3) :-
    ht_trans(0, 0, 10, T), ht_trans(100, 0, 0, T100),
    ht_trans(0, 0, -10, Tdown),
    empty_meta(M),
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
    ring_world(W0),
    ht_trans(0, 9, 0, T),
    world_update_arcs(W0, [], [arc(node(b,b), fixed, t(b2, T), fixed,
                                   node(a,a))], W),
    world_arc_between(W, node(a,a), node(b,b), arc(_, _, t(L, _), _, _)),
    Labels = [L].

test(bad_flag_is_refused, error(domain_error(affixment_flag, sticky), _)) :-
    empty_meta(M),
    ht_trans(0, 0, 0, T),
    world_from_arcs(M, [arc(node(world,world), sticky, t(a, T), fixed,
                            node(a,a))], _).

test(arc_to_itself_is_refused,
     error(domain_error(arc_between_two_frames, _), _)) :-
    empty_meta(M),
    ht_trans(0, 0, 0, T),
    world_from_arcs(M, [arc(node(a,a), fixed, t(a, T), fixed, node(a,a))],
                    _).

% A thing that is not a world model is an error, not a failure (a failed
% location query would read as "no such frame").
test(location_in_a_non_world, error(type_error(world, demo), _)) :-
    world_location(demo, node(world, world), _).

test(nodes_of_an_unbound_world, error(instantiation_error, _)) :-
    world_node(_, _).

% ----------------------------------------------------------------------
% The world value and the arcs at a node

test(world_carries_its_data, [D, D1, Arcs] == [foo, bar, Arcs0]) :-
    ht_trans(1, 0, 0, T),
    Arcs0 = [arc(node(world,world), fixed, t(a, T), fixed, node(a,a))],
    arcs_world(Arcs0, foo, W0),
    world_data(W0, D),
    world_set_data(W0, bar, W),
    world_data(W, D1),
    findall(A, world_arc(W, A), Arcs).

test(arcs_of_a_non_list, error(type_error(list, arcs), _)) :-
    arcs_world(arcs, none, _).

test(data_of_a_non_world, error(type_error(world, w), _)) :-
    world_data(w, _).

test(must_be_world_unbound, error(instantiation_error, _)) :-
    must_be_world(_).

test(arcs_at_a_node, Labels == [b, c]) :-
    ring_world(W),
    world_node_arcs(W, node(b,b), Arcs),
    findall(L, member(arc(_, _, t(L, _), _, _), Arcs), Ls),
    msort(Ls, Labels).

test(arcs_at_an_unknown_node, Arcs == []) :-
    ring_world(W),
    world_node_arcs(W, node(nowhere, x), Arcs).

% ----------------------------------------------------------------------
% The reach along fixed flags

test(reach_of_the_last_link_is_the_gripper) :-
    blocks_world(W),
    world_fixed_reach(W, node(t6, robot), ['T6'], R),
    reach_includes(R, node(gripper, gripper)),
    \+ reach_includes(R, node(base, robot)),
    \+ reach_includes(R, node(block_a, block_a)),
    reach_path(R, node(gripper, gripper),
               [fwd(arc(_, _, t('TOOL', _), _, _))]).

test(reach_boundary_is_the_arm_arc, Labels == ['T6']) :-
    blocks_world(W),
    world_fixed_reach(W, node(t6, robot), ['T6'], R),
    reach_boundary(R, Arcs),
    findall(L, member(arc(_, _, t(L, _), _, _), Arcs), Labels).

% Without the exception the arm's arc is fixed both ways: the reach goes
% on to the base, the world and what is fixed to it.
test(reach_through_the_arm_arc_reaches_the_world) :-
    blocks_world(W),
    world_fixed_reach(W, node(t6, robot), [], R),
    reach_includes(R, node(world, world)),
    reach_includes(R, node(block_b, block_b)),
    \+ reach_includes(R, node(nowhere, x)),
    \+ reach_path(R, node(nowhere, x), _).

test(reach_from_an_unknown_frame,
     error(tskmstr(unknown_frame(node(nowhere, x))), _)) :-
    ring_world(W),
    world_fixed_reach(W, node(nowhere, x), [], _).

test(reach_with_a_non_list_exception, error(type_error(list, 'T6'), _)) :-
    ring_world(W),
    world_fixed_reach(W, node(a, a), 'T6', _).

:- end_tests(world_graph).

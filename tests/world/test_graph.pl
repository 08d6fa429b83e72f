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

% world_arcs_key/4: the arcs but one arc's transform.  A world whose arc
% a -b-> b alone was replaced (another transform, the same flags) has
% the same key; another flag, another arc changed, or the key of another
% pair of nodes tells the worlds apart; no arc between the nodes: the
% arc set itself.
test(arcs_key_leaves_one_transform_out) :-
    ring_world(W0),
    ht_trans(0, 7, 0, T),
    world_update_arcs(W0, [], [arc(node(a,a), fixed, t(b, T), fixed,
                                   node(b,b))], W1),
    world_update_arcs(W0, [], [arc(node(a,a), unfixed, t(b, T), fixed,
                                   node(b,b))], W2),
    world_update_arcs(W0, [], [arc(node(b,b), fixed, t(c, T), fixed,
                                   node(c,c))], W3),
    maplist([W, K]>>world_arcs_key(W, node(a,a), node(b,b), K),
            [W0, W1, W2, W3], [K0, K1, K2, K3]),
    assertion(K1 == K0),
    assertion(K2 \== K0),
    assertion(K3 \== K0),
    world_arcs_key(W0, node(b,b), node(a,a), K0r),
    assertion(K0r == K0),
    world_arcs_key(W0, node(c,c), node(b,b), Kc0),
    world_arcs_key(W1, node(c,c), node(b,b), Kc1),
    assertion(Kc0 \== Kc1),
    world_arcs_key(W0, node(a,a), node(c,c), Knone),
    W0 = world(Set, _, _),
    assertion(Knone == Set).

% A world made by replacing one arc in place (its index's adjacency the
% very term of the world before) finds the path the search found there
% (the search kept), but made of its own arcs: the new transform, the
% new location; a world whose adjacency changed searches again.
test(path_kept_for_an_arc_replaced_is_made_of_its_arcs) :-
    ring_world(W0),
    world_path(W0, node(world,world), node(b,b), Steps0),
    ht_trans(0, 7, 0, T),
    New = arc(node(a,a), fixed, t(b, T), fixed, node(b,b)),
    world_update_arcs(W0, [], [New], W1),
    W0 = world(_, index(_, Slots0, _, _), _),
    W1 = world(_, index(_, Slots1, _, _), _),
    assertion(same_term(Slots0, Slots1)),
    world_path(W1, node(world,world), node(b,b), Steps1),
    assertion(Steps0 = [fwd(_), fwd(arc(node(a,a), _, t(b, T2), _, _))]),
    assertion(T2 \== T),
    Steps1 = [fwd(A1), fwd(B1)],
    assertion(Steps0 = [fwd(A1), _]),
    assertion(B1 == New),
    world_location(W1, node(b,b), HT),
    ht_p(HT, v(X, Y, Z)),
    assertion((X =:= 1, Y =:= 7, Z =:= 0)),
    ht_trans(0, 0, 1, T3),
    world_update_arcs(W1, [], [arc(node(world,world), fixed, t(e, T3),
                                   fixed, node(b,b))], W2),
    world_path(W2, node(world,world), node(b,b), Steps2),
    assertion(Steps2 = [fwd(arc(_, _, t(e, _), _, _))]).

% The reach of a world made by replacing an arc in place is that
% world's own: the search's marks taken over when the arc replaced is
% treated by it as before (its transform alone changed), its paths made
% of the new world's arcs; searched again when the arc's flag changed.
test(reach_after_an_arc_replaced_is_the_worlds_own) :-
    ring_world(W0),
    world_fixed_reach(W0, node(a,a), [b], R0),
    assertion(reach_includes(R0, node(c,c))),
    ht_trans(0, 7, 0, T),
    world_update_arcs(W0, [], [arc(node(a,a), fixed, t(b, T), fixed,
                                   node(b,b))], W1),
    world_fixed_reach(W1, node(a,a), [b], R1),
    assertion(reach_includes(R1, node(b,b))),
    reach_path(R1, node(b,b), Steps1),
    W1 = world(_, index(_, _, ArcsT1, _), _),
    forall(member(St, Steps1),
           ( arg(1, St, A), assertion(( arg(_, ArcsT1, A1), A1 == A )) )),
    ht_trans(5, 5, 5, T4),
    world_update_arcs(W1, [], [arc(node(c,c), fixed, t(d, T4), unfixed,
                                   node(world,world))], W2),
    world_fixed_reach(W2, node(a,a), [b], R2),
    assertion(\+ reach_includes(R2, node(c,c))),
    assertion(\+ reach_includes(R2, node(b,b))),
    assertion(reach_includes(R2, node(world,world))).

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


% The index an update extends (world_update_arcs/4 adds and removes
% arcs in place) answers every query as the index made anew from the
% same arcs: 400 random steps of additions, replacements (flags,
% transforms, direction) and removals over 8 frames, with a fixed seed.
test(incremental_index_answers_as_a_rebuilt_one) :-
    set_random(seed(1912)),
    ht_identity(I),
    arcs_world([arc(node(world,world), fixed, t(a, I), fixed, node(a,a))],
               data, W0),
    numlist(1, 400, Steps),
    foldl([_, Wa, Wb]>>random_update_(Wa, Wb), Steps, W0, W),
    world_arcs(W, Arcs),
    arcs_world(Arcs, data, R),
    same_answers_(W, R).

test(incremental_index_after_each_step) :-
    set_random(seed(7)),
    ht_identity(I),
    arcs_world([arc(node(world,world), fixed, t(a, I), fixed, node(a,a))],
               data, W0),
    numlist(1, 60, Steps),
    foldl([_, Wa, Wb]>>( random_update_(Wa, Wb),
                         world_arcs(Wb, As),
                         arcs_world(As, data, Rb),
                         same_answers_(Wb, Rb) ),
          Steps, W0, _).

% world_part_arcs/3 (the arcs at the frames of one part, found through
% the index) gives the arcs world_arcs/2 gives with a frame of the part
% at an end, in their order, each once (an arc between two frames of
% the part too), after each of 120 random updates over parts of two
% frames each; [] for a part with no frame.
test(part_arcs_are_the_filtered_world_arcs) :-
    set_random(seed(4242)),
    ht_identity(I),
    arcs_world([arc(node(world,world), fixed, t(a, I), fixed, node(a,a))],
               data, W0),
    numlist(1, 120, Steps),
    foldl([_, Wa, Wb]>>( random_part_update_(Wa, Wb),
                         forall(member(P, [world, a, b, c, nowhere]),
                                part_arcs_as_filtered_(Wb, P)) ),
          Steps, W0, W),
    world_arcs(W, As),
    assertion(As \== []).

test(part_arcs_of_the_gripper_in_a_cell) :-
    blocks_world(W),
    world_part_arcs(W, gripper, Arcs),
    assertion(Arcs \== []),
    part_arcs_as_filtered_(W, gripper),
    world_part_arcs(W, no_such_part, []).

test(part_arcs_of_a_non_world, error(type_error(world, w), _)) :-
    world_part_arcs(w, gripper, _).

part_arcs_as_filtered_(W, P) :-
    world_part_arcs(W, P, Arcs),
    world_arcs(W, All),
    include(arc_at_part_(P), All, Expected),
    assertion(Arcs == Expected).

arc_at_part_(P, arc(node(_, P1), _, _, _, node(_, P2))) :-
    ( P1 == P ; P2 == P ),
    !.

random_part_update_(W0, W) :-
    random_between(0, 2, N),
    length(Add, N),
    maplist(random_part_arc_, Add),
    random_between(0, 2, M),
    world_arcs(W0, Arcs0),
    random_removals_(M, Arcs0, Remove),
    world_update_arcs(W0, Remove, Add, W).

random_part_arc_(arc(N1, F1, t(L, HT), F2, N2)) :-
    Nodes = [node(world, world), node(a, a), node(f, a), node(b, b),
             node(f, b), node(c, c), node(g, c)],
    random_member(N1, Nodes),
    exclude(==(N1), Nodes, Nodes1),
    random_member(N2, Nodes1),
    random_member(F1, [fixed, unfixed]),
    random_member(F2, [fixed, unfixed]),
    random_between(1, 9, L),
    ht_trans(L, 0, 0, HT).

random_update_(W0, W) :-
    random_between(0, 2, N),
    length(Add, N),
    maplist(random_arc_, Add),
    random_between(0, 2, M),
    world_arcs(W0, Arcs0),
    random_removals_(M, Arcs0, Remove),
    world_update_arcs(W0, Remove, Add, W).

random_removals_(M, Arcs, Remove) :-
    (   M =:= 0
    ->  Remove = []
    ;   Arcs == []
    ->  Remove = []
    ;   random_member(A, Arcs),
        M1 is M - 1,
        random_removals_(M1, Arcs, Rs),
        Remove = [A|Rs]
    ).

random_arc_(arc(N1, F1, t(L, HT), F2, N2)) :-
    Names = [world, a, b, c, d, e, f, g],
    random_member(X1, Names),
    exclude(==(X1), Names, Names1),
    random_member(X2, Names1),
    N1 = node(X1, X1), N2 = node(X2, X2),
    random_member(F1, [fixed, unfixed]),
    random_member(F2, [fixed, unfixed]),
    random_between(1, 9, L),
    ht_trans(L, 0, 0, HT).

% The same nodes, arcs, adjacency, paths, locations and reaches.
same_answers_(W, R) :-
    answers_(W, AW),
    answers_(R, AR),
    assertion(AW == AR).

answers_(W, answers(Ns, As, NAs, Ps, Ls, Rs)) :-
    findall(N, world_node(W, N), Ns),
    world_arcs(W, As),
    findall(NA, ( member(N, [node(h, h)|Ns]), world_node_arcs(W, N, NA) ),
            NAs),
    findall(P, ( member(F, Ns), member(T, Ns), path_or_error_(W, F, T, P) ),
            Ps),
    findall(L, ( member(F, Ns), locations_or_error_(W, F, Ns, L) ), Ls),
    findall(RA, ( member(F, Ns), reach_answers_(W, F, Ns, RA) ), Rs).

path_or_error_(W, F, T, P) :-
    catch(world_path(W, F, T, P), error(E, _), P = error(E)).

locations_or_error_(W, F, Ns, L) :-
    catch(world_locations(W, F, Ns, L), error(E, _), L = error(E)).

reach_answers_(W, F, Ns, r(B, In, Ps)) :-
    world_fixed_reach(W, F, [3], Reach),
    reach_boundary(Reach, B),
    include(reach_includes(Reach), Ns, In),
    findall(N-S, ( member(N, Ns), reach_path(Reach, N, S) ), Ps).

:- end_tests(world_graph).

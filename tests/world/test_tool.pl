/*  The tool of the world model (prolog/world/world_tool.pl): the tool
    assembly, isolate_tool, affix and unfix (thesis 5.6.1, table 5.5).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/world_tool').
:- use_module('../fixtures/world_fixture').

:- begin_tests(world_tool).
test(tool_assembly_is_the_gripper_at_first, Carried == [gripper, palm]) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W),
    world_tool_assembly(W, A),
    findall(F, ( member(F, [gripper, palm]),
                 world_tool_path(A, node(F, gripper), _) ), Carried).

test(affix_makes_the_held_frame_carried) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W),
    world_tool_assembly(W, A),
    world_tool_path(A, node(block_a, block_a), _),
    world_tool_assembly(W0, A0),
    \+ world_tool_path(A0, node(block_a, block_a), _).

% The assembly kept for the world last asked about is that world's: the
% same world again gives the very term, another world (affixed in
% between, and back) its own.
test(assembly_kept_is_the_worlds_own) :-
    blocks_world(W0),
    world_tool_assembly(W0, A0),
    world_tool_assembly(W0, A0b),
    assertion(same_term(A0, A0b)),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W),
    world_tool_assembly(W, A),
    assertion(world_tool_path(A, node(block_a, block_a), _)),
    world_tool_assembly(W0, A1),
    assertion(\+ world_tool_path(A1, node(block_a, block_a), _)),
    world_tool_assembly(W, A2),
    assertion(world_tool_path(A2, node(block_a, block_a), _)).

test(isolate_keeps_what_rests_on_the_held_block) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W1),
    world_isolate_tool(W1, W),
    % block B no longer rests on the table; block A still on block B
    \+ world_node(W, node(w(block_b), world)),
    world_arc_between(W, node(block_a, block_a), node(top, block_b), _),
    world_path(W, node(gripper, gripper), node(block_a, block_a), _).

test(isolate_leaves_block_b_when_a_is_held) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_a), W1),
    world_isolate_tool(W1, W),
    \+ world_arc_between(W, node(block_a, block_a), node(top, block_b), _),
    world_location(W0, node(block_b, block_b), B0),
    world_location(W, node(block_b, block_b), B),
    near_ht(B0, B).

test(unfix_then_isolate_leaves_the_part_in_place) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_a), W1),
    world_unfix(W1, node(gripper, gripper), node(grasp_point, block_a), W2),
    world_isolate_tool(W2, W),
    world_location(W0, node(block_a, block_a), A0),
    world_location(W, node(block_a, block_a), A),
    near_ht(A0, A),
    world_tool_assembly(W, Tool),
    \+ world_tool_path(Tool, node(block_a, block_a), _).

% world_isolate_tool/3, given the assembly world_tool_assembly/2 made,
% makes the world world_isolate_tool/2 makes (a translation or rotation
% plans with it, taskeq.pl): held, released and resting parts alike.
test(isolate_with_the_assembly_made_is_the_same) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_b), W1),
    world_affix(W0, node(gripper, gripper), node(grasp_point, block_a), W2),
    world_unfix(W2, node(gripper, gripper), node(grasp_point, block_a), W3),
    forall(member(W, [W0, W1, W2, W3]),
           ( world_isolate_tool(W, Wi2),
             world_tool_assembly(W, A),
             world_isolate_tool(W, A, Wi3),
             world_arcs(Wi2, Arcs2),
             world_arcs(Wi3, Arcs3),
             assertion(Arcs2 == Arcs3) )).

test(isolate_with_no_assembly, error(type_error(tool_assembly, x), _)) :-
    blocks_world(W0),
    world_isolate_tool(W0, x, _).

test(clamped_part_cannot_be_carried,
     error(tskmstr(fixed_to_world(node(clamp, clamp))), _)) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, clamp), W),
    world_isolate_tool(W, _).

test(unfix_without_arc, error(tskmstr(not_affixed(_, _)), _)) :-
    blocks_world(W0),
    world_unfix(W0, node(gripper, gripper), node(grasp_point, block_a), _).

test(affix_a_frame_to_itself, error(domain_error(distinct_frames, _), _)) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(gripper, gripper), _).

test(affix_in_a_non_world, error(type_error(world, [a]), _)) :-
    world_affix([a], node(gripper, gripper), node(top, block_a), _).

test(tool_path_in_a_non_assembly, error(type_error(tool_assembly, w), _)) :-
    world_tool_path(w, node(gripper, gripper), _).

test(affix_without_an_arc_makes_one) :-
    blocks_world(W0),
    G = node(gripper, gripper),
    P = node(grasp_point, plate),
    world_affix(W0, G, P, W),
    world_arc_between(W, G, P, arc(G, fixed, t(affix, HT), unfixed, P)),
    world_locate(W0, G, P, HT0),
    near_ht(HT, HT0).

test(affix_an_unknown_frame,
     error(tskmstr(unknown_frame(node(nowhere, x))), _)) :-
    blocks_world(W0),
    world_affix(W0, node(gripper, gripper), node(nowhere, x), _).

% Released in mid-air: held (an affix arc), then unfixed and cut loose,
% the block keeps its place through a world feature w(block_a).
test(released_part_is_anchored_where_it_was) :-
    blocks_world(W0),
    G = node(gripper, gripper),
    A = node(grasp_point, block_a),
    world_affix(W0, G, A, W1),
    world_isolate_tool(W1, W2),
    world_unfix(W2, G, A, W3),
    world_isolate_tool(W3, W),
    world_arc_between(W, node(w(block_a), world), node(block_a, block_a),
                      arc(_, fixed, t(at, _), unfixed, _)),
    \+ world_arc_between(W, G, A, _),
    world_location(W0, node(block_a, block_a), L0),
    world_location(W, node(block_a, block_a), L),
    near_ht(L0, L).

test(isolate_in_a_non_world, error(type_error(world, w), _)) :-
    world_isolate_tool(w, _).

:- end_tests(world_tool).

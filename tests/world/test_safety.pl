/*  Geometric safety (issue 12, section 3; prolog/world/safety.pl): the
    table plane, parts' extruded silhouettes, the gripper box and its
    fingers, occupied goal frames, a grasp while holding and gripper
    values, on the demo cell and on tests/world/safety_cell.pl (a nut on
    the head of a bolt, a tall post, a plate; table top at z = 10).
    Every rule has its happy path and its refusal; the thesis dialogues'
    motions (figures 5.2 to 5.15) pass, with the options the planner
    gives.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/taskeq').
:- use_module('../../prolog/world/safety').

demo_(W) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W).

% The demo cell with the disk, as vision reports it in figure 5.3.
demo_disk_(W) :-
    demo_(W0),
    world_insert_seen(W0, 2, object(1, 'DISK', 167.7, 80, -57.89),
                      disk, W).

own_(W) :-
    cell_load('tests/world/safety_cell.pl', Cell),
    cell_world(Cell, W).

gripper_(node(gripper, gripper)).

% Apply primitives in turn (world_move/4 and the affixments), as the
% executor will once the checks have passed.
steps_(W0, Steps, W) :-
    foldl(step_, Steps, W0, W).

step_(affix(H, F), W0, W) :- !, world_affix(W0, H, F, W).
step_(unfix(H, F), W0, W) :- !, world_unfix(W0, H, F, W).
step_(P, W0, W) :- world_move(W0, P, _, W).

% Where the gripper would be after primitive P in W: E . T6 . TOOL of
% its task equation, the HT the planner hands to safety_pose/4.
target_(W, P, G) :-
    task_equation(W, P, taskeq(_, T6)),
    safety_gripper_ht(W, T6, G).

down_(W, Mm, G) :-
    gripper_(Gr),
    Dz is -Mm,
    target_(W, translate(Gr, v(0, 0, Dz)), G).

xyzrpy_pose_(X, G) :- xyzrpy_ht(X, G).

% The gripper onto the top of the nut (on the bolt's head), optionally
% affixed to it.
on_nut_(W) :-
    own_(W0),
    gripper_(G),
    steps_(W0, [move(G, onto, node(top, nut))], W).

holding_nut_(W) :-
    on_nut_(W0),
    gripper_(G),
    steps_(W0, [affix(G, node(top, nut))], W).

refusal_(refused(R), R).

% A fresh computation of scenes: the memo and the scenes of the last
% world terms and keys (safety.pl, scene_last_/5, scene_recent_/4)
% forgotten.
forget_scenes_ :-
    nb_delete(safety_scene_memo),
    b_setval(safety_scene_last, []),
    b_setval(safety_scene_recent, []).

about_(A, B) :- abs(A - B) < 0.05.

% Two scenes are the same value: equal but for their compiled sweep
% tests (atoms of the kinematics library, kinematics:sweep_test_compile/2,
% one made with each scene), which stand for the quick data compared.
same_scene_(S1, S2) :-
    scene_value_(S1, V1),
    scene_value_(S2, V2),
    V1 == V2.

scene_value_(S, V) :-
    S =.. [safety_scene|Args0],
    once(append(Args, [Compiled], Args0)),
    blob(Compiled, kinematics_sweep_test),
    append(Args, [compiled], Args1),
    V =.. [safety_scene|Args1].

% ----------------------------------------------------------------------
:- begin_tests(safety_table).

test(home_is_safe, V == ok) :-
    demo_(W),
    gripper_(Gr),
    world_location(W, Gr, G),
    safety_pose(W, G, [], V).

test(xyzrpyg_17_0_minus_3_is_below_the_table, [true(about_(D, 76.2))]) :-
    demo_(W),
    xyzrpy_pose_(xyzrpy(431.8, 0, -76.2, 0, 180, 0), G),
    safety_pose(W, G, [], refused(below_table(gripper, D))).

test(fingertips_on_the_table_only_touch, V == ok) :-
    demo_(W),
    xyzrpy_pose_(xyzrpy(600, 100, 0.5, 0, 180, 0), G),
    safety_pose(W, G, [], V).

% Pointing sideways at 30 mm up: the frame is above the table but the
% box's 50 mm half-width along x reaches 20 mm below it.
test(a_box_corner_below_the_table, [true(about_(D, 20.0))]) :-
    demo_(W),
    xyzrpy_pose_(xyzrpy(600, 100, 30, 0, 90, 0), G),
    safety_pose(W, G, [], refused(below_table(gripper, D))).

% The issue's case: the gripper onto the top of the nut (on slot3 of the
% pallet, 23 mm up), then `move the gripper down 2 inches`.
test(demo_down_2_inches_from_the_nut, [true(about_(D, 27.8))]) :-
    demo_(W0),
    gripper_(Gr),
    steps_(W0, [move(Gr, onto, node(top, nut))], W),
    down_(W, 50.8, G),
    safety_pose(W, G, [], refused(below_table(gripper, D))).

% Own cell, table at z = 10: the nut's top is at 38; holding it, 2
% inches down puts the nut's bottom 30.8 mm below the table, deeper
% than the gripper (22.8 mm).
test(held_nut_below_the_table, [true(about_(D, 30.8))]) :-
    holding_nut_(W),
    down_(W, 50.8, G),
    safety_pose(W, G, [], refused(below_table(part(nut), D))).

test(table_height_is_the_cells, [true(about_(D, 22.8))]) :-
    on_nut_(W),
    down_(W, 50.8, G),
    safety_pose(W, G, [], refused(below_table(gripper, D))).

test(held_part_above_the_table_is_safe, V == ok) :-
    holding_nut_(W),
    gripper_(Gr),
    target_(W, translate(Gr, v(0, 0, 50)), G),
    safety_pose(W, G, [], V).

:- end_tests(safety_table).

% ----------------------------------------------------------------------
:- begin_tests(safety_parts).

test(gripper_into_the_nut, [true(about_(D, 10.0))]) :-
    on_nut_(W),
    down_(W, 10, G),
    safety_pose(W, G, [], refused(inside(gripper, nut, D))).

% Holding the nut, 10 mm down drives the nut 10 mm into the bolt (the
% gripper box only 2 mm: the deepest is reported).
test(held_nut_into_the_bolt, [true(about_(D, 10.0))]) :-
    holding_nut_(W),
    down_(W, 10, G),
    safety_pose(W, G, [], refused(inside(part(nut), bolt, D))).

test(held_part_is_no_obstacle_to_its_gripper, V == ok) :-
    holding_nut_(W),
    gripper_(Gr),
    target_(W, roll(Gr, 30), G),
    safety_pose(W, G, [], V).

% held(none): the nut is left where it is, so the gripper rolling in
% place on its top only touches it, but 10 mm down is inside it.
test(held_none_makes_the_nut_an_obstacle, [true(about_(D, 10.0))]) :-
    holding_nut_(W),
    down_(W, 10, G),
    safety_pose(W, G, [held(none)], refused(inside(gripper, nut, D))).

test(held_option_names_a_part, [true(about_(D, 10.0))]) :-
    on_nut_(W),
    down_(W, 10, G),
    safety_pose(W, G, [held(nut)], refused(inside(part(nut), bolt, D))).

test(set_down_onto_another_part_only_touches, V == ok) :-
    holding_nut_(W0),
    gripper_(Gr),
    steps_(W0, [translate(Gr, v(0, 0, 30))], W),
    target_(W, move(node(nut, nut), onto, node(head, bolt2)), G),
    safety_pose(W, G, [], V).

test(beside_a_part_is_safe, V == ok) :-
    demo_(W),
    % between bolt2 (at 270, 315) and bolt1 (270, 385), 35 mm from
    % each, fingertips 5 mm above the pallet (its top at 15)
    xyzrpy_pose_(xyzrpy(270, 350, 20, 0, 180, 0), G),
    safety_pose(W, G, [], V).

% The plate is fixed at (450, -300), 160 x 100 x 10 mm.  Fingertips 8
% mm into its height, the box's 15 mm half-depth along y 5 mm over its
% edge at y = -250: the least overlap, 5 mm, is the depth.
test(into_a_part_from_the_side, [true(about_(D, 5.0))]) :-
    demo_(W),
    xyzrpy_pose_(xyzrpy(450, -240, 2, 0, 180, 0), G),
    safety_pose(W, G, [], refused(inside(gripper, plate, D))).

% Tilted, the gripper box passes the post's top edge: only a cross
% product of two edges separates them (the face normals alone would see
% 4 mm of overlap); 12 mm nearer it is inside.
test(tilted_edges_need_the_cross_axes, [true(about_(D, 5.0))]) :-
    own_(W),
    xyzrpy_pose_(xyzrpy(302, -226, 89, 129, 19, 82), G0),
    safety_pose(W, G0, [], ok),
    xyzrpy_pose_(xyzrpy(302, -214, 89, 129, 19, 82), G),
    safety_pose(W, G, [], refused(inside(gripper, post, D))).

% The clearance tolerance is data: 0.8 mm into the bolt's head is
% contact at the default 1 mm, inside at 0.5 mm.
test(clearance_is_an_option, V0 == ok) :-
    holding_nut_(W0),
    gripper_(Gr),
    steps_(W0, [translate(Gr, v(0, 0, 30))], W1),
    target_(W1, move(node(nut, nut), onto, node(head, bolt2)), G0),
    ht_trans(0, 0, -0.8, Down),
    ht_compose(Down, G0, G),
    safety_pose(W1, G, [], V0),
    safety_pose(W1, G, [clearance(0.5)],
                refused(inside(part(nut), bolt2, D))),
    assertion(about_(D, 0.8)).

:- end_tests(safety_parts).

% ----------------------------------------------------------------------
:- begin_tests(safety_grasp_features).

% `move the gripper to the grasp_point on the disk` puts the fingers 5
% mm into the disk: refused unless the disk is the part being grasped.
test(fingers_into_a_part_not_grasped, [true(about_(D, 5.0))]) :-
    demo_disk_(W),
    gripper_(Gr),
    target_(W, move(Gr, to, node(grasp_point, disk)), G),
    safety_pose(W, G, [], refused(inside(gripper, disk, D))).

test(fingers_may_enclose_the_grasped_part, V == ok) :-
    demo_disk_(W),
    gripper_(Gr),
    target_(W, move(Gr, to, node(grasp_point, disk)), G),
    safety_pose(W, G, [grasp(disk)], V).

% The last pose the exact test decided is kept with its scene: the same
% pose asked again of that scene gets the same verdict, of another scene
% that scene's own (the grasp exempts the disk in one, not the other).
test(exact_verdict_kept_for_its_scene_only, [true(about_(D, 5.0))]) :-
    demo_disk_(W),
    gripper_(Gr),
    target_(W, move(Gr, to, node(grasp_point, disk)), G),
    safety_scene(W, [grasp(disk)], Grasp),
    safety_scene(W, [], NoGrasp),
    maplist([S, V]>>safety_scene_pose(S, G, V),
            [Grasp, Grasp, NoGrasp, NoGrasp, Grasp], Vs),
    Vs = [ok, ok, Refused, Refused1, ok],
    assertion(Refused == Refused1),
    Refused = refused(inside(gripper, disk, D)).

% The post is 80 mm tall: grasped at 10 mm below its top the fingers
% (40 mm) enclose it; at 60 mm below, the palm is 20 mm inside it.
test(palm_may_not_enter_the_grasped_part, [true(about_(D, 20.0))]) :-
    own_(W),
    gripper_(Gr),
    target_(W, move(Gr, to, node(grasp_point, post)), G0),
    safety_pose(W, G0, [grasp(post)], ok),
    target_(W, move(Gr, to, node(low_grasp, post)), G),
    safety_pose(W, G, [grasp(post)], refused(inside(gripper, post, D))).

test(grasp_exempts_only_that_part, [true(about_(D, 10.0))]) :-
    on_nut_(W),
    down_(W, 10, G),
    safety_pose(W, G, [grasp(bolt)], refused(inside(gripper, nut, D))).

% `move the shaft of bolt1 into hole1` (figure 5.15): the bolt's 20 mm
% hex prism is 10 mm into the plate; the part inserted into is exempt.
test(insert_into_the_target_part, V == ok) :-
    demo_(W0),
    gripper_(Gr),
    steps_(W0, [ move(Gr, onto, node(head, bolt1)),
                 affix(Gr, node(head, bolt1))
               ], W),
    target_(W, move(node(shaft, bolt1), into, node(hole1, plate)), G),
    safety_pose(W, G, [insert(plate)], V),
    safety_pose(W, G, [], refused(inside(part(bolt1), plate, D))),
    assertion(about_(D, 10.0)).

:- end_tests(safety_grasp_features).

% ----------------------------------------------------------------------
% The motions of the thesis dialogues pass, each checked before it is
% applied, with the options the planner passes (doc/world.md, Safety).
:- begin_tests(safety_dialogues).

checked_steps_(W0, Steps, W) :-
    foldl(checked_step_, Steps, W0, W).

checked_step_(S-Opts, W0, W) :-
    (   ( S = affix(_, _) ; S = unfix(_, _) )
    ->  true
    ;   target_(W0, S, G),
        safety_pose(W0, G, Opts, V),
        assertion(V-S == ok-S)
    ),
    step_(S, W0, W).

test(figures_5_2_to_5_10) :-
    demo_disk_(W0),
    gripper_(Gr),
    world_assign(W0, safe_place, xyzrpy(431.8, 0, 0, 0, 0, 0), W1),
    Disk = node(disk, disk),
    checked_steps_(W1,
        [ move(Gr, to, node(grasp_point, disk)) - [grasp(disk)],
          affix(Gr, node(grasp_point, disk)) - [],
          translate(Disk, v(0, 0, 254)) - [],
          move(Disk, onto, node(safe_place, world)) - [],
          roll(Disk, 90) - [],
          translate(Disk, v(0, 0, 127)) - [],
          yaw(Disk, 12) - [],
          roll(Disk, 12) - [], pitch(Disk, 12) - [], yaw(Disk, 12) - [],
          move(Disk, onto, node(safe_place, world)) - []
        ], _).

test(figures_5_11_to_5_15_twice) :-
    demo_(W0),
    gripper_(Gr),
    Insert = [ move(Gr, onto, node(head, B)) - [grasp(B)],
               affix(Gr, node(head, B)) - [],
               move(node(shaft, B), into, node(H, plate)) - [insert(plate)],
               unfix(Gr, node(head, B)) - [],
               translate(Gr, v(0, 0, 50.8)) - []
             ],
    copy_term(Insert-B-H, I1-bolt1-hole1),
    copy_term(Insert-B-H, I2-bolt2-hole2),
    append(I1, I2, Steps),
    checked_steps_(W0, Steps, _).

:- end_tests(safety_dialogues).

% ----------------------------------------------------------------------
:- begin_tests(safety_goals).

test(nut_stands_on_the_bolts_head, V == refused(occupied(node(head, bolt),
                                                         nut))) :-
    own_(W),
    safety_goal_free(W, node(head, bolt), bolt2, V).

test(free_frame, V == ok) :-
    own_(W),
    safety_goal_free(W, node(head, bolt2), nut, V).

test(the_part_on_it_may_go_back, V == ok) :-
    own_(W),
    safety_goal_free(W, node(head, bolt), nut, V).

% Two parts set down on the same frame: the nut goes onto bolt2's head,
% then bolt1 may not.
test(two_parts_on_one_frame,
     V == refused(occupied(node(head, bolt2), nut))) :-
    demo_(W0),
    gripper_(Gr),
    steps_(W0, [ move(Gr, onto, node(top, nut)),
                 affix(Gr, node(top, nut)),
                 move(node(nut, nut), onto, node(head, bolt2)),
                 unfix(Gr, node(top, nut)),
                 translate(Gr, v(0, 0, 50))
               ], W),
    safety_goal_free(W, node(head, bolt2), bolt1, V).

test(a_carried_part_leaves_its_frame, V == ok) :-
    holding_nut_(W),
    safety_goal_free(W, node(head, bolt), bolt2, V).

test(the_gripper_occupies_nothing, V == ok) :-
    on_nut_(W),
    safety_goal_free(W, node(top, nut), bolt2, V).

test(a_label_is_occupied_by_what_stands_on_it,
     V == refused(occupied(node(safe_place, world), disk))) :-
    demo_disk_(W0),
    gripper_(Gr),
    world_assign(W0, safe_place, xyzrpy(431.8, 0, 0, 0, 0, 0), W1),
    steps_(W1, [ move(Gr, to, node(grasp_point, disk)),
                 affix(Gr, node(grasp_point, disk)),
                 translate(node(disk, disk), v(0, 0, 50)),
                 move(node(disk, disk), onto, node(safe_place, world)),
                 unfix(Gr, node(grasp_point, disk))
               ], W),
    safety_goal_free(W, node(safe_place, world), nut, V).

test(a_fresh_xyzrpy_target_is_free, V == ok) :-
    own_(W),
    safety_goal_free(W, node(xyzrpy(1, 2, 3, 0, 0, 0), world), nut, V).

test(unknown_target, [error(tskmstr(unknown_frame(node(rim, bolt))))]) :-
    own_(W),
    safety_goal_free(W, node(rim, bolt), nut, _).

:- end_tests(safety_goals).

% ----------------------------------------------------------------------
:- begin_tests(safety_grasp).

test(empty_gripper_may_grasp, V == ok) :-
    on_nut_(W),
    safety_grasp(W, V).

test(grasp_while_holding, V == refused(holding(nut))) :-
    holding_nut_(W),
    safety_grasp(W, V).

test(after_unfix_it_may_grasp_again, V == ok) :-
    holding_nut_(W0),
    gripper_(Gr),
    steps_(W0, [unfix(Gr, node(top, nut))], W),
    safety_grasp(W, V).

% Carrying the pallet with the bolts and the nut on it: the pallet is
% named, the part the gripper holds.
test(held_parts_nearest_first, Held == [pallet, bolt1, bolt2, nut]) :-
    demo_(W0),
    gripper_(Gr),
    steps_(W0, [ move(Gr, onto, node(top, pallet)),
                 affix(Gr, node(top, pallet))
               ], W),
    safety_held_parts(W, Held),
    safety_grasp(W, refused(holding(pallet))).

test(clamped_part_counts_as_held, V == refused(holding(plate))) :-
    demo_(W0),
    gripper_(Gr),
    steps_(W0, [ move(Gr, onto, node(top, plate)),
                 affix(Gr, node(top, plate))
               ], W),
    safety_grasp(W, V).

:- end_tests(safety_grasp).

% ----------------------------------------------------------------------
:- begin_tests(safety_gripper_value).

excalibur_(R) :- robot_load(tskmstr(robots/excalibur), R).

test(in_range, Vs == [ok, ok, ok]) :-
    excalibur_(R),
    maplist([U, V]>>safety_gripper_value(R, U, V), [0, 50, 100], Vs).

test(gripper_150_units, V == refused(gripper_range(150, 0, 100))) :-
    excalibur_(R),
    safety_gripper_value(R, 150, V).

test(gripper_101_units, V == refused(gripper_range(101, 0, 100))) :-
    excalibur_(R),
    safety_gripper_value(R, 101, V).

test(negative_units, V == refused(gripper_range(-1, 0, 100))) :-
    excalibur_(R),
    safety_gripper_value(R, -1, V).

test(not_whole, V == refused(gripper_not_whole(10.5))) :-
    excalibur_(R),
    safety_gripper_value(R, 10.5, V).

test(robot_without_gripper_range, V == ok) :-
    robot_load(tskmstr(robots/puma560), R),
    safety_gripper_value(R, 150, V).

test(not_a_number, [error(type_error(number, ten))]) :-
    excalibur_(R),
    safety_gripper_value(R, ten, _).

test(not_a_robot, [error(type_error(robot, foo))]) :-
    safety_gripper_value(foo, 10, _).

:- end_tests(safety_gripper_value).

% ----------------------------------------------------------------------
:- begin_tests(safety_api).

test(scene_once_then_many_targets, Vs == Expected) :-
    on_nut_(W),
    findall(G, ( member(Mm, [-20, 10, 50.8]), down_(W, Mm, G) ), Gs),
    maplist([G, V]>>safety_pose(W, G, [], V), Gs, Expected),
    safety_scene(W, [], Scene),
    maplist([G, V]>>safety_scene_pose(Scene, G, V), Gs, Vs),
    Expected = [ok, refused(inside(_, _, _)), refused(below_table(_, _))].

test(gripper_ht_is_the_worlds_after_the_move) :-
    own_(W0),
    gripper_(Gr),
    P = move(Gr, onto, node(top, nut)),
    target_(W0, P, G),
    world_move(W0, P, _, W),
    world_location(W, Gr, G1),
    ht_distance(G, G1, D),
    assertion(D < 1.0e-9).

test(unknown_option, [error(domain_error(safety_option, speed(3)))]) :-
    own_(W),
    ht_identity(G),
    safety_pose(W, G, [speed(3)], _).

test(unknown_held_part, [error(tskmstr(unknown_part(ghost)))]) :-
    own_(W),
    ht_identity(G),
    safety_pose(W, G, [held(ghost)], _).

test(unknown_grasped_part, [error(tskmstr(unknown_part(ghost)))]) :-
    own_(W),
    ht_identity(G),
    safety_pose(W, G, [grasp(ghost)], _).

test(not_a_world, [error(type_error(world, foo))]) :-
    ht_identity(G),
    safety_pose(foo, G, [], _).

test(not_an_ht, [error(type_error(ht, pose))]) :-
    own_(W),
    safety_pose(W, pose, [], _).

test(robot_gripper_box_in_mm) :-
    robot_load(tskmstr(robots/excalibur), R),
    robot_property(R, gripper_box(box(-50, -15, -100, 50, 15, 0),
                                  fingers(40))).

% The PUMA's box is in metres; its gripper frame is the flange, the box
% ahead of it.  Pointing down 100 mm above the table, its far end is 20
% mm below.
test(gripper_box_in_metres, [true(about_(D, 20.0))]) :-
    robot_load(tskmstr(robots/puma560), R),
    world_from_arcs(meta(R, [0, 90, -90, 0, 0, 0], [], [], [], 0),
                    [ arc(node(world, world), fixed, t(tool, G0), fixed,
                          node(gripper, gripper)) ], W),
    xyzrpy_ht(xyzrpy(300, 0, 100, 0, 180, 0), G0),
    safety_pose(W, G0, [held(none)], refused(below_table(gripper, D))).

test(robot_without_gripper_box_checks_its_frames,
     [true(about_(D, 5.0))]) :-
    world_from_arcs(meta(none, [], [], [], [], 0),
                    [ arc(node(world, world), fixed, t(tool, G0), fixed,
                          node(gripper, gripper)) ], W),
    xyzrpy_ht(xyzrpy(300, 0, 50, 0, 180, 0), G0),
    safety_pose(W, G0, [held(none)], ok),
    xyzrpy_ht(xyzrpy(300, 0, -5, 0, 180, 0), G),
    safety_pose(W, G, [held(none)], refused(below_table(gripper, D))).

% The held parts' pieces are memoised (the part's pieces and where it
% is in the gripper): a part held at another place in the gripper gets
% its own pieces, the very ones a fresh computation makes, and the
% verdicts follow the grasp.
test(held_pieces_follow_the_grasp) :-
    demo_disk_(W0),
    gripper_(G),
    steps_(W0, [move(G, to, node(grasp_point, disk))], W1),
    nb_delete(safety_moved_pieces),
    forget_scenes_,
    safety_scene(W0, [held(disk)], Sa),
    safety_scene(W1, [held(disk)], Sb),
    \+ same_scene_(Sa, Sb),
    nb_delete(safety_moved_pieces),
    forget_scenes_,
    safety_scene(W1, [held(disk)], Sb1),
    same_scene_(Sb1, Sb),
    safety_scene(W0, [held(disk)], Sa1),
    same_scene_(Sa1, Sa),
    nb_delete(safety_moved_pieces),
    forget_scenes_,
    safety_scene(W0, [held(disk)], Sa2),
    same_scene_(Sa2, Sa).

% The quick test (bounds first, margins along a path) decides only
% what the exact test would: the same verdict at every pose of a grid
% round the nut on the bolt, the nut held, and the disk held on the
% table, the grid walked in order as a path's waypoints are.
test(quick_test_gives_the_exact_verdicts) :-
    on_nut_(W1),
    holding_nut_(W2),
    demo_disk_(W3a),
    gripper_(Gr),
    steps_(W3a, [move(Gr, to, node(grasp_point, disk)),
                 affix(Gr, node(grasp_point, disk))], W3),
    foldl(quick_exact_, [W1-[], W2-[], W3-[], W3a-[grasp(disk)]],
          0-0, Oks-Refusals),
    assertion(Oks > 100),
    assertion(Refusals > 100).

quick_exact_(W-Opts, Ok0-Ref0, Ok-Ref) :-
    gripper_(Gr),
    world_location(W, Gr, G0),
    safety_scene(W, Opts, Scene),
    Scene = safety_scene(TableZ, Tol, Box, Palm, Frames, Held, Obstacles,
                         Grasp, Insert, quick(Id, _, _), _),
    findall(G, ( member(Yaw, [0, 35]),
                 between(-4, 4, I), between(-4, 4, J), between(-8, 3, K),
                 X is I * 15, Y is J * 15, Z is K * 8,
                 xyzrpy_ht(xyzrpy(X, Y, Z, Yaw, 0, 0), D),
                 ht_compose(G0, D, G) ),
            Gs),
    % the exact test alone, nothing kept from one pose to the next
    findall(V, ( member(G, Gs),
                 nb_delete(safety_placed),
                 safety:exact_pose_(unknown, Id, TableZ, Tol, Box, Palm,
                                    Frames, Held, Obstacles, Grasp, Insert,
                                    G, V) ),
            Exact),
    % the quick test first, the margins and placed pieces kept
    nb_delete(safety_placed),
    nb_delete(safety_margins),
    maplist(safety_scene_pose(Scene), Gs, Vs),
    assertion(Vs == Exact),
    include(==(ok), Vs, Oks),
    length(Oks, NOk),
    length(Vs, N),
    Ok is Ok0 + NOk,
    Ref is Ref0 + N - NOk.

% The scene of a world that differs from an earlier one only by the
% arm's T6 is the one made then (nothing is added to the memo), and it
% is the scene a fresh computation makes.
test(scene_kept_when_only_the_arm_moves) :-
    demo_disk_(W),
    forget_scenes_,
    safety_scene(W, [], S1),
    world_robot(W, R),
    J = [10, -5, -80, 0, -95, 20],
    robot_fk(R, J, T6),
    world_set_t6(W, T6, J, W2),
    safety_scene(W2, [], S2),
    nb_getval(safety_scene_memo, Memo),
    assertion(length(Memo, 1)),
    assertion(S2 == S1),
    forget_scenes_,
    safety_scene(W2, [], S3),
    assertion(same_scene_(S3, S1)).

% With a part joined to the gripper and not held (the gripper set onto
% the nut, not affixed), the part may be located through the arm: the
% memo then keys the scene on the T6 too, and a world whose T6 differs
% gets the scene a fresh computation makes.
test(scene_follows_the_arm_when_a_part_hangs_on_it) :-
    on_nut_(W),
    forget_scenes_,
    safety_scene(W, [], _),
    nb_getval(safety_scene_memo, [m(_, Arm, _)]),
    assertion(Arm \== any),
    world_robot(W, R),
    J = [10, -5, -80, 0, -95, 20],
    robot_fk(R, J, T6),
    world_set_t6(W, T6, J, W2),
    safety_scene(W2, [], S2),
    forget_scenes_,
    safety_scene(W2, [], S3),
    assertion(same_scene_(S2, S3)).

:- end_tests(safety_api).

% ----------------------------------------------------------------------
:- begin_tests(safety_messages).

text_(R, S) :- safety_reason_text(R, S).

test(below_table, S == "the gripper would be 12.3 mm below the table") :-
    text_(below_table(gripper, 12.34), S).

test(held_below_table,
     S == "the held nut would be 4.0 mm below the table") :-
    text_(below_table(part(nut), 4), S).

test(inside, S == "the held nut would be 4.0 mm inside the bolt2") :-
    text_(inside(part(nut), bolt2, 4.0), S).

test(gripper_inside, S == "the gripper would be 5.0 mm inside the disk") :-
    text_(inside(gripper, disk, 5.0), S).

test(occupied, S == "the head of the bolt2 is occupied by the nut") :-
    text_(occupied(node(head, bolt2), nut), S).

test(occupied_label, S == "the safe_place is occupied by the disk") :-
    text_(occupied(node(safe_place, world), disk), S).

test(holding, S == "the gripper already holds the nut") :-
    text_(holding(nut), S).

test(gripper_range, S == "gripper value 150 is outside 0..100 units") :-
    text_(gripper_range(150, 0, 100), S).

test(gripper_not_whole,
     S == "gripper value 10.5 is not a whole number of units") :-
    text_(gripper_not_whole(10.5), S).

test(print_message_renders_refusals_and_errors, Ss == [S, S]) :-
    S = "the gripper already holds the nut",
    maplist([T, Str]>>( message_to_codes_(T, Str) ),
            [ safety_refused(holding(nut)),
              error(tskmstr(unsafe(holding(nut))), _) ], Ss).

message_to_codes_(Term, String) :-
    phrase(prolog:message(Term), Lines),
    with_output_to(string(S0),
                   print_message_lines(current_output, '', Lines)),
    split_string(S0, "", "\n", [String]).

:- end_tests(safety_messages).

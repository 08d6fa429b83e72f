/*  A part vision saw, placed in the world model through its camera's
    geometry (prolog/world/world_sighting.pl, doc/world.md "Cameras and
    camera coordinates").
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/world_sighting').
:- use_module('../fixtures/world_fixture').

:- begin_tests(world_sighting).

% The disk as vision reports it in figure 5.3.
seen_disk_(W) :-
    demo_world(W0),
    world_insert_seen(W0, 2, object(1, 'DISK', 167.7, 80, -57.89),
                      disk, W).

xyz_(W, Node, X, Y, Z) :-
    world_location(W, Node, HT),
    ht_p(HT, v(X, Y, Z)).

close_(A, B) :- abs(A - B) < 1.0e-6.

% A world with one camera lying on its side: its z axis is parallel to
% the table.
side_camera_world_(W) :-
    Props = [height(10), silhouette([circle(0, 0, 5)]), features([])],
    Camera = [pose(xyzrpy(0, 0, 500, 0, 90, 0)), image(512, 128),
              scale(1)],
    world_from_arcs(meta(none, [], [], [block-Props], [3-Camera], 0), [],
                    W).

test(vision_puts_the_disk_at_17_inches) :-
    seen_disk_(W),
    world_location(W, node(disk, disk), HT),
    xyzrpy_ht(xyzrpy(431.8, 0, 0, 57.89, 0, 180), Expected),
    near_ht(HT, Expected).

test(vision_links_through_a_world_feature, Labels == [w(disk), at]) :-
    seen_disk_(W),
    world_path(W, node(world, world), node(disk, disk), Steps),
    steps_labels(Steps, Labels),
    world_arc_between(W, node(w(disk), world), node(disk, disk),
                      arc(_, fixed, t(at, _), unfixed, _)).

test(vision_adds_the_features, Fs == [grasp_point, top]) :-
    seen_disk_(W),
    world_part_features(W, disk, Fs),
    world_location(W, node(grasp_point, disk), _).

test(vision_image_centre_is_below_the_camera) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, block, 320, 80, 0), seen, W),
    world_location(W, node(seen, seen), HT),
    % camera 1 of the block cell: xyzrpy(500, 100, 1000, 10, 0, 180)
    xyzrpy_ht(xyzrpy(500, 100, 0, 10, 0, 180), Expected),
    near_ht(HT, Expected).

test(vision_angle_turns_about_the_camera_z) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, block, 320, 80, 30), seen, W),
    world_location(W, node(seen, seen), HT),
    xyzrpy_ht(xyzrpy(500, 100, 1000, 10, 0, 180), Cam),
    ht_trans(0, 0, 1000, Down),
    ht_rot(z, 30, R),
    ht_compose_list([Cam, Down, R], Expected),
    near_ht(HT, Expected).

test(vision_offset_along_camera_x) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, block, 420, 80, 0), seen, W),
    xyz_(W, node(seen, seen), X, Y, Z),
    % camera x is world x turned 10 degrees
    close_(X, 500 + 100 * cos(10 * pi / 180)),
    close_(Y, 100 + 100 * sin(10 * pi / 180)),
    close_(Z, 0).

% What camera 2 would report for the true disk of the simulated scene
% (doc/world.md's camera model), put back through world_insert_seen/5,
% is the true disk.
test(vision_round_trip_from_the_scene) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_scene_world(Cell, Scene),
    world_location(Scene, node(disk, disk), True),
    cell_camera(Cell, 2, Props),
    memberchk(pose(CX), Props),
    memberchk(image(IW, IH), Props),
    memberchk(scale(S), Props),
    xyzrpy_ht(CX, Cam),
    ht_inverse(Cam, CamInv),
    ht_compose(CamInv, True, InCam),
    InCam = ht(v(Nx, Ny, _), _, _, v(A, B, _)),
    U is A / S + IW / 2,
    V is B / S + IH / 2,
    X is U * S,
    Y is V * S,
    Angle is atan2(Ny, Nx) * 180 / pi,
    cell_world(Cell, W0),
    world_insert_seen(W0, 2, object(1, 'DISK', X, Y, Angle), disk, W),
    world_location(W, node(disk, disk), Seen),
    near_ht(Seen, True),
    abs(X - 167.7) < 1.0e-6, abs(Y - 80) < 1.0e-6,
    abs(Angle + 57.89) < 1.0e-6.

test(vision_part_already_known, error(tskmstr(part_exists(block_a)), _)) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, block, 100, 50, 0), block_a, _).

test(vision_unknown_type, error(tskmstr(unknown_part_type('GEAR')), _)) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, 'GEAR', 100, 50, 0), gear, _).

test(vision_nan_coordinate, error(domain_error(finite_number, _), _)) :-
    blocks_world(W0),
    X is nan,
    world_insert_seen(W0, 1, object(1, block, X, 50, 0), b, _).

test(vision_non_number, error(type_error(vision_report, _), _)) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, block, 100, fifty, 0), b, _).

test(vision_unknown_camera, error(tskmstr(unknown_camera(7)), _)) :-
    blocks_world(W0),
    world_insert_seen(W0, 7, object(1, block, 100, 50, 0), b, _).


test(vision_camera_parallel_to_the_table,
     error(tskmstr(camera_parallel_to_table(3)), _)) :-
    side_camera_world_(W0),
    world_insert_seen(W0, 3, object(1, block, 10, 10, 0), b, _).

test(vision_adds_the_part_to_the_known_parts, Parts == [b-block]) :-
    blocks_world(B0),
    world_insert_seen(B0, 1, object(1, block, 100, 50, 0), b, B),
    world_parts(B0, Parts0),
    world_parts(B, Parts1),
    append(Parts0, Parts, Parts1).

test(vision_part_named_by_a_number, error(type_error(atom, 7), _)) :-
    blocks_world(W0),
    world_insert_seen(W0, 1, object(1, block, 100, 50, 0), 7, _).

test(vision_in_a_non_world, error(type_error(world, w), _)) :-
    world_insert_seen(w, 1, object(1, block, 100, 50, 0), b, _).

:- end_tests(world_sighting).

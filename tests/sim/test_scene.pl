/*  The simulated scene of the demo cell, driven over the controller
    protocol: pick up, carry, put down (on the table and on another
    part), and the camera frame shows the part where the simulator says
    it is.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).
:- use_module(library(dcg/basics)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../vision/vision').

%   One simulator for the unit, reset to the cell file's state before
%   each test (sim_reset/1).
start_shared :-
    tmp_file(simframes, Dir),
    sim_start([time_scale(0), frames(Dir)], Sim),
    sim_robot_spec(Sim, Spec),
    robot_load(tskmstr(robots/excalibur), Robot),
    robot_link_open(Spec, Robot, R, []),
    nb_setval(scene_shared, s(Sim, R, Robot, Dir)).

stop_shared :-
    nb_getval(scene_shared, s(Sim, R, _, Dir)),
    catch(robot_link_close(R), _, true),
    sim_stop(Sim),
    delete_directory_and_contents(Dir),
    nb_setval(scene_shared, none).

start(Sim, R, Robot, Dir) :-
    nb_getval(scene_shared, s(Sim, R, Robot, Dir)),
    sim_reset(Sim).

stop(_, _, _).

part_pose(Sim, Part, HT) :-
    sim_truth(Sim, T),
    memberchk(part(Part, _, X), T.parts),
    xyzrpy_ht(X, HT).

%   Put the gripper frame at G (world, mm), IK nearest to where it is.
gripper_to(R, Robot, G, Gripper) :-
    robot_tool_t6(Robot, G, T6),
    robot_manip(R, J0, _),
    robot_ik_nearest(Robot, T6, J0, J),
    robot_moveto(R, J, Gripper).

offset(G, Dz, G1) :-
    xyzrpy_ht(xyzrpy(0, 0, Dz, 0, 0, 0), Off),
    ht_compose(G, Off, G1).

%   The disk's grasp point, xyzrpy(0, 0, -15, 0, 0, 0) in the disk's
%   frame (prolog/cells/demo.pl).
disk_grasp(Sim, G) :-
    part_pose(Sim, disk, D),
    xyzrpy_ht(xyzrpy(0, 0, -15, 0, 0, 0), F),
    ht_compose(D, F, G).

pick_disk(Sim, R, Robot) :-
    disk_grasp(Sim, G),
    offset(G, -100, Above),             % the grasp frame's z points down
    robot_gripper_open(R, 60),
    gripper_to(R, Robot, Above, 60),
    gripper_to(R, Robot, G, 60),
    robot_gripper_close(R, 20),
    gripper_to(R, Robot, Above, 20).

near(A, B) :-
    abs(A - B) < 0.5.

:- begin_tests(sim_scene, [ setup(start_shared), cleanup(stop_shared) ]).

test(true_poses_from_the_cell, Z == 0.0) :-
    setup_call_cleanup(start(Sim, R, _, Dir),
                       ( sim_truth(Sim, T),
                         memberchk(part(disk, disk, xyzrpy(X, Y, Z, A, _, _)),
                                   T.parts) ),
                       stop(Sim, R, Dir)),
    assertion((near(X, 431.8), near(Y, 0), near(A, 57.89))).

test(close_at_the_grasp_point_picks_the_disk_up, H == disk) :-
    setup_call_cleanup(start(Sim, R, Robot, Dir),
                       ( pick_disk(Sim, R, Robot),
                         sim_truth(Sim, T),
                         H = T.held,
                         memberchk(part(disk, _, xyzrpy(_, _, Z, _, _, _)),
                                   T.parts) ),
                       stop(Sim, R, Dir)),
    assertion(near(Z, 100)).

test(close_away_from_any_part_holds_nothing, H == none) :-
    setup_call_cleanup(start(Sim, R, Robot, Dir),
                       ( disk_grasp(Sim, G),
                         offset(G, -100, Above),
                         gripper_to(R, Robot, Above, 60),
                         robot_gripper_close(R, 20),
                         sim_truth(Sim, T),
                         H = T.held ),
                       stop(Sim, R, Dir)).

test(carried_and_put_down_on_the_table, [H, Z] == [none, 0.0]) :-
    setup_call_cleanup(start(Sim, R, Robot, Dir),
                       ( pick_disk(Sim, R, Robot),
                         xyzrpy_ht(xyzrpy(500, 150, 200, 0, 0, 180), Carry),
                         gripper_to(R, Robot, Carry, 20),
                         robot_gripper_open(R, 60),
                         sim_truth(Sim, T),
                         H = T.held,
                         memberchk(part(disk, _, xyzrpy(X, Y, Z, _, _, _)),
                                   T.parts) ),
                       stop(Sim, R, Dir)),
    assertion((near(X, 500), near(Y, 150))).

test(put_down_on_the_plate_rests_on_its_top, Z =:= 10) :-
    setup_call_cleanup(start(Sim, R, Robot, Dir),
                       ( pick_disk(Sim, R, Robot),
                         % above the plate's centre (450, -300), 10 high
                         xyzrpy_ht(xyzrpy(450, -300, 150, 0, 0, 180), Carry),
                         gripper_to(R, Robot, Carry, 20),
                         robot_gripper_open(R, 60),
                         sim_truth(Sim, T),
                         memberchk(part(disk, _, xyzrpy(_, _, Z, _, _, _)),
                                   T.parts) ),
                       stop(Sim, R, Dir)).

%   Camera 2 of the demo cell: pose xyzrpy(584.1, 0, 1200, 0, 0,
%   180), 512 x 128 pixels of 1.25 mm: camera coordinates (doc/world.md)
%   X = (x - 584.1) + 320, Y = -y + 80 for a world point x, y.
camera2_coordinates(X, Y, CX, CY) :-
    CX is X - 584.1 + 320,
    CY is -Y + 80.

%   Carry the disk to X, Y and set it down there.
put_disk_at(R, Robot, X, Y) :-
    xyzrpy_ht(xyzrpy(X, Y, 150, 0, 0, 180), Carry),
    gripper_to(R, Robot, Carry, 20),
    robot_gripper_open(R, 60).

test(frame_shows_the_disk_where_the_simulator_says) :-
    setup_call_cleanup(start(Sim, R, Robot, Dir),
                       ( pick_disk(Sim, R, Robot),
                         put_disk_at(R, Robot, 500, -30),
                         sim_truth(Sim, T),
                         memberchk(part(disk, _, xyzrpy(X, Y, _, _, _, _)),
                                   T.parts),
                         directory_file_path(Dir, 'cam2.pgm', File),
                         blobs(File, Blobs) ),
                       stop(Sim, R, Dir)),
    camera2_coordinates(X, Y, CX, CY),
    Blobs = [Blob],
    Blob.centroid = [BX, BY],
    % the off-centre hole pulls the centroid less than 0.5 mm
    assertion((abs(BX - CX) < 1, abs(BY - CY) < 1)),
    assertion(Blob.holes == 1).

test(frame_follows_the_carried_disk) :-
    setup_call_cleanup(start(Sim, R, Robot, Dir),
                       ( pick_disk(Sim, R, Robot),
                         put_disk_at(R, Robot, 500, -30),
                         directory_file_path(Dir, 'cam2.pgm', File),
                         blobs(File, [B1]),
                         pick_disk(Sim, R, Robot),
                         put_disk_at(R, Robot, 700, -20),
                         sim_truth(Sim, T),
                         memberchk(part(disk, _, xyzrpy(X, Y, _, _, _, _)),
                                   T.parts),
                         blobs(File, [B2]) ),
                       stop(Sim, R, Dir)),
    camera2_coordinates(X, Y, CX, CY),
    B2.centroid = [BX, BY],
    assertion((abs(BX - CX) < 1, abs(BY - CY) < 1)),
    B1.centroid = [X1, _],
    assertion(abs(BX - X1 - 200) < 1).

test(camera_noise_flips_pixels) :-
    tmp_file(simframes, Dir),
    setup_call_cleanup(
        sim_start([time_scale(0), frames(Dir), camera_noise(0.01)], Sim),
        raw_blobs(Dir, 'cam1.pgm', Blobs),
        ( sim_stop(Sim),
          delete_directory_and_contents(Dir) )),
    % camera 1 sees the pallet with its parts: one blob without noise
    length(Blobs, N),
    assertion(N > 10).

%   Every camera of the demo cell gets a frame of its image size, and the
%   frame is binary: a silhouette, 0 or 255 in every pixel.
test(frames_are_binary_and_of_the_cameras_size,
     Sizes-Levels == [512-128, 512-128]-[[0, 255], [0, 255]]) :-
    start(_, _, _, Dir),
    findall(W-H-L,
            ( member(Name, ['cam1.pgm', 'cam2.pgm']),
              directory_file_path(Dir, Name, File),
              pgm_size_levels(File, W, H, L) ),
            WHLs),
    findall(W-H, member(W-H-_, WHLs), Sizes),
    findall(L, member(_-_-L, WHLs), Levels).

test(camera_without_noise, N == 1) :-
    start(_, _, _, Dir),
    raw_blobs(Dir, 'cam1.pgm', Blobs),
    length(Blobs, N).

%   Camera 1 sees the pallet with the nut and the bolts on it: each part's
%   holes cut only that part, so the pallet shows through the nut's bore
%   and the station, with the demo shape library, identifies the pallet.
test(part_holes_cut_only_their_part, [Holes, Names] == [0, [pallet]]) :-
    start(_, _, _, Dir),
    raw_blobs(Dir, 'cam1.pgm', [Blob]),
    Holes = Blob.holes,
    directory_file_path(Dir, 'cam1.pgm', File),
    vision_library_load('vision/shapes/demo.shapes', Lib),
    setup_call_cleanup(vision_image_read(File, Img),
                       vision_identify(Img, Lib, Objects,
                                       [calibration(calibration(1.25, 1.25,
                                                                -0.5, -0.5))]),
                       vision_image_close(Img)),
    findall(Name, member(object(_, Name, _, _, _), Objects), Names).

:- end_tests(sim_scene).

%   Width, height and the sorted set of grey levels of a binary PGM (P5).
pgm_size_levels(File, W, H, Levels) :-
    read_file_to_codes(File, Codes, [type(binary)]),
    phrase(pgm_(W, H, Pixels), Codes),
    sort(Pixels, Levels).

pgm_(W, H, Pixels) -->
    "P5", blanks, integer(W), blanks, integer(H), blanks, integer(255),
    [_],
    remainder(Pixels),
    { length(Pixels, N),
      N =:= W * H }.

%   Every 8-connected blob of a frame, without noise cleaning.
raw_blobs(Dir, Name, Blobs) :-
    directory_file_path(Dir, Name, File),
    setup_call_cleanup(vision_image_read(File, Img),
                       vision_blobs(Img, Blobs, [clean(0)]),
                       vision_image_close(Img)).

%   The blobs in camera coordinates: 1.25 mm a pixel, pixel centres at
%   integers so the image corner is at pixel (-0.5, -0.5), as the
%   station's default calibration of the demo cameras.
blobs(File, Blobs) :-
    setup_call_cleanup(vision_image_read(File, Img),
                       vision_blobs(Img, Blobs,
                                    [calibration(calibration(1.25, 1.25,
                                                             -0.5, -0.5))]),
                       vision_image_close(Img)).

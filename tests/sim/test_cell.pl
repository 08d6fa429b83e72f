/*  The whole simulated cell: the simulated controller and scene, and
    the vision station (`visys station`) it starts, reading the frames
    the scene renders.  What the station reports over the vision link is
    where the simulator says the part is.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(filesex)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/links/vision_link').
:- use_module('../../prolog/sim/sim_cell').

%   One simulated cell (with its station) for the unit, reset before
%   each test.
start_shared :-
    tmp_file(simframes, Dir),
    sim_start([time_scale(0), frames(Dir), station(true)], Sim),
    sim_robot_spec(Sim, RSpec),
    sim_vision_spec(Sim, VSpec),
    robot_load(tskmstr(robots/excalibur), Robot),
    robot_link_open(RSpec, Robot, R, []),
    vision_link_open(VSpec, V, []),
    nb_setval(cell_shared, s(Sim, R, V, Robot, Dir)).

stop_shared :-
    nb_getval(cell_shared, s(Sim, R, V, _, Dir)),
    catch(vision_link_close(V), _, true),
    catch(robot_link_close(R), _, true),
    sim_stop(Sim),
    catch(delete_directory_and_contents(Dir), _, true),
    nb_setval(cell_shared, none).

start(Sim, R, V, Robot, Dir) :-
    nb_getval(cell_shared, s(Sim, R, V, Robot, Dir)),
    sim_reset(Sim).

stop(_, _, _, _).

gripper_to(R, Robot, G, Gripper) :-
    robot_tool_t6(Robot, G, T6),
    robot_manip(R, J0, _),
    robot_ik_nearest(Robot, T6, J0, J),
    robot_moveto(R, J, Gripper).

%   Pick the disk at its grasp point and set it down at X, Y, heading A.
move_disk(Sim, R, Robot, X, Y, A) :-
    sim_truth(Sim, T),
    memberchk(part(disk, _, DX), T.parts),
    xyzrpy_ht(DX, D),
    xyzrpy_ht(xyzrpy(0, 0, -15, 0, 0, 0), F),
    ht_compose(D, F, G),
    xyzrpy_ht(xyzrpy(0, 0, -100, 0, 0, 0), Up),
    ht_compose(G, Up, Above),
    robot_gripper_open(R, 60),
    gripper_to(R, Robot, Above, 60),
    gripper_to(R, Robot, G, 60),
    robot_gripper_close(R, 20),
    gripper_to(R, Robot, Above, 20),
    xyzrpy_ht(xyzrpy(X, Y, 150, A, 0, 180), Carry),
    gripper_to(R, Robot, Carry, 20),
    robot_gripper_open(R, 60).

%   Camera 2 of the demo cell (doc/world.md): X = x - 584.1 + 320,
%   Y = -y + 80; camera y is world -y, so a heading A in the
%   world is -A in the image.
camera2(X, Y, A, CX, CY, CA) :-
    CX is X - 584.1 + 320,
    CY is -Y + 80,
    CA is -A.

:- begin_tests(sim_cell, [ setup(start_shared), cleanup(stop_shared) ]).

test(station_acknowledges, [ setup(start(Sim, R, V, _, Dir)),
                             cleanup(stop(Sim, R, V, Dir)) ]) :-
    vision_acknowledge(V).

test(station_reports_the_disk_where_the_simulator_put_it,
     [ setup(start(Sim, R, V, Robot, Dir)),
       cleanup(stop(Sim, R, V, Dir)) ]) :-
    move_disk(Sim, R, Robot, 500, -30, 30),
    sim_truth(Sim, T),
    memberchk(part(disk, _, xyzrpy(X, Y, _, A, _, _)), T.parts),
    vision_picture(V, 2, 100, Objects),
    assertion(Objects = [object(1, disk, _, _, _)]),
    Objects = [object(1, disk, OX, OY, OA)],
    camera2(X, Y, A, CX, CY, CA),
    % the disk's off-centre hole moves its centroid by 0.5 mm
    assertion((abs(OX - CX) < 1.5, abs(OY - CY) < 1.5)),
    assertion(abs(OA - CA) < 2).

test(station_sees_no_disk_after_it_left_the_view,
     [ setup(start(Sim, R, V, Robot, Dir)),
       cleanup(stop(Sim, R, V, Dir)),
       Objects == [] ]) :-
    move_disk(Sim, R, Robot, 500, 150, 0),
    vision_picture(V, 2, 100, Objects).

:- end_tests(sim_cell).

start_bare :-
    sim_start([cell(none), time_scale(0)], Sim),
    nb_setval(bare_shared, Sim).

stop_bare :-
    nb_getval(bare_shared, Sim),
    sim_stop(Sim),
    nb_setval(bare_shared, none).

bare(Sim) :-
    nb_getval(bare_shared, Sim),
    sim_reset(Sim).

:- begin_tests(sim_control, [ setup(start_bare), cleanup(stop_bare) ]).

test(unknown_control_request,
     [ error(domain_error(sim_control_request, jump), _) ]) :-
    bare(Sim),
    sim_control(Sim, jump, _).

test(disconnect_is_for_tcp_clients_only,
     [ error(domain_error(tcp_client, _), _) ]) :-
    bare(Sim),
    sim_fault(Sim, disconnect).

test(log_of_the_lines_on_the_wire,
     [ Log == [host("OPEN 30"), dropped("OK")] ]) :-
    bare(Sim),
    sim_robot_spec(Sim, Spec),
    robot_link_open(Spec, none, R, [move_timeout(0.3), quiet(0.05)]),
    sim_control(Sim, clear_log, ok),
    sim_fault(Sim, drop_reply),
    catch(robot_request(R, open(30), _), _, true),
    robot_link_close(R),
    sim_log(Sim, Log0),
    % the log goes on with the MANIP of the resynchronisation
    once(append(Log, [host("MANIP")|_], Log0)).

test(station_needs_frames, error(domain_error(station_needs_frames, _), _)) :-
    sim_start([cell(none), station(true)], _).

test(bad_option_is_the_simulators_error,
     error(type_error(boolean, maybe), _)) :-
    sim_start([cell(none), wire_speed(maybe)], _).

test(not_a_simulator, error(type_error(sim, 42), _)) :-
    sim_truth(42, _).

test(stop_of_an_unbound_simulator, error(instantiation_error, _)) :-
    sim_stop(_).

test(spec_of_a_non_simulator, error(type_error(sim, pty), _)) :-
    sim_robot_spec(pty, _).

:- end_tests(sim_control).

:- begin_tests(sim_reset, [ setup(start_bare), cleanup(stop_bare) ]).

test(reset_returns_to_the_start, [ [J, G, N] == [J0, 0, 0] ]) :-
    bare(Sim),
    sim_truth(Sim, T0),
    J0 = T0.joints,
    sim_robot_spec(Sim, Spec),
    robot_link_open(Spec, none, R, []),
    robot_request(R, moveto([100, 200, -9000, 0, -9000, 0], 40), ok),
    robot_link_close(R),
    sim_reset(Sim),
    sim_truth(Sim, T),
    J = T.joints,
    G = T.gripper,
    N = T.executed.

:- end_tests(sim_reset).

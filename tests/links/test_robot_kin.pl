/*  The robot link at the level of joint angles: the kinematics module's
    limits are checked on the host before anything is sent, and joint
    units are converted by the robot description.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').

%   One simulator for the unit, reset before each test.
start_shared :-
    sim_start([cell(none), time_scale(0)], Sim),
    sim_robot_spec(Sim, Spec),
    robot_load(tskmstr(robots/excalibur), Robot),
    robot_link_open(Spec, Robot, R, []),
    nb_setval(kin_shared, s(Sim, R)).

stop_shared :-
    nb_getval(kin_shared, s(Sim, R)),
    catch(robot_link_close(R), _, true),
    sim_stop(Sim),
    nb_setval(kin_shared, none).

start(Sim, R) :-
    nb_getval(kin_shared, s(Sim, R)),
    sim_reset(Sim).

stop(_, _).

requests(Sim, N) :-
    sim_truth(Sim, T),
    N = T.requests.

:- begin_tests(robot_link_kin, [ setup(start_shared),
                                  cleanup(stop_shared) ]).

test(moveto_in_degrees_reaches_the_controller_in_hundredths,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       U == [8552, -3338, 1318, 0, -3971, -15201] ]) :-
    robot_moveto(R, [85.52, -33.38, 13.18, 0, -39.71, -152.01], 0),
    sim_truth(Sim, T),
    U = T.joints.

test(manip_in_degrees, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                         [J, G] == [[88.32, -33.84, 13.94, -0.09, -39.27,
                                     -149.12], 30] ]) :-
    robot_moveto(R, [88.32, -33.84, 13.94, -0.09, -39.27, -149.12], 30),
    robot_manip(R, J0, G),
    maplist([A, B]>>(B is round(A * 100) / 100), J0, J).

test(home_of_the_robot_description_is_where_the_simulator_starts,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       J =@= [0.0, 0.0, -90.0, 0.0, -90.0, 0.0] ]) :-
    robot_manip(R, J0, _),
    maplist([A, B]>>(B is float(A)), J0, J).

test(out_of_limits_vector_is_never_sent,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       N1 == N0 ]) :-
    requests(Sim, N0),
    catch(robot_moveto(R, [0, 120, 0, 0, 0, 0], 0),
          error(tskmstr(out_of_joint_range(2, _, _, _)), _),
          true),
    requests(Sim, N1).

test(out_of_limits_vector_raises,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       error(tskmstr(out_of_joint_range(5, _, _, _)), _) ]) :-
    robot_moveto(R, [0, 0, 0, 0, 130, 0], 0).

test(unit_level_request_is_checked_too,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [E, N1] == [out_of_joint_range(2, 100.01, -100, 100), N0] ]) :-
    % 100.01 degrees, past joint 2's limit of 100
    requests(Sim, N0),
    catch(robot_request(R, moveto([0, 10001, 0, 0, 0, 0], 0), _),
          error(tskmstr(E), _), true),
    requests(Sim, N1).

test(unit_level_gripper_is_checked_too,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [E, N1] == [domain_error(gripper_units(0, 100), 101), N0] ]) :-
    requests(Sim, N0),
    catch(robot_request(R, moveto([0, 0, -9000, 0, -9000, 0], 101), _),
          error(E, _), true),
    requests(Sim, N1).

%   Only a link without a robot description sends what the limits
%   reject: the simulator's limits are the description's.
test(simulator_limits_are_the_robot_descriptions,
     [ setup(( sim_start([cell(none), time_scale(0)], Sim),
               sim_robot_spec(Sim, Spec),
               robot_link_open(Spec, none, R, []) )),
       cleanup(( robot_link_close(R), sim_stop(Sim) )),
       error(tskmstr(robot_error(joint_limit(2))), _) ]) :-
    robot_request(R, moveto([0, 10001, 0, 0, 0, 0], 0), _).

test(gripper_outside_its_range_is_never_sent,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [E, N1] == [domain_error(gripper_units(0, 100), 101), N0] ]) :-
    requests(Sim, N0),
    catch(robot_gripper_open(R, 101), error(E, _), true),
    requests(Sim, N1).

test(moveto_gripper_checked_too,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       error(domain_error(gripper_units(0, 100), -5), _) ]) :-
    robot_moveto(R, [0, 0, -90, 0, -90, 0], -5).

test(link_with_a_non_robot, error(type_error(robot, excalibur), _)) :-
    % refused before the device is even looked at
    robot_link_open('/dev/tskmstr-no-such-tty', excalibur, _, []).

:- end_tests(robot_link_kin).

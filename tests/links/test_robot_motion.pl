/*  The deadline of a motion's OK follows the motion: the robot
    description's joint_speed/1 and gripper_speed/1 (read by the
    kinematics module), the travel from the controller's last known
    state, the link's time_scale and move_margin; move_timeout overrides
    it.  The simulator takes its speeds from the same description.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(readutil)).
:- use_module(library(option)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/sim/sim_config').

excalibur(R) :-
    robot_load(tskmstr(robots/excalibur), R).

%   The Excalibur description with the facts Old replaced by New.
variant(Old, New, R) :-
    absolute_file_name(tskmstr(robots/excalibur), Path,
                       [file_type(prolog), access(read)]),
    read_file_to_terms(Path, Facts0, []),
    subtract(Facts0, Old, Facts1),
    append(Facts1, New, Facts),
    tmp_file_stream(text, File, Out),
    forall(member(F, Facts), portray_clause(Out, F)),
    close(Out),
    call_cleanup(robot_load(File, R), delete_file(File)).

:- begin_tests(kinematics_speed).

test(excalibur_declares_its_speeds, [JS, GS] == [30, 50]) :-
    excalibur(R),
    robot_property(R, joint_speed(JS)),
    robot_property(R, gripper_speed(GS)).

test(puma560_declares_its_speeds, JS == 60) :-
    robot_load(tskmstr(robots/puma560), R),
    robot_property(R, joint_speed(JS)),
    robot_property(R, gripper_speed(_)).

test(speeds_are_optional, fail) :-
    variant([joint_speed(30)], [], R),
    robot_property(R, joint_speed(_)).

test(bad_speed_is_refused,
     error(tskmstr(robot_file(_, bad(joint_speed(0)))), _)) :-
    variant([joint_speed(30)], [joint_speed(0)], _).

test(two_speeds_are_refused,
     error(tskmstr(robot_file(_, duplicate(gripper_speed(_)))), _)) :-
    variant([], [gripper_speed(20)], _).

%   Joint 1 travels 90 degrees at 30 deg/s: 3 s; the gripper's 50 units
%   at 50 units/s take 1 s at the same time.
test(motion_time_largest_joint_travel, S =:= 3) :-
    excalibur(R),
    robot_motion_time(R, [0, 0, -90, 0, -90, 0]-0,
                      [90, 10, -90, 0, -60, 0]-50, S).

test(motion_time_gripper_slower, S =:= 2) :-
    excalibur(R),
    robot_motion_time(R, [0, 0, 0, 0, 0, 0]-0, [0, 0, 0, 0, 3, 0]-100, S).

test(motion_time_at_a_speed, S =:= 12) :-
    excalibur(R),
    robot_motion_time(R, [0, 0, -90, 0, -90, 0]-0,
                      [90, 10, -90, 0, -60, 0]-50, [speed(25)], S).

test(motion_time_speed_out_of_range,
     error(type_error(between(1, 100), 0), _)) :-
    excalibur(R),
    robot_motion_time(R, [0, 0, 0, 0, 0, 0]-0, [1, 0, 0, 0, 0, 0]-0,
                      [speed(0)], _).

test(motion_time_without_speed,
     error(existence_error(joint_speed, excalibur), _)) :-
    variant([joint_speed(30)], [], R),
    robot_motion_time(R, [0, 0, 0, 0, 0, 0]-0, [1, 0, 0, 0, 0, 0]-0, _).

test(motion_time_bad_joints, error(type_error(pair, [0]), _)) :-
    excalibur(R),
    robot_motion_time(R, [0], [0, 0, 0, 0, 0, 0]-0, _).

:- end_tests(kinematics_speed).

:- begin_tests(simulator_speed).

test(simulator_speeds_come_from_the_description, Opts == [30, 50]) :-
    sim_config([cell(none)], C),
    option(joint_speed(JS), C.controller),
    option(gripper_speed(GS), C.controller),
    Opts = [JS, GS].

test(simulator_speed_option_overrides, JS == 12) :-
    sim_config([cell(none), joint_speed(12)], C),
    option(joint_speed(JS), C.controller).

:- end_tests(simulator_speed).

%   A simulator at TimeScale and a link to it with Options.
start(TimeScale, Options, Sim, R) :-
    sim_start([cell(none), time_scale(TimeScale)], Sim),
    link(Options, Sim, R).

link(Options, Sim, R) :-
    sim_robot_spec(Sim, Spec),
    excalibur(Robot),
    robot_link_open(Spec, Robot, R, [quiet(0.05) | Options]).

stop(Sim, R) :-
    catch(robot_link_close(R), _, true),
    sim_stop(Sim).

%   One instant simulator for the deadline unit, reset before each
%   test; each test opens its own link with its own options.
start_shared :-
    sim_start([cell(none), time_scale(0)], Sim),
    nb_setval(motion_sim, Sim).

stop_shared :-
    nb_getval(motion_sim, Sim),
    sim_stop(Sim),
    nb_setval(motion_sim, none).

shared(Options, Sim, R) :-
    nb_getval(motion_sim, Sim),
    sim_reset(Sim),
    link(Options, Sim, R).

unlink(R) :-
    catch(robot_link_close(R), _, true).

line_time(Request, T) :-
    excalibur_protocol:request_line(Request, Line),
    string_length(Line, N),
    T is (N + 6) * 10 / 9600.

:- begin_tests(motion_deadline, [ setup(start_shared),
                                  cleanup(stop_shared) ]).

%   From home [0, 0, -90, 0, -90, 0] with the gripper at 0: joint 1 to
%   120 degrees is 4 s at 30 deg/s.
test(deadline_follows_the_travel,
     [ setup(shared([], _, R)), cleanup(unlink(R)),
       D =:= 4 * 1.25 + LT + 2 ]) :-
    Q = moveto([12000, 0, -9000, 0, -9000, 0], 0),
    line_time(Q, LT),
    robot_reply_deadline(R, Q, D).

test(deadline_from_the_last_acknowledged_motion,
     [ setup(shared([move_margin(0.5), time_scale(2)], _, R)),
       cleanup(unlink(R)),
       D =:= 1 * 2 * 1.25 + LT + 0.5 ]) :-
    robot_moveto(R, [30, 0, -90, 0, -90, 0], 0),
    Q = moveto([0, 0, -9000, 0, -9000, 0], 0),
    line_time(Q, LT),
    robot_reply_deadline(R, Q, D).

test(deadline_of_a_gripper_command,
     [ setup(shared([], _, R)), cleanup(unlink(R)),
       D =:= 80 / 50 * 1.25 + LT + 2 ]) :-
    Q = open(80),
    line_time(Q, LT),
    robot_reply_deadline(R, Q, D).

test(move_timeout_overrides,
     [ setup(shared([move_timeout(7)], _, R)), cleanup(unlink(R)),
       D == 7 ]) :-
    robot_reply_deadline(R, moveto([12000, 0, -9000, 0, -9000, 0], 0), D).

test(manip_uses_the_reply_timeout,
     [ setup(shared([reply_timeout(1.5)], _, R)), cleanup(unlink(R)),
       D == 1.5 ]) :-
    robot_reply_deadline(R, manip, D).

test(no_robot_description_falls_back_to_60,
     [ setup(( nb_getval(motion_sim, Sim),
               sim_robot_spec(Sim, Spec),
               robot_link_open(Spec, none, R, []) )),
       cleanup(unlink(R)),
       D == 60 ]) :-
    robot_reply_deadline(R, moveto([100, 0, 0, 0, 0, 0], 0), D).

test(not_a_request, [ setup(shared([], _, R)), cleanup(unlink(R)),
                      error(type_error(excalibur_request, jump), _) ]) :-
    robot_reply_deadline(R, jump, _).

%   End to end: the reply to a short motion is dropped.  The link waits
%   only the computed deadline (well under 60 s), resynchronises and
%   finds the motion done.  The bound is generous on purpose.
test(dropped_moveto_reply_detected_within_the_deadline,
     [ setup(shared([], Sim, R)), cleanup(unlink(R)),
       [Es, Fast] == [[resync(timeout, Q), reply_lost(Q)], true] ]) :-
    Q = moveto([1000, 0, -9000, 0, -9000, 0], 0),
    robot_reply_deadline(R, Q, D),
    assertion(D < 3),
    sim_fault(Sim, drop_reply),
    get_time(T0),
    robot_moveto(R, [10, 0, -90, 0, -90, 0], 0),
    get_time(T1),
    robot_events(R, Es),
    (   T1 - T0 < 20
    ->  Fast = true
    ;   Fast = T1 - T0
    ).

:- end_tests(motion_deadline).

:- begin_tests(slow_motion).

%   A long motion (260 degrees of joint 1, 8.7 s at 30 deg/s) at time
%   scale 0.2 takes 1.7 s on the simulator: the link waits for it
%   without a timeout (no resync), although 1.7 s is more than the
%   margin of 0.7 s alone: a deadline that ignored the motion fails.
test(long_motion_at_a_slow_time_scale_does_not_time_out,
     [ setup(start(0.2, [time_scale(0.2), move_margin(0.7)], Sim, R)),
       cleanup(stop(Sim, R)),
       [Es, J1] == [[], 130.0] ]) :-
    robot_moveto(R, [-130, 0, -90, 0, -90, 0], 0),
    robot_events(R, []),
    robot_moveto(R, [130, 0, -90, 0, -90, 0], 0),
    robot_events(R, Es),
    robot_manip(R, [J1|_], _).

%   A motion interrupted while its OK is awaited (Ctrl-C in the REPL):
%   the OK then comes in late, and the MANIP that finds out where the arm
%   is must read past it (the resynchronisation drains it) and answer
%   where the motion ended.
test(manip_after_an_interrupted_motion,
     [ setup(start(0.2, [time_scale(0.2)], Sim, R)),
       cleanup(stop(Sim, R)),
       J1 == 90.0 ]) :-
    thread_self(Me),
    thread_create(( sleep(0.2), thread_signal(Me, throw(interrupted)) ),
                  T, []),
    catch(robot_moveto(R, [90, 0, -90, 0, -90, 0], 0), interrupted, true),
    thread_join(T, _),
    robot_manip(R, [J1|_], _).

:- end_tests(slow_motion).

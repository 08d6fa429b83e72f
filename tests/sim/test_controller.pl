/*  Tests of the simulated controller's state machine (no process, no
    link): prolog/sim/sim_controller.pl and the protocol lines of
    prolog/links/excalibur_protocol.pl.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/sim/sim_controller').
:- use_module('../../prolog/links/excalibur_protocol').
:- use_module('../../prolog/sim/sim_config').
:- use_module('../../prolog/sim/sim_scene').

limits([-13500-13500, -4500-13500, -13500-13500,
        -18000-18000, -9000-9000, -18000-18000]).

controller(C) :-
    limits(L),
    controller_new([limits(L), joint_speed(30), gripper_speed(50)], C).

:- begin_tests(excalibur_protocol).

test(moveto_line) :-
    request_line(moveto([8552, -3338, 1318, 0, -3971, -15201], 0), L),
    assertion(L == "MOVETO 8552 -3338 1318 0 -3971 -15201 0").

test(movefo_parses_as_moveto, R == moveto([1, 2, 3, 4, 5, 6], 7)) :-
    request_line(R, "MOVEFO 1 2 3 4 5 6 7").

test(lower_case_and_extra_spaces, R == open(10)) :-
    request_line(R, "  open   10 ").

test(six_integers_are_not_a_moveto, fail) :-
    request_line(_, "MOVETO 1 2 3 4 5 6").

test(manip_reply_of_figure_5_4, R == state([8832, -3384, 1394, -9, -3927,
                                           -14912], 0)) :-
    reply_line(R, "8832 -3384 1394 -9 -3927 -14912 0").

test(error_reply, R == error(3, "JOINT 2 LIMIT")) :-
    reply_line(R, "ERROR 3 JOINT 2 LIMIT").

test(alarm_reply, R == alarm(11, "SERVO")) :-
    reply_line(R, "ALARM 11 SERVO").

test(garbled_reply_fails, fail) :-
    reply_line(_, "O#").

test(reply_round_trip, R == state([1, -2, 3, -4, 5, -6], 7)) :-
    reply_line(state([1, -2, 3, -4, 5, -6], 7), L),
    reply_line(R, L).

test(not_a_request, error(type_error(excalibur_request, moveto([1], 2)), _)) :-
    request_line(moveto([1], 2), _).

test(joint_limit_error_text, [E, T] == [joint_limit(2), "JOINT 2 LIMIT"]) :-
    controller_error(E, 3, "JOINT 2 LIMIT"),
    controller_error(joint_limit(2), 3, T).

:- end_tests(excalibur_protocol).

:- begin_tests(sim_controller).

test(starts_at_home, [U, G] == [[0, 0, 0, 0, 0, 0], 0]) :-
    controller(C),
    controller_state(C, U, G).

test(manip_reports_state, R == state([0, 0, 0, 0, 0, 0], 0)) :-
    controller(C),
    controller_request(C, "MANIP", R, _, _).

test(moveto_moves, [R, U, G] == [ok, [100, 0, 0, 0, 0, 0], 30]) :-
    controller(C0),
    controller_request(C0, "MOVETO 100 0 0 0 0 0 30", R, _, C),
    controller_state(C, U, G).

test(motion_time_from_the_largest_joint_move, S =:= 3) :-
    controller(C0),
    % 90 degrees at 30 degrees a second; the gripper's 30 units take 0.6 s
    controller_request(C0, "MOVETO 9000 100 0 0 0 0 30", ok, S, _).

test(motion_time_follows_the_joint_speed, S =:= 1.5) :-
    limits(L),
    controller_new([limits(L), joint_speed(60), gripper_speed(50)], C0),
    controller_request(C0, "MOVETO 9000 100 0 0 0 0 30", ok, S, _).

test(gripper_motion_time, S =:= 2) :-
    % 100 units at 50 units a second; no joint moves
    controller(C0),
    controller_request(C0, "OPEN 100", ok, S, _).

test(joint_limit_refused_and_nothing_moves,
     [R, U] == [error(3, "JOINT 2 LIMIT"), [0, 0, 0, 0, 0, 0]]) :-
    controller(C0),
    controller_request(C0, "MOVETO 0 -4501 0 0 0 0 0", R, S, C),
    assertion(S =:= 0),
    controller_state(C, U, _).

test(gripper_limit, R == error(4, "GRIPPER LIMIT")) :-
    controller(C0),
    controller_request(C0, "OPEN 101", R, _, _).

test(open_and_close_set_the_set_point, G == 20) :-
    controller(C0),
    controller_request(C0, "OPEN 80", ok, _, C1),
    controller_request(C1, "CLOSE 20", ok, _, C),
    controller_state(C, _, G).

test(unknown_command, R == error(1, "UNKNOWN COMMAND")) :-
    controller(C),
    controller_request(C, "JUMP 3", R, _, _).

test(bad_arguments, R == error(2, "BAD ARGUMENTS")) :-
    controller(C),
    controller_request(C, "MOVETO 1 2 x", R, _, _).

test(request_to_a_non_controller, error(type_error(controller, c), _)) :-
    controller_request(c, "MANIP", _, _, _).

test(request_line_must_be_a_string, error(type_error(string, 42), _)) :-
    controller(C),
    controller_request(C, 42, _, _, _).

test(state_of_a_non_controller, error(type_error(controller, c), _)) :-
    controller_state(c, _, _).

test(limits_required, error(existence_error(option, limits), _)) :-
    controller_new([], _).

test(home_outside_limits, error(domain_error(home_within_limits, _), _)) :-
    limits(L),
    controller_new([limits(L), joint_speed(30), gripper_speed(50),
                    home([0, 20000, 0, 0, 0, 0])], _).

test(joint_speed_required, error(existence_error(option, joint_speed), _)) :-
    limits(L),
    controller_new([limits(L), gripper_speed(50)], _).

test(gripper_speed_required,
     error(existence_error(option, gripper_speed), _)) :-
    limits(L),
    controller_new([limits(L), joint_speed(30)], _).

:- end_tests(sim_controller).

:- begin_tests(sim_config).

%   The simulator sleeps wire_delay before each character it sends.
test(wire_speed_is_10_bits_a_character_at_the_baud_rate, D0 == 0) :-
    sim_config([cell(none), wire_speed(true)], C1),
    sim_config([cell(none), wire_speed(true), baud(1200)], C2),
    sim_config([cell(none)], C0),
    abs(C1.wire_delay - 10 / 9600) < 1.0e-12,
    abs(C2.wire_delay - 10 / 1200) < 1.0e-12,
    D0 = C0.wire_delay.

test(limits_from_the_robot_description, L == [-17000-17000, -10000-10000,
                                              -16000-16000, -18000-18000,
                                              -12000-12000, -27000-27000]) :-
    sim_config([cell(none)], C),
    option(limits(L), C.controller).

test(bad_time_scale, error(type_error(_, -1), _)) :-
    sim_config([cell(none), time_scale(-1)], _).

test(bad_wire_speed, error(type_error(boolean, fast), _)) :-
    sim_config([cell(none), wire_speed(fast)], _).

test(scene_shapes_of_an_unknown_camera,
     error(existence_error(camera, 7), _)) :-
    sim_config([], C),
    sim_scene_new(C, Scene),
    sim_scene_shapes(Scene, 7, _).

test(scene_shapes_of_camera_2_are_pixels, true(Shapes \== [])) :-
    sim_config([], C),
    sim_scene_new(C, Scene),
    sim_scene_shapes(Scene, 2, Shapes).

:- end_tests(sim_config).

:- begin_tests(motion_commands).

%   The lines of issue 18's motion commands (doc/protocols.md).

test(stop_line, L == "STOP") :-
    request_line(stop, L).

test(halt_parses_as_stop, R == stop) :-
    request_line(R, "halt").

test(status_and_speed_lines, Ls == ["STATUS 100", "SPEED 40"]) :-
    request_line(status(100), L1),
    request_line(speed(40), L2),
    Ls = [L1, L2].

test(movel_is_one_text_of_lines,
     Ls == ["MOVEL 2", "1 2 3 4 5 6 7", "0 0 0 0 0 -1 3"]) :-
    request_lines(movel([point([1, 2, 3, 4, 5, 6], 7),
                         point([0, 0, 0, 0, 0, -1], 3)]), Ls).

test(movel_header_parses, R == movel_header(3)) :-
    request_line(R, "MOVEL 3").

test(empty_movel_is_no_request, error(type_error(excalibur_request, _), _)) :-
    request_line(movel([]), _).

test(waypoint_line_round_trip, P == point([1, -2, 3, -4, 5, -6], 7)) :-
    waypoint_line(point([1, -2, 3, -4, 5, -6], 7), L),
    waypoint_line(P, L).

test(stopped_and_at_replies, Rs == [stopped([1, 2, 3, 4, 5, 6], 7),
                                    at([1, 2, 3, 4, 5, 6], 7)]) :-
    reply_line(R1, "STOPPED 1 2 3 4 5 6 7"),
    reply_line(R2, "AT 1 2 3 4 5 6 7"),
    Rs = [R1, R2].

test(stop_when_idle_answers_the_state, R == stopped([0, 0, 0, 0, 0, 0], 0)) :-
    controller(C),
    controller_request(C, "STOP", R, _, _).

test(speed_scales_the_motion_time, S =:= 6) :-
    controller(C0),
    controller_request(C0, "SPEED 50", ok, _, C1),
    % 90 degrees at 15 degrees a second
    controller_request(C1, "MOVETO 9000 0 0 0 0 0 0", ok, S, _).

test(speed_out_of_range, R == error(2, "BAD ARGUMENTS")) :-
    controller(C),
    controller_request(C, "SPEED 0", R, _, _).

test(status_sets_the_period, Ms == 100) :-
    controller(C0),
    controller_request(C0, "STATUS 100", ok, _, C),
    controller_status(C, Ms).

test(status_too_fast, R == error(2, "BAD ARGUMENTS")) :-
    controller(C),
    controller_request(C, "STATUS 5", R, _, _).

test(movel_header_collects, R == collect(2)) :-
    controller(C),
    controller_request(C, "MOVEL 2", R, _, _).

test(movel_path_segments, [R, N, U] == [ok, 2, [200, 0, 0, 0, 0, 0]]) :-
    controller(C0),
    controller_path(C0, ["100 0 0 0 0 0 0", "200 0 0 0 0 0 0"], R, Segs, C),
    length(Segs, N),
    controller_state(C, U, _).

test(movel_waypoint_off_limits_moves_nothing,
     [R, Segs, U] == [error(3, "JOINT 5 LIMIT"), [], [0, 0, 0, 0, 0, 0]]) :-
    controller(C0),
    controller_path(C0, ["100 0 0 0 0 0 0", "0 0 0 0 9001 0 0"], R, Segs,
                    C),
    controller_state(C, U, _).

test(movel_bad_waypoint_line, R == error(2, "BAD ARGUMENTS")) :-
    controller(C0),
    controller_path(C0, ["100 0 0 0 0 0"], R, _, _).

test(thesis_controller_knows_none,
     Rs == [error(1, "UNKNOWN COMMAND"), error(1, "UNKNOWN COMMAND"),
            error(1, "UNKNOWN COMMAND"), error(1, "UNKNOWN COMMAND")]) :-
    limits(L),
    controller_new([limits(L), joint_speed(30), gripper_speed(50),
                    features([])], C),
    findall(R, ( member(Line, ["STOP", "STATUS 100", "SPEED 50",
                               "MOVEL 2"]),
                 controller_request(C, Line, R, _, _) ), Rs).

%   At 30 deg/s joint 1 is at 30 degrees after 1 s; braking at 300
%   deg/s^2 takes 0.1 s and 1.5 degrees more.
test(brake_from_full_speed, [Secs, U1] =@= [0.1, 3150]) :-
    controller(C0),
    controller_request(C0, "MOVETO 9000 0 0 0 0 0 0", ok, _, C),
    controller_segments(C0, C, [Seg]),
    segment_brake(Seg, 1.0, 300, Brake, Secs0),
    Secs is round(Secs0 * 1000) / 1000,
    segment_at(Brake, Secs0, [U|_], _),
    U1 is round(U).

test(brake_stops_at_the_segment_end, U1 == 9000) :-
    controller(C0),
    controller_request(C0, "MOVETO 9000 0 0 0 0 0 0", ok, _, C),
    controller_segments(C0, C, [Seg]),
    segment_brake(Seg, 2.99, 300, Brake, Secs),
    segment_at(Brake, Secs, [U|_], _),
    U1 is round(U).

test(bad_feature, error(type_error(_, fly), _)) :-
    limits(L),
    controller_new([limits(L), joint_speed(30), gripper_speed(50),
                    features([fly])], _).

:- end_tests(motion_commands).

/*  Tests of prolog/sim/sim_config.pl: the simulator's options in, one
    checked dict out (defaults, what comes from the robot description,
    and the error of each malformed option).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/sim/sim_config').
:- use_module('../../prolog/kinematics').

controller_(Options, Opt) :-
    sim_config(Options, C),
    memberchk(Opt, C.controller).

:- begin_tests(sim_config).

test(defaults_are_the_demo_cell_in_real_time,
     [TS, Baud, Wire, Tcp, Fr, St, Log] == [1, 9600, 0, none, none, false,
                                           true]) :-
    sim_config([], C),
    C.cell \== none,
    TS = C.time_scale, Baud = C.baud, Wire = C.wire_delay, Tcp = C.tcp,
    Fr = C.frames, St = C.station, Log = C.keep_log.

% Each default is a key of the dict or an option of the controller
% (wire_speed becomes wire_delay).
test(every_default_is_used, Missing == []) :-
    sim_option_defaults(Ds),
    sim_config([], C),
    findall(K, ( member(D, Ds),
                 functor(D, K, 1),
                 K \== wire_speed,
                 \+ get_dict(K, C, _),
                 \+ ( member(O, C.controller), functor(O, K, 1) ) ),
            Missing).

test(limits_and_home_from_the_robot_description,
     [Lim1, Home] == [-17000-17000, [0, 0, -9000, 0, -9000, 0]]) :-
    controller_([], limits([Lim1|_])),
    controller_([], home(Home)).

test(speeds_from_the_robot_description, [JS, GS] == [30, 50]) :-
    controller_([], joint_speed(JS)),
    controller_([], gripper_speed(GS)).

test(speed_option_wins, JS == 12) :-
    controller_([joint_speed(12)], joint_speed(JS)).

test(limits_option_leaves_out_the_robot, [R, L, H] == [none, [0-1], [7]]) :-
    sim_config([cell(none), limits([0-1]), home([7])], C),
    R = C.robot,
    memberchk(limits(L), C.controller),
    memberchk(home(H), C.controller).

test(no_cell, Cell == none) :-
    sim_config([cell(none)], C),
    Cell = C.cell.

test(wire_speed_is_ten_bits_a_character, D =:= 10 / 9600) :-
    sim_config([cell(none), wire_speed(true)], C),
    D = C.wire_delay.

test(features_default_all, Fs == [stop, status, speed, movel]) :-
    controller_([cell(none)], features(Fs)).

test(thesis_controller_has_no_features, Fs == []) :-
    controller_([cell(none), features([])], features(Fs)).

test(station_library_resolved_when_the_station_runs) :-
    sim_config([cell(none), station(true)], C),
    atom(C.station_library),
    exists_file(C.station_library).

test(options_not_a_list, error(type_error(list, fast), _)) :-
    sim_config(fast, _).

test(negative_time_scale, error(type_error(nonneg_number_, -1), _)) :-
    sim_config([cell(none), time_scale(-1)], _).

test(zero_baud, error(type_error(positive_integer, 0), _)) :-
    sim_config([cell(none), baud(0)], _).

test(wire_speed_not_a_boolean, error(type_error(boolean, yes), _)) :-
    sim_config([cell(none), wire_speed(yes)], _).

test(tcp_port_out_of_range, error(type_error(between(0, 65535), 70000), _)) :-
    sim_config([cell(none), tcp(70000)], _).

test(unknown_feature,
     error(type_error(oneof([stop, status, speed, movel]), fly), _)) :-
    sim_config([cell(none), features([fly])], _).

test(zero_stop_deceleration, error(domain_error(positive_number, 0), _)) :-
    sim_config([cell(none), stop_decel(0)], _).

test(faults_not_a_list, error(type_error(list, stall), _)) :-
    sim_config([cell(none), faults(stall)], _).

test(missing_cell_file, error(existence_error(source_sink, _), _)) :-
    sim_config([cell('tests/no_such_cell.pl')], _).

test(missing_station_library, error(existence_error(source_sink, _), _)) :-
    sim_config([cell(none), station(true),
                station_library('tests/no_such.shapes')], _).

test(robot_without_a_speed, error(existence_error(joint_speed, nospeed), _),
     [ setup(nospeed_robot_(File)), cleanup(delete_file(File)) ]) :-
    sim_config([cell(none), robot(File)], _).

:- end_tests(sim_config).

% The Excalibur description without its joint speed, named nospeed.
nospeed_robot_(File) :-
    read_file_to_terms('prolog/robots/excalibur.pl', Facts0, []),
    exclude([F]>>( F = joint_speed(_) ; F = name(_) ), Facts0, Facts1),
    tmp_file_stream(text, File, Out),
    forall(member(T, [name(nospeed)|Facts1]), portray_clause(Out, T)),
    close(Out).

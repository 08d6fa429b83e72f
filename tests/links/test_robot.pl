/*  The host side of the controller protocol against the simulated
    controller process: round trips over a pty, TCP and ser2net, and
    every fault: detected, reported, resynchronised, nothing lost or
    executed twice.  Unit-level (robot_request/3): no robot description
    needed; the kinematics-level API is in tests/links/test_robot_kin.pl.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(socket)).
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').

limits([-13500-13500, -4500-13500, -13500-13500,
        -18000-18000, -9000-9000, -18000-18000]).

sim_options(Extra, Options) :-
    limits(L),
    append(Extra, [cell(none), limits(L), time_scale(0)], Options).

link_options([quiet(0.05), move_timeout(0.4), reply_timeout(0.4),
              resync_timeout(0.6)]).

start(Extra, Sim, R) :-
    sim_options(Extra, Options),
    sim_start(Options, Sim),
    sim_robot_spec(Sim, Spec),
    link_options(LO),
    robot_link_open(Spec, none, R, LO).

start(Sim, R) :-
    start([], Sim, R).

stop(Sim, R) :-
    catch(robot_link_close(R), _, true),
    sim_stop(Sim).

executed(Sim, N) :-
    sim_truth(Sim, T),
    N = T.executed.

%   One simulator and link shared by the tests of a unit (starting one
%   costs more than most tests); each test takes it with its events
%   cleared and counts executed motions from where it found them.
start_shared :-
    start(Sim, R),
    nb_setval(links_shared, s(Sim, R)).

stop_shared :-
    nb_getval(links_shared, s(Sim, R)),
    stop(Sim, R),
    nb_setval(links_shared, none).

shared(Sim, R, N0) :-
    nb_getval(links_shared, s(Sim, R)),
    robot_events(R, _),
    executed(Sim, N0).

%   A target that differs from wherever the shared arm is.
fresh_target(Sim, moveto([J1, 1000, -2000, 0, 900, -3000], 40)) :-
    sim_truth(Sim, T),
    T.joints = [J0|_],
    J1 is (J0 + 100) mod 4500.

target(moveto([4500, 1000, -2000, 0, 900, -3000], 40)).

:- begin_tests(robot_round_trips, [ setup(start_shared),
                                     cleanup(stop_shared) ]).

test(moveto_over_pty, [ [Reply, J, G] == [ok, [4500, 1000, -2000, 0, 900,
                                                -3000], 40] ]) :-
    shared(Sim, R, _),
    target(M),
    robot_request(R, M, Reply),
    sim_truth(Sim, T),
    J = T.joints,
    G = T.gripper.

test(manip_over_pty, [ S == state([4500, 1000, -2000, 0, 900, -3000], 40) ]) :-
    shared(_, R, _),
    target(M),
    robot_request(R, M, ok),
    robot_request(R, manip, S).

test(open_and_close_over_pty, [ Gs == [80, 25] ]) :-
    shared(Sim, R, _),
    robot_request(R, open(80), ok),
    sim_truth(Sim, T1),
    robot_request(R, close(25), ok),
    sim_truth(Sim, T2),
    Gs = [T1.gripper, T2.gripper].

test(round_trip_at_wire_speed,
     [ setup(start([wire_speed(true)], Sim, R)), cleanup(stop(Sim, R)),
       S == state([0, 0, 0, 0, 0, 0], 0) ]) :-
    robot_request(R, manip, S).

test(every_command_over_tcp,
     [ setup(sim_start_tcp(Sim)), cleanup(sim_stop(Sim)),
       [S, G1, G2, N] == [state([4500, 1000, -2000, 0, 900, -3000], 40),
                          70, 15, 3] ]) :-
    sim_robot_tcp_spec(Sim, Spec),
    link_options(LO),
    robot_link_open(Spec, none, R, LO),
    target(M),
    robot_request(R, M, ok),
    robot_request(R, manip, S),
    robot_request(R, open(70), ok),
    sim_truth(Sim, T1),
    robot_request(R, close(15), ok),
    sim_truth(Sim, T2),
    robot_link_close(R),
    G1 = T1.gripper,
    G2 = T2.gripper,
    N = T2.executed.

test(moveto_through_ser2net,
     [ setup(( sim_start_options([], Sim), ser2net_start(Sim, P, Spec) )),
       cleanup(( ser2net_stop(P), sim_stop(Sim) )),
       S == state([4500, 1000, -2000, 0, 900, -3000], 40) ]) :-
    link_options(LO),
    robot_link_open(Spec, none, R, LO),
    target(M),
    robot_request(R, M, ok),
    robot_request(R, manip, S),
    robot_link_close(R).

:- end_tests(robot_round_trips).

sim_start_options(Extra, Sim) :-
    sim_options(Extra, Options),
    sim_start(Options, Sim).

sim_start_tcp(Sim) :-
    sim_start_options([tcp(0)], Sim).

%   ser2net serving the simulator's pty on a free loopback port, with
%   the plain raw accepter (no telnet, no banner).
ser2net_start(Sim, P, Spec) :-
    sim_robot_spec(Sim, PtySpec),
    atom_concat('pty:', Dev, PtySpec),
    free_port(Port),
    format(atom(Conf), '~w:raw:0:~w:9600 8DATABITS NONE 1STOPBIT',
           [Port, Dev]),
    tmp_file(ser2net, Pid),
    process_create(path(ser2net), ['-n', '-u', '-P', Pid, '-C', Conf],
                   [process(P), stderr(null), stdout(null)]),
    format(atom(Spec), 'tcp:localhost:~w', [Port]),
    wait_listening(Port, 50).

ser2net_stop(P) :-
    catch(process_kill(P), _, true),
    process_wait(P, _).

free_port(Port) :-
    tcp_socket(S),
    tcp_bind(S, localhost:Port),
    tcp_close_socket(S).

wait_listening(Port, N) :-
    (   catch(( tcp_connect(localhost:Port, Pair, []),
                close(Pair) ), _, fail)
    ->  true
    ;   N > 0
    ->  sleep(0.05),
        N1 is N - 1,
        wait_listening(Port, N1)
    ;   throw(error(tskmstr(ser2net_not_listening(Port)), _))
    ).

:- begin_tests(robot_faults, [ setup(start_shared),
                                cleanup(stop_shared) ]).

% Each fault: the command succeeds, the controller executed it exactly
% once, and the event list says what happened.

test(dropped_reply_is_not_resent,
     [ [N, Es] == [1, [resync(timeout, M), reply_lost(M)]] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    sim_fault(Sim, drop_reply),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es).

test(corrupted_reply_resynchronises,
     [ [N, Why, Es] == [1, garbled, [reply_lost(M)]] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    sim_fault(Sim, corrupt_reply),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, [resync(W, M)|Es]),
    functor(W, Why, _).

test(noise_in_a_reply_is_reported,
     [ [N, Es] == [1, [noise([0, 4, 19]), resync(noise([0, 4, 19]), M),
                       reply_lost(M)]] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    sim_fault(Sim, noise_reply),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es).

test(partial_reply_times_out_and_resynchronises,
     [ [N, Es, S] == [1, [resync(timeout, M), reply_lost(M)], S1] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    M = moveto(U, G),
    S1 = state(U, G),
    sim_fault(Sim, partial_reply),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es),
    % the half line left no trace: the next reply is read cleanly
    robot_request(R, manip, S).

test(lost_request_is_sent_again_once,
     [ [N, Es] == [1, [resync(timeout, M), resent(M)]] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    sim_fault(Sim, lose_request),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es).

test(corrupted_request_is_sent_again_once,
     [ [N, Es] == [1, [resync(garbled_request(unknown_command), M),
                       resent(M)]] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    sim_fault(Sim, corrupt_request),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es).

test(lost_gripper_command_is_sent_again, [N, G] == [1, 61]) :-
    shared(Sim, R, N0),
    sim_fault(Sim, lose_request),
    robot_request(R, open(61), ok),
    sim_truth(Sim, T),
    N is T.executed - N0,
    G = T.gripper.

test(unsolicited_alarm_during_a_command,
     [ [N, Es] == [1, [alarm(11, "SERVO")]] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    sim_fault(Sim, alarm),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es).

test(unsolicited_alarm_between_commands,
     [ [S, Es] == [state(U, G), [alarm(11, "SERVO")]] ]) :-
    shared(Sim, R, _),
    sim_truth(Sim, T),
    U = T.joints,
    G = T.gripper,
    sim_fault(Sim, alarm_now),
    sleep(0.05),
    robot_request(R, manip, S),
    robot_events(R, Es).

test(stalled_reply_arrives_late_and_is_skipped,
     [ [N, Es, S, Es2] ==
       [1, [resync(timeout, M), reply_lost(M)], S1, []] ]) :-
    shared(Sim, R, N0),
    fresh_target(Sim, M),
    M = moveto(U, G),
    S1 = state(U, G),
    sim_fault(Sim, stall(0.5)),
    robot_request(R, M, ok),
    executed(Sim, N1),
    N is N1 - N0,
    robot_events(R, Es),
    % the late OK is not taken for the answer to the next request
    robot_request(R, manip, S),
    robot_events(R, Es2).

test(fault_armed_by_option,
     [ setup(start([faults([drop_reply])], Sim, R)), cleanup(stop(Sim, R)),
       [Es0, S, Es] == [[resync(timeout, manip)],
                        state([0, 0, 0, 0, 0, 0], 0), []] ]) :-
    % the fault takes the reply to the MANIP that opens the link
    robot_events(R, Es0),
    robot_request(R, manip, S),
    robot_events(R, Es).

test(controller_that_never_answers,
     [ setup(start(Sim, R0)),
       cleanup(( catch(robot_link_close(R), _, true), stop(Sim, R0) )),
       error(tskmstr(robot_no_reply(_)), _) ]) :-
    robot_link_close(R0),
    sim_robot_spec(Sim, Spec),
    link_options(LO),
    robot_link_open(Spec, none, R, [retries(0)|LO]),
    sim_fault(Sim, stall(1.5)),
    robot_request(R, manip, _).

test(controller_that_exits, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                              error(tskmstr(robot_link_down(_)), _) ]) :-
    sim_fault(Sim, exit),
    target(M),
    robot_request(R, M, _).

test(reconnect_after_the_link_went_away,
     [ setup(sim_start_tcp(Sim)), cleanup(sim_stop(Sim)),
       [Down, S] == [true, state([4500, 1000, -2000, 0, 900, -3000], 40)] ]) :-
    sim_robot_tcp_spec(Sim, Spec),
    link_options(LO),
    robot_link_open(Spec, none, R, LO),
    target(M),
    robot_request(R, M, ok),
    sim_fault(Sim, disconnect),
    catch(( robot_request(R, manip, _), Down = false ),
          error(tskmstr(robot_link_down(_)), _),
          Down = true),
    robot_reconnect(R),
    robot_request(R, manip, S),
    robot_link_close(R).

:- end_tests(robot_faults).

:- begin_tests(robot_errors, [ setup(start_shared),
                                cleanup(stop_shared) ]).

test(joint_limit_answered_by_the_controller,
     [ error(tskmstr(robot_error(joint_limit(2))), _) ]) :-
    shared(_, R, _),
    robot_request(R, moveto([0, -4600, 0, 0, 0, 0], 0), _).

test(refused_move_moves_nothing, [ [J, N] == [J0, N0] ]) :-
    shared(Sim, R, N0),
    sim_truth(Sim, T0),
    J0 = T0.joints,
    catch(robot_request(R, moveto([0, 0, 0, 0, 9100, 0], 0), _),
          error(tskmstr(robot_error(joint_limit(5))), _), true),
    sim_truth(Sim, T),
    J = T.joints,
    N = T.executed.

test(gripper_limit, [ error(tskmstr(robot_error(gripper_limit)), _) ]) :-
    shared(_, R, _),
    robot_request(R, close(-1), _).

test(not_a_request, [ error(type_error(excalibur_request, jump), _) ]) :-
    shared(_, R, _),
    robot_request(R, jump, _).

test(no_controller_on_the_line,
     [ setup(( link:link_create_pty(M, Path, []),
               atom_concat('pty:', Path, Spec) )),
       cleanup(link:link_close(M)),
       error(tskmstr(robot_no_reply(_)), _) ]) :-
    link_options(LO),
    robot_link_open(Spec, none, _, [retries(0)|LO]).

:- end_tests(robot_errors).

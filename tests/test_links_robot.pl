/*  The host side of the controller protocol against the simulated
    controller process: round trips over a pty, TCP and ser2net, and
    every fault: detected, reported, resynchronised, nothing lost or
    executed twice.  Unit-level (robot_request/3): no robot description
    needed; the kinematics-level API is in test_links_robot_kin.pl.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(socket)).
:- use_module('../prolog/links/robot_link').
:- use_module('../prolog/sim/sim_cell').

limits([-13500-13500, -4500-13500, -13500-13500,
        -18000-18000, -9000-9000, -18000-18000]).

sim_options(Extra, Options) :-
    limits(L),
    append(Extra, [cell(none), limits(L), time_scale(0)], Options).

link_options([quiet(0.05), move_timeout(0.4), reply_timeout(0.4),
              resync_timeout(0.6)]).

% Warnings about resynchronising are what the faults should cause;
% keep them out of the test log.
:- multifile user:message_hook/3.
user:message_hook(tskmstr(robot_event(_, _)), warning, _).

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

target(moveto([4500, 1000, -2000, 0, 900, -3000], 40)).

:- begin_tests(robot_round_trips).

test(moveto_over_pty, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                        [Reply, J, G] == [ok, [4500, 1000, -2000, 0, 900,
                                                -3000], 40] ]) :-
    target(M),
    robot_request(R, M, Reply),
    sim_truth(Sim, T),
    J = T.joints,
    G = T.gripper.

test(manip_over_pty, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                       S == state([4500, 1000, -2000, 0, 900, -3000], 40) ]) :-
    target(M),
    robot_request(R, M, ok),
    robot_request(R, manip, S).

test(open_and_close_over_pty, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                                Gs == [80, 25] ]) :-
    robot_request(R, open(80), ok),
    sim_truth(Sim, T1),
    robot_request(R, close(25), ok),
    sim_truth(Sim, T2),
    Gs = [T1.gripper, T2.gripper].

test(round_trip_at_wire_speed,
     [ setup(start([wire_speed(true)], Sim, R)), cleanup(stop(Sim, R)),
       S == state([0, 0, 0, 0, 0, 0], 0) ]) :-
    robot_request(R, manip, S).

test(moveto_over_tcp, [ setup(sim_start_tcp(Sim)), cleanup(sim_stop(Sim)),
                        S == state([4500, 1000, -2000, 0, 900, -3000], 40) ]) :-
    sim_robot_tcp_spec(Sim, Spec),
    link_options(LO),
    robot_link_open(Spec, none, R, LO),
    target(M),
    robot_request(R, M, ok),
    robot_request(R, manip, S),
    robot_link_close(R).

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

:- begin_tests(robot_faults).

% Each fault: the command succeeds, the controller executed it exactly
% once, and the event list says what happened.

test(dropped_reply_is_not_resent,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, Es] == [1, [resync(timeout, M), reply_lost(M)]] ]) :-
    target(M),
    sim_fault(Sim, drop_reply),
    robot_request(R, M, ok),
    executed(Sim, N),
    robot_events(R, Es).

test(corrupted_reply_resynchronises,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, Why] == [1, garbled] ]) :-
    target(M),
    sim_fault(Sim, corrupt_reply),
    robot_request(R, M, ok),
    executed(Sim, N),
    robot_events(R, [resync(W, M)|_]),
    functor(W, Why, _).

test(noise_in_a_reply_is_reported,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, Noise] == [1, [0, 4, 19]] ]) :-
    target(M),
    sim_fault(Sim, noise_reply),
    robot_request(R, M, ok),
    executed(Sim, N),
    robot_events(R, Es),
    memberchk(noise(Noise), Es).

test(partial_reply_times_out_and_resynchronises,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, S] == [1, state([4500, 1000, -2000, 0, 900, -3000], 40)] ]) :-
    target(M),
    sim_fault(Sim, partial_reply),
    robot_request(R, M, ok),
    executed(Sim, N),
    % the half line left no trace: the next reply is read cleanly
    robot_request(R, manip, S).

test(lost_request_is_sent_again_once,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, Es] == [1, [resync(timeout, M), resent(M)]] ]) :-
    target(M),
    sim_fault(Sim, lose_request),
    robot_request(R, M, ok),
    executed(Sim, N),
    robot_events(R, Es).

test(lost_gripper_command_is_sent_again,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, G] == [1, 60] ]) :-
    sim_fault(Sim, lose_request),
    robot_request(R, open(60), ok),
    sim_truth(Sim, T),
    N = T.executed,
    G = T.gripper.

test(unsolicited_alarm_during_a_command,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, Es] == [1, [alarm(11, "SERVO")]] ]) :-
    target(M),
    sim_fault(Sim, alarm),
    robot_request(R, M, ok),
    executed(Sim, N),
    robot_events(R, Es).

test(unsolicited_alarm_between_commands,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [S, Es] == [state([0, 0, 0, 0, 0, 0], 0), [alarm(11, "SERVO")]] ]) :-
    sim_fault(Sim, alarm_now),
    sleep(0.05),
    robot_request(R, manip, S),
    robot_events(R, Es).

test(stalled_reply_arrives_late_and_is_skipped,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [N, S] == [1, state([4500, 1000, -2000, 0, 900, -3000], 40)] ]) :-
    target(M),
    sim_fault(Sim, stall(0.5)),
    robot_request(R, M, ok),
    executed(Sim, N),
    robot_request(R, manip, S).

test(controller_that_never_answers,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       error(tskmstr(robot_no_reply(_)), _) ]) :-
    sim_fault(Sim, stall(3)),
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

:- begin_tests(robot_errors).

test(joint_limit_answered_by_the_controller,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       error(tskmstr(robot_error(joint_limit(2))), _) ]) :-
    robot_request(R, moveto([0, -4600, 0, 0, 0, 0], 0), _).

test(refused_move_moves_nothing,
     [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
       [J, N] == [[0, 0, 0, 0, 0, 0], 0] ]) :-
    catch(robot_request(R, moveto([0, 0, 0, 0, 9100, 0], 0), _),
          error(tskmstr(robot_error(joint_limit(5))), _), true),
    sim_truth(Sim, T),
    J = T.joints,
    N = T.executed.

test(gripper_limit, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                      error(tskmstr(robot_error(gripper_limit)), _) ]) :-
    robot_request(R, close(-1), _).

test(not_a_request, [ setup(start(Sim, R)), cleanup(stop(Sim, R)),
                      error(type_error(excalibur_request, jump), _) ]) :-
    robot_request(R, jump, _).

test(no_controller_on_the_line,
     [ setup(( link:link_create_pty(M, Path, []),
               atom_concat('pty:', Path, Spec) )),
       cleanup(link:link_close(M)),
       error(tskmstr(robot_no_reply(_)), _) ]) :-
    link_options(LO),
    robot_link_open(Spec, none, _, [retries(0)|LO]).

:- end_tests(robot_errors).

/*  Motion as a robot programmer expects it, at the link (issue 18, and
    issue 17 section 3): STOP and STOPPED, the AT status stream and the
    link's live joints, SPEED and its deadlines, MOVEL and MOVETO
    paths on the wire, a refused sweep that sends nothing, the MANIP
    after an ALARM, the pose unknown after a lost motion, and a
    controller of the thesis (no stream, no STOP) degrading with a note.
    All against the simulated controller process, through real bytes.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/kinematics_path').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/links/excalibur_protocol').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/tasks/port').

excalibur(R) :-
    robot_load(tskmstr(robots/excalibur), R).

home([0, 0, -90, 0, -90, 0]).

%   A simulator in real time (or TimeScale) and a link with Options.
start(SimOptions, LinkOptions, Sim, R) :-
    sim_start([cell(none)|SimOptions], Sim),
    sim_robot_spec(Sim, Spec),
    excalibur(Robot),
    robot_link_open(Spec, Robot, R, LinkOptions).

stop(Sim, R) :-
    catch(robot_link_close(R), _, true),
    sim_stop(Sim).

hosts(Sim, Lines) :-
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Lines).

:- dynamic seen_/2.

count_hook(Joints, _G, Source) :-
    get_time(T),
    assertz(seen_(Source, T-Joints)).

%   Joint 1 moves 60 degrees at 30 deg/s: 2 s.
two_second_move([60, 0, -90, 0, -90, 0]).

failing_hook(_, _, _) :-
    throw(hook_boom).

:- dynamic warned_/1.

message_text_(Term, Text) :-
    phrase(prolog:message(Term), Lines),
    with_output_to(string(Text),
                   print_message_lines(current_output, '', Lines)).

:- begin_tests(live_stream).

test(stream_updates_the_link_during_a_2_s_motion,
     [ setup(start([], [status(100), joint_hook(count_hook)], Sim, R)),
       cleanup(( stop(Sim, R), retractall(user:seen_(_, _)) )),
       true(N >= 10) ]) :-
    retractall(user:seen_(_, _)),
    two_second_move(J),
    robot_moveto(R, J, 0),
    aggregate_all(count, user:seen_(stream, _), N),
    robot_live_state(R, live(J1, 0, _, state)),
    assertion(J1 == [60.0, 0.0, -90.0, 0.0, -90.0, 0.0]).

%   Another thread (the cell view) reads the live joints while the
%   motion runs: it sees them change.
test(live_state_read_from_another_thread,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       true(N >= 10) ]) :-
    two_second_move(J),
    thread_create(poll_(R, 40, [], States), T, []),
    robot_moveto(R, J, 0),
    thread_join(T, exited(States)),
    sort(States, Distinct),
    length(Distinct, N).

poll_(R, K, Acc, States) :-
    (   K =:= 0
    ->  thread_exit(Acc)
    ;   sleep(0.05),
        robot_live_state(R, S),
        (   S = live([Q1|_], _, _, stream)
        ->  Acc1 = [Q1|Acc]
        ;   Acc1 = Acc
        ),
        K1 is K - 1,
        poll_(R, K1, Acc1, States)
    ).

test(stream_lines_are_status_not_replies,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       [First, Events] == ["AT", []] ]) :-
    robot_moveto(R, [10, 0, -90, 0, -90, 0], 0),
    robot_events(R, Events),
    sim_log(Sim, Log),
    once(member(status(Line, _), Log)),
    split_string(Line, " ", "", [First|_]).

test(without_the_status_option_nothing_changes_on_the_wire,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       Lines == ["MANIP", "MOVETO 1000 0 -9000 0 -9000 0 0"] ]) :-
    robot_moveto(R, [10, 0, -90, 0, -90, 0], 0),
    hosts(Sim, Lines).

test(pose_unknown_while_moving_known_after,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       [During, After] == [false, true] ]) :-
    thread_create(( sleep(0.3),
                    ( robot_link_pose_known(R) -> D = true ; D = false ),
                    thread_exit(D) ), T, []),
    robot_moveto(R, [20, 0, -90, 0, -90, 0], 0),
    thread_join(T, exited(During)),
    ( robot_link_pose_known(R) -> After = true ; After = false ).

%   Each AT line goes to the port of the request awaiting it, as
%   live_joints/3 (tasks/port.pl), in degrees; a request without a
%   port: none.
test(stream_samples_are_live_joints_events_on_the_port,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       true(N >= 10) ]) :-
    port_collector([], P),
    two_second_move(J),
    robot_moveto(R, J, 0, [port(P)]),
    port_events(P, Es),
    include([E]>>(E = live_joints(_, _, stream)), Es, Lives),
    length(Lives, N),
    last(Lives, live_joints([Q1|_], G, stream)),
    assertion(G == 0),
    assertion(Q1 > 50),
    assertion(Q1 =< 60).

%   A joint hook that raises: the link event hook_failed(E) on the
%   request's port and in robot_events/2, no printed warning; the
%   motion goes on (its OK is the reply).
test(failing_joint_hook_is_a_link_event_not_a_warning,
     [ setup(( start([time_scale(0)], [joint_hook(failing_hook)], Sim, R),
               retractall(warned_(_)),
               asserta((user:message_hook(M, warning, _) :-
                            assertz(warned_(M)), fail), Ref) )),
       cleanup(( erase(Ref), stop(Sim, R) )) ]) :-
    port_collector([], P),
    robot_moveto(R, [10, 0, -90, 0, -90, 0], 0, [port(P)]),
    port_events(P, Es),
    sim_robot_spec(Sim, Spec),
    assertion(memberchk(link_event(Spec, hook_failed(hook_boom)), Es)),
    robot_events(R, Kept),
    assertion(memberchk(hook_failed(hook_boom), Kept)),
    assertion(\+ warned_(_)),
    message_text_(tskmstr(robot_event(Spec, hook_failed(hook_boom))), Text),
    assertion(sub_string(Text, _, _, _, "the joint hook failed: hook_boom")),
    hosts(Sim, Lines),
    assertion(last(Lines, "MOVETO 1000 0 -9000 0 -9000 0 0")).

:- end_tests(live_stream).

:- begin_tests(live_stop).

%   STOP from another thread while the motion's OK is awaited: the
%   waiting call gets robot_stopped with the STOPPED pose, the STOP was
%   on the wire within 50 ms, and the link's pose is the simulator's.
test(stop_from_another_thread,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       [Within, Same, Known] == [true, true, true] ]) :-
    two_second_move(J),
    thread_create(( sleep(0.5),
                    get_time(T0),
                    robot_stop(R),
                    thread_exit(T0) ), Th, []),
    catch(robot_moveto(R, J, 0),
          error(tskmstr(robot_stopped(_, state(Units, _))), _),
          true),
    thread_join(Th, exited(T0)),
    sim_truth(Sim, Truth),
    Delay is Truth.last_stop - T0,
    ( Delay =< 0.05 -> Within = true ; Within = Delay ),
    assertion(Units == Truth.joints),
    robot_live_state(R, live(Joints, _, _, _)),
    robot_units_joints_(Truth.joints, TJ),
    ( maplist([A, B]>>(abs(A - B) =< 0.1), Joints, TJ)
    -> Same = true ; Same = Joints-TJ ),
    ( robot_link_pose_known(R) -> Known = true ; Known = false ),
    nth1(1, Joints, Q1),
    assertion(Q1 > 10),
    assertion(Q1 < 50).

robot_units_joints_(Units, Joints) :-
    excalibur(Robot),
    robot_units_joints(Robot, Units, Joints).

%   Ctrl-C in the REPL: the signal handler sends STOP and unwinds the
%   waiting call; robot_stop_settle/3 then finds where the arm really
%   stopped, and the next command plans from there.
test(stop_from_a_signal_handler_then_settle,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       [Same, Next] == [true, ok] ]) :-
    two_second_move(J),
    thread_self(Me),
    thread_create(( sleep(0.5),
                    thread_signal(Me, ( robot_stop(R), throw(interrupted) ))
                  ), Th, []),
    catch(robot_moveto(R, J, 0), interrupted, true),
    thread_join(Th, _),
    robot_stop_settle(R, Joints, 0),
    sim_truth(Sim, Truth),
    robot_units_joints_(Truth.joints, TJ),
    ( maplist([A, B]>>(abs(A - B) =< 0.1), Joints, TJ)
    -> Same = true ; Same = Joints-TJ ),
    robot_moveto(R, [0, 0, -90, 0, -90, 0], 0),
    robot_events(R, Es),
    ( Es == [] -> Next = ok ; Next = Es ).

test(stop_says_it_was_sent,
     [ setup(start([time_scale(0)], [status(100)], Sim, R)),
       cleanup(stop(Sim, R)), Sent == sent ]) :-
    robot_stop(R, Sent),
    sleep(0.1),
    robot_request(R, manip, _).

test(stop_when_idle_is_answered_and_skipped,
     [ setup(start([], [status(100)], Sim, R)), cleanup(stop(Sim, R)),
       [S, Es] == [state([1000, 0, -9000, 0, -9000, 0], 0), []] ]) :-
    robot_stop(R),
    sleep(0.1),
    robot_moveto(R, [10, 0, -90, 0, -90, 0], 0),
    robot_request(R, manip, S),
    robot_events(R, Es).

test(simulator_brakes_to_rest, [ Lines == ["STOP"] ]) :-
    start([], [], Sim, R),
    call_cleanup(
        ( thread_create(( sleep(0.4), robot_stop(R) ), Th, []),
          catch(robot_moveto(R, [60, 0, -90, 0, -90, 0], 0),
                error(tskmstr(robot_stopped(_, state([U1|_], _))), _),
                true),
          thread_join(Th, _),
          % 0.4 s at 30 deg/s, then braking 0.1 s over 1.5 degrees
          assertion(U1 > 1000),
          assertion(U1 < 2500),
          sim_log(Sim, Log),
          findall(L, ( member(host(L), Log), L \== "MANIP",
                       \+ sub_string(L, 0, _, _, "MOVETO") ), Lines),
          once(member(controller(Reply), Log)),
          assertion(sub_string(Reply, 0, _, _, "")),
          last(Log, controller(Last)),
          assertion(sub_string(Last, 0, 8, _, "STOPPED "))
        ),
        stop(Sim, R)).

:- end_tests(live_stop).

:- begin_tests(live_legacy).

%   A controller of the thesis: no STATUS, no STOP.  The link notes it
%   and everything is as before: the motion runs to its end, MANIP is
%   how the pose is known.
test(no_stream_is_a_note,
     [ setup(start([features([]), time_scale(0)], [status(100)], Sim, R)),
       cleanup(stop(Sim, R)),
       [Es, Fs] == [[note(no_stream)], []] ]) :-
    robot_events(R, Es),
    robot_features(R, Fs).

test(no_stop_runs_to_the_end_with_a_note,
     [ setup(start([features([])], [status(100)], Sim, R)),
       cleanup(stop(Sim, R)),
       [J1, Sent, Es] == [20.0, false, []] ]) :-
    robot_events(R, _),
    thread_create(( sleep(0.2), robot_stop(R) ), Th, []),
    robot_moveto(R, [20, 0, -90, 0, -90, 0], 0),
    thread_join(Th, _),
    robot_manip(R, [J1|_], _),
    hosts(Sim, Lines),
    ( memberchk("STOP", Lines) -> Sent = true ; Sent = false ),
    robot_events(R, Es).

test(no_stop_is_said_and_nothing_sent,
     [ setup(start([features([]), time_scale(0)], [status(100)], Sim, R)),
       cleanup(stop(Sim, R)), [Sent, Lines] == [no_stop, false] ]) :-
    robot_stop(R, Sent),
    hosts(Sim, Hs),
    ( memberchk("STOP", Hs) -> Lines = true ; Lines = false ).

test(stop_unknown_then_error_1_is_a_note,
     [ setup(start([features([])], [], Sim, R)), cleanup(stop(Sim, R)),
       [J1, Es] == [20.0, [note(no_stop)]] ]) :-
    thread_create(( sleep(0.2), robot_stop(R) ), Th, []),
    robot_moveto(R, [20, 0, -90, 0, -90, 0], 0),
    thread_join(Th, _),
    robot_stop_settle(R, [J1|_], _),
    robot_events(R, Es).

test(no_speed_is_a_note,
     [ setup(start([features([]), time_scale(0)], [], Sim, R)),
       cleanup(stop(Sim, R)),
       [P, Es, Lines] == [100, [note(no_speed)], ["MANIP", "STATUS 0",
                                                   "STATUS 0"]] ]) :-
    robot_speed(R, 50),
    robot_current_speed(R, P),
    robot_events(R, Es),
    hosts(Sim, Lines).

test(path_as_movetos_on_a_controller_of_the_thesis,
     [ setup(start([features([]), time_scale(0)], [], Sim, R)),
       cleanup(stop(Sim, R)),
       Moves == ["MOVETO 500 0 -9000 0 -9000 0 0",
                 "MOVETO 1000 0 -9000 0 -9000 0 0"] ]) :-
    robot_send_path(R, [[5, 0, -90, 0, -90, 0], [10, 0, -90, 0, -90, 0]],
                    0, []),
    hosts(Sim, Lines),
    include([L]>>sub_string(L, 0, _, _, "MOVETO"), Lines, Moves).

:- end_tests(live_legacy).

:- begin_tests(live_speed_and_paths).

test(speed_slows_the_simulator_and_the_deadline_follows,
     [ setup(start([time_scale(0.2)], [time_scale(0.2)], Sim, R)),
       cleanup(stop(Sim, R)),
       [Dl, Slow, Es] == [true, true, []] ]) :-
    robot_reply_deadline(R, moveto([3000, 0, -9000, 0, -9000, 0], 0), D100),
    robot_speed(R, 25),
    robot_reply_deadline(R, moveto([3000, 0, -9000, 0, -9000, 0], 0), D25),
    % 1 s of motion at 100 %, 4 s at 25 %, scaled by 0.2
    ( abs((D25 - D100) - 0.75) < 0.01 -> Dl = true ; Dl = D100-D25 ),
    get_time(T0),
    robot_moveto(R, [30, 0, -90, 0, -90, 0], 0),
    get_time(T1),
    ( T1 - T0 > 0.7 -> Slow = true ; Slow = T1 - T0 ),
    robot_events(R, Es).

test(speed_out_of_range, [ error(type_error(between(1, 100), 0), _) ]) :-
    start([time_scale(0)], [], Sim, R),
    call_cleanup(robot_speed(R, 0), stop(Sim, R)).

test(speed_is_sent_once,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       Lines == ["MANIP", "STATUS 0", "SPEED 40"] ]) :-
    robot_speed(R, 40),
    robot_speed(R, 40),
    hosts(Sim, Lines).

%   A 100 mm straight line planned, sent as one MOVEL: the bytes on the
%   wire, and the arm at the line's end.
test(straight_line_sent_as_movel,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       [Header, N, Last, Truth] == [true, true, true, true] ]) :-
    excalibur(Robot),
    J0 = [10, 20, -60, 0, -50, 0],
    robot_moveto(R, J0, 0),
    robot_fk_tool(Robot, J0, ht(No, O, A, v(X, Y, Z))),
    Y1 is Y + 100,
    cartesian_path(Robot, J0, ht(No, O, A, v(X, Y1, Z)), [], Ws),
    maplist([waypoint(_, Q, _), Q]>>true, Ws, Js),
    robot_send_path(R, Js, 0, []),
    sim_log(Sim, Log),
    length(Ws, K),
    format(string(H), "MOVEL ~d", [K]),
    ( memberchk(host(H), Log) -> Header = true ; Header = Log ),
    % the MOVEL line, then one waypoint line each, then OK
    once(append(_, [host(H)|After], Log)),
    length(Points, K),
    once(append(Points, [controller("OK")|_], After)),
    ( maplist([host(L)]>>waypoint_line(_, L), Points) -> N = true
    ; N = Points ),
    last(Js, JK),
    robot_joints_units(Robot, JK, UK),
    last(Points, host(LL)),
    ( waypoint_line(point(UK, 0), LL) -> Last = true ; Last = LL ),
    sim_truth(Sim, T),
    ( T.joints == UK -> Truth = true ; Truth = T.joints ).

test(movel_waypoint_off_limits_moves_nothing,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       error(tskmstr(out_of_joint_range(5, 130, _, _)), _) ]) :-
    robot_send_path(R, [[5, 0, -90, 0, -90, 0], [5, 0, -90, 0, 130, 0]],
                    0, [command(movel)]).

test(controller_refuses_a_bad_waypoint, Reply == error(3, "JOINT 5 LIMIT")) :-
    start([time_scale(0)], [], Sim, R0),
    robot_link_close(R0),
    sim_robot_spec(Sim, Spec),
    robot_link_open(Spec, none, R, []),
    call_cleanup(
        catch(robot_request(R, movel([point([0, 0, 0, 0, 0, 0], 0),
                                      point([0, 0, 0, 0, 13000, 0], 0)]),
                            _),
              error(tskmstr(robot_error(joint_limit(J))), _),
              ( controller_error(joint_limit(J), Code, Text),
                Reply = error(Code, Text) )),
        stop(Sim, R)).

:- end_tests(live_speed_and_paths).

:- begin_tests(live_checked_moves).

above_table(Z0, ht(_, _, _, v(_, _, Z)), V) :-
    (   Z >= Z0
    ->  V = ok
    ;   V = below_table(Z)
    ).

%   The arc from the first pose to the second dips 50 mm below the
%   table (tests/kinematics/test_path.pl): refused, and nothing is sent.
test(arc_below_the_table_sends_nothing,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       [Refused, Lines] == [true, ["MANIP", "MOVETO 0 -6400 -16000 0 9800 \c
                                   0 0"]] ]) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_table(Cell, Z0, _),
    robot_moveto(R, [0, -64, -160, 0, 98, 0], 0),
    catch(( robot_move_checked(R, [0, -97, -3, 0, -13, 0], 0,
                               [check(above_table(Z0))]),
            Refused = false ),
          error(tskmstr(path_refused(sweep, _, check(below_table(_)))), _),
          Refused = true),
    hosts(Sim, Lines).

test(arc_above_the_table_is_sent,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       Last == "MOVETO 3000 1000 -8000 0 -6000 0 0" ]) :-
    robot_move_checked(R, [30, 10, -80, 0, -60, 0], 0,
                       [check(above_table(0))]),
    hosts(Sim, Lines),
    last(Lines, Last).

:- end_tests(live_checked_moves).

:- begin_tests(live_alarms).

%   doc/protocols.md: after an ALARM the host checks with MANIP.  OPEN
%   70, ALARM 11 SERVO, then a MANIP before OPEN 80.
test(alarm_is_followed_by_manip,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       [Lines, Es] == [["MANIP", "OPEN 70", "MANIP", "OPEN 80"],
                       [alarm(11, "SERVO")]] ]) :-
    sim_fault(Sim, alarm),
    robot_gripper_open(R, 70),
    robot_gripper_open(R, 80),
    hosts(Sim, Lines),
    robot_events(R, Es).

test(alarm_and_the_arm_not_there_is_out_of_step,
     [ setup(start([time_scale(0)], [retries(0), quiet(0.05)], Sim, R)),
       cleanup(stop(Sim, R)),
       error(tskmstr(robot_out_of_step(open(70), _)), _) ]) :-
    % the OPEN is lost on its way, and an ALARM with an OK for another
    % command comes instead: the MANIP after the alarm finds the gripper
    % where it was
    sim_fault(Sim, lose_request),
    sim_fault(Sim, alarm_now),
    robot_link:live_set_(R, alarm, true),
    robot_link:alarm_check_(R, open(70), ok).

%   A motion whose reply never comes and whose resync fails: the pose is
%   unknown until a MANIP succeeds.
test(pose_unknown_after_a_lost_motion,
     [ setup(start([time_scale(0)], [retries(0), move_timeout(0.3),
                                     reply_timeout(0.3), quiet(0.05),
                                     resync_timeout(0.3)], Sim, R)),
       cleanup(stop(Sim, R)),
       [Lost, Known1, Known2] == [true, false, true] ]) :-
    sim_fault(Sim, drop_reply),
    sim_fault(Sim, lose_request),
    catch(( robot_moveto(R, [10, 0, -90, 0, -90, 0], 0), Lost = false ),
          error(tskmstr(_), _), Lost = true),
    ( robot_link_pose_known(R) -> Known1 = true ; Known1 = false ),
    robot_manip(R, _, _),
    ( robot_link_pose_known(R) -> Known2 = true ; Known2 = false ).

:- end_tests(live_alarms).

:- begin_tests(live_requests).

test(stop_as_a_request_when_idle,
     [ setup(start([time_scale(0)], [], Sim, R)), cleanup(stop(Sim, R)),
       Reply == stopped([0, 0, -9000, 0, -9000, 0], 0) ]) :-
    robot_request(R, stop, Reply).

:- end_tests(live_requests).

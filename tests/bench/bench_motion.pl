/*  make bench: motion below the planner (issue 18).  Each figure beside
    its target.

      - planning a 300 mm straight line at the default tolerance, IK
        included (target: at most 5 ms), and its waypoints;
      - the status stream's latency: the simulator sends an AT line ->
        the link's live state has it (target: median at most 20 ms);
      - robot_stop/1 called -> the simulator has read the STOP
        (target: at most 50 ms);
      - through the session on the simulated cell (live(true), as the
        launcher opens it): the stream's latency from the simulator's AT
        line to the world model (the executor has set its world to the
        sample and passes live_joints/3 on; target: median at most 20
        ms; before: the world model had the arm once, at the motion's
        end), Ctrl-C (a real SIGINT to this process) -> STOP read by
        the controller (target: at most 50 ms; beside: robot_stop/1
        alone), and `stop` typed on the session's input (a pipe) during
        a motion -> STOP read by the controller (before: the stop acted
        only after the motion, printed beside).

    The simulator's pty carries bytes at once (no wire_speed): the 9600
    baud line alone adds 36 to 52 ms to every AT line (doc/protocols.md)
    and 6 ms to a STOP, printed beside.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/kinematics_path').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/links/excalibur_protocol').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/tasks/executor').
:- use_module('../../prolog/world/world', [world_robot/2]).
:- use_module('../dialogues/pipe_session').
:- use_module(library(process), [process_kill/2]).

:- initialization(main, main).

:- dynamic got_/2.

main :-
    robot_load(tskmstr(robots/excalibur), Robot),
    line_bench(Robot),
    sim_start([cell(none)], Sim),
    sim_robot_spec(Sim, Spec),
    robot_link_open(Spec, Robot, R, [status(100), joint_hook(got)]),
    stream_bench(Robot, Sim, R),
    stop_bench(Sim, R),
    robot_link_close(R),
    sim_stop(Sim),
    % the same at 9600 baud: the simulator sends at wire speed
    sim_start([cell(none), wire_speed(true)], Slow),
    sim_robot_spec(Slow, SlowSpec),
    robot_link_open(SlowSpec, Robot, RS, [status(100), joint_hook(got)]),
    format("at 9600 baud (simulator wire_speed(true)):~n"),
    stream_bench(Robot, Slow, RS),
    robot_link_close(RS),
    sim_stop(Slow),
    session_bench.

% ----------------------------------------------------------------------
% Through the session: the world model, Ctrl-C, a typed stop.

session_bench :-
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [vision(none), time_scale(1), live(true)], Sv, S0, H),
    Cell = cell(Sv, S0, H),
    world_bench(Cell),
    interrupt_bench(Cell),
    typed_stop_bench(Cell),
    cell_close(H).

:- dynamic sample_/2.

% The port of the bench: the time each live_joints/3 event came, which
% is when the executor's world model had been set to it.
timed_port(live_joints(J, _, stream)) :-
    !,
    get_time(T),
    assertz(sample_(T, J)).
timed_port(_).

world_bench(Cell) :-
    Cell = cell(_, S0, handles(Sim, R, _, _)),
    bench_reset_(Cell),
    retractall(sample_(_, _)),
    executor_context(timed_port, devices(R, none, []), [], Ctx),
    once(primitive(Ctx, plan, move_joints([60, -90, 0, 0, 0, 0], keep),
                   S0, _, Step)),
    get_time(T0),
    once(primitive(Ctx, run, Step, S0, done(_))),
    get_time(T1),
    sim_log(Sim, Log),
    cell_state(S0, W0, _, _),
    world_robot(W0, Robot),
    latencies_(Robot, Log, sample_, _, N, Med, Max),
    Motion is T1 - T0,
    format("status stream, simulator AT line -> world model (through the \c
            executor): ~3f ms median, ~3f ms worst of ~d samples in a \c
            ~1f s motion (target <= 20 ms; before issue 18's live world: \c
            one update, at the motion's end)~n", [Med, Max, N, Motion]).

% sim_reset/1 ends the stream the link asked for: ask again; the arm
% back at the simulator's first pose.
bench_reset_(cell(_, _, handles(Sim, R, _, _))) :-
    sim_reset(Sim),
    robot_request(R, status(100), _).

interrupt_(_) :-
    executor_interrupt.

interrupt_bench(Cell) :-
    Cell = cell(Sv, S0, handles(Sim, _, _, _)),
    on_signal(int, Old, interrupt_),
    current_prolog_flag(pid, Pid),
    findall(Ms, ( between(1, 5, _),
                  bench_reset_(Cell),
                  thread_create(( sleep(0.5),
                                  get_time(T0),
                                  process_kill(Pid, int),
                                  thread_exit(T0) ), Th, []),
                  open_null_stream(Null),
                  open_string("", In),
                  dialogue_open([in(In), out(Null), mode(batch)], D),
                  session_new(D, Sv, [state(S0)], Se),
                  session_line("move the robot to joints(-90,-90,0,0,0,0).",
                               Se, _, _),
                  thread_join(Th, exited(T0)),
                  sim_truth(Sim, Truth),
                  Ms is (Truth.last_stop - T0) * 1000 ),
            Mss),
    on_signal(int, _, Old),
    median(Mss, Med),
    max_list(Mss, Max),
    format("Ctrl-C (SIGINT) during a motion -> STOP read by the controller: \c
            ~3f ms median, ~3f ms worst of 5 (target <= 50 ms; robot_stop/1 \c
            alone: above)~n", [Med, Max]).

typed_stop_bench(Cell) :-
    Cell = cell(_, _, handles(Sim, _, _, _)),
    findall(Ms-Left,
            ( between(1, 5, _),
              bench_reset_(Cell),
              Move = "move the robot to joints(-90,-90,0,0,0,0).",
              pipe_session(Cell, [ line(Move), sleep(0.5), mark(stop),
                                   line("stop"), sleep(0.3) ], _, _, Marks),
              memberchk(stop-T0, Marks),
              sim_truth(Sim, Truth),
              Ms is (Truth.last_stop - T0) * 1000,
              Left is 3.0 - 0.5 ),              % 90 degrees at 30 deg/s
            Pairs),
    pairs_keys_values(Pairs, Mss, [Left|_]),
    median(Mss, Med),
    max_list(Mss, Max),
    format("`stop` typed during a motion (a pipe) -> STOP read by the \c
            controller: ~3f ms median, ~3f ms worst of 5 (target <= 50 ms; \c
            before: the stop acted after the motion, here ~1f s later)~n",
           [Med, Max, Left]).

line_bench(Robot) :-
    J0 = [10, 20, -60, 0, -50, 0],
    robot_fk_tool(Robot, J0, ht(N, O, A, v(X, Y, Z))),
    Y1 is Y + 300,
    G1 = ht(N, O, A, v(X, Y1, Z)),
    cartesian_path(Robot, J0, G1, [], Ws),
    length(Ws, K),
    findall(Ms, ( between(1, 50, _),
                  get_time(T0),
                  cartesian_path(Robot, J0, G1, [], _),
                  get_time(T1),
                  Ms is (T1 - T0) * 1000 ),
            Mss),
    median(Mss, Med),
    max_list(Mss, Max),
    format("300 mm straight line, default tolerance (0.5 mm, 0.5 deg): \c
            ~3f ms median, ~3f ms worst of 50 (target <= 5 ms), \c
            ~d waypoints a line~n", [Med, Max, K]).

got(Joints, _G, stream) :-
    !,
    get_time(T),
    assertz(got_(T, Joints)).
got(_, _, _).

stream_bench(Robot, Sim, R) :-
    retractall(got_(_, _)),
    sim_control(Sim, clear_log, ok),
    robot_moveto(R, [60, 0, -90, 0, -90, 0], 0),
    sim_log(Sim, Log),
    latencies_(Robot, Log, got_, _, N, Med, Max),
    format("status stream, simulator AT line -> link state: ~3f ms median, \c
            ~3f ms worst of ~d lines in a 2 s motion (target <= 20 ms; \c
            the 9600 baud wire adds 36-52 ms a line)~n", [Med, Max, N]),
    aggregate_all(count, got_(_, _), Got),
    format("  link state updates during the motion: ~d (target >= 10)~n",
           [Got]).

stop_bench(Sim, R) :-
    findall(Ms, ( between(1, 5, _),
                  robot_moveto(R, [0, 0, -90, 0, -90, 0], 0),
                  thread_create(( sleep(0.3),
                                  get_time(T0),
                                  robot_stop(R),
                                  thread_exit(T0) ), Th, []),
                  catch(robot_moveto(R, [40, 0, -90, 0, -90, 0], 0),
                        error(tskmstr(robot_stopped(_, _)), _), true),
                  thread_join(Th, exited(T0)),
                  sim_truth(Sim, Truth),
                  Ms is (Truth.last_stop - T0) * 1000 ),
            Mss),
    median(Mss, Med),
    max_list(Mss, Max),
    format("robot_stop/1 called -> STOP read by the controller: ~3f ms \c
            median, ~3f ms worst of 5 (target <= 50 ms; the 9600 baud \c
            wire adds 6 ms)~n", [Med, Max]).

% latencies_(+Robot, +Log, +Got, -Ms, -N, -Median, -Max): for each AT
% line of the simulator's Log, the ms from its sending to the time
% call(Got, Time, Joints) gives for its joints.
latencies_(Robot, Log, Got, Ls, N, Med, Max) :-
    findall(L, ( member(status(Line, Ts), Log),
                 reply_line(Reply, Line),
                 Reply = at(Units, _),
                 robot_units_joints(Robot, Units, Joints),
                 call(Got, T, Joints),
                 L is (T - Ts) * 1000 ), Ls),
    length(Ls, N),
    median(Ls, Med),
    max_list(Ls, Max).

median(Xs, M) :-
    msort(Xs, S),
    length(S, N),
    (   N =:= 0
    ->  M = 0
    ;   I is N // 2,
        nth0(I, S, M)
    ).

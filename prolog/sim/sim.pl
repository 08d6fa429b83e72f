/*  The simulated Excalibur cell, as a process of its own.

        swipl prolog/sim/sim.pl -- '[time_scale(0.1), tcp(0)]'

    serves the controller protocol (doc/protocols.md) on a new pty (and
    optionally on TCP), keeps the scene of the cell file, renders the
    cameras' frames, and answers a control side channel (TCP on
    loopback, one Prolog term per request) with its true state and
    fault injection.  When ready it prints one term on standard output

        sim_ready([robot_pty(Path), robot_tcp(Port), control(Port),
                   frames(Dir)]).

    and it ends when its standard input closes (its parent went away),
    on the control request `stop`, or on the `exit` fault.  Start and
    stop it from Prolog with sim_cell.pl (sim_start/2, sim_stop/1).

    All the cell's state is one value threaded through cell_loop/2: the
    threads that read the pty, TCP and control connections only pass
    messages to the loop.
*/
:- module(sim, []).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(socket)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module('../world/cell').
:- use_module('../links/link').
:- use_module('../links/excalibur_protocol').
:- use_module(sim_controller).
:- use_module(sim_config).
:- use_module(sim_scene).

:- initialization(main, main).

main(Argv) :-
    on_signal(hup, _, ignore),
    on_signal(pipe, _, ignore),
    argv_config_(Argv, Options),
    catch(run_(Options), E,
          ( print_message(error, E),
            failure_term_(E, F),
            format("~q.~n", [sim_failed(F)]),
            halt(2)
          )).

%   What sim_start/2 rethrows: the error without its context, which
%   may hold streams that cannot be read back.
failure_term_(E, F) :-
    (   E = error(Formal, _),
        ground(Formal)
    ->  F = error(Formal, _)
    ;   F = E
    ).

argv_config_([], []) :-
    !.
argv_config_([Text], Options) :-
    catch(term_string(Options, Text), _, fail),
    is_list(Options),
    !.
argv_config_(Argv, _) :-
    format(user_error, "usage: swipl prolog/sim/sim.pl -- '[Option, ...]'~n\c
                        (see prolog/sim/sim_cell.pl); got ~q~n", [Argv]),
    halt(2).

run_(Options) :-
    sim_config(Options, Config),
    controller_new(Config.controller, Controller),
    sim_scene_new(Config, Scene),
    message_queue_create(Queue),
    link_create_pty(Pty, PtyPath, [baud(Config.baud)]),
    thread_create(robot_reader_(Pty, Queue), _, [detached(true)]),
    tcp_robot_server_(Config, Queue, TcpInfo),
    control_server_(Queue, ControlPort),
    thread_create(stdin_watch_(Queue), _, [detached(true)]),
    frames_info_(Config, FramesInfo),
    (   Config.frames == none
    ->  true
    ;   make_directory_path(Config.frames)
    ),
    sim_render_frames(Scene, Config),
    station_start_(Config, StationInfo),
    append([[robot_pty(PtyPath)], TcpInfo, [control(ControlPort)],
            FramesInfo, StationInfo], Info),
    State0 = sim{ controller: Controller,
                  scene: Scene,
                  config: Config,
                  faults: Config.faults,
                  client: Pty,
                  requests: 0,
                  executed: 0,
                  log: [],
                  motion: none,
                  pending: [],
                  collecting: none,
                  last_stop: 0,
                  initial: start(Controller, Scene)
                },
    format("~q.~n", [sim_ready(Info)]),
    flush_output,
    cell_loop(Queue, State0).

frames_info_(Config, Info) :-
    (   Config.frames == none
    ->  Info = []
    ;   Info = [frames(Config.frames)]
    ).

%   ----------------------------------------------------------------
%   The loop that owns the state

cell_loop(Queue, State0) :-
    (   State0.motion == none,
        State0.collecting == none,
        State0.pending = [Msg|Pending]
    ->  % a request that came in while the arm moved, in turn
        dispatch_(Msg, State0.put(pending, Pending), State),
        cell_loop(Queue, State)
    ;   State0.motion == none
    ->  thread_get_message(Queue, Msg),
        dispatch_(Msg, State0, State),
        cell_loop(Queue, State)
    ;   motion_wait_(State0, Wait),
        (   thread_get_message(Queue, Msg, [timeout(Wait)])
        ->  moving_message_(Msg, State0, State)
        ;   catch(motion_tick_(State0, State), E,
                  ( print_message(error, E),
                    State = State0.put(motion, none)
                  ))
        ),
        cell_loop(Queue, State)
    ).

dispatch_(Msg, State0, State) :-
    (   Msg == stop
    ->  halt(0)
    ;   Msg = control(stop, Reply)
    ->  thread_send_message(Reply, answer(ok)),
        sleep(0.1),
        halt(0)
    ;   catch(handle_(Msg, State0, State), E,
              ( print_message(error, E),
                State = State0
              ))
    ).

%   While the arm moves the controller reads only STOP (when it knows
%   it): every other request waits in the line, answered in turn when
%   the motion has ended.  The control side channel is answered at once.
moving_message_(Msg, State0, State) :-
    (   Msg = robot_line(Line, Link),
        controller_feature(State0.controller, stop),
        catch(request_line(Request, Line), _, fail),
        Request == stop
    ->  N is State0.requests + 1,
        get_time(Now),
        State1 = State0.put(_{requests: N, client: Link, last_stop: Now}),
        log_(State1, host(Line), State2),
        catch(motion_brake_(State2, State), E,
              ( print_message(error, E),
                State = State2
              ))
    ;   Msg = robot_line(_, _)
    ->  append(State0.pending, [Msg], Pending),
        State = State0.put(pending, Pending)
    ;   dispatch_(Msg, State0, State)
    ).

handle_(robot_line(Line, Link), State0, State) :-
    robot_request_(Line, Link, State0, State).
handle_(robot_client(Link), State0, State0.put(client, Link)).
handle_(control(Request, Reply), State0, State) :-
    (   catch(control_(Request, Answer0, State0, State1), E, true)
    ->  (   var(E)
        ->  Answer = Answer0,
            State = State1
        ;   Answer = failed(E),
            State = State0
        )
    ;   Answer = failed(error(domain_error(sim_control_request, Request),
                              _)),
        State = State0
    ),
    thread_send_message(Reply, answer(Answer)).

%   One request from the host.  Faults on requests act first; then
%   the controller answers.  A motion is played in time by the loop
%   (motion_tick_/2: the AT stream, the end), then the scene follows,
%   and the reply goes out through the faults on replies.  The
%   waypoint lines of a MOVEL are collected first.
robot_request_(Line, Link, State0, State) :-
    N is State0.requests + 1,
    State1 = State0.put(_{requests: N, client: Link}),
    log_(State1, host(Line), State2a),
    refusal_count_down_(State2a, State2),
    (   take_fault_(lose_request, State2, State3)
    ->  State = State3
    ;   take_fault_(exit, State2, _)
    ->  halt(3)
    ;   State2.collecting = movel(K, Lines0)
    ->  append(Lines0, [Line], Lines),
        (   length(Lines, K)
        ->  State3 = State2.put(collecting, none),
            controller_path(State3.controller, Lines, Reply, Segs, C),
            (   Reply == ok
            ->  motion_start_(Segs, C, Link, State3, State)
            ;   send_reply_(Reply, Link, State3, State)
            )
        ;   State = State2.put(collecting, movel(K, Lines))
        )
    ;   take_fault_(refuse, State2, State3)
    ->  send_reply_(error(3, "JOINT 1 LIMIT"), Link, State3, State)
    ;   take_fault_(corrupt_request, State2, State3)
    ->  corrupt_(Line, Bad),
        controller_request(State3.controller, Bad, Reply, _, _),
        send_reply_(Reply, Link, State3, State)
    ;   controller_request(State2.controller, Line, Reply, _, C),
        (   Reply = stopped(_, _)
        ->  get_time(Now),
            send_reply_(Reply, Link, State2.put(last_stop, Now), State)
        ;   Reply = collect(K)
        ->  State = State2.put(collecting, movel(K, []))
        ;   Reply == ok,
            request_line(Request, Line),
            motion_request_(Request)
        ->  controller_segments(State2.controller, C, Segs),
            motion_start_(Segs, C, Link, State2, State)
        ;   send_reply_(Reply, Link, State2.put(controller, C), State)
        )
    ).

%   ----------------------------------------------------------------
%   A motion in time

motion_request_(moveto(_, _)).
motion_request_(open(_)).
motion_request_(close(_)).

%   The motion takes the segments' time scaled by time_scale; with 0 (or
%   a motion of no length) it is over at once.
motion_start_(Segs, C, Link, State0, State) :-
    foldl([Sg, T0, T]>>(segment_duration(Sg, D), T is T0 + D), Segs, 0,
          Model),
    Real is Model * State0.config.time_scale,
    (   Real =< 0
    ->  controller_state(C, Units, G),
        motion_end_(Units, G, C, ok, Link, State0, State)
    ;   get_time(Now),
        controller_status(C, Ms),
        Next is Now + Ms / 1000,
        State = State0.put(motion, motion{ segs: Segs, start: Now,
                                           final: C, link: Link,
                                           reply: ok, next_status: Next })
    ).

%   The arm's state at the end: the scene follows, the reply goes out.
motion_end_(Units, G, C, Reply, Link, State0, State) :-
    sim_scene_move(State0.scene, State0.config, Units, G, Scene),
    (   Scene == State0.scene
    ->  true
    ;   sim_render_frames(Scene, State0.config)
    ),
    N is State0.executed + 1,
    State1 = State0.put(_{controller: C, scene: Scene, executed: N,
                          motion: none}),
    (   Reply == ok
    ->  Out = ok
    ;   Out = stopped(Units, G)
    ),
    send_reply_(Out, Link, State1, State).

%   Where the motion has the arm now: Units and G (numbers), Seg the
%   segment it is on and T the seconds into it (model time), Done when
%   it is over.
motion_now_(M, Scale, Now, Units, G, Seg, T, Done) :-
    Model is (Now - M.start) / Scale,
    segs_at_(M.segs, Model, Units, G, Seg, T, Done).

segs_at_([Seg|Segs], T0, Units, G, S, T, Done) :-
    segment_duration(Seg, D),
    (   ( T0 < D ; Segs == [] )
    ->  S = Seg,
        T = T0,
        segment_at(Seg, T0, Units, G),
        (   T0 >= D
        ->  Done = true
        ;   Done = false
        )
    ;   T1 is T0 - D,
        segs_at_(Segs, T1, Units, G, S, T, Done)
    ).

%   Seconds until the next thing the motion does: an AT line or its end.
motion_wait_(State, Wait) :-
    M = State.motion,
    get_time(Now),
    foldl([Sg, T0, T]>>(segment_duration(Sg, D), T is T0 + D), M.segs, 0,
          Model),
    End is M.start + Model * State.config.time_scale,
    controller_status(M.final, Ms),
    (   Ms > 0
    ->  Next is min(End, M.next_status)
    ;   Next = End
    ),
    Wait is max(0, Next - Now).

motion_tick_(State0, State) :-
    M = State0.motion,
    get_time(Now),
    motion_now_(M, State0.config.time_scale, Now, Units0, G0, _, _, Done),
    (   Done == true
    ->  (   M.reply == ok
        ->  C = M.final,
            controller_state(C, Units, G)
        ;   round_units_(Units0, G0, Units, G),
            controller_set_state(M.final, Units, G, C)
        ),
        motion_end_(Units, G, C, M.reply, M.link, State0, State)
    ;   Now >= M.next_status
    ->  round_units_(Units0, G0, Units, G),
        reply_line(at(Units, G), Line),
        send_codes_(M.link, State0, Line),
        log_(State0, status(Line, Now), State1),
        controller_status(M.final, Ms),
        Next is max(M.next_status + Ms / 1000, Now),
        State = State1.put(motion, M.put(next_status, Next))
    ;   State = State0
    ).

round_units_(Units0, G0, Units, G) :-
    maplist([X, U]>>(U is round(X)), Units0, Units),
    G is round(G0).

%   STOP: the arm brakes on the segment it is on and the motion's reply
%   becomes STOPPED.
motion_brake_(State0, State) :-
    M = State0.motion,
    get_time(Now),
    motion_now_(M, State0.config.time_scale, Now, _, _, Seg, T, _),
    controller_stop_decel(M.final, Decel),
    segment_brake(Seg, T, Decel, Brake, _),
    State = State0.put(motion, M.put(_{segs: [Brake], start: Now,
                                       reply: stopped})).

send_reply_(Reply, Link, State0, State) :-
    (   take_fault_(alarm, State0, State1)
    ->  reply_line(alarm(11, "SERVO"), Alarm),
        send_codes_(Link, State1, Alarm)
    ;   State1 = State0
    ),
    (   take_fault_(stall(S), State1, State2)
    ->  sleep(S)
    ;   State2 = State1
    ),
    reply_line(Reply, Line),
    (   take_fault_(drop_reply, State2, State3)
    ->  log_(State3, dropped(Line), State)
    ;   take_fault_(corrupt_reply, State2, State3)
    ->  corrupt_(Line, Bad),
        send_codes_(Link, State3, Bad),
        log_(State3, controller(Bad), State)
    ;   take_fault_(noise_reply, State2, State3)
    ->  string_codes(Line, Cs),
        append([0, 4, 19], Cs, Noisy),
        send_codes_(Link, State3, Noisy),
        log_(State3, controller(Line), State)
    ;   take_fault_(partial_reply, State2, State3)
    ->  sub_string(Line, 0, 1, _, Part),
        send_raw_(Link, State3, Part),
        log_(State3, controller(Part), State)
    ;   send_codes_(Link, State2, Line),
        log_(State2, controller(Line), State)
    ).

%   A corrupted reply keeps its length but is no reply any more.
corrupt_(Line, Bad) :-
    string_codes(Line, Cs),
    maplist([C, D]>>(D is 0'# + (C mod 3)), Cs, Ds),
    string_codes(Bad, Ds).

send_codes_(Link, State, Text) :-
    format(string(Wire), "~s\r\n", [Text]),
    send_raw_(Link, State, Wire).

send_raw_(Link, State, Text) :-
    text_to_string(Text, S),
    string_codes(S, Codes),
    catch(send_bytes_(Link, State.config.wire_delay, Codes), E,
          print_message(warning, E)).

%   At wire speed, one character at a time, each after its 10 bits.
send_bytes_(Link, Delay, Codes) :-
    (   Delay > 0
    ->  forall(member(C, Codes),
               ( sleep(Delay), link_send_bytes(Link, [C]) ))
    ;   link_send_bytes(Link, Codes)
    ).

% refuse_after(K): K more requests are served, then one is refused.
refusal_count_down_(State0, State) :-
    (   selectchk(refuse_after(K), State0.faults, Faults),
        K > 0
    ->  K1 is K - 1,
        State = State0.put(faults, [refuse_after(K1)|Faults])
    ;   selectchk(refuse_after(0), State0.faults, Faults)
    ->  State = State0.put(faults, [refuse|Faults])
    ;   State = State0
    ).

take_fault_(F, State0, State) :-
    selectchk(F, State0.faults, Faults),
    State = State0.put(faults, Faults).

log_(State0, Entry, State) :-
    (   State0.config.keep_log == true
    ->  State = State0.put(log, [Entry|State0.log])
    ;   State = State0
    ).

%   ----------------------------------------------------------------
%   The vision station, a child of this process: `visys station` on a
%   pty of its own, reading the frames this process renders.  It is
%   killed when this process ends, so it never outlives the cell.

station_start_(Config, Info) :-
    (   Config.station == false
    ->  Info = []
    ;   Config.frames == none
    ->  domain_error(station_needs_frames, Config.station)
    ;   absolute_file_name(tskmstr_root(vision/visys), Visys,
                           [file_type(prolog), access(read)]),
        cell_source(Config.cell, CellFile),
        format(atom(Source), '--source=dir:~w', [Config.frames]),
        format(atom(Lib), '--library=~w', [Config.station_library]),
        format(atom(CellOpt), '--cell=~w', [CellFile]),
        process_create(path(swipl),
                       [Visys, station, '--pty', Source, Lib, CellOpt],
                       [stdout(pipe(Out)), process(Pid)]),
        at_halt(catch(( process_kill(Pid), process_wait(Pid, _) ), _, true)),
        station_pty_(Out, Path),
        % whatever else it prints goes to our standard error, so that
        % a write of the station never meets a closed pipe
        thread_create(copy_lines_(Out, user_error), _, [detached(true)]),
        Info = [vision_pty(Path), vision_pid(Pid)]
    ).

copy_lines_(In, Out) :-
    catch(copy_stream_data(In, Out), _, true),
    close(In, [force(true)]).

station_pty_(Out, Path) :-
    wait_for_input([Out], Ready, 30),
    (   Ready \== [],
        read_line_to_string(Out, Line),
        split_string(Line, " ", "", ["pty", P])
    ->  atom_string(Path, P)
    ;   throw(error(tskmstr(station_failed), _))
    ).

%   ----------------------------------------------------------------
%   The control side channel

control_(truth, Truth, State, State) :-
    (   State.motion == none
    ->  controller_state(State.controller, Units, G),
        Moving = false
    ;   get_time(Now),
        motion_now_(State.motion, State.config.time_scale, Now, U0, G0,
                    _, _, _),
        round_units_(U0, G0, Units, G),
        Moving = true
    ),
    sim_scene_truth(State.scene, Parts, Held),
    Truth = truth{ joints: Units, gripper: G, held: Held, parts: Parts,
                   requests: State.requests, executed: State.executed,
                   moving: Moving, last_stop: State.last_stop }.
control_(fault(F), ok, State0, State) :-
    (   F == alarm_now
    ->  reply_line(alarm(11, "SERVO"), Line),
        send_codes_(State0.client, State0, Line),
        State = State0
    ;   F == disconnect
    ->  link_spec(State0.client, Spec),
        (   Spec == tcp_client
        ->  catch(link_close(State0.client), _, true)
        ;   domain_error(tcp_client, Spec)
        ),
        State = State0
    ;   State = State0.put(faults, [F|State0.faults])
    ).
control_(log, Log, State, State) :-
    reverse(State.log, Log).
control_(clear_log, ok, State, State.put(log, [])).
control_(frames, ok, State, State) :-
    sim_render_frames(State.scene, State.config).
control_(reset, ok, State0, State) :-
    State0.initial = start(Controller, Scene),
    State = State0.put(_{controller: Controller, scene: Scene,
                         faults: [], requests: 0, executed: 0, log: [],
                         motion: none, pending: [], collecting: none}),
    sim_render_frames(Scene, State.config).

%   ----------------------------------------------------------------
%   Reader threads: they only forward

robot_reader_(Link, Queue) :-
    catch(link_read_line(Link, Line, [timeout(infinite)]), E, true),
    (   var(E)
    ->  thread_send_message(Queue, robot_line(Line, Link)),
        robot_reader_(Link, Queue)
    ;   true
    ).

tcp_robot_server_(Config, Queue, Info) :-
    (   Config.tcp == none
    ->  Info = []
    ;   tcp_socket(S),
        tcp_setopt(S, reuseaddr),
        (   Config.tcp =:= 0
        ->  true                            % any free port
        ;   Port = Config.tcp
        ),
        tcp_bind(S, localhost:Port),
        tcp_listen(S, 1),
        thread_create(tcp_accept_loop_(S, Queue), _, [detached(true)]),
        Info = [robot_tcp(Port)]
    ).

tcp_accept_loop_(S, Queue) :-
    tcp_accept(S, Client, _),
    tcp_open_socket(Client, Pair),
    stream_pair(Pair, In, Out),
    link_from_streams(tcp_client, In, Out, Link, []),
    thread_send_message(Queue, robot_client(Link)),
    robot_reader_(Link, Queue),
    catch(link_close(Link), _, true),
    tcp_accept_loop_(S, Queue).

control_server_(Queue, Port) :-
    tcp_socket(S),
    tcp_setopt(S, reuseaddr),
    tcp_bind(S, localhost:Port),
    tcp_listen(S, 5),
    thread_create(control_accept_loop_(S, Queue), _, [detached(true)]).

control_accept_loop_(S, Queue) :-
    tcp_accept(S, Client, _),
    tcp_open_socket(Client, Pair),
    thread_create(control_session_(Pair, Queue), _, [detached(true)]),
    control_accept_loop_(S, Queue).

control_session_(Pair, Queue) :-
    stream_pair(Pair, In, Out),
    catch(control_requests_(In, Out, Queue), _, true),
    catch(close(Pair), _, close(Pair, [force(true)])).

control_requests_(In, Out, Queue) :-
    read_term(In, Request, []),
    (   Request == end_of_file
    ->  true
    ;   message_queue_create(Reply),
        thread_send_message(Queue, control(Request, Reply)),
        thread_get_message(Reply, answer(Answer)),
        message_queue_destroy(Reply),
        format(Out, "~q.~n", [Answer]),
        flush_output(Out),
        control_requests_(In, Out, Queue)
    ).

%   The parent holds our standard input: when it closes, we end.
stdin_watch_(Queue) :-
    set_stream(user_input, encoding(octet)),
    catch(read_pending_input_until_eof_, _, true),
    thread_send_message(Queue, stop).

read_pending_input_until_eof_ :-
    get_byte(user_input, B),
    (   B == -1
    ->  true
    ;   read_pending_input_until_eof_
    ).

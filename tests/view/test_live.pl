/*  The cell view as a subscriber of the event port: the state events
    of the primitives' port (prolog/view/state_events.pl), the arm
    following the controller's joint stream (live_joints/3), and the
    page's Stop button, against the simulated cell through real bytes.
*/
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/tasks/port').
:- use_module('../../prolog/tasks/executor', [cell_state/4]).
:- use_module('../../prolog/view/state_events').
:- use_module('../../prolog/view/view_server').
:- use_module('../../prolog/view/view_svg').
:- use_module(view_cell).
:- use_module(library(plunit)).
:- use_module(library(http/http_open)).
:- use_module(library(http/websocket)).
:- use_module(library(http/json)).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module(library(apply)).

% A port that puts each event on a queue (a subscriber in a test).
queue_port_(Q, Event) :-
    thread_send_message(Q, Event).

queue_events_(Q, Es) :-
    (   thread_get_message(Q, E, [timeout(0)])
    ->  Es = [E|Rest],
        queue_events_(Q, Rest)
    ;   Es = []
    ).

disk_line_("move the gripper to the grasp_point on the disk.").

:- begin_tests(view_state_events).

% The session's port answers a question; the subscriber gets the
% question answered, and its own binding cannot change the answer.
test(the_session_port_answers_first, [A-Es == yes-[question(yn("go?"),
                                                              yes)]]) :-
    port_collector([yes], P0),
    message_queue_create(Q),
    state_port(P0, [test_view_live:queue_port_(Q)], P),
    port_ask_yn(P, "go?", A),
    queue_events_(Q, Es),
    message_queue_destroy(Q).

test(subscribers_must_be_a_list, [error(type_error(list, x))]) :-
    state_port(none, x, _).

% A motion to the disk: the world at the start, the disk inserted by
% vision before anything is planned, the planned pose before the line
% is sent, then the world at that pose; undo plans the way back first.
test(a_motion_and_its_undo_on_the_port) :-
    message_queue_create(Q),
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [time_scale(0), subscribers([test_view_live:queue_port_(Q)])],
              Sv, S0, H),
    call_cleanup(
        ( session_new(D, Sv, [state(S0)], Se0),
          % the approach to the grasp point ends in a straight line (the
          % demo cell's motion defaults, a phases device): the planned
          % pose is where its last phase ends
          session_line("move the gripper to the grasp_point on the disk.",
                       Se0, Se1, _),
          queue_events_(Q, Es1),
          once(session_line("undo", Se1, _, _)),
          queue_events_(Q, Es2)
        ),
        ( cell_close(H), message_queue_destroy(Q) )),
    cell_state(S0, W0, _, _),
    Es1 = [world(W0, _)|_],
    nth1(IIns, Es1, world(WI, _)), world_parts(WI, PI),
    memberchk(disk-_, PI), !,
    nth1(IPlan, Es1, planned([pose(J, _)])), !,
    nth1(ISent, Es1, link_event(_, sent(moveto(_, _), _))), !,
    nth1(IDone, Es1, world(W1, _)), IDone > ISent, !,
    assertion(IIns < IPlan),
    assertion(IPlan < ISent),
    world_joints(W1, J1),
    assertion(maplist([A, B]>>(abs(A - B) < 1.0e-6), J1, J)),
    world_joints(W0, J0),
    nth1(UPlan, Es2, planned(Back)), !,
    assertion(memberchk(pose(J0, _), Back)),
    nth1(USent, Es2, link_event(_, sent(moveto(_, _), _))), !,
    assertion(UPlan < USent),
    last(Es2, world(W2, _)),
    world_joints(W2, J2),
    assertion(J2 == J0).

% A straight line (a MOVEL, the executor's path device) is planned as
% the pose of its last waypoint, before its first byte is sent.
test(a_straight_line_is_planned_as_its_end) :-
    message_queue_create(Q),
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [time_scale(0), subscribers([test_view_live:queue_port_(Q)])],
              Sv, S0, H),
    call_cleanup(
        ( session_new(D, Sv, [state(S0)], Se0),
          session_line("move the gripper straight onto the head of bolt1.",
                       Se0, _, _),
          queue_events_(Q, Es)
        ),
        ( cell_close(H), message_queue_destroy(Q) )),
    nth1(IPlan, Es, planned([pose(J, _)])), !,
    nth1(ISent, Es, link_event(_, sent(movel(_), _))), !,
    assertion(IPlan < ISent),
    last(Es, world(W1, _)),
    world_joints(W1, J1),
    assertion(maplist([A, B]>>(abs(A - B) < 1.0e-6), J1, J)).

% No subscribers, no view: the primitives are the composition root's
% own, and no state event is made.
test(no_subscribers_no_state_events) :-
    open_null_stream(Null),
    open_string("", In),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    cell_open(D, [time_scale(0)], Sv, S0, H),
    call_cleanup(( Sv = services(All),
                   memberchk(observe(O), All),
                   memberchk(primitives(P), All),
                   session_new(D, Sv, [state(S0)], _) ),
                 cell_close(H)),
    assertion(O == none),
    assertion(P = composition_root:primitive_(_)).

:- end_tests(view_state_events).

% ----------------------------------------------------------------------
% The arm in motion



drain_(Q, Ms) :-
    (   thread_get_message(Q, M, [timeout(0.5)])
    ->  Ms = [M|Rest],
        drain_(Q, Rest)
    ;   Ms = []
    ).

live_arms_(Ms, Arms) :-
    include([msg(_, M)]>>( get_dict(kind, M, "arm"),
                           get_dict(live, M, true) ), Ms, Arms).

demo_area_(Area) :-
    cell_load(tskmstr(cells/demo), C),
    cell_table(C, _, Area).

:- dynamic live_sub_/1, live_seen_/1.

% The robot link's joint hook, as the live branch's live_joints/3 port
% event: each sample of the STATUS stream to the view's port.
stream_hook_(Joints, G, Source) :-
    (   live_sub_(Sub)
    ->  call(Sub, live_joints(Joints, G, Source))
    ;   true
    ),
    (   Source == stream
    ->  assertz(live_seen_(Joints))
    ;   true
    ).

live_cell_(Scale, Out, L) :-
    retractall(live_sub_(_)),
    retractall(live_seen_(_)),
    view_cell_open([ time_scale(Scale),
                     robot_link([status(100),
                                 joint_hook(test_view_live:stream_hook_)])
                   ], Out, L),
    L = live(V, _, _, _, _),
    view_subscriber(V, Sub),
    assertz(live_sub_(Sub)).

live_cell_close_(L) :-
    retractall(live_sub_(_)),
    retractall(live_seen_(_)),
    view_cell_close(L).

:- begin_tests(view_live_joints).

% 30 samples 10 ms apart through the view's port: the client gets the
% arm at most every 50 ms (about 7 in 300 ms, not 30), the last one the
% last sample's, drawn as view_arm_update/3 draws those joints.
test(live_joints_events_redraw_the_arm_throttled) :-
    view_cell_open(L),
    L = live(V, _, S0, _, _),
    call_cleanup(
        ( view_ws_client(V, Q, WS, Th),
          call_cleanup(
              ( view_subscriber(V, Sub),
                view_snapshot(V, _),
                cell_state(S0, W0, _, _),
                world_joints(W0, [A0|Rest]),
                numlist(1, 30, Ks),
                forall(member(K, Ks),
                       ( A is A0 + K, call(Sub, live_joints([A|Rest], 0,
                                                            stream)),
                         sleep(0.01) )),
                drain_(Q, Ms)
              ),
              view_ws_close(WS, Q, Th))
        ),
        view_cell_close(L)),
    live_arms_(Ms, Arms),
    length(Arms, N),
    assertion(between(3, 9, N)),
    last(Arms, msg(_, Last)),
    A30 is A0 + 30,
    demo_area_(Area),
    view_arm_update(W0, [table(Area), joints([A30|Rest])], arm(Data, _, _)),
    assertion(get_dict(data, Last, Data)).

% A sample before the view has a world model draws nothing.
test(live_joints_before_any_world_draws_nothing, [N == 0]) :-
    view_start([], V),
    call_cleanup(
        ( view_ws_client(V, Q, WS, Th),
          call_cleanup(
              ( view_subscriber(V, Sub),
                call(Sub, live_joints([0, 0, -90, 0, -90, 0], 0, stream)),
                drain_(Q, Ms) ),
              view_ws_close(WS, Q, Th)) ),
        view_stop(V)),
    live_arms_(Ms, Arms),
    length(Arms, N).

% A real motion in real time with the controller's STATUS stream: the
% page gets the arm as it moves (several distinct arms, no more than 20
% a second), then the world model's arm at the disk.
test(the_stream_of_a_motion_moves_the_arm) :-
    open_null_stream(Null),
    live_cell_(1, Null, L),
    L = live(V, Sv, S0, _, D),
    call_cleanup(
        ( view_ws_client(V, Q, WS, Th),
          call_cleanup(
              ( session_new(D, Sv, [state(S0)], Se0),
                disk_line_(Line),
                get_time(T0),
                session_line(Line, Se0, _, _),
                get_time(T1),
                drain_(Q, Ms) ),
              view_ws_close(WS, Q, Th)),
          aggregate_all(count, live_seen_(_), NSeen)
        ),
        live_cell_close_(L)),
    live_arms_(Ms, Arms),
    length(Arms, N),
    assertion(NSeen >= 5),
    assertion(N >= 3),
    Max is (T1 - T0) * 20 + 2,
    assertion(N =< Max),
    maplist([msg(_, M), Dt]>>get_dict(data, M, Dt), Arms, Datas),
    sort(Datas, Distinct),
    length(Distinct, ND),
    assertion(ND >= 3),
    % after the stream, the acknowledged motion's arm (not live)
    include([msg(_, M)]>>( get_dict(kind, M, "arm"),
                           get_dict(live, M, false) ), Ms, Worlds),
    last(Worlds, msg(TW, _)),
    last(Arms, msg(TL, _)),
    assertion(TW > TL).

:- end_tests(view_live_joints).

% ----------------------------------------------------------------------
% The page's Stop button: POST /stop with the token

post_stop_(V, WithToken, Code, Text) :-
    view_address(V, H, P),
    (   WithToken == true
    ->  view_url(V, U0),
        atomic_list_concat([_, T], '?token=', U0),
        format(atom(U), "http://~w:~w/stop?token=~w", [H, P, T])
    ;   format(atom(U), "http://~w:~w/stop", [H, P])
    ),
    http_open(U, In, [method(post), post(atom('')), status_code(Code)]),
    call_cleanup(read_string(In, _, Text), close(In)).

% Wait for the first sample of the joint stream (the motion is under
% way), then press Stop: Result is Code-Text of the answer.
stopper_(V, WithToken, Result) :-
    wait_stream_(100),
    post_stop_(V, WithToken, Code, Text),
    Result = Code-Text.

wait_stream_(K) :-
    (   live_seen_(_)
    ->  true
    ;   K > 0
    ->  sleep(0.02),
        K1 is K - 1,
        wait_stream_(K1)
    ;   true
    ).

% The motion of Line in real time with a stopper thread; Out the
% session's output, W the world model after it, Truth the simulator's.
motion_with_stop_(WithToken, Result, Output, W, Truth, Robot) :-
    new_memory_file(MF),
    open_memory_file(MF, write, Out),
    live_cell_(1, Out, L),
    L = live(V, Sv, S0, H, D),
    call_cleanup(
        ( session_new(D, Sv, [state(S0)], Se0),
          disk_line_(Line),
          message_queue_create(RQ),
          thread_create(( stopper_(V, WithToken, R0),
                          thread_send_message(RQ, R0) ), Th, []),
          session_line(Line, Se0, Se1, _),
          thread_join(Th, Status),
          assertion(Status == true),
          thread_get_message(RQ, R, [timeout(5)]),
          message_queue_destroy(RQ),
          session_state(Se1, S1),
          cell_state(S1, W, _, _),
          H = handles(Sim, _, _, _),
          sim_truth(Sim, Truth0),
          sim_log(Sim, Log),
          findall(C, member(controller(C), Log), Cs),
          findall(Hl, member(host(Hl), Log), Hs),
          Truth1 = Truth0.put(_{replies:Cs, sent:Hs}),
          cell_state(S0, W0, _, _),
          world_joints(W0, J0),
          Truth = Truth1.put(start, J0),
          world_robot(W, Robot)
        ),
        ( live_cell_close_(L), close(Out) )),
    memory_file_to_string(MF, Output),
    free_memory_file(MF),
    Result = R.

:- begin_tests(view_stop_button).

test(stop_from_the_page_stops_the_motion) :-
    motion_with_stop_(true, Code-Text, Output, W, Truth, Robot),
    assertion(Code == 200),
    assertion(sub_string(Text, _, _, _, "STOP sent")),
    assertion(sub_string(Output, _, _, _, "The motion was stopped")),
    % the world model is where the controller stopped the arm
    robot_units_joints(Robot, Truth.joints, TJ),
    world_joints(W, WJ),
    assertion(maplist([A, B]>>(abs(A - B) < 0.01), TJ, WJ)),
    % the controller was sent STOP and answered the motion STOPPED
    assertion(( member(Rq, Truth.sent), sub_string(Rq, 0, 4, _, "STOP") )),
    assertion(( member(Rp, Truth.replies),
                sub_string(Rp, 0, 8, _, "STOPPED ") )),
    % on the way: not at the start, and the command did not end Ok
    assertion(\+ maplist([A, B]>>(abs(A - B) < 0.5), Truth.start, WJ)),
    assertion(\+ sub_string(Output, _, _, _, "\nOk\n")).

test(stop_without_the_token_is_refused) :-
    motion_with_stop_(false, Code-_, Output, W, Truth, Robot),
    assertion(Code == 403),
    assertion(\+ sub_string(Output, _, _, _, "The motion was stopped")),
    assertion(sub_string(Output, _, _, _, "Ok")),
    robot_units_joints(Robot, Truth.joints, TJ),
    world_joints(W, WJ),
    assertion(maplist([A, B]>>(abs(A - B) < 0.01), TJ, WJ)),
    assertion(\+ ( member(R, Truth.sent), sub_string(R, 0, 4, _, "STOP") )).

test(stop_is_a_post, [Code == 405]) :-
    view_start([], V),
    call_cleanup(
        ( view_url(V, U),
          atomic_list_concat([_, T], '?token=', U),
          view_address(V, H, P),
          format(atom(SU), "http://~w:~w/stop?token=~w", [H, P, T]),
          http_open(SU, In, [status_code(Code)]),
          close(In) ),
        view_stop(V)).

test(stop_without_a_robot_is_503, [Code == 503]) :-
    view_start([], V),
    call_cleanup(post_stop_(V, true, Code, _), view_stop(V)).

:- end_tests(view_stop_button).

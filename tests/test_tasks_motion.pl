/*  Motion as a robot programmer expects (issue 18), wired through the
    planner, the executor and the session, end to end on the simulated
    cell: straight lines from a sentence (the MOVEL bytes), refusals at a
    named waypoint and of an arc below the table with nothing sent, the
    live joint stream, Ctrl-C sending STOP and the world model at the
    stopped pose, and a controller without the new commands.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../prolog/repl/dialogue').
:- use_module('../prolog/repl/session').
:- use_module('../prolog/composition_root').
:- use_module('../prolog/world/world').
:- use_module('../prolog/kinematics').
:- use_module('../prolog/links/robot_link').
:- use_module('../prolog/sim/sim_cell').
:- use_module('../prolog/tasks/executor').
:- use_module(dialogues/run_session).

has(Out, Sub) :- sub_string(Out, _, _, _, Sub).

% The shared instant cell (time_scale 0, no stream): byte comparisons.
scripted(Script, Out, Sent) :-
    shared_cell([vision(none)], Cell),
    Cell = cell(_, _, handles(Sim, _, _, _)),
    sim_reset(Sim),
    script_session(Cell, Script, Out, _),
    sim_log(Sim, Log),
    findall(L, member(host(L), Log), Sent).

:- dynamic live_cell_/2.

% A cell in real time with the stream on (live(true), as the launcher
% opens it); Extra: more cell_open options (the simulator's features).
live_cell(Extra, Cell) :-
    (   live_cell_(Extra, Cell0)
    ->  Cell = Cell0
    ;   open_null_stream(Null),
        open_string("", In),
        dialogue_open([in(In), out(Null), mode(batch)], D),
        append([vision(none), time_scale(1), live(true)], Extra, Opts),
        cell_open(D, Opts, Sv, S0, H),
        Cell = cell(Sv, S0, H),
        assertz(live_cell_(Extra, Cell))
    ).

close_live_cells :-
    forall(retract(live_cell_(_, cell(_, _, H))), cell_close(H)),
    close_shared_cells.

sim_of(cell(_, _, handles(Sim, _, _, _)), Sim).

% sim_reset/1 also ends the stream the link asked for at open: ask again.
live_reset(Cell) :-
    sim_of(Cell, Sim),
    sim_reset(Sim),
    link_of(Cell, R),
    robot_request(R, status(100), _).
link_of(cell(_, _, handles(_, R, _, _)), R).

% The motion after the first line: the start pose, then what is tested.
start_line("move the gripper to xyzrpy(17,0,5,0,180,0).\n").

:- begin_tests(tasks_motion, [cleanup(close_live_cells)]).

test(straight_line_sends_movel) :-
    start_line(L0),
    string_concat(L0, "move the gripper straight to \c
                       xyzrpy(17,4,0.5,0,180,0).\n", Script),
    scripted(Script, Out, Sent),
    Sent = [First|Rest],
    assertion(sub_string(First, 0, _, _, "MOVETO ")),
    % the features probe, then MOVEL n and n waypoint lines
    assertion(Rest = ["STATUS 0", _|_]),
    Rest = [_, MoveL|Points],
    split_string(MoveL, " ", "", ["MOVEL", NS]),
    number_string(N, NS),
    assertion(N > 2),
    assertion(length(Points, N)),
    % each waypoint line: six joints and the gripper, in units
    forall(member(P, Points),
           ( split_string(P, " ", "", Ws),
             assertion(length(Ws, 7)) )),
    assertion(has(Out, "<straight line, ")),
    % the last waypoint is the pose asked for
    last(Points, Last),
    split_string(Last, " ", "", LWs),
    maplist(number_string, LUs, LWs),
    LUs = [U1, U2, U3, U4, U5, U6, _],
    shared_cell([vision(none)], cell(_, S0, _)),
    cell_state(S0, W0, _, _),
    world_robot(W0, Robot),
    robot_units_joints(Robot, [U1, U2, U3, U4, U5, U6], J),
    robot_fk_tool(Robot, J, G),
    ht_xyzrpy(G, xyzrpy(X, Y, Z, _, _, _)),
    assertion(abs(X - 431.8) < 0.5),
    assertion(abs(Y - 101.6) < 0.5),
    assertion(abs(Z - 12.7) < 0.5).

test(in_a_straight_line_is_the_same) :-
    start_line(L0),
    string_concat(L0, "move the gripper straight to \c
                       xyzrpy(17,4,0.5,0,180,0).\n", S1),
    string_concat(L0, "move the gripper to xyzrpy(17,4,0.5,0,180,0) \c
                       in a straight line.\n", S2),
    scripted(S1, _, Sent1),
    scripted(S2, _, Sent2),
    assertion(Sent1 == Sent2).

test(straight_line_refused_at_a_waypoint_sends_nothing) :-
    % from beside the plate, straight across it at 7.6 mm: its top is 10
    scripted("move the gripper to xyzrpy(17.72,-17,0.3,0,180,0).\n\c
              move the gripper straight to xyzrpy(17.72,-6,0.3,0,180,0).\n",
             Out, Sent),
    assertion(length(Sent, 1)),             % the first MOVETO only
    assertion(has(Out, "on the straight line the gripper would be")),
    assertion(has(Out, "inside the plate at 25% of the way (waypoint 3)")).

test(arc_below_the_table_refused_sends_nothing) :-
    % both ends 10 mm above the table; the joint arc dips below it
    scripted("move the gripper to xyzrpy(5,14,0.4,0,180,0).\n\c
              move the gripper to xyzrpy(30,0,0.4,0,180,0).\n", Out, Sent),
    assertion(length(Sent, 1)),
    assertion(has(Out, "on the joint-interpolated way the gripper would \c
                        be")),
    assertion(has(Out, "below the table at 11% of the way")).

test(stream_updates_the_live_pose_during_a_motion) :-
    live_cell([], Cell),
    live_reset(Cell),
    once(cell_live_pose(live(_, _, _, _, _, N0))
        ;   N0 = 0),
    get_time(T0),
    script_session(Cell, "move the robot to joints(-9000,-9000,0,0,0,0).\n",
                   Out, _),
    get_time(T1),
    assertion(has(Out, "MOVETO")),
    assertion(T1 - T0 >= 1.5),              % a motion of about 2 s
    cell_live_pose(live(_, _, _, _, _, N1)),
    assertion(N1 - N0 >= 10).

test(ctrl_c_stops_the_arm_and_find_tells_the_truth) :-
    live_cell([], Cell),
    sim_of(Cell, Sim),
    live_reset(Cell),
    thread_self(Me),
    thread_create(( sleep(0.6),
                    thread_signal(Me, executor_interrupt) ),
                  Id, []),
    script_session(Cell, "move the robot to joints(-9000,-9000,0,0,0,0).\n\c
                          find the gripper.\n", Out, Session),
    thread_join(Id),
    assertion(has(Out, "The motion was stopped")),
    assertion(has(Out, "The gripper is at")),
    executor_last_stop(stop(Asked, Sent)),
    assertion(Sent - Asked < 0.05),
    sim_log(Sim, Log),
    assertion(memberchk(host("STOP"), Log)),
    sim_truth(Sim, Truth),
    session_state(Session, S),
    cell_state(S, W, _, _),
    world_joints(W, J),
    world_robot(W, Robot),
    robot_units_joints(Robot, Truth.joints, JT),
    assertion(J \== [0, -90, 0, 0, 0, 0]),        % stopped on the way
    maplist([A, B]>>assertion(abs(A - B) =< 0.1), J, JT),
    % the next command plans from there
    script_session(Cell, "move the robot to joints(0,-9000,0,0,0,0).\n",
                   Out2, _),
    assertion(has(Out2, "MOVETO 0 -9000 0 0 0 0")).

test(controller_without_stream_or_stop_degrades) :-
    live_cell([sim([features([])])], Cell),
    sim_of(Cell, Sim),
    sim_reset(Sim),
    link_of(Cell, R),
    robot_events(R, Events),
    assertion(memberchk(note(no_stream), Events)),
    start_line(L0),
    string_concat(L0, "move the gripper straight to \c
                       xyzrpy(17,1,5,0,180,0).\n", Script),
    script_session(Cell, Script, Out, _),
    assertion(\+ has(Out, "MOVEL")),
    sim_log(Sim, Log),
    findall(L, ( member(host(L), Log), sub_string(L, 0, _, _, "MOVETO") ),
            Moves),
    length(Moves, NM),
    assertion(NM > 2),                      % the line as MOVETOs
    assertion(\+ memberchk(host("STOP"), Log)).

test(alarm_is_reported_on_the_system_channel) :-
    shared_cell([vision(none)], Cell),
    sim_of(Cell, Sim),
    sim_reset(Sim),
    sim_fault(Sim, alarm),
    script_session(Cell, "open the gripper.\n", Out, _),
    assertion(has(Out, "    * Robot link ")),
    assertion(has(Out, "controller alarm 11")),
    assertion(\+ has(Out, "Warning: Robot link")).

test(reconnect_takes_the_arm_from_the_controller) :-
    shared_cell([vision(none)], Cell),
    sim_of(Cell, Sim),
    sim_reset(Sim),
    script_session(Cell, "reconnect\nfind the gripper.\n", Out, _),
    assertion(has(Out, "arm at the controller's joints")),
    sim_log(Sim, Log),
    assertion(memberchk(host("MANIP"), Log)).

test(find_after_a_lost_motion_says_the_pose_is_unknown) :-
    live_cell([sim([features([stop, status, speed, movel])])], Cell),
    sim_of(Cell, Sim),
    sim_fault(Sim, exit),
    script_session(Cell, "move the robot to joints(0,-8000,0,0,0,0).\n\c
                          find the gripper.\n", Out, _),
    assertion(has(Out, "type `reconnect`")),
    assertion(has(Out, "Where the gripper is is not known")),
    assertion(\+ has(Out, "The gripper is at")).

:- end_tests(tasks_motion).

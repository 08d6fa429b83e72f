/*  Motion as a robot programmer expects (issue 18), wired through the
    planner, the executor and the session, end to end on the simulated
    cell: straight lines from a sentence (the MOVEL bytes), the cell
    file's motion defaults (straight approach and depart), refusals at a
    named waypoint and of an arc below the table with nothing sent, the
    live joint stream followed by the world model (and its events on
    the port), Ctrl-C and a typed `stop` sending STOP and the world model
    at the stopped pose, and a controller without the new commands.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/tasks/executor').
:- use_module('../dialogues/run_session').
:- use_module('../dialogues/pipe_session').
:- use_module('../../prolog/tasks/port').
:- use_module('../../prolog/world/cell').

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
    session_state(Session, S),
    cell_state(S, W, _, _),
    world_joints(W, J),
    assertion(J \== [0, -90, 0, 0, 0, 0]),        % stopped on the way
    world_is_the_truth(Sim, Session),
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

before(Out, A, B) :-
    once(sub_string(Out, IA, _, _, A)),
    once(sub_string(Out, IB, _, _, B)),
    IA < IB.

% The sim's true joints and the session's world model, within 0.1 deg.
world_is_the_truth(Sim, Session) :-
    sim_truth(Sim, Truth),
    session_state(Session, S),
    cell_state(S, W, _, _),
    world_joints(W, J),
    world_robot(W, Robot),
    robot_units_joints(Robot, Truth.joints, JT),
    maplist([A, B]>>assertion(abs(A - B) =< 0.1), J, JT).

% The launcher's 2 s motion from the simulator's first pose.
two_seconds("move the robot to joints(-9000,-9000,0,0,0,0).").

:- begin_tests(tasks_live, [cleanup(close_live_cells)]).

%   Another thread reads the world model's gripper while the motion
%   runs: it changes at least 10 times, each time the gripper of the
%   world model at the sampled joints.
test(world_model_follows_the_stream_during_a_2_s_motion) :-
    live_cell([], Cell),
    live_reset(Cell),
    get_time(T0),
    thread_create(poll_live_(T0, 50, [], Seen), Th, []),
    two_seconds(M),
    string_concat(M, "\n", Script),
    script_session(Cell, Script, Out, _),
    thread_join(Th, exited(Seen)),
    assertion(has(Out, "MOVETO")),
    sort(6, @<, Seen, Distinct),            % distinct sample counts
    length(Distinct, N),
    assertion(N >= 10),
    Cell = cell(_, S0, _),
    cell_state(S0, W0, _, _),
    world_robot(W0, Robot),
    forall(member(live(J, _, HT, _, _, _), Distinct),
           ( robot_fk_tool(Robot, J, G),
             ht_distance(G, HT, D),
             assertion(D < 0.01) )),
    executor_live_pose(live(_, _, _, _, stream, NAll)),
    assertion(NAll >= 10).

poll_live_(T0, K, Acc, Seen) :-
    (   K =:= 0
    ->  thread_exit(Acc)
    ;   sleep(0.05),
        (   executor_live_pose(P),
            P = live(_, _, _, T, stream, _),
            T > T0
        ->  Acc1 = [P|Acc]
        ;   Acc1 = Acc
        ),
        K1 is K - 1,
        poll_live_(T0, K1, Acc1, Seen)
    ).

%   The executor with a collecting port and no REPL: the motion is
%   bracketed by motion/1, and each sample is a live_joints/3 event.
test(each_sample_is_a_live_joints_event) :-
    live_cell([], Cell),
    live_reset(Cell),
    Cell = cell(_, S0, handles(_, R, _, _)),
    port_collector([], P),
    executor_context(P, devices(R, none, []), [], Ctx),
    once(primitive(Ctx, plan, move_joints([-90, -90, 0, 0, 0, 0], keep),
                   S0, _, Step)),
    once(primitive(Ctx, run, Step, S0, done(_))),
    port_events(P, Es),
    include([E]>>(E = live_joints(_, _, stream)), Es, Lives),
    length(Lives, N),
    assertion(N >= 10),
    forall(member(live_joints(J, G, _), Lives),
           ( assertion(length(J, 6)), assertion(G == 0) )),
    once(nth1(IS, Es, motion(started(_, _)))),
    once(nth1(IE, Es, motion(ended))),
    once(nth1(IL, Es, live_joints(_, _, stream))),
    assertion(IS < IL),
    last(Es, Last),
    assertion(Last == motion(ended)),
    assertion(IL < IE).

%   `stop` typed while the motion runs (the session's input is a pipe):
%   STOP is on the wire within 50 ms, `where is the gripper?` is
%   answered during the motion, the line typed meanwhile runs after it,
%   and find tells the truth.
test(typed_stop_sends_stop_at_once_and_find_tells_the_truth) :-
    live_cell([], Cell),
    sim_of(Cell, Sim),
    live_reset(Cell),
    two_seconds(M),
    pipe_session(Cell, [ line(M), sleep(0.5),
                         line("where is the gripper?"),
                         line("find the gripper."), sleep(0.1),
                         mark(stop), line("stop"), sleep(0.3) ],
                 Out, Session, Marks),
    memberchk(stop-T0, Marks),
    sim_truth(Sim, Truth),
    Delay is Truth.last_stop - T0,
    assertion(Delay =< 0.05),
    executor_last_stop(stop(_, Sent)),
    assertion(Sent - T0 =< 0.05),
    sim_log(Sim, Log),
    assertion(memberchk(host("STOP"), Log)),
    assertion(has(Out, "(during the motion, from the controller's joint \c
                        stream)")),
    assertion(before(Out, "(during the motion", "* stop: STOP sent")),
    assertion(before(Out, "* stop: STOP sent", "The motion was stopped")),
    assertion(before(Out, "The motion was stopped", "> find the gripper.")),
    assertion(\+ before(Out, "> find the gripper.", "<move command>")),
    world_is_the_truth(Sim, Session),
    session_state(Session, S),
    cell_state(S, W, _, _),
    world_joints(W, [J1|_]),
    assertion(J1 > -80),                    % stopped on the way
    assertion(J1 < -5),
    % the next command plans from where the arm is
    script_session(Cell, "move the robot to joints(0,-9000,0,0,0,0).\n",
                   Out2, _),
    assertion(has(Out2, "MOVETO 0 -9000 0 0 0 0 0")).

%   A controller without the stream and STOP: the typed stop says so,
%   nothing is sent, the motion runs to its end (today's behaviour).
test(typed_stop_on_a_controller_without_stop_degrades) :-
    live_cell([sim([features([])])], Cell),
    sim_of(Cell, Sim),
    sim_reset(Sim),
    two_seconds(M),
    pipe_session(Cell, [line(M), sleep(0.5), line("stop"), sleep(0.2)],
                 Out, Session, _),
    assertion(has(Out, "stop: the controller has no STOP: the motion runs \c
                        to its end")),
    sim_log(Sim, Log),
    assertion(\+ memberchk(host("STOP"), Log)),
    session_state(Session, S),
    cell_state(S, W, _, _),
    world_joints(W, J),
    assertion(maplist(=:=, J, [-90, -90, 0, 0, 0, 0])),
    world_is_the_truth(Sim, Session).

%   A --batch file (here a string) is not watched: its `stop` acts
%   between two steps, as before.
test(a_script_is_not_watched_during_a_motion) :-
    shared_cell([vision(none)], Cell),
    sim_of(Cell, Sim),
    sim_reset(Sim),
    script_session(Cell, "open the gripper and close the gripper.\nstop\n",
                   Out, _),
    assertion(has(Out, "stop: the robot is stopped after this step")),
    assertion(\+ has(Out, "STOP sent")).

:- end_tests(tasks_live).

% ----------------------------------------------------------------------
% The cell file's motion defaults (prolog/cells/demo.pl, doc/world.md).

:- dynamic plain_cell_/2.

plain_cell(Cell) :-
    (   plain_cell_(_, Cell0)
    ->  Cell = Cell0
    ;   no_motion_defaults_cell(F),
        open_null_stream(Null),
        open_string("", In),
        dialogue_open([in(In), out(Null), mode(batch)], D),
        cell_open(D, [cell(F), vision(none), time_scale(0)], Sv, S0, H),
        Cell = cell(Sv, S0, H),
        assertz(plain_cell_(F, Cell))
    ).

close_plain_cells :-
    forall(retract(plain_cell_(F, cell(_, _, H))),
           ( cell_close(H), delete_file(F) )),
    close_shared_cells.

sent_on(Cell, Script, Sent) :-
    sim_of(Cell, Sim),
    sim_reset(Sim),
    script_session(Cell, Script, _, _),
    sim_log(Sim, Log),
    findall(L, ( member(host(L), Log), L \== "MANIP",
                 \+ sub_string(L, 0, _, _, "STATUS") ), Sent).

units_gripper(Robot, Line, G) :-
    split_string(Line, " ", "", Ws0),
    (   Ws0 = ["MOVETO"|Ws]
    ->  true
    ;   Ws = Ws0
    ),
    maplist(number_string, Ns, Ws),
    Ns = [U1, U2, U3, U4, U5, U6, _],
    robot_units_joints(Robot, [U1, U2, U3, U4, U5, U6], J),
    robot_fk_tool(Robot, J, G).

demo_robot(Robot) :-
    robot_load(tskmstr(robots/excalibur), Robot).

:- begin_tests(motion_defaults, [cleanup(close_plain_cells)]).

%   The approach to a grasp of a standard task (pick up: the demo cell's
%   motion_default(pick, approach, straight(50))): a MOVETO to 50 mm
%   before the grasp along the gripper's approach axis (above it), then
%   a straight MOVEL to it; without the defaults one MOVETO to the same
%   joints.
test(pick_up_approaches_the_grasp_straight) :-
    shared_cell([vision(none)], Cell),
    sent_on(Cell, "pick up bolt1.\n", Sent),
    Sent = ["OPEN 100", Pre, MoveL|Rest],
    assertion(sub_string(Pre, 0, _, _, "MOVETO ")),
    split_string(MoveL, " ", "", ["MOVEL", NS]),
    number_string(N, NS),
    length(Points, N),
    append(Points, ["CLOSE 0"|_], Rest),
    plain_cell(Plain),
    sent_on(Plain, "pick up bolt1.\n", ["OPEN 100", Plain1|_]),
    last(Points, Last),
    assertion(sub_string(Plain1, 7, _, 0, Last)),   % the same target
    demo_robot(Robot),
    units_gripper(Robot, Pre, GPre),
    units_gripper(Robot, Last, G1),
    ht_distance(GPre, G1, D),
    assertion(abs(D - 50) < 0.5),
    GPre = ht(_, _, _, v(_, _, ZPre)),
    G1 = ht(_, _, _, v(_, _, Z1)),
    assertion(abs(ZPre - Z1 - 50) < 0.5).         % straight down

%   After the grasp, the pick task's first motion departs straight: a
%   MOVEL back along the approach axis, its end 50 mm from the grasp.
test(pick_up_departs_the_grasp_straight) :-
    shared_cell([vision(none)], Cell),
    sent_on(Cell, "pick up bolt1.\n", Sent),
    once(append(_, [Grasp, "CLOSE 0", MoveL|Rest], Sent)),
    split_string(MoveL, " ", "", ["MOVEL", NS]),
    number_string(N, NS),
    length(Points, N),
    append(Points, _, Rest),
    demo_robot(Robot),
    last(Points, Last),
    units_gripper(Robot, Last, GPost),
    units_gripper(Robot, Grasp, G0),
    ht_distance(G0, GPost, D),
    assertion(abs(D - 50) < 0.5).

%   put (motion_default(put, approach|depart, straight(50))): the held
%   bolt set down on the plate, a MOVETO then a straight MOVEL down,
%   OPEN, and a straight MOVEL up 50 mm, the put task's last motion.
test(put_approaches_and_departs_the_place_straight) :-
    shared_cell([vision(none)], Cell),
    sent_on(Cell, "pick up bolt1.\nput bolt1 on the plate.\n", Sent),
    once(append(_, ["CLOSE 0"|After], Sent)),
    once(append(Before, ["OPEN 100"|Up], After)),
    once(( append(_, [MoveTo, MoveL|Down], Before),
           sub_string(MoveTo, 0, _, _, "MOVETO ") )),
    split_string(MoveL, " ", "", ["MOVEL", NS]),
    number_string(N, NS),
    assertion(length(Down, N)),
    assertion(Up = [_|_]),
    Up = [MoveL2|Points],
    split_string(MoveL2, " ", "", ["MOVEL", NS2]),
    number_string(N2, NS2),
    assertion(length(Points, N2)),
    demo_robot(Robot),
    last(Down, Place),
    last(Points, Above),
    units_gripper(Robot, Place, G0),
    units_gripper(Robot, Above, G1),
    ht_distance(G0, G1, D),
    assertion(abs(D - 50) < 0.5).

%   A plain move (the chapter 5 dialogues: the verb move has no approach
%   or depart default) sends the bytes it sends without the defaults:
%   one MOVETO onto the grasp, and one for the first motion after it.
test(plain_move_onto_a_grasp_has_the_bytes_without_defaults) :-
    Script = "move the gripper onto the head of bolt1.\n\c
              close the gripper.\n\c
              affix the gripper to the head of bolt1.\n\c
              move the bolt1 up 4 inches.\n",
    shared_cell([vision(none)], Cell),
    sent_on(Cell, Script, A),
    plain_cell(Plain),
    sent_on(Plain, Script, B),
    assertion(A == B),
    assertion(\+ (member(L, A), sub_string(L, 0, _, _, "MOVEL"))),
    assertion(A = [_, "CLOSE 0", _]).

%   A motion the defaults do not cover sends the same bytes with and
%   without them.
test(motion_not_covered_has_the_same_bytes) :-
    Script = "move the gripper to xyzrpy(17,0,5,0,180,0).\n\c
              move the gripper up 2 inches.\n",
    shared_cell([vision(none)], Cell),
    sent_on(Cell, Script, A),
    plain_cell(Plain),
    sent_on(Plain, Script, B),
    assertion(A == B),
    assertion(\+ (member(L, A), sub_string(L, 0, _, _, "MOVEL"))).

%   `straight` in the sentence makes the whole motion one line, the
%   defaults aside.
test(straight_in_the_sentence_is_the_whole_line) :-
    shared_cell([vision(none)], Cell),
    sent_on(Cell, "move the gripper straight onto the head of bolt1.\n",
            Sent),
    Sent = [MoveL|_],
    assertion(sub_string(MoveL, 0, _, _, "MOVEL ")),
    assertion(\+ ( member(L, Sent), sub_string(L, 0, _, _, "MOVETO") )).

%   The lookup per phase: the enclosing verbs innermost first, then the
%   primitive's own verb; the first with a default for the phase gives
%   it (`joint` stops the lookup).  Planned only (nothing sent).
test(defaults_looked_up_innermost_verb_first) :-
    shared_cell([vision(none)], cell(_, S0, handles(_, R, _, _))),
    Ds = [default(grasp, approach, joint),
          default(pick, approach, straight(50)),
          default(move, approach, straight(20))],
    executor_context(none, devices(R, none, []), [motion_defaults(Ds)], Ctx),
    T = com(v(move, []), nil, f(gripper, []),
            tskpln([], [], [gl(onto, head, [loc(of, bolt1, [])])])),
    once(primitive(Ctx, form, T, A)),
    once(primitive(Ctx, resolve, T, _, S0, S1)),
    Device = [Vs, D]>>( once(primitive(Ctx, within, Vs, A, WA)),
                        once(primitive(Ctx, plan, WA, S1, _,
                                       step(_, D, _))) ),
    call(Device, [pick], D1),
    call(Device, [grasp, pick], D2),
    call(Device, [pick, grasp], D3),
    call(Device, [insert], D4),
    once(primitive(Ctx, plan, A, S1, _, step(_, D5, _))),
    assertion(D1 = phases([joint(_), line(_)], _)),
    assertion(D2 = moveto(_, _)),
    assertion(D3 = phases([joint(_), line(_)], _)),
    assertion(D4 = phases([joint(_), line(_)], _)),   % move's 20 mm
    assertion(D1 \=@= D4),
    assertion(D5 = phases([joint(_), line(_)], _)),
    assertion(D4 =@= D5).

test(within_needs_a_list_of_verbs, [error(type_error(list(atom), pick))]) :-
    executor_context(none, devices(none, none, []), [], Ctx),
    primitive(Ctx, within, pick, find_table, _).

:- end_tests(motion_defaults).

/*  The composition root: the application wired together.  The cell a
    session works on, its real components (cell file, world model,
    simulated cell, vision station, links, executor) wired into the
    session's services (repl/session.pl).

    cell_open/4 loads the cell file and builds the world model, starts
    the simulated cell unless a controller link is given, opens the
    robot and vision links, and brings the world model into step with
    where the controller says the arm is.  cell_close/1 undoes all of it;
    the services' shutdown calls it at exit.
*/
:- module(composition_root,
          [ cell_open/4,               % +Dialogue, +Options, -Services, -State
            cell_open/5,               % +Dialogue, +Options, -Services,
                                       % -State, -Handles
            cell_close/1,              % +Handles
            describe_world/2,          % +Dialogue, +World
            cell_live_pose/1           % -Pose
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(record)).

:- record handles(sim, robot, vision, frames).
:- use_module(paths).
:- use_module(repl/dialogue).
:- use_module(repl/session).
:- use_module(repl/parse_service).
:- use_module(repl/teach).
:- use_module(world/cell).
:- use_module(world/world).
:- use_module(kinematics).
:- use_module(links/robot_link).
:- use_module(links/vision_link).
:- use_module(sim/sim_cell).
:- use_module(tasks/executor).
:- use_module(tasks/frames).
:- use_module(tasks/task_file, [task_file_primitive_verbs/1]).
:- use_module(world/world_vision, [world_consult_vision/6,
                                      world_look/6]).
:- use_module(language/answers, [question_unknown_parts/3]).
:- use_module(kinematics_path, [path_speed_percent/5]).
:- use_module(tasks/port, [port_note/3]).
:- use_module(view/state_events).
:- use_module(view/view_server, [view_subscriber/2, view_stop_action/2]).
:- use_module(view/view_picture).

/** <module> Wiring the session to the cell

Handles is the record (library(record))
`handles(sim, robot, vision, frames)`, the term
`handles(Sim, Robot, Vision, TmpDir)`: the simulator
(sim_cell.pl's sim_start/2, which also runs the vision station on its
frames unless `vision(_)` is given) or `none`; the robot link; the
vision link or `none`; and the folder of the simulated camera frames or
`none`.
*/

%!  cell_open(+Dialogue, +Options, -Services, -State) is det.
%
%   Options (those of the launcher): cell(File), robot(Spec),
%   vision(Spec) (`none`: no station); also time_scale(S) for the
%   simulated arm (default 0.1), sim(Options) passed on to the
%   simulator, robot_link(Options) passed on to robot_link_open/4
%   (deadlines, retries), live(true) for the controller's joint stream
%   (cell_live_pose/1), parse(Parser) to replace the language
%   (repl/parse_service.pl) by another parse service (session.pl),
%   view_server(View) (the cell view, view/view_server.pl) and
%   subscribers(Ports): ports that get every event of the primitives'
%   port and the state (view/state_events.pl).
%
%   State is the interpreter's `cell_state(World, Frames, Gripper)`.
%
%   @error from cell_load/2, sim_start/2, robot_link_open/4,
%   vision_link_open/3; whatever was started is stopped first.

cell_open(D, Options, Services, State) :-
    cell_open(D, Options, Services, State, _).

%!  cell_open(+Dialogue, +Options, -Services, -State, -Handles) is det.
%
%   As cell_open/4, also giving the handles (for tests: the simulator's
%   truth).

cell_open(D, Options, Services, State, Handles) :-
    must_be(list, Options),
    option(cell(CellFile), Options, tskmstr(cells/demo)),
    cell_load(CellFile, Cell),
    cell_world(Cell, W0),
    world_robot(W0, Robot),
    open_devices_(D, Options, CellFile, Robot, Handles),
    catch(in_step_(D, Handles, Robot, W0, W, G), E,
          ( cell_close(Handles), throw(E) )),
    frames_empty(Fr0),
    cell_state(State, W, Fr0, G),
    devices_(Cell, Handles, Devices),
    Devices = devices(_, Vision, Cams),
    Dry = devices(dry, Vision, Cams),
    (   option(parse(Parser), Options)
    ->  NewVerb = none
    ;   language_parser(Cell, Parser),
        NewVerb = parse_service:language_add_verb
    ),
    task_file_primitive_verbs(Verbs),
    cell_table(Cell, _, Area),
    motion_defaults_(Cell, XOpts),
    view_(Options, Handles, State,
          composition_root:primitive_(exec(Devices, XOpts)),
          composition_root:primitive_(exec(Dry, XOpts)), Prims, DryPrims,
          Observe),
    services(Services,
             [ parse(Parser),
               primitives(Prims),
               dry_primitives(DryPrims),
               picture(composition_root:picture_(Area)),
               observe(Observe),
               teach(teach:teach_unknown),
               describe(composition_root:describe_),
               shutdown(composition_root:shutdown_(Handles)),
               reconnect(composition_root:reconnect_(Handles)),
               new_verb(NewVerb),
               primitive_verbs(Verbs)
             ]).

open_devices_(D, Options, CellFile, Robot, Handles) :-
    (   option(robot(Spec), Options)
    ->  Sim = none,
        Frames = none,
        RSpec = Spec
    ;   tmp_dir_(Frames),
        option(time_scale(TS), Options, 0.1),
        option(sim(SimOpts0), Options, []),
        sim_station_(Options, Station),
        append(SimOpts0, [cell(CellFile), frames(Frames), time_scale(TS),
                          station(Station)],
               SimOpts),
        dialogue_note(D, "starting the simulated cell ...", []),
        catch(sim_start(SimOpts, Sim), E0,
              ( stop_sim_(none, Frames), throw(E0) )),
        sim_robot_spec(Sim, RSpec)
    ),
    option(robot_link(LinkOpts0), Options, []),
    live_options_(Options, Robot, LinkOpts0, LinkOpts),
    catch(robot_link_open(RSpec, Robot, R, LinkOpts), E,
          ( stop_sim_(Sim, Frames), throw(E) )),
    dialogue_note(D, "robot controller on ~w", [RSpec]),
    catch(open_vision_(D, Options, Sim, V), E2,
          ( robot_link_close(R), stop_sim_(Sim, Frames), throw(E2) )),
    make_handles([sim(Sim), robot(R), vision(V), frames(Frames)], Handles).

% live(true) (the launcher's default): the controller streams the joints
% during a motion (`STATUS 100`: an AT line every 100 ms, about 40 bytes,
% a third of what 9600 baud carries in that time) and the link's joint
% hook keeps the live pose (cell_live_pose/1).  Off by default, so that
% the traffic of the dialogue tests stays what they compare.
live_options_(Options, Robot, LinkOpts0, LinkOpts) :-
    (   option(live(true), Options)
    ->  retractall(live_pose_(_)),
        (   option(status(_), LinkOpts0)
        ->  L1 = LinkOpts0
        ;   L1 = [status(100)|LinkOpts0]
        ),
        (   option(joint_hook(_), L1)
        ->  LinkOpts = L1
        ;   LinkOpts = [joint_hook(composition_root:live_joints_(Robot))|L1]
        )
    ;   LinkOpts = LinkOpts0
    ).

:- dynamic live_pose_/1.

%   The joint hook: the gripper pose of the joints the link has just
%   seen, with a count of the updates.
live_joints_(Robot, Joints, G, Source) :-
    robot_fk_tool(Robot, Joints, HT),
    get_time(Now),
    with_mutex(composition_root_live,
               (   retract(live_pose_(live(_, _, _, _, _, N0)))
               ->  N is N0 + 1
               ;   N = 1
               )),
    with_mutex(composition_root_live,
               assertz(live_pose_(live(Joints, G, HT, Now, Source, N)))).

%!  cell_live_pose(-Pose) is semidet.
%
%   The arm as the controller last reported it, from any thread, when
%   the cell was opened with live(true): Pose is
%   live(Joints, Gripper, GripperHT, Time, Source, N), Joints in degrees,
%   GripperHT the gripper in the cell (mm), Source stream, stopped or
%   state (robot_live_state/2), N the number of updates since the open.
%   Fails before the first or without live(true).

cell_live_pose(Pose) :-
    with_mutex(composition_root_live, live_pose_(Pose0)),
    Pose = Pose0.

% The simulator starts the vision station on its camera frames
% (sim_cell.pl's station(true)) unless a station is given or refused,
% so the station lives exactly as long as the simulator.
sim_station_(Options, Station) :-
    (   option(vision(_), Options)
    ->  Station = false
    ;   Station = true
    ).

% The vision link: the given station, the simulator's, or none.
open_vision_(D, Options, Sim, V) :-
    (   option(vision(none), Options)
    ->  V = none,
        dialogue_note(D, "no vision station", [])
    ;   (   option(vision(VSpec), Options)
        ->  true
        ;   Sim \== none
        ->  sim_vision_spec(Sim, VSpec)
        )
    ->  vision_link_open(VSpec, V, []),
        dialogue_note(D, "vision station on ~w", [VSpec])
    ;   V = none,
        dialogue_note(D, "no vision station (--vision DEV): parts not in \c
                          the world model cannot be found", [])
    ).

tmp_dir_(Dir) :-
    tmp_file(tskmstr_frames, Dir),
    make_directory(Dir).

stop_sim_(Sim, Frames) :-
    (   Sim == none
    ->  true
    ;   catch(sim_stop(Sim), _, true)
    ),
    (   Frames == none
    ->  true
    ;   catch(delete_directory_and_contents(Frames), _, true)
    ).

% `reconnect` (issue 17 section 3): the controller came back after the
% link went down or a motion was lost: open the line again and start
% from the controller's joints, as at the start of the session.
reconnect_(Handles, D, State0, State) :-
    handles_robot(Handles, R),
    (   R == none
    ->  dialogue_note(D, "reconnect: no robot controller", []),
        State = State0
    ;   robot_reconnect(R),
        cell_state(State0, W0, Fr, _),
        world_robot(W0, Robot),
        world_isolate_tool(W0, Wi),
        in_step_(D, Handles, Robot, Wi, W, G),
        cell_state(State, W, Fr, G)
    ).

% The controller is the truth about the arm: start from its joints.
in_step_(D, Handles, Robot, W0, W, G) :-
    handles_robot(Handles, R),
    robot_manip(R, Joints, G),
    robot_fk(Robot, Joints, T6r),
    robot_ht_mm(Robot, T6r, T6),
    world_set_t6(W0, T6, Joints, W),
    dialogue_note(D, "arm at the controller's joints, gripper ~w", [G]).

devices_(Cell, Handles, devices(R, V, Cams)) :-
    handles_robot(Handles, R),
    handles_vision(Handles, V),
    findall(Id-100, cell_camera(Cell, Id, _), Cams).

%!  cell_close(+Handles) is det.
%
%   Close the links and stop the simulator, ignoring what is already
%   gone.

cell_close(Handles) :-
    handles_data(sim, Handles, Sim),
    handles_data(robot, Handles, R),
    handles_data(vision, Handles, V),
    handles_data(frames, Handles, Frames),
    (   V == none
    ->  true
    ;   catch(vision_disengage(V), _, true),
        catch(vision_link_close(V), _, true)
    ),
    catch(robot_link_close(R), _, true),
    stop_sim_(Sim, Frames).

% The cell file's motion defaults (motion_default/3, doc/world.md) as
% the executor's option motion_defaults(List): the planner applies them
% to every motion the sentence does not make straight.
motion_defaults_(Cell, [motion_defaults(Ds)]) :-
    findall(default(V, P, X), cell_motion_default(Cell, V, P, X), Ds).

% Services: the interpreter's primitives closure, the executor's
% primitive/4,5,6 in a context made with the session's event port.
primitive_(exec(Devices, XOpts), Port, Op, A1, A2) :-
    executor_context(Port, Devices, XOpts, Ctx),
    primitive(Ctx, Op, A1, A2).
primitive_(exec(devices(R, _, _), _), Port, speed, Manner, Step, S0) :-
    !,
    speed_(R, Port, Manner, Step, S0).
primitive_(exec(Devices, XOpts), Port, Op, A1, A2, A3) :-
    executor_context(Port, Devices, XOpts, Ctx),
    primitive(Ctx, Op, A1, A2, A3).
primitive_(exec(Devices, _), Port, question, Q, S0, S, Facts) :-
    !,
    question_facts_(Devices, Port, Q, S0, S, Facts).
primitive_(exec(Devices, XOpts), Port, Op, A1, A2, A3, A4) :-
    executor_context(Port, Devices, XOpts, Ctx),
    primitive(Ctx, Op, A1, A2, A3, A4).

% The speed of a command with a manner (session.pl, doc/repl.md
% "Manner"): check(Word) before anything is planned (the controller must
% have SPEED); speed(How, Word) before each step the robot does, How
% percent(P) or mm_s(V) (the SPEED that moves the gripper along this
% motion at V mm/s on average, kinematics_path.pl's
% path_speed_percent/5); reset after the command (back to 100).  No
% controller (none) or teach mode's dry run (dry): nothing to set.
speed_(R, _, _, _, _) :-
    ( R == none ; R == dry ),
    !.
speed_(R, _, check(Word), _, _) :-
    !,
    robot_features(R, Fs),
    (   memberchk(speed, Fs)
    ->  true
    ;   throw(error(tskmstr(no_speed(Word)), _))
    ).
speed_(R, Port, reset, _, _) :-
    !,
    robot_current_speed(R, P0),
    (   P0 =:= 100
    ->  true
    ;   port_note(Port, "back to full speed (SPEED 100)", []),
        robot_speed(R, 100)
    ).
speed_(R, Port, speed(How, Word), step(_, Device, _), S0) :-
    (   step_percent_(How, Device, S0, P)
    ->  robot_current_speed(R, P0),
        (   P0 =:= P
        ->  (   P =:= 100
            ->  port_note(Port, "~w: at full speed (SPEED 100)", [Word])
            ;   true
            )
        ;   port_note(Port, "~w: SPEED ~d (~d% of full speed)", [Word, P, P]),
            robot_speed(R, P)
        )
    ;   true
    ).

step_percent_(percent(P), Device, _, P) :-
    (   Device = moveto(_, _)
    ;   Device = gripper(_, _)
    ;   Device = path(_, _)
    ;   Device = phases(_, _)
    ),
    !.
step_percent_(mm_s(V), Device, S0, P) :-
    device_joints_(Device, JointsList),
    cell_state(S0, W0, _, _),
    world_robot(W0, Robot),
    world_joints(W0, Joints0),
    path_speed_percent(Robot, Joints0, JointsList, V, P).

% The joint vectors a motion's device passes through, in order.
device_joints_(moveto(Joints, _), [Joints]).
device_joints_(path(Js, _), Js).
device_joints_(phases(Phases, _), Js) :-
    maplist(phase_joints_, Phases, Jss),
    append(Jss, Js).

phase_joints_(joint(J), [J]).
phase_joints_(line(Js), Js).

% A question (session.pl): the parts it names that the world model does
% not know are looked for by the vision station first, as find does;
% Facts are what answers.pl needs of the cell.  Nothing is sent to the
% robot.
question_facts_(devices(_, V, Cams), Port, seen, S0, S,
                [world(W), gripper(G), seen(Looked)]) :-
    !,
    cell_state(S0, W0, Fr, G),
    world_look(Port, V, Cams, W0, W, Looked),
    cell_state(S, W, Fr, G).
question_facts_(devices(_, V, Cams), Port, Q, S0, S,
                [world(W), gripper(G)]) :-
    cell_state(S0, W0, Fr, G),
    question_unknown_parts(Q, W0, Names),
    (   Names == []
    ->  W = W0
    ;   world_consult_vision(Port, V, Cams, W0, W, _)
    ),
    cell_state(S, W, Fr, G).

% The subscribers of the port the primitives report to, which then also
% carries the state (view/state_events.pl): the cell view (doc/view.md),
% whose page's Stop button sends STOP on the robot link at once, and the
% ports of the option subscribers(Ports).
view_(Options, Handles, State, Prims0, Dry0, Prims, Dry, Observe) :-
    option(subscribers(Subs0), Options, []),
    must_be(list, Subs0),
    (   option(view_server(View), Options)
    ->  view_subscriber(View, Sub),
        Subs = [Sub|Subs0],
        view_stop_action(View, composition_root:page_stop_(Handles))
    ;   Subs = Subs0
    ),
    (   Subs == []
    ->  Prims = Prims0,
        Dry = Dry0,
        Observe = none
    ;   state_primitives(Subs, Prims0, Prims),
        state_dry_primitives(Subs, Dry0, Dry),
        state_observer(Subs, Observe),
        state_emit(Subs, State)
    ).

page_stop_(Handles) :-
    handles_robot(Handles, R),
    robot_stop(R).

% The `picture FILE` keyword: the top and side views of State's world.
picture_(Area, File, State) :-
    cell_state(State, W, _, G),
    view_picture_file(File, W, G, [table(Area)]).

describe_(D, S) :-
    cell_state(S, W, _, _),
    describe_world(D, W).

shutdown_(Handles, _State) :-
    cell_close(Handles).

%!  describe_world(+Dialogue, +World) is det.
%
%   The `world` keyword: the parts, features and affixments of the
%   world model in words, on the command channel.

describe_world(D, W) :-
    world_parts(W, Parts0),
    sort(Parts0, Parts),
    length(Parts, N),
    dialogue_say(D, "The world model knows ~d part(s):", [N]),
    forall(member(P-Type, Parts), describe_part_(D, W, P, Type)),
    findall(L, world_node(W, node(L, world)), Ls0),
    exclude([L]>>(L == world ; L = w(_) ; \+ atom(L)), Ls0, Ls),
    (   Ls == []
    ->  true
    ;   atomic_list_concat(Ls, ', ', LT),
        dialogue_say(D, "Labels: ~w", [LT])
    ),
    world_part_features(W, gripper, GFs),
    atomic_list_concat(GFs, ', ', GT),
    dialogue_say(D, "The gripper (frames: ~w)", [GT]),
    findall(Line, affixment_line_(W, Line), Lines),
    (   Lines == []
    ->  dialogue_say(D, "No affixments.", [])
    ;   dialogue_say(D, "Affixments:", []),
        forall(member(L1, Lines), dialogue_say(D, "  ~s", [L1]))
    ).

describe_part_(D, W, P, Type) :-
    world_part_features(W, P, Fs),
    atomic_list_concat(Fs, ', ', FT),
    world_location(W, node(P, P), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
    maplist([Mm, In]>>(In is Mm / 25.4), [X, Y, Z], [Xi, Yi, Zi]),
    dialogue_say(D, "  ~w, a ~w at X = ~2fin Y = ~2fin Z = ~2fin; \c
                     features: ~w", [P, Type, Xi, Yi, Zi, FT]).

% Arcs between two different parts (or a part and the gripper or the
% world's labels), as words: "the grasp_point of the disk is held by
% the gripper", "the disk rests on the top of the pallet".
affixment_line_(W, Line) :-
    world_arc(W, arc(N1, F1, t(Label, _), F2, N2)),
    N1 = node(_, P1), N2 = node(_, P2),
    P1 \== P2,
    \+ memberchk(P1, [robot]), \+ memberchk(P2, [robot]),
    node_words_(N1, W1),
    node_words_(N2, W2),
    relation_words_(Label, F1, F2, W1, W2, Line).

node_words_(node(world, world), "the world") :- !.
node_words_(node(w(P), world), Words) :- !,
    format(string(Words), "the table under the ~w", [P]).
node_words_(node(L, world), Words) :- !,
    format(string(Words), "~w", [L]).
node_words_(node(P, P), Words) :- !,
    format(string(Words), "the ~w", [P]).
node_words_(node(F, P), Words) :-
    format(string(Words), "the ~w of the ~w", [F, P]).

relation_words_(Label, F1, F2, W1, W2, Line) :-
    flag_words_(F1, F2, How),
    (   memberchk(Label, [on, in, at])
    ->  format(string(Line), "~s is ~w ~s (~w)", [W1, Label, W2, How])
    ;   format(string(Line), "~s and ~s: ~w (~w)", [W1, W2, Label, How])
    ).

flag_words_(fixed, fixed, 'fixed both ways').
flag_words_(fixed, unfixed, 'the second moves with the first').
flag_words_(unfixed, fixed, 'the first moves with the second').
flag_words_(unfixed, unfixed, 'not fixed').

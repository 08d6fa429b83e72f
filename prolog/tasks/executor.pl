/*  The task primitives of table 5.5 (thesis 5.6.2): planned on a copy of
    the world model, then executed on the robot link.

    Planning a primitive (plan op, interpreter.pl) resolves its frames,
    solves its task equation and finds its joints (world_move/4: IK
    nearest the joints the plan has reached), checks them against the
    limits, checks the gripper value against the robot's range and the
    geometry (safety.pl, when present), and gives a step: the events to
    report when it runs (the task equation), the device request and the
    world model after it.  Nothing is sent while planning.

    Executing a step (run op) reports its events, sends its request (the
    robot link formats the line once and reports the line it sent) and,
    when the controller acknowledged it, makes the planned world model
    the state.  When the link fails after the command went out, the
    controller is asked where the arm is (MANIP) and the state tells the
    truth: moved, not moved, or somewhere else.
*/
:- module(executor,
          [ executor_context/4,        % +Port, +Devices, +Options, -Ctx
            primitive/4,               % +Ctx, +Op, ?A1, ?A2
            primitive/5,               % +Ctx, +Op, ?A1, ?A2, ?A3
            primitive/6,               % +Ctx, +Op, ?A1, ?A2, ?A3, ?A4
            cell_state/4,              % ?State, ?World, ?Frames, ?Gripper
            world_query/2,             % +World, +Query
            executor_resolver/2,       % +Ctx, -Resolver
            reverse_steps/4,           % +Ctx, +Done, +SNow, -Steps
            executor_interrupt/0,
            executor_last_stop/1,      % -Stop
            executor_live_pose/1       % -Pose
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(port).
:- use_module('../world/world').
:- use_module('../world/taskeq').
:- use_module('../world/world_vision').
:- use_module('../kinematics').
:- use_module('../links/robot_link').
:- use_module('../kinematics_path').
:- use_module(primitive_forms).
:- use_module(frames).
:- use_module(standard_tasks, [standard_task_body/4, standard_task_note/3,
                                standard_places/5,
                                standard_carry/4,
                                held_part_support/4]).

% The geometric checks of prolog/world/safety.pl, when that module is
% part of the build (it is called through safety:..., guarded).
:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../world/safety.pl', F),
   (   exists_file(F)
   ->  use_module(F, [])
   ;   true
   ).

/** <module> Planning and executing the primitives

The state the interpreter threads is

    cell_state(World, Frames, Gripper)

World the world model (world.pl), Frames the dialogue stack, confirmed
readings, sightings and the command's resolved frames (frames.pl),
Gripper the gripper set point (units), which every MOVETO repeats.

Devices is `devices(Robot, Vision, Cameras)`: Robot a robot link
(robot_link.pl), `none` (motions are then refused) or `dry` (teach mode:
frames are resolved in the abstract, against the object library, when
no part of a kind is in the cell; plans are never executed), Vision a
vision link or `none`, Cameras the camera numbers to consult with their
exposure, `[Camera-ExposureMs, ...]`.

The context is `pctx(Port, Devices, Options)`, Port the event port
(port.pl).  The interpreter's primitives closure is `primitive(Ctx)`:

    primitive(Ctx, form, Template, Action)        semidet, pure
    primitive(Ctx, begin, S0, S)                  a command begins
    primitive(Ctx, report, S, _)                  what is held, where
    primitive(Ctx, resolve, T0, T, S0, S)         a task goal's frames
    primitive(Ctx, plan, Action, S0, S, Step)     plan one primitive
    primitive(Ctx, within, Verbs, Action0, Action) a body primitive:
                                                  within(Verbs, Action0),
                                                  planned with the cell's
                                                  motion defaults of Verbs
    primitive(Ctx, run, Step, S0, Result)         execute a planned step:
                                                  done(S) | failed(E) |
                                                  partial(E, S)
    primitive(Ctx, keep, SReal, SPlan, S)         what planning learnt

A step is `step(Events, Device, StateAfter)`: Events are the port's
events said when it runs (a motion's `equation_of(Factors)` is said as
`equation(String)`, the string made then); Device `none`,
`moveto(Joints, Gripper)`, `gripper(open|close, Units)` or `unverified`
(teach mode: a step about a part type no instance of which is in the
cell; checked against the object library only).
*/

%!  executor_context(+Port, +Devices, +Options, -Ctx) is det.

executor_context(Port, Devices, Options, pctx(Port, Devices, Options)) :-
    (   is_list(Options)                % (made for each primitive call)
    ->  true
    ;   must_be(list, Options)
    ),
    (   Devices = devices(_, _, Cams),
        is_list(Cams)
    ->  true
    ;   type_error(devices, Devices)
    ).

%!  cell_state(?State, ?World, ?Frames, ?Gripper) is det.

cell_state(cell_state(W, Fr, G), W, Fr, G).

%!  primitive(+Ctx, +Op, ?A1, ?A2) is semidet.
%!  primitive(+Ctx, +Op, ?A1, ?A2, ?A3) is det.
%!  primitive(+Ctx, +Op, ?A1, ?A2, ?A3, ?A4) is det.
%
%   The operations of the interpreter's primitives closure (see above).
%   Errors are those of world_move/4, the links, frames.pl and the
%   safety checks, and tskmstr(no_robot) when no controller is
%   connected.

primitive(_, form, T, Action) :-
    upright_refused_(T),
    primitive_action(T, Action).
primitive(_, begin, cell_state(W, Fr0, G), cell_state(W, Fr, G)) :-
    frames_begin(Fr0, Fr).
primitive(_, resolved, cell_state(_, Fr, _), Pairs) :-
    % the frames the last command resolved, F0-F (session.pl: what `it`
    % refers to next)
    frames_resolved(Fr, Pairs).
primitive(pctx(Port, devices(R, _, _), _), report, cell_state(W, _, G),
          _) :-
    (   R = robot_link(_, _, _, _),
        \+ robot_link_pose_known(R)
    ->  port_note(Port, "where the gripper is is not known: the motion \c
                         was lost", []),
        held_report_(Port, W)
    ;   (   held_part_(W, Part)
        ->  port_note(Port, "the gripper holds the ~w (opening ~w)",
                      [Part, G])
        ;   port_note(Port, "the gripper holds no part (opening ~w)", [G])
        ),
        world_location(W, node(gripper, gripper), HT),
        port_emit(Port, found("the gripper", HT))
    ).

primitive(Ctx, run, Step, S0, Result) :-
    run_(Step, Ctx, S0, Result).
primitive(_, task, _, Body, cell_state(W, _, _)) :-
    % a taught task's clause that opens the gripper while it holds a
    % part and then grasps (affixes the gripper, or closes it fully),
    % with no unfix of the gripper between: a grasp while holding,
    % refused naming the part held before the open lets it go (the
    % body is looked at only when a part is held: primitive_action/2
    % stays once a goal otherwise)
    held_part_(W, _),
    opens_then_grasps_(Body),
    grasp_free_(W).
primitive(_, mention, Names, cell_state(W, Fr0, G), cell_state(W, Fr, G)) :-
    % the parts a question named, on the dialogue stack in order (the
    % last named on top); other names are left out
    include([N]>>( atom(N), world_part_type(W, N, _) ), Names, Parts),
    foldl([P, F0, F1]>>frames_mention(F0, P, F1), Parts, Fr0, Fr).
primitive(_, support, Part, cell_state(W, _, _), Support) :-
    % what Part stands on (`put it back`, session.pl)
    part_support_(W, Part, Support).
primitive(_, feature_of, F-N, cell_state(W, _, _), yes) :-
    % the part N (or the parts of the type N) have a feature F
    atom(N),
    (   world_part_type(W, N, _)
    ->  world_query(W, feature(F, N))
    ;   world_query(W, type_feature(F, N))
    ),
    !.
primitive(_, part_type, N, cell_state(W, _, _), T) :-
    % the part type N names: its own (a part) or N (a type); fails for
    % anything else (`now the other bolt`, session.pl)
    atom(N),
    (   world_part_type(W, N, T0)
    ->  T = T0
    ;   world_query(W, type(N))
    ->  T = N
    ).
primitive(Ctx, distribute, T0, cell_state(W, Fr, _), Ts) :-
    executor_resolver(Ctx, Resolver),
    distribute_template(Resolver, T0, Ts0, W),
    standard_places(T0, Ts0, W, Ts1a, Left),
    frames_occurrences(Fr, Ts1a, Ts1),
    (   Ts1 = [_, _|_]
    ->  Plural = true
    ;   Plural = false
    ),
    standard_carry(Ts1, Plural, W, Ts),
    Ctx = pctx(Port, _, _),
    forall(member(P-Why, Left), left_note_(Port, P, Why)).
primitive(_, expand, check(T0), cell_state(W, _, _), Body) :-
    !,                                  % the interpreter's check, before
    upright_note_(none, W, T0, T01),    % the frames are resolved: no note
    standard_task_body(T01, T01, W, Body).
primitive(pctx(Port0, _, _), expand, T0-T, cell_state(W, _, _), Body) :-
    (   same_term(T0, T)
    ->  Port = none
    ;   Port = Port0
    ),
    upright_note_(Port, W, T0, T01),
    upright_note_(none, W, T, T1),
    standard_task_body(T01, T1, W, Body),
    (   standard_task_note(T1, W, Note)
    ->  port_note(Port0, "~s", [Note])
    ;   true
    ).

primitive(Ctx, reverse, Done, SNow, Steps) :-
    reverse_steps(Ctx, Done, SNow, Steps).
primitive(_, keep, cell_state(W0, _, G0), cell_state(_, FrP, _),
          cell_state(W, Fr, G0)) :-
    frames_seen(FrP, Seen),
    world_apply_sightings(Seen, W0, W),
    frames_clear_seen(FrP, Fr).

primitive(_, within, Verbs, Action, within(Verbs, Action)) :-
    must_be(list(atom), Verbs).

primitive(Ctx, resolve, T0, T, S0, S) :-
    S0 = cell_state(W0, Fr0, G),
    executor_resolver(Ctx, Resolver),
    keeping_sightings_(resolve_template(Resolver, T0, T, Fr0, Fr, W0-W), S0),
    S = cell_state(W, Fr, G).
primitive(pctx(Port, Devices, XOpts), plan, within(Verbs, Action0), S0, S,
          Step) :-
    !,
    must_be(list(atom), Verbs),
    primitive(pctx(Port, Devices, [task_verbs(Verbs)|XOpts]), plan, Action0,
              S0, S, Step).
primitive(Ctx, plan, Action0, S0, S, Step) :-
    within_extent_(Action0, S0),
    keeping_sightings_(resolve_action_(Ctx, Action0, Action, S0, S1), S0),
    (   abstract_action_(Ctx, Action, S1)
    ->  S = S1,
        Step = step([], unverified, S1)
    ;   plan_(Action, Ctx, S1, S, Step)
    ).

% A resolution that fails after vision saw something: the ball
% plan_state(Error, State) gives the interpreter the state to keep (the
% sightings, which keep adds to the world model).
keeping_sightings_(Goal, S0) :-
    catch(Goal, E, true),
    (   var(E)
    ->  true
    ;   E = error(Formal, seen(Seen)),
        Seen \== []
    ->  S0 = cell_state(W0, Fr0, G),
        foldl([Si, F0, F1]>>frames_add_seen(F0, Si, F1), Seen, Fr0, Fr),
        throw(plan_state(error(Formal, _), cell_state(W0, Fr, G)))
    ;   throw(E)
    ).

% A part a placement of several leaves where it is (standard_places/5).
left_note_(Port, P, goal) :-
    port_note(Port, "the ~w is the goal: left where it is", [P]).
left_note_(Port, P, fixed) :-
    port_note(Port, "the ~w is fixed to the table: left where it is", [P]).
left_note_(Port, P, already_on(Y)) :-
    port_note(Port, "the ~w is already on the ~w: left where it is",
              [P, Y]).

%!  executor_resolver(+Ctx, -Resolver) is det.
%
%   The resolver of frames.pl for this context: questions through the
%   port, the world queried by world_query/2, unknown nouns looked for
%   by the vision station; abstract (the object library) in teach mode.

executor_resolver(pctx(Port, Devices, _),
                  resolver(Port, executor:world_query,
                           executor:vision_(Port, Devices), Mode)) :-
    (   Devices = devices(dry, _, _)
    ->  Mode = abstract
    ;   Mode = instances
    ).

vision_(Port, devices(_, V, Cams), W0, W, Seen) :-
    world_consult_vision(Port, V, Cams, W0, W, Seen).

%!  world_query(+World, +Query) is semidet.
%
%   The questions frames.pl asks of the world model: part(P),
%   feature(F, P), related(Part, Prep, node(F, P)), type(T),
%   type_feature(F, T), instance(P, T) (P is a part of type T),
%   location(node(F, P), xyz(X, Y, Z)) (where a frame is),
%   held(P) (the gripper holds P), approach(P, F) (the approach
%   feature of P's type), on_table(P) (P stands on the
%   table).  The gripper and the world are parts; labels
%   are features of the world.

world_query(W, part(P)) :-
    (   memberchk(P, [gripper, world])
    ->  true
    ;   world_part_type(W, P, _)
    ).
world_query(W, feature(F, P)) :-
    (   atom(P)
    ->  part_feature_(W, P, F)
    ;   ( P = gripper ; P = world ; world_part_type(W, P, _) ),
        part_feature_(W, P, F)
    ).
world_query(W, related(Part, Prep, node(F, P))) :-
    world_arc(W, arc(N1, _, t(Label, _), _, N2)),
    locative_label_(Prep, Label),
    (   N1 = node(_, Part), N2 = node(F2, P)
    ;   N2 = node(_, Part), N1 = node(F2, P)
    ),
    (   F == P
    ->  true
    ;   F2 == F
    ),
    !.
world_query(W, instance(P, T)) :-
    world_part_type(W, P, T).
world_query(W, approach(P, F)) :-
    world_part_type(W, P, T),
    world_object_type(W, T, Props),
    option(approach(F), Props).
world_query(W, held(P)) :-
    held_part_(W, P).
world_query(W, on_table(P)) :-
    atom(P),
    (   world_arc(W, arc(node(w(P), world), _, t(at, _), _, node(P, P)))
    ->  true
    ;   % put down on the table at a pose: its bottom on the table top
        world_part_type(W, P, _),
        \+ held_part_(W, P),
        world_location(W, node(P, P), HT),
        ht_xyzrpy(HT, xyzrpy(_, _, Z, _, _, _)),
        world_table_z(W, TZ),
        abs(Z - TZ) < 0.5
    ),
    !.
world_query(W, distance(P, X, D)) :-
    atom(P),
    atom(X),
    world_location(W, node(P, P), HP),
    world_location(W, node(X, X), HX),
    ht_xyzrpy(HP, xyzrpy(X1, Y1, Z1, _, _, _)),
    ht_xyzrpy(HX, xyzrpy(X2, Y2, Z2, _, _, _)),
    D is sqrt((X1-X2)**2 + (Y1-Y2)**2 + (Z1-Z2)**2).
world_query(W, location(Node, xyz(X, Y, Z))) :-
    Node = node(F, P),
    atom(F),
    atom(P),
    world_location(W, Node, H),
    ht_xyzrpy(H, xyzrpy(X, Y, Z, _, _, _)).
world_query(W, type(T)) :-
    atom(T),
    world_object_type(W, T, _).
world_query(W, type_feature(F, T)) :-
    world_object_type(W, T, Props),
    option(features(Fs), Props),
    member(F-_, Fs).

% A locative Prep of a frame and the arc labels that make it true: the
% relations of the conjunction table, and `on` for a part standing at a
% place on the table.
locative_label_(Prep, Label) :-
    (   conjunction(Prep, Label, _)
    ;   Prep == on, Label = at
    ).

part_feature_(W, world, F) :-
    !,
    world_node(W, node(F, world)),
    atom(F),
    F \== world.
part_feature_(W, gripper, F) :-
    atom(F),
    !,
    % (one frame looked up, not the list of the gripper's frames made:
    % world_part_features/3's for the gripper are its frames but itself)
    F \== gripper,
    world_node(W, node(F, gripper)).
part_feature_(W, P, F) :-
    catch(world_part_features(W, P, Fs), error(tskmstr(_), _), fail),
    member(F, Fs).

% The frames of an action, resolved (once per command: frames.pl's memo).
resolve_action_(Ctx, straight(A0), straight(A), S0, S) :-
    !,
    resolve_action_(Ctx, A0, A, S0, S).
resolve_action_(Ctx, A0, A, cell_state(W0, Fr0, G), cell_state(W, Fr, G)) :-
    A0 =.. [Name|Args0],
    executor_resolver(Ctx, Resolver),
    foldl(resolve_arg_(Resolver), Args0, Args, Fr0-W0, Fr-W),
    A1 =.. [Name|Args],
    (   A1 = move_to(Frame, Conj, Target0)
    ->  approach_frame(executor:world_query, W, Conj, Target0, Target),
        A = move_to(Frame, Conj, Target)
    ;   A = A1
    ).

resolve_arg_(Resolver, X0, X, Fr0-W0, Fr-W) :-
    (   compound(X0),
        X0 = f(N, _),
        atom(N),
        \+ unit_noun(N, _),
        \+ memberchk(N, [robot, position])
    ->  resolve_frame(Resolver, X0, X, Fr0, Fr, W0-W)
    ;   X = X0, Fr = Fr0, W = W0
    ).

% Teach mode: a frame on a part type that has no instance in the cell.
abstract_action_(Ctx, straight(Action), S) :-
    !,
    abstract_action_(Ctx, Action, S).
abstract_action_(pctx(_, devices(dry, _, _), _), Action,
                 cell_state(W, _, _)) :-
    Action =.. [_|Args],
    member(F, Args),
    compound(F),
    F = f(_, [loc(of, P, _)|_]),
    \+ world_query(W, part(P)),
    !.

:- discontiguous plan_/5, device_/6.

% plan_(+Action, +Ctx, +S0, -S, -Step)
% What the motion is, for a message, is made only when one is needed
% (what_words_/2).  A motion is one checked MOVETO (its sweep checked,
% Path `sweep`) or, for straight(Motion), a straight line (Path `line`):
% doc/kinematics.md "Paths", issue 18.
plan_(straight(Motion), Ctx, S0, S, Step) :-
    !,
    motion_plan_(Motion, line, Ctx, S0, S, Step).
plan_(Motion, Ctx, S0, S, Step) :-
    motion_plan_(Motion, sweep, Ctx, S0, S, Step),
    !.

motion_plan_(move_to(F, Conj0, G), Path, Ctx, S0, S, Step) :-
    once(conjunction(_, Conj0, Word0)),
    frame_node(F, FN),
    frame_node(G, GN),
    S0 = cell_state(W, _, _),
    gripper_to_upward_(W, FN, GN, Conj0, Conj),
    gripper_into_fits_(W, FN, GN, Conj0),
    once(conjunction(_, Conj, Word)),
    goal_free_(S0, F, Conj, G),
    motion_(what(move_to(F, Word0, G)), move(FN, Word, GN), keep,
            target(Conj, G), Path, Ctx, S0, S, Step).
motion_plan_(move_rel(F, G, beside(Mm)), Path, Ctx, S0, S, Step) :-
    !,
    S0 = cell_state(W, _, _),
    frame_node(F, FN),
    frame_node(G, GN),
    world_location(W, FN, HTF),
    world_location(W, GN, HTG),
    ht_xyzrpy(HTF, xyzrpy(XF, YF, _, _, _, _)),
    ht_xyzrpy(HTG, xyzrpy(XG, YG, _, _, _, _)),
    beside_mm_(W, FN, GN, Mm, D),
    beside_offset_(XF-YF, XG-YG, D, V0),
    beside_on_support_(W, FN, GN, XG-YG, V0, V),
    motion_plan_(move_rel(F, G, V), Path, Ctx, S0, S, Step).
motion_plan_(move_rel(F, G, v(Dx, Dy, Dz)), Path, Ctx, S0, S, Step) :-
    S0 = cell_state(W, _, _),
    frame_node(F, FN),
    frame_node(G, GN),
    world_location(W, GN, HT0),
    keeps_vertical_sense_(W, FN, HT0, HT),
    clear_of_part_(W, FN, GN, HT, v(Dx, Dy, Dz), v(Dx1, Dy1, Dz1)),
    ht_xyzrpy(HT, xyzrpy(X0, Y0, Z0, R, P, Yw)),
    X is X0 + Dx1, Y is Y0 + Dy1, Z is Z0 + Dz1,
    Pose = xyzrpy(X, Y, Z, R, P, Yw),
    motion_(what(move_pose(F, Pose)), move(FN, to, Pose), keep, none, Path,
            Ctx, S0, S, Step).
% between A and B (issue 13): the midpoint of A's and B's origins in x
% and y, Dz (the relative clearance) above the higher of the two,
% orientation kept.
motion_plan_(move_between(F, A, B, Dz), Path, Ctx, S0, S, Step) :-
    S0 = cell_state(W, _, _),
    frame_node(F, FN),
    frame_node(A, AN),
    frame_node(B, BN),
    world_location(W, FN, HT),
    world_location(W, AN, HTA),
    world_location(W, BN, HTB),
    ht_xyzrpy(HT, xyzrpy(_, _, _, R, P, Yw)),
    ht_apply(HTA, v(0, 0, 0), v(XA, YA, ZA)),
    ht_apply(HTB, v(0, 0, 0), v(XB, YB, ZB)),
    X is (XA + XB) / 2, Y is (YA + YB) / 2,
    Z is max(ZA, ZB) + Dz,
    Pose = xyzrpy(X, Y, Z, R, P, Yw),
    motion_(what(move_pose(F, Pose)), move(FN, to, Pose), keep, none, Path,
            Ctx, S0, S, Step).
motion_plan_(move_table(F, At, Dz), Path, Ctx, S0, S, Step) :-
    S0 = cell_state(W, _, _),
    frame_node(F, FN),
    world_location(W, FN, HT),
    ht_xyzrpy(HT, xyzrpy(X0, Y0, _, R, P, Yw)),
    (   At = xy(X, Y)
    ->  true
    ;   X = X0, Y = Y0
    ),
    world_table_z(W, TZ),
    Z is TZ + Dz,
    Pose = xyzrpy(X, Y, Z, R, P, Yw),
    motion_(what(move_pose(F, Pose)), move(FN, to, Pose), keep, none, Path,
            Ctx, S0, S, Step).
motion_plan_(move_pose(F, Pose, Grip), Path, Ctx, S0, S, Step) :-
    frame_node(F, FN),
    motion_(what(move_pose(F, Pose)), move(FN, to, Pose), Grip, none,
            Path, Ctx, S0, S, Step).
motion_plan_(move_by(F, V), Path, Ctx, S0, S, Step) :-
    frame_node(F, FN),
    motion_(what(move_by(F)), translate(FN, V), keep, none, Path, Ctx, S0,
            S, Step).
motion_plan_(turn(Axis, F, Deg), Path, Ctx, S0, S, Step) :-
    frame_node(F, FN),
    turn_name_(Axis, Name),
    P =.. [Name, FN, Deg],
    motion_(what(turn(Name, F)), P, keep, none, Path, Ctx, S0, S, Step).
motion_plan_(move_home, Path, Ctx, S0, S, Step) :-
    S0 = cell_state(W, _, _),
    world_robot(W, Robot),
    robot_property(Robot, home(Home)),
    motion_plan_(move_joints(Home, keep), Path, Ctx, S0, S, Step).
motion_plan_(move_joints(Joints, Grip), Path, Ctx, S0, S, Step) :-
    motion_(what(robot), joints(Joints), Grip, none, Path, Ctx, S0, S,
            Step).

% upright (issue 13: place bolt1 upright in slot 5): every part of the
% object library stands on the bottom its reference frame is on, its
% only orientation, so `upright` on a part placed, picked up or put
% asks for nothing more: taken out with a note.  On a primitive (the
% gripper moved upright, a part moved alone) it is refused naming the
% word: no orientation is chosen by it.
upright_note_(Port, W, T0, T) :-
    (   T0 = com(v(V, Advs0), IO, F, Plan),
        selectchk(upright, Advs0, Advs)
    ->  (   F = f(N, A),
            upright_part_(W, f(N, A), P)
        ->  (   Port == none
            ->  true
            ;   port_note(Port, "upright: the ~w always stands on its \c
                                 bottom, its only orientation", [P])
            ),
            T = com(v(V, Advs), IO, F, Plan)
        ;   throw(error(tskmstr(upright_not_part(V)), _))
        )
    ;   T = T0
    ).

upright_part_(W, f(N, A), P) :-
    (   world_part_type(W, N, _)
    ->  P = N
    ;   memberchk(loc(of, P, _), A),
        world_part_type(W, P, _)
    ->  true
    ;   world_object_type(W, N, _),     % a type: the bolt
        P = N
    ).

upright_refused_(T) :-
    (   T = com(v(V, Advs0), IO, F, Plan),
        selectchk(upright, Advs0, Advs)
    ->  (   primitive_action(com(v(V, Advs), IO, F, Plan), _)
        ->  throw(error(tskmstr(upright_not_part(V)), _))
        ;   fail                        % a standard or taught task
        )
    ;   true
    ).

% clear_of_part_(+W, +FN, +GN, +HT, +V0, -V) (issue 13): a horizontal
% offset V0 from a frame of a part X (left of, right of, in front of,
% behind, beside X) is kept when what moves is then outside X's
% silhouette: when |V0| >= E + M, E how far X's extruded silhouette
% reaches from the frame along V0's direction d and M how far what moves
% (the gripper's box and the part it holds, placed as at the target HT)
% reaches back along -d.  Else (`to the left of the plate`: the plate's
% frame is its middle) V0 is measured from the silhouette's edge to what
% moves: |V| = E + M + |V0| along d.  Offsets with a vertical part
% (above, below), from a frame that is no part's, or from the held part
% stay as they are.
clear_of_part_(W, FN, GN, HT, V0, V) :-
    V0 = v(Dx, Dy, Dz),
    L is sqrt(Dx*Dx + Dy*Dy),
    (   Dz =:= 0,
        L > 0,
        GN = node(_, Part),
        world_part_type(W, Part, Type),
        \+ held_part_(W, Part),
        world_object_type(W, Type, Props),
        option(silhouette(Ss), Props),
        world_location(W, node(Part, Part), HTP),
        ht_apply(HT, v(0, 0, 0), O),
        Ux is Dx / L, Uy is Dy / L,
        foldl(shape_reach_(HTP, O, Ux-Uy), Ss, 0, E),
        moving_reach_(W, FN, HT, O, Ux-Uy, M),
        L < E + M
    ->  D is E + M + L,
        Dx1 is Ux * D, Dy1 is Uy * D,
        V = v(Dx1, Dy1, 0)
    ;   V = V0
    ).

% The gripper moved into a frame of a part (issue 13: move the gripper
% into the plate, into hole1 of the plate): its box (the robot
% description's gripper_box/2) must fit in the opening there, a hole of
% the part's silhouette whose centre is the feature's (the box's
% half-diagonal within the hole's radius).  A frame with no hole (the
% plate's top, a slot) is solid: refused naming the part, as is an
% opening too small; nothing is planned.
gripper_into_fits_(W, FN, GN, Conj) :-
    (   Conj == in,
        FN = node(_, gripper),
        GN = node(Feat, Part),
        world_part_type(W, Part, Type),
        world_object_type(W, Type, Props),
        world_robot(W, Robot),
        robot_property(Robot, gripper_box(box(X0, Y0, _, X1, Y1, _), _)),
        robot_property(Robot, length_unit(LU))
    ->  ( LU == m -> K = 1000 ; K = 1 ),
        Wx is (X1 - X0) * K, Wy is (Y1 - Y0) * K,
        Half is sqrt(Wx * Wx + Wy * Wy) / 2,
        (   Feat == Part
        ->  FX = 0, FY = 0
        ;   option(features(Fs), Props, []),
            memberchk(Feat-xyzrpy(FX, FY, _, _, _, _), Fs)
        ->  true
        ;   FX = 0, FY = 0
        ),
        option(silhouette(Sil), Props, []),
        (   member(hole(circle(HX, HY, R)), Sil),
            abs(HX - FX) < 1,
            ( abs(HY - FY) < 1 ; abs(HY + FY) < 1 )
        ->  (   Half =< R
            ->  true
            ;   D is 2 * R,
                throw(error(tskmstr(gripper_into(Feat, Part, hole(D),
                                                 Wx-Wy)), _))
            )
        ;   throw(error(tskmstr(gripper_into(Feat, Part, solid, Wx-Wy)), _))
        )
    ;   true
    ).

% How far what moves reaches along -d from the moving frame's origin O
% at the target HT: the gripper's box (the robot description's
% gripper_box/2, lengths in mm here) and the held part's silhouette.
moving_reach_(W, FN, HT, O, Ux-Uy, M) :-
    world_location(W, FN, HTF),
    ht_inverse(HTF, Inv),
    Nx is -Ux, Ny is -Uy,
    world_robot(W, Robot),
    (   robot_property(Robot, gripper_box(box(X0, Y0, Z0, X1, Y1, Z1), _)),
        robot_property(Robot, length_unit(LU)),
        world_location(W, node(gripper, gripper), HTG0)
    ->  ( LU == m -> K = 1000 ; K = 1 ),
        ht_compose(Inv, HTG0, FG),
        ht_compose(HT, FG, HTG),
        findall(v(Px, Py, Pz),
                ( member(Bx, [X0, X1]), member(By, [Y0, Y1]),
                  member(Bz, [Z0, Z1]),
                  Px is Bx * K, Py is By * K, Pz is Bz * K ),
                Corners),
        foldl(point_reach_(HTG, O, Nx-Ny), Corners, 0, MG)
    ;   MG = 0
    ),
    (   held_part_(W, H),
        world_part_type(W, H, HType),
        world_object_type(W, HType, HProps),
        option(silhouette(HSs), HProps)
    ->  world_location(W, node(H, H), HTH0),
        ht_compose(Inv, HTH0, FH),
        ht_compose(HT, FH, HTH),
        foldl(shape_reach_(HTH, O, Nx-Ny), HSs, MG, M)
    ;   M = MG
    ).

% shape_reach_(+HT, +O, +Ux-Uy, +Shape, +R0, -R): R is the larger of R0
% and how far Shape of a silhouette placed at HT reaches from O along
% the horizontal direction Ux-Uy.  Holes do not count.
shape_reach_(HT, O, U, circle(Cx, Cy, Rc), R0, R) :-
    !,
    point_reach_(HT, O, U, v(Cx, Cy, 0), -1.0e9, C),
    R is max(R0, C + Rc).
shape_reach_(HT, O, U, rect(Cx, Cy, Wd, H, Deg), R0, R) :-
    !,
    C is cos(Deg * pi / 180), S is sin(Deg * pi / 180),
    Hw is Wd / 2, Hh is H / 2,
    findall(v(Px, Py, 0),
            ( member(A-B, [(-Hw)-(-Hh), Hw-(-Hh), Hw-Hh, (-Hw)-Hh]),
              Px is Cx + A * C - B * S,
              Py is Cy + A * S + B * C ),
            Ps),
    foldl(point_reach_(HT, O, U), Ps, R0, R).
shape_reach_(HT, O, U, polygon(Ps), R0, R) :-
    !,
    foldl([Px-Py, A0, A]>>point_reach_(HT, O, U, v(Px, Py, 0), A0, A),
          Ps, R0, R).
shape_reach_(_, _, _, _, R, R).

point_reach_(HT, v(Ox, Oy, _), Ux-Uy, P, R0, R) :-
    ht_apply(HT, P, v(X, Y, _)),
    R is max(R0, (X - Ox) * Ux + (Y - Oy) * Uy).

% The distance of `beside`: as said, or (clearance) the radius of X's
% silhouette, that of what moves (the held part, else the gripper, 20
% mm) and the relative clearance (50 mm) between them.
beside_mm_(W, FN, node(_, GP), Mm0, D) :-
    (   number(Mm0)
    ->  D = Mm0
    ;   relative_clearance(C),
        part_radius_(W, GP, 0, RG),
        (   held_part_(W, H)
        ->  part_radius_(W, H, 20, RF)
        ;   FN = node(_, FP),
            part_radius_(W, FP, 20, RF)
        ),
        D is RG + RF + C
    ).

part_radius_(W, P, Default, R) :-
    (   world_part_type(W, P, T),
        world_object_type(W, T, Props),
        option(silhouette(Ss), Props),
        foldl(shape_radius_, Ss, 0, R0),
        R0 > 0
    ->  R = R0
    ;   R = Default
    ).

shape_radius_(circle(X, Y, Rc), R0, R) :-
    !,
    R is max(R0, sqrt(X*X + Y*Y) + Rc).
shape_radius_(rect(X, Y, Wd, H, _), R0, R) :-
    !,
    R is max(R0, sqrt(X*X + Y*Y) + sqrt(Wd*Wd + H*H)/2).
shape_radius_(polygon(Ps), R0, R) :-
    !,
    foldl([Px-Py, A0, A]>>( A is max(A0, sqrt(Px*Px + Py*Py)) ), Ps, R0, R).
shape_radius_(_, R, R).

% beside_on_support_(+W, +FN, +GN, +XG-YG, +V0, -V): a part set beside
% a part that stands on another (`put bolt2 next to bolt1`, bolt1 in a
% hole of the plate) stays on that support: when V0 would put it off
% the support's silhouette (a rect or a circle; the moving part's radius
% inside its edge), the first of the other horizontal directions (+x,
% -x, +y, -y, the nearest to V0 first) that keeps it on is taken; none:
% V0.  The gripper alone, and a part beside one on the table: V0.
beside_on_support_(W, node(_, FP), node(_, GP), XG-YG, V0, V) :-
    (   FP \== gripper,
        part_support_(W, GP, rests(_, node(_, Q))),
        world_part_type(W, Q, T),
        world_object_type(W, T, Props),
        option(silhouette([Shape|_]), Props),
        world_location(W, node(Q, Q), HTQ),
        ht_inverse(HTQ, Inv),
        part_radius_(W, FP, 20, RF),
        \+ on_shape_(Inv, Shape, RF, XG, YG, V0)
    ->  V0 = v(Dx0, Dy0, _),
        Mm is sqrt(Dx0*Dx0 + Dy0*Dy0),
        findall(Dot-v(Dx, Dy, 0),
                ( member(Ux-Uy, [1-0, -1-0, 0-1, 0-(-1)]),
                  Dx is Mm*Ux, Dy is Mm*Uy,
                  Dot is -(Dx*Dx0 + Dy*Dy0) ), Cands0),
        keysort(Cands0, Cands),
        (   member(_-V1, Cands),
            on_shape_(Inv, Shape, RF, XG, YG, V1)
        ->  V = V1
        ;   V = V0
        )
    ;   V = V0
    ).

% The point XG-YG moved by V is on the shape (in the support's frame,
% Inv its inverse location), R inside its edge.
on_shape_(Inv, Shape, R, XG, YG, v(Dx, Dy, _)) :-
    X is XG + Dx,
    Y is YG + Dy,
    ht_apply(Inv, v(X, Y, 0), v(Lx, Ly, _)),
    (   Shape = rect(Cx, Cy, Wd, H, 0)
    ->  abs(Lx - Cx) =< Wd/2 - R,
        abs(Ly - Cy) =< H/2 - R
    ;   Shape = circle(Cx, Cy, Rc)
    ->  sqrt((Lx-Cx)**2 + (Ly-Cy)**2) =< Rc - R
    ).

beside_offset_(XF-YF, XG-YG, Mm, v(Dx, Dy, 0)) :-
    DX is XF - XG,
    DY is YF - YG,
    D is sqrt(DX*DX + DY*DY),
    (   D < 1
    ->  Dx is -Mm, Dy = 0
    ;   Dx is Mm * DX / D,
        Dy is Mm * DY / D
    ).

% Issue 13: a frame of the gripper (the gripper, its palm) brought `to`
% a frame whose z axis points up (a feature on a part's top: the top of
% the disk) points down at it: the conjunction is on, as onto (z axes
% opposed), not at, which would point the gripper up at the part from
% below (out of the arm's joint range; the nut's top planned only as
% the onto reading, which the disk, seen by vision first, did not get).
% Frames whose z axis points down (a grasp_point) keep at.
gripper_to_upward_(W, FN, GN, Conj0, Conj) :-
    (   Conj0 == at,
        FN = node(_, gripper),
        GN \= node(_, gripper),
        world_location(W, GN, HT),
        ht_apply(HT, v(0, 0, 0), v(_, _, Z0)),
        ht_apply(HT, v(0, 0, 1), v(_, _, Z1)),
        Z1 - Z0 > 0.5
    ->  Conj = on
    ;   Conj = Conj0
    ).

% Issue 13: the gripper brought near a frame (`1 inch above the head of
% bolt1`) points down at it: a target frame whose z axis points up (a
% feature on a part's top, as `onto` takes it) is turned 180 degrees
% about its x axis, as the task equation's on^ does.
% Any other frame that moves (a held part's feature: `move it 1 inch
% above the top of the t_section`) keeps the vertical sense of its z
% axis as it is now: the target is turned the same way when the senses
% differ, so the part arrives the way up it is held.
keeps_vertical_sense_(W, FN, HT0, HT) :-
    (   FN = node(_, gripper)
    ->  Down = true
    ;   world_location(W, FN, HTF),
        z_up_(HTF)
    ->  Down = false
    ;   Down = true
    ),
    (   z_up_(HT0)
    ->  (   Down == true
        ->  flip_(HT0, HT)
        ;   HT = HT0
        )
    ;   Down == false
    ->  flip_(HT0, HT)
    ;   HT = HT0
    ).

z_up_(HT) :-
    ht_apply(HT, v(0, 0, 0), v(_, _, Z0)),
    ht_apply(HT, v(0, 0, 1), v(_, _, Z1)),
    Z1 > Z0.

flip_(HT0, HT) :-
    ht_rot(x, 180, Flip),
    ht_compose(HT0, Flip, HT).

plan_(Action, _, cell_state(W0, Fr, Gr), S, step([Note], none, S)) :-
    Action =.. [Verb, F, G],
    affixment_(Verb, Update, Words),
    !,
    frame_node(F, FN),
    frame_node(G, GN),
    holder_held_(FN, GN, Holder, Held),
    (   Verb == affix,
        Holder = node(_, gripper),
        \+ ( Held = node(_, P), held_part_(W0, P) )
    ->  grasp_free_(W0)
    ;   true
    ),
    call(Update, W0, Holder, Held, W),
    frame_words(F, FW),
    frame_words(G, GW),
    Note = note("~s ~w ~s", [FW, Words, GW]),
    S = cell_state(W, Fr, Gr).
plan_(find_table, _, S, S, step([found("the table", HT)], none, S)) :-
    S = cell_state(W, _, _),
    world_table_z(W, TZ),
    xyzrpy_ht(xyzrpy(0, 0, TZ, 0, 0, 0), HT).
plan_(find(F), Ctx, S0, S, step([found(Words, HT)], none, S)) :-
    find_state_(F, Ctx, S0, S),
    S = cell_state(W, _, _),
    frame_node(F, FN),
    world_location(W, FN, HT),
    frame_words(F, Words).
plan_(assign(Label, Pose), _, cell_state(W0, Fr, G), S,
      step([note("~w assigned", [Label])], none, S)) :-
    world_assign(W0, Label, Pose, W),
    S = cell_state(W, Fr, G).
plan_(gripper(Verb, Units0), pctx(_, devices(R, _, _), _),
      cell_state(W, Fr, _), S, step(Notes, gripper(Verb, Units), S)) :-
    must_have_robot_(R),
    world_robot(W, Robot),
    gripper_width_units_(Robot, Units0, Units1, Notes0),
    gripper_units_(Verb, Units1, Units),
    gripper_range_(Robot, Units),
    (   Verb == close
    ->  gripper_arcs_(W, GArcs),         % (looked up once a close)
        (   closes_on_another_part_(GArcs, W)
        ->  grasp_free_(W)
        ;   true
        ),
        (   Units =:= 0
        ->  closed_grasps_(GArcs, W, W1)
        ;   W1 = W
        )
    ;   Verb == open
    ->  opened_releases_(W, W1, Falls)
    ;   W1 = W
    ),
    (   ( var(Falls) ; R == dry )        % (teach: its world may lag)
    ->  Notes = Notes0
    ;   append(Notes0, Falls, Notes)
    ),
    S = cell_state(W1, Fr, Units).

% An open lets go of what the gripper holds: the world model no longer
% moves the held part with the gripper (as `unfix the gripper from X`
% would; a later unfix of it changes nothing).  Thesis 5.6.1 keeps
% affixment explicit; an opened gripper that goes on carrying a part
% would be a world model that lies about the cell.  A part let go of
% more than 2 mm above what is below it (held_part_support/4) falls onto
% it, as it does in the cell: the world model moves it (and what is
% fixed to it) straight down by the gap, and Falls says so, one note a
% part (not on a teach dry run, whose world does not follow an
% unverified step).
opened_releases_(W0, W, Falls) :-
    gripper_arcs_(W0, Arcs),
    held_arcs_(Arcs, W0, Pairs),
    foldl(unfix_pair_, Pairs, W0, W1),
    foldl(falls_(W0), Pairs, Falls0, W1, W),
    exclude(==([]), Falls0, Falls).

falls_(W0, G-H, Fall, W1, W) :-
    H = node(_, P),
    held_part_support(W0, P, Gap, SW),
    (   Gap > 2
    ->  world_arc_between(W1, G, H, arc(N1, F1, t(L, _), F2, N2)),
        world_location(W1, G, WG),
        world_location(W1, H, WH0),
        NGap is -Gap,
        ht_trans(0, 0, NGap, Down),
        ht_compose(Down, WH0, WH),
        (   N1 == G
        ->  ht_inverse(WG, IG),
            ht_compose(IG, WH, HT)
        ;   ht_inverse(WH, IH),
            ht_compose(IH, WG, HT)
        ),
        world_update_arcs(W1, [], [arc(N1, F1, t(L, HT), F2, N2)], W),
        Fall = note("the ~w falls ~1f mm onto ~s as the gripper lets go",
                    [P, Gap, SW])
    ;   W = W1,
        Fall = []
    ).

% The G-H of each arc whose gripper end G is fixed and whose other end H
% is a frame of a part (one pass along the arcs, in their order).
held_arcs_([], _, []).
held_arcs_([arc(N1, F1, _, F2, N2)|Arcs], W0, Pairs) :-
    (   (   N1 = node(_, gripper), F1 == fixed
        ->  G = N1, H = N2
        ;   N2 = node(_, gripper), F2 == fixed
        ->  G = N2, H = N1
        ),
        H = node(_, P),
        P \== gripper, P \== robot,
        world_part_type(W0, P, _)
    ->  Pairs = [G-H|Pairs1]
    ;   Pairs = Pairs1
    ),
    held_arcs_(Arcs, W0, Pairs1).

unfix_pair_(G-H, W0, W) :-
    world_unfix(W0, G, H, W).

% A close at a frame of a part the gripper does not hold is a grasp.
% GArcs are the gripper's arcs in W (gripper_arcs_/2).
closes_on_another_part_(GArcs, W) :-
    held_part_in_(GArcs, W, Held),
    closed_on_in_(GArcs, W, _, node(_, P)),
    P \== Held,
    !.

% closed_on_in_(+GArcs, +W, -GripperNode, -PartNode): the gripper
% stands at (on, in) a frame of a part; GArcs the gripper's arcs in W.
closed_on_in_(Arcs, W, G, node(F, P)) :-
    member(arc(N1, _, t(Label, _), _, N2), Arcs),
    memberchk(Label, [at, on, in]),
    (   N1 = node(_, gripper), N2 = node(F, P), G = N1
    ;   N2 = node(_, gripper), N1 = node(F, P), G = N2
    ),
    P \== gripper,
    P \== robot,
    world_part_type(W, P, _).

% A full close at a frame of a part grasps it: the world model then
% moves the part with the gripper, as `affix the gripper to` it would (a
% later affix changes nothing).  A close to a set point (`close the
% gripper 20 units`) leaves affixment as it is.  An open lets go
% (opened_releases_/3).
closed_grasps_(GArcs, W0, W) :-
    (   closed_on_in_(GArcs, W0, G, N)
    ->  world_affix(W0, G, N, W)
    ;   W = W0
    ).

% what_words_(+What, -Words): the motion in words, for its error.
what_words_(what(move_to(F, Word, G)), What) :-
    frame_words(F, FW),
    frame_words(G, GW),
    format(string(What), "move ~s ~w ~s", [FW, Word, GW]).
what_words_(what(move_pose(F, xyzrpy(X, Y, Z, R, P, Yw))), What) :-
    frame_words(F, FW),
    format(string(What), "move ~s to xyzrpy(~1f, ~1f, ~1f, ~w, ~w, ~w) mm",
           [FW, X, Y, Z, R, P, Yw]).
what_words_(what(move_by(F)), What) :-
    frame_words(F, FW),
    format(string(What), "move ~s", [FW]).
what_words_(what(turn(Name, F)), What) :-
    frame_words(F, FW),
    format(string(What), "~w ~s", [Name, FW]).
what_words_(what(robot), "move the robot").

% run_(+Step, +Ctx, +S0, -Result): done(S), failed(E) or partial(E, S)
run_(step(Events, Device, S1), pctx(Port, devices(R, _, _), _), S0, Result) :-
    forall(member(E0, Events),
           ( step_event_(E0, E),
             port_emit(Port, E) )),
    device_(Device, Port, R, S0, S1, Result).

% A motion's step carries its task equation as the factors
% (equation_of(Factors)): the string (the port's equation(String)) is
% made when the step runs, so the steps of a command planned before its
% first byte do not each format theirs first (doc/repl.md, "Speed").
step_event_(equation_of(Factors), equation(Eq)) :-
    !,
    task_equation_string(Factors, Eq).
step_event_(E, E).

device_(none, _, _, _, S, done(S)).
device_(unverified, _, _, _, S, done(S)).
device_(_, _, dry, _, S, done(S)) :-        % teach: reported, not sent
    !.
device_(_, _, none, _, _, failed(error(tskmstr(no_robot), _))) :-
    !.
device_(Device, Port, R, cell_state(W0, Fr, G0), S1, Result) :-
    motion_device_(Device, R, Joints, G, Goal),
    !,
    S1 = cell_state(W1, _, _),
    world_robot(W0, Robot),
    world_joints(W0, Joints0),
    motion_call_(R, Port, W0, Goal, E),
    (   var(E)
    ->  Result = done(S1)
    ;   after_failed_move_(E, R, Robot, Joints0, Joints, W0, W1, Fr,
                           G0, G, Result)
    ).

% motion_device_(+Device, +R, -Joints, -G, -Goal): a device that moves
% the arm, the joints it ends at, and the goal that sends it (called
% with the link's port for the motion).
motion_device_(moveto(Joints, G), R, Joints, G, moveto_(R, Joints, G)).
motion_device_(path(Js, G), R, Joints, G, path_(R, Js, G)) :-
    last(Js, Joints).
motion_device_(phases(Phases, G), R, Joints, G, phases_(R, Phases, G)) :-
    last(Phases, Last),
    phase_end_(Last, Joints).

phase_end_(joint(J), J).
phase_end_(line(Js), J) :-
    last(Js, J).

% The phases of a motion in turn: a straight line as a path (MOVEL, or
% MOVETOs), a joint-interpolated travel as one MOVETO.
phases_(R, Phases, G, Port) :-
    forall(member(Ph, Phases), phase_(Ph, R, G, Port)).

phase_(joint(J), R, G, Port) :-
    moveto_(R, J, G, Port).
phase_(line(Js), R, G, Port) :-
    path_(R, Js, G, Port).

moveto_(R, Joints, G, Port) :-
    robot_moveto(R, Joints, G, [port(Port), checked(true)]).
path_(R, JointsList, G, Port) :-
    robot_send_path(R, JointsList, G, [port(Port)]).

% motion_call_(+R, +Port, +W0, +Goal, -E): run the motion call(Goal,
% LivePort), E unbound or what it raised.  While it runs the link is
% the thread's `executor_motion`, so that executor_interrupt/0 (Ctrl-C)
% sends STOP to it at once; the port is told the motion started (with
% the closures that stop it and say where the gripper is) and ended
% (port.pl: motion(Phase)); and the link's port is LivePort, which
% follows each sample of the stream in the world model (live_port_/3)
% before passing it on.
motion_call_(R, Port, W0, Goal, E) :-
    world_robot(W0, Robot),
    Box = live(W0, Robot, 0),
    live_begin_(W0),
    setup_call_cleanup(
        ( b_setval(executor_motion, R),
          port_emit(Port, motion(started(executor:stop_now_(R),
                                         executor:live_gripper_)))
        ),
        catch(call(Goal, executor:live_port_(Port, Box)), E, true),
        ( b_setval(executor_motion, none),
          port_emit(Port, motion(ended))
        )).

%   The port of the link during a motion: each sample of the stream
%   (live_joints/3) sets the motion's world model to the sampled joints
%   (what the gripper holds goes with it) and publishes the gripper's
%   pose (executor_live_pose/1) before the event goes on to Port.
live_port_(Port, Box, Event) :-
    (   Event = live_joints(Joints, G, Source)
    ->  catch(live_sample_(Box, Joints, G, Source), E,
              port_emit(Port, message(warning, E)))
    ;   true
    ),
    port_emit(Port, Event).

live_sample_(Box, Joints, G, Source) :-
    arg(1, Box, W0),
    arg(2, Box, Robot),
    world_at_joints_(W0, Robot, Joints, W),
    world_location(W, node(gripper, gripper), HT),
    arg(3, Box, N0),
    N is N0 + 1,
    nb_setarg(3, Box, N),
    get_time(Now),
    with_mutex(executor_live,
               ( retractall(live_pose_(_)),
                 assertz(live_pose_(live(Joints, G, HT, Now, Source, N))) )).

:- dynamic live_pose_/1, last_stop_/1.

%   gripper_ht_(+W, -HT): where the gripper is in W (world_location/3),
%   the last four worlds' kept by the world term itself (same_term/2; a
%   backtrackable global variable, nothing copied): a motion's target
%   check, the check of the next motion's start and the start of its
%   execution ask it of the same world.
gripper_ht_(W, HT) :-
    (   nb_current(executor_gripper_at, Last),
        member(W0-HT0, Last),
        same_term(W0, W)
    ->  HT = HT0
    ;   world_location(W, node(gripper, gripper), HT),
        (   nb_current(executor_gripper_at, Last0)
        ->  first_three_(Last0, Kept)
        ;   Kept = []
        ),
        b_setval(executor_gripper_at, [W-HT|Kept])
    ).

first_three_(L, F) :-
    (   L = [A, B, C|_]
    ->  F = [A, B, C]
    ;   F = L
    ).

%   The motion starts where the world model has the arm (N = 0).
live_begin_(W0) :-
    world_joints(W0, Joints),
    gripper_ht_(W0, HT),
    get_time(Now),
    with_mutex(executor_live,
               ( retractall(live_pose_(_)),
                 assertz(live_pose_(live(Joints, none, HT, Now, start,
                                         0))) )).

%!  executor_live_pose(-Pose) is semidet.
%
%   The world model's gripper as the stream of the motion running (or
%   of the last one) moved it, from any thread: Pose is
%   live(Joints, Gripper, GripperHT, Time, Source, N), Joints in
%   degrees, Gripper the opening (units), GripperHT the gripper frame in
%   the world model (mm), Time when it was set (get_time/1), Source
%   `stream` or `stopped`, N the number of samples of this motion so
%   far; before the first sample of a motion, where it started (Gripper
%   `none`, Source `start`, N 0).  Fails before the first motion.

executor_live_pose(Pose) :-
    with_mutex(executor_live, live_pose_(Pose0)),
    Pose = Pose0.

live_gripper_(HT) :-
    executor_live_pose(live(_, _, HT, _, _, _)).

%   The Stop closure of motion(started(Stop, _)): STOP at once, from
%   any thread (a typed `stop`, the cell view), the time it took kept;
%   Sent is sent, no_stop (a controller without STOP: nothing sent, the
%   motion runs to its end) or failed(E).
stop_now_(R) :-
    stop_now_(R, _).

stop_now_(R, Sent) :-
    get_time(T0),
    catch(robot_stop(R, Sent), E, Sent = failed(E)),
    get_time(T1),
    (   Sent == sent
    ->  last_stop_set_(stop(T0, T1))
    ;   true
    ).

last_stop_set_(Stop) :-
    with_mutex(executor_live,
               ( retractall(last_stop_(_)),
                 assertz(last_stop_(Stop)) )).

%!  executor_interrupt is det.
%
%   What Ctrl-C does (the launcher's SIGINT handler calls it): when the
%   thread runs a motion (a MOVETO or a path of a step), send `STOP` to
%   the controller at once (robot_stop/1: one line, ahead of anything
%   queued; nothing on a controller known to have no STOP), then raise
%   `interrupted`.  The step then waits until the arm has stopped
%   (robot_stop_settle/3) and the world model is set to where it is.
%   The time the STOP took to send is kept for the tests and the bench
%   (executor_last_stop/1).
%   @throws interrupted always

executor_interrupt :-
    (   nb_current(executor_motion, R),
        R = robot_link(_, _, _, _)
    ->  stop_now_(R)
    ;   true
    ),
    throw(interrupted).

%!  executor_last_stop(-Stop) is semidet.
%
%   stop(Asked, Sent): when a STOP was last asked for (Ctrl-C,
%   executor_interrupt/0, or the Stop closure of a motion event: a
%   typed `stop`) and when its line had been written (get_time/1).

executor_last_stop(Stop) :-
    with_mutex(executor_live, last_stop_(Stop0)),
    Stop = Stop0.
device_(gripper(Verb, Units), Port, R, _, S1, Result) :-
    (   Verb == open
    ->  Request = open(Units)
    ;   Request = close(Units)
    ),
    catch(robot_request(R, Request, ok, [port(Port), checked(true)]), E,
          true),
    (   var(E)
    ->  Result = done(S1)
    ;   refused_request_pose_(E, R),
        Result = failed(E)
    ).

% A gripper request the controller refused (ERROR 3 or 4: nothing moves)
% leaves the link waiting to hear where the arm is, as after any motion
% request: a MANIP tells it, so that the report after the failure says
% what the gripper holds and where it is, not that the motion was lost
% (a refused motion asks MANIP too, after_failed_move_/11).  A link
% that did not answer is not asked again.
refused_request_pose_(E, R) :-
    (   E = error(tskmstr(robot_error(_)), _),
        R = robot_link(_, _, _, _),
        \+ robot_link_pose_known(R)
    ->  catch(robot_manip(R, _, _), _, true)
    ;   true
    ).

affixment_(affix, world_affix, 'affixed to').
affixment_(unfix, world_unfix, 'unfixed from').

% holder_held_(+F, +G, -Holder, -Held): who carries whom in `affix F to G`
% and `unfix F from G`.  In English F is attached to G, so G holds F (the
% shaft of bolt1 affixed to hole1 goes with the plate; thesis 5.6.1: a
% tool part is attached to the target).  The gripper is never carried
% by the world, so `affix the gripper to X` makes X go with the gripper
% (5.6.1: the target incorporated into the tool, toolFtarget fixed).
holder_held_(F, G, F, G) :-
    F = node(_, gripper),
    !.
holder_held_(F, G, G, F).

turn_name_(z, roll).
turn_name_(y, pitch).
turn_name_(x, yaw).

% A finger gap in mm (open the gripper 30 mm; issue 13): the units the
% robot description's gripper(width(W0, W1), units(U0, U1)) gives for
% it, linear and rounded (excalibur: 0 to 80 mm is 0 to 100 units, 1.25
% units a mm), said in a note; a gap outside W0..W1 is refused naming
% it (doc/kinematics.md, "The gripper").
gripper_width_units_(Robot, width(Mm), Units, [Note]) :-
    !,
    robot_property(Robot, length_unit(LU)),
    (   LU == m
    ->  Width is Mm / 1000
    ;   Width = Mm
    ),
    (   catch(robot_gripper_units(Robot, Width, Units), _, fail)
    ->  robot_units_gripper(Robot, Units, Gap0),
        (   LU == m
        ->  Gap is Gap0 * 1000
        ;   Gap = Gap0
        ),
        mm_said_(Mm, MmS),
        Note = note("a finger gap of ~w mm: ~w gripper units (~1f mm)",
                    [MmS, Units, Gap])
    ;   robot_property(Robot, gripper(width(W0, W1), _))
    ->  (   LU == m
        ->  Lo is W0 * 1000, Hi is W1 * 1000
        ;   Lo = W0, Hi = W1
        ),
        mm_said_(Mm, MmS),
        throw(error(tskmstr(gripper_width_range(MmS, Lo, Hi)), _))
    ;   throw(error(tskmstr(bad_quantity(gripper_units(Mm, mm))), _))
    ).
gripper_width_units_(_, Units, Units, []).

% A gap converted from inches or cm, as said: rounded to a micrometre
% (3 inches is 76.2 mm, not 76.19999999999999); integers and round
% floats are as they were.
mm_said_(Mm, MmS) :-
    (   float(Mm)
    ->  MmS is round(Mm * 1.0e6) / 1.0e6
    ;   MmS = Mm
    ).

gripper_units_(open, full, 100) :- !.
gripper_units_(close, full, 0) :- !.
gripper_units_(_, N, N).

must_have_robot_(R) :-
    (   R == none
    ->  throw(error(tskmstr(no_robot), _))
    ;   true
    ).

% The gripper value against the robot's range, before anything is
% reported as device I/O.
gripper_range_(Robot, Units) :-
    (   current_predicate(safety:safety_gripper_value/3)
    ->  safety:safety_gripper_value(Robot, Units, Verdict),
        verdict_(Verdict)
    ;   robot_property(Robot, gripper(_, units(U0, U1))),
        integer(Units)
    ->  (   Units >= min(U0, U1),
            Units =< max(U0, U1)
        ->  true
        ;   throw(error(tskmstr(gripper_out_of_range(Units, U0, U1)), _))
        )
    ;   true
    ).

% After a lost motion, what the gripper held when the motion began (it
% was not let go: a lost motion sends no OPEN).
held_report_(Port, W) :-
    (   held_part_(W, Part)
    ->  port_note(Port, "the gripper held the ~w when the motion began",
                  [Part])
    ;   true
    ).

% opens_then_grasps_(+Body): the clause body opens the gripper before
% it moves a part (sets the held part down) or unfixes the gripper, and
% later grasps (affix of the gripper, a full close), with no unfix of
% the gripper between.  A call of another task ends the look (it is
% looked at when it is called).
opens_then_grasps_([G|Gs]) :-
    (   G == !
    ->  opens_then_grasps_(Gs)
    ;   body_action_(G, A)
    ->  (   A = gripper(open, _)
        ->  grasps_before_release_(Gs)
        ;   releases_(A)
        ->  fail
        ;   opens_then_grasps_(Gs)
        )
    ).

% A part moved (set down where the clause takes it), or the gripper
% unfixed.
releases_(A) :-
    A =.. [Name, F|_],
    sub_atom(Name, 0, _, _, move),
    \+ gripper_frame_(F),
    F \= f(robot, _),
    !.
releases_(unfix(F1, F2)) :-
    ( gripper_frame_(F1) ; gripper_frame_(F2) ),
    !.

grasps_before_release_([G|Gs]) :-
    (   G == !
    ->  grasps_before_release_(Gs)
    ;   body_action_(G, A)
    ->  (   grasp_action_(A)
        ->  true
        ;   A = unfix(F1, F2),
            ( gripper_frame_(F1) ; gripper_frame_(F2) )
        ->  fail
        ;   grasps_before_release_(Gs)
        )
    ).

body_action_(G, A) :-
    G \== !,
    catch(primitive_action(G, A), _, fail).

grasp_action_(affix(F1, F2)) :-
    ( gripper_frame_(F1) ; gripper_frame_(F2) ),
    !.
grasp_action_(gripper(close, U)) :-
    ( U == full ; U == 0 ),
    !.

gripper_frame_(F) :-
    compound(F),
    F = f(gripper, _).

% The gripper holds nothing, or a grasp is refused naming what it holds.
grasp_free_(W) :-
    (   current_predicate(safety:safety_grasp/2)
    ->  safety:safety_grasp(W, Verdict),
        verdict_(Verdict)
    ;   held_part_(W, Part)
    ->  throw(error(tskmstr(grasp_while_holding(Part)), _))
    ;   true
    ).

% The part carried by the gripper in W, if any (held_part_in_/3: among
% the gripper's arcs GArcs, gripper_arcs_/2).
held_part_(W, Part) :-
    gripper_arcs_(W, Arcs),
    held_part_in_(Arcs, W, Part).

held_part_in_(Arcs, W, Part) :-
    member(arc(N1, F1, _, F2, N2), Arcs),
    (   N1 = node(_, gripper), N2 = node(_, Part), F1-F2 == fixed-unfixed
    ;   N2 = node(_, gripper), N1 = node(_, Part), F1-F2 == unfixed-fixed
    ),
    Part \== gripper,
    Part \== robot,
    world_part_type(W, Part, _),
    !.

% gripper_arcs_(+W, -Arcs): the arcs at a frame of the gripper, in the
% order of world_arcs/2 (the only arcs held_part_/2, closed_on_in_/4 and
% opened_releases_/3 look at: each wants a gripper end), found through
% the world's index rather than by walking every arc of the world.
gripper_arcs_(W, Arcs) :-
    world_part_arcs(W, gripper, Arcs).

% part_support_(+W, +Part, -Support): where Part is, for `put it back`
% (session.pl): `held` (the gripper holds it), rests(Label, node(F, Y))
% (an arc on, in or at joins Part's own frame and the feature F of the
% part Y), table(X, Y) (it stands on the table, its frame at X, Y mm) or
% none.
part_support_(W, P, Support) :-
    (   held_part_(W, P)
    ->  Support = held
    ;   world_arc(W, arc(N1, _, t(L, _), _, N2)),
        memberchk(L, [on, in, at]),
        (   N1 == node(P, P)
        ->  Node = N2
        ;   N2 == node(P, P)
        ->  Node = N1
        ),
        Node = node(F, Y),
        Y \== P,
        Y \== world,
        world_part_type(W, Y, _)
    ->  Support = rests(L, node(F, Y))
    ;   world_query(W, on_table(P))
    ->  world_location(W, node(P, P), HT),
        ht_xyzrpy(HT, xyzrpy(X, Y, _, _, _, _)),
        Support = table(X, Y)
    ;   Support = none
    ).

% A goal frame another part already occupies, for a part set on it (to,
% onto, into; the gripper goes to what stands on a frame to grasp it):
% refused before planning.
goal_free_(cell_state(W, _, _), F, _Conj, G) :-
    frame_part(F, Moving),
    (   Moving \== gripper,
        current_predicate(safety:safety_goal_free/4)
    ->  frame_node(G, GN),
        safety:safety_goal_free(W, GN, Moving, Verdict),
        verdict_(Verdict)
    ;   true
    ).

verdict_(ok) :- !.
verdict_(refused(Reason)) :-
    throw(error(tskmstr(unsafe(Reason)), _)).

% One motion: equation and joints solved, checked (limits, gripper,
% geometry); the step carries the equation to report when it runs.
motion_(What, Primitive, Grip0, Grasp, Path,
        pctx(_, devices(R, _, _), XOpts), cell_state(W0, Fr, G0), S,
        step([equation_of(Factors)], Device, S)) :-
    must_have_robot_(R),
    world_robot(W0, Robot),
    catch(( world_move(W0, Primitive, move(Factors, _T6, Joints), W1),
            robot_check_joints(Robot, Joints)
          ),
          error(tskmstr(Why), _),
          ( what_words_(What, Words),
            throw(error(tskmstr(cannot(Words, Why)), _)) )),
    (   Grip0 == keep
    ->  G = G0
    ;   G = Grip0,
        gripper_range_(Robot, G)
    ),
    safe_pose_(W1, Grasp, What),
    default_path_(Path, XOpts, W0, What, Grasp, Path1),
    path_(Path1, R, Robot, W0, W1, Joints, G, Grasp, What, Device),
    S = cell_state(W1, Fr, G).

% path_(+Path, +R, +Robot, +W0, +W1, +Joints, +G, +Target, +What,
%       -Device): the way from the arm's joints in W0 to Joints, every
% waypoint (line) or sample of the sweep (sweep) checked by the geometry
% of safety.pl as the target is (the target's options: grasp or insert).
% A line is sent as a path (MOVEL, or MOVETOs to a controller without
% it); a sweep as one MOVETO.  Teach mode (`dry`) checks nothing here.
path_(_, dry, _, _, _, Joints, G, _, _, moveto(Joints, G)) :-
    !.
path_(Path, _, Robot, W0, _W1, Joints, G, Target, What, Device) :-
    world_joints(W0, Joints0),
    path_options_(Path, W0, Target, Options, G0),
    (   var(G0)                 % (path_options_/5 located it already)
    ->  world_location(W0, node(gripper, gripper), _)
    ;   true
    ),
    catch(path_plan_(Path, Robot, Joints0, Joints, Options, Device0),
          error(tskmstr(path_refused(K, At, Reason)), _),
          ( what_words_(What, Words),
            (   Reason = check(refused(Unsafe))
            ->  Why = path_unsafe(K, At, Unsafe)
            ;   Why = path_refused(K, At, Reason)
            ),
            throw(error(tskmstr(cannot(Words, Why)), _))
          )),
    (   Device0 = path(Js)
    ->  Device = path(Js, G)
    ;   Device0 = phases(Phases)
    ->  Device = phases(Phases, G)
    ;   Device = moveto(Joints, G)
    ).

% The target's joints were checked against the limits when its
% equation was solved (motion_/9), and the start is where the arm is.
path_plan_(sweep, Robot, Joints0, Joints, Options, moveto) :-
    joint_sweep_check(Robot, Joints0, Joints, [checked(true)|Options]).
path_plan_(line, Robot, Joints0, Joints, Options, path(Js)) :-
    robot_fk_tool(Robot, Joints, G1),
    cartesian_path(Robot, Joints0, G1, Options, Waypoints),
    maplist(waypoint_joints_, Waypoints, Js).
path_plan_(phases(Depart, Approach), Robot, Joints0, Joints, Options,
           Device) :-
    robot_fk_tool(Robot, Joints0, G0),
    robot_fk_tool(Robot, Joints, G1),
    ht_distance(G0, G1, D),
    (   D =< Depart + Approach + 0.5    % no travel of half a mm
    ->  path_plan_(line, Robot, Joints0, Joints, Options, Device)
    ;   (   Depart > 0
        ->  backed_off_(G0, Depart, GPost),
            cartesian_path(Robot, Joints0, GPost, Options, Ws1),
            maplist(waypoint_joints_, Ws1, Js1),
            last(Js1, JPost),
            Out = [line(Js1)]
        ;   JPost = Joints0,
            Out = []
        ),
        (   Approach > 0
        ->  backed_off_(G1, Approach, GPre),
            robot_tool_t6(Robot, GPre, T6Pre),
            catch(robot_ik_nearest(Robot, T6Pre, Joints, JPre),
                  error(tskmstr(_), _),
                  throw(error(tskmstr(path_refused(sweep, at(0, 1.0),
                                                   out_of_reach)), _))),
            joint_sweep_check(Robot, JPost, JPre, Options),
            cartesian_path(Robot, JPre, G1, Options, Ws2),
            maplist(waypoint_joints_, Ws2, Js2),
            append(Out, [joint(JPre), line(Js2)], Phases)
        ;   joint_sweep_check(Robot, JPost, Joints, Options),
            append(Out, [joint(Joints)], Phases)
        ),
        Device = phases(Phases)
    ).

waypoint_joints_(waypoint(_, J, _), J).

% G backed off Mm along its own approach axis (the gripper's z, into
% the part): the pose Mm before an approach ends, or after a depart
% starts; its orientation kept.
backed_off_(ht(N, O, v(Ax, Ay, Az), v(X, Y, Z)), Mm,
            ht(N, O, v(Ax, Ay, Az), v(X1, Y1, Z1))) :-
    X1 is X - Mm * Ax,
    Y1 is Y - Mm * Ay,
    Z1 is Z - Mm * Az.

% default_path_(+Path0, +Options, +W0, +What, +Target, -Path): the cell
% file's motion defaults per verb (doc/world.md, motion_default/3; the
% executor's option motion_defaults(List) of cell_motion_default/4's
% answers default(Verb, Phase, Path)) for a motion the sentence did not
% make straight: phases(Depart, Approach), the millimetres at its start
% and at its end that go in a straight line (0: none), or `line` for
% straight(all), or the sweep unchanged.  Each phase is looked up for
% the verbs of the tasks the motion is in, innermost first (the option
% task_verbs(Verbs), from the interpreter's within(Verbs, Action)), then
% the primitive's own verb (move, turn): the first verb with a default
% for the phase gives it.  The approach phase applies only when the
% motion ends at a grasp or where a held part is released, the depart
% phase only to the first motion after a grasp or a release.
default_path_(line, _, _, _, _, line) :-
    !.
default_path_(sweep, Options, W0, What, Target, Path) :-
    option(motion_defaults(Defaults), Options),
    Defaults \== [],
    !,
    option(task_verbs(Verbs0), Options, []),
    what_verb_(What, Own),
    append(Verbs0, [Own], Verbs),
    % (the verbs' defaults first: a verb with none for a phase needs no
    % look at the world for it)
    (   verb_default_(Verbs, depart, Defaults, DPath0),
        depart_verb_(W0, What, _)
    ->  DPath = DPath0
    ;   DPath = joint
    ),
    (   verb_default_(Verbs, approach, Defaults, APath0),
        approach_verb_(W0, What, Target, _)
    ->  APath = APath0
    ;   APath = joint
    ),
    (   verb_default_(Verbs, travel, Defaults, straight(_))
    ->  Path = line
    ;   ( DPath = straight(all) ; APath = straight(all) )
    ->  Path = line
    ;   phase_mm_(DPath, Dm),
        phase_mm_(APath, Am),
        (   Dm =:= 0, Am =:= 0
        ->  Path = sweep
        ;   Path = phases(Dm, Am)
        )
    ).
default_path_(Path, _, _, _, _, Path).

% The default for Phase of the first of Verbs that has one.
verb_default_(Verbs, Phase, Defaults, Path) :-
    member(V, Verbs),
    memberchk(default(V, Phase, Path), Defaults),
    !.

% The verb of the primitive a motion is: a turn, or a move.
what_verb_(what(turn(_, _)), turn) :-
    !.
what_verb_(_, move).

phase_mm_(joint, 0).
phase_mm_(straight(Mm), Mm) :-
    number(Mm).

% The frame a motion moves away from its start: a turn, which keeps
% the frame where it is, departs from nothing.
what_frame_(what(move_to(F, _, _)), F).
what_frame_(what(move_pose(F, _)), F).
what_frame_(what(move_by(F)), F).

% approach_verb_(+W0, +What, +Target, -Verb): the motion ends at a
% grasp (the gripper to a frame of a part it does not hold) or at the
% place a held part is released (the part moved to, onto or into a
% frame).
approach_verb_(W0, What, Target, Verb) :-
    What = what(move_to(F, _, _)),
    frame_part(F, P),
    (   P == gripper
    ->  target_options_(W0, Target, Opts),
        memberchk(grasp(_), Opts),
        Verb = grasp
    ;   held_part_(W0, P)
    ->  Verb = release
    ).

% depart_verb_(+W0, +What, -Verb): the motion starts where the gripper
% grasped a part (it holds it, and the part still stands where it was:
% an arc to something the gripper does not carry) or where it let one
% go (nothing held, the gripper still at a frame of a part).  The first
% motion cuts those arcs (world_isolate_tool/2), so only it departs.
depart_verb_(W0, What, Verb) :-
    what_frame_(What, F),
    frame_part(F, P),
    (   held_part_(W0, Held)
    ->  ( P == gripper ; P == Held ),
        catch(world_tool_assembly(W0, Assembly), error(tskmstr(_), _),
              fail),
        world_arc(W0, arc(N1, _, t(L, _), _, N2)),
        memberchk(L, [at, on, in]),
        (   N1 = node(_, Held), N2 = node(_, Q), Other = N2
        ;   N2 = node(_, Held), N1 = node(_, Q), Other = N1
        ),
        Q \== Held,
        Q \== gripper,
        \+ world_tool_path(Assembly, Other, _),
        !,
        Verb = grasp
    ;   P == gripper,
        world_arc(W0, arc(N1, unfixed, t(L, _), unfixed, N2)),
        memberchk(L, [at, on, in]),
        (   N1 = node(_, gripper), N2 = node(_, Q)
        ;   N2 = node(_, gripper), N1 = node(_, Q)
        ),
        Q \== gripper,
        world_part_type(W0, Q, _),
        !,
        Verb = release
    ).

%   The sweep's samples are first given the scene's quick bound test in
%   one foreign call (sweep_test(Test), joint_sweep_check/4): a sample
%   it shows clear is one safety_scene_pose/3 gives `ok`, and so
%   path_check_/5 too; the others are checked here as before.
%   G0 is where the gripper is in W0 (unbound without safety.pl).
path_options_(Path, W0, Target, Options, G0) :-
    current_predicate(safety:safety_scene/3),
    !,
    target_options_(W0, Target, Opts),
    scene_path_options_(Path, W0, Opts, Options, G0).
path_options_(_, _, _, [], _).

% The check options of a way in W0 whose end is checked with the target
% options Opts (grasp(P), insert(P) or none).
scene_path_options_(Path, W0, Opts, [check(path_check_(Scene, Start, Graze)),
                                     sweep_test(Test)], G0) :-
    safety:safety_scene(W0, Opts, Scene),
    safety:safety_scene_sweep_test(Scene, Test),
    gripper_ht_(W0, G0),
    safety:safety_scene_pose(Scene, G0, Start),
    graze_(Path, Graze).

%   How deep a held part may graze another part on the way: on the
%   joint arc of an ordinary MOVETO a part lifted off its support dips
%   into it by a millimetre or two before it rises (the bolts of the
%   teach dialogue leaving the pallet); that is not refused, as long as
%   no via point or straight depart replaces such arcs (doc/kinematics.md
%   "Paths in the planner").  The gripper, and anything below the table,
%   are checked strictly; a straight line is checked strictly.
graze_(sweep, 3.0).
graze_(line, 0.0).
graze_(phases(_, _), 3.0).

%   The check closure of kinematics_path: ok, or refused(Reason) of
%   safety.pl.  Where the motion starts in an overlap (a held bolt
%   still in its pallet slot, lifted out), the same overlap no deeper
%   than at the start is the motion leaving it, not a collision.
path_check_(Scene, Start, Graze, G, Verdict) :-
    safety:safety_scene_pose(Scene, G, Verdict0),
    (   Verdict0 = refused(R),
        (   Start = refused(R0),
            leaving_(R0, R)
        ;   R = inside(part(_), _, D),
            D =< Graze
        )
    ->  Verdict = ok
    ;   Verdict = Verdict0
    ).

leaving_(inside(What, Part, D0), inside(What, Part, D)) :-
    D =< D0 + 0.01.
leaving_(below_table(What, D0), below_table(What, D)) :-
    D =< D0 + 0.01.

% The geometry of the target (safety.pl): the gripper and what it
% holds above the table and outside every other part, except the part
% being grasped (a move of the gripper to a part's frame) or the part a
% held part goes into.
safe_pose_(W1, Target, What) :-
    (   current_predicate(safety:safety_pose/4)
    ->  gripper_ht_(W1, GHT),
        target_options_(W1, Target, Opts),
        safety:safety_pose(W1, GHT, Opts, Verdict),
        (   Verdict = refused(Reason)
        ->  what_words_(What, Words),
            throw(error(tskmstr(cannot(Words, unsafe(Reason))), _))
        ;   true
        )
    ;   true
    ).

target_options_(W, target(Conj, G), Opts) :-
    frame_part(G, P),
    \+ memberchk(P, [world, gripper]),
    world_part_type(W, P, _),
    !,
    (   Conj == in
    ->  Opts = [insert(P)]
    ;   held_part_(W, P)
    ->  Opts = []
    ;   Opts = [grasp(P)]
    ).
target_options_(_, _, []).

% The link failed after the command may have gone out: believe the
% controller (the recovery gives a result term, it does not throw).
% Nothing was sent when the joints were refused.
after_failed_move_(E, R, Robot, Joints0, Joints, W0, W1, Fr, G0, G, Result) :-
    (   E = error(tskmstr(out_of_joint_range(_, _, _, _)), _)
    ->  Result = failed(E)
    ;   E == interrupted
    ->  stopped_(R, Robot, W0, Fr, Result)
    ;   E = error(tskmstr(robot_stopped(_, state(Units, GNow))), _)
    ->  robot_units_joints(Robot, Units, Now),
        world_at_joints_(W0, Robot, Now, Ws),
        Result = partial(error(tskmstr(motion_stopped(Now)), _),
                         cell_state(Ws, Fr, GNow))
    ;   catch(robot_manip(R, Now, GNow), _, fail)
    ->  (   joints_close_(Now, Joints), GNow =:= G
        ->  Result = partial(E, cell_state(W1, Fr, G))
        ;   joints_close_(Now, Joints0), GNow =:= G0
        ->  Result = failed(E)
        ;   world_at_joints_(W0, Robot, Now, Ws),
            Result = partial(E, cell_state(Ws, Fr, GNow))
        )
    ;   Result = partial(error(tskmstr(robot_state_unknown(E)), _),
                         cell_state(W0, Fr, G0))
    ).

% The world model with the arm at Joints (what it holds stays held).
world_at_joints_(W0, Robot, Joints, W) :-
    world_isolate_tool(W0, Wi),
    robot_fk(Robot, Joints, T6r),
    robot_ht_mm(Robot, T6r, T6),
    world_set_t6(Wi, T6, Joints, W).

% Ctrl-C during a motion (executor_interrupt/0 sent STOP): wait for the
% arm to stop and believe the controller.  The step is partial: the
% command ends there, and the next one plans from where the arm is.
stopped_(R, Robot, W0, Fr, Result) :-
    catch(robot_stop_settle(R, Now, GNow), E2, true),
    (   var(E2)
    ->  world_at_joints_(W0, Robot, Now, Ws),
        Result = partial(error(tskmstr(motion_stopped(Now)), _),
                         cell_state(Ws, Fr, GNow))
    ;   Result = partial(error(tskmstr(robot_state_unknown(E2)), _),
                         cell_state(W0, Fr, _))
    ).

% find the gripper (or a frame on it) after a motion whose end the link
% did not see: ask the controller (MANIP); when it does not answer, say
% that the pose is not known rather than the planned one.
find_state_(F, pctx(_, devices(R, _, _), _), S0, S) :-
    R = robot_link(_, _, _, _),
    frame_node(F, node(_, gripper)),
    \+ robot_link_pose_known(R),
    !,
    S0 = cell_state(W0, Fr, _),
    world_robot(W0, Robot),
    (   catch(robot_manip(R, Now, GNow), _, fail)
    ->  world_at_joints_(W0, Robot, Now, W),
        S = cell_state(W, Fr, GNow)
    ;   throw(error(tskmstr(gripper_pose_unknown), _))
    ).
find_state_(_, _, S, S).

joints_close_(A, B) :-
    maplist([X, Y]>>(abs(X - Y) =< 0.05), A, B).

%!  reverse_steps(+Ctx, +Done, +SNow, -Steps) is det.
%
%   The steps that take the arm back along the reverse of the executed
%   steps Done (`done(N, Step, StateBefore)`, in the order they ran),
%   from the state SNow: each motion back to the joints and gripper
%   before it, each gripper request back to the opening before it,
%   each checked against the limits and the gripper range.  The last
%   step's state is the state before the first step.
%
%   @error tskmstr(cannot_undo(pose_unknown)) when where the arm is is
%   not known (a lost motion, until reconnect);
%   tskmstr(cannot_undo(fell(Part, Gap, Surface))) for an open that let
%   a held part fall (opened_releases_/3); the errors of the limit
%   and gripper checks when a way back is refused.

reverse_steps(pctx(_, devices(R, _, _), _), Done, SNow, Steps) :-
    must_have_robot_(R),
    must_know_pose_(R),
    done_after_(Done, SNow, Pairs),
    reverse(Pairs, Rev),
    foldl(reverse_step_, Rev, Steps0, []),
    exclude(==(skip), Steps0, Steps).

% The way back starts where the arm is: after a motion whose end the
% link did not see (a lost link, a lost reply) that is not known until
% the controller says it (reconnect, a MANIP), and nothing is planned.
must_know_pose_(R) :-
    (   R = robot_link(_, _, _, _),
        \+ robot_link_pose_known(R)
    ->  throw(error(tskmstr(cannot_undo(pose_unknown)), _))
    ;   true
    ).

% Each executed step with the state after it: the state before the next
% one, SNow after the last.
done_after_([], _, []).
done_after_([D|Ds], SNow, [D-SAfter|Ps]) :-
    (   Ds = [done(_, _, SAfter)|_]
    ->  true
    ;   SAfter = SNow
    ),
    done_after_(Ds, SNow, Ps).

reverse_step_(done(N, step(_, Device, _), SBefore)-SAfter, [Step|T], T) :-
    SBefore = cell_state(W, _, G),
    world_robot(W, Robot),
    (   (   Device = moveto(_, _)
        ;   Device = path(_, _)
        ;   Device = phases(_, _)
        )
    ->  world_joints(W, J),
        robot_check_joints(Robot, J),
        gripper_range_(Robot, G),
        reverse_motion_(Device, J, G, W, SAfter, Back),
        Step = step([note("undo: the arm back to where it was before \c
                           step ~d", [N])], Back, SBefore)
    ;   Device = gripper(_, After)
    ->  gripper_range_(Robot, G),
        (   G > After
        ->  V = open
        ;   V = close,
            must_not_have_fallen_(W)
        ),
        Step = step([], gripper(V, G), SBefore)
    ;   Step = step([], none, SBefore)
    ).

% An open that let a held part fall onto what was below it
% (opened_releases_/3) cannot be taken back by closing the gripper: the
% part is no longer between the fingers.
must_not_have_fallen_(W) :-
    (   held_part_(W, P),
        held_part_support(W, P, Gap, SW),
        Gap > 2
    ->  throw(error(tskmstr(cannot_undo(fell(P, Gap, SW))), _))
    ;   true
    ).

% reverse_motion_(+Device, +J, +G, +WB, +SAfter, -Back): the way back to the
% joints J (opening G) of a motion that ended where the arm is in
% SAfter: a straight line (a path, the lines of phases) back along its
% own waypoints, so the way back is the way it came (checked when it was
% planned, the same parts held); a joint-interpolated travel as one
% MOVETO.  A motion the arm did not finish (stopped, failed: it is not
% at the motion's end) goes back to J as one MOVETO.
reverse_motion_(Device, J, G, WB, cell_state(WA, _, _), Back) :-
    (   Device = path(Js, _),
        world_joints(WA, JA),
        last(Js, JEnd),
        joints_close_(JA, JEnd)
    ->  reverse_line_(Js, J, RJs),
        Back = path(RJs, G)
    ;   Device = phases(Phases, _),
        world_joints(WA, JA),
        motion_device_(Device, none, JEnd, _, _),
        joints_close_(JA, JEnd)
    ->  reverse_phases_(Phases, J, [], RPhases),
        Back = phases(RPhases, G)
    ;   world_joints(WA, JA),
        stopped_back_(Device, J, JA, Back0)
    ->  Back0 =.. [Kind, Way],
        Back =.. [Kind, Way, G]
    ;   back_sweep_checked_(WA, WB, J),
        Back = moveto(J, G)
    ).

% A way back that is none of the ways the command went (the arm is on
% none of its segments: moved after a stop, then reconnect) is one
% MOVETO, its sweep checked in the world as it is now as a planned
% MOVETO's is (the table, the parts; the part the gripper was at before,
% in WB, may be reached at its grasp features).
back_sweep_checked_(WA, WB, J) :-
    (   current_predicate(safety:safety_scene/3)
    ->  world_robot(WA, Robot),
        world_joints(WA, JA),
        gripper_arcs_(WB, GArcs),
        (   closed_on_in_(GArcs, WB, _, node(_, P)),
            \+ held_part_(WB, P)
        ->  Opts = [grasp(P)]
        ;   Opts = []
        ),
        scene_path_options_(sweep, WA, Opts, Options, _),
        catch(path_plan_(sweep, Robot, JA, J, Options, _),
              error(tskmstr(path_refused(K, At, Reason)), _),
              ( (   Reason = check(refused(Unsafe))
                ->  Why = path_unsafe(K, At, Unsafe)
                ;   Why = path_refused(K, At, Reason)
                ),
                throw(error(tskmstr(cannot("move the arm back (undo)",
                                           Why)), _)) ))
    ;   true
    ).

% stopped_back_(+Device, +S, +P, -Back): a motion from S the arm stopped
% on at P (Ctrl-C, stop: the controller brakes on the segment it is on),
% back along the part of its way it did: path(Js) or phases(Phases)
% without the gripper.  Fails when P is on none of its segments (joint
% space: the controller interpolates each segment in the joints).
stopped_back_(path(Js, _), S, P, path(RJs)) :-
    line_back_(Js, S, P, RJs).
stopped_back_(phases(Phases, _), S, P, phases(RPhases)) :-
    phases_back_(Phases, S, P, [], RPhases).
stopped_back_(moveto(J1, _), S, P, moveto(S)) :-
    on_segment_(S, J1, P).

% The line Js from S, stopped at P on the segment that ends at its K-th
% waypoint: back to the waypoints before it, in reverse, then S.
line_back_(Js, S, P, RJs) :-
    line_back_(Js, S, P, [S], RJs).

line_back_([W|Ws], A, P, Behind, RJs) :-
    (   on_segment_(A, W, P)
    ->  RJs = Behind
    ;   line_back_(Ws, W, P, [W|Behind], RJs)
    ).

% The phase P is on reversed from P, then each phase before it reversed
% whole (each starts where the one before it ended, the first at S).
phases_back_([Ph|Phs], S, P, Acc, R) :-
    (   Ph = joint(JEnd)
    ->  (   on_segment_(S, JEnd, P)
        ->  R = [joint(S)|Acc]
        ;   phases_back_(Phs, JEnd, P, [joint(S)|Acc], R)
        )
    ;   Ph = line(Js),
        last(Js, JEnd),
        (   line_back_(Js, S, P, RJs)
        ->  R = [line(RJs)|Acc]
        ;   reverse_line_(Js, S, Back),
            phases_back_(Phs, JEnd, P, [line(Back)|Acc], R)
        )
    ).

% P is on the joint-space segment from A to B (within 0.05 degree a
% joint of the nearest point of it).
on_segment_(A, B, P) :-
    foldl([Ai, Bi, Pi, N0-D0, N-D]>>( N is N0 + (Pi - Ai) * (Bi - Ai),
                                      D is D0 + (Bi - Ai) ** 2 ),
          A, B, P, 0-0, Num-Den),
    (   Den =:= 0
    ->  T = 0
    ;   T is max(0, min(1, Num / Den))
    ),
    maplist([Ai, Bi, Pi]>>( abs(Pi - (Ai + T * (Bi - Ai))) =< 0.05 ),
            A, B, P).

% The waypoints Js of a line that started at S, walked from its end
% back to S.
reverse_line_(Js, S, RJs) :-
    append(Init, [_], Js),
    reverse(Init, RInit),
    append(RInit, [S], RJs).

% reverse_phases_(+Phases, +Start, +Acc, -Reversed): each phase, which
% starts where the one before ended (the first at Start), reversed, in
% the reverse order.
reverse_phases_([], _, Acc, Acc).
reverse_phases_([Ph|Phs], S, Acc, R) :-
    (   Ph = joint(JEnd)
    ->  Back = joint(S)
    ;   Ph = line(Js),
        last(Js, JEnd),
        reverse_line_(Js, S, RJs),
        Back = line(RJs)
    ),
    reverse_phases_(Phs, JEnd, [Back|Acc], R).

% within_extent_(+Action, +State): the distances of a motion are within
% the cell's extent, checked before anything else (frames, IK, device
% I/O), in teach mode too.  The extent is twice the arm's reach: no two
% points the arm reaches are farther apart, and none is farther from
% its base (a moved frame is carried by the gripper, so it moves as far
% as the gripper does).  Issue 17: `move the gripper 99999 mm up` went
% to the IK.
within_extent_(Action, cell_state(W, _, _)) :-
    (   extent_distance_(Action, What, D),
        world_robot(W, Robot),
        Robot \== none,
        arm_reach(Robot, Base, Reach)
    ->  Extent is 2 * Reach,
        (   squares_fit_(What, Base, D)
        ->  distance_from_(What, Base, D, Dist)
        ;   Dist = far
        ),
        (   number(Dist),
            Dist =< Extent
        ->  true
        ;   throw(error(tskmstr(beyond_extent(What, Dist, Extent)), _))
        )
    ;   true
    ).

extent_distance_(move_by(_, V), move_by(V), V).
extent_distance_(move_pose(_, xyzrpy(X, Y, Z, _, _, _), _),
                 pose(X, Y, Z), v(X, Y, Z)).

% The distance is computed only when its squares fit in a float; a
% larger coordinate is far beyond any cell.
squares_fit_(What, v(Bx, By, Bz), v(X, Y, Z)) :-
    (   What = move_by(_)
    ->  Ds = [X, Y, Z]
    ;   Ds = [X-Bx, Y-By, Z-Bz]
    ),
    forall(member(E, Ds), abs(E) =< 1.0e150).

distance_from_(move_by(_), _, v(X, Y, Z), D) :-
    D is sqrt(X*X + Y*Y + Z*Z).
distance_from_(pose(_, _, _), v(Bx, By, Bz), v(X, Y, Z), D) :-
    D is sqrt((X-Bx)**2 + (Y-By)**2 + (Z-Bz)**2).

%!  arm_reach(+Robot, -Base, -Reach) is det.
%
%   Base the robot base's origin in the world (v(X, Y, Z), mm) and Reach
%   (mm) the farthest the tool frame can be from it: the sum of the
%   link lengths of the DH table (each |d| + |a|) and the tool's offset.

arm_reach(Robot, v(Bx, By, Bz), Reach) :-
    robot_property(Robot, dh(DH)),
    robot_property(Robot, base(ht(_, _, _, v(Bx, By, Bz)))),
    robot_property(Robot, tool(ht(_, _, _, v(Tx, Ty, Tz)))),
    foldl(link_length_, DH, 0, Links),
    Reach is Links + sqrt(Tx*Tx + Ty*Ty + Tz*Tz).

link_length_(dh(_, _, D, A, _), R0, R) :-
    R is R0 + abs(D) + abs(A).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(beyond_extent(What, Dist, Extent)), _)) -->
    extent_what_(What),
    (   { Dist == far }
    ->  { extent_how_(What, far, How) },
        [ ' is ~w the cell\'s extent'-[How] ]
    ;   { extent_how_(What, near, How) },
        [ ' is ~1f mm ~w, beyond the cell\'s extent'-[Dist, How] ]
    ),
    [ ' (~0f mm: twice the arm\'s reach); nothing was sent'-[Extent] ].

prolog:message(error(tskmstr(cannot_undo(fell(P, Gap, SW))), _)) -->
    [ 'the ~w fell ~1f mm onto ~s when the gripper let go: closing the \c
       gripper would not take it back; pick it up again'-[P, Gap, SW] ].
prolog:message(error(tskmstr(cannot_undo(pose_unknown)), _)) -->
    [ 'where the arm is is not known (the last motion was lost): \c
       type reconnect first (the arm taken from the controller), then \c
       undo' ].
prolog:message(error(tskmstr(cannot(What, Why)), _)) -->
    [ 'Cannot ~s: '-[What] ],
    '$messages':translate_message(error(tskmstr(Why), _)).
prolog:message(error(tskmstr(path_unsafe(K, at(I, S), Reason)), _)) -->
    { Pc is round(S * 100),
      path_words_(K, Words)
    },
    [ '~w '-[Words] ],
    safety:safety_message(Reason),
    [ ' at ~d% of the way (waypoint ~d)'-[Pc, I] ].
prolog:message(error(tskmstr(motion_stopped(Joints)), _)) -->
    { maplist([J, T]>>format(atom(T), "~2f", [J]), Joints, Ts),
      atomic_list_concat(Ts, ' ', Text)
    },
    [ 'The motion was stopped; the arm is at joints ~w (degrees)'-[Text] ].
prolog:message(error(tskmstr(gripper_pose_unknown), _)) -->
    [ 'Where the gripper is is not known: a motion was lost and the \c
       controller does not answer (type `reconnect` when it is back)' ].

extent_what_(move_by(v(X, Y, Z))) -->
    { maplist(shown_number_(1), [X, Y, Z], [Xs, Ys, Zs]) },
    [ 'A move by (~s, ~s, ~s) mm'-[Xs, Ys, Zs] ].
extent_what_(pose(X, Y, Z)) -->
    { maplist([M, I]>>(I is M / 25.4), [X, Y, Z], Is),
      maplist(shown_number_(2), Is, [Xs, Ys, Zs]) },
    [ 'The position x ~s y ~s z ~s in'-[Xs, Ys, Zs] ].

% shown_number_(+Digits, +X, -String): fixed point, or in exponent form
% when X is too large to be read that way.
shown_number_(Digits, X, S) :-
    (   abs(X) < 1.0e9
    ->  format(string(S), "~*f", [Digits, X])
    ;   format(string(S), "~3e", [X])
    ).

% extent_how_(+What, +Far, -Words): far when the distance was not
% computed (a coordinate alone is beyond the extent).
extent_how_(move_by(_), near, long).
extent_how_(pose(_, _, _), near, 'from the robot\'s base').
extent_how_(move_by(_), far, 'longer than').
extent_how_(pose(_, _, _), far, 'farther from the robot\'s base than').

prolog:message(error(tskmstr(no_robot), _)) -->
    [ 'No robot controller is connected' ].
prolog:message(error(tskmstr(upright_not_part(V)), _)) -->
    [ '\'upright\' is said of a part placed or picked up (the parts \c
       always stand upright); I cannot ~w anything upright otherwise: \c
       nothing was done'-[V] ].
prolog:message(error(tskmstr(gripper_into(F, P, What, Wx-Wy)), _)) -->
    (   { F == P ; F == top }
    ->  { format(string(Where), "the ~w", [P]) }
    ;   { format(string(Where), "the ~w of the ~w", [F, P]) }
    ),
    (   { What = hole(D) }
    ->  [ 'The gripper cannot go into ~s: its box, ~w by ~w mm, does not \c
           fit the hole there (~w mm across); say onto, to or above \c
           it'-[Where, Wx, Wy, D] ]
    ;   [ 'The gripper cannot go into ~s: the ~w is solid there, nothing \c
           the gripper\'s box (~w by ~w mm) fits into; say onto, to or \c
           above it'-[Where, P, Wx, Wy] ]
    ).
prolog:message(error(tskmstr(gripper_width_range(Mm, Lo, Hi)), _)) -->
    [ 'The gripper\'s fingers open from ~w to ~w mm apart: ~w mm is out \c
       of range (nothing sent)'-[Lo, Hi, Mm] ].
prolog:message(error(tskmstr(gripper_out_of_range(U, U0, U1)), _)) -->
    [ 'The gripper opens from ~w to ~w units: ~w is out of range \c
       (nothing sent)'-[U0, U1, U] ].
prolog:message(error(tskmstr(grasp_while_holding(Part)), _)) -->
    [ 'the gripper already holds the ~w: a grasp is refused'-[Part] ].
prolog:message(error(tskmstr(unsafe(Reason)), _)) -->
    { \+ current_predicate(safety:safety_message//1) },
    [ 'refused: ~p'-[Reason] ].
prolog:message(error(tskmstr(robot_state_unknown(E)), _)) -->
    [ 'The robot did not answer after a motion command; where it is \c
       is not known.  The cause: ' ],
    '$messages':translate_message(E),
    [ nl, 'When the controller is back, type `reconnect`' ].

path_words_(line, 'on the straight line').
path_words_(sweep, 'on the joint-interpolated way').

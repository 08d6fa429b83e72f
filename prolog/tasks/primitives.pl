/*  The task primitives of table 5.5 (thesis 5.6.2), executed on the
    world model, the kinematics and the robot link.

    The order inside every motion is what makes it safe:

      1. the task equation is solved and the joint angles found
         (world_move/4: IK nearest the present joints); an unknown frame,
         an out-of-reach target or a joint out of range raises here and
         nothing has been sent;
      2. the symbolic equation is printed;
      3. the joints are checked against the limits again and the motion
         sent (robot_moveto/3 checks before it writes a byte);
      4. only when the controller acknowledged it is the new world model
         the state.  When the link fails after the command went out, the
         controller is asked where the arm is (MANIP) and the state tells
         the truth: moved, not moved, or somewhere else.
*/
:- module(primitives,
          [ primitives_context/4,      % +Dialogue, +Devices, +Options, -Ctx
            primitive/3,               % +Ctx, +Op, +Template
            primitive/5,               % +Ctx, +Op, +Template, +S0, -S
            cell_state/4,              % ?State, ?World, ?Frames, ?Gripper
            primitive_frame_cell/2,    % +Ctx, -FrameCell
            world_query/2,             % +World, +Query
            consult_vision/4,          % +Dialogue, +Devices, +World0, -World
            find_report/3              % +Words, +HT, -Lines
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module('../repl/dialogue').
:- use_module('../world/world').
:- use_module('../world/taskeq').
:- use_module('../kinematics').
:- use_module('../links/robot_link').
:- use_module('../links/vision_link').
:- use_module('../links/excalibur_protocol', [request_line/2]).
:- use_module(primitive_forms).
:- use_module(frames).

/** <module> Executing the primitives

The state the interpreter threads is

    cell_state(World, Frames, Gripper)

World the world model (world.pl), Frames the dialogue stack and
confirmed readings (frames.pl), Gripper the gripper set point (units),
which every MOVETO repeats.

Devices is `devices(Robot, Vision, Cameras)`: Robot a robot link
(robot_link.pl), `none` (motions are then refused) or `dry` (teach mode:
every motion is solved and checked on the world model, and nothing is
sent), Vision a vision link or `none`, Cameras the camera numbers to
consult with their exposure, `[Camera-ExposureMs, ...]`.

The context is `pctx(Dialogue, Devices, Options)`; the interpreter calls
`primitive(Ctx, form, T)` and `primitive(Ctx, run, T, S0, S)`.
*/

%!  primitives_context(+Dialogue, +Devices, +Options, -Ctx) is det.

primitives_context(D, Devices, Options, pctx(D, Devices, Options)) :-
    must_be(list, Options),
    (   Devices = devices(_, _, Cams),
        is_list(Cams)
    ->  true
    ;   type_error(devices, Devices)
    ).

%!  cell_state(?State, ?World, ?Frames, ?Gripper) is det.

cell_state(cell_state(W, Fr, G), W, Fr, G).

%!  primitive(+Ctx, +Op, +Template) is semidet.
%!  primitive(+Ctx, +Op, +Template, +S0, -S) is det.
%
%   Op `form`: Template has the form of a primitive.  Op `run`: execute
%   it.  Errors are those of world_move/4, the links and frames.pl, and
%   tskmstr(no_robot) when no controller is connected.

primitive(_, form, T) :-
    primitive_action(T, _).

primitive(Ctx, run, T0, cell_state(W0, Fr0, G0), S) :-
    primitive_frame_cell(Ctx, FC),
    resolve_template(FC, T0, T, Fr0, Fr1, W0-W1),
    primitive_action(T, Action),
    run_(Action, Ctx, cell_state(W1, Fr1, G0), S).

%!  primitive_frame_cell(+Ctx, -FrameCell) is det.
%
%   The frame_cell of frames.pl for this context: questions through the
%   dialogue, the world queried by world_query/3, unknown nouns looked
%   for by the vision station.

primitive_frame_cell(pctx(D, Devices, _),
                     frame_cell(D, primitives:world_query,
                                primitives:consult_vision(D, Devices))).

%!  world_query(+World, +Query) is semidet.
%
%   The questions frames.pl asks of the world model: part(P),
%   feature(F, P), related(Part, Prep, node(F, P)).  The gripper and the
%   world are parts; labels are features of the world.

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
    memberchk(Prep-Label, [on-on, in-in, at-at, on-at]),
    (   N1 = node(_, Part), N2 = node(F2, P)
    ;   N2 = node(_, Part), N1 = node(F2, P)
    ),
    (   F == P
    ->  true
    ;   F2 == F
    ),
    !.

part_feature_(W, world, F) :-
    !,
    world_node(W, node(F, world)),
    atom(F),
    F \== world.
part_feature_(W, P, F) :-
    catch(world_part_features(W, P, Fs), error(tskmstr(_), _), fail),
    member(F, Fs).

%!  consult_vision(+Dialogue, +Devices, +World0, -World) is det.
%
%   5.6.1: ask the vision station for a picture from each camera and add
%   every part it reports that the world model does not have yet, named
%   after its type (disk, then disk2 ...).  Objects the library does not
%   know (UNKNOWN, BORDER) are reported and left out.  Without a station
%   this says so and adds nothing.

consult_vision(D, devices(_, V, Cams), W0, W) :-
    (   V == none
    ->  dialogue_message(D, informational, error(tskmstr(no_vision), _)),
        W = W0
    ;   foldl(camera_picture_(D, V), Cams, W0, W)
    ).

camera_picture_(D, V, Camera-Exposure, W0, W) :-
    dialogue_io(D, 'capture image', 1),
    format(string(CE), "~w ~w", [Camera, Exposure]),
    format(atom(Label), "camera ~w : exposure ~w ms", [Camera, Exposure]),
    dialogue_io(D, Label, CE),
    vision_picture(V, Camera, Exposure, Objects),
    length(Objects, N),
    dialogue_io(D, 'number of objects', N),
    (   Objects == []
    ->  true
    ;   dialogue_io(D, 'object list', ''),
        forall(member(O, Objects),
               ( vision_object_line(O, Line),
                 dialogue_io(D, object, Line)
               ))
    ),
    foldl(insert_seen_(D, Camera), Objects, W0, W).

insert_seen_(D, Camera, Report, W0, W) :-
    Report = object(_, Name, _, _, _),
    downcase_atom(Name, Type),
    (   world_object_type(W0, Type, _)
    ->  fresh_part_name_(W0, Type, Part),
        world_insert_seen(W0, Camera, Report, Part, W1),
        (   known_part_seen_(W0, W1, Type, Part, Known)
        ->  dialogue_note(D, "~w is already in the world model", [Known]),
            W = W0
        ;   W = W1,
            dialogue_note(D, "~w added to the world model", [Part])
        )
    ;   dialogue_note(D, "not a known part: ~w", [Name]),
        W = W0
    ).

% A sighting is a part the model already has when a part of the same type
% lies within seen_same_part_mm of where the sighting puts it on the table
% (the station is good to about 2 mm; no two demo parts of a type are
% closer than 50 mm).  Otherwise it is a new part, named after its type.
known_part_seen_(W0, W1, Type, Part, Known) :-
    world_location(W1, node(Part, Part), ht(_, _, _, v(X, Y, _))),
    world_part_type(W0, Known, Type),
    catch(world_location(W0, node(Known, Known),
                         ht(_, _, _, v(Xk, Yk, _))),
          error(tskmstr(_), _), fail),
    seen_same_part_mm(Tolerance),
    (X - Xk)**2 + (Y - Yk)**2 =< Tolerance**2,
    !.

seen_same_part_mm(20).

fresh_part_name_(W, Type, Part) :-
    (   \+ world_query(W, part(Type))
    ->  Part = Type
    ;   between(2, inf, I),
        atom_concat(Type, I, Part),
        \+ world_query(W, part(Part))
    ->  true
    ).

% run_(+Action, +Ctx, +S0, -S)
run_(move_to(F, Conj, G), Ctx, S0, S) :-
    conj_word_(Conj, Word),
    frame_node(F, FN),
    frame_node(G, GN),
    frame_words(F, FW),
    frame_words(G, GW),
    format(string(What), "move ~s ~w ~s", [FW, Word, GW]),
    motion_(What, move(FN, Word, GN), keep, Ctx, S0, S).
run_(move_pose(F, Pose, Grip), Ctx, S0, S) :-
    frame_node(F, FN),
    frame_words(F, FW),
    format(string(What), "move ~s to ~p", [FW, Pose]),
    motion_(What, move(FN, to, Pose), Grip, Ctx, S0, S).
run_(move_by(F, V), Ctx, S0, S) :-
    frame_node(F, FN),
    frame_words(F, FW),
    format(string(What), "move ~s", [FW]),
    motion_(What, translate(FN, V), keep, Ctx, S0, S).
run_(turn(Axis, F, Deg), Ctx, S0, S) :-
    frame_node(F, FN),
    turn_name_(Axis, Name),
    P =.. [Name, FN, Deg],
    frame_words(F, FW),
    format(string(What), "~w ~s", [Name, FW]),
    motion_(What, P, keep, Ctx, S0, S).
run_(move_joints(Joints, Grip), Ctx, S0, S) :-
    motion_("move the robot", joints(Joints), Grip, Ctx, S0, S).
run_(Action, pctx(D, _, _), cell_state(W0, Fr, Gr),
     cell_state(W, Fr, Gr)) :-
    Action =.. [Verb, F, G],
    affixment_(Verb, Update, Words),
    !,
    frame_node(F, FN),
    frame_node(G, GN),
    holder_held_(FN, GN, Holder, Held),
    call(Update, W0, Holder, Held, W),
    frame_words(F, FW),
    frame_words(G, GW),
    dialogue_note(D, "~s ~w ~s", [FW, Words, GW]).
run_(find(F), pctx(D, _, _), S, S) :-
    S = cell_state(W, _, _),
    frame_node(F, FN),
    world_location(W, FN, HT),
    frame_words(F, Words),
    find_report(Words, HT, Lines),
    forall(member(L, Lines), dialogue_say(D, "~s", [L])).
run_(assign(Label, Pose), pctx(D, _, _), cell_state(W0, Fr, G),
     cell_state(W, Fr, G)) :-
    world_assign(W0, Label, Pose, W),
    dialogue_note(D, "~w assigned", [Label]).
run_(gripper(Verb, Units0), pctx(D, devices(R, _, _), _),
     cell_state(W, Fr, _), cell_state(W, Fr, Units)) :-
    must_have_robot_(R),
    gripper_units_(Verb, Units0, Units),
    (   Verb == open
    ->  Request = open(Units)
    ;   Request = close(Units)
    ),
    request_line(Request, Line),
    format(atom(Label), "~w gripper ~w", [Verb, Units]),
    (   R == dry
    ->  dialogue_note(D, "not sent (teach): ~w", [Line])
    ;   dialogue_io(D, Label, Line),
        (   Verb == open
        ->  robot_gripper_open(R, Units)
        ;   robot_gripper_close(R, Units)
        )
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

conj_word_(at, to).
conj_word_(on, onto).
conj_word_(in, into).

turn_name_(z, roll).
turn_name_(y, pitch).
turn_name_(x, yaw).

gripper_units_(open, full, 100) :- !.
gripper_units_(close, full, 0) :- !.
gripper_units_(_, N, N).

must_have_robot_(R) :-
    (   R == none
    ->  throw(error(tskmstr(no_robot), _))
    ;   true
    ).

% One motion: equation and joints first (nothing sent if they fail),
% then the equation printed, then the command, then the new state.
motion_(What, Primitive, Grip0, pctx(D, devices(R, _, _), _),
        cell_state(W0, Fr, G0), S) :-
    must_have_robot_(R),
    world_robot(W0, Robot),
    catch(( world_move(W0, Primitive, move(Factors, _T6, Joints), W1),
            robot_check_joints(Robot, Joints)
          ),
          error(tskmstr(Why), _),
          throw(error(tskmstr(cannot(What, Why)), _))),
    task_equation_string(Factors, Eq),
    dialogue_say(D, "~s", [Eq]),
    (   Grip0 == keep
    ->  G = G0
    ;   G = Grip0
    ),
    robot_joints_units(Robot, Joints, Units),
    request_line(moveto(Units, G), Line),
    (   R == dry
    ->  dialogue_note(D, "not sent (teach): ~w", [Line])
    ;   dialogue_io(D, 'move command', Line),
        world_joints(W0, Joints0),
        catch(robot_moveto(R, Joints, G), E,
              after_failed_move_(E, R, Robot, Joints0, Joints, W0, W1, Fr,
                                 G0, G))
    ),
    S = cell_state(W1, Fr, G).

% The link failed after the command may have gone out: believe the
% controller.  Nothing was sent when the joints were refused.
after_failed_move_(E, R, Robot, Joints0, Joints, W0, W1, Fr, G0, G) :-
    (   E = error(tskmstr(out_of_joint_range(_, _, _, _)), _)
    ->  throw(E)
    ;   catch(robot_manip(R, Now, GNow), _, fail)
    ->  (   joints_close_(Now, Joints), GNow =:= G
        ->  throw(partial(E, cell_state(W1, Fr, G)))
        ;   joints_close_(Now, Joints0), GNow =:= G0
        ->  throw(E)
        ;   world_isolate_tool(W0, Wi),
            robot_fk(Robot, Now, T6r),
            robot_ht_mm(Robot, T6r, T6),
            world_set_t6(Wi, T6, Now, Ws),
            throw(partial(E, cell_state(Ws, Fr, GNow)))
        )
    ;   throw(partial(error(tskmstr(robot_state_unknown(E)), _),
                      cell_state(W0, Fr, G0)))
    ).

joints_close_(A, B) :-
    maplist([X, Y]>>(abs(X - Y) =< 0.05), A, B).

%!  find_report(+Words, +HT, -Lines) is det.
%
%   The report of figure 5.10 for the frame named Words at HT (world
%   coordinates, mm): position in inches, orientation in degrees.

find_report(Words, HT, [L1, L2, L3]) :-
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, R, P, W)),
    maplist([Mm, In]>>(In is Mm / 25.4), [X, Y, Z], [Xi, Yi, Zi]),
    maplist(clean_zero_, [Xi, Yi, Zi, R, P, W], [Xc, Yc, Zc, Rc, Pc, Wc]),
    capitalise_(Words, Cap),
    format(string(L1), "~s is at :", [Cap]),
    format(string(L2), "X = ~2fin Y = ~2fin Z = ~2fin", [Xc, Yc, Zc]),
    format(string(L3), "Roll = ~2f\u00B0 Pitch = ~2f\u00B0 Yaw = ~2f\u00B0", [Rc, Pc, Wc]).

% -0.00 reads oddly in a report.
clean_zero_(V, C) :-
    (   abs(V) < 0.005
    ->  C = 0.0
    ;   C = V
    ).

capitalise_(Words, Cap) :-
    (   sub_string(Words, 0, 1, After, First)
    ->  string_upper(First, Up),
        sub_string(Words, 1, After, 0, Rest),
        string_concat(Up, Rest, Cap)
    ;   Cap = Words
    ).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(cannot(What, Why)), _)) -->
    [ 'Cannot ~s: '-[What] ],
    '$messages':translate_message(error(tskmstr(Why), _)).
prolog:message(error(tskmstr(no_robot), _)) -->
    [ 'No robot controller is connected' ].
prolog:message(error(tskmstr(no_vision), _)) -->
    [ 'No vision station is connected' ].
prolog:message(error(tskmstr(robot_state_unknown(E)), _)) -->
    [ 'The robot did not answer after a motion command; where it is \c
       is not known.  The cause: ' ],
    '$messages':translate_message(E).

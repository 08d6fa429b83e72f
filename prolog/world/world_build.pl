/*  Building TSKMSTR's world model from a cell (thesis 5.6.1): the arcs
    of the robot, the tool, the parts and the labels.
*/
:- module(world_build,
          [ cell_world/2,           % +Cell, -World
            cell_scene_world/2,     % +Cell, -World (with unknown parts)
            world_assign/4,         % +World0, +Label, +Xyzrpy, -World
            world_feature_arcs/5,   % +Part, +Frame, +W, +Flag, -Arcs
            part_feature_arcs/3     % +Part, +TypeProps, -Arcs
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(cell).
:- use_module(world_graph).
:- use_module(world_state).
:- use_module('../kinematics').

/** <module> The world model of a cell

Fixed nodes made from a cell (cell_world/2):

    node(world, world)          the world frame
    node(base, robot)           the robot base      world --E--> base
    node(t6, robot)             the last link       base --T6--> t6
    node(gripper, gripper)      the gripper frame   t6 --TOOL--> gripper
    node(F, gripper)            tool features       gripper --gripper.F-->
    node(P, P)                  a part's reference frame (bottom surface)
    node(F, P)                  its features        P --P.F--> node(F, P)
    node(w(P), world)           the world feature beneath a part on the
                                table (the thesis's W.disk): world
                                --W.P--> w(P) --at--> node(P, P)
    node(L, world)              a labelled world feature (assign):
                                world --U.L--> node(L, world)

Labels of arcs (used by the task equations, taskeq.pl): 'E', 'T6',
'TOOL', feat(Part, Feature), w(Part), u(Label), the conjunctions at, on,
in, affix (an arc made by affixing two frames with no arc between them),
and xyzrpy(...) for a world feature made by a move to an xyzrpy.
*/

% ----------------------------------------------------------------------
% Building

%!  cell_world(+Cell, -World) is det.
%
%   The world model at the start of a session: the robot at its home
%   joints, every known and fixed part of Cell with its features, the
%   labels of Cell.  Unknown parts are left out (vision finds them).
%
%   @error As robot_load/2 and robot_fk/3 of the kinematics module.

cell_world(Cell, World) :-
    cell_world_(Cell, [known, fixed], World).

%!  cell_scene_world(+Cell, -World) is det.
%
%   As cell_world/2 but with every part of the cell, unknown ones too:
%   the true scene, for the simulator (world_location/3 then gives each
%   part's and feature's true pose).
%   @error As cell_world/2.

cell_scene_world(Cell, World) :-
    cell_world_(Cell, [known, fixed, unknown], World).

cell_world_(Cell, Statuses, World) :-
    cell_robot_file(Cell, RobotFile),
    robot_load(RobotFile, Robot),
    once(robot_property(Robot, home(Joints))),
    robot_fk(Robot, Joints, T6r),
    robot_ht_mm(Robot, T6r, T6),
    cell_robot(Cell, _, EX),
    cell_tool(Cell, ToolX),
    robot_pose_(EX, base, Robot, E),
    robot_pose_(ToolX, tool, Robot, Tool),
    findall(Arc, robot_arc_(Cell, E, T6, Tool, Arc), RobotArcs),
    findall(P-T, ( cell_part(Cell, P, T, _, S), memberchk(S, Statuses) ),
            Parts),
    findall(Ty-Props, cell_part_type(Cell, Ty, Props), Types),
    findall(Id-Props, cell_camera(Cell, Id, Props), Cameras),
    cell_table(Cell, TableZ, _),
    findall(Arcs,
            ( member(P-_, Parts),
              cell_part(Cell, P, Type, Placement, Status),
              part_arcs_(Cell, TableZ, P, Type, Placement, Status, Arcs)
            ),
            PartArcss),
    findall(Arc,
            ( cell_label(Cell, L, X),
              label_arc_(L, X, Arc)
            ),
            LabelArcs),
    append([RobotArcs, LabelArcs|PartArcss], AllArcs),
    Meta = meta(Robot, Joints, Parts, Types, Cameras, TableZ),
    world_from_arcs(Meta, AllArcs, World).

% The cell's base/1 or tool/1, or else the robot description's.
robot_pose_(default, Name, Robot, HT) :-
    !,
    Property =.. [Name, HTr],
    once(robot_property(Robot, Property)),
    robot_ht_mm(Robot, HTr, HT).
robot_pose_(X, _, _, HT) :-
    xyzrpy_ht(X, HT).

robot_arc_(_, E, _, _,
           arc(node(world, world), fixed, t('E', E), fixed,
               node(base, robot))).
robot_arc_(_, _, T6, _,
           arc(node(base, robot), fixed, t('T6', T6), fixed,
               node(t6, robot))).
robot_arc_(_, _, _, Tool,
           arc(node(t6, robot), fixed, t('TOOL', Tool), fixed,
               node(gripper, gripper))).
robot_arc_(Cell, _, _, _,
           arc(node(gripper, gripper), fixed, t(feat(gripper, F), HT),
               fixed, node(F, gripper))) :-
    cell_tool_feature(Cell, F, X),
    xyzrpy_ht(X, HT).

label_arc_(L, X, arc(node(world, world), fixed, t(u(L), HT), fixed,
                     node(L, world))) :-
    xyzrpy_ht(X, HT).

% The arcs of one part: its support and its features.  A part depends on
% what it rests on (5.6.1, figure 5.18): the support's flag is fixed, the
% part's own flag unfixed, unless the part is clamped (fixed both ways).
part_arcs_(Cell, TableZ, P, Type, Placement, Status, Arcs) :-
    (   Status == fixed
    ->  Up = fixed
    ;   Up = unfixed
    ),
    placement_arcs_(Placement, TableZ, P, Up, SupportArcs),
    cell_part_type(Cell, Type, Props),
    part_feature_arcs(P, Props, FeatureArcs),
    append(SupportArcs, FeatureArcs, Arcs).

placement_arcs_(table(X, Y, A), TableZ, P, Up, Arcs) :-
    xyzrpy_ht(xyzrpy(X, Y, TableZ, A, 0, 180), W),
    world_feature_arcs(P, node(P, P), W, Up, Arcs).
placement_arcs_(pose(X), _, P, Up, Arcs) :-
    xyzrpy_ht(X, W),
    world_feature_arcs(P, node(P, P), W, Up, Arcs).
placement_arcs_(onto(F, S, A), _, P, Up,
                [arc(node(P, P), Up, t(on, HT), fixed, node(F, S))]) :-
    onto_ht_(A, HT).

% `on` and `in`: the z axes opposed, Rot(x,180), turned A about the
% support frame's z: Loc(Part) = Loc(Support) . Rot(z,A) . Rot(x,180),
% and the arc from Part to Support is its inverse, Rot(x,180) . Rot(z,-A).
onto_ht_(A, HT) :-
    ht_rot(x, 180, Flip),
    NA is -A,
    ht_rot(z, NA, Turn),
    ht_compose(Flip, Turn, HT).

%!  world_feature_arcs(+Part, +Frame, +W, +Flag, -Arcs) is det.
%
%   The two arcs that hold Part where it is: the world feature
%   node(w(Part), world) at W in world coordinates, and the conjunction
%   `at` (the identity) from it to Frame (Part's reference frame, or
%   another of its frames), flagged Flag at Frame's end: `unfixed` for a
%   part that the arm may take away, `fixed` for a clamped one.

world_feature_arcs(P, Frame, W, Up,
                   [ arc(node(world, world), fixed, t(w(P), W), fixed,
                         node(w(P), world)),
                     arc(node(w(P), world), fixed, t(at, I), Up, Frame)
                   ]) :-
    ht_identity(I).

%!  part_feature_arcs(+Part, +TypeProps, -Arcs) is det.
%
%   The arcs from Part's reference frame to each feature of its type
%   (TypeProps as cell_part_type/3 gives them), fixed both ways.

part_feature_arcs(P, Props, Arcs) :-
    option(features(Fs), Props),
    findall(arc(node(P, P), fixed, t(feat(P, F), HT), fixed, node(F, P)),
            ( member(F-X, Fs),
              xyzrpy_ht(X, HT)
            ),
            Arcs).

% ----------------------------------------------------------------------
% Labels

%!  world_assign(+World0, +Label, +Xyzrpy, -World) is det.
%
%   `assign Label to xyzrpy(...)`: the world feature node(Label, world)
%   at Xyzrpy in world coordinates (the thesis's U.safe_place), replacing
%   an earlier assignment of Label.
%
%   @error type_error(atom, Label), type_error(xyzrpy, X),
%          domain_error(label, world).

world_assign(World0, Label, X, World) :-
    must_be_world(World0),
    must_be(atom, Label),
    (   Label == world
    ->  domain_error(label, Label)
    ;   true
    ),
    (   X = xyzrpy(A, B, C, D, E, F),
        maplist(number, [A, B, C, D, E, F])
    ->  true
    ;   type_error(xyzrpy, X)
    ),
    label_arc_(Label, X, Arc),
    world_update_arcs(World0, [], [Arc], World).


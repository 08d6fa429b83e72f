/*  The simulated scene: the parts of the cell file at their true poses,
    the part held in the gripper, and the cameras' frames (issue 6.6).

    The true poses at the start come from the world model
    (cell_scene_world/2, every part, unknown ones too); from then on the
    scene keeps them itself: closing the gripper at a feature of a part
    picks the part up, it follows the gripper while held, and opening
    the gripper sets it down on what is below it.  The gripper frame is
    E.T6.TOOL with T6 from the kinematics module.
*/
:- module(sim_scene,
          [ sim_scene_new/2,          % +Config, -Scene
            sim_scene_move/5,         % +Scene0, +Config, +Units, +G, -Scene
            sim_scene_truth/3,        % +Scene, -Parts, -Held
            sim_scene_shapes/3,       % +Scene, +Camera, -Shapes
            sim_render_frames/2       % +Scene, +Config
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module('../kinematics').
:- use_module('../world/cell').
:- use_module('../world/world').
:- use_module('../../vision/vision').

/** <module> Simulated scene

A scene is `none` (a bare controller) or the dict

    scene{robot: Robot, e: E, tool: TOOL, table_z: Z,
          types: [Type-Props, ...], cameras: [Id-Props, ...],
          parts: [part(Name, Type, HT), ...], held: Held, gripper: G}

HT the pose of the part's reference frame in the world (mm), Held
`none` or held(Name, GP) with GP the part's pose in the gripper frame,
G the last gripper set point.

Grasping: when the set point decreases and nothing is held, the part
that has a feature whose origin is within 10 mm of the gripper frame's
origin (the nearest one) is held.  Releasing: when the set point
increases, the held part is set down: upright (its z down), at its x,
y and heading, on the highest top surface below its bottom (the table,
or a part whose outline's bounding circle contains the point).

These predicates are the simulator's own (prolog/sim/sim.pl calls them
with the Config of sim_config/2); a Config or Scene that is not a dict
of that form raises type_error(dict, X) or existence_error(key, K, D)
from the dict access.
*/

grasp_tolerance_(10.0).

%!  sim_scene_new(+Config, -Scene) is det.
%
%   The scene of Config.cell; `none` when the cell is none.
%   @error the errors of cell_scene_world/2 for a bad cell
sim_scene_new(Config, Scene) :-
    Cell = Config.cell,
    (   Cell == none
    ->  Scene = none
    ;   cell_scene_world(Cell, World),
        world_robot(World, Robot),
        world_base(World, E),
        world_locate(World, node(t6, robot), node(gripper, gripper), Tool),
        cell_table(Cell, Z, _),
        findall(T-Ps, cell_part_type(Cell, T, Ps), Types),
        findall(Id-Ps, cell_camera(Cell, Id, Ps), Cameras),
        findall(part(P, T, HT),
                ( cell_part(Cell, P, T, _, _),
                  world_location(World, node(P, P), HT)
                ),
                Parts),
        option(gripper(G), Config.controller, 0),
        Scene = scene{robot: Robot, e: E, tool: Tool, table_z: Z,
                      types: Types, cameras: Cameras, parts: Parts,
                      held: none, gripper: G}
    ).

%!  sim_scene_move(+Scene0, +Config, +Units, +G, -Scene) is det.
%
%   The scene after the arm reached joints Units (controller units) with
%   gripper set point G.
%   @error the errors of robot_units_joints/3 for bad Units
sim_scene_move(none, _, _, _, none) :-
    !.
sim_scene_move(Scene0, _Config, Units, G, Scene) :-
    Robot = Scene0.robot,
    robot_units_joints(Robot, Units, Joints),
    gripper_pose_(Scene0, Joints, Gw),
    G0 = Scene0.gripper,
    Held0 = Scene0.held,
    follow_(Held0, Gw, Scene0.parts, Parts1),
    (   G < G0,
        Held0 == none,
        grasped_(Scene0, Parts1, Gw, Name)
    ->  memberchk(part(Name, _, Pw), Parts1),
        ht_inverse(Gw, Ginv),
        ht_compose(Ginv, Pw, GP),
        Held = held(Name, GP),
        Parts = Parts1
    ;   G > G0,
        Held0 = held(Name, _)
    ->  set_down_(Scene0, Name, Parts1, Parts),
        Held = none
    ;   Held = Held0,
        Parts = Parts1
    ),
    Scene = Scene0.put(_{parts: Parts, held: Held, gripper: G}).

gripper_pose_(Scene, Joints, Gw) :-
    Robot = Scene.robot,
    robot_fk(Robot, Joints, T6r),
    robot_ht_mm(Robot, T6r, T6),
    ht_compose_list([Scene.e, T6, Scene.tool], Gw).

follow_(none, _, Parts, Parts).
follow_(held(Name, GP), Gw, Parts0, Parts) :-
    ht_compose(Gw, GP, Pw),
    selectchk(part(Name, T, _), Parts0, part(Name, T, Pw), Parts).

grasped_(Scene, Parts, Gw, Name) :-
    ht_apply(Gw, v(0, 0, 0), GO),
    grasp_tolerance_(Tol),
    findall(D-P,
            ( member(part(P, T, Pw), Parts),
              memberchk(T-Props, Scene.types),
              option(features(Fs), Props),
              member(_-X, Fs),
              xyzrpy_ht(X, F),
              ht_compose(Pw, F, Fw),
              ht_apply(Fw, v(0, 0, 0), FO),
              v_dist_(GO, FO, D),
              D =< Tol
            ),
            Pairs),
    keysort(Pairs, [_-Name|_]).

v_dist_(v(X1, Y1, Z1), v(X2, Y2, Z2), D) :-
    D is sqrt((X1 - X2)**2 + (Y1 - Y2)**2 + (Z1 - Z2)**2).

set_down_(Scene, Name, Parts0, Parts) :-
    selectchk(part(Name, T, Pw), Parts0, Others),
    Pw = ht(v(Nx, Ny, _), _, _, v(X, Y, Z)),
    Heading is atan2(Ny, Nx) * 180 / pi,
    support_top_(Scene, Others, X, Y, Z, Top),
    xyzrpy_ht(xyzrpy(X, Y, Top, Heading, 0, 180), New),
    nth1(I, Parts0, part(Name, _, _)),
    !,
    nth1(I, Parts, part(Name, T, New), Others).

%   The highest top surface under (X, Y) no higher than the part's
%   bottom Z (with 1 mm of slack): the table or a resting part.
support_top_(Scene, Others, X, Y, Z, Top) :-
    findall(H,
            ( member(part(_, T, Qw), Others),
              Qw = ht(_, _, _, v(QX, QY, QZ)),
              memberchk(T-Props, Scene.types),
              option(height(QH), Props),
              H is QZ + QH,
              H =< Z + 1,
              outline_radius_(Props, R),
              (X - QX)**2 + (Y - QY)**2 =< R**2
            ),
            Tops),
    max_list([Scene.table_z|Tops], Top).

outline_radius_(Props, R) :-
    option(silhouette(Shapes), Props),
    foldl(shape_radius_, Shapes, 0, R).

shape_radius_(hole(_), R, R) :-
    !.
shape_radius_(circle(X, Y, Rc), R0, R) :-
    R is max(R0, sqrt(X*X + Y*Y) + Rc).
shape_radius_(rect(Cx, Cy, W, H, _), R0, R) :-
    R is max(R0, sqrt(Cx*Cx + Cy*Cy) + sqrt(W*W + H*H) / 2).
shape_radius_(polygon(Pts), R0, R) :-
    foldl([X-Y, A, B]>>(B is max(A, sqrt(X*X + Y*Y))), Pts, R0, R).

%!  sim_scene_truth(+Scene, -Parts, -Held) is det.
%
%   Parts: part(Name, Type, xyzrpy(X, Y, Z, R, P, Yw)) in the world, mm
%   and degrees; Held the name of the held part or none.
sim_scene_truth(none, [], none) :-
    !.
sim_scene_truth(Scene, Parts, Held) :-
    maplist([part(N, T, HT), part(N, T, X)]>>ht_xyzrpy(HT, X),
            Scene.parts, Parts),
    (   Scene.held = held(Held, _)
    ->  true
    ;   Held = none
    ).

%!  sim_scene_shapes(+Scene, +Camera, -Shapes) is det.
%
%   The silhouettes of all parts as camera Camera sees them, in pixels
%   (the shapes of vision_render/4), lowest part first.  Each part is
%   placed by vision_silhouette_shapes/4 at its origin's camera
%   coordinates (doc/world.md: orthographic on the table plane, mm from
%   the image corner) and the heading of its x axis in the image.  Each
%   part is one group(Shapes), so its holes cut only itself: the pallet
%   shows through the nut's bore, as a camera would see it.
%
%   @error existence_error(camera, Camera) if the cell has no such camera
sim_scene_shapes(Scene, Camera, Shapes) :-
    (   memberchk(Camera-Props, Scene.cameras)
    ->  true
    ;   existence_error(camera, Camera)
    ),
    option(pose(CX), Props),
    option(image(W, H), Props),
    option(scale(S), Props),
    xyzrpy_ht(CX, Cw),
    ht_inverse(Cw, Cinv),
    map_list_to_pairs([part(_, _, ht(_, _, _, v(_, _, Z))), Z]>>true,
                      Scene.parts, ByZ0),
    keysort(ByZ0, ByZ),
    pairs_values(ByZ, Parts),
    Corner = corner(W, H, S),
    foldl(part_shapes_(Scene, Cinv, Corner), Parts, Shapes, []).

part_shapes_(Scene, Cinv, corner(W, H, S), part(_, T, Pw), Shapes, Tail) :-
    memberchk(T-Props, Scene.types),
    option(silhouette(Sil), Props),
    ht_compose(Cinv, Pw, ht(v(Nx, Ny, _), _, _, v(A, B, _))),
    X is A + W * S / 2,
    Y is B + H * S / 2,
    Deg is atan2(Ny, Nx) * 180 / pi,
    vision_silhouette_shapes(Sil, place(X, Y, Deg), S, Mapped),
    Shapes = [group(Mapped)|Tail].

%!  sim_render_frames(+Scene, +Config) is det.
%
%   Write camera N's view to Config.frames/camN.pgm (written to a
%   temporary file and renamed, so a reader never sees half a frame).
%   Nothing when there is no scene or no frames folder.
%   @error the errors of vision_render/5 and rename_file/2 (a frames
%          folder that is not writable)
sim_render_frames(none, _) :-
    !.
sim_render_frames(Scene, Config) :-
    Dir = Config.frames,
    (   Dir == none
    ->  true
    ;   forall(member(Id-Props, Scene.cameras),
               render_camera_(Scene, Config, Dir, Id, Props))
    ).

render_camera_(Scene, Config, Dir, Id, Props) :-
    option(image(W, H), Props),
    sim_scene_shapes(Scene, Id, Shapes),
    format(atom(File), '~w/cam~w.pgm', [Dir, Id]),
    format(atom(Tmp), '~w/.cam~w.tmp.pgm', [Dir, Id]),
    Noise = Config.camera_noise,
    vision_render(W, H, Shapes, Tmp, [noise(Noise)]),
    rename_file(Tmp, File).

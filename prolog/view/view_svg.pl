/*  The cell drawn: a top view and a side view of the world model to
    scale, the affixment graph, and what a camera saw, as SVG text.

    Every predicate here is a pure function of its arguments (the world
    model, which holds the robot description and the joints, the
    gripper's set point and the options): the same arguments give the
    same SVG, and nothing is read or written elsewhere.  The cell view
    (view_server.pl) and the REPL's `picture` keyword both draw with it.

    The SVG's user unit is the millimetre, so the drawing is to scale.
    Every drawn thing carries its world coordinates in data-*
    attributes (parts: data-x/y/z/yaw; the arm: data-points), which is
    what the tests and the browser test read back.  doc/view.md.
*/
:- module(view_svg,
          [ view_svg/3,                % +World, +Options, -SVG
            view_scene/3,              % +World, +Options, -Scene
            view_graph_svg/2,          % +World, -SVG
            view_camera_svg/3,         % +World, +Shot, -SVG
            view_arm_points/3,         % +World, +Joints, -Points
            view_arm_update/3          % +World, +Options, -Update
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module('../world/world').
:- use_module('../kinematics').

/** <module> SVG pictures of the cell

The scene (view_scene/3) is the geometry that is drawn, in world
millimetres:

    scene(Table, Parts, Arm, Ghosts, Frames, Shapes)

  - Table: table(Z, area(X0, Y0, X1, Y1));
  - Parts: part(Name, Type, HT, Held, Shape): HT the part's reference
    frame, Held `true` when the part moves with the gripper, Shape its
    type's `shape(H, Solids, Holes)`: the silhouette's outlines, lists
    of X-Y corners in the part's frame (the extruded silhouette is the
    outline at the reference frame and at H along the part's -z);
  - Arm: arm(Points, Fingers): Points the origins of the link frames
    (view_arm_points/3), Fingers two finger segments `[P1, P2]` set
    apart by the gripper's opening;
  - Ghosts: arm(...) terms of planned poses (option ghosts/1);
  - Frames: frame(Node, HT) of each feature (option features(true));
  - Shapes: Type-shape(H, Solids, Holes) for each type of part drawn.
*/

%!  view_svg(+World, +Options, -SVG) is det.
%
%   SVG (a string) is a complete SVG document with the top view
%   (`<g id="top">`, looking down the world z axis, x to the right, y
%   up) above the side view (`<g id="side">`, looking along the world
%   y axis, x to the right, z up), on the same x scale, each with a
%   scale bar.  Options are those of view_scene/3 and
%   labels(Bool) (default true): the parts' names.
%
%   @error type_error(world, World) (world.pl) and the errors of
%          view_scene/3.

view_svg(World, Options, SVG) :-
    view_scene(World, Options, Scene),
    option(labels(Labels), Options, true),
    must_be(boolean, Labels),
    world_robot(World, Robot),
    layout_(Scene, Robot, Layout),
    with_output_to(string(SVG), svg_doc_(Scene, Layout, Labels)).

%!  view_scene(+World, +Options, -Scene) is det.
%
%   The geometry of World to draw (see the module header).  Options:
%
%     - gripper(Units): the gripper's set point in controller units
%       (default: the robot's fully open value, or 0);
%     - table(Area): `area(X0, Y0, X1, Y1)`, the table top (the cell
%       file's table/2; default: the parts' extent and the arm's reach);
%     - features(Bool): give the feature frames (default false);
%     - ghosts(Poses): planned poses to draw as ghosts, each
%       `pose(Joints, GripperUnits)`.
%
%   @error type_error(world, World)
%   @error type_error(list(number), J) for a bad joint vector in a ghost
%   @error domain_error(view_option, O) for an unknown option

view_scene(World, Options,
           scene(Table, Parts, Arm, Ghosts, Frames, TypeShapes)) :-
    must_be(list, Options),
    maplist(check_option_, Options),
    world_robot(World, Robot),
    world_joints(World, Joints),
    world_parts(World, PartTypes),
    world_table_z(World, TZ),
    option(features(All), Options, false),
    world_locations_(World, All, Locs),
    option(gripper(G), Options, default),
    arm_(World, Robot, Joints, G, Arm),
    option(ghosts(Poses), Options, []),
    must_be(list, Poses),
    maplist(ghost_(World, Robot), Poses, Ghosts),
    held_parts_(World, Held),
    pairs_values(PartTypes, Types0),
    sort(Types0, Types),
    maplist(type_shape_(World), Types, TypeShapes),
    maplist(part_geometry_(World, Locs, Held, TypeShapes), PartTypes, Parts),
    (   option(table(Area), Options)
    ->  true
    ;   default_area_(Parts, Arm, Area)
    ),
    Table = table(TZ, Area),
    (   option(features(true), Options)
    ->  findall(frame(node(F, P), HT),
                ( member(P-_, PartTypes),
                  world_part_features(World, P, Fs),
                  member(F, Fs),
                  get_assoc(node(F, P), Locs, HT)
                ),
                Frames)
    ;   Frames = []
    ).

check_option_(O) :-
    (   var(O)
    ->  instantiation_error(O)
    ;   O = gripper(G)
    ->  (   G == default
        ->  true
        ;   must_be(number, G)
        )
    ;   O = table(area(X0, Y0, X1, Y1))
    ->  maplist(must_be(number), [X0, Y0, X1, Y1])
    ;   O = features(B)
    ->  must_be(boolean, B)
    ;   O = ghosts(L)
    ->  must_be(list, L)
    ;   O = labels(B)
    ->  must_be(boolean, B)
    ;   domain_error(view_option, O)
    ).

%!  view_arm_points(+World, +Joints, -Points) is det.
%
%   Points are the origins of the arm's link frames in the world
%   (millimetres, `p(X, Y, Z)`), from the base to the flange, then the
%   gripper frame: E.T0, E.T1, ..., E.T6 (robot_link_frames/3), E.T6.TOOL,
%   with E and TOOL the world model's arcs (a cell may override the
%   robot description's).  Points that coincide with the one before are
%   left out (a spherical wrist has three frames at its centre).
%
%   @error as robot_link_frames/3

view_arm_points(World, Joints, Points) :-
    world_robot(World, Robot),
    arm_frames_(World, Robot, Joints, Frames, _),
    maplist(ht_point_, Frames, Points0),
    dedup_points_(Points0, Points).

%!  view_arm_update(+World, +Options, -Update) is semidet.
%
%   The arm alone, as view_svg/3 with the same Options draws it (the
%   option table(Area) is needed: without it the layout depends on the
%   parts, and this fails): Update is arm(DataPoints, TopPoints,
%   SidePoints), the strings of the arm polylines' data-points and
%   points attributes in the top and side views.  The cell view sends it
%   ahead of a whole drawing.  The option joints(Joints) draws the arm
%   at Joints (degrees; a sample of the controller's joint stream)
%   instead of the world model's.
%
%   @error type_error(number, J) for a joint that is not a number

view_arm_update(World, Options, arm(Data, Top, Side)) :-
    option(table(Area), Options),
    world_robot(World, Robot),
    world_joints(World, Joints0),
    world_table_z(World, TZ),
    (   option(joints(Joints), Options)
    ->  must_be(list(number), Joints)
    ;   Joints = Joints0
    ),
    view_arm_points(World, Joints, Points),
    layout_(scene(table(TZ, Area), [], none, [], [], []), Robot, L),
    with_output_to(string(Data),
                   forall(member(p(X, Y, Z), Points),
                          format("~3f,~3f,~3f;", [X, Y, Z]))),
    with_output_to(string(Top), points_(top_xy_(L), Points)),
    with_output_to(string(Side), points_(side_xy_(L), Points)).

points_(Proj, Points) :-
    forall(member(P, Points),
           ( call(Proj, P, SX, SY), format("~1f,~1f ", [SX, SY]) )).

arm_frames_(World, Robot, Joints, Frames, G) :-
    robot_link_frames(Robot, Joints, Links),
    world_base(World, E),
    world_arc_between(World, node(t6, robot), node(gripper, gripper),
                      arc(_, _, t(_, Tool), _, _)),
    maplist([L, W]>>( robot_ht_mm(Robot, L, Lmm),
                      ht_compose(E, Lmm, W) ), Links, WLinks),
    last(WLinks, T6),
    ht_compose(T6, Tool, G),
    append(WLinks, [G], Frames).

ht_point_(ht(_, _, _, v(X, Y, Z)), p(X, Y, Z)).

dedup_points_([], []).
dedup_points_([P|Ps], [P|Qs]) :-
    dedup_rest_(Ps, P, Qs).

dedup_rest_([], _, []).
dedup_rest_([P|Ps], Prev, Qs) :-
    P = p(X, Y, Z), Prev = p(X0, Y0, Z0),
    (   abs(X - X0) + abs(Y - Y0) + abs(Z - Z0) < 1.0e-6
    ->  dedup_rest_(Ps, Prev, Qs)
    ;   Qs = [P|Qs1],
        dedup_rest_(Ps, P, Qs1)
    ).

arm_(World, Robot, Joints, G0, arm(Points, Fingers)) :-
    view_arm_points(World, Joints, Points),
    arm_frames_(World, Robot, Joints, _, Grip),
    gripper_width_(Robot, G0, Width),
    fingers_(Grip, Width, Fingers).

ghost_(World, Robot, Pose, Arm) :-
    (   Pose = pose(Joints, G)
    ->  must_be(list(number), Joints)
    ;   type_error(ghost_pose, Pose)
    ),
    arm_(World, Robot, Joints, G, Arm).

% The finger gap in mm for the gripper's set point (the robot's
% gripper/2 description; without one, 40 mm).
gripper_width_(Robot, G, Width) :-
    (   robot_property(Robot, gripper(width(_, Max), units(_, UMax)))
    ->  (   G == default
        ->  U = UMax
        ;   U = G
        ),
        catch(robot_units_gripper(Robot, U, Width), _, Width = Max)
    ;   Width = 40
    ).

% Two fingers 40 mm long ending at the gripper frame's origin (the
% centre between the fingertips), Width apart along the gripper's y.
fingers_(ht(_, v(Ox, Oy, Oz), v(Ax, Ay, Az), v(X, Y, Z)), Width,
         [[B1, T1], [B2, T2]]) :-
    H is Width / 2,
    L = 40,
    T1 = p(X + H*Ox, Y + H*Oy, Z + H*Oz),
    T2 = p(X - H*Ox, Y - H*Oy, Z - H*Oz),
    B1 = p(X + H*Ox - L*Ax, Y + H*Oy - L*Ay, Z + H*Oz - L*Az),
    B2 = p(X - H*Ox - L*Ax, Y - H*Oy - L*Ay, Z - H*Oz - L*Az).

% The location of every node, in one walk of the graph from the world
% frame (Loc(N2) = Loc(N1).HT along an arc N1 --HT--> N2, and with the
% inverse against it): linear in the graph, where a world_location/3
% per node would be quadratic.  Without the feature frames (All false),
% a feature with no arc but the one it is reached by is not located.
world_locations_(World, All, Locs) :-
    findall(N1-a(N2, HT), world_arc(World, arc(N1, _, t(_, HT), _, N2)),
            Fwd),
    findall(N2-b(N1, HT), world_arc(World, arc(N1, _, t(_, HT), _, N2)),
            Bwd),
    append(Fwd, Bwd, Adj0),
    keysort(Adj0, Adj1),
    group_pairs_by_key(Adj1, Adj2),
    list_to_assoc(Adj2, Adj),
    ht_identity(I),
    list_to_assoc([node(world, world)-I], L0),
    walk_([node(world, world)], Adj, All, L0, Locs).

walk_([], _, _, Locs, Locs).
walk_([N|Queue], Adj, All, L0, Locs) :-
    get_assoc(N, L0, T),
    (   get_assoc(N, Adj, Next)
    ->  foldl(visit_(T, Adj, All), Next, L0-Queue, L1-Queue1)
    ;   L1 = L0, Queue1 = Queue
    ),
    walk_(Queue1, Adj, All, L1, Locs).

visit_(T, Adj, All, Step, L0-Q0, L-Q) :-
    (   Step = a(M, _)
    ->  true
    ;   Step = b(M, _)
    ),
    (   get_assoc(M, L0, _)
    ->  L = L0, Q = Q0
    ;   All == false,
        M = node(F, P), F \== P, P \== world,
        get_assoc(M, Adj, [_])
    ->  L = L0, Q = Q0                  % a leaf feature, not drawn
    ;   (   Step = a(_, HT)
        ->  true
        ;   Step = b(_, HT0),
            ht_inverse(HT0, HT)
        ),
        ht_compose(T, HT, TM),
        put_assoc(M, L0, TM, L),
        Q = [M|Q0]
    ).

held_parts_(World, Held) :-
    (   catch(world_tool_assembly(World, A), error(tskmstr(_), _), fail)
    ->  world_parts(World, Ps),
        findall(P, ( member(P-_, Ps),
                     world_tool_path(A, node(P, P), _) ), Held)
    ;   Held = []
    ).

part_geometry_(World, Locs, Held, TypeShapes, P-Type,
               part(P, Type, HT, IsHeld, Shape)) :-
    (   get_assoc(node(P, P), Locs, HT)
    ->  true
    ;   world_location(World, node(P, P), HT)   % raises: not connected
    ),
    (   memberchk(P, Held)
    ->  IsHeld = true
    ;   IsHeld = false
    ),
    memberchk(Type-Shape, TypeShapes).

% The outlines of each part type in its own frame, made once:
% shape(Height, Solids, Holes).
type_shape_(World, Type, Type-shape(H, Outlines, HoleOutlines)) :-
    world_object_type(World, Type, Props),
    option(height(H), Props, 0),
    option(silhouette(Shapes), Props, []),
    partition(is_hole_, Shapes, HoleShapes, Solid),
    maplist(shape_outline_, Solid, Outlines),
    maplist(hole_outline_, HoleShapes, HoleOutlines).

is_hole_(hole(_)).

hole_outline_(hole(S), O) :-
    shape_outline_(S, O).

% An outline in the part's frame as a list of X-Y corners (circles with
% 24 of them).
shape_outline_(circle(CX, CY, R), Pts) :-
    !,
    numlist(0, 23, Is),
    maplist([I, X-Y]>>( A is I * pi / 12,
                        X is CX + R * cos(A),
                        Y is CY + R * sin(A) ), Is, Pts).
shape_outline_(rect(CX, CY, W, H, Deg), Pts) :-
    !,
    A is Deg * pi / 180,
    C is cos(A), S is sin(A),
    W2 is W / 2, H2 is H / 2,
    maplist([U-V, X-Y]>>( X is CX + U * C - V * S,
                          Y is CY + U * S + V * C ),
            [W2-H2, (-W2)-H2, (-W2)-(-H2), W2-(-H2)], Pts).
shape_outline_(polygon(Pts), Pts) :-
    !.
shape_outline_(S, _) :-
    type_error(silhouette_shape, S).

outline_world_(HT, Z, Pts, WPts) :-
    outline_world_(Pts, HT, Z, WPts, []).

outline_world_([], _, _, Ws, Ws).
outline_world_([X-Y|Pts], HT, Z, [p(WX, WY, WZ)|Ws0], Ws) :-
    ht_apply_(HT, X, Y, Z, WX, WY, WZ),
    outline_world_(Pts, HT, Z, Ws0, Ws).

ht_apply_(ht(v(Nx, Ny, Nz), v(Ox, Oy, Oz), v(Ax, Ay, Az), v(Px, Py, Pz)),
          X, Y, Z, WX, WY, WZ) :-
    WX is Nx * X + Ox * Y + Ax * Z + Px,
    WY is Ny * X + Oy * Y + Ay * Z + Py,
    WZ is Nz * X + Oz * Y + Az * Z + Pz.

default_area_(Parts, arm(Points, _), area(X0, Y0, X1, Y1)) :-
    findall(X-Y, member(part(_, _, ht(_, _, _, v(X, Y, _)), _, _), Parts),
            XYs0),
    findall(X-Y, member(p(X, Y, _), Points), XYs1),
    append([[0-0], XYs0, XYs1], XYs),
    pairs_keys_values(XYs, Xs, Ys),
    min_list(Xs, MinX), max_list(Xs, MaxX),
    min_list(Ys, MinY), max_list(Ys, MaxY),
    X0 is MinX - 200, X1 is MaxX + 200,
    Y0 is MinY - 200, Y1 is MaxY + 200.

% ----------------------------------------------------------------------
% Layout: where the views go in the SVG (user units are mm).

% layout(X0, Y1, ZTop, ZBottom, Width, TopH, SideX0, SideH, Margin): the
% top view on the left, the side view on its right, on the same scale.
% The side view reaches from below the table to above the arm's highest
% point at full stretch, so the layout does not change as the arm moves.
layout_(scene(table(TZ, area(X0, Y0, X1, Y1)), _, _, _, _, _), Robot,
        layout(X0, Y1, ZTop, ZBot, W, TopH, SideX0, SideH, M)) :-
    robot_property(Robot, dh(Rows)),
    foldl([dh(_, _, D, A, _), S0, S]>>(S is S0 + abs(D) + abs(A)),
          Rows, 0, Reach0),
    robot_ht_mm(Robot,
                ht(v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(Reach0, 0, 0)),
                ht(_, _, _, v(Reach, _, _))),
    ZTop is TZ + Reach + 100,
    ZBot is TZ - 140,
    M = 40,
    W is X1 - X0 + 2 * M,
    TopH is Y1 - Y0 + 2 * M,
    SideX0 is W,
    SideH is ZTop - ZBot + 2 * M.

top_xy_(layout(X0, Y1, _, _, _, _, _, _, M), p(X, Y, _), SX, SY) :-
    SX is X - X0 + M,
    SY is Y1 - Y + M.

side_xy_(layout(X0, _, ZTop, _, _, _, SX0, _, M), p(X, _, Z), SX, SY) :-
    SX is SX0 + X - X0 + M,
    SY is ZTop - Z + M.

% ----------------------------------------------------------------------
% Writing the SVG (to current_output)

svg_doc_(Scene, Layout, Labels) :-
    Layout = layout(_, _, _, _, W0, TopH, _, SideH, _),
    W is 2 * W0,
    H is max(TopH, SideH),
    format("<svg xmlns=\"http://www.w3.org/2000/svg\" \c
            xmlns:xlink=\"http://www.w3.org/1999/xlink\" \c
            viewBox=\"0 0 ~1f ~1f\" width=\"~0f\" height=\"~0f\" \c
            font-family=\"sans-serif\">~n", [W, H, W, H]),
    format("<style>.part{fill:#c9d6e8;stroke:#234;stroke-width:1.5}\c
            .part.held{fill:#f3c77a}.hole{fill:#eee;stroke:#234}\c
            .table{fill:#f4f1ea;stroke:#998}\c
            .arm{fill:none;stroke:#b22;stroke-width:8;\c
            stroke-linejoin:round;stroke-linecap:round}\c
            .joint{fill:#611}.finger{stroke:#611;stroke-width:5}\c
            .ghost .arm{stroke:#b22;opacity:0.3;stroke-dasharray:12 8}\c
            .ghost .finger{opacity:0.3}\c
            .label{font-size:16px;fill:#012}\c
            .fx{stroke:#d00;stroke-width:1.5}.fy{stroke:#0a0;\c
            stroke-width:1.5}.flabel{font-size:9px;fill:#555}\c
            .title{font-size:20px;fill:#333}</style>~n", []),
    format("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>~n", []),
    Scene = scene(_, _, _, _, _, TypeShapes),
    type_defs_(TypeShapes),
    top_view_(Scene, Layout, Labels),
    side_view_(Scene, Layout, Labels),
    format("</svg>~n", []).

top_view_(scene(table(_, area(X0, Y0, X1, Y1)), Parts, Arm, Ghosts, Frames,
                _),
          L, Labels) :-
    format("<g id=\"top\" class=\"view\">~n", []),
    top_xy_(L, p(X0, Y1, 0), RX, RY),
    RW is X1 - X0, RH is Y1 - Y0,
    format("<rect class=\"table\" id=\"top-table\" x=\"~1f\" y=\"~1f\" \c
            width=\"~1f\" height=\"~1f\"/>~n", [RX, RY, RW, RH]),
    format("<text class=\"title\" x=\"~1f\" y=\"~1f\">top view \c
            (x right, y up)</text>~n", [RX + 4, RY - 12]),
    % Lower parts first, so that what is on top is drawn on top.
    map_list_to_pairs(part_top_z_, Parts, ZParts0),
    keysort(ZParts0, ZParts),
    pairs_values(ZParts, Sorted),
    forall(member(P, Sorted), top_part_(L, P)),
    forall(member(G, Ghosts), arm_svg_(top, L, G, ghost)),
    arm_svg_(top, L, Arm, arm),
    forall(member(F, Frames), frame_svg_(L, F)),
    (   Labels == true
    ->  forall(member(P, Parts), top_label_(L, P))
    ;   true
    ),
    scale_bar_(top, L, RX, RY + RH + 25, RW),
    format("</g>~n", []).

part_top_z_(part(_, _, ht(_, _, v(_, _, Az), v(_, _, Pz)), _,
                 shape(H, _, _)), Z) :-
    Z is Pz - Az * H.

% A part in the top view: each face of its extruded silhouette (the
% outline at its reference frame and H above it) is the type's outline
% (a path in <defs>) under the affine map that the part's pose and the
% orthographic projection make of the outline's plane.  An upright part's
% two faces coincide: the top one is drawn.
top_part_(L, part(P, Type, HT, Held, shape(H, _, _))) :-
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
    part_yaw_(HT, Yaw),
    held_class_(Held, HC),
    NH is -H,
    HT = ht(_, _, v(_, _, Az), _),
    face_matrix_(L, HT, NH, [A, B, C, D, E, F]),
    (   abs(Az) > 0.9999
    ->  Bottom = ""
    ;   face_matrix_(L, HT, 0, M0),
        format(string(Bottom), "<use href=\"#sil-~w\" \c
               transform=\"matrix(~6f ~6f ~6f ~6f ~2f ~2f)\"/>", [Type|M0])
    ),
    format("<g class=\"part~w\" id=\"top-part-~w\" data-part=\"~w\" \c
            data-type=\"~w\" data-x=\"~3f\" data-y=\"~3f\" data-z=\"~3f\" \c
            data-yaw=\"~3f\">~s<use href=\"#sil-~w\" \c
            transform=\"matrix(~6f ~6f ~6f ~6f ~2f ~2f)\"/></g>~n",
           [HC, P, P, Type, X, Y, Z, Yaw, Bottom, Type, A, B, C, D, E, F]).

% The face of the part at height Z in its frame, as seen from above:
% (x, y) in the part's frame goes to (SX, SY) = (Nx x + Ox y + E,
% -Ny x - Oy y + F), an SVG matrix(A B C D E F).
face_matrix_(L, ht(v(Nx, Ny, _), v(Ox, Oy, _), v(Ax, Ay, Az),
                   v(Px, Py, Pz)), Z, [A, B, C, D, E, F]) :-
    top_xy_(L, p(Px + Ax * Z, Py + Ay * Z, Pz + Az * Z), E, F),
    A is Nx, B is -Ny, C is Ox, D is -Oy.

% The outlines of each part type, in its own frame (mm), as paths: the
% holes are cut out by the even-odd rule.
type_defs_(TypeShapes) :-
    format("<defs>", []),
    forall(member(T-shape(_, Solids, Holes), TypeShapes),
           ( format("<path id=\"sil-~w\" fill-rule=\"evenodd\" \c
                     vector-effect=\"non-scaling-stroke\" d=\"", [T]),
             append(Solids, Holes, All),
             forall(member(O, All), subpath_(O)),
             format("\"/>", [])
           )),
    format("</defs>~n", []).

subpath_([X0-Y0|Pts]) :-
    format("M~2f,~2f", [X0, Y0]),
    forall(member(X-Y, Pts), format(" L~2f,~2f", [X, Y])),
    format(" Z ", []).

held_class_(true, ' held').
held_class_(false, '').

% The direction of the part's x axis seen from above, degrees from
% world x counterclockwise (the cell file's table(X, Y, A)).
part_yaw_(ht(v(Nx, Ny, _), _, _, _), Yaw) :-
    (   abs(Nx) + abs(Ny) < 1.0e-9
    ->  Yaw = 0.0
    ;   Yaw is atan2(Ny, Nx) * 180 / pi
    ).

polygon_(Proj, Pts, Class) :-
    format("<polygon", []),
    (   Class == ""
    ->  true
    ;   format(" class=\"~w\"", [Class])
    ),
    format(" points=\"", []),
    forall(member(P, Pts),
           ( call(Proj, P, SX, SY),
             format("~1f,~1f ", [SX, SY])
           )),
    format("\"/>", []).

top_label_(L, part(P, _, HT, _, _)) :-
    ht_point_(HT, Pt),
    top_xy_(L, Pt, SX, SY),
    format("<text class=\"label\" x=\"~1f\" y=\"~1f\">~w</text>~n",
           [SX + 6, SY - 6, P]).

% Side-view labels under the table, staggered in four rows so that
% neighbours do not overlap.
side_label_(L, I, part(P, _, HT, _, _)) :-
    ht_point_(HT, Pt),
    side_xy_(L, Pt, SX, _),
    L = layout(_, _, ZTop, _, _, _, _, _, M),
    TableY is ZTop + M,
    Row is I mod 4,
    SY is TableY + 36 + Row * 16,
    format("<text class=\"label\" x=\"~1f\" y=\"~1f\" \c
            text-anchor=\"middle\">~w</text>~n", [SX, SY, P]).

frame_svg_(L, frame(node(F, P), HT)) :-
    HT = ht(v(Nx, Ny, Nz), v(Ox, Oy, Oz), _, v(X, Y, Z)),
    K = 25,
    top_xy_(L, p(X, Y, Z), SX, SY),
    top_xy_(L, p(X + K*Nx, Y + K*Ny, Z + K*Nz), AX, AY),
    top_xy_(L, p(X + K*Ox, Y + K*Oy, Z + K*Oz), BX, BY),
    format("<g class=\"frame\" data-frame=\"~w.~w\" data-x=\"~3f\" \c
            data-y=\"~3f\" data-z=\"~3f\">\c
            <line class=\"fx\" x1=\"~1f\" y1=\"~1f\" x2=\"~1f\" y2=\"~1f\"/>\c
            <line class=\"fy\" x1=\"~1f\" y1=\"~1f\" x2=\"~1f\" y2=\"~1f\"/>\c
            <text class=\"flabel\" x=\"~1f\" y=\"~1f\">~w</text></g>~n",
           [P, F, X, Y, Z, SX, SY, AX, AY, SX, SY, BX, BY, SX + 3, SY + 10,
            F]).

side_view_(scene(table(TZ, area(X0, _, X1, _)), Parts, Arm, Ghosts, _, _),
           L, Labels) :-
    format("<g id=\"side\" class=\"view\">~n", []),
    side_xy_(L, p(X0, 0, TZ), RX, RY),
    RW is X1 - X0,
    format("<rect class=\"table\" id=\"side-table\" x=\"~1f\" y=\"~1f\" \c
            width=\"~1f\" height=\"~1f\"/>~n", [RX, RY, RW, 20]),
    L = layout(_, _, ZTop, _, _, _, _, _, _),
    side_xy_(L, p(X0, 0, ZTop), _, TY),
    format("<text class=\"title\" x=\"~1f\" y=\"~1f\">side view \c
            (x right, z up)</text>~n", [RX + 4, TY + 10]),
    % Far parts first (larger y is farther from a viewer at -y).
    map_list_to_pairs(part_far_key_, Parts, YParts0),
    keysort(YParts0, YParts),
    pairs_values(YParts, Sorted),
    forall(member(P, Sorted), side_part_(L, P)),
    forall(member(G, Ghosts), arm_svg_(side, L, G, ghost)),
    arm_svg_(side, L, Arm, arm),
    (   Labels == true
    ->  map_list_to_pairs(part_x_, Parts, XParts0),
        keysort(XParts0, XParts),
        pairs_values(XParts, ByX),
        forall(nth0(I, ByX, P), side_label_(L, I, P))
    ;   true
    ),
    scale_bar_(side, L, RX, RY + 110, RW),
    format("</g>~n", []).

% Sort keys (plain predicates: a lambda would copy the part's shape).
part_far_key_(part(_, _, ht(_, _, _, v(_, Y, _)), _, _), K) :-
    K is -Y.

part_x_(part(_, _, ht(_, _, _, v(X, _, _)), _, _), X).

% The side silhouette of an extruded part: the hull of its two faces
% seen along y.  An upright part's is the rectangle from the extent of
% its outline along x to its height.
side_part_(L, part(P, Type, HT, Held, shape(H, Solids, _))) :-
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
    held_class_(Held, HC),
    HT = ht(v(Nx, _, _), v(Ox, _, _), v(_, _, Az), v(Px, _, Pz)),
    (   abs(Az) > 0.9999
    ->  append(Solids, Pts0),
        foldl(x_extent_(Nx, Ox), Pts0, inf-(-inf), Lo-Hi),
        X0 is Px + Lo, X1 is Px + Hi,
        Z0 is Pz, Z1 is Pz - Az * H,
        side_xy_(L, p(X0, 0, Z0), SX0, SY0),
        side_xy_(L, p(X1, 0, Z1), SX1, SY1),
        format("<g class=\"part~w\" id=\"side-part-~w\" data-part=\"~w\" \c
                data-type=\"~w\" data-x=\"~3f\" data-y=\"~3f\" \c
                data-z=\"~3f\"><polygon points=\"~1f,~1f ~1f,~1f ~1f,~1f \c
                ~1f,~1f\"/></g>~n",
               [HC, P, P, Type, X, Y, Z, SX0, SY0, SX1, SY0, SX1, SY1,
                SX0, SY1])
    ;   NH is -H,
        maplist(outline_world_(HT, 0), Solids, Bottom),
        maplist(outline_world_(HT, NH), Solids, Top),
        append([Bottom, Top], Outlines),
        append(Outlines, Pts),
        maplist([p(PX, _, PZ), PX-PZ]>>true, Pts, XZ),
        convex_hull_(XZ, Hull),
        maplist([PX-PZ, p(PX, 0, PZ)]>>true, Hull, HullPts),
        format("<g class=\"part~w\" id=\"side-part-~w\" data-part=\"~w\" \c
                data-type=\"~w\" data-x=\"~3f\" data-y=\"~3f\" \c
                data-z=\"~3f\">", [HC, P, P, Type, X, Y, Z]),
        polygon_(side_xy_(L), HullPts, ""),
        format("</g>~n", [])
    ).

x_extent_(Nx, Ox, X-Y, Lo0-Hi0, Lo-Hi) :-
    V is Nx * X + Ox * Y,
    Lo is min(Lo0, V),
    Hi is max(Hi0, V).

% Andrew's monotone chain.
convex_hull_(Pts0, Hull) :-
    sort(Pts0, Pts),
    (   Pts = [_, _, _|_]
    ->  chain_(Pts, [], Lower),
        reverse(Pts, RPts),
        chain_(RPts, [], Upper),
        Lower = [_|L1], Upper = [_|U1],
        reverse(L1, LR), reverse(U1, UR),
        append(LR, UR, Hull)
    ;   Hull = Pts
    ).

chain_([], Acc, Acc).
chain_([P|Ps], Acc0, Acc) :-
    pop_(Acc0, P, Acc1),
    chain_(Ps, [P|Acc1], Acc).

pop_([B, A|Rest], P, Acc) :-
    cross_(A, B, P, C),
    C =< 0,
    !,
    pop_([A|Rest], P, Acc).
pop_(Acc, _, Acc).

cross_(AX-AY, BX-BY, PX-PY, C) :-
    C is (BX - AX) * (PY - AY) - (BY - AY) * (PX - AX).

arm_svg_(View, L, arm(Points, Fingers), Kind) :-
    proj_(View, L, Proj),
    (   Kind == ghost
    ->  format("<g class=\"ghost\">", [])
    ;   true
    ),
    format("<polyline class=\"arm\"", []),
    (   Kind == arm
    ->  format(" id=\"~w-arm\"", [View])
    ;   true
    ),
    format(" data-points=\"", []),
    forall(member(p(X, Y, Z), Points), format("~3f,~3f,~3f;", [X, Y, Z])),
    format("\" points=\"", []),
    forall(member(P, Points),
           ( call(Proj, P, SX, SY), format("~1f,~1f ", [SX, SY]) )),
    format("\"/>", []),
    forall(member(P, Points),
           ( call(Proj, P, SX, SY),
             format("<circle class=\"joint\" cx=\"~1f\" cy=\"~1f\" \c
                     r=\"6\"/>", [SX, SY]) )),
    forall(member([A, B], Fingers),
           ( call(Proj, A, AX, AY), call(Proj, B, BX, BY),
             format("<line class=\"finger\" x1=\"~1f\" y1=\"~1f\" \c
                     x2=\"~1f\" y2=\"~1f\"/>", [AX, AY, BX, BY]) )),
    (   Kind == ghost
    ->  format("</g>", [])
    ;   true
    ),
    nl.

proj_(top, L, top_xy_(L)).
proj_(side, L, side_xy_(L)).

% A scale bar of a round length about a fifth of the view's width.
scale_bar_(View, _, X, Y, Width) :-
    Target is Width / 5,
    member(Len, [1000, 500, 200, 100, 50, 20, 10]),
    Len =< Target,
    !,
    X2 is X + Len,
    format("<g class=\"scalebar\" id=\"~w-scale\" data-mm=\"~w\">\c
            <line x1=\"~1f\" y1=\"~1f\" x2=\"~1f\" y2=\"~1f\" \c
            stroke=\"black\" stroke-width=\"3\"/>\c
            <text x=\"~1f\" y=\"~1f\" font-size=\"14\">~w mm</text></g>~n",
           [View, Len, X, Y, X2, Y, X2 + 6, Y + 5, Len]).
scale_bar_(_, _, _, _, _).

% ----------------------------------------------------------------------
% The affixment graph

%!  view_graph_svg(+World, -SVG) is det.
%
%   The affixment graph as SVG: the arcs between different parts (and
%   the world's features and the gripper), as in the `world` listing,
%   each node a labelled box and each arc a line with each end's flag
%   written at that end (F fixed: the far node moves with this one;
%   u unfixed).  Nodes are in columns by their distance from the
%   world and the gripper.
%   @error type_error(world, World)

view_graph_svg(World, SVG) :-
    findall(arc(N1, F1, Label, F2, N2),
            ( world_arc(World, arc(N1, F1, t(Label, _), F2, N2)),
              N1 = node(_, P1), N2 = node(_, P2),
              P1 \== P2, P1 \== robot, P2 \== robot
            ),
            Arcs0),
    % A feature in the graph hangs from its part's reference frame.
    findall(arc(node(P, P), F1, Label, F2, node(F, P)),
            ( member(arc(A, _, _, _, B), Arcs0),
              member(node(F, P), [A, B]),
              F \== P, P \== world,
              world_arc(World, arc(node(P, P), F1, t(Label, _), F2,
                                   node(F, P)))
            ),
            FeatArcs0),
    sort(FeatArcs0, FeatArcs),
    append(Arcs0, FeatArcs, Arcs),
    findall(N, ( member(arc(A, _, _, _, B), Arcs), ( N = A ; N = B ) ), Ns0),
    sort(Ns0, Nodes),
    graph_depths_(Arcs, Nodes, Depths),
    layer_positions_(Depths, Pos),
    ( Pos == [] -> MaxX = 200, MaxY = 60
    ; findall(X, member(_-xy(X, _), Pos), Xs), max_list(Xs, MaxX0),
      findall(Y, member(_-xy(_, Y), Pos), Ys), max_list(Ys, MaxY0),
      MaxX is MaxX0 + 200, MaxY is MaxY0 + 40
    ),
    with_output_to(string(SVG),
                   graph_doc_(Arcs, Pos, MaxX, MaxY)).

graph_depths_(Arcs, Nodes, Depths) :-
    include([node(_, P)]>>(P == world ; P == gripper), Nodes, Roots),
    list_to_assoc([], D0),
    foldl([N, A0, A]>>put_assoc(N, A0, 0, A), Roots, D0, D1),
    graph_bfs_(Roots, Arcs, D1, D2),
    (   assoc_to_values(D2, Ds), max_list(Ds, Max)
    ->  Far is Max + 1
    ;   Far = 0
    ),
    findall(N-D, ( member(N, Nodes),
                   (   get_assoc(N, D2, D0x) -> D = D0x ; D = Far ) ),
            Depths).

graph_bfs_([], _, D, D).
graph_bfs_([N|Q], Arcs, D0, D) :-
    get_assoc(N, D0, K),
    K1 is K + 1,
    findall(M, ( member(arc(A, _, _, _, B), Arcs),
                 ( A == N -> M = B ; B == N -> M = A ) ), Ms),
    foldl(graph_visit_(K1), Ms, D0-Q, D1-Q2),
    graph_bfs_(Q2, Arcs, D1, D).

% A node reached at depth K1: kept at its first depth, queued once.
graph_visit_(K1, M, S0-Q0, S-Q1) :-
    (   get_assoc(M, S0, _)
    ->  S = S0, Q1 = Q0
    ;   put_assoc(M, S0, K1, S),
        append(Q0, [M], Q1)
    ).

layer_positions_(Depths, Pos) :-
    transpose_pairs(Depths, ByDepth0),      % Depth-Node, sorted
    group_pairs_by_key(ByDepth0, Layers),
    findall(N-xy(X, Y),
            ( member(D-Ns, Layers),
              nth0(I, Ns, N),
              X is 20 + D * 230,
              Y is 30 + I * 34 ),
            Pos).

graph_doc_(Arcs, Pos, W, H) :-
    format("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"graph\" \c
            viewBox=\"0 0 ~0f ~0f\" width=\"~0f\" height=\"~0f\" \c
            font-family=\"sans-serif\" font-size=\"12\">~n", [W, H, W, H]),
    format("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>~n", []),
    forall(member(A, Arcs), graph_arc_(Pos, A)),
    forall(member(N-xy(X, Y), Pos), graph_node_(N, X, Y)),
    format("</svg>~n", []).

graph_arc_(Pos, arc(N1, F1, Label, F2, N2)) :-
    memberchk(N1-xy(X1, Y1), Pos),
    memberchk(N2-xy(X2, Y2), Pos),
    (   X1 < X2
    ->  AX is X1 + 160, BX = X2
    ;   X1 > X2
    ->  AX = X1, BX is X2 + 160
    ;   AX is X1 + 80, BX is X2 + 80
    ),
    ( F1 == fixed, F2 == fixed -> Dash = "" ; Dash = " stroke-dasharray=\"5 3\"" ),
    label_text_(Label, LT),
    node_text_(N1, T1), node_text_(N2, T2),
    flag_letter_(F1, L1), flag_letter_(F2, L2),
    MX is (AX + BX) / 2, MY is (Y1 + Y2) / 2,
    E1X is AX + (BX - AX) * 0.1, E1Y is Y1 + (Y2 - Y1) * 0.1,
    E2X is AX + (BX - AX) * 0.85, E2Y is Y1 + (Y2 - Y1) * 0.85,
    format("<g class=\"arc\" data-from=\"~w\" data-to=\"~w\" \c
            data-flags=\"~w ~w\" data-label=\"~w\">\c
            <line x1=\"~1f\" y1=\"~1f\" x2=\"~1f\" y2=\"~1f\" \c
            stroke=\"#345\"~s/>\c
            <text x=\"~1f\" y=\"~1f\" fill=\"#a40\">~w</text>\c
            <text x=\"~1f\" y=\"~1f\" fill=\"#a40\">~w</text>\c
            <text x=\"~1f\" y=\"~1f\" fill=\"#357\">~w</text></g>~n",
           [T1, T2, F1, F2, LT, AX, Y1, BX, Y2, Dash, E1X, E1Y - 3, L1,
            E2X, E2Y - 3, L2, MX, MY + 12, LT]).

flag_letter_(fixed, 'F').
flag_letter_(unfixed, u).

label_text_(feat(P, F), T) :- !, format(atom(T), "~w.~w", [P, F]).
label_text_(w(P), T) :- !, format(atom(T), "W.~w", [P]).
label_text_(u(L), T) :- !, format(atom(T), "U.~w", [L]).
label_text_(xyzrpy(_, _, _, _, _, _), xyzrpy) :- !.
label_text_(L, T) :- format(atom(T), "~w", [L]).

node_text_(node(world, world), world) :- !.
node_text_(node(w(P), world), T) :- !, format(atom(T), "W.~w", [P]).
node_text_(node(L, world), L) :- !.
node_text_(node(P, P), P) :- !.
node_text_(node(F, P), T) :- format(atom(T), "~w.~w", [P, F]).

graph_node_(N, X, Y) :-
    node_text_(N, T),
    Y0 is Y - 13,
    format("<g class=\"node\" data-node=\"~w\"><rect x=\"~1f\" y=\"~1f\" \c
            width=\"160\" height=\"20\" rx=\"5\" fill=\"#eef\" \c
            stroke=\"#668\"/><text x=\"~1f\" y=\"~1f\">~w</text></g>~n",
           [T, X, Y0, X + 6, Y + 1, T]).

% ----------------------------------------------------------------------
% A camera's picture

%!  view_camera_svg(+World, +Shot, -SVG) is det.
%
%   What camera Camera saw, as SVG in camera coordinates (mm on the
%   table from pixel (0, 0), x right, y down: doc/world.md): the
%   image's outline, and for each object the station reported its
%   outline (the object library's silhouette of its type at the
%   reported pose; an object the library does not know, UNKNOWN or
%   BORDER, is a circle), its name, its centroid and an arrow along its
%   reported x axis.  Shot is `shot(Camera, Objects)`, Objects the
%   station's `object(N, Name, X, Y, Angle)` reports.
%   @error tskmstr(unknown_camera(Camera))

view_camera_svg(World, shot(Camera, Objects), SVG) :-
    must_be(list, Objects),
    world_cameras(World, Cameras),
    (   memberchk(Camera-Props, Cameras)
    ->  true
    ;   throw(error(tskmstr(unknown_camera(Camera)), _))
    ),
    option(image(IW, IH), Props),
    option(scale(S), Props),
    W is IW * S, H is IH * S,
    with_output_to(string(SVG),
                   camera_doc_(World, Camera, W, H, Objects)).

camera_doc_(World, Camera, W, H, Objects) :-
    W1 is W + 20, H1 is H + 20,
    format("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"camera\" \c
            data-camera=\"~w\" viewBox=\"-10 -10 ~1f ~1f\" \c
            width=\"~0f\" height=\"~0f\" font-family=\"sans-serif\">~n",
           [Camera, W1, H1, W1, H1]),
    format("<rect x=\"0\" y=\"0\" width=\"~1f\" height=\"~1f\" \c
            fill=\"#222\"/>~n", [W, H]),
    forall(member(O, Objects), blob_svg_(World, O)),
    length(Objects, NO),
    format("<text x=\"4\" y=\"14\" fill=\"#ccc\" font-size=\"12\">camera \c
            ~w: ~d object(s)</text>~n", [Camera, NO]),
    format("</svg>~n", []).

blob_svg_(World, object(N, Name, X, Y, Angle)) :-
    downcase_atom(Name, Type),
    (   world_object_type(World, Type, Props),
        option(silhouette(Shapes), Props)
    ->  exclude([Sh]>>(Sh = hole(_)), Shapes, Solid),
        maplist(shape_outline_, Solid, Outlines),
        Known = true
    ;   shape_outline_(circle(0, 0, 15), C),
        Outlines = [C],
        Known = false
    ),
    A is Angle * pi / 180,
    Cs is cos(A), Sn is sin(A),
    ( Known == true -> Stroke = "#6f6", upcase_atom(Name, Text)
    ; Stroke = "#f66", Text = 'UNKNOWN'
    ),
    format("<g class=\"blob\" data-n=\"~w\" data-name=\"~w\" \c
            data-x=\"~3f\" data-y=\"~3f\" data-angle=\"~3f\">",
           [N, Text, X, Y, Angle]),
    forall(member(O, Outlines),
           ( format("<polygon fill=\"none\" stroke=\"~s\" stroke-width=\"1.5\" \c
                     points=\"", [Stroke]),
             forall(member(U-V, O),
                    ( PX is X + U * Cs - V * Sn, PY is Y + U * Sn + V * Cs,
                      format("~1f,~1f ", [PX, PY]) )),
             format("\"/>", [])
           )),
    AX is X + 30 * Cs, AY is Y + 30 * Sn,
    format("<line x1=\"~1f\" y1=\"~1f\" x2=\"~1f\" y2=\"~1f\" \c
            stroke=\"#ff0\" stroke-width=\"2\"/>\c
            <circle cx=\"~1f\" cy=\"~1f\" r=\"3\" fill=\"#ff0\"/>\c
            <text x=\"~1f\" y=\"~1f\" fill=\"white\" font-size=\"12\">\c
            ~w</text></g>~n",
           [X, Y, AX, AY, X, Y, X + 8, Y - 8, Text]).

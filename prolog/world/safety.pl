/*  Geometric safety: would a target put the gripper, or a part it holds,
    below the table or inside another part?  Is a goal frame already
    taken?  Is a grasp or a gripper value allowed?  (Issue 12, section 3.)

    Pure and data-driven: the geometry is the cell's (the table plane,
    every part type's silhouette extruded to its height) and the robot
    description's (gripper_box/2); the tolerances are settings.  Nothing
    here moves anything: each check takes a world model value and
    answers a verdict, ok or refused(Reason).  What is kept from one
    check to the next (per thread, in global variables) are memos of
    pure functions, so that the checks of a plan's many waypoints cost
    little: the last few scenes, the held parts' pieces, the obstacle
    pieces placed for a scene and the clearances (margins) at the last
    waypoint checked; a verdict is the one the full test gives.
*/
:- module(safety,
          [ safety_pose/4,              % +World, +GripperHT, +Options, -V
            safety_scene/3,             % +World, +Options, -Scene
            safety_scene_pose/3,        % +Scene, +GripperHT, -Verdict
            safety_scene_sweep_test/2,  % +Scene, -Test
            safety_goal_free/4,         % +World, +Target, +Moving, -V
            safety_grasp/2,             % +World, -Verdict
            safety_gripper_value/3,     % +Robot, +Units, -Verdict
            safety_gripper_ht/3,        % +World, +T6, -GripperHT
            safety_held_parts/2,        % +World, -Parts
            safety_message//1,          % +Reason
            safety_reason_text/2        % +Reason, -String
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(settings)).
:- use_module(world).
:- use_module(world_graph, [world_node_arcs/3]).   % (not reexported)
:- use_module('../kinematics').

/** <module> Safety of targets, goals, grasps and gripper values

Lengths are millimetres, poses HTs in world coordinates (as
world_location/3 gives them).  A Verdict is `ok` or `refused(Reason)`,
Reason one of

    below_table(What, Depth)     What (gripper or part(P)) would reach
                                 Depth mm below the table surface
    inside(What, Part, Depth)    What would be Depth mm inside Part
    occupied(Node, Part)         Part already stands on the frame Node
    holding(Part)                the gripper already holds Part
    gripper_range(U, Lo, Hi)     gripper value U outside Lo..Hi units
    gripper_not_whole(U)         gripper value U is not an integer

each rendered in words by safety_message//1 (and by prolog:message//1
for safety_refused(Reason) and error(tskmstr(unsafe(Reason)), _)).

The volumes (doc/world.md, "Safety"):

  - a part is its silhouette extruded over its height, z in [-H, 0] of
    its reference frame; each shape is a convex piece (a circle the
    regular polygon circumscribing it, a concave polygon its convex
    hull); holes are not cut out;
  - the gripper is the robot description's gripper_box(Box, fingers(L)),
    a box in the gripper frame; its last L mm towards the fingertips are
    the fingers, which may enclose the part being grasped;
  - two volumes collide when they overlap by more than the clearance
    along every separating axis (the separating-axis test on convex
    prisms); the depth reported is the least overlap, how far one would
    have to move to clear the other.
*/

:- setting(clearance, number, 1.0,
           'Overlap (mm) below which two volumes, or a volume and the \c
            table, only touch: a part set down on another, or on the \c
            table, is not inside it').
:- setting(circle_sides, between(3, 360), 16,
           'Sides of the regular polygon that stands for a circle of a \c
            silhouette (it circumscribes the circle)').

% ----------------------------------------------------------------------
% Poses

%!  safety_pose(+World, +GripperHT, +Options, -Verdict) is det.
%
%   Would the gripper frame at GripperHT (world coordinates), and the
%   parts it holds, be safe?  Refused when the gripper box, a gripper
%   frame or a held part would be below the table surface (the deepest
%   point is reported), or else when the gripper box or a held part
%   would be inside another part (the deepest overlap is reported).
%   Options:
%
%     - held(Parts)  a part, a list of parts or `none`: what moves with
%       the gripper, at its present location relative to the gripper.
%       Default: the parts of World's tool assembly (safety_held_parts/2).
%     - grasp(Part)  the part being grasped at this target (`none` by
%       default): the fingers may enclose it, the rest of the box not.
%     - insert(Part) the part a held part is inserted into at this
%       target (the target of an `into` move; `none` by default): the
%       held parts may enter it, the gripper not.
%     - clearance(Mm) instead of the setting safety:clearance.
%
%   @error type_error(world, W), type_error(ht, HT), type_error(list, O)
%   @error domain_error(safety_option, O) for an unknown option
%   @error tskmstr(unknown_part(P)) for a held, grasped or inserted
%          part the world model does not know
%   @error tskmstr(fixed_to_world(Node)) when the arm holds a part
%          clamped to the world

safety_pose(World, GripperHT, Options, Verdict) :-
    safety_scene(World, Options, Scene),
    safety_scene_pose(Scene, GripperHT, Verdict).

%!  safety_scene(+World, +Options, -Scene) is det.
%
%   Everything of safety_pose/4 that does not depend on the target: the
%   obstacles in world coordinates, the gripper box and the held parts
%   relative to the gripper.  For many targets in one world (the
%   waypoints of a path), make the scene once and check each target
%   with safety_scene_pose/3.  Options and errors as safety_pose/4.
%   The scene of a world that differs from one of the last few only by
%   the arm's T6 (the next motion of a plan, the next command) is the
%   scene made then (scene_memo_/3).

safety_scene(World, Options, Scene) :-
    world_robot(World, Robot),
    world_parts(World, Parts),
    world_config_key(World, Config),    % (the robot and types, hashed)
    world_table_z(World, TableZ),
    must_be(list, Options),
    maplist(check_option_, Options),
    (   option(clearance(Tol), Options)
    ->  true
    ;   setting(clearance, Tol)
    ),
    setting(circle_sides, Sides),
    (   scene_last_(World, Options, Tol, Sides, Scene0)
    ->  Scene = Scene0
    ;   scene_arcs_(World, Arcs, T6),
        % (what differs most, and costs least to compare, first)
        Key = key(Options, Tol, Sides, Parts, TableZ, Arcs, Config),
        (   scene_recent_(Key, T6, Scene0, Arm0)
        ->  Scene = Scene0,
            Arm = Arm0
        ;   scene_memo_(Key, T6, Scene0, Arm0)
        ->  Scene = Scene0,
            Arm = Arm0
        ;   make_scene_(World, Options, Robot, Parts, TableZ, Tol, Sides,
                        Scene),
            scene_arm_(Scene, World, T6, Arm),
            scene_remember_(Key, Arm, Scene)
        ),
        scene_last_remember_(World, Options, Tol, Sides, Scene),
        scene_recent_remember_(Key, Arm, Scene)
    ).

% The scenes of the last three worlds asked about, by the world term itself
% (same_term/2: this very term, so the same arcs, robot, parts, types and
% table): the world a motion ends in is the world the next starts from,
% and its scene was made (or found) for the target check of the one
% before (which comes before the check of the way there, so three).
% Kept in a backtrackable global variable (b_setval/2: the terms are
% referred to, not copied, and forgotten on backtracking), so only
% within the computation that made them; the memo above is for the rest.
% (World terms are never changed in place.)
scene_last_(World, Options, Tol, Sides, Scene) :-
    nb_current(safety_scene_last, Last),
    member(sc(W, O, T, S, Scene0), Last),
    same_term(W, World),
    O == Options,
    T == Tol,
    S == Sides,
    !,
    Scene = Scene0.

% The keys of the last four scenes found or made, by key, as the memo
% below but in a backtrackable global variable (not copied): the robot
% and the object library of a key are its world's configuration key
% (world_config_key/2: their hash, an atom), and the rest is compared
% with terms just used.
scene_recent_(Key, T6, Scene, Arm) :-
    nb_current(safety_scene_recent, Recent),
    Key = key(O, T, S, P, TZ, A, C),
    member(r(key(O0, T0, S0, P0, TZ0, A0, C0), Arm, Scene0), Recent),
    C0 == C,
    O0 == O, T0 == T, S0 == S, TZ0 == TZ, P0 == P, A0 == A,
    (   Arm == any
    ->  true
    ;   Arm == T6
    ),
    !,
    Scene = Scene0.

scene_recent_remember_(Key, Arm, Scene) :-
    (   nb_current(safety_scene_recent, Recent0)
    ->  first_n_(3, Recent0, Kept)
    ;   Kept = []
    ),
    b_setval(safety_scene_recent, [r(Key, Arm, Scene)|Kept]).

scene_last_remember_(World, Options, Tol, Sides, Scene) :-
    (   nb_current(safety_scene_last, Last0)
    ->  first_n_(2, Last0, Kept)
    ;   Kept = []
    ),
    b_setval(safety_scene_last, [sc(World, Options, Tol, Sides, Scene)|Kept]).

% The scene's memo.  A scene is a pure function of the world model's
% arcs, its robot, parts, types and table, the options and the settings
% (the robot and types by the configuration's key, world_config_key/2);
% of the arcs, the arm's T6 arc counts only when an obstacle may be
% located through the arm (scene_arm_/4).  So the scene of a world that
% differs from an earlier one only by where the arm is (the next motion
% of a plan, the waypoints' worlds, the next command) is the scene made
% then.  The last few are kept (a global variable, per thread), as the
% held pieces are (moved_pieces_/3).
% The arcs of the key are the world's arcs with the T6 left out
% (world_arcs_key/4: its arc set, the T6's transform masked; a world
% whose T6 alone was replaced has the same, compared in a few steps).
scene_arcs_(World, Arcs, T6) :-
    (   world_t6(World, T6)
    ->  true
    ;   T6 = none
    ),
    world_arcs_key(World, node(base, robot), node(t6, robot), Arcs).

scene_memo_(Key, T6, Scene, Arm) :-
    nb_current(safety_scene_memo, Memo),
    member(m(Key0, Arm0, Scene0), Memo),
    Key0 == Key,
    (   Arm0 == any
    ->  true
    ;   Arm0 == T6
    ),
    !,
    Scene = Scene0,
    Arm = Arm0.

scene_remember_(Key, Arm, Scene) :-
    (   nb_current(safety_scene_memo, Memo0)
    ->  true
    ;   Memo0 = []
    ),
    first_n_(3, Memo0, Kept),
    nb_setval(safety_scene_memo, [m(Key, Arm, Scene)|Kept]).

% any when no obstacle has a frame joined to the arm (t6 and what hangs
% on it) by a chain of arcs that does not pass the robot's base; else
% the T6 itself, which the memo then compares too.
% The chain is followed through the world's index (the arcs at each
% node, world_node_arcs/3), not by looking at every arc for each node,
% and no further than the first frame of an obstacle it reaches.
scene_arm_(Scene, World, T6, Arm) :-
    arg(7, Scene, Obstacles),
    findall(P, member(obstacle(P, _, _), Obstacles), Ps),
    (   arm_reaches_([node(t6, robot)], World, [node(t6, robot)], Ps)
    ->  Arm = T6
    ;   Arm = any
    ).

% arm_reaches_(+Queue, +World, +Seen, +Parts): a frame of one of Parts
% is joined to a node of Queue by a chain of arcs not through the
% robot's base (Seen the nodes met so far).
arm_reaches_([N|Ns], World, Seen0, Ps) :-
    world_node_arcs(World, N, Arcs),
    findall(M, ( member(arc(A, _, _, _, B), Arcs),
                 (   A == N
                 ->  M = B
                 ;   B == N
                 ->  M = A
                 ),
                 M \== node(base, robot),
                 \+ memberchk(M, Seen0)
               ),
            New0),
    sort(New0, New),
    (   member(node(_, P), New),
        memberchk(P, Ps)
    ->  true
    ;   append(Seen0, New, Seen),
        append(Ns, New, Queue),
        arm_reaches_(Queue, World, Seen, Ps)
    ).

make_scene_(World, Options, Robot, Parts, TableZ, Tol, Sides, Scene) :-
    (   option(held(Held0), Options)
    ->  held_list_(Held0, Held)
    ;   safety_held_parts(World, Held)
    ),
    option(grasp(Grasp), Options, none),
    option(insert(Insert), Options, none),
    maplist(known_part_(Parts), Held),
    exclude(==(none), [Grasp, Insert], Named),
    maplist(known_part_(Parts), Named),
    gripper_volume_(Robot, Box, Palm),
    % one search from the gripper and one from the world locate all
    gripper_frame_nodes_(World, FrameNodes),
    findall(node(P, P), member(P, Held), HeldNodes),
    append(FrameNodes, HeldNodes, GNodes),
    world_locations(World, node(gripper, gripper), GNodes, GHTs),
    length(FrameNodes, NF),
    length(FrameHTs, NF),
    append(FrameHTs, HeldHTs, GHTs),
    maplist(frame_origin_, FrameNodes, FrameHTs, Frames),
    maplist(held_part_(World, Sides), Held, HeldHTs, HeldParts),
    exclude(held_entry_(Held), Parts, Others),
    findall(node(P, P), member(P-_, Others), ONodes),
    world_locations(World, node(world, world), ONodes, OHTs),
    pairs_keys_values(Located, Others, OHTs),
    findall(obstacle(P, HT, Pieces),
            ( member(P-Type-HT, Located),
              part_pieces_(World, Type, Sides, Local),
              foldl(obstacle_piece_(P, HT), Local, Pieces, 1, _)
            ),
            Obstacles),
    quick_spheres_(Box, Palm, Frames, HeldParts, Obstacles, Grasp, Insert,
                   Quick),
    scene_sweep_test_(TableZ, Tol, Quick, Test),
    Scene = safety_scene(TableZ, Tol, Box, Palm, Frames, HeldParts,
                         Obstacles, Grasp, Insert, Quick, Test).

check_option_(O) :-
    (   var(O)
    ->  instantiation_error(O)
    ;   O = held(P), ( atom(P) ; is_list(P) )
    ->  true
    ;   O = grasp(P), atom(P)
    ->  true
    ;   O = insert(P), atom(P)
    ->  true
    ;   O = clearance(C), number(C), C >= 0
    ->  true
    ;   domain_error(safety_option, O)
    ).

held_list_(none, []) :- !.
held_list_(Ps, Ps) :- is_list(Ps), !, must_be(list(atom), Ps).
held_list_(P, [P]).

known_part_(Parts, P) :-
    (   memberchk(P-_, Parts)
    ->  true
    ;   throw(error(tskmstr(unknown_part(P)), _))
    ).

%!  safety_held_parts(+World, -Parts) is det.
%
%   The parts of World's tool assembly (what moves with the arm), the
%   one nearest the gripper first (fewest arcs from the last link), so
%   that a pallet carried with its bolts on it comes before them.
%   @error tskmstr(fixed_to_world(Node)) as world_tool_assembly/2

safety_held_parts(World, Parts) :-
    world_tool_assembly(World, Assembly),
    world_parts(World, All),
    findall(N-P, ( member(P-_, All),
                   world_tool_path(Assembly, node(P, P), Steps),
                   length(Steps, N) ),
            Pairs),
    keysort(Pairs, Sorted),
    pairs_values(Sorted, Parts).

% The gripper box and its palm (the box without the fingers), pieces in
% the gripper frame, or none for a robot without a gripper_box.
gripper_volume_(Robot, none, none) :-
    Robot == none,
    !.
gripper_volume_(Robot, Box, Palm) :-
    (   robot_property(Robot, gripper_box(B0, fingers(L0))),
        robot_property(Robot, length_unit(U))
    ->  unit_mm_(U, S),
        box_pieces_(B0, L0, S, Box, Palm)
    ;   Box = none,
        Palm = none
    ).

% Tabled: a pure function of the robot description's numbers.
:- table box_pieces_/5.

box_pieces_(box(X0a, Y0a, Z0a, X1a, Y1a, Z1a), L0, S, Box, Palm) :-
    maplist(scaled_(S), [X0a, Y0a, Z0a, X1a, Y1a, Z1a, L0],
            [X0, Y0, Z0, X1, Y1, Z1, L]),
    Rect = [X0-Y0, X1-Y0, X1-Y1, X0-Y1],
    poly_piece_(Rect, Z0, Z1, Box),
    Zp is Z1 - L,
    (   Zp > Z0
    ->  poly_piece_(Rect, Z0, Zp, Palm)
    ;   Palm = none
    ).

scaled_(S, A, B) :-
    B is A * S.

unit_mm_(m, 1000) :- !.
unit_mm_(_, 1).

held_entry_(Held, P-_) :-
    memberchk(P, Held).

% The gripper's frames (gripper and tool features), whose origins in the
% gripper frame must stay above the table too.
gripper_frame_nodes_(World, Nodes) :-
    findall(node(F, gripper), world_node(World, node(F, gripper)), Nodes).

frame_origin_(node(F, _), HT, V) :-
    (   F == gripper
    ->  V = v(0.0, 0.0, 0.0)
    ;   HT = ht(_, _, _, V)
    ).

% An obstacle's piece: its name (part and number), the local piece and
% its bounding sphere's centre in the world; the piece itself is placed
% only when something comes near it (placed_/5).
obstacle_piece_(P, HT, Local, op(P-I, Local, C), I, I1) :-
    I1 is I + 1,
    Local = lpiece(_, _, _, _, C0, _),
    C0 = c(X, Y, Z),
    point_world_(HT, v(X, Y, Z), C).

% A held part at Rel in the gripper frame: its pieces in that frame.
held_part_(World, Sides, P, Rel, held(P, Pieces)) :-
    world_part_type(World, P, Type),
    part_pieces_(World, Type, Sides, Local0),
    moved_pieces_(Local0, Rel, Pieces).

% Memoised: the pieces Local0 moved by Rel are a pure function of the two
% (ground) terms, and a part stays at the same Rel in the gripper from
% its grasp to its release, so the last few are kept (a global variable,
% per thread) rather than moved again for every check.
moved_pieces_(Local0, Rel, Pieces) :-
    (   nb_current(safety_moved_pieces, Memo),
        memberchk(m(Local0, Rel, Pieces0), Memo)
    ->  Pieces = Pieces0
    ;   maplist(piece_moved_(Rel), Local0, Pieces),
        (   nb_current(safety_moved_pieces, Memo0)
        ->  true
        ;   Memo0 = []
        ),
        first_n_(3, Memo0, Kept),
        nb_setval(safety_moved_pieces, [m(Local0, Rel, Pieces)|Kept])
    ).

first_n_(N, List, First) :-
    (   N > 0,
        List = [X|Xs]
    ->  First = [X|First1],
        N1 is N - 1,
        first_n_(N1, Xs, First1)
    ;   First = []
    ).

%!  safety_scene_pose(+Scene, +GripperHT, -Verdict) is det.
%
%   safety_pose/4 for a scene made by safety_scene/3.
%   @error type_error(safety_scene, S), type_error(ht, HT)

safety_scene_pose(Scene, G, Verdict) :-
    (   compound(Scene),
        Scene = safety_scene(TableZ, Tol, Box, Palm, Frames, Held,
                             Obstacles, Grasp, Insert, Quick, _)
    ->  true
    ;   must_be(nonvar, Scene),
        type_error(safety_scene, Scene)
    ),
    must_be_ht_(G),
    (   quick_foreign_(Scene, G)
    ->  Verdict = ok
    ;   last_exact_(Scene, G, Verdict0)
    ->  Verdict = Verdict0
    ;   quick_(Quick, G, TableZ, Tol, Q),
        (   Q == clear
        ->  Verdict = ok
        ;   Quick = quick(Id, _, _),
            exact_pose_(Q, Id, TableZ, Tol, Box, Palm, Frames, Held,
                        Obstacles, Grasp, Insert, G, Verdict),
            b_setval(safety_last_exact, e(Scene, G, Verdict))
        )
    ).

% The verdict of the last pose the exact test decided, when it is this
% very scene (same_term/2) and the same pose (==/2): a pure function of
% the two, kept in a backtrackable global variable (b_setval/2: the
% terms are referred to, not copied), so only within the computation
% that made it.  A motion that starts where it ends checks its start and
% its one sweep sample at the same pose in the same scene (a move of the
% gripper to the grasp point it is at).
last_exact_(Scene, G, Verdict) :-
    nb_current(safety_last_exact, e(Scene0, G0, Verdict0)),
    same_term(Scene0, Scene),
    G0 == G,
    Verdict = Verdict0.

%!  safety_scene_sweep_test(+Scene, -Test) is det.
%
%   The quick test of safety_scene_pose/3 (bounds first, below) as the
%   data of kinematics:robot_fk_tool_sweep_test/6, so that the samples
%   of a joint sweep are tested in one foreign call: Test is
%   sweep_test(TableZ, Tol, Things) compiled when the scene was made
%   (kinematics:sweep_test_compile/2, read once), one thing(C, R, Half, Points,
%   Spheres) per thing that moves with the gripper, each sphere(Where,
%   R, Obstacles) with the obstacle spheres s(X, Y, Z, R) the exact test
%   would test it against.  A pose that test shows clear is one whose
%   safety_scene_pose/3 verdict is `ok`; any other pose must be given
%   to safety_scene_pose/3, which decides (doc/world.md, "Speed").
%   @error type_error(safety_scene, S)

safety_scene_sweep_test(Scene, Test) :-
    (   compound(Scene),
        Scene = safety_scene(_, _, _, _, _, _, _, _, _, _, Test0)
    ->  Test = Test0
    ;   must_be(nonvar, Scene),
        type_error(safety_scene, Scene)
    ).

% The test as data, compiled (kinematics:sweep_test_compile/2) when the
% scene is made.
scene_sweep_test_(TableZ, Tol, quick(_, Moving, Colls), Compiled) :-
    sweep_things_(Moving, Colls, Things),
    sweep_test_compile(sweep_test(TableZ, Tol, Things), Compiled).

% Colls are in the order of the Moving things' spheres (quick_spheres_/8).
sweep_things_([], _, []).
sweep_things_([mv(thing(C, R, Half, Points), Where)|Ms], Colls0,
              [thing(C, R, Half, Points, Spheres)|Ts]) :-
    sweep_spheres_(Where, Colls0, Spheres, Colls),
    sweep_things_(Ms, Colls, Ts).

sweep_spheres_([], Colls, [], Colls).
sweep_spheres_([W|Ws], [c(R, Obs)|Colls0], [sphere(W, R, Obs)|Ss], Colls) :-
    sweep_spheres_(Ws, Colls0, Ss, Colls).

% The quick test in one foreign call (kinematics:sweep_test_clear/2: the
% arithmetic of quick_/5, which decides when it does not show the pose
% clear).
quick_foreign_(Scene, G) :-
    safety_scene_sweep_test(Scene, Test),
    sweep_test_clear(Test, G).

% The whole test: every point and piece placed; the table's only when
% the quick test could not show everything above it (Q unknown, not
% above).
exact_pose_(Q, Id, TableZ, Tol, Box, Palm, Frames, Held, Obstacles,
            Grasp, Insert, G, Verdict) :-
    gripper_world_(G, Box, Frames, GPoints, GPiece),
    maplist(held_world_(G), Held, HeldW),
    (   Q \== above,
        table_violation_(TableZ, Tol, GPoints, HeldW, Reason)
    ->  Verdict = refused(Reason)
    ;   (   Grasp == none
        ->  PalmW = none
        ;   piece_world_opt_(G, Palm, PalmW)
        ),
        findall(D-inside(What, O, D),
                collision_(Id, Tol, GPiece, PalmW, HeldW, Obstacles, Grasp,
                           Insert, What, O, D),
                Hits),
        Hits \== []
    ->  max_member(_-Reason, Hits),
        Verdict = refused(Reason)
    ;   Verdict = ok
    ).

% ----------------------------------------------------------------------
% The quick test: bounds first
%
% Most targets and waypoints are far from the table and from every
% other part.  The scene keeps, for each thing that moves with the
% gripper (the gripper itself: its box, its palm and its frame origins;
% each piece of a held part), in the gripper frame: the box along the
% gripper frame's axes round its points, the sphere about that box's
% middle that encloses the points and the pieces' bounding spheres (for
% the gripper the box's and the palm's), and the points themselves; and,
% in the world, the bounding sphere of every obstacle piece.  A thing is
% above the table when its sphere's lowest point, else its box's, else
% each of its points (the exact test's own arithmetic) is at most Tol
% below the surface; it is clear of the obstacles when its sphere meets
% none of theirs by more than Tol (the gripper's none but the grasped
% part's, its palm's sphere not the grasped part's, a held part's none
% but the part it goes into: the pairs the exact test tests).  When
% every thing is above the table and clear, no point of the exact test
% is below the table and no pair of pieces passes the exact test's first
% gate (spheres_meet_/5: each moving piece's sphere lies inside its
% thing's sphere), so the verdict is ok, as the exact test would give,
% with one point placed per thing instead of every corner.  When
% everything is above the table but a sphere meets one, the exact test
% decides on the parts alone; otherwise the exact test decides.

% quick(Id, Moving, Colls): Moving [mv(Thing, Where), ...], Thing as
% thing_/3 makes it, Where for each of its collision spheres `self` (the
% thing's sphere) or own(Centre) (the palm's, in the gripper frame);
% Colls [c(Radius, Obstacles), ...] those spheres in the same order, each
% with the obstacle spheres [s(X, Y, Z, R), ...] the exact test would
% test it against: the gripper against every part but the one grasped,
% its palm against that one, a held part against every part but the one
% it is inserted into.
quick_spheres_(Box, Palm, Frames, HeldParts, Obstacles, Grasp, Insert,
               quick(Id, Moving, Colls)) :-
    findall(P-s(X, Y, Z, R),
            ( member(obstacle(P, _, OPieces), Obstacles),
              member(op(_, lpiece(_, _, _, _, _, R), v(X, Y, Z)), OPieces)
            ),
            Fixed),
    gripper_thing_(Box, Palm, Frames, GS),
    (   GS == none
    ->  GMoving = [],
        GColls = []
    ;   Box == none
    ->  GMoving = [mv(GS, [])],
        GColls = []
    ;   GS = thing(_, R, _, _),
        spheres_except_(Fixed, Grasp, Others),
        (   Grasp == none
        ->  GMoving = [mv(GS, [self])],
            GColls = [c(R, Others)]
        ;   Palm = lpiece(_, _, _, _, c(Qx, Qy, Qz), Rp)
        ->  spheres_of_(Fixed, Grasp, Grasped),
            Rp1 is Rp + 1.0e-6,
            GMoving = [mv(GS, [self, own(v(Qx, Qy, Qz))])],
            GColls = [c(R, Others), c(Rp1, Grasped)]
        ;   GMoving = [mv(GS, [self])],
            GColls = [c(R, Others)]
        )
    ),
    spheres_except_(Fixed, Insert, NotInserted),
    findall(mv(Thing, [self])-c(R1, NotInserted),
            ( member(held(_, Pieces), HeldParts),
              member(moved(wpiece(Vs, _, C, R0)), Pieces),
              thing_([C-R0], Vs, Thing),
              Thing = thing(_, R1, _, _)
            ),
            HPairs),
    pairs_keys_values(HPairs, HMoving, HColls),
    append(GMoving, HMoving, Moving),
    append(GColls, HColls, Colls),
    variant_sha1(Moving-Colls, Id).

spheres_except_(Fixed, P, Spheres) :-
    findall(S, ( member(Q-S, Fixed), Q \== P ), Spheres).

spheres_of_(Fixed, P, Spheres) :-
    findall(S, member(P-S, Fixed), Spheres).

% thing(Centre, Radius, h(Hx, Hy, Hz), Points): Centre the middle of
% the box round Points, half its sides Hx, Hy, Hz; the sphere of Radius
% about it encloses the Points and the Spheres ([v(X, Y, Z)-R, ...]).
thing_(Spheres, Points, thing(C, R, h(Hx, Hy, Hz), Points)) :-
    findall(X-(Y-Z), member(v(X, Y, Z), Points), XYZ),
    pairs_keys_values(XYZ, Xs, YZ),
    pairs_keys_values(YZ, Ys, Zs),
    half_(Xs, Bx, Hx),
    half_(Ys, By, Hy),
    half_(Zs, Bz, Hz),
    C = v(Bx, By, Bz),
    foldl(farthest_(C), Points, 0.0, R0),
    foldl(enclosing_(C), Spheres, R0, R1),
    R is R1 + 1.0e-6.

half_(Vs, Mid, Half) :-
    min_list(Vs, Lo),
    max_list(Vs, Hi),
    Mid is (Lo + Hi) / 2,
    Half is (Hi - Lo) / 2 + 1.0e-6.

gripper_thing_(none, _, [], none) :-
    !.
gripper_thing_(Box, Palm, Frames, Thing) :-
    (   Box = lpiece(Poly, _, Z0, Z1, c(X, Y, Z), R0)
    ->  findall(v(Px, Py, Pz), ( member(Pz, [Z0, Z1]),
                                 member(Px-Py, Poly) ), Corners),
        S0 = [v(X, Y, Z)-R0]
    ;   Corners = [],
        S0 = []
    ),
    (   Palm = lpiece(_, _, _, _, c(Qx, Qy, Qz), Rp)
    ->  Spheres = [v(Qx, Qy, Qz)-Rp|S0]
    ;   Spheres = S0
    ),
    append(Frames, Corners, Points),
    thing_(Spheres, Points, Thing).

farthest_(C, V, R0, R) :-
    distance_(C, V, D),
    R is max(R0, D).

enclosing_(C, V-Rv, R0, R) :-
    distance_(C, V, D),
    R is max(R0, D + Rv).

distance_(v(Ax, Ay, Az), v(Bx, By, Bz), D) :-
    D is sqrt((Ax - Bx) ** 2 + (Ay - By) ** 2 + (Az - Bz) ** 2).

% quick_(+Quick, +G, +TableZ, +Tol, -Q): Q clear (the verdict is ok),
% above (everything is above the table; the parts decide) or unknown.
quick_(quick(Id, Moving, Colls), G, TableZ, Tol, Q) :-
    Low is TableZ - Tol,
    (   moving_above_(Moving, G, TableZ, Low, Tol, Centres, [])
    ->  (   nb_current(safety_margins, m(Id0, Centres0, Margins0)),
            Id0 == Id,
            still_apart_(Centres, Centres0, Margins0)
        ->  Q = clear
        ;   margins_(Colls, Centres, Tol, Margins)
        ->  nb_setval(safety_margins, m(Id, Centres, Margins)),
            Q = clear
        ;   Q = above
        )
    ;   Q = unknown
    ).

% Each thing above the table; the centres of its collision spheres in
% the world.
moving_above_([], _, _, _, _, Cs, Cs).
moving_above_([mv(thing(C, R, Half, Points), Where)|Ms], G, TableZ, Low,
              Tol, Cs0, Cs) :-
    point_world_(G, C, V),
    V = v(_, _, Z),
    (   Z - R >= Low
    ->  true
    ;   above_table_(G, Z, Half, Points, TableZ, Low, Tol)
    ),
    centres_(Where, V, G, Cs0, Cs1),
    moving_above_(Ms, G, TableZ, Low, Tol, Cs1, Cs).

centres_([], _, _, Cs, Cs).
centres_([W|Ws], V, G, [C|Cs0], Cs) :-
    (   W == self
    ->  C = V
    ;   W = own(L),
        point_world_(G, L, C)
    ),
    centres_(Ws, V, G, Cs0, Cs).

% The box's lowest corner (Zb the box's middle), else every point as
% table_violation_/5 computes it (point_world_/3's z, then TableZ - Z >
% Tol).
above_table_(G, Zb, h(Hx, Hy, Hz), Points, TableZ, Low, Tol) :-
    G = ht(v(_, _, Nz), v(_, _, Oz), v(_, _, Az), v(_, _, Pz)),
    (   Zb - (abs(Nz) * Hx + abs(Oz) * Hy + abs(Az) * Hz) - 1.0e-6 >= Low
    ->  true
    ;   \+ ( member(v(X, Y, Z), Points),
             Wz is Pz + X * Nz + Y * Oz + Z * Az,
             TableZ - Wz > Tol
           )
    ).

% The margins: how far each thing's sphere is from meeting the nearest
% obstacle sphere (by more than Tol); fails when one meets.  A thing
% that has moved less than its margin since the margins were taken (an
% earlier pose of the same scene: the waypoints of a path come one
% after the other) is still apart from every obstacle, so the next
% waypoint is tested by its displacement alone (the triangle
% inequality).  The margins are kept in a global variable, per thread,
% with the hash of the quick scene they belong to (variant_sha1/2).
margins_([], [], _, []).
margins_([c(R, Obs)|Cs], [v(X, Y, Z)|Vs], Tol, [M|Ms]) :-
    margin_(Obs, X, Y, Z, R, Tol, inf, M),
    margins_(Cs, Vs, Tol, Ms).

margin_([], _, _, _, _, _, M, M).
margin_([s(Bx, By, Bz, RB)|Ss], X, Y, Z, RA, Tol, M0, M) :-
    L is RA + RB - Tol,
    (   L =< 0
    ->  M1 = M0
    ;   Dx is X - Bx, Dy is Y - By, Dz is Z - Bz,
        D2 is Dx * Dx + Dy * Dy + Dz * Dz,
        D2 >= L * L,
        M1 is min(M0, sqrt(D2) - L)
    ),
    margin_(Ss, X, Y, Z, RA, Tol, M1, M).

still_apart_([], [], []).
still_apart_([v(X, Y, Z)|Cs], [v(X0, Y0, Z0)|C0s], [M|Ms]) :-
    (   M == inf
    ->  true
    ;   Dx is X - X0, Dy is Y - Y0, Dz is Z - Z0,
        M - sqrt(Dx * Dx + Dy * Dy + Dz * Dz) > 1.0e-6
    ),
    still_apart_(Cs, C0s, Ms).

must_be_ht_(G) :-
    (   compound(G),
        G = ht(v(A, B, C), v(D, E, F), v(H, I, J), v(K, L, M)),
        number(A), number(B), number(C), number(D), number(E), number(F),
        number(H), number(I), number(J), number(K), number(L), number(M)
    ->  true
    ;   must_be(nonvar, G),
        type_error(ht, G)
    ).

gripper_world_(G, Box, Frames, Points, Piece) :-
    points_world_(G, Frames, FramePoints),
    (   Box == none
    ->  Piece = none,
        Points = FramePoints
    ;   piece_world_(G, Box, Piece),
        Piece = wpiece(Verts, _, _, _),
        append(FramePoints, Verts, Points)
    ).

piece_world_opt_(_, none, none) :- !.
piece_world_opt_(G, Local, W) :- piece_world_(G, Local, W).

held_world_(G, held(P, Pieces), held(P, W)) :-
    maplist(piece_world_(G), Pieces, W).

% The deepest point below the table: the gripper's (box corners and
% frame origins) or a held part's.
table_violation_(TableZ, Tol, GPoints, HeldW, below_table(What, Depth)) :-
    findall(D-W,
            ( (   W = gripper,
                  lowest_z_(GPoints, Z)
              ;   member(held(P, Pieces), HeldW),
                  W = part(P),
                  findall(V, ( member(wpiece(Vs, _, _, _), Pieces),
                               member(V, Vs) ), Vs1),
                  lowest_z_(Vs1, Z)
              ),
              D is TableZ - Z,
              D > Tol
            ),
            Below),
    Below \== [],
    max_member(Depth-What, Below).

lowest_z_([v(_, _, Z0)|Vs], Z) :-
    lowest_z_(Vs, Z0, Z).

lowest_z_([], Z, Z).
lowest_z_([v(_, _, Zi)|Vs], Z0, Z) :-
    Z1 is min(Z0, Zi),
    lowest_z_(Vs, Z1, Z).

% What collides with obstacle O, Depth mm deep.  The fingers may
% enclose the part being grasped (only the palm is tested against it);
% held parts may enter the part they are inserted into.
collision_(Id, Tol, GPiece, PalmW, HeldW, Obstacles, Grasp, Insert,
           What, O, Depth) :-
    member(obstacle(O, HT, OPieces), Obstacles),
    (   What = gripper,
        (   O == Grasp
        ->  Piece = PalmW
        ;   Piece = GPiece
        ),
        Piece \== none,
        pieces_depth_(Id, Tol, [Piece], HT, OPieces, Depth)
    ;   O \== Insert,
        member(held(P, Pieces), HeldW),
        What = part(P),
        pieces_depth_(Id, Tol, Pieces, HT, OPieces, Depth)
    ).

% The deepest overlap of a moving piece in As with an obstacle piece in
% Bs (at HT); fails when none overlaps by more than Tol.
pieces_depth_(Id, Tol, As, HT, Bs, Depth) :-
    foldl(piece_depth_(Id, Tol, HT, Bs), As, none, Depth),
    Depth \== none.

piece_depth_(Id, Tol, HT, Bs, A, D0, D) :-
    foldl(pair_depth_(Id, Tol, HT, A), Bs, D0, D).

pair_depth_(Id, Tol, HT, A, op(K, Local, C), D0, D) :-
    A = wpiece(_, _, CA, RA),
    Local = lpiece(_, _, _, _, _, RB),
    (   spheres_meet_(CA, RA, C, RB, Tol),
        axis_meets_(A, HT, Local, Tol),
        placed_(Id, K, HT, Local, B),
        sat_depth_(Tol, A, B, D1)
    ->  (   D0 == none
        ->  D = D1
        ;   D is max(D0, D1)
        )
    ;   D = D0
    ).

% placed_(+Id, +K, +HT, +Local, -B): the obstacle piece K of the scene
% Id placed by HT, with its axes; the pieces placed for one scene are
% kept (a global variable, per thread), since an obstacle stays where it
% is for all the waypoints of a path that come near it.  The same
% numbers as piece_world_/3 and piece_axes_/3 give at each check.
placed_(Id, K, HT, Local, B) :-
    (   nb_current(safety_placed, placed(Id0, Ps)),
        Id0 == Id,
        memberchk(K-B0, Ps)
    ->  B = B0
    ;   piece_world_(HT, Local, wpiece(Vs, Axes, C, R)),
        piece_axes_(Axes, Ns, Es),
        B = wpiece(Vs, axes(Ns, Es), C, R),
        (   nb_current(safety_placed, placed(Id0, Ps0)),
            Id0 == Id
        ->  Ps = [K-B|Ps0]
        ;   Ps = [K-B]
        ),
        nb_setval(safety_placed, placed(Id, Ps))
    ).

% The obstacle's own axis, tested before it is placed: along the z axis
% of its frame it spans [Z0, Z1] from its origin, whatever its outline.
axis_meets_(wpiece(Vs, _, _, _), HT, lpiece(_, _, Z0, Z1, _, _), Tol) :-
    HT = ht(_, _, v(Ax, Ay, Az), v(Px, Py, Pz)),
    O is Px * Ax + Py * Ay + Pz * Az,
    project_(Vs, v(Ax, Ay, Az), Min, Max),
    min(Max - (O + Z0), (O + Z1) - Min) > Tol.

spheres_meet_(v(Ax, Ay, Az), RA, v(Bx, By, Bz), RB, Tol) :-
    Dist is sqrt((Ax - Bx) ** 2 + (Ay - By) ** 2 + (Az - Bz) ** 2),
    Dist < RA + RB - Tol.

% ----------------------------------------------------------------------
% Volumes: convex prisms
%
% A local piece is lpiece(Polygon, Dirs, Z0, Z1, Centre, Radius): a
% convex polygon (X-Y corners, counterclockwise) extruded over z in
% [Z0, Z1] of some frame, the unit directions of its edges (one of each
% parallel pair) and a bounding sphere.  In world coordinates it is
% wpiece(Corners, Axes, Centre, Radius): the corners, the face normals
% and edge directions (the prism's axis among both) and the sphere.
% Axes are made only when two pieces come near each other (most never
% do): local(HT, Dirs) for a local piece placed by HT, moved(HT, Ns, Es)
% for normals and edges given in the frame HT places, axes(Ns, Es).

part_pieces_(World, Type, Sides, Pieces) :-
    world_object_type(World, Type, Props),
    option(height(H), Props),
    option(silhouette(Shapes), Props),
    silhouette_pieces_(H, Shapes, Sides, Pieces).

% A pure function of the object library's data, tabled so that each
% silhouette is made into pieces once per process, not once per check.
:- table silhouette_pieces_/4.

silhouette_pieces_(H, Shapes, Sides, Pieces) :-
    Z0 is -H,
    foldl(shape_piece_(Sides, Z0), Shapes, Pieces, []).

shape_piece_(_, _, hole(_), Ps, Ps) :- !.
shape_piece_(Sides, Z0, Shape, [P|Ps], Ps) :-
    shape_polygon_(Shape, Sides, Poly),
    poly_piece_(Poly, Z0, 0, P).

shape_polygon_(circle(X, Y, R), N, Poly) :-
    Rc is R / cos(pi / N),
    N1 is N - 1,
    findall(Px-Py, ( between(0, N1, I),
                     T is 2 * pi * I / N,
                     Px is X + Rc * cos(T),
                     Py is Y + Rc * sin(T) ),
            Poly).
shape_polygon_(rect(Cx, Cy, W, H, Deg), _, Poly) :-
    C is cos(Deg * pi / 180), S is sin(Deg * pi / 180),
    Hw is W / 2, Hh is H / 2,
    findall(Px-Py, ( member(A-B, [(-Hw)-(-Hh), Hw-(-Hh), Hw-Hh, (-Hw)-Hh]),
                     Px is Cx + A * C - B * S,
                     Py is Cy + A * S + B * C ),
            Poly).
shape_polygon_(polygon(Ps), _, Hull) :-
    convex_hull_(Ps, Hull).

% Andrew's monotone chain: the hull, counterclockwise, no collinear
% corners.
convex_hull_(Ps, Hull) :-
    maplist(float_point_, Ps, Fs),
    sort(Fs, Sorted),
    half_hull_(Sorted, Lower),
    reverse(Sorted, Rev),
    half_hull_(Rev, Upper),
    append(L1, [_], Lower),
    append(U1, [_], Upper),
    append(L1, U1, Hull).

float_point_(X-Y, Xf-Yf) :-
    Xf is float(X),
    Yf is float(Y).

half_hull_(Ps, Hull) :-
    foldl(hull_push_, Ps, [], RevHull),
    reverse(RevHull, Hull).

hull_push_(P, Stack0, Stack) :-
    (   Stack0 = [B, A|Rest],
        cross2_(A, B, P, Z),
        Z =< 0
    ->  hull_push_(P, [A|Rest], Stack)
    ;   Stack = [P|Stack0]
    ).

cross2_(Ax-Ay, Bx-By, Cx-Cy, Z) :-
    Z is (Bx - Ax) * (Cy - Ay) - (By - Ay) * (Cx - Ax).

poly_piece_(Poly, Z0, Z1, lpiece(Poly, Dirs, Z0, Z1, c(Cx, Cy, Cz), R)) :-
    Poly = [First|_],
    append(Poly, [First], Closed),
    edge_dirs_(Closed, [], Dirs),
    pairs_keys_values(Poly, Xs, Ys),
    min_list(Xs, X0), max_list(Xs, X1),
    min_list(Ys, Y0), max_list(Ys, Y1),
    Cx is (X0 + X1) / 2, Cy is (Y0 + Y1) / 2, Cz is (Z0 + Z1) / 2,
    R is sqrt((X1 - X0) ** 2 + (Y1 - Y0) ** 2 + (Z1 - Z0) ** 2) / 2.

edge_dirs_([_], Dirs0, Dirs) :-
    !,
    reverse(Dirs0, Dirs).
edge_dirs_([Ax-Ay, Bx-By|Ps], Dirs0, Dirs) :-
    Dx is Bx - Ax, Dy is By - Ay,
    L is sqrt(Dx * Dx + Dy * Dy),
    (   L > 1.0e-9,
        Ux is Dx / L, Uy is Dy / L,
        \+ ( member(Vx-Vy, Dirs0), abs(Ux * Vy - Uy * Vx) < 1.0e-9 )
    ->  edge_dirs_([Bx-By|Ps], [Ux-Uy|Dirs0], Dirs)
    ;   edge_dirs_([Bx-By|Ps], Dirs0, Dirs)
    ).

% A local piece given in frame F, expressed in the frame in which F is
% at Rel (a held part in the gripper frame): the corners are moved, so
% the prism is kept as a general convex polyhedron, its corners, normals
% and edges in the gripper frame, wrapped as moved(...) and placed by
% piece_world_/3.
piece_moved_(Rel, Local, moved(wpiece(Vs, axes(Ns, Es), C, R))) :-
    piece_world_(Rel, Local, wpiece(Vs, Axes, C, R)),
    piece_axes_(Axes, Ns, Es).

%!  piece_world_(+HT, +Piece, -WPiece) is det.
%   Piece (lpiece/6 in a frame at HT, or moved(WPiece0) already in
%   that frame) in the coordinates HT is given in.
piece_world_(HT, moved(wpiece(Vs0, axes(Ns0, Es0), C0, R)),
             wpiece(Vs, moved(HT, Ns0, Es0), C, R)) :-
    !,
    points_world_(HT, Vs0, Vs),
    point_world_(HT, C0, C).
piece_world_(HT, lpiece(Poly, Dirs, Z0, Z1, c(X, Y, Z), R),
             wpiece(Vs, local(HT, Dirs), C, R)) :-
    corners_world_(Poly, HT, Z0, Vs, Vs1),
    corners_world_(Poly, HT, Z1, Vs1, []),
    point_world_(HT, v(X, Y, Z), C).

% The points, and the corners of a polygon at a height, placed by HT:
% in one foreign call (kinematics:ht_points_world/3, ht_corners_world/5:
% point_world_/3's arithmetic, bit for bit) when HT is of floats, else
% point by point here.
points_world_(HT, Ps, Ws) :-
    (   ht_points_world(HT, Ps, Ws0)
    ->  Ws = Ws0
    ;   maplist(point_world_(HT), Ps, Ws)
    ).

corners_world_(Poly, HT, Z, Vs, Vs1) :-
    (   ht_corners_world(HT, Poly, Z, Vs0, Vs1)
    ->  Vs = Vs0
    ;   corners_world_prolog_(Poly, HT, Z, Vs, Vs1)
    ).

corners_world_prolog_([], _, _, Vs, Vs).
corners_world_prolog_([Px-Py|Ps], HT, Z, [V|Vs0], Vs) :-
    point_world_(HT, v(Px, Py, Z), V),
    corners_world_prolog_(Ps, HT, Z, Vs0, Vs).

% The face normals and edge directions of a placed piece, the prism's
% axis first.
piece_axes_(axes(Ns, Es), Ns, Es).
piece_axes_(moved(HT, Ns0, Es0), Ns, Es) :-
    maplist(dir_world_(HT), Ns0, Ns),
    maplist(dir_world_(HT), Es0, Es).
piece_axes_(local(HT, Dirs), [Az|Ns], [Az|Es]) :-
    dir_world_(HT, v(0, 0, 1), Az),
    maplist(normal_world_(HT), Dirs, Ns),
    maplist(edge_world_(HT), Dirs, Es).

normal_world_(HT, Dx-Dy, N) :-
    Ny is -Dx,
    dir_world_(HT, v(Dy, Ny, 0), N).

edge_world_(HT, Dx-Dy, E) :-
    dir_world_(HT, v(Dx, Dy, 0), E).

point_world_(ht(v(Nx, Ny, Nz), v(Ox, Oy, Oz), v(Ax, Ay, Az),
                v(Px, Py, Pz)),
             v(X, Y, Z), v(Wx, Wy, Wz)) :-
    Wx is Px + X * Nx + Y * Ox + Z * Ax,
    Wy is Py + X * Ny + Y * Oy + Z * Ay,
    Wz is Pz + X * Nz + Y * Oz + Z * Az.

dir_world_(ht(v(Nx, Ny, Nz), v(Ox, Oy, Oz), v(Ax, Ay, Az), _),
           v(X, Y, Z), v(Wx, Wy, Wz)) :-
    Wx is X * Nx + Y * Ox + Z * Ax,
    Wy is X * Ny + Y * Oy + Z * Ay,
    Wz is X * Nz + Y * Oz + Z * Az.

% sat_depth_(+Tol, +A, +B, -Depth) is semidet: the convex prisms A and
% B overlap by Depth > Tol along every axis that could separate them
% (the face normals of both and the cross products of their edges);
% fails as soon as one axis shows at most Tol (the caller has tested
% the bounding spheres first).  When the prisms' axes are parallel (all
% parts upright, the gripper vertical) the cross products are among the
% face normals already, and are left out.
sat_depth_(Tol, wpiece(VA, AA, _, _), wpiece(VB, AB, _, _), Depth) :-
    piece_axes_(AA, NA, EA),
    piece_axes_(AB, NB, EB),
    axes_overlap_(NA, VA, VB, Tol, inf, D1),
    axes_overlap_(NB, VA, VB, Tol, D1, D2),
    NA = [v(X1, Y1, Z1)|_],
    NB = [v(X2, Y2, Z2)|_],
    (   abs(X1 * X2 + Y1 * Y2 + Z1 * Z2) > 1 - 1.0e-9
    ->  Depth = D2
    ;   cross_overlap_(EA, EB, VA, VB, Tol, D2, Depth)
    ).

axes_overlap_([], _, _, _, D, D).
axes_overlap_([U|Us], VA, VB, Tol, D0, D) :-
    overlap_(U, VA, VB, Ov),
    Ov > Tol,
    D1 is min(D0, Ov),
    axes_overlap_(Us, VA, VB, Tol, D1, D).

cross_overlap_([], _, _, _, _, D, D).
cross_overlap_([E|Es], EB, VA, VB, Tol, D0, D) :-
    crosses_(EB, E, Axes),
    axes_overlap_(Axes, VA, VB, Tol, D0, D1),
    cross_overlap_(Es, EB, VA, VB, Tol, D1, D).

crosses_([], _, []).
crosses_([v(X2, Y2, Z2)|Es], E1, Axes) :-
    E1 = v(X1, Y1, Z1),
    Cx is Y1 * Z2 - Z1 * Y2,
    Cy is Z1 * X2 - X1 * Z2,
    Cz is X1 * Y2 - Y1 * X2,
    L is sqrt(Cx * Cx + Cy * Cy + Cz * Cz),
    (   L > 1.0e-6
    ->  Ux is Cx / L, Uy is Cy / L, Uz is Cz / L,
        Axes = [v(Ux, Uy, Uz)|Axes1]
    ;   Axes = Axes1
    ),
    crosses_(Es, E1, Axes1).

overlap_(U, VA, VB, Ov) :-
    project_(VA, U, MinA, MaxA),
    project_(VB, U, MinB, MaxB),
    Ov is min(MaxA - MinB, MaxB - MinA).

project_([v(X, Y, Z)|Vs], v(Ux, Uy, Uz), Min, Max) :-
    P is X * Ux + Y * Uy + Z * Uz,
    project_(Vs, Ux, Uy, Uz, P, P, Min, Max).

project_([], _, _, _, Min, Max, Min, Max).
project_([v(X, Y, Z)|Vs], Ux, Uy, Uz, Min0, Max0, Min, Max) :-
    P is X * Ux + Y * Uy + Z * Uz,
    (   P < Min0
    ->  project_(Vs, Ux, Uy, Uz, P, Max0, Min, Max)
    ;   P > Max0
    ->  project_(Vs, Ux, Uy, Uz, Min0, P, Min, Max)
    ;   project_(Vs, Ux, Uy, Uz, Min0, Max0, Min, Max)
    ).

%!  safety_gripper_ht(+World, +T6, -GripperHT) is det.
%
%   Where the gripper frame is in the world when the arm is at T6 (the
%   world model's T6, mm, as a task equation gives it): E . T6 . TOOL.
%   The GripperHT to check for a motion to T6.
%   @error type_error(world, W), type_error(ht, T6)

safety_gripper_ht(World, T6, G) :-
    must_be_ht_(T6),
    world_base(World, E),
    world_arc_between(World, node(t6, robot), node(gripper, gripper),
                      arc(_, _, t(_, Tool), _, _)),
    ht_compose_list([E, T6, Tool], G).

% ----------------------------------------------------------------------
% Goals, grasps and gripper values

%!  safety_goal_free(+World, +Target, +Moving, -Verdict) is det.
%
%   Is the frame Target (a node) free for Moving (a part, or gripper)
%   to be set on it?  Refused with occupied(Target, Part) when another
%   part stands on it: a frame of Part is joined to Target by a
%   conjunction arc (on, in or at: a part placed onto, into or to it, in
%   the cell file or by a move).  Parts that move with the arm do not
%   count (the motion takes them away), nor does the gripper, nor
%   Target's own part.  A target node(xyzrpy(...), world) is always free
%   (a move to an xyzrpy makes a fresh one).
%
%   @error type_error(world, W), instantiation_error
%   @error tskmstr(unknown_frame(Target)) for a frame World lacks
%   @error tskmstr(fixed_to_world(Node)) as world_tool_assembly/2

safety_goal_free(World, Target, Moving, Verdict) :-
    must_be(ground, Target),
    must_be(atom, Moving),
    (   Target = node(xyzrpy(_, _, _, _, _, _), world)
    ->  Verdict = ok
    ;   \+ world_node(World, Target)
    ->  throw(error(tskmstr(unknown_frame(Target)), _))
    ;   Target = node(_, TargetPart),
        safety_held_parts(World, Carried),
        % (the arcs at Target, in the order of world_arcs/2: the only
        % ones the test below takes)
        world_node_arcs(World, Target, Arcs),
        findall(By,
                ( member(arc(N1, _, t(Label, _), _, N2), Arcs),
                  memberchk(Label, [on, in, at]),
                  (   N1 == Target
                  ->  N2 = node(_, By)
                  ;   N2 == Target
                  ->  N1 = node(_, By)
                  ),
                  \+ memberchk(By, [Moving, TargetPart, gripper, world,
                                    robot]),
                  \+ memberchk(By, Carried)
                ),
                Bys),
        (   Bys = [By|_]
        ->  Verdict = refused(occupied(Target, By))
        ;   Verdict = ok
        )
    ).

%!  safety_grasp(+World, -Verdict) is det.
%
%   May the gripper grasp (close onto a part, or be affixed to one)?
%   Refused with holding(Part) when it already holds a part: Part is the
%   one nearest the gripper in the tool assembly (or the clamped part,
%   when the arm is affixed to one).
%   @error type_error(world, W)

safety_grasp(World, Verdict) :-
    catch(safety_held_parts(World, Held),
          error(tskmstr(fixed_to_world(node(_, P))), _),
          Held = [P]),
    (   Held = [Part|_]
    ->  Verdict = refused(holding(Part))
    ;   Verdict = ok
    ).

%!  safety_gripper_value(+Robot, +Units, -Verdict) is det.
%
%   May the gripper be sent to opening Units (OPEN Units / CLOSE
%   Units)?  Refused with gripper_range(Units, Lo, Hi) outside the robot
%   description's gripper(_, units(U0, U1)) and with
%   gripper_not_whole(Units) for a number that is not an integer (the
%   controller takes integers).  A robot that describes no gripper, or
%   `none`, leaves the range to the controller (as robot_link does).
%   @error type_error(number, Units), type_error(robot, Robot)

safety_gripper_value(Robot, Units, Verdict) :-
    must_be(number, Units),
    (   Robot == none
    ->  Range = none
    ;   robot_property(Robot, gripper(_, units(U0, U1)))
    ->  Range = U0-U1
    ;   Range = none
    ),
    (   \+ integer(Units)
    ->  Verdict = refused(gripper_not_whole(Units))
    ;   Range = A-B
    ->  Lo is min(A, B),
        Hi is max(A, B),
        (   between(Lo, Hi, Units)
        ->  Verdict = ok
        ;   Verdict = refused(gripper_range(Units, Lo, Hi))
        )
    ;   Verdict = ok
    ).

% ----------------------------------------------------------------------
% Messages

%!  safety_message(+Reason)// is det.
%
%   The words of a refusal, as prolog:message//1 lines (Format-Args):
%   "the gripper would be 12.3 mm below the table", "the held nut would
%   be 4.0 mm inside the bolt2", "the head of the bolt2 is occupied by
%   the nut", "the gripper already holds the nut", "gripper value 150 is
%   outside 0..100 units".

safety_message(below_table(What, D)) -->
    what_(What),
    [ ' would be ~1f mm below the table'-[D] ].
safety_message(inside(What, Part, D)) -->
    what_(What),
    [ ' would be ~1f mm inside the ~w'-[D, Part] ].
safety_message(occupied(Node, By)) -->
    frame_(Node),
    [ ' is occupied by the ~w'-[By] ].
safety_message(holding(P)) -->
    [ 'the gripper already holds the ~w'-[P] ].
safety_message(gripper_range(U, Lo, Hi)) -->
    [ 'gripper value ~w is outside ~w..~w units'-[U, Lo, Hi] ].
safety_message(gripper_not_whole(U)) -->
    [ 'gripper value ~w is not a whole number of units'-[U] ].

what_(gripper) --> [ 'the gripper' ].
what_(part(P)) --> [ 'the held ~w'-[P] ].

frame_(node(F, world)) --> !, [ 'the ~w'-[F] ].
frame_(node(P, P)) --> !, [ 'the ~w'-[P] ].
frame_(node(F, P)) --> [ 'the ~w of the ~w'-[F, P] ].

%!  safety_reason_text(+Reason, -String) is det.
%   The words of safety_message//1 as one string.
safety_reason_text(Reason, String) :-
    phrase(safety_message(Reason), Lines),
    foldl([L, S0, S]>>( (   L = Fmt-Args
                        ->  format(string(S1), Fmt, Args)
                        ;   format(string(S1), L, [])
                        ),
                        string_concat(S0, S1, S) ),
          Lines, "", String).

:- multifile prolog:message//1.

prolog:message(safety_refused(Reason)) -->
    safety_message(Reason).
prolog:message(error(tskmstr(unsafe(Reason)), _)) -->
    safety_message(Reason).

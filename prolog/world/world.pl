/*  The world model: TSKMSTR's AL-like affixment graph (thesis 5.6.1).

    Nodes are feature/part pairs node(Feature, Part); arcs are

        arc(Node1, Flag1, t(Label, HT), Flag2, Node2)

    where HT is the location of Node2 in Node1's coordinates and Flag1 is
    the thesis's Node1 F Node2: `fixed` when Node2 moves with Node1 (Node2
    depends on Node1), `unfixed` when a motion of Node1 leaves Node2 where
    it is.  Flag2 is Node2 F Node1.  At most one arc joins two nodes.

    The world model is a value, world(Arcs, Index, Meta): every operation
    makes a new world and leaves the old one intact, so a snapshot is just
    the old value (world_snapshot/2 and world_restore/3 name that).
*/
:- module(world,
          [ cell_world/2,           % +Cell, -World
            cell_scene_world/2,     % +Cell, -World (with unknown parts)
            world_from_arcs/3,      % +Meta, +Arcs, -World
            world_meta/2,           % +World, -Meta
            world_locate/4,         % +World, +From, +To, -HT
            world_location/3,       % +World, +Node, -HT
            world_locations/4,      % +World, +From, +Nodes, -HTs
            world_path/4,           % +World, +From, +To, -Steps
            world_node/2,           % +World, ?Node
            world_arc/2,            % +World, ?Arc
            world_arcs/2,           % +World, -Arcs
            world_arc_between/4,    % +World, +Node1, +Node2, -Arc
            world_update_arcs/4,    % +World0, +Remove, +Add, -World
            world_tool_assembly/2,  % +World, -Assembly
            world_tool_path/3,      % +Assembly, +Node, -Steps
            world_isolate_tool/2,   % +World0, -World
            world_affix/4,          % +World0, +Holder, +Held, -World
            world_unfix/4,          % +World0, +Holder, +Held, -World
            world_assign/4,         % +World0, +Label, +Xyzrpy, -World
            world_insert_seen/5,    % +World0, +Camera, +Report, +Part, -W
            world_parts/2,          % +World, -Parts
            world_part_type/3,      % +World, ?Part, ?Type
            world_part_features/3,  % +World, +Part, -Features
            world_object_type/3,    % +World, ?Type, -Props
            world_robot/2,          % +World, -Robot
            world_base/2,           % +World, -E
            world_joints/2,         % +World, -Joints
            world_t6/2,             % +World, -T6
            world_set_t6/4,         % +World0, +T6, +Joints, -World
            world_set_t6/5,         % +World0, +T6, +Joints, +Add, -World
            world_snapshot/2,       % +World, -Snapshot
            world_restore/3,        % +World, +Snapshot, -Restored
            steps_factors/2,        % +Steps, -Factors
            steps_ht/2,             % +Steps, -HT
            ht_is_identity/1,       % +HT
            robot_ht_mm/3,          % +Robot, +HT, -HTmm
            mm_ht_robot/3           % +Robot, +HTmm, -HT
          ]).
:- use_module(library(error)).
:- use_module(library(record)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(option)).
:- use_module(cell).
:- use_module('../kinematics').

/** <module> The affixment graph of TSKMSTR's world model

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

The world's meta data are two records (library(record)), the fixed
configuration apart from the state that changes:

    world_config(robot, types, cameras, table_z)   % fixed for a cell
    world_vary(joints, parts)                      % changes with moves
                                                   % and sightings

the robot (from robot_load/2, or `none`), the object library and the
cameras of the cell and the table height; the current joint angles and
the parts the world model knows (Part-Type pairs).  world_from_arcs/3
and world_meta/2 give them in one term, the view
meta(Robot, Joints, Parts, Types, Cameras, TableZ).

Every predicate that takes a world model raises instantiation_error for
an unbound one and type_error(world, W) for anything that is not one.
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
    type_feature_arcs_(P, Props, FeatureArcs),
    append(SupportArcs, FeatureArcs, Arcs).

placement_arcs_(table(X, Y, A), TableZ, P, Up, Arcs) :-
    xyzrpy_ht(xyzrpy(X, Y, TableZ, A, 0, 180), W),
    world_feature_arcs_(P, W, Up, Arcs).
placement_arcs_(pose(X), _, P, Up, Arcs) :-
    xyzrpy_ht(X, W),
    world_feature_arcs_(P, W, Up, Arcs).
placement_arcs_(onto(F, S, A), _, P, Up,
                [arc(node(P, P), Up, t(on, HT), fixed, node(F, S))]) :-
    onto_ht_(A, HT).

world_feature_arcs_(P, W, Up,
                    [ arc(node(world, world), fixed, t(w(P), W), fixed,
                          node(w(P), world)),
                      arc(node(w(P), world), fixed, t(at, I), Up,
                          node(P, P))
                    ]) :-
    ht_identity(I).

% `on` and `in`: the z axes opposed, Rot(x,180), turned A about the
% support frame's z: Loc(Part) = Loc(Support) . Rot(z,A) . Rot(x,180),
% and the arc from Part to Support is its inverse, Rot(x,180) . Rot(z,-A).
onto_ht_(A, HT) :-
    ht_rot(x, 180, Flip),
    NA is -A,
    ht_rot(z, NA, Turn),
    ht_compose(Flip, Turn, HT).

type_feature_arcs_(P, Props, Arcs) :-
    option(features(Fs), Props),
    findall(arc(node(P, P), fixed, t(feat(P, F), HT), fixed, node(F, P)),
            ( member(F-X, Fs),
              xyzrpy_ht(X, HT)
            ),
            Arcs).

%!  world_from_arcs(+Meta, +Arcs, -World) is det.
%
%   A world model holding exactly Arcs (and node(world, world)).  Used by
%   cell_world/2 and by tests and benches that build graphs directly.
%   Meta is as described in the module header.
%
%   @error type_error(arc, A) for a term that is not an arc/5.
%   @error domain_error(affixment_flag, F) for a flag other than fixed
%          or unfixed.
%   @error domain_error(arc_between_two_frames, A) for an arc from a
%          node to itself.

world_from_arcs(Meta, Arcs, World) :-
    must_be(list, Arcs),
    maplist(check_arc_, Arcs),
    foldl(put_arc_, Arcs, t, ArcSet),
    meta_view_(WMeta, Meta),
    make_world_(ArcSet, WMeta, World).

:- record world_config(robot = none, types = [], cameras = [], table_z = 0).
:- record world_vary(joints = [], parts = []).

% meta_view_(?WMeta, ?Meta): the records and the one-term view.
meta_view_(wmeta(C, V), meta(Robot, Joints, Parts, Types, Cameras, TZ)) :-
    (   nonvar(C)
    ->  world_config_data(robot, C, Robot),
        world_config_data(types, C, Types),
        world_config_data(cameras, C, Cameras),
        world_config_data(table_z, C, TZ),
        world_vary_data(joints, V, Joints),
        world_vary_data(parts, V, Parts)
    ;   make_world_config([robot(Robot), types(Types), cameras(Cameras),
                           table_z(TZ)], C),
        make_world_vary([joints(Joints), parts(Parts)], V)
    ).

check_arc_(Arc) :-
    (   Arc = arc(N1, F1, t(_, HT), F2, N2),
        ground(N1-N2),
        N1 = node(_, _), N2 = node(_, _), HT = ht(_, _, _, _)
    ->  flag_(F1),
        flag_(F2),
        (   N1 == N2
        ->  domain_error(arc_between_two_frames, Arc)
        ;   true
        )
    ;   type_error(arc, Arc)
    ).

flag_(F) :-
    (   ( F == fixed ; F == unfixed )
    ->  true
    ;   domain_error(affixment_flag, F)
    ).

put_arc_(Arc, S0, S) :-
    arc_key_(Arc, K),
    put_assoc(K, S0, Arc, S).

arc_key_(arc(N1, _, _, _, N2), K) :-
    pair_key_(N1, N2, K).

pair_key_(N1, N2, K) :-
    (   N1 @< N2
    ->  K = N1-N2
    ;   K = N2-N1
    ).

%!  world_meta(+World, -Meta) is det.
%   @error type_error(world, W) if World is not a world model
world_meta(World, Meta) :-
    must_be_world_(World),
    World = world(_, _, WMeta),
    meta_view_(WMeta, Meta).

% The index that makes a query linear: every node and every arc gets a
% number; Slots is a compound whose argument I is n(Node, Adjacency) for
% node I, Adjacency lists a(J, Dir, K) for arc number K to node J, Dir
% being fwd when node I is the arc's Node1, and argument K of ArcsT is
% the arc.  arg/3 reaches a node or an arc in constant time, and the
% search walks only the small adjacency terms (the transforms are looked
% at only along the path found).
% The index is rebuilt by each update (O(N log N)); updates are few and
% queries are many.
make_world_(ArcSet, Meta, world(ArcSet, index(Ids, Slots, ArcsT), Meta)) :-
    assoc_to_values(ArcSet, Arcs),
    ArcsT =.. [arcs|Arcs],
    numbered_(Arcs, 1, KArcs),
    findall(N, ( member(arc(N1, _, _, _, N2), Arcs),
                 ( N = N1 ; N = N2 ) ), Ns0),
    sort([node(world, world)|Ns0], Nodes),
    numbered_(Nodes, 1, Numbered),
    list_to_assoc(Numbered, Ids),
    findall(I-a(J, Dir, K),
            ( member(arc(N1, _, _, _, N2)-K, KArcs),
              get_assoc(N1, Ids, I1),
              get_assoc(N2, Ids, I2),
              (   I = I1, J = I2, Dir = fwd
              ;   I = I2, J = I1, Dir = bwd
              )
            ),
            Adj0),
    keysort(Adj0, Adj),
    group_pairs_by_key(Adj, Grouped),
    slots_(Nodes, 1, Grouped, SlotList),
    Slots =.. [s|SlotList].

numbered_([], _, []).
numbered_([N|Ns], I, [N-I|Rest]) :-
    I1 is I + 1,
    numbered_(Ns, I1, Rest).

slots_([], _, _, []).
slots_([N|Ns], I, Grouped0, [n(N, Adj)|Slots]) :-
    (   Grouped0 = [I-Adj0|Grouped]
    ->  Adj = Adj0
    ;   Adj = [],
        Grouped = Grouped0
    ),
    I1 is I + 1,
    slots_(Ns, I1, Grouped, Slots).

% ----------------------------------------------------------------------
% Nodes and arcs

%!  world_node(+World, ?Node) is nondet.
%   Node is a node of World (semidet when Node is given).
%   @error type_error(world, W) if World is not a world model
world_node(World, Node) :-
    must_be_world_(World),
    World = world(_, index(Ids, _, _), _),
    (   ground(Node)
    ->  get_assoc(Node, Ids, _)
    ;   gen_assoc(Node, Ids, _)
    ).

%!  world_arc(+World, ?Arc) is nondet.
%   Arc is an arc of World.
%   @error type_error(world, W) if World is not a world model
world_arc(World, Arc) :-
    must_be_world_(World),
    World = world(Set, _, _),
    gen_assoc(_, Set, Arc).

%!  world_arcs(+World, -Arcs) is det.
%   Arcs are the arcs of World, in a fixed order (by their two nodes),
%   the solutions of world_arc/2 in one list.
%   @error type_error(world, W) if World is not a world model
world_arcs(World, Arcs) :-
    must_be_world_(World),
    World = world(Set, _, _),
    assoc_to_values(Set, Arcs).

%!  world_arc_between(+World, +Node1, +Node2, -Arc) is semidet.
%   Arc is the arc joining Node1 and Node2, in whichever direction it
%   was made.
%   @error type_error(world, W) if World is not a world model
world_arc_between(World, N1, N2, Arc) :-
    must_be_world_(World),
    World = world(Set, _, _),
    pair_key_(N1, N2, K),
    get_assoc(K, Set, Arc).

%!  world_update_arcs(+World0, +Remove, +Add, -World) is det.
%
%   World0 without the arcs Remove (arc terms, matched by their two
%   nodes) and with the arcs Add (replacing an arc between the same two
%   nodes).  Nodes left without arcs disappear.  The one primitive update
%   the others are made of.
%   @error type_error(world, W) if World is not a world model
%   @error domain_error(affixment_flag, F),
%          domain_error(arc_between_two_frames, A) for a malformed arc
%          in Add; type_error(list, X)

world_update_arcs(World0, Remove, Add, World) :-
    must_be_world_(World0),
    World0 = world(Set0, _, Meta),
    must_be(list, Remove),
    must_be(list, Add),
    maplist(check_arc_, Add),
    (   Remove == [],
        Add == []
    ->  World = World0                  % the same arcs: the same index
    ;   Remove == [],
        maplist(replaces_in_place_(Set0), Add)
    ->  foldl(put_arc_, Add, Set0, Set),
        World0 = world(_, index(Ids, Slots, _), _),
        assoc_to_values(Set, Arcs),
        ArcsT =.. [arcs|Arcs],
        World = world(Set, index(Ids, Slots, ArcsT), Meta)
    ;   foldl(del_arc_, Remove, Set0, Set1),
        foldl(put_arc_, Add, Set1, Set),
        make_world_(Set, Meta, World)
    ).

% Arc takes the place of an arc between the same two nodes, in the same
% direction (the arm's T6 arc when it moves): the nodes, their numbers,
% the arcs' numbers and the adjacency stay what make_world_/3 made, only
% the arcs' terms are new.
replaces_in_place_(Set, Arc) :-
    Arc = arc(N1, _, _, _, _),
    arc_key_(Arc, K),
    get_assoc(K, Set, arc(M1, _, _, _, _)),
    M1 == N1.

del_arc_(Arc, S0, S) :-
    arc_key_(Arc, K),
    (   del_assoc(K, S0, _, S1)
    ->  S = S1
    ;   S = S0
    ).

set_meta_(world(Set, Index, _), Meta, world(Set, Index, Meta)).

% ----------------------------------------------------------------------
% Locations: 5.6.1, the breadth-first search for the shortest acyclic
% path.
%
% The thesis's search keeps a list of paths and appends the expanded
% paths to its end: every append copies the list and every path is a
% copy, so its cost grows with the square of the graph.  Here the queue
% is a difference list (adding at its end is constant time) and each
% node is marked in a fresh term of one argument per node when it is
% first queued (arg/3, constant time), recording the arc it was reached
% by.  Each node is queued once and each arc looked at twice, so a query
% is linear in nodes plus arcs; the path comes from following the marks
% back from the target.  Marked nodes are never queued again, so cycles
% cannot loop, and breadth-first order gives a path of fewest arcs.

%!  world_path(+World, +From, +To, -Steps) is det.
%
%   Steps is the shortest path of arcs from From to To, each step
%   fwd(Arc) (along the arc, from its Node1 to its Node2) or bwd(Arc).
%
%   @error tskmstr(unknown_frame(Node)) if a node is not in World.
%   @error tskmstr(no_path(From, To)) if no arcs connect them.

world_path(World, From, To, Steps) :-
    must_be_world_(World),
    World = world(_, index(Ids, Slots, ArcsT), _),
    node_id_(Ids, From, S),
    node_id_(Ids, To, T),
    (   S =:= T
    ->  Steps = []
    ;   functor(Slots, _, N),
        functor(Marks, m, N),
        arg(S, Marks, start),
        bfs_([S|Q], Q, T, Slots, Marks)
    ->  marks_path_(T, Marks, ArcsT, [], Steps)
    ;   throw(error(tskmstr(no_path(From, To)), _))
    ).

node_id_(Ids, Node, I) :-
    must_be(ground, Node),
    (   get_assoc(Node, Ids, I0)
    ->  I = I0
    ;   throw(error(tskmstr(unknown_frame(Node)), _))
    ).

% bfs_(Queue, Tail, Target, Slots, Marks): succeeds once Target is
% marked; fails when the queue runs empty.
bfs_(Queue, Tail, T, Slots, Marks) :-
    Queue \== Tail,
    Queue = [I|Queue1],
    arg(I, Slots, n(_, Adj)),
    expand_adj_(Adj, I, T, Marks, Tail, Tail1, Found),
    (   Found == true
    ->  true
    ;   bfs_(Queue1, Tail1, T, Slots, Marks)
    ).

expand_adj_([], _, _, _, Tail, Tail, false).
expand_adj_([a(J, Dir, K)|Adj], I, T, Marks, Tail, Tail1, Found) :-
    arg(J, Marks, M),
    (   var(M)
    ->  M = p(I, Dir, K),
        (   J =:= T
        ->  Found = true
        ;   Tail = [J|Tail0],
            expand_adj_(Adj, I, T, Marks, Tail0, Tail1, Found)
        )
    ;   expand_adj_(Adj, I, T, Marks, Tail, Tail1, Found)
    ).

marks_path_(I, Marks, ArcsT, Steps0, Steps) :-
    arg(I, Marks, M),
    (   M == start
    ->  Steps = Steps0
    ;   M = p(Prev, Dir, K),
        arg(K, ArcsT, Arc),
        Step =.. [Dir, Arc],
        marks_path_(Prev, Marks, ArcsT, [Step|Steps0], Steps)
    ).

%!  world_locate(+World, +From, +To, -HT) is det.
%
%   HT is the location of frame To in the coordinates of frame From: the
%   product of the transforms along the shortest path (inverted where the
%   path goes against an arc).  Identity transforms are not multiplied.
%
%   @error tskmstr(unknown_frame(Node)), tskmstr(no_path(From, To)).

world_locate(World, From, To, HT) :-
    world_path(World, From, To, Steps),
    steps_ht(Steps, HT).

%!  world_locations(+World, +From, +Nodes, -HTs) is det.
%
%   HTs are the locations of Nodes in the coordinates of From, each
%   what world_locate/4 gives (the same path, the same product), found
%   with one search from From for all of them ([] for no nodes, From
%   not looked at).
%
%   @error tskmstr(unknown_frame(Node)), tskmstr(no_path(From, Node))
%          for the first node of Nodes that has none.

world_locations(World, _, [], []) :-
    !,
    must_be_world_(World).
world_locations(World, From, Nodes, HTs) :-
    must_be_world_(World),
    must_be(list, Nodes),
    World = world(_, index(Ids, Slots, ArcsT), _),
    node_id_(Ids, From, S),
    maplist(known_id_(Ids), Nodes, Ts),
    functor(Slots, _, N),
    functor(Marks, m, N),
    arg(S, Marks, start),
    functor(Want, w, N),
    sort(Ts, Targets),
    foldl(want_(S, Want), Targets, 0, Left),
    (   Left =:= 0
    ->  true
    ;   bfs_all_([S|Q], Q, Slots, Marks, Want, Left)
    ),
    maplist(marked_location_(Marks, ArcsT, From), Nodes, Ts, HTs).

% The node's number, or none (an error once the nodes before it had a
% location, as world_locate/4 of each in turn would give).
known_id_(Ids, Node, I) :-
    must_be(ground, Node),
    (   get_assoc(Node, Ids, I0)
    ->  I = I0
    ;   I = none
    ).

want_(S, Want, T, L0, L) :-
    (   ( T == none ; T =:= S )
    ->  L = L0
    ;   arg(T, Want, w),
        L is L0 + 1
    ).

% Breadth-first from the start until every wanted node is marked (or
% all it reaches are): the marks that a search stopped at one node
% (bfs_/5) makes are made in the same order, so the path to each node
% is the one world_path/4 finds.
bfs_all_(Queue, Tail, Slots, Marks, Want, Left) :-
    (   Queue == Tail
    ->  true
    ;   Queue = [I|Queue1],
        arg(I, Slots, n(_, Adj)),
        expand_all_(Adj, I, Marks, Want, Left, Left1, Tail, Tail1),
        (   Left1 =:= 0
        ->  true
        ;   bfs_all_(Queue1, Tail1, Slots, Marks, Want, Left1)
        )
    ).

expand_all_([], _, _, _, Left, Left, Tail, Tail).
expand_all_([a(J, Dir, K)|Adj], I, Marks, Want, Left0, Left, Tail,
            Tail1) :-
    arg(J, Marks, M),
    (   var(M)
    ->  M = p(I, Dir, K),
        Tail = [J|Tail0],
        (   arg(J, Want, W),
            W == w
        ->  Left1 is Left0 - 1
        ;   Left1 = Left0
        ),
        expand_all_(Adj, I, Marks, Want, Left1, Left, Tail0, Tail1)
    ;   expand_all_(Adj, I, Marks, Want, Left0, Left, Tail, Tail1)
    ).

marked_location_(Marks, ArcsT, From, Node, T, HT) :-
    (   T == none
    ->  throw(error(tskmstr(unknown_frame(Node)), _))
    ;   arg(T, Marks, M)
    ),
    (   var(M)
    ->  throw(error(tskmstr(no_path(From, Node)), _))
    ;   marks_path_(T, Marks, ArcsT, [], Steps),
        steps_ht(Steps, HT)
    ).

%!  world_location(+World, +Node, -HT) is det.
%   The location of Node in world coordinates.
%   @error As world_locate/4.
world_location(World, Node, HT) :-
    world_locate(World, node(world, world), Node, HT).

%!  steps_ht(+Steps, -HT) is det.
%   The product of the transforms of a path (world_path/4).
%   @error type_error(list, Steps)
steps_ht(Steps, HT) :-
    must_be(list, Steps),
    foldl(step_ht_, Steps, none, HT0),
    (   HT0 == none
    ->  ht_identity(HT)
    ;   HT = HT0
    ).

step_ht_(Step, Acc, HT) :-
    step_transform_(Step, T),
    (   T == identity
    ->  HT = Acc
    ;   Acc == none
    ->  HT = T
    ;   ht_compose(Acc, T, HT)
    ).

step_transform_(fwd(arc(_, _, t(_, HT), _, _)), T) :-
    (   ht_is_identity(HT)
    ->  T = identity
    ;   T = HT
    ).
step_transform_(bwd(arc(_, _, t(_, HT), _, _)), T) :-
    (   ht_is_identity(HT)
    ->  T = identity
    ;   ht_inverse(HT, T)
    ).

%!  ht_is_identity(+HT) is semidet.
%   True when HT is the identity (exactly, as the conjunction `at`).
%   @error type_error(ht, HT) if HT is not an HT
ht_is_identity(HT) :-
    (   compound(HT),
        HT = ht(v(A, B, C), v(D, E, F), v(G, H, I), v(J, K, L))
    ->  A =:= 1, E =:= 1, I =:= 1,
        B =:= 0, C =:= 0, D =:= 0, F =:= 0, G =:= 0, H =:= 0,
        J =:= 0, K =:= 0, L =:= 0
    ;   must_be(nonvar, HT),
        type_error(ht, HT)
    ).

%!  steps_factors(+Steps, -Factors) is det.
%
%   The labels along a path, Label for a step along an arc and inv(Label)
%   against it, leaving out arcs whose transform is the identity (the
%   thesis does not multiply identities).
%
%   @error type_error(list, Steps)

steps_factors(Steps, Factors) :-
    must_be(list, Steps),
    foldl(step_factor_, Steps, Factors, []).

step_factor_(Step, F0, F) :-
    Step =.. [Dir, arc(_, _, t(Label, HT), _, _)],
    (   ht_is_identity(HT)
    ->  F0 = F
    ;   Dir == fwd
    ->  F0 = [Label|F]
    ;   F0 = [inv(Label)|F]
    ).

% ----------------------------------------------------------------------
% The tool assembly and isolate_tool (5.6.1)

%!  world_tool_assembly(+World, -Assembly) is det.
%
%   The frames that move when the arm moves: those reached from the last
%   link, node(t6, robot), along arcs whose flag at the near end is fixed,
%   never through the arm's own T6 arc.  Assembly is an opaque term for
%   world_tool_path/3 and the isolation.
%
%   @error tskmstr(fixed_to_world(Node)) if the world frame is among
%          them: Node is fixed both ways to the world (a clamped part)
%          and the arm cannot move it.

world_tool_assembly(World, assembly(Ids, Marks, Members, ArcsT)) :-
    must_be_world_(World),
    World = world(_, index(Ids, Slots, ArcsT), _),
    Flange = node(t6, robot),
    node_id_(Ids, Flange, S),
    functor(Slots, _, N),
    functor(Marks, m, N),
    arg(S, Marks, start),
    tool_bfs_([S|Q], Q, Slots, ArcsT, Marks),
    findall(I, ( between(1, N, I), arg(I, Marks, M), nonvar(M) ), Members),
    get_assoc(node(world, world), Ids, WI),
    (   arg(WI, Marks, WM), nonvar(WM)
    ->  world_entry_(WI, Marks, Slots, Node),
        throw(error(tskmstr(fixed_to_world(Node)), _))
    ;   true
    ).

tool_bfs_(Queue, Tail, Slots, ArcsT, Marks) :-
    (   Queue == Tail
    ->  Tail = []
    ;   Queue = [I|Queue1],
        arg(I, Slots, n(_, Adj)),
        tool_expand_(Adj, I, ArcsT, Marks, Tail, Tail1),
        tool_bfs_(Queue1, Tail1, Slots, ArcsT, Marks)
    ).

tool_expand_([], _, _, _, Tail, Tail).
tool_expand_([a(J, Dir, K)|Adj], I, ArcsT, Marks, Tail, Tail1) :-
    arg(J, Marks, M),
    (   var(M),
        arg(K, ArcsT, arc(_, F1, t(Label, _), F2, _)),
        Label \== 'T6',
        near_flag_(Dir, F1, F2, fixed)
    ->  M = p(I, Dir, K),
        Tail = [J|Tail0],
        tool_expand_(Adj, I, ArcsT, Marks, Tail0, Tail1)
    ;   tool_expand_(Adj, I, ArcsT, Marks, Tail, Tail1)
    ).

near_flag_(fwd, F1, _, F1).
near_flag_(bwd, _, F2, F2).

% The last frame of a part (not a world feature) before the world on the
% path from the tool: the part that is fixed to the world.
world_entry_(I, Marks, Slots, Node) :-
    arg(I, Marks, p(Prev, _, _)),
    arg(Prev, Slots, n(PNode, _)),
    (   PNode = node(_, P), P \== world
    ->  Node = PNode
    ;   world_entry_(Prev, Marks, Slots, Node)
    ).

%!  world_tool_path(+Assembly, +Node, -Steps) is semidet.
%
%   Steps is the path inside the tool assembly from the last link to
%   Node; fails when Node is not part of the assembly (not carried).
%
%   @error type_error(tool_assembly, A) if Assembly is not one made by
%          world_tool_assembly/2

world_tool_path(Assembly, Node, Steps) :-
    (   compound(Assembly),
        Assembly = assembly(Ids, Marks, _, ArcsT)
    ->  true
    ;   must_be(nonvar, Assembly),
        type_error(tool_assembly, Assembly)
    ),
    get_assoc(Node, Ids, I),
    arg(I, Marks, M),
    nonvar(M),
    marks_path_(I, Marks, ArcsT, [], Steps).

%!  world_isolate_tool(+World0, -World) is det.
%
%   5.6.1 isolate_tool: before the arm moves, sever every arc between the
%   tool assembly and the rest of the world (all of them are unfixed in
%   the tool-to-world direction, or the frame beyond would be in the
%   assembly), keeping every arc inside the assembly.  World features
%   made only to hold a part (w(P), xyzrpy(...)) go with their last arc.
%
%   Unlike the thesis's single search, the assembly is found first and
%   the cut made after, so an unfixed arc between two frames that are
%   both carried (by other, fixed, arcs) is never cut, whatever the order
%   of the search.
%
%   @error tskmstr(fixed_to_world(Node)) as world_tool_assembly/2.

world_isolate_tool(World0, World) :-
    world_tool_assembly(World0, Assembly),
    isolate_(World0, Assembly, World).

isolate_(World0, assembly(_, Marks, Members, ArcsT), World) :-
    World0 = world(_, index(_, Slots, _), _),
    findall(Arc,
            ( member(I, Members),
              arg(I, Slots, n(_, Adj)),
              member(a(J, _, K), Adj),
              arg(J, Marks, M), var(M),
              arg(K, ArcsT, Arc),
              Arc \= arc(_, _, t('T6', _), _, _)
            ),
            Cut0),
    sort(Cut0, Cut),
    findall(Arc,
            ( member(arc(N1, _, _, _, N2), Cut),
              member(N, [N1, N2]),
              temporary_feature_(N),
              last_arc_after_(World0, N, Cut, Arc)
            ),
            Orphans),
    append(Cut, Orphans, Remove),
    world_update_arcs(World0, Remove, [], World1),
    findall(N, ( member(arc(N1, _, _, _, N2), Cut),
                 member(N, [N1, N2]),
                 \+ in_assembly_(World0, Marks, N) ),
            Outside0),
    sort(Outside0, Outside),
    foldl(anchor_if_adrift_(World0), Outside, World1, World).

in_assembly_(world(_, index(Ids, _, _), _), Marks, N) :-
    get_assoc(N, Ids, I),
    arg(I, Marks, M),
    nonvar(M).

% A part left connected to neither the world nor the tool (released, or
% left behind by an unfixed arc) stays where it was: it is linked to the
% world through a world feature w(Part) at its last location, as a part
% seen on the table is.  (The thesis would lose it and ask vision.)
anchor_if_adrift_(World0, N, World1, World) :-
    (   world_node(World1, N),
        N = node(_, P),
        P \== world,
        \+ catch(world_path(World1, node(world, world), N, _),
                 error(tskmstr(no_path(_, _)), _), fail)
    ->  (   world_node(World1, node(P, P))
        ->  Ref = node(P, P)
        ;   Ref = N
        ),
        world_location(World0, Ref, W),
        anchor_arcs_(P, Ref, W, Arcs),
        world_update_arcs(World1, [], Arcs, World)
    ;   World = World1
    ).

anchor_arcs_(P, Ref,  W,
             [ arc(node(world, world), fixed, t(w(P), W), fixed,
                   node(w(P), world)),
               arc(node(w(P), world), fixed, t(at, I), unfixed, Ref)
             ]) :-
    ht_identity(I).

temporary_feature_(node(F, world)) :-
    (   F = w(_)
    ;   F = xyzrpy(_, _, _, _, _, _)
    ),
    !.

% The one arc left at node N once the arcs Cut are gone, when there is
% exactly one (the arc that holds it to the world).
last_arc_after_(world(_, index(Ids, Slots, ArcsT), _), N, Cut, Arc) :-
    get_assoc(N, Ids, I),
    arg(I, Slots, n(_, Adj)),
    findall(A, ( member(a(_, _, K), Adj),
                 arg(K, ArcsT, A),
                 \+ memberchk(A, Cut) ), [Arc]).

% ----------------------------------------------------------------------
% Affixment

%!  world_affix(+World0, +Holder, +Held, -World) is det.
%
%   `affix Holder to Held` (table 5.5): Held (and what is fixed to it)
%   moves with Holder from now on.  When an arc joins the two frames, its
%   flag at Holder's end becomes fixed (the thesis's Holder F Held); so
%   does the flag of a conjunction arc at Holder leading to another frame
%   of Held's part (affixing the gripper to the disk when it went to the
%   disk's grasp point).  Otherwise a new arc labelled `affix` is made
%   holding their present relative location, fixed at Holder's end,
%   unfixed at Held's.
%
%   @error tskmstr(unknown_frame(Node)), tskmstr(no_path(Holder, Held)).
%   @error domain_error(distinct_frames, Holder) if they are the same.

world_affix(World0, Holder, Held, World) :-
    set_near_flag_(World0, Holder, Held, fixed, World).

%!  world_unfix(+World0, +Holder, +Held, -World) is det.
%
%   `unfix Holder from Held`: the flag at Holder's end of the arc joining
%   them (as for world_affix/4) becomes unfixed, so the next motion of
%   Holder leaves Held behind.
%
%   @error tskmstr(unknown_frame(Node)).
%   @error tskmstr(not_affixed(Holder, Held)) if no arc joins them.

world_unfix(World0, Holder, Held, World) :-
    set_near_flag_(World0, Holder, Held, unfixed, World).

set_near_flag_(World0, Holder, Held, Flag, World) :-
    must_be_world_(World0),
    must_be(ground, Holder),
    must_be(ground, Held),
    World0 = world(_, index(Ids, _, _), _),
    node_id_(Ids, Holder, _),
    node_id_(Ids, Held, _),
    (   Holder == Held
    ->  domain_error(distinct_frames, Holder)
    ;   true
    ),
    (   joining_arc_(World0, Holder, Held, Arc0)
    ->  Arc0 = arc(N1, F1, T, F2, N2),
        (   N1 == Holder
        ->  Arc = arc(N1, Flag, T, F2, N2)
        ;   Arc = arc(N1, F1, T, Flag, N2)
        ),
        world_update_arcs(World0, [], [Arc], World)
    ;   Flag == fixed
    ->  world_locate(World0, Holder, Held, HT),
        world_update_arcs(World0, [],
                          [arc(Holder, fixed, t(affix, HT), unfixed, Held)],
                          World)
    ;   throw(error(tskmstr(not_affixed(Holder, Held)), _))
    ).

% The arc whose Holder flag says whether Held goes with Holder: the arc
% joining them, or the conjunction arc at Holder that leads to another
% frame of Held's part (`affix the gripper to the disk` after the
% gripper went to the disk's grasp_point).
joining_arc_(World, Holder, Held, Arc) :-
    (   world_arc_between(World, Holder, Held, Arc0)
    ->  Arc = Arc0
    ;   Held = node(_, Part),
        catch(world_path(World, Holder, Held, [First|Rest]),
              error(tskmstr(no_path(_, _)), _), fail),
        First =.. [_, Arc],
        Arc = arc(_, _, t(Label, _), _, _),
        memberchk(Label, [at, on, in, affix]),
        forall(member(Step, Rest),
               ( Step =.. [_, arc(_, _, t(L, _), _, _)],
                 L = feat(Part, _) ))
    ).

% ----------------------------------------------------------------------
% Labels and vision

%!  world_assign(+World0, +Label, +Xyzrpy, -World) is det.
%
%   `assign Label to xyzrpy(...)`: the world feature node(Label, world)
%   at Xyzrpy in world coordinates (the thesis's U.safe_place), replacing
%   an earlier assignment of Label.
%
%   @error type_error(atom, Label), type_error(xyzrpy, X),
%          domain_error(label, world).

world_assign(World0, Label, X, World) :-
    must_be_world_(World0),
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

%!  world_insert_seen(+World0, +Camera, +Report, +Part, -World) is det.
%
%   Add the part Part that the vision station reported through camera
%   Camera as Report = object(N, Name, X, Y, Angle) (camera coordinates,
%   doc/world.md): Part's type is the object library entry named Name
%   (case does not matter).  Part is linked to the world through the
%   world feature node(w(Part), world) on the table beneath it (5.6.1):
%
%       arc(node(world,world), fixed, t(w(Part), W), fixed,
%           node(w(Part),world))
%       arc(node(w(Part),world), fixed, t(at, I), unfixed, node(Part,Part))
%
%   W = CAM . Trans(a, b, c) . Rot(z, Angle) where (a, b) is the report
%   measured from the optical axis (which meets the image at pixel
%   coordinates (W/2, H/2)) and c the depth of the table along the
%   camera's z; then the part's features are added.
%
%   @error type_error(vision_report, Report),
%          domain_error(finite_number, V) for a NaN or infinite number.
%   @error tskmstr(unknown_camera(Camera)).
%   @error tskmstr(unknown_part_type(Name)).
%   @error tskmstr(part_exists(Part)) if World0 already has Part.
%   @error tskmstr(camera_parallel_to_table(Camera)).

world_insert_seen(World0, Camera, Report, Part, World) :-
    must_be_world_(World0),
    must_be(atom, Part),
    (   Report = object(_, Name, X, Y, Angle),
        atomic(Name), maplist(number, [X, Y, Angle])
    ->  true
    ;   type_error(vision_report, Report)
    ),
    (   member(V, [X, Y, Angle]),
        float(V),
        float_class(V, Class),
        memberchk(Class, [nan, infinite])
    ->  domain_error(finite_number, V)
    ;   true
    ),
    World0 = world(_, _, wmeta(Config, Vary)),
    world_config_types(Config, Types),
    world_config_cameras(Config, Cameras),
    world_config_table_z(Config, TZ),
    world_vary_parts(Vary, Parts),
    (   memberchk(Camera-CProps, Cameras)
    ->  true
    ;   throw(error(tskmstr(unknown_camera(Camera)), _))
    ),
    downcase_atom(Name, Type),
    (   memberchk(Type-TProps, Types)
    ->  true
    ;   throw(error(tskmstr(unknown_part_type(Name)), _))
    ),
    (   ( memberchk(Part-_, Parts) ; world_node(World0, node(Part, Part)) )
    ->  throw(error(tskmstr(part_exists(Part)), _))
    ;   true
    ),
    camera_table_ht_(Camera, CProps, TZ, X, Y, Angle, W),
    world_feature_arcs_(Part, W, unfixed, SupportArcs),
    type_feature_arcs_(Part, TProps, FeatureArcs),
    append(SupportArcs, FeatureArcs, Arcs),
    world_update_arcs(World0, [], Arcs, World1),
    append(Parts, [Part-Type], Parts1),
    set_parts_of_world_vary(Parts1, Vary, Vary1),
    set_meta_(World1, wmeta(Config, Vary1), World).

camera_table_ht_(Camera, CProps, TZ, X, Y, Angle, W) :-
    option(pose(PoseX), CProps),
    option(image(IW, IH), CProps),
    option(scale(S), CProps),
    xyzrpy_ht(PoseX, Cam),
    Cam = ht(v(_, _, Nz), v(_, _, Oz), v(_, _, Az), v(_, _, Pz)),
    (   abs(Az) < 1.0e-9
    ->  throw(error(tskmstr(camera_parallel_to_table(Camera)), _))
    ;   true
    ),
    A is X - IW * S / 2,
    B is Y - IH * S / 2,
    C is (TZ - Pz - A * Nz - B * Oz) / Az,
    ht_trans(A, B, C, Tr),
    ht_rot(z, Angle, Rz),
    ht_compose_list([Cam, Tr, Rz], W).

% ----------------------------------------------------------------------
% What the world knows

%!  world_parts(+World, -Parts) is det.
%   The parts the world model knows, as Part-Type pairs.
%   @error type_error(world, W) if World is not a world model
world_parts(World, Parts) :-
    must_be_world_(World),
    World = world(_, _, wmeta(_, Vary)),
    world_vary_parts(Vary, Parts).

%!  world_part_type(+World, ?Part, ?Type) is nondet.
%   @error type_error(world, W) if World is not a world model
world_part_type(World, Part, Type) :-
    world_parts(World, Parts),
    (   atom(Part)
    ->  memberchk(Part-Type, Parts)
    ;   member(Part-Type, Parts)
    ).

%!  world_part_features(+World, +Part, -Features) is det.
%   The feature names of the known part Part, in the order of the
%   object library, or the tool features for `gripper`.
%   @error tskmstr(unknown_part(Part)).
world_part_features(World, Part, Features) :-
    must_be(atom, Part),
    (   Part == gripper
    ->  findall(F, ( world_node(World, node(F, gripper)),
                     F \== gripper ), Features)
    ;   world_part_type(World, Part, Type)
    ->  world_object_type(World, Type, Props),
        option(features(Fs), Props),
        pairs_keys(Fs, Features)
    ;   throw(error(tskmstr(unknown_part(Part)), _))
    ).

%!  world_object_type(+World, ?Type, -Props) is nondet.
%   An entry of the object library (cell_part_type/3).
%   @error type_error(world, W) if World is not a world model
world_object_type(World, Type, Props) :-
    must_be_world_(World),
    World = world(_, _, wmeta(Config, _)),
    world_config_types(Config, Types),
    (   atom(Type)
    ->  memberchk(Type-Props, Types)
    ;   member(Type-Props, Types)
    ).

%!  world_robot(+World, -Robot) is det.
%   @error type_error(world, W) if World is not a world model
world_robot(World, Robot) :-
    must_be_world_(World),
    World = world(_, _, wmeta(Config, _)),
    world_config_robot(Config, Robot).

%!  world_joints(+World, -Joints) is det.
%   The joint angles the world model believes the arm is at (degrees).
%   @error type_error(world, W) if World is not a world model
world_joints(World, Joints) :-
    must_be_world_(World),
    World = world(_, _, wmeta(_, Vary)),
    world_vary_joints(Vary, Joints).

%!  world_base(+World, -E) is det.
%   The base transform E (the arc world --E--> base).
%   @error type_error(world, W) if World is not a world model
world_base(World, E) :-
    world_arc_between(World, node(world, world), node(base, robot),
                      arc(_, _, t(_, E), _, _)).

%!  world_t6(+World, -T6) is det.
%   The arm's present T6 (the arc base --T6--> t6).
%   @error type_error(world, W) if World is not a world model
world_t6(World, T6) :-
    world_arc_between(World, node(base, robot), node(t6, robot),
                      arc(_, _, t(_, T6), _, _)).

%!  world_set_t6(+World0, +T6, +Joints, -World) is det.
%
%   The arm is now at Joints, T6 its forward kinematics.  Nothing else
%   changes: call world_isolate_tool/2 first when the arm moved (the
%   task equations of taskeq.pl do), or use this alone to resynchronise
%   with joint angles read from the controller.
%   @error type_error(world, W) if World is not a world model
%   @error type_error(list(number), Joints)

world_set_t6(World0, T6, Joints, World) :-
    world_set_t6(World0, T6, Joints, [], World).

%!  world_set_t6(+World0, +T6, +Joints, +Add, -World) is det.
%
%   world_set_t6/4, then world_update_arcs(World, [], Add, ...), in one
%   update of the arcs (the index is built once).
%   @error As world_set_t6/4 and world_update_arcs/4.

world_set_t6(World0, T6, Joints, Add, World) :-
    must_be(list(number), Joints),
    must_be(list, Add),
    world_update_arcs(World0, [],
                      [arc(node(base, robot), fixed, t('T6', T6), fixed,
                           node(t6, robot))
                      | Add],
                      World1),
    World1 = world(_, _, wmeta(Config, Vary)),
    set_joints_of_world_vary(Joints, Vary, Vary1),
    set_meta_(World1, wmeta(Config, Vary1), World).

%!  world_snapshot(+World, -Snapshot) is det.
%!  world_restore(+World, +Snapshot, -Restored) is det.
%
%   The world model is a value, so a snapshot is the value itself and
%   restoring it is using it again: constant time, and nothing done to
%   later worlds can reach it.  Named so that callers say what they mean.
%   @error type_error(world, W) if World is not a world model

world_snapshot(World, World) :-
    must_be_world_(World).

world_restore(World, Snapshot, Snapshot) :-
    must_be_world_(World),
    must_be_world_(Snapshot).

%   A world model is the term world(Arcs, Index, Meta); anything else
%   given for one is an error, never a silent failure.
must_be_world_(World) :-
    (   compound(World),
        World = world(_, _, _)
    ->  true
    ;   must_be(nonvar, World),
        type_error(world, World)
    ).

%!  robot_ht_mm(+Robot, +HT, -HTmm) is det.
%!  mm_ht_robot(+Robot, +HTmm, -HT) is det.
%
%   Convert a transform between the robot description's length unit
%   (robot_property(Robot, length_unit(U)), mm or m) and the world
%   model's millimetres.
%   @error type_error(robot, Robot)

robot_ht_mm(Robot, HT, HTmm) :-
    robot_mm_per_unit_(Robot, S),
    ht_scale_p_(HT, S, HTmm).

mm_ht_robot(Robot, HTmm, HT) :-
    robot_mm_per_unit_(Robot, S),
    Inv is 1 / S,
    ht_scale_p_(HTmm, Inv, HT).

robot_mm_per_unit_(Robot, S) :-
    once(robot_property(Robot, length_unit(U))),
    (   U == m
    ->  S = 1000
    ;   S = 1
    ).

ht_scale_p_(HT, S, HTs) :-
    (   S =:= 1
    ->  HTs = HT
    ;   HT = ht(N, O, A, v(X, Y, Z)),
        X1 is X * S, Y1 is Y * S, Z1 is Z * S,
        HTs = ht(N, O, A, v(X1, Y1, Z1))
    ).

% ----------------------------------------------------------------------
% Messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(E), _)) -->
    world_message_(E).

world_message_(unknown_frame(node(F, P))) -->
    [ 'No frame ~p on ~p in the world model'-[F, P] ].
world_message_(no_path(From, To)) -->
    [ 'Nothing connects ~p to ~p in the world model'-[From, To] ].
world_message_(fixed_to_world(Node)) -->
    [ '~p is fixed to the world: the arm cannot move it'-[Node] ].
world_message_(not_affixed(Holder, Held)) -->
    [ '~p is not attached to ~p'-[Holder, Held] ].
world_message_(unknown_camera(C)) -->
    [ 'The cell has no camera ~p'-[C] ].
world_message_(unknown_part_type(N)) -->
    [ 'The object library has no part type ~p'-[N] ].
world_message_(part_exists(P)) -->
    [ 'The world model already has a part ~p'-[P] ].
world_message_(unknown_part(P)) -->
    [ 'The world model has no part ~p'-[P] ].
world_message_(camera_parallel_to_table(C)) -->
    [ 'Camera ~p does not look at the table'-[C] ].

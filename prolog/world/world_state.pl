/*  What TSKMSTR's world model knows beside its arcs: the robot, the
    object library, the cameras, the table, the arm's joints and the
    parts it has found (thesis 5.6.1).
*/
:- module(world_state,
          [ world_from_arcs/3,      % +Meta, +Arcs, -World
            world_parts/2,          % +World, -Parts
            world_part_type/3,      % +World, ?Part, ?Type
            world_part_features/3,  % +World, +Part, -Features
            world_object_type/3,    % +World, ?Type, -Props
            world_object_types/2,   % +World, -Types
            world_config_key/2,     % +World, -Key
            world_cameras/2,        % +World, -Cameras
            world_table_z/2,        % +World, -TableZ
            world_robot/2,          % +World, -Robot
            world_joints/2,         % +World, -Joints
            world_base/2,           % +World, -E
            world_t6/2,             % +World, -T6
            world_set_t6/4,         % +World0, +T6, +Joints, -World
            world_set_t6/5,         % +World0, +T6, +Joints, +Add, -World
            world_add_part/5,       % +World0, +Part, +Type, +Arcs, -World
            world_snapshot/2,       % +World, -Snapshot
            world_restore/3         % +World, +Snapshot, -Restored
          ]).
:- use_module(library(error)).
:- use_module(library(record)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(world_graph).

/** <module> The world model's data beside its arcs

The data a world model (world_graph.pl) carries are two records
(library(record)), the fixed configuration apart from the state that
changes:

    world_config(robot, types, cameras, table_z)   % fixed for a cell
    world_vary(joints, parts)                      % changes with moves
                                                   % and sightings

the robot (from robot_load/2, or `none`), the object library and the
cameras of the cell and the table height; the current joint angles and
the parts the world model knows (Part-Type pairs).  world_from_arcs/3
takes them as one term, meta(Robot, Joints, Parts, Types, Cameras,
TableZ).

Every predicate that takes a world model raises instantiation_error for
an unbound one and type_error(world, W) for anything that is not one.
*/

%!  world_from_arcs(+Meta, +Arcs, -World) is det.
%
%   A world model holding exactly Arcs (and node(world, world)).  Used by
%   cell_world/2 and by tests and benches that build graphs directly.
%   Meta is meta(Robot, Joints, Parts, Types, Cameras, TableZ).
%
%   @error As arcs_world/3 of world_graph.pl.

world_from_arcs(Meta, Arcs, World) :-
    meta_data_(Meta, Data),
    arcs_world(Arcs, Data, World).

:- record world_config(robot = none, types = [], cameras = [], table_z = 0,
                        hash = none).
:- record world_vary(joints = [], parts = []).

% The configuration's key is the variant_sha1/2 of the other four
% fields, computed once when the configuration is made (it never
% changes after): world_config_key/2.
meta_data_(meta(Robot, Joints, Parts, Types, Cameras, TZ), wmeta(C, V)) :-
    variant_sha1(config(Robot, Types, Cameras, TZ), Key),
    make_world_config([robot(Robot), types(Types), cameras(Cameras),
                       table_z(TZ), hash(Key)], C),
    make_world_vary([joints(Joints), parts(Parts)], V).

% ----------------------------------------------------------------------
% What the world knows

%!  world_parts(+World, -Parts) is det.
%   The parts the world model knows, as Part-Type pairs.
%   @error type_error(world, W) if World is not a world model
world_parts(World, Parts) :-
    world_data(World, wmeta(_, Vary)),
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
    world_data(World, wmeta(Config, _)),
    world_config_types(Config, Types),
    (   atom(Type)
    ->  memberchk(Type-Props, Types)
    ;   member(Type-Props, Types)
    ).

%!  world_config_key(+World, -Key) is det.
%
%   An atom that stands for World's fixed configuration (its robot,
%   object library, cameras and table): the variant_sha1/2 hash of them,
%   made with the world model, so that two worlds have the same Key when
%   their configurations are equal (variants), however they were made,
%   and compare by it in constant time (safety.pl's scene memo).
%   @error type_error(world, W) if World is not a world model

world_config_key(World, Key) :-
    world_data(World, wmeta(Config, _)),
    world_config_hash(Config, Key).

%!  world_object_types(+World, -Types) is det.
%   The object library as Type-Props pairs, in the cell's order.
%   @error type_error(world, W) if World is not a world model
world_object_types(World, Types) :-
    world_data(World, wmeta(Config, _)),
    world_config_types(Config, Types).

%!  world_robot(+World, -Robot) is det.
%   @error type_error(world, W) if World is not a world model
world_robot(World, Robot) :-
    world_data(World, wmeta(Config, _)),
    world_config_robot(Config, Robot).

%!  world_joints(+World, -Joints) is det.
%   The joint angles the world model believes the arm is at (degrees).
%   @error type_error(world, W) if World is not a world model
world_joints(World, Joints) :-
    world_data(World, wmeta(_, Vary)),
    world_vary_joints(Vary, Joints).

%!  world_cameras(+World, -Cameras) is det.
%   The cameras of the cell, as Id-Props pairs (cell_camera/3).
%   @error type_error(world, W) if World is not a world model
world_cameras(World, Cameras) :-
    world_data(World, wmeta(Config, _)),
    world_config_cameras(Config, Cameras).

%!  world_table_z(+World, -TableZ) is det.
%   The height of the table top in world coordinates (mm).
%   @error type_error(world, W) if World is not a world model
world_table_z(World, TableZ) :-
    world_data(World, wmeta(Config, _)),
    world_config_table_z(Config, TableZ).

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
    (   is_list(Joints),                % (must_be/2's test, in one pass)
        numbers_(Joints)
    ->  true
    ;   must_be(list(number), Joints)
    ),
    (   is_list(Add)
    ->  true
    ;   must_be(list, Add)
    ),
    world_update_arcs(World0, [],
                      [arc(node(base, robot), fixed, t('T6', T6), fixed,
                           node(t6, robot))
                      | Add],
                      World1),
    world_data(World1, wmeta(Config, Vary)),
    set_joints_of_world_vary(Joints, Vary, Vary1),
    world_set_data(World1, wmeta(Config, Vary1), World).

numbers_([]).
numbers_([X|Xs]) :-
    number(X),
    numbers_(Xs).

%!  world_snapshot(+World, -Snapshot) is det.
%!  world_restore(+World, +Snapshot, -Restored) is det.
%
%   The world model is a value, so a snapshot is the value itself and
%   restoring it is using it again: constant time, and nothing done to
%   later worlds can reach it.  Named so that callers say what they mean.
%   @error type_error(world, W) if World is not a world model

world_snapshot(World, World) :-
    must_be_world(World).

world_restore(World, Snapshot, Snapshot) :-
    must_be_world(World),
    must_be_world(Snapshot).


%!  world_add_part(+World0, +Part, +Type, +Arcs, -World) is det.
%
%   World0 with the arcs Arcs added (world_update_arcs/4) and Part, of
%   the object library's Type, among the parts it knows.
%
%   @error tskmstr(part_exists(Part)) if World0 already has Part.
%   @error tskmstr(unknown_part_type(Type)) if the library has no Type.
%   @error As world_update_arcs/4.

world_add_part(World0, Part, Type, Arcs, World) :-
    must_be(atom, Part),
    must_be(atom, Type),
    world_data(World0, wmeta(Config, Vary)),
    world_vary_parts(Vary, Parts),
    (   ( memberchk(Part-_, Parts) ; world_node(World0, node(Part, Part)) )
    ->  throw(error(tskmstr(part_exists(Part)), _))
    ;   true
    ),
    (   world_object_type(World0, Type, _)
    ->  true
    ;   throw(error(tskmstr(unknown_part_type(Type)), _))
    ),
    world_update_arcs(World0, [], Arcs, World1),
    append(Parts, [Part-Type], Parts1),
    set_parts_of_world_vary(Parts1, Vary, Vary1),
    world_set_data(World1, wmeta(Config, Vary1), World).

% ----------------------------------------------------------------------
% Messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(E), _)) -->
    state_message_(E).

state_message_(unknown_part_type(N)) -->
    [ 'The object library has no part type ~p'-[N] ].
state_message_(part_exists(P)) -->
    [ 'The world model already has a part ~p'-[P] ].
state_message_(unknown_part(P)) -->
    [ 'The world model has no part ~p'-[P] ].

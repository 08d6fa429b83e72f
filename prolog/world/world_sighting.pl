/*  A part that TSKMSTR's vision station saw, placed in the world model
    through its camera's geometry (thesis 5.6.1).  Asking the station is
    world_vision.pl's job; this module only turns a report into arcs.
*/
:- module(world_sighting,
          [ world_insert_seen/5     % +World0, +Camera, +Report, +Part, -W
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(world_graph, [must_be_world/1, world_node/2]).
:- use_module(world_state).
:- use_module(world_build, [world_feature_arcs/5, part_feature_arcs/3]).
:- use_module('../kinematics').

/** <module> Vision insertion: a seen part in the world model

A report of the vision station (doc/vision.md) is in camera coordinates;
world_insert_seen/5 finds the table point beneath it through the pose,
image size and scale of the camera (doc/world.md, "Cameras and camera
coordinates") and links the part to the world there.
*/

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
    must_be_world(World0),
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
    world_cameras(World0, Cameras),
    world_table_z(World0, TZ),
    (   memberchk(Camera-CProps, Cameras)
    ->  true
    ;   throw(error(tskmstr(unknown_camera(Camera)), _))
    ),
    downcase_atom(Name, Type),
    (   world_object_type(World0, Type, TProps)
    ->  true
    ;   throw(error(tskmstr(unknown_part_type(Name)), _))
    ),
    (   ( world_part_type(World0, Part, _)
        ; world_node(World0, node(Part, Part))
        )
    ->  throw(error(tskmstr(part_exists(Part)), _))
    ;   true
    ),
    camera_table_ht_(Camera, CProps, TZ, X, Y, Angle, W),
    world_feature_arcs(Part, node(Part, Part), W, unfixed, SupportArcs),
    part_feature_arcs(Part, TProps, FeatureArcs),
    append(SupportArcs, FeatureArcs, Arcs),
    world_add_part(World0, Part, Type, Arcs, World).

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
% Messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(E), _)) -->
    sighting_message_(E).

sighting_message_(unknown_camera(C)) -->
    [ 'The cell has no camera ~p'-[C] ].
sighting_message_(camera_parallel_to_table(C)) -->
    [ 'Camera ~p does not look at the table'-[C] ].

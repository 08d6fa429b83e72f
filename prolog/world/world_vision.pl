/*  Vision consultation (thesis 5.6.1), kept beside world insertion: ask
    the vision station for a picture from each camera and add every part
    it reports that the world model does not have yet.  Placing one
    reported part through its camera's geometry is vision insertion,
    world_insert_seen/5 of world_sighting.pl; this module talks to the
    station and decides what to insert.

    What is seen is returned as sightings, `seen(Camera, Report, Part)`,
    so that a plan that fails still keeps them: world_apply_sightings/3
    adds them to another state of the world model (a part seen is a
    part known, whatever the command's outcome).
*/
:- module(world_vision,
          [ world_consult_vision/6,    % +Port, +Vision, +Cameras, +W0, -W,
                                       % -Sightings
            world_look/6,              % +Port, +Vision, +Cameras, +W0, -W,
                                       % -Looked
            world_apply_sightings/3    % +Sightings, +W0, -W
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(world).                   % world_insert_seen/5 and queries
:- use_module('../links/vision_link').
:- use_module('../tasks/port').

%!  world_consult_vision(+Port, +Vision, +Cameras, +W0, -W, -Sightings)
%!      is det.
%
%   Vision is a vision link or `none`; Cameras `[Camera-ExposureMs,
%   ...]`.  The device I/O and what is added are reported to Port.  A
%   new part is named after its type (disk, then disk2 ...).  Objects
%   the library does not know (UNKNOWN, BORDER) are reported and left
%   out.  Without a station this says so and adds nothing.

world_consult_vision(Port, V, Cams, W0, W, Seen) :-
    must_be(list, Cams),
    (   V == none
    ->  port_emit(Port, message(informational, error(tskmstr(no_vision), _))),
        W = W0,
        Seen = []
    ;   foldl(camera_picture_(Port, V), Cams, W0-[], W-Rev),
        reverse(Rev, Seen)
    ).

%!  world_look(+Port, +Vision, +Cameras, +W0, -W, -Looked) is det.
%
%   As world_consult_vision/6 (the same device I/O, the same parts
%   added), but Looked says everything every camera reported (the
%   answer to `what do you see?`): `none` without a station, else
%   `[camera(Id, Sightings), ...]` in the order of Cameras, each
%   sighting saw(Type, Part, HT, Status) with Status `added` (Part new
%   in W) or `known` (the sighting is Part of W0), HT where the object
%   was seen (world, mm); saw(Name, none, cam(X, Y), unknown) for an
%   object the object library does not know (camera coordinates).
world_look(_, none, Cams, W, W, none) :-
    !,
    must_be(list, Cams).
world_look(Port, V, Cams, W0, W, Looked) :-
    must_be(list, Cams),
    foldl(camera_look_(Port, V), Cams, W0-[], W-Rev),
    reverse(Rev, Looked).

camera_look_(Port, V, Camera-Exposure, W0-L0,
             W-[camera(Camera, Saws)|L0]) :-
    camera_picture_(Port, V, Camera-Exposure, W0-[], W-Rev, Objects),
    reverse(Rev, Seen),
    maplist(saw_(W0, W, Camera, Seen), Objects, Saws).

% saw_(+W0, +W, +Camera, +Seen, +Object, -Saw): what the camera saw of
% Object: a part added (in Seen), a known part, or an unknown object.
saw_(W0, W, Camera, Seen, Report, Saw) :-
    Report = object(_, Name, X, Y, _),
    downcase_atom(Name, Type),
    (   memberchk(seen(Camera, Report, Part), Seen)
    ->  world_location(W, node(Part, Part), HT),
        Saw = saw(Type, Part, HT, added)
    ;   world_object_type(W0, Type, _)
    ->  fresh_part_name_(W0, Type, P1),
        world_insert_seen(W0, Camera, Report, P1, W1),
        world_location(W1, node(P1, P1), HT),
        (   known_part_seen_(W0, W1, Type, P1, Known)
        ->  true
        ;   Known = P1
        ),
        Saw = saw(Type, Known, HT, known)
    ;   Saw = saw(Name, none, cam(X, Y), unknown)
    ).

camera_picture_(Port, V, Camera-Exposure, W0-S0, W-S) :-
    camera_picture_(Port, V, Camera-Exposure, W0-S0, W-S, _).

camera_picture_(Port, V, Camera-Exposure, W0-S0, W-S, Objects) :-

    port_emit(Port, io('capture image', 1)),
    format(string(CE), "~w ~w", [Camera, Exposure]),
    format(atom(Label), "camera ~w : exposure ~w ms", [Camera, Exposure]),
    port_emit(Port, io(Label, CE)),
    vision_picture(V, Camera, Exposure, Objects, [port(Port)]),
    length(Objects, N),
    port_emit(Port, io('number of objects', N)),
    (   Objects == []
    ->  true
    ;   port_emit(Port, io('object list', '')),
        forall(member(O, Objects),
               ( vision_object_line(O, Line),
                 port_emit(Port, io(object, Line))
               ))
    ),
    foldl(insert_seen_(Port, Camera), Objects, W0-S0, W-S).

insert_seen_(Port, Camera, Report, W0-S0, W-S) :-
    Report = object(_, Name, _, _, _),
    downcase_atom(Name, Type),
    (   world_object_type(W0, Type, _)
    ->  fresh_part_name_(W0, Type, Part),
        world_insert_seen(W0, Camera, Report, Part, W1),
        (   known_part_seen_(W0, W1, Type, Part, Known)
        ->  port_note(Port, "~w is already in the world model", [Known]),
            W = W0, S = S0
        ;   W = W1, S = [seen(Camera, Report, Part)|S0],
            port_note(Port, "~w added to the world model", [Part])
        )
    ;   port_note(Port, "not a known part: ~w", [Name]),
        W = W0, S = S0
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
    seen_same_part_mm(Max),
    D is sqrt((X - Xk)**2 + (Y - Yk)**2),
    D =< Max,
    !.

seen_same_part_mm(20).

fresh_part_name_(W, Type, Part) :-
    (   \+ world_part_type(W, Type, _),
        \+ world_node(W, node(Type, Type))
    ->  Part = Type
    ;   between(2, inf, I),
        atom_concat(Type, I, Part),
        \+ world_part_type(W, Part, _),
        \+ world_node(W, node(Part, Part))
    ->  true
    ).

%!  world_apply_sightings(+Sightings, +W0, -W) is det.
%
%   Add to W0 each sighting whose part W0 does not have yet.

world_apply_sightings(Seen, W0, W) :-
    must_be(list, Seen),
    foldl(apply_seen_, Seen, W0, W).

apply_seen_(seen(Camera, Report, Part), W0, W) :-
    (   ( world_part_type(W0, Part, _) ; world_node(W0, node(Part, Part)) )
    ->  W = W0
    ;   world_insert_seen(W0, Camera, Report, Part, W)
    ).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(no_vision), _)) -->
    [ 'No vision station is connected' ].

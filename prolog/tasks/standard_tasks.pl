/*  The standard tasks (issue 13): pick up, put and release, the verbs
    every operator types first, as bodies of primitive command templates
    built from the command and the world model.  A taught task of the
    same verb comes first (the interpreter asks for these only when the
    library has no task of the verb), so teaching `pick` still works.
    Pure: no device, no state.
*/
:- module(standard_tasks,
          [ standard_task_verb/1,      % ?Verb
            standard_task_body/3,      % +Template, +World, -Body
            depart_mm/1                % -Mm
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../world/world', [world_arc/2, world_part_type/3,
                                  world_part_features/3]).

/** <module> Standard tasks

| command | body |
|---|---|
| pick up X, pick X up, take X, grab X, get X, lift X (no measure) | open the gripper; move the gripper onto X (X's approach feature when X is a part); close the gripper; affix the gripper to X; move the gripper up 50 mm |
| put, place, set, stack, lay, stand, drop X onto/into/to Y | pick up X unless the gripper holds it; move X onto/into/to Y; open the gripper; unfix the gripper from X; move the gripper up 50 mm |
| release X, drop X (no goal) | open the gripper; unfix the gripper from X |

The goal of a placement comes from the goal phrase, or from the second
reading of `put X on Y` (doc/templates.md, "Readings"): the session
tries the readings in order.  `depart_mm/1` is the lift after a grasp
and a release.
*/

%!  standard_task_verb(?Verb) is nondet.
%
%   The verbs that have a standard task.

standard_task_verb(V) :-
    pick_verb_(V).
standard_task_verb(V) :-
    place_verb_(V),
    \+ pick_verb_(V).
standard_task_verb(release).

pick_verb_(pick).
pick_verb_(take).
pick_verb_(grab).
pick_verb_(get).

place_verb_(put).
place_verb_(place).
place_verb_(set).
place_verb_(drop).

%!  depart_mm(-Mm) is det.
%
%   How far the gripper goes up after a grasp or a release.

depart_mm(50).

%!  standard_task_body(+Template, +World, -Body) is semidet.
%
%   Body is the list of command templates that does Template, a
%   command of a standard task verb in one of the forms above; World
%   tells whether the part to put is already held.  Fails for any
%   other template.

standard_task_body(com(v(Verb, Advs), nil, f(N, A0), Plan), W, Body) :-
    atom(Verb),
    atom(N),
    self_of_(N, A0, A),
    N \== gripper,
    (   pick_verb_(Verb),
        pick_form_(Verb, Advs, Plan)
    ->  pick_body_(W, f(N, A), Body)
    ;   place_verb_(Verb),
        Plan = tskpln(Srcs, nil, [gl(G, Y, YA)]),
        memberchk(G, [onto, into, to]),
        ( Srcs == nil ; Srcs == [] ),
        atom(Y)
    ->  (   holds_(W, f(N, A))
        ->  Pick = []
        ;   pick_body_(W, f(N, A), Pick)
        ),
        place_body_(f(N, A), gl(G, Y, YA), Place),
        append(Pick, Place, Body)
    ;   ( Verb == release ; Verb == drop ),
        Plan == nil
    ->  release_body_(f(N, A), Body)
    ).

% A resolved frame names its part again (f(nut, [loc(of, nut, [])]), or
% the type of an instance chosen by a question, f(bolt, [loc(of, bolt,
% [])])): the same frame without it, so each goal of the body resolves
% it as the command did (the choice is on the dialogue stack).
self_of_(N, A0, A) :-
    (   A0 = [loc(of, N, [])]
    ->  A = []
    ;   A = A0
    ).

% pick up X, pick X up: the particle up (or none: take, grab, get); a
% source phrase (pick bolt1 up from slot1) says where X is, already
% known.  (lift, stack, lay and stand are left to teach: taught tasks
% of those verbs are common, and lift with a measure is a move.)
pick_form_(Verb, Advs, Plan) :-
    exclude(manner_or_again_, Advs, Rest),
    (   Verb == pick
    ->  Rest == [up]
    ;   Rest == []
    ),
    (   Plan == nil
    ->  true
    ;   Plan = tskpln(Srcs, Paths, Goals),
        Srcs = [_|_],
        ( Paths == nil ; Paths == [] ),
        ( Goals == nil ; Goals == [] )
    ).

manner_or_again_(again).
manner_or_again_(straight).

pick_body_(W, F, [ com(v(open, []), nil, f(gripper, []), nil),
                   com(v(move, []), nil, f(gripper, []),
                       tskpln(nil, nil, [Grasp])),
                   com(v(close, []), nil, f(gripper, []), nil),
                   com(v(affix, []), nil, f(gripper, []),
                       tskpln(nil, nil, [gl(to, N, A)])),
                   Up
                 ]) :-
    F = f(N, A),
    grasp_goal_(W, N, A, Grasp),
    up_(Up).

% The gripper goes to a part's grasp_point when its type has one (the
% frame a grasp is made at: `to`), else onto the part (its approach
% feature, doc/world.md) or onto the feature named.
grasp_goal_(W, N, A, Goal) :-
    (   A == [],
        world_part_type(W, N, _),
        world_part_features(W, N, Fs),
        memberchk(grasp_point, Fs)
    ->  Goal = gl(to, grasp_point, [loc(of, N, [])])
    ;   Goal = gl(onto, N, A)
    ).

place_body_(f(N, A), Goal,
            [ com(v(move, []), nil, f(N, A), tskpln(nil, nil, [Goal])),
              com(v(open, []), nil, f(gripper, []), nil),
              com(v(unfix, []), nil, f(gripper, []),
                  tskpln([src(from, N, A)], nil, nil)),
              Up
            ]) :-
    up_(Up).

release_body_(f(N, A),
              [ com(v(open, []), nil, f(gripper, []), nil),
                com(v(unfix, []), nil, f(gripper, []),
                    tskpln([src(from, N, A)], nil, nil))
              ]).

up_(com(v(move, [up]), f(gripper, []), f(mm, [adj2(Mm)]), nil)) :-
    depart_mm(Mm).

% holds_(+World, +Frame): the gripper holds the part Frame names: the
% part itself, a feature of it, or its type (the bolt, holding bolt1).
holds_(W, f(N, A)) :-
    held_(W, Part),
    (   N == Part
    ->  true
    ;   memberchk(loc(of, Part, _), A)
    ->  true
    ;   world_part_type(W, Part, N)
    ).

held_(W, Part) :-
    world_arc(W, arc(N1, F1, _, F2, N2)),
    (   N1 = node(_, gripper), N2 = node(_, Part), F1-F2 == fixed-unfixed
    ;   N2 = node(_, gripper), N1 = node(_, Part), F1-F2 == unfixed-fixed
    ),
    Part \== gripper,
    Part \== robot,
    world_part_type(W, Part, _),
    !.

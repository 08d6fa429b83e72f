/*  The standard tasks (issue 13): pick up, put and release, the verbs
    every operator types first, as bodies of primitive command templates
    built from the command and the world model.  A taught task of the
    same verb comes first (the interpreter asks for these only when the
    library has no task of the verb), so teaching `pick` still works.
    Pure: no device, no state.
*/
:- module(standard_tasks,
          [ standard_task_verb/1,      % ?Verb
            untaught_verb/1,           % ?Verb
            standard_task_body/4,      % +Template0, +Template, +World,
                                       % -Body
            standard_task_note/3,      % +Template, +World, -Note
            held_part_support/4,       % +World, +Part, -Gap, -Surface
            depart_mm/1,               % -Mm
            standard_places/5,         % +T0, +Ts0, +World, -Ts, -Left
            standard_carry/4           % +Ts0, +Plural, +World, -Ts
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module('../world/world', [world_arc/2, world_part_type/3,
                                  world_part_features/3, world_location/3,
                                  world_table_z/2, world_part_arcs/3]).
:- use_module('../kinematics', [ht_xyzrpy/2]).
:- use_module('../world/world_state', [world_object_type/3]).
:- use_module(primitive_forms, [primitive_verb/1, verb_synonym/3,
                                length_mm/3]).
:- use_module(frames, [unit_noun/2]).

/** <module> Standard tasks

| command | body |
|---|---|
| pick up X, pick X up, take X, grab X, get X; lift X off/from Y, remove X from Y (a source needed) | open the gripper; move the gripper onto X (X's approach feature when X is a part; to a grasp_point named, `by its grasp point`); close the gripper; affix the gripper to X (the part, also when a feature of it was named); move the gripper up 50 mm.  A source (from/off Y) must be where X rests (on Y, a feature of Y, or the table), else refused naming both |
| put, place, set, drop X onto/into/to Y, or next to, above ... Y | pick up X unless the gripper holds it; move X onto/into/to Y (a part with numbered slots, or holes for into, named alone: its first free one); open the gripper; unfix the gripper from X; move the gripper up 50 mm |
| (any of the below) | a feature of the held part named as what to place (`put it down`, it the grasp point picked up by) is the held part |
| put X down, set X down (X held) | the same onto what is straight below X (a feature of another part within 20 mm), else onto the table |
| put X back, set X back (no goal) | the session gives the goal: where X stood before it was last moved (session.pl, its history); with none, refused: the message says to name the place |
| release X, drop X (no goal; X held); release, let go (no object: the part held) | open the gripper; unfix the gripper from X; move the gripper up 50 mm |
| close the gripper on X, close the gripper onto X (the gripper at X: its frame within 30 mm of X's frame or a feature of X) | close the gripper; affix the gripper to X (a grasp where the gripper is; `close the gripper` alone stays the primitive) |
| release, let go, drop when the held part does not rest on anything (its bottom more than 2 mm above the surface below it: a feature of another part, or the table) | refused before anything moves: letting go would drop it (must_rest_/2) |
| release, let go, drop (no object) when the gripper holds nothing | open the gripper, with the note that it held nothing (standard_task_note/3) |
| put several parts onto/into/to one part Y (both bolts, every part, the holes of Y) | each part into the next free place of Y that fits it (standard_places/5) |
| move X by a measure, X not held (move the t_section 2 inches left, lift the nut 1 inch) | pick up X; the move (vertical: counting the pick's lift); put X down after a horizontal move or for one of several (standard_carry/4) |

Refused before anything is planned: picking up the table, a part fixed
to the table, a part already held, anything while another part is held;
putting down or releasing a named part not held; a part whose places are all
taken; into a part that has no hole, slot or bore.

The goal of a placement comes from the goal phrase, or from the second
reading of `put X on Y` (doc/templates.md, "Readings"): the session
tries the readings in order.  `depart_mm/1` is the lift after a grasp
and a release.
*/

%!  standard_task_verb(?Verb) is nondet.
%
%   The verbs that have a standard task.

%!  untaught_verb(?Verb) is nondet.
%
%   The verbs a command, and the body of a taught task, may use without
%   their being taught: the primitives of table 5.5, their synonyms
%   (lift, lower, raise, go, rotate, turn) and the standard tasks.  A
%   task file or a journal whose bodies use them is consulted (a taught
%   stack whose first step is `pick up the nut`).

untaught_verb(V) :-
    primitive_verb(V).
untaught_verb(V) :-
    verb_synonym(V, _, _),
    \+ primitive_verb(V).
untaught_verb(V) :-
    standard_task_verb(V),
    \+ primitive_verb(V),
    \+ verb_synonym(V, _, _).

standard_task_verb(V) :-
    pick_verb_(V).
standard_task_verb(V) :-
    place_verb_(V),
    \+ pick_verb_(V).
standard_task_verb(release).
standard_task_verb(close).

pick_verb_(pick).
pick_verb_(take).
pick_verb_(grab).
pick_verb_(get).
pick_verb_(lift).                       % lift X off/from Y (a source)
pick_verb_(remove).                     % remove X from Y (a source)

place_verb_(put).
place_verb_(place).
place_verb_(set).
place_verb_(drop).

%!  standard_places(+T0, +Ts0, +World, -Ts, -Left) is det.
%
%   Several parts to one goal part (`put both bolts on the pallet`,
%   `put the bolts into the holes of the plate`, `put every part on
%   the pallet`): T0 is a placement (put, place, set, drop) of a plural
%   object to a part named alone, or to a plural feature noun of a part
%   (`the holes of the plate`), and Ts0 its templates one per instance
%   (frames:distribute_template/4).  Ts gives each instance, in order,
%   the next free place of the goal part that fits it, planned as it
%   is now: its numbered slots, then its numbered holes for a part
%   whose type has a shaft (the stem said, for a plural feature noun).
%   Left out (Left, Part-Why): the goal part itself (Why goal), a part
%   fixed to the table (fixed), a part already resting on the goal part
%   (already_on(Y)).  One part kept: its template as it is (the goal
%   as said).  Any other T0: Ts = Ts0, Left = [].
%   @error tskmstr(places_short(Words, N, Y, Places)) when only the
%   free Places fit the N parts, tskmstr(already_on(Parts, Y)) when
%   every part is on Y already: refused before anything is planned.

standard_places(T0, Ts0, W, Ts, Left) :-
    (   T0 = com(v(V, _), nil, f(N, A0), tskpln(Srcs, Paths, [Goal0])),
        place_verb_(V),
        ( memberchk(all, A0) ; memberchk(both, A0) ),
        \+ memberchk(respectively(_, _), A0),
        ( Paths == nil ; Paths == [] ),
        Goal0 = gl(G, Y0, YA0),
        memberchk(G, [to, onto, into]),
        \+ memberchk(ord(_), YA0),     % the first 2 holes: frames.pl
        goal_places_(W, Y0, YA0, Y, Stems),
        Ts0 = [_|_],
        maplist(instance_template_, Ts0, Ps)
    ->  partition(placeable_(W, Y), Ps, Keep, Out),
        maplist(left_why_(W, Y), Out, Left),
        (   Keep == [],
            include([P-already_on(_)]>>true, Left, On),
            pairs_keys(On, OnPs),
            OnPs \== []
        ->  throw(error(tskmstr(already_on(OnPs, Y)), _))
        ;   true
        ),
        length(Keep, NK),
        (   NK =:= 1
        ->  % one part: the goal as said (a part named alone: its first
            % free slot, else its approach feature)
            include([com(_, _, f(P, _), _)]>>memberchk(P, Keep), Ts0, Ts)
        ;   fitting_places_(W, Y, Stems, Keep, Places),
            length(Places, NP),
            (   NP < NK
            ->  throw(error(tskmstr(places_short(f(N, A0), NK, Y, Places)),
                            _))
            ;   true
            ),
            places_templates_(Ts0, V, Srcs, Y, Keep, Places, Ts)
        )
    ;   Ts = Ts0,
        Left = []
    ).

% The I-th part kept to the I-th place.
places_templates_(Ts0, V, Srcs, Y, Keep, Places, Ts) :-
    findall(com(v(V, Advs), nil, f(P, PA),
                tskpln(Srcs, nil, [gl(into, F, [loc(of, Y, [])])])),
            ( nth1(I, Keep, P),
              member(com(v(V, Advs), nil, f(P, PA), _), Ts0),
              nth1(I, Places, F) ),
            Ts).

% goal_places_(+W, +Y0, +YA0, -Y, -Stems): a part named alone (its
% slots, then its holes), or a plural feature noun of a part (that
% stem).
goal_places_(W, Y0, YA0, Y, Stems) :-
    (   YA0 == [],
        world_part_type(W, Y0, _)
    ->  Y = Y0,
        Stems = [slot, hole]
    ;   ( memberchk(all, YA0) ; memberchk(both, YA0) ),
        memberchk(loc(of, Y, _), YA0),
        atom(Y),
        world_part_type(W, Y, _)
    ->  Stems = [Y0]
    ),
    world_part_features(W, Y, Fs),
    once(( member(St, Stems), numbered_(St, Fs, _) )).

instance_template_(com(_, nil, f(P, _), _), P) :-
    atom(P).

placeable_(W, Y, P) :-
    P \== Y,
    \+ fixed_(W, P),
    \+ on_part_(W, P, Y).

left_why_(W, Y, P, P-Why) :-
    (   P == Y
    ->  Why = goal
    ;   fixed_(W, P)
    ->  Why = fixed
    ;   Why = already_on(Y)
    ).

% P rests on (or in, at) a feature of Y.
on_part_(W, P, Y) :-
    world_arc(W, arc(N1, _, t(L, _), _, N2)),
    memberchk(L, [on, in, at]),
    (   N1 = node(_, P0), N2 = node(_, Y0)
    ;   N2 = node(_, P0), N1 = node(_, Y0)
    ),
    P0 == P,
    Y0 == Y,
    !.

% The free places of Y, stem by stem in order, by number, that fit
% every part Ps (a hole fits a part whose type has a shaft).
fitting_places_(W, Y, Stems, Ps, Places) :-
    world_part_features(W, Y, Fs),
    findall(F, ( member(St, Stems),
                 forall(member(P, Ps), fits_(W, St, P)),
                 numbered_(St, Fs, Ns),
                 member(F, Ns),
                 \+ occupied_(W, node(F, Y)) ),
            Places).

fits_(W, Stem, P) :-
    (   Stem == hole
    ->  catch(world_part_features(W, P, PFs), _, fail),
        memberchk(shaft, PFs)
    ;   true
    ).

%!  standard_carry(+Ts0, +Plural, +World, -Ts) is det.
%
%   A relative move of a part the gripper does not hold (`move the
%   t_section 2 inches to the left`, `lift the nut 1 inch`, `move each
%   bolt up 1 inch`): the part is carried.  Each such template of Ts0
%   becomes: pick up the part; the move, as said; then, when the move
%   is horizontal (left, right, forward, back) or the part is one of
%   several (Plural true: `each bolt`), put the part down (onto what is
%   below it, else the table).  A vertical move of one part (up, down,
%   lift, raise, lower) keeps it held.  The pick's lift (depart_mm/1)
%   counts in a vertical move: `lift the nut 1 inch` is pick up, then
%   down 24.6 mm, so the part ends as far from where it stood as said.
%   A part held, the gripper, a feature (`the head of bolt1`) and every
%   other template: as they are.  A part type none of whose instances
%   is held (`the disk` before vision saw it) is carried too.

standard_carry(Ts0, Plural, W, Ts) :-
    foldl(carry_(W, Plural), Ts0, Parts, []),
    append(Parts, Ts).

carry_(W, Plural, T, [Body|Bs], Bs) :-
    (   T = com(v(V, Advs), f(X, A), f(U, UA), nil),
        atom(X),
        is_list(A),
        \+ memberchk(loc(of, _, _), A),
        memberchk(adj2(_), UA),
        atom(U),
        \+ memberchk(U, [degree, degrees, radian, radians, unit, units]),
        (   V == move
        ->  Dir0 = none
        ;   verb_synonym(V, move, Dir0),
            Dir0 \== none
        ),
        carried_part_(W, X),
        carry_dir_(Advs, Dir0, Dir)
    ->  Pick = com(v(pick, [up]), nil, f(X, A), nil),
        (   memberchk(Dir, [up, down])
        ->  % the pick's lift counts: the part ends as far up (down) as
            % said from where it stood
            UA = [adj2(N)|_],
            once(unit_noun(U, Unit)),
            once(length_mm(N, Unit, Mm)),
            depart_mm(Up),
            (   Dir == up
            ->  Net is Mm - Up
            ;   Net is -Mm - Up
            ),
            exclude([D]>>memberchk(D, [up, down]), Advs, Advs1),
            (   Net =:= 0
            ->  Moves = []
            ;   Net > 0
            ->  Moves = [com(v(move, [up|Advs1]), f(X, A),
                             f(mm, [adj2(Net)]), nil)]
            ;   NetD is -Net,
                Moves = [com(v(move, [down|Advs1]), f(X, A),
                             f(mm, [adj2(NetD)]), nil)]
            )
        ;   Moves = [T]
        ),
        (   ( Plural == true ; \+ memberchk(Dir, [up, down]) )
        ->  append([[Pick], Moves, [com(v(put, [down]), nil, f(X, A), nil)]],
                   Body)
        ;   append([Pick], Moves, Body)
        )
    ;   Body = [T]
    ).

% The direction of the move: its last direction word, else the verb's.
carry_dir_(Advs, Dir0, Dir) :-
    (   last_direction_(Advs, none, Dir1),
        Dir1 \== none
    ->  Dir = Dir1
    ;   Dir0 \== none,
        Dir = Dir0
    ).

last_direction_([], D, D).
last_direction_([A|As], D0, D) :-
    (   memberchk(A, [up, down, left, right, forward, forwards, backward,
                      backwards, back])
    ->  last_direction_(As, A, D)
    ;   last_direction_(As, D0, D)
    ).

% X names a part the gripper does not hold: a part of the world model,
% or a type of the object library none of whose instances is held.
carried_part_(W, X) :-
    \+ memberchk(X, [gripper, robot, hand, tool, arm, palm, table, world]),
    (   world_part_type(W, X, _)
    ->  \+ held_(W, X)
    ;   world_object_type(W, X, _)
    ->  \+ ( held_(W, P), world_part_type(W, P, X) )
    ).

%!  depart_mm(-Mm) is det.
%
%   How far the gripper goes up after a grasp or a release.

depart_mm(50).

%!  standard_task_body(+Template0, +Template, +World, -Body) is semidet.
%
%   Body is the list of command templates that does Template, a
%   command of a standard task verb in one of the forms above, its
%   frames resolved (Template0 as said: its goal is taken as said, so a
%   part named alone is still a part, not its approach feature); World
%   tells what is held, fixed and free.  Fails for any other template.
%
%   @error tskmstr(not_a_part(table)), tskmstr(fixed_part(P)),
%   tskmstr(already_held(P)), tskmstr(grasp_while_holding(P)),
%   tskmstr(not_held(N)), tskmstr(no_free_place(Y)),
%   tskmstr(no_place_back(N)) (put X back, no goal): refused before
%   anything is planned.

standard_task_body(com(v(close, Advs), nil, f(gripper, A0), Plan0), _, W,
                   Body) :-
    % close the gripper on X, onto X: grasp X where the gripper is
    exclude(manner_or_again_, Advs, []),
    (   Plan0 == nil,
        member(loc(on, X, XA), A0)
    ->  true
    ;   Plan0 = tskpln(S, P, [gl(G, X, XA)]),
        memberchk(G, [onto, to]),
        ( S == nil ; S == [] ),
        ( P == nil ; P == [] )
    ),
    atom(X),
    X \== gripper,
    !,
    close_on_part_(W, f(X, XA), Part),
    (   held_(W, H)
    ->  throw(error(tskmstr(grasp_while_holding(H)), _))
    ;   true
    ),
    gripper_near_(W, Part),
    Body = [ com(v(close, []), nil, f(gripper, []), nil),
             com(v(affix, []), nil, f(gripper, []),
                 tskpln(nil, nil, [gl(to, X, XA)]))
           ].
standard_task_body(com(_, _, _, Plan0), com(v(Verb, Advs), nil, nil, _), W,
                   Body) :-
    % release, drop, let go: the part the gripper holds
    memberchk(Verb, [release, drop]),
    Plan0 == nil,
    Advs == [],
    !,
    (   held_(W, P)
    ->  must_rest_(W, P),
        release_body_(f(P, []), Body)
    ;   % nothing held: the gripper is opened anyway, and that said
        % (standard_task_note/3)
        Body = [com(v(open, []), nil, f(gripper, []), nil)]
    ).
standard_task_body(com(_, _, _, Plan0), com(v(Verb, Advs), nil, f(N1, A1), _),
                   W, Body) :-
    Plan = Plan0,
    atom(Verb),
    atom(N1),
    N1 \== gripper,
    held_feature_part_(W, Verb, f(N1, A1), f(N, A0)),
    self_of_(N, A0, A),
    (   place_verb_(Verb),
        Plan0 == nil,
        exclude(manner_or_again_, Advs, [back])
    ->  % put X back, no goal said (not even one read from X's place):
        % where X was before is not kept, said, not guessed
        throw(error(tskmstr(no_place_back(N)), _))
    ;   pick_verb_(Verb),
        pick_form_(Verb, Advs, Plan)
    ->  pick_check_(W, f(N, A)),
        source_check_(W, f(N, A), Plan),
        pick_body_(W, f(N, A), Body)
    ;   place_verb_(Verb),
        Plan = tskpln(_, _, [gl(rel(between, _), _, _)|_])
    ->  % between X and Y is a point in the air (doc/templates.md)
        throw(error(tskmstr(place_between(N)), _))
    ;   place_verb_(Verb),
        Plan = tskpln(Srcs, nil, [gl(G0, Y0, YA0)]),
        ( memberchk(G0, [onto, into, to]) ; G0 = rel(_, _) ),
        ( Srcs == nil ; Srcs == [] ),
        atom(Y0)
    ->  not_on_itself_(W, f(N, A), f(Y0, YA0)),
        place_goal_(W, G0, Y0, YA0, Goal),
        holding_or_pick_(W, f(N, A), Pick),
        place_body_(f(N, A), Goal, Place),
        append(Pick, Place, Body)
    ;   place_verb_(Verb),
        Plan == nil,
        exclude(manner_or_again_, Advs, [down])
    ->  must_hold_(W, f(N, A)),
        down_goal_(W, f(N, A), Goal),
        place_body_(f(N, A), Goal, Body)
    ;   ( Verb == release ; Verb == drop ),
        Plan == nil
    ->  must_hold_(W, f(N, A)),
        (   held_(W, P)
        ->  must_rest_(W, P)
        ;   true
        ),
        release_body_(f(N, A), Body)
    ).

% A part put on (in, next to) itself, or on one of its own features
% (`put bolt1 on bolt1`, `put bolt1 on the head of bolt1`), is refused
% naming it before anything is planned (issue 13).
% Only frames that name their part outright: a marker (ord(1), other,
% any: `next to the first one`) leaves the choice to the resolver.
not_on_itself_(W, F, G) :-
    (   plain_frame_(F),
        plain_frame_(G),
        frame_part_(W, F, P),
        atom(P),
        P \== none,
        P \== (table),
        frame_part_(W, G, P1),
        P1 == P
    ->  throw(error(tskmstr(place_on_itself(P)), _))
    ;   true
    ).

plain_frame_(f(_, A)) :-
    forall(member(X, A), X = loc(_, _, _)).

% close_on_part_(+W, +F, -Part): the part a `close the gripper on`
% frame names (itself, the part of its `of` locative, or a type with
% one instance: the command's resolution chose it first).
close_on_part_(W, f(X, XA), Part) :-
    (   memberchk(loc(of, P, _), XA)
    ->  Part = P
    ;   world_part_type(W, X, _)
    ->  Part = X
    ;   findall(P, world_part_type(W, P, X), [P])
    ->  Part = P
    ;   throw(error(tskmstr(not_a_part(X)), _))
    ),
    (   Part == (table)
    ->  throw(error(tskmstr(not_a_part(table)), _))
    ;   fixed_(W, Part)
    ->  throw(error(tskmstr(fixed_part(Part)), _))
    ;   true
    ).

% gripper_near_(+W, +Part): the gripper's frame is within 30 mm of
% Part's frame or of one of its features (where a grasp can be made);
% else refused with the distance.
gripper_near_(W, Part) :-
    world_location(W, node(gripper, gripper), HTG),
    ht_xyzrpy(HTG, xyzrpy(XG, YG, ZG, _, _, _)),
    (   catch(world_part_features(W, Part, Fs0), _, Fs0 = [])
    ->  true
    ;   Fs0 = []
    ),
    findall(D, ( member(F, [Part|Fs0]),
                 world_location(W, node(F, Part), HT),
                 ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
                 D is sqrt((X-XG)**2 + (Y-YG)**2 + (Z-ZG)**2) ), Ds),
    min_list(Ds, Min),
    (   Min =< 30
    ->  true
    ;   throw(error(tskmstr(gripper_not_at(Part, Min)), _))
    ).

%!  standard_task_note(+Template, +World, -Note) is semidet.
%
%   Note (a string) is what to say before the body of Template runs:
%   a release, drop or let go without an object when World's gripper
%   holds nothing ("the gripper holds nothing: opening it anyway").
%   Fails when there is nothing to say.

standard_task_note(com(v(Verb, []), nil, nil, nil), W, Note) :-
    memberchk(Verb, [release, drop]),
    \+ held_(W, _),
    Note = "the gripper holds nothing: opening it anyway".

% What cannot be picked up is refused before anything is planned: the
% table, a part fixed to the table (the plate), a part the gripper
% holds already, anything while the gripper holds another part.
pick_check_(W, f(N, A)) :-
    frame_part_(W, f(N, A), P),
    (   P == (table)
    ->  throw(error(tskmstr(not_a_part(table)), _))
    ;   fixed_(W, P)
    ->  throw(error(tskmstr(fixed_part(P)), _))
    ;   held_(W, H)
    ->  (   holds_(W, f(N, A))
        ->  throw(error(tskmstr(already_held(H)), _))
        ;   throw(error(tskmstr(grasp_while_holding(H)), _))
        )
    ;   true
    ).

holding_or_pick_(W, F, Pick) :-
    (   holds_(W, F)
    ->  Pick = []
    ;   pick_check_(W, F),
        pick_body_(W, F, Pick)
    ).

must_hold_(W, F) :-
    (   holds_(W, F)
    ->  true
    ;   F = f(N, _),
        throw(error(tskmstr(not_held(N)), _))
    ).

frame_part_(W, f(N, A), P) :-
    (   memberchk(loc(of, P0, _), A)
    ->  P = P0
    ;   N == (table)
    ->  P = (table)
    ;   world_part_type(W, N, _)
    ->  P = N
    ;   P = none
    ).

% Clamped: fixed both ways to its world feature (the cell file's
% `fixed`).
fixed_(W, P) :-
    atom(P),
    world_arc(W, arc(node(w(P), world), F1, t(at, _), F2, node(P, P))),
    F1 == fixed,
    F2 == fixed,
    !.

% The goal of a placement: onto or into a part named alone that has
% numbered slots (the pallet: `put the nut on the pallet`), or into one
% that has numbered holes (`put both bolts in the plate`), is the first
% of them that nothing stands on or in, as planned so far; else the
% goal as said (a part alone: its approach feature, frames.pl).
place_goal_(W, G, Y, YA, Goal) :-
    (   G = rel(_, _)
    ->  Goal = gl(G, Y, YA)
    ;   YA == [],
        memberchk(G, [onto, into]),
        world_part_type(W, Y, _),
        world_part_features(W, Y, Fs),
        (   numbered_(slot, Fs, Ns)
        ->  true
        ;   G == into,
            numbered_(hole, Fs, Ns)
        )
    ->  (   member(F, Ns),
            \+ occupied_(W, node(F, Y))
        ->  Goal = gl(G, F, [loc(of, Y, [])])
        ;   throw(error(tskmstr(no_free_place(Y)), _))
        )
    ;   G == into,
        YA == [],
        world_part_type(W, Y, _),
        world_part_features(W, Y, Fs),
        \+ ( member(F, Fs),
              member(Stem, [hole, slot, bore]),
              sub_atom(F, 0, _, _, Stem) )
    ->  throw(error(tskmstr(nothing_to_put_into(Y)), _))
    ;   Goal = gl(G, Y, YA)
    ).

numbered_(Stem, Fs, Ns) :-
    findall(I-F, ( member(F, Fs),
                   atom_concat(Stem, D, F),
                   atom_number(D, I),
                   integer(I) ), Ps0),
    Ps0 \== [],
    keysort(Ps0, Ps),
    pairs_values(Ps, Ns).

occupied_(W, Node) :-
    world_arc(W, arc(N1, _, t(L, _), _, N2)),
    memberchk(L, [on, in, at]),
    (   N1 == Node, N2 = node(Q, Q)
    ;   N2 == Node, N1 = node(Q, Q)
    ),
    world_part_type(W, Q, _),
    !.

% put X down: onto what is straight below X (a feature of another part
% within 20 mm of X's x and y, the highest), else onto the table.
% must_rest_(+W, +P): the held part P rests on something (its bottom
% within 2 mm of the surface straight below it, held_part_support/4):
% letting go of it in the air would drop it, refused naming the gap and
% the surface (put it down).
must_rest_(W, P) :-
    held_part_support(W, P, Gap, SW),
    (   Gap =< 2
    ->  true
    ;   throw(error(tskmstr(would_drop(P, Gap, SW)), _))
    ).

%!  held_part_support(+World, +Part, -Gap, -Surface) is det.
%
%   The surface straight below Part (its frame's origin taken as its
%   bottom): the highest feature of another part not held, within 20 mm
%   of Part across and at most 1 mm above Part's bottom, else the table.
%   Gap is the height in mm of Part's bottom above it, Surface its words
%   (`the slot1 of the pallet`, `the table`).  What a release checks and
%   an open lets a part fall onto.

held_part_support(W, P, Gap, SW) :-
    world_location(W, node(P, P), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
    world_table_z(W, TZ),
    findall(Zf-Words,
            ( world_part_type(W, Q, _),
              Q \== P,
              \+ held_(W, Q),
              catch(world_part_features(W, Q, Fs), _, fail),
              member(Fe, Fs),
              world_location(W, node(Fe, Q), HTf),
              ht_xyzrpy(HTf, xyzrpy(Xf, Yf, Zf, _, _, _)),
              Zf =< Z + 1,
              (Xf-X)**2 + (Yf-Y)**2 < 400,
              format(string(Words), "the ~w of the ~w", [Fe, Q]) ),
            Cands),
    (   Cands \== [],
        max_member(ZS-SW, Cands),
        ZS > TZ
    ->  true
    ;   ZS = TZ,
        SW = "the table"
    ),
    Gap is Z - ZS.

down_goal_(W, F, Goal) :-
    frame_part_(W, F, P),
    P == none,
    !,
    % a part type not resolved yet (put a bolt down, asked before the
    % frames are: is it a standard task?): the body is made again
    % from the resolved template
    Goal = gl(onto, (table), []).
down_goal_(W, F, Goal) :-
    frame_part_(W, F, P),
    world_location(W, node(P, P), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
    findall(Zf-gl(onto, Fe, [loc(of, Q, [])]),
            ( world_part_type(W, Q, _),
              Q \== P,
              \+ held_(W, Q),
              catch(world_part_features(W, Q, Fs), _, fail),
              member(Fe, Fs),
              world_location(W, node(Fe, Q), HTf),
              ht_xyzrpy(HTf, xyzrpy(Xf, Yf, Zf, _, _, _)),
              Zf < Z,
              (Xf-X)**2 + (Yf-Y)**2 < 400 ),
            Cands),
    (   Cands == []
    ->  Goal = gl(onto, (table), [])
    ;   max_member(_-Goal, Cands)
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
    (   source_verb_(Verb)
    ->  Plan = tskpln([_|_], _, _)
    ;   true
    ),
    (   Plan == nil
    ->  true
    ;   Plan = tskpln(Srcs, Paths, Goals),
        Srcs = [_|_],
        ( Paths == nil ; Paths == [] ),
        ( Goals == nil ; Goals == [] )
    ).

% lift and remove are pick verbs only with a source (lift the t_section
% off the table, remove bolt1 from the pallet): lift with a measure is a
% move, and lift or remove alone is left to teach.
source_verb_(lift).
source_verb_(remove).

% source_check_(+World, +Frame, +Plan): the part X a source phrase
% says X is on (take X from Y, X off Y) must be where X rests: on Y or a
% feature of it (bolt1 from the pallet, from slot1 of the pallet), or on
% the table; else refused before anything is planned, naming both.
source_check_(W, F, Plan) :-
    (   Plan = tskpln(Srcs, _, _),
        is_list(Srcs)
    ->  maplist(source_holds_(W, F), Srcs)
    ;   true
    ).

source_holds_(W, f(N, A), src(_, Y, YA)) :-
    frame_part_(W, f(N, A), P),
    (   atom(P), P \== none, P \== (table), atom(Y),
        support_(W, P, F2, Q)
    ->  (   rests_on_(W, Y, YA, F2, Q)
        ->  true
        ;   support_words_(F2, Q, Where),
            throw(error(tskmstr(not_on_source(P, Y, Where)), _))
        )
    ;   true
    ).

rests_on_(W, Y, YA, F2, Q) :-
    (   Y == (table)
    ->  Q == world
    ;   Y == Q
    ->  true
    ;   Y == F2,                        % slot1 (of the pallet)
        frame_part_(W, f(Y, YA), Q0),
        ( Q0 == none ; Q0 == Q )
    ).

% support_(+W, +P, -F, -Q): P rests at F of Q (at, on or in), Q world
% for a part on the table.
support_(W, P, F, Q) :-
    world_arc(W, arc(N1, _, t(Label, _), _, N2)),
    memberchk(Label, [at, on, in]),
    (   N1 = node(F, Q), N2 = node(P, P)
    ;   N2 = node(F, Q), N1 = node(P, P)
    ),
    Q \== P,
    Q \== gripper,
    !.
support_(W, P, w(P), world) :-
    world_arc(W, arc(node(w(P), world), _, _, _, node(P, P))),
    !.

support_words_(_, world, "on the table") :- !.
support_words_(F, Q, Words) :-
    (   F == Q
    ->  format(string(Words), "on the ~w", [Q])
    ;   format(string(Words), "on ~w of the ~w", [F, Q])
    ).

manner_or_again_(again).
manner_or_again_(straight).

pick_body_(W, F, [ com(v(open, []), nil, f(gripper, []), nil),
                   com(v(move, []), nil, f(gripper, []),
                       tskpln(nil, nil, [Grasp])),
                   com(v(close, []), nil, f(gripper, []), nil),
                   com(v(affix, []), nil, f(gripper, []),
                       tskpln(nil, nil, [Held])),
                   Up
                 ]) :-
    F = f(N, A),
    grasp_goal_(W, N, A, Grasp),
    held_goal_(W, N, A, Held),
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
    ;   N == grasp_point            % by its grasp point: the frame a
    ->  Goal = gl(to, N, A)         % grasp is made at, as above
    ;   Goal = gl(onto, N, A)
    ).

% A feature of the held part named as what to place or release (put it
% down after pick up the t_section by its grasp point, it the grasp
% point): the held part.
held_feature_part_(W, Verb, f(N, A), F) :-
    (   \+ pick_verb_(Verb),
        A = [loc(of, P, _)|_],
        N \== P,
        held_(W, P)
    ->  F = f(P, [])
    ;   F = f(N, A)
    ).

% What the gripper is affixed to after a grasp: the part, also when a
% feature of it was named (pick up the disk by its grasp point: the
% disk, so that `put it down` sets the disk, not its grasp point, on
% the table).
held_goal_(W, N, A, Held) :-
    frame_part_(W, f(N, A), P),
    (   atom(P), P \== none, P \== (table), P \== N,
        world_part_type(W, P, _)
    ->  Held = gl(to, P, [])
    ;   Held = gl(to, N, A)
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
                    tskpln([src(from, N, A)], nil, nil)),
                Up
              ]) :-
    up_(Up).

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

% (the gripper's arcs through the world's index, in the order of
% world_arc/2: each arc held_/2 takes has a gripper end)
held_(W, Part) :-
    world_part_arcs(W, gripper, Arcs),
    member(arc(N1, F1, _, F2, N2), Arcs),
    (   N1 = node(_, gripper), N2 = node(_, Part), F1-F2 == fixed-unfixed
    ;   N2 = node(_, gripper), N1 = node(_, Part), F1-F2 == unfixed-fixed
    ),
    Part \== gripper,
    Part \== robot,
    world_part_type(W, Part, _),
    !.

:- multifile prolog:message//1.

prolog:message(error(tskmstr(not_a_part(table)), _)) -->
    [ 'the table is not a part: it cannot be picked up' ].
prolog:message(error(tskmstr(fixed_part(P)), _)) -->
    [ 'the ~w is fixed to the table: it cannot be picked up'-[P] ].
prolog:message(error(tskmstr(already_held(P)), _)) -->
    [ 'the gripper already holds the ~w'-[P] ].
prolog:message(error(tskmstr(not_held(anything)), _)) -->
    !,
    [ 'the gripper holds nothing' ].
prolog:message(error(tskmstr(not_held(N)), _)) -->
    [ 'the gripper does not hold the ~w'-[N] ].
prolog:message(error(tskmstr(nothing_to_put_into(Y)), _)) -->
    [ 'the ~w has no hole, slot or bore to put anything into'-[Y] ].
prolog:message(error(tskmstr(would_drop(P, Gap, SW)), _)) -->
    [ 'the ~w is ~1f mm above ~s: letting go would drop it; put it down \c
       first (put the ~w down) or say where it goes'-[P, Gap, SW, P] ].
prolog:message(error(tskmstr(no_place_back(N)), _)) -->
    [ 'where the ~w was before is not known to me: say where to put \c
       it (put the ~w into slot1 of the pallet)'-[N, N] ].
prolog:message(error(tskmstr(not_a_part(X)), _)) -->
    [ 'the ~w is not a part: the gripper cannot close on it'-[X] ].
prolog:message(error(tskmstr(gripper_not_at(P, D)), _)) -->
    [ 'the gripper is ~1f mm from the ~w: move it to the ~w first (or \c
       say pick up the ~w)'-[D, P, P, P] ].
prolog:message(error(tskmstr(places_short(F, N, Y, Places)), _)) -->
    { length(Places, K),
      F = f(Noun, _),
      atomic_list_concat(Places, ', ', PW)
    },
    { atom_concat(Noun, s, Nouns),
      (   K =:= 1
      ->  Pl = place
      ;   Pl = places
      )
    },
    (   { K =:= 0 }
    ->  [ 'no free place of the ~w fits all ~w ~w (a hole fits a part \c
           with a shaft): nothing was moved'-[Y, N, Nouns] ]
    ;   [ 'only ~w of the ~w ~w fit: the ~w has ~w free ~w that fit \c
           (~w); nothing was moved'-[K, N, Nouns, Y, K, Pl, PW] ]
    ).
prolog:message(error(tskmstr(already_on(Ps, Y)), _)) -->
    { atomic_list_concat(Ps, ' and the ', PW),
      (   Ps = [_]
      ->  Be = is
      ;   Be = are
      )
    },
    [ 'the ~w ~w already on the ~w: nothing to move'-[PW, Be, Y] ].
prolog:message(error(tskmstr(place_on_itself(P)), _)) -->
    [ 'a part cannot be put on, in or next to itself: the ~w is both the \c
       part put and its goal; name another place (nothing was done)'-[P] ].
prolog:message(error(tskmstr(place_between(N)), _)) -->
    [ 'between two frames is a point above them for the gripper to move \c
       to: the ~w is put onto or into a frame, or down (nothing was \c
       done)'-[N] ].
prolog:message(error(tskmstr(not_on_source(P, Y, Where)), _)) -->
    [ 'the ~w is not on the ~w: it is ~s (nothing was done)'-[P, Y, Where] ].
prolog:message(error(tskmstr(no_free_place(Y)), _)) -->
    [ 'every place on the ~w is taken'-[Y] ].

/*  Frame resolution (thesis 5.5): turning the nouns of a command
    template into feature/part pairs of the world model.

    A noun is a part or a feature.  The four tests of 5.5 compare the
    noun and its locative modifiers with the world model:

      1. a part, unmodified:            the box
         -> f(box, [loc(of, box, [])])
      2. a part with locatives:         the box on the top of the pallet
         -> f(box, [loc(of, box, [loc(on, top, [loc(of, pallet, [])])])])
      3. a feature with one locative:   the top of the box
         -> f(top, [loc(of, box, [])])
      4. a feature with successive locatives:
                                        the bottom of the box on the top
                                        of the pallet
         -> f(bottom, [loc(of, box, [loc(on, top, [loc(of, pallet, [])])])])

    A feature without a locative that names one part's feature only is
    that part's.  Otherwise: a reading the user confirmed earlier is
    offered again (`Assuming you mean the head of the bolt?`); then the
    dialogue stack of recently discussed frames is searched; then the
    user is asked about each candidate in turn (`Meaning Unclear: Do you
    mean the head of the bolt?`).  A noun the world model does not know
    at all makes the vision station be consulted once (5.6.1), and the
    tests are run again on what it reported.
*/
:- module(frames,
          [ frames_empty/1,            % -Frames
            frames_stack/2,            % +Frames, -Stack
            resolve_frame/6,           % +Cell, +F0, -F, +Frames0, -Frames,
                                       % +World0-World
            resolve_template/6,        % +Cell, +T0, -T, +Frames0, -Frames,
                                       % +World0-World
            frame_part/2,              % +F, -Part
            frame_node/2,              % +F, -node(Feature, Part)
            frame_words/2,             % +F, -Words
            unit_noun/2                % ?Noun, ?Unit
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../repl/dialogue').

/** <module> Frame resolution with a dialogue stack and questions

Cell is `frame_cell(Dialogue, Query, Vision)`:

  - `Dialogue`, the session's dialogue, for the questions;
  - `Query`, a closure over the world model, called as
      - `call(Query, World, part(P))` semidet: P is a part of the world;
      - `call(Query, World, feature(F, P))` nondet: P has a feature F
        (parts in a stable order);
      - `call(Query, World, related(Part, Prep, node(F, P)))` semidet:
        Part rests Prep (on/in/at) node(F, P) in the world model, i.e.
        an arc joins a feature of Part and that node;
  - `Vision`, a closure `call(Vision, World0, World)` that consults the
    vision station and adds what it reports (or raises).

Frames is `frames(Stack, Readings)`: Stack the resolved frames most
recently discussed first (at most 10), Readings a list `Noun-Part` of
the readings the user confirmed.

Frames that are not resolved: nouns of units (inches, degrees, units,
...), `robot`, numbers, vectors.
*/

stack_depth_(10).

%!  frames_empty(-Frames) is det.

frames_empty(frames([], [])).

%!  frames_stack(+Frames, -Stack) is det.

frames_stack(frames(Stack, _), Stack).

%!  frame_part(+F, -Part) is det.
%!  frame_node(+F, -Node) is det.
%
%   The part (node) of a resolved frame.

frame_part(f(_, [loc(of, P, _)|_]), P).

frame_node(f(F, [loc(of, P, _)|_]), node(F, P)).

%!  frame_words(+F, -Words) is det.
%
%   "the head of the bolt1", "the box" (a part's own frame).

frame_words(f(P, [loc(of, P, _)|_]), Words) :-
    !,
    format(string(Words), "the ~w", [P]).
frame_words(f(F, [loc(of, world, _)|_]), Words) :-
    !,
    format(string(Words), "the ~w", [F]).
frame_words(f(F, [loc(of, P, _)|_]), Words) :-
    !,
    format(string(Words), "the ~w of the ~w", [F, P]).
frame_words(f(N, Adjs), Words) :-
    locatives_(Adjs, Locs),
    phrase(noun_words_(N, Locs), Codes),
    string_codes(Words, Codes).

noun_words_(N, Locs) -->
    format_("the ~w", [N]),
    locs_words_(Locs).

locs_words_([]) --> [].
locs_words_([loc(P, X, XLocs)|Ls]) -->
    format_(" ~w ", [P]),
    noun_words_(X, XLocs),
    locs_words_(Ls).

format_(Fmt, Args, Codes0, Codes) :-
    format(codes(Codes0, Codes), Fmt, Args).

%!  unit_noun(?Noun, ?Unit) is nondet.
%
%   Nouns that name a unit rather than a frame, with the unit:
%   inch, cm, mm, degree, radian, unit.

unit_noun(inches, inch).
unit_noun(inch, inch).
unit_noun(in, inch).
unit_noun(centimetres, cm).
unit_noun(centimeters, cm).
unit_noun(centimetre, cm).
unit_noun(centimeter, cm).
unit_noun(cm, cm).
unit_noun(millimetres, mm).
unit_noun(millimeters, mm).
unit_noun(millimetre, mm).
unit_noun(millimeter, mm).
unit_noun(mm, mm).
unit_noun(degrees, degree).
unit_noun(degree, degree).
unit_noun(radians, radian).
unit_noun(radian, radian).
unit_noun(units, unit).
unit_noun(unit, unit).

not_a_frame_(N) :-
    (   unit_noun(N, _)
    ->  true
    ;   memberchk(N, [robot, position])
    ).

%!  resolve_template(+Cell, +T0, -T, +Frames0, -Frames, +W0-W) is det.
%
%   Resolve every frame of the command template T0: the indirect and
%   direct objects and the objects of the task plan's sources, paths
%   and goals.  The direct object of `assign` is a label being defined
%   and is resolved only when it already exists.
%
%   @error tskmstr(no_frame(Words)) when a noun is in neither the world
%   model nor what the vision station reports.
%   @error tskmstr(frame_unclear(Words)) when the user declined every
%   reading of an ambiguous feature.

resolve_template(Cell, com(V, IO0, DO0, Plan0), com(V, IO, DO, Plan),
                 Fr0, Fr, W0-W) :-
    resolve_slot_(Cell, IO0, IO, Fr0, Fr1, W0-W1),
    (   V = v(assign, _)
    ->  resolve_label_(Cell, DO0, DO, Fr1, Fr2, W1-W2)
    ;   resolve_slot_(Cell, DO0, DO, Fr1, Fr2, W1-W2)
    ),
    resolve_plan_(Cell, Plan0, Plan, Fr2, Fr, W2-W).

resolve_slot_(Cell, F0, F, Fr0, Fr, W0-W) :-
    (   nonvar(F0),
        F0 = f(N, _),
        atom(N),
        \+ not_a_frame_(N)
    ->  resolve_frame(Cell, F0, F, Fr0, Fr, W0-W)
    ;   F = F0,
        Fr = Fr0,
        W = W0
    ).

resolve_label_(Cell, F0, F, Fr0, Fr, W0-W) :-
    Cell = frame_cell(_, Query, _),
    (   F0 = f(N, []),
        atom(N),
        \+ call(Query, W0, feature(N, _)),
        \+ call(Query, W0, part(N))
    ->  F = F0, Fr = Fr0, W = W0
    ;   resolve_slot_(Cell, F0, F, Fr0, Fr, W0-W)
    ).

resolve_plan_(Cell, Plan0, Plan, Fr0, Fr, W0-W) :-
    (   nonvar(Plan0),
        Plan0 = tskpln(S0, P0, G0)
    ->  Plan = tskpln(S, P, G),
        resolve_items_(Cell, S0, S, Fr0, Fr1, W0-W1),
        resolve_items_(Cell, P0, P, Fr1, Fr2, W1-W2),
        resolve_items_(Cell, G0, G, Fr2, Fr, W2-W)
    ;   Plan = Plan0,
        Fr = Fr0,
        W = W0
    ).

resolve_items_(Cell, Items0, Items, Fr0, Fr, W0-W) :-
    (   is_list(Items0)
    ->  foldl(resolve_item_(Cell), Items0, Items, Fr0-W0, Fr-W)
    ;   Items = Items0,
        Fr = Fr0,
        W = W0
    ).

% A plan item Prep(Noun, Adjs) of figure 5.17 (src/pth/gl, or
% plan/3 of 5.4.3) names a frame; anything else (a vector) is kept.
resolve_item_(Cell, I0, I, Fr0-W0, Fr-W) :-
    (   compound(I0),
        compound_name_arguments(I0, Name, [Prep, N, Adjs]),
        atom(N)
    ->  resolve_slot_(Cell, f(N, Adjs), f(N1, Adjs1), Fr0, Fr, W0-W),
        compound_name_arguments(I, Name, [Prep, N1, Adjs1])
    ;   I = I0,
        Fr = Fr0,
        W = W0
    ).

%!  resolve_frame(+Cell, +F0, -F, +Frames0, -Frames, +W0-W) is det.
%
%   Resolve one frame f(Noun, Adjectives) to a feature/part pair and
%   push it on the dialogue stack.  See resolve_template/6 for errors.

resolve_frame(Cell, F0, F, Fr0, Fr, W0-W) :-
    must_be(compound, F0),
    (   F0 = f(N, Adjs),
        atom(N),
        is_list(Adjs)
    ->  true
    ;   type_error(frame, F0)
    ),
    locatives_(Adjs, Locs),
    (   known_(Cell, W0, f(N, Locs))
    ->  W1 = W0
    ;   consult_vision_(Cell, W0, W1)
    ),
    (   tests_(Cell, W1, N, Locs, F1, Fr0, Fr1)
    ->  F = F1
    ;   frame_words(f(N, Locs), Words),
        (   known_(Cell, W1, f(N, Locs))
        ->  throw(error(tskmstr(frame_disagrees(Words)), _))
        ;   throw(error(tskmstr(no_frame(Words)), _))
        )
    ),
    push_(F, Fr1, Fr),
    W = W1.

% Every noun of the frame names a part or a feature of the world.
known_(Cell, W, f(N, Locs)) :-
    Cell = frame_cell(_, Query, _),
    (   call(Query, W, part(N))
    ->  true
    ;   call(Query, W, feature(N, _))
    ->  true
    ),
    forall(member(loc(_, X, XLocs), Locs),
           known_(Cell, W, f(X, XLocs))).

consult_vision_(frame_cell(D, _, Vision), W0, W) :-
    dialogue_note(D, "consulting Vision System ...", []),
    call(Vision, W0, W).

locatives_(Adjs, Locs) :-
    include([A]>>(nonvar(A), A = loc(_, _, _)), Adjs, Locs0),
    maplist(loc_locatives_, Locs0, Locs).

loc_locatives_(loc(P, X, Adjs), loc(P, X, Locs)) :-
    locatives_(Adjs, Locs).

% tests_(+Cell, +World, +Noun, +Locs, -F, +Frames0, -Frames)
tests_(Cell, W, N, Locs, F, Fr0, Fr) :-
    Cell = frame_cell(_, Query, _),
    (   call(Query, W, part(N))
    ->  part_tests_(Cell, W, N, Locs, F, Fr0, Fr)
    ;   feature_tests_(Cell, W, N, Locs, F, Fr0, Fr)
    ).

% Tests 1 and 2: a part, alone or where the locatives say it is.
part_tests_(_, _, N, [], f(N, [loc(of, N, [])]), Fr, Fr).
part_tests_(Cell, W, N, [loc(of, N, Locs)], F, Fr0, Fr) :-
    % already resolved: f(box, [loc(of, box, Description)])
    part_tests_(Cell, W, N, Locs, F, Fr0, Fr).
part_tests_(Cell, W, N, [loc(Prep, X, XLocs)], F, Fr0, Fr) :-
    Prep \== of,
    Cell = frame_cell(_, Query, _),
    tests_(Cell, W, X, XLocs, FX, Fr0, Fr),
    frame_node(FX, Node),
    call(Query, W, related(N, Prep, Node)),
    FX = f(XF, XA),
    F = f(N, [loc(of, N, [loc(Prep, XF, XA)])]).

% Tests 3 and 4: a feature of the part its first locative names (that
% part itself described by the locatives that follow).
feature_tests_(Cell, W, N, [loc(Prep, P, PLocs)], F, Fr0, Fr) :-
    memberchk(Prep, [of, on, in, at]),
    Cell = frame_cell(_, Query, _),
    call(Query, W, part(P)),
    call(Query, W, feature(N, P)),
    !,
    part_tests_(Cell, W, P, PLocs, f(P, [loc(of, P, PDesc)]), Fr0, Fr),
    F = f(N, [loc(of, P, PDesc)]).
feature_tests_(Cell, W, N, [], f(N, [loc(of, P, [])]), Fr0, Fr) :-
    Cell = frame_cell(D, Query, _),
    findall(P0, call(Query, W, feature(N, P0)), Ps0),
    list_to_set(Ps0, Ps),
    Ps \== [],
    (   Ps = [P]
    ->  Fr = Fr0
    ;   Fr0 = frames(_, Readings),
        memberchk(N-PR, Readings),
        memberchk(PR, Ps)
    ->  frame_words(f(N, [loc(of, PR, [])]), Words),
        format(string(Q), "Assuming you mean ~s?(y/n)", [Words]),
        dialogue_ask_yn(D, Q, Answer),
        (   Answer == yes
        ->  P = PR,
            Fr = Fr0
        ;   exclude(==(PR), Ps, Ps1),
            choose_part_(D, N, Ps1, P, Fr0, Fr)
        )
    ;   choose_part_(D, N, Ps, P, Fr0, Fr)
    ).

% Dialogue stack first, then a question for each candidate in turn.
choose_part_(D, N, Ps, P, Fr0, Fr) :-
    (   stack_part_(Fr0, N, Ps, P0)
    ->  P = P0,
        Fr = Fr0
    ;   ask_candidates_(D, N, Ps, P0)
    ->  P = P0,
        confirm_(N, P, Fr0, Fr)
    ;   frame_words(f(N, []), Words),
        throw(error(tskmstr(frame_unclear(Words)), _))
    ).

% The most recently discussed frame on a candidate part.
stack_part_(frames(Stack, _), _N, Ps, P) :-
    member(F, Stack),
    frame_part(F, P),
    memberchk(P, Ps),
    !.

ask_candidates_(D, N, Ps, P) :-
    member(P, Ps),
    frame_words(f(N, [loc(of, P, [])]), Words),
    format(string(Q), "Meaning Unclear: Do you mean ~s?(y/n)", [Words]),
    dialogue_ask_yn(D, Q, yes),
    !.

confirm_(N, P, frames(S, R0), frames(S, [N-P|R])) :-
    exclude([N1-_]>>(N1 == N), R0, R).

push_(F, frames(S0, R), frames(S, R)) :-
    exclude(==(F), S0, S1),
    stack_depth_(Max),
    length(S1, L),
    (   L >= Max
    ->  Keep is Max - 1,
        length(S2, Keep),
        append(S2, _, S1)
    ;   S2 = S1
    ),
    S = [F|S2].

:- multifile prolog:message//1.

prolog:message(error(tskmstr(no_frame(Words)), _)) -->
    [ 'Cannot find ~s in the world model or in view of the camera'-[Words] ].
prolog:message(error(tskmstr(frame_disagrees(Words)), _)) -->
    [ 'The world model does not agree with ~s'-[Words] ].
prolog:message(error(tskmstr(frame_unclear(Words)), _)) -->
    [ 'Meaning unclear: no reading of ~s was accepted'-[Words] ].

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
            frames_begin/2,            % +Frames0, -Frames
            frames_seen/2,             % +Frames, -Sightings
            frames_add_seen/3,         % +Frames0, +Sighting, -Frames
            frames_clear_seen/2,       % +Frames0, -Frames
            frames_resolutions/2,      % +Frames, -Count
            frames_resolved/2,         % +Frames, -Pairs
            frames_mention/3,          % +Frames0, +Part, -Frames
            resolve_frame/6,           % +Resolver, +F0, -F, +Frames0, -Frames,
                                       % +World0-World
            resolve_template/6,        % +Resolver, +T0, -T, +Frames0, -Frames,
                                       % +World0-World
            frame_part/2,              % +F, -Part
            frame_node/2,              % +F, -node(Feature, Part)
            frame_words/2,             % +F, -Words
            template_words/2,          % +Template, -Words
            unit_noun/2,               % ?Noun, ?Unit
            approach_frame/5,          % +Query, +World, +Conj, +F0, -F
            distribute_template/4,     % +Resolver, +T0, -Ts, +World
            frames_occurrences/3       % +Frames, +Ts0, -Ts
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(port).

/** <module> Frame resolution with a dialogue stack and questions

The first argument is a resolver, `resolver(Port, Query, Vision, Mode)`
(the older `frame_cell(Port, Query, Vision)` is the same with Mode
`instances`):

  - `Port`, the event port (port.pl), for the questions and notes;
  - `Query`, a closure over the world model, called as
      - `call(Query, World, part(P))` semidet: P is a part of the world;
      - `call(Query, World, feature(F, P))` nondet: P has a feature F
        (parts in a stable order);
      - `call(Query, World, related(Part, Prep, node(F, P)))` semidet:
        Part rests Prep (on/in/at) node(F, P) in the world model, i.e.
        an arc joins a feature of Part and that node;
      - `call(Query, World, type(T))` semidet: T is a part type of the
        object library;
      - `call(Query, World, type_feature(F, T))` nondet: parts of type T
        have a feature F;
      - `call(Query, World, instance(P, T))` nondet: P is a part of type
        T (operator English: `the bolt`, `a bolt`, `the second bolt`);
      - `call(Query, World, held(P))` semidet: the gripper holds P;
      - `call(Query, World, approach(P, F))` semidet: a goal `onto`
        or `into` the part P named alone means P's feature F;
      - `call(Query, World, on_table(P))` semidet: P stands on the table
        (`the nut on the table`);
      - `call(Query, World, distance(P, X, D))` semidet: D is the
        distance between the frames of the parts P and X (`the bolt
        next to the nut`);
      - `call(Query, World, location(Node, xyz(X, Y, Z)))` semidet:
        where the frame Node (node(F, P)) is in the world's axes (`the
        slot nearest to the nut`, `the left bolt`);
  - `Vision`, a closure `call(Vision, World0, World)` that consults the
    vision station and adds what it reports (or raises);
  - `Mode`: `instances` (run time: every frame names a part of the
    world model, or vision finds it) or `abstract` (teach time: a frame
    about a part type no instance of which is in the cell is resolved
    against the object library, as f(Feature, [loc(of, Type, [])]), and
    reported as `unverified(Words)`; vision is not consulted).

Frames is `frames(Stack, Readings, Seen, Memo)`:

  - Stack: the resolved frames most recently discussed first (at most
    10);
  - Readings: a list `Noun-Part` of the readings the user confirmed;
  - Seen: the sightings of vision consulted while planning, newest
    first, `seen(Camera, Report, Part)`, kept whatever the plan's
    outcome (frames_seen/2);
  - Memo: `Count-Pairs`, the frames resolved during the command in
    progress (`F0-F`, so each is resolved once per command and the
    user asked once) and how many resolutions ran (frames_begin/2
    clears it at the start of a command).

Frames that are not resolved: nouns of units (inches, degrees, units,
...), `robot`, numbers, vectors.
*/

stack_depth_(10).

%!  frames_empty(-Frames) is det.

frames_empty(frames([], [], [], 0-[])).

%!  frames_stack(+Frames, -Stack) is det.

frames_stack(frames(Stack, _, _, _), Stack).

%!  frames_begin(+Frames0, -Frames) is det.
%
%   A new command: its frames are resolved afresh.

frames_begin(frames(S, R, Seen, _), frames(S, R, Seen, 0-[])).

%!  frames_seen(+Frames, -Sightings) is det.
%!  frames_add_seen(+Frames0, +Sighting, -Frames) is det.
%!  frames_clear_seen(+Frames0, -Frames) is det.
%
%   The sightings of vision, `seen(Camera, Report, Part)`, oldest first.

frames_seen(frames(_, _, Seen, _), Sightings) :-
    reverse(Seen, Sightings).

frames_add_seen(frames(S, R, Seen, M), Sighting,
                frames(S, R, [Sighting|Seen], M)).

frames_clear_seen(frames(S, R, _, M), frames(S, R, [], M)).

%!  frames_occurrences(+Frames, +Ts0, -Ts) is det.
%
%   Each indefinite (`a free slot`, `a bolt`: the marker any) of the
%   K-th template of Ts0 gets the marker occ(Id), Id one more than the
%   highest of the command's memo plus K-1, so that each indefinite of
%   a command is resolved on its own (not taken from the memo of an
%   equal one earlier): `put bolt1 in a free slot and bolt2 in a free
%   slot` gives two slots.  The templates one template is made into
%   later (carrying: pick up a bolt, move it, put it down; a standard
%   task's steps) keep its occ(Id), so they mean the one part.  A
%   template that has one already is kept.  A pronoun for an
%   indefinite (the marker again, semantics.pl) is not one.

frames_occurrences(frames(_, _, _, _-Memo), Ts0, Ts) :-
    must_be(list, Ts0),
    (   maplist(untagged_, Ts0)         % (no indefinite: the memo's ids
    ->  Ts = Ts0                        % are not looked for)
    ;   findall(I, ( member(K-_, Memo), occ_id_(K, I) ), Is),
        max_list([0|Is], Max),
        foldl(occurrence_, Ts0, Ts, Max, _)
    ).

% A template occurrence_/4 keeps as it is whatever the count: ground,
% without the marker any.
untagged_(T) :-
    ground(T),
    \+ has_any_(T).

occ_id_(T, I) :-
    sub_term(S, T),
    compound(S),
    S = occ(I),
    integer(I).

occurrence_(T0, T, I0, I) :-
    (   ground(T0),
        \+ has_any_(T0)
    ->  T = T0,                         % (no marker any: nothing tagged)
        I = I0
    ;   occ_tag_(I0, T0, _, false, true),
        \+ occ_id_(T0, _)
    ->  I is I0 + 1,
        occ_tag_(I, T0, T, false, _)
    ;   T = T0,
        I = I0
    ).

% has_any_(+T): the atom any is a subterm of the ground T (a template
% without it has no list occ_tag_/5 tags).
has_any_(any) :-
    !.
has_any_(T) :-
    compound(T),
    arg(_, T, A),
    has_any_(A),
    !.

% occ_tag_(+I, +T0, -T, +Tagged0, -Tagged): every list of T0 with the
% marker any and without again gets occ(I) last.
occ_tag_(I, T0, T, G0, G) :-
    (   is_list(T0)
    ->  foldl(occ_tag_(I), T0, T1, G0, G1),
        (   memberchk(any, T1),
            \+ memberchk(again, T1)
        ->  append(T1, [occ(I)], T),
            G = true
        ;   T = T1,
            G = G1
        )
    ;   compound(T0)
    ->  compound_name_arguments(T0, Name, Args0),
        foldl(occ_tag_(I), Args0, Args, G0, G),
        compound_name_arguments(T, Name, Args)
    ;   T = T0,
        G = G0
    ).

%!  frames_resolutions(+Frames, -Count) is det.
%
%   How many frames were resolved (not taken from the memo) since the
%   command began (make bench).

frames_resolutions(frames(_, _, _, N-_), N).

%!  frames_resolved(+Frames, -Pairs) is det.
%
%   The frames resolved by the command last begun, `F0-F` (F0 as the
%   template said it, F resolved), oldest first: what `it` refers to
%   after `pick up a bolt` is the instance chosen, not the indefinite
%   again (session.pl).

frames_resolved(frames(_, _, _, _-Memo), Pairs) :-
    reverse(Memo, Pairs).

%!  frames_mention(+Frames0, +Part, -Frames) is det.
%
%   Part was named without being resolved (a question: `where is the
%   bolt2?`): its frame goes on the dialogue stack, so that `the other
%   bolt` next is bolt1.

frames_mention(Fr0, Part, Fr) :-
    must_be(atom, Part),
    push_(f(Part, [loc(of, Part, [])]), Fr0, Fr).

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

%!  template_words(+Template, -Words) is det.
%
%   A command template in words, for messages: "move the gripper to the
%   head of the bolt1", "open the gripper 50 units".

template_words(com(v(V, Advs), IO, DO, Plan), Words) :-
    !,
    include(atom, Advs, As),
    findall(W, ( member(X, [IO, DO]), slot_words_(X, W) ), SWs),
    plan_words_(Plan, PWs),
    (   IO \== nil, DO \== nil
    ->  SWs = [IOW|Rest],
        append([[V, IOW], As, Rest, PWs], All)
    ;   append([[V], SWs, As, PWs], All)
    ),
    atomic_list_concat(All, ' ', Words0),
    atom_string(Words0, Words).
template_words(T, Words) :-
    format(string(Words), "~p", [T]).

slot_words_(X, W) :-
    nonvar(X),
    X = f(N, Adjs),
    (   unit_noun(N, _),
        is_list(Adjs),
        member(adj2(Q), Adjs)
    ->  format(string(W), "~w ~w", [Q, N])
    ;   atom(N)
    ->  frame_words(f(N, Adjs), W)
    ;   format(string(W), "~p", [X])
    ).

plan_words_(tskpln(S, P, G), Ws) :-
    !,
    findall(W, ( member(L, [S, P, G]), is_list(L), member(I, L),
                 item_words_(I, W) ), Ws).
plan_words_(_, []).

item_words_(I, W) :-
    compound(I),
    (   compound_name_arguments(I, _, [Prep, N, Adjs]),
        atom(N)
    ->  (   memberchk(N, [xyzrpy, xyzrpyg, position]),
            member(V, Adjs), compound(V)
        ->  V =.. [_|Ns],
            atomic_list_concat(Ns, ',', NT),
            format(string(W), "~w ~w(~w)", [Prep, N, NT])
        ;   frame_words(f(N, Adjs), FW),
            prep_words_(Prep, PW),
            format(string(W), "~w ~s", [PW, FW])
        )
    ;   I = gl1(Prep, V)
    ->  V =.. [_|Ns],
        atomic_list_concat(Ns, ',', NT),
        format(string(W), "~w (~w)", [Prep, NT])
    ;   format(string(W), "~p", [I])
    ).

% A relative goal's preposition in words: `2 inches above`, `beside`.
prep_words_(rel(Dir, Dist), W) :-
    !,
    rel_dir_words_(Dir, DW),
    (   Dist = dist(N, U)
    ->  format(atom(W), "~w ~w ~w", [N, U, DW])
    ;   W = DW
    ).
prep_words_(P, P).

rel_dir_words_(left_of, 'to the left of') :- !.
rel_dir_words_(right_of, 'to the right of') :- !.
rel_dir_words_(in_front_of, 'in front of') :- !.
rel_dir_words_(D, D).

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

%!  distribute_template(+Resolver, +T0, -Ts, +World) is det.
%
%   Plurals and quantifiers (`the bolts`, `all the bolts`, `every bolt`,
%   `both bolts`: `all` or `both` in a frame's adjectives): Ts is T0 once
%   per instance of the part type, in the order of their names, narrowed
%   by the frame's locatives, the frame naming that instance.  Only the
%   first plural frame of T0 (its indirect object, direct object, then
%   plan items) is distributed.  A template without one, or whose type
%   has no instance: [T0].
%   A plural in the goal of one moved part ('put the nut next to
%   them', them = the bolts) is refused: one part cannot go to several
%   places.
%   A frame marked respectively(K, NGoals) ('put both bolts into slot4
%   and into slot5', semantics.pl) gives only the K-th instance.
%   @error tskmstr(not_two(Words, N)) for `both` when N instances fit.
%   @error tskmstr(not_respectively(Words, N, NGoals)) when N instances
%   fit and there are NGoals goals.
%   @error tskmstr(one_part_many_goals(Part, Type)) for a plural goal
%   of the one part Part.

distribute_template(Resolver0, T0, Ts, W) :-
    resolver_(Resolver0, Resolver),
    Resolver = resolver(_, Query, _, _),
    (   ordinal_goals_(Query, T0, W, Ts0)
    ->  Ts = Ts0
    ;   T0 = com(_, _, _, _),
        plural_in_(T0, N, Adjs0, Hole, THole),
        partition(marker_, Adjs0, Marks, Adjs1),
        plural_mark_(Marks),
        (   call(Query, W, type(N))
        ->  WI = W
        ;   generic_noun_(N)           % every part, all the objects:
        ->  generic_world_(Resolver, W, WI)  % what vision sees too
        ),
        instances_(Query, WI, N, All),
        All \== [],
        frames_empty(Fr),
        (   Adjs = Adjs1
        ;   place_prep_(Adjs1, Adjs)
        ),
        locatives_(Adjs, Locs),
        include(narrows_(Resolver, WI, Locs, Fr), All, Ps),
        Ps \== []
    ->  length(Ps, Count),
        (   memberchk(respectively(_, _), Marks)
        ->  true                    % the K-th part to the K-th instance
        ;   one_part_goal_check_(T0, N)
        ),
        (   memberchk(both, Marks),
            Count =\= 2
        ->  frame_words(f(N, Locs), Words),
            throw(error(tskmstr(not_two(Words, Count)), _))
        ;   true
        ),
        (   memberchk(respectively(K, NGoals), Marks)
        ->  (   Count =:= NGoals
            ->  nth1(K, Ps, P),
                Hole = f(P, Adjs),
                Ts = [THole]
            ;   frame_words(f(N, Locs), Words),
                (   T0 = com(_, IO0, DO0, _),
                    \+ frame_plural_(IO0, _, _, _, _),
                    \+ frame_plural_(DO0, _, _, _, _)
                ->  % the plural is the goal of NGoals parts
                    throw(error(tskmstr(not_respectively_parts(NGoals, N,
                                                               Count)), _))
                ;   throw(error(tskmstr(not_respectively(Words, Count,
                                                         NGoals)), _))
                )
            )
        ;   findall(THole, ( member(P, Ps), Hole = f(P, Adjs) ), Ts)
        )
    ;   Ts = [T0]
    ).

% ordinal_goals_(+Query, +T0, +W, -Ts): ordinals over a plural goal
% (`put the bolts in the first 2 slots`, `put both bolts in the last two
% free slots`, `... into the first 2 holes of the plate`): the goal
% gl(G, Stem, [all, ord(O), adj2(K)|_]), Stem a feature stem, is the K
% numbered features of Stem (of the part its `of` locative names, else
% of every part, by part then number; in the state said, in the world
% as planned now) from the O-th on, or the last K; the K-th of them is
% the goal of the K-th instance of the plural object (its frame marked
% respectively(K, N), as `into slot1 and into slot2` would be).
% @error tskmstr(ordinal_short(O, K, Stem, Words, Have)) when fewer fit;
% tskmstr(one_part_many_goals(Part, Stem)) for one part.
ordinal_goals_(Query, com(V, IO, DO, tskpln(S, P, [gl(G, N, GA0)])), W,
               Ts) :-
    memberchk(G, [to, onto, into]),
    atom(N),
    is_list(GA0),
    memberchk(all, GA0),
    select(ord(O), GA0, GA1),
    ( O == last ; integer(O) ),
    select(adj2(K0), GA1, GA2),
    number(K0),
    K is integer(K0),
    K =:= K0,
    K >= 1,
    \+ call(Query, W, part(N)),
    \+ call(Query, W, feature(N, _)),
    \+ call(Query, W, type(N)),
    exclude(marker_, GA2, Adjs0),
    (   select(adj1(State), Adjs0, Adjs), feature_state_(State, Want)
    ->  true
    ;   Adjs = Adjs0, State = none, Want = any
    ),
    stem_features_(Query, W, N, Adjs, Cands),
    Cands \== [],
    !,
    (   Want == free
    ->  exclude([Fe-Pa]>>feature_occupied_(Query, W, Fe, Pa), Cands, Fit)
    ;   Want == occupied
    ->  include([Fe-Pa]>>feature_occupied_(Query, W, Fe, Pa), Cands, Fit)
    ;   Fit = Cands
    ),
    length(Fit, Have),
    (   O == last
    ->  Skip is Have - K
    ;   Skip is O - 1
    ),
    (   Skip >= 0,
        length(Pre, Skip),
        append(Pre, Rest, Fit),
        length(Chosen, K),
        append(Chosen, _, Rest)
    ->  true
    ;   locatives_(Adjs, Locs),
        frame_words(f(N, Locs), Words),
        throw(error(tskmstr(ordinal_short(O, K, State, Words, Have)), _))
    ),
    (   DO = f(Ob, [M|OA]),
        memberchk(M, [all, both])
    ->  true
    ;   DO = f(Part, _)
    ->  throw(error(tskmstr(one_part_many_goals(Part, N)), _))
    ),
    exclude([A]>>(nonvar(A), A = loc(of, _, _)), Adjs, Rest1),
    exclude([A]>>(nonvar(A), A = adj1(_)), Rest1, Keep),
    findall(com(V, IO, f(Ob, [M, respectively(I, K)|OA]),
                tskpln(S, P, [gl(G, Fe, [loc(of, Pa, [])|Keep])])),
            nth1(I, Chosen, Fe-Pa),
            Ts).

% generic_world_(+Resolver, +W, -WI): the world with what the vision
% station sees (`every part` means the parts vision has not reported
% yet too), only to name the instances: each template's own resolution
% consults vision again and keeps what it saw.  No station, or it
% fails: W.
generic_world_(Resolver, W, WI) :-
    Resolver = resolver(_, _, _, Mode),
    (   Mode == instances,
        frames_empty(Fr),
        catch(consult_vision_(Resolver, W, W1, Fr, _), _, fail)
    ->  WI = W1
    ;   WI = W
    ).

% one_part_goal_check_(+T0, +Type): T0's plural is in a goal
% while its direct object is one part (not the gripper, not plural).
one_part_goal_check_(com(_, IO, DO, _), N) :-
    (   \+ frame_plural_(IO, _, _, _, _),
        \+ frame_plural_(DO, _, _, _, _),
        nonvar(DO),
        DO = f(Part, PAdjs),
        atom(Part),
        Part \== nil,
        \+ memberchk(Part, [gripper, robot, hand, tool, arm, palm]),
        \+ memberchk(adj2(_), PAdjs)
    ->  throw(error(tskmstr(one_part_many_goals(Part, N)), _))
    ;   true
    ).

% plural_in_(+T, -Type, -Adjs, -Hole, -THole): the first frame of T (its
% indirect object, direct object, then plan items; a frame itself or the
% part its `of` locative names: the shaft of each bolt) marked all or
% both is f(Type, Adjs); THole is T with that frame the variable Hole.
plural_in_(com(V, IO, DO, Plan), N, Adjs, Hole, T) :-
    (   frame_plural_(IO, N, Adjs, Hole, IO1)
    ->  T = com(V, IO1, DO, Plan)
    ;   frame_plural_(DO, N, Adjs, Hole, DO1)
    ->  T = com(V, IO, DO1, Plan)
    ;   nonvar(Plan),
        Plan = tskpln(S, P, G),
        nth1(K, [S, P, G], Items),
        is_list(Items),
        nth1(I, Items, Item),
        compound(Item),
        compound_name_arguments(Item, Name, [Prep, N0, Adjs0]),
        frame_plural_(f(N0, Adjs0), N, Adjs, Hole, f(N1, Adjs1)),
        !,
        compound_name_arguments(Item1, Name, [Prep, N1, Adjs1]),
        replace_nth1_(I, Items, Item1, Items1),
        replace_nth1_(K, [S, P, G], Items1, [S1, P1, G1]),
        T = com(V, IO, DO, tskpln(S1, P1, G1))
    ).

frame_plural_(F, N, Adjs, Hole, FHole) :-
    nonvar(F),
    F = f(N0, Adjs0),
    atom(N0),
    is_list(Adjs0),
    (   plural_adjs_(Adjs0)
    ->  N = N0, Adjs = Adjs0, FHole = Hole
    ;   append(Before, [loc(of, X, XAdjs)|After], Adjs0),
        atom(X),
        is_list(XAdjs),
        plural_adjs_(XAdjs)
    ->  N = X, Adjs = XAdjs,
        Hole = f(P, PAdjs),
        append(Before, [loc(of, P, PAdjs)|After], Adjs1),
        FHole = f(N0, Adjs1)
    ).

plural_adjs_(Adjs) :-
    (   memberchk(all, Adjs)
    ->  true
    ;   memberchk(both, Adjs)
    ).

replace_nth1_(I, L0, X, L) :-
    nth1(I, L0, _, Rest),
    nth1(I, L, X, Rest).

%!  approach_frame(+Query, +World, +Conj, +F0, -F) is det.
%
%   A goal `onto` or `into` (Conj `on` or `in`) a part named alone (its
%   own frame, on its bottom) means the approach feature its part type
%   declares (approach(F) in the cell file, doc/world.md): `onto the
%   nut` is `onto the top of the nut`.  Any other goal, and `to` goals
%   (Conj `at`), keep F0 as before.

approach_frame(Query, W, Conj, F0, F) :-
    (   memberchk(Conj, [on, in]),
        nonvar(F0),
        F0 = f(P, [loc(of, P, D)]),
        atom(P),
        call(Query, W, approach(P, A))
    ->  F = f(A, [loc(of, P, D)])
    ;   F = F0
    ).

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
    ;   memberchk(N, [robot, position, (table)])
    ).

%!  resolve_template(+Resolver, +T0, -T, +Frames0, -Frames, +W0-W) is det.
%
%   Resolve every frame of the command template T0: the indirect and
%   direct objects and the objects of the task plan's sources, paths
%   and goals.  The direct object of `assign` is a label being defined
%   and is resolved only when it already exists.
%
%   @error tskmstr(no_frame(Words)) when a noun is in neither the world
%   model nor what the vision station reports; Words names that noun
%   ("the bolt").  The error's context is seen(Sightings), what vision
%   saw (frames_seen/2), so that a plan that fails keeps it.
%   @error tskmstr(frame_unclear(Words)) when the user declined every
%   reading of an ambiguous feature.

resolve_template(Resolver, com(V, IO0, DO0, Plan0), com(V, IO, DO, Plan),
                 Fr0, Fr, W0-W) :-
    resolve_slot_(Resolver, IO0, IO, Fr0, Fr1, W0-W1),
    (   V = v(assign, _)
    ->  resolve_label_(Resolver, DO0, DO, Fr1, Fr2, W1-W2)
    ;   resolve_slot_(Resolver, DO0, DO, Fr1, Fr2, W1-W2)
    ),
    resolve_plan_(Resolver, Plan0, Plan, Fr2, Fr, W2-W).

resolve_slot_(Resolver, F0, F, Fr0, Fr, W0-W) :-
    (   nonvar(F0),
        F0 = f(N, _),
        atom(N),
        \+ not_a_frame_(N)
    ->  resolve_frame(Resolver, F0, F, Fr0, Fr, W0-W)
    ;   F = F0,
        Fr = Fr0,
        W = W0
    ).

resolve_label_(Cell0, F0, F, Fr0, Fr, W0-W) :-
    resolver_(Cell0, Resolver),
    Resolver = resolver(_, Query, _, _),
    (   F0 = f(N, []),
        atom(N),
        \+ call(Query, W0, feature(N, _)),
        \+ call(Query, W0, part(N))
    ->  F = F0, Fr = Fr0, W = W0
    ;   resolve_slot_(Resolver, F0, F, Fr0, Fr, W0-W)
    ).

resolve_plan_(Resolver, Plan0, Plan, Fr0, Fr, W0-W) :-
    (   nonvar(Plan0),
        Plan0 = tskpln(S0, P0, G0)
    ->  Plan = tskpln(S, P, G),
        resolve_items_(Resolver, S0, S, Fr0, Fr1, W0-W1),
        resolve_items_(Resolver, P0, P, Fr1, Fr2, W1-W2),
        resolve_items_(Resolver, G0, G, Fr2, Fr, W2-W)
    ;   Plan = Plan0,
        Fr = Fr0,
        W = W0
    ).

resolve_items_(Resolver, Items0, Items, Fr0, Fr, W0-W) :-
    (   is_list(Items0)
    ->  foldl(resolve_item_(Resolver), Items0, Items, Fr0-W0, Fr-W)
    ;   Items = Items0,
        Fr = Fr0,
        W = W0
    ).

% A plan item Prep(Noun, Adjs) of figure 5.17 (src/pth/gl, or
% plan/3 of 5.4.3) names a frame; anything else (a vector) is kept.
resolve_item_(Resolver, I0, I, Fr0-W0, Fr-W) :-
    (   compound(I0),
        compound_name_arguments(I0, Name, [Prep, N, Adjs]),
        atom(N)
    ->  resolve_slot_(Resolver, f(N, Adjs), f(N1, Adjs1), Fr0, Fr, W0-W),
        compound_name_arguments(I, Name, [Prep, N1, Adjs1])
    ;   I = I0,
        Fr = Fr0,
        W = W0
    ).

%!  resolve_frame(+Resolver, +F0, -F, +Frames0, -Frames, +W0-W) is det.
%
%   Resolve one frame f(Noun, Adjectives) to a feature/part pair and
%   push it on the dialogue stack.  See resolve_template/6 for errors.

resolve_frame(Cell0, F0, F, Fr0, Fr, W0-W) :-
    must_be(compound, F0),
    (   F0 = f(N, Adjs),
        atom(N),
        is_list(Adjs)
    ->  true
    ;   type_error(frame, F0)
    ),
    resolver_(Cell0, Resolver),
    Fr0 = frames(S0, R0, Seen0, Count0-Memo0),
    (   F0 = f(N, [again|Adjs2])
    ->  % a pronoun for an indefinite (or `the other`): what it named
        % earlier in the command, else the frame named definitely (the
        % dialogue stack)
        (   member(K-F1, Memo0),
            K = f(N, KA),
            exclude([M]>>(nonvar(M), M = occ(_)), KA, KA1),
            KA1 == Adjs2
        ->  F = F1,
            push_(F, Fr0, Fr),
            W = W0
        ;   exclude([M]>>memberchk(M, [any, other]), Adjs2, Adjs3),
            resolve_frame(Resolver, f(N, Adjs3), F, Fr0, Fr, W0-W)
        )
    ;   ground(F0),
        memberchk(F0-F1, Memo0)
    ->  F = F1,
        push_(F, Fr0, Fr),
        W = W0
    ;   Count is Count0 + 1,
        (   memberchk('$start'-_, Memo0)
        ->  Memo0a = Memo0
        ;   % the world as the command first looks at it
            append(Memo0, ['$start'-world(W0)], Memo0a)
        ),
        Fr0c = frames(S0, R0, Seen0, Count-Memo0a),
        refer_(Resolver, f(N, Adjs), f(N1, Adjs1), Fr0c, Fr0d, W0-W0d),
        resolve_frame_(Resolver, F0, N1, Adjs1, F, Fr0d, Fr1, W0d-W),
        Fr1 = frames(S1, R1, Seen1, C1-Memo1),
        (   ground(F0)
        ->  Fr = frames(S1, R1, Seen1, C1-[F0-F|Memo1])
        ;   Fr = Fr1
        )
    ).

resolver_(frame_cell(P, Q, V), resolver(P, Q, V, instances)) :- !.
resolver_(R, R) :-
    R = resolver(_, _, _, Mode),
    !,
    (   ( Mode == instances ; Mode == abstract )
    ->  true                        % (the check below, its usual case)
    ;   must_be(oneof([instances, abstract]), Mode)
    ).
resolver_(R, _) :-
    type_error(resolver, R).

resolve_frame_(Resolver, F0, N, Adjs, F, Fr0, Fr, W0-W) :-
    locatives_(Adjs, Locs),
    Resolver = resolver(Port, _, _, Mode),
    (   known_(Resolver, W0, f(N, Locs))
    ->  W1 = W0,
        Fr0a = Fr0
    ;   Mode == abstract
    ->  W1 = W0,
        Fr0a = Fr0
    ;   consult_vision_(Resolver, W0, W1, Fr0, Fr0a)
    ),
    (   tests_(Resolver, W1, N, Locs, F1, Fr0a, Fr1)
    ->  F = F1
    ;   Mode == abstract,
        abstract_tests_(Resolver, W1, N, Locs, F1, Fr0a, Fr1)
    ->  F = F1,
        frame_words(F, Words),
        port_emit(Port, unverified(Words))
    ;   Locs = [loc(of, P, [])],
        lacks_feature_(Resolver, W1, N, P, Fs)
    ->  frame_words(f(P, []), PW),
        throw(error(tskmstr(no_feature(PW, N, Fs)), _))
    ;   frames_seen(Fr0a, Seen),
        known_(Resolver, W1, f(N, Locs))
    ->  frame_words(f(N, Locs), Words),
        throw(error(tskmstr(frame_disagrees(Words)), seen(Seen)))
    ;   frames_seen(Fr0a, Seen),
        missing_noun_(Resolver, W1, f(N, Locs), Missing),
        frame_words(f(Missing, []), Words),
        throw(error(tskmstr(no_frame(Words)), seen(Seen)))
    ),
    _ = F0,
    push_(F, Fr1, Fr),
    W = W1.

% refer_(+Resolver, +F0, -F, +Frames0, -Frames, +W0-W)
%
% Operator English (issue 13, doc/templates.md): the markers of a frame
% and its locatives are replaced by what they name, so that the four
% tests see part and feature names only:
%   - ord(N), ord(last) on a feature noun: the Nth numbered feature of
%     the part its locative names (hole, ord(2), of plate: hole2);
%   - a part type noun (no part or feature has that name), or a generic
%     noun (part, object, thing, item, piece: any type): one of its
%     instances, narrowed by the locatives (the bolt in slot2), chosen
%     by the marker: any (a free one, told in a note), ord(N) (the Nth
%     instance by name), other (not the one mentioned last), none (the
%     one instance, or the dialogue stack, or a question for each);
%     none in the cell: vision is consulted once.
%   - all, both: distributed before resolution (distribute_template/4);
%     one left here is refused (tskmstr(plural_reference(Words))).
% Frames without markers that name parts or features are unchanged.

refer_(Resolver, f(N0, Adjs00), F, Fr0, Fr, W0-W) :-
    Resolver = resolver(_, Query0, _, _),
    part_as_type_(Query0, W0, N0, Adjs00, N, Adjs0),
    foldl(refer_adj_(Resolver), Adjs0, Adjs1, Fr0-W0, Fr1-W1),
    partition(marker_, Adjs1, Marks, Adjs),
    Resolver = resolver(_, Query, _, Mode),
    (   plural_mark_(Marks)
    ->  frame_words(f(N, []), Words),
        throw(error(tskmstr(plural_reference(Words)), _))
    ;   Marks \== [],
        Mode == instances,
        call(Query, W1, type(N)),
        \+ call(Query, W1, feature(N, _))
    ->  instance_(Resolver, N, Marks, Adjs, AdjsP, P, Fr1, Fr, W1-W),
        F = f(P, AdjsP)
    ;   call(Query, W1, part(N))
    ->  F = f(N, Adjs), Fr = Fr1, W = W1
    ;   call(Query, W1, feature(N, _))
    ->  F = f(N, Adjs), Fr = Fr1, W = W1
    ;   stem_choice_(Adjs, State, Want, Adjs2),
        (   Mode == instances
        ->  true
        ;   memberchk(any, Marks)       % a dry run: planned as it runs
        ->  true
        ;   State == none               % nearness, position: no question
        ),
        stem_features_(Query, W1, N, Adjs2, Cands),
        Cands \== []
    ->  state_feature_(Resolver, W1, N, State, Want, Marks, Adjs2, Cands, F,
                       Fr1, Fr),
        W = W1
    ;   memberchk(ord(K), Marks),
        ordinal_feature_(Query, W1, N, K, Adjs, NK)
    ->  F = f(NK, Adjs), Fr = Fr1, W = W1
    ;   Mode == instances,
        (   call(Query, W1, type(N))
        ->  true
        ;   generic_noun_(N)
        )
    ->  instance_(Resolver, N, Marks, Adjs, AdjsP, P, Fr1, Fr, W1-W),
        F = f(P, AdjsP)
    ;   F = f(N, Adjs), Fr = Fr1, W = W1
    ).

% part_as_type_(+Query, +W, +N0, +Adjs0, -N, -Adjs): a part named with
% a reference marker stands for its type (one-anaphora: 'the other one'
% after bolt1 is f(bolt1, [other]), 'the second one' f(bolt1, [ord(2)]):
% of the bolts); `other` then excludes that part (other_than(P)), the
% one mentioned last.
part_as_type_(Query, W, N0, Adjs0, N, Adjs) :-
    (   atom(N0),
        member(M, Adjs0),
        nonvar(M),
        ( memberchk(M, [other, any]) ; M = ord(_) ),
        call(Query, W, instance(N0, T))
    ->  N = T,
        (   selectchk(other, Adjs0, Rest)
        ->  Adjs = [other, other_than(N0)|Rest]
        ;   Adjs = Adjs0
        )
    ;   N = N0,
        Adjs = Adjs0
    ).

% Narrowing by state (issue 13): `the empty slot`, `a free slot`, `an
% empty hole of the plate`, `the occupied slot`: the numbered features
% Noun<K> (of the part the `of` locative names, else of every part)
% that a part stands on, in or at (occupied) or that none does (free).
% One: it; `a`/`an` (any): the first, said in a note; several: the
% dialogue stack's most recent, else asked in turn as Meaning Unclear
% does; none: tskmstr(no_state_feature(State, Noun, Words)).
feature_state_(empty, free).
feature_state_(free, free).
feature_state_(vacant, free).
feature_state_(unoccupied, free).
feature_state_(occupied, occupied).
feature_state_(full, occupied).
feature_state_(taken, occupied).

% stem_features_(+Query, +W, +Stem, +Adjs, -Cands): F-P, the features
% Stem<K> of P, by part then number.
stem_features_(Query, W, N, Adjs, Cands) :-
    \+ call(Query, W, part(N)),
    \+ call(Query, W, feature(N, _)),
    (   member(A, Adjs), nonvar(A), A = loc(of, P0, _), atom(P0)
    ->  Ps = [P0]
    ;   findall(P, call(Query, W, instance(P, _)), Ps0),
        sort(Ps0, Ps)
    ),
    findall(P-(I-F), ( member(P, Ps),
                       call(Query, W, feature(F, P)),
                       atom_concat(N, Digits, F),
                       Digits \== '',
                       atom_number(Digits, I),
                       integer(I) ), Pairs0),
    sort(Pairs0, Pairs),
    findall(F-P, member(P-(_-F), Pairs), Cands).

feature_occupied_(Query, W, F, P) :-
    call(Query, W, instance(Q, _)),
    Q \== P,
    member(Prep, [on, in, at]),
    call(Query, W, related(Q, Prep, node(F, P))),
    !.

% stem_choice_(+Adjs, -State, -Want, -Adjs2): the features of a stem
% are chosen among by state (State, Want free or occupied: Adjs2 without
% it), by nearness (loc(near, X, _): `the slot closest to the nut`) or
% by position (adj1(Side): `the left slot`, `the front hole`); State
% none and Want any without a state word.
stem_choice_(Adjs, State, Want, Adjs2) :-
    (   select(adj1(State0), Adjs, Adjs1),
        feature_state_(State0, Want0)
    ->  State = State0,
        Want = Want0,
        Adjs2 = Adjs1
    ;   (   member(A, Adjs), nonvar(A), A = loc(near, X, _), atom(X)
        ;   member(A, Adjs), nonvar(A), A = adj1(S), side_(S, _, _)
        )
    ->  State = none,
        Want = any,
        Adjs2 = Adjs
    ).

% side_(?Word, ?Axis, ?Sense): the spatial order words in the world's
% axes (doc/templates.md: left +y, right -y, front +x as forward, back
% -x): the one with the largest (max) or smallest (min) coordinate.
side_(left, 2, max).
side_(leftmost, 2, max).
side_(right, 2, min).
side_(rightmost, 2, min).
side_(front, 1, max).
side_(frontmost, 1, max).
side_(back, 1, min).
side_(backmost, 1, min).
side_(rear, 1, min).
side_(rearmost, 1, min).

state_feature_(Resolver, W, N, State, Want, Marks, Adjs0, Cands, F, Fr0,
               Fr) :-
    Resolver = resolver(Port, Query, _, _),
    (   Want == free
    ->  exclude([Fe-P]>>feature_occupied_(Query, W, Fe, P), Cands, Fit0)
    ;   Want == occupied
    ->  include([Fe-P]>>feature_occupied_(Query, W, Fe, P), Cands, Fit0)
    ;   Fit0 = Cands
    ),
    (   select(A, Adjs0, Adjs1), nonvar(A), A = loc(near, X, _), atom(X)
    ->  Near = X
    ;   Adjs1 = Adjs0,
        Near = none
    ),
    (   select(adj1(S), Adjs1, Adjs), side_(S, _, _)
    ->  Side = S
    ;   Adjs = Adjs1,
        Side = none
    ),
    exclude([A1]>>(nonvar(A1), A1 = loc(of, _, _)), Adjs, Rest0),
    exclude(marker_, Rest0, Rest),
    Fr0 = frames(Stack, _, _, _-Memo),
    (   memberchk(any, Marks)
    ->  % not one an earlier indefinite of the command chose; one free
        % when the command began first
        exclude(chosen_(Memo), Fit0, Fit1),
        (   memberchk('$start'-world(WS), Memo)
        ->  partition([Fe0-P0]>>( \+ feature_occupied_(Query, WS, Fe0, P0) ),
                      Fit1, FitS, FitL),
            append(FitS, FitL, Fit2)
        ;   Fit2 = Fit1
        )
    ;   Fit2 = Fit0
    ),
    (   Near \== none
    ->  % not the place X itself is in or on
        exclude([Fe1-P1]>>rests_on_(Query, W, Near, Fe1, P1), Fit2, Fit)
    ;   Fit = Fit2
    ),
    locatives_(Adjs, Locs),
    (   Fit0 == []
    ->  frame_words(f(N, Locs), Words),
        (   State == none
        ->  throw(error(tskmstr(frame_disagrees(Words)), _))
        ;   throw(error(tskmstr(no_state_feature(State, N, Words)), _))
        )
    ;   Fit == []
    ->  frame_words(f(N, Locs), Words),
        throw(error(tskmstr(no_other_feature(N, Words)), _))
    ;   Near \== none
    ->  nearest_feature_(Query, W, Near, Fit, Fe-P),
        Fr = Fr0
    ;   Side \== none
    ->  side_extremes_(Query, W, Side, Fit, Best),
        (   Best = [Fe-P]
        ->  Fr = Fr0
        ;   member(Fe-P, Best),
            format(string(Q),
                   "Meaning Unclear: Do you mean the ~w of the ~w?(y/n)",
                   [Fe, P]),
            port_ask_yn(Port, Q, yes)
        ->  Fr = Fr0
        ;   frame_words(f(N, Locs), Words),
            throw(error(tskmstr(frame_unclear(Words)), _))
        )
    ;   memberchk(ord(K), Marks)
    ->  (   K == last
        ->  last(Fit, Fe-P)
        ;   integer(K), nth1(K, Fit, Fe-P)
        ->  true
        ;   frame_words(f(N, Locs), Words),
            throw(error(tskmstr(no_ordinal(K, Words)), _))
        ),
        Fr = Fr0
    ;   Fit = [Fe-P]
    ->  Fr = Fr0
    ;   memberchk(any, Marks)
    ->  Fit = [Fe-P|_],
        (   State == none
        ->  port_note(Port, "~w: taking the ~w of the ~w", [N, Fe, P])
        ;   port_note(Port, "~w ~w: taking the ~w of the ~w",
                      [State, N, Fe, P])
        ),
        Fr = Fr0
    ;   member(SF, Stack),
        frame_node(SF, node(Fe, P)),
        memberchk(Fe-P, Fit)
    ->  Fr = Fr0
    ;   member(Fe-P, Fit),
        format(string(Q),
               "Meaning Unclear: Do you mean the ~w of the ~w?(y/n)",
               [Fe, P]),
        port_ask_yn(Port, Q, yes)
    ->  Fr = Fr0
    ;   frame_words(f(N, Locs), Words),
        throw(error(tskmstr(frame_unclear(Words)), _))
    ),
    F = f(Fe, [loc(of, P, [])|Rest]).

% X rests on, in or at the feature Fe of P.
rests_on_(Query, W, X, Fe, P) :-
    member(Prep, [on, in, at]),
    call(Query, W, related(X, Prep, node(Fe, P))),
    !.

% The feature nearest to the part X (the first in order on a tie).
nearest_feature_(Query, W, X, Fit, Fe-P) :-
    call(Query, W, location(node(X, X), xyz(X0, Y0, Z0))),
    findall(D-(Fe1-P1),
            ( member(Fe1-P1, Fit),
              call(Query, W, location(node(Fe1, P1), xyz(X1, Y1, Z1))),
              D is sqrt((X1-X0)**2 + (Y1-Y0)**2 + (Z1-Z0)**2) ), Ds),
    keysort(Ds, [_-(Fe-P)|_]).

% side_extremes_(+Query, +W, +Side, +Items, -Best): the items (F-P
% feature pairs or parts) whose coordinate on Side's axis is the
% largest (max) or smallest (min), all those within 1 mm of it (a tie).
side_extremes_(Query, W, Side, Items, Best) :-
    side_(Side, Axis, Sense),
    findall(V-I, ( member(I, Items),
                   item_node_(I, Node),
                   call(Query, W, location(Node, XYZ)),
                   arg(Axis, XYZ, V0),
                   (   Sense == max
                   ->  V is -V0
                   ;   V = V0
                   ) ), Vs),
    keysort(Vs, [V1-_|_]),
    findall(I, ( member(V-I, Vs), V - V1 < 1.0 ), Best).

item_node_(Fe-P, node(Fe, P)) :- !.
item_node_(P, node(P, P)).

% Fe of P is a frame resolved earlier in the command.
chosen_(Memo, Fe-P) :-
    member(_-Fm, Memo),
    catch(frame_node(Fm, node(Fe1, P1)), _, fail),
    Fe1 == Fe,
    P1 == P,
    !.

% Nouns that name a part of any type (no part, feature or type of that
% name): 'the part in slot 3', 'the object on bolt1', narrowed by place
% like a type noun.
generic_noun_(part).
generic_noun_(object).
generic_noun_(thing).
generic_noun_(item).
generic_noun_(piece).

refer_adj_(Resolver, A0, A, Fr0-W0, Fr-W) :-
    (   nonvar(A0),
        A0 = loc(Prep, X0, XAdjs0),
        atom(X0),
        is_list(XAdjs0),
        X0 \== (table)
    ->  refer_(Resolver, f(X0, XAdjs0), f(X, XAdjs), Fr0, Fr, W0-W),
        A = loc(Prep, X, XAdjs)
    ;   A = A0, Fr = Fr0, W = W0
    ).

marker_(M) :-
    nonvar(M),
    (   memberchk(M, [any, other, all, both, again])
    ->  true
    ;   M = occ(_)
    ->  true
    ;   M = other_than(_)
    ->  true
    ;   M = respectively(_, _)
    ->  true
    ;   M = ord(_)
    ).

plural_mark_(Marks) :-
    (   memberchk(all, Marks)
    ->  true
    ;   memberchk(both, Marks)
    ).

% The Nth numbered feature Noun<N> of the part the first locative names
% (or the one part that has it); ord(last): the highest number;
% ord(middle): the middle one of an odd number (hole2 of hole1..hole3).
ordinal_feature_(Query, W, N, K, Adjs, NK) :-
    (   member(A, Adjs), nonvar(A), A = loc(_, P, _), atom(P),
        call(Query, W, part(P))
    ->  Ps = [P]
    ;   findall(P, call(Query, W, instance(P, _)), Ps)
    ),
    findall(I-F, ( member(P, Ps),
                   call(Query, W, feature(F, P)),
                   atom_concat(N, Digits, F),
                   Digits \== '',
                   atom_number(Digits, I),
                   integer(I) ), Pairs0),
    sort(Pairs0, Pairs),
    Pairs \== [],
    (   K == last
    ->  last(Pairs, _-NK)
    ;   K == middle
    ->  length(Pairs, Len),
        (   Len mod 2 =:= 1
        ->  Mid is Len // 2,
            nth0(Mid, Pairs, _-NK)
        ;   ordinal_missing_(N, K, Adjs)
        )
    ;   integer(K)
    ->  (   memberchk(K-NK, Pairs)
        ->  true
        ;   ordinal_missing_(N, K, Adjs)
        )
    ).

ordinal_missing_(N, K, Adjs) :-
    locatives_(Adjs, Locs),
    frame_words(f(N, Locs), Words),
    throw(error(tskmstr(no_ordinal(K, Words)), _)).

% instance_(+Resolver, +Type, +Marks, +Adjs0, -Adjs, -Part, +Fr0, -Fr,
%           +W0-W)
instance_(Resolver, T, Marks, Adjs000, Adjs, P, Fr0, Fr, W0-W) :-
    (   select(A, Adjs000, Adjs00),
        nonvar(A),
        A = loc(near, X, _),
        atom(X)
    ->  Near = X
    ;   Adjs00 = Adjs000,
        Near = none
    ),
    (   select(adj1(S), Adjs00, Adjs0),
        side_(S, _, _)
    ->  % the left bolt, the rightmost part: by position
        instance_side_(Resolver, T, S, Adjs0, P, Fr0, Fr, W0-W),
        Adjs = Adjs0
    ;   instance_near_(Resolver, T, Near, Marks, Adjs00, Adjs, P, Fr0, Fr,
                       W0-W)
    ).

% instance_side_(+Resolver, +Type, +Side, +Adjs, -P, +Fr0, -Fr, +W0-W):
% of the instances narrowed as said, the one furthest to Side (left,
% right, front, back, leftmost, ...: side_/3); two within 1 mm are
% asked between in turn.  None in the cell: vision is consulted once.
instance_side_(Resolver, T, Side, Adjs, P, Fr00, Fr, W0-W) :-
    Resolver = resolver(Port, Query, _, _),
    instances_(Query, W0, T, Ps0),
    (   Ps0 == []
    ->  consult_vision_(Resolver, W0, W, Fr00, Fr0),
        instances_(Query, W, T, All)
    ;   W = W0, Fr0 = Fr00, All = Ps0
    ),
    locatives_(Adjs, Locs),
    include(narrows_(Resolver, W, Locs, Fr0), All, Ps),
    (   side_extremes_(Query, W, Side, Ps, Best),
        Best \== []
    ->  true
    ;   frame_words(f(T, Locs), Words),
        throw(error(tskmstr(frame_disagrees(Words)), _))
    ),
    (   Best = [P]
    ->  Fr = Fr0
    ;   ask_instance_(Port, T, Best, P, Fr0, Fr)
    ).

% instance_near_(+Resolver, +Type, +Near, ...): `the bolt next to the nut`
% (nearest to, closest to: loc(near, X, _)): of the instances the one
% nearest to X (its frame's distance to X's, the first by name on a
% tie), without a question.
instance_near_(Resolver, T, Near, Marks, Adjs0, Adjs, P, Fr0, Fr, W0-W) :-
    Resolver = resolver(Port, Query, _, _),
    instances_(Query, W0, T, Ps0),
    (   Ps0 == []
    ->  consult_vision_(Resolver, W0, W, Fr0, Fr1),
        instances_(Query, W, T, All),
        (   All == []
        ->  frames_seen(Fr1, Seen),
            frame_words(f(T, []), Words),
            throw(error(tskmstr(no_frame(Words)), seen(Seen)))
        ;   true
        )
    ;   W = W0, Fr1 = Fr0, All = Ps0
    ),
    locatives_(Adjs0, Locs0),
    (   include(narrows_(Resolver, W, Locs0, Fr1), All, Ps),
        Ps \== []
    ->  Adjs = Adjs0
    ;   place_prep_(Adjs0, Adjs),
        locatives_(Adjs, Locs1),
        include(narrows_(Resolver, W, Locs1, Fr1), All, Ps),
        Ps \== []
    ->  true
    ;   frame_words(f(T, Locs0), Words),
        throw(error(tskmstr(frame_disagrees(Words)), _))
    ),
    locatives_(Adjs, Locs),
    (   Near \== none
    ->  exclude(==(Near), Ps, PsN),
        (   nearest_(Query, W, Near, PsN, P)
        ->  Fr = Fr1
        ;   frame_words(f(T, Locs), Words),
            throw(error(tskmstr(frame_disagrees(Words)), _))
        )
    ;   memberchk(any, Marks)
    ->  Fr1 = frames(_, _, _, _-Memo),
        include(free_(Query, W, Memo), Ps, Free),
        (   Free = [P|_]
        ->  port_note(Port, "~w: taking the ~w", [T, P]),
            Fr = Fr1
        ;   frame_words(f(T, Locs), Words),
            throw(error(tskmstr(no_free_instance(Words)), _))
        )
    ;   memberchk(ord(K), Marks)
    ->  (   K == last
        ->  last(Ps, P)
        ;   integer(K), nth1(K, Ps, P)
        ->  true
        ;   frame_words(f(T, Locs), Words),
            throw(error(tskmstr(no_ordinal(K, Words)), _))
        ),
        Fr = Fr1
    ;   memberchk(other, Marks)
    ->  (   memberchk(other_than(Last), Marks)
        ->  exclude(==(Last), Ps, Others)
        ;   stack_part_(Fr1, T, Ps, Last)
        ->  exclude(==(Last), Ps, Others)
        ;   Others = Ps
        ),
        (   Others == []
        ->  frame_words(f(T, Locs), Words),
            throw(error(tskmstr(no_other(Words)), _))
        ;   Others = [P]
        ->  Fr = Fr1
        ;   ask_instance_(Port, T, Others, P, Fr1, Fr)
        )
    ;   Ps = [P]
    ->  Fr = Fr1
    ;   stack_part_(Fr1, T, Ps, P)
    ->  Fr = Fr1
    ;   ask_instance_(Port, T, Ps, P, Fr1, Fr)
    ).

% Narrowing by place: a part in, on or at a place (the bolt in slot2)
% is one that rests there whichever of the three the world model's arc
% says (a bolt stands on a slot of the pallet).  The first locative
% other than `of` takes the preposition that holds (place_prep_/2 gives
% each alternative on backtracking).
place_prep_(Adjs0, Adjs) :-
    append(Before, [loc(P0, X, XA)|After], Adjs0),
    memberchk(P0, [in, on, at]),
    !,
    member(P, [on, in, at]),
    P \== P0,
    append(Before, [loc(P, X, XA)|After], Adjs).

% The instances of a part type in the world model, in the standard
% order of their names (the documented order of ordinals).
instances_(Query, W, T, Ps) :-
    (   generic_noun_(T),
        \+ call(Query, W, type(T))
    ->  findall(P, call(Query, W, instance(P, _)), Ps0)
    ;   findall(P, call(Query, W, instance(P, T)), Ps0)
    ),
    sort(Ps0, Ps).

nearest_(Query, W, X, Ps, P) :-
    findall(D-Q, ( member(Q, Ps),
                   call(Query, W, distance(Q, X, D)) ), Ds),
    Ds \== [],
    keysort(Ds, [_-P|_]).

% A free instance: not held, not a frame already resolved in this
% command.
free_(Query, W, Memo, P) :-
    \+ call(Query, W, held(P)),
    \+ ( member(_-Fm, Memo), frame_part(Fm, P) ).

narrows_(Resolver, W, Locs, Fr, P) :-
    (   Locs == []
    ->  true
    ;   part_tests_(Resolver, W, P, Locs, _, Fr, _)
    ->  true
    ).

% Each candidate in turn; an answer may name or pick another one
% (`bolt2`, `the second one`: port_ask_choice/5).
ask_instance_(Port, T, Ps, P, Fr0, Fr) :-
    (   ask_each_(Port, instance, Ps, Ps, P)
    ->  confirm_(T, P, Fr0, Fr)
    ;   frame_words(f(T, []), Words),
        throw(error(tskmstr(frame_unclear(Words)), _))
    ).

% The noun of a frame (itself or in a locative) that names nothing in
% the world model: the part the user will be told is not there.
missing_noun_(Resolver, W, f(N, Locs), Missing) :-
    (   member(loc(_, X, XLocs), Locs),
        \+ known_(Resolver, W, f(X, XLocs))
    ->  missing_noun_(Resolver, W, f(X, XLocs), Missing)
    ;   Missing = N
    ).

% lacks_feature_(+Resolver, +W, +F, +P, -Fs): F is a feature of some
% part, P a part of the world that has no feature F; Fs its features
% ('the top of bolt1': the bolt1 has head and tip).
lacks_feature_(resolver(_, Query, _, _), W, F, P, Fs) :-
    atom(P),
    call(Query, W, part(P)),
    once(call(Query, W, feature(F, _))),
    \+ call(Query, W, feature(F, P)),
    findall(G, call(Query, W, feature(G, P)), Fs0),
    sort(Fs0, Fs).

% Every noun of the frame names a part or a feature of the world.
known_(Resolver, W, f(N, Locs)) :-
    Resolver = resolver(_, Query, _, _),
    (   call(Query, W, part(N))
    ->  true
    ;   call(Query, W, feature(N, _))
    ->  true
    ),
    forall(member(loc(_, X, XLocs), Locs),
           (   X == (table), XLocs == []
           ->  true
           ;   known_(Resolver, W, f(X, XLocs))
           )).

consult_vision_(resolver(Port, _, Vision, _), W0, W, Fr0, Fr) :-
    port_note(Port, "consulting Vision System ...", []),
    call(Vision, W0, W, Seen),
    foldl([Si, F0, F1]>>frames_add_seen(F0, Si, F1), Seen, Fr0, Fr).

locatives_(Adjs, Locs) :-
    include([A]>>(nonvar(A), A = loc(_, _, _)), Adjs, Locs0),
    maplist(loc_locatives_, Locs0, Locs).

loc_locatives_(loc(P, X, Adjs), loc(P, X, Locs)) :-
    locatives_(Adjs, Locs).

% tests_(+Resolver, +World, +Noun, +Locs, -F, +Frames0, -Frames)
tests_(Resolver, W, N, Locs, F, Fr0, Fr) :-
    Resolver = resolver(_, Query, _, _),
    (   call(Query, W, part(N))
    ->  part_tests_(Resolver, W, N, Locs, F, Fr0, Fr)
    ;   feature_tests_(Resolver, W, N, Locs, F, Fr0, Fr)
    ).

% Tests 1 and 2: a part, alone or where the locatives say it is.
part_tests_(_, _, N, [], f(N, [loc(of, N, [])]), Fr, Fr).
part_tests_(Resolver, W, N, [loc(of, N, Locs)], F, Fr0, Fr) :-
    % already resolved: f(box, [loc(of, box, Description)])
    part_tests_(Resolver, W, N, Locs, F, Fr0, Fr).
part_tests_(Resolver, W, N, [loc(Prep, (table), [])], F, Fr, Fr) :-
    memberchk(Prep, [on, at]),
    Resolver = resolver(_, Query, _, _),
    \+ call(Query, W, part((table))),
    !,
    call(Query, W, on_table(N)),
    F = f(N, [loc(of, N, [loc(on, (table), [])])]).
part_tests_(Resolver, W, N, [loc(Prep, X, XLocs)], F, Fr0, Fr) :-
    Prep \== of,
    Resolver = resolver(_, Query, _, _),
    tests_(Resolver, W, X, XLocs, FX, Fr0, Fr),
    frame_node(FX, Node),
    call(Query, W, related(N, Prep, Node)),
    FX = f(XF, XA),
    F = f(N, [loc(of, N, [loc(Prep, XF, XA)])]).

% Tests 3 and 4: a feature of the part its first locative names (that
% part itself described by the locatives that follow).
feature_tests_(Resolver, W, N, [loc(Prep, P, PLocs)], F, Fr0, Fr) :-
    memberchk(Prep, [of, on, in, at]),
    Resolver = resolver(_, Query, _, _),
    call(Query, W, part(P)),
    call(Query, W, feature(N, P)),
    !,
    part_tests_(Resolver, W, P, PLocs, f(P, [loc(of, P, PDesc)]), Fr0, Fr),
    F = f(N, [loc(of, P, PDesc)]).
feature_tests_(Resolver, W, N, [], f(N, [loc(of, P, [])]), Fr0, Fr) :-
    Resolver = resolver(D, Query, _, _),
    findall(P0, call(Query, W, feature(N, P0)), Ps0),
    list_to_set(Ps0, Ps),
    Ps \== [],
    (   Ps = [P]
    ->  Fr = Fr0
    ;   Fr0 = frames(_, Readings, _, _),
        memberchk(N-PR, Readings),
        memberchk(PR, Ps)
    ->  frame_words(f(N, [loc(of, PR, [])]), Words),
        format(string(Q), "Assuming you mean ~s?(y/n)", [Words]),
        port_ask_yn(D, Q, Answer),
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
stack_part_(frames(Stack, _, _, _), _N, Ps, P) :-
    member(F, Stack),
    frame_part(F, P),
    memberchk(P, Ps),
    !.

ask_candidates_(D, N, Ps, P) :-
    ask_each_(D, feature(N), Ps, Ps, P).

% ask_each_(+Port, +What, +All, +Ps, -P): `Meaning Unclear: Do you mean
% ...?(y/n)` for each of Ps in turn, until a yes or a candidate picked.
ask_each_(Port, What, All, [C|Cs], P) :-
    (   What = feature(N)
    ->  frame_words(f(N, [loc(of, C, [])]), Words),
        format(string(Q), "Meaning Unclear: Do you mean ~s?(y/n)", [Words])
    ;   format(string(Q), "Meaning Unclear: Do you mean the ~w?(y/n)", [C])
    ),
    (   All = [_, _|_]
    ->  port_ask_choice(Port, Q, All, C, A)
    ;   port_ask_yn(Port, Q, A)
    ),
    (   A == yes
    ->  P = C
    ;   A = pick(P0)
    ->  P = P0
    ;   ask_each_(Port, What, All, Cs, P)
    ).

confirm_(N, P, frames(S, R0, Sn, M), frames(S, [N-P|R], Sn, M)) :-
    exclude([N1-_]>>(N1 == N), R0, R).

% Teach time, no instance in the cell: the part types of the object
% library stand for their parts (tests 1 and 3; a feature without a
% locative is asked about among the types that have it).
abstract_tests_(Resolver, W, N, Locs, F, Fr0, Fr) :-
    Resolver = resolver(D, Query, _, _),
    (   call(Query, W, type(N))
    ->  Locs == [],
        F = f(N, [loc(of, N, [])]),
        Fr = Fr0
    ;   Locs = [loc(Prep, T, [])],
        memberchk(Prep, [of, on, in, at]),
        call(Query, W, type(T))
    ->  call(Query, W, type_feature(N, T)),
        !,
        F = f(N, [loc(of, T, [])]),
        Fr = Fr0
    ;   Locs == []
    ->  findall(T, call(Query, W, type_feature(N, T)), Ts0),
        list_to_set(Ts0, Ts),
        Ts \== [],
        (   Ts = [T]
        ->  Fr = Fr0
        ;   stack_part_(Fr0, N, Ts, T)
        ->  Fr = Fr0
        ;   ask_candidates_(D, N, Ts, T)
        ->  confirm_(N, T, Fr0, Fr)
        ;   frame_words(f(N, []), Words),
            throw(error(tskmstr(frame_unclear(Words)), _))
        ),
        F = f(N, [loc(of, T, [])])
    ).

push_(F, frames(S0, R, Sn, M), frames(S, R, Sn, M)) :-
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
    [ 'target not found: ~s (not in the world model, nor in view of \c
       the camera)'-[Words] ].
prolog:message(error(tskmstr(no_feature(Part, F, Fs)), _)) -->
    (   { Fs == [] }
    ->  [ '~s has no ~w: it has no features'-[Part, F] ]
    ;   { atomic_list_concat(Fs, ', ', L) },
        [ '~s has no ~w: its features are ~w'-[Part, F, L] ]
    ).
prolog:message(error(tskmstr(frame_disagrees(Words)), _)) -->
    [ 'The world model does not agree with ~s'-[Words] ].
prolog:message(error(tskmstr(no_state_feature(State, N, Words)), _)) -->
    { (   feature_state_(State, free)
      ->  Other = 'taken (a part stands on or in it)'
      ;   Other = 'free'
      ),
      string_codes(S0, Words),
      (   string_concat("the ", S, S0)
      ->  true
      ;   S = S0
      )
    },
    [ 'there is no ~w ~w: each ~s is ~w'-[State, N, S, Other] ].
prolog:message(error(tskmstr(plural_reference(Words)), _)) -->
    [ '~s: several parts cannot be meant here (none in the cell, a \c
       second plural in the command, a condition or teach mode); name \c
       each part'-[Words] ].
prolog:message(error(tskmstr(not_two(Words, N)), _)) -->
    [ '"both" needs two of ~s: there are ~w'-[Words, N] ].
prolog:message(error(tskmstr(one_part_many_goals(Part, Type)), _)) -->
    [ 'The one ~w cannot go to each ~w: name one ~w as its goal'-
      [Part, Type, Type] ].
prolog:message(error(tskmstr(not_respectively(Words, N, NGoals)), _)) -->
    [ '~w goals for ~s, one for each in order, but there are ~w'-
      [NGoals, Words, N] ].
prolog:message(error(tskmstr(ordinal_short(O, K, State, Words, Have)),
                     _)) -->
    { (   O == last
      ->  Which = 'last'
      ;   O =:= 1
      ->  Which = 'first'
      ;   format(atom(Which), 'from number ~w the', [O])
      ),
      (   State == none
      ->  SW = ''
      ;   atom_concat(State, ' ', SW)
      )
    },
    [ 'the ~w ~w ~wones of ~s are asked for, but there are ~w'-
      [Which, K, SW, Words, Have] ].
prolog:message(error(tskmstr(no_other_feature(N, Words)), _)) -->
    [ 'No ~w is left for ~s: each one that fits is chosen earlier in \c
       this command or holds the part it is near'-[N, Words] ].
prolog:message(error(tskmstr(not_respectively_parts(NParts, Type, N)),
                     _)) -->
    [ '~w parts, one to each ~w in order, but there are ~w of them'-
      [NParts, Type, N] ].
prolog:message(error(tskmstr(no_ordinal(K, Words)), _)) -->
    [ 'There is no number ~w of ~s'-[K, Words] ].
prolog:message(error(tskmstr(no_free_instance(Words)), _)) -->
    [ 'No free one of ~s: every one is held or already used'-[Words] ].
prolog:message(error(tskmstr(no_other(Words)), _)) -->
    [ 'There is no other of ~s'-[Words] ].
prolog:message(error(tskmstr(frame_unclear(Words)), _)) -->
    [ 'Meaning unclear: no reading of ~s was accepted'-[Words] ].

/*  The arc graph of TSKMSTR's world model (thesis 5.6.1): the world
    value, its index, the breadth-first search and the paths it finds.

    Nodes are feature/part pairs node(Feature, Part); arcs are

        arc(Node1, Flag1, t(Label, HT), Flag2, Node2)

    where HT is the location of Node2 in Node1's coordinates and Flag1 is
    the thesis's Node1 F Node2: `fixed` when Node2 moves with Node1 (Node2
    depends on Node1), `unfixed` when a motion of Node1 leaves Node2 where
    it is.  Flag2 is Node2 F Node1.  At most one arc joins two nodes.

    The world model is a value, world(Arcs, Index, Data): every operation
    makes a new world and leaves the old one intact.  Data is what the
    world model keeps beside its arcs (world_state.pl); this module only
    carries it.
*/
:- module(world_graph,
          [ arcs_world/3,           % +Arcs, +Data, -World
            world_data/2,           % +World, -Data
            world_set_data/3,       % +World0, +Data, -World
            must_be_world/1,        % @World
            world_node/2,           % +World, ?Node
            world_arc/2,            % +World, ?Arc
            world_arcs/2,           % +World, -Arcs
            world_arcs_key/4,       % +World, +Node1, +Node2, -Key
            world_arc_between/4,    % +World, +Node1, +Node2, -Arc
            world_node_arcs/3,      % +World, +Node, -Arcs
            world_part_arcs/3,      % +World, +Part, -Arcs
            world_update_arcs/4,    % +World0, +Remove, +Add, -World
            world_path/4,           % +World, +From, +To, -Steps
            world_locate/4,         % +World, +From, +To, -HT
            world_locations/4,      % +World, +From, +Nodes, -HTs
            world_location/3,       % +World, +Node, -HT
            steps_ht/2,             % +Steps, -HT
            world_fixed_reach/4,    % +World, +Start, +Except, -Reach
            reach_path/3,           % +Reach, +Node, -Steps
            reach_includes/2,       % +Reach, +Node
            reach_boundary/2,       % +Reach, -Arcs
            node_words/2            % +Node, -Words
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module('../kinematics').

/** <module> The affixment graph: arcs, index, search

The graph part of the world model (doc/world.md, "The arc graph").
world_state.pl adds what the world knows beside its arcs, world_build.pl
makes the arcs of a cell, world_tool.pl the tool assembly and affixment,
world_sighting.pl the arcs of a part vision saw; world.pl loads them all.

Every predicate that takes a world model raises instantiation_error for
an unbound one and type_error(world, W) for anything that is not one.
*/

%!  arcs_world(+Arcs, +Data, -World) is det.
%
%   A world model holding exactly Arcs (and node(world, world)), with
%   Data beside them (carried, never looked at here).
%
%   @error type_error(list, Arcs)
%   @error type_error(arc, A) for a term that is not an arc/5.
%   @error domain_error(affixment_flag, F) for a flag other than fixed
%          or unfixed.
%   @error domain_error(arc_between_two_frames, A) for an arc from a
%          node to itself.

arcs_world(Arcs, Data, World) :-
    must_be(list, Arcs),
    maplist(check_arc_, Arcs),
    foldl(put_arc_, Arcs, t, ArcSet),
    make_world_(ArcSet, Data, World).

%!  world_data(+World, -Data) is det.
%!  world_set_data(+World0, +Data, -World) is det.
%
%   The data World carries beside its arcs, and World0 with other data
%   (the same arcs, the same index).
%   @error type_error(world, W) if World is not a world model

world_data(World, Data) :-
    must_be_world(World),
    World = world(_, _, Data).

world_set_data(World0, Data, world(Set, Index, Data)) :-
    must_be_world(World0),
    World0 = world(Set, Index, _).

%!  must_be_world(@World) is det.
%
%   A world model is the term world(Arcs, Index, Data); anything else
%   given for one is an error, never a silent failure.
%   @error instantiation_error, type_error(world, World)

must_be_world(World) :-
    (   compound(World),
        World = world(_, _, _)
    ->  true
    ;   must_be(nonvar, World),
        type_error(world, World)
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

% The index that makes a query linear: every node and every arc gets a
% number; Slots is a compound whose argument I is n(Node, Adjacency) for
% node I, Adjacency lists a(J, Dir, K) for arc number K to node J, Dir
% being fwd when node I is the arc's Node1, and argument K of ArcsT is
% the arc.  arg/3 reaches a node or an arc in constant time, and the
% search walks only the small adjacency terms (the transforms are looked
% at only along the path found).
% Dead counts the slots of nodes and arcs an update took out
% (update_index_/6); make_world_/3 leaves none.
make_world_(ArcSet, Data,
            world(ArcSet, index(Ids, Slots, ArcsT, 0), Data)) :-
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
    must_be_world(World),
    World = world(_, index(Ids, _, _, _), _),
    (   ground(Node)
    ->  get_assoc(Node, Ids, _)
    ;   gen_assoc(Node, Ids, _)
    ).

%!  world_arc(+World, ?Arc) is nondet.
%   Arc is an arc of World.
%   @error type_error(world, W) if World is not a world model
world_arc(World, Arc) :-
    must_be_world(World),
    World = world(Set, _, _),
    gen_assoc(_, Set, Arc).

%!  world_arcs(+World, -Arcs) is det.
%   Arcs are the arcs of World, in a fixed order (by their two nodes),
%   the solutions of world_arc/2 in one list.
%   @error type_error(world, W) if World is not a world model
world_arcs(World, Arcs) :-
    must_be_world(World),
    World = world(Set, _, _),
    assoc_to_values(Set, Arcs).

%!  world_arcs_key(+World, +Node1, +Node2, -Key) is det.
%
%   A term that stands for World's arcs with the transform of the arc
%   between Node1 and Node2 left out (the arm's T6, for a memo of what
%   does not depend on it): two worlds with == Keys have the same arcs
%   but for that transform.  Keys are the worlds' arc sets (their trees)
%   with that arc's transform replaced by the atom `masked`, so a world
%   made from another by replacing that arc alone (world_update_arcs/4)
%   has the same Key, compared in a few steps (the rest of the trees is
%   shared); equal arcs in a set of another shape give another Key (a
%   memo then misses, it is never wrong).  Key is World's arc set when
%   no arc joins the two nodes.
%   @error type_error(world, W) if World is not a world model

world_arcs_key(World, N1, N2, Key) :-
    must_be_world(World),
    World = world(Set, _, _),
    pair_key_(N1, N2, K),
    (   get_assoc(K, Set, arc(A1, F1, t(L, _), F2, A2))
    ->  put_assoc(K, Set, arc(A1, F1, t(L, masked), F2, A2), Key)
    ;   Key = Set
    ).

%!  world_arc_between(+World, +Node1, +Node2, -Arc) is semidet.
%   Arc is the arc joining Node1 and Node2, in whichever direction it
%   was made.
%   @error type_error(world, W) if World is not a world model
world_arc_between(World, N1, N2, Arc) :-
    must_be_world(World),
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
    must_be_world(World0),
    World0 = world(Set0, Index0, Data),
    (   is_list(Remove),
        is_list(Add)
    ->  true
    ;   must_be(list, Remove),
        must_be(list, Add)
    ),
    maplist(check_arc_, Add),
    (   Remove == [],
        Add == []
    ->  World = World0                  % the same arcs: the same index
    ;   Remove == [],
        Add = [Arc],
        replaced_arc_(Set0, Index0, Arc, Set, Index)
    ->  World = world(Set, Index, Data)
    ;   foldl(del_arc_, Remove, Set0, Set1),
        foldl(put_arc_, Add, Set1, Set),
        update_index_(Set0, Set, Remove, Add, Index0, Index),
        (   Index = index(_, _, _, Dead),
            Dead =< 32
        ->  World = world(Set, Index, Data)
        ;   make_world_(Set, Data, World)
        )
    ).

% replaced_arc_(+Set0, +Index0, +Arc, -Set, -Index): Arc replaces the
% arc between the same two nodes, made from the same Node1 (the arm's
% T6 arc after a motion): the index update_index_/6 makes of it, made
% directly (the arc keeps its number and its place in both adjacencies;
% nothing else changes).  Fails for an arc new to the world or one
% whose direction changes.
replaced_arc_(Set0, Index0, Arc, Set, Index) :-
    arc_key_(Arc, Key),
    get_assoc(Key, Set0, A0),
    arg(1, A0, M0),
    arg(1, Arc, M),
    M0 == M,
    put_assoc(Key, Set0, Arc, Set),
    Index0 = index(Ids, Slots, ArcsT0, Dead),
    (   A0 == Arc
    ->  ArcsT = ArcsT0
    ;   old_arc_number_(A0, Slots, ix(Ids, _, _, t, _, _), _, _, K),
        compound_name_arguments(ArcsT0, Name, Args),
        compound_name_arguments(ArcsT, Name, Args),
        setarg(K, ArcsT, Arc),
        % (what world_fixed_reach/4 may take over: reach_kept_/7)
        b_setval(world_graph_replaced, x(ArcsT, ArcsT0, K))
    ),
    Index = index(Ids, Slots, ArcsT, Dead).

% The index of Set made from the index of Set0 (update_index_/6): only
% the arcs of Remove and Add are looked at.  An arc new to the world
% gets the next arc number, a node new to the world the next node
% number (an empty adjacency at first); an arc that replaces one
% between the same two nodes keeps its number (its direction flipped
% in the adjacency when it changed); a removed arc leaves the
% adjacency of its two nodes, and a node left without arcs leaves the
% node numbers (except the world), their slots staying behind, dead
% (nothing leads to them).  Each node's adjacency stays in the order
% of its arcs' keys, the order make_world_/3 gives it, so every search
% visits the nodes in the same order, and finds the same paths, as
% on the index make_world_/3 would make of Set.  Once more than 32
% slots are dead the index is made anew (world_update_arcs/4).
update_index_(Set0, Set, Remove, Add, Index0, Index) :-
    maplist(arc_key_, Remove, KR),
    maplist(arc_key_, Add, KA),
    append(KR, KA, Ks0),
    sort(Ks0, Ks),
    Index0 = index(Ids0, Slots0, ArcsT0, Dead0),
    functor(Slots0, _, NS0),
    functor(ArcsT0, _, NA0),
    IX0 = ix(Ids0, NS0, NA0, t, t, Dead0),
    foldl(touch_key_(Set0, Set, Slots0, ArcsT0), Ks, IX0, IX),
    IX = ix(Ids, NS, NA, SM, AM, Dead),
    args_now_(Slots0, s, NS, SM, Slots),
    args_now_(ArcsT0, arcs, NA, AM, ArcsT),
    Index = index(Ids, Slots, ArcsT, Dead).

% args_now_(+T0, +Name, +N, +Mods, -T): T is Name/N whose I-th argument
% is Mods' value at I, else T0's I-th (slot_now_/4 and arc_now_/4 for
% every I from 1 to N).  Mods' keys are the numbers of the slots or arcs
% changed, those above T0's arity the new ones (N0 + 1 .. N).  With no
% change T is T0; else T is a copy of T0's argument vector (=../2, the
% arguments shared) whose changed arguments are set on the copy.
args_now_(T0, Name, N, Mods, T) :-
    functor(T0, _, N0),
    (   Mods == t,
        N =:= N0
    ->  T = T0                          % nothing changed: T0 itself
    ;   T0 =.. [_|Args0],
        (   N =:= N0
        ->  Args = Args0
        ;   Extra is N - N0,
            length(New, Extra),
            append(Args0, New, Args)
        ),
        T =.. [Name|Args],              % a new term: setarg/3 on it
        assoc_to_list(Mods, Pairs),     % changes nothing else
        maplist(set_mod_(T), Pairs)
    ).

set_mod_(T, K-V) :-
    setarg(K, T, V).

% slot_now_(+Slots0, +SM, +I, -Slot), arc_now_(+ArcsT0, +AM, +K, -Arc):
% a slot or an arc as the update left it (SM, AM: assocs of the ones it
% made or changed).
slot_now_(Slots0, SM, I, Slot) :-
    (   get_assoc(I, SM, Slot0)
    ->  Slot = Slot0
    ;   arg(I, Slots0, Slot)
    ).

arc_now_(ArcsT0, AM, K, Arc) :-
    (   get_assoc(K, AM, Arc0)
    ->  Arc = Arc0
    ;   arg(K, ArcsT0, Arc)
    ).

% touch_key_(+Set0, +Set, +Slots0, +ArcsT0, +Key, +IX0, -IX): the index
% ix(Ids, NodeSlots, ArcSlots, SlotMods, ArcMods, Dead) after the arc
% between the two nodes of Key went from its arc in Set0 (or none) to
% its arc in Set (or none).
touch_key_(Set0, Set, Slots0, ArcsT0, Key, IX0, IX) :-
    (   get_assoc(Key, Set0, A0)
    ->  true
    ;   A0 = none
    ),
    (   get_assoc(Key, Set, A)
    ->  true
    ;   A = none
    ),
    (   A0 == A
    ->  IX = IX0
    ;   A0 == none
    ->  new_arc_(A, Slots0, ArcsT0, IX0, IX)
    ;   old_arc_number_(A0, Slots0, IX0, I1, I2, K),
        (   A == none
        ->  drop_arc_(I1, K, Slots0, IX0, IX1),
            drop_arc_(I2, K, Slots0, IX1, IX2),
            IX2 = ix(Ids, NS, NA, SM, AM, D),
            D1 is D + 1,
            IX = ix(Ids, NS, NA, SM, AM, D1)
        ;   IX0 = ix(Ids, NS, NA, SM0, AM0, D),
            put_assoc(K, AM0, A, AM),
            arg(1, A0, M0),
            arg(1, A, M),
            (   M0 == M
            ->  SM = SM0
            ;   flip_arc_(I1, K, Slots0, SM0, SM1),
                flip_arc_(I2, K, Slots0, SM1, SM)
            ),
            IX = ix(Ids, NS, NA, SM, AM, D)
        )
    ).

% The node numbers of an arc of the index and its arc number.
old_arc_number_(arc(N1, _, _, _, N2), Slots0, IX, I1, I2, K) :-
    IX = ix(Ids, _, _, SM, _, _),
    get_assoc(N1, Ids, I1),
    get_assoc(N2, Ids, I2),
    slot_now_(Slots0, SM, I1, n(_, Adj)),
    memberchk(a(I2, _, K), Adj).

new_arc_(A, Slots0, ArcsT0, IX0, IX) :-
    A = arc(N1, _, _, _, N2),
    node_number_(N1, I1, IX0, IX1),
    node_number_(N2, I2, IX1, IX2),
    IX2 = ix(Ids, NS, NA0, SM0, AM0, D),
    K is NA0 + 1,
    put_assoc(K, AM0, A, AM),
    arc_key_(A, Key),
    Arcs = arcs_of(ArcsT0, AM),
    add_adj_(I1, a(I2, fwd, K), Key, Arcs, Slots0, SM0, SM1),
    add_adj_(I2, a(I1, bwd, K), Key, Arcs, Slots0, SM1, SM),
    IX = ix(Ids, NS, K, SM, AM, D).

node_number_(N, I, IX0, IX) :-
    IX0 = ix(Ids0, NS0, NA, SM0, AM, D),
    (   get_assoc(N, Ids0, I0)
    ->  I = I0,
        IX = IX0
    ;   I is NS0 + 1,
        put_assoc(N, Ids0, I, Ids),
        put_assoc(I, SM0, n(N, []), SM),
        IX = ix(Ids, I, NA, SM, AM, D)
    ).

% The entry put into node I's adjacency before the first entry whose
% arc's key is above Key.
add_adj_(I, Entry, Key, Arcs, Slots0, SM0, SM) :-
    slot_now_(Slots0, SM0, I, n(N, Adj0)),
    insert_adj_(Adj0, Entry, Key, Arcs, Adj),
    put_assoc(I, SM0, n(N, Adj), SM).

insert_adj_([], E, _, _, [E]).
insert_adj_([E0|Es0], E, Key, Arcs, Es) :-
    E0 = a(_, _, K0),
    Arcs = arcs_of(ArcsT0, AM),
    arc_now_(ArcsT0, AM, K0, A0),
    arc_key_(A0, Key0),
    (   Key0 @> Key
    ->  Es = [E, E0|Es0]
    ;   Es = [E0|Es1],
        insert_adj_(Es0, E, Key, Arcs, Es1)
    ).

% Arc K taken out of node I's adjacency; a node left without arcs (not
% the world) leaves the node numbers, its slot dead.
drop_arc_(I, K, Slots0, IX0, IX) :-
    IX0 = ix(Ids0, NS, NA, SM0, AM, D0),
    slot_now_(Slots0, SM0, I, n(N, Adj0)),
    exclude(arc_entry_(K), Adj0, Adj),
    put_assoc(I, SM0, n(N, Adj), SM),
    (   Adj == [],
        N \== node(world, world)
    ->  del_assoc(N, Ids0, _, Ids),
        D is D0 + 1
    ;   Ids = Ids0,
        D = D0
    ),
    IX = ix(Ids, NS, NA, SM, AM, D).

arc_entry_(K, a(_, _, K1)) :-
    K1 =:= K.

flip_arc_(I, K, Slots0, SM0, SM) :-
    slot_now_(Slots0, SM0, I, n(N, Adj0)),
    maplist(flip_entry_(K), Adj0, Adj),
    put_assoc(I, SM0, n(N, Adj), SM).

flip_entry_(K, a(J, Dir0, K1), a(J, Dir, K1)) :-
    (   K1 =:= K
    ->  flip_dir_(Dir0, Dir)
    ;   Dir = Dir0
    ).

flip_dir_(fwd, bwd).
flip_dir_(bwd, fwd).

del_arc_(Arc, S0, S) :-
    arc_key_(Arc, K),
    (   del_assoc(K, S0, _, S1)
    ->  S = S1
    ;   S = S0
    ).

%!  world_node_arcs(+World, +Node, -Arcs) is det.
%   The arcs at Node, in the order of the index ([] for a node World
%   does not have).
%   @error type_error(world, W) if World is not a world model
world_node_arcs(World, Node, Arcs) :-
    must_be_world(World),
    World = world(_, index(Ids, Slots, ArcsT, _), _),
    (   get_assoc(Node, Ids, I)
    ->  arg(I, Slots, n(_, Adj)),
        findall(A, ( member(a(_, _, K), Adj), arg(K, ArcsT, A) ), Arcs)
    ;   Arcs = []
    ).

%!  world_part_arcs(+World, +Part, -Arcs) is det.
%   The arcs with a frame of Part (a node node(_, Part)) at one end or
%   both, each once, in the order of world_arcs/2: the arcs of World
%   that world_arcs/2 gives and member/2 would find there, found
%   through the index (the adjacency of Part's nodes) without walking
%   the others.  [] for a part World has no frame of.
%   @error type_error(world, W) if World is not a world model
world_part_arcs(World, Part, Arcs) :-
    must_be_world(World),
    World = world(_, index(_, Slots, ArcsT, _), _),
    Slots =.. [_|Ns],
    part_slots_arcs_(Ns, Part, ArcsT, Pairs0, []),
    sort(Pairs0, Pairs),                % the order of the arc set's keys
    pairs_values(Pairs, Arcs).          % (an arc inside Part once)

% The Key-Arc pairs of the arcs at the slots of Part's nodes (a dead
% slot has no arcs left).
part_slots_arcs_([], _, _, Ps, Ps).
part_slots_arcs_([n(node(_, P), Adj)|Ns], Part, ArcsT, Ps0, Ps) :-
    (   P == Part
    ->  adj_pairs_(Adj, ArcsT, Ps0, Ps1)
    ;   Ps1 = Ps0
    ),
    part_slots_arcs_(Ns, Part, ArcsT, Ps1, Ps).

adj_pairs_([], _, Ps, Ps).
adj_pairs_([a(_, _, K)|Adj], ArcsT, [Key-A|Ps0], Ps) :-
    arg(K, ArcsT, A),
    arc_key_(A, Key),
    adj_pairs_(Adj, ArcsT, Ps0, Ps).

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
    must_be_world(World),
    World = world(_, index(Ids, Slots, ArcsT, _), _),
    node_id_(Ids, From, S),
    node_id_(Ids, To, T),
    (   S =:= T
    ->  Steps = []
    ;   path_recent_(Slots, S, T, Marks0)
    ->  marks_path_(T, Marks0, ArcsT, [], Steps)
    ;   functor(Slots, _, N),
        functor(Marks, m, N),
        arg(S, Marks, start),
        bfs_([S|Q], Q, T, Slots, Marks)
    ->  path_remember_(Slots, S, T, Marks),
        marks_path_(T, Marks, ArcsT, [], Steps)
    ;   throw(error(tskmstr(no_path(From, To)), _))
    ).

% The search depends on the adjacency alone (Slots: the node numbers
% and, for each node, its arcs' numbers and directions), never on the
% arcs themselves: its marks (p(Prev, Dir, K) for each node reached)
% are the same for any world whose index has this very Slots term
% (same_term/2: a world made by replacing an arc in place, the arm's T6
% after a motion, keeps it; any other change of the adjacency makes a
% new one), and the path is followed back through that world's own
% arcs.  The last two searches are kept in a backtrackable global
% variable (b_setval/2: referred to, not copied, forgotten on
% backtracking).
path_recent_(Slots, S, T, Marks) :-
    nb_current(world_graph_paths, Recent),
    path_in_(Recent, Slots, S, T, Marks).

path_in_([p(Slots0, S0, T0, Marks0)|Recent], Slots, S, T, Marks) :-
    (   same_term(Slots0, Slots),
        S0 =:= S,
        T0 =:= T
    ->  Marks = Marks0
    ;   path_in_(Recent, Slots, S, T, Marks)
    ).

path_remember_(Slots, S, T, Marks) :-
    (   nb_current(world_graph_paths, [P|_])
    ->  Kept = [P]
    ;   Kept = []
    ),
    b_setval(world_graph_paths, [p(Slots, S, T, Marks)|Kept]).

node_id_(Ids, Node, I) :-
    (   ground(Node)                % (must_be(ground, Node) inline)
    ->  true
    ;   instantiation_error(Node)
    ),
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
    steps_ht_(Steps, HT).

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
    must_be_world(World).
world_locations(World, From, Nodes, HTs) :-
    must_be_world(World),
    must_be(list, Nodes),
    World = world(_, index(Ids, Slots, ArcsT, _), _),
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
        steps_ht_(Steps, HT)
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
    (   is_list(Steps)
    ->  true
    ;   must_be(list, Steps)
    ),
    steps_ht_(Steps, HT).

% (a path world_path/4 made: a list already)
steps_ht_(Steps, HT) :-
    steps_ht_(Steps, none, HT0),
    (   HT0 == none
    ->  ht_identity(HT)
    ;   HT = HT0
    ).

steps_ht_([], HT, HT).
steps_ht_([Step|Steps], Acc, HT) :-
    step_ht_(Step, Acc, Acc1),
    steps_ht_(Steps, Acc1, HT).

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


% ----------------------------------------------------------------------
% What depends on a frame: the reach along fixed flags (5.6.1; the tool
% assembly of world_tool.pl is the reach of the arm's last link).

%!  world_fixed_reach(+World, +Start, +Except, -Reach) is det.
%
%   Reach holds the frames that move when Start moves: those reached
%   from Start along arcs whose flag at the near end is fixed, never
%   through an arc whose label is in the list Except.  Reach is an
%   opaque term for reach_path/3, reach_includes/2 and reach_boundary/2;
%   it belongs to World (an update of World makes it stale).
%
%   @error tskmstr(unknown_frame(Start)) if Start is not in World.
%   @error type_error(list, Except)

world_fixed_reach(World, Start, Except, Reach) :-
    must_be_world(World),
    must_be(list, Except),
    World = world(_, index(Ids, Slots, ArcsT, _), _),
    node_id_(Ids, Start, S),
    (   reach_kept_(Ids, Slots, ArcsT, S, Except, Marks0, Reached0)
    ->  Reach = reach(Ids, Slots, Marks0, ArcsT, Reached0)
    ;   functor(Slots, _, N),
        functor(Marks, m, N),
        arg(S, Marks, start),
        reach_bfs_([S|Q], Q, Slots, ArcsT, Except, Marks),
        Reach = reach(Ids, Slots, Marks, ArcsT, [S|Q])
    ),
    b_setval(world_graph_reach, k(Ids, Slots, ArcsT, S, Except, Reach)).

% The search of the last reach depends on the adjacency (Slots, the
% node numbers Ids) and, of the arcs, only on their labels (one in
% Except is not followed) and their flags.  So it is the search of a
% world with the very same Ids and Slots terms (same_term/2) and the
% very same arcs, or arcs made from those by replacing one in place
% (replaced_arc_/5, the arm's T6 after a motion: world_graph_replaced)
% that the search treats as before: left out both times, or with the
% same flags and left out neither time.  The reach is then made of the
% search's marks and the world's own arcs.  (Backtrackable global
% variables, b_setval/2: referred to, not copied, forgotten on
% backtracking.)
reach_kept_(Ids, Slots, ArcsT, S, Except, Marks, Reached) :-
    nb_current(world_graph_reach,
               k(Ids0, Slots0, ArcsT0, S0, Except0,
                 reach(_, _, Marks, _, Reached))),
    same_term(Slots0, Slots),
    same_term(Ids0, Ids),
    S0 =:= S,
    Except0 == Except,
    (   same_term(ArcsT0, ArcsT)
    ->  true
    ;   nb_current(world_graph_replaced, x(ArcsT1, ArcsT2, K)),
        same_term(ArcsT1, ArcsT),
        same_term(ArcsT2, ArcsT0),
        arg(K, ArcsT, arc(_, F1, t(L1, _), F2, _)),
        arg(K, ArcsT0, arc(_, G1, t(L0, _), G2, _)),
        (   memberchk(L1, Except)
        ->  memberchk(L0, Except)
        ;   \+ memberchk(L0, Except),
            F1 == G1,
            F2 == G2
        )
    ).

% (the queue of the search, closed when it runs empty, is the list of
% the numbers of the nodes reached: reach_boundary/2 walks only them)

reach_bfs_(Queue, Tail, Slots, ArcsT, Except, Marks) :-
    (   Queue == Tail
    ->  Tail = []
    ;   Queue = [I|Queue1],
        arg(I, Slots, n(_, Adj)),
        reach_expand_(Adj, I, ArcsT, Except, Marks, Tail, Tail1),
        reach_bfs_(Queue1, Tail1, Slots, ArcsT, Except, Marks)
    ).

reach_expand_([], _, _, _, _, Tail, Tail).
reach_expand_([a(J, Dir, K)|Adj], I, ArcsT, Except, Marks, Tail, Tail1) :-
    arg(J, Marks, M),
    (   var(M),
        arg(K, ArcsT, arc(_, F1, t(Label, _), F2, _)),
        \+ memberchk(Label, Except),
        near_flag_(Dir, F1, F2, fixed)
    ->  M = p(I, Dir, K),
        Tail = [J|Tail0],
        reach_expand_(Adj, I, ArcsT, Except, Marks, Tail0, Tail1)
    ;   reach_expand_(Adj, I, ArcsT, Except, Marks, Tail, Tail1)
    ).

near_flag_(fwd, F1, _, F1).
near_flag_(bwd, _, F2, F2).

%!  reach_path(+Reach, +Node, -Steps) is semidet.
%
%   Steps is the path inside Reach from its start to Node, as
%   world_path/4 gives them; fails when Node is not in Reach.

reach_path(reach(Ids, _, Marks, ArcsT, _), Node, Steps) :-
    get_assoc(Node, Ids, I),
    arg(I, Marks, M),
    nonvar(M),
    marks_path_(I, Marks, ArcsT, [], Steps).

%!  reach_includes(+Reach, +Node) is semidet.
%   Node moves with the start of Reach.
reach_includes(reach(Ids, _, Marks, _, _), Node) :-
    get_assoc(Node, Ids, I),
    arg(I, Marks, M),
    nonvar(M).

%!  reach_boundary(+Reach, -Arcs) is det.
%
%   The arcs joining a frame in Reach to one outside it, sorted (the
%   arcs an isolation cuts).

reach_boundary(reach(_, Slots, Marks, ArcsT, Reached), Arcs) :-
    boundary_(Reached, Slots, Marks, ArcsT, Arcs0, []),
    sort(Arcs0, Arcs).

% The arcs from the reached nodes Is to a node not reached (a plain walk,
% the arcs themselves rather than findall/3's copies of them).
boundary_([], _, _, _, As, As).
boundary_([I|Is], Slots, Marks, ArcsT, As0, As) :-
    arg(I, Slots, n(_, Adj)),
    boundary_adj_(Adj, Marks, ArcsT, As0, As1),
    boundary_(Is, Slots, Marks, ArcsT, As1, As).

boundary_adj_([], _, _, As, As).
boundary_adj_([a(J, _, K)|Adj], Marks, ArcsT, As0, As) :-
    arg(J, Marks, M),
    (   var(M)
    ->  arg(K, ArcsT, Arc),
        As0 = [Arc|As1]
    ;   As1 = As0
    ),
    boundary_adj_(Adj, Marks, ArcsT, As1, As).

% ----------------------------------------------------------------------
% Messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(E), _)) -->
    graph_message_(E).

graph_message_(unknown_frame(node(F, P))) -->
    [ 'No frame ~p on ~p in the world model'-[F, P] ].
graph_message_(no_path(From, To)) -->
    { node_words(From, FW),
      node_words(To, TW)
    },
    [ 'Nothing connects ~w to ~w in the world model'-[FW, TW] ].

%!  node_words(+Node, -Words) is det.
%
%   A frame as the operator names it in a message, never a node(...)
%   term: `the bolt1` (node(P, P)), `the head of the bolt1`; any other
%   term as written.

node_words(Node, Words) :-
    (   Node = node(F, P), atom(F), atom(P)
    ->  (   F == P
        ->  format(atom(Words), 'the ~w', [P])
        ;   format(atom(Words), 'the ~w of the ~w', [F, P])
        )
    ;   format(atom(Words), '~p', [Node])
    ).

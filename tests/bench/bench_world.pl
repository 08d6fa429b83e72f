/*  Bench: location queries on generated assemblies (issue 5).

    An assembly of N nodes: parts of five frames each (the reference
    frame and four features), every part resting either on the table
    (through its world feature) or onto a feature of an earlier part,
    chosen by a fixed pseudo-random sequence, plus a few arcs that close
    cycles (parts resting on two others).  For each size the bench times
    world_location/3 from the world to a sample of frames (mean), and to
    the frame found last by the breadth-first search (worst case), and
    prints them beside the target (1 ms at 1,000 nodes, linear growth).
    For contrast it runs the thesis's list-append search (5.6.1) on the
    smaller sizes.

        swipl tests/bench/bench_world.pl
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/world').

:- initialization(main, main).

main :-
    format("== world model: location queries (target: <= 1 ms at 1,000 \c
            nodes, linear growth) ==~n"),
    format("~w~t~10|~w~t~22|~w~t~36|~w~t~50|~w~t~72|~w~n",
           [nodes, arcs, 'mean ms', 'worst ms', 'thesis ms (worst)',
            'inferences (worst)']),
    foldl(bench_size_, [100, 1000, 10000], none, _),
    format("linear growth means about 10x per row~n").

bench_size_(N, Prev, Worst-Inf) :-
    assembly_(N, World, Targets, Far),
    aggregate_all(count, world_arc(World, _), NArcs),
    world_nodes_count_(World, NNodes),
    time_queries_(World, Targets, Mean),
    time_queries_(World, [Far], Worst),
    inferences_(World, Far, Inf),
    (   N =< 1000
    ->  thesis_time_(World, Far, Thesis),
        format(atom(T), "~3f", [Thesis])
    ;   T = 'not run (quadratic)'
    ),
    format("~w~t~10|~w~t~22|~4f~t~36|~4f~t~50|~w~t~72|~D~n",
           [NNodes, NArcs, Mean, Worst, T, Inf]),
    (   Prev == none
    ->  true
    ;   Prev = Worst0-Inf0,
        Ratio is Worst / Worst0,
        IRatio is Inf / Inf0,
        format("   growth from the previous size (10x the nodes): time \c
                ~2fx, inferences ~2fx~n", [Ratio, IRatio])
    ),
    (   NNodes >= 900, NNodes =< 1100
    ->  (   Worst =< 1.0
        ->  format("   1,000 nodes: ~4f ms per query, target 1 ms: met~n",
                   [Worst])
        ;   format("   1,000 nodes: ~4f ms per query, target 1 ms: NOT \c
                    met~n", [Worst])
        )
    ;   true
    ).

world_nodes_count_(World, N) :-
    aggregate_all(count, world_node(World, _), N).

% ----------------------------------------------------------------------
% Generated assemblies

assembly_(N, World, Targets, Far) :-
    set_random(seed(5)),
    ht_rot(x, 180, On),
    parts_(1, 1, N, On, Arcss, Parts),
    append(Arcss, Arcs0),
    numlist(1, Parts, Ps),
    % cycles: every 20th part also rests on another part
    findall(arc(node(P, P), unfixed, t(on, On), fixed, node(f2, Q)),
            ( member(P, Ps), P > 20, P mod 20 =:= 0,
              Q is P - 1 - random(P - 1) ),
            Cycles),
    append(Arcs0, Cycles, Arcs),
    world_from_arcs(meta(none, [], [], [], [], 0), Arcs, World),
    findall(node(f3, P), ( between(1, 50, _), P is 1 + random(Parts) ),
            Targets),
    last_found_(World, Far).

% Parts until the graph has N nodes (the world node counts as one).
parts_(P, Nodes0, N, On, Arcss, Parts) :-
    (   Nodes0 >= N
    ->  Arcss = [],
        Parts is P - 1
    ;   part_arcs_(On, P, Arcs),
        Arcss = [Arcs|Rest],
        (   Arcs = [arc(node(world, world), _, _, _, _)|_]
        ->  Nodes is Nodes0 + 6
        ;   Nodes is Nodes0 + 5
        ),
        P1 is P + 1,
        parts_(P1, Nodes, N, On, Rest, Parts)
    ).

% Part P: its reference frame, four features, and its support: the table
% (a world feature) for the first parts and every seventh, else a feature
% of an earlier part.
part_arcs_(On, P, Arcs) :-
    findall(arc(node(P, P), fixed, t(feat(P, F), HT), fixed, node(F, P)),
            ( member(F-Z, [f1-1, f2-2, f3-3, f4-4]),
              ht_trans(Z, 0, -10, HT) ),
            Features),
    (   ( P =< 5 ; P mod 7 =:= 0 )
    ->  X is float(P),
        ht_trans(X, 0, 0, W),
        ht_identity(I),
        Support = [ arc(node(world, world), fixed, t(w(P), W), fixed,
                        node(w(P), world)),
                    arc(node(w(P), world), fixed, t(at, I), unfixed,
                        node(P, P)) ]
    ;   Q is 1 + random(P - 1),
        F is 1 + random(4),
        atom_concat(f, F, FName),
        Support = [ arc(node(P, P), unfixed, t(on, On), fixed,
                        node(FName, Q)) ]
    ),
    append(Support, Features, Arcs).

% The frame the search reaches last from the world: the worst case.  A
% plain breadth-first pass over the arcs, once per assembly.
last_found_(World, Far) :-
    adjacency_(World, Adj),
    W = node(world, world),
    list_to_assoc([W-x], Seen),
    levels_([W], Adj, Seen, Far).

levels_(Level, Adj, Seen0, Far) :-
    findall(M, ( member(N, Level),
                 get_assoc(N, Adj, Ns),
                 member(M, Ns),
                 \+ get_assoc(M, Seen0, _) ), Next0),
    sort(Next0, Next),
    (   Next == []
    ->  last(Level, Far)
    ;   foldl([M, S0, S]>>put_assoc(M, S0, x, S), Next, Seen0, Seen),
        levels_(Next, Adj, Seen, Far)
    ).

adjacency_(World, Adj) :-
    findall(N-M, ( world_arc(World, arc(N1, _, _, _, N2)),
                   ( N = N1, M = N2 ; N = N2, M = N1 ) ), Pairs),
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Groups),
    list_to_assoc(Groups, Adj).

% ----------------------------------------------------------------------
% Timing

time_queries_(World, Targets, MeanMs) :-
    length(Targets, NT),
    Rounds is max(20, 500 // NT),
    garbage_collect,
    statistics(cputime, T0),
    forall(between(1, Rounds, _),
           forall(member(T, Targets),
                  world_location(World, T, _))),
    statistics(cputime, T1),
    MeanMs is (T1 - T0) * 1000 / (Rounds * NT).

% Inferences of one worst-case query: independent of the machine and of
% garbage collection, so the clearest measure of growth.
inferences_(World, Target, Inf) :-
    statistics(inferences, I0),
    world_location(World, Target, _),
    statistics(inferences, I1),
    Inf is I1 - I0.

% ----------------------------------------------------------------------
% The thesis's breadth-first search (5.6.1), for contrast only: a list of
% paths, expanded paths appended at the end, no node revisited on a path.

thesis_time_(World, Target, Ms) :-
    adjacency_(World, Adj),
    statistics(cputime, T0),
    thesis_bfs_(Target, [[node(world, world)]], Adj, _),
    statistics(cputime, T1),
    Ms is (T1 - T0) * 1000.

thesis_bfs_(End, [[End|P]|_], _, [End|P]) :- !.
thesis_bfs_(End, [[N|P]|Others], Adj, S) :-
    (   get_assoc(N, Adj, Ns)
    ->  true
    ;   Ns = []
    ),
    findall([M, N|P], ( member(M, Ns), \+ memberchk(M, [N|P]) ), New),
    append(Others, New, Paths),
    thesis_bfs_(End, Paths, Adj, S).

/*  The tool of TSKMSTR's world model (thesis 5.6.1): the tool assembly,
    isolate_tool, and affixment (affix / unfix, table 5.5).
*/
:- module(world_tool,
          [ world_tool_assembly/2,  % +World, -Assembly
            world_tool_path/3,      % +Assembly, +Node, -Steps
            world_isolate_tool/2,   % +World0, -World
            world_isolate_tool/3,   % +World0, +Assembly, -World
            world_affix/4,          % +World0, +Holder, +Held, -World
            world_unfix/4           % +World0, +Holder, +Held, -World
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(world_graph).
:- use_module(world_build, [world_feature_arcs/5]).

/** <module> The tool assembly and affixment

What moves when the arm moves, how a motion cuts it loose from the rest
of the world first, and how `affix` and `unfix` change what goes with
what (doc/world.md, "The tool").
*/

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

world_tool_assembly(World, Assembly) :-
    (   nb_current(world_tool_last, W-A),
        same_term(W, World)
    ->  Assembly = A
    ;   world_tool_assembly_(World, Assembly),
        b_setval(world_tool_last, World-Assembly)
    ).

% The assembly of the world last asked about is kept, by the world term
% itself (same_term/2), in a backtrackable global variable (b_setval/2:
% referred to, not copied, forgotten on backtracking): a motion's plan
% asks for it of its start more than once (the frame carried, the
% depart from a grasp).  (World terms are never changed in place.)
world_tool_assembly_(World, assembly(Reach)) :-
    world_fixed_reach(World, node(t6, robot), ['T6'], Reach),
    (   reach_path(Reach, node(world, world), Steps)
    ->  world_entry_(Steps, Node),
        throw(error(tskmstr(fixed_to_world(Node)), _))
    ;   true
    ).

% The last frame of a part (not a world feature) before the world on the
% path from the tool: the part that is fixed to the world.
world_entry_(Steps, Node) :-
    foldl(step_from_, Steps, [], Froms),
    member(Node, Froms),
    Node = node(_, P),
    P \== world,
    !.

step_from_(fwd(arc(N1, _, _, _, _)), Ns, [N1|Ns]).
step_from_(bwd(arc(_, _, _, _, N2)), Ns, [N2|Ns]).

%!  world_tool_path(+Assembly, +Node, -Steps) is semidet.
%
%   Steps is the path inside the tool assembly from the last link to
%   Node; fails when Node is not part of the assembly (not carried).
%
%   @error type_error(tool_assembly, A) if Assembly is not one made by
%          world_tool_assembly/2

world_tool_path(Assembly, Node, Steps) :-
    (   compound(Assembly),
        Assembly = assembly(Reach)
    ->  true
    ;   must_be(nonvar, Assembly),
        type_error(tool_assembly, Assembly)
    ),
    reach_path(Reach, Node, Steps).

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

%!  world_isolate_tool(+World0, +Assembly, -World) is det.
%
%   As world_isolate_tool/2, Assembly being World0's tool assembly
%   (world_tool_assembly/2 of World0, made already): the assembly is
%   not searched for again.
%
%   @error type_error(tool_assembly, A) if Assembly is not one made by
%          world_tool_assembly/2

world_isolate_tool(World0, Assembly, World) :-
    (   Assembly = assembly(_)
    ->  isolate_(World0, Assembly, World)
    ;   must_be(nonvar, Assembly),
        type_error(tool_assembly, Assembly)
    ).

isolate_(World0, assembly(Reach), World) :-
    reach_boundary(Reach, Cut0),
    exclude(t6_arc_, Cut0, Cut),
    (   Cut == []
    ->  World = World0              % nothing to cut: no arc, no anchor
    ;   isolate_cut_(World0, Reach, Cut, World)
    ).

isolate_cut_(World0, Reach, Cut, World) :-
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
                 \+ reach_includes(Reach, N) ),
            Outside0),
    sort(Outside0, Outside),
    foldl(anchor_if_adrift_(World0), Outside, World1, World).

t6_arc_(arc(_, _, t('T6', _), _, _)).

% A part left connected to neither the world nor the tool (released, or
% left behind by an unfixed arc) stays where it was: it is linked to the
% world through a world feature w(Part) at its last location, as a part
% seen on the table is.  (The thesis would lose it and ask vision.)
% (The path is looked for in the condition of an if-then-else, not under
% \+, so the search kept by world_path/4 is not undone: the move's own
% search for the target in World1 finds it.)
anchor_if_adrift_(World0, N, World1, World) :-
    (   world_node(World1, N),
        N = node(_, P),
        P \== world
    ->  (   catch(world_path(World1, node(world, world), N, _),
                  error(tskmstr(no_path(_, _)), _), fail)
        ->  World = World1
        ;   (   world_node(World1, node(P, P))
            ->  Ref = node(P, P)
            ;   Ref = N
            ),
            world_location(World0, Ref, W),
            world_feature_arcs(P, Ref, W, unfixed, Arcs),
            world_update_arcs(World1, [], Arcs, World)
        )
    ;   World = World1
    ).

temporary_feature_(node(F, world)) :-
    (   F = w(_)
    ;   F = xyzrpy(_, _, _, _, _, _)
    ),
    !.

% The one arc left at node N once the arcs Cut are gone, when there is
% exactly one (the arc that holds it to the world).
last_arc_after_(World, N, Cut, Arc) :-
    world_node_arcs(World, N, Arcs),
    exclude(in_cut_(Cut), Arcs, [Arc]).

in_cut_(Cut, Arc) :-
    memberchk(Arc, Cut).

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
    must_be_world(World0),
    must_be(ground, Holder),
    must_be(ground, Held),
    known_frame_(World0, Holder),
    known_frame_(World0, Held),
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

known_frame_(World, Node) :-
    (   world_node(World, Node)
    ->  true
    ;   throw(error(tskmstr(unknown_frame(Node)), _))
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
% Messages

:- multifile prolog:message//1.

prolog:message(error(tskmstr(E), _)) -->
    tool_message_(E).

tool_message_(fixed_to_world(Node)) -->
    { node_words(Node, W) },
    [ '~w is fixed to the world: the arm cannot move it'-[W] ].
tool_message_(not_affixed(Holder, Held)) -->
    { node_words(Holder, HW),
      node_words(Held, DW)
    },
    [ '~w is not attached to ~w'-[HW, DW] ].

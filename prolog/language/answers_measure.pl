/*  Answers that measure (issue 13, section 3): dimensions, distances,
    nearest and farthest, what is straight below or above a frame, and
    the arm's reach, from the world model, the object library and the
    robot description.  Pure: nothing is sent to any device.

    answers.pl resolves a question's frames to world nodes and calls
    these; lengths are said in inches (the find report's units) with
    millimetres beside.
*/
:- module(answers_measure,
          [ measure_lines/4,           % +World, +Dim, +Nodes, -Lines
            distance_lines/4,          % +World, +Nodes1, +Nodes2, -Lines
            apart_lines/3,             % +World, +Nodes, -Lines
            nearest_lines/5,           % +World, +Way, +Cands, +Nodes, -Lines
            straight_lines/5,          % +World, +Held, +Dir, +Nodes,
                                       % -Lines
            reach_lines/3,             % +World, +Nodes, -Lines
            reach_pose_lines/3,        % +World, +Pose, -Lines
            arm_reach_lines/2,         % +World, -Lines
            length_words/2             % +Mm, -Text
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module('../world/world').
:- use_module('../world/taskeq', [world_move/4]).
:- use_module('../kinematics').
:- use_module(templates_tool, [message_text/2]).
:- use_module(wording, [capitalised/2]).

/** <module> Measuring answers

Nodes are world nodes node(Frame, Part) (node(P, P) a part's own frame,
on its bottom; node(gripper, gripper) the gripper frame between the
fingertips; node(world, world) the table).  Dim is height, length,
width, size or far (how far X is from the robot base and the gripper).
Way is min (closer, nearest) or max (farther, farthest).  Dir is below
or above.
*/

%!  length_words(+Mm, -Text) is det.
%
%   "0.31 in (8 mm)": inches with two decimals, millimetres beside (one
%   decimal when not whole).

length_words(Mm, Text) :-
    In is Mm / 25.4,
    mm_words_(Mm, MW),
    format(string(Text), "~2f in (~s mm)", [In, MW]).

mm_words_(Mm, W) :-
    R is round(Mm * 10) / 10,
    (   R =:= round(R)
    ->  I is round(R),
        format(string(W), "~d", [I])
    ;   format(string(W), "~1f", [R])
    ).

% ---------------------------------------------------------------- dimensions

%!  measure_lines(+World, +Dim, +Nodes, -Lines) is det.
%
%   How tall (long, wide, big) each of Nodes is: a part from its height
%   and silhouette in the object library, with where its top is; a
%   feature or the gripper, its height above the table; far: its
%   distance from the robot base and from the gripper.

measure_lines(W, Dim, Nodes, Lines) :-
    foldl(measure_node_(W, Dim), Nodes, Lines, []).

measure_node_(W, far, Node, [L|Ls], Ls) :-
    !,
    node_words_(Node, Words),
    capitalised(Words, Cap),
    node_point_(W, Node, P),
    point_distance_(P, v(0, 0, 0), DB),
    length_words(DB, BW),
    (   Node == node(gripper, gripper)
    ->  format(string(L), "~s is ~s from the robot base (the gripper \c
                           frame, between the fingertips).", [Cap, BW])
    ;   node_point_(W, node(gripper, gripper), G),
        point_distance_(P, G, DG),
        length_words(DG, GW),
        frame_words_(Node, FW),
        format(string(L), "~s is ~s from the robot base and ~s from the \c
                           gripper (~s).", [Cap, BW, GW, FW])
    ).
measure_node_(W, Dim, node(P, P), [L|Ls], Ls) :-
    world_part_type(W, P, T),
    !,
    world_object_type(W, T, Props),
    option(height(H), Props),
    option(silhouette(Shapes), Props),
    part_top_z_(W, P, H, Top),
    world_table_z(W, TZ),
    TopAbove is Top - TZ,
    length_words(TopAbove, TopW),
    length_words(H, HW),
    extents_(Shapes, Long, Wide, Round),
    (   Dim == height
    ->  format(string(L), "The ~w is ~s tall; its top is ~s above the \c
                           table.", [P, HW, TopW])
    ;   Round == true, memberchk(Dim, [length, width])
    ->  length_words(Long, DW),
        format(string(L), "The ~w is round: ~s across.", [P, DW])
    ;   Dim == length
    ->  length_words(Long, LW),
        format(string(L), "The ~w is ~s long.", [P, LW])
    ;   Dim == width
    ->  length_words(Wide, WW),
        format(string(L), "The ~w is ~s wide.", [P, WW])
    ;   maplist(inches_, [Long, Wide, H], [LI, WI, HI]),
        maplist(mm_words_, [Long, Wide, H], [LM, WM, HM]),
        format(string(L), "The ~w is ~2f in long, ~2f in wide and ~2f in \c
                           tall (~s x ~s x ~s mm).",
               [P, LI, WI, HI, LM, WM, HM])
    ).
measure_node_(W, Dim, node(world, world), [L|Ls], Ls) :-
    !,
    world_table_z(W, TZ),
    length_words(TZ, ZW),
    (   Dim == height
    ->  format(string(L), "The table top is at height ~s: heights are \c
                           measured from it.", [ZW])
    ;   L = "The table is the floor of the cell: I know its top, not its \c
             size."
    ).
measure_node_(W, Dim, Node, [L|Ls], Ls) :-
    node_words_(Node, Words),
    capitalised(Words, Cap),
    node_point_(W, Node, v(_, _, Z)),
    world_table_z(W, TZ),
    Above is Z - TZ,
    length_words(Above, AW),
    (   Node == node(gripper, gripper), Dim \== height
    ->  world_robot(W, Robot),
        robot_property(Robot, gripper_box(box(X0, Y0, Z0, X1, Y1, Z1), _)),
        Lz is Z1 - Z0, Wx is X1 - X0, Dy is Y1 - Y0,
        maplist(length_words, [Lz, Wx, Dy], [LzW, WxW, DyW]),
        format(string(L), "The gripper is ~s long from the flange to the \c
                           fingertips, ~s wide with its fingers open and \c
                           ~s deep.", [LzW, WxW, DyW])
    ;   Dim == height
    ->  format(string(L), "~s is ~s above the table.", [Cap, AW])
    ;   format(string(L), "~s is a frame, not a part: it has no size; \c
                           it is ~s above the table.", [Cap, AW])
    ).

inches_(Mm, In) :-
    In is Mm / 25.4.

% extents_(+Shapes, -Long, -Wide, -Round): the silhouette's extent along
% its longer and its shorter side (its bounding box in the part's
% frame; holes left out); Round when it is one circle.
extents_(Shapes, Long, Wide, Round) :-
    exclude([S]>>( S = hole(_) ), Shapes, Solid),
    (   Solid = [circle(_, _, _)]
    ->  Round = true
    ;   Round = false
    ),
    foldl(shape_box_, Solid, none, box(X0, Y0, X1, Y1)),
    Dx is X1 - X0,
    Dy is Y1 - Y0,
    Long is max(Dx, Dy),
    Wide is min(Dx, Dy).

shape_box_(S, B0, B) :-
    shape_points_(S, Ps),
    foldl(box_add_, Ps, B0, B).

box_add_(X-Y, none, box(X, Y, X, Y)) :- !.
box_add_(X-Y, box(X0, Y0, X1, Y1), box(A0, B0, A1, B1)) :-
    A0 is min(X0, X), B0 is min(Y0, Y),
    A1 is max(X1, X), B1 is max(Y1, Y).

shape_points_(circle(X, Y, R), [X0-Y0, X1-Y1]) :-
    X0 is X - R, Y0 is Y - R, X1 is X + R, Y1 is Y + R.
shape_points_(rect(Cx, Cy, W, H, Deg), Ps) :-
    C is cos(Deg * pi / 180), S is sin(Deg * pi / 180),
    Hw is W / 2, Hh is H / 2,
    findall(Px-Py, ( member(A-B, [(-Hw)-(-Hh), Hw-(-Hh), Hw-Hh, (-Hw)-Hh]),
                     Px is Cx + A * C - B * S,
                     Py is Cy + A * S + B * C ),
            Ps).
shape_points_(polygon(Ps), Ps).

% The z of a part's top: its frame's point (0, 0, -H) (the frame is on
% its bottom, z out of it).
part_top_z_(W, P, H, Top) :-
    world_location(W, node(P, P), HT),
    NH is -H,
    ht_apply(HT, v(0, 0, NH), v(_, _, Z1)),
    ht_apply(HT, v(0, 0, 0), v(_, _, Z0)),
    Top is max(Z0, Z1).

% ---------------------------------------------------------------- distances

%!  distance_lines(+World, +Nodes1, +Nodes2, -Lines) is det.
%
%   The distance between each node of Nodes1 and each of Nodes2 (their
%   frames' origins; the table: the height above its top), across the
%   table and in height.

distance_lines(W, Ns1, Ns2, Lines) :-
    findall(L, ( member(N1, Ns1),
                 member(N2, Ns2),
                 N1 \== N2,
                 pair_line_(W, N1, N2, L) ),
            Lines0),
    (   Lines0 == []
    ->  Lines = ["That is one and the same frame: 0 in apart."]
    ;   Lines = Lines0
    ).

pair_line_(W, N1, N2, L) :-
    (   N2 == node(world, world)
    ->  table_line_(W, N1, L)
    ;   N1 == node(world, world)
    ->  table_line_(W, N2, L)
    ;   node_point_(W, N1, P1),
        node_point_(W, N2, P2),
        point_distance_(P1, P2, D),
        P1 = v(X1, Y1, Z1), P2 = v(X2, Y2, Z2),
        Dxy is sqrt((X1 - X2)**2 + (Y1 - Y2)**2),
        Dz is abs(Z1 - Z2),
        maplist(length_words, [D, Dxy, Dz], [DW, XW, ZW]),
        node_words_(N1, W1),
        node_words_(N2, W2),
        capitalised(W1, C1),
        frames_words_(N1, N2, FW),
        format(string(L), "~s and ~s are ~s apart, ~s; ~s across the \c
                           table, ~s in height.", [C1, W2, DW, FW, XW, ZW])
    ).

table_line_(W, N, L) :-
    node_point_(W, N, v(_, _, Z)),
    world_table_z(W, TZ),
    D is Z - TZ,
    length_words(D, DW),
    node_words_(N, Words),
    capitalised(Words, Cap),
    frame_words_(N, FW),
    format(string(L), "~s is ~s above the table top (~s).", [Cap, DW, FW]).

%!  apart_lines(+World, +Nodes, -Lines) is det.
%
%   How far apart the frames of Nodes (the bolts) are, pair by pair.

apart_lines(W, Nodes, Lines) :-
    (   Nodes = [_, _|_]
    ->  findall(L, ( append(_, [N1|Rest], Nodes),
                     member(N2, Rest),
                     pair_line_(W, N1, N2, L) ),
                Lines)
    ;   Lines = ["That is one thing: a distance is between two."]
    ).

%!  nearest_lines(+World, +Way, +Cands, +Nodes, -Lines) is det.
%
%   Which of the nodes Cands is nearest (Way min) or farthest (max) from
%   each of Nodes, with every candidate's distance.

nearest_lines(W, Way, Cands, Nodes, Lines) :-
    foldl(nearest_node_(W, Way, Cands), Nodes, Lines, []).

nearest_node_(W, Way, Cands0, Ref, [L|Ls], Ls) :-
    Ref = node(_, RP),
    exclude([node(_, Q)]>>( Q == RP ), Cands0, Cands),
    node_words_(Ref, RW),
    (   Cands == []
    ->  format(string(L), "There is nothing else to compare with ~s.", [RW])
    ;   node_point_(W, Ref, RPt),
        findall(D-C, ( member(C, Cands),
                       node_point_(W, C, CP),
                       point_distance_(CP, RPt, D) ),
                DCs0),
        keysort(DCs0, DCs1),
        (   Way == max
        ->  reverse(DCs1, DCs)
        ;   DCs = DCs1
        ),
        length(DCs, N),
        way_word_(Way, N, WW),
        DCs = [D1-C1|Others],
        node_words_(C1, CW),
        capitalised(CW, Cap),
        length_words(D1, DW1),
        (   Others = [D2-_|_], abs(D2 - D1) < 0.05
        ->  Tie = " (as near as the next)"
        ;   Tie = ""
        ),
        maplist([D-C, S]>>( node_words_(C, Ws), length_words(D, DWs),
                            format(string(S), "~s ~s", [Ws, DWs]) ),
                Others, OWs),
        atomic_list_concat(OWs, '; ', Rest),
        (   Way == min
        ->  Prep = "to"
        ;   Prep = "from"
        ),
        (   Others == []
        ->  format(string(L), "~s is the only one: ~s from ~s.",
                   [Cap, DW1, RW])
        ;   format(string(L), "~s is ~w ~s ~s~s: ~s; ~w (between \c
                               frames).",
                   [Cap, WW, Prep, RW, Tie, DW1, Rest])
        )
    ).

way_word_(min, 2, closer) :- !.
way_word_(min, _, nearest).
way_word_(max, 2, farther) :- !.
way_word_(max, _, farthest).

% ---------------------------------------------------------------- below, above

%!  straight_lines(+World, +Held, +Dir, +Nodes, -Lines) is det.
%
%   The parts straight below (Dir below) or above (above) each node:
%   those whose silhouette, extruded over the part's height, lies under
%   (over) the node's position, nearest first; below, the table last.
%   A part's holes are counted as part of its silhouette; the parts
%   Held (those the gripper holds) are left out (they move with the
%   gripper).

straight_lines(W, Held, Dir, Nodes, Lines) :-
    foldl(straight_node_(W, Held, Dir), Nodes, Lines, []).

straight_node_(_, _, below, node(world, world), [L|Ls], Ls) :-
    !,
    L = "Nothing: the table top is the bottom of the cell.".
straight_node_(W, Held, Dir, Node, [L|Ls], Ls) :-
    Node = node(_, Own),
    (   Dir == above, world_part_type(W, Own, T), Node = node(Own, Own)
    ->  world_object_type(W, T, Props),
        option(height(H), Props),
        part_top_z_(W, Own, H, TopZ),
        node_point_(W, Node, v(X, Y, _)),
        Pt = v(X, Y, TopZ)
    ;   node_point_(W, Node, Pt)
    ),
    findall(K-Q, ( world_part_type(W, Q, _),
                   Q \== Own,
                   \+ memberchk(Q, Held),
                   part_span_at_(W, Q, Pt, Z0, Z1),
                   straight_key_(Dir, Pt, Z0, Z1, K) ),
            KQs0),
    (   Dir == above,
        Own \== gripper,
        gripper_over_(W, Node, Pt, K)
    ->  KQs1 = [K-gripper|KQs0]
    ;   KQs1 = KQs0
    ),
    keysort(KQs1, KQs),
    node_words_(Node, NW),
    world_table_z(W, TZ),
    Pt = v(_, _, PZ),
    (   Dir == below
    ->  TD is PZ - TZ,
        gap_words_(below, TD-table, TW),
        (   KQs == []
        ->  format(string(L), "Nothing is straight below ~s but ~s.",
                   [NW, TW])
        ;   maplist(gap_words_(below), KQs, Ws),
            atomic_list_concat(Ws, ', then ', All),
            format(string(L), "Straight below ~s: ~w, then ~s.",
                   [NW, All, TW])
        )
    ;   (   KQs == []
        ->  format(string(L), "Nothing is straight above ~s.", [NW])
        ;   maplist(gap_words_(above), KQs, Ws),
            atomic_list_concat(Ws, ', then ', All),
            format(string(L), "Straight above ~s: ~w.", [NW, All])
        )
    ).

gap_words_(Dir, Gap-Q, Text) :-
    G is max(0, Gap),
    length_words(G, GW),
    (   G < 0.5
    ->  format(string(Text), "the ~w, touching", [Q])
    ;   format(string(Text), "the ~w, ~s ~w", [Q, GW, Dir])
    ).

% The key (the gap, nearest first) of a part spanning Z0..Z1 straight
% below (above) the point.
straight_key_(below, v(_, _, Z), _, Z1, K) :-
    Z1 =< Z + 0.5,
    K is Z - Z1.
straight_key_(above, v(_, _, Z), Z0, _, K) :-
    Z0 >= Z - 0.5,
    K is Z0 - Z.

% part_span_at_(+W, +Q, +Point, -Z0, -Z1): the vertical Point lies in
% the silhouette of Q, which spans Z0..Z1 there.
part_span_at_(W, Q, v(X, Y, Z), Z0, Z1) :-
    world_part_type(W, Q, T),
    world_object_type(W, T, Props),
    option(height(H), Props),
    option(silhouette(Shapes), Props),
    world_location(W, node(Q, Q), HT),
    ht_inverse(HT, Inv),
    ht_apply(Inv, v(X, Y, Z), v(LX, LY, _)),
    member(S, Shapes),
    S \= hole(_),
    shape_contains_(S, LX, LY),
    !,
    NH is -H,
    ht_apply(HT, v(LX, LY, 0), v(_, _, Za)),
    ht_apply(HT, v(LX, LY, NH), v(_, _, Zb)),
    Z0 is min(Za, Zb),
    Z1 is max(Za, Zb).

shape_contains_(circle(Cx, Cy, R), X, Y) :-
    (X - Cx)**2 + (Y - Cy)**2 =< R * R.
shape_contains_(rect(Cx, Cy, W, H, Deg), X, Y) :-
    C is cos(Deg * pi / 180), S is sin(Deg * pi / 180),
    Dx is X - Cx, Dy is Y - Cy,
    U is Dx * C + Dy * S,
    V is -Dx * S + Dy * C,
    abs(U) =< W / 2,
    abs(V) =< H / 2.
shape_contains_(polygon(Ps), X, Y) :-
    last(Ps, Last),
    crossings_(Ps, Last, X, Y, 0, N),
    N mod 2 =:= 1.

% Even-odd rule: the edges a ray to +x from (X, Y) crosses.
crossings_([], _, _, _, N, N).
crossings_([X2-Y2|Ps], X1-Y1, X, Y, N0, N) :-
    (   ( Y1 > Y, Y2 =< Y ; Y1 =< Y, Y2 > Y ),
        X < (X2 - X1) * (Y - Y1) / (Y2 - Y1) + X1
    ->  N1 is N0 + 1
    ;   N1 = N0
    ),
    crossings_(Ps, X2-Y2, X, Y, N1, N).

% The gripper is over Node: within the part's silhouette (a part), or
% within 10 mm across (a frame), and higher.
gripper_over_(W, Node, v(_, _, Z), K) :-
    node_point_(W, node(gripper, gripper), G),
    G = v(GX, GY, GZ),
    GZ >= Z - 0.5,
    (   Node = node(P, P), world_part_type(W, P, _)
    ->  part_span_at_(W, P, G, _, _)
    ;   node_point_(W, Node, v(NX, NY, _)),
        sqrt((GX - NX)**2 + (GY - NY)**2) =< 10
    ),
    K is GZ - Z.

% ---------------------------------------------------------------- reach

%!  reach_lines(+World, +Nodes, -Lines) is det.
%
%   Whether the gripper can reach each node: the planner's check of a
%   move of the gripper onto it (a part named alone: its approach
%   feature), the task equation solved, the inverse kinematics within
%   reach and within the joint limits.  Nothing moves.

reach_lines(W, Nodes, Lines) :-
    foldl(reach_node_(W), Nodes, Lines, []).

reach_node_(_, node(gripper, gripper), [L|Ls], Ls) :-
    !,
    L = "The gripper is my hand: it is where it is.".
reach_node_(_, node(world, world), [L|Ls], Ls) :-
    !,
    L = "The table is not one place: ask about a part or a feature on it.".
reach_node_(W, Node0, [L|Ls], Ls) :-
    approach_node_(W, Node0, Node, Via),
    node_words_(Node, NW),
    world_robot(W, Robot),
    catch(( world_move(W, move(node(gripper, gripper), onto, Node),
                       move(_, _, Joints), _),
            robot_check_joints(Robot, Joints),
            Why = ok ),
          error(tskmstr(Why0), _),
          Why = no(Why0)),
    node_point_(W, Node, P),
    point_distance_(P, v(0, 0, 0), D),
    length_words(D, DW),
    (   Why == ok
    ->  format(string(L), "Yes: I can reach ~s~s, ~s from the robot base, \c
                           within the joint limits.", [NW, Via, DW])
    ;   Why = no(E),
        message_text(error(tskmstr(E), _), M),
        format(string(L), "No: I cannot reach ~s~s, ~s from the robot \c
                           base: ~s", [NW, Via, DW, M])
    ).

%!  reach_pose_lines(+World, +Pose, -Lines) is det.
%
%   Whether the gripper can be brought to Pose (xyzrpy(X, Y, Z, R, P,
%   Yw), mm in the world's axes): the task equation solved, the safety
%   of the target (the table, the cell's extent), the inverse kinematics
%   and the joint limits.  Nothing moves.

reach_pose_lines(W, Pose, [L]) :-
    Pose = xyzrpy(X, Y, Z, _, _, _),
    world_robot(W, Robot),
    catch(( world_move(W, move(node(gripper, gripper), to, Pose),
                       move(_, _, Joints), _),
            robot_check_joints(Robot, Joints),
            Why = ok ),
          error(tskmstr(Why0), _),
          Why = no(Why0)),
    point_distance_(v(X, Y, Z), v(0, 0, 0), D),
    length_words(D, DW),
    format(string(PW), "x ~1f y ~1f z ~1f mm", [X, Y, Z]),
    (   Why == ok
    ->  (   Z < 0
        ->  format(string(L), "No: ~s is below the table top, ~s from \c
                               the robot base.", [PW, DW])
        ;   format(string(L), "Yes: I can reach ~s, pointing down, ~s from \c
                               the robot base, within the joint limits.",
                   [PW, DW])
        )
    ;   Why = no(E),
        message_text(error(tskmstr(E), _), M),
        format(string(L), "No: I cannot reach ~s, ~s from the robot base: \c
                           ~s", [PW, DW, M])
    ).

% A part named alone is reached at its approach feature, as the
% planner moves onto it.
approach_node_(W, node(P, P), node(A, P), Via) :-
    world_part_type(W, P, T),
    world_object_type(W, T, Props),
    option(approach(A), Props),
    !,
    format(string(Via), " (the ~w's approach feature)", [P]).
approach_node_(_, N, N, "").

%!  arm_reach_lines(+World, -Lines) is det.
%
%   The arm's reach from the robot description: its links stretched out
%   from the shoulder (the first joint's offset above the base), the
%   reach across the table top that gives, and the joint limits.

arm_reach_lines(W, [L1, L2]) :-
    world_robot(W, Robot),
    robot_property(Robot, name(Name)),
    robot_property(Robot, dh([dh(_, _, D1, A1, _)|Links])),
    robot_property(Robot, tool(Tool)),
    robot_property(Robot, limits(Limits)),
    ht_apply(Tool, v(0, 0, 0), TV),
    point_distance_(TV, v(0, 0, 0), TL),
    foldl([dh(_, _, D, A, _), S0, S]>>( S is S0 + sqrt(D*D + A*A) ),
          Links, 0, LL),
    Stretch is LL + TL,
    Shoulder is D1,
    world_table_z(W, TZ),
    Up is Shoulder - TZ,
    (   Stretch > abs(Up)
    ->  Across is sqrt(Stretch**2 - Up**2) + abs(A1)
    ;   Across = 0
    ),
    maplist(length_words, [Stretch, Shoulder, Across], [SW, HW, AW]),
    format(string(L1), "The ~w reaches at most ~s from its shoulder, \c
                        which is ~s above the base (the arm and the \c
                        gripper stretched out); across the table top, \c
                        at most ~s from the base axis, less with the \c
                        gripper pointing down.", [Name, SW, HW, AW]),
    foldl([Lo-Hi, I0-S0, I-S]>>( I is I0 + 1,
                                 format(string(T), "joint ~d ~w to ~w",
                                        [I, Lo, Hi]),
                                 append(S0, [T], S) ),
          Limits, 0-[], _-Ts),
    atomic_list_concat(Ts, ', ', LT),
    format(string(L2), "Joint limits (degrees): ~w.  Ask 'can you reach \c
                        X?' for a part or a feature.", [LT]).

% ---------------------------------------------------------------- frames

node_point_(W, Node, v(X, Y, Z)) :-
    world_location(W, Node, HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)).

point_distance_(v(X1, Y1, Z1), v(X2, Y2, Z2), D) :-
    D is sqrt((X1 - X2)**2 + (Y1 - Y2)**2 + (Z1 - Z2)**2).

node_words_(node(world, world), "the table") :-
    !.
node_words_(node(F, P), Words) :-
    (   F == P
    ->  format(string(Words), "the ~w", [P])
    ;   P == world
    ->  format(string(Words), "the ~w", [F])
    ;   format(string(Words), "the ~w of the ~w", [F, P])
    ).

% Which frame of a node a distance is measured from.
frame_words_(node(gripper, gripper), "the gripper frame, between the \c
                                      fingertips") :- !.
frame_words_(node(P, P), "its reference frame, on its bottom") :-
    P \== world,
    !.
frame_words_(_, "its frame").

% "the nut's reference frame (on its bottom)", "the gripper frame
% (between the fingertips)", "the frame of the top of the nut".
frame_of_words_(node(gripper, gripper), "the gripper frame (between the \c
                                         fingertips)") :- !.
frame_of_words_(node(P, P), W) :-
    P \== world,
    !,
    format(string(W), "the ~w's reference frame (on its bottom)", [P]).
frame_of_words_(N, W) :-
    node_words_(N, NW),
    format(string(W), "the frame of ~s", [NW]).

frames_words_(N1, N2, Words) :-
    (   N1 = node(P1, P1), N2 = node(P2, P2),
        P1 \== gripper, P2 \== gripper
    ->  Words = "between their reference frames, on their bottoms"
    ;   frame_of_words_(N1, W1),
        frame_of_words_(N2, W2),
        format(string(Words), "from ~s to ~s", [W1, W2])
    ).

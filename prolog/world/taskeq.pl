/*  Task equations: the kinematic inference engine's motion primitives
    (thesis 5.6.2).  Each primitive is turned into an equation for T6,
    kept both as the list of labelled factors the REPL prints (figures
    5.2 to 5.8) and as the numeric T6 handed to the inverse kinematics.
*/
:- module(taskeq,
          [ task_equation/3,        % +World, +Primitive, -Equation
            world_move/4,           % +World0, +Primitive, -Move, -World
            task_equation_string/2, % +Factors, -String
            taskeq_text//1,         % +Factors
            steps_factors/2         % +Steps, -Factors
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(world).
:- use_module('../kinematics').

/** <module> Task equations of the motion primitives

Primitives (frames are nodes, node(Feature, Part); lengths mm, angles
degrees):

    move(Frame, Conj, Target)   Conj is to, onto or into; Target a node or
                                xyzrpy(X,Y,Z,R,P,Yw) in world coordinates
    translate(Frame, v(X,Y,Z))  relative move in world coordinates
    roll(Frame, Deg)            about Frame's own z
    pitch(Frame, Deg)           about Frame's own y
    yaw(Frame, Deg)             about Frame's own x
    joints(Joints)              the arm to joint angles (degrees)

Frame must move with the arm: the gripper, a frame on it, or a frame
affixed to it (world_tool_assembly/2).  With E the base transform, X the
path from the last link to Frame (beginning with TOOL) and C the
conjunction (at: identity; on, in: Rot(x,180)):

    move       E T6 X C = Target        T6 = E^ Target C^ X^
    translate  Loc' = Trans Loc         T6 = E^ Trans E T6old
    roll       Loc' = Loc Rot(z,D)      T6 = T6old X roll X^

An Equation is taskeq(Factors, T6); Factors lists the labels of the
product, Label or inv(Label) (printed Label^), arcs whose transform is
the identity left out.  See doc/world.md for the printed notation.
*/

%!  task_equation(+World, +Primitive, -Equation) is det.
%
%   The task equation of Primitive in World, taskeq(Factors, T6), without
%   moving anything.
%
%   @error tskmstr(unknown_frame(Node)) for a frame World does not have.
%   @error tskmstr(no_path(From, To)) for a target not connected.
%   @error tskmstr(not_carried(Frame)) if Frame does not move with the arm.
%   @error tskmstr(target_carried(Target)) if Target moves with the arm.
%   @error tskmstr(fixed_to_world(Node)) if the arm holds a clamped part.
%   @error domain_error(primitive, P), domain_error(conjunction, C).

task_equation(World, Primitive, taskeq(Factors, T6)) :-
    plan_(World, Primitive, Factors, T6, _).

%!  world_move(+World0, +Primitive, -Move, -World) is det.
%
%   Solve Primitive's task equation, find the joint angles nearest the
%   present ones, and make World: the arm at the new T6, the tool
%   isolated from what it left behind (5.6.1 isolate_tool) and, for a
%   move to a target, the conjunction arc from Frame to Target, flags
%   unfixed, except that a part placed onto or into another frame then
%   depends on it (the target's flag fixed; figure 5.18).  Move is
%   move(Factors, T6, Joints).  On any error World0 is all there is.
%
%   @error As task_equation/3, and from the kinematics
%          tskmstr(out_of_reach(T6)) and
%          tskmstr(out_of_joint_range(J, Deg, Lo, Hi)).

world_move(World0, Primitive, move(Factors, T6, Joints), World) :-
    plan_(World0, Primitive, Factors, T6, Effect),
    (   Primitive = joints(Joints)
    ->  true
    ;   world_robot(World0, Robot),
        world_joints(World0, Current),
        world_ik(Robot, T6, Current, Joints)
    ),
    Effect = add_arcs(Arcs, Isolated),
    (   var(Isolated)
    ->  world_isolate_tool(World0, World1)
    ;   World1 = Isolated
    ),
    world_set_t6(World1, T6, Joints, Arcs, World).

% IK in the robot's own length unit.
world_ik(Robot, T6, Current, Joints) :-
    mm_ht_robot(Robot, T6, T6r),
    robot_ik_nearest(Robot, T6r, Current, Joints).

% The path from the world to Target, found with the tool isolated (as
% the arm will be before it moves): a target the tool is on or at now is
% located in the world, not back through the tool's own conjunction arc
% (which gave T6 = E^ . T6 . TOOL . on . on^ . TOOL^).  A target that only
% the tool connects to the world is located through the tool as before.
% Isolated is World with the tool isolated (world_move/4 uses it);
% Assembly is World's tool assembly (world_tool_assembly/2, found
% already).
% An xyzrpy target the tool is at now (a second move to the same pose)
% goes with the tool's arc when the tool is isolated: it is located in
% World, through its own arc from the world.
target_steps_(World, Assembly, Target, Steps, Isolated) :-
    world_isolate_tool(World, Assembly, Isolated),
    (   catch(world_path(Isolated, node(world, world), Target, Steps0),
              error(tskmstr(E), C),
              not_located_(E, C, Target))
    ->  Steps = Steps0
    ;   world_path(World, node(world, world), Target, Steps)
    ).

% not_located_(+E, +Context, +Target): fails for no path to Target, or
% Target gone with the tool; rethrows any other error.
not_located_(E, C, Target) :-
    (   ( E = no_path(_, _) ; E = unknown_frame(Target) )
    ->  fail
    ;   throw(error(tskmstr(E), C))
    ).

% plan_(+World, +Primitive, -Factors, -T6, -Effect): Effect is
% add_arcs(Arcs, Isolated), Isolated World with the tool isolated when
% planning made it (a move to a frame of World; a translation or a
% rotation, from the tool assembly it found), else unbound.
plan_(World, Primitive, _, _, _) :-
    var(Primitive),
    !,
    instantiation_error(World).
plan_(World, move(Frame, Conj, Target0), Factors, T6,
      add_arcs(NewArcs, Isolated)) :-
    !,
    frame_(World, Frame),
    conjunction_(Conj, Label, C),
    target_(World, Target0, Target, TargetArcs, WorldT),
    carried_path_(WorldT, Frame, Assembly, XSteps),
    (   world_tool_path(Assembly, Target, _)
    ->  throw(error(tskmstr(target_carried(Target)), _))
    ;   true
    ),
    target_steps_(WorldT, Assembly, Target, TSteps, IsolatedT),
    (   TargetArcs == []            % WorldT is World
    ->  Isolated = IsolatedT
    ;   true
    ),
    steps_ht(TSteps, LocT),
    steps_ht(XSteps, X),
    world_base(World, E),
    ht_inverse(E, Ei),
    ht_inverse(X, Xi),
    ht_inverse(C, Ci),
    ht_compose_list([Ei, LocT, Ci, Xi], T6),
    steps_factors(TSteps, TF),
    steps_factors(XSteps, XF),
    inverse_factors_(XF, XFi),
    append([['inv'('E')], TF, [inv(Label)], XFi], Factors),
    (   memberchk(Conj, [onto, into]),
        Frame \= node(_, gripper)
    ->  TargetFlag = fixed
    ;   TargetFlag = unfixed
    ),
    append(TargetArcs,
           [arc(Frame, unfixed, t(Label, C), TargetFlag, Target)],
           NewArcs).
plan_(World, translate(Frame, V), Factors, T6, add_arcs([], Isolated)) :-
    !,
    frame_(World, Frame),
    (   V = v(X, Y, Z), maplist(number, [X, Y, Z])
    ->  true
    ;   type_error(vector, V)
    ),
    carried_path_(World, Frame, Assembly, _),
    world_isolate_tool(World, Assembly, Isolated),
    world_base(World, E),
    ht_inverse(E, Ei),
    world_t6(World, T6old),
    ht_trans(X, Y, Z, Tr),
    ht_compose_list([Ei, Tr, E, T6old], T6),
    Factors = [inv('E'), trans(X, Y, Z), 'E', 'T6old'].
plan_(World, Primitive, Factors, T6, add_arcs([], Isolated)) :-
    rotation_(Primitive, Frame, Axis, Deg),
    !,
    frame_(World, Frame),
    must_be(number, Deg),
    carried_path_(World, Frame, Assembly, XSteps),
    world_isolate_tool(World, Assembly, Isolated),
    steps_ht(XSteps, X),
    ht_inverse(X, Xi),
    world_t6(World, T6old),
    ht_rot(Axis, Deg, R),
    ht_compose_list([T6old, X, R, Xi], T6),
    steps_factors(XSteps, XF),
    inverse_factors_(XF, XFi),
    functor(Primitive, Name, _),
    Rot =.. [Name, Deg],
    append([['T6old'], XF, [Rot], XFi], Factors).
plan_(World, joints(Joints), [position(Joints)], T6, add_arcs([], _)) :-
    !,
    must_be(list(number), Joints),
    world_robot(World, Robot),
    robot_check_joints(Robot, Joints),
    robot_fk(Robot, Joints, T6r),
    robot_ht_mm(Robot, T6r, T6),
    world_tool_assembly(World, _).
plan_(_, Primitive, _, _, _) :-
    domain_error(primitive, Primitive).

rotation_(roll(F, D), F, z, D).
rotation_(pitch(F, D), F, y, D).
rotation_(yaw(F, D), F, x, D).

frame_(World, Frame) :-
    (   Frame = node(_, _), ground(Frame)
    ->  (   world_node(World, Frame)
        ->  true
        ;   throw(error(tskmstr(unknown_frame(Frame)), _))
        )
    ;   must_be(ground, Frame),
        type_error(frame, Frame)
    ).

% A target frame, or a world feature made for an xyzrpy target: its arc
% is returned to be added by the move, and the location is found in a
% world that already has it.
target_(World, Target0, Target, Arcs, WorldT) :-
    (   Target0 = xyzrpy(A, B, C, D, E, F)
    ->  (   maplist(number, [A, B, C, D, E, F])
        ->  true
        ;   type_error(xyzrpy, Target0)
        ),
        Target = node(Target0, world),
        xyzrpy_ht(Target0, HT),
        Arcs = [arc(node(world, world), fixed, t(Target0, HT), fixed,
                    Target)],
        world_update_arcs(World, [], Arcs, WorldT)
    ;   frame_(World, Target0),
        Target = Target0,
        Arcs = [],
        WorldT = World
    ).

carried_path_(World, Frame, Assembly, Steps) :-
    world_tool_assembly(World, Assembly),
    (   world_tool_path(Assembly, Frame, Steps0)
    ->  Steps = Steps0
    ;   throw(error(tskmstr(not_carried(Frame)), _))
    ).

% 5.6.1: `to` gives at (z axes aligned, the identity); onto and into
% give on and in (z axes opposed, Rot(x,180)).
conjunction_(Conj, Label, C) :-
    must_be(atom, Conj),
    (   Conj == to
    ->  Label = at,
        ht_identity(C)
    ;   Conj == onto
    ->  Label = on,
        ht_rot(x, 180, C)
    ;   Conj == into
    ->  Label = in,
        ht_rot(x, 180, C)
    ;   domain_error(conjunction, Conj)
    ).

inverse_factors_(Fs, Inv) :-
    reverse(Fs, Rs),
    maplist(invert_factor_, Rs, Inv).

invert_factor_(inv(L), L) :- !.
invert_factor_(L, inv(L)).

% ----------------------------------------------------------------------
% The printed form

%!  steps_factors(+Steps, -Factors) is det.
%
%   The labels along a path, Label for a step along an arc and inv(Label)
%   against it, leaving out arcs whose transform is the identity (the
%   thesis does not multiply identities).
%
%   @error type_error(list, Steps)

steps_factors(Steps, Factors) :-
    (   is_list(Steps)
    ->  true
    ;   must_be(list, Steps)
    ),
    steps_factors_(Steps, Factors).

% (foldl(step_factor_, Steps, Factors, []) as a plain recursion)
steps_factors_([], []).
steps_factors_([Step|Steps], F0) :-
    step_factor_(Step, F0, F),
    steps_factors_(Steps, F).

step_factor_(Step, F0, F) :-
    step_dir_arc_(Step, Dir, arc(_, _, t(Label, HT), _, _)),
    (   ht_is_identity(HT)
    ->  F0 = F
    ;   Dir == fwd
    ->  F0 = [Label|F]
    ;   F0 = [inv(Label)|F]
    ).

% (as Step =.. [Dir, Arc], for a step of a path: fwd(Arc) or bwd(Arc))
step_dir_arc_(fwd(Arc), fwd, Arc) :-
    !.
step_dir_arc_(bwd(Arc), bwd, Arc) :-
    !.
step_dir_arc_(Step, Dir, Arc) :-
    Step =.. [Dir, Arc].

%!  task_equation_string(+Factors, -String) is det.
%   String is "T6 = ..." for Factors (taskeq_text//1).
%   @error type_error(list, Factors)
task_equation_string(Factors, String) :-
    must_be(list, Factors),
    (   Factors = [F|Fs]
    ->  eq_factor_(F, Ps, Ps1),
        eq_more_factors_(Fs, Ps1, []),
        atomics_to_string(["T6 = "|Ps], String)
    ;   String = "T6 = i"
    ).

% The text of taskeq_text//1 as a list of pieces (atoms and strings,
% what atom_//1 writes), joined by one atomics_to_string/2: a motion's
% equation is said before its first byte (doc/repl.md, "Speed").
eq_more_factors_([], Ps, Ps).
eq_more_factors_([F|Fs], [" . "|Ps0], Ps) :-
    eq_factor_(F, Ps0, Ps1),
    eq_more_factors_(Fs, Ps1, Ps).

eq_factor_(inv(L), Ps0, Ps) :-
    !,
    (   dotted_(L)
    ->  Ps0 = ["("|Ps1],
        eq_label_(L, Ps1, [")^"|Ps])
    ;   eq_label_(L, Ps0, ["^"|Ps])
    ).
eq_factor_(L, Ps0, Ps) :-
    eq_label_(L, Ps0, Ps).

eq_label_(feat(P, F), [PT, ".", FT|Ps], Ps) :-
    !,
    eq_atom_(P, PT),
    eq_atom_(F, FT).
eq_label_(w(P), ["W.", PT|Ps], Ps) :-
    !,
    eq_atom_(P, PT).
eq_label_(u(L), ["U.", LT|Ps], Ps) :-
    !,
    eq_atom_(L, LT).
eq_label_(position(Js), [X|Ps], Ps) :-
    !,
    Term =.. [position|Js],
    eq_term_(Term, X).
eq_label_(L, [X|Ps], Ps) :-
    eq_term_(L, X).

eq_atom_(A, T) :-
    (   atom(A)
    ->  T = A
    ;   format(string(T), "~w", [A])
    ).

eq_term_(T, X) :-
    shortest_floats_(T, T1),
    eq_atom_(T1, X).

%!  taskeq_text(+Factors)// is det.
%
%   The thesis's notation: "T6 = " and the factors joined by " . ",
%   Label^ for an inverse, a dotted label inverted in parentheses:
%
%       T6 = E^ . W.disk . disk.grasp_point . at^ . TOOL^
%       T6 = T6old . TOOL . (disk.grasp_point)^ . roll(90)
%            . disk.grasp_point . TOOL^
%
%   Labels: E, T6old, TOOL, Part.Feature, W.Part (world feature under a
%   part), U.Label (assigned label), at, on, in, affix, xyzrpy(...),
%   trans(X,Y,Z), roll(D), pitch(D), yaw(D), position(J1,...,J6).

taskeq_text(Factors) -->
    "T6 = ",
    factors_(Factors).

factors_([]) --> "i".
factors_([F|Fs]) -->
    factor_(F),
    more_factors_(Fs).

more_factors_([]) --> [].
more_factors_([F|Fs]) -->
    " . ",
    factor_(F),
    more_factors_(Fs).

factor_(inv(L)) -->
    !,
    (   { dotted_(L) }
    ->  "(", label_(L), ")^"
    ;   label_(L), "^"
    ).
factor_(L) -->
    label_(L).

dotted_(feat(_, _)).
dotted_(w(_)).
dotted_(u(_)).

label_(feat(P, F)) --> !, atom_(P), ".", atom_(F).
label_(w(P)) --> !, "W.", atom_(P).
label_(u(L)) --> !, "U.", atom_(L).
label_(position(Js)) --> !, { Term =.. [position|Js] }, term_(Term).
label_(L) --> term_(L).

atom_(A) -->
    {   atom(A)                     % what ~w writes, without format/3
    ->  atom_codes(A, Cs)
    ;   format(codes(Cs), "~w", [A])
    },
    Cs.
term_(T) -->
    { shortest_floats_(T, T1) },
    atom_(T1).

% A float in a label is written rounded to a micrometre or a micro-degree
% (76.19999999999999 is 76.2); integers and round floats are as they were.
shortest_floats_(X, Y) :-
    float(X),
    !,
    Y is round(X * 1.0e6) / 1.0e6.
shortest_floats_(T, T1) :-
    compound(T),
    !,
    T =.. [F|As],
    maplist(shortest_floats_, As, Bs),
    T1 =.. [F|Bs].
shortest_floats_(T, T).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(not_carried(Frame)), _)) -->
    { node_words(Frame, Words) },
    [ '~w does not move with the gripper (affix it first)'-[Words] ].
prolog:message(error(tskmstr(target_carried(Frame)), _)) -->
    { node_words(Frame, Words) },
    [ 'The target ~w moves with the gripper itself'-[Words] ].


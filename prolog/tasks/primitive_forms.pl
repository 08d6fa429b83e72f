/*  The forms of the primitives of table 5.5 (thesis 5.6.2): which
    command templates are primitive, and the action each one asks for,
    with its quantities converted to the units of the cell (millimetres
    and degrees).

        MOVE    --      frame   frame(s) / xyzrpy     move_to, move_pose
        MOVE    frame   units   --                    move_by
        MOVE    --      robot   position              move_joints
        AFFIX   --      frame   frame                 affix
        UNFIX   --      frame   frame                 unfix
        FIND    --      frame   --                    find
        ASSIGN  --      frame   xyzrpy                assign
        ROLL    frame   units   --                    turn(z, ...)
        PITCH   frame   units   --                    turn(y, ...)
        YAW     frame   units   --                    turn(x, ...)
        OPEN    gripper units   --                    gripper(open, ...)
        CLOSE   gripper units   --                    gripper(close, ...)

    Pure: no world model, no device.  The executor is primitives.pl.
*/
:- module(primitive_forms,
          [ primitive_verb/1,          % ?Verb
            verb_synonym/3,            % ?Verb, ?Primitive, ?Direction
            primitive_action/2,        % +Template, -Action
            length_mm/3,               % +Number, +Unit, -Mm
            angle_degrees/3,           % +Number, +Unit, -Degrees
            direction_vector/2,        % ?Word, ?v(X,Y,Z)
            relative_clearance/1,      % -Mm
            conjunction/3,             % ?Preposition, ?Relation, ?EqWord
            template_quantity/3,       % +Frame, -Number, -Unit
            position_pose/2,           % +Frame, -Pose
            max_turn_degrees/1         % -Degrees
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(frames, [unit_noun/2]).

/** <module> Table 5.5: the primitive forms

Actions (frames are resolved frames `f(Feature, [loc(of, Part, _)])`):

    move_to(Frame, Conj, Target)        Conj: at (to) | on (onto) | in (into)
    move_pose(Frame, xyzrpy(X,Y,Z,R,P,W), Gripper)   mm, degrees; Gripper
                                        an opening or `keep`
    move_by(Frame, v(Dx,Dy,Dz))         mm, world coordinates
    move_table(Frame, At, Dz)           Frame onto the table surface,
                                        At `here` (straight below) or
                                        xy(X, Y) mm, raised Dz mm
    move_rel(Frame, Target, v(Dx,Dy,Dz)) Target's frame translated by
                                        the mm offset in world axes
    move_between(Frame, A, B, Dz)       Frame to the midpoint of A's and
                                        B's frames (x, y), Dz mm above the
                                        higher of the two, orientation
                                        kept (between A and B)
    move_rel(Frame, Target, beside(Mm)) Target's frame moved Mm mm
                                        horizontally towards Frame
    move_home                           the robot description's home
                                        joints (move the gripper home,
                                        go home)
    move_joints(Joints, Gripper)        joints in degrees (from hundredths)
    affix(Frame, Target)
    unfix(Frame, Target)
    find(Frame)
    find_table                          the table (its frame: the world
                                        frame on the table top)
    assign(Label, xyzrpy(...))          Label an atom
    turn(Axis, Frame, Degrees)          Axis z (roll) | y (pitch) | x (yaw)
    straight(Motion)                    one of the four motions above, the
                                        gripper on a straight line (the
                                        adverb straight; issue 18)
    gripper(open|close, Units)          Units an integer, `full` or
                                        width(Mm): a finger gap in mm
                                        (open the gripper 30 mm)
*/

%!  primitive_verb(?Verb) is nondet.

primitive_verb(move).
primitive_verb(affix).
primitive_verb(unfix).
primitive_verb(find).
primitive_verb(assign).
primitive_verb(roll).
primitive_verb(pitch).
primitive_verb(yaw).
primitive_verb(open).
primitive_verb(close).

%!  primitive_action(+Template, -Action) is semidet.
%
%   Template has the form of a primitive of table 5.5 and asks for
%   Action.  Fails for any other template (a taught task, or a form no
%   primitive has).
%
%   @error tskmstr(bad_quantity(What)) when the form is right but a
%   number or unit is not usable (such as "move the disk up 5 degrees").

primitive_action(T, Action) :-
    nonvar(T),
    T = com(v(Verb0, Advs0), IO0, DO0, Plan0),
    atom(Verb0),
    synonym_form_(Verb0, Advs0, IO0, DO0, Plan0, Verb, Advs, IO1),
    implied_gripper_(Verb, IO1, DO0, Plan0, IO, DO, Plan),
    primitive_verb(Verb),
    plan_lists_(Plan, Srcs, Paths, Goals),
    (   action_(Verb, Advs, IO, DO, Srcs, Paths, Goals, Action0)
    ->  straight_(Advs, Action0, Action)
    ;   no_distance_(Verb, Advs, IO, DO, Plan)
    ).

% no_distance_(+Verb, +Advs, +IO, +DO, +Plan): a move of the gripper or
% a part in a direction with no distance (`move the gripper up.`) has
% the form of no primitive; it is refused saying what is missing, not
% offered as a task to teach.
no_distance_(move, Advs, IO, DO, Plan) :-
    Plan == nil,
    none_(IO),
    (   none_(DO)
    ->  true
    ;   nonvar(DO),
        DO = f(N, _),
        atom(N),
        \+ unit_noun(N, _)
    ),
    include(direction_word_, Advs, [Dir]),
    throw(error(tskmstr(no_distance(Dir)), _)).

%!  verb_synonym(?Verb, ?Primitive, ?Direction) is nondet.
%
%   Verb with a measure (`raise the gripper 1 inch`, `turn it 90
%   degrees`) is the primitive Primitive with the same objects, and the
%   direction adverb Direction (`none`: no direction added) when the
%   command has none.  Only the measure form: `lift the plate.` is
%   still a task to teach.

verb_synonym(raise, move, up).
verb_synonym(lift, move, up).
verb_synonym(lower, move, down).
verb_synonym(go, move, none).
verb_synonym(rotate, roll, none).
verb_synonym(turn, roll, none).

% synonym_form_(+Verb0, +Advs0, +IO0, +DO, +Plan, -Verb, -Advs, -IO):
% a synonym with a measure as its primitive, and a move by a measure
% with no object (`move up 2 inches`, `go down 10 mm`) of the gripper.
synonym_form_(Verb0, Advs0, IO0, DO, Plan, Verb, Advs, IO) :-
    (   Plan == nil,
        Verb0 == go,
        memberchk(home, Advs0)
    ->  Verb = move,                % go home
        Advs = Advs0
    ;   Plan == nil,
        measure_(DO),
        verb_synonym(Verb0, Verb1, Dir)
    ->  Verb = Verb1,
        (   ( Dir == none ; include(direction_word_, Advs0, [_|_]) )
        ->  Advs = Advs0
        ;   append(Advs0, [Dir], Advs)
        )
    ;   Verb = Verb0,
        Advs = Advs0
    ),
    (   Plan == nil,
        none_(IO0),
        measure_(DO),
        memberchk(Verb, [move, roll, pitch, yaw])
    ->  IO = f(gripper, [])
    ;   IO = IO0
    ).

% A move to a goal with no object moves the gripper (`move to the top
% of the pallet`, `move over the disk`); with a bare measure and a
% relative goal without a distance, the measure is the distance (`move
% 2 inches above bolt2`).
implied_gripper_(Verb, IO0, DO0, Plan0, IO, DO, Plan) :-
    (   Verb == move,
        none_(IO0),
        Plan0 = tskpln(S, P, [G0])
    ->  IO = IO0,
        (   none_(DO0)
        ->  DO = f(gripper, []),
            Plan = Plan0
        ;   measure_(DO0),
            DO0 = f(U, [adj2(N)]),
            G0 = gl(rel(Dir, clearance), X, XA)
        ->  DO = f(gripper, []),
            Plan = tskpln(S, P, [gl(rel(Dir, dist(N, U)), X, XA)])
        ;   DO = DO0,
            Plan = Plan0
        )
    ;   IO = IO0,
        DO = DO0,
        Plan = Plan0
    ).

measure_(DO) :-
    nonvar(DO),
    DO = f(N, Adjs),
    atom(N),
    unit_noun(N, _),
    memberchk(adj2(_), Adjs).

% 'straight' (and 'in a straight line', which the parser rewrites to it)
% asks for a straight-line motion of the gripper (issue 18).
straight_(Advs, Action0, Action) :-
    (   memberchk(straight, Advs),
        Action0 =.. [Name|_],
        memberchk(Name, [move_to, move_pose, move_by, move_rel, move_table,
                         move_between, turn])
    ->  Action = straight(Action0)
    ;   Action = Action0
    ).

plan_lists_(tskpln(S0, P0, G0), S, P, G) :-
    nil_list_(S0, S),
    nil_list_(P0, P),
    nil_list_(G0, G).
plan_lists_(nil, [], [], []).

nil_list_(nil, []) :- !.
nil_list_(L, L) :- is_list(L).

% action_(+Verb, +Advs, +IO, +DO, +Sources, +Paths, +Goals, -Action)
% between X and Y (issue 13): the midpoint of the two frames.
action_(move, _, IO, DO, [], [], [gl(rel(between, D1), X, XA),
                                 gl(rel(between, D2), Y, YA)],
        move_between(Frame, f(X, XA), f(Y, YA), Dz)) :-
    none_(IO),
    frame_(DO, Frame),
    atom(X), atom(Y),
    goal_relative_(gl(rel(above, D1), X, XA), _, v(_, _, Dz)),
    D1 == D2.
% through X (issue 13): a path into a frame is a collision, refused
% naming it (not a new task to teach).
action_(move, _, _, _, _, Paths, _, _) :-
    memberchk(pth(through, X, XA), Paths),
    atom(X),
    (   XA = [loc(of, P, _)|_],
        atom(P)
    ->  format(atom(Words), "~w of the ~w", [X, P])
    ;   format(atom(Words), "the ~w", [X])
    ),
    throw(error(tskmstr(path_through(Words)), _)).
action_(move, _, IO, DO, [], [], [Goal], Action) :-
    none_(IO),
    frame_(DO, Frame),
    (   robot_(DO)
    ->  goal_vector_(Goal, Vec),
        joints_(Vec, Action)
    ;   goal_table_(Goal, At, Dz)
    ->  Action = move_table(Frame, At, Dz)
    ;   goal_frame_(Goal, Conj, Target)
    ->  Action = move_to(Frame, Conj, Target)
    ;   goal_relative_(Goal, Target, V)
    ->  Action = move_rel(Frame, Target, V)
    ;   goal_position_(Goal, Pose)
    ->  Action = move_pose(Frame, Pose, keep)
    ;   goal_vector_(Goal, Vec)
    ->  pose_(Vec, Pose, Grip),
        Action = move_pose(Frame, Pose, Grip)
    ).
action_(move, Advs, IO, DO, [], [], [], move_home) :-
    % move the gripper home, go home: the robot description's home
    memberchk(home, Advs),
    none_(IO),
    (   none_(DO)
    ->  true
    ;   frame_(DO, F),
        ( gripper_frame_(F) ; robot_(F) )
    ).
action_(move, Advs, IO, DO, [], [], [], move_by(Frame, V)) :-
    frame_(IO, Frame),
    template_quantity(DO, N, Unit),
    include(direction_word_, Advs, [Dir]),
    must_length_(N, Unit, Mm),
    direction_vector(Dir, v(X, Y, Z)),
    Dx is X * Mm, Dy is Y * Mm, Dz is Z * Mm,
    V = v(Dx, Dy, Dz).
action_(affix, _, IO, DO, [], [], [Goal], affix(Frame, Target)) :-
    none_(IO),
    frame_(DO, Frame),
    goal_frame_(Goal, _, Target).
action_(unfix, _, IO, DO, Srcs, [], Goals, unfix(Frame, Target)) :-
    none_(IO),
    frame_(DO, Frame),
    append(Srcs, Goals, [Item]),
    item_frame_(Item, _, Target).
action_(find, _, IO, DO, [], [], [], Action) :-
    none_(IO),
    frame_(DO, Frame),
    (   Frame = f(table, [])
    ->  Action = find_table
    ;   Action = find(Frame)
    ).
action_(assign, _, IO, DO, [], [], [Goal], assign(Label, Pose)) :-
    none_(IO),
    DO = f(Label, _),
    atom(Label),
    goal_vector_(Goal, Vec),
    pose_(Vec, Pose, _).
action_(Verb, Advs, IO, DO, [], [], [], turn(Axis, Frame, Deg)) :-
    turn_axis_(Verb, Axis),
    frame_(IO, Frame),
    template_quantity(DO, N, Unit),
    must_angle_(N, Unit, Deg0),
    sense_(Advs, Deg0, Deg).
action_(Verb, Advs, IO, DO, [], [], [], gripper(Verb, Units)) :-
    memberchk(Verb, [open, close]),
    (   frame_(IO, F),
        gripper_frame_(F)
    ->  template_quantity(DO, N, Unit),
        (   Unit == unit
        ->  whole_(gripper_units, N, Units)
        ;   length_mm(N, Unit, Mm)
        ->  Units = width(Mm)       % the finger gap: the executor converts
        ;   throw(error(tskmstr(bad_quantity(gripper_units(N, Unit))), _))
        )
    ;   none_(IO),
        frame_(DO, F),
        gripper_frame_(F),
        \+ close_on_(Verb, F)
    ->  (   memberchk(halfway, Advs)
        ->  Units = 50              % open/close the gripper halfway
        ;   Units = full
        )
    ).

% 'close the gripper on the nut' is a grasp (standard_tasks.pl), not the
% primitive: the gripper with a locative on a part.
close_on_(close, f(_, Adjs)) :-
    member(A, Adjs),
    nonvar(A),
    A = loc(on, X, _),
    X \== gripper,
    !.

turn_axis_(roll, z).
turn_axis_(pitch, y).
turn_axis_(yaw, x).

none_(X) :- X == nil.
none_(X) :- X == [].

frame_(F, F) :-
    nonvar(F),
    F = f(N, _),
    atom(N),
    \+ unit_noun(N, _).

robot_(f(robot, _)).

gripper_frame_(f(gripper, _)).

% Clockwise seen looking along the axis is a negative angle (right-hand
% rule); anticlockwise, counterclockwise or no word keep the sign.
sense_(Advs, D0, D) :-
    (   memberchk(clockwise, Advs)
    ->  D is -D0
    ;   D = D0
    ).

direction_word_(W) :-
    direction_vector(W, _).

%!  direction_vector(?Word, ?Unit) is nondet.
%
%   The world-coordinate direction of a direction adverb (thesis 5.6.2:
%   relative moves are in work cell coordinates): up/down along world z,
%   forward/backward along world x (away from / towards the robot),
%   left/right along world y.

direction_vector(up, v(0, 0, 1)).
direction_vector(down, v(0, 0, -1)).
direction_vector(forward, v(1, 0, 0)).
direction_vector(forwards, v(1, 0, 0)).
direction_vector(backward, v(-1, 0, 0)).
direction_vector(backwards, v(-1, 0, 0)).
direction_vector(back, v(-1, 0, 0)).
direction_vector(left, v(0, 1, 0)).
direction_vector(right, v(0, -1, 0)).

%!  template_quantity(+Frame, -Number, -Unit) is semidet.
%
%   A quantity noun phrase, such as `10 inches`: f(inches, [adj2(10)]).
%   Unit is inch, cm, mm, degree, radian or unit.

template_quantity(F, N, Unit) :-
    nonvar(F),
    F = f(Noun, Adjs),
    unit_noun(Noun, Unit),
    is_list(Adjs),
    member(A, Adjs),
    number_adj_(A, N),
    !.

number_adj_(adj2(N), N) :- number(N).
number_adj_(num(N), N) :- number(N).
number_adj_(N, N) :- number(N).

%!  length_mm(+Number, +Unit, -Mm) is semidet.
%
%   Fails when Unit is not a length unit.

length_mm(N, inch, Mm) :- scaled_(N, 25.4, inch, Mm).
length_mm(N, cm, Mm) :- scaled_(N, 10, cm, Mm).
length_mm(N, mm, Mm) :- scaled_(N, 1, mm, Mm).

% scaled_(+N, +Factor, +Unit, -R): R is N * Factor, or, when that is
% beyond a float (1.0e308 inches), the number is refused as too large,
% naming it: the bounds (the cell's extent, a full turn) refuse any
% number that does convert.
scaled_(N, F, Unit, R) :-
    catch(R is N * F, error(evaluation_error(E), _), true),
    (   var(E)
    ->  true
    ;   throw(error(tskmstr(bad_quantity(too_large(N, Unit))), _))
    ).

must_length_(N, Unit, Mm) :-
    (   length_mm(N, Unit, Mm)
    ->  true
    ;   throw(error(tskmstr(bad_quantity(length(N, Unit))), _))
    ).

%!  angle_degrees(+Number, +Unit, -Degrees) is semidet.

angle_degrees(N, degree, N).
angle_degrees(N, radian, D) :- scaled_(N, 180 / pi, radian, D).

must_angle_(N, Unit, D) :-
    (   angle_degrees(N, Unit, D)
    ->  angle_bound_(D, N-Unit)
    ;   throw(error(tskmstr(bad_quantity(angle(N, Unit))), _))
    ).

%!  max_turn_degrees(-Degrees) is det.
%
%   The largest angle a command may give (a roll, pitch or yaw, or an
%   angle of an xyzrpy position): one full turn, 360 degrees.  A larger
%   angle is refused, not reduced (issue 17: 99999999999999999999
%   degrees used to run as a turn of -80 degrees).

max_turn_degrees(360).

% angle_bound_(+Degrees, +Given): Given (Number-Unit) as the user wrote
% it, for the message.
angle_bound_(D, Given) :-
    max_turn_degrees(Max),
    (   abs(D) =< Max
    ->  true
    ;   throw(error(tskmstr(bad_quantity(angle_too_large(Given, Max))), _))
    ).

% whole_(+What, +N, -I): N, a count of controller units, is a whole
% number.  A fraction is refused, not rounded (doc/repl.md).
whole_(What, N, I) :-
    (   integer(N)
    ->  I = N
    ;   float(N),
        abs(N) =< 1.0e308,                  % finite
        N =:= float_integer_part(N)
    ->  I is integer(N)
    ;   throw(error(tskmstr(bad_quantity(fraction(What, N))), _))
    ).

% A goal naming a frame: gl(Prep, Noun, Adjs), or plan(Prep, Noun, Adjs)
% as thesis 5.4.3 writes it.
goal_frame_(Goal, Conj, f(N, Adjs)) :-
    item_frame_(Goal, Prep, f(N, Adjs)),
    conj_(Prep, Conj).

item_frame_(Item, Prep, f(N, Adjs)) :-
    compound(Item),
    compound_name_arguments(Item, Name, [Prep, N, Adjs]),
    memberchk(Name, [gl, src, pth, plan]),
    atom(N),
    \+ unit_noun(N, _),
    \+ vector_noun_(N).

% The table as a goal (issue 13; doc/templates.md, "The table"): to,
% onto, at or on the table is the point of the table surface straight
% below the moving frame (At `here`), or at the x and y of `at
% xyz(X, Y, Z)` (inches, as every vector; At xy(Xmm, Ymm)); `N above
% the table` is that point raised N (Dz, mm).  The orientation is kept.
goal_table_(gl(Prep, (table), Adjs), At, 0) :-
    memberchk(Prep, [to, onto, at, on]),
    table_at_(Adjs, At).
goal_table_(gl(rel(Dir, Dist), (table), Adjs), At, Dz) :-
    memberchk(Dir, [above, below]),
    table_at_(Adjs, At),
    goal_relative_(gl(rel(Dir, Dist), (table), []), _, v(_, _, Dz)).

table_at_([], here).
table_at_([loc(at, Vec, [])], xy(Xm, Ym)) :-
    compound(Vec),
    compound_name_arguments(Vec, Dim, [X, Y|_]),
    memberchk(Dim, [dim2, dim3]),
    number(X), number(Y),
    inches_mm_([X, Y], [Xm, Ym]).
table_at_([loc(at, U, [Vec])], xy(Xm, Ym)) :-
    % at x 600 y 100 mm (issue 13): the point in the unit said
    atom(U),
    compound(Vec),
    compound_name_arguments(Vec, Dim, [X, Y|_]),
    memberchk(Dim, [dim2, dim3]),
    number(X), number(Y),
    unit_noun(U, Unit),
    must_length_(X, Unit, Xm),
    must_length_(Y, Unit, Ym).

%!  position_pose(+Frame, -Pose) is semidet.
%
%   Frame is a position with its unit, f(mm, [dim3(400, 0, 300)]) (`x
%   400 y 0 z 300 mm`, issue 13), or a bare three-number vector (inches);
%   Pose is the pose of the gripper there, pointing down, in mm (as a
%   goal `to` it: goal_position_/2 below).

position_pose(f(U, [Vec]), Pose) :-
    atom(U),
    goal_position_(gl(to, U, [Vec]), Pose).
position_pose(f(Vec, []), Pose) :-
    compound(Vec),
    goal_position_(gl1(to, Vec), Pose).

% goal_position_(+Goal, -Pose): a goal that is a point in the world's
% axes (issue 13): `to x 500 y 0 z 300 mm`, `to (400, -100, 150) mm`
% (gl(Prep, Unit, [dim3(X, Y, Z)]), in that unit), or `to xyz(20, 0,
% 12)`, `to (20, 0, 12)` (gl1(Prep, dim3(X, Y, Z)): inches, as every
% vector).  The orientation: the gripper pointing straight down, its z
% axis along the world's -z (xyzrpy(X, Y, Z, 0, 180, 0)).
goal_position_(gl(Prep, U, [dim6(X, Y, Z, R, P, W)]),
               xyzrpy(Xm, Ym, Zm, R, P, W)) :-
    % xyzrpy(400, 0, 300, 0, 180, 0) mm: the position in the unit said
    memberchk(Prep, [to, at, onto]),
    atom(U),
    unit_noun(U, Unit),
    maplist(number, [X, Y, Z, R, P, W]),
    !,
    maplist([A]>>angle_bound_(A, A-degree), [R, P, W]),
    maplist([N, M]>>must_length_(N, Unit, M), [X, Y, Z], [Xm, Ym, Zm]).
goal_position_(Goal, xyzrpy(Xm, Ym, Zm, 0, 180, 0)) :-
    (   Goal = gl(Prep, U, [dim3(X, Y, Z)]),
        atom(U),
        unit_noun(U, Unit)
    ->  maplist([N, M]>>must_length_(N, Unit, M), [X, Y, Z], [Xm, Ym, Zm])
    ;   Goal = gl1(Prep, dim3(X, Y, Z))
    ->  inches_mm_([X, Y, Z], [Xm, Ym, Zm])
    ),
    memberchk(Prep, [to, at, onto]),
    maplist(number, [X, Y, Z]).

% A relative goal (issue 13): gl(rel(Dir, Dist), Noun, Adjs), `50 mm
% above the nut`; V the offset in mm in the world's axes (above/below:
% z, left_of/right_of: y, in_front_of/behind: -x/+x, as up, left and
% back/forward).  Dist `clearance` (`above the nut`) is relative_clearance/1.
% beside (`next to X`, `beside X`): V is beside(Mm), Mm from X's frame
% horizontally towards where the moving frame is now (the executor
% knows where that is; straight above X: towards the robot, -x);
% without a distance beside(clearance): clear of X by the clearance
% (the executor adds the sizes of X and of what moves).
goal_relative_(gl(rel(Dir, Dist), N, Adjs), f(N, Adjs), V) :-
    atom(N),
    (   Dist = dist(Q, UnitNoun)
    ->  (   unit_noun(UnitNoun, Unit)
        ->  true
        ;   Unit = UnitNoun
        ),
        must_length_(Q, Unit, Mm)
    ;   Dist == clearance
    ->  relative_clearance(Mm)
    ),
    (   Dir == beside
    ->  (   Dist == clearance
        ->  V = beside(clearance)
        ;   V = beside(Mm)
        )
    ;   relative_direction_(Dir, v(X, Y, Z)),
        Dx is X * Mm, Dy is Y * Mm, Dz is Z * Mm,
        V = v(Dx, Dy, Dz)
    ).

relative_direction_(above, v(0, 0, 1)).
relative_direction_(below, v(0, 0, -1)).
relative_direction_(left_of, v(0, 1, 0)).
relative_direction_(right_of, v(0, -1, 0)).
% In front of X is X's side the robot faces, behind X the far side (the
% robot at the world's origin looks along +x: the disk is in front of
% the robot, the robot in front of the disk; an operator at the robot
% sees it so).
relative_direction_(in_front_of, v(-1, 0, 0)).
relative_direction_(behind, v(1, 0, 0)).

%!  relative_clearance(-Mm) is det.
%
%   The default clearance of a relative goal without a distance (`above
%   the nut`): 50 mm.

relative_clearance(50).

conj_(Prep, Rel) :-
    conjunction(Prep, Rel, _),
    !.

%!  conjunction(?Preposition, ?Relation, ?EqWord) is nondet.
%
%   The one table of conjunctions: a goal's preposition, the relation
%   of the goal frame it asks for (at | on | in: move_to/3's Conj, the
%   world model's arc labels) and the word of the task equation
%   (taskeq.pl's move(Frame, to|onto|into, Target)).

conjunction(to, at, to).
conjunction(onto, on, onto).
conjunction(into, in, into).
conjunction(at, at, to).
conjunction(on, on, onto).
conjunction(in, in, into).

vector_noun_(xyzrpy).
vector_noun_(xyzrpyg).
vector_noun_(position).

% A goal naming a vector: gl1(Prep, dimN(...)), or a vector noun with the
% vector among its adjectives.
goal_vector_(Goal, Numbers) :-
    compound(Goal),
    (   Goal = gl1(_, Vec)
    ->  true
    ;   compound_name_arguments(Goal, _, [_, N, Adjs]),
        vector_noun_(N),
        member(Vec, Adjs),
        compound(Vec),
        compound_name_arity(Vec, Dim, _),
        sub_atom(Dim, 0, _, _, dim)
    ),
    compound_name_arguments(Vec, _, Numbers),
    maplist(number, Numbers).

% xyzrpy in inches and degrees (5.6.2), six numbers or seven with the
% gripper opening.
pose_([X, Y, Z, R, P, W], xyzrpy(Xm, Ym, Zm, R, P, W), keep) :-
    !,
    maplist([A]>>angle_bound_(A, A-degree), [R, P, W]),
    inches_mm_([X, Y, Z], [Xm, Ym, Zm]).
pose_([X, Y, Z, R, P, W, G], xyzrpy(Xm, Ym, Zm, R, P, W), Gi) :-
    !,
    maplist([A]>>angle_bound_(A, A-degree), [R, P, W]),
    inches_mm_([X, Y, Z], [Xm, Ym, Zm]),
    whole_(gripper_units, G, Gi).
pose_(Ns, _, _) :-
    length(Ns, L),
    throw(error(tskmstr(bad_quantity(pose_numbers(L))), _)).

inches_mm_(Is, Ms) :-
    maplist([I, M]>>scaled_(I, 25.4, inch, M), Is, Ms).

% The robot's joint position in hundredths of a degree: six numbers, or
% seven with the gripper.
joints_(Ns, move_joints(Joints, Grip)) :-
    (   length(Ns, 7)
    ->  append(J, [G], Ns),
        whole_(gripper_units, G, Grip)
    ;   length(Ns, 6)
    ->  J = Ns,
        Grip = keep
    ;   length(Ns, L),
        throw(error(tskmstr(bad_quantity(joint_numbers(L))), _))
    ),
    maplist([H, D]>>( whole_(joint_units, H, Hi),
                      D is Hi / 100 ), J, Joints).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(no_distance(Dir)), _)) -->
    [ '~w how far? say a distance (~w 1 inch, ~w 20 mm)'-[Dir, Dir, Dir] ].
prolog:message(error(tskmstr(bad_quantity(Q)), _)) -->
    quantity_(Q).

prolog:message(error(tskmstr(path_through(Words)), _)) -->
    [ 'Cannot move through ~w: what moves would collide with it (a path \c
       through a part is refused; nothing was sent)'-[Words] ].

quantity_(length(N, U)) -->
    [ '~w ~w is not a distance (use inches, cm or mm)'-[N, U] ].
quantity_(angle(N, U)) -->
    [ '~w ~w is not an angle (use degrees or radians)'-[N, U] ].
quantity_(angle_too_large(N-U, Max)) -->
    { plural_(U, Us) },
    [ '~w ~w is more than a full turn (at most ~w degrees either way); \c
       nothing was sent'-[N, Us, Max] ].
quantity_(too_large(N, U)) -->
    { plural_(U, Us) },
    [ '~w ~w is too large a number for any cell; nothing was sent'-[N, Us] ].
quantity_(fraction(gripper_units, N)) -->
    [ '~w gripper units: the gripper takes whole units (0 to 100); \c
       nothing was sent'-[N] ].
quantity_(fraction(joint_units, N)) -->
    [ '~w: a robot position gives each joint in whole hundredths of a \c
       degree; nothing was sent'-[N] ].
quantity_(gripper_units(N, U)) -->
    [ 'the gripper opens and closes in units, not ~w ~w'-[N, U] ].
quantity_(pose_numbers(L)) -->
    [ 'an xyzrpy position has six numbers (or seven with the gripper), \c
       not ~d'-[L] ].
quantity_(joint_numbers(L)) -->
    [ 'a robot position has six joint values (or seven with the \c
       gripper), not ~d'-[L] ].

plural_(degree, degrees) :- !.
plural_(radian, radians) :- !.
plural_(inch, inches) :- !.
plural_(U, U).

/*  Kinematics of TSKMSTR: homogeneous transforms (thesis appendix A) and
    the robots of the cell (forward and closed-form inverse kinematics),
    over the C++/Eigen core in c_ext/.  See doc/kinematics.md.
*/
:- module(kinematics,
          [ ht_identity/1,          % -T
            ht_compose/3,           % +A, +B, -AB
            ht_compose_list/2,      % +Ts, -T
            ht_inverse/2,           % +T, -Inv
            ht_trans/4,             % +X, +Y, +Z, -T
            ht_rot/3,               % +Axis, +Deg, -T
            ht_rot_axis/3,          % +v(Kx,Ky,Kz), +Deg, -T
            ht_rpy/4,               % +Roll, +Pitch, +Yaw, -T
            xyzrpy_ht/2,            % +xyzrpy(X,Y,Z,R,P,Yw), -T
            ht_xyzrpy/2,            % +T, -xyzrpy(X,Y,Z,R,P,Yw)
            euler_ht/2,             % +euler(Phi,Theta,Psi), -T
            ht_euler/2,             % +T, -euler(Phi,Theta,Psi)
            ht_apply/3,             % +T, +v(X,Y,Z), -v(X1,Y1,Z1)
            ht_is_rigid/1,          % +T
            ht_distance/3,          % +A, +B, -D
            ht_is_identity/1,       % +HT
            robot_load/2,           % +File, -Robot
            robot_property/2,       % +Robot, ?Property
            robot_ht_mm/3,          % +Robot, +HT, -HTmm
            mm_ht_robot/3,          % +Robot, +HTmm, -HT
            robot_motion_time/4,    % +Robot, +From, +To, -Seconds
            robot_motion_time/5,    % +Robot, +From, +To, +Options, -Secs
            robot_fk/3,             % +Robot, +Joints, -T6
            robot_fk_tool/3,        % +Robot, +Joints, -G
            robot_fk_tool_sweep/5,  % +Robot, +Joints0, +Joints1, +N, -Gs
            robot_fk_tool_sweep_test/6, % +Robot, +Joints0, +Joints1, +N,
                                    % +Test, -Flagged
            sweep_test_clear/2,     % +Test, +G
            sweep_test_compile/2,   % +Test, -Compiled
            ht_points_world/3,      % +HT, +Points, -WPoints
            ht_corners_world/5,     % +HT, +Poly, +Z, -Vs, ?Tail
            robot_line_step_devs/8, % +Robot, +Line, +Sa, +Qa, +Sb, +Qb,
                                    % +Us, -Devs
            robot_link_frames/3,    % +Robot, +Joints, -Frames
            robot_tool_t6/3,        % +Robot, +G, -T6
            robot_ik/3,             % +Robot, +T6, -Solutions
            robot_ik_all/3,         % +Robot, +T6, -Solutions
            robot_ik_nearest/4,     % +Robot, +T6, +Current, -Joints
            robot_ik_nearest/5,     % +Robot, +T6, +Current, -Config, -Joints
            robot_check_joints/2,   % +Robot, +Joints
            robot_joints_units/3,   % +Robot, +Joints, -Units
            robot_units_joints/3,   % +Robot, +Units, -Joints
            robot_gripper_units/3,  % +Robot, +Width, -Units
            robot_units_gripper/3   % +Robot, +Units, -Width
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(paths).
:- use_module(native).
:- use_foreign_library(tskmstr_foreign(kinematics4pl)).

/** <module> Homogeneous transforms and robot kinematics

An HT (thesis A.3) is the term

    ht(v(Nx,Ny,Nz), v(Ox,Oy,Oz), v(Ax,Ay,Az), v(Px,Py,Pz))

the columns n, o, a, p of the 4x4 matrix.  Angles are degrees at this
API; lengths are in the unit of whatever they come from (millimetres in
the cell, the robot's `length_unit` for robot_fk/3 and friends).

The HT predicates are foreign (c_ext/kinematics4pl.cpp) and check their
own arguments: a non-HT is a type_error(ht, T), a non-number inside an
instantiation or type error, a non-finite float a domain error.  They are
det.  Predicates that rely on R being a rotation (ht_inverse/2,
ht_xyzrpy/2, ht_euler/2, the IK) raise domain_error(orthonormal_ht, T)
when R'R differs from I by more than 1e-5 in any entry or det R is not 1.
Nothing thrown in C++ escapes: a failure below the foreign predicates
(memory, a failed Eigen check) is error(tskmstr(native(kinematics4pl,
What, Detail)), _) (prolog/native.pl, doc/interfaces.md).
*/

%!  ht_identity(-T) is det.
%
%   T is the identity transform.

ht_identity(ht(v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0),
               v(0.0, 0.0, 0.0))).

%!  ht_compose(+A, +B, -AB) is det.
%
%   AB is the product A.B (B expressed in A's frame).  Foreign.
%   @error type_error(ht, X) if A or B is not an HT.

%!  ht_compose_list(+Ts, -T) is det.
%
%   T is the product of the HTs in list Ts, left to right; the identity
%   for [].  Foreign.
%   @error type_error(list, Ts), type_error(ht, X)

%!  ht_inverse(+T, -Inv) is det.
%
%   Inv is T^-1 by orthonormality (A.3): R' and -R'p.  Foreign.
%   @error domain_error(orthonormal_ht, T)

%!  ht_trans(+X, +Y, +Z, -T) is det.
%
%   T is Trans(X, Y, Z).  Foreign.
%   @error instantiation_error, type_error(number, X),
%          domain_error(finite_number, X) for a bad number

%!  ht_rot(+Axis, +Deg, -T) is det.
%
%   T is Rot(Axis, Deg), Axis one of x, y, z.  Exact at multiples of 90.
%   Foreign.
%   @error domain_error(axis, Axis)

%!  ht_rot_axis(+K, +Deg, -T) is det.
%
%   T is Rot(k, Deg) about the vector K = v(Kx,Ky,Kz).  Foreign.
%   @error domain_error(non_zero_vector, K)

%!  ht_rpy(+Roll, +Pitch, +Yaw, -T) is det.
%
%   T is RPY(Roll, Pitch, Yaw) = Rot(z,Roll).Rot(y,Pitch).Rot(x,Yaw)
%   (A.2).  Foreign.
%   @error instantiation_error, type_error(number, X),
%          domain_error(finite_number, X) for a bad number

%!  xyzrpy_ht(+Pose, -T) is det.
%
%   T is Trans(X,Y,Z).RPY(R,P,Yw) for Pose = xyzrpy(X,Y,Z,R,P,Yw).
%   Foreign.
%   @error type_error(xyzrpy, Pose)

%!  ht_xyzrpy(+T, -Pose) is det.
%
%   Pose = xyzrpy(X,Y,Z,R,P,Yw) with xyzrpy_ht(Pose, T); R and Yw in
%   [-180,180], P in [-90,90].  At pitch +-90 (gimbal lock, cos(pitch)
%   below 1e-12) Yw is 0 and R carries the rotation about z.  Foreign.
%   @error domain_error(orthonormal_ht, T)

%!  euler_ht(+Euler, -T) is det.
%
%   T is Euler(Phi,Theta,Psi) = Rot(z,Phi).Rot(y,Theta).Rot(z,Psi) (A.2)
%   for Euler = euler(Phi, Theta, Psi).  Foreign.
%   @error type_error(euler, E), and as ht_trans/4 for a bad angle

%!  ht_euler(+T, -Euler) is det.
%
%   Euler = euler(Phi,Theta,Psi) of T's rotation, Theta in [0,180].  At
%   Theta 0 or 180 Psi is 0.  Foreign.
%   @error domain_error(orthonormal_ht, T)

%!  ht_apply(+T, +V, -V1) is det.
%
%   V1 is the point V = v(X,Y,Z) transformed by T.  Foreign.
%   @error type_error(ht, T), type_error(vector, V)

%!  ht_is_rigid(+T) is semidet.
%
%   True when T's rotation is orthonormal with det 1 (tolerance 1e-5).
%   Foreign.
%   @error type_error(ht, T)

%!  ht_distance(+A, +B, -D) is det.
%
%   D is the largest absolute difference between corresponding entries
%   of the HTs A and B (rotation and translation alike).
%   @error type_error(ht, X) if A or B is not an HT

ht_distance(ht(N1, O1, A1, P1), ht(N2, O2, A2, P2), D) :-
    !,
    foldl(v_distance_, [N1, O1, A1, P1], [N2, O2, A2, P2], 0, D).
ht_distance(A, B, _) :-
    (   A = ht(_, _, _, _)
    ->  type_error(ht, B)
    ;   type_error(ht, A)
    ).

v_distance_(v(X1, Y1, Z1), v(X2, Y2, Z2), D0, D) :-
    !,
    D is max(D0, max(abs(X1 - X2), max(abs(Y1 - Y2), abs(Z1 - Z2)))).
v_distance_(V1, V2, _, _) :-
    type_error(ht_column, V1-V2).

%!  ht_is_identity(+HT) is semidet.
%   True when HT is the identity (exactly, as the conjunction `at`).
%   @error type_error(ht, HT) if HT is not an HT
ht_is_identity(HT) :-
    ht_identity_test_(HT, R),           % (foreign: twelve numbers at once)
    (   R == true
    ->  true
    ;   R == false
    ->  fail
    ;   compound(HT),
        HT = ht(v(A, B, C), v(D, E, F), v(G, H, I), v(J, K, L))
    ->  A =:= 1, E =:= 1, I =:= 1,
        B =:= 0, C =:= 0, D =:= 0, F =:= 0, G =:= 0, H =:= 0,
        J =:= 0, K =:= 0, L =:= 0
    ;   must_be(nonvar, HT),
        type_error(ht, HT)
    ).

                 /*******************************
                 *            ROBOTS            *
                 *******************************/

%!  robot_load(+File, -Robot) is det.
%
%   Robot is the robot described by the facts in File (read, not
%   consulted; see doc/kinematics.md and prolog/robots/).  Robot is an
%   opaque value; ask it with robot_property/2.  The native part is freed
%   by atom garbage collection when Robot is no longer referenced.
%   @error existence_error(source_sink, File), syntax errors, and
%          tskmstr(robot_file(File, Problem)) for a malformed description.

robot_load(File, Robot) :-
    must_be(nonvar, File),
    absolute_file_name(File, Path, [access(read), file_type(prolog)]),
    read_file_to_terms(Path, Facts, []),
    catch(robot_from_facts_(Facts, Path, Robot),
          robot_file_(Problem),
          throw(error(tskmstr(robot_file(Path, Problem)),
                      context(robot_load/2, _)))).

robot_from_facts_(Facts, Path, robot(Blob, Props)) :-
    maplist(known_fact_, Facts),
    one_fact_(Facts, name(Name)),
    must_be_file_(atom, Name, name(Name)),
    one_fact_(Facts, length_unit(Unit)),
    (   memberchk(Unit, [mm, m])
    ->  true
    ;   throw(robot_file_(bad(length_unit(Unit))))
    ),
    numlist(1, 6, Js),
    maplist(dh_row_(Facts), Js, Rows),
    maplist(limit_row_(Facts), Js, Limits),
    maplist(units_row_(Facts), Js, Units),
    one_fact_(Facts, home(Home)),
    home_check_(Home, Limits),
    one_fact_(Facts, base(BasePose)),
    pose_ht_(base(BasePose), BasePose, Base),
    one_fact_(Facts, tool(ToolPose)),
    pose_ht_(tool(ToolPose), ToolPose, Tool),
    optional_gripper_(Facts, Gripper),
    optional_gripper_box_(Facts, GripperBox),
    optional_speed_(Facts, joint_speed, JointSpeed),
    optional_speed_(Facts, gripper_speed, GripperSpeed),
    robot_new_(Rows, Limits, Blob),
    (   robot_closed_form_(Blob)
    ->  Closed = true
    ;   Closed = false
    ),
    append([ [ name(Name), length_unit(Unit), joint_count(6), dh(Rows),
               limits(Limits), units(Units), home(Home), base(Base),
               tool(Tool) ],
             Gripper, GripperBox, JointSpeed, GripperSpeed,
             [ closed_form(Closed), file(Path) ]
           ], Props).

known_fact_(F) :-
    (   var(F)
    ->  throw(robot_file_(bad(F)))
    ;   memberchk(F, [dh(J, _, _, _, _, _), limit(J, _, _), units(J, _, _)])
    ->  (   integer(J),
            between(1, 6, J)
        ->  true
        ;   throw(robot_file_(bad(F)))
        )
    ;   memberchk(F, [name(_), length_unit(_), home(_), base(_), tool(_),
                      gripper(_, _), gripper_box(_, _), joint_speed(_),
                      gripper_speed(_)])
    ->  true
    ;   throw(robot_file_(unknown_fact(F)))
    ).

% Exactly one fact unifying with Template.
one_fact_(Facts, Template) :-
    copy_term(Template, Pattern),
    include(subsumes_term(Pattern), Facts, Matches),
    (   Matches = [Template]
    ->  true
    ;   Matches = []
    ->  throw(robot_file_(missing(Pattern)))
    ;   throw(robot_file_(duplicate(Pattern)))
    ).

must_be_file_(Type, X, Fact) :-
    (   is_of_type(Type, X)
    ->  true
    ;   throw(robot_file_(bad(Fact)))
    ).

dh_row_(Facts, J, dh(Type, Theta, D, A, Alpha)) :-
    one_fact_(Facts, dh(J, Type, Theta, D, A, Alpha)),
    Fact = dh(J, Type, Theta, D, A, Alpha),
    must_be_file_(oneof([revolute, prismatic]), Type, Fact),
    maplist([X]>>must_be_file_(number, X, Fact), [Theta, D, A, Alpha]).

limit_row_(Facts, J, Lo-Hi) :-
    one_fact_(Facts, limit(J, Lo, Hi)),
    Fact = limit(J, Lo, Hi),
    must_be_file_(number, Lo, Fact),
    must_be_file_(number, Hi, Fact),
    (   Lo < Hi
    ->  true
    ;   throw(robot_file_(bad(Fact)))
    ).

units_row_(Facts, J, units(Per, Sign)) :-
    one_fact_(Facts, units(J, Per, Sign)),
    Fact = units(J, Per, Sign),
    must_be_file_(number, Per, Fact),
    (   Per > 0
    ->  true
    ;   throw(robot_file_(bad(Fact)))
    ),
    must_be_file_(oneof([1, -1]), Sign, Fact).

home_check_(Home, Limits) :-
    (   is_list(Home),
        length(Home, 6),
        maplist(number, Home)
    ->  true
    ;   throw(robot_file_(bad(home(Home))))
    ),
    (   nth1(J, Home, Q),
        nth1(J, Limits, Lo-Hi),
        \+ between_(Lo, Hi, Q)
    ->  throw(robot_file_(home_out_of_range(J, Q, Lo, Hi)))
    ;   true
    ).

pose_ht_(Fact, Pose, T) :-
    (   compound(Pose),
        Pose = xyzrpy(_, _, _, _, _, _)
    ->  catch(xyzrpy_ht(Pose, T), _, throw(robot_file_(bad(Fact))))
    ;   compound(Pose),
        Pose = ht(_, _, _, _)
    ->  (   catch(ht_is_rigid(Pose), _, fail)
        ->  T = Pose
        ;   throw(robot_file_(bad(Fact)))
        )
    ;   throw(robot_file_(bad(Fact)))
    ).

optional_gripper_(Facts, Gripper) :-
    (   one_fact_opt_(Facts, gripper(W, U))
    ->  Fact = gripper(W, U),
        (   W = width(W0, W1), U = units(U0, U1),
            number(W0), number(W1), W0 < W1,
            integer(U0), integer(U1), U0 =\= U1
        ->  Gripper = [gripper(W, U)]
        ;   throw(robot_file_(bad(Fact)))
        )
    ;   Gripper = []
    ).

%   gripper_box(box(X0, Y0, Z0, X1, Y1, Z1), fingers(L)): optional, the
%   gripper's volume in the tool frame (the length unit), X0 < X1,
%   Y0 < Y1, Z0 < Z1, its last L (0 =< L =< Z1 - Z0) towards Z1 the
%   fingers.
optional_gripper_box_(Facts, GripperBox) :-
    (   one_fact_opt_(Facts, gripper_box(B, F))
    ->  (   B = box(X0, Y0, Z0, X1, Y1, Z1), F = fingers(L),
            maplist(number, [X0, Y0, Z0, X1, Y1, Z1, L]),
            X0 < X1, Y0 < Y1, Z0 < Z1,
            L >= 0, L =< Z1 - Z0
        ->  GripperBox = [gripper_box(B, F)]
        ;   throw(robot_file_(bad(gripper_box(B, F))))
        )
    ;   GripperBox = []
    ).

%   joint_speed(DegPerSec) and gripper_speed(UnitsPerSec): optional, a
%   positive number when given.
optional_speed_(Facts, Name, Speed) :-
    Fact =.. [Name, S],
    (   one_fact_opt_(Facts, Fact)
    ->  (   number(S),
            S > 0
        ->  Speed = [Fact]
        ;   throw(robot_file_(bad(Fact)))
        )
    ;   Speed = []
    ).

one_fact_opt_(Facts, Template) :-
    copy_term(Template, Pattern),
    include(subsumes_term(Pattern), Facts, Matches),
    (   Matches = []
    ->  fail
    ;   Matches = [Template]
    ->  true
    ;   throw(robot_file_(duplicate(Pattern)))
    ).

between_(Lo, Hi, X) :-
    X >= Lo,
    X =< Hi.

%!  robot_property(+Robot, ?Property) is nondet.
%
%   Property is one of name(Atom), length_unit(mm|m), joint_count(6),
%   dh([dh(Type,ThetaOffset,D,A,Alpha), ...]), limits([Lo-Hi, ...]),
%   units([units(PerDegree,Sign), ...]), home(Joints), base(E), tool(Tool),
%   gripper(width(Min,Max), units(U0,U1)) and
%   gripper_box(box(X0,Y0,Z0,X1,Y1,Z1), fingers(L)) (when described),
%   joint_speed(DegPerSec) and gripper_speed(UnitsPerSec) (when
%   described: how fast the controller moves the joints and the
%   gripper set point), closed_form(Bool) and file(Path).  Semidet when
%   Property is bound (one property of each name); it fails for
%   gripper/2, gripper_box/2, joint_speed/1 or gripper_speed/1 on a robot
%   that does not describe it.
%   @error type_error(robot, Robot)
%   @error domain_error(robot_property, Property) for a property that no
%          robot has

robot_property(Robot, Property) :-
    robot_props_(Robot, Props),
    (   var(Property)
    ->  member(Property, Props)
    ;   functor(Property, Name, Arity),
        (   robot_property_name_(Name, Arity)
        ->  true
        ;   domain_error(robot_property, Property)
        ),
        functor(Generic, Name, Arity),
        memberchk(Generic, Props),
        Property = Generic
    ).

robot_property_name_(name, 1).
robot_property_name_(length_unit, 1).
robot_property_name_(joint_count, 1).
robot_property_name_(dh, 1).
robot_property_name_(limits, 1).
robot_property_name_(units, 1).
robot_property_name_(home, 1).
robot_property_name_(base, 1).
robot_property_name_(tool, 1).
robot_property_name_(gripper, 2).
robot_property_name_(gripper_box, 2).
robot_property_name_(joint_speed, 1).
robot_property_name_(gripper_speed, 1).
robot_property_name_(closed_form, 1).
robot_property_name_(file, 1).

robot_blob_(Robot, Blob) :-
    (   compound(Robot),
        Robot = robot(Blob, _)
    ->  true
    ;   must_be(nonvar, Robot),
        type_error(robot, Robot)
    ).

robot_props_(Robot, Props) :-
    (   compound(Robot),
        Robot = robot(_, Props)
    ->  true
    ;   must_be(nonvar, Robot),
        type_error(robot, Robot)
    ).

robot_prop_(Robot, Property) :-
    robot_props_(Robot, Props),
    memberchk(Property, Props).

% The foreign predicates check joint vectors themselves, raising the same
% errors (a NaN or an infinity is domain_error(finite_number, X) there
% too).
joints_check_(Joints) :-
    (   is_list(Joints),                % (the usual case, in one go)
        Joints = [Q1, Q2, Q3, Q4, Q5, Q6],
        finite_joint_(Q1), finite_joint_(Q2), finite_joint_(Q3),
        finite_joint_(Q4), finite_joint_(Q5), finite_joint_(Q6)
    ->  true
    ;   joints_check_full_(Joints)
    ).

% A number that is not a NaN or an infinity (the checks below pass it).
finite_joint_(X) :-
    (   integer(X)
    ->  true
    ;   float(X),
        float_class(X, Class),
        Class \== nan,
        Class \== infinite
    ).

joints_check_full_(Joints) :-
    must_be(list(number), Joints),
    (   length(Joints, 6)
    ->  true
    ;   domain_error(joint_vector_of_length_6, Joints)
    ),
    maplist(finite_check_, Joints).

finite_check_(X) :-
    (   float(X),
        float_class(X, Class),
        memberchk(Class, [nan, infinite])
    ->  domain_error(finite_number, X)
    ;   true
    ).

%!  robot_ht_mm(+Robot, +HT, -HTmm) is det.
%!  mm_ht_robot(+Robot, +HTmm, -HT) is det.
%
%   Convert a transform between the robot description's length unit
%   (robot_property(Robot, length_unit(U)), mm or m) and the world
%   model's millimetres.
%   @error type_error(robot, Robot)

robot_ht_mm(Robot, HT, HTmm) :-
    robot_mm_per_unit_(Robot, S),
    ht_scale_p_(HT, S, HTmm).

mm_ht_robot(Robot, HTmm, HT) :-
    robot_mm_per_unit_(Robot, S),
    Inv is 1 / S,
    ht_scale_p_(HTmm, Inv, HT).

robot_mm_per_unit_(Robot, S) :-
    once(robot_property(Robot, length_unit(U))),
    (   U == m
    ->  S = 1000
    ;   S = 1
    ).

ht_scale_p_(HT, S, HTs) :-
    (   S =:= 1
    ->  HTs = HT
    ;   HT = ht(N, O, A, v(X, Y, Z)),
        X1 is X * S, Y1 is Y * S, Z1 is Z * S,
        HTs = ht(N, O, A, v(X1, Y1, Z1))
    ).

%!  robot_fk(+Robot, +Joints, -T6) is det.
%
%   T6 is the flange pose in the robot's base frame for Joints, a list of
%   six joint values (degrees; the length unit for a prismatic joint):
%   the product A1...A6 of appendix A.4.  No E and no TOOL.
%   @error type_error(list(number), Joints),
%          domain_error(joint_vector_of_length_6, Joints),
%          domain_error(finite_number, X) for a NaN or infinite joint

robot_fk(Robot, Joints, T6) :-
    robot_blob_(Robot, Blob),
    robot_fk_(Blob, Joints, T6).      % checks Joints as joints_check_/1

%!  robot_fk_tool(+Robot, +Joints, -G) is det.
%
%   G = E.T6.TOOL, the gripper frame in the cell (thesis 2.1), with E and
%   TOOL the robot's base and tool transforms.
%   @error as robot_fk/3

robot_fk_tool(Robot, Joints, G) :-
    robot_fk(Robot, Joints, T6),
    robot_prop_(Robot, base(E)),
    robot_prop_(Robot, tool(Tool)),
    ht_compose_list([E, T6, Tool], G).

%!  robot_fk_tool_sweep(+Robot, +Joints0, +Joints1, +N, -Gs) is det.
%
%   Gs is the list of the N gripper poses robot_fk_tool/3 gives at the
%   joints Joints0 + (I / N)(Joints1 - Joints0), I = 1..N, each joint
%   computed as `X is A + I / N * (B - A)`: the samples of a MOVETO's
%   joint sweep (kinematics_path:joint_sweep/5) in one foreign call,
%   every pose bit for bit the one robot_fk_tool/3 gives.
%   @error as robot_fk/3 for Joints0 and Joints1
%   @error type_error(integer, N), domain_error(positive_integer, N)

robot_fk_tool_sweep(Robot, Joints0, Joints1, N, Gs) :-
    robot_blob_(Robot, Blob),
    robot_prop_(Robot, base(E)),
    robot_prop_(Robot, tool(Tool)),
    robot_fk_sweep_(Blob, E, Tool, Joints0, Joints1, N, Gs).

%!  robot_fk_tool_sweep_test(+Robot, +Joints0, +Joints1, +N, +Test,
%!                           -Flagged) is det.
%
%   The samples of robot_fk_tool_sweep/5 (the same N poses, bit for
%   bit), each given a quick bound test in the same foreign call:
%   Flagged is the list of I-G, I increasing, of the samples the test
%   could not show clear, G the sample's gripper pose.  Test is
%
%       sweep_test(TableZ, Tol, Things)
%
%   Things a list of thing(C, R, h(Hx, Hy, Hz), Points, Spheres): what
%   moves with the gripper, C = v(X, Y, Z) the middle of the box (half
%   sides Hx, Hy, Hz along the gripper frame's axes) round its Points
%   ([v(X, Y, Z), ...]), R the radius about C enclosing them, all in
%   the gripper frame; Spheres a list of sphere(Where, Rs, Obstacles),
%   Where `self` (about C) or own(v(X, Y, Z)) (about its own centre,
%   gripper frame), Obstacles the spheres [s(X, Y, Z, R), ...] (world)
%   it must stay clear of.  A sample is clear when every thing is above
%   the table (C's height less R, else its box's lowest corner less
%   1.0e-6, is at least TableZ - Tol, else no point is more than Tol
%   below TableZ) and every sphere overlaps no obstacle sphere by more
%   than Tol: safety.pl's quick test, which safety_scene_sweep_test/2
%   gives in this form, computed operation for operation as safety.pl
%   does (doc/kinematics.md, "The sweep's pre-test").
%   @error as robot_fk_tool_sweep/5; type_error(sweep_test, Test)

robot_fk_tool_sweep_test(Robot, Joints0, Joints1, N, Test, Flagged) :-
    robot_blob_(Robot, Blob),
    robot_prop_(Robot, base(E)),
    robot_prop_(Robot, tool(Tool)),
    robot_fk_sweep_test_(Blob, E, Tool, Joints0, Joints1, N, Test, Flagged).

%!  sweep_test_clear(+Test, +G) is semidet.
%
%   True when the test Test of robot_fk_tool_sweep_test/6 shows the one
%   gripper pose G (an HT) clear: what that predicate does for each
%   sample, for a single pose (safety.pl's check of a target).
%   @error type_error(sweep_test, Test), type_error(ht, G)

%!  sweep_test_compile(+Test, -Compiled) is det.
%
%   Compiled is the test Test of robot_fk_tool_sweep_test/6 read once
%   into the library (an atom, a blob): given for Test to that predicate
%   or to sweep_test_clear/2 it tests as Test does, without reading the
%   term at every call (safety.pl compiles each scene's test once).
%   @error type_error(sweep_test, Test) as robot_fk_tool_sweep_test/6

%!  ht_points_world(+HT, +Points, -WPoints) is semidet.
%!  ht_corners_world(+HT, +Poly, +Z, -Vs, ?Tail) is semidet.
%
%   Points (v(X, Y, Z) terms), or the corners X-Y of Poly at height Z
%   (the difference list Vs-Tail, in Poly's order), placed by HT: each
%   coordinate, Wx = Px + X * Nx + Y * Ox + Z * Ax and so on, computed
%   as Prolog's is/2 computes that sum, left to right, bit for bit (no
%   fused multiply-add, no sign of zero changed: safety.pl's
%   point_world_/3), in one foreign call.  Only for an HT whose twelve
%   numbers are floats and coordinates that are floats or integers; fails
%   for anything else, and when a coordinate would not be finite (is/2
%   raises an evaluation error there), leaving the case to the caller's
%   Prolog arithmetic.

%!  robot_line_step_devs(+Robot, +Line, +Sa, +Qa, +Sb, +Qb, +Us, -Devs)
%!      is det.
%
%   The straight-line step test of kinematics_path.pl (a step of its
%   line from Sa, joints Qa, to Sb, joints Qb) in one foreign call:
%   Devs is, for each U of Us, Mm-Deg, how far the gripper pose
%   (robot_fk_tool/3) at the joints `A + U * (B - A)` is from Line at
%   `Sa + U * (Sb - Sa)`, as kinematics_path's line_dev_/5 measures it,
%   bit for bit.  Line is that module's line(P0, P1, Qa, Qb, Theta,
%   Len): the two end positions v(X, Y, Z), their unit quaternions
%   q(W, X, Y, Z) (Qb on Qa's side), the angle between them (radians)
%   and the length (mm).
%   @error as robot_fk/3 for Qa and Qb; type_error(path_line, Line)

robot_line_step_devs(Robot, Line, Sa, Qa, Sb, Qb, Us, Devs) :-
    robot_blob_(Robot, Blob),
    robot_prop_(Robot, base(E)),
    robot_prop_(Robot, tool(Tool)),
    line_step_dev_(Blob, E, Tool, Line, Sa, Qa, Sb, Qb, Us, Devs).

%!  robot_link_frames(+Robot, +Joints, -Frames) is det.
%
%   Frames is [T0, T1, ..., T6]: the frame of each link along the DH
%   chain in the robot's base frame, T0 the identity and Ti = A1...Ai
%   (appendix A.4), so T6 is robot_fk/3's flange.  The origins of
%   successive frames are the end points of the arm's links (for
%   drawing the arm; the cell view, prolog/view/view_svg.pl).  No E and
%   no TOOL; lengths in the robot's length unit.
%   @error as robot_fk/3

robot_link_frames(Robot, Joints, [T0|Frames]) :-
    robot_props_(Robot, _),
    joints_check_(Joints),
    robot_prop_(Robot, dh(Rows)),
    ht_identity(T0),
    foldl(link_frame_, Rows, Joints, Frames, T0, _).

% Standard DH (A.4): A = Rot(z, theta).Trans(0, 0, d).Trans(a, 0, 0).
% Rot(x, alpha), with theta = q + offset for a revolute joint and
% d = q + d0 for a prismatic one.
link_frame_(dh(Type, Theta0, D0, A, Alpha), Q, T, T0, T) :-
    (   Type == prismatic
    ->  Theta = Theta0,
        D is D0 + Q
    ;   Theta is Theta0 + Q,
        D = D0
    ),
    ht_rot(z, Theta, Rz),
    ht_trans(A, 0, D, Tr),
    ht_rot(x, Alpha, Rx),
    ht_compose_list([T0, Rz, Tr, Rx], T).

%!  robot_tool_t6(+Robot, +G, -T6) is det.
%
%   T6 = E^-1.G.TOOL^-1: the flange pose that puts the gripper at G in
%   the cell.
%   @error domain_error(orthonormal_ht, G)

robot_tool_t6(Robot, G, T6) :-
    robot_prop_(Robot, base(E)),
    robot_prop_(Robot, tool(Tool)),
    ht_inverse(E, EInv),
    ht_inverse(Tool, ToolInv),
    ht_inverse(G, _),               % G must be rigid
    ht_compose_list([EInv, G, ToolInv], T6).

%!  robot_ik(+Robot, +T6, -Solutions) is det.
%
%   Solutions lists the closed-form solutions for flange pose T6 that lie
%   within the joint limits, each a pair Config-Joints with Config =
%   config(Shoulder, Elbow, Wrist), Shoulder right|left, Elbow up|down,
%   Wrist noflip|flip (doc/kinematics.md defines them).  At most 8;
%   coinciding branches at singularities appear once.  Each joint is
%   brought into its limits by 360-degree shifts where it can be (nearest
%   0); solutions that cannot are left out.  Free joints at singularities
%   (q1 with the wrist centre on the shoulder axis, q4 at q5 = 0) are 0.
%   @error tskmstr(out_of_reach(T6)) if there is no solution at all
%   @error tskmstr(out_of_joint_range(J, Deg, Lo, Hi)) if there are
%          solutions but none within limits: joint J at Deg of the
%          solution with fewest joints out of range
%   @error tskmstr(no_closed_form(Name)) for a robot outside the
%          PUMA-like class
%   @error domain_error(orthonormal_ht, T6)

robot_ik(Robot, T6, Solutions) :-
    robot_blob_(Robot, Blob),
    robot_ik_(Blob, T6, [0, 0, 0, 0, 0, 0], limits, Result),
    ik_result_(Result, Robot, T6, robot_ik/3, solutions(Solutions)).

%!  robot_ik_all(+Robot, +T6, -Solutions) is det.
%
%   As robot_ik/3 but ignoring the joint limits: every closed-form
%   solution, angles in (-180, 180].
%   @error tskmstr(out_of_reach(T6)), tskmstr(no_closed_form(Name))

robot_ik_all(Robot, T6, Solutions) :-
    robot_blob_(Robot, Blob),
    robot_ik_(Blob, T6, [0, 0, 0, 0, 0, 0], all, Result),
    ik_result_(Result, Robot, T6, robot_ik_all/3, solutions(Solutions)).

%!  robot_ik_nearest(+Robot, +T6, +Current, -Joints) is det.
%!  robot_ik_nearest(+Robot, +T6, +Current, -Config, -Joints) is det.
%
%   Joints is the in-limit solution for T6 nearest the joint vector
%   Current (least sum of squared joint differences, each joint shifted
%   by 360 degrees to the in-limit value nearest Current); Config its
%   configuration.  At singularities the free joints keep their values
%   in Current.
%   @error as robot_ik/3, and the errors of a bad joint vector Current

robot_ik_nearest(Robot, T6, Current, Joints) :-
    ik_nearest_(Robot, T6, Current, _, Joints, robot_ik_nearest/4).

robot_ik_nearest(Robot, T6, Current, Config, Joints) :-
    ik_nearest_(Robot, T6, Current, Config, Joints, robot_ik_nearest/5).

ik_nearest_(Robot, T6, Current, Config, Joints, PI) :-
    robot_blob_(Robot, Blob),
    robot_ik_(Blob, T6, Current, nearest, Result),  % checks Current
    ik_result_(Result, Robot, T6, PI, nearest(Config, Joints)).

ik_result_(Result, Robot, T6, PI, Expected) :-
    (   Result = Expected
    ->  true
    ;   Result == out_of_reach
    ->  throw(error(tskmstr(out_of_reach(T6)), context(PI, _)))
    ;   Result = out_of_joint_range(J, Q)
    ->  robot_prop_(Robot, limits(Limits)),
        nth1(J, Limits, Lo-Hi),
        throw(error(tskmstr(out_of_joint_range(J, Q, Lo, Hi)),
                    context(PI, _)))
    ;   Result == no_closed_form
    ->  robot_prop_(Robot, name(Name)),
        throw(error(tskmstr(no_closed_form(Name)), context(PI, _)))
    ).

%!  robot_check_joints(+Robot, +Joints) is det.
%
%   True when every joint value lies within its limits (as given, no
%   360-degree shifts).
%   @error tskmstr(out_of_joint_range(J, Value, Lo, Hi)) for the first
%          joint J outside its limits
%   @error type and domain errors for a bad joint vector, as
%          robot_fk/3 (domain_error(finite_number, X) for NaN or inf)

robot_check_joints(Robot, Joints) :-
    (   within_limits_(Robot, Joints)
    ->  true
    ;   check_joints_(Robot, Joints)
    ).

% The common case in one pass (a plan checks every waypoint): six
% numbers, each in its limits.  A NaN or an infinity is never in them
% (comparisons with a NaN are false), so anything else goes the long
% way, which raises the error.
within_limits_(Robot, Joints) :-
    compound(Robot),
    Robot = robot(_, Props),
    memberchk(limits(Limits), Props),
    within_limits_list_(Joints, Limits),
    length(Joints, 6).

within_limits_list_([], []).
within_limits_list_([Q|Qs], [Lo-Hi|Ls]) :-
    number(Q),
    Q >= Lo,
    Q =< Hi,
    within_limits_list_(Qs, Ls).

check_joints_(Robot, Joints) :-
    joints_check_(Joints),
    robot_prop_(Robot, limits(Limits)),
    (   nth1(J, Joints, Q),
        nth1(J, Limits, Lo-Hi),
        \+ between_(Lo, Hi, Q)
    ->  throw(error(tskmstr(out_of_joint_range(J, Q, Lo, Hi)),
                    context(robot_check_joints/2, _)))
    ;   true
    ).

%!  robot_joints_units(+Robot, +Joints, -Units) is det.
%
%   Units are the controller's integers for Joints: each
%   round(Sign * PerDegree * Q) (round/1: to nearest, halves away from
%   zero).  For the Excalibur PerDegree is 100 (hundredths of a degree),
%   so the round trip is exact to 0.005 degree.
%   @error type and domain errors for a bad joint vector, as
%          robot_fk/3 (domain_error(finite_number, X) for NaN or inf)

robot_joints_units(Robot, Joints, Units) :-
    joints_check_(Joints),
    robot_prop_(Robot, units(Us)),
    maplist(joint_units_, Joints, Us, Units).

% (a named helper, not a lambda: nothing copied per call)
joint_units_(Q, units(Per, Sign), U) :-
    U is round(Sign * Per * Q).

%!  robot_motion_time(+Robot, +From, +To, -Seconds) is det.
%
%   Seconds is how long the controller takes to move from From to To,
%   each Joints-Gripper (six angles in degrees, the gripper set point in
%   gripper units), at the robot description's joint_speed(DegPerSec)
%   and gripper_speed(UnitsPerSec): the joints move together, so the
%   joint time is the largest joint travel over the joint speed; the
%   gripper moves at the same time; Seconds is the larger of the two.
%   @error existence_error(joint_speed, Name) or
%          existence_error(gripper_speed, Name) when the description
%          does not give the speed
%   @error the errors of robot_fk/3 for a bad joint vector,
%          type_error(number, G) for a bad gripper set point

robot_motion_time(Robot, From, To, Seconds) :-
    must_be(pair, From),
    must_be(pair, To),
    From = Joints0-G0,
    To = Joints-G,
    joints_check_(Joints0),
    joints_check_(Joints),
    must_be(number, G0),
    must_be(number, G),
    robot_speed_(Robot, joint_speed, JS),
    robot_speed_(Robot, gripper_speed, GS),
    foldl(max_travel_, Joints0, Joints, 0, Max),
    Seconds is max(Max / JS, abs(G - G0) / GS).

%!  robot_motion_time(+Robot, +From, +To, +Options, -Seconds) is det.
%
%   As robot_motion_time/4 at speed(Percent) of the description's speeds
%   (an option; default 100): the controller's `SPEED Percent`
%   (doc/protocols.md).
%   @error type_error(between(1, 100), Percent), and those of
%          robot_motion_time/4

robot_motion_time(Robot, From, To, Options, Seconds) :-
    must_be(list, Options),
    (   memberchk(speed(P), Options)
    ->  must_be(between(1, 100), P)
    ;   P = 100
    ),
    robot_motion_time(Robot, From, To, Full),
    Seconds is Full * 100 / P.

max_travel_(A, B, M0, M) :-
    M is max(M0, abs(A - B)).

robot_speed_(Robot, Name, Speed) :-
    Property =.. [Name, Speed],
    (   robot_prop_(Robot, Property)
    ->  true
    ;   robot_prop_(Robot, name(Robot1)),
        existence_error(Name, Robot1)
    ).

%!  robot_units_joints(+Robot, +Units, -Joints) is det.
%
%   Joints (floats, degrees) for the controller integers Units: each
%   U / (Sign * PerDegree).
%   @error type_error(list(integer), Units),
%          domain_error(joint_vector_of_length_6, Units)

robot_units_joints(Robot, Units, Joints) :-
    must_be(list(integer), Units),
    (   length(Units, 6)
    ->  true
    ;   domain_error(joint_vector_of_length_6, Units)
    ),
    robot_prop_(Robot, units(Us)),
    maplist(units_joint_, Units, Us, Joints).

units_joint_(U, units(Per, Sign), Q) :-
    Q is float(U) / (Sign * Per).

%!  robot_gripper_units(+Robot, +Width, -Units) is det.
%
%   Units is the controller's gripper opening for a finger gap Width (the
%   robot's length unit), linear between the robot's
%   gripper(width(W0,W1), units(U0,U1)) and rounded to an integer.
%   @error domain_error(gripper_width(W0, W1), Width) outside the range
%   @error existence_error(gripper, Name) for a robot without a gripper

robot_gripper_units(Robot, Width, Units) :-
    must_be(number, Width),
    robot_gripper_(Robot, W0, W1, U0, U1),
    (   between_(W0, W1, Width)
    ->  Units is round(U0 + (Width - W0) * (U1 - U0) / (W1 - W0))
    ;   domain_error(gripper_width(W0, W1), Width)
    ).

%!  robot_units_gripper(+Robot, +Units, -Width) is det.
%
%   Width is the finger gap for the controller's gripper Units.
%   @error domain_error(gripper_units(U0, U1), Units) outside the range

robot_units_gripper(Robot, Units, Width) :-
    must_be(integer, Units),
    robot_gripper_(Robot, W0, W1, U0, U1),
    (   between_(min(U0, U1), max(U0, U1), Units)
    ->  Width is W0 + (Units - U0) * (W1 - W0) / float(U1 - U0)
    ;   domain_error(gripper_units(U0, U1), Units)
    ).

robot_gripper_(Robot, W0, W1, U0, U1) :-
    (   robot_prop_(Robot, gripper(width(W0, W1), units(U0, U1)))
    ->  true
    ;   robot_prop_(Robot, name(Name)),
        existence_error(gripper, Name)
    ).

                 /*******************************
                 *           MESSAGES           *
                 *******************************/

:- multifile prolog:message//1.

prolog:message(error(tskmstr(out_of_reach(T6)), _)) -->
    [ 'Out of reach: no arm configuration reaches ' ],
    pose_(T6).
prolog:message(error(tskmstr(out_of_joint_range(J, Q, Lo, Hi)), _)) -->
    [ 'Out of joint range: joint ~w would be at ~2f, its limits are ~w to ~w'
      -[J, Q, Lo, Hi] ].
prolog:message(error(tskmstr(no_closed_form(Name)), _)) -->
    [ 'No closed-form inverse kinematics for robot ~w'-[Name] ].
prolog:message(error(tskmstr(robot_file(File, Problem)), _)) -->
    [ 'Bad robot description ~w: '-[File] ],
    robot_file_problem_(Problem).

pose_(T6) -->
    (   { catch(ht_xyzrpy(T6, xyzrpy(X, Y, Z, R, P, W)), _, fail) }
    ->  [ 'x ~2f y ~2f z ~2f, roll ~2f pitch ~2f yaw ~2f'-[X, Y, Z, R, P, W] ]
    ;   [ '~p'-[T6] ]
    ).

robot_file_problem_(missing(F)) -->
    [ 'missing fact ~p'-[F] ].
robot_file_problem_(duplicate(F)) -->
    [ 'more than one fact ~p'-[F] ].
robot_file_problem_(unknown_fact(F)) -->
    [ 'unknown fact ~p'-[F] ].
robot_file_problem_(bad(F)) -->
    [ 'bad fact ~p'-[F] ].
robot_file_problem_(home_out_of_range(J, Q, Lo, Hi)) -->
    [ 'home joint ~w at ~w is outside ~w to ~w'-[J, Q, Lo, Hi] ].

/*  Paths of the gripper, checked waypoint by waypoint (issue 18, thesis
    6.2.1 "linear motion facilities"): the straight line between two
    gripper poses, and the sweep of an ordinary joint-interpolated
    MOVETO.  Pure predicates over the kinematics module; nothing here
    talks to a controller.  See doc/kinematics.md, "Paths".
*/
:- module(kinematics_path,
          [ cartesian_path/5,         % +Robot, +Joints0, +G1, +Options,
                                      % -Waypoints
            joint_sweep/5,            % +Robot, +Joints0, +Joints1,
                                      % +Options, -Samples
            joint_sweep_check/4,      % +Robot, +Joints0, +Joints1,
                                      % +Options
            ht_interpolate/4,         % +A, +B, +S, -T
            line_deviation/5,         % +G0, +G1, +G, -Mm, -Deg
            path_speed_percent/5,     % +Robot, +Joints0, +JointsList,
                                      % +MmPerSec, -Percent
            path_default_options/1    % -Options
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(kinematics).

:- meta_predicate
    cartesian_path(+, +, +, :, -),
    joint_sweep(+, +, +, :, -),
    joint_sweep_check(+, +, +, :).

/** <module> Straight-line and swept paths of the gripper

A straight line from the arm's joints Joints0 (its gripper pose G0 =
robot_fk_tool/3) to the gripper pose G1: the position is interpolated
linearly, the orientation by slerp, and each waypoint is solved by IK
nearest the previous waypoint's joints.  Between two waypoints the
controller interpolates the joints, so the gripper leaves the line
there; waypoints are added (halving the step) until, at a quarter, half
and three quarters of every step, the gripper computed by robot_fk/3 is
within tolerance(Mm) of the line and its orientation within
angle_tolerance(Deg) of the slerp (Taylor's bounded deviation, 1979).

Every waypoint is checked: within the joint limits and reachable (the
IK), in the configuration the path started in (no shoulder, elbow or
wrist flip), no joint moving more than max_joint_step(Deg) in one step
once the step is down to min_step(Mm) (a singularity on the way), and
the caller's check: call(Check, G, Verdict), Verdict `ok` or anything
else, the reason it refuses (the geometric checks of the world model:
table, parts, occupied goals).

Options (path_default_options/1 gives the defaults):

    tolerance(Mm)          0.5   largest deviation from the line
    angle_tolerance(Deg)   0.5   largest deviation from the slerp
    max_step(Mm)           25    waypoints at most this far apart, so
                                 the check sees the whole line
    max_angle_step(Deg)    10    the same for the turn
    min_step(Mm)           0.5   steps are not halved below this
    max_joint_step(Deg)    10    a joint moving more in a step that
                                 short is a singularity on the way
    sweep_step(Deg)        2     joint_sweep/5: samples at most this
                                 far apart in every joint
    check(Closure)         none  call(Closure, G, Verdict) per waypoint
    checked(Bool)          false joint_sweep/5: true when the caller has
                                 checked both ends against the joint
                                 limits (the planner: the target when
                                 it solved it, the start being the
                                 arm's pose), so they are not checked
                                 again
    sweep_test(Test)       none  joint_sweep_check/4: a pose that Test
                                 (kinematics:robot_fk_tool_sweep_test/6)
                                 shows clear is one the check gives
                                 `ok`, so only the other samples are
                                 given to the check

A refusal is the error

    error(tskmstr(path_refused(Kind, at(Waypoint, Fraction), Reason)), _)

Kind line or sweep, Waypoint the number of the waypoint (1 is the first
after the start; for a line, the one that could not be placed),
Fraction how far along (0..1), Reason one of
out_of_reach, joint_limit(J, Deg, Lo, Hi), singularity(Which, Mm)
(Which wrist, shoulder or elbow; Mm how near the gripper passes it),
config_flip(Config0, Config), joint_jump(J, Deg) and check(Verdict).
Its message reads "the line passes within 3 mm of the wrist singularity
at 62% of the way (waypoint 7)".
*/

:- multifile prolog:message//1.

%!  path_default_options(-Options) is det.
path_default_options(Options) :-
    findall(Opt, ( opt_default_(Name, Value),
                   Opt =.. [Name, Value] ),
            Options).

% The defaults, in the order of path_default_options/1.
opt_default_(tolerance, 0.5).
opt_default_(angle_tolerance, 0.5).
opt_default_(max_step, 25).
opt_default_(max_angle_step, 10).
opt_default_(min_step, 0.5).
opt_default_(max_joint_step, 10).
opt_default_(sweep_step, 2).
opt_default_(check, none).
opt_default_(checked, false).
opt_default_(sweep_test, none).

% The option Name of Options, else its default (looked up as
% option(Opt, path_default_options) would).
% (option/2's lookup on a list written out: the first Name(V), else the
% first Name=V; found with a V that is not Value, the default is tried)
opt_(Name, Options, Value) :-
    (   is_list(Options)
    ->  functor(Opt, Name, 1),
        (   (   memberchk(Opt, Options)
            ->  arg(1, Opt, V)
            ;   memberchk(Name=V, Options)
            ),
            V = Value
        ->  true
        ;   opt_default_(Name, Value)
        )
    ;   Opt =.. [Name, Value],
        (   option(Opt, Options)
        ->  true
        ;   opt_default_(Name, Value)
        )
    ).

%!  cartesian_path(+Robot, +Joints0, +G1, +Options, -Waypoints) is det.
%
%   Waypoints is the straight line from the gripper pose of Joints0 to
%   the gripper pose G1 (cell frame), a list of
%   waypoint(Fraction, Joints, G), Fraction in (0, 1] increasing, the
%   last at G1; Joints0 itself is not in it.
%
%   @error tskmstr(path_refused(line, At, Reason)) as described above
%   @error the errors of robot_fk/3 for bad Joints0, type_error(ht, G1)
cartesian_path(Robot, Joints0, G1, Module:Options0, Waypoints) :-
    must_be(list, Options0),
    qualify_check_(Module, Options0, Options),
    robot_check_joints(Robot, Joints0),
    ht_inverse(G1, _),                          % rigid, else an error
    robot_fk_tool(Robot, Joints0, G0),
    robot_tool_t6(Robot, G0, T60),
    robot_ik_nearest(Robot, T60, Joints0, Config0, _),
    line_new_(G0, G1, Line),
    line_steps_(Line, Options, N),
    limits_(Robot, Options, Lim),
    Ctx = ctx(Robot, Line, Lim, Config0, Options),
    steps_(1, N, Ctx, 0, Joints0, 0, Waypoints).

%   The first waypoints: max_step and max_angle_step apart.
line_steps_(line(_, _, _, _, Theta, Len), Options, N) :-
    Ang is 2 * Theta * 180 / pi,
    opt_(max_step, Options, MaxStep),
    opt_(max_angle_step, Options, MaxAng),
    N is max(1, ceiling(max(Len / MaxStep, Ang / MaxAng))).

%   The tolerances and the robot's E and TOOL, looked up once.
limits_(Robot, Options, lim(Tol, ATol, MaxJ, Min, E, Tool)) :-
    robot_property(Robot, base(E)),
    robot_property(Robot, tool(Tool)),
    opt_(tolerance, Options, Tol),
    opt_(angle_tolerance, Options, ATol),
    opt_(max_joint_step, Options, MaxJ),
    opt_(min_step, Options, Min).

%   steps_(+I, +N, +Ctx, +S0, +Q0, +K0, -Waypoints): the I-th to N-th
%   of the first steps, max_step and max_angle_step long, from S0 (its
%   joints Q0; K0 waypoints so far), each halved as it needs to be.
steps_(I, N, Ctx, S0, Q0, K0, Ws) :-
    (   I > N
    ->  Ws = []
    ;   S is I / N,
        K1 is K0 + 1,
        solve_(Ctx, S0, S, Q0, K1, Q),
        refine_(Ctx, S0, Q0, S, Q, K0, K, Ws, Rest),
        I1 is I + 1,
        steps_(I1, N, Ctx, S, Q, K, Rest)
    ).

%   solve_(+Ctx, +S0, +S, +Prev, +Index, -Joints): the waypoint at S by
%   IK nearest Prev (the joints at S0), in the path's configuration; a
%   flip is placed half way from S0.
solve_(Ctx, S0, S, Prev, I, Q) :-
    Ctx = ctx(_, _, _, Config0, _),
    pose_ik_(Ctx, S, Prev, Result),
    (   Result = ok(Config0, Q)
    ->  true
    ;   Result = ok(Config, _)
    ->  % a flip between S0 and S: where, and how near a singularity
        flip_locate_(Ctx, S0, Prev, S, 12, Sf, _),
        nearest_singular_(Ctx, S0, Prev, Sf, 16, Mm-Which-Sn),
        (   Mm =< 50
        ->  Reason = singularity(Which, Mm)
        ;   Reason = config_flip(Config0, Config)
        ),
        refuse_(line, I, Sn, Reason)
    ;   Result = error(E),
        ik_refusal_(E, line, I, S)
    ).

pose_ik_(ctx(Robot, Line, _, _, _), S, Prev, Result) :-
    line_pose_(Line, S, G),
    robot_tool_t6(Robot, G, T6),
    catch(( robot_ik_nearest(Robot, T6, Prev, Config, Q),
            Result = ok(Config, Q)
          ),
          E,
          Result = error(E)).

%   The singularity the line comes nearest to from S0 to S1 (K steps,
%   in the path's configuration): Mm-Which-Fraction.
nearest_singular_(Ctx, S0, Q0, S1, K, Best) :-
    Ctx = ctx(Robot, _, _, Config0, _),
    numlist(0, K, Ks),
    foldl(near_step_(Ctx, Robot, Config0, S0, S1, K), Ks,
          Q0-(1.0e9-none-S0), _-Best).

near_step_(Ctx, Robot, Config0, S0, S1, K, I, Q0-Best0, Q-Best) :-
    S is S0 + (S1 - S0) * I / K,
    (   pose_ik_(Ctx, S, Q0, ok(Config0, Q1))
    ->  Q = Q1,
        singular_distances_(Robot, Q, Ds),
        keysort(Ds, [Mm-Which|_]),
        Best0 = Mm0-_-_,
        (   Mm < Mm0
        ->  Best = Mm-Which-S
        ;   Best = Best0
        )
    ;   Q = Q0,
        Best = Best0
    ).

%   Bisect: the last pose before Shi still in the path's configuration.
flip_locate_(Ctx, Slo, Qlo, Shi, N, S, Q) :-
    (   N =:= 0
    ->  S = Slo,
        Q = Qlo
    ;   Sm is (Slo + Shi) / 2,
        Ctx = ctx(_, _, _, Config0, _),
        N1 is N - 1,
        pose_ik_(Ctx, Sm, Qlo, Result),
        (   Result = ok(Config0, Qm)
        ->  flip_locate_(Ctx, Sm, Qm, Shi, N1, S, Q)
        ;   flip_locate_(Ctx, Slo, Qlo, Sm, N1, S, Q)
        )
    ).

ik_refusal_(error(tskmstr(out_of_reach(_)), _), Kind, I, S) :-
    !,
    refuse_(Kind, I, S, out_of_reach).
ik_refusal_(error(tskmstr(out_of_joint_range(J, Q, Lo, Hi)), _),
            Kind, I, S) :-
    !,
    refuse_(Kind, I, S, joint_limit(J, Q, Lo, Hi)).
ik_refusal_(E, _, _, _) :-
    throw(E).

refuse_(Kind, I, S, Reason) :-
    throw(error(tskmstr(path_refused(Kind, at(I, S), Reason)), _)).

%   Halve the step from Sa to Sb until the deviation between its
%   waypoints is within the tolerances and no joint jumps; K0 waypoints
%   before it, K after.  Each waypoint is checked as it is made.
refine_(Ctx, Sa, Qa, Sb, Qb, K0, K, Fine, Tail) :-
    Ctx = ctx(Robot, Line, lim(_, _, _, Min, _, _), _, _),
    K1 is K0 + 1,
    (   step_ok_(Ctx, Sa, Qa, Sb, Qb)
    ->  robot_fk_tool(Robot, Qb, Gb),
        check_waypoint_(Ctx, K1, Sb, Qb, Gb),
        K = K1,
        Fine = [waypoint(Sb, Qb, Gb)|Tail]
    ;   span_(Line, Sa, Sb, Span),
        Span =< Min
    ->  Sm is (Sa + Sb) / 2,
        singular_reason_(Robot, Qa, Qb, Reason),
        refuse_(line, K1, Sm, Reason)
    ;   Sm is (Sa + Sb) / 2,
        solve_(Ctx, Sa, Sm, Qa, K1, Qm),
        refine_(Ctx, Sa, Qa, Sm, Qm, K0, Km, Fine, Mid),
        refine_(Ctx, Sm, Qm, Sb, Qb, Km, K, Mid, Tail)
    ).

%   The step from Qa to Qb: no joint beyond max_joint_step, and the
%   joint-interpolated gripper at 1/4, 1/2, 3/4 on the line, all three
%   measured in one foreign call (robot_line_step_devs/8: the numbers
%   line_dev_/5 gives for the poses robot_fk_tool/3 gives).
step_ok_(ctx(Robot, Line, Lim, _, _), Sa, Qa, Sb, Qb) :-
    Lim = lim(Tol, ATol, MaxJ, _, _, _),
    max_abs_diff_(Qa, Qb, 0, Jump),
    Jump =< MaxJ,
    robot_line_step_devs(Robot, Line, Sa, Qa, Sb, Qb, [0.5, 0.25, 0.75],
                         Devs),
    within_(Devs, Tol, ATol).

within_([], _, _).
within_([Mm-Deg|Ds], Tol, ATol) :-
    Mm =< Tol,
    Deg =< ATol,
    within_(Ds, Tol, ATol).

max_abs_diff_([], [], M, M).
max_abs_diff_([A|As], [B|Bs], M0, M) :-
    M1 is max(M0, abs(A - B)),
    max_abs_diff_(As, Bs, M1, M).

%   How far the gripper moves from Sa to Sb: mm, or the turn's degrees
%   over ten (a turn on the spot has no length).
span_(line(_, _, _, _, Theta, Len), Sa, Sb, Span) :-
    F is abs(Sb - Sa),
    Span is F * max(Len, 2 * Theta * 180 / pi * 10).

check_waypoint_(Ctx, I, S, Q, G) :-
    Ctx = ctx(Robot, _, _, _, Options),
    catch(robot_check_joints(Robot, Q),
          error(tskmstr(out_of_joint_range(J, V, Lo, Hi)), _),
          refuse_(line, I, S, joint_limit(J, V, Lo, Hi))),
    user_check_(Options, G, line, I, S).

%   The check closure is called in the caller's module.
qualify_check_(M, Options0, Options) :-
    (   select(check(C), Options0, Rest),
        C \== none
    ->  Options = [check(M:C)|Rest]
    ;   Options = Options0
    ).

user_check_(Options, G, Kind, I, S) :-
    opt_(check, Options, Check),
    check_(Check, G, Kind, I, S).

check_(Check, G, Kind, I, S) :-
    (   Check == none
    ->  true
    ;   call(Check, G, Verdict)
    ->  (   Verdict == ok
        ->  true
        ;   refuse_(Kind, I, S, check(Verdict))
        )
    ;   refuse_(Kind, I, S, check(failed))
    ).

%!  line_deviation(+G0, +G1, +G, -Mm, -Deg) is det.
%
%   How far the gripper pose G is from the straight line G0 -> G1: Mm
%   the distance of its origin from the segment, Deg the angle between
%   its orientation and the slerp at the nearest point of the segment.
%   The planner measures the same way (the controller keeps the line's
%   place, not its timing).
%   @error type_error(ht, X) if G0, G1 or G is not an HT
line_deviation(G0, G1, G, Mm, Deg) :-
    line_new_(G0, G1, Line),
    line_dev_(Line, 0.0, G, Mm, Deg).

%   line_dev_(+Line, +S, +G, -Mm, -Deg): S is the parameter to compare
%   the orientation at when the line has no length (a turn on the spot).
line_dev_(line(P0, P1, Qa, Qb, Theta, Len), S, G, Mm, Deg) :-
    ht_quat_(G, Q, P),
    (   Len < 1.0e-9
    ->  T = S
    ;   segment_param_(P0, P1, P, T)
    ),
    v_lerp_(P0, P1, T, Pl),
    v_dist_(P, Pl, Mm),
    slerp_(Qa, Qb, Theta, T, Ql),
    quat_dot_(Ql, Q, Dot),
    Deg is 2 * acos(min(1.0, abs(Dot))) * 180 / pi.

segment_param_(v(X0, Y0, Z0), v(X1, Y1, Z1), v(X, Y, Z), T) :-
    Dx is X1 - X0, Dy is Y1 - Y0, Dz is Z1 - Z0,
    L2 is Dx * Dx + Dy * Dy + Dz * Dz,
    (   L2 < 1.0e-12
    ->  T = 0.0
    ;   T is max(0.0, min(1.0, ((X - X0) * Dx + (Y - Y0) * Dy
                                + (Z - Z0) * Dz) / L2))
    ).

%!  joint_sweep(+Robot, +Joints0, +Joints1, +Options, -Samples) is det.
%
%   The path of an ordinary MOVETO from Joints0 to Joints1 as the
%   controller executes it (every joint linearly, all starting and
%   stopping together), sampled at most sweep_step(Deg) apart in every
%   joint: Samples is a list of sample(Fraction, Joints, G), the last
%   at Joints1.  Each sample is checked as a waypoint of a line is
%   (the limits, the caller's check), so a move whose arc dips below
%   the table is refused before anything is sent.
%
%   @error tskmstr(path_refused(sweep, At, Reason))
%   @error the errors of robot_fk/3 for a bad joint vector
joint_sweep(Robot, Joints0, Joints1, Module:Options0, Samples) :-
    must_be(list, Options0),
    qualify_check_(Module, Options0, Options),
    (   opt_(checked, Options, true)
    ->  true
    ;   robot_check_joints(Robot, Joints0),
        catch(robot_check_joints(Robot, Joints1),
              error(tskmstr(out_of_joint_range(J, V, Lo, Hi)), _),
              refuse_(sweep, 1, 1.0, joint_limit(J, V, Lo, Hi)))
    ),
    opt_(sweep_step, Options, Step),
    foldl(travel_, Joints0, Joints1, 0, Travel),
    N is max(1, ceiling(Travel / Step)),
    numlist(1, N, Is),
    opt_(check, Options, Check),
    robot_fk_tool_sweep(Robot, Joints0, Joints1, N, Gs),
    maplist(sweep_sample_(Joints0, Joints1, N, Check), Is, Gs, Samples).

%!  joint_sweep_check(+Robot, +Joints0, +Joints1, +Options) is det.
%
%   The checks of joint_sweep/5, without its samples: the same
%   refusals, at the same sample.  With the option sweep_test(Test),
%   the gripper poses of all samples and Test's bound test of each are
%   one foreign call (robot_fk_tool_sweep_test/6), and only the samples
%   Test could not show clear are given to the check closure, in order
%   (the caller guarantees that a pose Test shows clear is one the
%   check gives `ok`: safety.pl's safety_scene_sweep_test/2 for its
%   safety_scene_pose/3).  Without it, joint_sweep/5.
%
%   @error as joint_sweep/5; type_error(sweep_test, Test)
joint_sweep_check(Robot, Joints0, Joints1, Module:Options0) :-
    must_be(list, Options0),
    qualify_check_(Module, Options0, Options),
    opt_(check, Options, Check),
    opt_(sweep_test, Options, Test),
    (   Check \== none,
        Test \== none
    ->  (   opt_(checked, Options, true)
        ->  true
        ;   robot_check_joints(Robot, Joints0),
            catch(robot_check_joints(Robot, Joints1),
                  error(tskmstr(out_of_joint_range(J, V, Lo, Hi)), _),
                  refuse_(sweep, 1, 1.0, joint_limit(J, V, Lo, Hi)))
        ),
        opt_(sweep_step, Options, Step),
        foldl(travel_, Joints0, Joints1, 0, Travel),
        N is max(1, ceiling(Travel / Step)),
        robot_fk_tool_sweep_test(Robot, Joints0, Joints1, N, Test, Flagged),
        flagged_check_(Flagged, Check, N)
    ;   joint_sweep(Robot, Joints0, Joints1, Module:Options0, _)
    ).

flagged_check_([], _, _).
flagged_check_([I-G|Fs], Check, N) :-
    S is I / N,
    check_(Check, G, sweep, I, S),
    flagged_check_(Fs, Check, N).

travel_(A, B, M0, M) :-
    M is max(M0, abs(A - B)).

% Plain predicates, no lambdas: a sweep has tens of samples per motion,
% each planned before the first byte.  The poses G come from one
% foreign call (robot_fk_tool_sweep/5: the poses robot_fk_tool/3 gives
% at the same joints Q).
sweep_sample_(Q0, Q1, N, Check, I, G, sample(S, Q, G)) :-
    S is I / N,
    between_joints_(Q0, Q1, S, Q),
    check_(Check, G, sweep, I, S).

between_joints_([], [], _, []).
between_joints_([A|As], [B|Bs], S, [X|Xs]) :-
    X is A + S * (B - A),
    between_joints_(As, Bs, S, Xs).

%   Which singularity a step from Qa to Qb passes: the one the gripper
%   comes nearest to, in mm, when that is within 50 mm; otherwise the
%   joint that jumps.
%     wrist:    the gripper's distance from the axis of joint 4
%               (L |sin q5|, L from the wrist centre to the gripper)
%     shoulder: the wrist centre's distance from the axis of joint 1
%     elbow:    how much of the arm's stretch is left
singular_reason_(Robot, Qa, Qb, Reason) :-
    maplist([A, B, X]>>(X is (A + B) / 2), Qa, Qb, Q),
    singular_distances_(Robot, Q, Ds),
    keysort(Ds, [Mm-Which|_]),
    (   Mm =< 50
    ->  Reason = singularity(Which, Mm)
    ;   numlist(1, 6, Js),
        foldl([J, A, B, Jx0-Mx0, Jx-Mx]>>( D is abs(A - B),
                                           (   D > Mx0
                                           ->  Jx = J, Mx = D
                                           ;   Jx = Jx0, Mx = Mx0
                                           )),
              Js, Qa, Qb, 0-0, Jmax-Dmax),
        Reason = joint_jump(Jmax, Dmax)
    ).

singular_distances_(Robot, Q, [Wrist-wrist, Shoulder-shoulder,
                               Elbow-elbow]) :-
    robot_property(Robot, dh(Rows)),
    nth1(6, Rows, dh(_, _, D6, _, _)),
    nth1(5, Rows, dh(_, Off5, _, _, _)),
    robot_fk(Robot, Q, T6),
    T6 = ht(_, _, v(Ax, Ay, Az), v(Px, Py, Pz)),
    Wx is Px - D6 * Ax, Wy is Py - D6 * Ay, Wz is Pz - D6 * Az,
    robot_fk_tool(Robot, Q, G),
    robot_property(Robot, base(E)),
    ht_apply(E, v(Wx, Wy, Wz), Wc),
    G = ht(_, _, _, Pg),
    v_dist_(Wc, Pg, L),
    nth1(5, Q, Q5),
    Wrist is L * abs(sin((Q5 + Off5) * pi / 180)),
    Shoulder is sqrt(Wx * Wx + Wy * Wy),
    nth1(1, Rows, dh(_, _, D1, _, _)),
    nth1(2, Rows, dh(_, _, _, A2, _)),
    nth1(4, Rows, dh(_, _, D4, A3, _)),
    Reach is A2 + sqrt(D4 * D4 + A3 * A3),
    Dz is Wz - D1,
    Elbow is Reach - sqrt(Wx * Wx + Wy * Wy + Dz * Dz).

%!  path_speed_percent(+Robot, +Joints0, +JointsList, +MmPerSec,
%!                     -Percent) is det.
%
%   Percent (1..100, the controller's SPEED) that moves the gripper
%   along the path from Joints0 through JointsList (the joints of
%   waypoints or samples) at MmPerSec on average: the path's length
%   (the gripper's origin, waypoint to waypoint) over its time at full
%   speed (robot_motion_time/4, step by step) gives the full speed;
%   Percent is MmPerSec over that, rounded up, at most 100 (the arm
%   can go no faster) and at least 1.  `at N mm/s` maps to it.
%   @error domain_error(positive_speed, MmPerSec)
%   @error existence_error(joint_speed, Name) for a robot without speeds
path_speed_percent(Robot, Joints0, JointsList, V, Percent) :-
    must_be(number, V),
    (   V > 0
    ->  true
    ;   domain_error(positive_speed, V)
    ),
    must_be(list, JointsList),
    foldl(path_step_(Robot), JointsList, Joints0-0-0, _-Len-Time),
    (   Time =< 0
    ->  Percent = 100
    ;   Full is Len / Time,
        Percent is max(1, min(100, ceiling(100 * V / Full)))
    ).

path_step_(Robot, Q, Q0-L0-T0, Q-L-T) :-
    robot_motion_time(Robot, Q0-0, Q-0, DT),
    robot_fk_tool(Robot, Q0, ht(_, _, _, P0)),
    robot_fk_tool(Robot, Q, ht(_, _, _, P)),
    v_dist_(P0, P, D),
    L is L0 + D,
    T is T0 + DT.

                 /*******************************
                 *    POSES: LERP AND SLERP     *
                 *******************************/

%!  ht_interpolate(+A, +B, +S, -T) is det.
%
%   T is the pose S (0..1) of the way from A to B: the origin linearly,
%   the orientation by slerp (the shorter way round).
%   @error type_error(ht, X) if A or B is not an HT
ht_interpolate(A, B, S, T) :-
    must_be(number, S),
    line_new_(A, B, Line),
    line_pose_(Line, S, T).

%   line(P0, P1, Q0, Q1, Theta, Len): the line from A to B with its
%   orientations as unit quaternions, Q1 on Q0's side (the shorter way
%   round), Theta half the angle between them (radians), Len the
%   distance of the origins.
line_new_(A, B, line(Pa, Pb, Qa, Qb, Theta, Len)) :-
    ht_quat_(A, Qa, Pa),
    ht_quat_(B, Qb0, Pb),
    quat_dot_(Qa, Qb0, Dot0),
    (   Dot0 < 0
    ->  quat_scale_(Qb0, -1, Qb),
        Dot is -Dot0
    ;   Qb = Qb0,
        Dot = Dot0
    ),
    Theta is acos(min(1.0, Dot)),
    v_dist_(Pa, Pb, Len).

line_pose_(line(Pa, Pb, Qa, Qb, Theta, _), S, T) :-
    slerp_(Qa, Qb, Theta, S, Q),
    v_lerp_(Pa, Pb, S, P),
    quat_ht_(Q, P, T).

slerp_(Qa, Qb, Theta, S, Q) :-
    (   Theta < 1.0e-4
    ->  quat_lerp_(Qa, Qb, S, Q0),
        quat_normalise_(Q0, Q)
    ;   Sin is sin(Theta),
        Ka is sin((1 - S) * Theta) / Sin,
        Kb is sin(S * Theta) / Sin,
        Qa = q(W1, X1, Y1, Z1),
        Qb = q(W2, X2, Y2, Z2),
        W is Ka * W1 + Kb * W2, X is Ka * X1 + Kb * X2,
        Y is Ka * Y1 + Kb * Y2, Z is Ka * Z1 + Kb * Z2,
        Q = q(W, X, Y, Z)
    ).

ht_quat_(T, Q, P) :-
    (   compound(T),
        T = ht(v(Nx, Ny, Nz), v(Ox, Oy, Oz), v(Ax, Ay, Az), P)
    ->  mat_quat_(Nx, Ox, Ax, Ny, Oy, Ay, Nz, Oz, Az, Q)
    ;   type_error(ht, T)
    ).

%   Shepperd's method, the largest of the four first.
mat_quat_(M00, M01, M02, M10, M11, M12, M20, M21, M22, Q) :-
    Tr is M00 + M11 + M22,
    (   Tr > 0
    ->  S is sqrt(Tr + 1) * 2,
        Q0 = q(0.25 * S, (M21 - M12) / S, (M02 - M20) / S, (M10 - M01) / S)
    ;   M00 > M11, M00 > M22
    ->  S is sqrt(1 + M00 - M11 - M22) * 2,
        Q0 = q((M21 - M12) / S, 0.25 * S, (M01 + M10) / S, (M02 + M20) / S)
    ;   M11 > M22
    ->  S is sqrt(1 + M11 - M00 - M22) * 2,
        Q0 = q((M02 - M20) / S, (M01 + M10) / S, 0.25 * S, (M12 + M21) / S)
    ;   S is sqrt(1 + M22 - M00 - M11) * 2,
        Q0 = q((M10 - M01) / S, (M02 + M20) / S, (M12 + M21) / S, 0.25 * S)
    ),
    Q0 = q(A, B, C, D),
    W is A, X is B, Y is C, Z is D,
    quat_normalise_(q(W, X, Y, Z), Q).

quat_ht_(q(W, X, Y, Z), P,
         ht(v(Nx, Ny, Nz), v(Ox, Oy, Oz), v(Ax, Ay, Az), P)) :-
    Nx is 1 - 2 * (Y * Y + Z * Z),
    Ny is 2 * (X * Y + W * Z),
    Nz is 2 * (X * Z - W * Y),
    Ox is 2 * (X * Y - W * Z),
    Oy is 1 - 2 * (X * X + Z * Z),
    Oz is 2 * (Y * Z + W * X),
    Ax is 2 * (X * Z + W * Y),
    Ay is 2 * (Y * Z - W * X),
    Az is 1 - 2 * (X * X + Y * Y).

quat_dot_(q(A1, B1, C1, D1), q(A2, B2, C2, D2), D) :-
    D is A1 * A2 + B1 * B2 + C1 * C2 + D1 * D2.

quat_scale_(q(A, B, C, D), K, q(A1, B1, C1, D1)) :-
    A1 is K * A, B1 is K * B, C1 is K * C, D1 is K * D.

quat_lerp_(q(A1, B1, C1, D1), q(A2, B2, C2, D2), S, q(A, B, C, D)) :-
    A is A1 + S * (A2 - A1), B is B1 + S * (B2 - B1),
    C is C1 + S * (C2 - C1), D is D1 + S * (D2 - D1).

quat_normalise_(q(A, B, C, D), q(A1, B1, C1, D1)) :-
    N is sqrt(A * A + B * B + C * C + D * D),
    A1 is A / N, B1 is B / N, C1 is C / N, D1 is D / N.

%   Squares as products: X ** 2 is not always X * X to the last bit
%   (SWI-Prolog's float power), and the foreign step test
%   (robot_line_step_devs/8) computes X * X.
v_dist_(v(X1, Y1, Z1), v(X2, Y2, Z2), D) :-
    Dx is X1 - X2, Dy is Y1 - Y2, Dz is Z1 - Z2,
    D is sqrt(Dx * Dx + Dy * Dy + Dz * Dz).

v_lerp_(v(X1, Y1, Z1), v(X2, Y2, Z2), S, v(X, Y, Z)) :-
    X is X1 + S * (X2 - X1),
    Y is Y1 + S * (Y2 - Y1),
    Z is Z1 + S * (Z2 - Z1).

                 /*******************************
                 *           MESSAGES           *
                 *******************************/

prolog:message(error(tskmstr(path_refused(Kind, at(I, S), Reason)), _)) -->
    { Pc is round(S * 100),
      kind_words_(Kind, Words)
    },
    [ '~w '-[Words] ],
    path_reason_(Reason),
    [ ' at ~d% of the way'-[Pc] ],
    (   { I > 0 }
    ->  [ ' (waypoint ~d)'-[I] ]
    ;   []
    ).

kind_words_(line, 'The straight line').
kind_words_(sweep, 'The move').

path_reason_(singularity(Which, Mm)) -->
    { R is round(Mm) },
    [ 'passes within ~d mm of the ~w singularity'-[R, Which] ].
path_reason_(out_of_reach) -->
    [ 'leaves the workspace (beyond the arm\'s reach)' ].
path_reason_(joint_limit(J, Q, Lo, Hi)) -->
    [ 'leaves the workspace (joint ~w would be at ~1f, its limits are \c
       ~w to ~w)'-[J, Q, Lo, Hi] ].
path_reason_(config_flip(C0, C)) -->
    [ 'would change the arm\'s configuration from ~p to ~p'-[C0, C] ].
path_reason_(joint_jump(J, D)) -->
    [ 'makes joint ~w jump ~1f degrees'-[J, D] ].
path_reason_(check(Verdict)) -->
    [ 'is refused (~p)'-[Verdict] ].

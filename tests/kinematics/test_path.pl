/*  Straight-line and swept paths of the gripper (prolog/kinematics_path.pl,
    issue 18): the deviation from the line against robot_fk at and
    between every waypoint, the refusals (a wrist singularity, a middle
    out of the workspace, the caller's check), the sweep of a MOVETO.
*/
:- use_module(library(plunit)).
:- use_module(library(prolog_wrap)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/kinematics_path').
:- use_module('../../prolog/world/cell').

excalibur(R) :-
    robot_load(tskmstr(robots/excalibur), R).

shifted(ht(N, O, A, v(X, Y, Z)), Dx, Dy, Dz, ht(N, O, A, v(X1, Y1, Z1))) :-
    X1 is X + Dx,
    Y1 is Y + Dy,
    Z1 is Z + Dz.

start_joints([10, 20, -60, 0, -50, 0]).

%   A 300 mm line sideways from the gripper pose of start_joints/1.
line_300(R, J0, G0, G1) :-
    excalibur(R),
    start_joints(J0),
    robot_fk_tool(R, J0, G0),
    shifted(G0, 0, 300, 0, G1).

%   The largest deviation from the line, at every waypoint and at nine
%   points of each step as the controller interpolates the joints.
max_deviation(R, J0, G0, G1, Ws, Mm, Deg) :-
    maplist([waypoint(_, Q, _), Q]>>true, Ws, Qs),
    findall(D-A,
            ( append(_, [Qa, Qb|_], [J0|Qs]),
              between(0, 10, K),
              U is K / 10,
              maplist([X, Y, Z]>>(Z is X + U * (Y - X)), Qa, Qb, Q),
              robot_fk(R, Q, T6),
              robot_property(R, base(E)),
              robot_property(R, tool(Tool)),
              ht_compose_list([E, T6, Tool], G),
              line_deviation(G0, G1, G, D, A)
            ),
            DAs),
    pairs_keys_values(DAs, Ds, As),
    max_list(Ds, Mm),
    max_list(As, Deg).

message_text(E, Text) :-
    message_to_codes(E, Text).

message_to_codes(E, Text) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Text0), print_message_lines(current_output, '',
                                                      Lines)),
    split_string(Text0, "", "\n", [Text]).

random_joints_(Q) :-
    length(Q, 6),
    maplist([X]>>( random_between(0, 1, K),
                   (   K =:= 0
                   ->  random_between(-170, 170, X)
                   ;   X is random_float * 340 - 170
                   ) ), Q).

:- begin_tests(straight_line).

test(line_ends_at_the_goal, true(D < 1.0e-6)) :-
    line_300(R, J0, _, G1),
    cartesian_path(R, J0, G1, [], Ws),
    last(Ws, waypoint(S, Q, _)),
    assertion(S =:= 1),
    robot_fk_tool(R, Q, G),
    ht_distance(G, G1, D).

test(deviation_within_the_default_tolerance, [Mm, Deg] == [true, true]) :-
    line_300(R, J0, G0, G1),
    cartesian_path(R, J0, G1, [], Ws),
    max_deviation(R, J0, G0, G1, Ws, Mm0, Deg0),
    ( Mm0 =< 0.5 -> Mm = true ; Mm = Mm0 ),
    ( Deg0 =< 0.5 -> Deg = true ; Deg = Deg0 ).

test(tighter_tolerance_more_waypoints, [Ok, More] == [true, true]) :-
    line_300(R, J0, G0, G1),
    cartesian_path(R, J0, G1, [], Ws1),
    cartesian_path(R, J0, G1, [tolerance(0.05), max_step(1000)], Ws2),
    max_deviation(R, J0, G0, G1, Ws2, Mm, _),
    ( Mm =< 0.05 -> Ok = true ; Ok = Mm ),
    length(Ws1, N1),
    length(Ws2, N2),
    ( N2 > N1 -> More = true ; More = N1-N2 ).

test(orientation_by_slerp, [Mm, Deg] == [true, true]) :-
    excalibur(R),
    start_joints(J0),
    robot_fk_tool(R, J0, G0),
    ht_rot(z, 40, Rz),
    ht_compose(G0, Rz, G1a),
    shifted(G1a, 50, 100, -80, G1),
    cartesian_path(R, J0, G1, [], Ws),
    max_deviation(R, J0, G0, G1, Ws, Mm0, Deg0),
    ( Mm0 =< 0.5 -> Mm = true ; Mm = Mm0 ),
    ( Deg0 =< 0.5 -> Deg = true ; Deg = Deg0 ).

test(waypoints_every_max_step, true(N >= 12)) :-
    line_300(R, J0, _, G1),
    cartesian_path(R, J0, G1, [], Ws),
    length(Ws, N).

test(slerp_half_way, true(D < 1.0e-9)) :-
    ht_rot(z, 0, A),
    ht_rot(z, 90, B),
    ht_interpolate(A, B, 0.5, T),
    ht_rot(z, 45, Expected),
    ht_distance(T, Expected, D).

%   The gripper at the wrist singularity (joint 5 at 0), the line 120 mm
%   long through it, the orientation kept.
test(line_through_the_wrist_singularity,
     [ error(tskmstr(path_refused(line, at(_, S), singularity(wrist, Mm))),
             _) ]) :-
    excalibur(R),
    robot_fk_tool(R, [0, 10, -80, 0, 0, 0], Gs),
    shifted(Gs, 0, 60, 2, Ga),
    shifted(Gs, 0, -60, 2, Gb),
    robot_tool_t6(R, Ga, Ta),
    robot_ik_nearest(R, Ta, [0, 10, -80, 0, 0, 0], J0),
    catch(cartesian_path(R, J0, Gb, [], _), E,
          ( E = error(tskmstr(path_refused(_, at(_, S), singularity(_, Mm))),
                      _),
            assertion(abs(S - 0.5) < 0.1),
            assertion(Mm < 5),
            throw(E) )).

test(singularity_refusal_reads_as_words, Text == "The straight line \c
     passes within 1 mm of the wrist singularity at 50% of the way \c
     (waypoint 3)") :-
    excalibur(R),
    robot_fk_tool(R, [0, 10, -80, 0, 0, 0], Gs),
    shifted(Gs, 0, 60, 2, Ga),
    shifted(Gs, 0, -60, 2, Gb),
    robot_tool_t6(R, Ga, Ta),
    robot_ik_nearest(R, Ta, [0, 10, -80, 0, 0, 0], J0),
    catch(cartesian_path(R, J0, Gb, [], _), E, true),
    message_text(E, Text).

%   The gripper pointing down, its wrist centre at the shoulder's height
%   60 mm to the side of it; the line from 150 mm in front to 150 mm
%   behind: both ends are reachable, but half way the elbow would have
%   to fold beyond joint 3's limit: the middle is outside the workspace.
past_the_shoulder(R, J0, G1) :-
    excalibur(R),
    G0 = ht(v(1, 0, 0), v(0, -1, 0), v(0, 0, -1), v(150, 60, 200)),
    G1 = ht(v(1, 0, 0), v(0, -1, 0), v(0, 0, -1), v(-150, 60, 200)),
    robot_tool_t6(R, G0, T60),
    robot_ik_nearest(R, T60, [0, 0, -90, 0, -90, 0], J0),
    robot_tool_t6(R, G1, T61),
    robot_ik(R, T61, [_|_]).

test(middle_out_of_the_workspace,
     [ error(tskmstr(path_refused(line, at(_, S), joint_limit(3, _, _, _))),
             _) ]) :-
    past_the_shoulder(R, J0, G1),
    catch(cartesian_path(R, J0, G1, [], _), E,
          ( E = error(tskmstr(path_refused(_, at(_, S), _)), _),
            assertion(S > 0.05),
            assertion(S < 0.95),
            throw(E) )).

test(out_of_workspace_reads_as_words,
     Head == "The straight line leaves the workspace (joint 3") :-
    past_the_shoulder(R, J0, G1),
    catch(cartesian_path(R, J0, G1, [], _), E, true),
    message_text(E, Text),
    sub_string(Text, 0, 47, _, Head).

test(callers_check_refuses_a_waypoint,
     [ error(tskmstr(path_refused(line, at(I, _), check(too_high(_)))),
             _) ]) :-
    line_300(R, J0, G0, _),
    shifted(G0, 0, 0, -300, G1),
    G0 = ht(_, _, _, v(_, _, Z0)),
    Limit is Z0 - 150,
    Check = [ht(_, _, _, v(_, _, Z)), V]>>( Z > Limit
                                          -> V = too_high(Z)
                                          ;  V = ok ),
    catch(cartesian_path(R, J0, G1, [check(Check)], _), E,
          ( E = error(tskmstr(path_refused(_, at(I, _), _)), _),
            assertion(I >= 1),
            throw(E) )).

test(start_joints_are_checked,
     [ error(tskmstr(out_of_joint_range(2, 120, _, _)), _) ]) :-
    line_300(R, _, _, G1),
    cartesian_path(R, [0, 120, 0, 0, 0, 0], G1, [], _).

test(goal_must_be_a_transform, [ error(type_error(ht, nowhere), _) ]) :-
    excalibur(R),
    start_joints(J0),
    cartesian_path(R, J0, nowhere, [], _).

%   At the percent given for 50 mm/s the 300 mm line takes 6 s (a
%   little less: the percent is rounded up).
test(speed_for_mm_per_second, true(abs(T - 6) < 0.3)) :-
    line_300(R, J0, _, G1),
    cartesian_path(R, J0, G1, [], Ws),
    maplist([waypoint(_, Q, _), Q]>>true, Ws, Qs),
    path_speed_percent(R, J0, Qs, 50, P),
    foldl([Q, Qa-T0, Q-T1]>>( robot_motion_time(R, Qa-0, Q-0, [speed(P)],
                                                DT),
                              T1 is T0 + DT ), Qs, J0-0, _-T).

test(speed_beyond_the_arm_is_full_speed, P == 100) :-
    line_300(R, J0, _, G1),
    cartesian_path(R, J0, G1, [], Ws),
    maplist([waypoint(_, Q, _), Q]>>true, Ws, Qs),
    path_speed_percent(R, J0, Qs, 100000, P).

test(speed_must_be_positive, error(domain_error(positive_speed, 0), _)) :-
    line_300(R, J0, _, _),
    path_speed_percent(R, J0, [J0], 0, _).

%   The step test's deviations come from one foreign call
%   (robot_line_step_devs/8): over many random lines (some turns on the
%   spot, some with no turn) and steps, every Mm and Deg is == the one
%   kinematics_path's own line_dev_/5 gives for the gripper pose
%   robot_fk_tool/3 gives at the interpolated joints, so every step is
%   refined as before.
random_line_(R, Line, Q0) :-
    random_joints_(Q0),
    robot_fk_tool(R, Q0, G0),
    random_between(0, 2, K),
    (   K =:= 0
    ->  G0 = ht(N, O, A, v(X, Y, Z)),           % a straight move
        X1 is X + random_float * 100, Y1 is Y - random_float * 50,
        G1 = ht(N, O, A, v(X1, Y1, Z))
    ;   random_joints_(Q1),
        robot_fk_tool(R, Q1, G1a),
        (   K =:= 1
        ->  G1 = G1a                            % both
        ;   G0 = ht(_, _, _, P0),               % a turn on the spot
            G1a = ht(N1, O1, A1, _),
            G1 = ht(N1, O1, A1, P0)
        )
    ),
    kinematics_path:line_new_(G0, G1, Line).

prolog_step_devs_(R, Line, Sa, Qa, Sb, Qb, Us, Devs) :-
    maplist([U, Mm-Deg]>>( maplist([A, B, X]>>(X is A + U * (B - A)),
                                   Qa, Qb, Q),
                           robot_fk_tool(R, Q, G),
                           S is Sa + U * (Sb - Sa),
                           kinematics_path:line_dev_(Line, S, G, Mm, Deg) ),
            Us, Devs).

test(step_deviations_are_line_dev, [Bad, N] == [[], 600]) :-
    excalibur(R),
    set_random(seed(1818)),
    findall(Devs1-Devs2,
            ( between(1, 600, _),
              random_line_(R, Line, Qa),
              maplist([A, B]>>(B is A + random_float * 20 - 10), Qa, Qb),
              random_between(0, 3, I),
              Sa is I / 4,
              Sb is Sa + random_float * 0.25,
              Us = [0.5, 0.25, 0.75],
              robot_line_step_devs(R, Line, Sa, Qa, Sb, Qb, Us, Devs1),
              prolog_step_devs_(R, Line, Sa, Qa, Sb, Qb, Us, Devs2) ),
            Pairs),
    length(Pairs, N),
    exclude([D1-D2]>>(D1 == D2), Pairs, Bad).

test(step_deviations_integer_fractions, Devs1 == Devs2) :-
    excalibur(R),
    start_joints(Qa),
    robot_fk_tool(R, Qa, G0),
    shifted(G0, 0, 300, 0, G1),
    kinematics_path:line_new_(G0, G1, Line),
    Qb = [12, 22, -58, 1, -50, 0],
    robot_line_step_devs(R, Line, 0, Qa, 1, Qb, [0.5, 1, 0], Devs1),
    prolog_step_devs_(R, Line, 0, Qa, 1, Qb, [0.5, 1, 0], Devs2).

test(step_deviations_bad_line, [ error(type_error(path_line, foo), _) ]) :-
    excalibur(R),
    start_joints(Q),
    robot_line_step_devs(R, foo, 0, Q, 1, Q, [0.5], _).

test(step_deviations_bad_fraction, [ error(type_error(number, a), _) ]) :-
    excalibur(R),
    start_joints(Q),
    robot_fk_tool(R, Q, G0),
    shifted(G0, 0, 300, 0, G1),
    kinematics_path:line_new_(G0, G1, Line),
    robot_line_step_devs(R, Line, 0, Q, 1, Q, [a], _).

:- end_tests(straight_line).

:- begin_tests(joint_sweep).

%   The demo cell's table top.
table_z(Z) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_table(Cell, Z, _).

above_table(Z0, ht(_, _, _, v(_, _, Z)), V) :-
    (   Z >= Z0
    ->  V = ok
    ;   V = below_table(Z)
    ).

%   From the elbow folded back to the arm reaching out behind, joints 2,
%   3 and 5 together: both ends 150 mm and more above the table, the arc
%   between them 50 mm below it.
dipping_move([0, -64, -160, 0, 98, 0], [0, -97, -3, 0, -13, 0]).

test(sweep_samples_end_at_the_target, [Q, S] =@= [J1, 1]) :-
    excalibur(R),
    J0 = [0, 0, -90, 0, -90, 0],
    J1 = [30, 10, -80, 0, -60, 20],
    joint_sweep(R, J0, J1, [], Samples),
    last(Samples, sample(S0, Q, _)),
    S is integer(S0).

test(arc_below_the_table_refused,
     [ error(tskmstr(path_refused(sweep, _, check(below_table(_)))), _) ]) :-
    excalibur(R),
    table_z(Z0),
    dipping_move(J0, J1),
    robot_fk_tool(R, J0, G0),
    robot_fk_tool(R, J1, G1),
    G0 = ht(_, _, _, v(_, _, Za)),
    G1 = ht(_, _, _, v(_, _, Zb)),
    assertion(Za > Z0),
    assertion(Zb > Z0),
    joint_sweep(R, J0, J1, [check(above_table(Z0))], _).

test(arc_above_the_table_passes, true) :-
    excalibur(R),
    table_z(Z0),
    joint_sweep(R, [0, 0, -90, 0, -90, 0], [60, 10, -80, 0, -60, 0],
                [check(above_table(Z0))], _).

test(sweep_target_out_of_limits,
     [ error(tskmstr(path_refused(sweep, _, joint_limit(5, 130, _, _))),
             _) ]) :-
    excalibur(R),
    joint_sweep(R, [0, 0, -90, 0, -90, 0], [0, 0, -90, 0, 130, 0], [], _).

%   checked(true): the caller (the planner) checked both ends against
%   the limits already; the sweep does not check them again (its
%   samples, and the caller's check of each, are the same), so one
%   motion checks its limits once.
test(checked_ends_not_checked_again, [N, Samples] == [0, Samples0]) :-
    excalibur(R),
    J0 = [0, 0, -90, 0, -90, 0],
    J1 = [30, 10, -80, 0, -60, 20],
    joint_sweep(R, J0, J1, [], Samples0),
    flag(path_test_limits, _, 0),
    setup_call_cleanup(
        wrap_predicate(kinematics:robot_check_joints(_, _), path_test, W,
                       ( flag(path_test_limits, C, C + 1), W )),
        joint_sweep(R, J0, J1, [checked(true)], Samples),
        unwrap_predicate(kinematics:robot_check_joints(_, _), path_test)),
    flag(path_test_limits, N, N).

%   The sweep's poses come from one foreign call
%   (robot_fk_tool_sweep/5): over many random sweeps, integer and float
%   joints, every sample's pose is == the one robot_fk_tool/3 gives at
%   the sample's joints, so every check sees the pose it saw before.
test(sweep_poses_are_robot_fk_tool, Bad == []) :-
    excalibur(R),
    set_random(seed(1212)),
    numlist(1, 300, Ks),
    findall(K-I,
            ( member(K, Ks),
              random_joints_(J0),
              random_joints_(J1),
              random_between(1, 40, N),
              robot_fk_tool_sweep(R, J0, J1, N, Gs),
              length(Gs, Len),
              (   Len =\= N
              ->  I = length(Len)
              ;   nth1(I, Gs, G),
                  S is I / N,
                  maplist([A, B, X]>>(X is A + S * (B - A)), J0, J1, Q),
                  robot_fk_tool(R, Q, G1),
                  G \== G1
              ) ),
            Bad).

test(sweep_samples_carry_their_poses, Bad == []) :-
    excalibur(R),
    J0 = [0, 0, -90, 0, -90, 0],
    J1 = [30, 10, -80, 0, -60, 20],
    joint_sweep(R, J0, J1, [], Samples),
    length(Samples, 15),
    findall(S, ( member(sample(S, Q, G), Samples),
                 robot_fk_tool(R, Q, G1),
                 G \== G1 ),
            Bad).

test(sweep_poses_bad_count, [ error(domain_error(positive_integer, 0), _) ]) :-
    excalibur(R),
    robot_fk_tool_sweep(R, [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], 0, _).

test(sweep_poses_count_not_integer, [ error(type_error(integer, a), _) ]) :-
    excalibur(R),
    robot_fk_tool_sweep(R, [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], a, _).

test(sweep_poses_short_joints,
     [ error(domain_error(joint_vector_of_length_6, [0, 0]), _) ]) :-
    excalibur(R),
    robot_fk_tool_sweep(R, [0, 0], [1, 1, 1, 1, 1, 1], 3, _).

test(sweep_poses_nan_joint,
     [ error(domain_error(finite_number, _), _) ]) :-
    excalibur(R),
    X is nan,
    robot_fk_tool_sweep(R, [0, 0, 0, 0, 0, 0], [1, 1, X, 1, 1, 1], 3, _).

:- end_tests(joint_sweep).

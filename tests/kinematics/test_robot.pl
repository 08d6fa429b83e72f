/*  Robot descriptions, forward kinematics, joint limits and controller
    units of prolog/kinematics.pl.
*/
:- use_module('../../prolog/kinematics').
:- use_module(library(plunit)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(random)).
:- use_module(library(readutil)).

puma_(R) :-
    robot_load('prolog/robots/puma560.pl', R).

excalibur_(R) :-
    robot_load('prolog/robots/excalibur.pl', R).

% The HT with rotation columns N, O, A and position P is within 1e-9 of T.
ht_near_(T, N, O, A, P) :-
    ht_distance(T, ht(N, O, A, P), D),
    D < 1e-9.

% Write Lines (terms) to a temporary robot file.
robot_file_(Terms, File) :-
    tmp_file_stream(text, File, Out),
    forall(member(T, Terms), portray_clause(Out, T)),
    close(Out).

% The facts of the Excalibur description, for variations of it.
excalibur_facts_(Facts) :-
    read_file_to_terms('prolog/robots/excalibur.pl', Facts, []).

% Load the Excalibur description with Old facts replaced by New ones.
load_variant_(Old, New, R) :-
    excalibur_facts_(Facts0),
    subtract(Facts0, Old, Facts1),
    append(Facts1, New, Facts),
    robot_file_(Facts, File),
    call_cleanup(robot_load(File, R), delete_file(File)).

bad_file_problem_(Old, New, Problem) :-
    catch(load_variant_(Old, New, _),
          error(tskmstr(robot_file(_, Problem)), _),
          true),
    nonvar(Problem).

:- begin_tests(kinematics_robot).

test(load_properties) :-
    excalibur_(R),
    robot_property(R, name(excalibur)),
    robot_property(R, length_unit(mm)),
    robot_property(R, joint_count(6)),
    robot_property(R, home([0, 0, -90, 0, -90, 0])),
    robot_property(R, limits([-170-170, -100-100, -160-160, -180-180,
                              -120-120, -270-270])),
    robot_property(R, closed_form(true)),
    robot_property(R, gripper(width(0, 80), units(0, 100))),
    robot_property(R, base(E)),
    ht_identity(I),
    ht_distance(E, I, 0.0).

test(load_by_alias) :-
    robot_load(tskmstr(robots/puma560), R),
    robot_property(R, name(puma560)),
    robot_property(R, length_unit(m)).

test(property_enumerates, Names == [name, length_unit, joint_count, dh,
                                     limits, units, home, base, tool,
                                     gripper_box, joint_speed, gripper_speed,
                                     closed_form, file]) :-
    puma_(R),
    findall(N, (robot_property(R, P), functor(P, N, _)), Names).

% Golden FK of the PUMA 560 at the Robotics Toolbox's named poses.  With
% d1 = 0.67183 added to the toolbox's base-less figures: qz "L" pose,
% qr straight up, qs stretched along x, qn nominal table-top pose.

test(puma_fk_qz) :-
    puma_(R),
    robot_fk(R, [0, 0, 0, 0, 0, 0], T),
    ht_near_(T, v(1, 0, 0), v(0, 1, 0), v(0, 0, 1),
             v(0.4521, -0.15005, 1.10363)).

test(puma_fk_qr) :-
    puma_(R),
    robot_fk(R, [0, 90, -90, 0, 0, 0], T),
    ht_near_(T, v(1, 0, 0), v(0, 1, 0), v(0, 0, 1),
             v(0.0203, -0.15005, 1.53543)).

test(puma_fk_qs) :-
    puma_(R),
    robot_fk(R, [0, 0, -90, 0, 0, 0], T),
    ht_near_(T, v(0, 0, -1), v(0, 1, 0), v(1, 0, 0),
             v(0.8636, -0.15005, 0.65153)).

test(puma_fk_qn) :-
    % toolbox: 0.5963, -0.1500, -0.01435 (before the pedestal)
    puma_(R),
    robot_fk(R, [0, 45, 180, 0, 45, 0], T),
    T = ht(N, O, A, v(X, Y, Z)),
    ht_near_(ht(N, O, A, v(0, 0, 0)), v(0, 0, -1), v(0, 1, 0), v(1, 0, 0),
             v(0, 0, 0)),
    % as printed by the toolbox (4 digits) ...
    abs(X - 0.5963) < 5e-5,
    abs(Y + 0.1500) < 5e-4,
    abs(Z - (0.67183 - 0.01435)) < 5e-6,
    % ... and exactly: x = (a2 - a3 + d4) / sqrt 2, z = d1 - a3 / sqrt 2
    abs(X - (0.4318 - 0.0203 + 0.4318) / sqrt(2)) < 1e-12,
    abs(Z - (0.67183 - 0.0203 / sqrt(2))) < 1e-12.

test(fk_is_product_of_a_matrices) :-
    % A.4: Tn = A1 A2 ... A6, each Rot(z,theta) Trans(0,0,d) Trans(a,0,0)
    % Rot(x,alpha), here built from the HT predicates.
    excalibur_(R),
    robot_property(R, dh(Rows)),
    Q = [12, -34, 56, -78, 90, 123],
    maplist([dh(_, Off, D, A, Al), Qi, Ai]>>
            ( Th is Qi + Off,
              ht_rot(z, Th, Rz), ht_trans(A, 0, D, Tr), ht_rot(x, Al, Rx),
              ht_compose_list([Rz, Tr, Rx], Ai) ),
            Rows, Q, As),
    ht_compose_list(As, T1),
    robot_fk(R, Q, T2),
    ht_distance(T1, T2, Dist),
    Dist < 1e-9.

test(excalibur_home_points_down) :-
    excalibur_(R),
    robot_property(R, home(H)),
    robot_fk(R, H, T6),
    ht_near_(T6, v(-1, 0, 0), v(0, 1, 0), v(0, 0, -1), v(450, 0, 750)),
    robot_fk_tool(R, H, G),
    ht_xyzrpy(G, xyzrpy(X, Y, Z, _, _, _)),
    abs(X - 450) < 1e-9, abs(Y) < 1e-9, abs(Z - 650) < 1e-9.

test(excalibur_reach_is_one_metre) :-
    % Arm stretched forward and level (q2 = -90: positive q2 tilts the
    % upper arm back): flange 1000 mm from the shoulder axis.
    excalibur_(R),
    robot_fk(R, [0, -90, 0, 0, 0, 0], ht(_, _, _, v(X, _, Z))),
    abs(X - 1000) < 1e-9,
    abs(Z - 400) < 1e-9.

test(tool_t6_inverts_fk_tool) :-
    excalibur_(R),
    Q = [10, 20, -30, 40, 50, 60],
    robot_fk_tool(R, Q, G),
    robot_tool_t6(R, G, T6),
    robot_fk(R, Q, T6b),
    ht_distance(T6, T6b, D),
    D < 1e-9.

test(check_joints_in_limits) :-
    excalibur_(R),
    robot_check_joints(R, [0, 0, -90, 0, -90, 0]),
    robot_check_joints(R, [170, -100, 160, -180, 120, 270]).

%   robot_check_joints/2 takes a one-pass way for six numbers in their
%   limits; over many vectors (in and out of the limits, at the limits,
%   NaN, infinities, too short, too long, not numbers, partial) it
%   succeeds or raises exactly as the full check (check_joints_/2).
check_outcome_(G, O) :-
    catch(( call(G) -> O = true ; O = false ), error(E, _), O = error(E)).

check_vector_(J) :-
    random_between(0, 9, K),
    length(J0, 6),
    maplist([X]>>( random_between(0, 2, T),
                   (   T =:= 0
                   ->  random_between(-200, 280, X)
                   ;   T =:= 1
                   ->  X is random_float * 480 - 200
                   ;   random_member(X, [-170, 170, -100, 100, -160, 160,
                                         -180, 180, 120, -120, 270, -270])
                   ) ), J0),
    (   K =:= 0
    ->  random_between(1, 6, I),
        nth1(I, J0, _, R0),
        random_member(V, [nan, inf, -inf, a, 1r3, big]),
        odd_value_(V, X1),
        nth1(I, J, X1, R0)
    ;   K =:= 1
    ->  random_member(J, [[1, 2, 3], [0, 0, 0, 0, 0, 0, 0], [], _,
                          [0, 0, 0, 0, 0|_], foo])
    ;   J = J0
    ).

odd_value_(a, a).
odd_value_(big, X) :-
    X is 10 ** 400.
odd_value_(V, X) :-
    \+ memberchk(V, [a, big]),
    X is V.

test(check_joints_fast_way_same_verdict, Bad == []) :-
    excalibur_(R),
    set_random(seed(4242)),
    findall(J-O1-O2,
            ( between(1, 3000, _),
              check_vector_(J),
              check_outcome_(robot_check_joints(R, J), O1),
              check_outcome_(kinematics:check_joints_(R, J), O2),
              O1 \=@= O2 ),
            Bad).

test(check_joints_names_the_joint,
     error(tskmstr(out_of_joint_range(3, 170, -160, 160)), _)) :-
    excalibur_(R),
    robot_check_joints(R, [0, 0, 170, 0, 0, 0]).

test(check_joints_first_offender,
     error(tskmstr(out_of_joint_range(2, -101, -100, 100)), _)) :-
    excalibur_(R),
    robot_check_joints(R, [0, -101, 170, 0, 0, 0]).

test(out_of_joint_range_message, Msg ==
     "Out of joint range: joint 3 would be at 170.00, \
its limits are -160 to 160") :-
    excalibur_(R),
    catch(robot_check_joints(R, [0, 0, 170, 0, 0, 0]), E, true),
    message_to_codes(E, Msg).

message_to_codes(E, Msg) :-
    message_to_codes_(E, Codes),
    string_codes(S, Codes),
    split_string(S, "", "\n", [Msg]).

message_to_codes_(E, Codes) :-
    phrase(prolog:message(E), Lines),
    with_output_to(codes(Codes),
                   print_message_lines(current_output, '', Lines)),
    !.

% ---- controller units

test(units_hundredths, U == [9000, -4550, 0, 1, -1, 27000]) :-
    excalibur_(R),
    robot_joints_units(R, [90, -45.5, 0.004, 0.006, -0.006, 270], U).

test(units_back, Q == [90.0, -45.5, 0.0, 0.01, -0.01, 270.0]) :-
    excalibur_(R),
    robot_units_joints(R, [9000, -4550, 0, 1, -1, 27000], Q).

test(units_round_trip_within_half_a_unit) :-
    % 0.005 degree per joint; the wrist centre moves less than 0.2 mm.
    excalibur_(R),
    set_random(seed(21)),
    robot_property(R, limits(L)),
    forall(between(1, 1000, _),
           ( maplist([Lo-Hi, X]>>(random(V), X is Lo + (Hi - Lo) * V), L, Q),
             robot_joints_units(R, Q, U),
             maplist(integer, U),
             robot_units_joints(R, U, Q2),
             maplist([A, B]>>(abs(A - B) =< 0.005 + 1e-9), Q, Q2),
             wrist_centre_(R, Q, P1),
             wrist_centre_(R, Q2, P2),
             dist_(P1, P2, D),
             D < 0.2 )).

wrist_centre_(R, Q, v(X, Y, Z)) :-
    robot_fk(R, Q, ht(_, _, v(Ax, Ay, Az), v(Px, Py, Pz))),
    X is Px - 100 * Ax, Y is Py - 100 * Ay, Z is Pz - 100 * Az.

dist_(v(X1, Y1, Z1), v(X2, Y2, Z2), D) :-
    D is sqrt((X1 - X2)**2 + (Y1 - Y2)**2 + (Z1 - Z2)**2).

test(units_sign_and_scale, [U, Q] == [[100, 200, -30, 400, 500, 600],
                                      [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]]) :-
    load_variant_([units(3, 100, 1)], [units(3, 10, -1)], R),
    robot_joints_units(R, [1, 2, 3, 4, 5, 6], U),
    robot_units_joints(R, U, Q).

test(units_need_integers, error(type_error(integer, 1.5))) :-
    excalibur_(R),
    robot_units_joints(R, [1, 2, 1.5, 4, 5, 6], _).

% The gripper's volume for the safety checks (doc/kinematics.md).
test(gripper_box) :-
    excalibur_(R),
    robot_property(R, gripper_box(box(-50, -15, -100, 50, 15, 0),
                                  fingers(40))).

test(gripper_box_is_optional, fail) :-
    load_variant_([gripper_box(box(-50, -15, -100, 50, 15, 0),
                               fingers(40))], [], R),
    robot_property(R, gripper_box(_, _)).

test(gripper_box_empty, P == bad(gripper_box(box(0, 0, 0, 0, 1, 1),
                                             fingers(0)))) :-
    bad_file_problem_([gripper_box(box(-50, -15, -100, 50, 15, 0),
                                   fingers(40))],
                      [gripper_box(box(0, 0, 0, 0, 1, 1), fingers(0))], P).

test(gripper_box_fingers_longer_than_the_box,
     P == bad(gripper_box(box(-50, -15, -100, 50, 15, 0), fingers(101)))) :-
    bad_file_problem_([gripper_box(box(-50, -15, -100, 50, 15, 0),
                                   fingers(40))],
                      [gripper_box(box(-50, -15, -100, 50, 15, 0),
                                   fingers(101))], P).

test(gripper_units, [U0, U1, U2] == [0, 50, 100]) :-
    excalibur_(R),
    robot_gripper_units(R, 0, U0),
    robot_gripper_units(R, 40, U1),
    robot_gripper_units(R, 80, U2).

test(gripper_width, W =:= 16) :-
    excalibur_(R),
    robot_units_gripper(R, 20, W).

test(gripper_out_of_range, error(domain_error(gripper_width(0, 80), 81))) :-
    excalibur_(R),
    robot_gripper_units(R, 81, _).

test(no_gripper, error(existence_error(gripper, puma560))) :-
    puma_(R),
    robot_gripper_units(R, 10, _).

% ---- bad input

test(fk_short_list,
     error(domain_error(joint_vector_of_length_6, [1, 2, 3, 4, 5]))) :-
    puma_(R),
    robot_fk(R, [1, 2, 3, 4, 5], _).

test(fk_long_list,
     error(domain_error(joint_vector_of_length_6, [1, 2, 3, 4, 5, 6, 7]))) :-
    puma_(R),
    robot_fk(R, [1, 2, 3, 4, 5, 6, 7], _).

test(fk_non_number, error(type_error(number, a))) :-
    puma_(R),
    robot_fk(R, [1, 2, a, 4, 5, 6], _).

test(fk_not_a_list, error(type_error(list(number), joints))) :-
    puma_(R),
    robot_fk(R, joints, _).

test(fk_partial_list, error(instantiation_error)) :-
    puma_(R),
    robot_fk(R, [1, 2|_], _).

test(unknown_property, error(domain_error(robot_property, colour(_)))) :-
    puma_(R),
    robot_property(R, colour(_)).

test(every_property_is_known) :-
    % the names robot_property/2 enumerates are the names it accepts
    excalibur_(R),
    forall(robot_property(R, P),
           ( functor(P, N, A),
             functor(G, N, A),
             robot_property(R, G) )).

test(fk_infinite_joint, error(domain_error(finite_number, X))) :-
    puma_(R),
    X is inf,
    robot_fk(R, [0, 0, X, 0, 0, 0], _).

test(fk_nan_joint, error(domain_error(finite_number, _))) :-
    puma_(R),
    X is nan,
    robot_fk(R, [0, 0, 0, 0, X, 0], _).

% The checks done in Prolog (limits, units) treat NaN and inf as the
% foreign predicates do, not as an arithmetic error or a joint "out of
% range" at NaN.
test(units_of_infinite_joint, error(domain_error(finite_number, X))) :-
    excalibur_(R),
    X is -inf,
    robot_joints_units(R, [X, 0, 0, 0, 0, 0], _).

test(units_of_nan_joint, error(domain_error(finite_number, _))) :-
    excalibur_(R),
    X is nan,
    robot_joints_units(R, [0, X, 0, 0, 0, 0], _).

test(check_nan_joint, error(domain_error(finite_number, _))) :-
    excalibur_(R),
    X is nan,
    robot_check_joints(R, [0, 0, 0, X, 0, 0]).

test(fk_not_a_robot, error(type_error(robot, excalibur))) :-
    robot_fk(excalibur, [0, 0, 0, 0, 0, 0], _).

test(fk_unbound_robot, error(instantiation_error)) :-
    robot_fk(_, [0, 0, 0, 0, 0, 0], _).

test(load_missing_file, error(existence_error(source_sink, _), _)) :-
    robot_load('prolog/robots/no_such_robot.pl', _).

test(file_missing_dh_row, P =@= missing(dh(3, _, _, _, _, _))) :-
    bad_file_problem_([dh(3, revolute, -90.0, 0.0, 0.0, -90.0)], [], P).

test(file_unknown_fact, P == unknown_fact(colour(red))) :-
    bad_file_problem_([], [colour(red)], P).

test(file_duplicate_fact, P = duplicate(name(_))) :-
    bad_file_problem_([], [name(other)], P).

test(file_bad_joint_type, P == bad(dh(2, twisty, 90.0, 0.0, 450.0, 0.0))) :-
    bad_file_problem_([dh(2, revolute, 90.0, 0.0, 450.0, 0.0)],
                      [dh(2, twisty, 90.0, 0.0, 450.0, 0.0)], P).

test(file_non_number_dh, P == bad(dh(2, revolute, 90, 0, long, 0))) :-
    bad_file_problem_([dh(2, revolute, 90.0, 0.0, 450.0, 0.0)],
                      [dh(2, revolute, 90, 0, long, 0)], P).

test(file_inverted_limits, P == bad(limit(1, 170, -170))) :-
    bad_file_problem_([limit(1, -170, 170)], [limit(1, 170, -170)], P).

test(file_home_out_of_range, P == home_out_of_range(5, -130, -120, 120)) :-
    bad_file_problem_([home([0, 0, -90, 0, -90, 0])],
                      [home([0, 0, -90, 0, -130, 0])], P).

test(file_short_home, P == bad(home([0, 0, 0]))) :-
    bad_file_problem_([home([0, 0, -90, 0, -90, 0])], [home([0, 0, 0])], P).

test(file_bad_unit, P == bad(length_unit(furlong))) :-
    bad_file_problem_([length_unit(mm)], [length_unit(furlong)], P).

test(file_non_orthonormal_tool, P = bad(tool(_))) :-
    bad_file_problem_([tool(xyzrpy(0, 0, 100, 0, 0, 0))],
                      [tool(ht(v(2, 0, 0), v(0, 1, 0), v(0, 0, 1),
                               v(0, 0, 120)))], P).

test(file_joint_seven, P == bad(limit(7, -10, 10))) :-
    bad_file_problem_([], [limit(7, -10, 10)], P).

test(file_bad_units_sign, P == bad(units(4, 100, 2))) :-
    bad_file_problem_([units(4, 100, 1)], [units(4, 100, 2)], P).

test(file_syntax_error, error(syntax_error(_), _)) :-
    tmp_file_stream(text, File, Out),
    format(Out, "name(x).~nlength_unit(mm~n", []),
    close(Out),
    call_cleanup(robot_load(File, _), delete_file(File)).

test(file_problem_message) :-
    catch(load_variant_([], [colour(red)], _), E, true),
    message_to_codes(E, Msg),
    once(sub_string(Msg, _, _, _, "unknown fact colour(red)")).

test(non_puma_geometry_has_no_closed_form) :-
    load_variant_([dh(5, revolute, 0.0, 0.0, 0.0, -90.0)],
                  [dh(5, revolute, 0.0, 0.0, 10.0, -90.0)], R),
    robot_property(R, closed_form(false)),
    robot_fk(R, [0, 0, 0, 0, 0, 0], T),
    catch(robot_ik(R, T, _), error(tskmstr(E), _), true),
    E == no_closed_form(excalibur).

test(robots_are_freed_by_atom_gc) :-
    % Each robot's native part is a blob, collected with the atoms: 2000
    % loads leave no 2000 atoms behind.
    puma_(R),
    garbage_collect_atoms,
    statistics(atoms, Before),
    forall(between(1, 2000, _), puma_(_)),
    garbage_collect_atoms,
    statistics(atoms, After),
    After - Before < 100,
    robot_fk(R, [0, 0, 0, 0, 0, 0], _).

test(failed_blob_unification_keeps_robot_valid) :-
    % The blob belongs to atom GC once created, even when it does not
    % unify (a double free here would corrupt the heap).
    puma_(R),
    robot_property(R, dh(Rows)),
    robot_property(R, limits(Limits)),
    \+ kinematics:robot_new_(Rows, Limits, not_a_blob),
    garbage_collect_atoms,
    robot_fk(R, [0, 0, 0, 0, 0, 0], _).

test(prismatic_joint_fk) :-
    % A prismatic joint adds its value to d.
    load_variant_([dh(6, revolute, 0.0, 100.0, 0.0, 0.0),
                   limit(6, -270, 270)],
                  [dh(6, prismatic, 0.0, 100.0, 0.0, 0.0),
                   limit(6, 0, 50)], R),
    robot_fk(R, [0, 0, -90, 0, -90, 0], ht(_, _, _, v(_, _, Z0))),
    robot_fk(R, [0, 0, -90, 0, -90, 30], ht(_, _, _, v(_, _, Z1))),
    abs(Z0 - Z1 - 30) < 1e-9.

% robot_ht_mm/3 and mm_ht_robot/3: the robot's length unit and the
% world model's millimetres; rotations untouched.
test(ht_in_metres_to_mm, P == v(1000.0, 2000.0, -500.0)) :-
    puma_(R),
    ht_rot(z, 30, Rz),
    ht_trans(1.0, 2.0, -0.5, T0),
    ht_compose(T0, Rz, T),
    robot_ht_mm(R, T, Tmm),
    Tmm = ht(N, O, A, P),
    T = ht(N, O, A, _).

test(ht_in_mm_stays, Tmm == T) :-
    excalibur_(R),
    ht_trans(1, 2, 3, T),
    robot_ht_mm(R, T, Tmm).

test(mm_back_to_metres) :-
    puma_(R),
    ht_trans(1.0, 2.0, -0.5, T),
    robot_ht_mm(R, T, Tmm),
    mm_ht_robot(R, Tmm, T1),
    ht_distance(T, T1, D),
    D < 1.0e-12.

test(ht_mm_of_a_non_robot, error(type_error(robot, nope), _)) :-
    ht_identity(I),
    robot_ht_mm(nope, I, _).

:- end_tests(kinematics_robot).

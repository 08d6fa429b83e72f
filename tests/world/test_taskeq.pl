/*  Task equations and moves (thesis 5.6.2) on the demo cell and the
    block cell: the disk dialogue of figures 5.2 to 5.10, the blocks of
    figure 5.18, a carried plate, vision insertion, and every failure
    leaving the world model as it was.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/taskeq').

:- begin_tests(world_taskeq).

demo_(W) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_world(Cell, W).

blocks_(W) :-
    cell_load('tests/world/blocks_cell.pl', Cell),
    cell_world(Cell, W).

near_(A, B) :-
    ht_distance(A, B, D),
    D < 1.0e-6.

xyz_(W, Node, X, Y, Z) :-
    world_location(W, Node, HT),
    HT = ht(_, _, _, v(X, Y, Z)).

close_(A, B) :- abs(A - B) < 1.0e-6.

gripper_(node(gripper, gripper)).

% The disk as vision reports it in figure 5.3.
seen_disk_(W) :-
    demo_(W0),
    world_insert_seen(W0, 2, object(1, 'DISK', 167.7, 80, -57.89),
                      disk, W).

% The arm really is where the world model says: E . FK(joints) . TOOL.
arm_agrees_(W) :-
    world_robot(W, Robot),
    world_joints(W, J),
    robot_fk(Robot, J, T6),
    world_t6(W, T6w),
    near_(T6, T6w).

% Evaluate printed factors with the transforms they name, to check the
% symbolic equation against the numeric T6.
factors_ht_(W, Factors, HT) :-
    maplist(factor_ht_(W), Factors, HTs),
    ht_compose_list(HTs, HT).

factor_ht_(W, inv(L), HT) :- !,
    factor_ht_(W, L, HT0),
    ht_inverse(HT0, HT).
factor_ht_(W, 'T6old', HT) :- !, world_t6(W, HT).
factor_ht_(_, at, HT) :- !, ht_identity(HT).
factor_ht_(_, on, HT) :- !, ht_rot(x, 180, HT).
factor_ht_(_, in, HT) :- !, ht_rot(x, 180, HT).
factor_ht_(_, trans(X, Y, Z), HT) :- !, ht_trans(X, Y, Z, HT).
factor_ht_(_, roll(D), HT) :- !, ht_rot(z, D, HT).
factor_ht_(_, pitch(D), HT) :- !, ht_rot(y, D, HT).
factor_ht_(_, yaw(D), HT) :- !, ht_rot(x, D, HT).
factor_ht_(_, xyzrpy(A, B, C, D, E, F), HT) :- !,
    xyzrpy_ht(xyzrpy(A, B, C, D, E, F), HT).
factor_ht_(W, L, HT) :-
    world_arc(W, arc(_, _, t(L, HT), _, _)),
    !.

equation_agrees_(W, Primitive) :-
    task_equation(W, Primitive, taskeq(Factors, T6)),
    factors_ht_(W, Factors, T6s),
    near_(T6, T6s).

eq_string_(W, Primitive, S) :-
    task_equation(W, Primitive, taskeq(Factors, _)),
    task_equation_string(Factors, S).

test(factors_of_a_non_list, error(type_error(list, path), _)) :-
    steps_factors(path, _).

test(factors_leave_out_identities, Fs == [inv(d)]) :-
    ht_identity(I),
    ht_trans(1, 0, 0, T),
    steps_factors([fwd(arc(node(a, a), fixed, t(at, I), fixed, node(b, b))),
                   bwd(arc(node(c, c), fixed, t(d, T), fixed, node(b, b)))],
                  Fs).

test(equation_string_of_a_non_list, error(type_error(list, foo), _)) :-
    task_equation_string(foo, _).

test(move_in_a_non_world, error(type_error(world, w), _)) :-
    world_move(w, translate(node(gripper, gripper), v(0, 0, 10)), _, _).

% ----------------------------------------------------------------------
% The disk dialogue, figures 5.2 to 5.10

test(figure_5_2_equation,
     S == "T6 = E^ . W.disk . disk.grasp_point . at^ . TOOL^") :-
    seen_disk_(W),
    eq_string_(W, move(node(gripper, gripper), to,
                       node(grasp_point, disk)), S).

test(gripper_to_grasp_point) :-
    seen_disk_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, disk)), _, W),
    world_location(W, G, LG),
    world_location(W, node(grasp_point, disk), LP),
    near_(LG, LP),
    arm_agrees_(W),
    world_arc_between(W, G, node(grasp_point, disk),
                      arc(G, unfixed, t(at, _), unfixed, _)).

% A second move to the pose the gripper is at (the xyzrpy target goes
% with the tool when it is isolated) gives the same joints, not "No
% frame".
test(move_to_the_same_pose_twice, J2 == J1) :-
    demo_(W0),
    gripper_(G),
    P = move(G, to, xyzrpy(254.0, 254.0, 127.0, 0, 180, 0)),
    world_move(W0, P, move(_, _, J1), W1),
    world_move(W1, P, move(_, _, J2), W2),
    arm_agrees_(W2),
    world_arc_between(W2, G, node(xyzrpy(254.0, 254.0, 127.0, 0, 180, 0),
                                  world), _).

disk_dialogue_(W1, W2, W3, W4, W5, W6, W7) :-
    seen_disk_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, disk)), _, W1),
    world_affix(W1, G, node(grasp_point, disk), W2),
    world_move(W2, translate(node(disk, disk), v(0, 0, 254)), _, W3),
    world_assign(W3, safe_place, xyzrpy(431.8, 200, 0, 0, 0, 0), W4),
    world_move(W4, move(node(disk, disk), onto, node(safe_place, world)),
               _, W5),
    world_unfix(W5, G, node(grasp_point, disk), W6),
    world_move(W6, translate(G, v(0, 0, 100)), _, W7).

% `find` after every step of the dialogue, the safe place at 17 in as in
% figure 5.5: disk and gripper positions (x, y, z in mm).
test(find_after_every_step) :-
    seen_disk_(W0),
    gripper_(G),
    D = node(disk, disk),
    Steps = [ move(move(G, to, node(grasp_point, disk))),
              affix(G, node(grasp_point, disk)),
              move(translate(D, v(0, 0, 254))),
              assign(safe_place, xyzrpy(431.8, 0, 0, 0, 0, 0)),
              move(move(D, onto, node(safe_place, world))),
              unfix(G, node(grasp_point, disk)),
              move(translate(G, v(0, 0, 100)))
            ],
    Expected = [ 431.8-0-0    / 431.8-0-15,
                 431.8-0-0    / 431.8-0-15,
                 431.8-0-254  / 431.8-0-269,
                 431.8-0-254  / 431.8-0-269,
                 431.8-0-0    / 431.8-0-15,
                 431.8-0-0    / 431.8-0-15,
                 431.8-0-0    / 431.8-0-115
               ],
    foldl(step_finds_(G, D), Steps, Expected, W0, _).

step_finds_(G, D, Step, DX-DY-DZ / GX-GY-GZ, W0, W) :-
    dialogue_step_(Step, W0, W),
    xyz_(W, D, X, Y, Z),
    close_(X, DX), close_(Y, DY), close_(Z, DZ),
    xyz_(W, G, X1, Y1, Z1),
    close_(X1, GX), close_(Y1, GY), close_(Z1, GZ),
    arm_agrees_(W).

dialogue_step_(move(P), W0, W) :- world_move(W0, P, _, W).
dialogue_step_(affix(A, B), W0, W) :- world_affix(W0, A, B, W).
dialogue_step_(unfix(A, B), W0, W) :- world_unfix(W0, A, B, W).
dialogue_step_(assign(L, X), W0, W) :- world_assign(W0, L, X, W).

test(disk_up_10_inches) :-
    disk_dialogue_(W1, _, W3, _, _, _, _),
    xyz_(W1, node(disk, disk), X0, Y0, Z0),
    xyz_(W3, node(disk, disk), X, Y, Z),
    close_(X, X0), close_(Y, Y0), close_(Z, Z0 + 254),
    xyz_(W3, node(gripper, gripper), _, _, GZ),
    close_(GZ, 254 + 15),
    arm_agrees_(W3),
    % the disk has left the table: no world feature under it any more
    \+ world_node(W3, node(w(disk), world)).

test(disk_onto_safe_place) :-
    disk_dialogue_(_, _, _, _, W5, _, _),
    world_location(W5, node(disk, disk), D),
    xyzrpy_ht(xyzrpy(431.8, 200, 0, 0, 0, 180), Expected),
    near_(D, Expected),
    arm_agrees_(W5).

test(figure_5_5_equation,
     S == "T6 = E^ . U.safe_place . on^ . disk.grasp_point . TOOL^") :-
    disk_dialogue_(_, _, _, W4, _, _, _),
    eq_string_(W4, move(node(disk, disk), onto, node(safe_place, world)),
               S).

test(figure_5_4_equation, S == "T6 = E^ . trans(0,0,254) . E . T6old") :-
    disk_dialogue_(_, W2, _, _, _, _, _),
    eq_string_(W2, translate(node(disk, disk), v(0, 0, 254)), S).

test(gripper_away_leaves_disk_on_safe_place) :-
    disk_dialogue_(_, _, _, _, W5, _, W7),
    world_location(W5, node(disk, disk), D5),
    world_location(W7, node(disk, disk), D7),
    near_(D5, D7),
    world_path(W7, node(world, world), node(disk, disk), Steps),
    steps_factors(Steps, Labels),
    Labels = [u(safe_place), inv(on)],
    xyz_(W5, node(gripper, gripper), _, _, Z5),
    xyz_(W7, node(gripper, gripper), _, _, Z7),
    close_(Z7, Z5 + 100),
    world_tool_assembly(W7, A),
    \+ world_tool_path(A, node(disk, disk), _).

test(released_part_stays_where_it_was, Labels == [w(disk)]) :-
    disk_dialogue_(_, _, W3, _, _, _, _),
    gripper_(G),
    world_unfix(W3, G, node(grasp_point, disk), W4),
    world_move(W4, translate(G, v(0, 0, 50)), _, W),
    world_location(W3, node(disk, disk), D3),
    world_location(W, node(disk, disk), D),
    near_(D3, D),
    world_path(W, node(world, world), node(disk, disk), Steps),
    steps_factors(Steps, Labels).

test(rolled_on_the_safe_place_and_left_there) :-
    disk_dialogue_(_, _, _, _, W5, _, _),
    gripper_(G),
    world_move(W5, roll(node(disk, disk), 90), _, W6),
    world_unfix(W6, G, node(grasp_point, disk), W7),
    world_move(W7, translate(G, v(0, 0, 50)), _, W),
    world_location(W6, node(disk, disk), D6),
    world_location(W, node(disk, disk), D),
    near_(D6, D).

test(figure_5_6_roll_equation,
     S == "T6 = T6old . TOOL . (disk.grasp_point)^ . roll(90) . \c
           disk.grasp_point . TOOL^") :-
    disk_dialogue_(_, _, W3, _, _, _, _),
    eq_string_(W3, roll(node(disk, disk), 90), S).

test(roll_turns_the_disk_about_its_own_z) :-
    disk_dialogue_(_, _, W3, _, _, _, _),
    world_move(W3, roll(node(disk, disk), 90), _, W),
    world_location(W3, node(disk, disk), D0),
    ht_rot(z, 90, R),
    ht_compose(D0, R, Expected),
    world_location(W, node(disk, disk), D),
    near_(D, Expected),
    arm_agrees_(W).

test(pitch_and_yaw_about_own_axes) :-
    disk_dialogue_(_, _, W3, _, _, _, _),
    world_move(W3, pitch(node(disk, disk), 12), _, W4),
    world_move(W4, yaw(node(disk, disk), -20), _, W),
    world_location(W3, node(disk, disk), D0),
    ht_rot(y, 12, P), ht_rot(x, -20, Y),
    ht_compose_list([D0, P, Y], Expected),
    world_location(W, node(disk, disk), D),
    near_(D, Expected).

test(symbolic_equals_numeric) :-
    disk_dialogue_(_, _, W, _, _, _, _),
    Ps = [ roll(node(disk, disk), 90),
           pitch(node(top, disk), 12),
           yaw(node(gripper, gripper), -20),
           translate(node(disk, disk), v(10, -20, 30)),
           move(node(disk, disk), onto, node(top, t_section)),
           move(node(top, disk), to, xyzrpy(400, 100, 300, 0, 0, 180))
         ],
    forall(member(P, Ps), equation_agrees_(W, P)).

test(symbolic_equals_numeric_with_a_base_offset) :-
    blocks_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, block_a)), _, W1),
    world_affix(W1, G, node(grasp_point, block_a), W),
    Ps = [ move(node(block_a, block_a), onto, node(hole1, plate)),
           translate(node(block_a, block_a), v(0, 0, 50)),
           roll(node(top, block_a), 45)
         ],
    forall(member(P, Ps), equation_agrees_(W, P)).

test(move_to_an_xyzrpy) :-
    seen_disk_(W0),
    gripper_(G),
    world_move(W0, move(G, to, xyzrpy(400, 100, 200, 0, 0, 180)), Move, W),
    Move = move(Factors, _, _),
    Factors = [inv('E'), xyzrpy(400, 100, 200, 0, 0, 180), inv(at),
               inv('TOOL')],
    world_location(W, G, L),
    xyzrpy_ht(xyzrpy(400, 100, 200, 0, 0, 180), Expected),
    near_(L, Expected),
    arm_agrees_(W).

test(move_robot_to_joint_position) :-
    demo_(W0),
    J = [10, -20, -80, 5, -70, 15],
    world_move(W0, joints(J), move([position(J)], _, J1), W),
    J1 == J,
    arm_agrees_(W).

test(affix_and_unfix_name_the_part_not_the_grasp_point) :-
    seen_disk_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, disk)), _, W1),
    world_affix(W1, G, node(disk, disk), W2),
    \+ world_arc_between(W2, G, node(disk, disk), _),
    world_arc_between(W2, G, node(grasp_point, disk),
                      arc(G, fixed, _, _, _)),
    world_move(W2, translate(node(top, disk), v(0, 0, 50)), _, W3),
    world_unfix(W3, G, node(disk, disk), W4),
    world_arc_between(W4, G, node(grasp_point, disk),
                      arc(G, unfixed, _, _, _)).

% ----------------------------------------------------------------------
% Figure 5.18 and carried assemblies

test(moving_b_carries_a) :-
    blocks_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, block_b)), _, W1),
    world_affix(W1, G, node(grasp_point, block_b), W2),
    world_move(W2, translate(node(block_b, block_b), v(0, 0, 100)), _, W),
    xyz_(W0, node(block_a, block_a), AX, AY, AZ),
    xyz_(W, node(block_a, block_a), AX1, AY1, AZ1),
    close_(AX1, AX), close_(AY1, AY), close_(AZ1, AZ + 100),
    xyz_(W0, node(block_b, block_b), _, _, BZ),
    xyz_(W, node(block_b, block_b), _, _, BZ1),
    close_(BZ1, BZ + 100).

test(moving_a_leaves_b) :-
    blocks_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, block_a)), _, W1),
    world_affix(W1, G, node(grasp_point, block_a), W2),
    world_move(W2, translate(node(block_a, block_a), v(0, 0, 100)), _, W),
    world_location(W0, node(block_b, block_b), B0),
    world_location(W, node(block_b, block_b), B),
    near_(B0, B),
    xyz_(W0, node(block_a, block_a), _, _, AZ),
    xyz_(W, node(block_a, block_a), _, _, AZ1),
    close_(AZ1, AZ + 100).

test(restacking_makes_a_depend_on_its_new_support) :-
    blocks_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, block_a)), _, W1),
    world_affix(W1, G, node(grasp_point, block_a), W2),
    world_move(W2, move(node(block_a, block_a), onto, node(hole1, plate)),
               _, W3),
    world_unfix(W3, G, node(grasp_point, block_a), W4),
    world_move(W4, translate(G, v(0, 0, 50)), _, W5),
    world_arc_between(W5, node(block_a, block_a), node(hole1, plate),
                      arc(_, unfixed, t(on, _), fixed, _)),
    % now carry the plate: block A goes with it
    world_move(W5, move(G, to, node(grasp_point, plate)), _, W6),
    world_affix(W6, G, node(grasp_point, plate), W7),
    world_move(W7, translate(node(plate, plate), v(0, 0, 80)), _, W),
    xyz_(W5, node(block_a, block_a), _, _, AZ),
    xyz_(W, node(block_a, block_a), _, _, AZ1),
    close_(AZ1, AZ + 80).

test(plate_carried_with_its_holes) :-
    blocks_(W0),
    gripper_(G),
    world_move(W0, move(G, to, node(grasp_point, plate)), _, W1),
    world_affix(W1, G, node(grasp_point, plate), W2),
    world_move(W2, translate(node(plate, plate), v(30, 40, 60)), _, W3),
    world_move(W3, roll(node(plate, plate), 30), _, W),
    world_locate(W0, node(plate, plate), node(hole1, plate), H0),
    world_locate(W, node(plate, plate), node(hole1, plate), H),
    near_(H0, H),
    world_location(W0, node(hole1, plate), L0),
    world_location(W, node(hole1, plate), L),
    \+ near_(L0, L),
    world_location(W, node(plate, plate), P),
    ht_compose(P, H0, L1),
    near_(L, L1).

% Moving the gripper onto or to the frame it is already on: the target
% is found in the world, not back through the gripper's own arc (which
% gave "T6 = E^ . T6 . TOOL . on . on^ . TOOL^"), and T6 is the one the
% same move has from anywhere else.
test(move_again_to_the_frame_the_gripper_is_on) :-
    demo_(W0),
    gripper_(G),
    Head = node(head, bolt1),
    world_move(W0, move(G, onto, Head), _, W1),
    forall(member(Conj-Expected,
                  [ onto-"T6 = E^ . W.pallet . pallet.slot1 . on^ . \c
                          bolt1.head . on^ . TOOL^",
                    to-"T6 = E^ . W.pallet . pallet.slot1 . on^ . \c
                        bolt1.head . at^ . TOOL^" ]),
           ( P = move(G, Conj, Head),
             eq_string_(W1, P, S),
             assertion(S == Expected),
             task_equation(W0, P, taskeq(_, T6From)),
             task_equation(W1, P, taskeq(_, T6Again)),
             assertion(near_(T6Again, T6From)),
             assertion(equation_agrees_(W1, P)) )).

test(move_again_onto_the_head_changes_nothing) :-
    demo_(W0),
    gripper_(G),
    Head = node(head, bolt1),
    world_move(W0, move(G, onto, Head), move(_, T6a, Ja), W1),
    world_move(W1, move(G, onto, Head), move(_, T6b, Jb), W2),
    near_(T6a, T6b),
    maplist([A, B]>>(abs(A - B) < 1.0e-6), Ja, Jb),
    arm_agrees_(W2),
    world_location(W2, G, LG),
    world_location(W0, Head, LH0),
    world_location(W2, Head, LH),
    near_(LH0, LH),
    ht_rot(x, 180, On),
    ht_compose(LH, On, LG1),
    near_(LG, LG1).

% Figures 5.14 and 5.15: grasp the head of bolt1, insert its shaft into
% hole1, affix it there, let go and move away.
test(insert_the_shaft_of_bolt1_into_hole1) :-
    demo_(W0),
    gripper_(G),
    world_move(W0, move(G, onto, node(head, bolt1)), _, W1),
    world_affix(W1, G, node(head, bolt1), W2),
    world_move(W2, move(node(shaft, bolt1), into, node(hole1, plate)),
               move(Factors, _, _), W3),
    task_equation_string(Factors, S),
    S == "T6 = E^ . W.plate . plate.hole1 . in^ . (bolt1.shaft)^ . \c
          bolt1.head . on^ . TOOL^",
    % `affix the shaft of bolt1 to hole1`: the hole holds the shaft
    world_affix(W3, node(hole1, plate), node(shaft, bolt1), W4),
    world_arc_between(W4, node(shaft, bolt1), node(hole1, plate),
                      arc(_, unfixed, t(in, _), fixed, _)),
    world_unfix(W4, G, node(head, bolt1), W5),
    world_move(W5, translate(G, v(0, 0, 100)), _, W),
    xyz_(W, node(tip, bolt1), X, Y, Z),
    xyz_(W, node(hole1, plate), X, Y, HZ),
    close_(Z, 0), close_(HZ, 10),
    world_path(W, node(world, world), node(bolt1, bolt1), Steps),
    steps_factors(Steps, [w(plate), feat(plate, hole1), inv(in),
                          inv(feat(bolt1, shaft))]).

% The shaft holding the clamped plate (world_affix/4 with the shaft as
% Holder) cannot be moved.
test(moving_while_bolt_is_fixed_to_the_clamped_plate,
     error(tskmstr(fixed_to_world(node(plate, plate))), _)) :-
    demo_(W0),
    gripper_(G),
    world_move(W0, move(G, onto, node(head, bolt1)), _, W1),
    world_affix(W1, G, node(head, bolt1), W2),
    world_move(W2, move(node(shaft, bolt1), into, node(hole1, plate)), _,
               W3),
    world_affix(W3, node(shaft, bolt1), node(hole1, plate), W4),
    world_move(W4, translate(G, v(0, 0, 100)), _, _).

% ----------------------------------------------------------------------
% Failures, each leaving the world model as it was

unchanged_(W0, Goal, E) :-
    findall(A, world_arc(W0, A), Before),
    catch(Goal, E, true),
    nonvar(E),
    findall(A, world_arc(W0, A), After),
    Before == After.

test(unknown_frame,
     E = error(tskmstr(unknown_frame(node(hole9, plate))), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, move(node(gripper, gripper), to,
                                       node(hole9, plate)), _, _), E).

test(unknown_moving_frame,
     E = error(tskmstr(unknown_frame(node(grasp_point, disk))), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, roll(node(grasp_point, disk), 10), _, _),
               E).

test(target_not_connected, E = error(tskmstr(no_path(_, node(y, y))), _)) :-
    demo_(W1),
    ht_trans(0, 0, 1, T),
    world_update_arcs(W1, [], [arc(node(x, x), fixed, t(xy, T), fixed,
                                   node(y, y))], W0),
    unchanged_(W0, world_move(W0, move(node(gripper, gripper), to,
                                       node(y, y)), _, _), E).

test(frame_not_carried,
     E = error(tskmstr(not_carried(node(head, bolt1))), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, translate(node(head, bolt1), v(0, 0, 10)),
                              _, _), E).

test(target_carried,
     E = error(tskmstr(target_carried(node(palm, gripper))), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, move(node(gripper, gripper), to,
                                       node(palm, gripper)), _, _), E).

test(out_of_reach, E = error(tskmstr(out_of_reach(_)), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, move(node(gripper, gripper), to,
                                       xyzrpy(3000, 0, 0, 0, 0, 180)), _, _),
               E).

test(out_of_joint_range,
     E = error(tskmstr(out_of_joint_range(6, _, _, _)), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, joints([0, 0, -90, 0, -90, 400]), _, _), E).

% A gripper pose that the arm reaches only with joint 5 at 130 degrees
% (its limits are -120..120): E.FK([0,0,-90,0,-130,0]).TOOL.
test(pose_out_of_joint_range,
     E = error(tskmstr(out_of_joint_range(5, _, -120, 120)), _)) :-
    demo_(W0),
    world_robot(W0, Robot),
    robot_fk_tool(Robot, [0, 0, -90, 0, -130, 0], G),
    ht_xyzrpy(G, Pose),
    unchanged_(W0, world_move(W0, move(node(gripper, gripper), to, Pose),
                              _, _), E).

test(clamped_part,
     E = error(tskmstr(fixed_to_world(node(plate, plate))), _)) :-
    demo_(W1),
    gripper_(G),
    world_move(W1, move(G, onto, node(top, plate)), _, W2),
    world_affix(W2, G, node(top, plate), W0),
    unchanged_(W0, world_move(W0, translate(G, v(0, 0, 10)), _, _), E).

test(unknown_conjunction, E = error(domain_error(conjunction, beside), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, move(node(gripper, gripper), beside,
                                       node(head, bolt1)), _, _), E).

test(unknown_primitive, E = error(domain_error(primitive, spin(_)), _)) :-
    demo_(W0),
    unchanged_(W0, world_move(W0, spin(node(gripper, gripper)), _, _), E).

:- end_tests(world_taskeq).

%   The text an error prints (as the REPL shows it).
error_text_(Formal, Text) :-
    '$messages':translate_message(error(Formal, _), Lines, []),
    with_output_to(string(Text),
                   print_message_lines(current_output, '', Lines)).

%   Each error of the world model prints as words naming what went
%   wrong, not as SWI-Prolog's "Unknown error term".
world_error_(unknown_frame(node(hole9, plate)), "hole9").
world_error_(no_path(node(world, world), node(y, y)), "the y").
world_error_(fixed_to_world(node(plate, plate)), "the plate is fixed to the \c
             world").
world_error_(not_affixed(node(gripper, gripper), node(top, nut)),
             "the top of the nut").
world_error_(unknown_camera(7), "camera 7").
world_error_(unknown_part_type('GEAR'), "GEAR").
world_error_(part_exists(block_a), "block_a").
world_error_(unknown_part(stray), "stray").
world_error_(camera_parallel_to_table(3), "Camera 3").
world_error_(not_carried(node(head, bolt1)), "the head of the bolt1").
world_error_(target_carried(node(palm, gripper)),
             "the palm of the gripper").
world_error_(bad_cell('demo.pl', colour(red), unknown_fact),
             "colour(red)").

:- begin_tests(world_messages).

test(every_error_prints_as_words, Bad == []) :-
    % (and never as a node(...) term)
    findall(F-Text,
            ( world_error_(F, Name),
              error_text_(tskmstr(F), Text),
              (   sub_string(Text, _, _, _, "Unknown")
              ;   sub_string(Text, _, _, _, "node(")
              ;   \+ sub_string(Text, _, _, _, Name)
              ) ),
            Bad).

% Floats in the printed equation are rounded to a micrometre; round
% values print as before.
test(equation_text_rounds_float_noise,
     S == "T6 = E^ . trans(0.0,0.0,76.2) . E . T6old") :-
    phrase(taskeq_text([inv('E'), trans(0.0, 0.0, 76.19999999999999), 'E',
                        'T6old']), Cs),
    string_codes(S, Cs).

test(equation_text_keeps_round_values,
     S == "T6 = trans(1,0.0,254.0) . roll(90)") :-
    phrase(taskeq_text([trans(1, 0.0, 254.0), roll(90)]), Cs),
    string_codes(S, Cs).

:- end_tests(world_messages).

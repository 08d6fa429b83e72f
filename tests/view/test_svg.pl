/*  The cell view's SVG (prolog/view/view_svg.pl): parts where the world
    model has them, the arm where forward kinematics puts it, and the
    link frames of prolog/kinematics.pl it is drawn from.
*/
:- use_module('../../prolog/paths').
:- use_module('../../prolog/kinematics').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/view/view_svg').
:- use_module(library(plunit)).
:- use_module(library(sgml)).
:- use_module(library(xpath)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(pairs)).

area_(area(-300, -700, 1000, 700)).

scene_world_(W) :-
    cell_load(tskmstr(cells/demo), C),
    cell_scene_world(C, W).

svg_dom_(SVG, DOM) :-
    setup_call_cleanup(open_string(SVG, In),
                       load_structure(In, DOM, [dialect(xml), space(remove)]),
                       close(In)).

render_(W, Options, DOM) :-
    area_(A),
    view_svg(W, [table(A)|Options], SVG),
    svg_dom_(SVG, DOM).

attr_num_(E, Name, V) :-
    xpath(E, /self(@Name), A),
    atom_number(A, V).

near_(A, B, Tol) :-
    abs(A - B) =< Tol.

% The world point of an SVG point of the top view, from the table's
% rectangle (its corner is the area's (X0, Y1)).
top_world_(DOM, SX-SY, X-Y) :-
    xpath_chk(DOM, //rect(@id='top-table'), R),
    attr_num_(R, x, RX), attr_num_(R, y, RY),
    area_(area(X0, _, _, Y1)),
    X is SX - RX + X0,
    Y is Y1 - (SY - RY).

first_point_(Polygon, SX-SY) :-
    xpath_chk(Polygon, /self(@points), Pts),
    split_string(Pts, " ", " ", [P1|_]),
    split_string(P1, ",", "", [XS, YS]),
    number_string(SX, XS), number_string(SY, YS).

data_points_(E, Points) :-
    xpath_chk(E, /self(@'data-points'), A),
    split_string(A, ";", ";", Ss),
    exclude(==(""), Ss, Ss1),
    maplist([S, p(X, Y, Z)]>>( split_string(S, ",", "", [A1, B1, C1]),
                               maplist(number_string, [X, Y, Z], [A1, B1, C1]) ),
            Ss1, Points).

random_joints_(R, Js) :-
    robot_property(R, limits(Ls)),
    maplist([Lo-Hi, J]>>( L is Lo * 0.8, H is Hi * 0.8,
                          random_between(0, 1000, K),
                          J is L + (H - L) * K / 1000 ), Ls, Js).

% W is the scene's world with the arm at random joints Js (R the robot,
% T6 the flange in mm).
arm_somewhere_(W, R, Js, T6) :-
    scene_world_(W0),
    world_robot(W0, R),
    random_joints_(R, Js),
    robot_fk(R, Js, T6r),
    robot_ht_mm(R, T6r, T6),
    world_set_t6(W0, T6, Js, W).

:- begin_tests(view_link_frames).

test(seven_frames_the_last_is_robot_fk, [forall(between(1, 20, _))]) :-
    robot_load('prolog/robots/excalibur.pl', R),
    random_joints_(R, Js),
    robot_link_frames(R, Js, Frames),
    length(Frames, 7),
    Frames = [T0|_],
    ht_identity(I),
    ht_distance(T0, I, D0), D0 < 1e-12,
    last(Frames, T6),
    robot_fk(R, Js, Fk),
    ht_distance(T6, Fk, D), D < 1e-6.

test(puma_frames_too) :-
    robot_load('prolog/robots/puma560.pl', R),
    robot_property(R, home(Js)),
    robot_link_frames(R, Js, Frames),
    last(Frames, T6),
    robot_fk(R, Js, Fk),
    ht_distance(T6, Fk, D), D < 1e-9.

test(bad_joints, [error(domain_error(joint_vector_of_length_6, _))]) :-
    robot_load('prolog/robots/excalibur.pl', R),
    robot_link_frames(R, [0, 0, 0], _).

test(not_a_robot, [error(type_error(robot, foo))]) :-
    robot_link_frames(foo, [0, 0, 0, 0, 0, 0], _).

:- end_tests(view_link_frames).

:- begin_tests(view_svg).

test(every_part_at_its_world_pose) :-
    scene_world_(W),
    render_(W, [], DOM),
    world_parts(W, Parts),
    Parts \== [],
    forall(member(P-_, Parts),
           ( atom_concat('top-part-', P, Id),
             xpath_chk(DOM, //g(@id=Id), G),
             world_location(W, node(P, P), HT),
             ht_xyzrpy(HT, xyzrpy(X, Y, Z, _, _, _)),
             attr_num_(G, 'data-x', GX), near_(GX, X, 1e-3),
             attr_num_(G, 'data-y', GY), near_(GY, Y, 1e-3),
             attr_num_(G, 'data-z', GZ), near_(GZ, Z, 1e-3)
           )).

% The drawn outline is the silhouette at the pose: the first corner of
% the bolt's hexagon (9.24, 0), the t_section's (-50, 50) and the
% plate's (80, 50), in the type's path, under the part's transform,
% land where the world model puts them.
test(outline_corners_where_the_pose_puts_them,
     [forall(member(P-Corner, [bolt1-(9.24-0), t_section-((-50)-50),
                               plate-(80-50)]))]) :-
    scene_world_(W),
    render_(W, [], DOM),
    world_part_type(W, P, Type),
    atom_concat('sil-', Type, PathId),
    xpath_chk(DOM, //path(@id=PathId, @d=D), _),
    split_string(D, " ", " ", [M1|_]),
    sub_string(M1, 1, _, 0, XY),
    split_string(XY, ",", "", [XS, YS]),
    number_string(PX, XS), number_string(PY, YS),
    Corner = CX-CY,
    assertion(abs(PX - CX) + abs(PY - CY) < 0.01),
    atom_concat('top-part-', P, Id),
    xpath_chk(DOM, //g(@id=Id)/use(@transform=Tr), _),
    atom_concat('matrix(', R0, Tr), atom_concat(R1, ')', R0),
    split_string(R1, " ", " ", Ns),
    maplist(number_string, [A, B, C, D1, E, F], Ns),
    SX is A * PX + C * PY + E,
    SY is B * PX + D1 * PY + F,
    top_world_(DOM, SX-SY, X-Y),
    world_location(W, node(P, P), HT),
    ht_apply(HT, v(CX, CY, 0), v(WX, WY, _)),
    near_(X, WX, 0.06),
    near_(Y, WY, 0.06).

% The side view of an upright part spans its outline's extent along x
% and its height.
test(side_silhouette_is_extent_and_height) :-
    scene_world_(W),
    render_(W, [], DOM),
    xpath_chk(DOM, //g(@id='side-part-disk')/polygon(@points=Pts), _),
    split_string(Pts, " ", " ", Ps),
    maplist([S, X-Y]>>( split_string(S, ",", "", [A, B]),
                        number_string(X, A), number_string(Y, B) ), Ps, XYs),
    pairs_keys_values(XYs, Xs, Ys),
    max_list(Xs, X1), min_list(Xs, X0),
    max_list(Ys, Y1), min_list(Ys, Y0),
    near_(X1 - X0, 80, 0.3),                 % the disk is 80 mm across
    near_(Y1 - Y0, 20, 0.1).                 % and 20 mm high

test(rotation_is_the_placement_angle,
     [forall(member(P-Yaw, [t_section-90, disk-57.89, plate-0]))]) :-
    scene_world_(W),
    render_(W, [], DOM),
    atom_concat('top-part-', P, Id),
    xpath_chk(DOM, //g(@id=Id), G),
    attr_num_(G, 'data-yaw', A),
    near_(A, Yaw, 1e-3).

test(labels_name_the_parts) :-
    scene_world_(W),
    render_(W, [], DOM),
    findall(T, xpath(DOM, //g(@id=top)/text(@class=label, text), T), Ts),
    msort(Ts, Sorted),
    Sorted == [bolt1, bolt2, disk, nut, pallet, plate, t_section].

test(arm_points_are_the_link_frames, [forall(between(1, 10, _))]) :-
    arm_somewhere_(W, R, Js, T6),
    render_(W, [], DOM),
    xpath_chk(DOM, //polyline(@id='top-arm'), Arm),
    data_points_(Arm, Points),
    Points = [p(BX, BY, BZ)|_],
    maplist(near_(0), [BX, BY, BZ], [1e-3, 1e-3, 1e-3]),
    % the flange is robot_fk's T6, the last point the gripper frame
    reverse(Points, [p(GX, GY, GZ), p(FX, FY, FZ)|_]),
    T6 = ht(_, _, _, v(X6, Y6, Z6)),
    maplist([A, B]>>near_(A, B, 1e-2), [FX, FY, FZ], [X6, Y6, Z6]),
    robot_fk_tool(R, Js, G),
    G = ht(_, _, _, v(XG, YG, ZG)),
    maplist([A, B]>>near_(A, B, 1e-2), [GX, GY, GZ], [XG, YG, ZG]),
    % the side view draws the same arm
    xpath_chk(DOM, //polyline(@id='side-arm'), Side),
    data_points_(Side, Points2),
    Points2 == Points.

test(arm_update_is_the_drawn_arm) :-
    arm_somewhere_(W, _, _, _),
    area_(A),
    view_arm_update(W, [table(A)], arm(Data, Top, Side)),
    render_(W, [], DOM),
    xpath_chk(DOM, //polyline(@id='top-arm'), TA),
    xpath_chk(TA, /self(@'data-points'), D1),
    xpath_chk(TA, /self(@points), P1),
    xpath_chk(DOM, //polyline(@id='side-arm'), SA),
    xpath_chk(SA, /self(@points), P2),
    maplist(atom_string, [D1, P1, P2], [Data, Top, Side]).

% A sample of the joint stream: the arm at those joints, as the world
% model at them draws it (the world model itself is not changed).
test(arm_update_at_given_joints_is_the_arm_there,
     [forall(between(1, 5, _))]) :-
    arm_somewhere_(W, _, Js, _),
    scene_world_(W0),
    area_(A),
    view_arm_update(W0, [table(A), joints(Js)], U1),
    view_arm_update(W, [table(A)], U2),
    U1 == U2,
    view_arm_update(W0, [table(A)], U3),
    U3 \== U1.

test(arm_update_joints_must_be_numbers,
     [error(type_error(number, a))]) :-
    scene_world_(W),
    area_(A),
    view_arm_update(W, [table(A), joints([a])], _).

test(arm_update_needs_the_table, [fail]) :-
    scene_world_(W),
    view_arm_update(W, [], _).

test(the_gripper_opening_sets_the_fingers_apart) :-
    scene_world_(W),
    render_(W, [gripper(100)], D1),
    render_(W, [gripper(0)], D2),
    finger_gap_(D1, G1),
    finger_gap_(D2, G2),
    near_(G1, 80, 0.2),      % 100 units = 80 mm (excalibur.pl)
    near_(G2, 0, 0.2).

% In the side view the gripper points down and its y axis is along
% world -y or y, so use the top view's finger tips.
finger_gap_(DOM, Gap) :-
    findall(X-Y, ( xpath(DOM, //g(@id=top)/line(@class=finger), L),
                   attr_num_(L, x2, X), attr_num_(L, y2, Y) ), [X1-Y1, X2-Y2]),
    Gap is sqrt((X1 - X2)**2 + (Y1 - Y2)**2).

test(a_held_part_moves_with_the_gripper) :-
    scene_world_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, disk), W1),
    world_isolate_tool(W1, W2),
    world_robot(W2, R),
    world_joints(W2, J0),
    J0 = [A1|Rest],
    A2 is A1 + 30,
    robot_fk(R, [A2|Rest], T6r),
    robot_ht_mm(R, T6r, T6),
    world_set_t6(W2, T6, [A2|Rest], W),
    render_(W, [], DOM),
    xpath_chk(DOM, //g(@id='top-part-disk'), G),
    xpath_chk(G, /self(@class), Class),
    Class == 'part held',
    world_location(W, node(disk, disk), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, _, _, _, _)),
    world_location(W0, node(disk, disk), HT0),
    ht_xyzrpy(HT0, xyzrpy(X0, Y0, _, _, _, _)),
    abs(X - X0) + abs(Y - Y0) > 50,     % it did move
    attr_num_(G, 'data-x', GX), near_(GX, X, 1e-3),
    attr_num_(G, 'data-y', GY), near_(GY, Y, 1e-3),
    xpath_chk(DOM, //g(@id='top-part-pallet'), P),
    xpath_chk(P, /self(@class), PC),
    PC == part.

test(feature_frames_on_demand) :-
    scene_world_(W),
    render_(W, [features(true)], DOM),
    xpath_chk(DOM, //g(@'data-frame'='pallet.slot5'), F),
    world_location(W, node(slot5, pallet), HT),
    ht_xyzrpy(HT, xyzrpy(X, Y, _, _, _, _)),
    attr_num_(F, 'data-x', FX), near_(FX, X, 1e-3),
    attr_num_(F, 'data-y', FY), near_(FY, Y, 1e-3),
    render_(W, [], D2),
    \+ xpath(D2, //g(@class=frame), _).

test(ghosts_are_drawn_apart_from_the_arm) :-
    scene_world_(W),
    world_joints(W, J),
    J = [A|Rest], A1 is A + 20,
    render_(W, [ghosts([pose([A1|Rest], 50), pose(J, 0)])], DOM),
    findall(G, xpath(DOM, //g(@id=top)/g(@class=ghost), G), Gs),
    length(Gs, 2),
    xpath_chk(DOM, //polyline(@id='top-arm'), _).

test(scale_bars_in_both_views) :-
    scene_world_(W),
    render_(W, [], DOM),
    xpath_chk(DOM, //g(@id='top-scale'), S1),
    xpath_chk(S1, /self(@'data-mm'), MM),
    atom_number(MM, N), N > 0,
    xpath_chk(S1, line, L),
    attr_num_(L, x1, X1), attr_num_(L, x2, X2),
    near_(X2 - X1, N, 1e-6),            % user units are millimetres
    xpath_chk(DOM, //g(@id='side-scale'), _).

test(pure_same_arguments_same_svg) :-
    scene_world_(W),
    area_(A),
    view_svg(W, [table(A), gripper(30)], S1),
    view_svg(W, [table(A), gripper(30)], S2),
    S1 == S2.

test(not_a_world, [error(type_error(world, nothing))]) :-
    view_svg(nothing, [], _).

test(bad_option, [error(domain_error(view_option, colour(red)))]) :-
    scene_world_(W),
    view_svg(W, [colour(red)], _).

test(bad_gripper, [error(type_error(number, wide))]) :-
    scene_world_(W),
    view_svg(W, [gripper(wide)], _).

test(bad_ghost, [error(type_error(ghost_pose, here))]) :-
    scene_world_(W),
    view_svg(W, [ghosts([here])], _).

:- end_tests(view_svg).

:- begin_tests(view_graph).

test(arcs_of_the_world_listing_with_flags) :-
    scene_world_(W),
    view_graph_svg(W, SVG),
    svg_dom_(SVG, DOM),
    findall(F-T-Fl, ( xpath(DOM, //g(@class=arc), A),
                      xpath_chk(A, /self(@'data-from'), F),
                      xpath_chk(A, /self(@'data-to'), T),
                      xpath_chk(A, /self(@'data-flags'), Fl) ), Arcs),
    memberchk('W.pallet'-pallet-'fixed unfixed', Arcs),
    memberchk('W.plate'-plate-'fixed fixed', Arcs),
    memberchk(bolt1-'pallet.slot1'-'unfixed fixed', Arcs),
    memberchk('W.disk'-disk-'fixed unfixed', Arcs),
    \+ memberchk(_-'t6'-_, Arcs).

test(an_affixment_shows) :-
    scene_world_(W0),
    world_affix(W0, node(gripper, gripper), node(grasp_point, disk), W),
    view_graph_svg(W, SVG),
    svg_dom_(SVG, DOM),
    xpath_chk(DOM, //g(@'data-from'=gripper, @'data-to'='disk.grasp_point',
                       @'data-flags'='fixed unfixed'), _).

:- end_tests(view_graph).

:- begin_tests(view_camera).

test(blobs_named_or_unknown) :-
    scene_world_(W),
    view_camera_svg(W, shot(2, [object(1, 'DISK', 167.7, 80, -57.89),
                                object(2, 'UNKNOWN', 300, 50, 10)]), SVG),
    svg_dom_(SVG, DOM),
    findall(N, xpath(DOM, //g(@class=blob, @'data-name'=N), _), Ns),
    Ns == ['DISK', 'UNKNOWN'],
    xpath_chk(DOM, //g(@'data-name'='DISK')/circle, C),
    attr_num_(C, cx, CX), near_(CX, 167.7, 0.06),
    attr_num_(C, cy, CY), near_(CY, 80, 0.06),
    % the arrow points along the reported angle
    xpath_chk(DOM, //g(@'data-name'='DISK')/line, L),
    attr_num_(L, x1, X1), attr_num_(L, y1, Y1),
    attr_num_(L, x2, X2), attr_num_(L, y2, Y2),
    A is atan2(Y2 - Y1, X2 - X1) * 180 / pi,
    near_(A, -57.89, 0.5).

test(unknown_camera, [error(tskmstr(unknown_camera(9)), _)]) :-
    scene_world_(W),
    view_camera_svg(W, shot(9, []), _).

:- end_tests(view_camera).

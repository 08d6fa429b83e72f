/*  VISYS orientation methods (thesis 4.2.3): HOLE, PRAX, MAX, MIN and
    SYMM, the modified circle method of equations 4.1 to 4.12, on the
    demo cell's silhouettes rendered every 5 degrees at the demo camera's
    1.25 mm a pixel.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../vision/vision').
:- use_module('../../prolog/world/cell').

:- begin_tests(vision_orient).

scale_(1.25).

silhouette_(Type, S) :-
    cell_load(tskmstr(cells/demo), Cell),
    once(cell_part_type(Cell, Type, Props)),
    memberchk(silhouette(S), Props).

% The blob of Silhouette placed at (X, Y) mm, turned Deg.
placed_blob_(Silhouette, X, Y, Deg, Options, Blob) :-
    scale_(Sc),
    vision_silhouette_shapes(Silhouette, place(X, Y, Deg), Sc, Shapes),
    setup_call_cleanup(
        vision_render_image(512, 128, Shapes, I, []),
        vision_blobs(I, [Blob],
                     [calibration(calibration(Sc, Sc, -0.5, -0.5))|Options]),
        vision_image_close(I)).

% A - B folded into (-Period/2, Period/2]
diff_(A, B, Period, D) :-
    D0 is A - B,
    D1 is D0 - Period*round(D0/Period),
    D = D1.

method_error_(Type, Method, Options, Expected, Period, Deg, Err) :-
    silhouette_(Type, S),
    X is 320.3 + Deg / 50,           % a different sub-pixel offset
    Y is 80.2 - Deg / 70,            % at each angle
    placed_blob_(S, X, Y, Deg, Options, B),
    get_dict(Method, B.orientations, A),
    assertion(number(A)),
    E is Deg + Expected,
    diff_(A, E, Period, Err).

% The disk's off-centre hole: HOLE gives the part's x axis.
test(hole_method_disk_within_1_degree, [forall(between(0, 71, I))]) :-
    D is I * 5,
    method_error_(disk, hole, [], 0, 360, D, Err),
    assertion(abs(Err) =< 1).

% The T section: its stem is along the part's -y axis, the direction
% SYMM finds with a circle (k = 3) that only the stem's end leaves.
test(symm_method_t_section_within_1_degree, [forall(between(0, 71, I))]) :-
    D is I * 5,
    method_error_(t_section, symm, [symm(3.0, 0.05)], -90, 360, D, Err),
    assertion(abs(Err) =< 1).

% PRAX on the T section: the third moment picks theta or theta + 180.
test(prax_resolved_by_third_moment, [forall(between(0, 71, I))]) :-
    D is I * 5,
    method_error_(t_section, prax, [], -90, 360, D, Err),
    assertion(abs(Err) =< 1).

% PRAX on a rectangle (the plate and the pallet do not fit the frame at
% every angle): right modulo 180, the documented ambiguity.
test(prax_rectangle_modulo_180, [forall(between(0, 71, I))]) :-
    D is I * 5,
    placed_blob_([rect(0, 0, 100, 40, 0)], 320, 80, D, [], B),
    assertion(B.touches_border == false),
    diff_(B.orientations.prax, D, 180, Err),
    assertion(abs(Err) =< 1).

% The radius methods rest on one boundary pixel, so their error is about
% a pixel seen from the centroid: atan(1/47) = 1.2 degrees at the tip
% below, atan(0.5/8) = 3.6 degrees at the bottom of the notch.
%
% MAX on a tag with one pointed end (the bolt's hexagon head, 15 pixels
% across, is too small for a radius method: its corners stand out from
% its flats by one pixel).
test(max_radius_finds_the_point, [forall(between(0, 71, I))]) :-
    D is I * 5,
    S = [polygon([-40-(-20), 20-(-20), 60-0, 20-20, -40-20])],
    placed_blob_(S, 320.3, 80.1, D, [], B),
    diff_(B.orientations.max, D, 360, Err),
    assertion(abs(Err) =< 1.5).

% MIN on a rectangle with a notch in one side.
test(min_radius_finds_the_notch, [forall(between(0, 35, I))]) :-
    D is I * 10,
    S = [polygon([-40-(-20), 40-(-20), 40-20, 5-20, 0-10, -5-20, -40-20])],
    placed_blob_(S, 320, 80, D, [], B),
    diff_(B.orientations.min, D + 90, 360, Err),
    assertion(abs(Err) =< 4).

test(round_disk_has_no_direction, [[P, Sy, H] == [none, none, none]]) :-
    placed_blob_([circle(0, 0, 40)], 320, 80, 0, [], B),
    O = B.orientations,
    P = O.prax,
    Sy = O.symm,
    H = O.hole.

% Three holes in a row: their sum is zero, so HOLE takes the hole with
% the largest first moment, one of the two outer ones.
test(hole_method_symmetric_holes_takes_an_outer_hole) :-
    silhouette_(plate, S),
    placed_blob_(S, 320, 80, 20, [], B),
    diff_(B.orientations.hole, 20, 180, Err),
    assertion(abs(Err) =< 1).

% The orientation of a blob without a library is PRAX's.
test(orientation_defaults_to_prax, [A == P]) :-
    silhouette_(t_section, S),
    placed_blob_(S, 320, 80, 30, [], B),
    A = B.orientation,
    P = B.orientations.prax.

% 4.11: segments of tau_j at or below the lower bound are left out; a
% bound above 2 pi leaves none, so SYMM gives no direction.
test(symm_lower_bound_on_segment_size, [[A, None] == [number, none]]) :-
    silhouette_(t_section, S),
    placed_blob_(S, 320, 80, 30, [symm(3.0, 0.05)], B1),
    placed_blob_(S, 320, 80, 30, [symm(3.0, 7.0)], B2),
    (   number(B1.orientations.symm)
    ->  A = number
    ;   A = B1.orientations.symm
    ),
    None = B2.orientations.symm.

test(symm_k_must_be_positive, [error(domain_error(positive_number, 0))]) :-
    placed_blob_([circle(0, 0, 40)], 320, 80, 0, [symm(0, 0.05)], _).

:- end_tests(vision_orient).

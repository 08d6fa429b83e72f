/*  VISYS descriptors (appendix B) and the run-length connectivity
    analysis, cross-checked against OpenCV's connectedComponentsWithStats
    and findContours.
*/
:- use_module(library(plunit)).
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module('../../vision/vision').

:- begin_tests(vision_features).

blobs_(W, H, Shapes, Options, Blobs) :-
    setup_call_cleanup(vision_render_image(W, H, Shapes, I, []),
                       vision_blobs(I, Blobs, Options),
                       vision_image_close(I)).

% Mine and OpenCV's, as sorted lists of Key-Detail where Key is
% Area-Holes-round(Cx*1000)-round(Cy*1000) and Detail is
% Moments-HoleKeys-Chain: the central moments [Mu20, ..., Mu03], the
% sorted hole(Area, round(Cx*1000), round(Cy*1000)) and [Nx, Ny, Nd].
both_(Shapes, Options, Mine, Theirs) :-
    both_(Shapes, [], Options, Mine, Theirs).

both_(Shapes, RenderOptions, Options, Mine, Theirs) :-
    setup_call_cleanup(
        vision_render_image(320, 200, Shapes, I, RenderOptions),
        ( vision_blobs(I, Blobs, Options),
          vision_reference(I, Refs, Options) ),
        vision_image_close(I)),
    maplist(mine_key_, Blobs, M0),
    msort(M0, Mine),
    maplist(ref_key_, Refs, T0),
    msort(T0, Theirs).

mine_key_(B, (A-Hs-X-Y)-(Ms-HKs-Chain)) :-
    A is round(B.area),
    Hs = B.holes,
    [X0, Y0] = B.pixel_centroid,
    X is round(X0*1000),
    Y is round(Y0*1000),
    M = B.moments,
    Ms = [M.mu20, M.mu02, M.mu11, M.mu30, M.mu21, M.mu12, M.mu03],
    maplist([hole{area:HA0, centroid:[HX0, HY0]}, hole(HA, HX, HY)]>>
                ( HA is round(HA0), HX is round(HX0*1000),
                  HY is round(HY0*1000) ),
            B.hole_list, HK0),
    msort(HK0, HKs),
    Chain = B.chain.

ref_key_(ref(A, X0, Y0, Hs, Ms, Holes, Chain), (A-Hs-X-Y)-(Ms-HKs-Chain)) :-
    X is round(X0*1000),
    Y is round(Y0*1000),
    maplist([hole(HA0, HX0, HY0), hole(HA, HX, HY)]>>
                ( HA is round(HA0), HX is round(HX0*1000),
                  HY is round(HY0*1000) ),
            Holes, HK0),
    msort(HK0, HKs).

% The same objects (area, holes, centroid), and per object the same
% central moments to third order (sums of large numbers: to 1e-6
% relative), the same holes (area and centroid) and the same boundary
% step counts Nx, Ny, Nd (our Moore trace against findContours).
agree_with_opencv_(Mine, Theirs) :-
    pairs_keys_values(Mine, MK, MD),
    pairs_keys_values(Theirs, TK, TD),
    assertion(MK == TK),
    maplist(details_agree_, MD, TD).

details_agree_(Ms-HKs-Chain, Ts-THKs-TChain) :-
    assertion(HKs == THKs),
    assertion(Chain == TChain),
    maplist([M, T]>>assertion(abs(M - T) =< 1e-6*(1 + abs(T))), Ms, Ts).

random_shape_(S) :-
    random_member(K, [circle, rect, poly, hole_circle, hole_rect]),
    random_between(0, 320, X),
    random_between(0, 200, Y),
    random_between(2, 40, R),
    random_between(0, 179, D),
    (   K == circle
    ->  S = circle(X, Y, R)
    ;   K == rect
    ->  R2 is R / 2, S = rect(X, Y, R, R2, D)
    ;   K == poly
    ->  X1 is X + R, Y1 is Y + R // 2, X2 is X - R // 3, Y2 is Y + R,
        S = polygon([X-Y, X1-Y1, X2-Y2])
    ;   K == hole_circle
    ->  R3 is R / 2, S = hole(circle(X, Y, R3))
    ;   R3 is R / 2, S = hole(rect(X, Y, R, R3, D))
    ).

random_scene_(Seed, Shapes) :-
    set_random(seed(Seed)),
    length(Shapes, 60),
    maplist(random_shape_, Shapes).

test(random_scenes_agree_with_opencv, [forall(between(1, 12, Seed))]) :-
    random_scene_(Seed, Shapes),
    both_(Shapes, [clean(0)], Mine, Theirs),
    agree_with_opencv_(Mine, Theirs).

test(noisy_scene_after_cleaning_agrees_with_opencv) :-
    random_scene_(99, Shapes),
    both_(Shapes, [noise(0.02), seed(3)], [clean(1)], Mine, Theirs),
    agree_with_opencv_(Mine, Theirs).

% Nesting checked against findContours' hierarchy per object: rings in
% the holes of rings, and objects with several holes inside a hole.
test(nested_holes_agree_with_opencv,
     [forall(member(Shapes,
                    [ [ circle(160, 100, 95), hole(circle(160, 100, 80)),
                        circle(160, 100, 60), hole(circle(160, 100, 45)),
                        circle(160, 100, 30), hole(circle(160, 100, 15)),
                        circle(160, 100, 6) ],
                      [ rect(160, 100, 300, 180, 0),
                        hole(rect(160, 100, 280, 160, 0)),
                        rect(100, 100, 120, 120, 10),
                        hole(circle(70, 100, 20)), hole(circle(130, 100, 20)),
                        circle(70, 100, 8), rect(240, 100, 50, 50, 0),
                        hole(rect(240, 100, 30, 30, 0)),
                        circle(240, 100, 10), hole(circle(240, 100, 4)) ]
                    ]))]) :-
    both_(Shapes, [clean(0)], Mine, Theirs),
    agree_with_opencv_(Mine, Theirs),
    length(Mine, N),
    assertion(N >= 4).

% A ring inside the hole of a ring: each has one hole; the hole of the
% outer ring is not counted again for the inner one.
test(holes_inside_holes_counted_per_object, [Holes == [1, 1]]) :-
    blobs_(200, 200, [circle(100, 100, 90), hole(circle(100, 100, 70)),
                      circle(100, 100, 50), hole(circle(100, 100, 30))],
           [clean(0)], Blobs),
    maplist([B, H]>>get_dict(holes, B, H), Blobs, Holes).

test(three_levels_of_nesting, [Holes == [1, 2, 0, 0]]) :-
    blobs_(200, 200, [rect(100, 100, 180, 180, 0),
                      hole(rect(100, 100, 160, 160, 0)),
                      rect(100, 100, 140, 140, 0),
                      hole(rect(65, 100, 50, 50, 0)),
                      hole(rect(135, 100, 50, 50, 0)),
                      circle(65, 100, 10), circle(135, 100, 10)],
           [clean(0)], Blobs),
    maplist([B, H]>>get_dict(holes, B, H), Blobs, Holes).

% 8-connected objects, 4-connected holes: two squares touching at a corner
% are one object, and the background pixels meeting diagonally inside a
% diamond do not leak out.
test(diagonal_touch_is_one_object, [N == 1]) :-
    blobs_(40, 40, [rect(10, 10, 10, 10, 0), rect(20, 20, 10, 10, 0)],
           [clean(0)], Blobs),
    length(Blobs, N).

test(hole_area_and_centroid, [HA-HC == 100.0-[40.5, 30.5]]) :-
    blobs_(100, 60, [rect(50.5, 30.5, 60, 40, 0),
                     hole(rect(40.5, 30.5, 10, 10, 0))], [clean(0)], [B]),
    [hole{area:HA, centroid:HC}] = B.hole_list.

test(border_object_flagged, [Flags == [true, false]]) :-
    blobs_(100, 60, [circle(0, 30, 10), circle(60, 30, 10)], [], Blobs),
    maplist([B, F]>>get_dict(touches_border, B, F), Blobs, Flags).

test(empty_frame_has_no_blobs, [Blobs == []]) :-
    blobs_(512, 128, [], [], Blobs).

test(all_white_frame_is_one_border_blob, [[A, T, H] == [65536.0, true, 0]]) :-
    blobs_(512, 128, [rect(255.5, 63.5, 512, 128, 0)], [], [B]),
    A = B.area, T = B.touches_border, H = B.holes.

test(specks_without_cleaning_many_blobs_no_crash) :-
    setup_call_cleanup(
        vision_render_image(512, 128, [], I, [noise(0.3), seed(5)]),
        ( vision_blobs(I, Raw, [clean(0)]),
          vision_blobs(I, Clean, [clean(1)]) ),
        vision_image_close(I)),
    length(Raw, NR),
    length(Clean, NC),
    assertion(NR > 1000),
    assertion(NC < NR).

test(isolated_specks_removed_by_shrink_grow, [N == 1]) :-
    setup_call_cleanup(
        vision_render_image(200, 100, [circle(100, 50, 20)], I,
                            [noise(0.002), seed(11)]),
        vision_blobs(I, Blobs, [clean(1)]),
        vision_image_close(I)),
    length(Blobs, N).

% Shrinking works from the image edge too: a speck on the edge vanishes,
% an object touching the edge keeps touching it.
test(shrink_from_image_edge, [[N, T] == [1, true]]) :-
    blobs_(100, 60, [rect(0.5, 10, 2, 2, 0), rect(10, 40, 20, 20, 0)],
           [clean(1)], Blobs),
    length(Blobs, N),
    Blobs = [B], T = B.touches_border.

% Synthetic objects every 5 degrees.  Each boundary pixel is in or out
% as a whole, so the area is right within half the boundary ring (P/2;
% in practice far less) and the centroid within half a pixel (an
% axis-aligned edge snaps to the grid all at once; at other angles the
% errors average out, within a tenth of a pixel).
test(rotated_rect_area_and_centroid, [forall(between(0, 71, I))]) :-
    D is I * 5,
    blobs_(200, 120, [rect(100.3, 60.2, 80, 40, D)], [clean(0)], [B]),
    assertion(abs(B.area - 3200) =< 240/2),
    [X, Y] = B.pixel_centroid,
    (   D mod 90 =:= 0
    ->  Tol = 0.5
    ;   Tol = 0.1
    ),
    assertion(abs(X - 100.3) =< Tol),
    assertion(abs(Y - 60.2) =< Tol).

test(rotated_disk_with_hole_every_5_degrees, [forall(between(0, 71, I))]) :-
    D is I * 5,
    A is D * pi / 180,
    HX is 100.3 + 20*cos(A),
    HY is 60.2 + 20*sin(A),
    blobs_(200, 120, [circle(100.3, 60.2, 40), hole(circle(HX, HY, 6))],
           [clean(0)], [B]),
    assertion(B.holes == 1),
    Exact is pi*(40*40 - 6*6),
    assertion(abs(B.area - Exact) =< 2*pi*(40+6)/2),
    [hole{area:HA, centroid:[X, Y]}] = B.hole_list,
    assertion(abs(HA - pi*36) =< 2*pi*6/2),
    assertion(abs(X - HX) =< 0.5),
    assertion(abs(Y - HY) =< 0.5).

% I1 of a disk is 1/(2 pi); the density of a disk is 1, of a square
% sqrt(3/pi).
test(disk_invariant_and_density) :-
    blobs_(200, 200, [circle(100, 100, 60)], [], [B]),
    assertion(abs(B.'I1' - 1/(2*pi)) < 0.002),
    assertion(abs(B.density - 1) < 0.01).

% A W x H rectangle of pixels: mu20 = A (W^2 - 1)/12, mu02 = A (H^2 - 1)/12,
% mu11 and the third moments 0.
test(central_moments_of_a_rectangle,
     [M == moments{mu20:106600.0, mu02:26600.0, mu11:0.0, mu30:0.0,
                   mu21:0.0, mu12:0.0, mu03:0.0}]) :-
    blobs_(200, 200, [rect(100.5, 100.5, 40, 20, 0)], [clean(0)], [B]),
    M0 = B.moments,
    dict_pairs(M0, T, P0),
    maplist([K-V0, K-V]>>(V is round(V0*1000)/1000.0), P0, P),
    dict_pairs(M, T, P).

test(square_density) :-
    blobs_(200, 200, [rect(100.5, 100.5, 100, 100, 0)], [], [B]),
    assertion(abs(B.density - sqrt(3/pi)) < 0.01).

test(i1_invariant_under_rotation_and_scale) :-
    blobs_(300, 300, [rect(150, 150, 120, 40, 0)], [], [B1]),
    blobs_(300, 300, [rect(150, 150, 240, 80, 33)], [], [B2]),
    assertion(abs(B1.'I1' - B2.'I1') < 0.005 * B1.'I1').

% The raw chain counts of appendix B make a digital circle's S1 about
% 1.1 (8-chain lengths are biased); the corrected weighting brings it
% within 2% of 1.
test(compactness_raw_biased_corrected_near_one) :-
    blobs_(200, 200, [circle(100.2, 100.4, 50)], [perimeter(raw)], [Raw]),
    blobs_(200, 200, [circle(100.2, 100.4, 50)], [perimeter(corrected)], [C]),
    assertion(Raw.'S1' > 1.04),
    assertion(abs(C.'S1' - 1) < 0.02),
    assertion(abs(C.groover - 4*pi) < 0.02*4*pi).

% The corrected weighting on a ring: the hole's boundary is traced on
% the object's pixels, half a pixel outside the hole's true edge, so it
% takes pi off per hole; the total is within 1% of 2 pi (R + r) (it
% would be 1.5% long without that term), the raw count 5% long.
test(corrected_perimeter_of_a_ring) :-
    Shapes = [circle(100.2, 100.4, 20), hole(circle(100.3, 100.1, 10))],
    blobs_(200, 200, Shapes, [perimeter(raw)], [Raw]),
    blobs_(200, 200, Shapes, [perimeter(corrected)], [C]),
    Exact is 2*pi*(20 + 10),
    assertion(Raw.perimeter > 1.04*Exact),
    assertion(abs(C.perimeter - Exact) < 0.01*Exact).

test(perimeter_of_square_from_chain_counts,
     [[P, Chain] == [396.0, [198.0, 198.0, 0.0]]]) :-
    blobs_(200, 200, [rect(100.5, 100.5, 100, 100, 0)],
           [clean(0), perimeter(raw)], [B]),
    P = B.perimeter,
    Chain = B.chain.

test(hole_boundary_counted_in_perimeter) :-
    blobs_(200, 200, [rect(100.5, 100.5, 100, 100, 0)], [perimeter(raw)],
           [B1]),
    blobs_(200, 200, [rect(100.5, 100.5, 100, 100, 0),
                      hole(rect(100.5, 100.5, 20, 20, 0))],
           [perimeter(raw)], [B2]),
    % the trace joins the centres of the 'on' pixels around the hole,
    % cutting each corner: 4 sides of 19 steps and 4 diagonals
    assertion(abs(B2.perimeter - B1.perimeter - (4*19 + 4*sqrt(2))) < 1e-9).

% The bounding box in pixels: [Xmin, Ymin, Xmax, Ymax], pixel centres
% 21 .. 80 and 11 .. 50 of a 60 x 40 rectangle centred at (50.5, 30.5),
% also under a calibration.
test(bounding_box_in_pixels, [Boxes == [Box, Box]]) :-
    Box = [21.0, 11.0, 80.0, 50.0],
    Shapes = [rect(50.5, 30.5, 60, 40, 0)],
    blobs_(100, 60, Shapes, [clean(0)], [B1]),
    blobs_(100, 60, Shapes,
           [clean(0), calibration(calibration(0.5, 0.25, 3, 4))], [B2]),
    Boxes = [B1.bbox, B2.bbox].

% B.3.3: Perimeter = Sx Nx + Sy Ny + sqrt(Sx^2 + Sy^2) Nd, with pixels
% of 0.5 x 0.25 mm, on a disk (all three counts non-zero).
test(perimeter_scaled_by_pixel_size) :-
    Shapes = [circle(50.3, 30.1, 20)],
    blobs_(100, 60, Shapes, [perimeter(raw)], [B1]),
    blobs_(100, 60, Shapes, [perimeter(raw),
                             calibration(calibration(0.5, 0.25, 0, 0))],
           [B2]),
    assertion(B1.chain == B2.chain),
    [Nx, Ny, Nd] = B2.chain,
    assertion(Nx > 0), assertion(Ny > 0), assertion(Nd > 0),
    assertion(abs(B1.perimeter - (Nx + Ny + sqrt(2)*Nd)) < 1e-9),
    assertion(abs(B2.perimeter - (0.5*Nx + 0.25*Ny + sqrt(0.3125)*Nd))
              < 1e-9),
    assertion(abs(B2.area - B1.area*0.125) < 1e-9).

test(calibration_scales_and_moves, [[A, X, Y] == [50.0, 25.25, 10.0]]) :-
    blobs_(100, 60, [rect(50.5, 20.5, 20, 20, 0)],
           [calibration(calibration(0.5, 0.25, 0, -19.5))], [B]),
    A = B.area,
    [X, Y] = B.centroid.

test(grey_threshold, [N == 1]) :-
    setup_call_cleanup(
        vision_render_image(100, 60, [circle(50, 30, 10)], I,
                            [foreground(140), background(100)]),
        vision_blobs(I, Blobs, [threshold(120)]),
        vision_image_close(I)),
    length(Blobs, N).

test(invert_for_dark_objects, [N == 2]) :-
    setup_call_cleanup(
        vision_render_image(100, 60, [circle(25, 30, 10), circle(75, 30, 10)],
                            I, [foreground(20), background(230)]),
        vision_blobs(I, Blobs, [invert(true)]),
        vision_image_close(I)),
    length(Blobs, N).

test(otsu_threshold, [N == 1]) :-
    setup_call_cleanup(
        vision_render_image(100, 60, [circle(50, 30, 10)], I,
                            [foreground(90), background(60)]),
        vision_blobs(I, Blobs, [threshold(otsu)]),
        vision_image_close(I)),
    length(Blobs, N).

test(min_area_drops_small_blobs, [N == 1]) :-
    blobs_(100, 60, [circle(20, 30, 2), circle(70, 30, 10)],
           [clean(0), min_area(20)], Blobs),
    length(Blobs, N).

test(bad_threshold, [error(type_error(_, high))]) :-
    blobs_(10, 10, [], [threshold(high)], _).

test(bad_calibration, [error(domain_error(positive_number, 0))]) :-
    blobs_(10, 10, [], [calibration(calibration(0, 1, 0, 0))], _).

test(not_an_image, [error(type_error(vision_image, foo))]) :-
    vision_blobs(foo, _, []).

test(missing_file, [error(existence_error(file, '/no/such.pgm'))]) :-
    vision_image_read('/no/such.pgm', _).

test(unreadable_file,
     [error(tskmstr(native(vision4pl, imread, D)))]) :-
    tmp_file(notimage, F),
    format(string(D), "~w: not an image OpenCV can read", [F]),
    setup_call_cleanup(
        open(F, write, S), format(S, "not an image~n", []), close(S)),
    call_cleanup(vision_image_read(F, _), delete_file(F)).

:- end_tests(vision_features).

:- begin_tests(vision_calibration).

% Three disks at known camera positions (the demo camera's 1.25 mm a
% pixel, origin at the image corner): the fit recovers the calibration.
test(calibrate_from_targets) :-
    Targets = [100.0-50.0, 400.0-100.0, 250.0-140.0],
    maplist([X-Y, circle(U, V, 8)]>>( U is X/1.25 - 0.5, V is Y/1.25 - 0.5 ),
            Targets, Shapes),
    setup_call_cleanup(
        vision_render_image(512, 128, Shapes, I, []),
        ( vision_blobs(I, Blobs, []),
          maplist([B, T]>>( get_dict(pixel_centroid, B, [U, V]),
                            once(( member(T, Targets), T = X-Y,
                                   abs(X/1.25 - 0.5 - U) < 1,
                                   abs(Y/1.25 - 0.5 - V) < 1 )) ),
                  Blobs, Ordered),
          vision_calibrate(I, Ordered, calibration(Sx, Sy, U0, V0, D), []) ),
        vision_image_close(I)),
    assertion(abs(Sx - 1.25) < 0.005),
    assertion(abs(Sy - 1.25) < 0.005),
    assertion(abs(U0 + 0.5) < 0.2),
    assertion(abs(V0 + 0.5) < 0.2),
    assertion(abs(D) < 0.2).

% A camera turned 10 degrees in the image plane, 0.8 x 1.1 mm pixels,
% its origin at pixel (40, 20): the fit finds all five, and with that
% calibration a part's position and angle come out in camera terms.
test(calibrate_turned_camera) :-
    Cal = calibration(0.8, 1.1, 40, 20, 10),
    Targets = [20.0-10.0, 200.0-30.0, 90.0-100.0, 250.0-120.0],
    maplist(camera_pixel_(Cal), Targets, Pixels),
    maplist([U-V, circle(U, V, 6)]>>true, Pixels, Shapes),
    setup_call_cleanup(
        vision_render_image(512, 200, Shapes, I, []),
        ( vision_blobs(I, Blobs, []),
          maplist([B, T]>>( get_dict(pixel_centroid, B, [U, V]),
                            once(( nth1(K, Pixels, PU-PV),
                                   abs(PU - U) < 1, abs(PV - V) < 1,
                                   nth1(K, Targets, T) )) ),
                  Blobs, Ordered),
          vision_calibrate(I, Ordered, Fit, []) ),
        vision_image_close(I)),
    Fit = calibration(Sx, Sy, U0, V0, Deg),
    assertion(abs(Sx - 0.8) < 0.01),
    assertion(abs(Sy - 1.1) < 0.01),
    assertion(abs(U0 - 40) < 0.5),
    assertion(abs(V0 - 20) < 0.5),
    assertion(abs(Deg - 10) < 0.2).

test(turned_calibration_turns_positions_and_angles) :-
    Cal = calibration(1.0, 1.0, 0, 0, 30),
    setup_call_cleanup(
        vision_render_image(200, 100, [rect(100, 50, 60, 20, 0)], I, []),
        vision_blobs(I, [B], [calibration(Cal)]),
        vision_image_close(I)),
    [X, Y] = B.centroid,
    [U, V] = B.pixel_centroid,
    assertion(abs(X - (U*cos(pi/6) - V*sin(pi/6))) < 1e-9),
    assertion(abs(Y - (U*sin(pi/6) + V*cos(pi/6))) < 1e-9),
    assertion(abs(B.orientations.prax - 30) < 0.5).

% pixel of camera point X-Y: (x, y) = (U0, V0) + S^-1 Rot(-Deg) (X, Y)
camera_pixel_(calibration(Sx, Sy, U0, V0, Deg), X-Y, U-V) :-
    A is -Deg * pi / 180,
    U is U0 + (X*cos(A) - Y*sin(A)) / Sx,
    V is V0 + (X*sin(A) + Y*cos(A)) / Sy.

test(calibrate_needs_a_blob_per_target,
     [error(domain_error(vision_targets, [1-1, 2-2, 3-1]))]) :-
    setup_call_cleanup(
        vision_render_image(100, 100, [circle(50, 50, 5)], I, []),
        vision_calibrate(I, [1-1, 2-2, 3-1], _, []),
        vision_image_close(I)).

test(calibrate_targets_on_a_line,
     [error(domain_error(vision_targets, _))]) :-
    setup_call_cleanup(
        vision_render_image(100, 100, [circle(20, 20, 5), circle(50, 50, 5),
                                       circle(80, 80, 5)], I, []),
        vision_calibrate(I, [1-1, 2-2, 3-3], _, []),
        vision_image_close(I)).

% The sources: a file for every camera, a directory of camN.pgm or
% camN.png frames as the simulated cell writes them.
grab_dir_(Dir) :-
    tmp_file(grab, Dir),
    make_directory(Dir),
    directory_file_path(Dir, 'cam1.pgm', F1),
    vision_render(60, 40, [circle(30, 20, 5)], F1),
    directory_file_path(Dir, 'cam2.png', F2),
    vision_render(80, 40, [circle(20, 20, 5), circle(60, 20, 5)], F2).

grab_count_(Source, Camera, W-N) :-
    setup_call_cleanup(vision_grab(Source, Camera, 100, I),
                       ( vision_image_size(I, W, _),
                         vision_blobs(I, Bs, []) ),
                       vision_image_close(I)),
    length(Bs, N).

test(grab_from_file_and_dir,
     [ setup(grab_dir_(D)), cleanup(delete_directory_and_contents(D)),
       [F, C1, C2] == [60-1, 60-1, 80-2] ]) :-
    directory_file_path(D, 'cam1.pgm', F1),
    grab_count_(file(F1), 2, F),
    grab_count_(dir(D), 1, C1),
    grab_count_(dir(D), 2, C2).

test(grab_from_missing_device,
     [error(tskmstr(camera_failed(device(97), 1)))]) :-
    vision_grab(device(97), 1, 100, _).

test(grab_from_dir_without_frame,
     [error(tskmstr(camera_failed(dir('/nonexistent'), 2)))]) :-
    vision_grab(dir('/nonexistent'), 2, 100, _).

test(grab_bad_source, [error(domain_error(vision_source, camera))]) :-
    vision_grab(camera, 1, 100, _).

test(image_too_big, [error(domain_error(vision_image_size, _))]) :-
    vision_render_image(100000, 100000, [], _, []).

:- end_tests(vision_calibration).

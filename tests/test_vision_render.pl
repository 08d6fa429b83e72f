/*  vision_render/4,5: the binary frames the tests and the simulated
    camera are made of.
*/
:- use_module(library(plunit)).
:- use_module('../vision/vision').

:- begin_tests(vision_render).

tmp_file_(Ext, File) :-
    tmp_file(vision_render, Base),
    file_name_extension(Base, Ext, File).

frame_blobs_(W, H, Shapes, Blobs) :-
    tmp_file_(pgm, File),
    setup_call_cleanup(
        vision_render(W, H, Shapes, File),
        setup_call_cleanup(vision_image_read(File, I),
                           vision_blobs(I, Blobs, [clean(0)]),
                           vision_image_close(I)),
        delete_file(File)).

test(writes_pgm_of_the_given_size,
     [ setup(tmp_file_(pgm, File)), cleanup(delete_file(File)),
       W-H == 120-40 ]) :-
    vision_render(120, 40, [circle(60, 20, 10)], File),
    setup_call_cleanup(vision_image_read(File, I),
                       vision_image_size(I, W, H),
                       vision_image_close(I)).

test(writes_png_by_extension,
     [ setup(tmp_file_(png, File)), cleanup(delete_file(File)),
       W == 50 ]) :-
    vision_render(50, 30, [rect(25, 15, 10, 6, 0)], File),
    setup_call_cleanup(vision_image_read(File, I),
                       vision_image_size(I, W, _),
                       vision_image_close(I)).

% An axis-aligned rectangle on pixel boundaries covers exactly W*H pixels
% centred where asked.
test(rect_area_and_centre_exact, [A-C == 200.0-[30.5, 20.5]]) :-
    frame_blobs_(80, 40, [rect(30.5, 20.5, 20, 10, 0)], [B]),
    A = B.area,
    C = B.centroid.

% A digital disk of radius 20 has about pi r^2 pixels (within the
% boundary ring, 2 pi r).
test(circle_area_near_pi_r_squared) :-
    frame_blobs_(100, 60, [circle(50, 30, 20)], [B]),
    abs(B.area - pi*400) < 2*pi*20*0.5.

test(hole_is_cut_out, [Holes-Area == 1-300.0]) :-
    frame_blobs_(80, 40, [rect(30.5, 20.5, 20, 20, 0),
                          hole(rect(30.5, 20.5, 10, 10, 0))], [B]),
    Holes = B.holes,
    Area = B.area.

test(polygon_triangle, [Holes == 0]) :-
    frame_blobs_(80, 60, [polygon([10-10, 60-10, 10-50])], [B]),
    Holes = B.holes,
    abs(B.area - 1000) < 60.

test(shapes_drawn_in_order_object_inside_hole, [N == 2]) :-
    frame_blobs_(80, 60, [circle(40, 30, 25), hole(circle(40, 30, 15)),
                          circle(40, 30, 5)], Blobs),
    length(Blobs, N).

% A part on a pallet: the nut's bore shows the pallet below, so the
% group's hole cuts only the group.
test(group_holes_cut_only_the_group, [Holes-Area == 0-1200.0]) :-
    frame_blobs_(80, 60, [rect(40.5, 30.5, 40, 30, 0),
                          group([rect(40.5, 30.5, 10, 10, 0),
                                 hole(rect(40.5, 30.5, 4, 4, 0))])],
                 [B]),
    Holes = B.holes,
    Area = B.area.

test(group_alone_has_its_hole, [Holes-Area == 1-84.0]) :-
    frame_blobs_(80, 60, [group([rect(40.5, 30.5, 10, 10, 0),
                                 hole(rect(40.5, 30.5, 4, 4, 0))])],
                 [B]),
    Holes = B.holes,
    Area = B.area.

test(hole_of_a_group_is_an_error,
     [error(type_error(vision_shape, hole(group([]))))]) :-
    vision_render_image(10, 10, [hole(group([]))], _, []).

test(noise_flips_pixels_reproducibly, [A1 == A2]) :-
    Opts = [noise(0.01), seed(7)],
    noisy_blobs_(Opts, B1),
    noisy_blobs_(Opts, B2),
    length(B1, A1),
    length(B2, A2),
    assertion(A1 > 10).

noisy_blobs_(Opts, Blobs) :-
    setup_call_cleanup(vision_render_image(100, 50, [], I, Opts),
                       vision_blobs(I, Blobs, [clean(0)]),
                       vision_image_close(I)).

test(bad_shape_type_error, [error(type_error(vision_shape, square(1)))]) :-
    vision_render_image(10, 10, [square(1)], _, []).

test(bad_size_type_error, [error(type_error(positive_integer, 0))]) :-
    vision_render_image(0, 10, [], _, []).

test(unwritable_file, [error(tskmstr(unwritable_image(F)))]) :-
    F = '/nonexistent-dir/x.pgm',
    vision_render(10, 10, [], F).

test(closed_image_existence_error,
     [ setup(vision_render_image(10, 10, [], I, [])),
       cleanup(vision_image_close(I)),
       error(existence_error(vision_image, _)) ]) :-
    vision_image_close(I),
    vision_image_size(I, _, _).

% An OpenCV exception (cv::imwrite knows no writer for the extension)
% comes back as a Prolog error, not a crash.
test(opencv_exception_becomes_error,
     [ setup(vision_render_image(10, 10, [], I, [])),
       cleanup(vision_image_close(I)),
       error(tskmstr(vision_failure(_))) ]) :-
    tmp_file_(nosuchformat, File),
    vision_image_write(I, File).

:- end_tests(vision_render).

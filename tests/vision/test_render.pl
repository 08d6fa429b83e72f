/*  vision_render/4,5: the binary frames the tests and the simulated
    camera are made of.
*/
:- use_module(library(plunit)).
:- use_module('../../vision/vision').
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).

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

                 /*******************************
                 *       NATIVE FAILURES        *
                 *******************************/

% Every failure below vision4pl is error(tskmstr(native(vision4pl, What,
% Detail)), _) with prolog/native.pl's words; a closed image, a bad
% argument, is ISO's existence error.

native_(Goal, What, Detail, Text) :-
    catch(Goal, E, true),
    nonvar(E),
    E = error(tskmstr(native(vision4pl, What, Detail)), _),
    words_(E, Text).

% The words print_message/2 prints (translate_message//1, which lives in
% '$messages'), one line.
words_(E, Text) :-
    once('$messages':translate_message(E, Lines, [])),
    with_output_to(string(S),
                   print_message_lines(current_output, '', Lines)),
    once(split_string(S, "", "\n", [Text])).

% A file that exists but holds no image (neither the PGM reader nor
% OpenCV's decoders take it).
test(bad_image_file_is_imread,
     [ setup(tmp_file_(pgm, F)), cleanup(delete_file(F)),
       [W, D, T] == [imread, D0, T0] ]) :-
    setup_call_cleanup(open(F, write, S),
                       format(S, "not an image~n", []),
                       close(S)),
    native_(vision_image_read(F, _), W, D, T),
    format(string(D0), "~w: not an image OpenCV can read", [F]),
    format(string(T0), "vision4pl: imread failed: ~w", [D0]).

% A PGM whose pixels stop short is not taken by the PGM reader; OpenCV
% refuses it too.
test(truncated_pgm_is_imread,
     [ setup(tmp_file_(pgm, F)), cleanup(delete_file(F)), W == imread ]) :-
    setup_call_cleanup(open(F, write, S, [type(binary)]),
                       format(S, "P5\n4 4\n255\n~s", [[1, 2, 3]]),
                       close(S)),
    native_(vision_image_read(F, _), W, _, _).

test(unwritable_pgm_is_imwrite,
     [ [W, D, T] == [imwrite, D0, T0] ]) :-
    F = '/nonexistent-dir/x.pgm',
    native_(vision_render(10, 10, [], F), W, D, T),
    D0 = "/nonexistent-dir/x.pgm: No such file or directory",
    format(string(T0), "vision4pl: imwrite failed: ~w", [D0]).

% The same through OpenCV's PNG writer, which only says false.
test(unwritable_png_is_imwrite,
     [ [W, D] == [imwrite, "/nonexistent-dir/x.png: OpenCV could not \c
                            write it"] ]) :-
    native_(vision_render(10, 10, [], '/nonexistent-dir/x.png'), W, D, _).

% An OpenCV exception (cv::imwrite knows no writer for the extension)
% comes back as a Prolog error, not a crash.
test(opencv_exception_is_opencv,
     [ setup(vision_render_image(10, 10, [], I, [])),
       cleanup(vision_image_close(I)) ]) :-
    tmp_file_(nosuchformat, File),
    native_(vision_image_write(I, File), W, D, T),
    assertion(W == opencv),
    assertion(sub_string(D, 0, _, _, "OpenCV(")),
    assertion(sub_string(D, _, _, _,
                         "could not find a writer for the specified \c
                          extension")),
    assertion(sub_string(T, 0, _, _, "vision4pl: opencv failed: OpenCV(")).

test(closed_image_existence_error,
     [ setup(vision_render_image(10, 10, [], I, [])),
       cleanup(vision_image_close(I)),
       [E, T] == [existence_error(vision_image, I), T0] ]) :-
    vision_image_close(I),
    catch(vision_image_size(I, _, _), error(E, C), true),
    words_(error(E, C), T),
    format(string(T0), "vision:vision_image_size_/3: vision_image `~w' \c
                        does not exist", [I]).

% Every predicate that takes an image refuses a closed one; closing twice
% is allowed, and the closed blob says so.
test(closed_image_refused_everywhere,
     [ setup(vision_render_image(10, 10, [circle(5, 5, 3)], I, [])),
       cleanup(vision_image_close(I)) ]) :-
    vision_image_close(I),
    vision_image_close(I),
    format(string(S), "~w", [I]),
    assertion(sub_string(S, _, _, 0, ",closed)")),
    tmp_file_(pgm, F),
    forall(member(G, [ vision_image_write(I, F),
                       vision_blobs(I, _, []),
                       vision_turn(I, 30, _, [])
                     ]),
           catch(G, error(existence_error(vision_image, I), _), true)),
    assertion(\+ exists_file(F)).

                 /*******************************
                 *          PGM FRAMES          *
                 *******************************/

% vision4pl reads and writes 8-bit binary PGM itself: the bytes are
% OpenCV's (P5, no comment), the pixels those OpenCV decodes from the
% same frame saved as PNG.
test(pgm_bytes_as_opencv_writes_them,
     [ setup(tmp_file_(pgm, F)), cleanup(delete_file(F)),
       Bytes == Expected ]) :-
    vision_render(3, 2, [rect(1, 0.5, 1, 2, 0)], F),
    read_file_to_codes(F, Bytes, [type(binary)]),
    append(`P5\n3 2\n255\n`, [0, 255, 0, 0, 255, 0], Expected).

test(pgm_pixels_as_opencv_decodes_them,
     [ setup((tmp_file_(pgm, P), tmp_file_(png, N))),
       cleanup((delete_file(P), delete_file(N))),
       BP == BN ]) :-
    Shapes = [circle(30, 20, 12), hole(circle(30, 20, 4)),
              rect(70, 20, 20, 10, 30)],
    vision_render_image(100, 40, Shapes, I, [noise(0.05), seed(3)]),
    vision_image_write(I, P),
    vision_image_write(I, N),
    vision_image_close(I),
    image_file_blobs_(P, BP),
    image_file_blobs_(N, BN),
    assertion(BP \== []).

% Header comments and other whitespace; a maxval other than 255 is left
% to OpenCV, which reads it.
test(pgm_header_comments_and_maxval,
     [ setup(tmp_file_(pgm, F)), cleanup(delete_file(F)),
       [W-H, W2-H2] == [2-3, 2-1] ]) :-
    setup_call_cleanup(open(F, write, S, [type(binary)]),
                       format(S, "P5 # a comment\n2\t#more\n 3\r\n255\n~s",
                              [[1, 2, 3, 4, 5, 6]]),
                       close(S)),
    setup_call_cleanup(vision_image_read(F, I), vision_image_size(I, W, H),
                       vision_image_close(I)),
    setup_call_cleanup(open(F, write, S2, [type(binary)]),
                       format(S2, "P5\n2 1\n15\n~s", [[1, 15]]),
                       close(S2)),
    setup_call_cleanup(vision_image_read(F, I2),
                       vision_image_size(I2, W2, H2),
                       vision_image_close(I2)).

image_file_blobs_(File, Blobs) :-
    setup_call_cleanup(vision_image_read(File, I),
                       vision_blobs(I, Blobs, [clean(0)]),
                       vision_image_close(I)).

% Loading vision4pl and reading a PGM frame does not load OpenCV's
% imgcodecs (the start-up cost); a PNG does, when first read.
test(imgcodecs_loaded_only_when_needed,
     [ setup((tmp_file_(pgm, P), tmp_file_(png, N))),
       cleanup((delete_file(P), delete_file(N))),
       Out == "before png: false\nafter png: true\n" ]) :-
    vision_render(20, 10, [circle(10, 5, 3)], P),
    vision_render(20, 10, [circle(10, 5, 3)], N),
    format(atom(Goal),
           "use_module('vision/vision'), \c
            vision_image_read('~w', I), vision_image_close(I), \c
            L = 'libopencv_imgcodecs', \c
            read_file_to_string('/proc/self/maps', M0, []), \c
            ( sub_string(M0, _, _, _, L) -> A = true ; A = false ), \c
            vision_image_read('~w', J), vision_image_close(J), \c
            read_file_to_string('/proc/self/maps', M1, []), \c
            ( sub_string(M1, _, _, _, L) -> B = true ; B = false ), \c
            format('before png: ~~w~~nafter png: ~~w~~n', [A, B])",
           [P, N]),
    process_create(path(swipl), ['-q', '-g', Goal, '-t', halt],
                   [stdout(pipe(S))]),
    read_string(S, _, Out),
    close(S).

:- end_tests(vision_render).

/*  VISYS identification (4.2.2 object library) and teaching: the demo
    cell's part types taught from noisy renders of their silhouettes,
    identified at unseen positions and rotations.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module('../../vision/vision').
:- use_module('../../prolog/world/cell').

:- begin_tests(vision_identify).

cal_(calibration(1.25, 1.25, -0.5, -0.5)).

silhouette_(Type, S) :-
    cell_load(tskmstr(cells/demo), Cell),
    once(cell_part_type(Cell, Type, Props)),
    memberchk(silhouette(S), Props).

demo_library_(Lib) :-
    vision_library_load('vision/shapes/demo.shapes', Lib).

% Angles and heights a type is placed at (the plate and the pallet only
% fit the 160 mm high view when nearly along it).
turn_(plate, -20, 20) :- !.
turn_(pallet, -2, 2) :- !.
turn_(_, 0, 360).

y_range_(pallet, 78, 4) :- !.
y_range_(_, 75, 10).

frame_objects_(Shapes, Noise, Seed, Lib, Objects) :-
    cal_(Cal),
    setup_call_cleanup(
        vision_render_image(512, 128, Shapes, I, [noise(Noise), seed(Seed)]),
        vision_identify(I, Lib, Objects, [calibration(Cal)]),
        vision_image_close(I)).

% Name-AngleError for N unseen placements of Type.
unseen_(Type, Lib, N, Seed, Results) :-
    silhouette_(Type, S),
    turn_(Type, Lo, Hi),
    y_range_(Type, Y0, DY),
    set_random(seed(Seed)),
    findall(Name-Err,
            ( between(1, N, K),
              random(R1), random(R2), random(R3),
              X is 200 + 240*R1, Y is Y0 + DY*R2, Deg is Lo + (Hi-Lo)*R3,
              vision_silhouette_shapes(S, place(X, Y, Deg), 1.25, Shapes),
              NoiseSeed is Seed*1000 + K,
              frame_objects_(Shapes, 0.005, NoiseSeed, Lib, Objects),
              Objects = [object(1, Name, _, _, A)],
              E0 is A - Deg,
              Err is E0 - 360*round(E0/360) ),
            Results).

all_named_(Type, Results) :-
    forall(member(Name-_, Results), assertion(Name == Type)).

% The committed vision/shapes/demo.shapes against the cell's current
% silhouettes: when this fails after a change to prolog/cells/demo.pl,
% run `make vision-demo-shapes` and commit the library.
test(demo_library_identifies_each_type,
     [forall(member(T, [disk, bolt, nut, t_section, plate, pallet]))]) :-
    demo_library_(Lib),
    unseen_(T, Lib, 12, 42, Results),
    length(Results, 12),
    all_named_(T, Results).

% HOLE (disk) and SYMM (T section) give the part's x axis through the
% records' offsets, within a degree and a half on these noisy frames.
test(demo_library_reports_part_angle,
     [forall(member(T, [disk, t_section]))]) :-
    demo_library_(Lib),
    unseen_(T, Lib, 12, 7, Results),
    forall(member(_-Err, Results), assertion(abs(Err) =< 1.5)).

% Teach four types afresh from noisy renders, then identify unseen ones.
test(teach_then_identify_four_types) :-
    Types = [disk-hole, bolt-prax, nut-prax, t_section-symm(3.0, 0.05)],
    findall(R, ( member(T-M, Types),
                 silhouette_(T, S),
                 vision_teach_silhouette(T, S, R,
                                         [method(M), shots(24), seed(5),
                                          sigmas(3)]) ),
            Lib),
    forall(member(T-_, Types),
           ( unseen_(T, Lib, 10, 99, Results),
             length(Results, 10),
             all_named_(T, Results) )).

% With the thesis's own ranges (mean +- 2 sd, the default) the tails of
% the digitisation noise leave an odd unseen shot UNKNOWN, but none is
% ever taken for another type.
test(teach_two_sigmas_never_misidentifies) :-
    Types = [disk-hole, bolt-prax, nut-prax, t_section-symm(3.0, 0.05)],
    findall(R, ( member(T-M, Types),
                 silhouette_(T, S),
                 vision_teach_silhouette(T, S, R,
                                         [method(M), shots(24), seed(5)]) ),
            Lib),
    forall(member(T-_, Types),
           ( unseen_(T, Lib, 20, 99, Results),
             forall(member(Name-_, Results),
                    assertion(memberchk(Name, [T, 'UNKNOWN']))),
             include([N-_]>>(N == T), Results, Named),
             length(Named, K),
             assertion(K >= 16) )).

test(four_parts_in_one_frame, [Names == [bolt, disk, nut, t_section]]) :-
    demo_library_(Lib),
    maplist([T-P, Sh]>>( silhouette_(T, S),
                         vision_silhouette_shapes(S, P, 1.25, Sh) ),
            [disk-place(120, 80, 30), bolt-place(300, 120, 10),
             nut-place(320, 40, 75), t_section-place(500, 75, 200)],
            Shapess),
    append(Shapess, Shapes),
    frame_objects_(Shapes, 0.0, 1, Lib, Objects),
    assertion(maplist([object(I, _, _, _, _), I]>>true, Objects,
                      [1, 2, 3, 4])),
    maplist([object(_, N, _, _, _), N]>>true, Objects, Names0),
    msort(Names0, Names).

test(positions_in_camera_mm) :-
    demo_library_(Lib),
    silhouette_(t_section, S),
    vision_silhouette_shapes(S, place(320, 80, 0), 1.25, Shapes),
    frame_objects_(Shapes, 0.0, 1, Lib, [object(1, t_section, X, Y, _)]),
    % the centroid is 17.8 mm along the part's y from its origin
    assertion(abs(X - 320) < 0.7),
    assertion(abs(Y - (80 + 17.78)) < 0.7).

test(unknown_shape, [Names == ['UNKNOWN']]) :-
    demo_library_(Lib),
    frame_objects_([polygon([100-40, 160-40, 100-90])], 0.0, 1, Lib, Objs),
    maplist([object(_, N, _, _, _), N]>>true, Objs, Names).

test(border_object_refused, [[Name, Border] == ['UNKNOWN', true]]) :-
    demo_library_(Lib),
    silhouette_(disk, S),
    vision_silhouette_shapes(S, place(20, 80, 0), 1.25, Shapes),
    setup_call_cleanup(
        vision_render_image(512, 128, Shapes, I, []),
        ( cal_(Cal),
          vision_blobs(I, [B], [library(Lib), calibration(Cal)]) ),
        vision_image_close(I)),
    Name = B.name,
    Border = B.touches_border.

% Refused for touching the border even when every range holds: the
% record is made from the border blob's own descriptors.
test(border_object_refused_though_in_range,
     [[Name, Border] == ['UNKNOWN', true]]) :-
    setup_call_cleanup(
        vision_render_image(200, 100, [rect(10.5, 50.5, 21, 30, 0)], I, []),
        ( vision_blobs(I, [B0], []),
          A = B0.area, P = B0.perimeter, I1 = B0.'I1', S1 = B0.'S1',
          D = B0.density,
          widen_([ area(A, A), perimeter(P, P), i1(I1, I1), s1(S1, S1),
                   density(D, D) ], 0.05, Ranges),
          vision_blobs(I, [B],
                       [library([shape(r, [holes(0), method(prax)
                                          |Ranges])])]) ),
        vision_image_close(I)),
    Name = B.name,
    Border = B.touches_border.

% Two records whose ranges both hold: both are candidates, the closer
% one (normalised distance) is the name.
test(ambiguity_reported_closest_chosen,
     [[Name, Cands] == [wide, [narrow, wide]]]) :-
    setup_call_cleanup(
        vision_render_image(200, 100, [circle(100, 50, 20)], I, []),
        ( vision_blobs(I, [B0], []),
          A = B0.area, P = B0.perimeter, I1 = B0.'I1', S1 = B0.'S1',
          D = B0.density,
          Ranges = [ area(A, A), perimeter(P, P), i1(I1, I1), s1(S1, S1),
                     density(D, D) ],
          widen_(Ranges, 0.5, Wide),
          shift_(Ranges, 0.4, 0.5, Narrow),
          Lib = [ shape(narrow, [holes(0), method(prax)|Narrow]),
                  shape(wide, [holes(0), method(prax)|Wide]) ],
          vision_blobs(I, [B], [library(Lib)]) ),
        vision_image_close(I)),
    Name = B.name,
    msort(B.candidates, Cands).

% 4.2.2 with accept(box): identified only when every descriptor is in
% range and the holes agree; moving any one range off the blob's value
% leaves it UNKNOWN.
test(every_descriptor_must_be_in_range,
     [forall(member(Off, [none, area, perimeter, i1, s1, density, holes]))]) :-
    setup_call_cleanup(
        vision_render_image(200, 100, [circle(100, 50, 20)], I, []),
        ( vision_blobs(I, [B0], []),
          A = B0.area, P = B0.perimeter, I1 = B0.'I1', S1 = B0.'S1',
          D = B0.density,
          widen_([ area(A, A), perimeter(P, P), i1(I1, I1), s1(S1, S1),
                   density(D, D) ], 0.05, Wide),
          maplist(move_off_(Off), Wide, Ranges),
          (   Off == holes
          ->  Holes = 1
          ;   Holes = 0
          ),
          vision_blobs(I, [B],
                       [ accept(box),
                         library([shape(r, [holes(Holes), method(prax)
                                           |Ranges])]) ]) ),
        vision_image_close(I)),
    (   Off == none
    ->  assertion(B.name == r)
    ;   assertion(B.name == 'UNKNOWN')
    ).

move_off_(Field, R0, R) :-
    R0 =.. [N, Lo0, Hi0],
    (   N == Field
    ->  Lo is Hi0 + (Hi0 - Lo0),
        Hi is Lo + (Hi0 - Lo0),
        R =.. [N, Lo, Hi]
    ;   R = R0
    ).

widen_(Ranges, F, Wide) :-
    maplist([R0, R]>>( R0 =.. [N, V, V], Lo is V*(1-F), Hi is V*(1+F),
                       R =.. [N, Lo, Hi] ), Ranges, Wide).

% a range of half-width F*V whose centre is Off*V above V
shift_(Ranges, Off, F, Shifted) :-
    maplist([R0, R]>>( R0 =.. [N, V, V], Lo is V*(1+Off-F),
                       Hi is V*(1+Off+F), R =.. [N, Lo, Hi] ),
            Ranges, Shifted).

test(speck_frame_no_crash) :-
    demo_library_(Lib),
    frame_objects_([], 0.3, 3, Lib, Objects),
    assertion(is_list(Objects)),
    forall(member(O, Objects), assertion(O = object(_, 'UNKNOWN', _, _, _))).

test(library_save_load_round_trip, [Lib == Lib1]) :-
    demo_library_(Lib),
    tmp_file(shapes, F),
    vision_library_save(F, Lib),
    vision_library_load(F, Lib1),
    delete_file(F).

test(library_put_replaces_by_name, [[N, Holes] == [6, 7]]) :-
    demo_library_(Lib0),
    Lib0 = [shape(Name, Props0)|_],
    selectchk(holes(_), Props0, holes(7), Props),
    vision_library_put(shape(Name, Props), Lib0, Lib),
    length(Lib, N),
    vision_library_record(Name, Lib, shape(_, P)),
    memberchk(holes(Holes), P).

test(library_delete) :-
    demo_library_(Lib0),
    vision_library_delete(nut, Lib0, Lib),
    assertion(\+ vision_library_record(nut, Lib, _)).

test(library_delete_missing, [error(existence_error(vision_shape, gear))]) :-
    demo_library_(Lib0),
    vision_library_delete(gear, Lib0, _).

test(bad_record,
     [error(type_error(vision_shape_record, shape(x, [holes(1)])))]) :-
    vision_library_put(shape(x, [holes(1)]), [], _).

test(teach_needs_two_shots, [error(domain_error(vision_teach_shots, [_]))]) :-
    setup_call_cleanup(
        vision_render_image(200, 100, [circle(100, 50, 20)], I, []),
        vision_blobs(I, Bs, []),
        vision_image_close(I)),
    vision_teach(disk, Bs, _, []).

test(teach_holes_must_agree, [error(tskmstr(teach_holes_differ([0, 1])))]) :-
    setup_call_cleanup(
        vision_render_image(200, 100, [circle(50, 50, 20), circle(150, 50, 20),
                                       hole(circle(150, 50, 5))], I, []),
        vision_blobs(I, Bs, []),
        vision_image_close(I)),
    vision_teach(disk, Bs, _, []).

% mean +- 2 sd, at least +- margin * mean
test(teach_ranges_mean_two_sd) :-
    Bs = [ blob{holes:0, area:10.0, perimeter:4.0, 'I1':0.2, 'S1':1.0,
                density:0.9},
           blob{holes:0, area:14.0, perimeter:4.0, 'I1':0.2, 'S1':1.0,
                density:0.9} ],
    vision_teach(t, Bs, shape(t, Props), [margin(0.01)]),
    memberchk(area(ALo, AHi), Props),
    Sd is sqrt(8),
    assertion(abs(ALo - (12 - 2*Sd)) < 1e-9),
    assertion(abs(AHi - (12 + 2*Sd)) < 1e-9),
    memberchk(perimeter(PLo, PHi), Props),
    assertion(abs(PLo - 3.96) < 1e-9),
    assertion(abs(PHi - 4.04) < 1e-9).

% Distance identification: a record taught from views of one image
% names the object; reject(R) below its distance leaves it UNKNOWN, with
% the nearest record and the distance still reported.
bar_image_(Deg, I) :-
    vision_render_image(200, 100, [rect(100.3, 50.2, 60, 20, Deg)], I, []).

test(reject_threshold) :-
    setup_call_cleanup(bar_image_(0, I0),
                       vision_teach_images(bar, [I0], R, [view_step(30)]),
                       vision_image_close(I0)),
    setup_call_cleanup(
        bar_image_(40, I),
        ( vision_blobs(I, [B1], [library([R])]),
          vision_blobs(I, [B2], [library([R]), reject(0.01)]) ),
        vision_image_close(I)),
    assertion(B1.name == bar),
    assertion(B1.distance < 5),
    assertion(B2.name == 'UNKNOWN'),
    assertion(B2.nearest == bar),
    assertion(B2.distance =:= B1.distance).

% No record with the object's hole count: nothing is nearest.
test(no_record_with_those_holes) :-
    setup_call_cleanup(bar_image_(0, I0),
                       vision_teach_images(bar, [I0], R, [view_step(30)]),
                       vision_image_close(I0)),
    setup_call_cleanup(
        vision_render_image(200, 100, [circle(100, 50, 30),
                                       hole(circle(100, 50, 10))], I, []),
        vision_blobs(I, [B], [library([R])]),
        vision_image_close(I)),
    assertion(B.name == 'UNKNOWN'),
    assertion(B.nearest == none),
    assertion(B.distance == none).

test(teach_images_record_has_spread) :-
    setup_call_cleanup(bar_image_(10, I0),
                       vision_teach_images(bar, [I0], shape(bar, Props),
                                           [view_step(45), angles([10])]),
                       vision_image_close(I0)),
    memberchk(spread(Spread), Props),
    forall(member(F, [area, i1, ecc, s1, density]),
           ( T =.. [F, M, Sd], memberchk(T, Spread),
             assertion(M > 0), assertion(Sd >= 0) )),
    memberchk(area(Lo, Hi), Props),
    assertion(Lo < Hi),
    memberchk(offset(O), Props),
    assertion(abs(O) < 1).

test(teach_images_needs_an_image,
     [error(domain_error(vision_teach_shots, []))]) :-
    vision_teach_images(x, [], _, []).

test(teach_images_needs_an_object,
     [error(tskmstr(no_object_in(_)))]) :-
    setup_call_cleanup(vision_render_image(50, 50, [], I, []),
                       vision_teach_images(x, [I], _, []),
                       vision_image_close(I)).

test(views_need_angles, [error(existence_error(option, angles))]) :-
    setup_call_cleanup(bar_image_(0, I),
                       vision_views(I, _, []),
                       vision_image_close(I)).

test(views_bad_interpolation,
     [error(type_error(oneof([nearest, bilinear]), cubic))]) :-
    setup_call_cleanup(bar_image_(0, I),
                       vision_views(I, _, [angles([0]),
                                           interpolation(cubic)]),
                       vision_image_close(I)).

% A view turned by a right angle is the image turned by vision_turn/4.
test(views_and_turn_agree) :-
    setup_call_cleanup(bar_image_(20, I),
                       ( vision_views(I, [V], [angles([90])]),
                         vision_turn(I, 90, T, []),
                         vision_blobs(T, [B], []),
                         vision_image_close(T) ),
                       vision_image_close(I)),
    assertion(abs(V.area - B.area) =< 2),
    assertion(abs(V.orientation - B.orientation) < 0.5),
    E is B.orientation - (20 + 90),
    assertion(abs(E - 180*round(E/180)) < 0.5).

test(turn_keeps_size_at_right_angles) :-
    setup_call_cleanup(bar_image_(0, I),
                       ( vision_turn(I, 90, T, []),
                         vision_image_size(T, W, H),
                         vision_image_close(T) ),
                       vision_image_close(I)),
    assertion([W, H] == [100, 200]).

test(box_acceptance_on_request) :-
    setup_call_cleanup(bar_image_(0, I0),
                       vision_teach_images(bar, [I0], R, [view_step(30)]),
                       vision_image_close(I0)),
    R = shape(bar, Props0),
    % a box that misses the area but a spread that takes it
    selectchk(area(_, _), Props0, area(1, 2), Props),
    setup_call_cleanup(
        bar_image_(40, I),
        ( vision_blobs(I, [B1], [library([shape(bar, Props)])]),
          vision_blobs(I, [B2], [library([shape(bar, Props)]),
                                 accept(box)]) ),
        vision_image_close(I)),
    assertion(B1.name == bar),
    assertion(B2.name == 'UNKNOWN').

% SYMM's parameters come from the method: the T section taught from one
% image at 0 degrees gets its offset (-90: the stem along -y) and is
% named at 70 degrees with its angle.
test(teach_images_symm_method) :-
    silhouette_(t_section, S),
    vision_silhouette_shapes(S, place(250.3, 80.4, 0), 1.25, Sh0),
    vision_silhouette_shapes(S, place(250.7, 80.1, 70), 1.25, Sh1),
    cal_(Cal),
    setup_call_cleanup(
        vision_render_image(512, 160, Sh0, I0, []),
        vision_teach_images(t_section, [I0], R,
                            [ method(symm(3.0, 0.05)), angles([0]),
                              view_step(30), calibration(Cal) ]),
        vision_image_close(I0)),
    R = shape(_, Props),
    memberchk(offset(O), Props),
    assertion(abs(O + 90) < 1),
    setup_call_cleanup(
        vision_render_image(512, 160, Sh1, I1, []),
        vision_blobs(I1, [B], [library([R]), calibration(Cal)]),
        vision_image_close(I1)),
    assertion(B.name == t_section),
    assertion(abs(B.orientation - 70) < 1.5).

:- end_tests(vision_identify).

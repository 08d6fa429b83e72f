/*  VISYS identification of turned parts (issue 14): shapes drawn here
    (straight-edged and smooth), the demo cell's part types rendered from
    their silhouettes as the simulator draws them, and silhouettes
    thresholded from real photographs (tests/fixtures/vision/, crops of
    the OpenCV sample photographs pca_test1.jpg and stuff.jpg, Debian
    package opencv-doc).  Each is taught from its 0-degree view alone,
    and again from four views, and then shown every 15 degrees: drawn
    exactly at the angle, turned with nearest-neighbour resampling, and
    turned with bilinear resampling and thresholded; then with pixel
    noise, a threshold moved by 10 grey levels either way and a 1-pixel
    blur.  Targets: every view named right, orientation within 2
    degrees (0.5 for elongated parts), no wrong name; shapes left out of
    the library come back UNKNOWN.  The figures and the confusion
    matrices are printed.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module('../../vision/vision').
:- use_module('../../prolog/world/cell').

:- begin_tests(vision_turned).

:- dynamic lib_cache_/2.

                 /*******************************
                 *          THE SHAPES          *
                 *******************************/

% shape_(Name, Kind, Period, Method): Kind drawn | demo | photo; Period
% the turn that maps the part onto itself as far as its method tells
% (360, 180, or none: no direction to check).
shape_(square,    drawn, none, prax).
shape_(t,         drawn, 360,  prax).
shape_(l,         drawn, 360,  prax).
shape_(bar,       drawn, 180,  prax).
shape_(disk,      drawn, none, prax).
shape_(ellipse,   drawn, 180,  prax).
shape_(ring,      drawn, 360,  hole).
shape_(d_shape,   drawn, 360,  prax).
shape_(demo_disk, demo,  360,  hole).
shape_(demo_bolt, demo,  none, prax).
shape_(demo_nut,  demo,  none, prax).
shape_(demo_t,    demo,  360,  prax).
shape_(demo_plate, demo, 180,  prax).
shape_(propeller, photo, 180,  prax).
shape_(pencil,    photo, 180,  prax).
shape_(lid,       photo, none, prax).

% The drawn shapes, in pixels about the origin (turned by the renderer).
drawn_(square, [polygon([-30-(-30), 30-(-30), 30-30, -30-30])]).
drawn_(t, [polygon([-30-40, 30-40, 30-26, 8-26, 8-(-44), -8-(-44),
                    -8-26, -30-26])]).
drawn_(l, [polygon([-40-(-25), 50-(-25), 50-5, -10-5, -10-35,
                    -40-35])]).
drawn_(bar, [polygon([-45-(-12), 45-(-12), 45-12, -45-12])]).
drawn_(disk, [circle(0, 0, 32)]).
drawn_(ellipse, [polygon(Pts)]) :-
    numlist(0, 119, Is),
    maplist([I, X-Y]>>( A is I*3*pi/180, X is 48*cos(A), Y is 24*sin(A) ),
            Is, Pts).
drawn_(ring, [circle(0, 0, 36), hole(circle(14, 0, 10))]).
% A half disk on a box.  (A shorter one, 50 x 60 with a radius of 30,
% comes within 2.5 of the lid's record: the lid's soft shadowed edge
% gives it a wide spread, 3.6% in area and 4.5% in S1.)
drawn_(d_shape, [polygon(Pts)]) :-
    numlist(0, 60, Is),
    maplist([I, X-Y]>>( A is (I*3 - 90)*pi/180,
                        X is 25*cos(A), Y is 25*sin(A) ),
            Is, Arc),
    append(Arc, [-60-25, -60-(-25)], Pts).

demo_type_(demo_disk, disk).
demo_type_(demo_bolt, bolt).
demo_type_(demo_nut, nut).
demo_type_(demo_t, t_section).
demo_type_(demo_plate, plate).

photo_(propeller, 'tests/fixtures/vision/propeller.png').
photo_(pencil, 'tests/fixtures/vision/pencil.png').
photo_(lid, 'tests/fixtures/vision/lid.png').

% Analysis options per kind: the photographs are dark on light and
% thresholded by Otsu's method; the lid's highlight makes a hole of 9 to
% 41 pixels that comes and goes with the threshold, so holes under 1%
% of the object are dropped there.
aopts_(photo, [ threshold(otsu), invert(true), min_area(20),
                min_hole_fraction(0.01) ]) :- !.
aopts_(_, [min_area(20)]).

% An image of Shape turned Deg degrees, drawn (or, for a photograph, the
% photograph itself: photographs are only turned by resampling).
image_(Shape, Deg, Image) :-
    shape_(Shape, Kind, _, _),
    image_(Kind, Shape, Deg, Image).

image_(drawn, Shape, Deg, Image) :-
    drawn_(Shape, S0),
    place_(S0, 200.37, 200.81, Deg, 1, Shapes),
    vision_render_image(400, 400, Shapes, Image, []).
image_(demo, Shape, Deg, Image) :-
    demo_type_(Shape, Type),
    cell_load(tskmstr(cells/demo), Cell),
    once(cell_part_type(Cell, Type, Props)),
    memberchk(silhouette(S), Props),
    vision_silhouette_shapes(S, place(250.46, 250.77, Deg), 1.25, Shapes),
    vision_render_image(400, 400, Shapes, Image, []).
image_(photo, Shape, 0, Image) :-
    photo_(Shape, File),
    vision_image_read(File, Image).

place_(S0, X, Y, Deg, Scale, Shapes) :-
    % the drawn shapes are in pixels: mm = pixels at scale 1, and the
    % renderer's corner offset (0.5) is taken back
    X1 is (X + 0.5) * Scale,
    Y1 is (Y + 0.5) * Scale,
    vision_silhouette_shapes(S0, place(X1, Y1, Deg), Scale, Shapes).

                 /*******************************
                 *           TEACHING           *
                 *******************************/

% teach_(+Shape, +Views, -Record): from the 0-degree view (Views = one)
% or from 0, 90, 180 and 270 degrees (four; a photograph's other three
% are its turns by resampling, right angles, so exact).
teach_(Shape, Views, Record) :-
    shape_(Shape, Kind, _, Method),
    aopts_(Kind, AOpts),
    angles_(Views, Angles),
    view_step_(Views, Step),
    findall(I, ( member(A, Angles), view_image_(Shape, A, I) ), Images),
    call_cleanup(
        vision_teach_images(Shape, Images, Record,
                            [ method(Method), angles(Angles), seed(7),
                              view_step(Step)
                            | AOpts ]),
        maplist(vision_image_close, Images)).

% Four views are synthesised every 30 degrees, one every 15.
view_step_(one, 15).
view_step_(four, 30).

angles_(one, [0]).
angles_(four, [0, 90, 180, 270]).

view_image_(Shape, Deg, Image) :-
    (   shape_(Shape, photo, _, _)
    ->  image_(Shape, 0, I0),
        call_cleanup(vision_turn(I0, Deg, Image, []), vision_image_close(I0))
    ;   image_(Shape, Deg, Image)
    ).

library_(Views, Shapes, Lib) :-
    (   lib_cache_(Views, Lib0)
    ->  true
    ;   findall(Shape, shape_(Shape, _, _, _), All),
        maplist([S, R]>>teach_(S, Views, R), All, Lib0),
        assertz(lib_cache_(Views, Lib0))
    ),
    include([shape(N, _)]>>memberchk(N, Shapes), Lib0, Lib).

all_shapes_(Shapes) :-
    findall(S, shape_(S, _, _, _), Shapes).

                 /*******************************
                 *            VIEWING           *
                 *******************************/

% Every 15 degrees but the taught angles.
test_angles_(Views, Angles) :-
    angles_(Views, Taught),
    numlist(0, 23, Ks),
    maplist([K, D]>>(D is 15*K), Ks, All),
    subtract(All, Taught, Angles).

% seen_(+Shape, +Lib, +How, +Views, -Results): Name-AngleError for each
% test angle.  How: drawn (the renderer at the angle; photographs have
% none), nearest, bilinear, and bilinear with each disturbance: noise
% (0.5% of the pixels flipped), threshold (moved by -10 and +10 grey
% levels) and blur (3 x 3, before the threshold).
seen_(Shape, Lib, drawn, Views, Results) :-
    !,
    shape_(Shape, Kind, _, _),
    (   Kind == photo
    ->  Results = []
    ;   aopts_(Kind, AOpts),
        test_angles_(Views, Angles),
        findall(R, ( member(Deg, Angles),
                     image_(Shape, Deg, I),
                     call_cleanup(vision_blobs(I, Bs, [library(Lib)|AOpts]),
                                  vision_image_close(I)),
                     include([B]>>get_dict(touches_border, B, false), Bs,
                             [B]),
                     result_(Shape, Deg, B, R) ),
                Results)
    ).
seen_(Shape, Lib, How, Views, Results) :-
    shape_(Shape, Kind, _, _),
    aopts_(Kind, AOpts),
    test_angles_(Views, Angles),
    how_(How, HowOpts),
    image_(Shape, 0, I),
    append([[angles(Angles), library(Lib), seed(11)], HowOpts, AOpts],
           VOpts),
    call_cleanup(vision_views(I, Bs, VOpts), vision_image_close(I)),
    (   HowOpts = [jitter(Js)|_]
    ->  length(Js, NJ)
    ;   NJ = 1
    ),
    expand_angles_(Angles, NJ, Degs),
    maplist(result_(Shape), Degs, Bs, Results).

how_(nearest, [interpolation(nearest)]).
how_(bilinear, [interpolation(bilinear)]).
how_(noise, [interpolation(bilinear), noise(0.005)]).
how_(threshold, [jitter([-10, 10]), interpolation(bilinear)]).
how_(blur, [interpolation(bilinear), blur(true)]).

expand_angles_(Angles, N, Degs) :-
    findall(D, ( member(D, Angles), between(1, N, _) ), Degs).

result_(Shape, Deg, B, Name-Err) :-
    Name = B.name,
    shape_(Shape, _, Period, _),
    (   Period == none
    ->  Err = 0
    ;   number(B.orientation)
    ->  E0 is B.orientation - Deg,
        Err is abs(E0 - Period*round(E0/Period))
    ;   Err = none
    ).

                 /*******************************
                 *            REPORT            *
                 *******************************/

report_(Label, Rows) :-
    format(user_error, "~n  ~w~n", [Label]),
    format(user_error, "  ~w~t~14|~w~t~22|~w~t~30|~w~t~38|~w~n",
           [shape, views, right, unknown, 'max angle err']),
    forall(member(Shape-Rs, Rows),
           ( length(Rs, N),
             include([S-_]>>(S == Shape), Rs, Right),
             include([S-_]>>(S == 'UNKNOWN'), Rs, Unknown),
             length(Right, NR), length(Unknown, NU),
             findall(E, member(_-E, Right), Es0),
             include(number, Es0, Es),
             (   Es == [] -> MaxE = '-' ; max_list(Es, MaxE0),
                 format(atom(MaxE), "~2f", [MaxE0]) ),
             format(user_error, "  ~w~t~14|~d~t~22|~d~t~30|~d~t~38|~w~n",
                    [Shape, N, NR, NU, MaxE]) )).

% The targets: all named right, no wrong name, orientation within 2
% degrees, 0.5 for the elongated ones.
targets_met_(Shape, Rs) :-
    forall(member(Name-_, Rs), assertion(Name == Shape)),
    (   elongated_(Shape)
    ->  Tol = 0.5
    ;   Tol = 2
    ),
    forall(member(_-E, Rs), assertion((E == 0 ; number(E), E =< Tol))).

elongated_(Shape) :- memberchk(Shape, [bar, propeller, pencil]).

confusion_(Label, Rows) :-
    format(user_error, "~n  ~w~n  rows: shown, columns: named~n",
           [Label]),
    all_shapes_(Shapes),
    findall(N, ( member(_-Rs, Rows), member(N-_, Rs) ), Ns0),
    sort(Ns0, Ns),
    length(Ns, NC),
    numlist(1, NC, Is),
    format(user_error, "  columns:", []),
    forall(nth1(I, Ns, N), format(user_error, " ~d=~w", [I, N])),
    nl(user_error),
    maplist([I, C]>>format(atom(C), "~t~d~4|", [I]), Is, Head),
    atomic_list_concat(Head, HeadA),
    format(user_error, "  ~w~t~12|~w~n", ['', HeadA]),
    forall(( member(S, Shapes), memberchk(S-Rs, Rows) ),
           ( maplist([N, C]>>( aggregate_all(count, member(N-_, Rs), K),
                               format(atom(C), "~t~d~4|", [K]) ),
                     Ns, Cells),
             atomic_list_concat(Cells, Row),
             format(user_error, "  ~w~t~12|~w~n", [S, Row]) )).

                 /*******************************
                 *             TESTS            *
                 *******************************/

run_(Views, How, Rows) :-
    all_shapes_(Shapes),
    library_(Views, Shapes, Lib),
    findall(S-Rs, ( member(S, Shapes), seen_(S, Lib, How, Views, Rs),
                    Rs \== [] ),
            Rows).

test(turned_parts_named_and_oriented,
     [forall(( member(Views, [one, four]),
               member(How, [drawn, nearest, bilinear, noise, threshold,
                            blur]) ))]) :-
    run_(Views, How, Rows),
    angles_(Views, Taught),
    format(atom(L), "taught from ~w degrees, shown ~w", [Taught, How]),
    report_(L, Rows),
    forall(member(S-Rs, Rows), targets_met_(S, Rs)).

% Each shape left out of the library in turn: all its views UNKNOWN,
% and the others still named right.
test(left_out_shapes_unknown) :-
    all_shapes_(Shapes),
    findall(S-Rs,
            ( member(S, Shapes),
              subtract(Shapes, [S], Others),
              library_(one, Others, Lib),
              seen_(S, Lib, bilinear, one, Rs) ),
            Rows),
    confusion_('each shape shown to a library without it', Rows),
    forall(member(_-Rs, Rows),
           forall(member(Name-_, Rs), assertion(Name == 'UNKNOWN'))).

test(confusion_full_library) :-
    run_(one, bilinear, Rows),
    confusion_('all shapes taught (from 0 degrees)', Rows),
    forall(member(S-Rs, Rows),
           forall(member(Name-_, Rs), assertion(Name == S))).

:- end_tests(vision_turned).

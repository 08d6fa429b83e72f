/*  VISYS noise cleaning (issue 14, bullet 5): shrink/grow never makes a
    hole that the thresholded image lacks, never loses one of at least
    the minimum area, and fills the smaller ones with a count.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../vision/vision').

:- begin_tests(vision_clean).

blobs_(Shapes, Options, Blobs) :-
    blobs_(Shapes, [], Options, Blobs).

blobs_(Shapes, ROpts, Options, Blobs) :-
    setup_call_cleanup(vision_render_image(200, 120, Shapes, I, ROpts),
                       vision_blobs(I, Blobs, Options),
                       vision_image_close(I)).

% A pocket between two protrusions, open to the outside through a mouth
% two pixels wide: the closing (grow then shrink) bridges the mouth and
% would make the pocket a hole.
pocket_([ rect(101, 70.5, 81, 30, 0),              % the body
          rect(70.5, 45.5, 20, 30, 0),             % the left protrusion
          rect(131.5, 45.5, 20, 30, 0),            % the right one
          rect(90, 35.5, 19, 10, 0),               % their lips, 2 apart
          rect(111.5, 35.5, 20, 10, 0) ]).

test(narrow_pocket_is_no_hole, [[Raw, Clean] == [0, 0]]) :-
    pocket_(Shapes),
    blobs_(Shapes, [clean(0)], [B0]),
    blobs_(Shapes, [], [B1]),
    Raw = B0.holes,
    Clean = B1.holes.

% The pocket stays open, not filled either: the cleaned area is within a
% few pixels of the raw one (the lips' corners).
test(narrow_pocket_kept_open) :-
    pocket_(Shapes),
    blobs_(Shapes, [clean(0)], [B0]),
    blobs_(Shapes, [], [B1]),
    assertion(abs(B1.area - B0.area) =< 8).

% The same pocket turned every 15 degrees, with noise: never a hole.
test(narrow_pocket_turned_and_noisy,
     [forall(( between(0, 11, K), Deg is 15*K ))]) :-
    Shapes0 = [ polygon([0-0, 60-0, 60-50, 40-50, 40-20, 31-20, 31-45,
                         29-45, 29-20, 20-20, 20-50, 0-50]) ],
    vision_silhouette_shapes(Shapes0, place(125, 75, Deg), 1, Shapes),
    blobs_(Shapes, [noise(0.003), seed(K)], [min_area(20)], Bs),
    forall(member(B, Bs), assertion(B.holes == 0)).

% Single-pixel pinholes: filled and counted.
test(pinholes_dropped_and_counted, [[H, D] == [0, 5]]) :-
    Pins = [ hole(rect(80, 50, 1, 1, 0)), hole(rect(90, 60, 1, 1, 0)),
             hole(rect(100, 55, 1, 1, 0)), hole(rect(110, 65, 1, 1, 0)),
             hole(rect(120, 50, 1, 1, 0)) ],
    blobs_([rect(100.5, 60.5, 80, 40, 0)|Pins], [], [B]),
    H = B.holes,
    D = B.dropped_holes.

% Also without cleaning: the minimum applies to the thresholded image.
test(pinholes_dropped_without_cleaning, [[H, D] == [0, 2]]) :-
    blobs_([rect(100.5, 60.5, 80, 40, 0), hole(rect(80, 50, 1, 1, 0)),
            hole(rect(110, 65, 1, 1, 0))], [clean(0)], [B]),
    H = B.holes,
    D = B.dropped_holes.

% A slot two pixels wide and 20 long (40 pixels, above the minimum):
% the closing would fill it; it stays, with its raw area.
test(narrow_slot_hole_kept, [[H, A, D] == [1, 40.0, 0]]) :-
    blobs_([rect(100.5, 60.5, 80, 40, 0), hole(rect(100, 60, 2, 20, 0))],
           [], [B]),
    H = B.holes,
    [Hole] = B.hole_list,
    A = Hole.area,
    D = B.dropped_holes.

% A hole behind a wall one pixel thick: the opening (shrink then grow)
% would break the wall; the hole stays.
test(thin_wall_hole_kept, [H == 1]) :-
    blobs_([rect(100.5, 60.5, 80, 40, 0), hole(rect(100.5, 51, 20, 18, 0))],
           [], [B]),
    H = B.holes.

% A hole with a waist two pixels wide: the closing would cut it in two.
test(waisted_hole_not_split, [H == 1]) :-
    blobs_([ rect(100.5, 60.5, 100, 50, 0),
             hole(rect(85.5, 60.5, 20, 20, 0)),
             hole(rect(115.5, 60.5, 20, 20, 0)),
             hole(rect(100.5, 60.5, 12, 2, 0)) ],
           [], [B]),
    H = B.holes.

% The documented minimum: min_hole(N) pixels and min_hole_fraction(F) of
% the object's area.  A 3 x 3 hole (9 pixels) is kept by default (4) and
% dropped with min_hole(10) or with a fraction above 9/3191.
test(minimum_hole_area_options) :-
    Shapes = [rect(100.5, 60.5, 80, 40, 0), hole(rect(100.5, 60.5, 3, 3, 0))],
    blobs_(Shapes, [], [B1]),
    assertion(B1.holes == 1),
    blobs_(Shapes, [min_hole(10)], [B2]),
    assertion([B2.holes, B2.dropped_holes] == [0, 1]),
    blobs_(Shapes, [min_hole_fraction(0.003)], [B3]),
    assertion([B3.holes, B3.dropped_holes] == [0, 1]),
    blobs_(Shapes, [min_hole_fraction(0.002)], [B4]),
    assertion(B4.holes == 1).

test(minimum_hole_bad_option,
     [error(type_error(nonneg, -1))]) :-
    blobs_([circle(100, 60, 20)], [min_hole(-1)], _).

% Random noisy scenes of rings and plates: every hole of at least the
% minimum in the thresholded image (clean(0), which fills the smaller
% ones) is there after the cleaning, and no other.
random_scene_(Seed, Shapes) :-
    set_random(seed(Seed)),
    findall(group([rect(X, Y, 36, 30, A), hole(circle(X, Y, R))]),
            ( member(X, [30.5, 100.5, 170.5]),
              random_between(0, 90, A),
              random(F),
              R is 3 + 6*F,
              Y = 60.3 ),
            Shapes).

test(random_scenes_holes_as_thresholded,
     [forall(between(1, 12, Seed))]) :-
    random_scene_(Seed, Shapes),
    blobs_(Shapes, [noise(0.004), seed(Seed)], [clean(0), min_area(200)],
           Raw),
    blobs_(Shapes, [noise(0.004), seed(Seed)], [min_area(200)], Clean),
    maplist([B, H-A]>>( get_dict(holes, B, H), get_dict(area, B, A0),
                        A is round(A0/100) ),
            Raw, RH),
    maplist([B, H-A]>>( get_dict(holes, B, H), get_dict(area, B, A0),
                        A is round(A0/100) ),
            Clean, CH),
    pairs_keys(RH, RawHoles),
    pairs_keys(CH, CleanHoles),
    assertion(RawHoles == CleanHoles).

:- end_tests(vision_clean).

/*  VISYS descriptors under rotation (issue 14, bullets 1 and 2): the
    perimeter estimators' dependence on orientation, and which of the
    identification features stay within 1% when a straight-edged or a
    smooth shape is turned.  The shapes are drawn by the renderer at
    each angle (exact geometry, pixel centres inside the shape are on).
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../../vision/vision').

:- begin_tests(vision_rotation).

% Shapes in pixels, turned Deg about (150, 150), drawn on 300 x 300.
% The T is the demo cell's T section at 1.25 mm a pixel; the disk is off
% the centre of the turn, so the pixel grid cuts it differently at each
% angle.  The centres are off the pixel lattice: edges at 45 degrees
% through a lattice point run through a whole diagonal of pixel
% centres, which the half-open rule then takes or leaves together (a
% renderer's artefact, 1.3% of the T's area, that no camera has).
shape_(square, Deg, [rect(150.3, 150.2, 80, 80, Deg)]).
shape_(t, Deg, Shapes) :-
    t_mm_(T),
    vision_silhouette_shapes(T, place(187.8125, 188.125, Deg), 1.25, Shapes).
shape_(l, Deg, Shapes) :-
    Pts0 = [0-0, 90-0, 90-30, 30-30, 30-60, 0-60],
    maplist(turn_(Deg, 150.37-150.61, -40-(-25)), Pts0, Pts),
    Shapes = [polygon(Pts)].
shape_(disk, Deg, [circle(X, Y, 40)]) :-
    turn_(Deg, 150.0-150.0, 0-0, 12.3-7.1, X-Y).
shape_(ellipse, Deg, [polygon(Pts)]) :-
    numlist(0, 179, Is),
    maplist([I, P]>>( A is I*2*pi/180,
                      X0 is 70*cos(A), Y0 is 35*sin(A),
                      turn_(Deg, 150.3-150.1, 0-0, X0-Y0, P) ),
            Is, Pts).
shape_(ring, Deg, [circle(X, Y, 45), hole(circle(HX, HY, 18))]) :-
    turn_(Deg, 150.0-150.0, 0-0, 5.2-3.3, X-Y),
    turn_(Deg, 150.0-150.0, 0-0, 17.9-3.3, HX-HY).

t_mm_([polygon([-50-50, 50-50, 50-30, 10-30, 10-(-50), -10-(-50),
                -10-30, -50-30])]).

% turn_(+Deg, +Centre, +Offset, +Point0, -Point): Point0 + Offset turned
% Deg about the origin, then moved to Centre.
turn_(Deg, CX-CY, OX-OY, X0-Y0, X-Y) :-
    A is Deg*pi/180,
    X1 is X0 + OX, Y1 is Y0 + OY,
    X is CX + X1*cos(A) - Y1*sin(A),
    Y is CY + X1*sin(A) + Y1*cos(A).

blob_at_(Shape, Deg, Options, B) :-
    shape_(Shape, Deg, Shapes),
    setup_call_cleanup(vision_render_image(300, 300, Shapes, I, []),
                       vision_blobs(I, [B], Options),
                       vision_image_close(I)).

% (max - min) / mean over the angles, in percent.
spread_(Values, Pct) :-
    max_list(Values, Max),
    min_list(Values, Min),
    sum_list(Values, Sum),
    length(Values, N),
    Pct is 100 * (Max - Min) / (Sum / N).

perimeter_spread_(Shape, Estimator, Pct) :-
    findall(P, ( between(0, 6, K),
                 Deg is 15*K,
                 blob_at_(Shape, Deg, [perimeter(Estimator)], B),
                 P = B.perimeter ),
            Ps),
    spread_(Ps, Pct).

% Bullet 1: the raw chain length of a straight-edged shape changes by
% more than 5% between 0 and 90 degrees (so does the Kulpa-corrected
% one, a rescaling); Vossepoel-Smeulders' corner count brings it to
% under 3.5%, the arc-smoothed boundary (the default) to under 1.5%.
test(perimeter_rotation_spread,
     [forall(member(Shape, [square, t, l]))]) :-
    maplist(perimeter_spread_(Shape), [raw, corrected, corner, smooth],
            [Raw, Corr, Corner, Smooth]),
    format(user_error, "~n  perimeter spread 0-90 deg, ~w: raw ~2f%, \c
           corrected ~2f%, corner ~2f%, smooth ~2f%",
           [Shape, Raw, Corr, Corner, Smooth]),
    assertion(Raw > 5),
    assertion(Corr > 5),
    assertion(Corner < 3.5),
    assertion(Smooth < 1.5),
    assertion(Smooth < Corner).

test(default_perimeter_is_smooth) :-
    blob_at_(t, 30, [], B0),
    blob_at_(t, 30, [perimeter(smooth)], B1),
    once(blob_at_(t, 30, [perimeter(raw)], B2)),
    assertion(B0.perimeter =:= B1.perimeter),
    assertion(B0.perimeter =\= B2.perimeter),
    % compactness follows the estimate
    assertion(abs(B0.'S1' - B0.perimeter**2/(4*pi*B0.area)) < 1e-9).

% The smooth estimate of a disk's compactness is 1 within 1% from a
% radius of 20 pixels up (at 10 the window of 8 pixels of arc cuts the
% curve: 0.95), and of a ring within 1% of its true perimeter.
test(smooth_disk_compactness_near_one,
     [forall(member(R, [20, 50, 100]))]) :-
    setup_call_cleanup(
        vision_render_image(260, 260, [circle(130.2, 129.7, R)], I, []),
        vision_blobs(I, [B], []),
        vision_image_close(I)),
    assertion(abs(B.'S1' - 1) < 0.01).

test(smooth_ring_perimeter) :-
    Shapes = [circle(100.2, 100.4, 30), hole(circle(100.3, 100.1, 12))],
    setup_call_cleanup(vision_render_image(200, 200, Shapes, I, []),
                       vision_blobs(I, [B], []),
                       vision_image_close(I)),
    Exact is 2*pi*(30 + 12),
    assertion(abs(B.perimeter - Exact) < 0.01*Exact).

test(unknown_perimeter_estimator,
     [error(type_error(oneof([raw, corrected, corner, smooth]), kulpa))]) :-
    blob_at_(square, 0, [perimeter(kulpa)], _).

% Bullet 2: the rotation-invariant features over 24 angles (every 15
% degrees), printed as a table of spreads, (max - min) / mean.  On the
% smooth shapes every feature stays within 1%.  On the straight-edged
% ones area, I1 and density stay within 1% (S1, the perimeter squared,
% within 2%) at every angle except
% the multiples of 45 degrees: there a diagonal edge runs parallel to
% rows of pixel centres, and point sampling takes or leaves a whole
% row along it (up to about a third of a pixel per pixel of edge), so
% the figures over all 24 angles are up to 2.5% (area, I1), 3.5% (S1,
% the perimeter squared) and 1.1% (density).  ecc = sqrt(I2)/I1 is
% near 0 for the isotropic shapes, so it is bounded absolutely (0.01,
% 0.025 for the straight-edged ones); the hole area fraction of the
% ring within 1%.
feature_spreads_(Shape, Angles, Spreads) :-
    findall(B, ( member(Deg, Angles),
                 blob_at_(Shape, Deg, [], B) ),
            Bs),
    maplist([Key, Key-Pct]>>( maplist(get_dict(Key), Bs, Vs),
                              spread_(Vs, Pct) ),
            [area, 'I1', 'S1', density], Rel),
    maplist(get_dict(ecc), Bs, Es),
    max_list(Es, EMax),
    min_list(Es, EMin),
    EAbs is EMax - EMin,
    maplist(get_dict(holes), Bs, Hs),
    (   Hs = [1|_]
    ->  maplist([B, F]>>( get_dict(hole_list, B, [H]),
                          get_dict(area, H, HA),
                          get_dict(area, B, BA),
                          F is HA / BA ),
                Bs, Fs),
        spread_(Fs, HPct),
        Holes = [hole_fraction-HPct]
    ;   Holes = []
    ),
    append(Rel, [ecc_abs-EAbs|Holes], Spreads).

every_15_(Angles) :-
    numlist(0, 23, Ks),
    maplist([K, D]>>(D is 15*K), Ks, Angles).

off_45_(Angles) :-
    every_15_(All),
    exclude([D]>>(D mod 45 =:= 0, D mod 90 =\= 0), All, Angles).

print_spreads_(Label, Shape, Spreads) :-
    format(user_error, "~n  ~w ~w:", [Shape, Label]),
    forall(member(K-V, Spreads),
           (   K == ecc_abs
           ->  format(user_error, " ~w ~4f", [K, V])
           ;   format(user_error, " ~w ~2f%", [K, V])
           )).

bounds_(smooth, all, 1, 1, 1, 1, 0.01).
bounds_(straight, all, 2.5, 2.5, 3.5, 1.1, 0.025).
bounds_(straight, off_45, 1, 1, 2, 1, 0.01).

kind_(Shape, straight) :- memberchk(Shape, [square, t, l]), !.
kind_(_, smooth).

test(features_under_rotation,
     [forall(( member(Shape, [square, t, l, disk, ellipse, ring]),
               kind_(Shape, Kind),
               bounds_(Kind, Set, BA, BI, BS, BD, BE) ))]) :-
    (   Set == all
    ->  every_15_(Angles)
    ;   off_45_(Angles)
    ),
    feature_spreads_(Shape, Angles, Spreads),
    print_spreads_(Set, Shape, Spreads),
    memberchk(area-A, Spreads),
    memberchk('I1'-I1, Spreads),
    memberchk(density-D, Spreads),
    memberchk('S1'-S1, Spreads),
    memberchk(ecc_abs-E, Spreads),
    assertion(A < BA),
    assertion(I1 < BI),
    assertion(S1 < BS),
    assertion(D < BD),
    assertion(E < BE),
    (   memberchk(hole_fraction-HF, Spreads)
    ->  assertion(HF < 1)
    ;   true
    ).

:- end_tests(vision_rotation).

/*  VISYS in Prolog: the binary vision system of thesis 4.2 and appendix B
    over the C++ run-length library (vision4pl.cpp, visys_core.cpp).

    Pixel coordinates: x to the right, y down, pixel centres at integers.
    Camera coordinates: ((x - U0) * Sx, (y - V0) * Sy) with the
    calibration calibration(Sx, Sy, U0, V0) (mm per pixel, pixel origin).
    Angles: degrees from +x towards +y, in (-180, 180].  See doc/vision.md.
*/
:- module(vision,
          [ vision_render/4,            % +Width, +Height, +Shapes, +File
            vision_render/5,            % +Width, +Height, +Shapes, +File, +O
            vision_render_image/5,      % +Width, +Height, +Shapes, -Img, +Opts
            vision_silhouette_shapes/4, % +Silhouette, +Place, +Scale, -Shapes
            vision_image_read/2,        % +File, -Image
            vision_image_write/2,       % +Image, +File
            vision_image_close/1,       % +Image
            vision_image_size/3,        % +Image, -Width, -Height
            vision_grab/4,              % +Source, +Camera, +ExposureMs, -Img
            vision_blobs/3,             % +Image, -Blobs, +Options
            vision_identify/4,          % +Image, +Library, -Objects, +Options
            vision_reference/3,         % +Image, -Refs, +Options
            vision_calibrate/4,         % +Image, +Targets, -Cal, +Options
            vision_teach/4,             % +Name, +Blobs, -Record, +Options
            vision_teach_silhouette/4,  % +Name, +Silhouette, -Record, +Opts
            vision_teach_images/4,      % +Name, +Images, -Record, +Options
            vision_views/3,             % +Image, -Blobs, +Options
            vision_turn/4,              % +Image, +Deg, -Turned, +Options
            vision_blob_object/2,       % +Blob, -Object
            vision_library_load/2,      % +File, -Library
            vision_library_save/2,      % +File, +Library
            vision_library_put/3,       % +Record, +Library0, -Library
            vision_library_delete/3,    % +Name, +Library0, -Library
            vision_library_record/3     % ?Name, +Library, -Record
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(readutil)).
:- use_module(library(random)).
:- use_module(library(pairs)).
:- use_module('../prolog/paths').
:- use_module('../prolog/native').

:- use_foreign_library(tskmstr_foreign(vision4pl)).

:- multifile prolog:message//1.

/** <module> The VISYS binary vision system

Images are blobs (`<vision_image>`) with an explicit close.  Analysis
options (all optional):

    threshold(N)     grey >= N is 'on' (default 128); threshold(otsu)
    invert(Bool)     dark objects on a light background (false)
    clean(N)         shrink/grow iterations for noise removal (1)
    calibration(calibration(Sx, Sy, U0, V0[, Deg]))   (calibration(1,1,0,0))
    perimeter(W)     smooth (the boundary averaged over 8 pixels of arc,
                     default) | corner (Vossepoel-Smeulders) | raw
                     (appendix B counts) | corrected (Kulpa)
    min_hole(N), min_hole_fraction(F)
                     holes under N pixels (4) or under F of their
                     object's area (0.001) are filled, and counted
    accept(A)        distance (default: within reject(R) of a record,
                     R 5.0) | box (every range of the record holds)
    min_area(A)      ignore blobs under A pixels (1)
    symm(K, MinSeg)  SYMM parameters for the orientation listing
                     (symm(1.0, 0.05), MinSeg in radians)
*/

                 /*******************************
                 *            RENDER            *
                 *******************************/

%!  vision_render(+Width, +Height, +Shapes, +File) is det.
%!  vision_render(+Width, +Height, +Shapes, +File, +Options) is det.
%
%   Write a binary frame of Width x Height pixels with Shapes drawn 'on'
%   (255) on an 'off' (0) background to File (format from the extension:
%   .pgm, .png, ...).  Shapes, in pixels, are drawn in list order:
%
%       circle(X, Y, R)
%       rect(Cx, Cy, W, H, Deg)      W along the rect's x axis, turned Deg
%                                    from +x towards +y
%       polygon([X-Y, ...])
%       hole(Shape)                  cut Shape out of what is drawn so far
%       group(Shapes)                Shapes drawn on their own (their
%                                    holes cut only them), then laid
%                                    over the frame: one part of a scene
%
%   Options: noise(P) flips each pixel with probability P (0.0),
%   seed(S) for the noise (1), foreground(V) (255), background(V) (0).
%
%   @error type_error(vision_shape, S) or domain_error(vision_shape, S)
%   @error tskmstr(native(vision4pl, imwrite, Detail)) if File cannot be
%          written; tskmstr(native(vision4pl, opencv, Detail)) if OpenCV
%          knows no writer for its extension

vision_render(Width, Height, Shapes, File) :-
    vision_render(Width, Height, Shapes, File, []).

vision_render(Width, Height, Shapes, File, Options) :-
    must_be(atomic, File),
    setup_call_cleanup(
        vision_render_image(Width, Height, Shapes, Image, Options),
        vision_image_write(Image, File),
        vision_image_close(Image)).

%!  vision_render_image(+Width, +Height, +Shapes, -Image, +Options) is det.
%
%   As vision_render/5, into an image blob (close it with
%   vision_image_close/1).

vision_render_image(Width, Height, Shapes, Image, Options) :-
    must_be(positive_integer, Width),
    must_be(positive_integer, Height),
    (   Width * Height =< 1 << 28
    ->  true
    ;   domain_error(vision_image_size, Width-Height)
    ),
    must_be(list, Shapes),
    maplist(must_be_shape_, Shapes),
    option(noise(Noise), Options, 0.0),
    must_be(between(0.0, 1.0), Noise),
    option(seed(Seed), Options, 1),
    must_be(nonneg, Seed),
    option(foreground(Fg), Options, 255),
    must_be(between(0, 255), Fg),
    option(background(Bg), Options, 0),
    must_be(between(0, 255), Bg),
    Seed32 is Seed /\ 0x7fffffff,
    vision_render_(Width, Height, Shapes, Fg, Bg, Noise, Seed32, Image).

must_be_shape_(Shape) :-
    (   var(Shape)
    ->  instantiation_error(Shape)
    ;   shape_(Shape)
    ->  true
    ;   type_error(vision_shape, Shape)
    ).

shape_(circle(X, Y, R)) :-
    maplist(must_be(number), [X, Y, R]).
shape_(rect(X, Y, W, H, D)) :-
    maplist(must_be(number), [X, Y, W, H, D]).
shape_(polygon(Points)) :-
    must_be(list, Points),
    maplist(point_, Points).
shape_(hole(Shape)) :-
    Shape \= group(_),
    must_be_shape_(Shape).
shape_(group(Shapes)) :-
    must_be(list, Shapes),
    maplist(must_be_shape_, Shapes).

%!  vision_silhouette_shapes(+Silhouette, +Place, +Scale, -Shapes) is det.
%
%   The pixel shapes for vision_render/4 of a part silhouette (shapes in
%   mm in the part frame, as in the cell's part types) placed at
%   Place = place(X, Y, Deg): the part origin at camera coordinates
%   (X, Y) mm, measured from the image corner (doc/world.md), its x axis
%   at Deg from camera x towards camera y, with Scale mm per pixel.
%   Pixel centres are at integers, so the corner is at (-0.5, -0.5):
%   a point at camera (X, Y) is drawn at (X/Scale - 0.5, Y/Scale - 0.5).

vision_silhouette_shapes(Silhouette, Place, Scale, Shapes) :-
    must_be(list, Silhouette),
    maplist(must_be_shape_, Silhouette),
    (   Place = place(X, Y, Deg)
    ->  maplist(must_be(number), [X, Y, Deg])
    ;   type_error(place, Place)
    ),
    must_be_positive_(Scale),
    maplist([S0, S1]>>place_shape_(S0, place(X, Y, Deg), Scale, S1),
            Silhouette, Shapes).

place_shape_(hole(Shape0), P, S, hole(Shape)) :-
    place_shape_(Shape0, P, S, Shape).
place_shape_(circle(X0, Y0, R0), P, S, circle(X, Y, R)) :-
    place_point_(P, S, X0-Y0, X-Y),
    R is R0 / S.
place_shape_(rect(X0, Y0, W0, H0, D0), P, S, rect(X, Y, W, H, D)) :-
    P = place(_, _, Deg),
    place_point_(P, S, X0-Y0, X-Y),
    W is W0 / S,
    H is H0 / S,
    D is D0 + Deg.
place_shape_(polygon(Ps0), P, S, polygon(Ps)) :-
    maplist(place_point_(P, S), Ps0, Ps).
place_shape_(group(Shapes0), P, S, group(Shapes)) :-
    maplist([S0, S1]>>place_shape_(S0, P, S, S1), Shapes0, Shapes).

place_point_(place(X, Y, Deg), S, X0-Y0, U-V) :-
    A is Deg * pi / 180,
    U is (X + X0*cos(A) - Y0*sin(A)) / S - 0.5,
    V is (Y + X0*sin(A) + Y0*cos(A)) / S - 0.5.

point_(X-Y) :-
    !,
    must_be(number, X),
    must_be(number, Y).
point_(P) :-
    type_error(pair, P).

                 /*******************************
                 *            IMAGES            *
                 *******************************/

%!  vision_image_read(+File, -Image) is det.
%
%   An 8-bit binary PGM (the simulated cell's frames) is read by
%   vision4pl itself; any other format by OpenCV's imgcodecs, loaded
%   the first time one is read.
%
%   @error existence_error(file, File)
%   @error tskmstr(native(vision4pl, imread, Detail)) when File holds no
%          image OpenCV can decode (Detail names File)
%   @error tskmstr(native(vision4pl, imgcodecs, Detail)) when OpenCV's
%          imgcodecs library cannot be loaded

vision_image_read(File, Image) :-
    must_be(atomic, File),
    (   exists_file(File)
    ->  true
    ;   existence_error(file, File)
    ),
    vision_image_read_(File, Image).

%!  vision_image_write(+Image, +File) is det.
%
%   The format is File's extension's; a one-channel 8-bit image to a
%   .pgm is written by vision4pl itself (the bytes OpenCV writes).
%
%   @error existence_error(vision_image, Image) if Image is closed
%   @error tskmstr(native(vision4pl, imwrite, Detail)) when File cannot
%          be written (Detail names File and why)
%   @error tskmstr(native(vision4pl, opencv, Detail)) when OpenCV
%          refuses (no writer for the extension, ...)

vision_image_write(Image, File) :-
    must_be(atomic, File),
    vision_image_write_(Image, File).

%!  vision_image_close(+Image) is det.
%
%   Free the pixels now; using Image afterwards raises
%   existence_error(vision_image, Image).  Closing twice is allowed.

vision_image_close(Image) :-
    vision_image_close_(Image).

%!  vision_image_size(+Image, -Width, -Height) is det.

vision_image_size(Image, Width, Height) :-
    vision_image_size_(Image, Width, Height).

%!  vision_grab(+Source, +Camera, +ExposureMs, -Image) is det.
%
%   Acquire a frame of camera number Camera (1, 2, ...) from Source:
%
%       file(File)       always File
%       dir(Dir)         Dir/camN.pgm or Dir/camN.png, the frames the
%                        simulated cell writes (N = Camera)
%       device(Index0)   OpenCV VideoCapture device Index0 + Camera - 1,
%                        exposure set to ExposureMs
%
%   @error tskmstr(camera_failed(Source, Camera)) when no frame comes

vision_grab(Source, Camera, Exposure, Image) :-
    must_be(positive_integer, Camera),
    must_be(number, Exposure),
    (   catch(grab_(Source, Camera, Exposure, Image), E,
              grab_error_(E, Source, Camera))
    ->  true
    ;   throw(error(tskmstr(camera_failed(Source, Camera)), _))
    ).

grab_error_(E, _, _) :-
    E = error(Formal, _),
    (   Formal = type_error(_, _)
    ;   Formal = instantiation_error
    ;   Formal = domain_error(vision_source, _)
    ),
    !,
    throw(E).
grab_error_(_, Source, Camera) :-
    throw(error(tskmstr(camera_failed(Source, Camera)), _)).

grab_(Source, _, _, _) :-
    var(Source),
    !,
    instantiation_error(Source).
grab_(file(File), _, _, Image) :-
    !,
    vision_image_read(File, Image).
grab_(dir(Dir), Camera, _, Image) :-
    !,
    member(Ext, [pgm, png]),
    format(atom(File), '~w/cam~d.~w', [Dir, Camera, Ext]),
    exists_file(File),
    !,
    vision_image_read(File, Image).
grab_(device(Index0), Camera, Exposure, Image) :-
    !,
    must_be(nonneg, Index0),
    Index is Index0 + Camera - 1,
    vision_capture_(Index, Exposure, Image).
grab_(Source, _, _, _) :-
    domain_error(vision_source, Source).

                 /*******************************
                 *           ANALYSIS           *
                 *******************************/

%!  vision_blobs(+Image, -Blobs, +Options) is det.
%
%   Blobs is a list of dicts `blob{...}`, one per 8-connected object in
%   scan order, with the keys
%
%       index, area, centroid ([X,Y], camera coordinates),
%       pixel_centroid, holes (count), hole_list ([hole{area, centroid}]),
%       moments (moments{mu20, mu02, mu11, mu30, mu21, mu12, mu03}:
%       central moments, pixels), perimeter, chain ([Nx,Ny,Nd] boundary
%       counts), 'I1', 'I2', 'I3',
%       'S1' (P^2/(4 pi A)), groover (P^2/A), density, bbox
%       ([Xmin,Ymin,Xmax,Ymax] pixels), touches_border (true/false),
%       orientations (orient{hole, prax, max, min, symm}: degrees or none),
%       orientation (prax, degrees or none), corners (the chain's corner
%       count), ecc (sqrt(I2)/I1), dropped_holes (holes under the
%       minimum that were filled).
%
%   With option library(Library) each blob also has `name` (a record's
%   name or 'UNKNOWN'; an object touching the edge is always 'UNKNOWN':
%   identification refuses it), `candidates` (every record that matched;
%   more than one is an ambiguity, resolved by the closest normalised
%   distance) and `orientation` by the record's method, less the record's
%   offset(Deg); `nearest` (the closest record with the object's hole
%   count, or none), its `distance` (the RMS of the features' deviations
%   in units of the record's spread; the object is that record's when it
%   is at most reject(R), 5.0, or with accept(box) when every range of
%   the record holds), `worst` and `worst_z` (the feature that missed
%   most and by how many deviations).
%
%   @error tskmstr(native(vision4pl, What, Detail)) if OpenCV fails
%          (What = opencv) or memory runs out (What = memory)

vision_blobs(Image, Blobs, Options) :-
    must_be(list, Options),
    options_params_(Options, Params),
    (   option(library(Library), Options)
    ->  library_records_(Library, Records),
        Have = true
    ;   Records = [],
        Have = false
    ),
    vision_analyse_(Image, Params, Records, Have, Raw),
    maplist(blob_dict_, Raw, Blobs0),
    (   Have == true
    ->  maplist(apply_offset_(Library), Blobs0, Blobs)
    ;   Blobs = Blobs0
    ).

% The record's offset(Deg) turns the method's direction into the part's
% x axis (e.g. -90 for a T section whose stem is along its -y).
apply_offset_(Library, Blob0, Blob) :-
    (   number(Blob0.orientation),
        memberchk(shape(Blob0.name, Props), Library),
        memberchk(offset(Offset), Props)
    ->  A is Blob0.orientation - Offset,
        angle_norm_(A, Angle),
        Blob = Blob0.put(orientation, Angle)
    ;   Blob = Blob0
    ).

%   Degrees in (-180, 180].
angle_norm_(A0, A) :-
    A1 is A0 - 360*floor(A0/360),
    (   A1 > 180
    ->  A is A1 - 360
    ;   A = A1
    ).

options_params_(Options, params(T, Inv, Clean, Sx, Sy, U0, V0, Weights,
                                MinA, K, MinSeg, Theta, MinHole, MinHoleF,
                                Box, Reject)) :-
    option(threshold(T0), Options, 128),
    (   T0 == otsu
    ->  T = -1
    ;   must_be(between(0, 256), T0),
        T = T0
    ),
    option(invert(Invert), Options, false),
    must_be(boolean, Invert),
    bool_int_(Invert, Inv),
    option(clean(Clean), Options, 1),
    must_be(nonneg, Clean),
    option(calibration(Cal), Options, calibration(1, 1, 0, 0)),
    calibration_(Cal, Sx, Sy, U0, V0, Theta),
    option(perimeter(W), Options, smooth),
    must_be(oneof([raw, corrected, corner, smooth]), W),
    nth0(Weights, [raw, corrected, corner, smooth], W),
    option(min_area(MinA), Options, 1),
    must_be(number, MinA),
    option(min_hole(MinHole), Options, 4),
    must_be(nonneg, MinHole),
    option(min_hole_fraction(MinHoleF), Options, 0.001),
    must_be(between(0.0, 1.0), MinHoleF),
    option(accept(Accept), Options, distance),
    must_be(oneof([distance, box]), Accept),
    (   Accept == box
    ->  Box = 1
    ;   Box = 0
    ),
    option(reject(Reject), Options, 5.0),
    must_be_positive_(Reject),
    (   memberchk(symm(K, MinSeg), Options)
    ->  true
    ;   K = 1.0,
        MinSeg = 0.05
    ),
    must_be_positive_(K),
    must_be(number, MinSeg).

must_be_positive_(X) :-
    must_be(number, X),
    (   X > 0
    ->  true
    ;   domain_error(positive_number, X)
    ).

bool_int_(true, 1).
bool_int_(false, 0).

% calibration(Sx, Sy, U0, V0) is calibration(Sx, Sy, U0, V0, 0)
calibration_(Cal, Sx, Sy, U0, V0, Theta) :-
    (   (   Cal = calibration(Sx, Sy, U0, V0)
        ->  Theta = 0
        ;   Cal = calibration(Sx, Sy, U0, V0, Theta)
        )
    ->  must_be_positive_(Sx),
        must_be_positive_(Sy),
        must_be(number, U0),
        must_be(number, V0),
        must_be(number, Theta)
    ;   type_error(vision_calibration, Cal)
    ).

blob_dict_(Pairs0, Blob) :-
    selectchk(hole_list-Holes0, Pairs0, hole_list-Holes, Pairs1),
    maplist(hole_dict_, Holes0, Holes),
    selectchk(orientations-methods(H, P, Mx, Mn, S), Pairs1,
           orientations-orient{hole:H, prax:P, max:Mx, min:Mn, symm:S},
           Pairs2),
    selectchk(moments-[M20, M02, M11, M30, M21, M12, M03], Pairs2,
              moments-moments{mu20:M20, mu02:M02, mu11:M11, mu30:M30,
                              mu21:M21, mu12:M12, mu03:M03},
              Pairs),
    dict_pairs(Blob, blob, Pairs).

hole_dict_(hole(A, X, Y), hole{area:A, centroid:[X, Y]}).

%!  vision_identify(+Image, +Library, -Objects, +Options) is det.
%
%   The remote-mode answer for a frame: Objects is a list of
%   object(N, Name, X, Y, AngleDeg) in scan order, camera coordinates.
%   Name is a record's name or 'UNKNOWN'; AngleDeg is 0.0 when
%   the record's method gives no direction (a disk) or the object is not
%   identified.  Options as vision_blobs/3; min_area defaults to 20 here
%   so that specks the cleaning left are not reported.

vision_identify(Image, Library, Objects, Options0) :-
    must_be(list, Options0),
    merge_options([library(Library)], Options0, Options1),
    (   option(min_area(_), Options1)
    ->  Options = Options1
    ;   Options = [min_area(20)|Options1]
    ),
    vision_blobs(Image, Blobs, Options),
    maplist(vision_blob_object, Blobs, Objects).

%!  vision_blob_object(+Blob, -Object) is det.
%
%   The object(N, Name, X, Y, AngleDeg) of vision_identify/4 for a blob
%   of vision_blobs/3 with a library.

vision_blob_object(Blob, object(N, Name, X, Y, Angle)) :-
    N = Blob.index,
    [X, Y] = Blob.centroid,
    Name = Blob.name,
    (   number(Blob.orientation)
    ->  Angle = Blob.orientation
    ;   Angle = 0.0
    ).

%!  vision_reference(+Image, -Refs, +Options) is det.
%
%   OpenCV's own reading of the prepared frame, for cross-checks:
%   ref(Area, Cx, Cy, Holes, Moments, HoleList, Chain) per 8-connected
%   component in label order (cv::connectedComponentsWithStats); Holes
%   counted from the two-level hierarchy of cv::findContours; Moments
%   the central moments [Mu20, Mu02, Mu11, Mu30, Mu21, Mu12, Mu03] of
%   cv::moments;
%   HoleList a hole(Area, Cx, Cy) per hole contour, from the 4-connected
%   background components (hole(0.0, -1.0, -1.0) if none is found next
%   to the contour); Chain [Nx, Ny, Nd] the horizontal, vertical and
%   diagonal steps along the object's outer and hole contours.  Pixels.

vision_reference(Image, Refs, Options) :-
    must_be(list, Options),
    options_params_(Options, Params),
    vision_reference_(Image, Params, Refs).

%!  vision_calibrate(+Image, +Targets, -Calibration, +Options) is det.
%
%   Camera calibration from a frame of N >= 3 targets (blobs, in scan
%   order, not all on a line) whose camera coordinates Targets =
%   [X-Y, ...] (mm) are known: the least-squares affine fit of camera to
%   pixel coordinates, read as Calibration = calibration(Sx, Sy, U0, V0,
%   Deg), camera = Rot(Deg) ((x - U0) Sx, (y - V0) Sy): the pixel scale,
%   the pixel position of the camera origin and the turn of the camera's
%   x axis from the image's, the camera's pose in the image plane.  (Its
%   pose in the world is the cell's, doc/world.md.)  Options as
%   vision_blobs/3 (calibration is ignored).
%
%   @error domain_error(vision_targets, Targets) when the frame has not
%          one blob per target, the targets are on a line, or the fit
%          mirrors the image

vision_calibrate(Image, Targets, calibration(Sx, Sy, U0, V0, Deg),
                 Options0) :-
    must_be(list, Targets),
    exclude([O]>>functor(O, calibration, 1), Options0, Options),
    vision_blobs(Image, Blobs, Options),
    length(Targets, N),
    (   N >= 3,
        length(Blobs, N)
    ->  true
    ;   domain_error(vision_targets, Targets)
    ),
    maplist([B, U-V]>>get_dict(pixel_centroid, B, [U, V]), Blobs, UVs),
    pairs_keys_values(Targets, Xs, Ys),
    (   plane_fit_(UVs, Xs, A, B, C),
        plane_fit_(UVs, Ys, D, E, F),
        Det is A*E - B*D,
        Det > 1e-12
    ->  Sx is sqrt(A*A + D*D),
        Sy is sqrt(B*B + E*E),
        Theta is atan2(D, A),
        Deg is Theta * 180 / pi,
        % (U0, V0) = -M^-1 (C, F), M = [A B; D E]
        U0 is -( E*C - B*F) / Det,
        V0 is -(-D*C + A*F) / Det
    ;   domain_error(vision_targets, Targets)
    ).

% Least squares Z = A u + B v + C over the points U-V; fails when the
% points are on a line.
plane_fit_(UVs, Zs, A, B, C) :-
    foldl(normal_sums_, UVs, Zs, s(0,0,0,0,0,0,0,0,0), S),
    S = s(N, Su, Sv, Suu, Suv, Svv, Sz, Suz, Svz),
    cramer3_([[Suu, Suv, Su], [Suv, Svv, Sv], [Su, Sv, N]],
             [Suz, Svz, Sz], [A, B, C]).

normal_sums_(U-V, Z, s(N0, Su0, Sv0, Suu0, Suv0, Svv0, Sz0, Suz0, Svz0),
             s(N, Su, Sv, Suu, Suv, Svv, Sz, Suz, Svz)) :-
    N is N0 + 1, Su is Su0 + U, Sv is Sv0 + V,
    Suu is Suu0 + U*U, Suv is Suv0 + U*V, Svv is Svv0 + V*V,
    Sz is Sz0 + Z, Suz is Suz0 + U*Z, Svz is Svz0 + V*Z.

cramer3_(M, R, [X, Y, Z]) :-
    det3_(M, D),
    abs(D) > 1e-9,
    M = [[A, B, C], [D1, E, F], [G, H, I]],
    R = [R1, R2, R3],
    det3_([[R1, B, C], [R2, E, F], [R3, H, I]], Dx),
    det3_([[A, R1, C], [D1, R2, F], [G, R3, I]], Dy),
    det3_([[A, B, R1], [D1, E, R2], [G, H, R3]], Dz),
    X is Dx / D,
    Y is Dy / D,
    Z is Dz / D.

det3_([[A, B, C], [D, E, F], [G, H, I]], Det) :-
    Det is A*(E*I - F*H) - B*(D*I - F*G) + C*(D*H - E*G).

                 /*******************************
                 *         SHAPE LIBRARY        *
                 *******************************/

%   A library is a list of records
%
%       shape(Name, [holes(N), area(Lo,Hi), perimeter(Lo,Hi), i1(Lo,Hi),
%                    s1(Lo,Hi), density(Lo,Hi), method(Method)
%                    [, offset(Deg)]])
%
%   Method: hole | prax | max | min | symm(K, MinSegmentRad).

library_records_(Library, Records) :-
    must_be(list, Library),
    maplist(record_rec_, Library, Records).

record_rec_(Record, rec(Name, Holes, A0, A1, P0, P1, I0, I1, S0, S1, D0, D1,
                        M, K, MinSeg, Spreads, HoleSpreads)) :-
    must_be_record_(Record),
    Record = shape(Name, Props),
    memberchk(holes(Holes), Props),
    memberchk(area(A0, A1), Props),
    memberchk(perimeter(P0, P1), Props),
    memberchk(i1(I0, I1), Props),
    memberchk(s1(S0, S1), Props),
    memberchk(density(D0, D1), Props),
    memberchk(method(Method), Props),
    (   Method = symm(K, MinSeg)
    ->  M = symm
    ;   M = Method,
        K = 1.0,
        MinSeg = 0.0
    ),
    (   memberchk(spread(Spread), Props)
    ->  maplist([T, s(F, Mean, Sd)]>>(T =.. [F, Mean, Sd]), Spread,
                Spreads)
    ;   % a record without one (hand-made, or taught before spreads):
        % the ranges' middles, a quarter of their widths
        maplist([F-Lo-Hi, s(F, Mean, Sd)]>>( Mean is (Lo + Hi)/2,
                                             Sd is (Hi - Lo)/4 ),
                [area-A0-A1, i1-I0-I1, s1-S0-S1, density-D0-D1], Spreads)
    ),
    option(hole_fractions(HoleSpreads), Props, []).

must_be_record_(Record) :-
    (   var(Record)
    ->  instantiation_error(Record)
    ;   Record = shape(Name, Props),
        atom(Name),
        is_list(Props),
        memberchk(holes(H), Props), integer(H), H >= 0,
        forall(member(F, [area, perimeter, i1, s1, density]),
               ( T =.. [F, Lo, Hi], memberchk(T, Props),
                 number(Lo), number(Hi) )),
        memberchk(method(M), Props),
        method_(M),
        (   memberchk(offset(O), Props)
        ->  number(O)
        ;   true
        ),
        (   memberchk(spread(Spread), Props)
        ->  is_list(Spread),
            forall(member(T, Spread),
                   ( T =.. [F, Mean, Sd],
                     memberchk(F, [area, i1, ecc, s1, density]),
                     number(Mean), number(Sd) ))
        ;   true
        ),
        (   memberchk(hole_fractions(HF), Props)
        ->  is_list(HF),
            forall(member(HM-HS, HF), (number(HM), number(HS)))
        ;   true
        )
    ->  true
    ;   type_error(vision_shape_record, Record)
    ).

method_(hole).
method_(prax).
method_(max).
method_(min).
method_(symm(K, MinSeg)) :-
    number(K), K > 0,
    number(MinSeg).

%!  vision_library_load(+File, -Library) is det.
%
%   Read a shape file: `shape(Name, Props).` terms, comments allowed.
%
%   @error existence_error(file, File)
%   @error type_error(vision_shape_record, Term) for a bad record

vision_library_load(File, Library) :-
    must_be(atomic, File),
    (   exists_file(File)
    ->  true
    ;   existence_error(file, File)
    ),
    setup_call_cleanup(
        open(File, read, In),
        read_records_(In, Library),
        close(In)).

read_records_(In, Records) :-
    read_term(In, Term, []),
    (   Term == end_of_file
    ->  Records = []
    ;   must_be_record_(Term),
        Records = [Term|Rest],
        read_records_(In, Rest)
    ).

%!  vision_library_save(+File, +Library) is det.

vision_library_save(File, Library) :-
    must_be(atomic, File),
    must_be(list, Library),
    maplist(must_be_record_, Library),
    setup_call_cleanup(
        open(File, write, Out),
        ( format(Out, "% VISYS shape library (doc/vision.md)~n", []),
          forall(member(R, Library),
                 format(Out, "~q.~n", [R])) ),
        close(Out)).

%!  vision_library_put(+Record, +Library0, -Library) is det.
%
%   Library0 with Record added, or replacing the record of the same name.

vision_library_put(Record, Library0, Library) :-
    must_be_record_(Record),
    must_be(list, Library0),
    Record = shape(Name, _),
    (   selectchk(shape(Name, _), Library0, Record, Library1)
    ->  Library = Library1
    ;   append(Library0, [Record], Library)
    ).

%!  vision_library_delete(+Name, +Library0, -Library) is det.
%
%   @error existence_error(vision_shape, Name)

vision_library_delete(Name, Library0, Library) :-
    must_be(atom, Name),
    must_be(list, Library0),
    (   selectchk(shape(Name, _), Library0, Library1)
    ->  Library = Library1
    ;   existence_error(vision_shape, Name)
    ).

%!  vision_library_record(?Name, +Library, -Record) is nondet.
%
%   Semidet when Name is given.

vision_library_record(Name, Library, Record) :-
    must_be(list, Library),
    Record = shape(Name, _),
    (   atom(Name)
    ->  memberchk(Record, Library)
    ;   member(Record, Library)
    ).

                 /*******************************
                 *            TEACH             *
                 *******************************/

%!  vision_teach(+Name, +Blobs, -Record, +Options) is det.
%
%   4.2.2 teach cycle: a record for Name from the blobs of N >= 2 shots
%   of one object, each range the mean +- 2 standard deviations (sample
%   deviation), but at least +- Margin * |mean| so that identical shots
%   still leave room for the noise of the next frame.
%
%   Options: method(M) (prax), margin(Margin) (0.02), sigmas(K) (2, the
%   thesis; 3 lets fewer good shots fall outside), angles(Degs): the
%   true angle of the part's x axis in each shot; the record then gets
%   offset(O), the mean of the method's angle less the true one, when
%   that difference is consistent (mean resultant length at least 0.9;
%   not so for a method that gives no direction or a direction modulo
%   180 on the part).  The blobs must come from vision_blobs/3 with the
%   method's symm(K, MinSeg) for SYMM.
%
%   @error domain_error(vision_teach_shots, Blobs) with fewer than 2
%   @error tskmstr(teach_holes_differ(Counts)) if the shots disagree on
%          the number of holes

vision_teach(Name, Shots, shape(Name, Props), Options) :-
    must_be(atom, Name),
    must_be(list, Shots),
    option(views(Views), Options, []),
    must_be(list, Views),
    append(Shots, Views, Blobs),
    length(Blobs, N),
    (   N >= 2
    ->  true
    ;   domain_error(vision_teach_shots, Shots)
    ),
    option(method(Method), Options, prax),
    (   method_(Method)
    ->  true
    ;   domain_error(vision_method, Method)
    ),
    option(margin(Margin), Options, 0.02),
    must_be(number, Margin),
    option(sigmas(Sigmas), Options, 2),
    must_be(number, Sigmas),
    maplist(get_dict(holes), Blobs, HoleCounts),
    sort(HoleCounts, Distinct),
    (   Distinct = [Holes]
    ->  true
    ;   throw(error(tskmstr(teach_holes_differ(HoleCounts)), _))
    ),
    foldl(teach_range_(Blobs, Sigmas-Margin),
          [area-area, perimeter-perimeter, i1-'I1', s1-'S1',
           density-density],
          Ranges, []),
    teach_spread_(Blobs, Spread),
    teach_hole_fractions_(Blobs, Holes, HoleFractions),
    (   option(angles(Angles), Options),
        must_be(list(number), Angles),
        teach_offset_(Method, Shots, Angles, Offset)
    ->  OffsetProps = [offset(Offset)]
    ;   OffsetProps = []
    ),
    append([[holes(Holes)], Ranges, [spread(Spread)], HoleFractions,
            [method(Method)], OffsetProps], Props).

% The mean and sample deviation of each identification feature.
teach_spread_(Blobs, Spread) :-
    maplist([F-Key, T]>>( maplist(blob_value_(Key), Blobs, Vs),
                          mean_sd_(Vs, M, Sd),
                          T =.. [F, M, Sd] ),
            [area-area, i1-'I1', ecc-ecc, s1-'S1', density-density],
            Spread).

blob_value_(Key, Blob, V) :-
    (   get_dict(Key, Blob, V)
    ->  true
    ;   Key == ecc              % a blob dict made by hand, without ecc
    ->  V = 0.0
    ;   existence_error(key, Key)
    ).

% Each hole's area as a fraction of the object's, largest first.
teach_hole_fractions_(_, 0, []) :-
    !.
teach_hole_fractions_(Blobs, Holes, [hole_fractions(MSs)]) :-
    (   maplist([B, Fs]>>blob_hole_fractions_(B, Fs), Blobs, Fss)
    ->  numlist(1, Holes, Is),
        maplist(hole_fraction_spread_(Fss), Is, MSs)
    ;   MSs = []
    ).

% The mean and deviation of the I-th hole's fraction over the shots.
hole_fraction_spread_(Fss, I, M-Sd) :-
    maplist(nth1(I), Fss, Vs),
    mean_sd_(Vs, M, Sd).

blob_hole_fractions_(B, Fs) :-
    get_dict(hole_list, B, Hs),
    A = B.area,
    maplist([H, F]>>(get_dict(area, H, HA), F is -HA / A), Hs, Neg),
    msort(Neg, Sorted),
    maplist([N, F]>>(F is -N), Sorted, Fs).

% The circular mean of the method's angle less the true angle; fails
% when the differences scatter.
teach_offset_(Method, Blobs, Angles, Offset) :-
    (   Method = symm(_, _)
    ->  Key = symm
    ;   Key = Method
    ),
    must_be(list, Angles),
    (   length(Angles, N), length(Blobs, N)
    ->  true
    ;   domain_error(vision_teach_angles, Angles)
    ),
    foldl(offset_sum_(Key), Blobs, Angles, 0.0-0.0, Sx-Sy),
    length(Blobs, N),
    sqrt(Sx*Sx + Sy*Sy) >= 0.9 * N,
    Offset is atan2(Sy, Sx) * 180 / pi.

offset_sum_(Key, Blob, True, X0-Y0, X-Y) :-
    get_dict(Key, Blob.orientations, A),
    (   number(A)
    ->  R is (A - True) * pi / 180,
        X is X0 + cos(R),
        Y is Y0 + sin(R)
    ;   X = X0,
        Y = Y0
    ).

%!  vision_turn(+Image, +Deg, -Turned, +Options) is det.
%
%   Image turned Deg degrees (+x towards +y, clockwise on the screen)
%   about its centre, on a canvas that holds all of it, the edge pixels
%   repeated outside.  Right angles are exact (pixels permuted); other
%   angles resampled by interpolation(nearest|bilinear) (bilinear).

vision_turn(Image, Deg, Turned, Options) :-
    must_be(number, Deg),
    must_be(list, Options),
    option(interpolation(Interp), Options, bilinear),
    must_be(oneof([nearest, bilinear]), Interp),
    (   Interp == bilinear
    ->  Bil = true
    ;   Bil = false
    ),
    vision_turn_(Image, Deg, Bil, Turned).

%!  vision_views(+Image, -Blobs, +Options) is det.
%
%   The largest object of Image that does not touch the edge, seen
%   turned: cut out (other objects replaced by the background grey),
%   resampled at each angle with a random sub-pixel shift, thresholded
%   at the image's own threshold (threshold(N) or Otsu's) plus each
%   jitter, pixel noise added, then cleaned and described as any frame.
%   Blobs has one blob dict (as vision_blobs/3) per angle and jitter
%   whose object stays clear of the edge; positions are in the view's
%   own canvas.  Options:
%   angles(Degs) (required; image frame, +x towards +y), jitter(Levels)
%   ([0]), interpolation(nearest|bilinear) (bilinear), noise(P) (0),
%   blur(Bool) (a 3x3 box blur before the threshold, false), seed(S)
%   (1), and the analysis options of vision_blobs/3; with library(L)
%   each view is identified as by vision_blobs/3.

vision_views(Image, Blobs, Options) :-
    must_be(list, Options),
    options_params_(Options, Params),
    (   option(angles(Angles), Options)
    ->  must_be(list(number), Angles)
    ;   existence_error(option, angles)
    ),
    option(jitter(Jitter), Options, [0]),
    must_be(list(integer), Jitter),
    option(interpolation(Interp), Options, bilinear),
    must_be(oneof([nearest, bilinear]), Interp),
    (   Interp == bilinear
    ->  Bil = true
    ;   Bil = false
    ),
    option(noise(Noise), Options, 0.0),
    must_be(between(0.0, 1.0), Noise),
    option(blur(Blur), Options, false),
    must_be(boolean, Blur),
    option(seed(Seed), Options, 1),
    must_be(nonneg, Seed),
    Seed32 is Seed /\ 0x7fffffff,
    (   option(library(Library), Options)
    ->  library_records_(Library, Records),
        Have = true
    ;   Records = [],
        Have = false
    ),
    vision_views_(Image, Params, Angles,
                  view(Jitter, Bil, Noise, Blur, Seed32), Records, Have, Raw),
    maplist(blob_dict_, Raw, Blobs0),
    (   Have == true
    ->  maplist(apply_offset_(Library), Blobs0, Blobs)
    ;   Blobs = Blobs0
    ).

%!  vision_teach_images(+Name, +Images, -Record, +Options) is det.
%
%   Teach Name from one or more images (blobs of vision_image_read/2),
%   the largest object clear of the edge in each, at any angles.  Besides
%   those shots it synthesises views (vision_views/3): each shot turned
%   every view_step(D) degrees (15), with nearest resampling and with
%   bilinear resampling and a 1-pixel blur (which with the threshold's
%   jitter moves an edge along the pixel grid by a whole pixel at right
%   angles), thresholded at the image's threshold and at +- jitter(J)
%   grey levels (10), with pixel noise(P) (0.005, the cell's cameras).
%   The record's spread and ranges come from shots and views together;
%   with angles(Degs) (the true angle of the part's x axis in each
%   image) its offset comes from the shots.  Other options: those of
%   vision_teach/4 and the analysis options of vision_blobs/3 (give the
%   method's symm(K, MinSeg) for SYMM).
%
%   @error tskmstr(no_object_in(Image)) when an image has no object
%          clear of its edge

vision_teach_images(Name, Images, Record, Options) :-
    must_be(atom, Name),
    must_be(list, Images),
    (   Images == []
    ->  domain_error(vision_teach_shots, Images)
    ;   true
    ),
    option(view_step(Step), Options, 15),
    must_be_positive_(Step),
    option(jitter(J), Options, 10),
    must_be(nonneg, J),
    option(noise(Noise), Options, 0.005),
    option(seed(Seed), Options, 1),
    exclude([O]>>( functor(O, F, _),
                   memberchk(F, [library, angles, noise, seed, jitter]) ),
            Options, AOpts0),
    (   option(method(symm(K, MinSeg)), Options)
    ->  AOpts = [symm(K, MinSeg)|AOpts0]
    ;   AOpts = AOpts0
    ),
    Last is 360 - Step/2,
    findall(A, ( between(0, 1000, I), A is I*Step, A < Last ), Angles),
    NegJ is -J,
    sort([0, J, NegJ], Jitters),
    maplist(image_shot_(AOpts), Images, Shots),
    foldl(image_views_(AOpts, Angles, Jitters, Noise), Images, Viewss,
          Seed, _),
    append(Viewss, Views),
    Shots = [S0|_],
    get_dict(holes, S0, H0),
    include([B]>>get_dict(holes, B, H0), Views, Views1),
    vision_teach(Name, Shots, Record, [views(Views1)|Options]).

image_shot_(AOpts, Image, Blob) :-
    vision_blobs(Image, Blobs, AOpts),
    include([B]>>get_dict(touches_border, B, false), Blobs, Inside),
    (   Inside == []
    ->  throw(error(tskmstr(no_object_in(Image)), _))
    ;   map_list_to_pairs([B, A]>>(get_dict(area, B, A0), A is -A0),
                          Inside, Pairs),
        keysort(Pairs, [_-Blob|_])
    ).

image_views_(AOpts, Angles, Jitters, Noise, Image, Views, Seed0, Seed) :-
    Seed1 is Seed0 + 1,
    Seed is Seed0 + 2,
    VOpts = [angles(Angles), jitter(Jitters), noise(Noise)|AOpts],
    vision_views(Image, V1, [interpolation(nearest), seed(Seed0)|VOpts]),
    vision_views(Image, V2, [interpolation(bilinear), blur(true),
                             seed(Seed1)|VOpts]),
    append(V1, V2, Views).

%!  vision_teach_silhouette(+Name, +Silhouette, -Record, +Options) is det.
%
%   Teach Name from N renders of a part silhouette (mm, part frame, as in
%   a cell's part types) at random placements with salt-and-pepper
%   noise, as a camera of the cell would see it; shots that touch the
%   image edge are skipped.  Options: shots(N) (12), noise(P) (0.005),
%   seed(S) (1), scale(MmPerPixel) (1.25), image(W, H) (512 x 128),
%   turn(Lo, Hi) the range of the random angles (0, 360),
%   clean(I) (1), perimeter(W) (smooth), and those of vision_teach/4
%   (method, margin).  The record has the offset that makes the
%   reported angle the part's x axis.  The placements come from the
%   random generator seeded with seed(S) (set_random/1), so a teach is
%   reproducible.

vision_teach_silhouette(Name, Silhouette, Record, Options) :-
    must_be(atom, Name),
    option(shots(N), Options, 12),
    must_be(positive_integer, N),
    option(noise(Noise), Options, 0.005),
    option(seed(Seed), Options, 1),
    option(scale(Scale), Options, 1.25),
    (   memberchk(image(W, H), Options)
    ->  must_be(positive_integer, W),
        must_be(positive_integer, H)
    ;   W = 512,
        H = 128
    ),
    option(clean(Clean), Options, 1),
    option(perimeter(Weights), Options, smooth),
    option(method(Method), Options, prax),
    (   Method = symm(K, MinSeg)
    ->  SymmOpt = [symm(K, MinSeg)]
    ;   SymmOpt = []
    ),
    BlobOpts = [ calibration(calibration(Scale, Scale, -0.5, -0.5)),
                 clean(Clean), perimeter(Weights), min_area(20)
               | SymmOpt ],
    (   memberchk(turn(Lo, Hi), Options)
    ->  must_be(number, Lo),
        must_be(number, Hi)
    ;   Lo = 0,
        Hi = 360
    ),
    set_random(seed(Seed)),
    MaxTries is 20 * N,
    shots_(N, MaxTries, Silhouette, Scale, W, H, Lo-Hi, Noise, BlobOpts,
           Blobs, Angles),
    modal_holes_(Blobs, Angles, Blobs1, Angles1),
    vision_teach(Name, Blobs1, Record, [angles(Angles1)|Options]).

% Noise can fill a small hole or open a new one in a shot; teach from
% the shots with the most common number of holes, as a user would
% reject the odd picture.
modal_holes_(Blobs, Angles, Blobs1, Angles1) :-
    maplist(get_dict(holes), Blobs, Hs),
    msort(Hs, Sorted),
    clumped(Sorted, Counts),
    transpose_pairs(Counts, ByCount),
    last(ByCount, _-Mode),
    pairs_keys_values(Pairs, Blobs, Angles),
    include(holes_are_(Mode), Pairs, Kept),
    pairs_keys_values(Kept, Blobs1, Angles1).

holes_are_(Mode, Blob-_) :-
    get_dict(holes, Blob, Mode).

shots_(0, _, _, _, _, _, _, _, _, [], []) :-
    !.
shots_(N, Tries, Silhouette, Scale, W, H, Lo-Hi, Noise, BlobOpts,
       Blobs, Angles) :-
    (   Tries =< 0
    ->  domain_error(vision_silhouette_fits_image, Silhouette)
    ;   true
    ),
    Tries1 is Tries - 1,
    random(R1), random(R2), random(R3),
    X is W * Scale * (0.3 + 0.4*R1),
    Y is H * Scale * (0.4 + 0.2*R2),
    Deg is Lo + (Hi - Lo) * R3,
    random_between(1, 1000000, NoiseSeed),
    vision_silhouette_shapes(Silhouette, place(X, Y, Deg), Scale, Shapes),
    setup_call_cleanup(
        vision_render_image(W, H, Shapes, Img,
                            [noise(Noise), seed(NoiseSeed)]),
        vision_blobs(Img, Found, BlobOpts),
        vision_image_close(Img)),
    (   Found = [Blob],
        Blob.touches_border == false
    ->  Blobs = [Blob|Blobs1],
        Angles = [Deg|Angles1],
        N1 is N - 1
    ;   Blobs = Blobs1,
        Angles = Angles1,
        N1 = N
    ),
    shots_(N1, Tries1, Silhouette, Scale, W, H, Lo-Hi, Noise, BlobOpts,
           Blobs1, Angles1).
teach_range_(Blobs, Sigmas-Margin, Field-Key, [Range|Rs], Rs) :-
    maplist(get_dict(Key), Blobs, Values),
    mean_sd_(Values, Mean, Sd),
    Half is max(Sigmas*Sd, Margin*abs(Mean)),
    Lo is Mean - Half,
    Hi is Mean + Half,
    Range =.. [Field, Lo, Hi].

mean_sd_(Values, Mean, Sd) :-
    length(Values, N),
    sum_list(Values, Sum),
    Mean is Sum / N,
    foldl([V, S0, S]>>(S is S0 + (V-Mean)**2), Values, 0.0, SS),
    Sd is sqrt(SS / max(1, N - 1)).

                 /*******************************
                 *           MESSAGES           *
                 *******************************/

prolog:message(error(tskmstr(E), _)) -->
    vision_message_(E).

vision_message_(camera_failed(Source, Camera)) -->
    [ 'VISYS: camera ~w gave no frame (source ~q)'-[Camera, Source] ].
vision_message_(no_object_in(Image)) -->
    [ 'VISYS: no object clear of the edge in ~p'-[Image] ].
vision_message_(teach_holes_differ(Counts)) -->
    [ 'VISYS: the shots disagree on the number of holes: ~w'-[Counts] ].

/*  visys: the VISYS program (thesis 4.2.2) over the vision library.

        swipl vision/visys.pl SUBCOMMAND [--option=value ...] [ARG ...]

    features IMAGE...   one JSON object per blob
    orient IMAGE...     every orientation method for every blob (ORIENT)
    teach               a shape record from shots (local mode teach cycle)
    edit                the shape editor: list, show, create, set, delete
    station             remote mode over a link (doc/protocols.md)

    See doc/vision.md for every option.
*/
:- module(visys, []).
:- use_module(library(main)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(http/json)).
:- use_module(library(socket)).
:- use_module(vision).
:- use_module(station).
:- use_module('../prolog/links/link').
:- use_module('../prolog/world/cell').

:- initialization(main, main).

main(Argv) :-
    catch(argv_options(Argv, Positional, Options), E,
          ( print_message(error, E), halt(2) )),
    (   Positional = [Command|Args]
    ->  catch(command_(Command, Args, Options), E,
              ( print_message(error, E), halt(1) ))
    ;   argv_usage(debug),
        halt(2)
    ).

% Options, as `--name=value` or `--name value` (argv_options/3).
opt_type(threshold, threshold, integer|oneof([otsu])).
opt_type(invert,    invert,    boolean).
opt_type(clean,     clean,     nonneg).
opt_type(scale,     scale,     number).
opt_type(calibration, calibration, atom).
opt_type(perimeter, perimeter, oneof([smooth, corner, raw, corrected])).
opt_type(min_hole,  min_hole,  number).
opt_type(min_hole_fraction, min_hole_fraction, number).
opt_type(accept,    accept,    oneof([distance, box])).
opt_type(reject,    reject,    number).
opt_type(angles,    angles,    atom).
opt_type(view_step, view_step, number).
opt_type(jitter,    jitter,    nonneg).
opt_type(min_area,  min_area,  number).
opt_type(k,         k,         number).
opt_type(min_segment, min_segment, number).
opt_type(library,   library,   atom).
opt_type(name,      name,      atom).
opt_type(method,    method,    atom).
opt_type(sigmas,    sigmas,    number).
opt_type(margin,    margin,    number).
opt_type(cell,      cell,      atom).
opt_type(type,      type,      atom).
opt_type(camera,    camera,    natural).
opt_type(shots,     shots,     natural).
opt_type(noise,     noise,     number).
opt_type(seed,      seed,      nonneg).
opt_type(turn,      turn,      atom).
opt_type(link,      link,      atom).
opt_type(pty,       pty,       boolean).
opt_type(listen,    listen,    nonneg).
opt_type(source,    source,    atom).
opt_type(cameras,   cameras,   atom).

opt_help(help(usage),
         " features|orient|teach|edit|station [option ...] [arg ...]").
opt_help(help(footer), "See doc/vision.md.").
opt_help(threshold, "Grey level from which a pixel is on, or otsu (128)").
opt_help(invert,    "Dark objects on a light background").
opt_help(clean,     "Shrink/grow iterations (1)").
opt_help(scale,     "mm per pixel: camera coordinates from the corner").
opt_help(calibration, "SX,SY,U0,V0[,DEG]: camera = Rot(DEG) ((x - U0) SX, \c
                       (y - V0) SY)").
opt_help(perimeter, "Perimeter estimator: smooth (default), corner, raw, \c
                     corrected").
opt_help(min_hole,  "Holes under this many pixels are filled (4)").
opt_help(min_hole_fraction, "Holes under this fraction of the object are \c
                             filled (0.001)").
opt_help(accept,    "Identify by distance (default) or by the box of \c
                     ranges").
opt_help(reject,    "Distance beyond which an object is UNKNOWN (5)").
opt_help(angles,    "teach: the true angle of each image, A1,A2,...").
opt_help(view_step, "teach: synthesised views every this many degrees (15)").
opt_help(jitter,    "teach: threshold jitter of the views, grey levels (10)").
opt_help(min_area,  "Ignore blobs under this many pixels").
opt_help(k,         "SYMM circle constant K").
opt_help(min_segment, "SYMM lower bound on a segment (radians, 0.05)").
opt_help(library,   "Shape library file").
opt_help(name,      "teach: the record's name").
opt_help(method,    "teach: hole, prax, max, min or symm").
opt_help(sigmas,    "teach: ranges of mean +- this many deviations").
opt_help(margin,    "teach: least half-width, a fraction of the mean").
opt_help(cell,      "A cell file: teach from its silhouettes; station \c
                     scales").
opt_help(type,      "teach: the cell's part type").
opt_help(camera,    "teach: the cell's camera (2)").
opt_help(shots,     "teach: rendered shots (12)").
opt_help(noise,     "teach: pixel flip probability of the shots").
opt_help(seed,      "teach: random seed").
opt_help(turn,      "teach: range of angles LO:HI (0:360)").
opt_help(link,      "station: tty path, pty:PATH or tcp:HOST:PORT").
opt_help(pty,       "station: make a pty and print its path").
opt_help(listen,    "station: serve TCP on this port (0: any), print it").
opt_help(source,    "station: dir:D, file:F or device:N").
opt_help(cameras,   "station: camera numbers served (1,2)").

command_(features, Images, Options) :-
    !,
    must_have_args_(Images),
    analysis_options_(Options, AOpts),
    forall(member(File, Images),
           ( image_blobs_(File, AOpts, Blobs),
             forall(member(B, Blobs), print_json_(File, B)) )).
command_(orient, Images, Options) :-
    !,
    must_have_args_(Images),
    analysis_options_(Options, AOpts),
    forall(member(File, Images),
           ( image_blobs_(File, AOpts, Blobs),
             forall(member(B, Blobs), print_orient_(File, B)) )).
command_(teach, Images, Options) :-
    !,
    library_file_(Options, LibFile),
    library_or_empty_(LibFile, Lib0),
    teach_record_(Images, Options, Record),
    vision_library_put(Record, Lib0, Lib),
    vision_library_save(LibFile, Lib),
    Record = shape(Name, _),
    format("taught ~w into ~w~n", [Name, LibFile]).
command_(edit, Args, Options) :-
    !,
    library_file_(Options, LibFile),
    library_or_empty_(LibFile, Lib0),
    edit_(Args, Lib0, Lib),
    (   Lib == Lib0
    ->  true
    ;   vision_library_save(LibFile, Lib)
    ).
command_(station, [], Options) :-
    !,
    station_(Options).
command_(Command, _, _) :-
    domain_error(visys_command, Command).

must_have_args_(Args) :-
    (   Args == []
    ->  throw(error(existence_error(argument, 'IMAGE'), _))
    ;   true
    ).

                 /*******************************
                 *     FEATURES AND ORIENT      *
                 *******************************/

% --threshold=N|otsu --invert --clean=N --scale=S or
% --calibration=SX,SY,U0,V0 --perimeter=smooth|corner|raw|corrected
% --min_area=A --min_hole=N --min_hole_fraction=F --accept=distance|box
% --reject=R --k=K --min_segment=R --library=F
analysis_options_(Options, AOpts) :-
    foldl(analysis_option_(Options),
          [threshold, invert, clean, perimeter, min_area, min_hole,
           min_hole_fraction, accept, reject], [], A0),
    (   option(calibration(C), Options)
    ->  calibration_option_(C, Cal),
        A1 = [calibration(Cal)|A0]
    ;   option(scale(S), Options)
    ->  A1 = [calibration(calibration(S, S, -0.5, -0.5))|A0]
    ;   A1 = A0
    ),
    (   option(k(K), Options)
    ->  option(min_segment(MinSeg), Options, 0.05),
        A2 = [symm(K, MinSeg)|A1]
    ;   A2 = A1
    ),
    (   option(library(File), Options)
    ->  vision_library_load(File, Lib),
        AOpts = [library(Lib)|A2]
    ;   AOpts = A2
    ).

% --calibration=SX,SY,U0,V0[,DEG]
calibration_option_(A, Cal) :-
    (   atomic_list_concat(Parts, ',', A),
        maplist([P, N]>>atom_number(P, N), Parts, Ns),
        (   Ns = [Sx, Sy, U0, V0]
        ->  Cal = calibration(Sx, Sy, U0, V0)
        ;   Ns = [Sx, Sy, U0, V0, Deg],
            Cal = calibration(Sx, Sy, U0, V0, Deg)
        )
    ->  true
    ;   domain_error(visys_calibration, A)
    ).

analysis_option_(Options, Name, A0, A) :-
    Opt =.. [Name, V],
    (   option(Opt, Options)
    ->  A = [Opt|A0]
    ;   A = A0
    ),
    ignore(V = none).

image_blobs_(File, AOpts, Blobs) :-
    setup_call_cleanup(vision_image_read(File, I),
                       vision_blobs(I, Blobs, AOpts),
                       vision_image_close(I)).

print_json_(File, Blob) :-
    dict_pairs(Blob, _, Pairs0),
    maplist(json_pair_, Pairs0, Pairs),
    dict_pairs(Json, json, [image-File|Pairs]),
    json_write_dict(current_output, Json, [width(0)]),
    nl.

json_pair_(K-V0, K-V) :-
    json_value_(V0, V).

json_value_(none, null) :- !.
json_value_(D0, D) :-
    is_dict(D0),
    !,
    dict_pairs(D0, T, P0),
    maplist(json_pair_, P0, P),
    dict_pairs(D, T, P).
json_value_(L0, L) :-
    is_list(L0),
    !,
    maplist(json_value_, L0, L).
json_value_(V, V).

% Figure 4.6: each method's angle for the object, for the user to pick.
print_orient_(File, B) :-
    [X, Y] = B.centroid,
    format("~w object ~d at (~2f, ~2f)~@~n",
           [File, B.index, X, Y, name_(B)]),
    O = B.orientations,
    forall(member(M-Key, ['HOLE'-hole, 'PRAX'-prax, 'MAX'-max, 'MIN'-min,
                          'SYMM'-symm]),
           ( get_dict(Key, O, A),
             (   number(A)
             ->  format("  ~w~t~8|~2f~n", [M, A])
             ;   format("  ~w~t~8|no direction~n", [M])
             ) )).

name_(B) :-
    (   get_dict(name, B, Name)
    ->  format(" ~w", [Name])
    ;   true
    ).

                 /*******************************
                 *            TEACH             *
                 *******************************/

library_file_(Options, File) :-
    (   option(library(File), Options)
    ->  true
    ;   throw(error(existence_error(option, library), _))
    ).

library_or_empty_(File, Lib) :-
    (   exists_file(File)
    ->  vision_library_load(File, Lib)
    ;   Lib = []
    ).

% --method=hole|prax|max|min|symm (with --k, --min_segment) or a term
method_option_(Options, Method) :-
    option(method(M0), Options, prax),
    (   M0 == symm
    ->  option(k(K), Options, 1.0),
        option(min_segment(MinSeg), Options, 0.05),
        Method = symm(K, MinSeg)
    ;   atom(M0), sub_atom(M0, _, _, _, '(')
    ->  term_to_atom(Method, M0)
    ;   Method = M0
    ).

teach_options_(Options, TOpts) :-
    method_option_(Options, Method),
    findall(O, ( member(O, Options),
                 functor(O, N, 1),
                 memberchk(N, [margin, sigmas, shots, noise, seed,
                               clean, perimeter]) ),
            T0),
    (   option(turn(T), Options)
    ->  atomic_list_concat([LoA, HiA], :, T),
        atom_number(LoA, Lo),
        atom_number(HiA, Hi),
        T1 = [turn(Lo, Hi)|T0]
    ;   T1 = T0
    ),
    TOpts = [method(Method)|T1].

% From the silhouette of a part type in a cell, as its camera sees it.
teach_record_([], Options, Record) :-
    option(cell(CellFile), Options),
    !,
    (   option(type(Type), Options)
    ->  true
    ;   throw(error(existence_error(option, type), _))
    ),
    option(camera(CamId), Options, 2),
    cell_load(CellFile, Cell),
    (   cell_part_type(Cell, Type, Props),
        memberchk(silhouette(Silhouette), Props)
    ->  true
    ;   existence_error(part_type, Type)
    ),
    (   cell_camera(Cell, CamId, CamProps)
    ->  option(scale(Scale), CamProps, 1.25),
        (   memberchk(image(W, H), CamProps)
        ->  true
        ;   W = 512, H = 128
        )
    ;   existence_error(camera, CamId)
    ),
    option(name(Name), Options, Type),
    teach_options_(Options, TOpts),
    vision_teach_silhouette(Name, Silhouette, Record,
                            [scale(Scale), image(W, H)|TOpts]).
% From image files, one object in each, at any angles (--angles=A1,...
% the true ones), with synthesised views (vision_teach_images/4).
teach_record_(Images, Options, Record) :-
    must_have_args_(Images),
    (   option(name(Name), Options)
    ->  true
    ;   throw(error(existence_error(option, name), _))
    ),
    exclude([O]>>functor(O, library, 1), Options, NoLib),
    analysis_options_(NoLib, AOpts0),    % --library is the output here
    teach_options_(Options, TOpts),
    option(method(Method), TOpts),
    (   Method = symm(K, MinSeg)
    ->  AOpts = [symm(K, MinSeg)|AOpts0]
    ;   AOpts = AOpts0
    ),
    (   option(angles(AnglesA), Options)
    ->  angles_option_(AnglesA, Angles, Images),
        AngleOpts = [angles(Angles)]
    ;   AngleOpts = []
    ),
    findall(O, ( member(O, Options),
                 functor(O, N, 1),
                 memberchk(N, [view_step, jitter]) ),
            ViewOpts),
    append([AngleOpts, ViewOpts, TOpts, AOpts], Opts),
    setup_call_cleanup(
        maplist(read_image_, Images, Imgs),
        catch(vision_teach_images(Name, Imgs, Record, Opts),
              error(tskmstr(no_object_in(Img)), _),
              ( nth1(I, Imgs, Img),
                nth1(I, Images, File),
                throw(error(tskmstr(no_object_in(File)), _)) )),
        maplist(vision_image_close, Imgs)).

read_image_(File, Image) :-
    vision_image_read(File, Image).

% --angles=A1,A2,...: one number per image
angles_option_(A, Angles, Images) :-
    (   atom_number(A, N)
    ->  Angles = [N]
    ;   atomic_list_concat(Parts, ',', A),
        maplist([P, N]>>atom_number(P, N), Parts, Angles)
    ->  true
    ;   domain_error(visys_angles, A)
    ),
    length(Images, NI),
    (   length(Angles, NI)
    ->  true
    ;   domain_error(visys_angles_per_image, A)
    ).

                 /*******************************
                 *         SHAPE EDITOR         *
                 *******************************/

edit_([list], Lib, Lib) :-
    !,
    forall(member(shape(N, Props), Lib),
           ( memberchk(holes(H), Props),
             memberchk(method(M), Props),
             format("~w~t~20|holes ~d  method ~q~n", [N, H, M]) )).
edit_([show, Name0], Lib, Lib) :-
    !,
    name_atom_(Name0, Name),
    (   memberchk(shape(Name, Props), Lib)
    ->  format("~w~n", [Name]),
        forall(member(P, Props), format("  ~q~n", [P]))
    ;   existence_error(vision_shape, Name)
    ).
edit_([delete, Name0], Lib0, Lib) :-
    !,
    name_atom_(Name0, Name),
    vision_library_delete(Name, Lib0, Lib).
edit_([create, Name0|Sets], Lib0, Lib) :-
    !,
    name_atom_(Name0, Name),
    (   memberchk(shape(Name, _), Lib0)
    ->  permission_error(create, vision_shape, Name)
    ;   true
    ),
    foldl(set_field_, Sets, [], Props0),
    reverse(Props0, Props),
    vision_library_put(shape(Name, Props), Lib0, Lib).
edit_([set, Name0|Sets], Lib0, Lib) :-
    !,
    name_atom_(Name0, Name),
    (   memberchk(shape(Name, Props0), Lib0)
    ->  true
    ;   existence_error(vision_shape, Name)
    ),
    foldl(set_field_, Sets, Props0, Props),
    vision_library_put(shape(Name, Props), Lib0, Lib).
edit_(Args, _, _) :-
    domain_error(visys_edit_command, Args).

name_atom_(N0, N) :-
    (   atom(N0)
    ->  N = N0
    ;   atom_string(N, N0)
    ).

% field=value: holes=N, area=Lo:Hi (and perimeter, i1, s1, density),
% method=M (a term: hole, prax, max, min, symm(K,MinSeg)), offset=Deg
set_field_(Set, Props0, Props) :-
    (   atomic_list_concat([Field, Value], =, Set)
    ->  true
    ;   domain_error(visys_field_setting, Set)
    ),
    field_term_(Field, Value, Term),
    functor(Term, F, A),
    functor(Old, F, A),
    (   selectchk(Old, Props0, Term, Props)
    ->  true
    ;   Props = [Term|Props0]
    ).

field_term_(holes, V, holes(N)) :-
    !,
    atom_number(V, N).
field_term_(Field, V, Term) :-
    memberchk(Field, [area, perimeter, i1, s1, density]),
    !,
    (   atomic_list_concat([LoA, HiA], :, V),
        atom_number(LoA, Lo),
        atom_number(HiA, Hi)
    ->  Term =.. [Field, Lo, Hi]
    ;   domain_error(visys_range, V)
    ).
field_term_(method, V, method(M)) :-
    !,
    term_to_atom(M, V).
field_term_(offset, V, offset(D)) :-
    !,
    atom_number(V, D).
field_term_(Field, _, _) :-
    domain_error(visys_field, Field).

                 /*******************************
                 *           STATION            *
                 *******************************/

% --link=SPEC (or --pty: make a pty and print its slave path, or
% --listen=PORT: a TCP server)
% --source=dir:D|file:F|device:N  --library=F  --cameras=1,2
% --cell=F (each camera's scale) or --scale=S, analysis options
station_(Options) :-
    library_file_(Options, LibFile),
    vision_library_load(LibFile, Lib),
    (   option(source(SourceA), Options)
    ->  source_(SourceA, Source)
    ;   throw(error(existence_error(option, source), _))
    ),
    option(cameras(CamsA), Options, '1,2'),     % an atom, or a number
    cameras_(CamsA, Cameras),
    calibrations_(Options, Cameras, Cals),
    analysis_options_(Options, AOpts0),
    exclude([O]>>functor(O, calibration, _), AOpts0, AOpts),
    station_config([source(Source), library(Lib), cameras(Cameras),
                    analysis(AOpts)|Cals], Config),
    watch_parent_,
    (   option(listen(Port), Options)
    ->  station_listen_(Port, Config)
    ;   station_link_(Options, Link),
        call_cleanup(station_serve(Link, Config), link_close(Link))
    ).

% A TCP server: one host at a time; a host that goes away makes room
% for the next, `-1` ends the program.  Port 0 picks a free port; the
% port is printed as "tcp PORT".
station_listen_(Port0, Config) :-
    tcp_socket(Socket),
    call_cleanup(( tcp_setopt(Socket, reuseaddr),
                   Port = Port0,
                   (   Port == 0
                   ->  tcp_bind(Socket, Bound)
                   ;   tcp_bind(Socket, Port),
                       Bound = Port
                   ),
                   tcp_listen(Socket, 1),
                   format("tcp ~w~n", [Bound]),
                   flush_output,
                   accept_loop_(Socket, Config) ),
                 tcp_close_socket(Socket)).

accept_loop_(Socket, Config) :-
    tcp_accept(Socket, Client, Peer),
    tcp_open_socket(Client, Pair),
    stream_pair(Pair, In, Out),
    format(atom(Spec), 'tcp-client:~w', [Peer]),
    link_from_streams(Spec, In, Out, Link, []),
    call_cleanup(station_serve(Link, Config, End), link_close(Link)),
    (   End == disengaged
    ->  true
    ;   accept_loop_(Socket, Config)
    ).

% A station ends when the process that started it goes (killed, or
% crashed without closing the link): a thread polls this process's
% parent (Linux /proc/self/stat) and halts once it has changed, i.e.
% the station was re-parented to init or a subreaper.  Without /proc
% there is no watch.
watch_parent_ :-
    (   parent_pid_(Parent)
    ->  thread_create(watch_parent_(Parent), _, [detached(true)])
    ;   true
    ).

watch_parent_(Parent) :-
    sleep(0.5),
    (   parent_pid_(Parent)
    ->  watch_parent_(Parent)
    ;   halt(0)
    ).

parent_pid_(Parent) :-
    catch(setup_call_cleanup(open('/proc/self/stat', read, In),
                             read_string(In, _, Stat),
                             close(In)),
          _, fail),
    sub_string(Stat, B, _, _, ")"),
    \+ ( sub_string(Stat, B1, _, _, ")"), B1 > B ),
    B2 is B + 2,
    sub_string(Stat, B2, _, 0, Rest),
    split_string(Rest, " ", "", [_State, PpidS|_]),
    number_string(Parent, PpidS).

station_link_(Options, Link) :-
    (   option(pty(true), Options)
    ->  link_create_pty(Link, Path, []),
        format("pty ~w~n", [Path]),
        flush_output
    ;   option(link(Spec), Options)
    ->  link_open(Spec, Link, [])
    ;   throw(error(existence_error(option, link), _))
    ).

source_(A, Source) :-
    (   atomic_list_concat([Kind|Rest], :, A),
        Rest \== [],
        atomic_list_concat(Rest, :, Arg),
        source_kind_(Kind, Arg, Source)
    ->  true
    ;   domain_error(vision_source, A)
    ).

source_kind_(dir, D, dir(D)).
source_kind_(file, F, file(F)).
source_kind_(device, N0, device(N)) :-
    atom_number(N0, N).

cameras_(A, Cameras) :-
    (   integer(A)
    ->  Cameras = [A]
    ;   atomic_list_concat(Parts, ',', A),
        maplist([P, N]>>atom_number(P, N), Parts, Cameras)
    ).

calibrations_(Options, Cameras, Cals) :-
    (   option(cell(CellFile), Options)
    ->  cell_load(CellFile, Cell),
        findall(calibration(Id, calibration(S, S, -0.5, -0.5)),
                ( member(Id, Cameras),
                  cell_camera(Cell, Id, Props),
                  option(scale(S), Props) ),
                Cals)
    ;   option(scale(S), Options)
    ->  findall(calibration(Id, calibration(S, S, -0.5, -0.5)),
                member(Id, Cameras), Cals)
    ;   Cals = []
    ).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(no_object_in(File)), _)) -->
    [ 'visys: no object inside the frame of ~w'-[File] ].

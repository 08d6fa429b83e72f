/*  The VISYS remote mode (thesis 4.2.2): the vision station serving its
    host over a link (prolog/links/link.pl).  The bytes are fixed in
    doc/protocols.md, "The vision station protocol".
*/
:- module(station,
          [ station_config/2,           % +Options, -Config
            station_line/5,             % +Line, +Config, +State0, -Replies,
                                        % -State
            station_serve/2,            % +Link, +Config
            station_serve/3             % +Link, +Config, -End
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(vision).
:- use_module('../prolog/links/link').

/** <module> The vision station

A station has a configuration (station_config/2) and a state: `idle`,
`picture` (a `1` came, its camera and exposure line is next), or
`stopped` (after `-1`).  Each line from the host is handled by
station_line/5, which gives the reply lines; station_serve/2 runs the
loop over a link.
*/

%!  station_config(+Options, -Config) is det.
%
%   Options:
%
%     - source(Source): where frames come from, as vision_grab/4
%       (file(F), dir(D), device(I)); required
%     - library(Library): shape records (vision_library_load/2); required
%     - cameras(Ids): the camera numbers served ([1, 2])
%     - calibration(Id, calibration(Sx, Sy, U0, V0)): per camera; the
%       default is calibration(1.25, 1.25, -0.5, -0.5), the demo cameras
%     - analysis(Options): options for vision_identify/4 (threshold,
%       invert, clean, perimeter, min_area, min_hole, min_hole_fraction,
%       accept, reject)
%
%   An object that comes back UNKNOWN is logged (print_message/2,
%   informational, vision_station(unknown(Camera, Index, X, Y, Why))):
%   it touches the edge, or no record has its holes, or the nearest
%   record, its distance, the reject threshold and the feature that
%   missed most.
%
%   @error existence_error(option, source) or (option, library)

station_config(Options, station(Source, Cameras, Library, Cals, Analysis)) :-
    must_be(list, Options),
    (   option(source(Source), Options)
    ->  true
    ;   existence_error(option, source)
    ),
    (   option(library(Library), Options)
    ->  must_be(list, Library)
    ;   existence_error(option, library)
    ),
    option(cameras(Cameras), Options, [1, 2]),
    must_be(list(positive_integer), Cameras),
    findall(Id-Cal, member(calibration(Id, Cal), Options), Cals),
    option(analysis(Analysis), Options, []),
    must_be(list, Analysis).

%!  station_line(+Line, +Config, +State0, -Replies, -State) is det.
%
%   Handle one request line.  Replies is the list of lines to send (may
%   be empty: blank lines are ignored).  Never raises for what the host
%   sends: a malformed request or a failing camera gets an `Error ...`
%   reply and the station goes on.

station_line(Line0, Config, State0, Replies, State) :-
    split_string(Line0, " \t,", " \t,", Fields0),
    exclude(==(""), Fields0, Fields),
    line_(State0, Fields, Config, Replies, State).

line_(State, [], _, [], State) :-
    !.
line_(idle, ["0"], _, ["Ok"], idle) :- !.
line_(idle, ["-1"], _, ["Ok"], stopped) :- !.
line_(idle, ["1"], _, [], picture) :- !.
line_(idle, ["1", C, E], Config, Replies, idle) :-
    !,
    picture_(C, E, Config, Replies).
line_(picture, [C, E], Config, Replies, idle) :-
    !,
    picture_(C, E, Config, Replies).
line_(picture, [Single], Config, Replies, State) :-
    !,                          % not a camera line: a new request
    line_(idle, [Single], Config, Replies, State).
line_(_, _, _, ["Error command"], idle).     % e.g. three fields after a 1

picture_(C, E, Config, Replies) :-
    Config = station(_, Cameras, _, _, _),
    (   number_string(Camera, C),
        integer(Camera),
        memberchk(Camera, Cameras)
    ->  (   number_string(Exposure, E),
            integer(Exposure),
            Exposure > 0
        ->  capture_(Camera, Exposure, Config, Replies)
        ;   Replies = ["Error exposure"]
        )
    ;   format(string(Reply), "Error camera ~w", [C]),
        Replies = [Reply]
    ).

capture_(Camera, Exposure, Config, Replies) :-
    Config = station(Source, _, Library, Cals, Analysis),
    (   memberchk(Camera-Cal, Cals)
    ->  true
    ;   Cal = calibration(1.25, 1.25, -0.5, -0.5)
    ),
    merge_options([library(Library), calibration(Cal)], Analysis, Opts0),
    (   option(min_area(_), Opts0)
    ->  Opts = Opts0
    ;   Opts = [min_area(20)|Opts0]
    ),
    catch(( setup_call_cleanup(
                vision_grab(Source, Camera, Exposure, Image),
                vision_blobs(Image, Blobs, Opts),
                vision_image_close(Image)),
            maplist(vision_blob_object, Blobs, Objects),
            Outcome = objects(Objects)
          ),
          E,
          Outcome = failed(E)),
    (   Outcome = objects(Objects)
    ->  option(reject(Reject), Analysis, 5.0),
        forall(( member(B, Blobs), get_dict(name, B, 'UNKNOWN') ),
               log_unknown_(Camera, Reject, B)),
        length(Objects, N),
        number_string(N, Count),
        maplist(object_line_, Objects, Lines),
        append([[Count], Lines, ["Ok"]], Replies)
    ;   Outcome = failed(E),
        print_message(warning, E),
        Replies = ["Error capture"]
    ).

% The station's log (user_error, through print_message/2): why an object
% came back UNKNOWN, the nearest record and by how much it missed.
log_unknown_(Camera, Reject, B) :-
    get_dict(index, B, I),
    get_dict(centroid, B, [X, Y]),
    (   get_dict(touches_border, B, true)
    ->  Why = border
    ;   get_dict(nearest, B, none)
    ->  get_dict(holes, B, H),
        Why = no_record_with_holes(H)
    ;   get_dict(nearest, B, Near),
        get_dict(distance, B, D),
        get_dict(worst, B, W),
        get_dict(worst_z, B, Z),
        Why = nearest(Near, D, Reject, W, Z)
    ),
    print_message(informational,
                  vision_station(unknown(Camera, I, X, Y, Why))).

:- multifile prolog:message//1.

prolog:message(vision_station(unknown(Camera, I, X, Y, Why))) -->
    [ 'vision station: camera ~w object ~w at (~1f, ~1f) UNKNOWN: '-
      [Camera, I, X, Y] ],
    unknown_why_(Why).

unknown_why_(border) -->
    [ 'it touches the edge of the image' ].
unknown_why_(no_record_with_holes(H)) -->
    [ 'no record has ~w holes'-[H] ].
unknown_why_(nearest(Near, D, Reject, W, Z)) -->
    [ 'nearest ~w at distance ~2f (reject beyond ~2f), ~w off by ~1f \c
       deviations'-[Near, D, Reject, W, Z] ].

% i NAME X Y A, NAME upper case with spaces for '_', numbers as %.3E
object_line_(object(I, Name, X, Y, A), Line) :-
    atom_string(Name, S0),
    string_upper(S0, S1),
    split_string(S1, "_", "", Parts),
    atomic_list_concat(Parts, ' ', Upper),
    maplist(sci_, [X, Y, A], [Xs, Ys, As]),
    format(string(Line), "~d ~w ~w ~w ~w", [I, Upper, Xs, Ys, As]).

sci_(V, S) :-
    format(string(S0), "~3e", [V]),
    string_upper(S0, S).

%!  station_serve(+Link, +Config) is det.
%!  station_serve(+Link, +Config, -End) is det.
%
%   Serve requests from Link until `-1` (End = disengaged) or until the
%   host goes away (End = closed: tskmstr(link_closed(_)), or a write
%   to a peer that left).  Noise bytes in a request are dropped by the
%   link layer; a line is read without a deadline.

station_serve(Link, Config) :-
    station_serve(Link, Config, _).

station_serve(Link, Config, End) :-
    serve_(Link, Config, idle, End).

serve_(Link, Config, State0, End) :-
    catch(link_read_line(Link, Line, [timeout(infinite)]), E, true),
    (   nonvar(E)
    ->  (   E = error(tskmstr(link_closed(_)), _)
        ->  End = closed
        ;   throw(E)
        )
    ;   station_line(Line, Config, State0, Replies, State),
        catch(forall(member(R, Replies), link_send_line(Link, R)),
              error(io_error(write, _), _),
              Gone = true),
        (   Gone == true
        ->  End = closed
        ;   State == stopped
        ->  linger_(Link),
            End = disengaged
        ;   serve_(Link, Config, State, End)
        )
    ).

% After the last `Ok`, give the host a moment to read it before the
% line goes: closing a pty's master discards what its slave has not read.
linger_(Link) :-
    catch(link_drain(Link, _, [quiet(0.3), max_time(1)]), _, true).

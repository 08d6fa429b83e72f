/*  The simulator's configuration: options in, one checked dict out.
*/
:- module(sim_config,
          [ sim_config/2,             % +Options, -Config
            sim_option_defaults/1     % -Defaults
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module('../paths').
:- use_module('../kinematics').
:- use_module('../world/cell').

/** <module> Simulator options

    robot(+Spec)          robot description; the controller's joint
                          limits, home and gripper range come from it
                          (default: the cell's robot, or
                          tskmstr(robots/excalibur) without a cell)
    limits(+Pairs)        six Lo-Hi pairs in controller units, instead
                          of the robot description's
    home(+Units)          start joints in controller units
    gripper(+G)           start gripper set point (default 0)
    cell(+Spec)           cell file of the scene (default
                          tskmstr(cells/demo)), or none
    time_scale(+S)        motion time multiplier: 1 real time, 0 instant
                          (default 1)
    joint_speed(+D)       degrees a second (default: the robot
                          description's joint_speed/1; with limits(_)
                          and no robot(_), tskmstr(robots/excalibur)'s)
    gripper_speed(+U)     gripper units a second (default likewise from
                          gripper_speed/1)
    baud(+B)              line speed of the pty (default 9600)
    wire_speed(+Bool)     send replies at B baud, 10 bits a character
                          (default false)
    tcp(+Port)            also serve the controller on TCP (0: any free
                          port); default none
    frames(+Dir)          render camera frames into Dir; default none
    station(+Bool)        also start the vision station (`visys
                          station`) on a pty of its own, reading the
                          frames (needs frames(Dir)); default false
    station_library(+F)   the station's shape library (default
                          vision/shapes/demo.shapes)
    camera_noise(+P)      fraction of pixels flipped (default 0)
    faults(+List)         faults armed from the start (see sim.pl)
    keep_log(+Bool)       keep the byte log for the control request
                          `log` (default true)
    features(+List)       the commands beyond the thesis's that the
                          controller knows, of stop, status, speed and
                          movel (default all); [] is a controller of
                          the thesis: no STOP, no AT stream, no SPEED,
                          no MOVEL (each answered ERROR 1)
    stop_decel(+D)        how hard STOP brakes the leading joint,
                          degrees a second squared (default 300)
*/

%!  sim_option_defaults(-Defaults) is det.
sim_option_defaults([ cell(tskmstr(cells/demo)),
                      time_scale(1),
                      gripper(0),
                      baud(9600),
                      wire_speed(false),
                      tcp(none),
                      frames(none),
                      station(false),
                      station_library(tskmstr_root(vision/shapes/
                                                   'demo.shapes')),
                      camera_noise(0),
                      faults([]),
                      keep_log(true),
                      features([stop, status, speed, movel]),
                      stop_decel(300)
                    ]).

%!  sim_config(+Options, -Config) is det.
%
%   Config is a dict with the keys of the options (without the `robot`
%   and `limits` keys) plus `controller`, the option list for
%   controller_new/2, `robot`, the loaded robot description or none,
%   `cell`, the loaded cell or none, and `wire_delay`, seconds a
%   character.
%
%   @error type_error, domain_error for a malformed option
sim_config(Options, Config) :-
    must_be(list, Options),
    sim_option_defaults(Defaults),
    merge_options(Options, Defaults, All),
    option(time_scale(TS), All),
    must_be(nonneg_number_, TS),
    option(gripper(G), All),
    option(baud(Baud), All),
    must_be(positive_integer, Baud),
    option(wire_speed(Wire), All),
    must_be(boolean, Wire),
    (   Wire == true
    ->  WireDelay is 10 / Baud
    ;   WireDelay = 0
    ),
    option(tcp(Tcp), All),
    (   Tcp == none
    ->  true
    ;   must_be(between(0, 65535), Tcp)
    ),
    option(frames(Frames), All),
    option(station(Station), All),
    must_be(boolean, Station),
    option(station_library(LibSpec), All),
    (   Station == true
    ->  absolute_file_name(LibSpec, Library, [access(read)])
    ;   Library = LibSpec
    ),
    option(camera_noise(Noise), All),
    must_be(nonneg_number_, Noise),
    option(faults(Faults), All),
    must_be(list, Faults),
    option(keep_log(Log), All),
    must_be(boolean, Log),
    option(cell(CellSpec), All),
    (   CellSpec == none
    ->  Cell = none
    ;   cell_load(CellSpec, Cell)
    ),
    robot_limits_(All, Cell, Robot, Limits, Home, GMax),
    speed_option_(All, Robot, joint_speed, JS),
    speed_option_(All, Robot, gripper_speed, GS),
    option(features(Features), All),
    must_be(list(oneof([stop, status, speed, movel])), Features),
    option(stop_decel(Decel), All),
    must_be(nonneg_number_, Decel),
    (   Decel > 0
    ->  true
    ;   domain_error(positive_number, Decel)
    ),
    ControllerOptions = [ limits(Limits), home(Home), gripper(G),
                          gripper_max(GMax), joint_speed(JS),
                          gripper_speed(GS), features(Features),
                          stop_decel(Decel) ],
    Config = config{ controller: ControllerOptions,
                     robot: Robot,
                     cell: Cell,
                     time_scale: TS,
                     baud: Baud,
                     wire_delay: WireDelay,
                     tcp: Tcp,
                     frames: Frames,
                     station: Station,
                     station_library: Library,
                     camera_noise: Noise,
                     faults: Faults,
                     keep_log: Log
                   }.

:- multifile error:has_type/2.
error:has_type(nonneg_number_, X) :-
    number(X),
    X >= 0.

%   The joint limits, home and gripper range of the controller: given
%   in units, or those of the robot description converted by the
%   kinematics module (one home for joint units: robot_joints_units/3).
robot_limits_(Options, _, none, Limits, Home, 100) :-
    option(limits(Limits), Options),
    !,
    option(home(Home), Options, [0, 0, 0, 0, 0, 0]).
robot_limits_(Options, Cell, Robot, Limits, Home, GMax) :-
    (   option(robot(Spec), Options)
    ->  true
    ;   Cell \== none
    ->  cell_robot_file(Cell, Spec)
    ;   Spec = tskmstr(robots/excalibur)
    ),
    robot_load(Spec, Robot),
    robot_property(Robot, limits(Pairs)),
    maplist(limit_units_(Robot), [1, 2, 3, 4, 5, 6], Pairs, Limits),
    robot_property(Robot, home(HomeDeg)),
    robot_joints_units(Robot, HomeDeg, Home0),
    option(home(Home), Options, Home0),
    (   robot_property(Robot, gripper(_, units(U0, U1)))
    ->  GMax is max(U0, U1)
    ;   GMax = 100
    ).

%   The speed Name of the options, else of the robot description (that
%   of tskmstr(robots/excalibur) when the simulator has limits(_)
%   instead of a robot): the one home of the number.
speed_option_(Options, Robot, Name, Speed) :-
    Option =.. [Name, Speed],
    (   option(Option, Options)
    ->  true
    ;   (   Robot == none
        ->  robot_load(tskmstr(robots/excalibur), Source)
        ;   Source = Robot
        ),
        (   robot_property(Source, Option)
        ->  true
        ;   robot_property(Source, name(RobotName)),
            existence_error(Name, RobotName)
        )
    ).

%   Lo-Hi of joint J in units (a negative unit sign swaps them).
limit_units_(Robot, J, Lo-Hi, ULo-UHi) :-
    length(Zeros, 6),
    maplist(=(0), Zeros),
    nth1_replace_(J, Zeros, Lo, LoJs),
    nth1_replace_(J, Zeros, Hi, HiJs),
    robot_joints_units(Robot, LoJs, LoUs),
    robot_joints_units(Robot, HiJs, HiUs),
    nth1(J, LoUs, A),
    nth1(J, HiUs, B),
    ULo is min(A, B),
    UHi is max(A, B).

nth1_replace_(J, List0, X, List) :-
    J0 is J - 1,
    length(Prefix, J0),
    append(Prefix, [_|Rest], List0),
    append(Prefix, [X|Rest], List).

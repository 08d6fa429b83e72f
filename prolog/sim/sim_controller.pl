/*  The simulated Excalibur controller: what it does with one request.

    A pure state machine over the lines of doc/protocols.md; the
    simulator process (sim.pl) feeds it lines, sleeps for the motion
    time it reports, and writes the reply.  It knows nothing of
    kinematics or the scene: limits come in controller units.
*/
:- module(sim_controller,
          [ controller_new/2,         % +Options, -Controller
            controller_request/5,     % +Controller0, +Line, -Reply,
                                      % -Seconds, -Controller
            controller_state/3,       % +Controller, -Units, -Gripper
            controller_set_state/4,   % +Controller0, +Units, +Gripper,
                                      % -Controller
            controller_segments/3,    % +Controller0, +Controller, -Segs
            controller_path/5,        % +Controller0, +Lines, -Reply,
                                      % -Segs, -Controller
            controller_status/2,      % +Controller, -Ms
            controller_feature/2,     % +Controller, ?Feature
            controller_stop_decel/2,  % +Controller, -DegPerSec2
            segment_at/4,             % +Seg, +T, -Units, -Gripper
            segment_duration/2,       % +Seg, -Seconds
            segment_brake/5           % +Seg, +T, +Decel, -Brake, -Secs
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../links/excalibur_protocol').

/** <module> Simulated Excalibur controller

A controller is the term

    controller(Units, Gripper, Limits, Config)

Units the six joint positions (hundredths of a degree), Gripper the set
point (gripper units), Limits six Lo-Hi pairs in units, Config a dict of
joint_speed (degrees a second), gripper_speed (units a second),
gripper_max, speed (percent of both speeds, SPEED), status (the period
of the AT stream in ms, 0 off; STATUS), stop_decel (degrees a second
squared) and features (the commands beyond those of the thesis that it
knows: stop, status, speed, movel).

A motion is a list of segments, each

    seg(Units0, Units, G0, G, JointSecs, GripperSecs)

the joints moving linearly together over JointSecs, the gripper over
GripperSecs, from the same instant; a stopped motion ends with

    brake(Units0, Units, F0, Rate, Decel, Secs, G)

the joints on the line Units0 -> Units from fraction F0 at Rate (a
second) slowing by Decel (a second squared) for Secs, the gripper held
at G.  The simulator (sim.pl) plays them in time.
*/

%!  controller_new(+Options, -Controller) is det.
%
%   Options:
%     - limits(+Pairs): six Lo-Hi pairs in controller units (required)
%     - home(+Units): the start position, default all 0
%     - gripper(+G): the start set point, default 0
%     - gripper_max(+Max): default 100
%     - joint_speed(+DegPerSec): required (sim_config takes it from the
%       robot description's joint_speed/1)
%     - gripper_speed(+UnitsPerSec): required (likewise gripper_speed/1)
%     - features(+List): of stop, status, speed, movel (default all);
%       a command not in it is answered ERROR 1, as by a controller
%       that predates it
%     - stop_decel(+DegPerSec2): how hard STOP brakes (default 300)
%
%   @error existence_error(option, O) without limits, joint_speed or
%          gripper_speed
%   @error domain_error(home_within_limits, Units)
controller_new(Options, controller(Home, G, Limits, Config)) :-
    must_be(list, Options),
    (   option(limits(Limits), Options)
    ->  true
    ;   existence_error(option, limits)
    ),
    must_be_limits_(Limits),
    option(home(Home), Options, [0, 0, 0, 0, 0, 0]),
    option(gripper(G), Options, 0),
    option(gripper_max(Max), Options, 100),
    required_option_(joint_speed(JS), Options),
    required_option_(gripper_speed(GS), Options),
    option(features(Features), Options, [stop, status, speed, movel]),
    must_be(list(oneof([stop, status, speed, movel])), Features),
    option(stop_decel(Decel), Options, 300),
    must_be(positive_number_, Decel),
    must_be(list(integer), Home),
    must_be(integer, G),
    must_be(positive_integer, Max),
    must_be(positive_number_, JS),
    must_be(positive_number_, GS),
    (   length(Home, 6),
        \+ first_out_of_limits_(Home, Limits, _)
    ->  true
    ;   domain_error(home_within_limits, Home)
    ),
    Config = _{joint_speed: JS, gripper_speed: GS, gripper_max: Max,
               speed: 100, status: 0, stop_decel: Decel,
               features: Features}.

required_option_(Option, Options) :-
    (   option(Option, Options)
    ->  true
    ;   functor(Option, Name, _),
        existence_error(option, Name)
    ).

:- multifile error:has_type/2.
error:has_type(positive_number_, X) :-
    number(X),
    X > 0.

must_be_limits_(Limits) :-
    must_be(list, Limits),
    (   length(Limits, 6),
        forall(member(P, Limits),
               ( P = Lo-Hi, integer(Lo), integer(Hi), Lo =< Hi ))
    ->  true
    ;   domain_error(six_joint_limits, Limits)
    ).

%!  controller_state(+Controller, -Units, -Gripper) is det.
%   @error type_error(controller, C) if C is not a controller
controller_state(C, Units, G) :-
    must_be_controller_(C),
    C = controller(Units, G, _, _).

must_be_controller_(C) :-
    (   compound(C),
        C = controller(_, _, _, _)
    ->  true
    ;   must_be(nonvar, C),
        type_error(controller, C)
    ).

%!  controller_request(+C0, +Line, -Reply, -Seconds, -C) is det.
%
%   Reply (a reply term of excalibur_protocol) is what the controller
%   answers to Line, Seconds how long the motion takes at the configured
%   speeds (0 for MANIP and for errors), C the state afterwards.  A
%   request that is rejected leaves the state unchanged.
%
%   @error type_error(controller, C0), type_error(string, Line)
%   A `MOVEL n` line is answered collect(N): the next N lines are its
%   waypoints (controller_path/5), and no reply is sent yet.  STOP when
%   no motion runs is answered with the state as `STOPPED` (the
%   simulator stops a running motion itself, segment_brake/5).
controller_request(C0, Line, Reply, Seconds, C) :-
    must_be_controller_(C0),
    must_be(string, Line),
    (   request_line(Request, Line)
    ->  (   request_feature_(Request, F),
            \+ controller_feature(C0, F)
        ->  error_reply_(unknown_command, C0, Reply, Seconds, C)
        ;   request_(Request, C0, Reply, Seconds, C)
        )
    ;   first_word_(Line, Word),
        known_word_(C0, Word)
    ->  error_reply_(bad_arguments, C0, Reply, Seconds, C)
    ;   error_reply_(unknown_command, C0, Reply, Seconds, C)
    ).

request_feature_(stop, stop).
request_feature_(status(_), status).
request_feature_(speed(_), speed).
request_feature_(movel_header(_), movel).

feature_word_(stop, "STOP").
feature_word_(stop, "HALT").
feature_word_(status, "STATUS").
feature_word_(speed, "SPEED").
feature_word_(movel, "MOVEL").

known_word_(C, Word) :-
    (   memberchk(Word, ["MOVETO", "MOVEFO", "MANIP", "OPEN", "CLOSE"])
    ->  true
    ;   feature_word_(F, Word),
        controller_feature(C, F)
    ).

%!  controller_feature(+C, ?Feature) is nondet.
%
%   Feature (stop, status, speed, movel) is a command C knows.
controller_feature(C, F) :-
    must_be_controller_(C),
    C = controller(_, _, _, Config),
    member(F, Config.features).

%!  controller_status(+C, -Ms) is det.
%
%   The period of C's AT stream in milliseconds; 0 when it is off.
controller_status(C, Ms) :-
    must_be_controller_(C),
    C = controller(_, _, _, Config),
    Ms = Config.status.

%!  controller_stop_decel(+C, -Decel) is det.
%
%   How hard STOP brakes the leading joint, degrees a second squared.
controller_stop_decel(C, Decel) :-
    must_be_controller_(C),
    C = controller(_, _, _, Config),
    Decel = Config.stop_decel.

%!  controller_set_state(+C0, +Units, +G, -C) is det.
%
%   C is C0 with the joints at Units and the set point G: where a
%   stopped motion left the arm.
controller_set_state(C0, Units, G, C) :-
    must_be_controller_(C0),
    must_be(list(integer), Units),
    must_be(integer, G),
    C0 = controller(_, _, Limits, Config),
    C = controller(Units, G, Limits, Config).

%!  controller_segments(+C0, +C, -Segs) is det.
%
%   The motion from C0's state to C's, one segment at C0's speeds.
controller_segments(C0, C, [Seg]) :-
    must_be_controller_(C0),
    must_be_controller_(C),
    C0 = controller(U0, G0, _, Config),
    C = controller(U, G, _, _),
    segment_(U0, U, G0, G, Config, Seg).

segment_(U0, U, G0, G, Config, seg(U0, U, G0, G, JT, GT)) :-
    motion_times_(U0, U, G0, G, Config, JT, GT).

%!  controller_path(+C0, +Lines, -Reply, -Segs, -C) is det.
%
%   The waypoint Lines of a MOVEL (strings `j1 .. j6 g`): Reply is ok
%   with Segs the motion through them in turn and C at the last, or an
%   error reply (a line that is no waypoint: ERROR 2; a waypoint off
%   the limits: ERROR 3 or 4) with Segs [] and C = C0: nothing moves.
controller_path(C0, Lines, Reply, Segs, C) :-
    must_be_controller_(C0),
    must_be(list(string), Lines),
    (   maplist([L, P]>>waypoint_line(P, L), Lines, Points)
    ->  path_(Points, C0, Reply, Segs, C)
    ;   error_reply_(bad_arguments, C0, Reply, _, C),
        Segs = []
    ).

path_(Points, C0, Reply, Segs, C) :-
    C0 = controller(U0, G0, Limits, Config),
    (   member(point(UJ, _), Points),
        first_out_of_limits_(UJ, Limits, J)
    ->  error_reply_(joint_limit(J), C0, Reply, _, C),
        Segs = []
    ;   member(point(_, GJ), Points),
        \+ gripper_ok_(GJ, Config)
    ->  error_reply_(gripper_limit, C0, Reply, _, C),
        Segs = []
    ;   Reply = ok,
        foldl(path_segment_(Config), Points, Segs, U0-G0, U-G),
        C = controller(U, G, Limits, Config)
    ).

path_segment_(Config, point(U, G), Seg, U0-G0, U-G) :-
    segment_(U0, U, G0, G, Config, Seg).

%!  segment_duration(+Seg, -Seconds) is det.
segment_duration(seg(_, _, _, _, JT, GT), T) :-
    T is max(JT, GT).
segment_duration(brake(_, _, _, _, _, T, _), T).

%!  segment_at(+Seg, +T, -Units, -G) is det.
%
%   Units (floats) and G (a number) where Seg has the arm T seconds
%   after its start (clamped to the segment).
segment_at(seg(U0, U1, G0, G1, JT, GT), T, Units, G) :-
    fraction_(T, JT, FJ),
    fraction_(T, GT, FG),
    lerp_(U0, U1, FJ, Units),
    G is G0 + FG * (G1 - G0).
segment_at(brake(U0, U1, F0, Rate, Decel, Secs, G), T0, Units, G) :-
    T is max(0, min(Secs, T0)),
    F is min(1, F0 + Rate * T - Decel * T * T / 2),
    lerp_(U0, U1, F, Units).

fraction_(T, Total, F) :-
    (   Total =< 0
    ->  F = 1
    ;   F is max(0, min(1, T / Total))
    ).

lerp_(U0, U1, F, Units) :-
    maplist([A, B, X]>>(X is A + F * (B - A)), U0, U1, Units).

%!  segment_brake(+Seg, +T, +Decel, -Brake, -Secs) is det.
%
%   Brake is what is left of Seg when STOP comes T seconds into it: the
%   leading joint slows from its speed at Decel (degrees a second
%   squared) to rest, on Seg's line (and no further than its end), the
%   gripper held where it is; Secs its duration.
segment_brake(Seg, T, Decel, brake(U0, U1, F0, Rate, D, Secs, G), Secs) :-
    Seg = seg(U0, U1, _, _, JT, _),
    segment_at(Seg, T, _, G0),
    G is round(G0),
    fraction_(T, JT, F0),
    maplist([A, B, X]>>(X is abs(B - A) / 100), U0, U1, Ds),
    max_list([0|Ds], Lead),
    (   F0 >= 1
    ->  Rate = 0, D = 0, Secs = 0
    ;   Rate is 1 / JT,                     % fraction a second
        D is Decel / Lead,
        Secs0 is Rate / D,
        % no further than the segment's end
        Stop is F0 + Rate * Secs0 / 2,
        (   Stop =< 1
        ->  Secs = Secs0
        ;   Secs is (Rate - sqrt(max(0, Rate * Rate - 2 * D * (1 - F0))))
                    / D
        )
    ).
segment_brake(brake(U0, U1, F00, Rate0, D, Secs0, G), T, _,
              brake(U0, U1, F0, Rate, D, Secs, G), Secs) :-
    % STOP again while braking: it goes on braking
    segment_at(brake(U0, U1, F00, Rate0, D, Secs0, G), T, _, _),
    Tc is max(0, min(Secs0, T)),
    F0 is min(1, F00 + Rate0 * Tc - D * Tc * Tc / 2),
    Rate is Rate0 - D * Tc,
    Secs is max(0, Secs0 - Tc).

first_word_(Line, Word) :-
    split_string(Line, " ", " ", Parts),
    exclude(==(""), Parts, [Word0|_]),
    string_upper(Word0, Word).

error_reply_(Error, C, error(Code, Text), 0, C) :-
    controller_error(Error, Code, Text).

request_(manip, C, state(Units, G), 0, C) :-
    C = controller(Units, G, _, _).
request_(stop, C, stopped(Units, G), 0, C) :-
    C = controller(Units, G, _, _).
request_(status(Ms), C0, Reply, 0, C) :-
    (   ( Ms =:= 0 ; between(20, 10000, Ms) )
    ->  Reply = ok,
        C0 = controller(U, G, L, Config),
        C = controller(U, G, L, Config.put(status, Ms))
    ;   error_reply_(bad_arguments, C0, Reply, _, C)
    ).
request_(speed(P), C0, Reply, 0, C) :-
    (   between(1, 100, P)
    ->  Reply = ok,
        C0 = controller(U, G, L, Config),
        C = controller(U, G, L, Config.put(speed, P))
    ;   error_reply_(bad_arguments, C0, Reply, _, C)
    ).
request_(movel_header(N), C0, Reply, 0, C0) :-
    (   between(1, 100, N)
    ->  Reply = collect(N)
    ;   error_reply_(bad_arguments, C0, Reply, _, _)
    ).
request_(moveto(Units, G), C0, Reply, Seconds, C) :-
    C0 = controller(Units0, G0, Limits, Config),
    (   first_out_of_limits_(Units, Limits, J)
    ->  error_reply_(joint_limit(J), C0, Reply, Seconds, C)
    ;   \+ gripper_ok_(G, Config)
    ->  error_reply_(gripper_limit, C0, Reply, Seconds, C)
    ;   Reply = ok,
        motion_time_(Units0, Units, G0, G, Config, Seconds),
        C = controller(Units, G, Limits, Config)
    ).
request_(open(N), C0, Reply, Seconds, C) :-
    gripper_request_(N, C0, Reply, Seconds, C).
request_(close(N), C0, Reply, Seconds, C) :-
    gripper_request_(N, C0, Reply, Seconds, C).

gripper_request_(N, C0, Reply, Seconds, C) :-
    C0 = controller(Units, G0, Limits, Config),
    (   gripper_ok_(N, Config)
    ->  Reply = ok,
        motion_time_(Units, Units, G0, N, Config, Seconds),
        C = controller(Units, N, Limits, Config)
    ;   error_reply_(gripper_limit, C0, Reply, Seconds, C)
    ).

gripper_ok_(G, Config) :-
    between(0, Config.gripper_max, G).

%   first_out_of_limits_(+Units, +Limits, -J) is semidet.
%   J is the first joint (1..6) outside its limits.
first_out_of_limits_(Units, Limits, J) :-
    nth1(J, Units, U),
    nth1(J, Limits, Lo-Hi),
    \+ between(Lo, Hi, U),
    !.

motion_time_(Units0, Units, G0, G, Config, Seconds) :-
    motion_times_(Units0, Units, G0, G, Config, JointTime, GripTime),
    Seconds is max(JointTime, GripTime).

%   At Config.speed percent of the joint and gripper speeds (SPEED).
motion_times_(Units0, Units, G0, G, Config, JointTime, GripTime) :-
    maplist([A, B, D]>>(D is abs(A - B)), Units0, Units, Ds),
    max_list([0|Ds], MaxUnits),
    Factor is Config.speed / 100,
    JointTime is MaxUnits / 100 / (Config.joint_speed * Factor),
    GripTime is abs(G - G0) / (Config.gripper_speed * Factor).

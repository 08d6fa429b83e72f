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
            controller_state/3        % +Controller, -Units, -Gripper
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
joint_speed (degrees a second), gripper_speed (units a second) and
gripper_max.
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
    Config = _{joint_speed: JS, gripper_speed: GS, gripper_max: Max}.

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
controller_request(C0, Line, Reply, Seconds, C) :-
    must_be_controller_(C0),
    must_be(string, Line),
    (   request_line(Request, Line)
    ->  request_(Request, C0, Reply, Seconds, C)
    ;   first_word_(Line, Word),
        memberchk(Word, ["MOVETO", "MOVEFO", "MANIP", "OPEN", "CLOSE"])
    ->  error_reply_(bad_arguments, C0, Reply, Seconds, C)
    ;   error_reply_(unknown_command, C0, Reply, Seconds, C)
    ).

first_word_(Line, Word) :-
    split_string(Line, " ", " ", Parts),
    exclude(==(""), Parts, [Word0|_]),
    string_upper(Word0, Word).

error_reply_(Error, C, error(Code, Text), 0, C) :-
    controller_error(Error, Code, Text).

request_(manip, C, state(Units, G), 0, C) :-
    C = controller(Units, G, _, _).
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
    maplist([A, B, D]>>(D is abs(A - B)), Units0, Units, Ds),
    max_list([0|Ds], MaxUnits),
    JointTime is MaxUnits / 100 / Config.joint_speed,
    GripTime is abs(G - G0) / Config.gripper_speed,
    Seconds is max(JointTime, GripTime).

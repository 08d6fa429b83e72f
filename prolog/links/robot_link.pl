/*  The host side of the Excalibur controller protocol (thesis 4.1, 6.2.1).

    Sends MOVETO / MANIP / OPEN / CLOSE over a link (doc/protocols.md),
    checks every joint vector against the robot description before it
    goes out, and keeps host and controller in step: a reply that is
    late, garbled or noisy makes it resynchronise with the MANIP cycle
    of 6.2.1 and decide from the controller's true state whether the
    command was executed (then it is not sent again) or lost (then it is
    sent once more).  An unsolicited ALARM is reported and recorded.
*/
:- module(robot_link,
          [ robot_link_open/4,        % +Spec, +Robot, -R, +Options
            robot_link_close/1,       % +R
            robot_reconnect/1,        % +R
            robot_moveto/3,           % +R, +Joints, +Gripper
            robot_moveto/4,           % +R, +Joints, +Gripper, +Options
            robot_manip/3,            % +R, -Joints, -Gripper
            robot_gripper_open/2,     % +R, +Size
            robot_gripper_close/2,    % +R, +Size
            robot_request/3,          % +R, +Request, -Reply
            robot_request/4,          % +R, +Request, -Reply, +Options
            robot_reply_deadline/3,   % +R, +Request, -Seconds
            robot_events/2,           % +R, -Events
            robot_stop/1,             % +R
            robot_stop/2,             % +R, -Sent
            robot_stop_settle/3,      % +R, -Joints, -Gripper
            robot_live_state/2,       % +R, -State
            robot_link_pose_known/1,  % +R
            robot_joint_hook/2,       % +R, +Closure
            robot_features/2,         % +R, -Features
            robot_speed/2,            % +R, +Percent
            robot_current_speed/2,    % +R, -Percent
            robot_send_path/4,        % +R, +JointsList, +Gripper, +Options
            robot_move_checked/4      % +R, +Joints, +Gripper, +Options
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../kinematics_path').
:- use_module(link).
:- use_module(link_box).
:- use_module(excalibur_protocol).
:- use_module('../paths').
:- use_module('../kinematics').
:- use_module('../tasks/port', [port_emit/2]).

/** <module> Robot controller link, host side

A robot link is the term

    robot_link(Spec, Robot, Options, box(Link, Events, Known, Port))

Robot is a robot description of robot_load/2 (or `none` for the
unit-level robot_request/3 only); box/4 is the mutable box of
link_box.pl: the current link (replaced by robot_reconnect/1), the
events not yet collected, the
controller's last known state(Units, G) (from a MANIP answer or an
acknowledged command; `unknown` before the first), and the event port
of the request in progress (tasks/port.pl; `none` between requests).

A request made with the option port(Port) (robot_request/4,
robot_moveto/4) reports to Port every event as it happens,
`link_event(Spec, Event)`, and every line as it is written,
`link_event(Spec, sent(Request, Line))`: the line formatted once and
sent as is.  Without a port nothing is printed; the events are still
kept for robot_events/2.

Options of robot_link_open/4 (besides those of link_open/3):

  - reply_timeout(+S): deadline of a MANIP reply (default 2)
  - move_timeout(+S): a fixed deadline for the OK of every motion,
    overriding the computed one (robot_reply_deadline/3).  Without it
    the deadline follows the motion: the robot description's speeds,
    the travel from the last known state, time_scale and move_margin;
    60 s when it cannot be computed (no robot description, no speeds)
  - time_scale(+S): the controller takes S times the description's
    motion time (the simulator's time_scale; default 1)
  - move_margin(+S): seconds added to a computed motion deadline
    (default 2)
  - resync_timeout(+S): deadline of the MANIP of a resync (default 5)
  - quiet(+S): how long the line must be quiet when draining (0.2)
  - retries(+N): how often a lost command or a failed resync is tried
    again (default 2)
  - transcript(+Stream): write every line sent (`> `) and received
    (`< `) to Stream
  - status(+Ms): after the first MANIP send `STATUS Ms`, so the
    controller streams `AT` lines every Ms ms during a motion
    (robot_live_state/2); a controller without it: the note no_stream
  - joint_hook(+Closure): robot_joint_hook/2
  - settle_timeout(+S): robot_stop_settle/3's longest wait (default 30)

Events (robot_events/2): alarm(Code, Text), noise(Codes),
resync(Why, Request), resent(Request), reply_lost(Request),
note(Note) (Note no_stream, no_stop or no_speed: a controller without
the motion commands, doc/protocols.md), hook_failed(E) (the joint hook
raised E; robot_joint_hook/2).  Why is
timeout, garbled(Line), noise(Codes), unexpected(Reply) or
garbled_request(E): the controller answered `ERROR 1` or `ERROR 2` to a
request that was well formed when sent, so the line corrupted it.

Errors:

  - tskmstr(robot_error(E)): the controller refused a command; E is
    unknown_command, bad_arguments, joint_limit(J) or gripper_limit
  - tskmstr(robot_link_down(Spec)): the controller went away
  - tskmstr(robot_no_reply(Spec)): no MANIP answer even after resyncing
  - tskmstr(robot_out_of_step(Request, State)): the command still has
    not taken effect after the retries
  - tskmstr(out_of_joint_range(J, Deg, Lo, Hi)) from the kinematics
    module, before anything is sent
*/

:- multifile prolog:error_message//1, prolog:message//1.

%!  robot_link_open(+Spec, +Robot, -R, +Options) is det.
%
%   Open the link to a controller and check it answers MANIP.
%
%   Robot is a robot description (robot_load/2) or `none`.
%
%   @error type_error(robot, Robot) before anything is opened
%   @error the errors of link_open/3 (no such device, TCP refused)
%   @error tskmstr(robot_link_down(Spec)), tskmstr(robot_no_reply(Spec))
robot_link_open(Spec, Robot, R, Options) :-
    must_be(list, Options),
    must_be(nonvar, Robot),
    (   Robot == none
    ->  true
    ;   robot_property(Robot, name(_))  % type_error(robot, R) if not one
    ),
    link_open(Spec, Link, Options),
    link_spec(Link, Spec1),
    link_box(Link, [unknown], Box),
    R = robot_link(Spec1, Robot, Options, Box),
    catch(robot_request(R, manip, _), E,
          ( link_close(Link),
            throw(E)
          )),
    live_open_(R).

%!  robot_link_close(+R) is det.
%   @error type_error(robot_link, R) if R is not a robot link
robot_link_close(R) :-
    must_be_robot_link_(R),
    R = robot_link(_, _, _, Box),
    box_link(Box, Link),
    link_close(Link),
    live_close_(R).

%!  robot_reconnect(+R) is det.
%
%   Close the link (whatever state it is in) and open it again with the
%   same spec and options, then resynchronise with MANIP.
%   @error type_error(robot_link, R) if R is not a robot link
%   @error tskmstr(robot_link_down(Spec)) if it cannot be opened again
robot_reconnect(R) :-
    must_be_robot_link_(R),
    R = robot_link(Spec, _, Options, Box),
    box_reopen(Box, Spec, Options, error(tskmstr(robot_link_down(Spec)), _)),
    box_link(Box, Link),
    live_set_(Spec, link, Link),
    robot_request(R, manip, _).

%!  robot_events(+R, -Events) is det.
%
%   The events since the last call, oldest first; clears them.
%   @error type_error(robot_link, R) if R is not a robot link
robot_events(R, Events) :-
    must_be_robot_link_(R),
    R = robot_link(_, _, _, Box),
    box_events(Box, Events).

event_(R, Event) :-
    R = robot_link(Spec, _, _, Box),
    box_event(Box, link_event(Spec), Event).


%!  robot_moveto(+R, +Joints, +Gripper) is det.
%
%   Move to Joints (six angles in degrees, the robot description's
%   convention) with the gripper set point Gripper (integer units).
%   The joints are checked against the robot's limits first, and the
%   gripper against its range when the robot describes a gripper.
%
%   @error tskmstr(out_of_joint_range(J, Deg, Lo, Hi)) nothing is sent
%   @error domain_error(gripper_units(U0, U1), Gripper) nothing is sent
robot_moveto(R, Joints, Gripper) :-
    robot_moveto(R, Joints, Gripper, []).

%!  robot_moveto(+R, +Joints, +Gripper, +Options) is det.
%
%   As robot_moveto/3; Options: port(Port), where the request reports
%   (see above), and checked(true): the caller has checked Joints and
%   Gripper against this robot description already (the planner of
%   tasks/executor.pl), so they are not checked again.

robot_moveto(R, Joints, Gripper, Options) :-
    must_be_robot_link_(R),
    must_be(list(number), Joints),
    R = robot_link(_, Robot, _, _),
    (   request_option_(checked(C), Options, false),
        C == true
    ->  true
    ;   check_gripper_(Robot, Gripper),
        % in degrees, before rounding: 170.004 is out even if 17000 is not
        robot_check_joints(Robot, Joints)
    ),
    robot_joints_units(Robot, Joints, Units),
    robot_request(R, moveto(Units, Gripper), ok, [checked(true)|Options]).

%!  robot_manip(+R, -Joints, -Gripper) is det.
%
%   The controller's joint angles (degrees) and gripper set point.
%   @error type_error(robot_link, R) if R is not a robot link
%   @error the link errors of robot_request/3
robot_manip(R, Joints, Gripper) :-
    must_be_robot_link_(R),
    R = robot_link(_, Robot, _, _),
    robot_request(R, manip, state(Units, Gripper)),
    robot_units_joints(Robot, Units, Joints).

%!  robot_gripper_open(+R, +Size) is det.
%!  robot_gripper_close(+R, +Size) is det.
%
%   OPEN Size / CLOSE Size: move the gripper to opening Size (units),
%   checked against the robot's gripper range when it has one.
%
%   @error domain_error(gripper_units(U0, U1), Size) nothing is sent
robot_gripper_open(R, Size) :-
    robot_request(R, open(Size), ok).      % checks Size

robot_gripper_close(R, Size) :-
    robot_request(R, close(Size), ok).

check_gripper_(Robot, G) :-
    must_be(integer, G),
    (   Robot \== none,
        robot_property(Robot, gripper(_, units(U0, U1)))
    ->  (   G >= min(U0, U1),
            G =< max(U0, U1)
        ->  true
        ;   domain_error(gripper_units(U0, U1), G)
        )
    ;   true
    ).

%!  robot_request(+R, +Request, -Reply) is det.
%
%   Send Request (moveto(Units, G), manip, open(N), close(N); see
%   excalibur_protocol) and return its Reply (ok or state(Units, G)),
%   keeping host and controller in step as described above.  On a link
%   with a robot description the units of a MOVETO are checked against
%   its joint limits, and every gripper opening against its gripper
%   range, before anything is sent; on a link opened with `none` the
%   controller is the only judge.
%
%   @error tskmstr(robot_error(E)) when the controller refuses it
%   @error tskmstr(out_of_joint_range(J, Deg, Lo, Hi)) nothing is sent
%   @error domain_error(gripper_units(U0, U1), G) nothing is sent
robot_request(R, Request, Reply) :-
    robot_request(R, Request, Reply, []).

%!  robot_request(+R, +Request, -Reply, +Options) is det.
%
%   As robot_request/3; Options: port(Port), where the request reports
%   its events and the line it sends; checked(true): the request was
%   checked against the robot description already (not again).

robot_request(R, Request, Reply, ReqOptions) :-
    must_be_robot_link_(R),
    must_be(list, ReqOptions),
    request_line(Request, Line),
    R = robot_link(_, Robot, Options, Box),
    (   request_option_(checked(C), ReqOptions, false),
        C == true
    ->  true
    ;   check_request_(Robot, Request)
    ),
    option(retries(Retries), Options, 2),
    request_option_(port(Port), ReqOptions, none),
    box_with_port(Box, Port, request_(R, Request, Line, Retries, Reply)).

% request_option_(?Opt, +Options, +Default): option/3 for the options
% of a request (each request of a motion reads them on the way to its
% first byte): the first Name(Value) of Opt's name, else option/3 (a
% Name = Value option, or the default).
request_option_(Opt, Options, Default) :-
    functor(Opt, Name, 1),
    functor(Gen, Name, 1),
    (   memberchk(Gen, Options)
    ->  Opt = Gen
    ;   option(Opt, Options, Default)
    ).


check_request_(none, _) :-
    !.
check_request_(Robot, moveto(Units, G)) :-
    !,
    check_gripper_(Robot, G),
    robot_units_joints(Robot, Units, Joints),
    robot_check_joints(Robot, Joints).
check_request_(Robot, open(G)) :-
    !,
    check_gripper_(Robot, G).
check_request_(Robot, close(G)) :-
    !,
    check_gripper_(Robot, G).
check_request_(Robot, movel(Points)) :-
    !,
    forall(member(point(Units, G), Points),
           check_request_(Robot, moveto(Units, G))).
check_request_(_, status(_)) :-
    !.
check_request_(_, stop) :-
    !.
check_request_(_, speed(_)) :-
    !.
check_request_(_, manip).

request_(R, Request, Line, Retries, Reply) :-
    send_(R, Request, Line),
    await_(R, Request, Line, Outcome),
    outcome_(Outcome, R, Request, Line, Retries, Reply).

outcome_(reply(error(Code, Text)), R, Request, Line, Retries, Reply) :-
    controller_error(E, Code, Text),
    memberchk(E, [unknown_command, bad_arguments]),
    !,
    % The request was well formed when it left (request_line/2 made
    % it): the controller read other bytes, so the line corrupted it.
    outcome_(out_of_step(garbled_request(E)), R, Request, Line, Retries,
             Reply).
outcome_(reply(error(Code, Text)), R, _, _, _, _) :-
    !,
    R = robot_link(Spec, _, _, _),
    (   controller_error(E, Code, Text)
    ->  throw(error(tskmstr(robot_error(E)), context(Spec, _)))
    ;   throw(error(tskmstr(robot_error(code(Code, Text))),
                    context(Spec, _)))
    ).
outcome_(reply(Reply), R, Request, _, _, Reply) :-
    known_after_(R, Request, Reply).
outcome_(out_of_step(Why), R, Request, Line, Retries, Reply) :-
    event_(R, resync(Why, Request)),
    resync_(R, Retries, State),
    known_(R, State),
    (   Request == manip
    ->  Reply = State
    ;   executed_(State, Request)
    ->  event_(R, reply_lost(Request)),
        Reply = ok
    ;   Retries > 0
    ->  event_(R, resent(Request)),
        Retries1 is Retries - 1,
        request_(R, Request, Line, Retries1, Reply)
    ;   throw(error(tskmstr(robot_out_of_step(Request, State)), _))
    ).

%   The controller's last known state: after a MANIP answer that state,
%   after an acknowledged command its target.
known_after_(R, _, state(Units, G)) :-
    !,
    known_(R, state(Units, G)).
known_after_(R, moveto(Units, G), ok) :-
    !,
    known_(R, state(Units, G)).
known_after_(R, stop, stopped(Units, G)) :-
    !,
    known_(R, state(Units, G)).
known_after_(R, movel(Points), ok) :-
    !,
    last(Points, point(Units, G)),
    known_(R, state(Units, G)).
known_after_(R, Request, ok) :-
    memberchk(Request, [open(G), close(G)]),
    R = robot_link(_, _, _, Box),
    arg(3, Box, state(Units, _)),
    !,
    known_(R, state(Units, G)).
known_after_(_, _, _).

known_(R, State) :-
    R = robot_link(_, _, _, Box),
    nb_setarg(3, Box, State),
    live_known_(R, State).

%   The controller's state shows the command took effect.  The joints
%   are exact on the simulator; a real controller may be off by a unit
%   or two.
executed_(state(Units, G), moveto(Target, G)) :-
    maplist([A, B]>>(abs(A - B) =< 2), Units, Target).
executed_(state(_, G), open(G)).
executed_(state(_, G), close(G)).
executed_(State, movel(Points)) :-
    last(Points, point(Units, G)),
    executed_(State, moveto(Units, G)).

send_(R, Request, Line) :-
    R = robot_link(Spec, _, _, Box),
    box_port(Box, Port),
    port_emit(Port, link_event(Spec, sent(Request, Line))),
    box_send_line(Box, Line, error(tskmstr(robot_link_down(Spec)), _)).

%   await_(+R, +Request, -Outcome)
%   Outcome is reply(Reply) for the reply the request expects, or
%   out_of_step(Why): timeout, garbled(Line), noise(Codes),
%   unexpected(Reply).  Alarms on the way are recorded.
await_(R, Request, Line, Outcome) :-
    reply_deadline_(R, Request, Line, T),
    get_time(Now),
    Deadline is Now + T,
    await_until_(R, Request, Deadline, Outcome).

await_until_(R, Request, Deadline, Outcome) :-
    live_moving_(R, Request),
    get_time(Now),
    Left is max(0, Deadline - Now),
    read_reply_(R, Left, Got),
    (   Got = reply(alarm(Code, Text))
    ->  event_(R, alarm(Code, Text)),
        live_set_(R, alarm, true),
        await_until_(R, Request, Deadline, Outcome)
    ;   Got = reply(Line),
        live_line_(R, Request, Line)
    ->  await_until_(R, Request, Deadline, Outcome)
    ;   Got = reply(Reply)
    ->  (   expected_(Request, Reply)
        ->  alarm_check_(R, Request, Reply),
            Outcome = reply(Reply)
        ;   Outcome = out_of_step(unexpected(Reply))
        )
    ;   Outcome = out_of_step(Got)
    ).

expected_(manip, state(_, _)).
expected_(_, error(_, _)).
expected_(moveto(_, _), ok).
expected_(open(_), ok).
expected_(close(_), ok).
expected_(status(_), ok).
expected_(speed(_), ok).
expected_(movel(_), ok).
expected_(stop, stopped(_, _)).

%!  robot_reply_deadline(+R, +Request, -Seconds) is det.
%
%   Seconds is how long the link waits for the reply to Request when it
%   is sent now.  For `manip` it is the reply_timeout option (default
%   2).  For a motion (moveto(Units, G), open(G), close(G)) it is the
%   move_timeout option when given; otherwise, on a link with a robot
%   description that declares joint_speed/1 and gripper_speed/1 and a
%   known controller state,
%
%       Motion * TimeScale * 1.25 + LineTime + Margin
%
%   with Motion the robot_motion_time/4 from the last known state to
%   the target, TimeScale the time_scale option (default 1), LineTime
%   the request line and an `OK` reply at the link's baud (10 bits a
%   character, default 9600) and Margin the move_margin option (default
%   2); 60 when any of these is missing.
%
%   @error type_error(robot_link, R), type_error(excalibur_request, Q)
robot_reply_deadline(R, Request, Seconds) :-
    must_be_robot_link_(R),
    request_line(Request, Line),
    reply_deadline_(R, Request, Line, Seconds).

reply_deadline_(R, Request, Line, Seconds) :-
    R = robot_link(_, Robot, Options, Box),
    (   Request == manip
    ->  option(reply_timeout(Seconds), Options, 2)
    ;   option(move_timeout(Seconds), Options)
    ->  true
    ;   arg(3, Box, Known),
        motion_time_(Robot, Known, Request, Motion)
    ->  option(time_scale(Scale), Options, 1),
        option(move_margin(Margin), Options, 2),
        option(baud(Baud), Options, 9600),
        string_length(Line, N),
        LineTime is (N + 2 + 4) * 10 / Baud,
        robot_current_speed(R, Percent),
        Seconds is Motion * 100 / Percent * Scale * 1.25 + LineTime + Margin
    ;   Seconds = 60
    ).

%   motion_time_(+Robot, +Known, +Request, -Seconds) is semidet.
%   Fails when the motion time cannot be computed.
motion_time_(Robot, state(Units0, G0), Request, Seconds) :-
    Robot \== none,
    robot_property(Robot, joint_speed(_)),
    robot_property(Robot, gripper_speed(_)),
    (   Request = movel(Points)
    ->  Path = Points
    ;   Request = moveto(Units, G)
    ->  Path = [point(Units, G)]
    ;   Request = open(G)
    ->  Path = [point(Units0, G)]
    ;   Request = close(G)
    ->  Path = [point(Units0, G)]
    ),
    path_motion_time_(Robot, Units0-G0, Path, Seconds).

path_motion_time_(Robot, Units0-G0, Points, Seconds) :-
    foldl(point_time_(Robot), Points, Units0-G0-0, _-_-Seconds).

point_time_(Robot, point(Units, G), Units0-G0-T0, Units-G-T) :-
    robot_units_joints(Robot, Units0, Joints0),
    robot_units_joints(Robot, Units, Joints),
    robot_motion_time(Robot, Joints0-G0, Joints-G, T1),
    T is T0 + T1.

%   read_reply_(+R, +Timeout, -Got)
%   Got is reply(Reply), timeout, garbled(Line) or noise(Codes).
read_reply_(R, Timeout, Got) :-
    R = robot_link(Spec, _, _, Box),
    box_receive(Box, Timeout, link_event(Spec),
                error(tskmstr(robot_link_down(Spec)), _), Got0),
    (   Got0 = line(Line)
    ->  (   reply_line(Reply, Line)
        ->  Got = reply(Reply)
        ;   Got = garbled(Line)
        )
    ;   Got = Got0
    ).

%   resync_(+R, +Retries, -State)
%   Drain until quiet (recording alarms), ask MANIP, skip late replies
%   and read the state.  Tried Retries + 1 times.
resync_(R, Retries, State) :-
    R = robot_link(Spec, _, Options, Box),
    option(quiet(Quiet), Options, 0.2),
    option(resync_timeout(T), Options, 5),
    box_drain(Box, [quiet(Quiet), max_time(T)],
              error(tskmstr(robot_link_down(Spec)), _), Lines),
    live_drained_(R, Lines),
    forall(( member(L, Lines),
             reply_line(Reply, L),          % parse first: alarm(C, Tx) is
             Reply = alarm(C, Tx)           % not a reply to format
           ),
           event_(R, alarm(C, Tx))),
    request_line(manip, ManipLine),
    send_(R, manip, ManipLine),
    get_time(Now),
    Deadline is Now + T,
    resync_state_(R, Deadline, Got),
    (   Got = state(_, _)
    ->  State = Got
    ;   Retries > 0
    ->  Retries1 is Retries - 1,
        resync_(R, Retries1, State)
    ;   throw(error(tskmstr(robot_no_reply(Spec)), _))
    ).

resync_state_(R, Deadline, Got) :-
    get_time(Now),
    Left is max(0, Deadline - Now),
    read_reply_(R, Left, Got0),
    (   Got0 = reply(state(U, G))
    ->  Got = state(U, G)
    ;   Got0 = reply(alarm(C, T))
    ->  event_(R, alarm(C, T)),
        resync_state_(R, Deadline, Got)
    ;   Got0 = reply(_)                 % a late OK or error: skip it
    ->  resync_state_(R, Deadline, Got)
    ;   Got = Got0
    ).

must_be_robot_link_(R) :-
    (   var(R)
    ->  instantiation_error(R)
    ;   R = robot_link(_, _, _, box(_, _, _, _))
    ->  true
    ;   type_error(robot_link, R)
    ).

prolog:error_message(tskmstr(robot_error(E))) -->
    [ 'The robot controller refused the command: ' ],
    robot_error_(E).
prolog:error_message(tskmstr(robot_link_down(Spec))) -->
    [ 'The robot controller on ~w has gone away'-[Spec] ].
prolog:error_message(tskmstr(robot_no_reply(Spec))) -->
    [ 'The robot controller on ~w does not answer MANIP'-[Spec] ].
prolog:error_message(tskmstr(robot_out_of_step(Request, State))) -->
    [ 'The robot did not carry out ~p (it reports ~p)'-[Request, State] ].

prolog:message(tskmstr(robot_event(Spec, Event))) -->
    [ 'Robot link ~w: '-[Spec] ],
    robot_event_(Event).

robot_error_(joint_limit(J)) -->
    !,
    [ 'joint ~d is outside its limits'-[J] ].
robot_error_(gripper_limit) -->
    !,
    [ 'gripper opening outside its range' ].
robot_error_(E) -->
    [ '~p'-[E] ].

robot_event_(alarm(Code, Text)) -->
    !,
    [ 'controller alarm ~d ~s'-[Code, Text] ].
robot_event_(resync(Why, Request)) -->
    !,
    [ 'resynchronising after ~p (request ~p)'-[Why, Request] ].
robot_event_(reply_lost(Request)) -->
    !,
    [ 'the reply to ~p was lost; the command was carried out'-[Request] ].
robot_event_(resent(Request)) -->
    !,
    [ '~p was lost; sent again'-[Request] ].
robot_event_(note(no_stop)) -->
    !,
    [ 'the controller has no STOP: the motion ran to its end' ].
robot_event_(note(no_stream)) -->
    !,
    [ 'the controller does not stream its joints (STATUS): the arm\'s \c
       pose is known after each motion, by MANIP when in doubt' ].
robot_event_(note(no_speed)) -->
    !,
    [ 'the controller has no SPEED: it moves at its one speed' ].
robot_event_(hook_failed(E)) -->
    !,
    [ 'the joint hook failed: ~p'-[E] ].
robot_event_(E) -->
    [ '~p'-[E] ].

                 /*******************************
                 *   LIVE STATE, STOP, SPEED    *
                 *******************************/

%   The link's live state is shared with other threads (a STOP from
%   the REPL's signal handler or the cell view, the world model
%   following the joints), so it lives in one place owned by this
%   module, keyed by the link's spec (one link to a controller at a
%   time), and changed only under the mutex robot_link_live:
%
%     live_(Spec, link, Link)          the link STOP is written on
%     live_(Spec, joints, live(Units, G, Time, Source))
%     live_(Spec, pose, known | moving(Request, Since) | unknown)
%     live_(Spec, stops, N)            STOPs sent and not yet answered
%     live_(Spec, stop_sent, Time)
%     live_(Spec, features, List)      what the STATUS probe found
%     live_(Spec, speed, Percent)
%     live_(Spec, hook, Closure)
%     live_(Spec, alarm, true)         an ALARM came: check with MANIP

:- dynamic live_/3.

live_spec_(robot_link(Spec, _, _, _), Spec) :-
    !.
live_spec_(Spec, Spec).

live_set_(R, Key, Value) :-
    live_spec_(R, Spec),
    with_mutex(robot_link_live,
               ( retractall(live_(Spec, Key, _)),
                 assertz(live_(Spec, Key, Value)) )).

live_get_(R, Key, Value) :-
    live_spec_(R, Spec),
    with_mutex(robot_link_live, live_(Spec, Key, Value0)),
    Value = Value0.

live_del_(R, Key) :-
    live_spec_(R, Spec),
    with_mutex(robot_link_live, retractall(live_(Spec, Key, _))).

%   At open: a fresh live state, the joints of the first MANIP, the
%   hook of the joint_hook option, the stream of the status option.
live_open_(R) :-
    R = robot_link(Spec, _, Options, Box),
    box_link(Box, Link),
    arg(3, Box, Known),
    with_mutex(robot_link_live, retractall(live_(Spec, _, _))),
    live_set_(Spec, link, Link),
    live_set_(Spec, stops, 0),
    live_set_(Spec, speed, 100),
    (   option(joint_hook(Hook), Options)
    ->  live_set_(Spec, hook, Hook)
    ;   true
    ),
    live_known_(R, Known),
    (   option(status(Ms), Options)
    ->  must_be(nonneg, Ms),
        features_probe_(R, status(Ms), _)
    ;   true
    ).

live_close_(R) :-
    R = robot_link(Spec, _, _, _),
    with_mutex(robot_link_live, retractall(live_(Spec, _, _))).

%   The controller's state is known (a MANIP answer, an acknowledged or
%   stopped motion).
live_known_(_, unknown) :-
    !.
live_known_(R, state(Units, G)) :-
    live_set_(R, pose, known),
    live_joints_(R, Units, G, state).

live_joints_(R, Units, G, Source) :-
    get_time(Now),
    live_set_(R, joints, live(Units, G, Now, Source)),
    R = robot_link(_, Robot, _, Box),
    (   live_get_(R, hook, Hook)
    ->  units_joints_(Robot, Units, Joints),
        catch(ignore(call(Hook, Joints, G, Source)), E,
              event_(R, hook_failed(E)))
    ;   true
    ),
    live_port_(Source, Robot, Units, G, Box).

%   A sample of the motion in progress (an AT line, the STOPPED pose)
%   goes to the port of the request that awaits it (tasks/port.pl:
%   live_joints(Joints, Gripper, Source)); the planner follows it in
%   the world model, the cell view draws it.
live_port_(Source, Robot, Units, G, Box) :-
    (   memberchk(Source, [stream, stopped]),
        box_port(Box, Port),
        Port \== none
    ->  units_joints_(Robot, Units, Joints),
        port_emit(Port, live_joints(Joints, G, Source))
    ;   true
    ).

units_joints_(none, Units, Units) :-
    !.
units_joints_(Robot, Units, Joints) :-
    robot_units_joints(Robot, Units, Joints).

motion_request_(moveto(_, _)).
motion_request_(open(_)).
motion_request_(close(_)).
motion_request_(movel(_)).

%   While a motion is awaited the arm's pose is not known: if the reply
%   never comes it stays unknown until a MANIP answers.
live_moving_(R, Request) :-
    (   motion_request_(Request),
        \+ ( live_get_(R, pose, moving(Q, _)), Q == Request )
    ->  get_time(Now),
        live_set_(R, pose, moving(Request, Now))
    ;   true
    ).

%   live_line_(+R, +Request, +Reply) is semidet.
%   A line of the live layer: an AT line (the stream), a STOPPED line,
%   or the ERROR 1 a controller without STOP answers it with: the
%   caller goes on waiting for Request's reply.  A STOPPED reply to the
%   motion awaited raises tskmstr(robot_stopped(Request, State)).
live_line_(R, _, at(Units, G)) :-
    !,
    live_joints_(R, Units, G, stream).
live_line_(R, Request, stopped(Units, G)) :-
    Request \== stop,              % robot_request(R, stop, Reply)
    !,
    live_stop_answered_(R),
    live_set_(R, features_stop, yes),
    (   motion_request_(Request),
        live_get_(R, pose, moving(_, Since)),
        live_get_(R, stop_sent, Sent),
        Sent >= Since
    ->  known_(R, state(Units, G)),
        live_joints_(R, Units, G, stopped),
        R = robot_link(Spec, _, _, _),
        throw(error(tskmstr(robot_stopped(Request, state(Units, G))),
                    context(Spec, _)))
    ;   true        % the answer to a STOP sent before this request
    ).
live_line_(R, _, error(1, _)) :-
    live_get_(R, stops, N),
    N > 0,
    \+ live_get_(R, features_stop, yes),
    live_stop_answered_(R),
    live_set_(R, features_stop, no),
    event_(R, note(no_stop)).

live_stop_answered_(R) :-
    live_spec_(R, Spec),
    with_mutex(robot_link_live,
               (   retract(live_(Spec, stops, N0))
               ->  N is max(0, N0 - 1),
                   assertz(live_(Spec, stops, N))
               ;   true
               )).

%   Lines a resync drained: the last AT or STOPPED is where the arm was.
live_drained_(R, Lines) :-
    forall(( member(L, Lines),
             reply_line(Reply, L),
             memberchk(Reply, [at(U, G), stopped(U, G)])
           ),
           live_joints_(R, U, G, stream)).

%   6.2.1 and doc/protocols.md: after an ALARM the host checks the
%   robot's state with MANIP before it goes on.
alarm_check_(R, Request, Reply) :-
    (   live_get_(R, alarm, true)
    ->  live_del_(R, alarm),
        (   Request == manip
        ->  true                        % this MANIP is the check
        ;   Reply == ok
        ->  robot_request(R, manip, State),
            (   executed_(State, Request)
            ->  true
            ;   Request = status(_)
            ->  true
            ;   Request = speed(_)
            ->  true
            ;   throw(error(tskmstr(robot_out_of_step(Request, State)), _))
            )
        ;   true
        )
    ;   true
    ).

%!  robot_stop(+R) is det.
%
%   Send `STOP` at once, ahead of anything else: the motion running is
%   braked and answered `STOPPED j1 .. j6 g`.  Safe to call from any
%   thread and from a signal handler (it only writes the one line);
%   the thread that waits for the motion's reply gets
%   tskmstr(robot_stopped(Request, state(Units, G))) and the link's
%   state is the STOPPED pose.  When the thread was interrupted instead,
%   it calls robot_stop_settle/3.  On a controller known to have no
%   STOP (robot_features/2) nothing is sent and the note no_stop is
%   recorded: the motion runs to its end, as it always did.
%   @error tskmstr(robot_link_down(Spec)) when the line is gone
robot_stop(R) :-
    robot_stop(R, _).

%!  robot_stop(+R, -Sent) is det.
%
%   As robot_stop/1; Sent is `sent` when the line was written, `no_stop`
%   when the controller is known to have no STOP (nothing was sent).
%   @error tskmstr(robot_link_down(Spec)) when the line is gone
robot_stop(R, Sent) :-
    must_be_robot_link_(R),
    R = robot_link(Spec, _, _, Box),
    box_link(Box, Link0),
    (   (   live_get_(Spec, features, Fs),
            \+ memberchk(stop, Fs)
        ;   live_get_(Spec, features_stop, no)
        )
    ->  Sent = no_stop
    ;   Sent = sent,
        (   live_get_(Spec, link, Link)
        ->  true
        ;   Link = Link0
        ),
        request_line(stop, Line),
        get_time(Now),
        live_set_(Spec, stop_sent, Now),
        with_mutex(robot_link_live,
                   (   retract(live_(Spec, stops, N0))
                   ->  N is N0 + 1,
                       assertz(live_(Spec, stops, N))
                   ;   assertz(live_(Spec, stops, 1))
                   )),
        catch(link_send_line(Link, Line),
              error(io_error(write, _), _),
              throw(error(tskmstr(robot_link_down(Spec)), _)))
    ).

%!  robot_stop_settle(+R, -Joints, -Gripper) is det.
%
%   After a STOP whose motion's reply was not read (the waiting thread
%   was interrupted): wait until the STOP is answered (`STOPPED`, or
%   the ERROR 1 of a controller without STOP after the motion ended;
%   at most the settle_timeout option, default 30 s), let the line go
%   quiet, and ask MANIP: Joints (degrees; units on a link without a
%   robot description) and Gripper are where the arm really is, and
%   the next command plans from there.
%   @error the link errors of robot_request/3
robot_stop_settle(R, Joints, G) :-
    must_be_robot_link_(R),
    R = robot_link(Spec, Robot, Options, Box),
    option(settle_timeout(T), Options, 30),
    option(quiet(Quiet0), Options, 0.2),
    Quiet is max(Quiet0, 0.3),
    get_time(Now),
    Deadline is Now + T,
    (   live_get_(R, stops, N),
        N > 0
    ->  settle_read_(R, Deadline)
    ;   true
    ),
    live_set_(R, stops, 0),
    box_drain(Box, [quiet(Quiet), max_time(T)],
              error(tskmstr(robot_link_down(Spec)), _), Lines),
    live_drained_(R, Lines),
    robot_request(R, manip, state(Units, G)),
    units_joints_(Robot, Units, Joints).

settle_read_(R, Deadline) :-
    get_time(Now),
    Left is Deadline - Now,
    (   Left =< 0
    ->  true
    ;   read_reply_(R, Left, Got),
        (   Got = reply(stopped(U, G))
        ->  live_joints_(R, U, G, stopped)
        ;   Got = reply(error(1, _)),
            \+ live_get_(R, features_stop, yes)
        ->  live_set_(R, features_stop, no),
            event_(R, note(no_stop))
        ;   Got = reply(alarm(C, Tx))
        ->  event_(R, alarm(C, Tx)),
            settle_read_(R, Deadline)
        ;   Got = reply(at(U, G))
        ->  live_joints_(R, U, G, stream),
            settle_read_(R, Deadline)
        ;   Got == timeout
        ->  true
        ;   settle_read_(R, Deadline)
        )
    ).

%!  robot_live_state(+R, -State) is det.
%
%   The latest joints the link has seen, from any thread: State is
%   live(Joints, Gripper, Time, Source), Joints in degrees (controller
%   units on a link without a robot description), Time when they came
%   (get_time/1), Source one of stream (an AT line of the status
%   stream during a motion), stopped (a STOPPED reply) or state (a
%   MANIP answer or an acknowledged command); `unknown` before any.
robot_live_state(R, State) :-
    must_be_robot_link_(R),
    R = robot_link(_, Robot, _, _),
    (   live_get_(R, joints, live(Units, G, Time, Source))
    ->  units_joints_(Robot, Units, Joints),
        State = live(Joints, G, Time, Source)
    ;   State = unknown
    ).

%!  robot_link_pose_known(+R) is semidet.
%
%   True when the link knows where the arm is: the last motion was
%   acknowledged (or stopped) or a MANIP answered since.  False while a
%   motion runs and after a motion whose reply was lost and not
%   recovered (the link went down, the resync failed, the waiting was
%   interrupted), until a MANIP succeeds.
robot_link_pose_known(R) :-
    must_be_robot_link_(R),
    live_get_(R, pose, known).

%!  robot_joint_hook(+R, +Closure) is det.
%
%   Call Closure as call(Closure, Joints, Gripper, Source) each time
%   the link learns the arm's joints (robot_live_state/2 describes the
%   arguments), in the thread that reads the link.  `none` removes it.
%   The option joint_hook(Closure) of robot_link_open/4 sets it too.
%   An exception E in Closure is the link event hook_failed(E) (kept
%   for robot_events/2, reported to the port of the request in
%   progress) and otherwise ignored.
robot_joint_hook(R, Closure) :-
    must_be_robot_link_(R),
    must_be(callable, Closure),
    (   Closure == none
    ->  live_del_(R, hook)
    ;   live_set_(R, hook, Closure)
    ).

%!  robot_features(+R, -Features) is det.
%
%   The commands beyond the thesis's that the controller knows: [stop,
%   status, speed, movel], or [] for a controller that answers `STATUS`
%   with ERROR 1 (twice, so that one corrupted line is not taken for
%   it).  Learned once per link, by the status(Ms) option's `STATUS Ms`
%   at open or else by `STATUS 0` on the first call.
%   @error tskmstr(robot_no_reply(Spec)) when STATUS gets no answer
robot_features(R, Features) :-
    must_be_robot_link_(R),
    (   live_get_(R, features, Features0)
    ->  Features = Features0
    ;   features_probe_(R, status(0), Features)
    ).

features_probe_(R, Request, Features) :-
    probe_(R, Request, 2, Result),
    (   Result == ok
    ->  Features = [stop, status, speed, movel]
    ;   Result == unknown_command
    ->  Features = [],
        (   Request = status(Ms),
            Ms > 0
        ->  event_(R, note(no_stream))
        ;   true
        )
    ;   R = robot_link(Spec, _, _, _),
        throw(error(tskmstr(robot_no_reply(Spec)), _))
    ),
    live_set_(R, features, Features).

%   probe_(+R, +Request, +Tries, -Result): Result is ok,
%   unknown_command or no_answer.  Not the resynchronising request_/4:
%   ERROR 1 here is an answer, not a sign of a corrupted line.
probe_(R, Request, Tries, Result) :-
    R = robot_link(Spec, _, Options, Box),
    request_line(Request, Line),
    box_send_line(Box, Line, error(tskmstr(robot_link_down(Spec)), _)),
    option(reply_timeout(T), Options, 2),
    get_time(Now),
    Deadline is Now + T,
    probe_reply_(R, Deadline, Result0),
    (   Result0 == unknown_command,
        Tries > 1
    ->  Tries1 is Tries - 1,
        probe_(R, Request, Tries1, Result)
    ;   Result = Result0
    ).

probe_reply_(R, Deadline, Result) :-
    get_time(Now),
    Left is max(0, Deadline - Now),
    read_reply_(R, Left, Got),
    (   Got = reply(ok)
    ->  Result = ok
    ;   Got = reply(error(1, _))
    ->  Result = unknown_command
    ;   Got = reply(alarm(C, Tx))
    ->  event_(R, alarm(C, Tx)),
        probe_reply_(R, Deadline, Result)
    ;   Got = reply(at(U, G))
    ->  live_joints_(R, U, G, stream),
        probe_reply_(R, Deadline, Result)
    ;   Got = reply(_)
    ->  probe_reply_(R, Deadline, Result)
    ;   Result = no_answer
    ).

%!  robot_speed(+R, +Percent) is det.
%
%   `SPEED Percent`: the controller moves the joints and the gripper at
%   Percent (1..100) of its full speeds from the next motion on, and
%   the link's deadlines follow (robot_reply_deadline/3).  On a
%   controller without SPEED nothing is sent, the note no_speed is
%   recorded, and the arm keeps its one speed.
%   @error type_error(between(1, 100), Percent)
robot_speed(R, Percent) :-
    must_be_robot_link_(R),
    must_be(between(1, 100), Percent),
    robot_features(R, Features),
    (   memberchk(speed, Features)
    ->  (   robot_current_speed(R, Percent)
        ->  true
        ;   robot_request(R, speed(Percent), ok),
            live_set_(R, speed, Percent)
        )
    ;   event_(R, note(no_speed))
    ).

%!  robot_current_speed(+R, -Percent) is det.
%
%   The speed the controller was last set to (100 until robot_speed/2).
robot_current_speed(R, Percent) :-
    (   live_get_(R, speed, P)
    ->  Percent = P
    ;   Percent = 100
    ).

%!  robot_send_path(+R, +JointsList, +Gripper, +Options) is det.
%
%   Move through the joint vectors of JointsList in turn (degrees; a
%   path of kinematics_path, its waypoints' joints), the gripper held
%   at Gripper.  Every vector is checked against the limits before
%   anything is sent.  Options: command(C), C one of auto (default:
%   MOVEL when the controller knows it, robot_features/2), movel
%   (`MOVEL n` and n waypoint lines, at most 100 a command: the arm
%   does not stop at the waypoints) or moveto (one MOVETO each, for a
%   controller of the thesis); port(Port): each request reports to
%   Port as robot_request/4's option does.
%   @error tskmstr(out_of_joint_range(J, Deg, Lo, Hi)) nothing is sent
%   @error tskmstr(robot_stopped(Request, State)) after robot_stop/1
robot_send_path(R, JointsList, G, Options) :-
    must_be_robot_link_(R),
    must_be(list(list(number)), JointsList),
    must_be(list, Options),
    option(command(Command), Options, auto),
    must_be(oneof([auto, movel, moveto]), Command),
    R = robot_link(_, Robot, _, _),
    check_gripper_(Robot, G),
    maplist(robot_check_joints(Robot), JointsList),
    maplist([J, point(U, G)]>>robot_joints_units(Robot, J, U),
            JointsList, Points),
    (   Command == auto
    ->  robot_features(R, Fs),
        (   memberchk(movel, Fs)
        ->  How = movel
        ;   How = moveto
        )
    ;   How = Command
    ),
    (   option(port(Port), Options)
    ->  ROpts = [port(Port)]
    ;   ROpts = []
    ),
    (   How == movel
    ->  path_chunks_(Points, 100, Chunks),
        forall(member(C, Chunks), robot_request(R, movel(C), ok, ROpts))
    ;   forall(member(point(U, G), Points),
               robot_request(R, moveto(U, G), ok, ROpts))
    ).

path_chunks_([], _, []) :-
    !.
path_chunks_(Points, Max, [Chunk|Chunks]) :-
    length(Points, N),
    (   N =< Max
    ->  Chunk = Points,
        Chunks = []
    ;   length(Chunk, Max),
        append(Chunk, Rest, Points),
        path_chunks_(Rest, Max, Chunks)
    ).

:- meta_predicate
    robot_move_checked(+, +, +, :).

%!  robot_move_checked(+R, +Joints, +Gripper, +Options) is det.
%
%   robot_moveto/3 after checking the sweep: the joint-interpolated
%   path from where the link knows the arm is to Joints, sampled as the
%   controller executes it (joint_sweep/5 of kinematics_path, which
%   takes Options, among them check(Closure)).  A refused sweep raises
%   before anything is sent.
%   @error tskmstr(path_refused(sweep, At, Reason)) nothing is sent
%   @error tskmstr(robot_pose_unknown(Spec)) when the link does not
%          know where the arm is (robot_link_pose_known/1)
robot_move_checked(R, Joints, G, Module:Options) :-
    must_be_robot_link_(R),
    R = robot_link(Spec, Robot, _, Box),
    arg(3, Box, Known),
    (   Known = state(Units0, _),
        robot_link_pose_known(R)
    ->  robot_units_joints(Robot, Units0, Joints0),
        joint_sweep(Robot, Joints0, Joints, Module:Options, _),
        robot_moveto(R, Joints, G)
    ;   throw(error(tskmstr(robot_pose_unknown(Spec)), _))
    ).

prolog:error_message(tskmstr(robot_stopped(_Request, state(Units, G)))) -->
    { atomic_list_concat(Units, ' ', Joints) },
    [ 'The motion was stopped: the arm is at ~w (controller units), \c
       the gripper at ~w'-[Joints, G] ].
prolog:error_message(tskmstr(robot_pose_unknown(Spec))) -->
    [ 'Where the arm of ~w is is not known (a motion was lost); \c
       ask MANIP first'-[Spec] ].

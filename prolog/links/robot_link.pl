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
            robot_events/2            % +R, -Events
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(link).
:- use_module(excalibur_protocol).
:- use_module('../paths').
:- use_module('../kinematics').
:- use_module('../tasks/port', [port_emit/2]).

/** <module> Robot controller link, host side

A robot link is the term

    robot_link(Spec, Robot, Options, box(Link, Events, Known, Port))

Robot is a robot description of robot_load/2 (or `none` for the
unit-level robot_request/3 only); box/3 is mutable: the current link
(replaced by robot_reconnect/1), the events not yet collected, the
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

Events (robot_events/2): alarm(Code, Text), noise(Codes),
resync(Why, Request), resent(Request), reply_lost(Request).  Why is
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
    R = robot_link(Spec1, Robot, Options, box(Link, [], unknown, none)),
    catch(robot_request(R, manip, _), E,
          ( link_close(Link),
            throw(E)
          )).

%!  robot_link_close(+R) is det.
%   @error type_error(robot_link, R) if R is not a robot link
robot_link_close(R) :-
    must_be_robot_link_(R),
    R = robot_link(_, _, _, Box),
    arg(1, Box, Link),
    link_close(Link).

%!  robot_reconnect(+R) is det.
%
%   Close the link (whatever state it is in) and open it again with the
%   same spec and options, then resynchronise with MANIP.
%   @error type_error(robot_link, R) if R is not a robot link
%   @error tskmstr(robot_link_down(Spec)) if it cannot be opened again
robot_reconnect(R) :-
    must_be_robot_link_(R),
    R = robot_link(Spec, _, Options, Box),
    arg(1, Box, Old),
    catch(link_close(Old), _, true),
    catch(link_open(Spec, Link, Options), _,
          throw(error(tskmstr(robot_link_down(Spec)), _))),
    nb_setarg(1, Box, Link),
    robot_request(R, manip, _).

%!  robot_events(+R, -Events) is det.
%
%   The events since the last call, oldest first; clears them.
%   @error type_error(robot_link, R) if R is not a robot link
robot_events(R, Events) :-
    must_be_robot_link_(R),
    R = robot_link(_, _, _, Box),
    arg(2, Box, Rev),
    reverse(Rev, Events),
    nb_setarg(2, Box, []).

event_(R, Event) :-
    R = robot_link(Spec, _, _, Box),
    arg(2, Box, Es),
    nb_setarg(2, Box, [Event|Es]),
    arg(4, Box, Port),
    port_emit(Port, link_event(Spec, Event)).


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
    (   option(checked(true), Options)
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
    (   option(checked(true), ReqOptions)
    ->  true
    ;   check_request_(Robot, Request)
    ),
    option(retries(Retries), Options, 2),
    option(port(Port), ReqOptions, none),
    arg(4, Box, Port0),
    setup_call_cleanup(                 % setarg: the port itself, not
        setarg(4, Box, Port),           % a copy (a collector keeps its
        request_(R, Request, Line, Retries, Reply),   % events in it)
        setarg(4, Box, Port0)).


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
known_after_(R, Request, ok) :-
    memberchk(Request, [open(G), close(G)]),
    R = robot_link(_, _, _, Box),
    arg(3, Box, state(Units, _)),
    !,
    known_(R, state(Units, G)).
known_after_(_, _, _).

known_(R, State) :-
    R = robot_link(_, _, _, Box),
    nb_setarg(3, Box, State).

%   The controller's state shows the command took effect.  The joints
%   are exact on the simulator; a real controller may be off by a unit
%   or two.
executed_(state(Units, G), moveto(Target, G)) :-
    maplist([A, B]>>(abs(A - B) =< 2), Units, Target).
executed_(state(_, G), open(G)).
executed_(state(_, G), close(G)).

send_(R, Request, Line) :-
    R = robot_link(Spec, _, _, Box),
    Box = box(Link, _, _, Port),
    port_emit(Port, link_event(Spec, sent(Request, Line))),
    catch(link_send_line(Link, Line),
          error(io_error(write, _), _),
          throw(error(tskmstr(robot_link_down(Spec)), _))).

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
    get_time(Now),
    Left is max(0, Deadline - Now),
    read_reply_(R, Left, Got),
    (   Got = reply(alarm(Code, Text))
    ->  event_(R, alarm(Code, Text)),
        await_until_(R, Request, Deadline, Outcome)
    ;   Got = reply(Reply)
    ->  (   expected_(Request, Reply)
        ->  Outcome = reply(Reply)
        ;   Outcome = out_of_step(unexpected(Reply))
        )
    ;   Outcome = out_of_step(Got)
    ).

expected_(manip, state(_, _)).
expected_(_, error(_, _)).
expected_(moveto(_, _), ok).
expected_(open(_), ok).
expected_(close(_), ok).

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
        Seconds is Motion * Scale * 1.25 + LineTime + Margin
    ;   Seconds = 60
    ).

%   motion_time_(+Robot, +Known, +Request, -Seconds) is semidet.
%   Fails when the motion time cannot be computed.
motion_time_(Robot, state(Units0, G0), Request, Seconds) :-
    Robot \== none,
    robot_property(Robot, joint_speed(_)),
    robot_property(Robot, gripper_speed(_)),
    (   Request = moveto(Units, G)
    ->  true
    ;   Request = open(G)
    ->  Units = Units0
    ;   Request = close(G)
    ->  Units = Units0
    ),
    robot_units_joints(Robot, Units0, Joints0),
    robot_units_joints(Robot, Units, Joints),
    robot_motion_time(Robot, Joints0-G0, Joints-G, Seconds).

%   read_reply_(+R, +Timeout, -Got)
%   Got is reply(Reply), timeout, garbled(Line) or noise(Codes).
read_reply_(R, Timeout, Got) :-
    R = robot_link(Spec, _, _, box(Link, _, _, _)),
    link_receive(Link, Timeout, Got0),
    (   Got0 == closed
    ->  throw(error(tskmstr(robot_link_down(Spec)), _))
    ;   Got0 = timeout(_)
    ->  Got = timeout
    ;   Got0 = line(_, Noise),
        Noise \== []
    ->  event_(R, noise(Noise)),
        Got = noise(Noise)
    ;   Got0 = line(Line, []),
        (   reply_line(Reply, Line)
        ->  Got = reply(Reply)
        ;   Got = garbled(Line)
        )
    ).

%   resync_(+R, +Retries, -State)
%   Drain until quiet (recording alarms), ask MANIP, skip late replies
%   and read the state.  Tried Retries + 1 times.
resync_(R, Retries, State) :-
    R = robot_link(Spec, _, Options, box(Link, _, _, _)),
    option(quiet(Quiet), Options, 0.2),
    option(resync_timeout(T), Options, 5),
    catch(link_drain(Link, Lines, [quiet(Quiet), max_time(T)]),
          error(tskmstr(link_closed(_)), _),
          throw(error(tskmstr(robot_link_down(Spec)), _))),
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
robot_event_(E) -->
    [ '~p'-[E] ].

/*  The session's state as events of its port, for the port's
    subscribers (the cell view): the composition root hands the
    executor a port that is the session's port fanned out to the
    subscribers, and that port also carries the world model after each
    change, the poses a command plans and teach mode's dry-run states.
    Nothing here changes what the primitives do or return; a subscriber
    only receives events (doc/view.md).
*/
:- module(state_events,
          [ state_port/3,              % +Port0, +Subscribers, -Port
            state_primitives/3,        % +Subscribers, +Prims, -Prims1
            state_dry_primitives/3,    % +Subscribers, +Dry, -Dry1
            state_observer/2,          % +Subscribers, -Observe
            state_emit/2,              % +Subscribers, +CellState
            state_event/1              % ?Event (documentation: the forms)
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../tasks/port', [port_emit/2]).
:- use_module('../tasks/executor', [cell_state/4]).
:- use_module('../tasks/task_file', [task_library_listing/2]).
:- use_module('../world/world', [world_parts/2]).

/** <module> The state on the event port

Subscribers is a list of ports (tasks/port.pl).  The port the
primitives get (state_port/3) sends every event to the session's port
first (it renders it and answers the questions), then a copy, answered,
to each subscriber.  Beside the stages' events it carries (port.pl's
port_event/1 lists them all):

  - world(World, Gripper): the world model and the gripper's set point
    after a change: a `run` whose result is done(S) (an acknowledged
    motion, an affix or unfix, an undo step) or partial(E, S) (where
    the arm is after a failure: a STOP, a lost motion), a `keep` (what
    planning learnt), a `resolve` that added a part (a vision
    insertion, shown before the command runs); and at the start
    (state_emit/2);
  - planned(Poses): the poses `pose(Joints, Gripper)` a `plan` or a
    `reverse` (undo) has planned, before anything is sent: where each
    motion ends (a MOVETO, a straight line's last waypoint, a travel's
    last phase);
  - planned_clear: the planned poses are void (a new command, a step
    that failed);
  - dry(World, Gripper): teach mode's dry run after one planned step;
  - library(Text): the task library in the `list` keyword's words,
    before each line the session reads.

The robot link's events come on the same port (the motion's port):
link_event/2 and, with the controller's STATUS stream,
live_joints(Joints, Gripper, Source) for each sample.
*/

%!  state_event(?Event) is nondet.
%
%   The forms of the state events, for documentation and checks.

state_event(world(_, _)).
state_event(planned(_)).
state_event(planned_clear).
state_event(dry(_, _)).
state_event(library(_)).

%!  state_port(+Port0, +Subscribers, -Port) is det.
%
%   Port sends each event to Port0 (whose answer to a question stands),
%   then to each of Subscribers.
%
%   @error type_error(list, Subscribers)

state_port(Port0, Subs, state_events:fanout_(Port0, Subs)) :-
    must_be(list, Subs).

fanout_(Port0, Subs, Event) :-
    port_emit(Port0, Event),
    forall(member(S, Subs), port_emit(S, Event)).

%!  state_primitives(+Subscribers, +Prims, -Prims1) is det.
%
%   Prims1 is the interpreter's primitives closure Prims, called as
%   `call(Prims, Port, Op, ...)` (session.pl), with Port fanned out to
%   Subscribers and the state events after each operation.

state_primitives(Subs, Prims, state_events:prims_(run, Subs, Prims)) :-
    must_be(list, Subs).

%!  state_dry_primitives(+Subscribers, +Dry, -Dry1) is det.
%
%   The same for teach mode's dry-run primitives: each planned step's
%   state is sent as dry(World, Gripper).  `none` stays `none`.

state_dry_primitives(_, none, none) :-
    !.
state_dry_primitives(Subs, Dry, state_events:prims_(dry, Subs, Dry)) :-
    must_be(list, Subs).

%!  state_observer(+Subscribers, -Observe) is det.
%
%   Observe is the session's observe service, called as
%   `call(Observe, Library)` before each line is read: it sends
%   library(Text) to Subscribers.

state_observer(Subs, state_events:observe_(Subs)) :-
    must_be(list, Subs).

observe_(Subs, Lib) :-
    task_library_listing(Lib, Text),
    emit_(Subs, library(Text)).

%!  state_emit(+Subscribers, +CellState) is det.
%
%   Send world(World, Gripper) of the interpreter's state
%   `cell_state(World, Frames, Gripper)` to Subscribers.

state_emit(Subs, S) :-
    must_be(list, Subs),
    (   cell_state(S, W, _, G)
    ->  emit_(Subs, world(W, G))
    ;   true
    ).

emit_(Subs, Event) :-
    forall(member(S, Subs), port_emit(S, Event)).

prims_(Mode, Subs, Prims, Port0, Op, A1, A2) :-
    state_port(Port0, Subs, Port),
    call(Prims, Port, Op, A1, A2),
    after_(Mode, Port, Op, [A1, A2]).
prims_(Mode, Subs, Prims, Port0, Op, A1, A2, A3) :-
    state_port(Port0, Subs, Port),
    call(Prims, Port, Op, A1, A2, A3),
    after_(Mode, Port, Op, [A1, A2, A3]).
prims_(Mode, Subs, Prims, Port0, Op, A1, A2, A3, A4) :-
    state_port(Port0, Subs, Port),
    call(Prims, Port, Op, A1, A2, A3, A4),
    after_(Mode, Port, Op, [A1, A2, A3, A4]).

after_(run, Port, run, [_, _, Result]) :-
    !,
    (   Result = done(S)
    ->  world_(Port, S)
    ;   Result = partial(_, S)             % the truth after a failure
    ->  port_emit(Port, planned_clear),
        world_(Port, S)
    ;   port_emit(Port, planned_clear)     % failed: nothing changed
    ).
after_(run, Port, begin, _) :-
    !,
    port_emit(Port, planned_clear).
after_(run, Port, keep, [_, _, S]) :-
    !,
    world_(Port, S).
after_(run, Port, resolve, [_, _, S0, S]) :-
    !,
    (   cell_state(S0, W0, _, _),
        cell_state(S, W, _, _),
        world_parts(W0, P0),
        world_parts(W, P),
        P0 \== P
    ->  world_(Port, S)
    ;   true
    ).
after_(run, Port, plan, [_, _, _, Step]) :-
    !,
    planned_(Port, [Step]).
after_(run, Port, reverse, [_, _, Steps]) :-
    !,
    (   is_list(Steps)
    ->  planned_(Port, Steps)
    ;   true
    ).
after_(dry, Port, plan, [_, _, _, step(_, _, S)]) :-
    !,
    (   cell_state(S, W, _, G)
    ->  port_emit(Port, dry(W, G))
    ;   true
    ).
after_(_, _, _, _).

world_(Port, S) :-
    (   cell_state(S, W, _, G)
    ->  port_emit(Port, world(W, G))
    ;   true
    ).

planned_(Port, Steps) :-
    findall(Pose, ( member(step(_, Device, _), Steps),
                    device_pose_(Device, Pose) ), Poses),
    (   Poses == []
    ->  true
    ;   port_emit(Port, planned(Poses))
    ).

% The pose a motion device ends at (the executor's devices): a MOVETO's
% joints, the last waypoint of a straight line (MOVEL), the end of the
% last phase of a travel with a straight depart or approach.
device_pose_(moveto(J, G), pose(J, G)).
device_pose_(path(Js, G), pose(J, G)) :-
    last(Js, J).
device_pose_(phases(Phases, G), pose(J, G)) :-
    last(Phases, Last),
    (   Last = joint(J)
    ->  true
    ;   Last = line(Js),
        last(Js, J)
    ).

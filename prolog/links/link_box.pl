/*  The mutable part of a host-side link to a device (the robot
    controller, robot_link.pl; the vision station, vision_link.pl): the
    line link it talks over, the events not yet collected and the event
    port of the exchange in progress.
*/
:- module(link_box,
          [ link_box/3,               % +Link, +Between, -Box
            box_link/2,               % +Box, -Link
            box_port/2,               % +Box, -Port
            box_reopen/4,             % +Box, +Spec, +Options, +Down
            box_events/2,             % +Box, -Events
            box_event/3,              % +Box, +Tag, +Event
            box_with_port/3,          % +Box, +Port, :Goal
            box_receive/5,            % +Box, +Timeout, +Tag, +Down, -Got
            box_drain/4,              % +Box, +Options, +Down, -Lines
            box_send_line/3           % +Box, +Line, +Down
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(link).
:- use_module('../tasks/port', [port_emit/2]).

:- meta_predicate box_with_port(+, +, 0).

/** <module> A device link's box: the link, its events, its port

A box is the compound

    box(Link, Events, B1, ..., Bk, Port)

changed in place: Link (link.pl) is replaced when the device is opened
again (box_reopen/4), Events are the events not yet collected (newest
first), Port (tasks/port.pl) is where the exchange in progress reports
them (`none` between exchanges); B1 ... Bk are the link kind's own (the
robot link keeps there what it knows of the arm; the vision link has
none) and are not looked at here.  Link and Events are set with
nb_setarg/3 (they outlive backtracking), Port with setarg/3 inside
box_with_port/3 (the port term itself, not a copy: a collector keeps
its events in it).

Tag is the functor and leading arguments of the message a port gets
for an event, the event being its last argument: link_event(Spec) for
the robot link, vision_event(Spec) for the vision link.  Down is the
error the link kind raises when its device has gone away
(error(tskmstr(robot_link_down(Spec)), _), ...).
*/

%!  link_box(+Link, +Between, -Box) is det.
%
%   A new box over Link: no events, no port, and the list Between of the
%   link kind's own arguments (B1 ... Bk above).
%   @error type_error(list, Between)

link_box(Link, Between, Box) :-
    must_be(list, Between),
    append([box, Link, []|Between], [none], List),
    Box =.. List.

%!  box_link(+Box, -Link) is det.
%!  box_port(+Box, -Port) is det.
%
%   The current link, and the port of the exchange in progress (`none`
%   between exchanges).

box_link(Box, Link) :-
    arg(1, Box, Link).

box_port(Box, Port) :-
    functor(Box, _, N),
    arg(N, Box, Port).

%!  box_reopen(+Box, +Spec, +Options, +Down) is det.
%
%   Close the link (whatever state it is in) and open Spec again with
%   Options (link_open/3); the box holds the new link.  The link kind
%   then resynchronises with its device.
%   @error Down if Spec cannot be opened again

box_reopen(Box, Spec, Options, Down) :-
    box_link(Box, Old),
    catch(link_close(Old), _, true),
    catch(link_open(Spec, Link, Options), _, throw(Down)),
    nb_setarg(1, Box, Link).

%!  box_events(+Box, -Events) is det.
%   The events since the last call, oldest first; clears them.

box_events(Box, Events) :-
    arg(2, Box, Rev),
    reverse(Rev, Events),
    nb_setarg(2, Box, []).

%!  box_event(+Box, +Tag, +Event) is det.
%   Keep Event for box_events/2 and report it to the port, as Tag with
%   Event added as its last argument.

box_event(Box, Tag, Event) :-
    arg(2, Box, Es),
    nb_setarg(2, Box, [Event|Es]),
    box_port(Box, Port),
    Tag =.. List0,
    append(List0, [Event], List),
    Message =.. List,
    port_emit(Port, Message).

%!  box_with_port(+Box, +Port, :Goal) is semidet.
%   Goal with Port as the port of the box, the previous one restored
%   after it (whatever its outcome).

box_with_port(Box, Port, Goal) :-
    functor(Box, _, N),
    arg(N, Box, Port0),
    setup_call_cleanup(
        setarg(N, Box, Port),
        Goal,
        setarg(N, Box, Port0)).

%!  box_receive(+Box, +Timeout, +Tag, +Down, -Got) is det.
%
%   The next line within Timeout seconds (link_receive/3): Got is
%   line(Line) for a clean line, noise(Codes) for one with noise bytes
%   (kept and reported as the event noise(Codes)), or timeout.
%   @error Down when the device went away

box_receive(Box, Timeout, Tag, Down, Got) :-
    box_link(Box, Link),
    link_receive(Link, Timeout, Got0),
    (   Got0 == closed
    ->  throw(Down)
    ;   Got0 = timeout(_)
    ->  Got = timeout
    ;   Got0 = line(_, Noise),
        Noise \== []
    ->  box_event(Box, Tag, noise(Noise)),
        Got = noise(Noise)
    ;   Got0 = line(Line, []),
        Got = line(Line)
    ).

%!  box_drain(+Box, +Options, +Down, -Lines) is det.
%   link_drain/3 of the box's link with Options.
%   @error Down when the device went away

box_drain(Box, Options, Down, Lines) :-
    box_link(Box, Link),
    catch(link_drain(Link, Lines, Options),
          error(tskmstr(link_closed(_)), _),
          throw(Down)).

%!  box_send_line(+Box, +Line, +Down) is det.
%   Send Line on the box's link.
%   @error Down when the device went away

box_send_line(Box, Line, Down) :-
    box_link(Box, Link),
    catch(link_send_line(Link, Line),
          error(io_error(write, _), _),
          throw(Down)).

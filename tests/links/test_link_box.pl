/*  Tests of prolog/links/link_box.pl: the mutable box the robot and
    vision links keep their link, events and port in, over a real pty.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/links/link').
:- use_module('../../prolog/links/link_box').
:- use_module('../../prolog/tasks/port').

%   A pty pair: Master the serving side, Box a box over the client side
%   opened through Spec.
box_pair(Master, Spec, Box) :-
    link_create_pty(Master, Path, []),
    atom_concat('pty:', Path, Spec),
    link_open(Spec, Host, []),
    link_box(Host, [known], Box).

close_pair(Master, Box) :-
    box_link(Box, Host),
    catch(link_close(Host), _, true),
    link_close(Master).

down_(error(tskmstr(test_down), _)).

:- begin_tests(link_box).

test(new_box_has_no_events_and_no_port,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       [Es, P, K] == [[], none, known] ]) :-
    box_events(B, Es),
    box_port(B, P),
    arg(3, B, K).

test(between_must_be_a_list, error(type_error(list, known), _)) :-
    link_box(nolink, known, _).

test(events_oldest_first_and_cleared,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       [Es, Es1] == [[a, b], []] ]) :-
    box_event(B, tag(s), a),
    box_event(B, tag(s), b),
    box_events(B, Es),
    box_events(B, Es1).

test(event_reaches_the_port_as_tag_with_the_event,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       [Got, P] == [[link_event(s, a)], none] ]) :-
    port_collector([], Port),
    box_with_port(B, Port, box_event(B, link_event(s), a)),
    port_events(Port, Got),
    box_port(B, P).

test(port_restored_after_an_error,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)), P == none ]) :-
    port_collector([], Port),
    catch(box_with_port(B, Port, throw(oops)), oops, true),
    box_port(B, P).

test(receive_a_clean_line,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       Got == line("Ok") ]) :-
    link_send_line(M, "Ok"),
    down_(Down),
    box_receive(B, 2, tag(s), Down, Got).

test(receive_noise_is_an_event,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       [Got, Es] == [noise([7]), [noise([7])]] ]) :-
    link_send_bytes(M, [0'O, 7, 0'k, 0'\n]),
    down_(Down),
    box_receive(B, 2, tag(s), Down, Got),
    box_events(B, Es).

test(receive_times_out,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       Got == timeout ]) :-
    down_(Down),
    box_receive(B, 0.05, tag(s), Down, Got).

test(receive_from_a_closed_peer_is_down,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       error(tskmstr(test_down), _) ]) :-
    link_close(M),
    down_(Down),
    box_receive(B, 2, tag(s), Down, _).

test(send_a_line,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       Line == "MANIP" ]) :-
    down_(Down),
    box_send_line(B, "MANIP", Down),
    link_read_line(M, Line, [timeout(2)]).

test(drain_takes_what_is_there,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       Lines == ["1", "2"] ]) :-
    link_send_line(M, "1"),
    link_send_line(M, "2"),
    down_(Down),
    box_drain(B, [quiet(0.1), max_time(2)], Down, Lines).

test(reopen_gives_a_new_link,
     [ setup(box_pair(M, Spec, B)), cleanup(close_pair(M, B)),
       Line == "again" ]) :-
    box_link(B, Old),
    down_(Down),
    box_reopen(B, Spec, [], Down),
    box_link(B, New),
    New \== Old,
    box_send_line(B, "again", Down),
    link_read_line(M, Line, [timeout(2)]).

test(reopen_of_a_spec_that_is_gone_is_down,
     [ setup(box_pair(M, _, B)), cleanup(close_pair(M, B)),
       error(tskmstr(test_down), _) ]) :-
    down_(Down),
    box_reopen(B, 'pty:/dev/pts/no_such_pty', [], Down).

:- end_tests(link_box).

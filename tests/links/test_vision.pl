/*  The host side of the vision station protocol (thesis 4.2.2) against
    a scripted station on a pty: the bytes of doc/protocols.md, the
    errors, and resynchronisation.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(socket)).
:- use_module(library(readutil)).
:- use_module('../../prolog/links/link').
:- use_module('../../prolog/links/vision_link').
:- use_module('../../prolog/tasks/port').

%   A scripted station: for each request line it reads, it sends the
%   lines the script gives (a list of replies per request, in order).
%   raw(Codes) sends bytes as they are; silent sends nothing.
station(Script, Station) :-
    link_create_pty(M, Path, []),
    atom_concat('pty:', Path, Spec),
    thread_create(serve_(M, Script), T, []),
    Station = station(M, T, Spec).

serve_(_, []) :-
    !.
serve_(M, [Expect-Replies|Script]) :-
    catch(link_read_line(M, Line, [timeout(10)]), _, fail),
    (   Line == Expect
    ->  maplist(reply_(M), Replies),
        serve_(M, Script)
    ;   link_send_line(M, "Error unexpected request"),
        serve_(M, [Expect-Replies|Script])
    ).

reply_(M, raw(Codes)) :-
    !,
    link_send_bytes(M, Codes).
reply_(_, silent) :-
    !.
reply_(_, sleep(S)) :-
    !,
    sleep(S).
reply_(M, Line) :-
    link_send_line(M, Line).

stop_station(station(M, T, _)) :-
    catch(thread_signal(T, throw(stop)), _, true),
    catch(thread_join(T, _), _, true),
    link_close(M).

opts([ack_timeout(0.5), picture_timeout(0.5), quiet(0.05)]).

open_station(Script, S, V) :-
    station(["0"-["Ok"]|Script], S),
    S = station(_, _, Spec),
    opts(O),
    vision_link_open(Spec, V, O).

close_station(S, V) :-
    catch(vision_link_close(V), _, true),
    stop_station(S).

:- begin_tests(vision_link).

test(picture_of_figure_5_3,
     [ setup(open_station(["1"-[], "2 100"-["1", "1 DISK 1.677E+02 \c
                                 2.378E+01 -5.789E+01", "Ok"]], S, V)),
       cleanup(close_station(S, V)),
       Os == [object(1, disk, 167.7, 23.78, -57.89)] ]) :-
    vision_picture(V, 2, 100, Os).

test(no_objects, [ setup(open_station(["1"-[], "1 100"-["0", "Ok"]], S, V)),
                   cleanup(close_station(S, V)),
                   Os == [] ]) :-
    vision_picture(V, 1, 100, Os).

test(names_with_spaces_and_plain_decimals,
     [ setup(open_station(["1"-[], "2 100"-["2",
                                            "1 T SECTION 310.2 42.78 -131.7",
                                            "2 DISK 10 20 0", "Ok"]], S, V)),
       cleanup(close_station(S, V)),
       Os == [object(1, t_section, 310.2, 42.78, -131.7),
              object(2, disk, 10.0, 20.0, 0.0)] ]) :-
    vision_picture(V, 2, 100, Os).

test(station_error, [ setup(open_station(["1"-[], "3 100"-["Error camera 3"]],
                                         S, V)),
                      cleanup(close_station(S, V)),
                      error(tskmstr(vision_error("camera 3")), _) ]) :-
    vision_picture(V, 3, 100, _).

test(disengage, [ setup(open_station(["-1"-["Ok"]], S, V)),
                  cleanup(close_station(S, V)) ]) :-
    vision_disengage(V).

%   A station whose first answer to picture "2 100" is First (then the
%   resync's "0" and a good second picture): the host must resynchronise
%   once, for the reason Why, and return the second picture's disk.
open_retry_station(First, S, V) :-
    open_station(["1"-[], "2 100"-First, "0"-["Ok"],
                  "1"-[], "2 100"-["1", "1 DISK 1 2 3", "Ok"]], S, V).

retried_picture(V, Why, Os) :-
    vision_picture(V, 2, 100, Os),
    vision_events(V, [resync(Why), retried(picture)]).

disk_(object(1, disk, 1.0, 2.0, 3.0)).

% The link's warnings go to the event port of the request, not to
% print_message: a collector sees them, and they are still kept.
test(warnings_are_events_of_the_port,
     [ setup(open_retry_station(["#?"], S, V)),
       cleanup(close_station(S, V)) ]) :-
    port_collector([], P),
    vision_picture(V, 2, 100, Os, [port(P)]),
    assertion(Os = [_]),
    port_events(P, Es),
    V = vision_link(Spec, _, _),
    assertion(Es == [vision_event(Spec, resync(garbled("#?"))),
                     vision_event(Spec, retried(picture))]),
    vision_events(V, [resync(_), retried(picture)]).

test(garbled_count_resynchronises_and_asks_again,
     [ setup(open_retry_station(["#?"], S, V)),
       cleanup(close_station(S, V)),
       Why-Os =@= garbled("#?")-[D] ]) :-
    disk_(D),
    retried_picture(V, Why, Os).

test(huge_garbled_count_resynchronises,
     [ setup(open_retry_station(["99999999999999999999"], S, V)),
       cleanup(close_station(S, V)),
       Why-Os =@= timeout-[D] ]) :-
    disk_(D),
    retried_picture(V, Why, Os).

test(late_reply_is_drained_not_taken_for_the_next,
     [ setup(open_retry_station([sleep(0.7), "1", "1 DISK 9 9 9", "Ok"],
                                S, V)),
       cleanup(close_station(S, V)),
       Why-Os =@= timeout-[D] ]) :-
    disk_(D),
    retried_picture(V, Why, Os).

test(noise_is_reported, [ setup(open_station(["1"-[], "2 100"-[raw([0, 0'0,
                                  0'\r, 0'\n])], "0"-["Ok"],
                                  "1"-[], "2 100"-["0", "Ok"]], S, V)),
                          cleanup(close_station(S, V)),
                          [Os, Es] == [[], [noise([0]), resync(noise([0])),
                                            retried(picture)]] ]) :-
    vision_picture(V, 2, 100, Os),
    vision_events(V, Es).

test(no_station, [ setup(station([], S)), cleanup(stop_station(S)),
                   error(tskmstr(vision_no_reply(_)), _) ]) :-
    S = station(_, _, Spec),
    opts(O),
    vision_link_open(Spec, _, O).

test(station_gone, [ setup(open_station([], S, V)),
                     cleanup(catch(vision_link_close(V), _, true)),
                     error(tskmstr(vision_link_down(_)), _) ]) :-
    stop_station(S),
    vision_picture(V, 2, 100, _).

test(bad_camera_argument, [ setup(open_station([], S, V)),
                            cleanup(close_station(S, V)),
                            error(type_error(positive_integer, 0), _) ]) :-
    vision_picture(V, 0, 100, _).

:- end_tests(vision_link).

:- begin_tests(vision_reconnect).

%   A TCP station that answers "0" with "Ok" and hangs up after its
%   first session's one request; the second session stays.
tcp_station(Port, T) :-
    tcp_socket(S),
    tcp_setopt(S, reuseaddr),
    tcp_bind(S, localhost:Port),
    tcp_listen(S, 2),
    thread_create(tcp_sessions_(S, 2), T, []).

tcp_sessions_(S, 0) :-
    !,
    tcp_close_socket(S).
tcp_sessions_(S, N) :-
    tcp_accept(S, C, _),
    tcp_open_socket(C, Pair),
    stream_pair(Pair, In, Out),
    (   N == 2
    ->  Max = 1
    ;   Max = 2
    ),
    catch(forall(between(1, Max, _),
                 ( read_line_to_string(In, L),
                   L \== end_of_file,
                   format(Out, "Ok\r\n", []),
                   flush_output(Out) )),
          _, true),
    close(Pair, [force(true)]),
    N1 is N - 1,
    tcp_sessions_(S, N1).

test(reconnect_after_the_station_hung_up,
     [ setup(tcp_station(Port, T)), cleanup(thread_join(T, _)),
       Down == true ]) :-
    format(atom(Spec), 'tcp:localhost:~w', [Port]),
    opts(O),
    vision_link_open(Spec, V, O),
    catch(( vision_acknowledge(V), Down = false ),
          error(tskmstr(vision_link_down(_)), _),
          Down = true),
    vision_reconnect(V),
    vision_acknowledge(V),
    vision_link_close(V).

:- end_tests(vision_reconnect).

:- begin_tests(vision_object_line).

test(format_as_figure_5_3, L == "1 DISK 1.677E+02 2.378E+01 -5.789E+01") :-
    vision_object_line(object(1, disk, 167.7, 23.78, -57.89), L).

test(format_spaces, L == "2 T SECTION 3.102E+02 4.278E+01 -1.317E+02") :-
    vision_object_line(object(2, t_section, 310.2, 42.78, -131.7), L).

test(too_few_fields, fail) :-
    vision_object_line(_, "1 DISK 2 3").

test(parse_figure_5_3, O == object(1, disk, 167.7, 23.78, -57.89)) :-
    vision_object_line(O, "1 DISK 1.677E+02 2.378E+01 -5.789E+01").

test(parse_plain_decimals, O == object(2, t_section, 310.2, -42.78, 0.5)) :-
    vision_object_line(O, "2 T SECTION 310.2 -42.78 .5").

%   Only decimal and E notation: Prolog's other number syntax, infinities
%   and NaNs, and floats out of range make a garbled line (a failure, so
%   the link resynchronises), never an arithmetic error.
test(not_decimal_numbers_are_garbled, Parsed == []) :-
    findall(L,
            ( member(L, [ "1 DISK 1.0Inf 2 3", "1 DISK 1.5NaN 2 3",
                          "1 DISK inf 2 3", "1 DISK 1e400 2 3",
                          "1 DISK 0x10 2 3", "1 DISK 1r3 2 3",
                          "1 DISK 0'a 2 3", "1 DISK 1_000 2 3",
                          "0x1 DISK 1 2 3", "1 DISK 1e 2 3",
                          "1 DISK 1.2.3 2 3" ]),
              catch(vision_object_line(_, L), _, true) ),
            Parsed).

:- end_tests(vision_object_line).

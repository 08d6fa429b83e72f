/*  Tests of prolog/links/excalibur_protocol.pl: the lines of the
    Excalibur controller protocol (doc/protocols.md), formatted and
    parsed, and the lines that are not the protocol's.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../../prolog/links/excalibur_protocol').

home_([0, 0, -9000, 0, -9000, 0]).

:- begin_tests(excalibur_requests).

test(moveto_line, L == "MOVETO 0 0 -9000 0 -9000 0 40") :-
    home_(U),
    request_line(moveto(U, 40), L).

test(simple_request_lines,
     Ls == ["MANIP", "OPEN 10", "CLOSE 5", "STOP", "STATUS 100",
            "SPEED 50"]) :-
    maplist([R, L]>>request_line(R, L),
            [manip, open(10), close(5), stop, status(100), speed(50)], Ls).

test(every_request_round_trips) :-
    home_(U),
    forall(member(R, [moveto(U, 40), manip, open(10), close(5), stop,
                      status(100), speed(50)]),
           ( request_line(R, L),
             request_line(R1, L),
             R1 == R )).

test(parse_accepts_lower_case_and_runs_of_spaces, R == open(7)) :-
    request_line(R, "  open    7 ").

test(moveto_misspelt_as_on_the_controller, R == moveto([1, 2, 3, 4, 5, 6],
                                                       0)) :-
    request_line(R, "MOVEFO 1 2 3 4 5 6 0").

test(halt_is_stop, R == stop) :-
    request_line(R, "HALT").

test(movel_is_one_text_of_crlf_lines,
     L == "MOVEL 2\r\n1 2 3 4 5 6 0\r\n7 8 9 10 11 12 5") :-
    request_line(movel([point([1, 2, 3, 4, 5, 6], 0),
                        point([7, 8, 9, 10, 11, 12], 5)]), L).

test(movel_lines,
     Ls == ["MOVEL 1", "1 2 3 4 5 6 0"]) :-
    request_lines(movel([point([1, 2, 3, 4, 5, 6], 0)]), Ls).

test(movel_header_parses_alone, R == movel_header(3)) :-
    request_line(R, "MOVEL 3").

test(waypoint_round_trip, P == point([1, -2, 3, 4, 5, 6], 9)) :-
    waypoint_line(point([1, -2, 3, 4, 5, 6], 9), L),
    waypoint_line(P, L).

test(five_joints_do_not_parse, fail) :-
    request_line(_, "MOVETO 1 2 3 4 5 6").

test(garbage_does_not_parse, fail) :-
    request_line(_, "MOVE IT").

test(trailing_words_do_not_parse, fail) :-
    request_line(_, "MANIP NOW").

test(format_a_moveto_of_five_joints,
     error(type_error(excalibur_request, moveto([1, 2, 3, 4, 5], 0)), _)) :-
    request_line(moveto([1, 2, 3, 4, 5], 0), _).

test(format_an_open_of_a_float,
     error(type_error(excalibur_request, open(1.5)), _)) :-
    request_line(open(1.5), _).

test(format_an_empty_movel,
     error(type_error(excalibur_request, movel([])), _)) :-
    request_line(movel([]), _).

test(parse_a_non_text, error(type_error(text, 42), _)) :-
    request_line(_, 42).

test(format_a_bad_waypoint,
     error(type_error(excalibur_waypoint, point([1], 0)), _)) :-
    waypoint_line(point([1], 0), _).

:- end_tests(excalibur_requests).

:- begin_tests(excalibur_replies).

test(reply_lines,
     Ls == ["OK", "0 0 -9000 0 -9000 0 40", "STOPPED 0 0 -9000 0 -9000 0 40",
            "AT 0 0 -9000 0 -9000 0 40", "ERROR 3 JOINT 2 LIMIT",
            "ALARM 7 OVERHEAT"]) :-
    home_(U),
    maplist([R, L]>>reply_line(R, L),
            [ok, state(U, 40), stopped(U, 40), at(U, 40),
             error(3, "JOINT 2 LIMIT"), alarm(7, "OVERHEAT")], Ls).

test(every_reply_round_trips) :-
    home_(U),
    forall(member(R, [ok, state(U, 40), stopped(U, 40), at(U, 40),
                      error(1, "UNKNOWN COMMAND"), alarm(7, "OVERHEAT")]),
           ( reply_line(R, L),
             reply_line(R1, L),
             R1 == R )).

test(error_text_spaces_normalised, R == error(2, "BAD ARGUMENTS")) :-
    reply_line(R, "ERROR 2   BAD   ARGUMENTS  ").

test(lower_case_reply_is_garbled, fail) :-
    reply_line(_, "ok").

test(half_a_state_is_garbled, fail) :-
    reply_line(_, "0 0 -9000").

test(error_without_text_is_garbled, fail) :-
    reply_line(_, "ERROR 3").

test(format_an_error_with_an_atom_text,
     error(type_error(excalibur_reply, error(1, unknown)), _)) :-
    reply_line(error(1, unknown), _).

test(format_a_non_reply, error(type_error(excalibur_reply, hello), _)) :-
    reply_line(hello, _).

:- end_tests(excalibur_replies).

:- begin_tests(excalibur_errors).

test(error_codes, Cs == [1-unknown_command, 2-bad_arguments,
                         4-gripper_limit]) :-
    findall(C-E, ( member(E, [unknown_command, bad_arguments,
                              gripper_limit]),
                   controller_error(E, C, _) ), Cs).

test(joint_limit_text, T == "JOINT 4 LIMIT") :-
    controller_error(joint_limit(4), 3, T).

test(joint_limit_from_its_text, J == 5) :-
    controller_error(joint_limit(J), 3, "JOINT 5 LIMIT").

test(joint_limits_enumerated, N == 6) :-
    aggregate_all(count, controller_error(joint_limit(_), 3, _), N).

test(unknown_error_text, fail) :-
    controller_error(_, _, "ON FIRE").

:- end_tests(excalibur_errors).

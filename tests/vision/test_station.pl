/*  The vision station (VISYS remote mode, 4.2.2): the protocol of
    doc/protocols.md, line by line in-process, and a round trip with
    `visys station` as its own process over a pty.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).
:- use_module('../../vision/vision').
:- use_module('../../vision/station').
:- use_module('../../prolog/links/link').
:- use_module('../../prolog/links/vision_link').
:- use_module('../../prolog/world/cell').

:- begin_tests(vision_station).

silhouette_(Type, S) :-
    cell_load(tskmstr(cells/demo), Cell),
    once(cell_part_type(Cell, Type, Props)),
    memberchk(silhouette(S), Props).

% A frame directory with cam2.pgm: a T section at (320, 80) mm turned
% 30 degrees and a triangle nobody taught; no cam1.pgm.
frames_(Dir) :-
    tmp_file(frames, Dir),
    make_directory(Dir),
    silhouette_(t_section, S),
    vision_silhouette_shapes(S, place(320, 80, 30), 1.25, Shapes),
    directory_file_path(Dir, 'cam2.pgm', F),
    vision_render(512, 128, [polygon([20-20, 60-20, 20-60])|Shapes], F).

config_(Dir, Config) :-
    vision_library_load('vision/shapes/demo.shapes', Lib),
    station_config([source(dir(Dir)), library(Lib)], Config).

% The replies to a sequence of request lines, from the idle state.
replies_(Dir, Lines, Replies) :-
    config_(Dir, Config),
    foldl([L, S0-R0, S-R]>>( station_line(L, Config, S0, Rs, S),
                             append(R0, Rs, R) ),
          Lines, idle-[], _-Replies).

test(acknowledge, [setup(frames_(D)),
                   cleanup(delete_directory_and_contents(D)), R == ["Ok"]]) :-
    replies_(D, ["0"], R).

test(disengage_stops, [setup(frames_(D)),
                       cleanup(delete_directory_and_contents(D)),
                       [R, S] == [["Ok"], stopped]]) :-
    config_(D, C),
    station_line("-1", C, idle, R, S).

test(picture_two_lines, [setup(frames_(D)),
                         cleanup(delete_directory_and_contents(D))]) :-
    replies_(D, ["1", "2 100"], R),
    R = ["2", L1, L2, "Ok"],
    split_string(L1, " ", "", ["1", "UNKNOWN", _, _, _]),
    split_string(L2, " ", "", ["2", "T", "SECTION", Xs, Ys, As]),
    maplist([Str, N]>>number_string(N, Str), [Xs, Ys, As], [X, Y, A]),
    % the T section's centroid is 17.8 mm along its y axis from its origin
    assertion(abs(X - (320 - 17.78*sin(30*pi/180))) < 1),
    assertion(abs(Y - (80 + 17.78*cos(30*pi/180))) < 1),
    assertion(abs(A - 30) < 1.5),
    assertion(sub_string(Xs, _, _, _, "E+02")).

% The untaught triangle is logged: the nearest record (with no holes)
% and its distance beyond the reject threshold.
:- dynamic logged_/1.
:- multifile user:message_hook/3.
user:message_hook(vision_station(unknown(C, I, X, Y, Why)), _, _) :-
    assertz(logged_(unknown(C, I, X, Y, Why))).

test(unknown_logged_with_nearest_record,
     [ setup((frames_(D), retractall(logged_(_)))),
       cleanup(delete_directory_and_contents(D)) ]) :-
    replies_(D, ["1 2 100"], ["2", _, _, "Ok"]),
    findall(W, logged_(unknown(2, 1, _, _, W)), Ws),
    assertion(Ws = [nearest(_, _, 5.0, _, _)]),
    Ws = [nearest(Name, Dist, _, Worst, _)],
    assertion(memberchk(Name, [bolt, t_section, pallet])),
    assertion(Dist > 5.0),
    assertion(atom(Worst)),
    message_text_(vision_station(unknown(2, 1, 0, 0, nearest(Name, Dist,
                                                            5.0, Worst,
                                                            9.9))),
                  Text),
    assertion(sub_atom(Text, _, _, _, nearest)).

message_text_(Term, Text) :-
    phrase(prolog:message(Term), Lines),
    with_output_to(atom(Text), print_message_lines(current_output, '',
                                                   Lines)).

test(picture_one_line, [setup(frames_(D)),
                        cleanup(delete_directory_and_contents(D))]) :-
    replies_(D, ["1 2 100"], ["2", _, _, "Ok"]).

test(numbers_in_figure_5_3_form,
     [L == "1 DISK 1.677E+02 2.378E+01 -5.789E+01"]) :-
    station:object_line_(object(1, disk, 167.7, 23.78, -57.89), L).

test(no_objects, [setup(frames_(D)), cleanup(delete_directory_and_contents(D)),
                  R == ["0", "Ok"]]) :-
    directory_file_path(D, 'cam2.pgm', F),
    vision_render(512, 128, [], F),
    replies_(D, ["1", "2 100"], R).

% An all-white frame is one object touching the border: UNKNOWN.
test(all_white_frame, [setup(frames_(D)),
                       cleanup(delete_directory_and_contents(D))]) :-
    directory_file_path(D, 'cam2.pgm', F),
    vision_render(512, 128, [rect(255.5, 63.5, 512, 128, 0)], F),
    replies_(D, ["1", "2 100"], R),
    assertion(R = ["1", _, "Ok"]),
    R = [_, L, _],
    assertion(sub_string(L, 0, _, _, "1 UNKNOWN ")).

% A frame of specks (half the pixels flipped): a count, as many object
% lines, all UNKNOWN (what survives shrink/grow and the 20-pixel
% minimum area is a few large clumps).
test(speck_frame, [setup(frames_(D)),
                   cleanup(delete_directory_and_contents(D))]) :-
    directory_file_path(D, 'cam2.pgm', F),
    vision_render(512, 128, [], F, [noise(0.5), seed(4)]),
    replies_(D, ["1", "2 100"], [Count|Rest]),
    number_string(N, Count),
    once(append(Lines, ["Ok"], Rest)),
    assertion(N >= 1),
    assertion(length(Lines, N)),
    forall(member(L, Lines),
           assertion(split_string(L, " ", "", [_, "UNKNOWN", _, _, _]))).

test(camera_not_served, [setup(frames_(D)),
                         cleanup(delete_directory_and_contents(D)),
                         R == ["Error camera 3"]]) :-
    replies_(D, ["1", "3 100"], R).

test(camera_not_a_number, [setup(frames_(D)),
                           cleanup(delete_directory_and_contents(D)),
                           R == ["Error camera x"]]) :-
    replies_(D, ["1", "x 100"], R).

test(camera_line_with_extra_fields, [setup(frames_(D)),
                                     cleanup(delete_directory_and_contents(D)),
                                     R == ["Error command", "Ok"]]) :-
    replies_(D, ["1", "2 100 7", "0"], R).

test(bad_exposure, [setup(frames_(D)),
                    cleanup(delete_directory_and_contents(D)),
                    R == ["Error exposure", "Error exposure"]]) :-
    replies_(D, ["1", "2 fast", "1", "2 -5"], R).

% The station warns about the camera on its own terminal (muted here).
test(failing_camera_error_reply,
     [ setup(( frames_(D),
               asserta((user:message_hook(_, warning, _) :- true), Ref) )),
       cleanup(( erase(Ref), delete_directory_and_contents(D) )),
       R == ["Error capture", "Ok"] ]) :-
    replies_(D, ["1", "1 100", "0"], R).

test(unknown_request, [setup(frames_(D)),
                       cleanup(delete_directory_and_contents(D)),
                       R == ["Error command", "Error command", "Ok"]]) :-
    replies_(D, ["7", "hello world", "0"], R).

test(blank_lines_ignored, [setup(frames_(D)),
                           cleanup(delete_directory_and_contents(D)),
                           R == ["Ok"]]) :-
    replies_(D, ["", "  ", "0"], R).

% a lone request after `1` (the host resynchronising) is a new request
test(resync_after_picture, [setup(frames_(D)),
                            cleanup(delete_directory_and_contents(D)),
                            R == ["Ok"]]) :-
    replies_(D, ["1", "0"], R).

test(config_needs_source, [error(existence_error(option, source))]) :-
    station_config([library([])], _).

                 /*******************************
                 *   THE PROGRAM OVER A PTY     *
                 *******************************/

station_process_(Dir, Master, Pid) :-
    link_create_pty(Master, Path, []),
    atom_concat('--link=pty:', Path, LinkOpt),
    atom_concat('--source=dir:', Dir, SourceOpt),
    process_create(path(swipl),
                   [ 'vision/visys.pl', station, LinkOpt, SourceOpt,
                     '--library=vision/shapes/demo.shapes',
                     '--cell=prolog/cells/demo.pl' ],
                   [ process(Pid), stdout(null), stderr(null) ]).

stop_(Dir, Master, Pid) :-
    end_process_(Pid, 0),
    link_close(Master),
    delete_directory_and_contents(Dir).

% Kill the station if it is still running (a test that passed waited
% for it already).
end_process_(Pid, Timeout) :-
    catch(process_wait(Pid, S, [timeout(Timeout)]), _, S = gone),
    (   S == timeout
    ->  process_kill(Pid),
        process_wait(Pid, _)
    ;   true
    ).

% The station drops what it finds queued when it opens the line, so
% say `0` until it answers, then drain the extra answers.
until_ok_(Master, Tries) :-
    Tries > 0,
    link_send_line(Master, "0"),
    catch(link_read_line(Master, L, [timeout(1)]), _, L = timeout),
    (   L == "Ok"
    ->  link_drain(Master, _, [quiet(0.5)])
    ;   T1 is Tries - 1,
        until_ok_(Master, T1)
    ).

ask_(Master, Line, Reply) :-
    link_send_line(Master, Line),
    link_read_line(Master, Reply, [timeout(20)]).

test(round_trip_over_pty,
     [ setup(( frames_(D), station_process_(D, M, Pid) )),
       cleanup(stop_(D, M, Pid)) ]) :-
    assertion(until_ok_(M, 40)),
    assertion(ask_(M, "0", "Ok")),
    link_send_line(M, "1"),
    ask_(M, "2 100", Count),
    assertion(Count == "2"),
    ask_(M, "", _),                                   % blank: no reply
    link_read_line(M, _, [timeout(5)]),
    link_read_line(M, Ok, [timeout(5)]),
    assertion(Ok == "Ok"),
    ask_(M, "5", Err),
    assertion(Err == "Error command"),
    link_send_line(M, "1"),
    ask_(M, "9 100", CamErr),
    assertion(CamErr == "Error camera 9"),
    link_send_line(M, "1"),
    ask_(M, "2 fast", ExpErr),
    assertion(ExpErr == "Error exposure"),
    link_send_line(M, "1"),                           % no cam1.pgm
    ask_(M, "1 100", CapErr),
    assertion(CapErr == "Error capture"),
    ask_(M, "1 2", Garbled),                          % `1` lost its number
    assertion(Garbled == "Error command"),
    ask_(M, "0\u0007\u0000", Noisy),                  % noise is dropped
    assertion(Noisy == "Ok"),
    ask_(M, "-1", Bye),
    assertion(Bye == "Ok"),
    process_wait(Pid, Status, [timeout(20)]),
    assertion(Status == exit(0)).

% The host side of the links component (prolog/links/vision_link.pl)
% against this station, which makes the pty itself (--pty) and says
% where it is.
station_pty_process_(Dir, Spec, Pid, Out) :-
    atom_concat('--source=dir:', Dir, SourceOpt),
    process_create(path(swipl),
                   [ 'vision/visys.pl', station, '--pty', SourceOpt,
                     '--library=vision/shapes/demo.shapes',
                     '--cell=prolog/cells/demo.pl' ],
                   [ process(Pid), stdout(pipe(Out)), stderr(null) ]),
    read_line_to_string(Out, Line),
    split_string(Line, " ", "", ["pty", Path]),
    atom_concat('pty:', Path, Spec).

stop_pty_(Dir, Pid, Out) :-
    end_process_(Pid, 5),
    close(Out),
    delete_directory_and_contents(Dir).

test(host_side_vision_link_round_trip,
     [ setup(( frames_(D), station_pty_process_(D, Spec, Pid, Out) )),
       cleanup(stop_pty_(D, Pid, Out)),
       [Names, Status] == [[unknown, t_section], exit(0)] ]) :-
    vision_link_open(Spec, V, [ack_timeout(20)]),
    vision_picture(V, 2, 100, Objects),
    maplist([object(_, N, _, _, _), N]>>true, Objects, Names),
    vision_disengage(V),
    vision_link_close(V),
    process_wait(Pid, Status, [timeout(20)]).

% A TCP server station: a host that goes away makes room for the next;
% `-1` ends it.
station_tcp_process_(Dir, Port, Pid, Out) :-
    atom_concat('--source=dir:', Dir, SourceOpt),
    process_create(path(swipl),
                   [ 'vision/visys.pl', station, '--listen=0', SourceOpt,
                     '--library=vision/shapes/demo.shapes',
                     '--cell=prolog/cells/demo.pl' ],
                   [ process(Pid), stdout(pipe(Out)), stderr(null) ]),
    read_line_to_string(Out, Line),
    split_string(Line, " ", "", ["tcp", P]),
    number_string(Port, P).

test(tcp_server_hosts_in_turn,
     [ setup(( frames_(D), station_tcp_process_(D, Port, Pid, Out) )),
       cleanup(stop_pty_(D, Pid, Out)),
       [N1, N2, Status] == [2, 2, exit(0)] ]) :-
    format(atom(Spec), 'tcp:localhost:~w', [Port]),
    vision_link_open(Spec, V1, [ack_timeout(20)]),
    vision_picture(V1, 2, 100, O1),
    length(O1, N1),
    vision_link_close(V1),                    % goes away without -1
    vision_link_open(Spec, V2, [ack_timeout(20)]),
    vision_picture(V2, 2, 100, O2),
    length(O2, N2),
    vision_disengage(V2),
    vision_link_close(V2),
    process_wait(Pid, Status, [timeout(20)]).

:- end_tests(vision_station).

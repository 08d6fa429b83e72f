/*  Tests of prolog/links/link.pl: one line-based link over a pty and TCP.
*/
:- use_module(library(plunit)).
:- use_module(library(socket)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module('../../prolog/links/link').
:- use_module('../../prolog/links/robot_link').
:- use_module('../../prolog/links/vision_link').
:- use_module('../../prolog/sim/sim_cell').

%   A pty pair: Master is the serving side (as the simulator uses it),
%   Host the client side opened through its spec.
pty_pair(Master, Host) :-
    link_create_pty(Master, Path, []),
    atom_concat('pty:', Path, Spec),
    link_open(Spec, Host, []).

close_pair(Master, Host) :-
    link_close(Host),
    link_close(Master).

raw_send(Link, Codes) :-
    link_send_bytes(Link, Codes).

:- begin_tests(link_pty).

test(round_trip_both_ways, [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
                             [A, B] == ["MANIP", "8832 -3384 1394"] ]) :-
    link_send_line(H, "MANIP"),
    link_read_line(M, A, [timeout(2)]),
    link_send_line(M, '8832 -3384 1394'),
    link_read_line(H, B, [timeout(2)]).

test(cr_lf_and_lf_both_end_a_line,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       [A, B] == ["OK", "Ok"] ]) :-
    raw_send(M, `OK\r\nOk\n`),
    link_read_line(H, A, [timeout(2)]),
    link_read_line(H, B, [timeout(2)]).

test(two_lines_in_one_burst_are_two_reads,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       Ls == ["1", "1 DISK 1.677E+02 2.378E+01 -5.789E+01", "Ok"] ]) :-
    raw_send(M, `1\r\n1 DISK 1.677E+02 2.378E+01 -5.789E+01\r\nOk\r\n`),
    findall(L, ( between(1, 3, _), link_read_line(H, L, [timeout(2)]) ), Ls).

test(timeout_reports_the_partial_line,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       error(tskmstr(link_timeout(_, "12 3")), _) ]) :-
    raw_send(M, `12 3`),
    link_read_line(H, _, [timeout(0.2)]).

test(partial_line_survives_a_timeout,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       L == "12 34" ]) :-
    raw_send(M, `12 3`),
    catch(link_read_line(H, _, [timeout(0.1)]),
          error(tskmstr(link_timeout(_, _)), _), true),
    raw_send(M, `4\r\n`),
    link_read_line(H, L, [timeout(2)]).

test(deadline_is_overall_not_per_byte,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       error(tskmstr(link_timeout(_, _)), _) ]) :-
    % a peer that dribbles one byte every 50 ms never completes a line
    thread_create(( between(1, 20, _),
                    catch(raw_send(M, `x`), _, true),
                    sleep(0.05),
                    fail
                  ; true
                  ), T, []),
    call_cleanup(link_read_line(H, _, [timeout(0.3)]),
                 thread_join(T, _)).

test(noise_bytes_removed_and_reported,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       L-N == "OK"-[0, 4, 19, 200] ]) :-
    % NUL, ^D (an EOF on a cooked tty), XOFF (freezes a cooked tty), 8-bit
    raw_send(M, [0, 0'O, 4, 19, 0'K, 200, 0'\r, 0'\n]),
    link_read_line(H, L, [timeout(2), noise(N)]).

test(drain_returns_complete_lines_and_drops_the_partial,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       Ls-L == ["OK", "ALARM 10 COMMUNICATION"]-"MANIP" ]) :-
    raw_send(M, `OK\r\nALARM 10 COMMUNICATION\r\nhalf a li`),
    link_drain(H, Ls, [quiet(0.1)]),
    link_send_line(H, "MANIP"),
    link_read_line(M, L, [timeout(2)]).

test(peer_gone_is_link_closed,
     [ setup(pty_pair(M, H)), cleanup(link_close(H)),
       error(tskmstr(link_closed(_)), _) ]) :-
    link_close(M),
    link_read_line(H, _, [timeout(2)]).

test(write_to_gone_peer_is_io_error,
     [ setup(pty_pair(M, H)), cleanup(link_close(H)),
       error(io_error(write, _), _) ]) :-
    link_close(M),
    link_send_line(H, "MANIP").

test(flush_input_discards_stale_bytes,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       L == "fresh" ]) :-
    raw_send(M, `stale\r\nsta`),
    sleep(0.05),
    link_flush_input(H),
    raw_send(M, `fresh\r\n`),
    link_read_line(H, L, [timeout(2)]).

test(reopen_after_close_sees_no_stale_bytes,
     [ setup(link_create_pty(M, Path, [])), cleanup(link_close(M)),
       L == "new" ]) :-
    atom_concat('pty:', Path, Spec),
    link_open(Spec, H1, []),
    link_close(H1),
    raw_send(M, `old\r\n`),
    sleep(0.05),
    link_open(Spec, H2, []),
    raw_send(M, `new\r\n`),
    call_cleanup(link_read_line(H2, L, [timeout(2)]), link_close(H2)).

test(device_is_set_raw_at_the_baud_asked_for,
     [ setup(link_create_pty(M, Path, [])), cleanup(link_close(M)) ]) :-
    atom_concat('pty:', Path, Spec),
    link_open(Spec, H, [baud(19200)]),
    call_cleanup(stty_settings(Path, Words), link_close(H)),
    assertion(memberchk("19200", Words)),
    forall(member(Flag, ["-echo", "-icanon", "-icrnl", "-opost", "-ixon",
                         "-isig", "cs8", "-parenb", "-cstopb", "clocal"]),
           assertion(memberchk(Flag, Words))).

% A Linux pty keeps cs8 and no parity whatever it is asked (its driver
% has no character framing); the stop bits it does keep.
test(two_stop_bits, [ setup(link_create_pty(M, Path, [])),
                      cleanup(link_close(M)) ]) :-
    atom_concat('pty:', Path, Spec),
    link_open(Spec, H, [stop_bits(2)]),
    call_cleanup(stty_settings(Path, Words), link_close(H)),
    assertion(memberchk("cstopb", Words)).

test(transcript_of_lines_sent_and_received,
     [ setup(link_create_pty(M, Path, [])), cleanup(link_close(M)),
       T == "> MANIP\n< 0 0 0 0 0 0 0\n" ]) :-
    atom_concat('pty:', Path, Spec),
    with_output_to(string(T),
                   ( current_output(Out),
                     link_open(Spec, H, [transcript(Out)]),
                     link_send_line(H, "MANIP"),
                     link_read_line(M, _, [timeout(2)]),
                     link_send_line(M, "0 0 0 0 0 0 0"),
                     link_read_line(H, _, [timeout(2)]),
                     link_close(H) )).

test(receive_reports_instead_of_raising,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       [G1, G2] == [timeout("OK"), line("OK", [7])] ]) :-
    raw_send(M, `O\aK`),
    link_receive(H, 0.1, G1),
    raw_send(M, `\r\n`),
    link_receive(H, 1, G2).

test(a_flood_without_newline_comes_back_in_lines_of_4096,
     [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
       [L1, L2] == [4096, 4] ]) :-
    length(Xs, 4100),
    maplist(=(0'x), Xs),
    raw_send(M, Xs),
    raw_send(M, `\n`),
    link_read_line(H, A, [timeout(2)]),
    link_read_line(H, B, [timeout(2)]),
    string_length(A, L1),
    string_length(B, L2).

test(bytes_must_be_bytes, [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
                            error(type_error(between(0, 255), 256), _) ]) :-
    link_send_bytes(H, [256]).

:- end_tests(link_pty).

stty_settings(Path, Words) :-
    process_create(path(stty), ['-F', Path, '-a'],
                   [stdout(pipe(Out)), process(P)]),
    read_string(Out, _, Text),
    close(Out),
    process_wait(P, _),
    split_string(Text, " ;\n", " ;\n", Words0),
    exclude(==(""), Words0, Words).

:- begin_tests(link_socat).

%   A pty pair made by socat, as a user may bridge two programs: both
%   ends are ordinary tty devices to link_open/3.
socat_pair(P, A, B) :-
    tmp_file(pty_a, A),
    tmp_file(pty_b, B),
    format(atom(EA), 'pty,raw,echo=0,link=~w', [A]),
    format(atom(EB), 'pty,raw,echo=0,link=~w', [B]),
    process_create(path(socat), [EA, EB],
                   [process(P), stderr(null)]),
    wait_exists(A, 50),
    wait_exists(B, 50).

wait_exists(F, N) :-
    (   access_file(F, exist)
    ->  true
    ;   N > 0
    ->  sleep(0.05),
        N1 is N - 1,
        wait_exists(F, N1)
    ;   throw(error(existence_error(file, F), _))
    ).

socat_stop(P) :-
    catch(process_kill(P), _, true),
    process_wait(P, _).

test(round_trip_through_a_socat_pty_pair,
     [ setup(socat_pair(P, A, B)), cleanup(socat_stop(P)),
       L == "MANIP" ]) :-
    atom_concat('pty:', A, SA),
    atom_concat('pty:', B, SB),
    link_open(SA, LA, []),
    link_open(SB, LB, []),
    link_send_line(LA, "MANIP"),
    call_cleanup(link_read_line(LB, L, [timeout(2)]),
                 ( link_close(LA), link_close(LB) )).

:- end_tests(link_socat).

:- begin_tests(link_errors).

test(malformed_spec, error(domain_error(link_spec, 'tcp:nohost'), _)) :-
    link_open('tcp:nohost', _, []).

test(relative_path_is_not_a_spec, error(domain_error(link_spec, ttyS0), _)) :-
    link_open(ttyS0, _, []).

test(missing_device, error(existence_error(serial_device, _), _)) :-
    link_open('/dev/tskmstr-no-such-tty', _, []).

% A failed system call is the native error form (c_ext/native_error.h):
% open(2) of a directory read-write gives EISDIR.
test(open_failure_is_native_error,
     [ error(tskmstr(native(serial4pl, open, "/tmp: Is a directory")), _) ]) :-
    link_open('/tmp', _, []).

test(unknown_baud, error(domain_error(baud_rate, 12345), _)) :-
    link_open('/dev/null', _, [baud(12345)]).

test(bad_parity, error(type_error(oneof([none, even, odd]), mark), _)) :-
    link_open('/dev/null', _, [parity(mark)]).

test(not_a_link, error(type_error(link, foo), _)) :-
    link_send_line(foo, "x").

test(spec_of_a_non_link, error(type_error(link, foo), _)) :-
    link_spec(foo, _).

test(unbound_link, error(instantiation_error, _)) :-
    link_read_line(_, _, []).

test(negative_timeout, [ setup(pty_pair(M, H)), cleanup(close_pair(M, H)),
                         error(domain_error(nonneg_seconds, -1), _) ]) :-
    link_read_line(H, _, [timeout(-1)]).

:- end_tests(link_errors).

%   The text an error prints (as the REPL shows it).
error_text_(Formal, Text) :-
    '$messages':translate_message(error(Formal, _), Lines, []),
    with_output_to(string(Text),
                   print_message_lines(current_output, '', Lines)).

%   Each error of the links and the simulator prints as words naming
%   what went wrong, not as SWI-Prolog's "Unknown error term".
link_error_(link_timeout('pty:/dev/pts/9', "MA"), "\"MA\"").
link_error_(link_closed('tcp:cell:2000'), "tcp:cell:2000").
link_error_(robot_error(joint_limit(2)), "joint 2").
link_error_(robot_error(gripper_limit), "gripper").
link_error_(robot_error(unknown_command), "refused").
link_error_(robot_error(bad_arguments), "refused").
link_error_(robot_link_down('pty:/dev/pts/9'), "pty:/dev/pts/9").
link_error_(robot_no_reply('pty:/dev/pts/9'), "MANIP").
link_error_(robot_out_of_step(open(10), state([1, 2, 3, 4, 5, 6], 7)),
            "open(10)").
link_error_(vision_error("Error camera 3"), "Error camera 3").
link_error_(vision_link_down('pty:/dev/pts/8'), "pty:/dev/pts/8").
link_error_(vision_no_reply('pty:/dev/pts/8'), "pty:/dev/pts/8").
link_error_(vision_garbled('pty:/dev/pts/8', "#?"), "#?").
link_error_(sim_failed(no_pty), "no_pty").
link_error_(native(serial4pl, open, "/tmp: Is a directory"),
            "open failed: /tmp: Is a directory").

:- begin_tests(link_messages).

test(every_error_prints_as_words, Bad == []) :-
    findall(F-Text,
            ( link_error_(F, Name),
              error_text_(tskmstr(F), Text),
              (   sub_string(Text, _, _, _, "Unknown")
              ;   \+ sub_string(Text, _, _, _, Name)
              ) ),
            Bad).

:- end_tests(link_messages).

:- begin_tests(link_tcp).

%   A one-shot echo-upper server on a free loopback port.
tcp_server(Port, Thread) :-
    tcp_socket(S),
    tcp_setopt(S, reuseaddr),
    tcp_bind(S, localhost:Port),
    tcp_listen(S, 1),
    thread_create(serve_once(S), Thread, []).

serve_once(S) :-
    tcp_accept(S, C, _),
    tcp_open_socket(C, Pair),
    stream_pair(Pair, In, Out),
    read_line_to_string(In, L),
    string_upper(L, U),
    format(Out, "~w\r\n", [U]),
    flush_output(Out),
    close(Pair),
    tcp_close_socket(S).

test(round_trip_over_tcp, [ setup(tcp_server(Port, T)),
                            cleanup(thread_join(T, _)),
                            L == "MANIP" ]) :-
    format(atom(Spec), 'tcp:localhost:~w', [Port]),
    link_open(Spec, H, []),
    link_send_line(H, "manip"),
    link_read_line(H, L, [timeout(2)]),
    link_read_line_closed(H),
    link_close(H).

link_read_line_closed(H) :-
    catch(( link_read_line(H, _, [timeout(2)]), fail ),
          error(tskmstr(link_closed(_)), _),
          true).

:- end_tests(link_tcp).

/*  One line-based link over a serial device, a pseudo-terminal or TCP.

    Both the robot controller (Excalibur, RS-232, thesis 4.1, 5.7) and the
    vision station (thesis 4.2.2) speak ASCII lines over a 9600 baud serial
    line.  A link hides which transport carries the lines:

        '/dev/ttyS0', '/dev/ttyUSB0'   a real serial device, set raw
                                       (9600 8N1 by default) by the
                                       foreign helper c_ext/serial4pl.c
        'pty:/dev/pts/3'               the slave of a pseudo-terminal
                                       (the simulated cell, socat)
        'tcp:Host:Port'                a TCP stream, e.g. ser2net serving
                                       a serial port

    and, for the side that serves a pty (the simulator, the station),
    link_create_pty/3.

    Every read has an overall deadline (a per-byte timeout would never
    trip on a dribbling peer), keeps a partial line across a timeout so
    no byte is lost, strips and reports noise bytes, and turns a peer
    that went away into one error term.  See doc/protocols.md.
*/
:- module(link,
          [ link_open/3,              % +Spec, -Link, +Options
            link_create_pty/3,        % -Link, -SlavePath, +Options
            link_from_streams/5,      % +Spec, +In, +Out, -Link, +Options
            link_send_line/2,         % +Link, +Text
            link_send_bytes/2,        % +Link, +Codes
            link_read_line/3,         % +Link, -Line, +Options
            link_receive/3,           % +Link, +Timeout, -Got
            link_drain/3,             % +Link, -Lines, +Options
            link_flush_input/1,       % +Link
            link_spec/2,              % +Link, -Spec
            link_close/1              % +Link
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(socket)).
:- use_module('../paths').
:- use_module('../native').

:- use_foreign_library(tskmstr_foreign(serial4pl)).

/** <module> Line-based links: serial device, pty, TCP

A link is the term

    link(Spec, In, Out, Pending, Close, Transcript)

where Spec is what was opened, In and Out are octet streams, Pending is
a mutable buf(Codes) holding bytes received but not yet returned as a
line (a partial line survives a timeout this way), Close says what else
to release (none, or pty_slave(Fd)), and Transcript is none or a stream
that gets every line sent (`> Line`) and received (`< Line`).  Treat it
as opaque.

Every link_open/3, link_create_pty/3 and link_from_streams/5 takes the
option transcript(+Stream).

Lines on the wire end in CR LF; a reader accepts LF alone and ignores
every CR.  4096 bytes without a LF are returned as a line, so a flood
cannot grow the pending buffer without end.  Bytes other than printable
ASCII, TAB, CR and LF are noise: they are removed from the line and
returned through noise(-Codes).

Errors (all error(Formal, Context)):

  - tskmstr(link_timeout(Spec, Partial)): no complete line before the
    deadline; Partial (a string) is what has arrived of the line so far.
    It stays pending: the next read continues it.
  - tskmstr(link_closed(Spec)): the peer went away (end of file or an
    I/O error on a pty whose other side closed).
  - io_error(write, Spec): a write to a peer that went away.
  - existence_error(serial_device, Path), domain_error(link_spec, Spec).
  - tskmstr(native(serial4pl, Call, Detail)): a system call of the
    foreign helper failed (Call is open, tcsetattr, fcntl, openpty, dup or
    close; Detail says on what and why).  See doc/interfaces.md.
*/

:- multifile prolog:error_message//1.

%!  link_open(+Spec, -Link, +Options) is det.
%
%   Open a link.  Spec is an atom or string: `tcp:Host:Port`,
%   `pty:Path`, or a device path.  Options:
%
%     - baud(+Integer): line speed, default 9600 (tty and pty only)
%     - data_bits(+Integer): 5..8, default 8
%     - parity(+Parity): none (default), even or odd
%     - stop_bits(+Integer): 1 (default) or 2
%
%   Bytes the device held from before the open are discarded.
%
%   @error domain_error(link_spec, Spec) for a malformed Spec
%   @error existence_error(serial_device, Path) when there is no device
%   @error tskmstr(native(serial4pl, Call, Detail)) when open(2) or
%          tcsetattr(3) fails otherwise
%   @error socket_error(...) when a TCP connect fails
link_open(Spec0, Link, Options) :-
    must_be(list, Options),
    spec_atom_(Spec0, Spec),
    spec_transport_(Spec, Transport),
    transport_open_(Transport, Spec, Options, In, Out, Close),
    transcript_option_(Options, Transcript),
    Link = link(Spec, In, Out, buf([]), Close, Transcript).

transcript_option_(Options, Transcript) :-
    (   option(transcript(Transcript), Options)
    ->  must_be(stream, Transcript)
    ;   Transcript = none
    ).

spec_atom_(Spec0, Spec) :-
    (   string(Spec0)
    ->  atom_string(Spec, Spec0)
    ;   must_be(atom, Spec0),
        Spec = Spec0
    ).

spec_transport_(Spec, Transport) :-
    (   atom_concat('tcp:', Rest, Spec)
    ->  (   split_host_port_(Rest, Host, Port)
        ->  Transport = tcp(Host, Port)
        ;   domain_error(link_spec, Spec)
        )
    ;   atom_concat('pty:', Path, Spec)
    ->  (   Path \== ''
        ->  Transport = tty(Path)
        ;   domain_error(link_spec, Spec)
        )
    ;   sub_atom(Spec, 0, 1, _, '/')
    ->  Transport = tty(Spec)
    ;   domain_error(link_spec, Spec)
    ).

split_host_port_(Rest, Host, Port) :-
    sub_atom(Rest, B, 1, A, ':'),
    \+ ( sub_atom(Rest, B1, 1, _, ':'), B1 > B ),
    B > 0, A > 0,
    sub_atom(Rest, 0, B, _, Host),
    sub_atom(Rest, _, A, 0, PortA),
    atom_number(PortA, Port),
    integer(Port),
    between(1, 65535, Port).

transport_open_(tty(Path), _Spec, Options, In, Out, none) :-
    line_options_(Options, Baud, Bits, Parity, Stop),
    serial_open_(Path, Baud, Bits, Parity, Stop, In, Out).
transport_open_(tcp(Host, Port), _Spec, _Options, In, Out, none) :-
    tcp_connect(Host:Port, Pair, []),
    stream_pair(Pair, In, Out),
    set_stream(In, encoding(octet)),
    set_stream(Out, encoding(octet)),
    set_stream(In, type(binary)),
    set_stream(Out, type(binary)).

line_options_(Options, Baud, Bits, Parity, Stop) :-
    option(baud(Baud), Options, 9600),
    option(data_bits(Bits), Options, 8),
    option(parity(Parity), Options, none),
    option(stop_bits(Stop), Options, 1),
    must_be(positive_integer, Baud),
    must_be(between(5, 8), Bits),
    must_be(oneof([none, even, odd]), Parity),
    must_be(between(1, 2), Stop).

%!  link_create_pty(-Link, -SlavePath, +Options) is det.
%
%   Create a pseudo-terminal and return a link on its master side; a
%   peer opens SlavePath (e.g. with link_open('pty:'+SlavePath, ...)).
%   The slave is set raw and held open by this link, so peers may come
%   and go; link_close/1 releases it.  Options: baud(+Integer).
%   @error domain_error(baud_rate, B)
%   @error tskmstr(native(serial4pl, openpty, Detail)) when no pty is free
link_create_pty(Link, SlavePath, Options) :-
    must_be(list, Options),
    option(baud(Baud), Options, 9600),
    must_be(positive_integer, Baud),
    pty_open_(Baud, In, Out, SlavePath, SlaveFd),
    atom_concat('pty-master:', SlavePath, Spec),
    transcript_option_(Options, Transcript),
    Link = link(Spec, In, Out, buf([]), pty_slave(SlaveFd), Transcript).

%!  link_from_streams(+Spec, +In, +Out, -Link, +Options) is det.
%
%   A link over streams opened elsewhere, e.g. a connection accepted by
%   a TCP server (tcp_accept/3, tcp_open_socket/2).  They are set to
%   octet encoding; link_close/1 closes them.  Spec (an atom) names the
%   link in errors.
%   @error type_error(atom, Spec), type_error(stream, S)
link_from_streams(Spec, In, Out, Link, Options) :-
    must_be(atom, Spec),
    must_be(stream, In),
    must_be(stream, Out),
    must_be(list, Options),
    set_stream(In, encoding(octet)),
    set_stream(Out, encoding(octet)),
    transcript_option_(Options, Transcript),
    Link = link(Spec, In, Out, buf([]), none, Transcript).

%!  link_spec(+Link, -Spec) is det.
%
%   The Spec the link was opened with (an atom).
%   @error type_error(link, L) if Link is not a link
link_spec(Link, Spec) :-
    must_be_link_(Link),
    Link = link(Spec, _, _, _, _, _).

%!  link_send_line(+Link, +Text) is det.
%
%   Send Text (atom, string or code list) followed by CR LF, and flush.
%
%   @error io_error(write, Spec) when the peer has gone away
link_send_line(Link, Text) :-
    must_be_link_(Link),
    must_be(text, Text),
    Link = link(Spec, _, Out, _, _, Transcript),
    text_to_string(Text, Line),
    transcript_(Transcript, '>', Line),
    catch(( format(Out, "~s\r\n", [Line]),
            flush_output(Out)
          ),
          error(io_error(write, _), _),
          throw(error(io_error(write, Spec), context(link_send_line/2, _)))).

%!  link_send_bytes(+Link, +Codes) is det.
%
%   Send Codes (a list of bytes, 0..255) as they are, no CR LF: for a
%   simulator that injects noise or half a line, and for tests.
%
%   @error io_error(write, Spec) when the peer has gone away
link_send_bytes(Link, Codes) :-
    must_be_link_(Link),
    must_be(list(between(0, 255)), Codes),
    Link = link(Spec, _, Out, _, _, _),
    catch(( format(Out, "~s", [Codes]),
            flush_output(Out)
          ),
          error(io_error(write, _), _),
          throw(error(io_error(write, Spec), context(link_send_bytes/2, _)))).

transcript_(none, _, _) :-
    !.
transcript_(Stream, Dir, Text) :-
    format(Stream, "~w ~w~n", [Dir, Text]).

%!  link_read_line(+Link, -Line, +Options) is det.
%
%   Line is the next complete line (a string, without CR/LF, without
%   noise).  Options:
%
%     - timeout(+Seconds): overall deadline for the whole line
%       (default 5); `infinite` waits for ever
%     - noise(-Codes): the noise bytes removed from this line
%
%   @error tskmstr(link_timeout(Spec, Partial)) on the deadline
%   @error tskmstr(link_closed(Spec)) when the peer went away
link_read_line(Link, Line, Options) :-
    must_be(list, Options),
    option(timeout(Timeout), Options, 5),
    link_receive(Link, Timeout, Got),
    (   Got = line(Line, Noise)
    ->  option(noise(Noise), Options, _)
    ;   Link = link(Spec, _, _, _, _, _),
        (   Got = timeout(Partial)
        ->  throw(error(tskmstr(link_timeout(Spec, Partial)),
                        context(link_read_line/3, _)))
        ;   throw(error(tskmstr(link_closed(Spec)),
                        context(link_read_line/3, _)))
        )
    ).

%!  link_receive(+Link, +Timeout, -Got) is det.
%
%   As link_read_line/3, reporting instead of raising: Got is
%
%     - line(Line, Noise): a complete line, and the noise bytes removed
%       from it ([] for a clean line)
%     - timeout(Partial): no complete line within Timeout seconds (or
%       `infinite`); Partial stays pending for the next read
%     - closed: the peer went away
%   @error type_error(link, L) if Link is not a link
%   @error domain_error(nonneg_seconds, Timeout)
link_receive(Link, Timeout, Got) :-
    must_be_link_(Link),
    deadline_(Timeout, Deadline),
    read_line_until_(Link, Deadline, Got0),
    (   Got0 = raw(Raw)
    ->  raw_line_clean_(Raw, Clean, Noise),
        string_codes(Line, Clean),
        Link = link(_, _, _, _, _, Transcript),
        transcript_(Transcript, '<', Line),
        Got = line(Line, Noise)
    ;   Got = Got0
    ).

deadline_(infinite, infinite) :-
    !.
deadline_(Timeout, Deadline) :-
    must_be_seconds_(Timeout),
    get_time(Now),
    Deadline is Now + Timeout.

%   read_line_until_(+Link, +Deadline, -Got)
%   Got is raw(Codes) for a line (without its LF), timeout(Partial) or
%   closed.
read_line_until_(Link, Deadline, Got) :-
    Link = link(_, _, _, Buf, _, _),
    arg(1, Buf, Pending),
    max_line_(Max),
    (   append(Line0, [0'\n|Rest0], Pending)
    ->  (   length(Line0, Len),
            Len > Max
        ->  cut_line_(Max, Pending, Line, Rest)
        ;   Line = Line0,
            Rest = Rest0
        ),
        nb_setarg(1, Buf, Rest),
        Got = raw(Line)
    ;   length(Pending, Len),
        Len >= Max
    ->  cut_line_(Max, Pending, Line, Rest),
        nb_setarg(1, Buf, Rest),
        Got = raw(Line)
    ;   remaining_(Deadline, Remaining),
        (   Remaining \== infinite,
            Remaining =< 0
        ->  partial_string_(Pending, Partial),
            Got = timeout(Partial)
        ;   receive_(Link, Remaining, Codes),
            (   Codes == end_of_file
            ->  Got = closed
            ;   append(Pending, Codes, Pending1),
                nb_setarg(1, Buf, Pending1),
                read_line_until_(Link, Deadline, Got)
            )
        )
    ).

cut_line_(Max, Pending, Line, Rest) :-
    length(Line, Max),
    append(Line, Rest, Pending).

%   No protocol line is longer; a peer that sends more without a LF is
%   broken or noise, and its bytes come back as lines of this length.
max_line_(4096).

remaining_(infinite, infinite) :-
    !.
remaining_(Deadline, Remaining) :-
    get_time(Now),
    Remaining is Deadline - Now.

partial_string_(Codes, String) :-
    raw_line_clean_(Codes, Clean, _),
    string_codes(String, Clean).

%   receive_(+Link, +Timeout, -Codes)
%   Codes is what arrived within Timeout ([] if nothing), or
%   end_of_file when the peer is gone.  read_pending_codes/3 is only
%   called on a non-empty buffer: on an empty one it returns nothing on
%   a tty and may leave the stream locked.
receive_(link(_, In, _, _, _, _), Timeout, Codes) :-
    catch(receive_stream_(In, Timeout, Codes),
          error(io_error(read, _), _),
          Codes = end_of_file).

receive_stream_(In, Timeout, Codes) :-
    wait_for_input([In], Ready, Timeout),
    (   Ready == []
    ->  Codes = []
    ;   get_code(In, C),
        (   C == -1
        ->  Codes = end_of_file
        ;   read_pending_codes(In, More, []),
            Codes = [C|More]
        )
    ).

raw_line_clean_([], [], []).
raw_line_clean_([C|Cs], Clean, Noise) :-
    (   C == 0'\r
    ->  raw_line_clean_(Cs, Clean, Noise)
    ;   line_code_(C)
    ->  Clean = [C|Clean1],
        raw_line_clean_(Cs, Clean1, Noise)
    ;   Noise = [C|Noise1],
        raw_line_clean_(Cs, Clean, Noise1)
    ).

line_code_(0'\t).
line_code_(C) :-
    between(32, 126, C).

%!  link_drain(+Link, -Lines, +Options) is det.
%
%   Read until the line has been quiet for quiet(Seconds) (default
%   0.2), at most max_time(Seconds) (default 5) in all; Lines are the
%   complete lines received (strings, cleaned as by link_read_line/3).
%   A partial line at the end is discarded, and so is anything pending
%   before the call that was not a complete line.  A peer that went
%   away ends the drain (the next read reports it).  Used to
%   resynchronise after a timeout or a garbled reply.
%   @error type_error(link, L) if Link is not a link
link_drain(Link, Lines, Options) :-
    must_be_link_(Link),
    must_be(list, Options),
    option(quiet(Quiet), Options, 0.2),
    option(max_time(Max), Options, 5),
    must_be_seconds_(Quiet),
    must_be_seconds_(Max),
    get_time(Now),
    Deadline is Now + Max,
    drain_(Link, Quiet, Deadline),
    Link = link(_, _, _, Buf, _, Transcript),
    arg(1, Buf, Pending),
    pending_lines_(Pending, Lines),
    nb_setarg(1, Buf, []),
    forall(member(L, Lines), transcript_(Transcript, '<', L)).

drain_(Link, Quiet, Deadline) :-
    remaining_(Deadline, Remaining),
    Wait is min(Quiet, max(0, Remaining)),
    receive_(Link, Wait, Codes),
    (   Codes == end_of_file
    ->  true
    ;   Codes == []
    ->  true
    ;   Link = link(_, _, _, Buf, _, _),
        arg(1, Buf, Pending),
        append(Pending, Codes, Pending1),
        nb_setarg(1, Buf, Pending1),
        (   Remaining > 0
        ->  drain_(Link, Quiet, Deadline)
        ;   true
        )
    ).

pending_lines_(Pending, Lines) :-
    (   append(Raw, [0'\n|Rest], Pending)
    ->  raw_line_clean_(Raw, Clean, _),
        string_codes(Line, Clean),
        Lines = [Line|Lines1],
        pending_lines_(Rest, Lines1)
    ;   Lines = []
    ).

%!  link_flush_input(+Link) is det.
%
%   Discard every byte received and not yet read, including what the
%   kernel holds for a tty.
%   @error type_error(link, L) if Link is not a link
link_flush_input(Link) :-
    must_be_link_(Link),
    Link = link(_, In, _, Buf, _, _),
    nb_setarg(1, Buf, []),
    (   catch(serial_flush_input_(In), _, true)
    ->  true
    ;   true
    ),
    drain_(Link, 0, 0),
    nb_setarg(1, Buf, []).

%!  link_close(+Link) is det.
%
%   Close both streams (forcing the close when the peer has gone, so
%   buffered output to a dead peer cannot raise) and release the pty
%   slave of a link_create_pty/3 link.
%   @error type_error(link, L) if Link is not a link
link_close(Link) :-
    must_be_link_(Link),
    Link = link(_, In, Out, _, Close, _),
    close_quietly_(Out),
    close_quietly_(In),
    (   Close = pty_slave(Fd)
    ->  catch(fd_close_(Fd), _, true)
    ;   true
    ).

close_quietly_(S) :-
    catch(close(S), _, close(S, [force(true)])).

must_be_seconds_(T) :-
    must_be(number, T),
    (   T >= 0
    ->  true
    ;   domain_error(nonneg_seconds, T)
    ).

must_be_link_(Link) :-
    (   var(Link)
    ->  instantiation_error(Link)
    ;   Link = link(_, _, _, buf(_), _, _)
    ->  true
    ;   type_error(link, Link)
    ).

prolog:error_message(tskmstr(link_timeout(Spec, Partial))) -->
    (   { Partial == "" }
    ->  [ 'Link ~w: no reply before the deadline'-[Spec] ]
    ;   [ 'Link ~w: no complete line before the deadline (got "~s")'-
          [Spec, Partial] ]
    ).
prolog:error_message(tskmstr(link_closed(Spec))) -->
    [ 'Link ~w: the other side has gone away'-[Spec] ].

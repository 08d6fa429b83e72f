/*  The lines of the Excalibur controller protocol, both directions.

    One home for the bytes of doc/protocols.md: the host side
    (robot_link.pl) and the simulated controller (prolog/sim/) both
    format and parse through these DCGs, so they cannot drift apart.
*/
:- module(excalibur_protocol,
          [ request_line/2,           % ?Request, ?Line
            request_lines/2,          % +Request, -Lines
            waypoint_line/2,          % ?Waypoint, ?Line
            reply_line/2,             % ?Reply, ?Line
            controller_error/3        % ?Error, ?Code, ?Text
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(dcg/basics)).

/** <module> Excalibur controller protocol lines

Requests (host to controller):

    moveto(Units, G)      MOVETO j1 .. j6 g      (MOVEFO parses too)
    manip                 MANIP
    open(N)               OPEN n
    close(N)              CLOSE n
    stop                  STOP                   (HALT parses too)
    status(Ms)            STATUS ms
    speed(Percent)        SPEED p
    movel(Waypoints)      MOVEL n, then n lines j1 .. j6 g
                          (request_lines/2; parsed line by line:
                          movel_header(N), then waypoint_line/2)

Replies (controller to host):

    ok                    OK
    state(Units, G)       j1 .. j6 g             (the MANIP reply)
    stopped(Units, G)     STOPPED j1 .. j6 g     (a motion cut short)
    at(Units, G)          AT j1 .. j6 g          (the status stream)
    error(Code, Text)     ERROR code text
    alarm(Code, Text)     ALARM code text        (unsolicited)

A waypoint is point(Units, G).

Units is a list of six integers (hundredths of a degree), G and N
integers (gripper units), Text a string of upper-case words.
*/

%!  request_line(+Request, -Line) is det.
%!  request_line(-Request, +Line) is semidet.
%
%   Line (a string, no CR LF) is the wire form of Request.  Parsing
%   accepts lower case and runs of spaces, and fails on anything that is
%   not a well-formed request.
%
%   movel(Waypoints) takes more than one line: request_line/2 formats
%   them as one text, the lines separated by CR LF (request_lines/2
%   gives them as a list); parsing takes one line, the first parses as
%   movel_header(N) and the waypoint lines with waypoint_line/2.
%
%   @error type_error(excalibur_request, Request) when formatting a term
%   that is not a request
request_line(Request, Line) :-
    (   nonvar(Request)
    ->  (   valid_request_(Request)
        ->  request_text_(Request, Line)
        ;   type_error(excalibur_request, Request)
        )
    ;   must_be(text, Line),
        string_upper(Line, Upper),
        string_codes(Upper, Codes),
        once(phrase(request_in_(Request), Codes))
    ).

valid_request_(moveto(Units, G)) :-
    is_list(Units),
    length(Units, 6),
    maplist(integer, Units),
    integer(G).
valid_request_(manip).
valid_request_(open(N)) :-
    integer(N).
valid_request_(close(N)) :-
    integer(N).
valid_request_(stop).
valid_request_(status(Ms)) :-
    integer(Ms).
valid_request_(speed(P)) :-
    integer(P).
valid_request_(movel(Points)) :-
    is_list(Points),
    Points \== [],
    maplist(valid_waypoint_, Points).

valid_waypoint_(point(Units, G)) :-
    valid_request_(moveto(Units, G)).

% request_text_(+Request, -Line): the text of request_out_//1; the
% requests of every motion (MOVETO, OPEN, CLOSE) joined by one
% atomics_to_string/2, the integers in decimal as integer//1 writes them
% (~d), on the way to the first byte of a command (doc/repl.md,
% "Speed").
request_text_(moveto([A, B, C, D, E, F], G), Line) :-
    !,
    atomics_to_string(["MOVETO ", A, " ", B, " ", C, " ", D, " ", E, " ",
                       F, " ", G], Line).
request_text_(open(N), Line) :-
    !,
    atomics_to_string(["OPEN ", N], Line).
request_text_(close(N), Line) :-
    !,
    atomics_to_string(["CLOSE ", N], Line).
request_text_(Request, Line) :-
    phrase(request_out_(Request), Codes),
    string_codes(Line, Codes).

request_out_(moveto(Units, G)) -->
    "MOVETO", ints_out_(Units), " ", integer(G).
request_out_(manip) -->
    "MANIP".
request_out_(open(N)) -->
    "OPEN ", integer(N).
request_out_(close(N)) -->
    "CLOSE ", integer(N).
request_out_(stop) -->
    "STOP".
request_out_(status(Ms)) -->
    "STATUS ", integer(Ms).
request_out_(speed(P)) -->
    "SPEED ", integer(P).
request_out_(movel(Points)) -->
    { length(Points, N) },
    "MOVEL ", integer(N),
    waypoints_out_(Points).

%   The waypoint lines follow the MOVEL line, each after a CR LF, so the
%   whole command is one text to send (the last CR LF is the sender's).
waypoints_out_([]) -->
    [].
waypoints_out_([point([J|Js], G)|Ps]) -->
    "\r\n", integer(J), ints_out_(Js), " ", integer(G),
    waypoints_out_(Ps).

request_in_(Request) -->
    blanks,
    request_body_(Request),
    blanks,
    eos.

request_body_(moveto(Units, G)) -->
    move_word_,
    ints_in_(6, Units),
    spaces_,
    integer(G).
request_body_(manip) -->
    "MANIP".
request_body_(open(N)) -->
    "OPEN", spaces_, integer(N).
request_body_(close(N)) -->
    "CLOSE", spaces_, integer(N).
request_body_(stop) -->
    "STOP".
request_body_(stop) -->
    "HALT".
request_body_(status(Ms)) -->
    "STATUS", spaces_, integer(Ms).
request_body_(speed(P)) -->
    "SPEED", spaces_, integer(P).
request_body_(movel_header(N)) -->
    "MOVEL", spaces_, integer(N).

move_word_ --> "MOVETO".
move_word_ --> "MOVEFO".

%!  request_lines(+Request, -Lines) is det.
%
%   Lines (strings, no CR LF) are the wire form of Request: one line,
%   or for movel(Waypoints) the `MOVEL n` line and one waypoint line
%   each.
%
%   @error type_error(excalibur_request, Request)
request_lines(Request, Lines) :-
    request_line(Request, Text),
    split_string(Text, "\n", "\r", Lines).

%!  waypoint_line(+Waypoint, -Line) is det.
%!  waypoint_line(-Waypoint, +Line) is semidet.
%
%   Line is a waypoint line of MOVEL: point(Units, G) as `j1 .. j6 g`,
%   the form of the MANIP reply.
%
%   @error type_error(excalibur_waypoint, W) when formatting a term
%   that is not a waypoint
waypoint_line(point(Units, G), Line) :-
    (   nonvar(Units)
    ->  (   valid_waypoint_(point(Units, G))
        ->  reply_line(state(Units, G), Line)
        ;   type_error(excalibur_waypoint, point(Units, G))
        )
    ;   reply_line(Reply, Line),
        Reply = state(Units, G)
    ).

%!  reply_line(+Reply, -Line) is det.
%!  reply_line(-Reply, +Line) is semidet.
%
%   Line is the wire form of Reply.  Parsing fails on a garbled line.
%
%   @error type_error(excalibur_reply, Reply) when formatting a term
%   that is not a reply
reply_line(Reply, Line) :-
    (   nonvar(Reply)
    ->  (   valid_reply_(Reply)
        ->  phrase(reply_out_(Reply), Codes),
            string_codes(Line, Codes)
        ;   type_error(excalibur_reply, Reply)
        )
    ;   must_be(text, Line),
        string_codes(Line, Codes),
        once(phrase(reply_in_(Reply), Codes))
    ).

valid_reply_(ok).
valid_reply_(state(Units, G)) :-
    valid_request_(moveto(Units, G)).
valid_reply_(stopped(Units, G)) :-
    valid_request_(moveto(Units, G)).
valid_reply_(at(Units, G)) :-
    valid_request_(moveto(Units, G)).
valid_reply_(error(Code, Text)) :-
    integer(Code),
    string(Text).
valid_reply_(alarm(Code, Text)) :-
    integer(Code),
    string(Text).

reply_out_(ok) -->
    "OK".
reply_out_(state([J|Js], G)) -->
    integer(J), ints_out_(Js), " ", integer(G).
reply_out_(stopped(Units, G)) -->
    "STOPPED ", reply_out_(state(Units, G)).
reply_out_(at(Units, G)) -->
    "AT ", reply_out_(state(Units, G)).
reply_out_(error(Code, Text)) -->
    "ERROR ", integer(Code), " ", string_out_(Text).
reply_out_(alarm(Code, Text)) -->
    "ALARM ", integer(Code), " ", string_out_(Text).

reply_in_(Reply) -->
    blanks,
    reply_body_(Reply),
    blanks,
    eos.

reply_body_(ok) -->
    "OK".
reply_body_(state([J|Js], G)) -->
    integer(J),
    ints_in_(5, Js),
    spaces_,
    integer(G).
reply_body_(stopped(Units, G)) -->
    "STOPPED", spaces_, reply_body_(state(Units, G)).
reply_body_(at(Units, G)) -->
    "AT", spaces_, reply_body_(state(Units, G)).
reply_body_(error(Code, Text)) -->
    "ERROR", spaces_, integer(Code), spaces_, words_(Text).
reply_body_(alarm(Code, Text)) -->
    "ALARM", spaces_, integer(Code), spaces_, words_(Text).

words_(Text) -->
    string_without(``, Codes),
    { Codes = [C|_],
      C > 0'\s,
      string_codes(Text0, Codes),
      normalize_space(string(Text), Text0)
    }.

ints_out_([]) -->
    [].
ints_out_([I|Is]) -->
    " ", integer(I), ints_out_(Is).

ints_in_(0, []) -->
    !.
ints_in_(N, [I|Is]) -->
    spaces_,
    integer(I),
    { N1 is N - 1 },
    ints_in_(N1, Is).

spaces_ -->
    " ",
    blanks.

string_out_(Text) -->
    { string_codes(Text, Codes) },
    Codes.

%!  controller_error(?Error, ?Code, ?Text) is nondet.
%
%   The controller's error replies: Error is the term the host raises
%   (inside tskmstr(robot_error(Error))), Code and Text what the line
%   carries.  JointNo is 1..6.
controller_error(unknown_command, 1, "UNKNOWN COMMAND").
controller_error(bad_arguments, 2, "BAD ARGUMENTS").
controller_error(joint_limit(J), 3, Text) :-
    (   integer(J)
    ->  format(string(Text), "JOINT ~d LIMIT", [J])
    ;   string(Text)
    ->  split_string(Text, " ", "", ["JOINT", JS, "LIMIT"]),
        number_string(J, JS),
        integer(J)
    ;   between(1, 6, J),
        format(string(Text), "JOINT ~d LIMIT", [J])
    ).
controller_error(gripper_limit, 4, "GRIPPER LIMIT").

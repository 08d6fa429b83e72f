/*  The lines of the Excalibur controller protocol, both directions.

    One home for the bytes of doc/protocols.md: the host side
    (robot_link.pl) and the simulated controller (prolog/sim/) both
    format and parse through these DCGs, so they cannot drift apart.
*/
:- module(excalibur_protocol,
          [ request_line/2,           % ?Request, ?Line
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

Replies (controller to host):

    ok                    OK
    state(Units, G)       j1 .. j6 g             (the MANIP reply)
    error(Code, Text)     ERROR code text
    alarm(Code, Text)     ALARM code text        (unsolicited)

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
%   @error type_error(excalibur_request, Request) when formatting a term
%   that is not a request
request_line(Request, Line) :-
    (   nonvar(Request)
    ->  (   valid_request_(Request)
        ->  phrase(request_out_(Request), Codes),
            string_codes(Line, Codes)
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

request_out_(moveto(Units, G)) -->
    "MOVETO", ints_out_(Units), " ", integer(G).
request_out_(manip) -->
    "MANIP".
request_out_(open(N)) -->
    "OPEN ", integer(N).
request_out_(close(N)) -->
    "CLOSE ", integer(N).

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

move_word_ --> "MOVETO".
move_word_ --> "MOVEFO".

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

/*  The dialogue interface of a TSKMSTR session (thesis 5.1).

    Everything the system says and every question it asks goes through a
    dialogue value, which owns the session's input and output.  Stages
    below the REPL never read the terminal: they are handed the dialogue
    and ask through it, so a --batch script or a test drives every path.

    Two channels, as the thesis's two windows, interleaved on one output
    stream in the order they happen:

        > move the disk up 10 inches.          the command channel: the
        T6 = up.T6old.(disk.G)^                user's line, reports, Ok
        Ok
            * Syntax : ok                      the system-messages
            * tool affixed                     channel: marked and
              - <move command> MOVE 1 2 3 ...  indented; device I/O one
                                               level deeper
*/
:- module(dialogue,
          [ dialogue_open/2,           % +Options, -Dialogue
            dialogue_read_command/3,   % +Dialogue, +Prompt, -Line
            dialogue_ask_yn/3,         % +Dialogue, +Question, -Answer
            dialogue_ask_line/3,       % +Dialogue, +Question, -Line
            dialogue_say/3,            % +Dialogue, +Format, +Args
            dialogue_say_text/2,       % +Dialogue, +Text
            dialogue_note/3,           % +Dialogue, +Format, +Args
            dialogue_io/3,             % +Dialogue, +Label, +Text
            dialogue_message/3,        % +Dialogue, +Kind, +Term
            dialogue_port/2,           % +Dialogue, -Port
            dialogue_event/2,          % +Dialogue, +Event
            yes_no_answer/2            % +Text, -Answer
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module('../language/wording', [find_report/3]).
:- use_module('../language/input_guard').
:- use_module(terminal_input).
:- use_module(lifetime, [lifetime_count_error/0]).

/** <module> The one dialogue interface of a session

A dialogue is the term `dialogue(In, Out, Mode, Pending)`:

  - `In`: the stream the session reads (user_input, a --batch file, a
    string stream in tests);
  - `Out`: the stream both channels are written to;
  - `Mode`: `terminal` (the user types; prompts are shown, lines are not
    echoed) or `batch` (lines come from a script: each line read is
    echoed after its prompt, so the output reads like a transcript;
    lines starting with `%` are comments and are skipped).
*/

%!  dialogue_open(+Options, -Dialogue) is det.
%
%   Options: in(Stream) (default user_input), out(Stream) (default
%   user_output), mode(terminal|batch) (default: batch unless In is a
%   tty).
%
%   @error type_error(stream, S) when a stream option is not a stream.

dialogue_open(Options, dialogue(In, Out, Mode, pending([]))) :-
    must_be(list, Options),
    option(in(In), Options, user_input),
    option(out(Out), Options, user_output),
    must_be(stream, In),
    must_be(stream, Out),
    (   option(mode(Mode), Options)
    ->  must_be(oneof([terminal, batch]), Mode)
    ;   stream_property(In, tty(true))
    ->  Mode = terminal
    ;   Mode = batch
    ).

%!  dialogue_port(+Dialogue, -Port) is det.
%
%   The event port (tasks/port.pl) that renders every event on this
%   dialogue and answers its questions from the dialogue's input.

dialogue_port(D, dialogue:dialogue_event(D)).

%!  dialogue_event(+Dialogue, +Event) is det.
%
%   Render one event of the port (tasks/port.pl) on the dialogue.

dialogue_event(D, note(Fmt, Args)) :-
    dialogue_note(D, Fmt, Args).
dialogue_event(D, say(Fmt, Args)) :-
    dialogue_say(D, Fmt, Args).
dialogue_event(D, equation(Eq)) :-
    dialogue_say(D, "~s", [Eq]).
dialogue_event(D, io(Label, Text)) :-
    dialogue_io(D, Label, Text).
dialogue_event(D, message(Kind, Term)) :-
    dialogue_message(D, Kind, Term).
dialogue_event(D, question(yn(Q), Answer)) :-
    dialogue_ask_yn(D, Q, Answer).
dialogue_event(_, outcome(_)).
dialogue_event(D, link_event(_, sent(Request, Line))) :-
    !,
    (   request_label_(Request, Label)
    ->  first_line_(Line, Line1),
        dialogue_io(D, Label, Line1)
    ;   true
    ).
dialogue_event(D, link_event(Spec, Event)) :-
    (   system_event_(Event)
    ->  Kind = informational
    ;   Kind = warning
    ),
    dialogue_message(D, Kind, tskmstr(robot_event(Spec, Event))).
dialogue_event(D, vision_event(Spec, Event)) :-
    dialogue_message(D, warning, tskmstr(vision_event(Spec, Event))).
dialogue_event(_, step(_, _)).
dialogue_event(D, poll(Answer)) :-
    (   typed_stop_(D)
    ->  Answer = stop
    ;   Answer = go
    ).

dialogue_event(D, found(Words, HT)) :-
    find_report(Words, HT, Lines),
    forall(member(L, Lines), dialogue_say(D, "~s", [L])).
dialogue_event(D, unverified(Words)) :-
    dialogue_note(D, "unverified: ~s (no such part in the cell; checked \c
                      against the object library only)", [Words]).

% Between the steps of a command: in batch mode, is the next line, if it
% is already there, `stop` (typed ahead)?  It is then read (and echoed);
% any other line waits, unread, for the prompt.
typed_stop_(dialogue(In, Out, batch, Pending)) :-
    arg(1, Pending, []),
    input_ready_(In),
    read_ahead_line_(In, Line),
    (   string(Line),
        split_string(Line, " ", " .!", Ws0),
        exclude(==(""), Ws0, Ws),
        maplist([W, A]>>(string_lower(W, L), atom_string(A, L)), Ws, As),
        memberchk(As, [[stop], [stop, the, robot], [stop, it]])
    ->  format(Out, "> ~s~n", [Line]),
        dialogue_note(dialogue(In, Out, batch, Pending),
                      "stop: the robot is stopped after this step", [])
    ;   Line \== end_of_file
    ->  nb_setarg(1, Pending, [Line]),
        fail
    ;   fail
    ).

input_ready_(In) :-
    catch(wait_for_input([In], Ready, 0), _, Ready = [In]),
    Ready \== [].

% What the controller reports about itself is news on the system
% channel, not a warning (issue 17 section 3): an ALARM line, and the
% notes of a controller without the motion commands of issue 18.
system_event_(alarm(_, _)).
system_event_(note(_)).

% The device I/O label of a controller line (thesis figure 5.2); MANIP
% is the link's own business and not shown.
request_label_(moveto(_, _), 'move command').
request_label_(movel(Points), Label) :-
    length(Points, N),
    format(atom(Label), "straight line, ~d waypoints", [N]).
request_label_(open(N), Label) :-
    format(atom(Label), "open gripper ~w", [N]).
request_label_(close(N), Label) :-
    format(atom(Label), "close gripper ~w", [N]).

% A MOVEL is shown by its first line (`MOVEL n`), the waypoints not.
first_line_(Line, Line1) :-
    (   sub_string(Line, B, _, _, "\n")
    ->  sub_string(Line, 0, B, _, Line1)
    ;   Line1 = Line
    ).

%!  dialogue_read_command(+Dialogue, +Prompt, -Line) is det.
%
%   Read the next input line on the command channel after showing
%   Prompt.  Line is a string without the newline, trimmed of
%   surrounding blanks, or `end_of_file`.  In batch mode the line is
%   echoed after the prompt and `%` comment lines are skipped.

dialogue_read_command(D, Prompt, Line) :-
    must_be(text, Prompt),
    read_input_line_(D, Prompt, command, Line).

%!  dialogue_ask_yn(+Dialogue, +Question, -Answer) is det.
%
%   Ask Question (text, on the system-messages channel) until the user
%   answers y, yes, n or no in any case; Answer is `yes` or `no`.  End
%   of input answers `no` (and says so): a script that ends cannot say
%   yes to anything.  `cancel` abandons the command: the ball
%   `cancelled` is thrown.  Any other answer: in a terminal the user is
%   told so and asked again; in batch mode the question is abandoned
%   (`cancelled`) with a message, and the line is read again as the
%   next command.

dialogue_ask_yn(D, Question, Answer) :-
    must_be(text, Question),
    format(string(Prompt), "    * ~w", [Question]),
    read_input_line_(D, Prompt, question, Line),
    (   Line == interrupted
    ->  throw(interrupted)
    ;   Line == end_of_file
    ->  dialogue_note(D, "end of input: taken as no", []),
        Answer = no
    ;   yes_no_answer(Line, Answer0)
    ->  Answer = Answer0
    ;   cancel_answer_(Line)
    ->  dialogue_note(D, "cancel: the question is abandoned", []),
        throw(cancelled)
    ;   D = dialogue(_, _, batch, Pending)
    ->  dialogue_note(D, "'~s' is not an answer (y/n): the question is \c
                         abandoned and the line is read as a command",
                      [Line]),
        arg(1, Pending, P0),
        nb_setarg(1, Pending, [Line|P0]),
        throw(cancelled)
    ;   dialogue_note(D, "Please answer y or n.", []),
        dialogue_ask_yn(D, Question, Answer)
    ).

cancel_answer_(Line) :-
    normalize_space(atom(A0), Line),
    downcase_atom(A0, A),
    memberchk(A, [cancel, 'cancel.', 'cancel that', 'cancel that.']).

%!  yes_no_answer(+Text, -Answer) is semidet.
%
%   Text is y, yes, n or no in any case, with blanks around it allowed.

yes_no_answer(Text, Answer) :-
    must_be(text, Text),
    normalize_space(atom(Word0), Text),
    downcase_atom(Word0, Word),
    yes_no_(Word, Answer).

yes_no_(y, yes).
yes_no_(yes, yes).
yes_no_(n, no).
yes_no_(no, no).

%!  dialogue_ask_line(+Dialogue, +Question, -Line) is det.
%
%   Ask Question on the system-messages channel and read one line of
%   answer (a string, trimmed) or `end_of_file`.

dialogue_ask_line(D, Question, Line) :-
    must_be(text, Question),
    format(string(Prompt), "    * ~w ", [Question]),
    read_input_line_(D, Prompt, question, Line),
    (   Line == interrupted
    ->  throw(interrupted)
    ;   true
    ).

%!  dialogue_say(+Dialogue, +Format, +Args) is det.
%
%   One line on the command channel (reports, task equations, Ok).

dialogue_say(dialogue(_, Out, _, _), Format, Args) :-
    format(Out, Format, Args),
    nl(Out),
    flush_output(Out).

%!  dialogue_say_text(+Dialogue, +Text) is det.
%
%   Text, line by line, on the command channel (a final newline adds no
%   empty line).

dialogue_say_text(D, Text) :-
    split_string(Text, "\n", "", Lines0),
    (   append(Lines, [""], Lines0)
    ->  true
    ;   Lines = Lines0
    ),
    forall(member(L, Lines), dialogue_say(D, "~s", [L])).

%!  dialogue_note(+Dialogue, +Format, +Args) is det.
%
%   One line on the system-messages channel, marked `*` and indented.

dialogue_note(dialogue(_, Out, _, _), Format, Args) :-
    format(string(Text), Format, Args),
    split_string(Text, "\n", "", Lines),
    forall(member(L, Lines), format(Out, "    * ~s~n", [L])),
    flush_output(Out).

%!  dialogue_io(+Dialogue, +Label, +Text) is det.
%
%   A line of device I/O on the system-messages channel, one level
%   deeper than a note, as `<Label> Text` (thesis figure 5.2:
%   `<move command> MOVE0 8552 ...`).

dialogue_io(dialogue(_, Out, _, _), Label, Text) :-
    format(Out, "      - <~w> ~w~n", [Label, Text]),
    flush_output(Out).

%!  dialogue_message(+Dialogue, +Kind, +Term) is det.
%
%   Render Term through prolog:message//1 (the words each module gives
%   its errors) on the system-messages channel.  Kind is `error`,
%   `warning` or `informational`; errors and warnings are prefixed so.

dialogue_message(D, Kind, Term) :-
    must_be(oneof([error, warning, informational]), Kind),
    message_to_codes(Term, Kind, Text),
    kind_prefix_(Kind, Prefix),
    (   Kind == error
    ->  lifetime_count_error
    ;   true
    ),
    string_codes(S0, Text),
    split_string(S0, "", "\n", [S]),
    dialogue_note(D, "~w~s", [Prefix, S]).

kind_prefix_(error, 'Error: ').
kind_prefix_(warning, 'Warning: ').
kind_prefix_(informational, '').

message_to_codes(Term, _Kind, Codes) :-
    '$messages':translate_message(Term, Lines, []),
    !,
    with_output_to(codes(Codes),
                   print_message_lines(current_output, '', Lines)).
message_to_codes(Term, _, Codes) :-
    format(codes(Codes), "~q", [Term]).

% Reading.  In a terminal the prompt goes through prompt/2 so that
% editline shows it and keeps the cursor after it; elsewhere it is
% written to the output and, in batch mode, followed by the echoed line.
% A line the input guard refuses (prolog/language/input_guard.pl) is
% reported, escaped, and the next line is read in its place.  Kind is
% command or question (prolog/repl/terminal_input.pl: Ctrl-C, history).
read_input_line_(D, Prompt, Kind, Line) :-
    D = dialogue(_, Out, _, Pending),
    arg(1, Pending, [Line0|Rest]),         % a line read ahead (typed_stop_)
    !,
    nb_setarg(1, Pending, Rest),
    (   Line0 = refused(Reason, Shown)
    ->  format(Out, "~w~s~n", [Prompt, Shown]),
        refused_line_(D, Kind, Reason, Shown),
        read_input_line_(D, Prompt, Kind, Line)
    ;   format(Out, "~w~s~n", [Prompt, Line0]),
        flush_output(Out),
        Line = Line0
    ).
read_input_line_(D, Prompt, Kind, Line) :-
    D = dialogue(In, Out, Mode, _),
    (   Mode == terminal
    ->  read_terminal_line_(In, Out, Prompt, Kind, Line0)
    ;   read_batch_line_(In, Out, Prompt, Line0)
    ),
    (   Line0 = refused(Reason, Shown)
    ->  refused_line_(D, Kind, Reason, Shown),
        read_input_line_(D, Prompt, Kind, Line)
    ;   Line = Line0
    ).

% A refused line is an error like any other: a command line ends with
% Failed (doc/repl.md); a refused answer is asked again.
refused_line_(D, Kind, Reason, Shown) :-
    dialogue_message(D, error, tskmstr(input_refused(Reason, Shown))),
    (   Kind == command
    ->  dialogue_say(D, "Failed", [])
    ;   true
    ).

read_terminal_line_(In, Out, Prompt, Kind, Line) :-
    terminal_read_line(In, Out, Prompt, Kind, Codes),
    (   ( Codes == end_of_file ; Codes == interrupted )
    ->  Line = Codes
    ;   guard_(Codes, Line0),
        (   string(Line0)
        ->  normalize_space(string(Line), Line0)
        ;   Line = Line0
        )
    ).

% The line goes through the input guard: Line is a string, end_of_file
% or refused(Reason, Shown).  (read_line_to_codes/2, as a NUL ends the
% line of read_line_to_string/2.)  After an interrupt inside a read the
% stream may keep an error flag and the next read fails once.
read_line_(In, Line) :-
    (   read_line_to_codes(In, Codes0)
    ->  Codes = Codes0
    ;   read_line_to_codes(In, Codes)
    ),
    (   Codes == end_of_file
    ->  Line = end_of_file
    ;   guard_(Codes, Line)
    ).

guard_(Codes, Line) :-
    input_guard_check(Codes, R),
    (   R = ok(Line0)
    ->  Line = Line0
    ;   R = refused(Reason),
        input_guard_shown(Codes, Shown),
        Line = refused(Reason, Shown)
    ).

read_ahead_line_(In, Line) :-
    read_line_(In, Line0),
    (   Line0 == end_of_file
    ->  Line = end_of_file
    ;   Line0 = refused(_, _)
    ->  Line = Line0
    ;   normalize_space(string(Line1), Line0),
        (   sub_string(Line1, 0, 1, _, "%")
        ->  read_ahead_line_(In, Line)
        ;   Line = Line1
        )
    ).

read_batch_line_(In, Out, Prompt, Line) :-
    read_line_(In, Line0),
    (   Line0 == end_of_file
    ->  Line = end_of_file
    ;   Line0 = refused(_, Shown)
    ->  format(Out, "~w~s~n", [Prompt, Shown]),
        flush_output(Out),
        Line = Line0
    ;   normalize_space(string(Line1), Line0),
        (   sub_string(Line1, 0, 1, _, "%")
        ->  read_batch_line_(In, Out, Prompt, Line)
        ;   Line = Line1,
            format(Out, "~w~s~n", [Prompt, Line]),
            flush_output(Out)
        )
    ).

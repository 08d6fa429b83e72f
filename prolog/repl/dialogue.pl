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
            dialogue_ask_choice/5,     % +Dialogue, +Question, +Candidates,
                                       % +Asked, -Answer
            choice_answer/4,           % +Text, +Candidates, +Asked, -C
            dialogue_ask_line/3,       % +Dialogue, +Question, -Line
            dialogue_say/3,            % +Dialogue, +Format, +Args
            dialogue_say_text/2,       % +Dialogue, +Text
            dialogue_note/3,           % +Dialogue, +Format, +Args
            dialogue_io/3,             % +Dialogue, +Label, +Text
            dialogue_message/3,        % +Dialogue, +Kind, +Term
            dialogue_output/2,         % +Dialogue, -Stream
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
:- use_module('../tasks/port', [port_emit/2]).

/** <module> The one dialogue interface of a session

A dialogue is the term `dialogue(In, Out, Mode, Pending)`:

  - `In`: the stream the session reads (user_input, a --batch file, a
    string stream in tests);
  - `Out`: the stream both channels are written to;
  - `Mode`: `terminal` (the user types; prompts are shown, lines are not
    echoed) or `batch` (lines come from a script: each line read is
    echoed after its prompt, so the output reads like a transcript;
    lines starting with `%` are comments and are skipped).

Every line the dialogue writes is first an event of the port
(tasks/port.pl), rendered on Out and sent to the dialogue's subscribers
(the option subscribers(Ports): the cell view's transcript):

  - line(Channel, Text): one line of a channel, Channel `command` or
    `system`, Text as the terminal shows it (a system message with its
    `    * ` or `      - ` mark), without the newline;
  - prompt(Prompt, Line): Prompt and the line read after it (in a
    terminal, editline shows the prompt and the terminal echoes the
    line: nothing is written, the subscribers get the event all the
    same).
*/

%!  dialogue_open(+Options, -Dialogue) is det.
%
%   Options: in(Stream) (default user_input), out(Stream) (default
%   user_output), mode(terminal|batch) (default: batch unless In is a
%   tty), subscribers(Ports) (default []): ports that are sent each
%   line(Channel, Text) and prompt(Prompt, Line) event the dialogue
%   renders.
%
%   @error type_error(stream, S) when a stream option is not a stream.
%   @error type_error(list, Ports)

dialogue_open(Options,
              dialogue(In, Out, Mode, pending([], none, go, How, Subs))) :-
    must_be(list, Options),
    option(in(In), Options, user_input),
    option(out(Out), Options, user_output),
    option(subscribers(Subs), Options, []),
    must_be(stream, In),
    must_be(stream, Out),
    must_be(list, Subs),
    (   option(mode(Mode), Options)
    ->  must_be(oneof([terminal, batch]), Mode)
    ;   stream_property(In, tty(true))
    ->  Mode = terminal
    ;   Mode = batch
    ),
    watch_how_(In, Mode, How).

%!  dialogue_port(+Dialogue, -Port) is det.
%
%   The event port (tasks/port.pl) that renders every event on this
%   dialogue and answers its questions from the dialogue's input.

dialogue_port(D, dialogue:dialogue_event(D)).

%!  dialogue_event(+Dialogue, +Event) is det.
%
%   Render one event of the port (tasks/port.pl) on the dialogue.
%
%   @error domain_error(dialogue_channel, C) for line(C, Text) when C
%   is not `command` or `system`.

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
dialogue_event(D, question(choice(Q, Cands, Asked), Answer)) :-
    dialogue_ask_choice(D, Q, Cands, Asked, Answer).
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
    (   stop_flag_taken_(D)
    ->  Answer = stop
    ;   typed_stop_(D)
    ->  Answer = stop
    ;   Answer = go
    ).
dialogue_event(D, motion(started(Stop, Where))) :-
    watch_start_(D, Stop, Where).
dialogue_event(D, motion(ended)) :-
    watch_end_(D).
dialogue_event(_, live_joints(_, _, _)).
dialogue_event(D, line(Channel, Text)) :-
    must_be(atom, Channel),
    (   memberchk(Channel, [command, system])
    ->  render_(D, line(Channel, Text))
    ;   domain_error(dialogue_channel, Channel)
    ).
dialogue_event(D, prompt(Prompt, Line)) :-
    render_(D, prompt(Prompt, Line)).

dialogue_event(D, found(Words, HT)) :-
    find_report(Words, HT, Lines),
    forall(member(L, Lines), dialogue_say(D, "~s", [L])).
dialogue_event(D, unverified(Words)) :-
    dialogue_note(D, "unverified: ~s (no such part in the cell; checked \c
                      against the object library only)", [Words]).

                 /*******************************
                 *   INPUT DURING A MOTION      *
                 *******************************/

%   The second input channel (issue 18): while a motion runs the
%   session's thread waits for the controller, so a watcher thread
%   reads the lines that come meanwhile, from the terminal or a pipe.
%   `stop` (`stop the robot`, `stop it`) calls the motion's Stop
%   closure at once (STOP on the wire ahead of anything queued);
%   `where is the gripper?` is answered at once from the world model
%   as the stream moves it; every other line is kept, in order, and
%   runs after the motion as if typed at the prompt.  A --batch file,
%   a string (tests) or the view's merged input are not watched: their
%   lines are all there from the start, so a `stop` in them acts
%   between two steps (typed_stop_/1).
%
%   How (the 4th argument of pending/4) is how the input is watched:
%   tty(Path), a second stream on the terminal (the session's own
%   stream is editline's), stream (the session's stream itself: a
%   pipe) or none.  The pending/4 term also holds the lines read ahead
%   (1), the watcher watch(Thread, Queue) or none (2), and go or stop
%   (3): a stop typed during a motion that was over before the STOP
%   arrived stops the command at the next step.

watch_how_(In, Mode, How) :-
    (   stream_property(In, file_no(Fd)),
        format(atom(Proc), '/proc/self/fd/~d', [Fd]),
        catch(read_link(Proc, _, Target), _, fail)
    ->  (   Mode == terminal
        ->  (   stream_property(In, tty(true))
            ->  How = tty(Target)
            ;   How = none
            )
        ;   \+ stream_property(In, file_name(_)),
            \+ exists_file(Target)           % a pipe, a socket, a tty
        ->  How = stream
        ;   How = none
        )
    ;   How = none
    ).

watch_start_(D, Stop, Where) :-
    D = dialogue(In, _, Mode, Pending),
    arg(4, Pending, How),
    watch_end_(D),
    nb_setarg(3, Pending, go),
    (   How == none
    ->  true
    ;   How = tty(Path)
    ->  catch(open(Path, read, S,         % bom(false): the BOM check
                   [ encoding(utf8),           % would wait for a line
                     bom(false),
                     buffer(false)
                   ]), _, fail),
        message_queue_create(Q),
        thread_create(watch_(S, close, D, Mode, Stop, Where, Q), Id, []),
        nb_setarg(2, Pending, watch(Id, Q))
    ;   message_queue_create(Q),
        thread_create(watch_(In, keep, D, Mode, Stop, Where, Q), Id, []),
        nb_setarg(2, Pending, watch(Id, Q))
    ),
    !.
watch_start_(_, _, _).

% The motion is over: the watcher stops, its lines join those read
% ahead, and a stop it saw is kept for the next poll.
watch_end_(dialogue(_, _, _, Pending)) :-
    (   arg(2, Pending, watch(Id, Q))
    ->  nb_setarg(2, Pending, none),
        thread_send_message(Q, quit),
        thread_join(Id, Status),
        message_queue_destroy(Q),
        (   Status = exited(read(Lines, Stopped))
        ->  arg(1, Pending, P0),
            append(P0, Lines, P),
            nb_setarg(1, Pending, P),
            (   Stopped == true
            ->  nb_setarg(3, Pending, stop)
            ;   true
            )
        ;   true
        )
    ;   true
    ).

stop_flag_taken_(dialogue(_, _, _, Pending)) :-
    arg(3, Pending, stop),
    nb_setarg(3, Pending, go).

% The watcher's loop: a line when one is there, quit when told.  Out
% is the dialogue (a copy: its output and its subscribers).
watch_(S, Close, Out, Mode, Stop, Where, Q) :-
    call_cleanup(watch_loop_(S, Out, Mode, Stop, Where, Q, [], false,
                             Result),
                 (   Close == close
                 ->  close(S, [force(true)])
                 ;   true
                 )),
    thread_exit(Result).

watch_loop_(S, Out, Mode, Stop, Where, Q, Acc, Stopped, Result) :-
    (   thread_get_message(Q, quit, [timeout(0)])
    ->  reverse(Acc, Lines),
        Result = read(Lines, Stopped)
    ;   \+ catch(wait_for_input([S], [_], 0.05), _, fail)
    ->  watch_loop_(S, Out, Mode, Stop, Where, Q, Acc, Stopped, Result)
    ;   catch(read_line_(S, Line0), _, Line0 = end_of_file),
        (   Line0 == end_of_file
        ->  thread_get_message(Q, quit),      % nothing more comes
            reverse(Acc, Lines),
            Result = read(Lines, Stopped)
        ;   watch_line_(Line0, Out, Mode, Stop, Where, Acc, Acc1, Stopped,
                        Stopped1),
            watch_loop_(S, Out, Mode, Stop, Where, Q, Acc1, Stopped1, Result)
        )
    ).

watch_line_(refused(R, Shown), _, _, _, _, Acc, [refused(R, Shown)|Acc],
            St, St) :-
    !.
watch_line_(Line0, Out, Mode, Stop, Where, Acc0, Acc, St0, St) :-
    normalize_space(string(Line), Line0),
    (   sub_string(Line, 0, 1, _, "%")
    ->  Acc = Acc0, St = St0
    ;   line_words_(Line, Ws),
        memberchk(Ws, [[stop], [stop, the, robot], [stop, it]])
    ->  call(Stop, Sent),
        echo_(Mode, Out, Line),
        stop_words_(Sent, Words),
        format(string(Note), "    * stop: ~w", [Words]),
        render_(Out, line(system, Note)),
        Acc = Acc0, St = true
    ;   line_words_(Line, Ws),
        memberchk(Ws, [[where, is, the, gripper], [where, is, gripper]]),
        call(Where, HT)
    ->  echo_(Mode, Out, Line),
        find_report("the gripper", HT, Lines),
        forall(member(L, Lines), render_(Out, line(command, L))),
        render_(Out, line(system, "    * (during the motion, from the \c
                                   controller's joint stream)")),
        Acc = Acc0, St = St0
    ;   Acc = [Line|Acc0], St = St0
    ).

stop_words_(sent, 'STOP sent to the controller') :-
    !.
stop_words_(no_stop, 'the controller has no STOP: the motion runs to its \c
                      end, and the command stops there') :-
    !.
stop_words_(_, 'STOP could not be sent (the link is down): the command \c
                stops after this motion').

% A terminal has echoed the line already (the subscribers are told); a
% pipe's line is shown.  D is the dialogue.
echo_(terminal, D, Line) :-
    !,
    tell_(D, prompt("> ", Line)).
echo_(_, D, Line) :-
    render_(D, prompt("> ", Line)).

line_words_(Line, As) :-
    split_string(Line, " ", " .!?", Ws0),
    exclude(==(""), Ws0, Ws),
    maplist([W, A]>>(string_lower(W, L), atom_string(A, L)), Ws, As).

% Between the steps of a command: in batch mode, is the next line, if it
% is already there, `stop` (typed ahead)?  It is then read (and echoed);
% any other line waits, unread, for the prompt.
typed_stop_(D) :-
    D = dialogue(In, _, batch, Pending),
    arg(1, Pending, []),
    input_ready_(In),
    read_ahead_line_(In, Line),
    (   string(Line),
        line_words_(Line, As),
        memberchk(As, [[stop], [stop, the, robot], [stop, it]])
    ->  render_(D, prompt("> ", Line)),
        dialogue_note(D, "stop: the robot is stopped after this step", [])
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
    gripper_label_(open, N, Label).
request_label_(close(N), Label) :-
    gripper_label_(close, N, Label).

gripper_label_(Verb, N, Label) :-
    (   integer(N)                      % ~w's digits
    ->  atomic_list_concat([Verb, ' gripper ', N], Label)
    ;   format(atom(Label), "~w gripper ~w", [Verb, N])
    ).

% A MOVEL is shown by its first line (`MOVEL n`), the waypoints not.
first_line_(Line, Line1) :-
    (   split_string(Line, "\n", "\r", [Line1|_])
    ->  true
    ;   Line1 = Line
    ).

%!  dialogue_output(+Dialogue, -Stream) is det.
%
%   The stream both channels are written to (a new dialogue on the same
%   output, another input: tests/bench/bench_view.pl).

dialogue_output(dialogue(_, Out, _, _), Out).

%!  dialogue_read_command(+Dialogue, +Prompt, -Line) is det.
%
%   Read the next input line on the command channel after showing
%   Prompt.  Line is a string without the newline, trimmed of
%   surrounding blanks, or `end_of_file`.  In batch mode the line is
%   echoed after the prompt and `%` comment lines are skipped.

dialogue_read_command(D, Prompt, Line) :-
    must_be(text, Prompt),
    D = dialogue(_, _, _, Pending),
    nb_setarg(3, Pending, go),             % a stop is for its command
    read_input_line_(D, Prompt, command, Line).

%!  dialogue_ask_yn(+Dialogue, +Question, -Answer) is det.
%
%   Ask Question (text, on the system-messages channel) until the user
%   answers y, yes, n or no in any case; Answer is `yes` or `no`.  End
%   of input answers `no` (and says so): a script that ends cannot say
%   yes to anything.  `cancel` (or `never mind`) abandons the command:
%   the ball `cancelled` is thrown.  Any other answer: in a terminal the
%   user is told so and asked again; in batch mode the question is abandoned
%   (`cancelled`) with a message, and the line is read again as the
%   next command.

dialogue_ask_yn(D, Question, Answer) :-
    ask_(D, Question, yn, Answer).

%!  dialogue_ask_choice(+Dialogue, +Question, +Candidates, +Asked,
%!                      -Answer) is det.
%
%   As dialogue_ask_yn/3 for the question about the candidate Asked of
%   Candidates (`Meaning Unclear: Do you mean the bolt1?(y/n)`), and an
%   answer that names or picks one of Candidates (choice_answer/4:
%   `bolt2`, `the bolt2`, `the first one`, `the second`, `2`, `the
%   other one`) is pick(C).  y and n are answered exactly as there.

dialogue_ask_choice(D, Question, Cands, Asked, Answer) :-
    must_be(list(atom), Cands),
    ask_(D, Question, choice(Cands, Asked), Answer).

ask_(D, Question, Kind, Answer) :-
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
    ;   Kind = choice(Cands, Asked),
        choice_answer(Line, Cands, Asked, C)
    ->  dialogue_note(D, "answer: the ~w", [C]),
        Answer = pick(C)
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
    ;   Kind = choice(Cands, _)
    ->  atomic_list_concat(Cands, ', ', CT),
        dialogue_note(D, "Please answer y or n, or name one (~w).", [CT]),
        ask_(D, Question, Kind, Answer)
    ;   dialogue_note(D, "Please answer y or n.", []),
        ask_(D, Question, Kind, Answer)
    ).

%!  choice_answer(+Text, +Candidates, +Asked, -C) is semidet.
%
%   Text names or picks the candidate C of Candidates (asked about:
%   Asked): its name (`bolt2`, `the bolt2`, `bolt 2`, `bolt number 2`),
%   an ordinal or a number over Candidates in their order (`the first
%   one`, `the second`, `the last`, `2`, `number 2`), or, of two, `the
%   other one` (the one not asked about).  Case, a full stop and the
%   words the, one, number and please do not matter.

choice_answer(Text, Cands, Asked, C) :-
    must_be(text, Text),
    string_lower(Text, L0),
    split_string(L0, " \t", " \t.!?,", Ws0),
    exclude([W]>>memberchk(W, ["", "the", "one", "please", "i", "mean",
                                "meant", "number", "no"]), Ws0, Ws),
    Ws \== [],
    atomic_list_concat(Ws, '', Joined),
    (   memberchk(Joined, Cands)
    ->  C = Joined
    ;   Ws = [W],
        (   choice_ordinal_(W, K)
        ->  true
        ;   number_string(K, W)
        ),
        (   K == last
        ->  last(Cands, C)
        ;   integer(K),
            nth1(K, Cands, C)
        )
    ->  true
    ;   Ws = ["other"],
        Cands = [_, _],
        select(Asked, Cands, [C])
    ).

choice_ordinal_("first", 1).
choice_ordinal_("second", 2).
choice_ordinal_("third", 3).
choice_ordinal_("fourth", 4).
choice_ordinal_("fifth", 5).
choice_ordinal_("last", last).

cancel_answer_(Line) :-
    normalize_space(atom(A0), Line),
    downcase_atom(A0, A),
    memberchk(A, [cancel, 'cancel.', 'cancel that', 'cancel that.',
                  'never mind', 'never mind.']).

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

dialogue_say(D, Format, Args) :-
    (   Format == "~s",
        Args = [Text0],
        string(Text0)
    ->  Text = Text0                    % (a task equation: format/3's text)
    ;   format(string(Text), Format, Args)
    ),
    render_(D, line(command, Text)).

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

dialogue_note(D, Format, Args) :-
    (   note_text_(Format, Args, Text0)
    ->  Text = Text0
    ;   format(string(Text), Format, Args)
    ),
    (   sub_string(Text, _, _, _, "\n")
    ->  split_string(Text, "\n", "", Lines),
        forall(member(L, Lines),
               ( string_concat("    * ", L, Line),
                 render_(D, line(system, Line)) ))
    ;   string_concat("    * ", Text, Line),      % one line
        render_(D, line(system, Line))
    ).

% note_text_(+Format, +Args, -Text): the text format/3 makes of a note
% that needs no formatting (the session's `Syntax : ok`, a string said
% with ~s: every command's first two notes), without it.
note_text_(Format, Args, Text) :-
    string(Format),
    (   Args == []
    ->  \+ sub_string(Format, _, _, _, "~"),
        Text = Format
    ;   Format == "~s",
        Args = [Text],
        string(Text)
    ).

%!  dialogue_io(+Dialogue, +Label, +Text) is det.
%
%   A line of device I/O on the system-messages channel, one level
%   deeper than a note, as `<Label> Text` (thesis figure 5.2:
%   `<move command> MOVE0 8552 ...`).

dialogue_io(D, Label, Text) :-
    (   text_piece_(Label),
        text_piece_(Text)
    ->  atomics_to_string(["      - <", Label, "> ", Text], Line)
    ;   format(string(Line), "      - <~w> ~w", [Label, Text])
    ),
    render_(D, line(system, Line)).

% An atom or a string: written by ~w as its text, as atomics_to_string/2
% joins it (the device line of every request, before the first byte).
text_piece_(X) :-
    (   atom(X)
    ->  true
    ;   string(X)
    ).

% render_(+Dialogue, +Event): write a line(Channel, Text) or
% prompt(Prompt, Line) event on the output, then send it to the
% subscribers.  tell_/2 only sends it (a terminal has shown it).
render_(D, Event) :-
    D = dialogue(_, Out, _, _),
    (   Event = line(_, Text)
    ->  (   string(Text)
        ->  write(Out, Text),           % the bytes of ~s~n
            nl(Out)
        ;   format(Out, "~s~n", [Text])
        )
    ;   Event = prompt(Prompt, Line)
    ->  format(Out, "~w~s~n", [Prompt, Line])
    ),
    flush_output(Out),
    tell_(D, Event).

tell_(dialogue(_, _, _, Pending), Event) :-
    arg(5, Pending, Subs),
    forall(member(S, Subs), port_emit(S, Event)).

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
    D = dialogue(_, _, _, Pending),
    arg(1, Pending, [Line0|Rest]),         % a line read ahead (typed_stop_)
    !,
    nb_setarg(1, Pending, Rest),
    (   Line0 = refused(Reason, Shown)
    ->  render_(D, prompt(Prompt, Shown)),
        refused_line_(D, Kind, Reason, Shown),
        read_input_line_(D, Prompt, Kind, Line)
    ;   render_(D, prompt(Prompt, Line0)),
        Line = Line0
    ).
read_input_line_(D, Prompt, Kind, Line) :-
    D = dialogue(In, Out, Mode, _),
    (   Mode == terminal
    ->  read_terminal_line_(In, Out, Prompt, Kind, Line0),
        (   string(Line0)
        ->  tell_(D, prompt(Prompt, Line0))
        ;   Line0 = refused(_, Shown)
        ->  tell_(D, prompt(Prompt, Shown))
        ;   Line0 == interrupted             % Ctrl-C wrote it
        ->  terminal_cancelled_line(Text),
            tell_(D, line(system, Text))
        ;   true
        )
    ;   read_batch_line_(D, Prompt, Line0),
        batch_question_eof_(Kind, Line0, D, Prompt)
    ),
    (   Line0 = refused(Reason, Shown)
    ->  refused_line_(D, Kind, Reason, Shown),
        read_input_line_(D, Prompt, Kind, Line)
    ;   Line = Line0
    ).

% A question met by the end of a batch input is still shown (with
% nothing after it), so the transcript says what was asked.
batch_question_eof_(question, end_of_file, D, Prompt) :-
    !,
    render_(D, prompt(Prompt, "")).
batch_question_eof_(_, _, _, _).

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

read_batch_line_(D, Prompt, Line) :-
    D = dialogue(In, _, _, _),
    read_line_(In, Line0),
    (   Line0 == end_of_file
    ->  Line = end_of_file
    ;   Line0 = refused(_, Shown)
    ->  render_(D, prompt(Prompt, Shown)),
        Line = Line0
    ;   normalize_space(string(Line1), Line0),
        (   sub_string(Line1, 0, 1, _, "%")
        ->  read_batch_line_(D, Prompt, Line)
        ;   Line = Line1,
            render_(D, prompt(Prompt, Line))
        )
    ).

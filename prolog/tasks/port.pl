/*  The event port: the one way the stages below the REPL report.

    The interpreter, the planner, the executor, frame resolution, vision
    consultation and the robot link never write to the user and never
    read the terminal.  They are handed a port in their context and send
    it events; a question is an event that the port answers.  The REPL
    renders the events of a port it makes from its dialogue
    (repl/dialogue.pl: dialogue_port/2); a test collects them with
    port_collector/2 and asserts on them, with no REPL present.
*/
:- module(port,
          [ port_emit/2,               % +Port, +Event
            port_note/3,               % +Port, +Format, +Args
            port_ask_yn/3,             % +Port, +Question, -Answer
            port_ask_choice/5,         % +Port, +Question, +Candidates,
                                       % +Asked, -Answer
            port_null/1,               % -Port
            port_collector/2,          % +Answers, -Port
            port_events/2,             % +Port, -Events
            port_event/1               % ?Event (documentation: the forms)
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).

/** <module> The event port

A port is a closure called as `call(Port, Event)`, or `none` (events are
dropped; a question is answered `no`).  Events:

  - note(Format, Args): a system message (`    * ...`);
  - say(Format, Args): a line on the command channel (reports, `Ok`);
  - equation(String): a task equation `T6 = ...`;
  - io(Label, Text): a line of device I/O (`      - <Label> Text`);
  - message(Kind, Term): Term rendered through prolog:message//1, Kind
    error, warning or informational;
  - question(yn(Text), Answer): a yes/no question; the port binds Answer
    to `yes` or `no` (`cancel` abandons the command: the port raises
    `cancelled`);
  - question(choice(Text, Candidates, Asked), Answer): a yes/no
    question about the candidate Asked of Candidates (atoms, in the
    order they are asked about: `Do you mean the bolt1?(y/n)`); the
    port binds Answer to `yes`, `no` or pick(C), C one of Candidates
    the user named or picked instead (`bolt2`, `the second one`, `2`);
    a port that does not bind it is asked question(yn(Text), _);
  - outcome(Outcome): the outcome of a command;
  - link_event(Spec, Event): an event of the robot link on Spec
    (robot_link.pl's events, and sent(Request, Line): the line that was
    just written to the controller);
  - vision_event(Spec, Event): an event of the vision link on Spec
    (vision_link.pl's events);
  - found(Words, HT): the frame Words is at HT (world coordinates,
    mm; the `find` primitive);
  - poll(Answer): asked between two executed steps; the port binds
    Answer to `stop` when the user has typed `stop` (ahead, in a batch
    file), else leaves it or binds `go`;
  - step(N, Words): step N of a plan (its words) was executed;
  - unverified(Words): a teach-time step checked against the object
    library only (no part of that kind is in the cell);
  - live_joints(Joints, Gripper, Source): a sample of the arm during a
    motion (issue 18): Joints the six joint angles in degrees, Gripper
    the gripper opening (units), Source `stream` (an AT line of the
    controller's status stream) or `stopped` (the pose a STOP left the
    arm in).  Sent by the robot link to the port of the motion request
    in progress, in the thread that reads the link, as each sample
    comes; the executor has set its world model to it before passing
    it on (prolog/tasks/executor.pl), so a port that sees it can ask
    executor_live_pose/1 for the gripper's pose;
  - motion(Phase): a motion request is about to be sent (Phase
    `started(Stop, Where)`) or has ended, whatever its outcome
    (`ended`).  Stop is a closure that sends STOP to the controller at
    once, callable from any thread: `call(Stop, Sent)`, Sent `sent`, or
    `no_stop` for a controller without STOP (nothing is sent; the
    motion runs to its end), or failed(E); Where is a closure
    `call(Where, HT)` giving the gripper's pose in the world model as
    the stream last moved it (semidet).  The REPL watches its input
    while a motion runs (repl/dialogue.pl): a `stop` typed then calls
    Stop;
  - line(Channel, Text): one line the dialogue writes (repl/dialogue.pl
    renders every line from this event and sends it to its
    subscribers), Channel `command` (reports, `Ok`, task equations) or
    `system` (marked `    * ` or `      - `, the mark in Text), without
    the newline;
  - prompt(Prompt, Line): a prompt and the line read after it (`> `
    and the command; a question and its answer);

and the state events, which the port the composition root hands the
primitives carries beside the others when the session has subscribers
(the cell view; view/state_events.pl):

  - world(World, Gripper): the world model and the gripper's set point
    at the start and after each change (an acknowledged motion, an
    affix or unfix, an undo step, a vision insertion; where the arm is
    after a failure);
  - planned(Poses): the poses `pose(Joints, Gripper)` a command or an
    undo has planned (where each motion ends), before anything is sent;
  - planned_clear: the planned poses are void (a new command, a step
    that failed);
  - dry(World, Gripper): teach mode's dry run after one planned step;
  - library(Text): the task library in the `list` keyword's words,
    before each line the session reads.
*/

%!  port_event(?Event) is nondet.
%
%   The forms of the events, for documentation and checks: those of
%   the stages, the dialogue's lines (line/2, prompt/2) and the state
%   events (world/2, planned/1, planned_clear, dry/2, library/1).

port_event(note(_, _)).
port_event(say(_, _)).
port_event(equation(_)).
port_event(io(_, _)).
port_event(message(_, _)).
port_event(question(_, _)).
port_event(outcome(_)).
port_event(link_event(_, _)).
port_event(step(_, _)).
port_event(found(_, _)).
port_event(poll(_)).
port_event(vision_event(_, _)).
port_event(unverified(_)).
port_event(live_joints(_, _, _)).
port_event(motion(_)).
port_event(line(_, _)).
port_event(prompt(_, _)).
port_event(world(_, _)).
port_event(planned(_)).
port_event(planned_clear).
port_event(dry(_, _)).
port_event(library(_)).

%!  port_emit(+Port, +Event) is det.

port_emit(none, Event) :-
    !,
    (   Event = question(_, Answer)
    ->  Answer = no
    ;   true
    ).
port_emit(Port, Event) :-
    (   call(Port, Event)
    ->  true
    ;   true
    ).

%!  port_note(+Port, +Format, +Args) is det.

port_note(Port, Format, Args) :-
    port_emit(Port, note(Format, Args)).

%!  port_ask_yn(+Port, +Question, -Answer) is det.
%
%   Answer is `yes` or `no`.

port_ask_yn(Port, Question, Answer) :-
    must_be(text, Question),
    port_emit(Port, question(yn(Question), A0)),
    (   A0 == yes
    ->  Answer = yes
    ;   Answer = no
    ).

%!  port_ask_choice(+Port, +Question, +Candidates, +Asked, -Answer) is det.
%
%   Question is the yes/no question about the candidate Asked; Answer
%   is `yes`, `no` or pick(C) for a candidate C the user named instead
%   (issue 13: `bolt2`, `the first one`).  A port that does not answer
%   choice questions is asked Question as a yes/no question.

port_ask_choice(Port, Question, Cands, Asked, Answer) :-
    must_be(text, Question),
    must_be(list(atom), Cands),
    port_emit(Port, question(choice(Question, Cands, Asked), A0)),
    (   A0 == yes
    ->  Answer = yes
    ;   nonvar(A0),
        A0 = pick(C),
        memberchk(C, Cands)
    ->  Answer = pick(C)
    ;   nonvar(A0)
    ->  Answer = no
    ;   port_ask_yn(Port, Question, Answer)
    ).

%!  port_null(-Port) is det.

port_null(none).

%!  port_collector(+Answers, -Port) is det.
%
%   A port that keeps every event and answers the questions from
%   Answers in turn (then `no`).  port_events/2 gives what it kept.

port_collector(Answers, port:collect_(Box)) :-
    must_be(list, Answers),
    Box = box([], Answers).

%!  port_events(+Port, -Events) is det.
%
%   The events a collector port kept, oldest first.

port_events(port:collect_(Box), Events) :-
    arg(1, Box, Rev),
    reverse(Rev, Events).

collect_(Box, Event) :-
    (   Event = question(Q, Answer)
    ->  arg(2, Box, As),
        (   As = [A|Rest]
        ->  nb_setarg(2, Box, Rest)
        ;   A = no
        ),
        Answer = A,
        Kept = question(Q, A)
    ;   Kept = Event
    ),
    arg(1, Box, Es),
    duplicate_term(Kept, Copy),
    nb_setarg(1, Box, [Copy|Es]).

/*  The cell view: an HTTP server inside the session that shows the cell
    live in a browser (doc/view.md).

    It binds to 127.0.0.1 only and answers only requests that carry its
    random token (403 otherwise).  It knows the session only by the
    events of its port: the view is a subscriber (view_subscriber/2) of
    the port the composition root hands the primitives, which carries
    the state (view/state_events.pl), and of the session's dialogue,
    which sends it each line it writes as an event (repl/dialogue.pl).
    It never writes the world model; the one thing it does to the cell
    is the page's Stop (view_stop_action/2).

    One thread, the hub, owns what the view shows (the last world model,
    the planned poses, the cameras' last pictures, the transcript, the
    task library) and the connected clients; the HTTP workers and the
    clients' threads only send it messages.
*/
:- module(view_server,
          [ view_start/2,              % +Options, -View
            view_stop/1,               % +View
            view_url/2,                % +View, -URL
            view_address/3,            % +View, -Host, -Port
            view_subscriber/2,         % +View, -Port
            view_stop_action/2,        % +View, :Stop
            view_snapshot/2,           % +View, -Snapshot
            view_event/1               % ?Event (documentation: the forms)
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(socket)).
:- use_module(library(http/thread_httpd)).
:- use_module(library(http/http_header)).
:- use_module(library(http/websocket)).
:- use_module(library(http/json)).
:- use_module('../world/world').
:- use_module('../links/vision_link', [vision_object_line/2]).
:- use_module(view_svg).

/** <module> The live cell view

A view is `view(Host, Port, Token, Hub)`.  Its pages:

    GET /?token=T            the page (view_page.html beside this file)
    GET /state.json?token=T  what the page shows, as one JSON object
    GET /ws?token=T          a websocket: the state at once, then each
                             change as it happens

    POST /stop?token=T       STOP to the controller at once (the
                             page's Stop button)

The events the view draws from, of those its port gets (the rest are
dropped as they come):

  - world(World, Gripper): the world model and the gripper's set point
    after a change the session has made (state_events.pl);
  - planned(Poses): poses a command has planned, `pose(Joints,
    Gripper)`, before anything is sent; drawn as ghosts until the arm
    is there (a world/2 with those joints) or planned_clear;
  - dry(World, Gripper): teach mode's dry run after one step;
  - library(Text): the task library, in the `list` keyword's words;
  - io(Label, Text): the vision station's device lines, the cameras'
    pictures (world_vision.pl);
  - live_joints(Joints, Gripper, Source): a sample of the controller's
    joint stream during a motion: the arm is redrawn, at most every
    live_interval_/1 (50 ms: 20 updates a second), the last sample
    kept;
  - line(Channel, Text) and prompt(Prompt, Line): the lines of both
    channels, as the dialogue writes them on the terminal (the
    dialogue's subscribers(Ports) option, repl/dialogue.pl): the
    transcript.

The page's feature-frames box is the hub's own frames(Bool).
*/

%!  view_event(?Event) is nondet.
%
%   The forms of the view's own events, for documentation and checks.

view_event(world(_, _)).
view_event(planned(_)).
view_event(planned_clear).
view_event(dry(_, _)).
view_event(library(_)).
view_event(io(_, _)).
view_event(live_joints(_, _, _)).
view_event(line(_, _)).
view_event(prompt(_, _)).

%!  view_start(+Options, -View) is det.
%
%   Start a view server.  Options: port(P) (0, the default: any free
%   port), table(Area) (the cell's table top, for the drawing: see
%   view_svg:view_scene/3), title(Text), commands(Queue): the page's
%   command box sends each line as page(Line) to Queue (default none:
%   the page cannot send commands).
%
%   @error type_error(nonneg, P)
%   @error socket errors of tcp_bind/2 (the port is taken)

view_start(Options, view(Host, Port, Token, Hub)) :-
    must_be(list, Options),
    option(port(P0), Options, 0),
    must_be(nonneg, P0),
    Host = '127.0.0.1',
    (   P0 =:= 0
    ->  true
    ;   Port = P0
    ),
    random_token_(Token),
    option(table(Area), Options, none),
    option(title(Title), Options, "TSKMSTR cell view"),
    option(commands(Cmds), Options, none),
    message_queue_create(Hub),
    thread_create(hub_(Hub, Area, Title, Cmds), _, [detached(true)]),
    catch(( listen_socket_(Host, Port, Socket),
            http_server(view_server:serve_(Hub, Token, Cmds),
                        [ port(Host:Port), tcp_socket(Socket), workers(4),
                          silent(true), timeout(30)
                        ]) ),
          E,
          ( thread_send_message(Hub, stop), throw(E) )).

% The listening socket, with TCP_NODELAY (which the connections it
% accepts inherit on Linux).  Without it a state of 20 kB, written in
% the stream's 4 kB pieces, waited for the browser's delayed ACK after
% its first piece (Nagle): 40 ms more on each drawing (the bench's
% median went from 11 to 44 ms).
listen_socket_(Host, Port, Socket) :-
    tcp_socket(Socket),
    catch(( tcp_setopt(Socket, reuseaddr),
            tcp_setopt(Socket, nodelay),
            tcp_bind(Socket, Host:Port),
            tcp_listen(Socket, 64) ),
          E,
          ( tcp_close_socket(Socket), throw(E) )).

% 128 bits from the kernel's random source, in hex.
random_token_(Token) :-
    setup_call_cleanup(open('/dev/urandom', read, In, [type(binary)]),
                       ( length(Bytes, 16), maplist(get_byte(In), Bytes) ),
                       close(In)),
    maplist([B, H]>>format(atom(H), "~|~`0t~16r~2+", [B]), Bytes, Hs),
    atomic_list_concat(Hs, Token).

%!  view_stop(+View) is det.
%
%   Stop the server and the hub; the clients' connections are closed.

view_stop(view(_, Port, _, Hub)) :-
    catch(http_stop_server(Port, []), _, true),
    with_mutex(view_server, retractall(stop_action_(Hub, _))),
    catch(thread_send_message(Hub, stop), _, true).

%!  view_url(+View, -URL) is det.
%
%   The page's URL with the token: http://127.0.0.1:Port/?token=T.

view_url(view(Host, Port, Token, _), URL) :-
    format(atom(URL), "http://~w:~w/?token=~w", [Host, Port, Token]).

%!  view_address(+View, -Host, -Port) is det.

view_address(view(Host, Port, _, _), Host, Port).

%!  view_subscriber(+View, -Port) is det.
%
%   Port is an event port (tasks/port.pl) that sends View the events it
%   draws from (view_event/1), each with the time it was sent; it
%   returns at once and answers no question.

view_subscriber(view(_, _, _, Hub), view_server:subscriber_(Hub)).

subscriber_(Hub, Event) :-
    (   view_event(Event)
    ->  get_time(T),
        catch(thread_send_message(Hub, post(Event, T)), _, true)
    ;   true                            % not drawn
    ).

%!  view_stop_action(+View, :Stop) is det.
%
%   The page's Stop button (POST /stop with the token) calls Stop in the
%   HTTP worker at once, ahead of anything the session or the view has
%   queued: the composition root gives robot_stop/1 on the session's
%   robot link.  Without a Stop the button is answered 503.

:- meta_predicate view_stop_action(+, 0).
:- dynamic stop_action_/2.         % Hub, Goal: set by the composition root

view_stop_action(view(_, _, _, Hub), Stop) :-
    with_mutex(view_server,
               ( retractall(stop_action_(Hub, _)),
                 assertz(stop_action_(Hub, Stop)) )).

%!  view_snapshot(+View, -Snapshot) is det.
%
%   What the view shows now, as the dict sent to the page (for tests
%   and benches; waits for the hub to have taken every event sent
%   before).

view_snapshot(view(_, _, _, Hub), Snapshot) :-
    message_queue_create(Q),
    call_cleanup(
        ( thread_send_message(Hub, state(Q)),
          thread_get_message(Q, state(Snapshot), [timeout(10)])
        ),
        message_queue_destroy(Q)).

% ----------------------------------------------------------------------
% The HTTP side

serve_(Hub, Token, Cmds, Request) :-
    memberchk(path(Path), Request),
    (   memberchk(search(Search), Request),
        memberchk(token=Given, Search),
        atom_string(Token, TS),
        atom_string(Given, TS)
    ->  route_(Path, Hub, Cmds, Request)
    ;   format("Status: 403~n"),
        format("Content-type: text/plain~n~n"),
        format("Forbidden: this view needs its token (the URL printed at \c
                the start of the session)~n")
    ).

route_('/', _, _, _) :-
    !,
    module_property(view_server, file(F)),
    file_directory_name(F, Dir),
    directory_file_path(Dir, 'view_page.html', Page),
    read_file_to_string(Page, HTML, [encoding(utf8)]),
    format("Content-type: text/html; charset=UTF-8~n~n"),
    format("~s", [HTML]).
route_('/stop', Hub, _, Request) :-
    !,
    (   memberchk(method(post), Request)
    ->  page_stop_(Hub)
    ;   format("Status: 405~n"),
        format("Allow: POST~n"),
        format("Content-type: text/plain~n~n"),
        format("Stop is a POST~n")
    ).
route_('/state.json', Hub, _, _) :-
    !,
    view_snapshot(view(_, _, _, Hub), Snap),
    format("Content-type: application/json; charset=UTF-8~n~n"),
    json_write_dict(current_output, Snap, [width(0)]).
route_('/ws', Hub, Cmds, Request) :-
    !,
    http_upgrade_to_websocket(view_server:client_start_(Hub, Cmds),
                              [guarded(false)], Request).
route_(_, _, _, _) :-
    format("Status: 404~n"),
    format("Content-type: text/plain~n~n"),
    format("Not found~n").

% The Stop button: the stop action at once, in this worker.
page_stop_(Hub) :-
    (   with_mutex(view_server, stop_action_(Hub, Stop))
    ->  catch(Stop, E, true),
        (   var(E)
        ->  format("Content-type: text/plain~n~n"),
            format("STOP sent~n")
        ;   error_text_(E, Text),
            format("Status: 503~n"),
            format("Content-type: text/plain~n~n"),
            format("STOP not sent: ~s~n", [Text])
        )
    ;   format("Status: 503~n"),
        format("Content-type: text/plain~n~n"),
        format("STOP not sent: this view has no robot~n")
    ).

error_text_(E, Text) :-
    (   catch(message_codes_(E, Text0), _, fail)
    ->  Text = Text0
    ;   format(codes(Text), "~q", [E])
    ).

message_codes_(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Text),
                   print_message_lines(current_output, '', Lines)).

% Each client gets its own thread (the HTTP worker is freed) and queue;
% the hub sends it JSON texts.
client_start_(Hub, Cmds, WS) :-
    thread_create(client_(Hub, Cmds, WS), _, [detached(true)]).

client_(Hub, Cmds, WS) :-
    message_queue_create(Q),
    thread_send_message(Hub, join(Q)),
    thread_self(Me),
    thread_create(client_reader_(Hub, Cmds, WS, Q), Reader, []),
    catch(client_loop_(WS, Q), _, true),
    thread_send_message(Hub, leave(Q)),
    catch(ws_close(WS, 1000, "bye"), _, true),
    catch(thread_join(Reader, _), _, true),
    message_queue_destroy(Q),
    _ = Me.

client_loop_(WS, Q) :-
    thread_get_message(Q, Msg),
    (   Msg = send(Text)
    ->  ws_send(WS, text(Text)),
        client_loop_(WS, Q)
    ;   true                            % stop or closed
    ).

% The page sends {"frames": Bool} (its feature-frames box: the frames
% are drawn on demand) and, with --view-commands, {"command": Line}; a
% close, or a broken connection, ends the client.
client_reader_(Hub, Cmds, WS, Q) :-
    catch(ws_receive(WS, M), _, M = _{opcode:close}),
    (   get_dict(opcode, M, close)
    ->  thread_send_message(Q, closed)
    ;   (   get_dict(data, M, Text),
            catch(atom_json_dict(Text, D, []), _, fail)
        ->  page_message_(D, Hub, Cmds)
        ;   true
        ),
        client_reader_(Hub, Cmds, WS, Q)
    ).

% {"frames": Bool}: the feature frames; {"command": Line}: a line for
% the session (only with commands(Queue), --view-commands).
page_message_(D, Hub, Cmds) :-
    (   get_dict(frames, D, B),
        memberchk(B-F, [true-true, false-false])
    ->  thread_send_message(Hub, post(frames(F), 0))
    ;   get_dict(command, D, Line0),
        string(Line0),
        Cmds \== none
    ->  thread_send_message(Cmds, page(Line0))  % whole: view_input.pl
    ;   true
    ).

% ----------------------------------------------------------------------
% The hub: the view's state, threaded through its loop.

% model(World, Gripper, Ghosts, Dry, Shots, Library, Lines, NLines,
%       Seq, Posted): Shots the cameras' last pictures, Camera-Objects;
% Posted posted(Time, Cause, WorldTime): when the last change was sent,
% its event's name, and when the last world model was;
% Lines the transcript, newest first, at most max_lines_.
hub_(Hub, Area, Title, Cmds) :-
    M0 = model(none, 0, [], none, [], "", [], 0, 0, 0),
    (   Cmds == none
    ->  On = false
    ;   On = true
    ),
    hub_loop_(Hub, cfg(Area, Title, On), M0, [], none, live(0, none)).

max_lines_(2000).

% The shortest time between two arms of the joint stream, seconds.
live_interval_(0.05).

% Live is live(Sent, Pending): when the last arm of the joint stream was
% sent, and the sample not yet drawn (none, or Joints-Gripper).  While
% one is pending the hub waits no longer than its turn.
hub_loop_(Hub, Cfg, M0, Clients, Cam, Live0) :-
    next_message_(Hub, Live0, Msg),
    (   Msg == stop
    ->  forall(member(Q, Clients), catch(thread_send_message(Q, stop), _,
                                         true)),
        message_queue_destroy(Hub)
    ;   Msg == live_due
    ->  live_send_(Cfg, M0, Clients, Live0, Live),
        hub_loop_(Hub, Cfg, M0, Clients, Cam, Live)
    ;   Msg = join(Q)
    ->  catch(( full_json_(Cfg, M0, Full),
                thread_send_message(Q, send(Full)),
                lines_json_(M0, all, LJ),
                thread_send_message(Q, send(LJ)) ), E,
              print_message(warning, E)),
        hub_loop_(Hub, Cfg, M0, [Q|Clients], Cam, Live0)
    ;   Msg = leave(Q)
    ->  exclude(==(Q), Clients, Clients1),
        hub_loop_(Hub, Cfg, M0, Clients1, Cam, Live0)
    ;   Msg = state(R)
    ->  catch(snapshot_(Cfg, M0, Snap), E,
              ( print_message(warning, E), Snap = _{kind:error} )),
        thread_send_message(R, state(Snap)),
        hub_loop_(Hub, Cfg, M0, Clients, Cam, Live0)
    ;   Msg = post(Event, T)
    ->  post_(Event, T, M0, M1, Cam, Cam1, ch(false, 0, false, none), Ch1),
        drain_posts_(Event, Hub, M1, M, Cam1, Cam2, Ch1, Ch),
        catch(broadcast_(Ch, Cfg, M, Clients), E,
              print_message(warning, E)),     % the hub goes on
        live_after_(Ch, Live0, Live1),
        (   Live1 = live(_, P),
            P \== none,
            \+ live_wait_(Live1, _)            % its turn: at once
        ->  live_send_(Cfg, M, Clients, Live1, Live)
        ;   Live = Live1
        ),
        hub_loop_(Hub, Cfg, M, Clients, Cam2, Live)
    ;   hub_loop_(Hub, Cfg, M0, Clients, Cam, Live0)
    ).

% The next message, or live_due when a pending sample's turn has come.
next_message_(Hub, Live, Msg) :-
    (   live_wait_(Live, Wait)
    ->  (   thread_get_message(Hub, Msg0, [timeout(Wait)])
        ->  Msg = Msg0
        ;   Msg = live_due
        )
    ;   Live = live(_, none)
    ->  thread_get_message(Hub, Msg)
    ;   Msg = live_due
    ).

% Wait: how long a pending sample still has to wait (> 0), or fails.
live_wait_(live(Sent, P), Wait) :-
    P \== none,
    live_interval_(I),
    get_time(Now),
    Wait is Sent + I - Now,
    Wait > 0.

% A new world model's arm supersedes the samples of the stream; else
% the last sample is the one pending.
live_after_(ch(_, _, Arm, LJ), live(Sent, P0), live(Sent, P)) :-
    (   Arm == true
    ->  P = none
    ;   LJ == none
    ->  P = P0
    ;   P = LJ
    ).

live_send_(Cfg, M, Clients, live(Sent, P), Live) :-
    (   P = J-_,
        catch(arm_json_(Cfg, M, [joints(J)], AT), E,
              ( print_message(warning, E), fail ))
    ->  forall(member(Q, Clients), thread_send_message(Q, send(AT))),
        get_time(Now),
        Live = live(Now, none)
    ;   Live = live(Sent, none)
    ).

% Events that came while the last change was drawn are taken together
% and drawn once, but never past a planned/1 or a dry/2: the planned
% poses are drawn before the command's first line can be sent.
drain_posts_(Last, Hub, M0, M, Cam0, Cam, Ch0, Ch) :-
    (   \+ memberchk(Last, [planned(_), dry(_, _)]),
        thread_get_message(Hub, post(Event, T), [timeout(0)])
    ->  post_(Event, T, M0, M1, Cam0, Cam1, Ch0, Ch1),
        drain_posts_(Event, Hub, M1, M, Cam1, Cam, Ch1, Ch)
    ;   M = M0, Cam = Cam0, Ch = Ch0
    ).

% ch(Views, NewLines, Arm, Live): whether the drawing changed, how many
% lines came, whether a new world model did (the arm is sent ahead),
% the last sample of the joint stream (none or Joints-Gripper).
post_(live_joints(J, G, _), _, M, M, Cam, Cam, ch(V, L, A, _),
      ch(V, L, A, J-G)) :-
    !.
post_(Event, T, M0, M, Cam0, Cam, ch(V0, L0, A0, LJ), ch(V, L, A, LJ)) :-
    catch(update_(Event, T, M0, M1, Cam0, Cam, Change), E,
          ( print_message(warning, E), M1 = M0, Cam = Cam0,
            Change = none )),
    (   Change == none
    ->  M = M1, V = V0, L = L0, A = A0
    ;   functor(Event, Cause, _),          % what the page is told of
        (   Cause == world
        ->  A = true
        ;   A = A0
        ),
        arg(10, M0, P0),
        posted_(P0, _, _, WT0),
        (   Cause == world
        ->  WT = T
        ;   WT = WT0
        ),
        model_posted_(M1, posted(T, Cause, WT), M),
        (   Change = lines(N)
        ->  V = V0, L is L0 + N
        ;   V = true, L = L0
        )
    ).

% The model with its 10th argument, when its change was posted, set.
% (It was append(Front, [_], Args) on the model's arguments, which left
% a choice point at each event: the hub's loop was no longer a loop but
% a recursion whose stacks grew with each event and kept every model
% before it alive, so that garbage collection and stack shifts in the
% middle of a drawing grew with the session's age: 20-40 ms of CPU for
% a drawing of 3 ms.)
model_posted_(model(W, G, Gh, D, Sh, Lib, Ls, NL, Seq, _), P,
              model(W, G, Gh, D, Sh, Lib, Ls, NL, Seq, P)).

% A new world model's arm first (a small message: the page moves the
% arm at once), then the drawing (planned poses before the line that
% follows them), then the new lines.
broadcast_(ch(Views, NL, Arm, _), Cfg, M, Clients) :-
    (   Arm == true,
        arm_json_(Cfg, M, [], AT)
    ->  forall(member(Q, Clients), thread_send_message(Q, send(AT)))
    ;   true
    ),
    (   Views == true
    ->  full_json_(Cfg, M, Text),
        forall(member(Q, Clients), thread_send_message(Q, send(Text)))
    ;   true
    ),
    (   NL > 0
    ->  lines_json_(M, NL, LT),
        forall(member(Q, Clients), thread_send_message(Q, send(LT)))
    ;   true
    ).

% update_(+Event, +Time, +M0, -M, +Cam0, -Cam, -Change)
% The planned poses the arm has reached are no longer ghosts.
update_(world(W, G), T, M0, M, C, C, Change) :-
    !,
    M0 = model(W0, G0, Gh0, D0, Sh, Lib, Ls, NL, Seq0, _),
    (   W0 == W, G0 == G, D0 == none
    ->  M = M0, Change = none              % nothing new (keep after run)
    ;   world_joints(W, J),
        exclude([pose(J1, _)]>>same_joints_(J1, J), Gh0, Gh),
        Seq is Seq0 + 1,
        M = model(W, G, Gh, none, Sh, Lib, Ls, NL, Seq, T),
        Change = views
    ).
update_(planned(Poses), T, M0, M, C, C, views) :-
    !,
    M0 = model(W, G, Gh0, D, Sh, Lib, Ls, NL, Seq0, _),
    append(Gh0, Poses, Gh),
    Seq is Seq0 + 1,
    M = model(W, G, Gh, D, Sh, Lib, Ls, NL, Seq, T).
update_(planned_clear, T, M0, M, C, C, Change) :-
    !,
    M0 = model(W, G, Gh0, D, Sh, Lib, Ls, NL, Seq0, _),
    (   Gh0 == []
    ->  M = M0, Change = none
    ;   Seq is Seq0 + 1,
        M = model(W, G, [], D, Sh, Lib, Ls, NL, Seq, T),
        Change = views
    ).
update_(dry(DW, DG), T, M0, M, C, C, views) :-
    !,
    M0 = model(W, G, Gh, _, Sh, Lib, Ls, NL, Seq0, _),
    Seq is Seq0 + 1,
    M = model(W, G, Gh, DW-DG, Sh, Lib, Ls, NL, Seq, T).
update_(frames(F), _, M, M, C, C, Change) :-
    !,
    (   nb_current(view_frames, F)
    ->  Change = none
    ;   nb_setval(view_frames, F),          % the hub thread's own flag
        Change = views
    ).
update_(library(Text), T, M0, M, C, C, Change) :-
    !,
    M0 = model(W, G, Gh, D, Sh, Lib0, Ls, NL, Seq0, _),
    (   Lib0 == Text
    ->  M = M0, Change = none
    ;   Seq is Seq0 + 1,
        M = model(W, G, Gh, D, Sh, Text, Ls, NL, Seq, T),
        Change = views
    ).
update_(line(_, Text), T, M0, M, C, C, lines(N)) :-
    !,
    split_string(Text, "\n", "", Lines),
    length(Lines, N),
    add_lines_(Lines, T, M0, M).
update_(prompt(Prompt, Line), T, M0, M, C, C, lines(1)) :-
    !,
    format(string(Text), "~w~s", [Prompt, Line]),
    add_lines_([Text], T, M0, M).
% The vision consultation's device lines (world_vision.pl): a camera's
% label starts a picture, each object line is one blob of it.
update_(io(Label, _), _, M, M, _, Cam, none) :-
    atom(Label),
    atom_concat('camera ', Rest, Label),
    atomic_list_concat([CamA|_], ' ', Rest),
    atom_number(CamA, Cam),
    !.
update_(io('number of objects', _), T, M0, M, Cam, Cam, views) :-
    integer(Cam),
    !,
    set_shot_(Cam, [], T, M0, M).
update_(io(object, Line), T, M0, M, Cam, Cam, views) :-
    integer(Cam),
    atom_string(Line, LS),
    vision_object_line(O, LS),
    !,
    M0 = model(_, _, _, _, Sh, _, _, _, _, _),
    (   memberchk(Cam-Os0, Sh) -> true ; Os0 = [] ),
    append(Os0, [O], Os),
    set_shot_(Cam, Os, T, M0, M).
update_(_, _, M, M, C, C, none).

% The arm is at a planned pose: its joints within 1e-6 degrees of the
% pose's (a straight line's end comes back from the controller's reply,
% not the very floats planned).
same_joints_(J1, J2) :-
    maplist([A, B]>>(abs(A - B) < 1.0e-6), J1, J2).

% The transcript keeps the last max_lines_/1 lines, newest first.
add_lines_(New, T, M0, M) :-
    M0 = model(W, G, Gh, D, Sh, Lib, Ls0, NL0, Seq, _),
    reverse(New, Rev),
    append(Rev, Ls0, Ls1),
    length(New, N),
    NL1 is NL0 + N,
    max_lines_(Max),
    (   NL1 > Max
    ->  length(Ls, Max),
        append(Ls, _, Ls1),
        NL = Max
    ;   Ls = Ls1,
        NL = NL1
    ),
    M = model(W, G, Gh, D, Sh, Lib, Ls, NL, Seq, T).

set_shot_(Cam, Os, T, M0, M) :-
    M0 = model(W, G, Gh, D, Sh0, Lib, Ls, NL, Seq0, _),
    exclude([C-_]>>(C == Cam), Sh0, Sh1),
    msort([Cam-Os|Sh1], Sh),
    Seq is Seq0 + 1,
    M = model(W, G, Gh, D, Sh, Lib, Ls, NL, Seq, T).

% ----------------------------------------------------------------------
% What is sent

snapshot_(cfg(Area, Title, CmdsOn), M, Snap) :-
    M = model(W, G, Gh, D, Sh, Lib, _, NL, Seq, Posted),
    svg_opts_(Area, G, Gh, Opts),
    (   W == none
    ->  Views = "", Graph = "", Cams = []
    ;   frames_(Frames),
        view_svg(W, [features(Frames)|Opts], Views),
        view_graph_svg(W, Graph),
        findall(_{camera:C, svg:S},
                ( member(C-Os, Sh),
                  catch(view_camera_svg(W, shot(C, Os), S), _, fail) ),
                Cams)
    ),
    (   D = DW-DG
    ->  svg_opts_(Area, DG, [], DOpts),
        frames_(Frames2),
        view_svg(DW, [features(Frames2)|DOpts], DryViews)
    ;   DryViews = ""
    ),
    posted_(Posted, PT, Cause, WT),
    Snap = _{kind:state, seq:Seq, posted:PT, cause:Cause, world_posted:WT,
             title:Title, commands:CmdsOn,
             views:Views, graph:Graph, cameras:Cams, dry:DryViews,
             library:Lib, lines:NL}.

% Whether a page asked for the feature frames (hub-thread global: the
% page's box, not session state).
frames_(F) :-
    (   nb_current(view_frames, F0)
    ->  F = F0
    ;   F = false
    ).

svg_opts_(Area, G, Ghosts, Opts) :-
    (   Area == none
    ->  O1 = []
    ;   O1 = [table(Area)]
    ),
    (   number(G)
    ->  O2 = [gripper(G)|O1]
    ;   O2 = O1
    ),
    Opts = [ghosts(Ghosts)|O2].

% The arm of the world model drawn, or (Opts [joints(J)]) of a sample of
% the joint stream: live true.
arm_json_(cfg(Area, _, _), M, Opts, Text) :-
    M = model(W, _, _, _, _, _, _, _, Seq, Posted),
    W \== none,
    Area \== none,
    view_arm_update(W, [table(Area)|Opts], arm(Data, Top, Side)),
    posted_(Posted, PT, _, WT),
    (   Opts == []
    ->  Live = false
    ;   Live = true
    ),
    with_output_to(string(Text),
                   json_write_dict(current_output,
                                   _{kind:arm, seq:Seq, posted:PT,
                                     world_posted:WT, live:Live, data:Data,
                                     top:Top, side:Side},
                                   [width(0)])).

% When the event that changed the view was sent, its name, and when the
% last world model was sent.
posted_(posted(T, Cause, WT), T, Cause, WT) :- !.
posted_(T, T, none, 0).

full_json_(Cfg, M, Text) :-
    snapshot_(Cfg, M, Snap),
    with_output_to(string(Text), json_write_dict(current_output, Snap,
                                                 [width(0)])).

lines_json_(model(_, _, _, _, _, _, Ls, NL, Seq, Posted0), Which, Text) :-
    posted_(Posted0, Posted, _, _),
    (   Which == all
    ->  reverse(Ls, Lines),
        Kind = all
    ;   length(New, Which),
        append(New, _, Ls)
    ->  reverse(New, Lines),
        Kind = new
    ;   reverse(Ls, Lines),
        Kind = new
    ),
    with_output_to(string(Text),
                   json_write_dict(current_output,
                                   _{kind:lines, which:Kind, seq:Seq,
                                     posted:Posted, count:NL, lines:Lines},
                                   [width(0)])).

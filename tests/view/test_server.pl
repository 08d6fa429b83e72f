/*  The cell view's server (prolog/view/view_server.pl): the token, the
    loopback address, and the view following a session on the simulated
    cell through the taps of the composition root; the picture keyword;
    the launcher's --view and --no-view.
*/
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/world/cell', [cell_load/2, cell_world/2]).
:- use_module('../../prolog/tasks/executor', [cell_state/4]).
:- use_module('../../prolog/view/view_server').
:- use_module('../../prolog/view/state_events').
:- use_module('../../prolog/view/view_picture').
:- use_module(view_cell).
:- use_module(library(plunit)).
:- use_module(library(http/http_open)).
:- use_module(library(http/websocket)).
:- use_module(library(http/json)).
:- use_module(library(socket)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(sgml)).
:- use_module(library(xpath)).
:- use_module(library(lists)).
:- use_module(library(apply)).

status_(URL, Code) :-
    catch(( http_open(URL, In, [status_code(Code)]), close(In) ), E,
          ( print_message(error, E), Code = error )).

get_(URL, Text) :-
    setup_call_cleanup(http_open(URL, In, []),
                       read_string(In, _, Text),
                       close(In)).

base_(V, Base) :-
    view_address(V, H, P),
    format(atom(Base), "http://~w:~w", [H, P]).

token_(V, T) :-
    view_url(V, U),
    atomic_list_concat([_, T], '?token=', U).

% The machine's addresses other than 127.0.0.1: those `hostname -I`
% gives, and 127.0.0.2 (the rest of the loopback network, which a server
% bound to 127.0.0.1 does not answer either).
other_addresses_(As) :-
    catch(( process_create(path(hostname), ['-I'], [stdout(pipe(O))]),
            read_string(O, _, S), close(O) ), _, S = ""),
    split_string(S, " \n", " \n", Ws0),
    exclude(==(""), Ws0, Ws),
    exclude([W]>>sub_string(W, _, _, _, ":"), Ws, V4),   % IPv4 only
    append(V4, ["127.0.0.2"], As0),
    exclude(==("127.0.0.1"), As0, As).

refused_(Addr, Port) :-
    atom_string(A, Addr),
    catch(( tcp_connect(A:Port, S, []), close(S), fail ), _, true).

:- dynamic view_/1, live_/1.

http_setup_ :-
    view_start([], V),
    assertz(view_(V)).
http_cleanup_ :-
    forall(retract(view_(V)), view_stop(V)).

:- begin_tests(view_http, [ setup(http_setup_), cleanup(http_cleanup_) ]).

test(the_page_with_the_token, [true(sub_string(Text, _, _, _,
                                               "TSKMSTR cell view"))]) :-
    view_(V),
    view_url(V, URL),
    get_(URL, Text).

test(no_token_is_403, [Code == 403]) :-
    view_(V),
    base_(V, B), atom_concat(B, '/', U),
    status_(U, Code).

test(wrong_token_is_403, [Code == 403]) :-
    view_(V),
    base_(V, B), format(atom(U), "~w/?token=0123456789abcdef", [B]),
    status_(U, Code).

test(every_path_needs_the_token,
     [forall(member(Path, ['/state.json', '/ws', '/nothing'])),
      Code == 403]) :-
    view_(V),
    base_(V, B), atom_concat(B, Path, U),
    status_(U, Code).

test(state_json_with_the_token, [Kind == "state"]) :-
    view_(V),
    base_(V, B), token_(V, T),
    format(atom(U), "~w/state.json?token=~w", [B, T]),
    get_(U, Text),
    atom_json_dict(Text, D, []),
    Kind = D.kind.

test(unknown_path_with_the_token, [Code == 404]) :-
    view_(V),
    base_(V, B), token_(V, T),
    format(atom(U), "~w/nothing?token=~w", [B, T]),
    status_(U, Code).

test(tokens_differ) :-
    view_(V),
    view_start([], V2),
    call_cleanup(( token_(V, T1), token_(V2, T2) ), view_stop(V2)),
    T1 \== T2,
    atom_length(T1, 32).

test(bound_to_loopback_only) :-
    view_(V),
    view_address(V, Host, Port),
    Host == '127.0.0.1',
    other_addresses_(As),
    As \== [],
    forall(member(A, As), assertion(refused_(A, Port))),
    tcp_connect('127.0.0.1':Port, S, []),      % and there it answers
    close(S).

test(a_given_port) :-
    tcp_socket(S0), tcp_bind(S0, '127.0.0.1':P), tcp_close_socket(S0),
    view_start([port(P)], V2),
    call_cleanup(view_address(V2, _, P2), view_stop(V2)),
    P2 == P.

test(port_taken, [error(_)]) :-
    view_(V),
    view_address(V, _, P),
    view_start([port(P)], _).

test(bad_port, [error(type_error(nonneg, -3))]) :-
    view_start([port(-3)], _).

% The transcript is the dialogue's line/2 and prompt/2 events (its
% subscribers), as on the terminal: both channels, a said text of two
% lines as two lines.
test(the_dialogues_lines_are_the_transcript) :-
    view_start([], V2),
    view_subscriber(V2, Sub),
    open_string("find the plate.\n", In),
    open_null_stream(Null),
    dialogue_open([in(In), out(Null), mode(batch), subscribers([Sub])], D),
    dialogue_read_command(D, "> ", _),
    dialogue_note(D, "Syntax : ok", []),
    dialogue_say(D, "T6 = a~nOk", []),
    view_ws_client(V2, Q, WS, Th),
    call_cleanup(drain_(Q, Ms),
                 ( view_ws_close(WS, Q, Th), view_stop(V2) )),
    member(msg(_, M), Ms), get_dict(kind, M, "lines"), !,
    get_dict(lines, M, Ls),
    assertion(Ls == ["> find the plate.", "    * Syntax : ok", "T6 = a",
                     "Ok"]).

:- end_tests(view_http).

% The hub's loop runs in constant space: taking an event leaves no
% choice point (one did, at each event, and the hub's stacks grew with
% the session: garbage collection and stack shifts inside a drawing
% took its 3 ms of CPU to 20-40 ms).
:- begin_tests(view_hub).

test(taking_an_event_leaves_no_choice_point) :-
    cell_load(tskmstr(cells/demo), C),
    cell_world(C, W),
    M0 = model(none, 0, [], none, [], "", [], 0, 0, 0),
    Ch0 = ch(false, 0, false, none),
    forall(member(E, [ world(W, 0), planned([]), planned_clear,
                       library("none"), line(command, "Ok"),
                       prompt("> ", "help"), io(object, "x"),
                       live_joints([0, 0, 0, 0, 0, 0], 0, stream)
                     ]),
           ( call_cleanup(view_server:post_(E, 1.0, M0, M, none, _, Ch0,
                                              _),
                          Det = true),
             assertion(Det == true),
             assertion(M = model(_, _, _, _, _, _, _, _, _, _))
           )).

:- end_tests(view_hub).



% Wait (at most 10 s) for a message that satisfies Cond.
ws_wait_(Q, Cond) :-
    (   thread_get_message(Q, msg(_, M), [timeout(10)])
    ->  (   call(Cond, M)
        ->  true
        ;   ws_wait_(Q, Cond)
        )
    ;   fail
    ).

drain_(Q, Ms) :-
    (   thread_get_message(Q, M, [timeout(0.5)])
    ->  Ms = [M|Rest],
        drain_(Q, Rest)
    ;   Ms = []
    ).

svg_dom_(SVG, DOM) :-
    setup_call_cleanup(open_string(SVG, In),
                       load_structure(In, DOM, [dialect(xml), space(remove)]),
                       close(In)).

arm_data_(SVG, Data) :-
    svg_dom_(SVG, DOM),
    xpath_chk(DOM, //polyline(@id='top-arm'), A),
    xpath_chk(A, /self(@'data-points'), D),
    atom_string(D, Data).

arm_end_(SVG, X-Y-Z) :-
    svg_dom_(SVG, DOM),
    xpath_chk(DOM, //polyline(@id='top-arm'), A),
    xpath_chk(A, /self(@'data-points'), Pts),
    split_string(Pts, ";", ";", Ss0),
    exclude(==(""), Ss0, Ss),
    last(Ss, L),
    split_string(L, ",", "", XYZ),
    maplist(number_string, [X, Y, Z], XYZ).

% One view and one simulated cell for the unit (tests/view/view_cell.pl);
% each test a session from the cell's first state.
:- begin_tests(view_live, [ setup(( view_cell_open(L), assertz(live_(L)) )),
                            cleanup(forall(retract(live_(L)),
                                           view_cell_close(L))) ]).

test(the_view_follows_a_motion_to_the_disk) :-
    live_(L),
    L = live(V, Sv, S0, _, D),
    view_ws_client(V, Q, WS, Th),
    call_cleanup(
        ( session_new(D, Sv, [state(S0)], Se0),
          session_line("move the gripper to the grasp_point on the disk.",
                       Se0, Se1, _),
          view_snapshot(V, _),
          drain_(Q, Ms)
        ),
        view_ws_close(WS, Q, Th)),
    % The first message is the state at connection, then the changes.
    Ms = [msg(_, First)|_],
    assertion(get_dict(kind, First, "state")),
    % the disk was found by vision and shown before the motion ...
    first_msg_(Ms, [M]>>( get_dict(kind, M, "state"),
                          get_dict(views, M, Vs),
                          sub_string(Vs, _, _, _, "id=\"top-part-disk\"") ),
               IDisk),
    % ... the planned pose shown as a ghost before the line was sent ...
    first_msg_(Ms, [M]>>( get_dict(kind, M, "state"),
                          get_dict(views, M, Vs),
                          sub_string(Vs, _, _, _, "class=\"ghost\"") ),
               IGhost),
    first_msg_(Ms, [M]>>( get_dict(kind, M, "lines"),
                          get_dict(lines, M, Ls),
                          member(Line, Ls),
                          sub_string(Line, _, _, _, "<move command>") ),
               ISent),
    assertion(IDisk < ISent),
    assertion(IGhost < ISent),
    % ... and the last state has the arm at the disk's grasp point, no
    % ghost left.
    include([msg(_, M)]>>get_dict(kind, M, "state"), Ms, States),
    last(States, msg(_, Last)),
    get_dict(views, Last, LastViews),
    assertion(\+ sub_string(LastViews, _, _, _, "class=\"ghost\"")),
    arm_end_(LastViews, X-Y-Z),
    session_state(Se1, S1),
    cell_state(S1, W1, _, _),
    world_location(W1, node(grasp_point, disk), ht(_, _, _, v(GX, GY, GZ))),
    assertion(abs(X - GX) + abs(Y - GY) + abs(Z - GZ) < 0.5),
    get_dict(views, First, FirstViews),
    arm_end_(FirstViews, X0-Y0-_),
    assertion(abs(X - X0) + abs(Y - Y0) > 10),
    % the arm's message came ahead of the last drawing, the same arm
    first_msg_(Ms, [M]>>get_dict(kind, M, "arm"), _),
    include([msg(_, M)]>>get_dict(kind, M, "arm"), Ms, Arms),
    last(Arms, msg(_, LastArm)),
    once(arm_data_(LastViews, LD)),
    assertion(get_dict(data, LastArm, LD)),
    % the camera that saw the disk, its blob named
    get_dict(cameras, Last, Cams),
    member(C, Cams), get_dict(camera, C, 2), !,
    get_dict(svg, C, CSVG),
    assertion(sub_string(CSVG, _, _, _, "data-name=\"DISK\"")).

% The index of the first message that satisfies Cond.
first_msg_(Ms, Cond, I) :-
    nth1(I, Ms, msg(_, M)),
    call(Cond, M),
    !.

% The executable dialogue of figures 5.2 to 5.10, followed live: the
% disk held after the affix (drawn in the gripper, the graph's arc
% fixed), carried up 10 inches, and left on the safe_place, unfixed.
test(the_view_follows_figures_5_2_to_5_10) :-
    live_(L),
    L = live(V, Sv, S0, _, D),
    read_file_to_string('tests/dialogues/executable.txt', Script, []),
    split_string(Script, "\n", " ", Lines0),
    exclude([Ln]>>( Ln == "" ; sub_string(Ln, 0, 1, _, "%") ; Ln == "exit" ),
            Lines0, Lines),
    session_new(D, Sv, [state(S0)], Se0),
    foldl(line_view_(V), Lines, Se0-[], _-Views0),
    reverse(Views0, Views),
    memberchk("affix the gripper to the grasp_point."-SA, Views),
    part_attr_(SA.views, disk, class, 'part held'),
    assertion(sub_string(SA.graph, _, _, _,
                         "data-from=\"gripper\" data-to=\"disk.grasp_point\" \c
                          data-flags=\"fixed")),
    part_attr_(SA.views, disk, 'data-z', Z0),
    memberchk("move the disk up 10 inches."-SU, Views),
    part_attr_(SU.views, disk, 'data-z', Z1),
    assertion(abs(Z1 - Z0 - 254) < 0.5),
    last(Views, _-SL),
    part_attr_(SL.views, disk, class, part),
    assertion(\+ sub_string(SL.graph, _, _, _,
                            "data-from=\"gripper\" data-to=\"disk.grasp_point\" \c
                             data-flags=\"fixed")).

line_view_(V, Line, S0-Vs, S-[Line-Snap|Vs]) :-
    session_line(Line, S0, S, _),
    view_snapshot(V, Snap).

part_attr_(SVG, Part, Attr, Value) :-
    svg_dom_(SVG, DOM),
    atom_concat('top-part-', Part, Id),
    xpath_chk(DOM, //g(@id=Id), G),
    xpath_chk(G, /self(@Attr), A),
    (   atom_number(A, N)
    ->  Value = N
    ;   Value = A
    ).

test(undo_brings_the_view_back) :-
    live_(L),
    L = live(V, Sv, S0, _, D),
    session_new(D, Sv, [state(S0)], Se0),
    view_snapshot(V, _),
    session_line("move the gripper to the grasp_point on the disk.",
                 Se0, Se1, _),
    view_snapshot(V, Snap1),
    once(session_line("undo", Se1, _, _)),
    view_snapshot(V, Snap2),
    once(arm_end_(Snap1.views, X1-Y1-_)),
    once(arm_end_(Snap2.views, X2-Y2-_)),
    cell_state(S0, W0, _, _),
    world_location(W0, node(gripper, gripper), ht(_, _, _, v(X0, Y0, _))),
    assertion(abs(X1 - X0) + abs(Y1 - Y0) > 10),
    assertion(abs(X2 - X0) + abs(Y2 - Y0) < 0.5).

test(the_transcript_has_both_channels) :-
    live_(L),
    L = live(V, Sv, S0, _, D),
    session_new(D, Sv, [state(S0)], Se0),
    session_line("find the plate.", Se0, _, _),
    view_ws_client(V, Q, WS, Th),
    call_cleanup(drain_(Q, Ms), view_ws_close(WS, Q, Th)),
    member(msg(_, M), Ms),
    get_dict(kind, M, "lines"), get_dict(which, M, "all"), !,
    get_dict(lines, M, Ls),
    assertion(( member(S, Ls),
                sub_string(S, _, _, _, "    * Imperative Command: find") )),
    assertion(( member(S2, Ls), sub_string(S2, 0, _, _, "Ok") )).

% `picture FILE` typed in a session of the cell; File a new file with
% extension Ext.
picture_typed_(Ext, File) :-
    live_(L),
    L = live(_, Sv, S0, _, D),
    session_new(D, Sv, [state(S0)], Se0),
    tmp_file(picture, F0), file_name_extension(F0, Ext, File),
    format(string(Line), "picture ~w", [File]),
    session_line(Line, Se0, _, _).

test(picture_keyword_writes_the_views) :-
    picture_typed_(svg, F),
    call_cleanup(load_xml(F, DOM, [space(remove)]), delete_file(F)),
    xpath_chk(DOM, //g(@id='top-part-plate'), _),
    xpath_chk(DOM, //polyline(@id='side-arm'), _).

test(picture_png, [condition(view_png_converter(_))]) :-
    picture_typed_(png, F),
    call_cleanup(( open(F, read, In, [type(binary)]),
                   length(Magic, 4), maplist(get_byte(In), Magic),
                   close(In) ),
                 delete_file(F)),
    Magic == [0x89, 0x50, 0x4E, 0x47].

test(picture_of_another_kind_is_refused,
     [error(domain_error(picture_file, 'x.gif'))]) :-
    live_(L),
    L = live(_, _, S0, _, _),
    cell_state(S0, W, _, G),
    view_picture_file('x.gif', W, G, []).

test(feature_frames_on_demand) :-
    live_(L),
    L = live(V, _, _, _, _),
    view_snapshot(V, S0),
    assertion(\+ sub_string(S0.views, _, _, _, "class=\"frame\"")),
    view_ws_client(V, Q, WS, Th),
    call_cleanup(
        ( ws_send(WS, text("{\"frames\": true}")),
          ws_wait_(Q, [M]>>( get_dict(kind, M, "state"),
                             get_dict(views, M, Vs),
                             sub_string(Vs, _, _, _, "class=\"frame\"") )),
          view_snapshot(V, S1),
          ws_send(WS, text("{\"frames\": false}")),
          ws_wait_(Q, [M]>>( get_dict(kind, M, "state"),
                             get_dict(views, M, Vs),
                             \+ sub_string(Vs, _, _, _, "class=\"frame\"") ))
        ),
        view_ws_close(WS, Q, Th)),
    assertion(sub_string(S1.views, _, _, _, "class=\"frame\"")),
    view_snapshot(V, S2),
    assertion(\+ sub_string(S2.views, _, _, _, "class=\"frame\"")).

% Teach mode: each step of the dry run is shown (the page's dry-run
% panel), and `picture` draws the dry-run world, not the real one.
test(teach_mode_dry_run_and_its_picture) :-
    live_(L),
    L = live(V, Sv, S0, _, _),
    tmp_file(picture, F0), atom_concat(F0, '.svg', F),
    format(string(Script),
           "y\ny\ny\ny\nopen the gripper.\n\c
            move the gripper onto the head of bolt1.\npicture ~w\n\c
            end\nn\n", [F]),
    open_string(Script, In),
    open_null_stream(Null),
    dialogue_open([in(In), out(Null), mode(batch)], D),
    session_new(D, Sv, [state(S0)], Se0),
    session_line("grasp the head of bolt1.", Se0, _, _),
    view_snapshot(V, Snap),
    cell_state(S0, W0, _, _),
    world_location(W0, node(head, bolt1), ht(_, _, _, v(HX, HY, HZ))),
    assertion(Snap.dry \== ""),
    once(arm_end_(Snap.dry, DX-DY-DZ)),
    assertion(abs(DX - HX) + abs(DY - HY) + abs(DZ - HZ) < 0.5),
    call_cleanup(read_file_to_string(F, Pic, []), delete_file(F)),
    once(arm_end_(Pic, PX-PY-PZ)),
    assertion(abs(PX - HX) + abs(PY - HY) + abs(PZ - HZ) < 0.5),
    % the real arm has not moved
    once(arm_end_(Snap.views, RX-RY-_)),
    world_location(W0, node(gripper, gripper), ht(_, _, _, v(GX, GY, _))),
    assertion(abs(RX - GX) + abs(RY - GY) < 0.5).

test(the_library_listing_is_shown) :-
    live_(L),
    L = live(V, _, _, _, _),
    view_subscriber(V, Sub),
    state_observer([Sub], O),
    task_library_empty_(Lib),
    call(O, Lib),
    view_snapshot(V, Snap),
    string(Snap.library).

:- end_tests(view_live).

task_library_empty_(Lib) :-
    task_library:task_library_empty(Lib).

% The session shows its observer the library before each line it reads.
:- begin_tests(view_session_observe).

test(observe_before_each_line, [N == 3]) :-
    message_queue_create(Q),
    services(Sv, [ parse(session_stub_parse_),
                   primitives(session_stub_prims_),
                   observe(observed_(Q)) ]),
    open_string("help\nhelp\n", In),
    open_null_stream(Out),
    dialogue_open([in(In), out(Out), mode(batch)], D),
    session_new(D, Sv, [], S0),
    session_run(S0, _),
    drain_(Q, Xs),
    length(Xs, N),
    message_queue_destroy(Q).

:- end_tests(view_session_observe).

observed_(Q, Lib) :-
    thread_send_message(Q, Lib).
session_stub_parse_(_, C, [], C).
session_stub_prims_(_, _, _, _).

% The launcher: --view 0 prints the URL and serves there; --no-view
% opens no port.
launcher_(Args, Pid, Out, In) :-
    tmp_file(journal, J),
    append(['prolog/tskmstr.pl', '--vision', none, '--journal', J], Args,
           All),
    process_create(path(swipl), All,
                   [stdin(pipe(In)), stdout(pipe(Out)), stderr(null),
                    process(Pid)]).

wait_line_(Out, Sub, Line) :-
    read_line_to_string(Out, L),
    (   L == end_of_file
    ->  fail
    ;   sub_string(L, _, _, _, Sub)
    ->  Line = L
    ;   wait_line_(Out, Sub, Line)
    ).

% The TCP ports process Pid listens on (its sockets in LISTEN state).
listening_(Pid, Ports) :-
    format(atom(Dir), "/proc/~w/fd", [Pid]),
    directory_files(Dir, Fds),
    findall(I, ( member(F, Fds), F \== '.', F \== '..',
                 directory_file_path(Dir, F, P),
                 catch(read_link(P, T, _), _, fail),
                 atom_concat('socket:[', R, T), atom_concat(IA, ']', R),
                 atom_string(IA, I) ), Inodes),
    findall(Port, ( member(File, ['/proc/net/tcp', '/proc/net/tcp6']),
                    exists_file(File),
                    read_file_to_string(File, S, []),
                    split_string(S, "\n", "", [_|Rows]),
                    member(Row, Rows),
                    split_string(Row, " ", " ", Fs0), exclude(==(""), Fs0, Fs),
                    Fs = [_, Local, _, "0A", _, _, _, _, _, Inode|_],
                    memberchk(Inode, Inodes),
                    split_string(Local, ":", "", [_, PH]),
                    atom_concat('0x', PH, PX), atom_number(PX, Port) ),
            Ports).

:- begin_tests(view_launcher).

% The launcher with --view 0: the URL printed, the page there with the
% token, 403 without it; the port is one the launcher listens on.
view_launch_(Pid, Ports, URL, Code, Code2) :-
    launcher_(['--view', '0'], Pid, Out, In),
    call_cleanup(
        ( wait_line_(Out, "cell view: http://127.0.0.1:", Line),
          atomic_list_concat([_, URL], 'cell view: ', Line),
          status_(URL, Code),
          once(sub_atom(URL, Q, _, _, '?')), sub_atom(URL, 0, Q, _, Bare),
          status_(Bare, Code2),
          listening_(Pid, Ports)
        ),
        ( catch(close(In), _, true), process_wait(Pid, _, [timeout(30)]),
          close(Out) )).

url_port_(URL, Port) :-
    atomic_list_concat([_, _, HP|_], '/', URL),
    atomic_list_concat([_, PA], ':', HP),
    atom_number(PA, Port).

test(view_0_prints_the_url_and_serves_it) :-
    view_launch_(_, Ports, URL, Code, Code2),
    assertion(Code == 200),
    assertion(Code2 == 403),
    url_port_(URL, Port),
    assertion(memberchk(Port, Ports)).

% The simulated cell listens too (its control port): --no-view has one
% listening port fewer than --view 0, and prints no URL.
test(no_view_opens_no_port) :-
    view_launch_(_, Ports1, _, _, _),
    launcher_(['--no-view', '--view', '0'], Pid, Out, In),
    call_cleanup(
        ( wait_line_(Out, "arm at the controller", _),
          sleep(0.5),
          listening_(Pid, Ports2)
        ),
        ( catch(close(In), _, true), read_string(Out, _, Rest),
          process_wait(Pid, _, [timeout(30)]), close(Out) )),
    length(Ports1, N1),
    length(Ports2, N2),
    assertion(N2 =:= N1 - 1),
    assertion(\+ sub_string(Rest, _, _, _, "cell view")).

% --view-commands: a line sent from the page is run by the session, as
% if typed; without it the page's line is ignored.
test(page_commands_only_with_view_commands) :-
    page_command_(['--view', '0', '--view-commands'], ["find the plate."],
                  Out1),
    assertion(sub_string(Out1, _, _, _, "> find the plate.")),
    assertion(sub_string(Out1, _, _, _, "The plate is at :")),
    page_command_(['--view', '0'], ["find the plate."], Out2),
    assertion(\+ sub_string(Out2, _, _, _, "The plate is at :")).

% A question is answered from the page too.
test(a_question_answered_from_the_page) :-
    page_command_(['--view', '0', '--view-commands'],
                  ["stack the bolt1 on the plate.", "y"], Out),
    assertion(sub_string(Out, _, _, _, "teach it as a new verb?(y/n)y")),
    assertion(sub_string(Out, _, _, _, "Syntax : ok")).

% Issue 17 after the merge: the page's line was cut at its first line
% break and the first half ran (OPEN 100); it is refused whole.
test(page_line_with_a_line_break_refused_whole) :-
    page_command_(['--view', '0', '--view-commands'],
                  ["open the gripper\n 10 units."], Out),
    assertion(\+ sub_string(Out, _, _, _, "OPEN")),
    assertion(sub_string(Out, _, _, _, "Line refused, nothing was run: a \c
                                        control character \\x85 at column 16")).

% The typed lines with --view-commands were read with
% read_line_to_string/2: a NUL split the line and OPEN 100 was sent.
test(typed_nul_line_refused_with_view_commands) :-
    tmp_file(nul, F),
    setup_call_cleanup(open(F, write, S),
                       format(S, "open the gripper\u0000 10 units.~n", []),
                       close(S)),
    launcher_(['--view', '0', '--view-commands', '--batch', F], Pid, Out,
              In),
    close(In),
    read_string(Out, _, Output),
    process_wait(Pid, _, [timeout(30)]),
    close(Out),
    delete_file(F),
    assertion(\+ sub_string(Output, _, _, _, "OPEN")),
    assertion(sub_string(Output, _, _, _, "a control character \\x00 at \c
                                           column 16")).

% Start the launcher with Args, send Lines from a websocket client,
% then (1 s later: the lines are on their way to the session by then)
% end the launcher's input; Output is all it wrote.
page_command_(Args, Lines, Output) :-
    launcher_(Args, Pid, Out, In),
    call_cleanup(
        ( wait_line_(Out, "cell view: http://127.0.0.1:", Line),
          atomic_list_concat([_, URL], 'cell view: ', Line),
          atomic_list_concat([_, Token], '?token=', URL),
          url_port_(URL, Port),
          format(atom(WSU), "ws://127.0.0.1:~w/ws?token=~w", [Port, Token]),
          http_open_websocket(WSU, WS, []),
          forall(member(L, Lines),
                 ( atom_json_dict(J, _{command:L}, [as(string)]),
                   ws_send(WS, text(J)),
                   sleep(0.5) )),
          sleep(1),
          close(In),
          read_string(Out, _, Output),
          ignore(catch(ws_close(WS, 1000, "done"), _, true))
        ),
        ( catch(close(In), _, true), process_wait(Pid, _, [timeout(30)]),
          close(Out) )).

:- end_tests(view_launcher).

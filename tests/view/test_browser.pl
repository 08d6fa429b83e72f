/*  The cell view in a real browser: headless Chromium (Debian's
    `chromium`, installed by `make deps`) driven over the DevTools
    protocol.  The page is opened on a session of the simulated cell;
    the test reads the parts and the arm from the page's DOM, runs a
    command in the session, waits for the page to follow, and takes a
    screenshot.

    When Chromium is missing or cannot start here, the tests say so and
    are counted as skipped (plunit's condition), never passed.
*/
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/tasks/executor', [cell_state/4]).
:- use_module('../../prolog/view/view_server').
:- use_module(view_cell).
:- use_module(library(plunit)).
:- use_module(library(http/http_open)).
:- use_module(library(http/websocket)).
:- use_module(library(http/json)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(base64)).
:- use_module(library(filesex)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- dynamic browser_/1, chromium_problem_/1.

% Chromium can run when it dumps a trivial page's DOM.
chromium_runs_ :-
    (   chromium_problem_(_)
    ->  fail
    ;   catch(chromium_check_, E, ( message_to_codes_(E, M),
                                    assertz(chromium_problem_(M)), fail ))
    ->  true
    ;   (   chromium_problem_(_)
        ->  true
        ;   assertz(chromium_problem_("it did not print the page"))
        ),
        chromium_problem_(Why),
        format(user_error, "~nSKIPPED: Chromium cannot run here (~s): the \c
                            browser tests are skipped~n", [Why]),
        fail
    ).

message_to_codes_(E, S) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(S),
                   print_message_lines(current_output, '', Lines)),
    !.
message_to_codes_(E, S) :-
    format(string(S), "~q", [E]).

chromium_check_ :-
    (   absolute_file_name(path(chromium), _, [access(execute),
                                               file_errors(fail)])
    ->  true
    ;   throw(error(existence_error(program, chromium), _))
    ),
    chromium_args_(none, Args),
    process_create(path(timeout), ['60', chromium | Args],
                   [stdout(pipe(O)), stderr(null), process(P)]),
    read_string(O, _, Out),
    close(O),
    process_wait(P, Status),
    (   Status == exit(0), sub_string(Out, _, _, _, "<p>ok</p>")
    ->  true
    ;   format(string(Why), "chromium --dump-dom ended with ~w", [Status]),
        assertz(chromium_problem_(Why)),
        fail
    ).

chromium_args_(none, [ '--headless=new', '--no-sandbox', '--disable-gpu',
                       '--dump-dom', 'data:text/html,<p>ok</p>' ]).
chromium_args_(debug(Dir), [ '--headless=new', '--no-sandbox',
                             '--disable-gpu', '--remote-debugging-port=0',
                             UserDir, '--window-size=1500,1300',
                             '--no-first-run', 'about:blank' ]) :-
    atom_concat('--user-data-dir=', Dir, UserDir).

% ----------------------------------------------------------------------
% The DevTools protocol, over a websocket.

browser_start_(browser(Pid, WS, Dir, ErrThread)) :-
    tmp_file(chromium, Dir),
    make_directory(Dir),
    chromium_args_(debug(Dir), Args),
    process_create(path(chromium), Args,
                   [stdout(null), stderr(pipe(Err)), process(Pid)]),
    devtools_url_(Err, BrowserWS),
    thread_create(drain_stream_(Err), ErrThread, []),
    % ws://127.0.0.1:PORT/devtools/browser/ID -> the page's socket
    atomic_list_concat(['ws:', '', HostPort|_], '/', BrowserWS),
    page_ws_(HostPort, PageWS),
    http_open_websocket(PageWS, WS, []),
    nb_setval(cdp_id, 0),
    nb_setval(cdp_errors, []).

devtools_url_(Err, URL) :-
    read_line_to_string(Err, L),
    (   L == end_of_file
    ->  throw(error(chromium(no_devtools_url), _))
    ;   sub_string(L, B, _, 0, URL0),
        sub_string(L, 0, B, _, Pre),
        sub_string(Pre, _, _, 0, "DevTools listening on ")
    ->  atom_string(URL, URL0)
    ;   devtools_url_(Err, URL)
    ).

drain_stream_(S) :-
    catch(read_string(S, _, _), _, true),
    catch(close(S), _, true).

% The page's target may be listed a moment after the browser's socket
% is: ask again, for 20 s at most.
page_ws_(HostPort, WS) :-
    page_ws_(HostPort, 200, WS).

page_ws_(HostPort, Tries, WS) :-
    format(atom(U), "http://~w/json/list", [HostPort]),
    catch(setup_call_cleanup(http_open(U, In, []),
                             json_read_dict(In, Targets),
                             close(In)),
          _, Targets = []),
    (   member(T, Targets), get_dict(type, T, "page")
    ->  get_dict(webSocketDebuggerUrl, T, WS0),
        atom_string(WS, WS0)
    ;   Tries > 0
    ->  sleep(0.1),
        Tries1 is Tries - 1,
        page_ws_(HostPort, Tries1, WS)
    ;   throw(error(chromium(no_page_target), _))
    ).

browser_stop_(browser(Pid, WS, Dir, ErrThread)) :-
    ignore(catch(ws_close(WS, 1000, "done"), _, true)),
    catch(process_kill(Pid), _, true),
    catch(process_wait(Pid, _, [timeout(10)]), _, true),
    catch(thread_join(ErrThread, _), _, true),
    catch(delete_directory_and_contents(Dir), _, true).

% cdp_(+WS, +Method, +Params, -Result): one call; the events read while
% waiting for its answer are checked for console errors.
cdp_(WS, Method, Params, Result) :-
    nb_getval(cdp_id, Id0),
    Id is Id0 + 1,
    nb_setval(cdp_id, Id),
    atom_json_dict(Text, _{id:Id, method:Method, params:Params},
                   [as(string), width(0)]),
    ws_send(WS, text(Text)),
    cdp_answer_(WS, Id, Result).

cdp_answer_(WS, Id, Result) :-
    ws_receive(WS, M, [format(json), value_string_as(string)]),
    (   get_dict(opcode, M, close)
    ->  throw(error(chromium(closed), _))
    ;   true
    ),
    D = M.data,
    (   get_dict(id, D, Id)
    ->  (   get_dict(error, D, E)
        ->  throw(error(chromium(E), _))
        ;   Result = D.result
        )
    ;   note_event_(D),
        cdp_answer_(WS, Id, Result)
    ).

note_event_(D) :-
    (   get_dict(method, D, Method),
        error_event_(Method, D.params, What)
    ->  nb_getval(cdp_errors, Es),
        nb_setval(cdp_errors, [What|Es])
    ;   true
    ).

error_event_("Runtime.exceptionThrown", P, P.exceptionDetails.text).
error_event_("Runtime.consoleAPICalled", P, console(P.args)) :-
    P.type == "error".
error_event_("Log.entryAdded", P, log(P.entry.text)) :-
    P.entry.level == "error".

% The value of a JavaScript expression (JSON-able).
js_(WS, Expr, Value) :-
    cdp_(WS, 'Runtime.evaluate',
         _{expression:Expr, returnByValue:true, awaitPromise:true}, R),
    (   get_dict(exceptionDetails, R, E)
    ->  throw(error(chromium(js(Expr, E)), _))
    ;   get_dict(value, R.result, Value)
    ->  true
    ;   Value = null
    ).

% Wait (polling every 20 ms, at most Secs seconds) until Goal holds for
% the JSON value of Expr.
js_until_(WS, Expr, Goal, Secs, Value) :-
    get_time(T0),
    Deadline is T0 + Secs,
    js_until_(WS, Expr, Goal, Deadline, Value, _).

js_until_(WS, Expr, Goal, Deadline, Value, _) :-
    js_(WS, Expr, V0),
    (   call(Goal, V0)
    ->  Value = V0
    ;   get_time(T),
        T > Deadline
    ->  throw(error(timeout(Expr, V0), _))
    ;   sleep(0.02),
        js_until_(WS, Expr, Goal, Deadline, Value, _)
    ).

% ----------------------------------------------------------------------
% The session the page shows.

setup_ :-
    view_cell_open(live(V, Sv, S0, H, D)),
    browser_start_(B),
    assertz(browser_(session(V, Sv, S0, H, D, B))).

cleanup_ :-
    forall(retract(browser_(session(V, Sv, S0, H, D, B))),
           ( browser_stop_(B), view_cell_close(live(V, Sv, S0, H, D)) )).

state_expr_("JSON.stringify({seq: window.viewSeq, \c
  arm: (document.getElementById('top-arm') || {getAttribute: () => ''})\c
       .getAttribute('data-points'), \c
  parts: Array.from(document.querySelectorAll('#views g[id^=top-part-]'))\c
       .map(g => [g.dataset.part, +g.dataset.x, +g.dataset.y]), \c
  lines: window.viewLines})").

page_state_(WS, State) :-
    state_expr_(E),
    js_(WS, E, J),
    atom_json_dict(J, State, [value_string_as(atom)]).

arm_end_(State, X-Y-Z) :-
    split_string(State.arm, ";", ";", Ss0),
    exclude(==(""), Ss0, Ss),
    last(Ss, L),
    split_string(L, ",", "", XYZ),
    maplist(number_string, [X, Y, Z], XYZ).

has_moveto_(T) :-
    string(T),
    sub_string(T, _, _, _, "<move command> MOVETO").

at_disk_(DX, DY, DZ, J) :-
    atom_json_dict(J, S, [value_string_as(atom)]),
    S.arm \== '',
    arm_end_(S, X-Y-Z),
    abs(X - DX) + abs(Y - DY) + abs(Z - DZ) < 0.5.

:- begin_tests(view_browser, [ condition(chromium_runs_),
                               setup(setup_), cleanup(cleanup_) ]).

test(the_page_follows_a_motion_to_the_disk) :-
    browser_(session(V, Sv, S0, _, D, browser(_, WS, _, _))),
    cdp_(WS, 'Runtime.enable', _{}, _),
    cdp_(WS, 'Log.enable', _{}, _),
    cdp_(WS, 'Page.enable', _{}, _),
    view_url(V, URL),
    cdp_(WS, 'Page.navigate', _{url:URL}, _),
    js_until_(WS, "window.viewSeq", [S]>>(number(S), S >= 0), 30, _),
    % The parts and the arm as the world model has them
    page_state_(WS, P0),
    cell_state(S0, W0, _, _),
    world_parts(W0, Parts),
    length(Parts, NP), length(P0.parts, NP),
    forall(member([Name, X, Y], P0.parts),
           ( world_location(W0, node(Name, Name), ht(_, _, _, v(WX, WY, _))),
             assertion(abs(X - WX) + abs(Y - WY) < 0.01) )),
    arm_end_(P0, AX0-AY0-AZ0),
    world_location(W0, node(gripper, gripper), ht(_, _, _, v(GX0, GY0, GZ0))),
    assertion(abs(AX0 - GX0) + abs(AY0 - GY0) + abs(AZ0 - GZ0) < 0.01),
    % The command, in the session; the page follows.
    session_new(D, Sv, [state(S0)], Se0),
    session_line("move the gripper to the grasp_point on the disk.",
                 Se0, Se1, _),
    session_state(Se1, S1),
    cell_state(S1, W1, _, _),
    world_location(W1, node(grasp_point, disk), ht(_, _, _, v(DX, DY, DZ))),
    state_expr_(E),
    js_until_(WS, E, at_disk_(DX, DY, DZ), 30, _),
    page_state_(WS, P1),
    assertion(memberchk([disk, _, _], P1.parts)),
    arm_end_(P1, AX-AY-_),
    assertion(abs(AX - AX0) + abs(AY - AY0) > 10),
    % The transcript has the controller line.
    % (its lines come by their own message, maybe after the arm's)
    assertion(js_until_(WS, "document.getElementById('transcript').\c
                             textContent", has_moveto_, 30, _)),
    % A screenshot: a PNG, not blank.
    cdp_(WS, 'Page.captureScreenshot', _{format:png}, Shot),
    base64(Bytes, Shot.data),
    sub_atom(Bytes, 0, 4, _, Magic),
    assertion(Magic == '\x89\PNG'),
    make_directory_path('build/test-artifacts'),
    PNG = 'build/test-artifacts/view_browser.png',
    setup_call_cleanup(open(PNG, write, Out, [type(binary)]),
                       format(Out, "~a", [Bytes]),
                       close(Out)),
    format(string(Check),
           "new Promise(r => { const i = new Image(); \c
              i.onload = () => { const c = document.createElement('canvas'); \c
                c.width = i.width; c.height = i.height; \c
                const x = c.getContext('2d'); x.drawImage(i, 0, 0); \c
                const d = x.getImageData(0, 0, c.width, c.height).data; \c
                const first = (d[0] << 16) | (d[1] << 8) | d[2]; \c
                const seen = new Set(); let other = 0, n = 0; \c
                for (let k = 0; k < d.length; k += 4 * 7) { n++; \c
                  const v = (d[k] << 16) | (d[k+1] << 8) | d[k+2]; \c
                  seen.add(v); if (v !== first) other++; } \c
                r(JSON.stringify({w: c.width, h: c.height, \c
                  colours: seen.size, other: other, n: n})); }; \c
              i.src = 'data:image/png;base64,~s'; })", [Shot.data]),
    js_(WS, Check, CJ),
    atom_json_dict(CJ, C, []),
    assertion(C.w > 500),
    assertion(C.colours > 10),
    assertion(C.other > C.n / 50),        % more than 2% not background
    % The feature frames on demand: the box asks the server for them.
    js_(WS, "(document.getElementById('frames-toggle').click(), 1)", _),
    js_until_(WS, "document.querySelectorAll('#views g.frame').length",
              [N]>>(N > 0), 30, _),
    % The Stop button (always on the page): STOP goes to the controller
    % and the page says so (a motion stopped: tests/view/test_live.pl).
    js_(WS, "(document.getElementById('stop').click(), 1)", _),
    js_until_(WS, "document.getElementById('stop-status').textContent",
              [T]>>sub_string(T, _, _, _, "STOP sent"), 30, _),
    % and no console errors all along
    cdp_(WS, 'Runtime.evaluate', _{expression:"1"}, _),
    nb_getval(cdp_errors, Errors),
    assertion(Errors == []).

:- end_tests(view_browser).

/*  Bench: the cell view (issue 15).

    1. From an acknowledged motion to the event's arrival at a connected
       client: a session on the simulated cell (instant motions) with a
       view, a websocket client connected; the command "move the gripper
       to the grasp_point on the disk." and "undo" in turn, 20 motions.
       The tap sends the view the new world model as soon as the
       executor's run has the controller's OK (the view's `posted`
       time); the client notes when the state it causes arrives.
       Target: median at most 20 ms.
    2. Rendering the SVG of the top and side views: the demo cell (every
       part, the disk too), and a generated cell of 1,000 parts (the
       demo cell's parts and 993 disks on a grid), with and without the
       feature frames the page draws.  Target: at most 200 ms.

        swipl tests/bench/bench_view.pl
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(pairs)).
:- use_module(library(http/websocket)).
:- use_module(library(http/json)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/world/world').
:- use_module('../../prolog/view/view_server').
:- use_module('../../prolog/view/view_svg').
:- use_module('../view/view_cell').

:- initialization(main, main).

main :-
    load_average_,
    latency_,
    render_,
    halt(0).

% The figures are wall-clock times on a shared machine: its load is
% printed beside them.
load_average_ :-
    (   catch(read_file_to_string('/proc/loadavg', S, []), _, fail)
    ->  split_string(S, " ", "", [L1|_]),
        format("(load average ~s)~n", [L1])
    ;   true
    ).

% ----------------------------------------------------------------------

latency_ :-
    format("== cell view: acknowledged motion -> event at a connected \c
            client (target: median <= 20 ms) ==~n"),
    view_cell_open(Cell),
    Cell = live(V, Sv, S0, _, D),
    view_url(V, URL),
    atomic_list_concat([_, Token], '?token=', URL),
    view_address(V, Host, Port),
    format(atom(WSU), "ws://~w:~w/ws?token=~w", [Host, Port, Token]),
    http_open_websocket(WSU, WS, []),
    message_queue_create(Q),
    thread_create(reader_(WS, Q), Th, []),
    session_new(D, Sv, [state(S0)], Se0),
    motions_(10, Se0),
    view_snapshot(V, _),
    sleep(0.3),
    catch(ws_close(WS, 1000, "done"), _, true),
    thread_join(Th, _),
    collect_(Q, Lats),
    length(Lats, N),
    (   N > 0
    ->  pairs_keys_values(Lats, As, Ss),
        stats_line_("the event (the arm's message)", As, MedA),
        stats_line_("the whole drawing", Ss, _),
        format("world changes ~d~n", [N]),
        (   MedA =< 20
        ->  format("   target 20 ms: met~n")
        ;   format("   target 20 ms: NOT met~n")
        )
    ;   format("   no world event reached the client: FAILED~n")
    ),
    view_cell_close(Cell).

% A command every 0.3 s, as a user types them (the motions themselves
% are instant); back to back, the view coalesces what piles up and
% draws it once (view_server.pl), so a flood of instant motions would
% time the backlog, not the way of one motion to the client.
motions_(0, _) :- !.
motions_(K, S0) :-
    session_line("move the gripper to the grasp_point on the disk.",
                 S0, S1, _),
    sleep(0.3),
    session_line("undo", S1, S2, _),
    sleep(0.3),
    K1 is K - 1,
    motions_(K1, S2).

% The client notes when each message arrives and keeps its text; it is
% read after the run (parsing JSON in the client would delay the
% messages behind it).  For each state that brings a new world model
% (its `world_posted`, when the tap sent it), the latency is the time
% from then to its arrival, ms.
reader_(WS, Q) :-
    catch(ws_receive(WS, M), _, M = _{opcode:close}),
    (   get_dict(opcode, M, close)
    ->  true
    ;   get_time(T),
        thread_send_message(Q, raw(T, M.data)),
        reader_(WS, Q)
    ).

% Lats are Arm-State pairs of latencies, ms: the arm's message (the
% event the page moves the arm on) and the whole drawing.
collect_(Q, Lats) :-
    collect_(Q, none, Lats).

collect_(Q, Pending, Lats) :-
    (   thread_get_message(Q, raw(T, Text), [timeout(0)])
    ->  atom_json_dict(Text, D, []),
        (   get_dict(kind, D, "arm"),
            get_dict(world_posted, D, P),
            P > 0
        ->  A is (T - P) * 1000,
            collect_(Q, P-A, Lats)
        ;   get_dict(kind, D, "state"),
            get_dict(world_posted, D, P),
            Pending = P0-A,
            P =:= P0
        ->  S is (T - P) * 1000,
            Lats = [A-S|Rest],
            collect_(Q, none, Rest)
        ;   collect_(Q, Pending, Lats)
        )
    ;   Lats = []
    ).

stats_line_(What, Ms, Med) :-
    msort(Ms, Sorted),
    median_(Sorted, Med),
    Sorted = [Min|_],
    last(Sorted, Max),
    format("~w~t~34|median ~2f ms   min ~2f   max ~2f~n",
           [What, Med, Min, Max]).

median_(Sorted, Med) :-
    length(Sorted, N),
    I is N // 2,
    nth0(I, Sorted, Med).

% ----------------------------------------------------------------------

render_ :-
    format("== cell view: SVG of the top and side views (target: <= \c
            200 ms) ==~n"),
    format("~w~t~28|~w~t~40|~w~t~60|~w~n",
           [cell, parts, 'ms (median)', 'ms with the feature frames']),
    cell_load(tskmstr(cells/demo), C),
    cell_scene_world(C, W),
    cell_table(C, _, Area),
    render_row_(demo, W, Area),
    big_cell_(1000, Big, BigArea),
    render_row_('generated', Big, BigArea).

render_row_(Name, W, Area) :-
    world_parts(W, Ps),
    length(Ps, NP),
    time_render_(W, [table(Area)], T1-C1),
    time_render_(W, [table(Area), features(true)], T2-C2),
    format("~w~t~28|~d~t~40|~1f (cpu ~1f)~t~60|~1f (cpu ~1f)~n",
           [Name, NP, T1, C1, T2, C2]),
    (   T1 =< 200
    ->  format("   target 200 ms (the page's default, no frames): met~n")
    ;   format("   target 200 ms (the page's default, no frames): NOT met~n")
    ).

% Median wall-clock and CPU time of 7 renderings, ms.
time_render_(W, Opts, Med-CMed) :-
    view_svg(W, Opts, _),                       % warm up
    findall(Ms-CMs,
            ( between(1, 7, _),
              get_time(T0),
              statistics(cputime, C0),
              view_svg(W, Opts, S),
              string_length(S, _),
              statistics(cputime, C1),
              get_time(T1),
              Ms is (T1 - T0) * 1000,
              CMs is (C1 - C0) * 1000 ), Ts),
    pairs_keys_values(Ts, Ws, Cs),
    msort(Ws, SW), median_(SW, Med),
    msort(Cs, SC), median_(SC, CMed).

% The demo cell and disks on a grid (40 mm apart) until there are N
% parts: the demo cell's text with part/4 facts added.
big_cell_(N, World, Area) :-
    absolute_file_name(tskmstr(cells/demo), File,
                       [file_type(prolog), access(read)]),
    read_file_to_terms(File, Terms0, []),
    aggregate_all(count, member(part(_, _, _, _), Terms0), N0),
    Extra is N - N0,
    Area = area(-300, -700, 2300, 700),
    exclude([T]>>(T = table(_, _)), Terms0, Terms1),
    findall(part(P, disk, table(X, Y, 0), known),
            ( between(1, Extra, I),
              format(atom(P), "d~d", [I]),
              Row is (I - 1) // 33, Col is (I - 1) mod 33,
              X is 1000 + Col * 38, Y is -650 + Row * 45
            ),
            Parts),
    append([Terms1, [table(z(0), Area)], Parts], Terms),
    cell_from_terms(File, Terms, Cell),
    cell_world(Cell, World).

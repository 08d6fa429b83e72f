/*  Bench: the cell view (issue 15).

    1. From a change of the world model to its event's arrival at a
       connected client: a session on the simulated cell (instant
       motions) with a view, a websocket client connected; 10 cycles of
       a motion to the disk (the disk inserted by vision first), an
       affix, an unfix and three undos.  The port's world/2 event
       (view/state_events.pl) is sent as soon as the executor's run has
       the controller's OK (the view's `posted` time); the client notes
       when the arm's message and the whole drawing arrive.  Targets:
       a motion's median at most 20 ms; every change within 100 ms.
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
    format("== cell view: a world-model change -> its event at a connected \c
            client (target: median <= 20 ms for a motion; every change \c
            within 100 ms) ==~n"),
    view_cell_open(Cell),
    Cell = live(V, Sv, S0, _, D),
    view_url(V, URL),
    atomic_list_concat([_, Token], '?token=', URL),
    view_address(V, Host, Port),
    format(atom(WSU), "ws://~w:~w/ws?token=~w", [Host, Port, Token]),
    http_open_websocket(WSU, WS, []),
    message_queue_create(Q),
    thread_create(reader_(WS, Q), Th, []),
    sleep(0.3),
    collect_(Q, _),                        % the state at connection
    view_subscriber(V, Sub),               % the transcript, as the
    cycles_(10, D-Sub, Sv, S0, Q, [], Rows),  % launcher's dialogue
    % ws_close/3 may fail: the reader thread reads the close's answer
    ignore(catch(ws_close(WS, 1000, "done"), _, true)),
    thread_join(Th, _),
    message_queue_destroy(Q),
    view_cell_close(Cell),
    report_(Rows).

% One cycle from the cell's first state (the disk not yet known), a
% line every 0.3 s as a user types them (the motions themselves are
% instant; back to back, the view coalesces what piles up and draws it
% once, so a flood would time the backlog, not the way of one change to
% the client).  Each line's world changes, in order: Kinds.
cycle_lines_([ "move the gripper to the grasp_point on the disk."-
                   [vision_insertion, motion],
               "affix the gripper to the grasp_point."-[affix],
               "unfix the gripper from the grasp_point."-[unfix],
               "undo"-[undo],                    % the unfix
               "undo"-[undo],                    % the affix
               "undo"-[undo]                     % the motion: back
             ]).

cycles_(0, _, _, _, _, Rows, Rows) :- !.
cycles_(K, D0-Sub, Sv, S0, Q, Rows0, Rows) :-
    dialogue_output(D0, Out),               % the undos of the affix and
    open_string("y\ny\n", In),              % the unfix ask: y
    dialogue_open([in(In), out(Out), mode(batch), subscribers([Sub])], D),
    session_new(D, Sv, [state(S0)], Se0),
    cycle_lines_(Lines),
    foldl(line_(Q), Lines, Se0-Rows0, _-Rows1),
    K1 is K - 1,
    cycles_(K1, D0-Sub, Sv, S0, Q, Rows1, Rows).

line_(Q, Line-Kinds, Se0-Rows0, Se-Rows) :-
    once(session_line(Line, Se0, Se, _)),
    sleep(0.3),
    collect_(Q, Lats),
    (   length(Lats, N),
        length(Kinds, N)
    ->  pairs_keys_values(Pairs, Kinds, Lats)
    ;   maplist([L, unmatched(Line)-L]>>true, Lats, Pairs)
    ),
    append(Rows0, Pairs, Rows).

% The client notes when each message arrives and keeps its text; it is
% read after each line (parsing JSON in the client would delay the
% messages behind it).  For each state that brings a new world model
% (its `world_posted`, when the port's world/2 event was sent), the
% latency is the time from then to its arrival, ms.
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
            get_dict(live, D, false),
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

report_(Rows) :-
    (   Rows == []
    ->  format("   no world event reached the client: FAILED~n")
    ;   pairs_values(Rows, AS),
        pairs_keys_values(AS, As, Ss),
        stats_line_("every change: the arm's message", As, _),
        stats_line_("every change: the whole drawing", Ss, _),
        format("~w~t~22|~w~t~28|~w~n", [kind, n, 'the arm''s message, ms']),
        forall(member(K, [motion, affix, unfix, vision_insertion, undo]),
               kind_line_(K, Rows)),
        forall(member(unmatched(L)-_, Rows),
               format("   unmatched: ~s~n", [L])),
        include([K-_]>>(K == motion), Rows, Ms),
        pairs_values(Ms, MAS), pairs_keys(MAS, MA),
        msort(MA, SMA), median_(SMA, MedM),
        max_list(As, MaxA), max_list(Ss, MaxS),
        format("baseline: 11.5 ms on the view branch before the merges; \c
                43.8 ms on main after them (Nagle: see view_server.pl)~n"),
        (   MedM =< 20
        ->  format("   target 20 ms (a motion's median): met (~2f ms)~n",
                   [MedM])
        ;   format("   target 20 ms (a motion's median): NOT met (~2f ms)~n",
                   [MedM])
        ),
        Max is max(MaxA, MaxS),
        (   Max =< 100
        ->  format("   target 100 ms (every change, drawn whole): met \c
                    (max ~2f ms)~n", [Max])
        ;   format("   target 100 ms (every change, drawn whole): NOT met \c
                    (max ~2f ms)~n", [Max])
        )
    ).

kind_line_(K, Rows) :-
    include([K1-_]>>(K1 == K), Rows, KRows),
    length(KRows, N),
    (   N =:= 0
    ->  format("~w~t~22|0   (none reached the client)~n", [K])
    ;   pairs_values(KRows, AS),
        pairs_keys_values(AS, As, Ss),
        msort(As, SA), median_(SA, MA), max_list(As, XA),
        msort(Ss, SS), median_(SS, MS), max_list(Ss, XS),
        format("~w~t~22|~d~t~28|median ~2f  max ~2f   (whole drawing: \c
                median ~2f  max ~2f)~n", [K, N, MA, XA, MS, XS])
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

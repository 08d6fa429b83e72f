/*  A session's cell with a cell view, for the view's tests and bench:
    the simulated cell (instant motions) opened through the composition
    root with the view's taps, the dialogue's lines sent to the view.
*/
:- module(view_cell,
          [ view_cell_open/1,          % -Cell
            view_cell_open/3,          % +Options, +Out, -Cell
            view_cell_close/1,         % +Cell
            view_ws_client/4,          % +View, -Queue, -WebSocket, -Thread
            view_ws_close/3            % +WebSocket, +Queue, +Thread
          ]).
:- use_module(library(http/websocket)).
:- use_module(library(http/json)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/view/view_server').

%!  view_cell_open(-Cell) is det.
%
%   Cell is live(View, Services, State0, Handles, Dialogue) on the demo
%   cell, the view drawing its table; the dialogue reads nothing and
%   writes to the view only.

view_cell_open(Cell) :-
    open_null_stream(Null),
    view_cell_open([time_scale(0)], Null, Cell).

%!  view_cell_open(+Options, +Out, -Cell) is det.
%
%   The same with Options for cell_open/5 (time_scale(S), robot_link(Os)
%   ...), the dialogue writing to Out (and the view's transcript).

view_cell_open(Options, Out0, live(V, Sv, S0, H, D)) :-
    cell_load(tskmstr(cells/demo), Cell),
    cell_table(Cell, _, Area),
    view_start([table(Area)], V),
    view_subscriber(V, Sub),
    open_string("", In),
    dialogue_open([in(In), out(Out0), mode(batch), subscribers([Sub])], D),
    cell_open(D, [view_server(V)|Options], Sv, S0, H).

%!  view_cell_close(+Cell) is det.

view_cell_close(live(V, _, _, H, _)) :-
    cell_close(H),
    view_stop(V).

%!  view_ws_client(+View, -Queue, -WebSocket, -Thread) is det.
%
%   A websocket client of View (with its token) whose reader Thread puts
%   each message, `msg(ArrivalTime, Dict)`, on Queue.

view_ws_client(V, Q, WS, Th) :-
    view_url(V, U0),
    atomic_list_concat([_, T], '?token=', U0),
    view_address(V, H, P),
    format(atom(U), "ws://~w:~w/ws?token=~w", [H, P, T]),
    http_open_websocket(U, WS, []),
    message_queue_create(Q),
    thread_create(ws_read_(WS, Q), Th, []).

ws_read_(WS, Q) :-
    catch(ws_receive(WS, M), _, M = _{opcode:close}),
    (   get_dict(opcode, M, close)
    ->  true
    ;   get_time(T),
        atom_json_dict(M.data, D, []),
        thread_send_message(Q, msg(T, D)),
        ws_read_(WS, Q)
    ).

%!  view_ws_close(+WebSocket, +Queue, +Thread) is det.
%
%   Close a client of view_ws_client/4: the socket, its reader, its queue.

view_ws_close(WS, Q, Th) :-
    ignore(catch(ws_close(WS, 1000, "done"), _, true)),
    catch(thread_join(Th, _), _, true),
    message_queue_destroy(Q).

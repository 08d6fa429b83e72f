/*  A session's cell with a cell view, for the view's tests and bench:
    the simulated cell (instant motions) opened through the composition
    root with the view's taps, the dialogue's lines sent to the view.
*/
:- module(view_cell,
          [ view_cell_open/1,          % -Cell
            view_cell_open/3,          % +Options, +Out, -Cell
            view_cell_close/1          % +Cell
          ]).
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

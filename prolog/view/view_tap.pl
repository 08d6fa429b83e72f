/*  The cell view's taps on the session: the closures the composition
    root puts around the session's services so that the view
    (view_server.pl) is sent every event and a snapshot of the world
    model after each change.  Nothing here changes what the services
    do or return.
*/
:- module(view_tap,
          [ view_tap_primitives/3,     % +View, +Prims, -Tapped
            view_tap_dry/3,            % +View, +DryPrims, -Tapped
            view_observer/2,           % +View, -Observe
            view_post_state/2          % +View, +CellState
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(view_server).
:- use_module('../tasks/executor', [cell_state/4]).
:- use_module('../tasks/task_file', [task_library_listing/2]).
:- use_module('../world/world', [world_parts/2]).

/** <module> Taps for the cell view

The primitives closure of the interpreter is called as `call(Prims,
Port, Op, ...)` (session.pl); the tapped closure calls it with Port
teed to the view (view_port/3) and then tells the view what changed:

  - `run` (a step the controller acknowledged, or an affix, unfix,
    undo step: its result `done(S)`, or `partial(E, S)` where the arm
    is after a failure) and `keep` (what planning learnt, such as a part
    vision found): world(World, Gripper) of the new state;
  - `resolve`: world(...) when the frames' resolution added a part
    (a vision insertion shows before the command runs);
  - `plan` and `reverse`: ghosts([pose(Joints, Gripper)]) for each
    planned motion, before anything is sent; `run` of a motion first
    sends done(Pose), which takes that ghost away, and `begin` (a new
    command) ghosts_clear.

The dry-run primitives of teach mode are tapped so that each planned
step's state is sent as dry(World, Gripper).
*/

%!  view_tap_primitives(+View, +Prims, -Tapped) is det.

view_tap_primitives(View, Prims, view_tap:tap_(run, View, Prims)).

%!  view_tap_dry(+View, +DryPrims, -Tapped) is det.
%
%   `none` stays `none` (a session without dry-run primitives).

view_tap_dry(_, none, none) :-
    !.
view_tap_dry(View, Dry, view_tap:tap_(dry, View, Dry)).

%!  view_observer(+View, -Observe) is det.
%
%   Observe is called as `call(Observe, Library)` with the session's
%   task library after each line; the view is sent its listing.

view_observer(View, view_tap:observe_(View)).

observe_(View, Lib) :-
    task_library_listing(Lib, Text),
    view_post(View, library(Text)).

%!  view_post_state(+View, +CellState) is det.
%
%   Send the view the world model and gripper of the interpreter's
%   state `cell_state(World, Frames, Gripper)`.

view_post_state(View, S) :-
    (   cell_state(S, W, _, G)
    ->  view_post(View, world(W, G))
    ;   true
    ).

tap_(Mode, View, Prims, Port, Op, A1, A2) :-
    view_port(View, Port, TPort),
    call(Prims, TPort, Op, A1, A2),
    after_(Mode, View, Op, [A1, A2]).
tap_(Mode, View, Prims, Port, Op, A1, A2, A3) :-
    view_port(View, Port, TPort),
    call(Prims, TPort, Op, A1, A2, A3),
    after_(Mode, View, Op, [A1, A2, A3]).
tap_(Mode, View, Prims, Port, Op, A1, A2, A3, A4) :-
    view_port(View, Port, TPort),
    call(Prims, TPort, Op, A1, A2, A3, A4),
    after_(Mode, View, Op, [A1, A2, A3, A4]).

after_(run, View, run, [Step, _, Result]) :-
    !,
    (   Result = done(S)
    ->  (   step_poses_([Step], [Pose])
        ->  view_post(View, done(Pose))
        ;   true
        ),
        view_post_state(View, S)
    ;   Result = partial(_, S)             % the truth after a failure
    ->  view_post(View, ghosts_clear),
        view_post_state(View, S)
    ;   view_post(View, ghosts_clear)      % failed: nothing changed
    ).
after_(run, View, begin, _) :-
    !,
    view_post(View, ghosts_clear).
after_(run, View, keep, [_, _, S]) :-
    !,
    view_post_state(View, S).
after_(run, View, resolve, [_, _, S0, S]) :-
    !,
    (   cell_state(S0, W0, _, _),
        cell_state(S, W, _, _),
        world_parts(W0, P0),
        world_parts(W, P),
        P0 \== P
    ->  view_post_state(View, S)
    ;   true
    ).
after_(run, View, plan, [_, _, _, Step]) :-
    !,
    step_poses_([Step], Poses),
    (   Poses == []
    ->  true
    ;   view_post(View, ghosts(Poses))
    ).
after_(run, View, reverse, [_, _, Steps]) :-
    !,
    (   is_list(Steps)
    ->  step_poses_(Steps, Poses),
        (   Poses == []
        ->  true
        ;   view_post(View, ghosts(Poses))
        )
    ;   true
    ).
after_(dry, View, plan, [_, _, _, step(_, _, S)]) :-
    !,
    (   cell_state(S, W, _, G)
    ->  view_post(View, dry(W, G))
    ;   true
    ).
after_(_, _, _, _).

step_poses_(Steps, Poses) :-
    findall(pose(J, G), ( member(step(_, moveto(J, G), _), Steps) ), Poses).

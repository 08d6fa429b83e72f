/*  The simulated scene: the parts of the cell file on the table, the
    part held in the gripper, and the cameras' frames.
*/
:- module(sim_scene,
          [ sim_scene_new/2,          % +Config, -Scene
            sim_scene_move/5,         % +Scene0, +Config, +Units, +G, -Scene
            sim_scene_truth/3,        % +Scene, -Parts, -Held
            sim_render_frames/2       % +Scene, +Config
          ]).

%!  sim_scene_new(+Config, -Scene) is det.
%
%   The scene of Config.cell; `none` when the cell is none (a bare
%   controller).
sim_scene_new(Config, none) :-
    Config.cell == none,
    !.

%!  sim_scene_move(+Scene0, +Config, +Units, +G, -Scene) is det.
%
%   The scene after the arm reached joints Units with gripper set
%   point G.
sim_scene_move(none, _, _, _, none).

%!  sim_scene_truth(+Scene, -Parts, -Held) is det.
sim_scene_truth(none, [], none).

%!  sim_render_frames(+Scene, +Config) is det.
sim_render_frames(none, _).

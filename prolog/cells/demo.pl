/*  The demo work cell: the parts of the thesis's dialogues (figures 5.2 to
    5.15) laid out within reach of the arm.  Read as data by cell_load/2
    (prolog/world/cell.pl), never consulted; the format is doc/world.md.

    World frame: on the table surface, directly below the robot base, x
    away from the robot, z up.  Millimetres and degrees.

    The disk is in the simulated scene only: the world model does not know
    it until the vision station reports it (figures 5.2 and 5.3).  Camera 2
    is placed so that the disk, at 17 in (431.8 mm) in front of the robot
    as in figure 5.10, is reported at x = 167.7 mm and angle -57.89
    degrees, as in figure 5.3, but y = 80 mm (figure 5.3's 23.78 mm would
    put 16 mm of the disk outside the image), so the station sees all of
    it.
*/

cell_format(1).
units(mm, degrees).

% The arm.  Its base transform E (identity: the world frame is at the
% robot base) and the gripper frame TOOL (120 mm past the flange) are the
% robot description's; a cell may override them with base/1 and tool/1.
robot(tskmstr(robots/excalibur)).
% More frames on the gripper, relative to the gripper frame.
tool_feature(palm, xyzrpy(0, 0, -40, 0, 0, 0)).

% How the gripper moves when a command does not say, per verb of the
% command or of the task a motion is in (the planner reads these;
% doc/world.md): for the standard tasks (pick up, put, release, ...),
% within 50 mm of a grasp, and of the place a part is released, in a
% straight line, approaching and departing; the rest of a motion, and a
% plain move, joint-interpolated (its sweep checked).  No defaults for
% the taught tasks (grasp, insert, stack): the thesis's chapter 5 bytes.
motion_default(pick,    approach, straight(50)).
motion_default(pick,    depart,   straight(50)).
motion_default(take,    approach, straight(50)).
motion_default(take,    depart,   straight(50)).
motion_default(grab,    approach, straight(50)).
motion_default(grab,    depart,   straight(50)).
motion_default(get,     approach, straight(50)).
motion_default(get,     depart,   straight(50)).
motion_default(lift,    approach, straight(50)).
motion_default(lift,    depart,   straight(50)).
motion_default(remove,  approach, straight(50)).
motion_default(remove,  depart,   straight(50)).
motion_default(put,     approach, straight(50)).
motion_default(put,     depart,   straight(50)).
motion_default(place,   approach, straight(50)).
motion_default(place,   depart,   straight(50)).
motion_default(set,     approach, straight(50)).
motion_default(set,     depart,   straight(50)).
motion_default(drop,    approach, straight(50)).
motion_default(drop,    depart,   straight(50)).
motion_default(release, approach, straight(50)).
motion_default(release, depart,   straight(50)).
motion_default(move,    travel,   joint).

% The table top: its height in the world and its extent x0, y0, x1, y1.
table(z(0), area(-300, -700, 1000, 700)).

% Cameras 1.2 m above the table looking straight down (yaw 180: camera
% z down, camera x along world x, camera y along world -y).
camera(1, [ pose(xyzrpy(520, 350, 1200, 0, 0, 180)),
            image(512, 128),
            scale(1.25)
          ]).
camera(2, [ pose(xyzrpy(584.1, 0, 1200, 0, 0, 180)),
            image(512, 128),
            scale(1.25)
          ]).

% The object library.  Every part's reference frame is on its bottom
% surface, z out of that surface (down when the part rests on the
% table); a feature on a top surface has z up: xyzrpy(X, Y, -H, 0, 0, 180).
part_type(disk,
          [ height(20),
            silhouette([circle(0, 0, 40), hole(circle(20, 0, 6))]),
            features([ grasp_point-xyzrpy(0, 0, -15, 0, 0, 0),
                       top-xyzrpy(0, 0, -20, 0, 0, 180)
                     ]),
            approach(top)
          ]).
% A bolt stands on its tip; its 10 mm shaft goes through a 10 mm plate.
part_type(bolt,
          [ height(20),
            silhouette([polygon([9.24-0, 4.62-8, -4.62-8, -9.24-0,
                                 -4.62-(-8), 4.62-(-8)])]),
            features([ head-xyzrpy(0, 0, -20, 0, 0, 180),
                       shaft-xyzrpy(0, 0, -10, 0, 0, 0),
                       tip-xyzrpy(0, 0, 0, 0, 0, 0)
                     ]),
            approach(head)
          ]).
part_type(nut,
          [ height(8),
            silhouette([polygon([10-0, 5-8.66, -5-8.66, -10-0,
                                 -5-(-8.66), 5-(-8.66)]),
                        hole(circle(0, 0, 4))]),
            features([ top-xyzrpy(0, 0, -8, 0, 0, 180),
                       bore-xyzrpy(0, 0, -8, 0, 0, 180)
                     ]),
            approach(top)
          ]).
part_type(plate,
          [ height(10),
            silhouette([rect(0, 0, 160, 100, 0),
                        hole(circle(-50, 0, 6)),
                        hole(circle(0, 0, 6)),
                        hole(circle(50, 0, 6))]),
            features([ top-xyzrpy(0, 0, -10, 0, 0, 180),
                       hole1-xyzrpy(-50, 0, -10, 0, 0, 180),
                       hole2-xyzrpy(0, 0, -10, 0, 0, 180),
                       hole3-xyzrpy(50, 0, -10, 0, 0, 180)
                     ]),
            approach(top)
          ]).
part_type(t_section,
          [ height(25),
            silhouette([polygon([-50-50, 50-50, 50-30, 10-30,
                                 10-(-50), -10-(-50), -10-30, -50-30])]),
            features([ top-xyzrpy(0, 40, -25, 0, 0, 180),
                       grasp_point-xyzrpy(0, 40, -20, 0, 0, 0)
                     ]),
            approach(top)
          ]).
part_type(pallet,
          [ height(15),
            silhouette([rect(0, 0, 240, 140, 0)]),
            features([ top-xyzrpy(0, 0, -15, 0, 0, 180),
                       slot1-xyzrpy(-80, -35, -15, 0, 0, 180),
                       slot2-xyzrpy(-80, 35, -15, 0, 0, 180),
                       slot3-xyzrpy(0, -35, -15, 0, 0, 180),
                       slot4-xyzrpy(0, 35, -15, 0, 0, 180),
                       slot5-xyzrpy(80, 0, -15, 0, 0, 180)
                     ]),
            approach(top)
          ]).

% The parts in the cell: name, type, where it is, and whether the world
% model starts with it (known), does not (unknown: the simulated scene has
% it and vision must find it) or starts with it clamped (fixed).
part(pallet,    pallet,    table(350, 350, 0),       known).
part(bolt1,     bolt,      onto(slot1, pallet, 0),   known).
part(bolt2,     bolt,      onto(slot2, pallet, 0),   known).
part(nut,       nut,       onto(slot3, pallet, 0),   known).
part(plate,     plate,     table(450, -300, 0),      fixed).
part(t_section, t_section, table(250, -380, 90),     known).
part(disk,      disk,      table(431.8, 0, 57.89),   unknown).

/*  A test cell for the geometric safety checks (prolog/world/safety.pl,
    tests/world/test_safety.pl): a nut on the head of a bolt standing on
    the table, a second bolt, a tall post to grasp, and a plate with a
    hole.  The table top is at z = 10, not 0, so that table heights are
    not mistaken for the world's z = 0.
*/
cell_format(1).
units(mm, degrees).
robot(tskmstr(robots/excalibur)).
table(z(10), area(-300, -700, 1000, 700)).
part_type(bolt,
          [ height(20),
            silhouette([polygon([9.24-0, 4.62-8, -4.62-8, -9.24-0,
                                 -4.62-(-8), 4.62-(-8)])]),
            features([ head-xyzrpy(0, 0, -20, 0, 0, 180),
                       shaft-xyzrpy(0, 0, -10, 0, 0, 0)
                     ])
          ]).
part_type(nut,
          [ height(8),
            silhouette([polygon([10-0, 5-8.66, -5-8.66, -10-0,
                                 -5-(-8.66), 5-(-8.66)]),
                        hole(circle(0, 0, 4))]),
            features([ top-xyzrpy(0, 0, -8, 0, 0, 180) ])
          ]).
% 80 mm tall, 20 mm across: tall enough for the palm (the gripper box
% beyond its 40 mm fingers) to reach it.
part_type(post,
          [ height(80),
            silhouette([circle(0, 0, 10)]),
            features([ top-xyzrpy(0, 0, -80, 0, 0, 180),
                       grasp_point-xyzrpy(0, 0, -70, 0, 0, 0),
                       low_grasp-xyzrpy(0, 0, -20, 0, 0, 0)
                     ])
          ]).
part_type(plate,
          [ height(10),
            silhouette([rect(0, 0, 100, 60, 0), hole(circle(0, 0, 6))]),
            features([ hole1-xyzrpy(0, 0, -10, 0, 0, 180),
                       top-xyzrpy(30, 0, -10, 0, 0, 180)
                     ])
          ]).
part(bolt,  bolt,  table(400, 0, 0),        known).
part(nut,   nut,   onto(head, bolt, 0),     known).
part(bolt2, bolt,  table(400, 150, 0),      known).
part(post,  post,  table(300, -200, 0),     known).
part(plate, plate, table(550, -200, 0),     fixed).

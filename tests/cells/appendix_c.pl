/*  The cell of thesis appendix C (tests/tasks/test_plan.pl): an object
    library of bolts, nails and nuts, a world model that starts empty,
    and a scene holding one nut under camera 2, which only vision can
    report.  Read as data by cell_load/2 (doc/world.md).
*/

cell_format(1).
units(mm, degrees).

robot(tskmstr(robots/excalibur)).
tool_feature(palm, xyzrpy(0, 0, -40, 0, 0, 0)).

table(z(0), area(-300, -700, 1000, 700)).

camera(2, [ pose(xyzrpy(584.1, 0, 1200, 0, 0, 180)),
            image(512, 128),
            scale(1.25)
          ]).

part_type(bolt,
          [ height(20),
            silhouette([polygon([9.24-0, 4.62-8, -4.62-8, -9.24-0,
                                 -4.62-(-8), 4.62-(-8)])]),
            features([ head-xyzrpy(0, 0, -20, 0, 0, 180),
                       shaft-xyzrpy(0, 0, -10, 0, 0, 0),
                       tip-xyzrpy(0, 0, 0, 0, 0, 0)
                     ])
          ]).
part_type(nail,
          [ height(30),
            silhouette([circle(0, 0, 5)]),
            features([ head-xyzrpy(0, 0, -30, 0, 0, 180),
                       tip-xyzrpy(0, 0, 0, 0, 0, 0)
                     ])
          ]).
part_type(nut,
          [ height(8),
            silhouette([polygon([10-0, 5-8.66, -5-8.66, -10-0,
                                 -5-(-8.66), 5-(-8.66)]),
                        hole(circle(0, 0, 4))]),
            features([ top-xyzrpy(0, 0, -8, 0, 0, 180),
                       bore-xyzrpy(0, 0, -8, 0, 0, 180)
                     ])
          ]).

part(nut, nut, table(431.8, 0, 0), unknown).

/*  A test cell: the block stack of figure 5.18 and a loose plate, with
    the robot base away from the world origin (E not the identity).
*/
cell_format(1).
units(mm, degrees).
robot(tskmstr(robots/excalibur)).
base(xyzrpy(100, 50, 0, 30, 0, 0)).
table(z(0), area(-500, -800, 1200, 800)).
camera(1, [ pose(xyzrpy(500, 100, 1000, 10, 0, 180)),
            image(512, 128),
            scale(1.25)
          ]).
part_type(block,
          [ height(40),
            silhouette([rect(0, 0, 40, 40, 0)]),
            features([ top-xyzrpy(0, 0, -40, 0, 0, 180),
                       grasp_point-xyzrpy(0, 0, -30, 0, 0, 0)
                     ])
          ]).
part_type(plate,
          [ height(10),
            silhouette([rect(0, 0, 160, 100, 0), hole(circle(-50, 0, 6))]),
            features([ hole1-xyzrpy(-50, 0, -10, 0, 0, 180),
                       grasp_point-xyzrpy(20, 0, -5, 0, 0, 0)
                     ])
          ]).
part(block_b, block, table(500, 0, 0), known).
part(block_a, block, onto(top, block_b, 0), known).
part(plate, plate, table(400, -250, 30), known).
part(clamp, block, table(350, 250, 0), fixed).
part(stray, block, table(600, 100, 0), unknown).

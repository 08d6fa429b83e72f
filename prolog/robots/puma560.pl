/*  Unimation PUMA 560, standard DH, as published by the Robotics Toolbox
    for Python (roboticstoolbox/models/DH/Puma560.py; P. Corke and B.
    Armstrong-Helouvry 1994 for the kinematics, Wang & Chen 1991 for the
    limits), with the pedestal d1 = 0.67183 m.  Kept as a reference to
    check the library against published figures.

    Read by kinematics:robot_load/2.  Lengths in metres, angles in degrees.
*/

name(puma560).
length_unit(m).

%   dh(Joint, Type, ThetaOffset, D, A, Alpha)
dh(1, revolute, 0, 0.67183, 0,       90).
dh(2, revolute, 0, 0,       0.4318,   0).
dh(3, revolute, 0, 0.15005, 0.0203, -90).
dh(4, revolute, 0, 0.4318,  0,       90).
dh(5, revolute, 0, 0,       0,      -90).
dh(6, revolute, 0, 0,       0,        0).

limit(1, -160, 160).
limit(2,  -45, 225).
limit(3, -225,  45).
limit(4, -110, 170).
limit(5, -100, 100).
limit(6, -266, 266).

%   No controller of ours drives it; hundredths of a degree as for the
%   Excalibur.
units(1, 100, 1).
units(2, 100, 1).
units(3, 100, 1).
units(4, 100, 1).
units(5, 100, 1).
units(6, 100, 1).

%   The toolbox's qr, "ready": arm straight up.
home([0, 90, -90, 0, 0, 0]).
base(xyzrpy(0, 0, 0, 0, 0, 0)).
tool(xyzrpy(0, 0, 0, 0, 0, 0)).

%   Speeds (doc/kinematics.md): placeholders, not published figures.
%   No controller of ours drives this arm; joint_speed is a modest
%   figure for an interpolated motion, gripper_speed is for a gripper in
%   0..100 units should one be described.
joint_speed(60).
gripper_speed(50).

%   The gripper's volume for the safety checks (doc/kinematics.md), in
%   metres and in the tool frame, which is the flange here (TOOL is the
%   identity): a placeholder for a parallel gripper 120 mm long ahead of
%   the flange, its last 40 mm the fingers.
gripper_box(box(-0.05, -0.015, 0, 0.05, 0.015, 0.12), fingers(0.04)).

/*  RSI Excalibur, the manipulator of the thesis work cell (4.1).

    A STAND-IN.  The thesis gives only: 6 revolute joints, a spherical
    wrist, a reach of about 1 m, +-1.3 mm accuracy, about 4 kg payload,
    and a controller taking joint angles in hundredths of a degree.  Its
    real DH table is not published anywhere we could find, so this is a
    plausible PUMA-like geometry with those properties: shoulder 400 mm
    above the base, upper arm 450 mm, forearm 450 mm, flange 100 mm past
    the wrist centre (1000 mm from the shoulder fully stretched), no
    shoulder offset.  Replace the dh/6, limit/3 and units/3 facts when the
    real figures are known; nothing else depends on them.

    Read by kinematics:robot_load/2 (not consulted).  Lengths in mm,
    angles in degrees.  The facts are described in doc/kinematics.md.
*/

name(excalibur).
length_unit(mm).

%   dh(Joint, Type, ThetaOffset, D, A, Alpha): standard DH, theta = q +
%   ThetaOffset.  The offsets make q = 0 the arm pointing straight up
%   (upper arm vertical, forearm in line with it).
dh(1, revolute,   0.0, 400.0,   0.0,  90.0).
dh(2, revolute,  90.0,   0.0, 450.0,   0.0).
dh(3, revolute, -90.0,   0.0,   0.0, -90.0).
dh(4, revolute,   0.0, 450.0,   0.0,  90.0).
dh(5, revolute,   0.0,   0.0,   0.0, -90.0).
dh(6, revolute,   0.0, 100.0,   0.0,   0.0).

%   limit(Joint, Lo, Hi) of q, degrees.  Joint 6 turns more than a full
%   turn, so most of its angles have two in-limit representations.
limit(1, -170, 170).
limit(2, -100, 100).
limit(3, -160, 160).
limit(4, -180, 180).
limit(5, -120, 120).
limit(6, -270, 270).

%   units(Joint, PerDegree, Sign): the controller's integer for q is
%   round(Sign * PerDegree * q), hundredths of a degree.
units(1, 100, 1).
units(2, 100, 1).
units(3, 100, 1).
units(4, 100, 1).
units(5, 100, 1).
units(6, 100, 1).

%   Home: upper arm up, forearm forward and level, gripper pointing down;
%   the flange 450 mm ahead of the base axis and 750 mm above the base.
home([0, 0, -90, 0, -90, 0]).

%   E: the robot base in the cell.  The cell frame is put at the robot
%   base (z up, x ahead of the robot at q1 = 0), so E is the identity.
base(xyzrpy(0, 0, 0, 0, 0, 0)).

%   TOOL: flange to the centre between the gripper fingertips, 100 mm
%   along the flange's approach axis.
tool(xyzrpy(0, 0, 100, 0, 0, 0)).

%   Gripper: finger gap 0 to 80 mm, commanded as 0 to 100 controller units
%   (OPEN size / CLOSE size, dimensionless in the thesis), linear.
gripper(width(0, 80), units(0, 100)).

%   The gripper's volume for the safety checks (prolog/world/safety.pl):
%   a box in the gripper frame (origin between the fingertips, z out of
%   the gripper), box(X0, Y0, Z0, X1, Y1, Z1), from the flange (z -100)
%   to the fingertips (z 0), wide enough for the fingers fully open
%   (80 mm gap and two 10 mm fingers along x, 30 mm deep along y).  Its
%   last 40 mm towards the fingertips are the fingers, which may enclose
%   the part being grasped; the rest (the palm) may not.
gripper_box(box(-50, -15, -100, 50, 15, 0), fingers(40)).

%   Speeds of the controller's interpolated motion (a stand-in, like the
%   geometry): all joints start and stop together, the largest travel
%   at joint_speed degrees a second; the gripper set point moves at
%   gripper_speed units a second at the same time.  The host's deadline
%   for a motion's OK and the simulated controller's motion time are
%   both computed from these (doc/protocols.md).
joint_speed(30).
gripper_speed(50).

// TSKMSTR kinematics core: homogeneous transforms (thesis appendix A),
// forward kinematics from a standard DH table (A.4) and the closed-form
// inverse kinematics of a 6R arm with a spherical wrist (PUMA-like).
//
// Ordinary C++17 over Eigen, usable without Prolog (see kinematics_bench.cpp).
// Angles are degrees at this interface (the Prolog API's unit), radians
// inside.  Failures are return values; the only exception is Eigen's
// tskmstr::native::assertion_failure on a failed size or index check (a
// bug; eigen_checked.hpp), which the Prolog wrapper's guard reports.
#ifndef TSKMSTR_KINEMATICS_HPP
#define TSKMSTR_KINEMATICS_HPP

#include "eigen_checked.hpp"   // before Eigen

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace tskmstr {
namespace kin {

// An HT [n o a p; 0 0 0 1]: linear() holds the columns n, o, a and
// translation() is p.  Eigen's product (a * b) and inverse(Eigen::Isometry)
// are the A.3 compose and inverse.  A default-constructed Ht is not
// initialised: start from Ht::Identity().
using Ht = Eigen::Isometry3d;

// sin and cos of an angle in degrees, exact at multiples of 90 degrees so
// that Rot(z,90) has true zeros.
struct SinCos {
    double s, c;
};
SinCos sincosd(double deg);

inline Ht ht_compose(const Ht &a, const Ht &b) { return a * b; }   // a.b
// A.3: R' and -R'p; R must be orthonormal.
inline Ht ht_inverse(const Ht &t) { return t.inverse(Eigen::Isometry); }
Ht ht_trans(double x, double y, double z);
Ht ht_rot(char axis, double deg);               // axis 'x', 'y' or 'z'
Ht ht_rot_axis(const Eigen::Vector3d &k, double deg);  // Rot(k, theta)
Ht ht_rpy(double roll, double pitch, double yaw);  // Rz(r).Ry(p).Rx(y)
Ht ht_euler(double phi, double theta, double psi); // Rz(f).Ry(t).Rz(p)
Eigen::Vector3d ht_apply(const Ht &t, const Eigen::Vector3d &v);

// Largest |R'R - I| entry; an HT is accepted as a rotation when this is at
// most kOrthoTol (printed cell files carry about six digits).
double ortho_error(const Eigen::Matrix3d &r);
constexpr double kOrthoTol = 1e-5;
// Also det(R) must be +1 (within the same tolerance): no reflections.
bool is_rotation(const Eigen::Matrix3d &r);

// RPY angles (degrees) of R.  At pitch = +-90 (cos(pitch) below 1e-12)
// yaw is set to 0 and roll carries the whole rotation about z.
struct Rpy {
    double roll, pitch, yaw;
};
Rpy rpy_of(const Eigen::Matrix3d &r);
// ZYZ Euler angles, theta in [0,180].  At theta = 0 or 180 psi is set to 0.
struct Euler {
    double phi, theta, psi;
};
Euler euler_of(const Eigen::Matrix3d &r);

// ---------------------------------------------------------------- robots

enum class JointType { revolute, prismatic };

// One row of a standard DH table.  A revolute joint's variable q is added
// to theta_offset; a prismatic joint's q is added to d.
struct DhJoint {
    JointType type = JointType::revolute;
    double theta_offset = 0;   // degrees
    double d = 0;              // length unit of the robot
    double a = 0;
    double alpha = 0;          // degrees
    double lo = -180, hi = 180;  // limits of q (degrees or length unit)
    // derived
    double salpha = 0, calpha = 1;
};

constexpr int kJoints = 6;
using Joints = std::array<double, kJoints>;

// Configuration bits of one IK solution.
constexpr unsigned kLeft = 1;  // else right: wrist centre ahead of shoulder
constexpr unsigned kDown = 2;  // else up: elbow above shoulder-wrist line
constexpr unsigned kFlip = 4;  // else noflip: sin(theta5) >= 0

struct IkSolution {
    unsigned config;      // kLeft | kDown | kFlip
    Joints q;             // joint variables, degrees, in (-180,180]
};

enum class IkStatus { ok, out_of_reach, no_closed_form };

// What Robot::ik() found: solutions[0 .. count) (the rest is not
// initialised; count is 0 unless status is ok).
struct IkResult {
    IkStatus status = IkStatus::out_of_reach;
    int count = 0;
    std::array<IkSolution, 8> solutions;
};

// What Robot::fit_limits() made of a joint vector.
struct LimitFit {
    Joints q;             // in the limits (clamped where it could not be)
    int first_bad = 0;    // 1-based joint that could not be, 0 if none
    int n_bad = 0;        // how many could not be (when counted)
};

class Robot {
public:
    // Returns "" when the table is usable, else what is wrong.
    std::string set_joints(const std::array<DhJoint, kJoints> &joints);

    const DhJoint &joint(int i) const { return j_[i]; }
    bool has_closed_form() const { return closed_form_; }

    // T6 of the flange in the base frame: A1 A2 ... A6 (A.4).
    Ht fk(const Joints &q) const;

    // All closed-form solutions for T6, at most 8, ordered by config bits
    // (right/up/noflip first).  Angles in (-180,180], no limits applied.
    // hint supplies q1 and q4 where they are free (wrist centre on the
    // shoulder axis, q5 = 0 or 180); pass zeros when there is no current
    // joint vector.  Coinciding branches (stretched elbow, wrist centre on
    // the shoulder cylinder, singular wrist) are returned once.
    IkResult ik(const Ht &t6, const Joints &hint) const;

    // Bring q into the limits by 360-degree shifts of revolute joints,
    // choosing per joint the in-limit value nearest near[i].  first_bad
    // names the first joint that cannot be brought into its limits.  With
    // count_all, n_bad counts all such joints; without, the fit stops at
    // the first (q is then complete only when first_bad is 0).
    LimitFit fit_limits(const Joints &q, const Joints &near,
                        bool count_all = false) const;

private:
    std::array<DhJoint, kJoints> j_{};
    bool closed_form_ = false;
    // closed-form geometry (length unit of the robot)
    double a1_ = 0, d1_ = 0, off_ = 0, a2_ = 0, l3_ = 0, beta_ = 0, d6_ = 0;
    double cb_ = 1, sb_ = 0;  // cos and sin of beta
};


// ------------------------------------------- the sweep's bound pre-test
// The quick test of a gripper pose against the table plane and obstacle
// spheres (safety.pl makes the data: its scene's bounds), for every
// sample of a MOVETO's joint sweep in one call (doc/kinematics.md,
// "The sweep's pre-test").  A thing moves with the gripper: the middle
// c of the box (half sides h, along the gripper frame's axes) round its
// points, a radius r about c enclosing them, its points, and its
// collision spheres, each about c (self) or about its own centre, with
// the obstacle spheres (world) it must stay clear of.  All lengths mm,
// c, points and own centres in the gripper frame.
struct SweepSphere {
    bool self = true;
    double own[3] = {0, 0, 0};
    double r = 0;
    std::vector<std::array<double, 4>> obstacles;   // x, y, z, radius
};

struct SweepThing {
    double c[3] = {0, 0, 0};
    double r = 0;
    double h[3] = {0, 0, 0};
    std::vector<std::array<double, 3>> points;
    std::vector<SweepSphere> spheres;
};

struct SweepTest {
    double table_z = 0, tol = 0;
    std::vector<SweepThing> things;
};

// True when, at gripper pose g, every thing is above the table (its
// sphere's lowest point, else its box's, else each of its points at
// most tol below table_z) and each of its spheres is clear of every
// obstacle sphere (they overlap by at most tol).  The arithmetic is
// safety.pl's quick test (quick_/5 without its memo), operation for
// operation in the same order, so that `true` here is `clear` there.
bool sweep_pose_clear(const SweepTest &test, const Ht &g);

}  // namespace kin
}  // namespace tskmstr

#endif

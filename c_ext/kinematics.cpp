// TSKMSTR kinematics core; see kinematics.hpp and doc/kinematics.md.
#include "kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace tskmstr {
namespace kin {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

constexpr double kRad = 180.0 / kPi;
// Below this |sin(theta5)| the wrist is singular (q4 takes the hint).  Any
// non-zero value would do for the arithmetic, since theta6 is solved from
// theta4 and theta5; the threshold is at rounding level so that a wrist
// that is straight "up to rounding" keeps the current q4 instead of an
// arbitrary one, while the pose error it causes stays below 1e-12 rad.
constexpr double kWristSingular = 1e-12;

inline double deg_of(double rad) { return rad * kRad; }

// Angle in degrees into (-180, 180].
inline double wrap180(double deg)
{
    double w = std::remainder(deg, 360.0);  // [-180, 180]
    return w <= -180.0 ? w + 360.0 : w;
}

// The same for an angle known to lie within (-540, 540]: no division.
inline double wrap180_fast(double deg)
{
    if (deg > 180.0)
        deg -= 360.0;
    else if (deg <= -180.0)
        deg += 360.0;
    if (deg > 180.0 || deg <= -180.0)
        return wrap180(deg);
    return deg;
}

inline Eigen::Matrix3d rot_z_sc(double s, double c)
{
    Eigen::Matrix3d r;
    r << c, -s, 0,
         s,  c, 0,
         0,  0, 1;
    return r;
}

// Rot(axis, deg) as a 3x3 matrix, exact at multiples of 90 degrees.
Eigen::Matrix3d rot_matrix(char axis, double deg)
{
    const SinCos sc = sincosd(deg);
    const double s = sc.s, c = sc.c;
    Eigen::Matrix3d r;
    switch (axis) {
    case 'x':
        r << 1, 0, 0,
             0, c, -s,
             0, s, c;
        return r;
    case 'y':
        r << c, 0, s,
             0, 1, 0,
            -s, 0, c;
        return r;
    default:
        return rot_z_sc(s, c);
    }
}

}  // namespace

SinCos sincosd(double deg)
{
    // remainder() is exact, and skipped in the common case.
    double w = std::fabs(deg) <= 180.0 ? deg : std::remainder(deg, 360.0);
    if (w == 0.0)
        return {0.0, 1.0};
    if (w == 90.0)
        return {1.0, 0.0};
    if (w == -90.0)
        return {-1.0, 0.0};
    if (w == 180.0 || w == -180.0)
        return {0.0, -1.0};
    return {std::sin(w * kDeg), std::cos(w * kDeg)};
}

Ht ht_trans(double x, double y, double z)
{
    Ht t = Ht::Identity();
    t.translation() << x, y, z;
    return t;
}

Ht ht_rot(char axis, double deg)
{
    return Ht(rot_matrix(axis, deg));
}

Ht ht_rot_axis(const Eigen::Vector3d &k, double deg)
{
    Ht t = Ht::Identity();
    double n = k.norm();
    if (n > 0.0)
        t.linear() = Eigen::AngleAxisd(deg * kDeg, k / n).toRotationMatrix();
    return t;
}

Ht ht_rpy(double roll, double pitch, double yaw)
{
    return Ht(rot_matrix('z', roll) * rot_matrix('y', pitch)
              * rot_matrix('x', yaw));
}

Ht ht_euler(double phi, double theta, double psi)
{
    return Ht(rot_matrix('z', phi) * rot_matrix('y', theta)
              * rot_matrix('z', psi));
}

Eigen::Vector3d ht_apply(const Ht &t, const Eigen::Vector3d &v)
{
    return t.linear() * v + t.translation();
}

double ortho_error(const Eigen::Matrix3d &r)
{
    return (r.transpose() * r - Eigen::Matrix3d::Identity())
        .cwiseAbs().maxCoeff();
}

bool is_rotation(const Eigen::Matrix3d &r)
{
    return ortho_error(r) <= kOrthoTol
        && std::fabs(r.determinant() - 1.0) <= kOrthoTol;
}

Rpy rpy_of(const Eigen::Matrix3d &r)
{
    double roll, pitch, yaw;
    // R = Rz(f) Ry(t) Rx(p): n = (cf ct, sf ct, -st), o_z = ct sp,
    // a_z = ct cp.
    double cp = std::hypot(r(0, 0), r(1, 0));
    pitch = deg_of(std::atan2(-r(2, 0), cp));
    if (cp < 1e-12) {
        // Gimbal lock: with yaw 0, o = (-sf, cf, 0) for pitch +-90.
        pitch = r(2, 0) < 0 ? 90.0 : -90.0;
        yaw = 0.0;
        roll = deg_of(std::atan2(-r(0, 1), r(1, 1)));
    } else {
        roll = deg_of(std::atan2(r(1, 0), r(0, 0)));
        yaw = deg_of(std::atan2(r(2, 1), r(2, 2)));
    }
    return {roll, pitch, yaw};
}

Euler euler_of(const Eigen::Matrix3d &r)
{
    double phi, theta, psi;
    // R = Rz(f) Ry(t) Rz(p): a = (cf st, sf st, ct),
    // third row = (-st cp, st sp, ct).
    double st = std::hypot(r(0, 2), r(1, 2));
    if (st < 1e-12) {
        psi = 0.0;
        if (r(2, 2) > 0) {
            theta = 0.0;
            phi = deg_of(std::atan2(r(1, 0), r(0, 0)));
        } else {
            theta = 180.0;
            phi = deg_of(std::atan2(-r(1, 0), -r(0, 0)));
        }
    } else {
        theta = deg_of(std::atan2(st, r(2, 2)));
        phi = deg_of(std::atan2(r(1, 2), r(0, 2)));
        psi = deg_of(std::atan2(r(2, 1), -r(2, 0)));
    }
    return {phi, theta, psi};
}

// ---------------------------------------------------------------- robots

std::string Robot::set_joints(const std::array<DhJoint, kJoints> &joints)
{
    for (int i = 0; i < kJoints; i++) {
        const DhJoint &jt = joints[i];
        if (!std::isfinite(jt.theta_offset) || !std::isfinite(jt.d)
            || !std::isfinite(jt.a) || !std::isfinite(jt.alpha)
            || !std::isfinite(jt.lo) || !std::isfinite(jt.hi))
            return "joint " + std::to_string(i + 1) + ": not finite";
        if (jt.lo > jt.hi)
            return "joint " + std::to_string(i + 1)
                 + ": lower limit above upper";
    }
    j_ = joints;
    for (DhJoint &jt : j_) {
        const SinCos sc = sincosd(jt.alpha);
        jt.salpha = sc.s;
        jt.calpha = sc.c;
    }

    // The closed form below is for the PUMA-like class: six revolute
    // joints, alpha = 90 0 -90 90 -90 0, a4 = a5 = a6 = 0, d5 = 0 (a
    // spherical wrist), a2 > 0 and a forearm of non-zero length.
    static const double alphas[kJoints] = {90, 0, -90, 90, -90, 0};
    closed_form_ = true;
    for (int i = 0; i < kJoints; i++) {
        if (j_[i].type != JointType::revolute
            || std::fabs(wrap180(j_[i].alpha - alphas[i])) > 1e-9)
            closed_form_ = false;
    }
    if (j_[3].a != 0 || j_[4].a != 0 || j_[5].a != 0 || j_[4].d != 0)
        closed_form_ = false;
    a1_ = j_[0].a;
    d1_ = j_[0].d;
    off_ = j_[1].d + j_[2].d;
    a2_ = j_[1].a;
    l3_ = std::hypot(j_[2].a, j_[3].d);
    beta_ = std::atan2(j_[3].d, j_[2].a);
    cb_ = l3_ > 0 ? j_[2].a / l3_ : 1.0;
    sb_ = l3_ > 0 ? j_[3].d / l3_ : 0.0;
    d6_ = j_[5].d;
    if (!(a2_ > 0) || !(l3_ > 0))
        closed_form_ = false;
    return "";
}

Ht Robot::fk(const Joints &q) const
{
    // T = T A_i with A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), done column by
    // column: R Rz(theta) then Rx(alpha), p += R (a ct, a st, d).
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < kJoints; i++) {
        const DhJoint &jt = j_[i];
        double theta = jt.theta_offset, d = jt.d;
        if (jt.type == JointType::revolute)
            theta += q[i];
        else
            d += q[i];
        const SinCos sc = sincosd(theta);
        const double st = sc.s, ct = sc.c;
        Eigen::Vector3d c0 = ct * R.col(0) + st * R.col(1);
        Eigen::Vector3d c1 = ct * R.col(1) - st * R.col(0);
        p += jt.a * c0 + d * R.col(2);
        Eigen::Vector3d c2 = R.col(2);
        R.col(0) = c0;
        R.col(1) = jt.calpha * c1 + jt.salpha * c2;
        R.col(2) = jt.calpha * c2 - jt.salpha * c1;
    }
    Ht t = Ht::Identity();
    t.linear() = R;
    t.translation() = p;
    return t;
}

IkResult Robot::ik(const Ht &t6, const Joints &hint) const
{
    // Mostly algebraic: sines and cosines are carried as vector components
    // and atan2 is called once per joint angle reported (about 20 calls
    // for 8 solutions), which keeps all 8 solutions near a microsecond.
    IkResult res;
    int &count = res.count;
    if (!closed_form_) {
        res.status = IkStatus::no_closed_form;
        return res;
    }
    const Eigen::Matrix3d t6r = t6.linear();
    const Eigen::Vector3d t6p = t6.translation();

    const double scale = std::fabs(a1_) + std::fabs(d1_) + std::fabs(off_)
                       + a2_ + l3_ + std::fabs(d6_);
    // Branches closer than tol coincide: a few hundred times the rounding
    // of a pose computed by fk(), and small enough that taking one for the
    // other moves the flange by less than 1e-9 of the robot's size.
    const double tol = 1e-13 * scale;

    // Wrist centre: the flange origin moved back along a by d6.
    const Eigen::Vector3d pw = t6p - d6_ * t6r.col(2);
    const double rho = std::sqrt(pw.x() * pw.x() + pw.y() * pw.y());
    if (rho < std::fabs(off_) - tol)
        return res;                      // inside the shoulder cylinder

    // Joint 1: pw_x s1 - pw_y c1 = off (the shoulder offset d2 + d3), so
    // theta1 = phi + asin(off/rho) (right) or phi + pi - asin(off/rho)
    // (left), phi the azimuth of the wrist centre.
    double c1s[2], s1s[2];
    int n1;
    if (rho <= tol) {
        // Wrist centre on the shoulder axis (possible when off = 0):
        // theta1 is free; take the hint, and its opposite for left.
        const double th = (hint[0] + j_[0].theta_offset) * kDeg;
        c1s[0] = std::cos(th);
        s1s[0] = std::sin(th);
        c1s[1] = -c1s[0];
        s1s[1] = -s1s[0];
        n1 = 2;
    } else {
        const double cphi = pw.x() / rho, sphi = pw.y() / rho;
        const double sa = std::clamp(off_ / rho, -1.0, 1.0);
        const double ca = std::sqrt(std::max(0.0, 1.0 - sa * sa));
        c1s[0] = cphi * ca - sphi * sa;      // cos(phi + as)
        s1s[0] = sphi * ca + cphi * sa;
        c1s[1] = -cphi * ca - sphi * sa;     // cos(phi + pi - as)
        s1s[1] = -sphi * ca + cphi * sa;
        n1 = rho - std::fabs(off_) <= tol ? 1 : 2;
    }

    const double sum = a2_ + l3_, dif = std::fabs(a2_ - l3_);
    const double k2 = 2 * a2_ * l3_;
    for (int i1 = 0; i1 < n1; i1++) {
        const double c1 = c1s[i1], s1 = s1s[i1];
        const double th1 = std::atan2(s1, c1);
        // Planar 2-link problem in the plane of joints 2 and 3: link a2,
        // then the forearm of length l3 at angle beta to x3.
        const double x = pw.x() * c1 + pw.y() * s1 - a1_;
        const double y = pw.z() - d1_;
        const double d2 = x * x + y * y;
        const double d = std::sqrt(d2);
        if (d > sum + tol || d < dif - tol)
            continue;                     // out of reach for this shoulder
        // cos(psi) = K by the cosine rule; sin(psi) from (1-K)(1+K) in
        // factored form, which keeps its precision near the stretched and
        // folded elbow.  Within tol of either the elbow is singular: psi
        // is 0 or 180 and up/down coincide.
        double cpsi, spsi_abs;
        int n2 = 2;
        if (sum - d <= tol) {
            cpsi = 1.0; spsi_abs = 0.0; n2 = 1;
        } else if (d - dif <= tol) {
            cpsi = -1.0; spsi_abs = 0.0; n2 = 1;
        } else {
            const double one_minus_k = (sum - d) * (sum + d) / k2;
            const double one_plus_k = (d - dif) * (d + dif) / k2;
            cpsi = (d2 - a2_ * a2_ - l3_ * l3_) / k2;
            spsi_abs = std::sqrt(one_minus_k * one_plus_k);
        }
        const double psi_abs = std::atan2(spsi_abs, cpsi);
        for (int i2 = 0; i2 < n2; i2++) {
            // Elbow up: psi < 0 for the right arm, psi > 0 for the left.
            const bool down = i2 == 1;
            const double sign = (i1 == 0) == down ? 1.0 : -1.0;
            const double spsi = sign * spsi_abs;
            const double th3 = sign * psi_abs - beta_;
            // theta2 = atan2(y, x) - atan2(l3 spsi, a2 + l3 cpsi); the
            // second vector has length d (cosine rule).
            const double u = a2_ + l3_ * cpsi, v = l3_ * spsi;
            double c2 = 1.0, s2 = 0.0;
            if (d2 > tol * tol) {
                const double inv = 1.0 / d2;
                c2 = (x * u + y * v) * inv;
                s2 = (y * u - x * v) * inv;
            }
            const double th2 = std::atan2(s2, c2);
            // Forearm direction (angle theta2 + theta3 + beta), then
            // rotate back by beta for theta2 + theta3.
            const double inv_l3 = 1.0 / l3_;
            const double cf = (x - a2_ * c2) * inv_l3;
            const double sf = (y - a2_ * s2) * inv_l3;
            const double c23 = cf * cb_ + sf * sb_;
            const double s23 = sf * cb_ - cf * sb_;

            // R03 = Rz(t1) Rx(90) Rz(t2 + t3) Rx(-90); wrist M = R03' R.
            // Rz(t1) Rx(90) = [c1 0 s1; s1 0 -c1; 0 1 0]
            // Rz(t23) Rx(-90) = [c23 0 -s23; s23 0 c23; 0 -1 0]
            Eigen::Matrix3d r03;
            r03 << c1 * c23, -s1, -c1 * s23,
                   s1 * c23,  c1, -s1 * s23,
                   s23,       0,   c23;
            const Eigen::Matrix3d m = r03.transpose() * t6r;
            // M = Rz(t4) Ry(-t5) Rz(t6): third column (-c4 s5, -s4 s5, c5).
            const double s5 = std::sqrt(m(0, 2) * m(0, 2) + m(1, 2) * m(1, 2));
            const double c5 = m(2, 2);
            double s4, c4, th4;
            int nw;
            if (s5 < kWristSingular) {
                // Singular wrist: only t4 + t6 (or t6 - t4) is fixed; t4
                // takes the hint.
                th4 = (hint[3] + j_[3].theta_offset) * kDeg;
                s4 = std::sin(th4);
                c4 = std::cos(th4);
                nw = 1;
            } else {
                const double inv = -1.0 / s5;
                c4 = m(0, 2) * inv;
                s4 = m(1, 2) * inv;
                th4 = std::atan2(s4, c4);
                nw = 2;
            }
            const double n5 = std::sqrt(s5 * s5 + c5 * c5);
            const double th5 = std::atan2(s5, c5);
            // Rz(t6) = Ry(t5) Rz(-t4) M; only its first column is needed.
            const double u0 = c4 * m(0, 0) + s4 * m(1, 0);   // Rz(-t4) M
            const double u1 = -s4 * m(0, 0) + c4 * m(1, 0);
            const double n0 = (c5 * u0 + s5 * m(2, 0)) / n5;  // Ry(t5) .
            const double th6 = std::atan2(u1, n0);
            const double th[kJoints] = {th1, th2, th3, th4, th5, th6};
            for (int iw = 0; iw < nw; iw++) {
                IkSolution &sol = res.solutions[count];
                bool finite = true;
                for (int j = 0; j < kJoints; j++) {
                    double t = th[j];
                    if (iw == 1 && j >= 3)
                        t = j == 4 ? -t : t + kPi;
                    sol.q[j] = wrap180_fast(deg_of(t) - j_[j].theta_offset);
                    finite = finite && std::isfinite(sol.q[j]);
                }
                if (!finite)
                    continue;
                sol.config = (i1 == 1 ? kLeft : 0u) | (down ? kDown : 0u)
                           | (iw == 1 ? kFlip : 0u);
                count++;
            }
        }
    }
    res.status = count > 0 ? IkStatus::ok : IkStatus::out_of_reach;
    return res;
}

LimitFit Robot::fit_limits(const Joints &q, const Joints &near,
                           bool count_all) const
{
    constexpr double eps = 1e-9;
    LimitFit fit;
    int &first = fit.first_bad, &n_bad = fit.n_bad;
    Joints &out = fit.q;
    for (int i = 0; i < kJoints; i++) {
        const DhJoint &jt = j_[i];
        double v = q[i];
        bool in = true;
        if (jt.type == JointType::revolute) {
            if (v >= jt.lo && v <= jt.hi && std::fabs(v - near[i]) <= 180.0) {
                // In limits and already the representation nearest near
                // (or tied with it): the common case, no shift.
            } else {
                double kmin = std::ceil((jt.lo - eps - v) / 360.0);
                double kmax = std::floor((jt.hi + eps - v) / 360.0);
                if (kmin > kmax) {
                    in = false;
                } else {
                    double k = std::round((near[i] - v) / 360.0);
                    v += 360.0 * std::clamp(k, kmin, kmax);
                }
            }
        } else {
            in = v >= jt.lo - eps && v <= jt.hi + eps;
        }
        if (!in) {
            if (first == 0)
                first = i + 1;
            n_bad++;
            if (!count_all)
                return fit;
        }
        out[i] = std::clamp(v, jt.lo, jt.hi);
    }
    return fit;
}


// ------------------------------------------- the sweep's bound pre-test

namespace {

// safety.pl's point_world_/3: P + X N + Y O + Z A, left to right.
void point_world(const Ht &g, const double v[3], double w[3])
{
    const auto &m = g.matrix();
    for (int i = 0; i < 3; i++)
        w[i] = m(i, 3) + v[0] * m(i, 0) + v[1] * m(i, 1) + v[2] * m(i, 2);
}

// moving_above_/7's test of one thing whose middle is at height zb.
bool thing_above(const SweepThing &t, const Ht &g, double zb, double low,
                 double table_z, double tol)
{
    if (zb - t.r >= low)
        return true;
    const auto &m = g.matrix();
    const double nz = m(2, 0), oz = m(2, 1), az = m(2, 2), pz = m(2, 3);
    if (zb - (std::fabs(nz) * t.h[0] + std::fabs(oz) * t.h[1]
              + std::fabs(az) * t.h[2]) - 1.0e-6 >= low)
        return true;
    for (const auto &p : t.points) {
        const double wz = pz + p[0] * nz + p[1] * oz + p[2] * az;
        if (table_z - wz > tol)
            return false;
    }
    return true;
}

// margin_/8: fails (false) when a sphere of radius ra about x meets an
// obstacle sphere by more than tol.
bool sphere_clear(const double x[3], double ra,
                  const std::vector<std::array<double, 4>> &obs, double tol)
{
    for (const auto &s : obs) {
        const double l = ra + s[3] - tol;
        if (l <= 0)
            continue;
        const double dx = x[0] - s[0], dy = x[1] - s[1], dz = x[2] - s[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (!(d2 >= l * l))
            return false;
    }
    return true;
}

}  // namespace

bool sweep_pose_clear(const SweepTest &test, const Ht &g)
{
    const double low = test.table_z - test.tol;
    for (const auto &t : test.things) {
        double v[3];
        point_world(g, t.c, v);
        if (!thing_above(t, g, v[2], low, test.table_z, test.tol))
            return false;
    }
    for (const auto &t : test.things) {
        double v[3];
        point_world(g, t.c, v);
        for (const auto &s : t.spheres) {
            double w[3];
            if (s.self) {
                w[0] = v[0];
                w[1] = v[1];
                w[2] = v[2];
            } else {
                point_world(g, s.own, w);
            }
            if (!sphere_clear(w, s.r, s.obstacles, test.tol))
                return false;
        }
    }
    return true;
}

}  // namespace kin
}  // namespace tskmstr

// SWI-Prolog foreign wrapper of the kinematics core (kinematics.hpp).
//
// Written against SWI-Prolog.h: the HT predicates are called thousands of
// times per query, so they read and build their terms directly (one
// PL_unify_term per HT) and check every argument themselves; they are the
// public predicates of module kinematics.  The robot predicates are private
// (trailing _) behind Prolog wrappers in prolog/kinematics.pl.
//
// Nothing escapes: every predicate body runs inside the shared guard
// (native_guard.hpp), which turns anything thrown (std::bad_alloc, a
// failed Eigen check, any other exception) into
// error(tskmstr(native(kinematics4pl, What, Detail)), _).
#include "kinematics.hpp"      // first: eigen_checked.hpp before Eigen
#include "native_guard.hpp"

#include <cmath>
#include <memory>

using namespace tskmstr::kin;

namespace {

functor_t F_ht4, F_v3, F_xyzrpy6, F_euler3, F_minus2, F_dh5, F_config3;
functor_t F_solutions1, F_nearest2, F_out_of_joint_range2;
atom_t A_x, A_y, A_z, A_revolute, A_prismatic;
atom_t A_left, A_right, A_up, A_down, A_flip, A_noflip;
atom_t A_all, A_limits, A_nearest, A_out_of_reach, A_no_closed_form;

template <class F>
foreign_t guard(F &&body)
{
    return tskmstr::native::guard("kinematics4pl", body);
}

// A finite number (integers and rationals are converted).
bool get_num(term_t t, double &d)
{
    if (PL_get_float(t, &d)) {
        if (std::isfinite(d))
            return true;
        return PL_domain_error("finite_number", t);
    }
    if (PL_is_variable(t))
        return PL_instantiation_error(t);
    if (PL_is_number(t))            // an integer too big for a double
        return PL_domain_error("finite_number", t);
    return PL_type_error("number", t);
}

// The numeric arguments of t, whose functor must be f; a type error names
// `whole` as a `type`.
bool get_num_args(term_t t, functor_t f, double *out, term_t whole,
                  const char *type)
{
    if (!PL_is_functor(t, f)) {
        if (PL_is_variable(t))
            return PL_instantiation_error(t);
        return PL_type_error(type, whole);
    }
    term_t x = PL_new_term_ref();
    const size_t arity = PL_functor_arity(f);
    for (size_t i = 0; i < arity; i++) {
        _PL_get_arg(i + 1, t, x);
        if (!get_num(x, out[i]))
            return false;
    }
    return true;
}

// v(X,Y,Z)
bool get_v3(term_t v, double out[3], term_t whole, const char *type)
{
    return get_num_args(v, F_v3, out, whole, type);
}

bool get_ht(term_t t, Ht &ht)
{
    if (!PL_is_functor(t, F_ht4)) {
        if (PL_is_variable(t))
            return PL_instantiation_error(t);
        return PL_type_error("ht", t);
    }
    term_t v = PL_new_term_ref();
    double c[3];
    ht = Ht::Identity();
    for (int i = 0; i < 4; i++) {
        _PL_get_arg(i + 1, t, v);
        if (!get_v3(v, c, t, "ht"))
            return false;
        if (i < 3)
            ht.linear().col(i) << c[0], c[1], c[2];
        else
            ht.translation() << c[0], c[1], c[2];
    }
    return true;
}

// An HT whose rotation part is orthonormal with det +1 (within kOrthoTol).
bool get_rigid_ht(term_t t, Ht &ht)
{
    if (!get_ht(t, ht))
        return false;
    if (!is_rotation(ht.linear()))
        return PL_domain_error("orthonormal_ht", t);
    return true;
}

// x + 0.0 turns -0.0 into 0.0, so that results print and compare (==)
// as the user expects.
inline double nz(double x) { return x + 0.0; }

bool unify_ht(term_t t, const Ht &h)
{
    const Eigen::Matrix3d r = h.linear().unaryExpr(&nz);
    const Eigen::Vector3d p = h.translation().unaryExpr(&nz);
    return PL_unify_term(t, PL_FUNCTOR, F_ht4,
        PL_FUNCTOR, F_v3, PL_FLOAT, r(0, 0), PL_FLOAT, r(1, 0),
                          PL_FLOAT, r(2, 0),
        PL_FUNCTOR, F_v3, PL_FLOAT, r(0, 1), PL_FLOAT, r(1, 1),
                          PL_FLOAT, r(2, 1),
        PL_FUNCTOR, F_v3, PL_FLOAT, r(0, 2), PL_FLOAT, r(1, 2),
                          PL_FLOAT, r(2, 2),
        PL_FUNCTOR, F_v3, PL_FLOAT, p.x(), PL_FLOAT, p.y(),
                          PL_FLOAT, p.z());
}

// A proper list of exactly kJoints numbers.  The errors are those of
// must_be(list(number), L) plus domain_error(joint_vector_of_length_6, L),
// so the Prolog wrappers need not check first.
bool get_joints(term_t list, Joints &q)
{
    size_t len;
    switch (PL_skip_list(list, 0, &len)) {
    case PL_LIST:
        break;
    case PL_PARTIAL_LIST:
        return PL_instantiation_error(list);
    default: {
        term_t ex = PL_new_term_ref();
        return PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2,
                             PL_FUNCTOR_CHARS, "type_error", 2,
                             PL_FUNCTOR_CHARS, "list", 1,
                             PL_CHARS, "number",
                             PL_TERM, list, PL_VARIABLE)
            && PL_raise_exception(ex);
    }
    }
    term_t tail = PL_copy_term_ref(list), head = PL_new_term_ref();
    for (int i = 0; PL_get_list(tail, head, tail); i++) {
        if (i >= kJoints || !get_num(head, q[i])) {
            if (i >= kJoints)
                break;
            return false;
        }
    }
    if (len != kJoints)
        return PL_domain_error("joint_vector_of_length_6", list);
    return true;
}

// ------------------------------------------------------------ HT predicates

foreign_t pl_ht_compose(term_t a, term_t b, term_t ab)
{
    return guard([&] {
        Ht ha, hb;
        return get_ht(a, ha) && get_ht(b, hb)
            && unify_ht(ab, ht_compose(ha, hb));
    });
}

foreign_t pl_ht_compose_list(term_t list, term_t out)
{
    return guard([&] {
        size_t len;
        if (PL_skip_list(list, 0, &len) != PL_LIST) {
            if (PL_is_variable(list))
                return (foreign_t)PL_instantiation_error(list);
            return (foreign_t)PL_type_error("list", list);
        }
        term_t tail = PL_copy_term_ref(list), head = PL_new_term_ref();
        Ht acc = Ht::Identity(), h;
        for (size_t i = 1; PL_get_list(tail, head, tail); i++) {
            if (!get_ht(head, h))
                return (foreign_t)FALSE;
            acc = ht_compose(acc, h);
            if (i % 4096 == 0 && PL_handle_signals() < 0)
                return (foreign_t)FALSE;
        }
        return (foreign_t)unify_ht(out, acc);
    });
}

foreign_t pl_ht_inverse(term_t t, term_t inv)
{
    return guard([&] {
        Ht h;
        return get_rigid_ht(t, h) && unify_ht(inv, ht_inverse(h));
    });
}

foreign_t pl_ht_trans(term_t x, term_t y, term_t z, term_t t)
{
    return guard([&] {
        double v[3];
        return get_num(x, v[0]) && get_num(y, v[1]) && get_num(z, v[2])
            && unify_ht(t, ht_trans(v[0], v[1], v[2]));
    });
}

foreign_t pl_ht_rot(term_t axis, term_t deg, term_t t)
{
    return guard([&] {
        atom_t a;
        double d;
        if (!PL_get_atom(axis, &a)) {
            if (PL_is_variable(axis))
                return (foreign_t)PL_instantiation_error(axis);
            return (foreign_t)PL_type_error("atom", axis);
        }
        char c = a == A_x ? 'x' : a == A_y ? 'y' : a == A_z ? 'z' : 0;
        if (!c)
            return (foreign_t)PL_domain_error("axis", axis);
        return (foreign_t)(get_num(deg, d) && unify_ht(t, ht_rot(c, d)));
    });
}

foreign_t pl_ht_rot_axis(term_t k, term_t deg, term_t t)
{
    return guard([&] {
        double v[3], d;
        if (!get_v3(k, v, k, "vector") || !get_num(deg, d))
            return false;
        Eigen::Vector3d kv(v[0], v[1], v[2]);
        if (kv.norm() == 0.0)
            return (bool)PL_domain_error("non_zero_vector", k);
        return unify_ht(t, ht_rot_axis(kv, d));
    });
}

foreign_t pl_ht_rpy(term_t r, term_t p, term_t y, term_t t)
{
    return guard([&] {
        double a[3];
        return get_num(r, a[0]) && get_num(p, a[1]) && get_num(y, a[2])
            && unify_ht(t, ht_rpy(a[0], a[1], a[2]));
    });
}

foreign_t pl_xyzrpy_ht(term_t xyzrpy, term_t t)
{
    return guard([&] {
        double v[6];
        if (!get_num_args(xyzrpy, F_xyzrpy6, v, xyzrpy, "xyzrpy"))
            return false;
        Ht h = ht_rpy(v[3], v[4], v[5]);
        h.translation() << v[0], v[1], v[2];
        return unify_ht(t, h);
    });
}

foreign_t pl_ht_xyzrpy(term_t t, term_t xyzrpy)
{
    return guard([&] {
        Ht h;
        if (!get_rigid_ht(t, h))
            return false;
        const Rpy a = rpy_of(h.linear());
        const Eigen::Vector3d p = h.translation();
        return (bool)PL_unify_term(xyzrpy, PL_FUNCTOR, F_xyzrpy6,
            PL_FLOAT, nz(p.x()), PL_FLOAT, nz(p.y()), PL_FLOAT, nz(p.z()),
            PL_FLOAT, nz(a.roll), PL_FLOAT, nz(a.pitch),
            PL_FLOAT, nz(a.yaw));
    });
}

foreign_t pl_euler_ht(term_t euler, term_t t)
{
    return guard([&] {
        double v[3];
        return get_num_args(euler, F_euler3, v, euler, "euler")
            && unify_ht(t, ht_euler(v[0], v[1], v[2]));
    });
}

foreign_t pl_ht_euler(term_t t, term_t euler)
{
    return guard([&] {
        Ht h;
        if (!get_rigid_ht(t, h))
            return false;
        const Euler e = euler_of(h.linear());
        return (bool)PL_unify_term(euler, PL_FUNCTOR, F_euler3,
            PL_FLOAT, nz(e.phi), PL_FLOAT, nz(e.theta), PL_FLOAT, nz(e.psi));
    });
}

foreign_t pl_ht_apply(term_t t, term_t v, term_t out)
{
    return guard([&] {
        Ht h;
        double c[3];
        if (!get_ht(t, h) || !get_v3(v, c, v, "vector"))
            return false;
        Eigen::Vector3d r = ht_apply(h, Eigen::Vector3d(c[0], c[1], c[2]));
        return (bool)PL_unify_term(out, PL_FUNCTOR, F_v3,
            PL_FLOAT, nz(r.x()), PL_FLOAT, nz(r.y()), PL_FLOAT, nz(r.z()));
    });
}

foreign_t pl_ht_is_rigid(term_t t)
{
    return guard([&] {
        Ht h;
        return get_ht(t, h) && is_rotation(h.linear());
    });
}

// ht_identity_test_(+HT, -R): R is true when HT is ht/4 of four v/3 whose
// twelve numbers (floats or integers of 64 bits) are those of the
// identity (=:= 1 on the diagonal, =:= 0 elsewhere), false when they are
// numbers of that kind and not, unknown for anything else (the Prolog
// definition of ht_is_identity/1 then decides, raising its errors).
// Never raises.
foreign_t pl_ht_identity_test(term_t t, term_t r)
{
    static atom_t a_true = PL_new_atom("true");
    static atom_t a_false = PL_new_atom("false");
    static atom_t a_unknown = PL_new_atom("unknown");
    atom_t answer = a_unknown;
    if (PL_is_functor(t, F_ht4)) {
        term_t v = PL_new_term_ref();
        term_t x = PL_new_term_ref();
        bool numbers = true, identity = true;
        for (int i = 0; i < 4 && numbers; i++) {
            _PL_get_arg(i + 1, t, v);
            if (!PL_is_functor(v, F_v3)) {
                numbers = false;
                break;
            }
            for (int j = 0; j < 3; j++) {
                _PL_get_arg(j + 1, v, x);
                const bool one = (i == j);
                double d;
                int64_t n;
                if (PL_is_float(x) && PL_get_float(x, &d)) {
                    if (!(d == (one ? 1.0 : 0.0)))
                        identity = false;
                } else if (PL_is_integer(x) && PL_get_int64(x, &n)) {
                    if (n != (one ? 1 : 0))
                        identity = false;
                } else {
                    numbers = false;
                    break;
                }
            }
        }
        if (numbers)
            answer = identity ? a_true : a_false;
    }
    return PL_unify_atom(r, answer);
}

// ------------------------------------------------------------ robot blobs

// Each <kinematics_robot>(Address) atom owns its Robot.
tskmstr::native::OwnedBlob<Robot> robot_blob("kinematics_robot");

bool get_robot(term_t t, const Robot *&r)
{
    if ((r = robot_blob.get(t)))
        return true;
    if (PL_is_variable(t))
        return PL_instantiation_error(t);
    return PL_type_error("kinematics_robot", t);
}

// robot_new_(+DhRows, +Limits, -Blob): DhRows is a list of six
// dh(Type, ThetaOffset, D, A, Alpha), Limits a list of six Lo-Hi.
foreign_t pl_robot_new(term_t dh, term_t limits, term_t blob)
{
    return guard([&] {
        std::array<DhJoint, kJoints> js{};
        size_t len;
        if (PL_skip_list(dh, 0, &len) != PL_LIST || len != kJoints)
            return (foreign_t)PL_type_error("dh_table", dh);
        if (PL_skip_list(limits, 0, &len) != PL_LIST || len != kJoints)
            return (foreign_t)PL_type_error("joint_limits", limits);
        term_t tail = PL_copy_term_ref(dh), head = PL_new_term_ref();
        term_t a = PL_new_term_ref();
        for (int i = 0; PL_get_list(tail, head, tail); i++) {
            atom_t type;
            double v[4];
            if (!PL_is_functor(head, F_dh5))
                return (foreign_t)PL_type_error("dh", head);
            _PL_get_arg(1, head, a);
            if (!PL_get_atom(a, &type)
                || (type != A_revolute && type != A_prismatic))
                return (foreign_t)PL_domain_error("joint_type", a);
            for (int k = 0; k < 4; k++) {
                _PL_get_arg(k + 2, head, a);
                if (!get_num(a, v[k]))
                    return (foreign_t)FALSE;
            }
            js[i].type = type == A_revolute ? JointType::revolute
                                            : JointType::prismatic;
            js[i].theta_offset = v[0];
            js[i].d = v[1];
            js[i].a = v[2];
            js[i].alpha = v[3];
        }
        tail = PL_copy_term_ref(limits);
        for (int i = 0; PL_get_list(tail, head, tail); i++) {
            if (!PL_is_functor(head, F_minus2))
                return (foreign_t)PL_type_error("limit", head);
            _PL_get_arg(1, head, a);
            if (!get_num(a, js[i].lo))
                return (foreign_t)FALSE;
            _PL_get_arg(2, head, a);
            if (!get_num(a, js[i].hi))
                return (foreign_t)FALSE;
        }
        auto r = std::make_unique<Robot>();
        if (!r->set_joints(js).empty())
            return (foreign_t)PL_domain_error("dh_table", dh);
        return (foreign_t)robot_blob.unify(blob, std::move(r));
    });
}

foreign_t pl_robot_closed_form(term_t blob)
{
    return guard([&] {
        const Robot *r;
        return get_robot(blob, r) && r->has_closed_form();
    });
}

foreign_t pl_robot_fk(term_t blob, term_t joints, term_t t6)
{
    return guard([&] {
        const Robot *r;
        Joints q;
        return get_robot(blob, r) && get_joints(joints, q)
            && unify_ht(t6, r->fk(q));
    });
}

// robot_fk_sweep_(+Blob, +E, +Tool, +Q0, +Q1, +N, -Gs): Gs is the list of
// zero_signs(H): H's -0.0 entries made 0.0, as unify_ht() gives them.
void zero_signs(Ht &h)
{
    h.linear() = h.linear().unaryExpr(&nz).eval();
    h.translation() = h.translation().unaryExpr(&nz).eval();
}

// sweep_pose(R, E, Tool, Q0, Q1, S): the gripper pose E.T6.TOOL at the
// joints Q0 + S(Q1 - Q0), T6 as it is when unified (zero_signs); the one
// arithmetic of every sweep below, so their poses agree bit for bit.
Ht sweep_pose(const Robot *r, const Ht &he, const Ht &ht, const Joints &a,
              const Joints &b, double s)
{
    Joints q;
    for (int j = 0; j < kJoints; j++)
        q[j] = a[j] + s * (b[j] - a[j]);
    Ht t6 = r->fk(q);
    zero_signs(t6);
    Ht acc = Ht::Identity();
    acc = ht_compose(acc, he);
    acc = ht_compose(acc, t6);
    acc = ht_compose(acc, ht);
    return acc;
}

// the N gripper poses E.T6.TOOL at the joints Q0 + (I/N)(Q1 - Q0), I = 1..N
// (a MOVETO's joint sweep): the same arithmetic, in the same order, as
// interpolating in Prolog and calling robot_fk_/3 and ht_compose_list/2
// for each sample (T6 through nz() as it is when unified), so every pose
// is bit for bit the one those calls give.
foreign_t pl_robot_fk_sweep(term_t blob, term_t e, term_t tool, term_t q0,
                            term_t q1, term_t n, term_t gs)
{
    return guard([&] {
        const Robot *r;
        Ht he, ht;
        Joints a, b;
        int count;
        if (!get_robot(blob, r) || !get_ht(e, he) || !get_ht(tool, ht)
            || !get_joints(q0, a) || !get_joints(q1, b))
            return (foreign_t)FALSE;
        if (!PL_get_integer_ex(n, &count))
            return (foreign_t)FALSE;
        if (count < 1)
            return (foreign_t)PL_domain_error("positive_integer", n);
        term_t tail = PL_copy_term_ref(gs), head = PL_new_term_ref();
        for (int i = 1; i <= count; i++) {
            const double s = static_cast<double>(i) / count;
            Ht acc = sweep_pose(r, he, ht, a, b, s);
            if (!PL_unify_list(tail, head, tail) || !unify_ht(head, acc))
                return (foreign_t)FALSE;
            if (i % 256 == 0 && PL_handle_signals() < 0)
                return (foreign_t)FALSE;
        }
        return (foreign_t)PL_unify_nil(tail);
    });
}


// ------------------------------------------------ the sweep's pre-test
// robot_fk_sweep_test_(+Blob, +E, +Tool, +Q0, +Q1, +N, +Test, -Flagged):
// the N samples of robot_fk_sweep_/7 (the same poses, bit for bit), each
// given to sweep_pose_clear() with the test Test (kinematics.pl,
// robot_fk_tool_sweep_test/6, documents its term); Flagged is the list
// of I-G, I increasing, for the samples it could not show clear.

// A proper list of v(X, Y, Z); of s(X, Y, Z, R) below.
bool get_sweep_list3(term_t list, std::vector<std::array<double, 3>> &out,
                     term_t whole)
{
    term_t tail = PL_copy_term_ref(list), head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
        std::array<double, 3> v;
        if (!get_num_args(head, F_v3, v.data(), whole, "sweep_test"))
            return false;
        out.push_back(v);
    }
    return PL_get_nil(tail) || PL_type_error("sweep_test", whole);
}

bool get_sweep_obstacles(term_t list,
                         std::vector<std::array<double, 4>> &out,
                         term_t whole)
{
    static const functor_t f = PL_new_functor(PL_new_atom("s"), 4);
    term_t tail = PL_copy_term_ref(list), head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
        std::array<double, 4> s;
        if (!get_num_args(head, f, s.data(), whole, "sweep_test"))
            return false;
        out.push_back(s);
    }
    return PL_get_nil(tail) || PL_type_error("sweep_test", whole);
}

// sphere(Where, R, Obstacles), Where self or own(v(X, Y, Z)).
bool get_sweep_sphere(term_t t, SweepSphere &s, term_t whole)
{
    static const functor_t f = PL_new_functor(PL_new_atom("sphere"), 3);
    static const functor_t own = PL_new_functor(PL_new_atom("own"), 1);
    static const atom_t self = PL_new_atom("self");
    if (!PL_is_functor(t, f))
        return PL_type_error("sweep_test", whole);
    term_t a = PL_new_term_ref();
    atom_t w;
    _PL_get_arg(1, t, a);
    if (PL_get_atom(a, &w) && w == self) {
        s.self = true;
    } else if (PL_is_functor(a, own)) {
        s.self = false;
        _PL_get_arg(1, a, a);
        if (!get_v3(a, s.own, whole, "sweep_test"))
            return false;
    } else {
        return PL_type_error("sweep_test", whole);
    }
    _PL_get_arg(2, t, a);
    if (!get_num(a, s.r))
        return false;
    _PL_get_arg(3, t, a);
    return get_sweep_obstacles(a, s.obstacles, whole);
}

// thing(v(X, Y, Z), R, h(Hx, Hy, Hz), Points, Spheres)
bool get_sweep_thing(term_t t, SweepThing &th, term_t whole)
{
    static const functor_t f = PL_new_functor(PL_new_atom("thing"), 5);
    static const functor_t h3 = PL_new_functor(PL_new_atom("h"), 3);
    if (!PL_is_functor(t, f))
        return PL_type_error("sweep_test", whole);
    term_t a = PL_new_term_ref();
    if (!(_PL_get_arg(1, t, a), get_v3(a, th.c, whole, "sweep_test"))
        || !(_PL_get_arg(2, t, a), get_num(a, th.r))
        || !(_PL_get_arg(3, t, a),
             get_num_args(a, h3, th.h, whole, "sweep_test"))
        || !(_PL_get_arg(4, t, a), get_sweep_list3(a, th.points, whole)))
        return false;
    _PL_get_arg(5, t, a);
    term_t tail = PL_copy_term_ref(a), head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
        th.spheres.emplace_back();
        if (!get_sweep_sphere(head, th.spheres.back(), whole))
            return false;
    }
    return PL_get_nil(tail) || PL_type_error("sweep_test", whole);
}

// sweep_test(TableZ, Tol, Things)
bool get_sweep_test(term_t t, SweepTest &test)
{
    static const functor_t f = PL_new_functor(PL_new_atom("sweep_test"), 3);
    if (!PL_is_functor(t, f)) {
        if (PL_is_variable(t))
            return PL_instantiation_error(t);
        return PL_type_error("sweep_test", t);
    }
    term_t a = PL_new_term_ref();
    if (!(_PL_get_arg(1, t, a), get_num(a, test.table_z))
        || !(_PL_get_arg(2, t, a), get_num(a, test.tol)))
        return false;
    _PL_get_arg(3, t, a);
    term_t tail = PL_copy_term_ref(a), head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
        test.things.emplace_back();
        if (!get_sweep_thing(head, test.things.back(), t))
            return false;
    }
    return PL_get_nil(tail) || PL_type_error("sweep_test", t);
}

// A sweep test compiled once (sweep_test_compile/2): each
// <kinematics_sweep_test>(Address) atom owns the SweepTest that
// get_sweep_test() reads from its sweep_test(...) term, so that the
// tests of a scene's many poses do not read the term again.
tskmstr::native::OwnedBlob<SweepTest> sweep_test_blob("kinematics_sweep_test");

// The test spec stands for: a compiled one, or one read into local.
bool sweep_test_of(term_t spec, SweepTest &local, const SweepTest *&test)
{
    if ((test = sweep_test_blob.get(spec)))
        return true;
    if (!get_sweep_test(spec, local))
        return false;
    test = &local;
    return true;
}

// sweep_test_compile(+Test, -Compiled)
foreign_t pl_sweep_test_compile(term_t spec, term_t out)
{
    return guard([&] {
        auto test = std::make_unique<SweepTest>();
        if (!get_sweep_test(spec, *test))
            return (foreign_t)FALSE;
        return (foreign_t)sweep_test_blob.unify(out, std::move(test));
    });
}

foreign_t pl_robot_fk_sweep_test(term_t blob, term_t e, term_t tool,
                                 term_t q0, term_t q1, term_t n, term_t spec,
                                 term_t flagged)
{
    return guard([&] {
        const Robot *r;
        Ht he, ht;
        Joints a, b;
        int count;
        SweepTest local;
        const SweepTest *tp;
        if (!get_robot(blob, r) || !get_ht(e, he) || !get_ht(tool, ht)
            || !get_joints(q0, a) || !get_joints(q1, b))
            return (foreign_t)FALSE;
        if (!PL_get_integer_ex(n, &count))
            return (foreign_t)FALSE;
        if (count < 1)
            return (foreign_t)PL_domain_error("positive_integer", n);
        if (!sweep_test_of(spec, local, tp))
            return (foreign_t)FALSE;
        const SweepTest &test = *tp;
        term_t tail = PL_copy_term_ref(flagged), head = PL_new_term_ref();
        term_t g = PL_new_term_ref();
        for (int i = 1; i <= count; i++) {
            const double s = static_cast<double>(i) / count;
            Ht acc = sweep_pose(r, he, ht, a, b, s);
            zero_signs(acc);    // the pose as unify_ht() gives it to Prolog
            if (!sweep_pose_clear(test, acc)) {
                if (!PL_put_variable(g) || !unify_ht(g, acc)
                    || !PL_unify_list(tail, head, tail)
                    || !PL_unify_term(head, PL_FUNCTOR, F_minus2,
                                      PL_INT, i, PL_TERM, g))
                    return (foreign_t)FALSE;
            }
            if (i % 256 == 0 && PL_handle_signals() < 0)
                return (foreign_t)FALSE;
        }
        return (foreign_t)PL_unify_nil(tail);
    });
}


// sweep_test_clear_(+Test, +G): sweep_pose_clear() of the one pose G (an
// HT as unify_ht() gives it), for safety.pl's check of a single target.
foreign_t pl_sweep_test_clear(term_t spec, term_t g)
{
    return guard([&] {
        SweepTest local;
        const SweepTest *test;
        Ht h;
        if (!sweep_test_of(spec, local, test) || !get_ht(g, h))
            return (foreign_t)FALSE;
        return (foreign_t)sweep_pose_clear(*test, h);
    });
}

// ------------------------------------------------- points placed by an HT
// safety.pl's point_world_/3, operation for operation: for the HT
// ht(v(Nx,Ny,Nz), v(Ox,Oy,Oz), v(Ax,Ay,Az), v(Px,Py,Pz)) and a point
// v(X,Y,Z), Wx is Px + X * Nx + Y * Ox + Z * Ax (and so for y, z), left
// to right, no fused multiply-add (-ffp-contract=off) and no sign of
// zero changed, so that each coordinate is the double the Prolog code
// computes.  Only for an HT of floats (its products are then floats
// whatever the point's numbers, as in Prolog); anything else, and a
// result that is not finite (Prolog raises an evaluation error), fails,
// for the caller's Prolog code to decide.

struct Placer {
    double n[3], o[3], a[3], p[3];
};

bool get_float_ht(term_t t, Placer &h)
{
    if (!PL_is_functor(t, F_ht4))
        return false;
    term_t v = PL_new_term_ref(), x = PL_new_term_ref();
    double *cols[4] = {h.n, h.o, h.a, h.p};
    for (int i = 0; i < 4; i++) {
        _PL_get_arg(i + 1, t, v);
        if (!PL_is_functor(v, F_v3))
            return false;
        for (int j = 0; j < 3; j++) {
            _PL_get_arg(j + 1, v, x);
            if (!PL_is_float(x) || !PL_get_float(x, &cols[i][j]))
                return false;
        }
    }
    return true;
}

// A coordinate: a float, or an integer a double holds exactly (Prolog
// promotes it to that double).
bool get_coord(term_t t, double &d)
{
    if (PL_is_float(t))
        return PL_get_float(t, &d);
    int64_t i;
    if (PL_is_integer(t) && PL_get_int64(t, &i)
        && i <= (int64_t(1) << 53) && i >= -(int64_t(1) << 53)) {
        d = static_cast<double>(i);
        return true;
    }
    return false;
}

bool place(const Placer &h, const double c[3], double w[3])
{
    for (int j = 0; j < 3; j++) {
        const double x = c[0] * h.n[j];
        const double y = c[1] * h.o[j];
        const double z = c[2] * h.a[j];
        w[j] = h.p[j] + x + y + z;
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)
            || !std::isfinite(w[j]))
            return false;
    }
    return true;
}

bool unify_v3_list(term_t tail, term_t head, const double w[3])
{
    return PL_unify_list(tail, head, tail)
        && PL_unify_term(head, PL_FUNCTOR, F_v3, PL_FLOAT, w[0],
                         PL_FLOAT, w[1], PL_FLOAT, w[2]);
}

// ht_points_world(+HT, +Points, -WPoints): each v(X,Y,Z) of Points placed.
foreign_t pl_ht_points_world(term_t t, term_t points, term_t out)
{
    return guard([&] {
        Placer h;
        if (!get_float_ht(t, h))
            return (foreign_t)FALSE;
        term_t in = PL_copy_term_ref(points), p = PL_new_term_ref();
        term_t tail = PL_copy_term_ref(out), head = PL_new_term_ref();
        term_t x = PL_new_term_ref();
        while (PL_get_list(in, p, in)) {
            double c[3], w[3];
            if (!PL_is_functor(p, F_v3))
                return (foreign_t)FALSE;
            for (int j = 0; j < 3; j++) {
                _PL_get_arg(j + 1, p, x);
                if (!get_coord(x, c[j]))
                    return (foreign_t)FALSE;
            }
            if (!place(h, c, w) || !unify_v3_list(tail, head, w))
                return (foreign_t)FALSE;
        }
        return (foreign_t)(PL_get_nil(in) && PL_unify_nil(tail));
    });
}

// ht_corners_world(+HT, +Poly, +Z, -Vs, ?Tail): the corners X-Y of Poly at
// height Z placed, in order, the difference list Vs-Tail.
foreign_t pl_ht_corners_world(term_t t, term_t poly, term_t zt, term_t out,
                              term_t rest)
{
    return guard([&] {
        Placer h;
        double c[3];
        if (!get_float_ht(t, h) || !get_coord(zt, c[2]))
            return (foreign_t)FALSE;
        term_t in = PL_copy_term_ref(poly), p = PL_new_term_ref();
        term_t tail = PL_copy_term_ref(out), head = PL_new_term_ref();
        term_t x = PL_new_term_ref();
        while (PL_get_list(in, p, in)) {
            double w[3];
            if (!PL_is_functor(p, F_minus2))
                return (foreign_t)FALSE;
            for (int j = 0; j < 2; j++) {
                _PL_get_arg(j + 1, p, x);
                if (!get_coord(x, c[j]))
                    return (foreign_t)FALSE;
            }
            if (!place(h, c, w) || !unify_v3_list(tail, head, w))
                return (foreign_t)FALSE;
        }
        return (foreign_t)(PL_get_nil(in) && PL_unify(tail, rest));
    });
}

// ---------------------------------------------- straight-line step test
// The arithmetic of kinematics_path.pl's step test (step_ok_/5: the
// gripper at 1/4, 1/2 and 3/4 of a step) and line_dev_/5, operation for
// operation in the same order (Prolog's floats are these doubles; squares
// are products there too), so that every deviation is bit for bit the
// one the Prolog code computes: tests/test_kinematics_path.pl compares
// them over many random steps.

struct Quat { double w, x, y, z; };

struct Line {
    double p0[3], p1[3];
    Quat qa, qb;
    double theta, len;
};

Quat quat_normalise(const Quat &q)
{
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y
                               + q.z * q.z);
    return Quat{q.w / n, q.x / n, q.y / n, q.z / n};
}

// mat_quat_/10: Shepperd's method, the largest of the four first.
Quat mat_quat(const Eigen::Matrix3d &m)
{
    const double m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2);
    const double m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2);
    const double m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
    const double tr = m00 + m11 + m22;
    Quat q;
    if (tr > 0) {
        const double s = std::sqrt(tr + 1) * 2;
        q = Quat{0.25 * s, (m21 - m12) / s, (m02 - m20) / s,
                 (m10 - m01) / s};
    } else if (m00 > m11 && m00 > m22) {
        const double s = std::sqrt(1 + m00 - m11 - m22) * 2;
        q = Quat{(m21 - m12) / s, 0.25 * s, (m01 + m10) / s,
                 (m02 + m20) / s};
    } else if (m11 > m22) {
        const double s = std::sqrt(1 + m11 - m00 - m22) * 2;
        q = Quat{(m02 - m20) / s, (m01 + m10) / s, 0.25 * s,
                 (m12 + m21) / s};
    } else {
        const double s = std::sqrt(1 + m22 - m00 - m11) * 2;
        q = Quat{(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s,
                 0.25 * s};
    }
    return quat_normalise(q);
}

// slerp_/5
Quat slerp(const Quat &a, const Quat &b, double theta, double s)
{
    if (theta < 1.0e-4) {
        const Quat l{a.w + s * (b.w - a.w), a.x + s * (b.x - a.x),
                     a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
        return quat_normalise(l);
    }
    const double sn = std::sin(theta);
    const double ka = std::sin((1 - s) * theta) / sn;
    const double kb = std::sin(s * theta) / sn;
    return Quat{ka * a.w + kb * b.w, ka * a.x + kb * b.x,
                ka * a.y + kb * b.y, ka * a.z + kb * b.z};
}

// line_dev_/5: Mm and Deg of the pose g (as unify_ht/2 gives it).
void line_dev(const Line &ln, double s, const Ht &g, double &mm,
              double &deg)
{
    const Quat q = mat_quat(g.linear());
    const double p[3] = {g.translation().x(), g.translation().y(),
                         g.translation().z()};
    double t;
    if (ln.len < 1.0e-9) {
        t = s;
    } else {                                    // segment_param_/4
        const double dx = ln.p1[0] - ln.p0[0], dy = ln.p1[1] - ln.p0[1],
                     dz = ln.p1[2] - ln.p0[2];
        const double l2 = dx * dx + dy * dy + dz * dz;
        if (l2 < 1.0e-12)
            t = 0.0;
        else
            t = std::max(0.0, std::min(1.0, ((p[0] - ln.p0[0]) * dx
                                             + (p[1] - ln.p0[1]) * dy
                                             + (p[2] - ln.p0[2]) * dz)
                                            / l2));
    }
    double pl[3];
    for (int i = 0; i < 3; i++)
        pl[i] = ln.p0[i] + t * (ln.p1[i] - ln.p0[i]);
    const double ex = p[0] - pl[0], ey = p[1] - pl[1], ez = p[2] - pl[2];
    mm = std::sqrt(ex * ex + ey * ey + ez * ez);        // v_dist_/3
    const Quat ql = slerp(ln.qa, ln.qb, ln.theta, t);
    const double dot = ql.w * q.w + ql.x * q.x + ql.y * q.y + ql.z * q.z;
    deg = 2 * std::acos(std::min(1.0, std::abs(dot))) * 180 / M_PI;
}

bool get_quat(term_t t, Quat &q)
{
    double v[4];
    static const functor_t f = PL_new_functor(PL_new_atom("q"), 4);
    if (!get_num_args(t, f, v, t, "quaternion"))
        return false;
    q = Quat{v[0], v[1], v[2], v[3]};
    return true;
}

// line(P0, P1, Qa, Qb, Theta, Len) of kinematics_path.pl's line_new_/3.
bool get_line(term_t t, Line &ln)
{
    static const functor_t f = PL_new_functor(PL_new_atom("line"), 6);
    if (!PL_is_functor(t, f))
        return PL_type_error("path_line", t);
    term_t a = PL_new_term_ref();
    return _PL_get_arg(1, t, a), get_v3(a, ln.p0, t, "path_line")
        && (_PL_get_arg(2, t, a), get_v3(a, ln.p1, t, "path_line"))
        && (_PL_get_arg(3, t, a), get_quat(a, ln.qa))
        && (_PL_get_arg(4, t, a), get_quat(a, ln.qb))
        && (_PL_get_arg(5, t, a), get_num(a, ln.theta))
        && (_PL_get_arg(6, t, a), get_num(a, ln.len));
}

// line_step_dev_(+Blob, +E, +Tool, +Line, +Sa, +Qa, +Sb, +Qb, +Us, -Devs):
// for each U of Us, Mm-Deg: how far the joint-interpolated gripper at
// Qa + U (Qb - Qa) (E.T6.TOOL) is from Line at Sa + U (Sb - Sa).
foreign_t pl_line_step_dev(term_t blob, term_t e, term_t tool, term_t line,
                           term_t sa, term_t qa, term_t sb, term_t qb,
                           term_t us, term_t devs)
{
    return guard([&] {
        const Robot *r;
        Ht he, ht;
        Line ln;
        Joints a, b;
        double s0, s1;
        if (!get_robot(blob, r) || !get_ht(e, he) || !get_ht(tool, ht)
            || !get_line(line, ln) || !get_num(sa, s0) || !get_joints(qa, a)
            || !get_num(sb, s1) || !get_joints(qb, b))
            return (foreign_t)FALSE;
        term_t ut = PL_copy_term_ref(us), u = PL_new_term_ref();
        term_t tail = PL_copy_term_ref(devs), head = PL_new_term_ref();
        while (PL_get_list(ut, u, ut)) {
            double uv;
            if (!get_num(u, uv))
                return (foreign_t)FALSE;
            Ht g = sweep_pose(r, he, ht, a, b, uv);
            zero_signs(g);
            const double s = s0 + uv * (s1 - s0);
            double mm, deg;
            line_dev(ln, s, g, mm, deg);
            if (!PL_unify_list(tail, head, tail)
                || !PL_unify_term(head, PL_FUNCTOR, F_minus2, PL_FLOAT, mm,
                                  PL_FLOAT, deg))
                return (foreign_t)FALSE;
        }
        if (!PL_get_nil(ut))
            return (foreign_t)PL_type_error("list", us);
        return (foreign_t)PL_unify_nil(tail);
    });
}

atom_t config_atom(unsigned c, unsigned bit, atom_t set, atom_t clear)
{
    return (c & bit) ? set : clear;
}

// F(config(Shoulder, Elbow, Wrist), [Q1, ..., Q6]) in one call.
bool unify_config_joints(term_t t, functor_t f, unsigned c, const Joints &q)
{
    return PL_unify_term(t, PL_FUNCTOR, f,
        PL_FUNCTOR, F_config3,
            PL_ATOM, config_atom(c, kLeft, A_left, A_right),
            PL_ATOM, config_atom(c, kDown, A_down, A_up),
            PL_ATOM, config_atom(c, kFlip, A_flip, A_noflip),
        PL_LIST, kJoints,
            PL_FLOAT, nz(q[0]), PL_FLOAT, nz(q[1]), PL_FLOAT, nz(q[2]),
            PL_FLOAT, nz(q[3]), PL_FLOAT, nz(q[4]), PL_FLOAT, nz(q[5]));
}

// robot_ik_(+Blob, +T6, +Near, +Mode, -Result)
//   Mode all:     solutions([Config-Joints, ...]) without limits, angles in
//                 (-180, 180]
//   Mode limits:  solutions(List), each brought into the limits by 360
//                 shifts (nearest Near), those that cannot be dropped
//   Mode nearest: nearest(Config, Joints), the in-limit solution nearest
//                 Near (sum of squared joint differences)
//   otherwise:    out_of_reach | no_closed_form |
//                 out_of_joint_range(JointNo, Value): of the solutions the
//                 one with fewest joints out of range (first in label order
//                 on a tie), and its first such joint.
foreign_t pl_robot_ik(term_t blob, term_t t6, term_t near, term_t mode,
                      term_t result)
{
    return guard([&] {
        const Robot *r;
        Ht h;
        Joints hint;
        atom_t m;
        if (!get_robot(blob, r) || !get_rigid_ht(t6, h)
            || !get_joints(near, hint))
            return false;
        if (!PL_get_atom(mode, &m)
            || (m != A_all && m != A_limits && m != A_nearest))
            return (bool)PL_domain_error("ik_mode", mode);

        const IkResult ik = r->ik(h, hint);
        if (ik.status == IkStatus::no_closed_form)
            return (bool)PL_unify_atom(result, A_no_closed_form);
        if (ik.status == IkStatus::out_of_reach)
            return (bool)PL_unify_atom(result, A_out_of_reach);
        const auto &sols = ik.solutions;
        const int n = ik.count;

        Joints fitted[8];
        bool in[8];
        int n_in = 0, worst_bad = kJoints + 1, worst_joint = 0;
        double worst_value = 0;
        for (int i = 0; i < n; i++) {
            int bad = 0, first = 0;
            if (m != A_all) {
                const LimitFit fit = r->fit_limits(sols[i].q, hint, true);
                fitted[i] = fit.q;
                first = fit.first_bad;
                bad = fit.n_bad;
            }
            in[i] = first == 0;
            if (in[i]) {
                n_in++;
            } else if (bad < worst_bad) {
                worst_bad = bad;
                worst_joint = first;
                worst_value = sols[i].q[first - 1];
            }
        }
        if (n_in == 0)
            return (bool)PL_unify_term(result,
                PL_FUNCTOR, F_out_of_joint_range2,
                PL_INT, worst_joint, PL_FLOAT, worst_value);

        if (m == A_nearest) {
            int best = -1;
            double best_d = 0;
            for (int i = 0; i < n; i++) {
                if (!in[i])
                    continue;
                double d = 0;
                for (int j = 0; j < kJoints; j++)
                    d += (fitted[i][j] - hint[j]) * (fitted[i][j] - hint[j]);
                if (best < 0 || d < best_d) {
                    best = i;
                    best_d = d;
                }
            }
            return unify_config_joints(result, F_nearest2,
                                       sols[best].config, fitted[best]);
        }
        // solutions([Config-Joints, ...]), one PL_unify_term per element.
        term_t list = PL_new_term_ref(), tail = PL_new_term_ref();
        term_t head = PL_new_term_ref();
        if (!PL_unify_functor(result, F_solutions1))
            return false;
        _PL_get_arg(1, result, list);
        if (!PL_put_term(tail, list))
            return false;
        for (int i = 0; i < n; i++) {
            if (!in[i])
                continue;
            const Joints &q = m == A_all ? sols[i].q : fitted[i];
            if (!PL_unify_list(tail, head, tail)
                || !unify_config_joints(head, F_minus2, sols[i].config, q))
                return false;
        }
        return (bool)PL_unify_nil(tail);
    });
}

}  // namespace

extern "C" install_t install_kinematics4pl()
{
    F_ht4 = PL_new_functor(PL_new_atom("ht"), 4);
    F_v3 = PL_new_functor(PL_new_atom("v"), 3);
    F_xyzrpy6 = PL_new_functor(PL_new_atom("xyzrpy"), 6);
    F_euler3 = PL_new_functor(PL_new_atom("euler"), 3);
    F_minus2 = PL_new_functor(PL_new_atom("-"), 2);
    F_dh5 = PL_new_functor(PL_new_atom("dh"), 5);
    F_config3 = PL_new_functor(PL_new_atom("config"), 3);
    F_solutions1 = PL_new_functor(PL_new_atom("solutions"), 1);
    F_nearest2 = PL_new_functor(PL_new_atom("nearest"), 2);
    F_out_of_joint_range2 =
        PL_new_functor(PL_new_atom("out_of_joint_range"), 2);
    A_x = PL_new_atom("x");
    A_y = PL_new_atom("y");
    A_z = PL_new_atom("z");
    A_revolute = PL_new_atom("revolute");
    A_prismatic = PL_new_atom("prismatic");
    A_left = PL_new_atom("left");
    A_right = PL_new_atom("right");
    A_up = PL_new_atom("up");
    A_down = PL_new_atom("down");
    A_flip = PL_new_atom("flip");
    A_noflip = PL_new_atom("noflip");
    A_all = PL_new_atom("all");
    A_limits = PL_new_atom("limits");
    A_nearest = PL_new_atom("nearest");
    A_out_of_reach = PL_new_atom("out_of_reach");
    A_no_closed_form = PL_new_atom("no_closed_form");

    PL_register_foreign("ht_compose", 3, (pl_function_t)pl_ht_compose, 0);
    PL_register_foreign("ht_compose_list", 2,
                        (pl_function_t)pl_ht_compose_list, 0);
    PL_register_foreign("ht_inverse", 2, (pl_function_t)pl_ht_inverse, 0);
    PL_register_foreign("ht_trans", 4, (pl_function_t)pl_ht_trans, 0);
    PL_register_foreign("ht_rot", 3, (pl_function_t)pl_ht_rot, 0);
    PL_register_foreign("ht_rot_axis", 3, (pl_function_t)pl_ht_rot_axis, 0);
    PL_register_foreign("ht_rpy", 4, (pl_function_t)pl_ht_rpy, 0);
    PL_register_foreign("xyzrpy_ht", 2, (pl_function_t)pl_xyzrpy_ht, 0);
    PL_register_foreign("ht_xyzrpy", 2, (pl_function_t)pl_ht_xyzrpy, 0);
    PL_register_foreign("euler_ht", 2, (pl_function_t)pl_euler_ht, 0);
    PL_register_foreign("ht_euler", 2, (pl_function_t)pl_ht_euler, 0);
    PL_register_foreign("ht_apply", 3, (pl_function_t)pl_ht_apply, 0);
    PL_register_foreign("ht_is_rigid", 1, (pl_function_t)pl_ht_is_rigid, 0);
    PL_register_foreign("ht_identity_test_", 2,
                        (pl_function_t)pl_ht_identity_test, 0);
    PL_register_foreign("robot_new_", 3, (pl_function_t)pl_robot_new, 0);
    PL_register_foreign("robot_closed_form_", 1,
                        (pl_function_t)pl_robot_closed_form, 0);
    PL_register_foreign("robot_fk_", 3, (pl_function_t)pl_robot_fk, 0);
    PL_register_foreign("line_step_dev_", 10,
                        (pl_function_t)pl_line_step_dev, 0);
    PL_register_foreign("robot_fk_sweep_", 7,
                        (pl_function_t)pl_robot_fk_sweep, 0);
    PL_register_foreign("robot_fk_sweep_test_", 8,
                        (pl_function_t)pl_robot_fk_sweep_test, 0);
    PL_register_foreign("sweep_test_clear", 2,
                        (pl_function_t)pl_sweep_test_clear, 0);
    PL_register_foreign("sweep_test_compile", 2,
                        (pl_function_t)pl_sweep_test_compile, 0);
    PL_register_foreign("ht_points_world", 3,
                        (pl_function_t)pl_ht_points_world, 0);
    PL_register_foreign("ht_corners_world", 5,
                        (pl_function_t)pl_ht_corners_world, 0);
    PL_register_foreign("robot_ik_", 5, (pl_function_t)pl_robot_ik, 0);
}

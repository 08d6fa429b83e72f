// Bench of the kinematics core without Prolog: FK and all-solutions IK
// over a fixed seeded set of joint vectors, for each robot description
// given on the command line (prolog/robots/*.pl, whose dh/6 and limit/3
// facts are read here, one per line).
//
//     kinematics_bench prolog/robots/excalibur.pl prolog/robots/puma560.pl
#include "kinematics.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace tskmstr::kin;

namespace {

bool read_robot(const char *path, Robot &robot, std::string &name)
{
    FILE *f = std::fopen(path, "r");
    if (!f) {
        std::perror(path);
        return false;
    }
    std::array<DhJoint, kJoints> js{};
    int seen_dh = 0, seen_lim = 0;
    char line[512], type[32], nm[64];
    while (std::fgets(line, sizeof line, f)) {
        int j;
        double v[4];
        if (std::sscanf(line, "name(%63[a-z0-9_])", nm) == 1) {
            name = nm;
        } else if (std::sscanf(line,
                               "dh(%d , %31[a-z] , %lf , %lf , %lf , %lf )",
                               &j, type, &v[0], &v[1], &v[2], &v[3]) == 6
                   && j >= 1 && j <= kJoints) {
            DhJoint &jt = js[j - 1];
            jt.type = std::strcmp(type, "prismatic") == 0
                ? JointType::prismatic : JointType::revolute;
            jt.theta_offset = v[0];
            jt.d = v[1];
            jt.a = v[2];
            jt.alpha = v[3];
            seen_dh |= 1 << j;
        } else if (std::sscanf(line, "limit(%d , %lf , %lf )",
                               &j, &v[0], &v[1]) == 3
                   && j >= 1 && j <= kJoints) {
            js[j - 1].lo = v[0];
            js[j - 1].hi = v[1];
            seen_lim |= 1 << j;
        }
    }
    std::fclose(f);
    if (seen_dh != 0x7e || seen_lim != 0x7e) {
        std::fprintf(stderr, "%s: need dh/6 and limit/3 for joints 1-6\n",
                     path);
        return false;
    }
    std::string err = robot.set_joints(js);
    if (!err.empty()) {
        std::fprintf(stderr, "%s: %s\n", path, err.c_str());
        return false;
    }
    return true;
}

using Clock = std::chrono::steady_clock;

// Best of `rounds` passes over the set, in nanoseconds per call.
template <class F>
double time_per_call(int n, int rounds, F body)
{
    double best = 1e30;
    for (int r = 0; r < rounds; r++) {
        auto t0 = Clock::now();
        for (int i = 0; i < n; i++)
            body(i);
        auto t1 = Clock::now();
        double ns =
            std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
        if (ns < best)
            best = ns;
    }
    return best;
}

void report(const char *what, double ns, const char *target)
{
    std::printf("  %-34s %12.0f calls/s  %8.3f us/call   %s\n", what,
                1e9 / ns, ns / 1000.0, target);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s ROBOT_FILE...\n", argv[0]);
        return 2;
    }
    const int n = 10000, rounds = 50;
    for (int a = 1; a < argc; a++) {
        Robot robot;
        std::string name = argv[a];
        if (!read_robot(argv[a], robot, name))
            return 1;
        std::mt19937_64 rng(20261213);
        std::vector<Joints> qs(n);
        std::vector<Ht> ts(n, Ht::Identity());
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < kJoints; j++) {
                std::uniform_real_distribution<double> u(robot.joint(j).lo,
                                                         robot.joint(j).hi);
                qs[i][j] = u(rng);
            }
            ts[i] = robot.fk(qs[i]);
        }
        volatile double sink = 0;
        std::printf("%s (%d seeded joint vectors, best of %d passes)\n",
                    name.c_str(), n, rounds);
        double fk = time_per_call(n, rounds, [&](int i) {
            sink = sink + robot.fk(qs[i]).translation().x();
        });
        report("FK (T6 from joints)", fk,
               "target <= 0.300 us; Pinocchio ~0.35 us");
        const Joints zero{};
        long total = 0;
        double ik = time_per_call(n, rounds, [&](int i) {
            const IkResult res = robot.ik(ts[i], zero);
            total += res.count;
            sink = sink + res.solutions[0].q[0];
        });
        report("IK (all solutions, no limits)", ik,
               "target <= 1.000 us; opw_kinematics ~1-1.5 us");
        double ikl = time_per_call(n, rounds, [&](int i) {
            const IkResult res = robot.ik(ts[i], zero);
            double first = 0;
            for (int k = 0; k < res.count; k++)
                first = robot.fit_limits(res.solutions[k].q, zero).q[0];
            sink = sink + first;
        });
        report("IK + limits (robot_ik's work)", ikl, "");
        std::printf("  mean solutions per pose: %.2f\n",
                    double(total) / (double(n) * rounds));
    }
    return 0;
}

// make bench, vision part (issue 7).
//
// 1. The whole pipeline (threshold, shrink/grow, run-length labelling,
//    every descriptor, identification and orientation) on a 512x128
//    frame with 6 objects of the demo cell.  Target: <= 0.2 ms a frame.
// 2. Labelling plus moments on 4096x4096 with 100 objects, side by side
//    with cv::connectedComponentsWithStats on the same image.  Target: at
//    least 10 times faster.
#include "visys_core.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace visys;

namespace {

double now_ms()
{
    using namespace std::chrono;
    return duration<double, std::milli>(
        steady_clock::now().time_since_epoch()).count();
}

// Best of `rounds` averages of `reps` calls, in ms per call.
double time_ms(const std::function<void()> &f, int reps, int rounds)
{
    double best = 1e300;
    for (int r = 0; r < rounds; ++r) {
        double t0 = now_ms();
        for (int i = 0; i < reps; ++i) f();
        best = std::min(best, (now_ms() - t0) / reps);
    }
    return best;
}

cv::Point2d turn(double x, double y, double deg, double cx, double cy,
                 double scale)
{
    double a = deg * M_PI / 180, c = std::cos(a), s = std::sin(a);
    return {cx + (c * x - s * y) / scale, cy + (s * x + c * y) / scale};
}

// The demo cell's silhouettes (prolog/cells/demo.pl, mm in the part
// frame) at 1.25 mm a pixel.
void demo_part(int type, double cx, double cy, double deg,
               std::vector<Shape> &out)
{
    const double k = 1.25;
    auto poly = [&](std::vector<std::pair<double, double>> pts, bool hole) {
        std::vector<cv::Point2d> p;
        for (auto &q : pts)
            p.push_back(turn(q.first, q.second, deg, cx, cy, k));
        out.push_back(polygon_shape(p, hole));
    };
    switch (type) {
    case 0: {                                            // disk
        out.push_back(circle_shape(cx, cy, 40 / k));
        cv::Point2d h = turn(20, 0, deg, cx, cy, k);
        out.push_back(circle_shape(h.x, h.y, 6 / k, true));
        break;
    }
    case 1:                                              // bolt
        poly({{9.24, 0}, {4.62, 8}, {-4.62, 8}, {-9.24, 0}, {-4.62, -8},
              {4.62, -8}}, false);
        break;
    case 2:                                              // nut
        poly({{10, 0}, {5, 8.66}, {-5, 8.66}, {-10, 0}, {-5, -8.66},
              {5, -8.66}}, false);
        out.push_back(circle_shape(cx, cy, 4 / k, true));
        break;
    default:                                             // t_section
        poly({{-50, 50}, {50, 50}, {50, 30}, {10, 30}, {10, -50},
              {-10, -50}, {-10, 30}, {-50, 30}}, false);
        break;
    }
}

ShapeRecord record_from(const std::vector<Features> &shots, const char *name,
                        Method m, double k)
{
    ShapeRecord r;
    r.name = name;
    r.holes = int(shots[0].holes.size());
    r.method = m;
    r.params.k = k;
    auto range = [&](std::function<double(const Features &)> get) {
        Range g{1e300, -1e300};
        for (auto &f : shots) {
            g.lo = std::min(g.lo, get(f));
            g.hi = std::max(g.hi, get(f));
        }
        double pad = 0.10 * (std::fabs(g.lo) + std::fabs(g.hi)) / 2;
        return Range{g.lo - pad, g.hi + pad};
    };
    r.area = range([](const Features &f) { return f.area; });
    r.perimeter = range([](const Features &f) { return f.perimeter; });
    r.i1 = range([](const Features &f) { return f.i1; });
    r.s1 = range([](const Features &f) { return f.s1; });
    r.density = range([](const Features &f) { return f.density; });
    return r;
}

} // namespace

int main()
{
    cv::setNumThreads(1);    // both sides single-threaded
    PrepareOptions prep;
    DescribeOptions desc;
    desc.cal = Calibration{1.25, 1.25, -0.5, -0.5};
    desc.min_area = 20;
    desc.weights = PerimeterWeights::Corrected;

    // Library: each type taught from 24 placements.
    const char *names[4] = {"disk", "bolt", "nut", "t_section"};
    const Method methods[4] = {Method::Hole, Method::Max, Method::Max,
                               Method::Symm};
    std::vector<ShapeRecord> lib;
    for (int t = 0; t < 4; ++t) {
        std::vector<Features> shots;
        for (int a = 0; a < 24; ++a) {
            std::vector<Shape> s;
            demo_part(t, 100.3 + 0.37 * a, 64.4 + 0.29 * a, 37.0 * a + 3, s);
            cv::Mat bin = prepare(render(512, 128, s), prep);
            shots.push_back(describe(bin, label(bin), desc).at(0));
        }
        lib.push_back(record_from(shots, names[t], methods[t], 3.0));
    }

    // 1. The 512x128 frame with 6 objects.
    std::vector<Shape> frame;
    demo_part(0, 60, 64, 30, frame);
    demo_part(1, 140, 30, 10, frame);
    demo_part(2, 140, 95, 40, frame);
    demo_part(3, 240, 64, 120, frame);
    demo_part(1, 340, 40, 50, frame);
    demo_part(0, 430, 64, -75, frame);
    cv::Mat img = render(512, 128, frame);
    Result res = analyse(img, prep, desc, lib);
    int known = 0;
    std::string found;
    for (size_t i = 0; i < res.ids.size(); ++i) {
        const Identification &id = res.ids[i];
        known += id.record >= 0;
        found += id.record >= 0 ? lib[id.record].name : "UNKNOWN";
        if (id.angle_ok)
            found += "@" + std::to_string(
                               int(std::lround(id.angle * 180 / M_PI)));
        found += " ";
    }
    double t_pipe = time_ms([&] { analyse(img, prep, desc, lib); }, 2000, 5);
    cv::Mat bin = prepare(img, prep);
    double t_prep = time_ms([&] { prepare(img, prep); }, 2000, 5);
    double t_label = time_ms([&] { label(bin); }, 2000, 5);
    cv::Mat lbl, st, ce;
    double t_cc = time_ms(
        [&] { cv::connectedComponentsWithStats(bin, lbl, st, ce, 8); }, 2000,
        5);
    std::printf("vision 512x128, 6 objects (%zu found, %d identified: %s):\n",
                res.features.size(), known, found.c_str());
    std::printf("  whole pipeline        %8.4f ms/frame   target <= 0.2 ms"
                "  (thesis VISYS: 25-30 s)\n", t_pipe);
    std::printf("    of which threshold+shrink/grow %.4f ms, labelling with"
                " holes %.4f ms\n", t_prep, t_label);
    std::printf("  connectedComponentsWithStats alone %.4f ms\n", t_cc);

    // 2. 4096x4096 with 100 objects: rings, plates with holes, disks.
    std::vector<Shape> big;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
            double cx = 205 + 409.6 * j, cy = 205 + 409.6 * i;
            switch ((i + j) % 3) {
            case 0:
                big.push_back(circle_shape(cx, cy, 170));
                big.push_back(circle_shape(cx + 40, cy, 60, true));
                break;
            case 1:
                big.push_back(rect_shape(cx, cy, 330, 200, 10.0 * i));
                big.push_back(circle_shape(cx - 80, cy, 30, true));
                big.push_back(circle_shape(cx + 80, cy, 30, true));
                break;
            default:
                big.push_back(rect_shape(cx, cy, 300, 300, 5.0 * j));
                break;
            }
        }
    cv::Mat bigimg = render(4096, 4096, big);
    Labelling lab;   // reused from frame to frame, as the station does
    label(bigimg, false, lab);
    double t_mine = time_ms([&] { label(bigimg, false, lab); }, 10, 3);
    double t_mine_h = time_ms([&] { label(bigimg, true, lab); }, 10, 3);
    label(bigimg, false, lab);
    double t_ocv = time_ms(
        [&] { cv::connectedComponentsWithStats(bigimg, lbl, st, ce, 8); }, 3,
        3);
    std::printf("vision 4096x4096, 100 objects (%zu found):\n",
                lab.blobs.size());
    std::printf("  run-length labelling + moments %8.3f ms"
                "   (with holes and their moments %.3f ms)\n",
                t_mine, t_mine_h);
    std::printf("  connectedComponentsWithStats   %8.3f ms"
                "   ratio %.1fx   target >= 10x\n", t_ocv, t_ocv / t_mine);
    return 0;
}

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
#include <ctime>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace visys;

namespace {

// The thread's CPU time, not the wall clock: the machine is shared, and a
// call descheduled half way would count the other programs' time.
double now_ms()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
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
    // the spread of each identification feature, as teaching makes it
    auto spread = [&](std::function<double(const Features &)> get) {
        Spread sp;
        double sum = 0, ss = 0;
        for (auto &f : shots) sum += get(f);
        sp.mean = sum / shots.size();
        for (auto &f : shots) ss += (get(f) - sp.mean) * (get(f) - sp.mean);
        sp.sd = std::sqrt(ss / std::max<size_t>(1, shots.size() - 1));
        sp.have = true;
        return sp;
    };
    r.spread[FArea] = spread([](const Features &f) { return f.area; });
    r.spread[FI1] = spread([](const Features &f) { return f.i1; });
    r.spread[FEcc] = spread([](const Features &f) { return f.ecc; });
    r.spread[FS1] = spread([](const Features &f) { return f.s1; });
    r.spread[FDensity] = spread([](const Features &f) { return f.density; });
    for (size_t h = 0; h < shots[0].holes.size(); ++h) {
        Spread sp;
        sp.have = true;
        sp.mean = shots[0].holes[h].area / shots[0].area;
        sp.sd = 0.01 * sp.mean;
        r.hole_fractions.push_back(sp);
    }
    return r;
}

// The perimeter of a shape turned deg about (150, 150), 300 x 300.
double perimeter_at(int shape, double deg, PerimeterWeights w)
{
    std::vector<Shape> s;
    const double a = deg * M_PI / 180, c = std::cos(a), sn = std::sin(a);
    if (shape == 0) {
        s.push_back(rect_shape(150.3, 150.2, 80, 80, deg));
    } else if (shape == 1) {
        demo_part(3, 149.75, 150.0, deg, s);
    } else {
        s.push_back(circle_shape(150 + 12.3 * c - 7.1 * sn,
                                 150 + 12.3 * sn + 7.1 * c, 40));
    }
    cv::Mat bin = prepare(render(300, 300, s), PrepareOptions());
    DescribeOptions d;
    d.weights = w;
    return describe(bin, label(bin), d).at(0).perimeter;
}

} // namespace

int main()
{
    cv::setNumThreads(1);    // both sides single-threaded
    PrepareOptions prep;
    DescribeOptions desc;
    desc.cal = Calibration{1.25, 1.25, -0.5, -0.5};
    desc.min_area = 20;
    desc.weights = PerimeterWeights::Smooth;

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
    // a library of 50 records: the four, and 46 rectangles and ellipses
    // of other sizes, each taught from 6 placements
    std::vector<ShapeRecord> lib50 = lib;
    for (int r = 0; lib50.size() < 50; ++r) {
        std::vector<Features> shots;
        for (int a = 0; a < 6; ++a) {
            std::vector<Shape> s;
            const double w = 12 + 3 * (r % 12), h = 8 + 2 * (r / 12);
            if (r % 2)
                s.push_back(rect_shape(200.3 + a, 64.2, w, h, 30.0 * a));
            else
                s.push_back(circle_shape(200.3 + a, 64.2, 0.5 * h + r % 7));
            cv::Mat b = prepare(render(512, 128, s), prep);
            shots.push_back(describe(b, label(b), desc).at(0));
        }
        lib50.push_back(record_from(shots, "other", Method::Prax, 1.0));
    }
    const std::vector<Features> &fs = res.features;
    // naming (the distance to every record) and orienting by the named
    // record's method, apart
    double t_id = time_ms([&] {
        for (const Features &f : fs)
            for (const ShapeRecord &r : lib50)
                if (r.holes == int(f.holes.size())) record_distance(f, r);
    }, 500, 20) / double(fs.size());
    double t_idor = time_ms([&] {
        for (const Features &f : fs) identify(f, lib50);
    }, 500, 20) / double(fs.size());
    Result res50 = analyse(img, prep, desc, lib50);
    int known50 = 0;
    for (const Identification &id : res50.ids) known50 += id.record >= 0;
    double t_pipe = time_ms([&] { analyse(img, prep, desc, lib); }, 500, 20);
    double t_pipe50 = time_ms([&] { analyse(img, prep, desc, lib50); }, 500,
                              20);
    cv::Mat bin = prepare(img, prep);
    double t_prep = time_ms([&] { prepare(img, prep); }, 500, 20);
    double t_label = time_ms([&] { label(bin); }, 500, 20);
    cv::Mat lbl, st, ce;
    double t_cc = time_ms(
        [&] { cv::connectedComponentsWithStats(bin, lbl, st, ce, 8); }, 500,
        20);
    std::printf("vision 512x128, 6 objects (%zu found, %d identified: %s):\n",
                res.features.size(), known, found.c_str());
    std::printf("  whole pipeline        %8.4f ms/frame   target <= 0.2 ms"
                "  (thesis VISYS: 25-30 s)\n", t_pipe);
    std::printf("    of which threshold+shrink/grow %.4f ms, labelling with"
                " holes %.4f ms\n", t_prep, t_label);
    std::printf("  connectedComponentsWithStats alone %.4f ms\n", t_cc);
    std::printf("  identification against 50 records %.5f ms an object"
                " (%d of 6 identified), %.1f%% of the pipeline"
                "   target <= 10%%\n", t_id, known50,
                100 * t_id * fs.size() / t_pipe50);
    std::printf("    with the orientation by the record's method %.5f ms"
                " an object\n", t_idor);
    std::printf("    labelling with holes %.4f ms a frame = %.5f ms an"
                " object; whole pipeline with 50 records %.4f ms\n",
                t_label, t_label / fs.size(), t_pipe50);

    // 3. The perimeter estimators' rotation spread, (max - min) / mean
    // over 0 .. 90 degrees every 5.
    std::printf("perimeter rotation spread over 0-90 degrees (max-min, %%"
                " of the mean):\n  %-10s %8s %8s %8s\n", "estimator",
                "square", "T", "disk");
    const char *wn[4] = {"raw", "corrected", "corner", "smooth"};
    const PerimeterWeights ws[4] = {PerimeterWeights::Raw,
                                    PerimeterWeights::Corrected,
                                    PerimeterWeights::Corner,
                                    PerimeterWeights::Smooth};
    for (int w = 0; w < 4; ++w) {
        std::printf("  %-10s", wn[w]);
        for (int shape = 0; shape < 3; ++shape) {
            double mn = 1e300, mx = 0, sum = 0;
            int n = 0;
            for (int d = 0; d <= 90; d += 5) {
                double p = perimeter_at(shape, d, ws[w]);
                mn = std::min(mn, p);
                mx = std::max(mx, p);
                sum += p;
                ++n;
            }
            std::printf(" %7.2f%%", 100 * (mx - mn) / (sum / n));
        }
        std::printf("\n");
    }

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

// make fuzz, vision part (issue 7): many random frames through the run-
// length labelling, cross-checked against OpenCV; the same frames as
// colour, grey+alpha and 16-bit images must label alike; random grey
// garbage through the whole pipeline, which must never throw.
//
//     build/bin/vision_fuzz [FRAMES] [SEED]
#include "visys_core.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace visys;

namespace {

std::vector<Shape> random_scene(std::mt19937 &g, int w, int h)
{
    std::uniform_real_distribution<double> ux(-10, w + 10), uy(-10, h + 10),
        ur(0.5, 30), ua(0, 180);
    std::uniform_int_distribution<int> kind(0, 4), count(0, 80);
    std::vector<Shape> s;
    for (int i = count(g); i > 0; --i) {
        double x = ux(g), y = uy(g), r = ur(g);
        switch (kind(g)) {
        case 0: s.push_back(circle_shape(x, y, r)); break;
        case 1: s.push_back(rect_shape(x, y, r, r / 2, ua(g))); break;
        case 2: s.push_back(polygon_shape(
                    {{x, y}, {x + r, y + r / 3}, {x - r / 2, y + r}})); break;
        case 3: s.push_back(circle_shape(x, y, r / 2, true)); break;
        default: s.push_back(rect_shape(x, y, r, r / 3, ua(g), true)); break;
        }
    }
    return s;
}

using Key = std::tuple<long, int, double, double>;   // area, holes, cx, cy

std::vector<Key> mine(const cv::Mat &bin)
{
    Labelling lab = label(bin, true);
    std::vector<Key> k;
    for (const Blob &b : lab.blobs)
        k.emplace_back(long(b.m.m00), int(b.holes.size()),
                       b.refx + b.m.m10 / b.m.m00,
                       b.refy + b.m.m01 / b.m.m00);
    std::sort(k.begin(), k.end());
    return k;
}

std::vector<Key> theirs(const cv::Mat &bin)
{
    cv::Mat labels, stats, cents;
    int n = cv::connectedComponentsWithStats(bin, labels, stats, cents, 8,
                                             CV_32S);
    std::vector<int> holes(n, 0);
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hier;
    cv::findContours(bin.clone(), contours, hier, cv::RETR_CCOMP,
                     cv::CHAIN_APPROX_NONE);
    for (size_t i = 0; i < contours.size(); ++i) {
        if (hier[i][3] >= 0) continue;
        cv::Point p = contours[i][0];
        int l = labels.at<int>(p.y, p.x);
        for (int c = hier[i][2]; c >= 0; c = hier[c][0]) ++holes[l];
    }
    std::vector<Key> k;
    for (int i = 1; i < n; ++i)
        k.emplace_back(long(stats.at<int>(i, cv::CC_STAT_AREA)), holes[i],
                       cents.at<double>(i, 0), cents.at<double>(i, 1));
    std::sort(k.begin(), k.end());
    return k;
}

// The keys of a that have no match in b: the same area and holes, the
// centroid within 1e-6 pixel.
std::vector<Key> unmatched(const std::vector<Key> &a, std::vector<Key> b)
{
    std::vector<Key> out;
    for (const Key &k : a) {
        auto it = std::find_if(b.begin(), b.end(), [&](const Key &q) {
            return std::get<0>(q) == std::get<0>(k) &&
                   std::get<1>(q) == std::get<1>(k) &&
                   std::fabs(std::get<2>(q) - std::get<2>(k)) < 1e-6 &&
                   std::fabs(std::get<3>(q) - std::get<3>(k)) < 1e-6;
        });
        if (it == b.end()) out.push_back(k);
        else b.erase(it);
    }
    return out;
}

void print_keys(const char *who, const std::vector<Key> &ks)
{
    for (const Key &k : ks)
        std::printf("  %s area %ld holes %d at (%.6f, %.6f)\n", who,
                    std::get<0>(k), std::get<1>(k), std::get<2>(k),
                    std::get<3>(k));
}

} // namespace

int main(int argc, char **argv)
{
    int frames = argc > 1 ? std::atoi(argv[1]) : 2000;
    unsigned seed = argc > 2 ? unsigned(std::atoi(argv[2])) : 1;
    std::mt19937 g(seed);
    std::uniform_int_distribution<int> uw(1, 300), uh(1, 200), thr(-1, 255),
        clean(0, 2), bytes(0, 255);
    std::vector<ShapeRecord> lib(1);
    lib[0].name = "any";
    lib[0].area = {0, 1e9}; lib[0].perimeter = {0, 1e9};
    lib[0].i1 = {0, 1e9}; lib[0].s1 = {0, 1e9}; lib[0].density = {0, 1e9};
    lib[0].method = Method::Symm;
    for (int k = 0; k < NFeatures; ++k) {
        lib[0].spread[k].have = true;
        lib[0].spread[k].mean = 1;
        lib[0].spread[k].sd = 0;          // the floors must hold
    }
    lib[0].hole_fractions.resize(2);
    int mismatches = 0, exceptions = 0;
    long blobs = 0;
    for (int f = 0; f < frames; ++f) {
        const int w = uw(g), h = uh(g);
        try {
            RenderOptions ro;
            ro.noise = (f % 3 == 0) ? 0.05 : 0.0;
            ro.seed = g();
            cv::Mat img = render(w, h, random_scene(g, w, h), ro);
            std::vector<Key> a = mine(img), b = theirs(img);
            std::vector<Key> only_a = unmatched(a, b),
                             only_b = unmatched(b, a);
            if (!only_a.empty() || !only_b.empty()) {
                ++mismatches;
                std::printf("mismatch: frame %d (%dx%d), written to "
                            "vision_fuzz_%d.pgm\n", f, w, h, f);
                cv::imwrite("vision_fuzz_" + std::to_string(f) + ".pgm", img);
                print_keys("mine only:  ", only_a);
                print_keys("OpenCV only:", only_b);
            }
            // grey garbage through the whole pipeline
            cv::Mat grey(h, w, CV_8UC1);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    grey.at<uchar>(y, x) = uchar(bytes(g));
            PrepareOptions po;
            po.threshold = thr(g);
            po.clean = clean(g);
            po.invert = f & 1;
            DescribeOptions d;
            lib[0].holes = f % 3;
            // the same frame as colour, grey+alpha and 16-bit images
            cv::Mat colour, alpha, deep;
            cv::cvtColor(img, colour, cv::COLOR_GRAY2BGR);
            cv::merge(std::vector<cv::Mat>{img, img}, alpha);
            img.convertTo(deep, CV_16U, 257);
            for (const cv::Mat *m : {&colour, &alpha, &deep}) {
                PrepareOptions plain;
                if (mine(prepare(*m, plain)) != mine(prepare(img, plain))) {
                    ++mismatches;
                    std::printf("mismatch: frame %d as %d channels, depth "
                                "%d\n", f, m->channels(), m->depth());
                }
            }
            for (const cv::Mat *m : {&img, &grey}) {
                Result r = analyse(*m, po, d, lib);
                blobs += long(r.features.size());
                for (const Features &ft : r.features) orient_all(ft, {});
            }
            // turned views of the largest object (teaching), garbage too
            ViewOptions vo;
            vo.angles = {0.0, 33.3, -90.0, 181.5};
            vo.jitters = {-10, 0, 10};
            vo.bilinear = f & 2;
            vo.blur = f & 4;
            vo.noise = (f % 5) * 0.002;
            vo.seed = g();
            for (const cv::Mat *m : {&img, &grey})
                for (const Features &ft : views(*m, po, d, vo)) {
                    identify(ft, lib);
                    ++blobs;
                }
        } catch (const std::exception &e) {
            ++exceptions;
            std::printf("exception: frame %d (%dx%d): %s\n", f, w, h,
                        e.what());
        }
    }
    std::printf("vision fuzz: %d frames, %ld blobs analysed (and views), "
                "%d labelling "
                "mismatches with OpenCV, %d exceptions\n",
                frames, blobs, mismatches, exceptions);
    return mismatches || exceptions ? 1 : 0;
}

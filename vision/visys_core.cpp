// VISYS core, see visys_core.hpp.  Thesis 4.2.3 and appendix B.
#include "visys_core.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace visys {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// ---------------------------------------------------------------------
// Rendering

Shape circle_shape(double cx, double cy, double r, bool hole)
{
    Shape s;
    s.kind = Shape::Circle;
    s.cx = cx; s.cy = cy; s.r = r; s.hole = hole;
    return s;
}

Shape rect_shape(double cx, double cy, double w, double h, double deg,
                 bool hole)
{
    double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
    std::vector<cv::Point2d> pts;
    const double corner[4][2] = {{-w / 2, -h / 2}, {w / 2, -h / 2},
                                 {w / 2, h / 2}, {-w / 2, h / 2}};
    for (auto &k : corner)
        pts.emplace_back(cx + c * k[0] - s * k[1], cy + s * k[0] + c * k[1]);
    return polygon_shape(pts, hole);
}

Shape polygon_shape(const std::vector<cv::Point2d> &pts, bool hole)
{
    Shape s;
    s.kind = Shape::Polygon;
    s.pts = pts; s.hole = hole;
    return s;
}

namespace {

// A pixel is 'on' when its centre lies inside the shape (even-odd rule
// for polygons, half-open at the edges), so an axis-aligned rectangle on
// pixel boundaries covers exactly W x H pixels.
void fill_pixels(cv::Mat &img, int y, double x0d, double x1d, uchar v)
{
    // pixels x0 .. x1-1, clipped
    int x0 = int(std::max(0.0, x0d));
    int x1 = int(std::min(double(img.cols), x1d));
    if (x1 > x0) std::memset(img.ptr<uchar>(y) + x0, v, size_t(x1 - x0));
}

// centres x with xa <= x < xb
void fill_span(cv::Mat &img, int y, double xa, double xb, uchar v)
{
    fill_pixels(img, y, std::ceil(xa), std::ceil(xb), v);
}

void fill_circle(cv::Mat &img, const Shape &s, uchar v)
{
    int y0 = std::max(0, int(std::ceil(s.cy - s.r)));
    int y1 = std::min(img.rows - 1, int(std::floor(s.cy + s.r)));
    for (int y = y0; y <= y1; ++y) {
        double dy = y - s.cy, h2 = s.r * s.r - dy * dy;
        if (h2 < 0) continue;
        double h = std::sqrt(h2);
        fill_pixels(img, y, std::ceil(s.cx - h), std::floor(s.cx + h) + 1, v);
    }
}

void fill_polygon(cv::Mat &img, const Shape &s, uchar v)
{
    const auto &p = s.pts;
    const size_t n = p.size();
    double ymin = p[0].y, ymax = p[0].y;
    for (auto &q : p) {
        ymin = std::min(ymin, q.y);
        ymax = std::max(ymax, q.y);
    }
    int y0 = std::max(0, int(std::ceil(ymin)));
    int y1 = std::min(img.rows - 1, int(std::floor(ymax)));
    std::vector<double> xs;
    for (int y = y0; y <= y1; ++y) {
        xs.clear();
        for (size_t i = 0; i < n; ++i) {
            const cv::Point2d &a = p[i], &b = p[(i + 1) % n];
            if ((a.y <= y) != (b.y <= y))
                xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
        }
        std::sort(xs.begin(), xs.end());
        for (size_t i = 0; i + 1 < xs.size(); i += 2)
            fill_span(img, y, xs[i], xs[i + 1], v);
    }
}

// Draw shapes on a 0/255 mask.
void draw_shapes(cv::Mat &mask, const std::vector<Shape> &shapes)
{
    for (const Shape &s : shapes) {
        uchar v = s.hole ? 0 : 255;
        if (s.kind == Shape::Circle) {
            if (s.r > 0) fill_circle(mask, s, v);
        } else if (s.kind == Shape::Group) {
            cv::Mat own(mask.size(), CV_8UC1, cv::Scalar(0));
            draw_shapes(own, s.members);
            cv::bitwise_or(mask, own, mask);
        } else if (s.pts.size() >= 3) {
            fill_polygon(mask, s, v);
        }
    }
}

} // namespace

Shape group_shape(const std::vector<Shape> &members)
{
    Shape s;
    s.kind = Shape::Group;
    s.members = members;
    return s;
}

cv::Mat render(int width, int height, const std::vector<Shape> &shapes,
               const RenderOptions &opt)
{
    CV_Assert(width > 0 && height > 0);
    cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
    draw_shapes(mask, shapes);
    cv::Mat img(height, width, CV_8UC1, cv::Scalar(opt.background));
    img.setTo(cv::Scalar(opt.foreground), mask);
    if (opt.noise > 0) {
        std::mt19937 gen(opt.seed);
        std::bernoulli_distribution flip(std::min(1.0, opt.noise));
        for (int y = 0; y < height; ++y) {
            uchar *row = img.ptr<uchar>(y);
            for (int x = 0; x < width; ++x)
                if (flip(gen))
                    row[x] = row[x] == opt.foreground ? opt.background
                                                      : opt.foreground;
        }
    }
    return img;
}

// ---------------------------------------------------------------------
// Preparation: threshold, shrink and grow

cv::Mat prepare(const cv::Mat &image, const PrepareOptions &opt)
{
    CV_Assert(!image.empty());
    cv::Mat grey;
    if (image.channels() == 3)
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4)
        cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
    else if (image.channels() == 2)      // grey and alpha
        cv::extractChannel(image, grey, 0);
    else
        grey = image;
    if (grey.depth() != CV_8U) {
        double lo, hi;
        cv::minMaxLoc(grey, &lo, &hi);
        cv::Mat g8;
        grey.convertTo(g8, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0,
                       hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
        grey = g8;
    }
    cv::Mat bin;
    int type = opt.invert ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY;
    if (opt.threshold < 0)
        cv::threshold(grey, bin, 0, 255, type | cv::THRESH_OTSU);
    else   // 'on' when grey >= threshold
        cv::threshold(grey, bin, opt.threshold - 1, 255, type);
    if (opt.clean > 0) {
        cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
        cv::Mat tmp;
        // Opening: shrink with an 'off' border so specks on the edge
        // vanish too, then grow back.
        cv::erode(bin, tmp, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
                  cv::Scalar(0));
        cv::dilate(tmp, bin, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
                   cv::Scalar(0));
        // Closing: grow then shrink; the shrink treats the outside as
        // 'on' so that objects touching the edge keep touching it.
        cv::dilate(bin, tmp, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
                   cv::Scalar(0));
        cv::erode(tmp, bin, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
                  cv::Scalar(255));
    }
    return bin;
}

// ---------------------------------------------------------------------
// Run-length coding and connectivity

namespace {

// Sums of x^p over the integers a..b, p = 1, 2, 3, as P(b) - P(a-1).
inline double p1(double k) { return k * (k + 1) / 2; }
inline double p2(double k) { return k * (k + 1) * (2 * k + 1) / 6; }
inline double p3(double k) { double t = p1(k); return t * t; }

int find_root(std::vector<int> &parent, int i)
{
    int r = i;
    while (parent[r] != r) r = parent[r];
    while (parent[i] != r) { int n = parent[i]; parent[i] = r; i = n; }
    return r;
}

// Roots are the smallest index: the first run of a component in scan
// order, i.e. its topmost-leftmost one.
inline void unite(std::vector<int> &parent, int a, int b)
{
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
}

// Append the 'on' runs of one row.  Binary rows are mostly long stretches
// of 0 or 255, so the scan skips whole 8-byte words where it can.
void row_runs(const uchar *row, int width, int y, std::vector<Run> &runs)
{
    int x = 0;
    while (x < width) {
        while (x + 8 <= width) {
            uint64_t w;
            std::memcpy(&w, row + x, 8);
            if (w != 0) break;
            x += 8;
        }
        while (x < width && row[x] == 0) ++x;
        if (x >= width) break;
        int x0 = x;
        while (x + 8 <= width) {
            uint64_t w;
            std::memcpy(&w, row + x, 8);
            // all eight bytes non-zero?
            uint64_t z = (w - 0x0101010101010101ULL) & ~w &
                         0x8080808080808080ULL;
            if (z != 0) break;
            x += 8;
        }
        while (x < width && row[x] != 0) ++x;
        runs.push_back({y, x0, x});
    }
}

} // namespace

void Moments::add_run(int y, int x0, int x1)
{
    double n = x1 - x0, a = x0, b = x1 - 1;
    double s1 = p1(b) - p1(a - 1), s2 = p2(b) - p2(a - 1),
           s3 = p3(b) - p3(a - 1);
    double yy = y, y2 = yy * yy;
    m00 += n;
    m10 += s1;
    m01 += n * yy;
    m20 += s2;
    m11 += s1 * yy;
    m02 += n * y2;
    m30 += s3;
    m21 += s2 * yy;
    m12 += s1 * y2;
    m03 += n * y2 * yy;
}

Labelling label(const cv::Mat &binary, bool with_holes)
{
    Labelling lab;
    label(binary, with_holes, lab);
    return lab;
}

void label(const cv::Mat &binary, bool with_holes, Labelling &lab)
{
    CV_Assert(binary.type() == CV_8UC1);
    const int width = binary.cols, height = binary.rows;
    std::vector<Run> &runs = lab.runs;
    std::vector<int> &row_start = lab.row_start;
    std::vector<int> &parent = lab.parent;
    runs.clear();
    lab.blobs.clear();
    row_start.assign(height + 1, 0);
    parent.clear();
    int prev_b = 0, prev_e = 0;
    for (int y = 0; y < height; ++y) {
        int cur_b = int(runs.size());
        row_start[y] = cur_b;
        row_runs(binary.ptr<uchar>(y), width, y, runs);
        int cur_e = int(runs.size());
        parent.resize(cur_e);
        int j = prev_b;
        for (int r = cur_b; r < cur_e; ++r) {
            parent[r] = r;
            const Run &rr = runs[r];
            // 8-connected: previous-row run q touches when
            // q.x0 <= rr.x1 and rr.x0 <= q.x1 (ends exclusive).
            while (j < prev_e && runs[j].x1 < rr.x0) ++j;
            for (int k = j; k < prev_e && runs[k].x0 <= rr.x1; ++k)
                unite(parent, r, k);
        }
        prev_b = cur_b;
        prev_e = cur_e;
    }
    row_start[height] = int(runs.size());

    const int nruns = int(runs.size());
    lab.run_blob.assign(nruns, -1);
    for (int i = 0; i < nruns; ++i) {
        int root = find_root(parent, i);
        int b;
        if (root == i) {
            b = int(lab.blobs.size());
            Blob blob;
            blob.first_run = i;
            blob.refx = runs[i].x0;
            blob.refy = runs[i].y;
            blob.xmin = runs[i].x0; blob.xmax = runs[i].x1 - 1;
            blob.ymin = blob.ymax = runs[i].y;
            lab.blobs.push_back(blob);
        } else {
            b = lab.run_blob[root];
        }
        lab.run_blob[i] = b;
        Blob &bl = lab.blobs[b];
        const Run &r = runs[i];
        bl.m.add_run(r.y - bl.refy, r.x0 - bl.refx, r.x1 - bl.refx);
        bl.xmin = std::min(bl.xmin, r.x0);
        bl.xmax = std::max(bl.xmax, r.x1 - 1);
        bl.ymax = std::max(bl.ymax, r.y);
        if (r.y == 0 || r.y == height - 1 || r.x0 == 0 || r.x1 == width)
            bl.touches_border = true;
    }
    if (!with_holes) return;

    // Background runs (gaps), 4-connected.  A gap component that never
    // reaches the edge is a hole of the object left of its first gap.
    std::vector<Gap> &gaps = lab.gaps;
    std::vector<int> &gparent = lab.gparent;
    std::vector<char> &gborder = lab.gborder;
    gaps.clear();
    gparent.clear();
    gborder.clear();
    int pb = 0, pe = 0;
    for (int y = 0; y < height; ++y) {
        int cb = int(gaps.size());
        int x = 0, left = -1;
        for (int r = row_start[y]; r < row_start[y + 1]; ++r) {
            if (runs[r].x0 > x) gaps.push_back({y, x, runs[r].x0, left});
            x = runs[r].x1;
            left = r;
        }
        if (x < width) gaps.push_back({y, x, width, left});
        int ce = int(gaps.size());
        gparent.resize(ce);
        gborder.resize(ce);
        int j = pb;
        for (int g = cb; g < ce; ++g) {
            gparent[g] = g;
            const Gap &gg = gaps[g];
            gborder[g] = (y == 0 || y == height - 1 || gg.x0 == 0 ||
                          gg.x1 == width);
            while (j < pe && gaps[j].x1 <= gg.x0) ++j;
            for (int k = j; k < pe && gaps[k].x0 < gg.x1; ++k) {
                int a = find_root(gparent, g), b = find_root(gparent, k);
                char flag = gborder[a] | gborder[b];
                unite(gparent, a, b);
                gborder[find_root(gparent, a)] = flag;
            }
        }
        pb = cb;
        pe = ce;
    }
    const int ngaps = int(gaps.size());
    std::vector<int> &hole_of = lab.hole_of;   // root gap -> hole
    hole_of.assign(ngaps, -1);
    std::vector<Moments> hm;
    std::vector<std::pair<int, int>> where;
    for (int g = 0; g < ngaps; ++g) {
        int root = find_root(gparent, g);
        if (gborder[root]) continue;
        if (hole_of[root] < 0) {
            hole_of[root] = int(hm.size());
            hm.emplace_back();
            where.emplace_back(lab.run_blob[gaps[root].left_run], root);
        }
        const Gap &gg = gaps[g];
        const Gap &rg = gaps[root];
        hm[hole_of[root]].add_run(gg.y - rg.y, gg.x0 - rg.x0, gg.x1 - rg.x0);
    }
    for (size_t h = 0; h < hm.size(); ++h) {
        const Gap &rg = gaps[where[h].second];
        HoleInfo hi;
        hi.area = hm[h].m00;
        hi.cx = rg.x0 + hm[h].m10 / hm[h].m00;
        hi.cy = rg.y + hm[h].m01 / hm[h].m00;
        hi.start_x = rg.x0;
        hi.start_y = rg.y;
        lab.blobs[where[h].first].holes.push_back(hi);
    }
}

// ---------------------------------------------------------------------
// Boundary tracing

namespace {
// Direction d: 0 east, counting anticlockwise on the screen (y is down).
const int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
const int kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

inline bool on(const cv::Mat &b, int x, int y)
{
    return x >= 0 && y >= 0 && x < b.cols && y < b.rows &&
           b.ptr<uchar>(y)[x] != 0;
}
} // namespace

void trace_boundary(const cv::Mat &binary, int x, int y, int start_dir,
                    int &nx, int &ny, int &nd, std::vector<cv::Point> *pts)
{
    // Moore neighbour tracing with the background kept on the right;
    // start_dir points at a known background neighbour of (x, y).
    const cv::Point p0(x, y);
    cv::Point cur = p0, p1(-1, -1);
    int search = start_dir;
    bool first = true;
    if (pts) pts->push_back(p0);
    const long limit = 4L * binary.cols * binary.rows + 16;
    for (long step = 0; step < limit; ++step) {
        int d = -1;
        for (int t = 0; t < 8; ++t) {
            int dd = (search + t) & 7;
            if (on(binary, cur.x + kDx[dd], cur.y + kDy[dd])) {
                d = dd;
                break;
            }
        }
        if (d < 0) return;                      // an isolated pixel
        cv::Point nxt(cur.x + kDx[d], cur.y + kDy[d]);
        if (!first && cur == p0 && nxt == p1) {
            if (pts) pts->pop_back();           // p0, already the first
            break;
        }
        if (first) { p1 = nxt; first = false; }
        if (d & 1) ++nd;
        else if (d == 0 || d == 4) ++nx;
        else ++ny;
        cur = nxt;
        if (pts) pts->push_back(cur);
        search = (d & 1) ? (d + 6) & 7 : (d + 7) & 7;
    }
}

// ---------------------------------------------------------------------
// Descriptors

cv::Point2d Calibration::camera(double x, double y) const
{
    const double dx = (x - u0) * sx, dy = (y - v0) * sy;
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * dx - s * dy, s * dx + c * dy};
}

std::vector<Features> describe(const cv::Mat &binary, const Labelling &lab,
                               const DescribeOptions &opt)
{
    std::vector<Features> out;
    const double sx = opt.cal.sx, sy = opt.cal.sy;
    const double sd = std::sqrt(sx * sx + sy * sy);
    int index = 0;
    for (const Blob &b : lab.blobs) {
        const Moments &m = b.m;
        if (m.m00 < opt.min_area) continue;
        Features f;
        f.index = ++index;
        f.sx = sx;
        f.sy = sy;
        const double A = m.m00, xb = m.m10 / A, yb = m.m01 / A;
        f.cx = b.refx + xb;
        f.cy = b.refy + yb;
        f.theta = opt.cal.theta;
        const cv::Point2d cam = opt.cal.camera(f.cx, f.cy);
        f.x = cam.x;
        f.y = cam.y;
        f.mu20 = m.m20 - m.m10 * xb;
        f.mu02 = m.m02 - m.m01 * yb;
        f.mu11 = m.m11 - m.m10 * yb;
        f.mu30 = m.m30 - 3 * xb * m.m20 + 2 * xb * xb * m.m10;
        f.mu03 = m.m03 - 3 * yb * m.m02 + 2 * yb * yb * m.m01;
        f.mu21 = m.m21 - yb * m.m20 - 2 * xb * m.m11 + 2 * xb * xb * m.m01;
        f.mu12 = m.m12 - xb * m.m02 - 2 * yb * m.m11 + 2 * yb * yb * m.m10;
        // calibrated central moments (x scaled by sx, dA by sx sy)
        const double Ac = A * sx * sy;
        const double c20 = f.mu20 * sx * sx * sx * sy,
                     c02 = f.mu02 * sx * sy * sy * sy,
                     c11 = f.mu11 * sx * sx * sy * sy,
                     c30 = f.mu30 * std::pow(sx, 4) * sy,
                     c03 = f.mu03 * sx * std::pow(sy, 4),
                     c21 = f.mu21 * std::pow(sx, 3) * sy * sy,
                     c12 = f.mu12 * sx * sx * std::pow(sy, 3);
        f.area = Ac;
        // B.2: mu_pq / A^((p+q)/2 + 1)
        f.i1 = (c20 + c02) / (Ac * Ac);
        f.i2 = ((c20 - c02) * (c20 - c02) + 4 * c11 * c11) / std::pow(Ac, 4);
        f.i3 = (std::pow(c30 - 3 * c12, 2) + std::pow(3 * c21 - c03, 2)) /
               std::pow(Ac, 5);
        // B.3.2: the ellipse of the same second moments has semi-axes
        // with (ab)^4 = (4/pi)^2 (mu20 mu02 - mu11^2); density = A/(pi ab)
        const double det = c20 * c02 - c11 * c11;
        f.density = det > 0
            ? Ac / (kPi * std::pow(16.0 / (kPi * kPi) * det, 0.25)) : 0.0;
        f.xmin = b.xmin; f.xmax = b.xmax; f.ymin = b.ymin; f.ymax = b.ymax;
        f.touches_border = b.touches_border;
        // perimeter: outer boundary from the topmost-leftmost pixel (its
        // west neighbour is off), then each hole from the pixel left of
        // the hole's topmost-leftmost pixel (its east neighbour is off).
        const Run &r0 = lab.runs[b.first_run];
        trace_boundary(binary, r0.x0, r0.y, 4, f.nx, f.ny, f.nd, &f.outline);
        for (const HoleInfo &h : b.holes) {
            trace_boundary(binary, h.start_x - 1, h.start_y, 0, f.nx, f.ny,
                           f.nd, nullptr);
            HoleInfo hc = h;
            hc.area = h.area * sx * sy;
            const cv::Point2d hcam = opt.cal.camera(h.cx, h.cy);
            hc.x = hcam.x;
            hc.y = hcam.y;
            f.holes.push_back(hc);
        }
        double p = f.nx * sx + f.ny * sy + f.nd * sd;
        if (opt.weights == PerimeterWeights::Corrected) {
            // Kulpa's 0.948 removes the bias of 8-chain lengths; the chain
            // joins pixel centres, half a pixel inside the true edge, and
            // offsetting a closed curve by half a pixel adds pi (outer)
            // or removes pi (each hole).
            const double half_turn = kPi * 0.5 * (sx + sy);
            p = 0.948 * p + half_turn * (1.0 - double(b.holes.size()));
            if (p < 0) p = 0;
        }
        f.perimeter = p;
        f.s1 = Ac > 0 ? p * p / (4 * kPi * Ac) : 0;
        f.groover = Ac > 0 ? p * p / Ac : 0;
        out.push_back(std::move(f));
    }
    return out;
}

// ---------------------------------------------------------------------
// Orientation

namespace {

// Outline points relative to the centroid, in the calibrated units.
std::vector<cv::Point2d> outline_rel(const Features &f, double sx, double sy)
{
    std::vector<cv::Point2d> v;
    v.reserve(f.outline.size());
    for (const cv::Point &p : f.outline)
        v.emplace_back((p.x - f.cx) * sx, (p.y - f.cy) * sy);
    return v;
}

struct Scales { double sx, sy; };

bool orient_hole(const Features &f, Scales s, double &angle)
{
    if (f.holes.empty()) return false;
    double vx = 0, vy = 0, mean = 0;
    for (const HoleInfo &h : f.holes) {
        double dx = (h.cx - f.cx) * s.sx, dy = (h.cy - f.cy) * s.sy;
        vx += dx; vy += dy;
        mean += std::hypot(dx, dy);
    }
    mean /= double(f.holes.size());
    const double tiny = 0.5 * std::min(s.sx, s.sy);
    if (std::hypot(vx, vy) > std::max(0.1 * mean, tiny)) {
        angle = std::atan2(vy, vx);
        return true;
    }
    // symmetric holes: the largest first moment of area
    double best = 0;
    for (const HoleInfo &h : f.holes) {
        double dx = (h.cx - f.cx) * s.sx, dy = (h.cy - f.cy) * s.sy;
        double moment = h.area * std::hypot(dx, dy);
        if (std::hypot(dx, dy) > tiny && moment > best) {
            best = moment;
            angle = std::atan2(dy, dx);
        }
    }
    return best > 0;
}

bool orient_prax(const Features &f, Scales s, double &angle)
{
    const double c20 = f.mu20 * s.sx * s.sx, c02 = f.mu02 * s.sy * s.sy,
                 c11 = f.mu11 * s.sx * s.sy;
    const double spread = c20 + c02;
    if (spread <= 0) return false;
    if (std::hypot(c20 - c02, 2 * c11) < 1e-3 * spread) return false;
    double th = 0.5 * std::atan2(2 * c11, c20 - c02);
    // theta or theta + 180: the sign of the third moment along the axis
    const double c = std::cos(th), sn = std::sin(th);
    const double c30 = f.mu30 * std::pow(s.sx, 3),
                 c21 = f.mu21 * s.sx * s.sx * s.sy,
                 c12 = f.mu12 * s.sx * s.sy * s.sy,
                 c03 = f.mu03 * std::pow(s.sy, 3);
    double skew = c * c * c * c30 + 3 * c * c * sn * c21 +
                  3 * c * sn * sn * c12 + sn * sn * sn * c03;
    if (skew < 0) th += kPi;
    angle = std::atan2(std::sin(th), std::cos(th));
    return true;
}

bool orient_radius(const Features &f, Scales s, bool want_max, double &angle)
{
    std::vector<cv::Point2d> p = outline_rel(f, s.sx, s.sy);
    const int n = int(p.size());
    if (n < 3) return false;
    std::vector<double> r(n);
    int best = 0;
    for (int i = 0; i < n; ++i) {
        r[i] = std::hypot(p[i].x, p[i].y);
        if (want_max ? r[i] > r[best] : r[i] < r[best]) best = i;
    }
    // average over the stretch of the outline within a pixel of the
    // extreme, so a flat extreme gives its middle
    const double tol = std::min(s.sx, s.sy);
    double vx = p[best].x / std::max(r[best], 1e-12),
           vy = p[best].y / std::max(r[best], 1e-12);
    for (int dir = -1; dir <= 1; dir += 2)
        for (int k = 1; k < n / 2; ++k) {
            int i = ((best + dir * k) % n + n) % n;
            if (std::fabs(r[i] - r[best]) > tol) break;
            if (r[i] > 0) { vx += p[i].x / r[i]; vy += p[i].y / r[i]; }
        }
    if (std::hypot(vx, vy) < 1e-9) return false;
    angle = std::atan2(vy, vx);
    return true;
}

// 4.2.3, the modified circle method, equations 4.1 to 4.12.
bool orient_symm(const Features &f, Scales s, const MethodParams &mp,
                 double &angle)
{
    std::vector<cv::Point2d> p = outline_rel(f, s.sx, s.sy);
    const int n = int(p.size());
    if (n < 3 || mp.k <= 0) return false;
    const double reff = std::sqrt(mp.k * f.area / kPi);          // 4.1
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) r[i] = std::hypot(p[i].x, p[i].y);   // 4.2
    auto rbar = [&](int i) { return 0.5 * (r[i] + r[(i + 1) % n]); }; // 4.4
    int start = -1;
    for (int i = 0; i < n; ++i)
        if (rbar(i) <= reff) { start = i; break; }
    if (start < 0) return false;            // the circle never leaves it
    double Vx = 0, Vy = 0;
    double tau = 0, vx = 0, vy = 0;
    bool in = false;
    auto close_segment = [&]() {
        const double len = std::hypot(vx, vy);
        if (in && tau > mp.min_segment && len > 0) {                // 4.11
            Vx += vx / len * tau;
            Vy += vy / len * tau;
        }
        tau = vx = vy = 0;
        in = false;
    };
    for (int t = 1; t <= n; ++t) {
        const int i = (start + t) % n, j = (i + 1) % n;
        if (rbar(i) > reff) {
            cv::Point2d a = p[i], b = p[j];
            // straddling points: the intersection by linear interpolation
            if (r[i] < reff && r[j] > r[i])
                a = p[i] + (p[j] - p[i]) * ((reff - r[i]) / (r[j] - r[i]));
            else if (r[j] < reff && r[i] > r[j])
                b = p[j] + (p[i] - p[j]) * ((reff - r[j]) / (r[i] - r[j]));
            // 4.5-4.6: the angle between the radii, exactly (atan2)
            // rather than by the small-angle approximation
            const double dth = std::atan2(std::fabs(a.x * b.y - a.y * b.x),
                                          a.x * b.x + a.y * b.y);
            const double mth = std::atan2(a.y + b.y, a.x + b.x);     // 4.8
            tau += dth;                                              // 4.7
            vx += std::cos(mth);                                     // 4.9
            vy += std::sin(mth);                                     // 4.10
            in = true;
        } else if (in) {
            close_segment();
        }
    }
    close_segment();
    if (std::hypot(Vx, Vy) < 1e-9) return false;                      // 4.12
    angle = std::atan2(Vy, Vx);
    return true;
}

Scales scales_of(const Features &f) { return {f.sx, f.sy}; }

} // namespace

bool orient(const Features &f, Method m, const MethodParams &p,
            double &angle)
{
    Scales s = scales_of(f);
    bool ok = false;
    double a = 0;
    switch (m) {
    case Method::Hole: ok = orient_hole(f, s, a); break;
    case Method::Prax: ok = orient_prax(f, s, a); break;
    case Method::Max: ok = orient_radius(f, s, true, a); break;
    case Method::Min: ok = orient_radius(f, s, false, a); break;
    case Method::Symm: ok = orient_symm(f, s, p, a); break;
    }
    if (ok) {
        // from the scaled image frame to the camera frame
        a += f.theta;
        angle = std::atan2(std::sin(a), std::cos(a));
    }
    return ok;
}

Orientations orient_all(const Features &f, const MethodParams &p)
{
    Orientations o;
    o.hole_ok = orient(f, Method::Hole, p, o.hole);
    o.prax_ok = orient(f, Method::Prax, p, o.prax);
    o.max_ok = orient(f, Method::Max, p, o.max);
    o.min_ok = orient(f, Method::Min, p, o.min);
    o.symm_ok = orient(f, Method::Symm, p, o.symm);
    return o;
}

// ---------------------------------------------------------------------
// Identification

namespace {
inline bool within(const Range &r, double v) { return v >= r.lo && v <= r.hi; }
inline double ndist(const Range &r, double v)
{
    double half = 0.5 * (r.hi - r.lo), mid = 0.5 * (r.hi + r.lo);
    double d = (v - mid) / (half > 0 ? half : 1e-12);
    return d * d;
}
} // namespace

Identification identify(const Features &f,
                        const std::vector<ShapeRecord> &library)
{
    Identification id;
    if (f.touches_border) {
        id.refused_border = true;
        return id;
    }
    double best = 0;
    for (size_t i = 0; i < library.size(); ++i) {
        const ShapeRecord &s = library[i];
        if (s.holes != int(f.holes.size())) continue;
        if (!within(s.area, f.area) || !within(s.perimeter, f.perimeter) ||
            !within(s.i1, f.i1) || !within(s.s1, f.s1) ||
            !within(s.density, f.density))
            continue;
        double d = ndist(s.area, f.area) + ndist(s.perimeter, f.perimeter) +
                   ndist(s.i1, f.i1) + ndist(s.s1, f.s1) +
                   ndist(s.density, f.density);
        if (id.candidates.empty() || d < best) {
            best = d;
            id.record = int(i);
        }
        id.candidates.push_back(int(i));
    }
    if (id.record >= 0) {
        const ShapeRecord &s = library[id.record];
        id.angle_ok = orient(f, s.method, s.params, id.angle);
    }
    return id;
}

Result analyse(const cv::Mat &image, const PrepareOptions &prep,
               const DescribeOptions &desc,
               const std::vector<ShapeRecord> &library)
{
    Result res;
    cv::Mat bin = prepare(image, prep);
    Labelling lab = label(bin, true);
    res.features = describe(bin, lab, desc);
    res.ids.reserve(res.features.size());
    for (const Features &f : res.features)
        res.ids.push_back(identify(f, library));
    return res;
}

} // namespace visys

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

cv::Mat to_grey(const cv::Mat &image)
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
    return grey;
}

int threshold_of(const cv::Mat &grey, const PrepareOptions &opt)
{
    if (opt.threshold >= 0) return opt.threshold;
    cv::Mat tmp;
    // Otsu's t: 'on' when grey > t, i.e. grey >= t + 1
    double t = cv::threshold(grey, tmp, 0, 255,
                             cv::THRESH_BINARY | cv::THRESH_OTSU);
    return int(t) + 1;
}

namespace {

void set_gap_pixels(cv::Mat &img, const Gap &g, uchar v)
{
    std::memset(img.ptr<uchar>(g.y) + g.x0, v, size_t(g.x1 - g.x0));
}

int gap_root(Labelling &lab, int g);

// Per hole of a labelling, its gaps.
std::vector<std::vector<int>> hole_gaps(Labelling &lab)
{
    std::vector<std::vector<int>> hg(lab.hole_root.size());
    for (int g = 0; g < int(lab.gaps.size()); ++g) {
        int h = lab.hole_of[gap_root(lab, g)];
        if (h >= 0) hg[h].push_back(g);
    }
    return hg;
}

// The cleaning's topology repair (see prepare): F is the opened and
// closed image, B the thresholded one.  Returns true when F changed.
bool repair_holes(const cv::Mat &B, Labelling &lb,
                  const std::vector<std::vector<int>> &bgaps,
                  const std::vector<char> &is_big,
                  const std::vector<int> &grow, cv::Mat &F,
                  const PrepareOptions &opt, bool last, Labelling &lf)
{
    label(F, true, lf);
    const int nbh = int(lb.hole_root.size()), nfh = int(lf.hole_root.size());
    if (nbh == 0 && nfh == 0) return false;
    std::vector<std::vector<int>> fgaps = hole_gaps(lf);
    // which raw holes (or the raw outside, -1) each F hole covers
    std::vector<int> owner(nbh, -1), owners(nbh, 0);
    bool changed = false;
    const int pad = 2 * std::max(1, opt.clean) + 2;
    for (int fh = 0; fh < nfh; ++fh) {
        bool outside = false, any_big = false, any = false;
        int x0 = F.cols, x1 = 0, y0 = F.rows, y1 = 0;
        std::vector<int> covers;
        for (int g : fgaps[fh]) {
            const Gap &fg = lf.gaps[g];
            x0 = std::min(x0, fg.x0); x1 = std::max(x1, fg.x1);
            y0 = std::min(y0, fg.y); y1 = std::max(y1, fg.y);
            for (int k = grow[fg.y]; k < grow[fg.y + 1]; ++k) {
                const Gap &rg = lb.gaps[k];
                if (rg.x1 <= fg.x0 || rg.x0 >= fg.x1) continue;
                int r = gap_root(lb, k);
                any = true;
                if (lb.gborder[r]) { outside = true; continue; }
                int h = lb.hole_of[r];
                if (h >= 0) {
                    covers.push_back(h);
                    if (is_big[h]) any_big = true;
                }
            }
        }
        std::sort(covers.begin(), covers.end());
        covers.erase(std::unique(covers.begin(), covers.end()),
                     covers.end());
        if (outside) {
            // A pocket sealed by the closing: open the fill pixels that
            // border it again (the 8-connected parts of F and not B).
            cv::Rect roi(std::max(0, x0 - pad), std::max(0, y0 - pad), 0, 0);
            roi.width = std::min(F.cols, x1 + pad) - roi.x;
            roi.height = std::min(F.rows, y1 + 1 + pad) - roi.y;
            cv::Mat hm(roi.size(), CV_8UC1, cv::Scalar(0));
            for (int g : fgaps[fh]) {
                const Gap &fg = lf.gaps[g];
                std::memset(hm.ptr<uchar>(fg.y - roi.y) + fg.x0 - roi.x, 255,
                            size_t(fg.x1 - fg.x0));
            }
            cv::Mat fill = F(roi) & ~B(roi), seed, lbl;
            cv::dilate(hm, seed, cv::getStructuringElement(cv::MORPH_RECT,
                                                           {3, 3}));
            seed &= fill;
            int n = cv::connectedComponents(fill, lbl, 8, CV_32S);
            std::vector<char> hit(n, 0);
            for (int y = 0; y < roi.height; ++y) {
                const uchar *sp = seed.ptr<uchar>(y);
                const int *lp = lbl.ptr<int>(y);
                for (int x = 0; x < roi.width; ++x)
                    if (sp[x]) hit[lp[x]] = 1;
            }
            cv::Mat froi = F(roi);
            for (int y = 0; y < roi.height; ++y) {
                const int *lp = lbl.ptr<int>(y);
                uchar *fp = froi.ptr<uchar>(y);
                for (int x = 0; x < roi.width; ++x)
                    if (lp[x] > 0 && hit[lp[x]]) fp[x] = 0;
            }
            changed = true;
            if (last)       // could not reopen it: fill it
                for (int g : fgaps[fh]) set_gap_pixels(F, lf.gaps[g], 255);
        } else if (!any || !any_big) {
            // only small raw holes (or none: pixels the opening removed)
            for (int g : fgaps[fh]) set_gap_pixels(F, lf.gaps[g], 255);
            changed = true;
        } else {
            for (int h : covers) {
                ++owners[h];
                owner[h] = fh;
            }
        }
    }
    for (int h = 0; h < nbh; ++h) {
        if (!is_big[h]) continue;
        if (owners[h] != 1) {
            // lost (filled, or opened to the outside) or split: the raw
            // hole's pixels back, and on the last round the raw pixels
            // round it (a wall the opening broke)
            for (int g : bgaps[h]) set_gap_pixels(F, lb.gaps[g], 0);
            if (last || owners[h] == 0) {
                int x0 = F.cols, x1 = 0, y0 = F.rows, y1 = 0;
                for (int g : bgaps[h]) {
                    const Gap &rg = lb.gaps[g];
                    x0 = std::min(x0, rg.x0); x1 = std::max(x1, rg.x1);
                    y0 = std::min(y0, rg.y); y1 = std::max(y1, rg.y);
                }
                cv::Rect roi(std::max(0, x0 - pad), std::max(0, y0 - pad),
                             0, 0);
                roi.width = std::min(F.cols, x1 + pad) - roi.x;
                roi.height = std::min(F.rows, y1 + 1 + pad) - roi.y;
                cv::Mat froi = F(roi);
                B(roi).copyTo(froi, B(roi));
                for (int g : bgaps[h]) set_gap_pixels(F, lb.gaps[g], 0);
            }
            changed = true;
        }
    }
    return changed;
}

int gap_root(Labelling &lab, int g)
{
    int r = g;
    while (lab.gparent[r] != r) r = lab.gparent[r];
    return r;
}

} // namespace

cv::Mat prepare(const cv::Mat &image, const PrepareOptions &opt,
                std::vector<DroppedHole> *dropped, Labelling *final_lab)
{
    CV_Assert(!image.empty());
    cv::Mat grey = to_grey(image);
    // kept from call to call so that a frame does not allocate (the heap
    // would grow and shrink by them at every frame)
    static thread_local cv::Mat bin, tmp;
    static thread_local Labelling lb, lf_own;
    {
        const int type = opt.invert ? cv::THRESH_BINARY_INV
                                    : cv::THRESH_BINARY;
        // 'on' when grey >= t (inverted: grey < t)
        cv::threshold(grey, bin, threshold_of(grey, opt) - 1, 255, type);
    }
    if (dropped) dropped->clear();
    Labelling &lf = final_lab ? *final_lab : lf_own;
    label(bin, true, lb);
    std::vector<std::vector<int>> bgaps = hole_gaps(lb);
    // the raw holes under the minimum area: dropped, whatever the
    // cleaning does
    std::vector<char> is_big(lb.hole_root.size(), 1);
    for (const Blob &o : lb.blobs)
        for (const HoleInfo &hi : o.holes)
            if (hi.area < opt.min_hole ||
                hi.area < opt.min_hole_fraction * o.m.m00) {
                is_big[hi.id] = 0;
                if (dropped)
                    dropped->push_back({hi.start_x, hi.start_y, hi.area});
                if (opt.clean <= 0)
                    for (int g : bgaps[hi.id])
                        set_gap_pixels(bin, lb.gaps[g], 255);
            }
    if (opt.clean <= 0) {
        if (final_lab) label(bin, true, *final_lab);
        return bin.clone();
    }
    cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    cv::Mat F;
    // Opening: shrink with an 'off' border so specks on the edge
    // vanish too, then grow back.
    cv::erode(bin, tmp, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
              cv::Scalar(0));
    cv::dilate(tmp, F, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
               cv::Scalar(0));
    // Closing: grow then shrink; the shrink treats the outside as
    // 'on' so that objects touching the edge keep touching it.
    cv::dilate(F, tmp, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
               cv::Scalar(0));
    cv::erode(tmp, F, k, {-1, -1}, opt.clean, cv::BORDER_CONSTANT,
              cv::Scalar(255));
    // The raw gaps by row, then the repair: no hole that bin lacks, none
    // of bin's holes lost.
    std::vector<int> grow(bin.rows + 1, int(lb.gaps.size()));
    for (int g = int(lb.gaps.size()) - 1; g >= 0; --g)
        grow[lb.gaps[g].y] = g;
    for (int y = bin.rows - 1; y >= 0; --y)
        if (grow[y] > grow[y + 1]) grow[y] = grow[y + 1];
    bool changed = true;
    for (int round = 0; round < 4 && changed; ++round)
        changed = repair_holes(bin, lb, bgaps, is_big, grow, F, opt,
                               round == 3, lf);
    // lf is F's labelling unless the last round changed F
    if (final_lab && changed) label(F, true, *final_lab);
    return F;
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
    lab.hole_blob.clear();
    lab.hole_root.clear();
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
    lab.gaps.clear();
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
    lab.hole_blob.resize(hm.size());
    lab.hole_root.resize(hm.size());
    for (size_t h = 0; h < hm.size(); ++h) {
        const Gap &rg = gaps[where[h].second];
        lab.hole_blob[h] = where[h].first;
        lab.hole_root[h] = where[h].second;
        HoleInfo hi;
        hi.id = int(h);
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
    ChainCounts c;
    trace_boundary(binary, x, y, start_dir, c, pts);
    nx += c.nx;
    ny += c.ny;
    nd += c.nd;
}

void trace_boundary(const cv::Mat &binary, int x, int y, int start_dir,
                    ChainCounts &c, std::vector<cv::Point> *pts)
{
    // Moore neighbour tracing with the background kept on the right;
    // start_dir points at a known background neighbour of (x, y).
    const cv::Point p0(x, y);
    cv::Point cur = p0, p1(-1, -1);
    int search = start_dir;
    bool first = true;
    int first_code = -1, prev_code = -1;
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
        if (first) { p1 = nxt; first = false; first_code = d; }
        else if (d != prev_code) ++c.nc;
        prev_code = d;
        if (d & 1) ++c.nd;
        else if (d == 0 || d == 4) ++c.nx;
        else ++c.ny;
        cur = nxt;
        if (pts) pts->push_back(cur);
        search = (d & 1) ? (d + 6) & 7 : (d + 7) & 7;
    }
    if (prev_code >= 0 && prev_code != first_code) ++c.nc;   // closing
}

// ---------------------------------------------------------------------
// Descriptors

cv::Point2d Calibration::camera(double x, double y) const
{
    const double dx = (x - u0) * sx, dy = (y - v0) * sy;
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * dx - s * dy, s * dx + c * dy};
}

double perimeter_of(const ChainCounts &c, int holes, PerimeterWeights w,
                    double sx, double sy)
{
    const double sd = std::sqrt(sx * sx + sy * sy);
    const double half_turn = kPi * 0.5 * (sx + sy);
    double p = c.nx * sx + c.ny * sy + c.nd * sd;
    if (w == PerimeterWeights::Corrected) {
        // Kulpa's 0.948 removes the bias of 8-chain lengths; the chain
        // joins pixel centres, half a pixel inside the true edge, and
        // offsetting a closed curve by half a pixel adds pi (outer)
        // or removes pi (each hole).
        p = 0.948 * p + half_turn * (1.0 - double(holes));
    } else if (w == PerimeterWeights::Corner) {
        // Vossepoel and Smeulders (1982): 0.980 per even code, 1.406
        // per odd code, -0.091 per corner; the same half-pixel offset.
        p = 0.980 * (c.nx * sx + c.ny * sy)
            + 1.406 * c.nd * sd / std::sqrt(2.0)
            - 0.091 * c.nc * std::sqrt(sx * sy)
            + half_turn * (1.0 - double(holes));
    }
    return p < 0 ? 0 : p;
}

double smooth_length(const std::vector<cv::Point> &chain, double window)
{
    const int n0 = int(chain.size());
    if (n0 < 2) return 0;
    // resample every pixel of arc
    const double step = 1.0;
    static thread_local std::vector<cv::Point2d> r;
    r.clear();
    double t0 = 0;
    for (int i = 0; i < n0; ++i) {
        const cv::Point2d a = chain[i], b = chain[(i + 1) % n0];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double l = (dx != 0 && dy != 0) ? 1.4142135623730951
                       : std::fabs(dx) + std::fabs(dy);
        const double ux = dx / l, uy = dy / l;
        double t = t0;
        for (; t < l; t += step) r.emplace_back(a.x + ux * t, a.y + uy * t);
        t0 = t - l;
    }
    const int n = int(r.size());
    if (n < 3) return 0;
    int k = int(window / step / 2 + 0.5);
    if (2 * k + 1 > n) k = (n - 1) / 2;
    // moving average over 2k + 1 samples, a running sum round the loop;
    // the samples are extended by the first 2k + 1 so that no index wraps
    for (int j = 0; j <= 2 * k; ++j) r.push_back(r[j]);
    const cv::Point2d *q = r.data();
    double sx = 0, sy = 0;
    for (int j = 0; j <= 2 * k; ++j) {
        sx += q[j].x;
        sy += q[j].y;
    }
    const double iw = 1.0 / (2 * k + 1);
    const double qx0 = sx * iw, qy0 = sy * iw;
    double L = 0, qxp = qx0, qyp = qy0;
    for (int i = 1; i < n; ++i) {
        // the window over samples i .. i + 2k
        sx += q[i + 2 * k].x - q[i - 1].x;
        sy += q[i + 2 * k].y - q[i - 1].y;
        const double qx = sx * iw, qy = sy * iw;
        const double ex = qx - qxp, ey = qy - qyp;
        L += std::sqrt(ex * ex + ey * ey);     // not hypot: 5 times slower
        qxp = qx;
        qyp = qy;
    }
    const double ex = qx0 - qxp, ey = qy0 - qyp;
    return L + std::sqrt(ex * ex + ey * ey);
}

std::vector<Features> describe(const cv::Mat &binary, const Labelling &lab,
                               const DescribeOptions &opt,
                               const std::vector<DroppedHole> *dropped)
{
    std::vector<Features> out;
    const double sx = opt.cal.sx, sy = opt.cal.sy;
    // dropped holes per blob: the blob of the run over the hole's pixel
    std::vector<int> blob_dropped(lab.blobs.size(), 0);
    if (dropped)
        for (const DroppedHole &d : *dropped) {
            if (d.y < 0 || d.y + 1 >= int(lab.row_start.size())) continue;
            for (int r = lab.row_start[d.y]; r < lab.row_start[d.y + 1]; ++r)
                if (lab.runs[r].x0 <= d.x && d.x < lab.runs[r].x1) {
                    ++blob_dropped[lab.run_blob[r]];
                    break;
                }
        }
    int index = 0;
    for (size_t bi = 0; bi < lab.blobs.size(); ++bi) {
        const Blob &b = lab.blobs[bi];
        const Moments &m = b.m;
        if (m.m00 < opt.min_area) continue;
        Features f;
        f.index = ++index;
        f.sx = sx;
        f.sy = sy;
        f.dropped_holes = blob_dropped[bi];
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
        f.ecc = f.i1 > 0 ? std::sqrt(std::max(0.0, f.i2)) / f.i1 : 0.0;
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
        ChainCounts cc;
        trace_boundary(binary, r0.x0, r0.y, 4, cc, &f.outline);
        const bool smooth = opt.weights == PerimeterWeights::Smooth;
        double smooth_p = smooth ? smooth_length(f.outline) : 0;
        std::vector<cv::Point> hole_pts;
        for (const HoleInfo &h : b.holes) {
            hole_pts.clear();
            trace_boundary(binary, h.start_x - 1, h.start_y, 0, cc,
                           smooth ? &hole_pts : nullptr);
            if (smooth) smooth_p += smooth_length(hole_pts);
            HoleInfo hc = h;
            hc.area = h.area * sx * sy;
            const cv::Point2d hcam = opt.cal.camera(h.cx, h.cy);
            hc.x = hcam.x;
            hc.y = hcam.y;
            f.holes.push_back(hc);
        }
        f.nx = cc.nx; f.ny = cc.ny; f.nd = cc.nd; f.nc = cc.nc;
        double p;
        if (smooth) {
            // pixels to calibrated units (exact for square pixels), and
            // the half-pixel offset of the chain
            p = smooth_p * std::sqrt(sx * sy) +
                kPi * 0.5 * (sx + sy) * (1.0 - double(b.holes.size()));
            if (p < 0) p = 0;
        } else {
            p = perimeter_of(cc, int(b.holes.size()), opt.weights, sx, sy);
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

const char *feature_name(int f)
{
    static const char *names[NFeatures] = {"area", "i1", "ecc", "s1",
                                           "density"};
    return f >= 0 && f < NFeatures ? names[f] : "hole_fraction";
}

double sd_floor(int feature, double mean)
{
    switch (feature) {
    case FArea: return 0.01 * std::fabs(mean);
    case FI1: return 0.004 * std::fabs(mean);
    case FS1: return 0.01 * std::fabs(mean);
    case FEcc: return 0.01;
    default: return 0.004;                  // density
    }
}

double hole_sd_floor(double mean) { return 0.002 + 0.02 * std::fabs(mean); }

namespace {
inline bool within(const Range &r, double v) { return v >= r.lo && v <= r.hi; }

double feature_value(const Features &f, int k)
{
    switch (k) {
    case FArea: return f.area;
    case FI1: return f.i1;
    case FEcc: return f.ecc;
    case FS1: return f.s1;
    default: return f.density;
    }
}

// hole area fractions, largest first
std::vector<double> hole_fractions(const Features &f)
{
    std::vector<double> v;
    for (const HoleInfo &h : f.holes)
        v.push_back(f.area > 0 ? h.area / f.area : 0);
    std::sort(v.begin(), v.end(), std::greater<double>());
    return v;
}
} // namespace

namespace {
double distance_with(const Features &f, const std::vector<double> &hf,
                     const ShapeRecord &r, int *worst, double *worst_z)
{
    double ss = 0, wz = -1;
    int n = 0, w = -1;
    auto add = [&](double z, int k) {
        ss += z * z;
        ++n;
        if (std::fabs(z) > wz) { wz = std::fabs(z); w = k; }
    };
    for (int k = 0; k < NFeatures; ++k) {
        const Spread &s = r.spread[k];
        if (!s.have) continue;
        double sd = std::max(s.sd, sd_floor(k, s.mean));
        if (!(sd > 0)) sd = 1e-12;
        add((feature_value(f, k) - s.mean) / sd, k);
    }
    for (size_t i = 0; i < r.hole_fractions.size() && i < hf.size(); ++i) {
        const Spread &s = r.hole_fractions[i];
        const double sd = std::max(s.sd, hole_sd_floor(s.mean));
        add((hf[i] - s.mean) / sd, NFeatures + int(i));
    }
    if (worst) *worst = w;
    if (worst_z) *worst_z = wz;
    return n > 0 ? std::sqrt(ss / n) : 0.0;
}
} // namespace

double record_distance(const Features &f, const ShapeRecord &r, int *worst,
                       double *worst_z)
{
    return distance_with(f, hole_fractions(f), r, worst, worst_z);
}

Identification identify(const Features &f,
                        const std::vector<ShapeRecord> &library,
                        const IdentifyOptions &opt)
{
    Identification id;
    if (f.touches_border) {
        id.refused_border = true;
        return id;
    }
    double best = 0;
    const std::vector<double> hf = hole_fractions(f);
    for (size_t i = 0; i < library.size(); ++i) {
        const ShapeRecord &s = library[i];
        if (s.holes != int(f.holes.size())) continue;
        int w;
        double wz;
        const double d = distance_with(f, hf, s, &w, &wz);
        if (id.nearest < 0 || d < id.distance) {
            id.nearest = int(i);
            id.distance = d;
            id.worst = w;
            id.worst_z = wz;
        }
        bool accept;
        if (opt.box)
            accept = within(s.area, f.area) &&
                     within(s.perimeter, f.perimeter) &&
                     within(s.i1, f.i1) && within(s.s1, f.s1) &&
                     within(s.density, f.density);
        else
            accept = d <= opt.reject;
        if (!accept) continue;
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
               const std::vector<ShapeRecord> &library,
               const IdentifyOptions &idopt)
{
    Result res;
    std::vector<DroppedHole> dropped;
    static thread_local Labelling lab;
    cv::Mat bin = prepare(image, prep, &dropped, &lab);
    res.features = describe(bin, lab, desc, &dropped);
    res.ids.reserve(res.features.size());
    for (const Features &f : res.features)
        res.ids.push_back(identify(f, library, idopt));
    return res;
}

// ---------------------------------------------------------------------
// Views

namespace {

// The largest blob not touching the edge, -1 when none.
int largest_inside(const std::vector<Features> &fs)
{
    int best = -1;
    for (size_t i = 0; i < fs.size(); ++i)
        if (!fs[i].touches_border &&
            (best < 0 || fs[i].area > fs[best].area))
            best = int(i);
    return best;
}

} // namespace

std::vector<Features> views(const cv::Mat &image, const PrepareOptions &prep,
                            const DescribeOptions &desc,
                            const ViewOptions &vo)
{
    std::vector<Features> out;
    cv::Mat grey = to_grey(image);
    const int t = threshold_of(grey, prep);
    PrepareOptions fixed = prep;
    fixed.threshold = t;
    cv::Mat bin = prepare(grey, fixed);
    Labelling lab = label(bin, true);
    DescribeOptions pix = desc;
    pix.min_area = std::max(desc.min_area, 1.0);
    std::vector<Features> fs = describe(bin, lab, pix);
    int obj = largest_inside(fs);
    if (obj < 0) return out;
    // the blob of that object in the labelling
    int blob = -1;
    {
        int k = 0;
        for (size_t b = 0; b < lab.blobs.size(); ++b)
            if (lab.blobs[b].m.m00 >= pix.min_area && k++ == obj) {
                blob = int(b);
                break;
            }
    }
    const Features &f0 = fs[obj];
    // background grey: the mean of the 'off' pixels round the object
    const int margin = 4;
    cv::Rect box(f0.xmin - margin, f0.ymin - margin,
                 f0.xmax - f0.xmin + 1 + 2 * margin,
                 f0.ymax - f0.ymin + 1 + 2 * margin);
    box &= cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat crop = grey(box).clone();
    cv::Scalar bgv = cv::mean(crop, bin(box) == 0);
    // other objects (grown by a pixel) become background
    cv::Mat others(box.size(), CV_8UC1, cv::Scalar(0));
    for (size_t r = 0; r < lab.runs.size(); ++r) {
        const Run &run = lab.runs[r];
        if (lab.run_blob[r] == blob || run.y < box.y ||
            run.y >= box.y + box.height)
            continue;
        int x0 = std::max(run.x0, box.x), x1 = std::min(run.x1,
                                                         box.x + box.width);
        if (x1 > x0)
            std::memset(others.ptr<uchar>(run.y - box.y) + x0 - box.x, 255,
                        size_t(x1 - x0));
    }
    cv::dilate(others, others, cv::getStructuringElement(cv::MORPH_RECT,
                                                         {3, 3}));
    crop.setTo(bgv, others);
    // a canvas that holds the crop turned about the centroid at any
    // angle, the centroid near its middle
    double reach = 0;
    for (int cx : {box.x, box.x + box.width})
        for (int cy : {box.y, box.y + box.height})
            reach = std::max(reach, std::hypot(cx - f0.cx, cy - f0.cy));
    const int half = int(std::ceil(reach)) + margin;
    const int side = 2 * half + 1;
    cv::Mat canvas(side, side, CV_8UC1, bgv);
    const int ox = half - int(std::lround(f0.cx - box.x)),
              oy = half - int(std::lround(f0.cy - box.y));
    crop.copyTo(canvas(cv::Rect(ox, oy, box.width, box.height)));
    std::mt19937 gen(vo.seed);
    std::uniform_real_distribution<double> shift(-0.5, 0.5);
    std::bernoulli_distribution flip(std::min(1.0, std::max(0.0, vo.noise)));
    const cv::Point2d c(ox + (f0.cx - box.x), oy + (f0.cy - box.y));
    PrepareOptions vp = prep;
    for (double deg : vo.angles) {
        cv::Mat m = cv::getRotationMatrix2D(c, -deg, 1.0);   // y is down
        m.at<double>(0, 2) += shift(gen);
        m.at<double>(1, 2) += shift(gen);
        cv::Mat turned;
        cv::warpAffine(canvas, turned, m, canvas.size(),
                       vo.bilinear ? cv::INTER_LINEAR : cv::INTER_NEAREST,
                       cv::BORDER_CONSTANT, bgv);
        if (vo.blur) cv::blur(turned, turned, {3, 3});
        for (int j : vo.jitters) {
            vp.threshold = std::max(0, std::min(256, t + j));
            cv::Mat g = turned;
            if (vo.noise > 0) {
                // flip pixels of the thresholded view: a pixel is set to
                // the other side of the threshold
                g = turned.clone();
                const int lo = std::max(0, vp.threshold - 1 - 40),
                          hi = std::min(255, vp.threshold + 40);
                for (int y = 0; y < g.rows; ++y) {
                    uchar *row = g.ptr<uchar>(y);
                    for (int x = 0; x < g.cols; ++x)
                        if (flip(gen))
                            row[x] = row[x] >= vp.threshold ? uchar(lo)
                                                            : uchar(hi);
                }
            }
            std::vector<DroppedHole> dropped;
            cv::Mat vb = prepare(g, vp, &dropped);
            Labelling vl = label(vb, true);
            std::vector<Features> vf = describe(vb, vl, desc, &dropped);
            int k = largest_inside(vf);
            if (k >= 0) out.push_back(std::move(vf[k]));
        }
    }
    return out;
}

} // namespace visys

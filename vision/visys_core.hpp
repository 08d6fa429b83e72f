// VISYS core: run-length binary vision after thesis 4.2 and appendix B.
//
// Ordinary C++ over OpenCV, no Prolog in here (vision4pl.cpp wraps it).
// Image coordinates: x to the right, y down, pixel centres at integers.
// Angles: radians inside, from +x towards +y (clockwise on the screen),
// which is a right-handed frame whose z looks down into the scene.
#ifndef VISYS_CORE_HPP
#define VISYS_CORE_HPP

#include <opencv2/core.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace visys {

// ---- rendering (test frames and the simulated camera) ----------------

struct Shape {
    enum Kind { Circle, Polygon, Group } kind = Circle;
    double cx = 0, cy = 0, r = 0;            // circle
    std::vector<cv::Point2d> pts;            // polygon
    std::vector<Shape> members;              // group
    bool hole = false;                       // cut out (drawn as background)
};

Shape circle_shape(double cx, double cy, double r, bool hole = false);
Shape rect_shape(double cx, double cy, double w, double h, double deg,
                 bool hole = false);
Shape polygon_shape(const std::vector<cv::Point2d> &pts, bool hole = false);
// A group is drawn on its own, its holes cutting only its own members,
// and then laid over what was drawn before (one part in a scene).
Shape group_shape(const std::vector<Shape> &members);

struct RenderOptions {
    int foreground = 255, background = 0;
    double noise = 0.0;         // probability that a pixel flips
    uint32_t seed = 1;
};

// Shapes are drawn in list order; a hole cuts out what was drawn before.
cv::Mat render(int width, int height, const std::vector<Shape> &shapes,
               const RenderOptions &opt = RenderOptions());

// ---- image preparation -----------------------------------------------

struct PrepareOptions {
    int threshold = 128;        // grey >= threshold is 'on'; < 0: Otsu
    bool invert = false;        // dark objects on a light background
    int clean = 1;              // shrink/grow iterations; 0: none
    // Holes of the thresholded image under this many pixels, or under
    // this fraction of their object's area, are filled (and counted);
    // larger ones always survive the cleaning.
    double min_hole = 4;        // pixels
    double min_hole_fraction = 0.001;
};

// Where a dropped (filled) hole was: one of its pixels.
struct DroppedHole { int x, y; double area; };

// Binary 0/255 CV_8UC1 image, noise removed by shrinking and growing
// (opening then closing) with a zero border, so objects also shrink from
// the image edge.  The cleaning never makes a hole that the thresholded
// image lacks (a pocket sealed by the closing is opened again) and never
// loses a hole of at least the minimum area; smaller holes are filled
// and listed in dropped when given.
// With final_lab, that image's labelling (with holes) is left there too.
struct Labelling;
cv::Mat prepare(const cv::Mat &image, const PrepareOptions &opt,
                std::vector<DroppedHole> *dropped = nullptr,
                Labelling *final_lab = nullptr);

// The 8-bit grey image prepare() thresholds, and the threshold it uses
// (Otsu's when opt.threshold < 0).
cv::Mat to_grey(const cv::Mat &image);
int threshold_of(const cv::Mat &grey, const PrepareOptions &opt);

// ---- run-length coding and connectivity (Thanisch style, own) --------

struct Run {
    int y, x0, x1;              // pixels x0 .. x1-1 of row y
};

struct Moments {                 // raw sums about a reference point
    double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0,
           m30 = 0, m21 = 0, m12 = 0, m03 = 0;
    void add_run(int y, int x0, int x1);
};

struct HoleInfo {
    int id = -1;                            // index into Labelling::hole_*
    double area = 0, cx = 0, cy = 0;        // pixels
    double x = 0, y = 0;                    // camera coordinates
    int start_x = 0, start_y = 0;           // topmost-leftmost hole pixel
};

struct Blob {
    int first_run = -1;          // index of its first run in scan order
    int refx = 0, refy = 0;      // moments are about this point
    Moments m;
    int xmin, xmax, ymin, ymax;
    bool touches_border = false;
    std::vector<HoleInfo> holes;
};

struct Gap {                    // a background run
    int y, x0, x1;
    int left_run;               // the 'on' run to its left, -1 at the edge
};

struct Labelling {
    std::vector<Run> runs;          // foreground runs in scan order
    std::vector<int> run_blob;      // blob index of each run
    std::vector<Blob> blobs;        // in order of first appearance
    std::vector<int> hole_blob;     // per hole (HoleInfo::id): its blob
    std::vector<int> hole_root;     // and its root gap
    std::vector<Gap> gaps;          // background runs in scan order
    // scratch, kept so that a Labelling reused frame after frame does
    // not allocate
    std::vector<int> parent, row_start, gparent, hole_of;
    std::vector<char> gborder;
};

// 8-connected objects, 4-connected holes.  with_holes=false skips the
// background analysis (labelling plus moments only).  The second form
// reuses lab's storage.
Labelling label(const cv::Mat &binary, bool with_holes = true);
void label(const cv::Mat &binary, bool with_holes, Labelling &lab);

// ---- descriptors (appendix B) ---------------------------------------

// Camera coordinates: Rot(theta) ((x - u0) sx, (y - v0) sy); angles
// in the camera frame are the image's plus theta.
struct Calibration {
    double sx = 1.0, sy = 1.0;   // mm (or any unit) per pixel
    double u0 = 0.0, v0 = 0.0;   // pixel position of the camera origin
    double theta = 0.0;          // camera x from image x, radians
    cv::Point2d camera(double x, double y) const;
};

// Raw: the chain's length (appendix B).  Corrected: Kulpa's factor and
// the half-pixel offset.  Corner: Vossepoel and Smeulders' corner-count
// estimate (0.980 even, 1.406 odd codes, -0.091 per corner) with the
// half-pixel offset.  Smooth: the length of the boundary resampled every
// half pixel and averaged over a window of 8 pixels of arc, with the
// half-pixel offset: the least dependent on orientation (the default).
enum class PerimeterWeights { Raw, Corrected, Corner, Smooth };

// The smoothed length of a closed chain of pixel centres (pixels).
double smooth_length(const std::vector<cv::Point> &chain,
                     double window = 8.0);

struct ChainCounts {
    int nx = 0, ny = 0, nd = 0;  // horizontal, vertical, diagonal moves
    int nc = 0;                  // corners: consecutive moves that differ
};

struct Orientations {           // radians; valid flags per method
    bool hole_ok = false, prax_ok = false, max_ok = false,
         min_ok = false, symm_ok = false;
    double hole = 0, prax = 0, max = 0, min = 0, symm = 0;
};

struct Features {
    int index = 0;               // 1-based, in scan order
    double area = 0;             // calibrated units
    double cx = 0, cy = 0;       // pixels
    double x = 0, y = 0;         // calibrated, camera coordinates
    double sx = 1, sy = 1;       // the calibration's scale
    double theta = 0;            // and its turn
    double mu20 = 0, mu02 = 0, mu11 = 0, mu30 = 0, mu21 = 0, mu12 = 0,
           mu03 = 0;             // central moments, pixels
    double i1 = 0, i2 = 0, i3 = 0;
    int nx = 0, ny = 0, nd = 0;  // chain counts, outer + holes
    int nc = 0;                  // chain corners, outer + holes
    double perimeter = 0;        // calibrated units
    double ecc = 0;              // sqrt(I2) / I1: 0 isotropic, 1 a line
    int dropped_holes = 0;       // holes under the minimum, filled
    double s1 = 0, groover = 0, density = 0;
    int xmin, ymin, xmax, ymax;
    bool touches_border = false;
    std::vector<HoleInfo> holes; // area calibrated; centre pixels and x, y
    std::vector<cv::Point> outline;   // outer boundary, pixel centres
};

struct DescribeOptions {
    Calibration cal;
    PerimeterWeights weights = PerimeterWeights::Smooth;
    double min_area = 1;         // pixels; smaller blobs are ignored
};

std::vector<Features> describe(const cv::Mat &binary, const Labelling &lab,
                               const DescribeOptions &opt,
                               const std::vector<DroppedHole> *dropped =
                                   nullptr);

// The perimeter estimate of chain counts (pixels: sx = sy = 1) for a
// boundary set with `holes` hole contours.
double perimeter_of(const ChainCounts &c, int holes, PerimeterWeights w,
                    double sx = 1, double sy = 1);

// Boundary tracing (Moore neighbour, 8-connected); returns the chain
// counts and appends the visited pixel centres to pts when given.
void trace_boundary(const cv::Mat &binary, int x, int y, int start_dir,
                    int &nx, int &ny, int &nd, std::vector<cv::Point> *pts);
// The same, counting corners too (added to c).
void trace_boundary(const cv::Mat &binary, int x, int y, int start_dir,
                    ChainCounts &c, std::vector<cv::Point> *pts);

// ---- orientation (4.2.3) --------------------------------------------

enum class Method { Hole, Prax, Max, Min, Symm };

struct MethodParams {
    double k = 1.0;              // SYMM: R_eff = sqrt(k A / pi)
    double min_segment = 0.05;   // SYMM: lower bound on tau_j (radians)
};

bool orient(const Features &f, Method m, const MethodParams &p,
            double &angle);
Orientations orient_all(const Features &f, const MethodParams &p);

// ---- identification (4.2.2 object library) --------------------------

struct Range { double lo = 0, hi = 0; };

// The identification features: mean and spread of a record.
enum Feature { FArea, FI1, FEcc, FS1, FDensity, NFeatures };
const char *feature_name(int f);

struct Spread {
    bool have = false;
    double mean = 0, sd = 0;
};

struct ShapeRecord {
    std::string name;
    int holes = 0;
    Range area, perimeter, i1, s1, density;
    Method method = Method::Prax;
    MethodParams params;
    Spread spread[NFeatures];          // a feature without one is unused
    std::vector<Spread> hole_fractions; // largest hole first
};

// The least deviation a record is allowed, so that a record taught from
// identical views still accepts the next frame's noise: relative to the
// mean for area, I1 and S1, absolute for ecc, density and hole fractions.
double sd_floor(int feature, double mean);
double hole_sd_floor(double mean);

struct IdentifyOptions {
    bool box = false;            // accept by the mean +- 2 sd box (ranges)
    double reject = 5.0;         // distance (RMS z) beyond which UNKNOWN
};

struct Identification {
    int record = -1;             // index into the library, -1: UNKNOWN
    std::vector<int> candidates; // records within reject (or their box)
    bool refused_border = false;
    bool angle_ok = false;
    double angle = 0;            // radians, by the record's method
    int nearest = -1;            // the closest record with the same holes
    double distance = -1;        // its distance (RMS of the z-scores)
    int worst = -1;              // the feature with the largest |z|
    double worst_z = 0;          // (NFeatures + k: the k-th hole fraction)
};

// The distance of f from record r: the root mean square of the
// deviations from the record's means in units of its spreads (diagonal
// Mahalanobis, divided by the square root of the number of features).
double record_distance(const Features &f, const ShapeRecord &r,
                       int *worst = nullptr, double *worst_z = nullptr);

Identification identify(const Features &f,
                        const std::vector<ShapeRecord> &library,
                        const IdentifyOptions &opt = IdentifyOptions());

// Views for teaching and testing: the largest object of image that does
// not touch the edge, cut out (other objects replaced by the background
// grey), turned by each angle (degrees, image frame) with nearest or
// bilinear resampling and a random sub-pixel shift, thresholded at the
// image's threshold plus a jitter, pixel noise flipped, 1-pixel blur on
// request, then prepared and described as any frame.  Returns the
// largest object of each view (views whose object touches the edge or
// vanishes are left out).
struct ViewOptions {
    std::vector<double> angles;        // degrees
    std::vector<int> jitters = {0};    // grey levels added to the threshold
    bool bilinear = true;
    double noise = 0;                  // flip probability
    bool blur = false;                 // 3x3 box blur before thresholding
    uint32_t seed = 1;
};

std::vector<Features> views(const cv::Mat &image, const PrepareOptions &prep,
                            const DescribeOptions &desc,
                            const ViewOptions &vo);

// The whole pipeline on one frame.
struct Result {
    std::vector<Features> features;
    std::vector<Identification> ids;
};

Result analyse(const cv::Mat &image, const PrepareOptions &prep,
               const DescribeOptions &desc,
               const std::vector<ShapeRecord> &library,
               const IdentifyOptions &idopt = IdentifyOptions());

} // namespace visys

#endif

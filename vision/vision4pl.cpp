// Thin SWI-Prolog wrapper over the VISYS core (visys_core.hpp).
//
// Every predicate body runs inside tskmstr::native::guard (c_ext/
// native_guard.hpp): whatever goes wrong below it, other than a bad
// argument, reaches Prolog as error(tskmstr(native(vision4pl, What,
// Detail)), _), What one of imread, imwrite (a file OpenCV cannot decode
// or write), imgcodecs, videoio (the library cannot be loaded), opencv (a
// cv::Exception), memory, exception, unknown.  Arguments are checked by
// vision.pl before they get here; the checks below only guard the C++.
// Images are blobs of type vision_image (OwnedBlob<Image>) with an
// explicit close.
//
// Start-up: only OpenCV's core and imgproc are linked.  imgcodecs (which
// pulls GDAL and some 240 libraries) and videoio are opened with dlopen
// the first time an image file other than an 8-bit binary PGM is read or
// written, or a camera is opened; the PGM frames of the simulated cell
// are read and written here (the bytes OpenCV writes).
#include "visys_core.hpp"

#include "native_guard.hpp"

#include <SWI-Stream.h>
#include <SWI-Prolog.h>
#include <dlfcn.h>
#include <opencv2/imgcodecs.hpp>   // declarations only: see lazy_ below
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>     // declarations only: see lazy_ below
#include <opencv2/core/utils/logger.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

using namespace visys;
using tskmstr::native::failure;

namespace {

// ---- errors ----------------------------------------------------------

// The What of an OpenCV exception (the guard's classifier).
const char *cv_what(const std::exception &e)
{
    return dynamic_cast<const cv::Exception *>(&e) ? "opencv" : nullptr;
}

// ---- the image blob --------------------------------------------------

// close frees the pixels at once (mat = cv::Mat()), the atom garbage
// collector the rest.
struct Image {
    cv::Mat mat;
    bool open = true;
};

void describe_image(IOSTREAM *s, const Image &im)
{
    if (im.open)
        Sfprintf(s, "%p,%dx%d", static_cast<const void *>(&im), im.mat.cols,
                 im.mat.rows);
    else
        Sfprintf(s, "%p,closed", static_cast<const void *>(&im));
}

tskmstr::native::OwnedBlob<Image> image_blob("vision_image",
                                             &describe_image);

bool unify_image(term_t t, cv::Mat &&m)
{
    auto im = std::make_unique<Image>();
    im->mat = std::move(m);
    return image_blob.unify(t, std::move(im));
}

// The pixels of the open image t, or an error (type_error,
// existence_error).
int get_image(term_t t, const cv::Mat **m)
{
    const Image *im = image_blob.get(t);
    if (!im)
        return PL_type_error("vision_image", t);
    if (!im->open)
        return PL_existence_error("vision_image", t);
    *m = &im->mat;
    return TRUE;
}

// ---- OpenCV's imgcodecs and videoio, opened when first needed --------

// The symbol Name of the OpenCV library Soname (What names it in a
// failure), opened once and never closed.
void *lazy_(const char *what, const char *soname, const char *name)
{
    void *h = dlopen(soname, RTLD_LAZY | RTLD_LOCAL);
    if (!h)
        throw failure(what, dlerror());
    void *f = dlsym(h, name);
    if (!f)
        throw failure(what, dlerror());
    return f;
}

// OpenCV's soname of module M: libopencv_M.so.406 for 4.6.x.
std::string cv_soname(const char *m)
{
    char v[16];
    std::snprintf(v, sizeof v, "%d%02d", CV_VERSION_MAJOR, CV_VERSION_MINOR);
    return std::string("libopencv_") + m + ".so." + v;
}

// The Itanium C++ ABI names of the functions used (OpenCV 4,
// std::__cxx11::string); a member function takes `this` first.
const char IMREAD_[] =
    "_ZN2cv6imreadERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEEi";
const char IMWRITE_[] =
    "_ZN2cv7imwriteERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE"
    "RKNS_11_InputArrayERKSt6vectorIiSaIiEE";

cv::Mat cv_imread(const std::string &file, int flags)
{
    static auto f = reinterpret_cast<decltype(&cv::imread)>(
        lazy_("imgcodecs", cv_soname("imgcodecs").c_str(), IMREAD_));
    return f(file, flags);
}

bool cv_imwrite(const std::string &file, const cv::Mat &m)
{
    using F = bool (*)(const std::string &, const cv::_InputArray &,
                       const std::vector<int> &);
    static auto f = reinterpret_cast<F>(
        lazy_("imgcodecs", cv_soname("imgcodecs").c_str(), IMWRITE_));
    return f(file, m, std::vector<int>());
}

// A cv::VideoCapture built and used through videoio's own functions.
class Capture {
public:
    explicit Capture(int dev)
    {
        static auto make = sym_<void (*)(void *, int, int)>(
            "_ZN2cv12VideoCaptureC1Eii");
        make(store_, dev, cv::CAP_ANY);
    }
    ~Capture()
    {
        static auto drop = sym_<void (*)(void *)>(
            "_ZN2cv12VideoCaptureD1Ev");
        drop(store_);
    }
    Capture(const Capture &) = delete;
    Capture &operator=(const Capture &) = delete;

    bool is_opened()
    {
        static auto f = sym_<bool (*)(const void *)>(
            "_ZNK2cv12VideoCapture8isOpenedEv");
        return f(store_);
    }
    bool set(int prop, double v)
    {
        static auto f = sym_<bool (*)(void *, int, double)>(
            "_ZN2cv12VideoCapture3setEid");
        return f(store_, prop, v);
    }
    bool read(cv::Mat &m)
    {
        static auto f = sym_<bool (*)(void *, const cv::_OutputArray &)>(
            "_ZN2cv12VideoCapture4readERKNS_12_OutputArrayE");
        return f(store_, cv::_OutputArray(m));
    }

private:
    template <class F>
    static F sym_(const char *name)
    {
        return reinterpret_cast<F>(
            lazy_("videoio", cv_soname("videoio").c_str(), name));
    }
    alignas(cv::VideoCapture) unsigned char store_[sizeof(cv::VideoCapture)];
};

// ---- 8-bit binary PGM, as OpenCV reads and writes it -----------------

// The next header number of a PNM file (whitespace and # comments
// before it), or -1.
long pnm_number_(std::FILE *f)
{
    int c = std::fgetc(f);
    for (;;) {
        while (c != EOF && std::isspace(c))
            c = std::fgetc(f);
        if (c != '#')
            break;
        while (c != EOF && c != '\n' && c != '\r')
            c = std::fgetc(f);
    }
    long n = 0;
    int digits = 0;
    while (c != EOF && std::isdigit(c) && digits < 9) {
        n = n * 10 + (c - '0');
        ++digits;
        c = std::fgetc(f);
    }
    if (digits == 0 || !(c != EOF && std::isspace(c)))
        return -1;               // the single whitespace after it is eaten
    return n;
}

struct FileCloser {
    void operator()(std::FILE *f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// File's pixels when it is a well-formed P5 PGM with maxval 255 and no
// bytes after the pixels; otherwise false (OpenCV reads it).
bool read_pgm_(const char *file, cv::Mat &out)
{
    File f(std::fopen(file, "rb"));
    if (!f || std::fgetc(f.get()) != 'P' || std::fgetc(f.get()) != '5')
        return false;
    long w = pnm_number_(f.get()), h = pnm_number_(f.get());
    long maxval = pnm_number_(f.get());
    if (w <= 0 || h <= 0 || maxval != 255 || w * h > (1L << 28))
        return false;
    cv::Mat m(int(h), int(w), CV_8UC1);
    if (std::fread(m.data, 1, size_t(w * h), f.get()) != size_t(w * h) ||
        std::fgetc(f.get()) != EOF)
        return false;
    out = std::move(m);
    return true;
}

bool has_pgm_extension_(const std::string &file)
{
    size_t dot = file.rfind('.');
    if (dot == std::string::npos || file.find('/', dot) != std::string::npos)
        return false;
    std::string ext = file.substr(dot + 1);
    for (char &c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == "pgm";
}

// Write m as OpenCV's PxM encoder does (P5, no comment).
void write_pgm_(const std::string &file, const cv::Mat &m)
{
    File f(std::fopen(file.c_str(), "wb"));
    if (!f)
        throw failure("imwrite", file + ": " + std::strerror(errno));
    bool ok = std::fprintf(f.get(), "P5\n%d %d\n255\n", m.cols, m.rows) > 0;
    for (int y = 0; ok && y < m.rows; ++y)
        ok = std::fwrite(m.ptr(y), 1, size_t(m.cols), f.get()) ==
             size_t(m.cols);
    int err = errno;
    if (std::fclose(f.release()) != 0 && ok) {
        ok = false;
        err = errno;
    }
    if (!ok)
        throw failure("imwrite", file + ": " + std::strerror(err));
}

cv::Mat read_image(const char *file)
{
    cv::Mat m;
    if (!read_pgm_(file, m))
        m = cv_imread(file, cv::IMREAD_UNCHANGED);
    if (m.empty())
        throw failure("imread", std::string(file) +
                                    ": not an image OpenCV can read");
    return m;
}

void write_image(const std::string &file, const cv::Mat &m)
{
    if (has_pgm_extension_(file) && m.type() == CV_8UC1 && !m.empty())
        write_pgm_(file, m);
    else if (!cv_imwrite(file, m))
        throw failure("imwrite", file + ": OpenCV could not write it");
}

// ---- term reading helpers -------------------------------------------

functor_t FUNCTOR_minus2, FUNCTOR_params16, FUNCTOR_rec17, FUNCTOR_s3,
    FUNCTOR_view5;

int arg_double(term_t t, int i, double *d)
{
    term_t a = PL_new_term_ref();
    return PL_get_arg(i, t, a) && PL_get_float_ex(a, d);
}

int arg_int(term_t t, int i, int *v)
{
    term_t a = PL_new_term_ref();
    return PL_get_arg(i, t, a) && PL_get_integer_ex(a, v);
}

int get_num(term_t t, double *d) { return PL_get_float_ex(t, d); }

int get_shapes(term_t list, std::vector<Shape> &shapes);

// circle(X,Y,R) | rect(Cx,Cy,W,H,Deg) | polygon([X-Y,...]) | hole(Shape)
// | group(Shapes)
int get_shape(term_t t, Shape &s, bool hole)
{
    atom_t name;
    size_t arity;
    if (!PL_get_name_arity(t, &name, &arity))
        return PL_type_error("vision_shape", t);
    const char *n = PL_atom_chars(name);
    if (arity == 1 && std::string(n) == "hole") {
        term_t a = PL_new_term_ref();
        return PL_get_arg(1, t, a) && get_shape(a, s, true);
    }
    if (arity == 3 && std::string(n) == "circle") {
        double x, y, r;
        if (!arg_double(t, 1, &x) || !arg_double(t, 2, &y) ||
            !arg_double(t, 3, &r))
            return FALSE;
        s = circle_shape(x, y, r, hole);
        return TRUE;
    }
    if (arity == 5 && std::string(n) == "rect") {
        double v[5];
        for (int i = 0; i < 5; ++i)
            if (!arg_double(t, i + 1, &v[i])) return FALSE;
        s = rect_shape(v[0], v[1], v[2], v[3], v[4], hole);
        return TRUE;
    }
    if (arity == 1 && std::string(n) == "group") {
        term_t a = PL_new_term_ref();
        std::vector<Shape> members;
        if (!PL_get_arg(1, t, a) || !get_shapes(a, members)) return FALSE;
        s = group_shape(members);
        if (hole) return PL_domain_error("vision_shape", t);
        return TRUE;
    }
    if (arity == 1 && std::string(n) == "polygon") {
        term_t l = PL_new_term_ref(), h = PL_new_term_ref();
        term_t a = PL_new_term_ref();
        if (!PL_get_arg(1, t, l)) return FALSE;
        l = PL_copy_term_ref(l);
        std::vector<cv::Point2d> pts;
        while (PL_get_list(l, h, l)) {
            double x, y;
            if (!PL_is_functor(h, FUNCTOR_minus2))
                return PL_type_error("pair", h);
            if (!PL_get_arg(1, h, a) || !get_num(a, &x) ||
                !PL_get_arg(2, h, a) || !get_num(a, &y))
                return FALSE;
            pts.emplace_back(x, y);
        }
        if (!PL_get_nil_ex(l)) return FALSE;
        s = polygon_shape(pts, hole);
        return TRUE;
    }
    return PL_domain_error("vision_shape", t);
}

int get_shapes(term_t list, std::vector<Shape> &shapes)
{
    term_t l = PL_copy_term_ref(list), hd = PL_new_term_ref();
    while (PL_get_list(l, hd, l)) {
        Shape s;
        if (!get_shape(hd, s, false)) return FALSE;
        shapes.push_back(s);
    }
    return PL_get_nil_ex(l);
}

Method method_of(const char *m)
{
    std::string s(m);
    if (s == "hole") return Method::Hole;
    if (s == "max") return Method::Max;
    if (s == "min") return Method::Min;
    if (s == "symm") return Method::Symm;
    return Method::Prax;
}

// params(Threshold, Invert, Clean, Sx, Sy, U0, V0, Weights, MinArea,
//        K, MinSegment, ThetaDeg, MinHole, MinHoleFraction, Box, Reject)
// Weights: 0 raw, 1 corrected, 2 corner, 3 smooth.
int get_params(term_t t, PrepareOptions &prep, DescribeOptions &desc,
               MethodParams &mp, IdentifyOptions *idopt = nullptr)
{
    int inv, weights, box;
    double theta_deg, reject;
    if (!PL_is_functor(t, FUNCTOR_params16))
        return PL_type_error("vision_params", t);
    if (!arg_int(t, 1, &prep.threshold) || !arg_int(t, 2, &inv) ||
        !arg_int(t, 3, &prep.clean) || !arg_double(t, 4, &desc.cal.sx) ||
        !arg_double(t, 5, &desc.cal.sy) || !arg_double(t, 6, &desc.cal.u0) ||
        !arg_double(t, 7, &desc.cal.v0) || !arg_int(t, 8, &weights) ||
        !arg_double(t, 9, &desc.min_area) || !arg_double(t, 10, &mp.k) ||
        !arg_double(t, 11, &mp.min_segment) ||
        !arg_double(t, 12, &theta_deg) ||
        !arg_double(t, 13, &prep.min_hole) ||
        !arg_double(t, 14, &prep.min_hole_fraction) ||
        !arg_int(t, 15, &box) || !arg_double(t, 16, &reject))
        return FALSE;
    desc.cal.theta = theta_deg * M_PI / 180.0;
    prep.invert = inv != 0;
    desc.weights = weights == 1 ? PerimeterWeights::Corrected
                 : weights == 2 ? PerimeterWeights::Corner
                 : weights == 3 ? PerimeterWeights::Smooth
                                : PerimeterWeights::Raw;
    if (idopt) {
        idopt->box = box != 0;
        idopt->reject = reject;
    }
    return TRUE;
}

int feature_of(const char *n)
{
    for (int k = 0; k < NFeatures; ++k)
        if (std::string(n) == feature_name(k)) return k;
    return -1;
}

// rec(Name, Holes, ALo, AHi, PLo, PHi, ILo, IHi, SLo, SHi, DLo, DHi,
//     Method, K, MinSegment, Spreads, HoleSpreads): Spreads a list of
//     s(Feature, Mean, Sd), HoleSpreads of Mean-Sd, largest hole first
int get_library(term_t l, std::vector<ShapeRecord> &lib,
                std::vector<atom_t> &names)
{
    term_t h = PL_new_term_ref(), a = PL_new_term_ref();
    term_t sl = PL_new_term_ref(), sh = PL_new_term_ref();
    l = PL_copy_term_ref(l);
    while (PL_get_list(l, h, l)) {
        ShapeRecord r;
        atom_t name, meth;
        Range *rs[5] = {&r.area, &r.perimeter, &r.i1, &r.s1, &r.density};
        if (!PL_is_functor(h, FUNCTOR_rec17))
            return PL_type_error("vision_record", h);
        if (!PL_get_arg(1, h, a) || !PL_get_atom_ex(a, &name) ||
            !arg_int(h, 2, &r.holes))
            return FALSE;
        for (int i = 0; i < 5; ++i)
            if (!arg_double(h, 3 + 2 * i, &rs[i]->lo) ||
                !arg_double(h, 4 + 2 * i, &rs[i]->hi))
                return FALSE;
        if (!PL_get_arg(13, h, a) || !PL_get_atom_ex(a, &meth) ||
            !arg_double(h, 14, &r.params.k) ||
            !arg_double(h, 15, &r.params.min_segment))
            return FALSE;
        if (!PL_get_arg(16, h, sl)) return FALSE;
        sl = PL_copy_term_ref(sl);
        while (PL_get_list(sl, sh, sl)) {
            atom_t fa;
            double mean, sd;
            if (!PL_is_functor(sh, FUNCTOR_s3))
                return PL_type_error("vision_spread", sh);
            if (!PL_get_arg(1, sh, a) || !PL_get_atom_ex(a, &fa) ||
                !arg_double(sh, 2, &mean) || !arg_double(sh, 3, &sd))
                return FALSE;
            int k = feature_of(PL_atom_chars(fa));
            if (k < 0) return PL_domain_error("vision_feature", sh);
            r.spread[k].have = true;
            r.spread[k].mean = mean;
            r.spread[k].sd = sd;
        }
        if (!PL_get_nil_ex(sl)) return FALSE;
        if (!PL_get_arg(17, h, sl)) return FALSE;
        sl = PL_copy_term_ref(sl);
        while (PL_get_list(sl, sh, sl)) {
            Spread sp;
            sp.have = true;
            if (!PL_is_functor(sh, FUNCTOR_minus2))
                return PL_type_error("pair", sh);
            if (!arg_double(sh, 1, &sp.mean) || !arg_double(sh, 2, &sp.sd))
                return FALSE;
            r.hole_fractions.push_back(sp);
        }
        if (!PL_get_nil_ex(sl)) return FALSE;
        r.name = PL_atom_chars(name);
        r.method = method_of(PL_atom_chars(meth));
        lib.push_back(r);
        names.push_back(name);
    }
    return PL_get_nil_ex(l);
}

// ---- building the reply ----------------------------------------------

double deg(double rad) { return rad * 180.0 / M_PI; }

struct ListBuilder {
    term_t tail, head;
    explicit ListBuilder(term_t list)
        : tail(PL_copy_term_ref(list)), head(PL_new_term_ref()) {}
    int next() { return PL_unify_list(tail, head, tail); }
    int close() { return PL_unify_nil(tail); }
};

int pair_float(ListBuilder &b, const char *key, double v)
{
    return b.next() && PL_unify_term(b.head, PL_FUNCTOR_CHARS, "-", 2,
                                     PL_CHARS, key, PL_FLOAT, v);
}

int pair_int(ListBuilder &b, const char *key, long v)
{
    return b.next() && PL_unify_term(b.head, PL_FUNCTOR_CHARS, "-", 2,
                                     PL_CHARS, key, PL_LONG, v);
}

int pair_atom(ListBuilder &b, const char *key, const char *v)
{
    return b.next() && PL_unify_term(b.head, PL_FUNCTOR_CHARS, "-", 2,
                                     PL_CHARS, key, PL_CHARS, v);
}

int pair_term(ListBuilder &b, const char *key, term_t v)
{
    return b.next() && PL_unify_term(b.head, PL_FUNCTOR_CHARS, "-", 2,
                                     PL_CHARS, key, PL_TERM, v);
}

int float_list(term_t t, std::initializer_list<double> vs)
{
    ListBuilder b(t);
    for (double v : vs)
        if (!b.next() || !PL_unify_float(b.head, v)) return FALSE;
    return b.close();
}

// angle in degrees, or the atom none
int put_angle(term_t t, bool ok, double rad)
{
    return ok ? PL_unify_float(t, deg(rad)) : PL_unify_atom_chars(t, "none");
}

int unify_blob_features(term_t t, const Features &f, const Identification &id,
                        const MethodParams &mp, bool have_library,
                        const std::vector<atom_t> &names)
{
    ListBuilder b(t);
    term_t v = PL_new_term_ref();
    if (!pair_int(b, "index", f.index) || !pair_float(b, "area", f.area))
        return FALSE;
    v = PL_new_term_ref();
    if (!float_list(v, {f.x, f.y}) || !pair_term(b, "centroid", v))
        return FALSE;
    v = PL_new_term_ref();
    if (!float_list(v, {f.cx, f.cy}) || !pair_term(b, "pixel_centroid", v))
        return FALSE;
    if (!pair_int(b, "holes", long(f.holes.size())))
        return FALSE;
    {
        v = PL_new_term_ref();
        ListBuilder hb(v);
        for (const HoleInfo &h : f.holes) {
            if (!hb.next() ||
                !PL_unify_term(hb.head, PL_FUNCTOR_CHARS, "hole", 3,
                               PL_FLOAT, h.area, PL_FLOAT, h.x, PL_FLOAT,
                               h.y))
                return FALSE;
        }
        if (!hb.close() || !pair_term(b, "hole_list", v)) return FALSE;
    }
    v = PL_new_term_ref();
    if (!float_list(v, {f.mu20, f.mu02, f.mu11, f.mu30, f.mu21, f.mu12,
                        f.mu03}) ||
        !pair_term(b, "moments", v))
        return FALSE;
    if (!pair_float(b, "perimeter", f.perimeter) ||
        !pair_int(b, "corners", f.nc) || !pair_float(b, "ecc", f.ecc) ||
        !pair_int(b, "dropped_holes", f.dropped_holes))
        return FALSE;
    v = PL_new_term_ref();
    if (!float_list(v, {double(f.nx), double(f.ny), double(f.nd)}) ||
        !pair_term(b, "chain", v))
        return FALSE;
    if (!pair_float(b, "I1", f.i1) || !pair_float(b, "I2", f.i2) ||
        !pair_float(b, "I3", f.i3) || !pair_float(b, "S1", f.s1) ||
        !pair_float(b, "groover", f.groover) ||
        !pair_float(b, "density", f.density))
        return FALSE;
    v = PL_new_term_ref();
    if (!float_list(v, {double(f.xmin), double(f.ymin), double(f.xmax),
                        double(f.ymax)}) ||
        !pair_term(b, "bbox", v))
        return FALSE;
    if (!pair_atom(b, "touches_border", f.touches_border ? "true" : "false"))
        return FALSE;
    Orientations o = orient_all(f, mp);
    {
        v = PL_new_term_ref();
        term_t a[5];
        for (auto &x : a) x = PL_new_term_ref();
        if (!put_angle(a[0], o.hole_ok, o.hole) ||
            !put_angle(a[1], o.prax_ok, o.prax) ||
            !put_angle(a[2], o.max_ok, o.max) ||
            !put_angle(a[3], o.min_ok, o.min) ||
            !put_angle(a[4], o.symm_ok, o.symm) ||
            !PL_unify_term(v, PL_FUNCTOR_CHARS, "methods", 5, PL_TERM, a[0],
                           PL_TERM, a[1], PL_TERM, a[2], PL_TERM, a[3],
                           PL_TERM, a[4]) ||
            !pair_term(b, "orientations", v))
            return FALSE;
    }
    if (have_library) {
        v = PL_new_term_ref();
        if (id.record >= 0) {
            if (!PL_unify_atom(v, names[id.record])) return FALSE;
        } else if (!PL_unify_atom_chars(v, "UNKNOWN")) {
            return FALSE;
        }
        if (!pair_term(b, "name", v)) return FALSE;
        v = PL_new_term_ref();
        {
            ListBuilder cb(v);
            for (int c : id.candidates)
                if (!cb.next() || !PL_unify_atom(cb.head, names[c]))
                    return FALSE;
            if (!cb.close() || !pair_term(b, "candidates", v)) return FALSE;
        }
        v = PL_new_term_ref();
        if (!put_angle(v, id.angle_ok, id.angle) ||
            !pair_term(b, "orientation", v))
            return FALSE;
        // the closest record with the same holes, its distance and the
        // feature that missed most (none: no record has these holes)
        if (id.nearest >= 0) {
            v = PL_new_term_ref();
            if (!PL_unify_atom(v, names[id.nearest]) ||
                !pair_term(b, "nearest", v) ||
                !pair_float(b, "distance", id.distance) ||
                !pair_atom(b, "worst", feature_name(id.worst)) ||
                !pair_float(b, "worst_z", id.worst_z))
                return FALSE;
        } else if (!pair_atom(b, "nearest", "none") ||
                   !pair_atom(b, "distance", "none") ||
                   !pair_atom(b, "worst", "none") ||
                   !pair_atom(b, "worst_z", "none")) {
            return FALSE;
        }
    } else {
        v = PL_new_term_ref();
        if (!put_angle(v, o.prax_ok, o.prax) ||
            !pair_term(b, "orientation", v))
            return FALSE;
    }
    return b.close();
}

// ---- predicates -------------------------------------------------------

// vision_render_(+W, +H, +Shapes, +Fg, +Bg, +Noise, +Seed, -Image)
foreign_t pl_render(term_t tw, term_t th, term_t tshapes, term_t tfg,
                    term_t tbg, term_t tnoise, term_t tseed, term_t timg)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        int w, h, seed;
        RenderOptions opt;
        if (!PL_get_integer_ex(tw, &w) || !PL_get_integer_ex(th, &h) ||
            !PL_get_integer_ex(tfg, &opt.foreground) ||
            !PL_get_integer_ex(tbg, &opt.background) ||
            !PL_get_float_ex(tnoise, &opt.noise) ||
            !PL_get_integer_ex(tseed, &seed))
            return FALSE;
        opt.seed = uint32_t(seed);
        std::vector<Shape> shapes;
        if (!get_shapes(tshapes, shapes)) return FALSE;
        return unify_image(timg, render(w, h, shapes, opt));
    }, cv_what);
}

// vision_image_read_(+File, -Image)
foreign_t pl_image_read(term_t tfile, term_t timg)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        char *file;
        if (!PL_get_file_name(tfile, &file, PL_FILE_OSPATH))
            return FALSE;
        return unify_image(timg, read_image(file));
    }, cv_what);
}

// vision_image_write_(+Image, +File)
foreign_t pl_image_write(term_t timg, term_t tfile)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        const cv::Mat *m;
        char *file;
        if (!get_image(timg, &m) ||
            !PL_get_file_name(tfile, &file, PL_FILE_OSPATH))
            return FALSE;
        write_image(file, *m);
        return TRUE;
    }, cv_what);
}

foreign_t pl_image_close(term_t timg)
{
    Image *im = image_blob.get(timg);
    if (!im)
        return PL_type_error("vision_image", timg);
    im->mat = cv::Mat();
    im->open = false;
    return TRUE;
}

foreign_t pl_image_size(term_t timg, term_t tw, term_t th)
{
    const cv::Mat *m;
    if (!get_image(timg, &m)) return FALSE;
    return PL_unify_integer(tw, m->cols) && PL_unify_integer(th, m->rows);
}

// vision_capture_(+Device, +ExposureMs, -Image): fails when no frame
foreign_t pl_capture(term_t tdev, term_t texp, term_t timg)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        int dev;
        double exposure;
        if (!PL_get_integer_ex(tdev, &dev) ||
            !PL_get_float_ex(texp, &exposure))
            return FALSE;
        // a missing camera is an ordinary failure here: keep OpenCV's
        // backend warnings off the terminal while opening it
        auto level = cv::utils::logging::setLogLevel(
            cv::utils::logging::LOG_LEVEL_SILENT);
        std::unique_ptr<Capture> cap;
        try {
            cap = std::make_unique<Capture>(dev);
        } catch (...) {
            cv::utils::logging::setLogLevel(level);
            throw;
        }
        cv::utils::logging::setLogLevel(level);
        if (!cap->is_opened()) return FALSE;
        cap->set(cv::CAP_PROP_EXPOSURE, exposure);
        cv::Mat frame;
        bool ok = cap->read(frame);
        cap.reset();
        if (!ok || frame.empty()) return FALSE;
        return unify_image(timg, std::move(frame));
    }, cv_what);
}

// What vision_analyse_ and vision_views_ read: +Image, +Params,
// +Library, +HaveLibrary.
struct Analysis {
    const cv::Mat *image = nullptr;
    PrepareOptions prep;
    DescribeOptions desc;
    MethodParams mp;
    IdentifyOptions idopt;
    std::vector<ShapeRecord> lib;
    std::vector<atom_t> names;
    int have = 0;
};

int get_analysis(term_t timg, term_t tparams, term_t tlib, term_t thave,
                 Analysis &a)
{
    return get_image(timg, &a.image) &&
           get_params(tparams, a.prep, a.desc, a.mp, &a.idopt) &&
           get_library(tlib, a.lib, a.names) &&
           PL_get_bool_ex(thave, &a.have);
}

// One blob dict's pairs per object of fs, identified against a.lib.
int unify_blobs(term_t tblobs, const Analysis &a,
                const std::vector<Features> &fs,
                const std::vector<Identification> *ids)
{
    if (PL_handle_signals() < 0) return FALSE;
    ListBuilder out(tblobs);
    for (size_t i = 0; i < fs.size(); ++i) {
        if ((i & 255) == 255 && PL_handle_signals() < 0) return FALSE;
        Identification id = ids ? (*ids)[i] : identify(fs[i], a.lib, a.idopt);
        if (!out.next() ||
            !unify_blob_features(out.head, fs[i], id, a.mp, a.have != 0,
                                 a.names))
            return FALSE;
    }
    return out.close();
}

// vision_analyse_(+Image, +Params, +Library, +HaveLibrary, -Blobs)
foreign_t pl_analyse(term_t timg, term_t tparams, term_t tlib, term_t thave,
                     term_t tblobs)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        Analysis a;
        if (!get_analysis(timg, tparams, tlib, thave, a))
            return FALSE;
        Result res = analyse(*a.image, a.prep, a.desc, a.lib, a.idopt);
        return unify_blobs(tblobs, a, res.features, &res.ids);
    }, cv_what);
}

int get_number(term_t t, double *v) { return PL_get_float_ex(t, v); }
int get_number(term_t t, int *v) { return PL_get_integer_ex(t, v); }

// A Prolog list of numbers (floats or integers, by T).
template <typename T>
int get_number_list(term_t list, std::vector<T> &out)
{
    term_t l = PL_copy_term_ref(list), h = PL_new_term_ref();
    out.clear();
    while (PL_get_list(l, h, l)) {
        T v;
        if (!get_number(h, &v)) return FALSE;
        out.push_back(v);
    }
    return PL_get_nil_ex(l);
}

// vision_views_(+Image, +Params, +Angles,
//               +view(Jitters, Bilinear, Noise, Blur, Seed), +Library,
//               +HaveLibrary, -Blobs): the largest object of Image seen
// turned by each angle (visys::views), as vision_analyse_.
foreign_t pl_views(term_t timg, term_t tparams, term_t tangles,
                   term_t tview, term_t tlib, term_t thave, term_t tblobs)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        Analysis a;
        ViewOptions vo;
        int bil, blur, seed;
        term_t tjit = PL_new_term_ref(), tbil = PL_new_term_ref(),
               tnoise = PL_new_term_ref(), tblur = PL_new_term_ref(),
               tseed = PL_new_term_ref();
        if (!PL_is_functor(tview, FUNCTOR_view5))
            return PL_type_error("vision_view_options", tview);
        if (!PL_get_arg(1, tview, tjit) || !PL_get_arg(2, tview, tbil) ||
            !PL_get_arg(3, tview, tnoise) || !PL_get_arg(4, tview, tblur) ||
            !PL_get_arg(5, tview, tseed))
            return FALSE;
        if (!get_analysis(timg, tparams, tlib, thave, a) ||
            !PL_get_bool_ex(tbil, &bil) ||
            !PL_get_float_ex(tnoise, &vo.noise) ||
            !PL_get_bool_ex(tblur, &blur) || !PL_get_integer_ex(tseed, &seed))
            return FALSE;
        vo.bilinear = bil != 0;
        vo.blur = blur != 0;
        vo.seed = uint32_t(seed);
        if (!get_number_list(tangles, vo.angles) ||
            !get_number_list(tjit, vo.jitters))
            return FALSE;
        std::vector<Features> fs = views(*a.image, a.prep, a.desc, vo);
        return unify_blobs(tblobs, a, fs, nullptr);
    }, cv_what);
}

// vision_turn_(+Image, +Deg, +Bilinear, -Out): Image turned Deg degrees
// (+x towards +y) about its centre onto a canvas that holds it whole,
// the edge pixels repeated outside; right angles exactly (cv::rotate).
foreign_t pl_turn(term_t timg, term_t tdeg, term_t tbil, term_t tout)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        const cv::Mat *m;
        double deg;
        int bil;
        if (!get_image(timg, &m) || !PL_get_float_ex(tdeg, &deg) ||
            !PL_get_bool_ex(tbil, &bil))
            return FALSE;
        double q = std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0);
        cv::Mat out;
        if (std::fabs(q) < 1e-9 || std::fabs(q - 360) < 1e-9)
            out = m->clone();
        else if (std::fabs(q - 90) < 1e-9)
            cv::rotate(*m, out, cv::ROTATE_90_CLOCKWISE);
        else if (std::fabs(q - 180) < 1e-9)
            cv::rotate(*m, out, cv::ROTATE_180);
        else if (std::fabs(q - 270) < 1e-9)
            cv::rotate(*m, out, cv::ROTATE_90_COUNTERCLOCKWISE);
        else {
            const double a = deg * M_PI / 180.0;
            const int w = m->cols, h = m->rows;
            const int W = int(std::ceil(std::fabs(w * std::cos(a)) +
                                        std::fabs(h * std::sin(a))));
            const int H = int(std::ceil(std::fabs(w * std::sin(a)) +
                                        std::fabs(h * std::cos(a))));
            cv::Mat r = cv::getRotationMatrix2D(
                cv::Point2f(float((w - 1) / 2.0), float((h - 1) / 2.0)),
                                                -deg, 1.0);
            r.at<double>(0, 2) += (W - w) / 2.0;
            r.at<double>(1, 2) += (H - h) / 2.0;
            cv::warpAffine(*m, out, r, {W, H},
                           bil ? cv::INTER_LINEAR : cv::INTER_NEAREST,
                           cv::BORDER_REPLICATE);
        }
        return unify_image(tout, std::move(out));
    }, cv_what);
}

// vision_reference_(+Image, +Params, -Objects): OpenCV's own view of the
// prepared frame, for cross-checks, per 8-connected component of
// cv::connectedComponentsWithStats in label order:
//   ref(Area, Cx, Cy, Holes, Moments, HoleList, Chain)
// Holes counted from the two-level hierarchy of cv::findContours; Moments
// [Mu20, Mu02, Mu11, Mu30, Mu21, Mu12, Mu03] from cv::moments of the
// component's mask; HoleList [hole(Area, Cx, Cy)] from the 4-connected
// background components of cv::connectedComponentsWithStats, each found
// next to the start of its hole contour (Suzuki: the pixel east of it);
// Chain [Nx, Ny, Nd] the steps along the outer and hole contours.
foreign_t pl_reference(term_t timg, term_t tparams, term_t tobjs)
{
    return tskmstr::native::guard("vision4pl", [&]() -> bool {
        const cv::Mat *m;
        PrepareOptions prep;
        DescribeOptions desc;
        MethodParams mp;
        if (!get_image(timg, &m) || !get_params(tparams, prep, desc, mp))
            return FALSE;
        cv::Mat bin = prepare(*m, prep);
        cv::Mat labels, stats, cents;
        int n = cv::connectedComponentsWithStats(bin, labels, stats, cents, 8,
                                                 CV_32S);
        cv::Mat bg = 255 - bin, glabels, gstats, gcents;
        cv::connectedComponentsWithStats(bg, glabels, gstats, gcents, 4,
                                         CV_32S);
        auto inner = [&](int g) {           // a background part off the edge
            return g > 0 && gstats.at<int>(g, cv::CC_STAT_LEFT) > 0 &&
                   gstats.at<int>(g, cv::CC_STAT_TOP) > 0 &&
                   gstats.at<int>(g, cv::CC_STAT_LEFT) +
                           gstats.at<int>(g, cv::CC_STAT_WIDTH) < bin.cols &&
                   gstats.at<int>(g, cv::CC_STAT_TOP) +
                           gstats.at<int>(g, cv::CC_STAT_HEIGHT) < bin.rows;
        };
        std::vector<int> holes(n, 0);
        std::vector<std::vector<int>> hole_parts(n);    // background labels
        std::vector<cv::Vec3d> chain(n, cv::Vec3d(0, 0, 0));   // Nx, Ny, Nd
        auto count_steps = [&](const std::vector<cv::Point> &c, int lbl) {
            if (c.size() < 2) return;
            for (size_t k = 0; k < c.size(); ++k) {
                cv::Point d = c[(k + 1) % c.size()] - c[k];
                if (d.x != 0 && d.y != 0) chain[lbl][2] += 1;
                else if (d.x != 0) chain[lbl][0] += 1;
                else if (d.y != 0) chain[lbl][1] += 1;
            }
        };
        std::vector<std::vector<cv::Point>> contours;
        std::vector<cv::Vec4i> hier;
        cv::findContours(bin.clone(), contours, hier, cv::RETR_CCOMP,
                         cv::CHAIN_APPROX_NONE);
        const int ex[4] = {1, 0, -1, 0}, ey[4] = {0, 1, 0, -1};
        for (size_t i = 0; i < contours.size(); ++i) {
            if (hier[i][3] >= 0 || contours[i].empty()) continue;   // a hole
            cv::Point p = contours[i][0];
            int lbl = labels.at<int>(p.y, p.x);
            count_steps(contours[i], lbl);
            for (int c = hier[i][2]; c >= 0; c = hier[c][0]) {
                ++holes[lbl];
                count_steps(contours[c], lbl);
                cv::Point q = contours[c][0];
                int g = -1;
                for (int k = 0; k < 4 && g < 0; ++k) {
                    int x = q.x + ex[k], y = q.y + ey[k];
                    if (x >= 0 && y >= 0 && x < bin.cols && y < bin.rows &&
                        inner(glabels.at<int>(y, x)))
                        g = glabels.at<int>(y, x);
                }
                hole_parts[lbl].push_back(g);
            }
        }
        ListBuilder out(tobjs);
        for (int i = 1; i < n; ++i) {
            if ((i & 255) == 255 && PL_handle_signals() < 0) return FALSE;
            cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT),
                         stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH),
                         stats.at<int>(i, cv::CC_STAT_HEIGHT));
            cv::Mat mask = labels(box) == i;
            cv::Moments mo = cv::moments(mask, true);
            term_t mt = PL_new_term_ref(), ht = PL_new_term_ref(),
                   ct = PL_new_term_ref();
            if (!float_list(ct, {chain[i][0], chain[i][1], chain[i][2]}))
                return FALSE;
            if (!float_list(mt, {mo.mu20, mo.mu02, mo.mu11, mo.mu30, mo.mu21,
                                 mo.mu12, mo.mu03}))
                return FALSE;
            ListBuilder hb(ht);
            for (int g : hole_parts[i]) {
                double a = g < 0 ? 0.0 : gstats.at<int>(g, cv::CC_STAT_AREA);
                double hx = g < 0 ? -1.0 : gcents.at<double>(g, 0);
                double hy = g < 0 ? -1.0 : gcents.at<double>(g, 1);
                if (!hb.next() ||
                    !PL_unify_term(hb.head, PL_FUNCTOR_CHARS, "hole", 3,
                                   PL_FLOAT, a, PL_FLOAT, hx, PL_FLOAT, hy))
                    return FALSE;
            }
            if (!hb.close() || !out.next() ||
                !PL_unify_term(out.head, PL_FUNCTOR_CHARS, "ref", 7, PL_INT,
                               stats.at<int>(i, cv::CC_STAT_AREA), PL_FLOAT,
                               cents.at<double>(i, 0), PL_FLOAT,
                               cents.at<double>(i, 1), PL_INT, holes[i],
                               PL_TERM, mt, PL_TERM, ht, PL_TERM, ct))
                return FALSE;
        }
        return out.close();
    }, cv_what);
}

} // namespace

extern "C" void install_vision4pl()
{
    FUNCTOR_minus2 = PL_new_functor(PL_new_atom("-"), 2);
    FUNCTOR_params16 = PL_new_functor(PL_new_atom("params"), 16);
    FUNCTOR_rec17 = PL_new_functor(PL_new_atom("rec"), 17);
    FUNCTOR_s3 = PL_new_functor(PL_new_atom("s"), 3);
    FUNCTOR_view5 = PL_new_functor(PL_new_atom("view"), 5);
    PL_register_foreign("vision_render_", 8, (pl_function_t)pl_render, 0);
    PL_register_foreign("vision_image_read_", 2, (pl_function_t)pl_image_read,
                        0);
    PL_register_foreign("vision_image_write_", 2,
                        (pl_function_t)pl_image_write, 0);
    PL_register_foreign("vision_image_close_", 1,
                        (pl_function_t)pl_image_close, 0);
    PL_register_foreign("vision_image_size_", 3, (pl_function_t)pl_image_size,
                        0);
    PL_register_foreign("vision_capture_", 3, (pl_function_t)pl_capture, 0);
    PL_register_foreign("vision_analyse_", 5, (pl_function_t)pl_analyse, 0);
    PL_register_foreign("vision_turn_", 4, (pl_function_t)pl_turn, 0);
    PL_register_foreign("vision_views_", 7, (pl_function_t)pl_views, 0);
    PL_register_foreign("vision_reference_", 3, (pl_function_t)pl_reference,
                        0);
}

// native_guard.hpp: the one boundary between TSKMSTR's C++ and Prolog.
//
//   guard(Library, Body)       runs a foreign predicate's body; nothing
//                              thrown gets past it: every exception
//                              becomes error(tskmstr(native(Library, What,
//                              Detail)), _) (native_error.h)
//   OwnedBlob<T>               a blob type whose atoms each own one T
//                              (std::unique_ptr inside; freed by atom
//                              garbage collection)
//
// Use:
//
//     #include "eigen_checked.hpp"     // first, if Eigen is used
//     #include "native_guard.hpp"
//
//     foreign_t pl_thing(term_t a)
//     {
//         return tskmstr::native::guard("mylib4pl", [&] { ... });
//     }
//
// A library with exceptions of its own passes a classifier: a function
// that names the What of an exception it knows, or returns nullptr, e.g.
//
//     const char *cv_what(const std::exception &e)
//     {
//         return dynamic_cast<const cv::Exception *>(&e) ? "opencv"
//                                                        : nullptr;
//     }
//     ... guard("vision4pl", [&] { ... }, cv_what);
//
// A library that has a guard of its own adopts this one so (as
// vision/vision4pl.cpp did, which had GUARD_BEGIN/GUARD_END and
// raise_failure()):
//   1. its .mk does `include c_ext/native.mk`, adds $(NATIVE_GUARD) to the
//      library's prerequisites and -Ic_ext to its flags;
//   2. each body becomes `return guard("vision4pl", [&]() -> bool {...},
//      cv_what);` with cv_what as above; a failure that is not an
//      exception throws tskmstr::native::failure(Kind, Detail) or returns
//      tskmstr_native_error("vision4pl", Kind, Detail);
//   3. a blob holding `new`ed payloads becomes an OwnedBlob<T> with T
//      holding its data by value (struct Image { cv::Mat mat; bool open; }:
//      close frees the pixels with `mat = cv::Mat()`, atom GC the rest);
//   4. its Prolog module loads prolog/native.pl, and its documents and
//      tests name error(tskmstr(native(vision4pl, What, Detail)), _).
#ifndef TSKMSTR_NATIVE_GUARD_HPP
#define TSKMSTR_NATIVE_GUARD_HPP

#include <SWI-Stream.h>
#include <SWI-Prolog.h>

#include <exception>
#include <memory>
#include <new>

#include "native_error.h"
#include "native_failure.hpp"

namespace tskmstr {
namespace native {

using Classifier = const char *(*)(const std::exception &);

// Run body() (returning something convertible to bool: TRUE, FALSE, or
// the FALSE of a raised Prolog error) and map what it throws.
template <class F>
foreign_t guard(const char *library, F &&body,
                Classifier classify = nullptr) noexcept
{
    try {
        return body() ? TRUE : FALSE;
    } catch (const std::bad_alloc &) {
        return tskmstr_native_error(library, "memory", "std::bad_alloc");
    } catch (const failure &e) {
        return tskmstr_native_error(library, e.kind(), e.what());
    } catch (const assertion_failure &e) {
        return tskmstr_native_error(library, "assertion", e.what());
    } catch (const std::exception &e) {
        const char *what = classify ? classify(e) : nullptr;
        return tskmstr_native_error(library, what ? what : "exception",
                                    e.what());
    } catch (...) {
        return tskmstr_native_error(library, "unknown",
                                    "a C++ exception not derived from "
                                    "std::exception");
    }
}

// A blob type whose atoms each own one T, held by std::unique_ptr until
// the atom exists and by the atom after that: the atom's data is the T
// itself (PL_BLOB_NOCOPY), destroyed when atom garbage collection
// reclaims the atom.  T's destructor must not call Prolog.  Define one
// per type at namespace scope:
//
//     OwnedBlob<Robot> robot_blob("kinematics_robot");
//     robot_blob.unify(t, std::make_unique<Robot>(...));
//     const Robot *r = robot_blob.get(t);     // nullptr: not a robot
//
// describe (optional) writes what follows the name inside <name>(...);
// the default is the address.
template <class T>
struct OwnedBlob {
    using Describe = void (*)(IOSTREAM *, const T &);

    PL_blob_t type;      // first member: write_() finds the OwnedBlob
    Describe describe;

    explicit OwnedBlob(const char *name, Describe d = nullptr)
        : type{PL_BLOB_MAGIC, PL_BLOB_NOCOPY, name, &release_, nullptr,
               &write_, nullptr, nullptr, nullptr, 0, {nullptr}, 0, 0,
               nullptr, 0},
          describe(d) {}
    OwnedBlob(const OwnedBlob &) = delete;
    OwnedBlob &operator=(const OwnedBlob &) = delete;

    // A new atom owning *p, unified with t.  p is freed here if the atom
    // cannot be made; once made, the atom owns it whatever the unify.
    bool unify(term_t t, std::unique_ptr<T> p)
    {
        term_t b = PL_new_term_ref();
        if (!p || !b || !PL_put_blob(b, p.get(), sizeof(T), &type))
            return false;
        (void)p.release();
        return PL_unify(t, b);
    }

    // The T of t, or nullptr when t is not an atom of this type.
    T *get(term_t t) const
    {
        void *data;
        PL_blob_t *bt;
        if (PL_get_blob(t, &data, nullptr, &bt) && bt == &type)
            return static_cast<T *>(data);
        return nullptr;
    }

private:
    static int release_(atom_t a)
    {
        std::unique_ptr<T> owned(
            static_cast<T *>(PL_blob_data(a, nullptr, nullptr)));
        return TRUE;
    }

    static int write_(IOSTREAM *s, atom_t a, int)
    {
        PL_blob_t *bt;
        const T *data = static_cast<const T *>(PL_blob_data(a, nullptr, &bt));
        const OwnedBlob *self = reinterpret_cast<const OwnedBlob *>(bt);
        Sfprintf(s, "<%s>(", bt->name);
        if (self->describe)
            self->describe(s, *data);
        else
            Sfprintf(s, "%p", static_cast<const void *>(data));
        Sfprintf(s, ")");
        return TRUE;
    }
};

}  // namespace native
}  // namespace tskmstr

#endif

// eigen_checked.hpp: Eigen with its run-time checks on, reported as a C++
// exception instead of assert()'s abort.
//
// Include this before any Eigen header, in every translation unit of a
// library (the core and its wrapper alike, so that Eigen's inline code is
// the same everywhere).  A failed check (a size mismatch between dynamic
// matrices, an index out of range) throws
// tskmstr::native::assertion_failure, which native_guard.hpp's guard()
// turns into error(tskmstr(native(Library, assertion, Detail)), _).  With
// fixed-size matrices, as in the kinematics core, the checks are resolved
// at compile time and cost nothing at run time.  EIGEN_NO_DEBUG does not
// turn them off (it only affects Eigen's own eigen_assert).
#ifndef TSKMSTR_EIGEN_CHECKED_HPP
#define TSKMSTR_EIGEN_CHECKED_HPP

#ifdef EIGEN_CORE_H
#error "eigen_checked.hpp must come before any Eigen header"
#endif

#include <string>

#include "native_failure.hpp"

namespace tskmstr {
namespace native {

[[noreturn]] inline void eigen_check_failed(const char *cond,
                                            const char *file, int line)
{
    throw assertion_failure(std::string(cond) + " (" + file + ":"
                            + std::to_string(line) + ")");
}

}  // namespace native
}  // namespace tskmstr

// Eigen declares ~CommaInitializer() (whose finished() checks that a
// `m << a, b, ...` gave every coefficient) noexcept(false) only when
// VERIFY_RAISES_ASSERT is defined, as its own test suite does; without
// it a short comma initializer would throw from a noexcept destructor,
// which is std::terminate.  Eigen tests only whether it is defined.
#ifndef VERIFY_RAISES_ASSERT
#define VERIFY_RAISES_ASSERT(a) a
#endif

#define eigen_assert(x)                                                 \
    do {                                                                \
        if (!static_cast<bool>(x))                                      \
            ::tskmstr::native::eigen_check_failed(#x, __FILE__,         \
                                                  __LINE__);            \
    } while (false)

#endif

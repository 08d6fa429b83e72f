// native_failure.hpp: the exceptions a TSKMSTR C++ core may throw on
// purpose (plain C++17, no Prolog, no Eigen).  native_guard.hpp reports
// them as error(tskmstr(native(Library, What, Detail)), _).
#ifndef TSKMSTR_NATIVE_FAILURE_HPP
#define TSKMSTR_NATIVE_FAILURE_HPP

#include <stdexcept>
#include <string>

namespace tskmstr {
namespace native {

// A failure with its own What (an atom's text, e.g. "camera"); what() is
// the Detail.
class failure : public std::runtime_error {
public:
    failure(const char *kind, const std::string &detail)
        : std::runtime_error(detail), kind_(kind) {}
    const char *kind() const noexcept { return kind_; }

private:
    const char *kind_;   // a string literal
};

// A failed Eigen check (eigen_checked.hpp); What is assertion, what() is
// "Condition (File:Line)".
class assertion_failure : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

}  // namespace native
}  // namespace tskmstr

#endif

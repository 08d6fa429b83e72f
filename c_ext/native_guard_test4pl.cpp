// The native boundary under test (tests/native/test_guard.pl): foreign
// predicates that fail in each way a core can, each inside the shared
// guard, and an OwnedBlob whose payloads count themselves.  Built into
// build/lib by c_ext/native.mk; loaded only by the tests.
#include "eigen_checked.hpp"   // before Eigen
#include "native_guard.hpp"

#include <Eigen/Dense>
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using tskmstr::native::guard;

constexpr const char *kLib = "native_guard_test4pl";

// A payload that counts the live ones, so a test can see the atom
// garbage collector free them.
std::atomic<long> alive{0};

struct Payload {
    explicit Payload(long v) : value(v) { ++alive; }
    ~Payload() { --alive; }
    Payload(const Payload &) = delete;
    Payload &operator=(const Payload &) = delete;
    long value;
};

void describe_payload(IOSTREAM *s, const Payload &p)
{
    Sfprintf(s, "%ld", p.value);
}

tskmstr::native::OwnedBlob<Payload> payload_blob("native_test_payload",
                                                 describe_payload);

struct NotAnException {};

const char *classify_domain(const std::exception &e)
{
    return dynamic_cast<const std::domain_error *>(&e) ? "classified"
                                                        : nullptr;
}

// native_test_raise(+Kind): Kind is one of
//   ok, fail, exception, memory, assertion_size, assertion_index,
//   assertion_comma, failure, unknown, errno
foreign_t pl_raise(term_t kind)
{
    char *k;
    if (!PL_get_atom_chars(kind, &k))
        return PL_type_error("atom", kind);
    const std::string s(k);
    return guard(kLib, [&]() -> bool {
        if (s == "ok")
            return true;
        if (s == "fail")
            return false;
        if (s == "exception")
            throw std::runtime_error("the core gave up");
        if (s == "memory")
            throw std::bad_alloc();
        if (s == "assertion_size") {
            Eigen::MatrixXd a(2, 3), b(2, 3);
            a.setOnes();
            b.setOnes();
            Eigen::MatrixXd c = a * b;        // 2x3 * 2x3
            return c(0, 0) > 0;
        }
        if (s == "assertion_index") {
            Eigen::VectorXd v(3);
            v.setZero();
            volatile long i = 7;
            return v(i) == 0;
        }
        if (s == "assertion_comma") {
            Eigen::MatrixXd m(2, 2);
            m << 1, 2, 3;                      // one coefficient short
            return m(0, 0) > 0;
        }
        if (s == "failure")
            throw tskmstr::native::failure("camera", "no frame in 2 s");
        if (s == "unknown")
            throw NotAnException{};
        if (s == "errno")
            return tskmstr_native_errno(kLib, "open", "/dev/nothing",
                                        ENOENT);
        return PL_domain_error("native_test_kind", kind);
    });
}

// native_test_classified: a std::domain_error through a classifier.
foreign_t pl_classified()
{
    return guard(kLib, []() -> bool {
        throw std::domain_error("out of the camera's field");
    }, classify_domain);
}

// native_test_payload(+Value, -Blob)
foreign_t pl_payload(term_t value, term_t blob)
{
    return guard(kLib, [&]() -> bool {
        long v;
        if (!PL_get_long_ex(value, &v))
            return false;
        return payload_blob.unify(blob, std::make_unique<Payload>(v));
    });
}

// native_test_payload_value(+Blob, -Value)
foreign_t pl_payload_value(term_t blob, term_t value)
{
    return guard(kLib, [&]() -> bool {
        const Payload *p = payload_blob.get(blob);
        if (!p)
            return PL_type_error("native_test_payload", blob);
        return PL_unify_integer(value, p->value);
    });
}

// native_test_payloads_alive(-Count)
foreign_t pl_alive(term_t n)
{
    return PL_unify_integer(n, alive.load());
}

}  // namespace

extern "C" install_t install_native_guard_test4pl()
{
    PL_register_foreign("native_test_raise", 1, (pl_function_t)pl_raise, 0);
    PL_register_foreign("native_test_classified", 0,
                        (pl_function_t)pl_classified, 0);
    PL_register_foreign("native_test_payload", 2,
                        (pl_function_t)pl_payload, 0);
    PL_register_foreign("native_test_payload_value", 2,
                        (pl_function_t)pl_payload_value, 0);
    PL_register_foreign("native_test_payloads_alive", 1,
                        (pl_function_t)pl_alive, 0);
}

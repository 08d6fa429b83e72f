# c_ext/native.mk: the native boundary shared by every foreign library
# (issue 16): the guard headers, and the small foreign library the guard's
# tests load (build/lib/native_guard_test4pl.so; tests/native/test_guard.pl).
#
# A fragment whose library uses the guard includes this one explicitly
# (`include c_ext/native.mk`) and lists $(NATIVE_GUARD) among its
# prerequisites; the guard below makes the second inclusion (by the top
# Makefile's wildcard) a no-op.
ifndef NATIVE_MK
NATIVE_MK := 1

NATIVE_GUARD    := c_ext/native_guard.hpp c_ext/native_error.h \
                   c_ext/native_failure.hpp c_ext/eigen_checked.hpp
NATIVE_TEST_LIB := $(LIBDIR)/native_guard_test4pl.so

DEB_PACKAGES += libeigen3-dev
ALL += $(NATIVE_TEST_LIB)

$(NATIVE_TEST_LIB): c_ext/native_guard_test4pl.cpp $(NATIVE_GUARD) \
                    c_ext/native.mk | deps $(LIBDIR)
	$(CXX) $(CXXFLAGS) -I/usr/include/eigen3 $(SWI_CXXFLAGS) $(LDSHARED) \
	    -o $@ c_ext/native_guard_test4pl.cpp

endif

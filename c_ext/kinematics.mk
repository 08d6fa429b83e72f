# Kinematics foreign library (issue 2): C++17 core + SWI-Prolog wrapper,
# and its bench (a C++ program and a Prolog script).
# Offers KIN_LIB (the library other fragments' targets load); guarded, so
# that a fragment using it includes this one explicitly (see Makefile).
ifndef KINEMATICS_MK
KINEMATICS_MK := 1

include c_ext/native.mk

DEB_PACKAGES += libeigen3-dev

# Eigen's run-time checks stay on (c_ext/eigen_checked.hpp makes them
# throw, for the guard to report); with fixed-size matrices they cost
# nothing.  No fused multiply-add (-ffp-contract=off): the sweep's
# pre-test and the batches of the paths compute what the Prolog code
# computes, rounding for rounding (doc/kinematics.md).
KIN_CXXFLAGS := -I/usr/include/eigen3 -ffp-contract=off
KIN_CORE     := c_ext/kinematics.cpp c_ext/kinematics.hpp \
                c_ext/eigen_checked.hpp c_ext/native_failure.hpp
KIN_LIB      := $(LIBDIR)/kinematics4pl.so
KIN_BENCH    := $(OBJDIR)/kinematics_bench

ALL   += $(KIN_LIB)
BENCH += bench-kinematics

$(KIN_LIB): c_ext/kinematics4pl.cpp $(KIN_CORE) $(NATIVE_GUARD) \
            c_ext/kinematics.mk \
            | deps $(LIBDIR)
	$(CXX) $(CXXFLAGS) $(KIN_CXXFLAGS) $(SWI_CXXFLAGS) $(LDSHARED) \
	    -o $@ c_ext/kinematics4pl.cpp c_ext/kinematics.cpp

$(KIN_BENCH): c_ext/kinematics_bench.cpp $(KIN_CORE) c_ext/kinematics.mk \
              | deps $(OBJDIR)
	$(CXX) $(CXXFLAGS) $(KIN_CXXFLAGS) \
	    -o $@ c_ext/kinematics_bench.cpp c_ext/kinematics.cpp

.PHONY: bench-kinematics
bench-kinematics: $(KIN_BENCH) $(KIN_LIB)
	@echo "== kinematics: C++ core =="
	@$(KIN_BENCH) prolog/robots/excalibur.pl prolog/robots/puma560.pl
	@echo "== kinematics: through Prolog =="
	@$(SWIPL) tests/bench/bench_kinematics.pl

endif

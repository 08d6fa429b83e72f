# VISYS, the run-length binary vision library (issue 7): the OpenCV core,
# its foreign wrapper build/lib/vision4pl.so and the bench program.
#
# vision4pl.so uses the shared native boundary (c_ext/native.mk) and links
# only OpenCV's core and imgproc: it opens imgcodecs and videoio with
# dlopen when first needed (vision/vision4pl.cpp), so that loading it
# does not load the ~240 libraries imgcodecs brings (doc/vision.md,
# "Start-up").

# Offers VISION_LIB; guarded, so that a fragment using it includes this
# one explicitly (see Makefile).  The bench and fuzz programs are built by
# their targets (vision-bench, vision-fuzz), not by `make`.
ifndef VISION_MK
VISION_MK := 1

include c_ext/native.mk

DEB_PACKAGES += libopencv-core-dev libopencv-imgproc-dev \
                libopencv-imgcodecs-dev libopencv-videoio-dev

# Debian's per-module -dev packages ship no opencv4.pc (libopencv-dev, which
# does, pulls in every module); fall back to the known paths.
VISION_CV_CFLAGS := $(shell pkg-config --cflags opencv4 2>/dev/null || \
                      echo -I/usr/include/opencv4)
VISION_CV_LIBS   := -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc \
                    -lopencv_core
VISION_CV_CORE   := -lopencv_imgproc -lopencv_core
VISION_BIN       := $(BUILD)/bin
VISION_LIB       := $(LIBDIR)/vision4pl.so

ALL   += $(VISION_LIB)
BENCH += vision-bench
FUZZ  += vision-fuzz

$(OBJDIR)/visys_core.o: vision/visys_core.cpp vision/visys_core.hpp \
                        | deps $(OBJDIR)
	$(CXX) $(CXXFLAGS) $(VISION_CV_CFLAGS) -c -o $@ $<

$(VISION_LIB): vision/vision4pl.cpp vision/visys_core.hpp \
                        $(OBJDIR)/visys_core.o $(NATIVE_GUARD) \
                        vision/vision.mk | deps $(LIBDIR)
	$(CXX) $(CXXFLAGS) -Ic_ext $(SWI_CXXFLAGS) $(VISION_CV_CFLAGS) \
	    $(LDSHARED) -Wl,--as-needed -o $@ \
	    vision/vision4pl.cpp $(OBJDIR)/visys_core.o $(VISION_CV_CORE) -ldl

$(VISION_BIN):
	@mkdir -p $@

$(VISION_BIN)/vision_bench: vision/vision_bench.cpp vision/visys_core.hpp \
                            $(OBJDIR)/visys_core.o | deps $(VISION_BIN)
	$(CXX) $(CXXFLAGS) $(VISION_CV_CFLAGS) -o $@ vision/vision_bench.cpp \
	    $(OBJDIR)/visys_core.o $(VISION_CV_LIBS)

.PHONY: vision-bench
vision-bench: $(VISION_BIN)/vision_bench
	@$(VISION_BIN)/vision_bench

$(VISION_BIN)/vision_fuzz: vision/vision_fuzz.cpp vision/visys_core.hpp \
                           $(OBJDIR)/visys_core.o | deps $(VISION_BIN)
	$(CXX) $(CXXFLAGS) $(VISION_CV_CFLAGS) -o $@ vision/vision_fuzz.cpp \
	    $(OBJDIR)/visys_core.o $(VISION_CV_LIBS)

# Random frames: labelling cross-checked against OpenCV, garbage through
# the whole pipeline.  VISION_FUZZ_FRAMES=N, VISION_FUZZ_SEED=S.
.PHONY: vision-fuzz
vision-fuzz: $(VISION_BIN)/vision_fuzz
	@$(VISION_BIN)/vision_fuzz $(or $(VISION_FUZZ_FRAMES),2000) \
	    $(or $(VISION_FUZZ_SEED),1)

# Regenerate the demo shape library from the demo cell's silhouettes
# (committed; run after a change to prolog/cells/demo.pl).
VISYS := $(SWIPL) vision/visys.pl
VISION_DEMO_TEACH := --library=vision/shapes/demo.shapes \
                     --cell=prolog/cells/demo.pl --camera=2 \
                     --shots=60 --sigmas=4
.PHONY: vision-demo-shapes
vision-demo-shapes: $(VISION_LIB)
	rm -f vision/shapes/demo.shapes
	$(VISYS) teach $(VISION_DEMO_TEACH) --type=disk --method=hole
	$(VISYS) teach $(VISION_DEMO_TEACH) --type=bolt --method=prax
	$(VISYS) teach $(VISION_DEMO_TEACH) --type=nut --method=prax
	$(VISYS) teach $(VISION_DEMO_TEACH) --type=t_section --method=symm --k=3.0
	$(VISYS) teach $(VISION_DEMO_TEACH) --type=plate --method=hole \
	    --turn=-20:20
	$(VISYS) teach $(VISION_DEMO_TEACH) --type=pallet --method=prax \
	    --turn=-3:3

endif

# VISYS, the run-length binary vision library (issue 7): the OpenCV core,
# its foreign wrapper build/lib/vision4pl.so and the bench program.

DEB_PACKAGES += libopencv-core-dev libopencv-imgproc-dev \
                libopencv-imgcodecs-dev libopencv-videoio-dev

# Debian's per-module -dev packages ship no opencv4.pc (libopencv-dev, which
# does, pulls in every module); fall back to the known paths.
VISION_CV_CFLAGS := $(shell pkg-config --cflags opencv4 2>/dev/null || \
                      echo -I/usr/include/opencv4)
VISION_CV_LIBS   := -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc \
                    -lopencv_core
VISION_BIN       := $(BUILD)/bin

ALL   += $(LIBDIR)/vision4pl.so $(VISION_BIN)/vision_bench
BENCH += vision-bench

$(OBJDIR)/visys_core.o: vision/visys_core.cpp vision/visys_core.hpp \
                        | deps $(OBJDIR)
	$(CXX) $(CXXFLAGS) $(VISION_CV_CFLAGS) -c -o $@ $<

$(LIBDIR)/vision4pl.so: vision/vision4pl.cpp vision/visys_core.hpp \
                        $(OBJDIR)/visys_core.o | deps $(LIBDIR)
	$(CXX) $(CXXFLAGS) $(SWI_CXXFLAGS) $(VISION_CV_CFLAGS) $(LDSHARED) \
	    -o $@ vision/vision4pl.cpp $(OBJDIR)/visys_core.o $(VISION_CV_LIBS)

$(VISION_BIN):
	@mkdir -p $@

$(VISION_BIN)/vision_bench: vision/vision_bench.cpp vision/visys_core.hpp \
                            $(OBJDIR)/visys_core.o | deps $(VISION_BIN)
	$(CXX) $(CXXFLAGS) $(VISION_CV_CFLAGS) -o $@ vision/vision_bench.cpp \
	    $(OBJDIR)/visys_core.o $(VISION_CV_LIBS)

.PHONY: vision-bench
vision-bench: $(VISION_BIN)/vision_bench
	@$(VISION_BIN)/vision_bench

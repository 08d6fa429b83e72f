# Motion below the planner (issue 18): straight-line planning time, the
# status stream's latency and the time to STOP on the wire.

include c_ext/kinematics.mk
include c_ext/serial.mk

BENCH += bench-motion

.PHONY: bench-motion
bench-motion: $(KIN_LIB) $(SERIAL_LIB)
	@echo "== motion: lines, stream, stop =="
	@$(SWIPL) tests/bench/bench_motion.pl

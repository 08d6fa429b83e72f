# Motion below the planner (issue 18): straight-line planning time, the
# status stream's latency and the time to STOP on the wire.

BENCH += bench-motion

.PHONY: bench-motion
bench-motion: deps all
	@echo "== motion: lines, stream, stop =="
	@$(SWIPL) tests/bench/bench_motion.pl

# World model and kinematic inference engine (issue 5): prolog/world/,
# prolog/cells/.  Pure Prolog over the kinematics library; its bench times
# location queries on generated assemblies of 100, 1,000 and 10,000 nodes.

include c_ext/kinematics.mk

BENCH += bench-world

.PHONY: bench-world
bench-world: $(KIN_LIB)
	@$(SWIPL) tests/bench/bench_world.pl

# Geometric safety (issue 12, section 3): one check of a target on the
# demo cell beside a location query and a task equation.
BENCH += bench-safety

.PHONY: bench-safety
bench-safety: $(KIN_LIB)
	@$(SWIPL) tests/bench/bench_safety.pl

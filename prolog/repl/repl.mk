# The REPL, interpreter and primitives (issue 8): nothing to build; a
# bench of the time from the Enter key to the first controller byte.
BENCH += bench-repl

.PHONY: bench-repl
bench-repl: deps all
	@$(SWIPL) tests/bench/bench_repl.pl

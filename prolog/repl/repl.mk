# The REPL, interpreter and executor (issues 8, 12): nothing to build; a
# bench of the time from the Enter key to the first controller byte
# (before issue 12 and now, in the same run) and of the work per sentence.
BENCH += bench-repl

.PHONY: bench-repl
bench-repl: deps all
	@$(SWIPL) tests/bench/bench_repl.pl

# The cell view (issue 15): prolog/view/.  Nothing to build.  Headless
# Chromium runs the browser test (tests/view/test_browser.pl, skipped
# with a message when it cannot start); rsvg-convert (librsvg2-bin)
# makes the PNG pictures of the `picture` keyword.  The bench times an
# acknowledged motion's way to a connected client and the SVG rendering.
DEB_PACKAGES += chromium librsvg2-bin

BENCH += bench-view

.PHONY: bench-view
bench-view: deps all
	@$(SWIPL) tests/bench/bench_view.pl

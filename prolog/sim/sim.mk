# prolog/sim/sim.mk: the simulated cell (issues 6, 7): nothing of its own
# to build.  `make sim` runs it alone, with a prompt for raw controller
# lines (protocol work without the REPL): make sim ARGS=--wire-speed
# It loads the kinematics (the arm), the serial helper (its ptys) and
# the vision library (the station it starts and the camera pictures).

include c_ext/kinematics.mk
include c_ext/serial.mk
include vision/vision.mk

.PHONY: sim
sim: $(KIN_LIB) $(SERIAL_LIB) $(VISION_LIB)
	@$(SWIPL) prolog/sim/sim_driver.pl -- $(ARGS)

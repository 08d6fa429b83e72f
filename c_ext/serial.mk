# c_ext/serial.mk: the termios / pty foreign helper of the links (issue 6).
# socat and ser2net are used by the link tests (pty pairs, serial over TCP).

DEB_PACKAGES += socat ser2net
SERIAL_LIB := $(LIBDIR)/serial4pl.so
ALL += $(SERIAL_LIB)

$(SERIAL_LIB): c_ext/serial4pl.c | deps $(LIBDIR)
	$(CC) -std=c99 -O2 -Wall -Wextra -fPIC $(SWI_CXXFLAGS) $(LDSHARED) \
	    -o $@ $< -lutil

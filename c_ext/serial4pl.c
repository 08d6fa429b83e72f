/*  serial4pl: raw serial lines and pseudo-terminals for SWI-Prolog.

    SWI-Prolog has no termios of its own, and open/4 never opens a device
    read-write nor with O_NOCTTY.  This helper opens a tty (or a pty
    slave) once, O_RDWR | O_NOCTTY, sets it raw (default 9600 8N1, no
    flow control, no echo, no line discipline), flushes bytes that were
    queued before the open, and hands the descriptor to Prolog as two
    octet streams (input, output).  It also creates pty pairs for the
    simulated cell.

    Predicates (private, wrapped by prolog/links/link.pl):
        serial_open_(+Path, +Baud, +DataBits, +Parity, +StopBits, -In, -Out)
        pty_open_(+Baud, -In, -Out, -SlaveName, -SlaveFd)
        fd_close_(+Fd)
        serial_flush_input_(+Stream)

    A failed system call raises error(tskmstr(native(serial4pl, Call,
    Detail)), _) (native_error.h), Call the call (open, tcsetattr, fcntl,
    openpty, dup, close) and Detail "Culprit: strerror(errno)"; no memory
    for a stream is native(serial4pl, memory, _).  A missing device and a
    refused permission stay ISO errors (existence_error, permission_error).
*/
#define _GNU_SOURCE
#include <SWI-Stream.h>
#include <SWI-Prolog.h>
#include <errno.h>
#include <fcntl.h>
#include <pty.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "native_error.h"

#define LIBRARY "serial4pl"

static int
speed_of(int baud, speed_t *sp)
{ switch ( baud )
  { case 1200:   *sp = B1200;   return TRUE;
    case 2400:   *sp = B2400;   return TRUE;
    case 4800:   *sp = B4800;   return TRUE;
    case 9600:   *sp = B9600;   return TRUE;
    case 19200:  *sp = B19200;  return TRUE;
    case 38400:  *sp = B38400;  return TRUE;
    case 57600:  *sp = B57600;  return TRUE;
    case 115200: *sp = B115200; return TRUE;
    default:     return FALSE;
  }
}

static int
errno_error(const char *call, const char *culprit, int err)
{ return tskmstr_native_errno(LIBRARY, call, culprit, err);
}

/* Raw mode: the full set that stty ... raw -echo clocal cread -crtscts
   -ixon -ixoff -hupcl gives, plus character size, parity and stop bits. */
static int
set_raw(int fd, speed_t speed, int bits, int parity, int stop)
{ struct termios t;

  if ( tcgetattr(fd, &t) != 0 )
    return -1;
  cfmakeraw(&t);                        /* no echo, no ICRNL/ONLCR, no ISIG */
  t.c_iflag &= ~(IXON|IXOFF|IXANY|INPCK|ISTRIP);
  t.c_cflag &= ~(CSIZE|PARENB|PARODD|CSTOPB|CRTSCTS|HUPCL);
  t.c_cflag |= CLOCAL|CREAD;
  switch ( bits )
  { case 5: t.c_cflag |= CS5; break;
    case 6: t.c_cflag |= CS6; break;
    case 7: t.c_cflag |= CS7; break;
    default: t.c_cflag |= CS8; break;
  }
  if ( parity == 'e' ) t.c_cflag |= PARENB;
  if ( parity == 'o' ) t.c_cflag |= PARENB|PARODD;
  if ( stop == 2 ) t.c_cflag |= CSTOPB;
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  return tcsetattr(fd, TCSANOW, &t);
}

static int
unify_fd_streams(int fd, term_t in, term_t out)
{ int fd2 = dup(fd);
  IOSTREAM *si, *so;

  if ( fd2 < 0 )
  { int err = errno;
    close(fd);
    return errno_error("dup", NULL, err);
  }
  if ( !(si = Sfdopen(fd, "rb")) )
  { close(fd); close(fd2);
    return tskmstr_native_error(LIBRARY, "memory", "Sfdopen: no stream");
  }
  if ( !(so = Sfdopen(fd2, "wb")) )
  { Sclose(si); close(fd2);
    return tskmstr_native_error(LIBRARY, "memory", "Sfdopen: no stream");
  }
  si->encoding = ENC_OCTET;
  so->encoding = ENC_OCTET;
  if ( !PL_unify_stream(in, si) )
  { Sclose(si); Sclose(so);
    return FALSE;
  }
  if ( !PL_unify_stream(out, so) )
  { Sclose(so);
    return FALSE;
  }
  return TRUE;
}

static foreign_t
serial_open(term_t path, term_t baud, term_t bits, term_t parity,
            term_t stop, term_t in, term_t out)
{ char *p;
  int b, nb, ns, fd;
  atom_t pa;
  speed_t sp;
  int par;

  if ( !PL_get_file_name(path, &p, 0) ||
       !PL_get_integer_ex(baud, &b) ||
       !PL_get_integer_ex(bits, &nb) ||
       !PL_get_atom_ex(parity, &pa) ||
       !PL_get_integer_ex(stop, &ns) )
    return FALSE;
  if ( !speed_of(b, &sp) )
    return PL_domain_error("baud_rate", baud);
  if ( nb < 5 || nb > 8 )
    return PL_domain_error("data_bits", bits);
  if ( ns < 1 || ns > 2 )
    return PL_domain_error("stop_bits", stop);
  { const char *ps = PL_atom_chars(pa);
    if ( strcmp(ps, "none") == 0 ) par = 'n';
    else if ( strcmp(ps, "even") == 0 ) par = 'e';
    else if ( strcmp(ps, "odd") == 0 ) par = 'o';
    else return PL_domain_error("parity", parity);
  }

  /* O_NONBLOCK so that a modem line without carrier does not hang the
     open; cleared again once the line is set up. */
  if ( (fd = open(p, O_RDWR|O_NOCTTY|O_NONBLOCK|O_CLOEXEC)) < 0 )
  { int err = errno;
    if ( err == ENOENT )
      return PL_existence_error("serial_device", path);
    if ( err == EACCES )
      return PL_permission_error("open", "serial_device", path);
    return errno_error("open", p, err);
  }
  if ( isatty(fd) )
  { if ( set_raw(fd, sp, nb, par, ns) != 0 )
    { int err = errno;
      close(fd);
      return errno_error("tcsetattr", p, err);
    }
    tcflush(fd, TCIOFLUSH);             /* stale bytes from before the open */
  }
  { int fl = fcntl(fd, F_GETFL);
    if ( fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) < 0 )
    { int err = errno;
      close(fd);
      return errno_error("fcntl", p, err);
    }
  }
  return unify_fd_streams(fd, in, out);
}

/* A pty pair.  The master is the simulator's end (In, Out); the slave
   is set raw and kept open by the caller (SlaveFd), so that the master
   never reads EIO while no client has the slave open. */
static foreign_t
pty_open(term_t baud, term_t in, term_t out, term_t name, term_t slavefd)
{ int master, slave, b;
  char sname[256];
  speed_t sp;

  if ( !PL_get_integer_ex(baud, &b) )
    return FALSE;
  if ( !speed_of(b, &sp) )
    return PL_domain_error("baud_rate", baud);
  if ( openpty(&master, &slave, sname, NULL, NULL) != 0 )
    return errno_error("openpty", NULL, errno);
  fcntl(master, F_SETFD, FD_CLOEXEC);
  fcntl(slave, F_SETFD, FD_CLOEXEC);
  if ( set_raw(slave, sp, 8, 'n', 1) != 0 )
  { int err = errno;
    close(master); close(slave);
    return errno_error("tcsetattr", sname, err);
  }
  if ( !PL_unify_chars(name, PL_ATOM|REP_MB, (size_t)-1, sname) ||
       !PL_unify_integer(slavefd, slave) )
  { close(master); close(slave);
    return FALSE;
  }
  return unify_fd_streams(master, in, out);
}

static foreign_t
fd_close(term_t fdt)
{ int fd;

  if ( !PL_get_integer_ex(fdt, &fd) )
    return FALSE;
  if ( close(fd) != 0 )
  { int err = errno;
    char culprit[32];
    snprintf(culprit, sizeof culprit, "fd %d", fd);
    return errno_error("close", culprit, err);
  }
  return TRUE;
}

/* Discard what the kernel holds for the stream's tty (input side). */
static foreign_t
serial_flush_input(term_t st)
{ IOSTREAM *s;
  int fd;

  if ( !PL_get_stream(st, &s, SIO_INPUT) )
    return FALSE;
  fd = Sfileno(s);
  if ( fd >= 0 && isatty(fd) )
    tcflush(fd, TCIFLUSH);
  return PL_release_stream(s);
}

install_t
install_serial4pl(void)
{ PL_register_foreign("serial_open_", 7, serial_open, 0);
  PL_register_foreign("pty_open_", 5, pty_open, 0);
  PL_register_foreign("fd_close_", 1, fd_close, 0);
  PL_register_foreign("serial_flush_input_", 1, serial_flush_input, 0);
}

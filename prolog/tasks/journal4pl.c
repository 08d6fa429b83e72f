/*  journal4pl: durable appends for the task journal (prolog/tasks/journal.pl).

    journal_append_bytes(+File, +Bytes, -Result)
        Append Bytes (a string of code points < 256, i.e. UTF-8 already
        encoded) to File (created 0644 if missing), then fsync it (and
        its folder when the file was new).  Result is `ok`, or
        error(Errno, Kept) where Errno is the lower-case errno name
        (enospc, eio, erofs, eacces, ...) and Kept is `restored` (the
        file was truncated back to its length before the call, so it is
        exactly as it was) or `torn` (it could not be: the file may end
        in part of this record).
    journal_fsync_path(+Path, -Result)
        fsync a file or folder; Result as above (Kept is `restored`).

    A test hook: when the environment variable TSKMSTR_JOURNAL_FAIL_AFTER
    is set to N, a write fails with EIO after N bytes of the record have
    been written (N=0: before any), as a failing disk would; the
    journal tests use a real full tmpfs instead where they can mount
    one.
*/
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <SWI-Prolog.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#include <libgen.h>
#include <limits.h>

static const char *
errno_name(int e)
{ switch (e)
  { case ENOSPC: return "enospc";
    case EIO:    return "eio";
    case EROFS:  return "erofs";
    case EACCES: return "eacces";
    case EPERM:  return "eperm";
    case ENOENT: return "enoent";
    case EISDIR: return "eisdir";
    case EDQUOT: return "edquot";
    case EFBIG:  return "efbig";
    case ENOTDIR: return "enotdir";
    default:     return "eother";
  }
}

static int
unify_error(term_t result, int e, const char *kept)
{ functor_t f = PL_new_functor(PL_new_atom("error"), 2);
  return PL_unify_term(result, PL_FUNCTOR, f,
                         PL_CHARS, errno_name(e),
                         PL_CHARS, kept);
}

static int
fsync_path(const char *path)
{ int fd = open(path, O_RDONLY);
  if ( fd < 0 )
    return errno;
  int rc = fsync(fd);
  int e = (rc < 0 && errno != EINVAL) ? errno : 0;
  close(fd);
  return e;
}

static foreign_t
pl_journal_append_bytes(term_t file, term_t bytes, term_t result)
{ char *path;
  char *data;
  size_t len;

  if ( !PL_get_file_name(file, &path, 0) )
    return FALSE;
  if ( !PL_get_nchars(bytes, &len, &data,
                      CVT_ATOM|CVT_STRING|CVT_LIST|CVT_EXCEPTION) )
    return FALSE;

  size_t fail_after = (size_t)-1;
  const char *hook = getenv("TSKMSTR_JOURNAL_FAIL_AFTER");
  if ( hook && *hook )
    fail_after = (size_t)strtoul(hook, NULL, 10);

  struct stat st;
  int existed = (stat(path, &st) == 0);
  int fd = open(path, O_WRONLY|O_APPEND|O_CREAT, 0644);
  if ( fd < 0 )
    return unify_error(result, errno, "restored");
  off_t before = lseek(fd, 0, SEEK_END);
  if ( before < 0 )
  { int e = errno;
    close(fd);
    return unify_error(result, e, "restored");
  }

  size_t done = 0;
  int e = 0;
  while ( done < len )
  { size_t chunk = len - done;
    if ( fail_after != (size_t)-1 )
    { if ( done >= fail_after )
      { e = EIO;
        break;
      }
      if ( done + chunk > fail_after )
        chunk = fail_after - done;
    }
    ssize_t n = write(fd, data + done, chunk);
    if ( n < 0 )
    { if ( errno == EINTR )
        continue;
      e = errno;
      break;
    }
    done += (size_t)n;
  }
  if ( !e && fsync(fd) < 0 )
    e = errno;
  if ( e )
  { const char *kept = "torn";
    if ( ftruncate(fd, before) == 0 )
    { kept = "restored";
      (void)fsync(fd);
    }
    close(fd);
    if ( !existed && before == 0 && strcmp(kept, "restored") == 0 )
      unlink(path);
    return unify_error(result, e, kept);
  }
  if ( close(fd) < 0 )
    return unify_error(result, errno, "torn");
  if ( !existed )
  { char dirbuf[PATH_MAX];
    strncpy(dirbuf, path, sizeof dirbuf - 1);
    dirbuf[sizeof dirbuf - 1] = 0;
    int de = fsync_path(dirname(dirbuf));
    if ( de )
      return unify_error(result, de, "torn");
  }
  return PL_unify_atom_chars(result, "ok");
}

static foreign_t
pl_journal_fsync_path(term_t file, term_t result)
{ char *path;

  if ( !PL_get_file_name(file, &path, 0) )
    return FALSE;
  int e = fsync_path(path);
  if ( e )
    return unify_error(result, e, "restored");
  return PL_unify_atom_chars(result, "ok");
}

install_t
install_journal4pl(void)
{ PL_register_foreign("journal_append_bytes", 3,
                      (pl_function_t)pl_journal_append_bytes, 0);
  PL_register_foreign("journal_fsync_path", 2,
                      (pl_function_t)pl_journal_fsync_path, 0);
}

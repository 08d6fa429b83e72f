/*  native_error.h: the one error form of TSKMSTR's foreign libraries
    (C and C++; see doc/interfaces.md, "Native failures").

    Whatever goes wrong below a foreign predicate, other than a bad
    argument (those are ISO errors: type_error, domain_error, ...),
    reaches Prolog as

        error(tskmstr(native(Library, What, Detail)), _)

        Library  atom    the foreign library: kinematics4pl, serial4pl,
                         vision4pl, ...
        What     atom    what failed: the system call (open, tcsetattr,
                         fcntl, openpty, dup, close) or, from C++, one
                         of memory (std::bad_alloc), assertion (an Eigen
                         size or index check), exception (any other
                         std::exception), unknown (anything else
                         thrown); a library may add its own (vision4pl:
                         opencv)
        Detail   string  the words: strerror(errno) with the culprit, or
                         what() of the exception

    prolog/native.pl renders it (prolog:message//1).  C++ code normally
    does not call these directly: native_guard.hpp's guard() does.
*/
#ifndef TSKMSTR_NATIVE_ERROR_H
#define TSKMSTR_NATIVE_ERROR_H

#include <SWI-Prolog.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>

/* Raise the error above; returns FALSE (for `return tskmstr_native_error(
   ...)`), also when even the exception term cannot be built. */
static inline int
tskmstr_native_error(const char *library, const char *what,
                     const char *detail)
{ term_t ex = PL_new_term_ref();

  if ( ex &&
       PL_unify_term(ex,
                     PL_FUNCTOR_CHARS, "error", 2,
                       PL_FUNCTOR_CHARS, "tskmstr", 1,
                         PL_FUNCTOR_CHARS, "native", 3,
                           PL_CHARS, library,
                           PL_CHARS, what,
                           PL_UTF8_STRING, detail,
                       PL_VARIABLE) )
    return PL_raise_exception(ex);
  return FALSE;
}

/* A failed system call: What is the call, Detail "Culprit: strerror(err)"
   (just strerror(err) when culprit is NULL or empty). */
static inline int
tskmstr_native_errno(const char *library, const char *call,
                     const char *culprit, int err)
{ char detail[512];

  if ( culprit && culprit[0] )
    snprintf(detail, sizeof detail, "%s: %s", culprit, strerror(err));
  else
    snprintf(detail, sizeof detail, "%s", strerror(err));
  return tskmstr_native_error(library, call, detail);
}

#endif

/*  The words for a failure below a foreign predicate: the one error form
    of every TSKMSTR foreign library (c_ext/native_error.h).  Load it
    beside use_foreign_library/1.  See doc/interfaces.md, "Native
    failures".
*/
:- module(native, []).

/** <module> Native failures

Every foreign library of TSKMSTR (c_ext/kinematics4pl.cpp,
c_ext/serial4pl.c, vision/vision4pl.cpp) reports what went wrong below
its predicates, other than a bad argument, as

    error(tskmstr(native(Library, What, Detail)), _)

Library is the library's name (kinematics4pl, ...), What what failed (a
system call such as open or tcsetattr; or memory, assertion, exception,
unknown for C++; or a library's own word, such as opencv), Detail a
string.  This module gives it words through prolog:message//1; it
exports nothing.
*/

:- multifile prolog:message//1.

prolog:message(error(tskmstr(native(Library, What, Detail)), _)) -->
    native_message_(What, Library, Detail).

native_message_(memory, Library, _) -->
    !,
    [ '~w: out of memory'-[Library] ].
native_message_(assertion, Library, Detail) -->
    !,
    [ '~w: internal check failed (a bug, please report it): ~w'-
      [Library, Detail] ].
native_message_(exception, Library, Detail) -->
    !,
    [ '~w: ~w'-[Library, Detail] ].
native_message_(unknown, Library, Detail) -->
    !,
    [ '~w: ~w'-[Library, Detail] ].
native_message_(What, Library, Detail) -->
    [ '~w: ~w failed: ~w'-[Library, What, Detail] ].

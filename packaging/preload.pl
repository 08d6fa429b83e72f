/*  Loaded last into each saved state (packaging/install.mk): load now
    every library predicate the program refers to, as qsave_program/2's
    autoload(true) would, but without its side effect of saving the state
    with autoloading off.  The state then starts with its libraries in
    place and still autoloads, as the sources do, whatever only call/N
    reaches.
*/
:- use_module(library(prolog_autoload), [autoload_all/0]).
% autoload_all/0 turns the flag off and leaves it so: the saved value is
% the one the state starts with.
:- autoload_all,
   set_prolog_flag(autoload, true).

/*  Where TSKMSTR's files are, as file search path aliases:

        tskmstr(Spec)          Root/prolog/Spec     application modules
        tskmstr_foreign(Spec)  Root/build/lib/Spec  foreign libraries (make)
                               Root/lib/Spec        (installed)
        tskmstr_gen(Spec)      Root/build/gen/Spec  generated Prolog (make)
                               Root/gen/Spec        (installed)
        tskmstr_root(Spec)     Root/Spec            the checkout itself

    Root is the checkout this file was loaded from, or, in a saved state
    installed by `make install` (packaging/install.mk), the tree beside
    it: a state at PREFIX/bin/NAME has Root = PREFIX/lib/tskmstr.  Root
    is found when an alias is first used, not when the file is loaded, so
    a saved state looks for its files where it runs, not where it was
    built.

    Load this (`:- use_module(paths)` from prolog/, or a relative path)
    before using the aliases.  Nothing else in it.
*/
:- module(paths, []).

:- multifile user:file_search_path/2.
:- dynamic user:file_search_path/2.

% The checkout this file is loaded from (kept in a saved state too: a
% state that is not installed, such as build/bin/tskmstr, uses it).
:- dynamic source_root_/1.
:- prolog_load_context(directory, Dir),
   file_directory_name(Dir, Root),
   retractall(source_root_(_)),
   assertz(source_root_(Root)).

user:file_search_path(tskmstr, Dir) :-
    paths:root_(Root),
    atom_concat(Root, '/prolog', Dir).
user:file_search_path(tskmstr_root, Root) :-
    paths:root_(Root).
user:file_search_path(tskmstr_foreign, Dir) :-
    paths:root_(Root),
    (   atom_concat(Root, '/build/lib', Dir)
    ;   atom_concat(Root, '/lib', Dir)
    ).
user:file_search_path(tskmstr_gen, Dir) :-
    paths:root_(Root),
    (   atom_concat(Root, '/build/gen', Dir)
    ;   atom_concat(Root, '/gen', Dir)
    ).

% Found once per process (a global variable, which a saved state does not
% keep), so a state built in the checkout and installed elsewhere finds
% its installed tree.
root_(Root) :-
    (   nb_current(tskmstr_root, Root0)
    ->  Root = Root0
    ;   find_root_(Root0),
        nb_setval(tskmstr_root, Root0),
        Root = Root0
    ).

find_root_(Root) :-
    (   current_prolog_flag(saved_program, true),
        current_prolog_flag(resource_database, State),
        installed_root_(State, Root0)
    ->  Root = Root0
    ;   source_root_(Root)
    ).

% PREFIX/bin/NAME -> PREFIX/lib/tskmstr, if there is one (the state may
% be reached through a symbolic link: then the link's target counts).
installed_root_(State, Root) :-
    absolute_file_name(State, Abs),
    (   read_link(Abs, _, Target)
    ->  true
    ;   Target = Abs
    ),
    file_directory_name(Target, Bin),
    file_directory_name(Bin, Prefix),
    atom_concat(Prefix, '/lib/tskmstr', Root),
    exists_directory(Root).

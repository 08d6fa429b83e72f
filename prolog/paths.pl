/*  Where TSKMSTR's files are, as file search path aliases:

        tskmstr(Spec)          prolog/Spec        application modules
        tskmstr_foreign(Spec)  build/lib/Spec     foreign libraries (make)
        tskmstr_gen(Spec)      build/gen/Spec     generated Prolog (make)
        tskmstr_root(Spec)     Spec               the checkout itself

    Load this (`:- use_module(paths)` from prolog/, or a relative path)
    before using the aliases.  Nothing else in it.
*/
:- module(paths, []).

:- multifile user:file_search_path/2.
:- dynamic user:file_search_path/2.

:- prolog_load_context(directory, Dir),
   file_directory_name(Dir, Root),
   atom_concat(Root, '/build/lib', Lib),
   atom_concat(Root, '/build/gen', Gen),
   asserta(user:file_search_path(tskmstr, Dir)),
   asserta(user:file_search_path(tskmstr_root, Root)),
   asserta(user:file_search_path(tskmstr_foreign, Lib)),
   asserta(user:file_search_path(tskmstr_gen, Gen)).

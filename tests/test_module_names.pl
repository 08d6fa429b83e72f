/*  Module names equal file names (issue 12, 1: "Module names equal file
    names"): every Prolog file under prolog/, vision/ and tests/ that
    declares a module names it after its file (prolog/world/cell.pl is
    module cell), and no two module files share a name.  Each module
    file is loaded (importing nothing) and the module it defines is the
    one its declaration names, from that file; the launchers and
    scripts (a `:- initialization(_, main)` directive, which would run
    them) have their declaration read instead.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).

% module_file_(-File, -Name): a .pl file of the folders checked and the
% module its first term declares (files that declare none are left out:
% cell files, task files and other data, test files).
module_file_(File, Name) :-
    member(Dir, [prolog, vision, tests]),
    directory_member(Dir, File0, [ recursive(true), extensions([pl]) ]),
    absolute_file_name(File0, File),
    first_term_(File, Term),
    Term = (:- module(Name, _)).

first_term_(File, Term) :-
    catch(setup_call_cleanup(
              open(File, read, In),
              read_term(In, Term, [syntax_errors(quiet)]),
              close(In)),
          _, fail).

script_(File) :-
    read_file_to_string(File, Text, []),
    sub_string(Text, _, _, _, "\n:- initialization(main, main)").

module_files_(Pairs) :-
    findall(File-Name, module_file_(File, Name), Pairs0),
    msort(Pairs0, Pairs).

:- begin_tests(module_names).

test(the_folders_hold_module_files) :-
    module_files_(Pairs),
    length(Pairs, N),
    assertion(N >= 50),
    absolute_file_name('prolog/world/safety.pl', Safety),
    assertion(memberchk(Safety-safety, Pairs)).

test(module_name_is_the_file_name, Wrong == []) :-
    module_files_(Pairs),
    findall(F-Name, ( member(F-Name, Pairs),
                      file_base_name(F, Base),
                      file_name_extension(Stem, pl, Base),
                      Stem \== Name ),
            Wrong).

test(no_two_module_files_share_a_name, Shared == []) :-
    module_files_(Pairs),
    findall(Name-[F1, F2],
            ( member(F1-Name, Pairs), member(F2-Name, Pairs), F1 @< F2 ),
            Shared).

% Loaded, each file defines the module it declares (a declaration that
% is not the file's first term, or a file loaded under another name,
% would show here).
test(each_module_file_defines_its_module, Wrong == []) :-
    module_files_(Pairs),
    exclude([F-_]>>script_(F), Pairs, Loadable),
    assertion(Loadable \== []),
    findall(F-Name-Got,
            ( member(F-Name, Loadable),
              use_module(F, []),
              (   module_property(Name, file(F))
              ->  fail
              ;   module_property(Got, file(F))
              ->  true
              ;   Got = none
              )
            ),
            Wrong).

:- end_tests(module_names).

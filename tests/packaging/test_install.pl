/*  The installed commands (packaging/install.mk): `make install` into a
    temporary PREFIX, then tskmstr and visys run from there (from another
    working directory, finding their foreign libraries and data under
    PREFIX/lib/tskmstr), behave as the sources do: the same templates, the
    same features, and the dialogues of tests/dialogues/ give the same
    transcript, controller bytes included, as `swipl prolog/tskmstr.pl`.
    --help matches README and the man pages; `make uninstall` removes
    everything install put there.
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module('../../vision/vision').

:- dynamic prefix_/1.

% make with the checkout's Makefile, outside any make that runs the suite
% (its jobserver descriptors are not ours).
make_(Args) :-
    append(['-u', 'MAKEFLAGS', '-u', 'MFLAGS', '-u', 'MAKELEVEL',
            make, '-s', '--no-print-directory'], Args, All),
    process_create(path(env), All,
                   [stdout(pipe(O)), stderr(pipe(E)), process(Pid)]),
    read_string(O, _, Out), read_string(E, _, Err),
    close(O), close(E),
    process_wait(Pid, Status),
    (   Status == exit(0)
    ->  true
    ;   format(user_error, "make ~w: ~w~n~s~s~n", [Args, Status, Out, Err]),
        fail
    ).

install_ :-
    tmp_file(prefix, P),
    make_directory(P),
    atom_concat('PREFIX=', P, Arg),
    make_([install, Arg]),
    assertz(prefix_(P)).

remove_ :-
    forall(retract(prefix_(P)),
           catch(delete_directory_and_contents(P), _, true)).

installed_(Rel, Path) :-
    prefix_(P),
    directory_file_path(P, Rel, Path).

% Run Exe with Args in Dir, Input on standard input.
run_(Exe, Args, Dir, Env, Input, Out, Err, Status) :-
    process_create(Exe, Args,
                   [ cwd(Dir), environment(Env),
                     stdin(pipe(In)), stdout(pipe(O)), stderr(pipe(E)),
                     process(Pid) ]),
    format(In, "~s", [Input]),
    close(In),
    read_string(O, _, Out), read_string(E, _, Err),
    close(O), close(E),
    process_wait(Pid, Status).

root_(Root) :-
    working_directory(Root0, Root0),
    atom_concat(Root, '/', Root0).

% The pseudo-terminals differ from run to run; nothing else may.
normalise_pty_(S0, S) :-
    split_string(S0, "\n", "", Lines0),
    maplist(pty_line_, Lines0, Lines),
    atomic_list_concat(Lines, '\n', A),
    atom_string(A, S).

pty_line_(L0, L) :-
    (   sub_string(L0, B, _, _, "/dev/pts/")
    ->  sub_string(L0, 0, B, _, Pre),
        string_concat(Pre, "/dev/pts/N", L)
    ;   L = L0
    ).

% A dialogue script from the installed command and from the sources.
dialogue_(Script, Installed, Source) :-
    root_(Root),
    installed_('bin/tskmstr', Bin),
    tmp_file(journal, J1),
    tmp_file(journal, J2),
    run_(Bin, ['--batch', Script, '--journal', J1], Root, [], "",
         I0, _, S1),
    run_(path(swipl), ['prolog/tskmstr.pl', '--batch', Script,
                       '--journal', J2], Root, [], "", S0, _, S2),
    maplist([F]>>catch(delete_file(F), _, true), [J1, J2]),
    assertion(S1 == S2),
    normalise_pty_(I0, Installed),
    normalise_pty_(S0, Source).

% The long options of a --help text.
help_options_(Help, Options) :-
    split_string(Help, "\n", " ", Lines),
    findall(O, ( member(L, Lines),
                 sub_string(L, B, _, _, "--"),
                 ( B =:= 0 ; sub_string(L, 0, B, _, "-h, ") ),
                 sub_string(L, B, _, 0, Rest),
                 split_string(Rest, " =", "", [O|_]) ),
            Options).

has_(Text, Sub) :- sub_string(Text, _, _, _, Sub).

% An option as README and the man page spell it: dashes, not underscores.
dashed_(O, D) :-
    split_string(O, "_", "", Parts),
    atomic_list_concat(Parts, '-', A),
    atom_string(A, D).

% "--batch" as a man page writes it: \-\-batch
man_form_(O, M) :-
    split_string(O, "-", "", Parts),
    atomic_list_concat(Parts, '\\-', A),
    atom_string(A, M).

:- begin_tests(install, [setup(install_), cleanup(remove_)]).

test(files_in_place) :-
    forall(member(F, ['bin/tskmstr', 'bin/visys',
                      'lib/tskmstr/lib/kinematics4pl.so',
                      'lib/tskmstr/lib/serial4pl.so',
                      'lib/tskmstr/lib/vision4pl.so',
                      'lib/tskmstr/lib/journal4pl.so',
                      'lib/tskmstr/gen/tskmstr_parser.pl',
                      'lib/tskmstr/prolog/robots/excalibur.pl',
                      'lib/tskmstr/prolog/cells/demo.pl',
                      'lib/tskmstr/prolog/sim/sim.pl',
                      'lib/tskmstr/vision/shapes/demo.shapes',
                      'lib/tskmstr/vision/visys.pl',
                      'share/man/man1/tskmstr.1',
                      'share/man/man1/visys.1']),
           ( installed_(F, P),
             assertion(exists_file(P)) )),
    installed_('bin/tskmstr', Bin),
    assertion(access_file(Bin, execute)).

test(tskmstr_help_matches_readme_and_man) :-
    installed_('bin/tskmstr', Bin),
    run_(Bin, ['--help'], '/', [], "", Out, Err, Status),
    assertion(Status == exit(0)),
    string_concat(Out, Err, Help),        % argv_usage/1 prints on stderr
    help_options_(Help, Options),
    assertion(subset(["--batch", "--cell", "--robot", "--vision",
                      "--tasks", "--templates", "--journal", "--recover"],
                     Options)),
    read_file_to_string('README.md', Readme, []),
    read_file_to_string('packaging/tskmstr.1', Man, []),
    forall(member(O, Options),
           ( dashed_(O, D),              % --no_view is typed --no-view
             assertion(has_(Readme, D)),
             man_form_(D, M),
             assertion(has_(Man, M)) )).

test(visys_help_matches_man) :-
    installed_('bin/visys', Bin),
    run_(Bin, ['--help'], '/', [], "", Out, Err, _),
    string_concat(Out, Err, Help),
    help_options_(Help, Options),
    assertion(memberchk("--threshold", Options)),
    read_file_to_string('packaging/visys.1', Man, []),
    forall(member(O, Options),
           ( man_form_(O, M),
             assertion(has_(Man, M)) )).

% Run from / : the libraries come from PREFIX/lib/tskmstr/lib, not from
% the checkout the state was built in.
test(foreign_libraries_from_the_prefix) :-
    installed_('bin/tskmstr', Bin),
    installed_('lib/tskmstr/lib/kinematics4pl.so', Kin),
    run_(Bin, ['--templates'], '/', ['LD_DEBUG'=files],
         "find the plate.\n", Out, Err, Status),
    assertion(Status == exit(0)),
    assertion(Out == "com(v(find,[]),nil,f(plate,[]),nil).\n"),
    assertion(has_(Err, Kin)),
    assertion(\+ has_(Err, "build/lib/kinematics4pl.so")).

% A library predicate reached only through call/N is autoloaded in the
% state as it is from the sources (qsave_program/2 would otherwise save
% the state with autoloading off).
test(state_autoloads_like_the_sources, [Status == exit(0)]) :-
    installed_('bin/tskmstr', Bin),
    run_(path(swipl),
         ['-x', Bin, '-g',
          'current_prolog_flag(autoload, true), \c
           call(partition, [X]>>(X > 1), [1, 2], I, _), I == [2], halt(0)',
          '--'],
         '/', [], "", _, _, Status).

test(templates_as_from_source) :-
    installed_('bin/tskmstr', Bin),
    root_(Root),
    Input = "move the disk up 10 inches.\nfoo bar.\nfind the plate.\n",
    run_(Bin, ['--templates'], '/', [], Input, O1, E1, S1),
    run_(path(swipl), ['prolog/tskmstr.pl', '--templates'], Root, [],
         Input, O2, E2, S2),
    assertion(S1-O1-E1 == S2-O2-E2),
    assertion(S1 == exit(1)).

test(visys_features_as_from_source,
     [ setup(( tmp_file(frame, D), make_directory(D) )),
       cleanup(delete_directory_and_contents(D)) ]) :-
    directory_file_path(D, 'f.pgm', F),
    vision_render(512, 128, [circle(100, 64, 30), hole(circle(115, 64, 5)),
                             rect(300, 60, 80, 30, 20)], F),
    installed_('bin/visys', Bin),
    root_(Root),
    run_(Bin, [features, F, '--scale=1.25'], '/', [], "", O1, _, S1),
    run_(path(swipl), ['vision/visys.pl', features, F, '--scale=1.25'],
         Root, [], "", O2, _, S2),
    assertion(S1 == exit(0)),
    assertion(S1-O1 == S2-O2),
    assertion(has_(O1, "\"holes\"")).

test(executable_dialogue_as_from_source) :-
    dialogue_('tests/dialogues/executable.txt', Installed, Source),
    assertion(has_(Installed, "MOVETO")),
    assertion(Installed == Source).

test(teach_dialogue_as_from_source) :-
    dialogue_('tests/dialogues/teach.txt', Installed, Source),
    assertion(has_(Installed, "Teach Interface 1")),
    assertion(has_(Installed, "MOVETO")),
    assertion(Installed == Source).

test(uninstall_removes_what_install_put) :-
    prefix_(P),
    atom_concat('PREFIX=', P, Arg),
    make_([uninstall, Arg]),
    forall(member(F, ['bin/tskmstr', 'bin/visys', 'share/man/man1/tskmstr.1',
                      'share/man/man1/visys.1']),
           ( installed_(F, Path),
             assertion(\+ exists_file(Path)) )),
    installed_('lib/tskmstr', Pkg),
    assertion(\+ exists_directory(Pkg)).

:- end_tests(install).

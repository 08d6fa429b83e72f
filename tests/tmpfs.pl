/*  A small tmpfs for the full-disk tests and fuzzing of issue 17 (the
    tests run as root; where mount is refused the callers fall back or
    skip, and say so).
*/
:- module(tmpfs, [tmpfs_mount/2, tmpfs_unmount/1, tmpfs_fill/1]).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(apply)).

%!  tmpfs_mount(+Size, -Dir) is semidet.
%
%   A tmpfs of Size (`64k`, `1m`) mounted on a new folder Dir; fails
%   (leaving nothing) when it cannot be mounted.

tmpfs_mount(Size, Dir) :-
    tmp_file(tmpfs, Dir),
    make_directory(Dir),
    format(atom(Opt), 'size=~w', [Size]),
    (   catch(( process_create(path(mount),
                               ['-t', tmpfs, '-o', Opt, tmpfs, Dir],
                               [stdout(null), stderr(null), process(P)]),
                process_wait(P, exit(0)) ), _, fail)
    ->  true
    ;   delete_directory(Dir),
        fail
    ).

%!  tmpfs_unmount(+Dir) is det.
%
%   Unmount Dir (whatever is still in it goes) and remove the folder.

tmpfs_unmount(Dir) :-
    catch(( process_create(path(umount), [Dir],
                           [stdout(null), stderr(null), process(P)]),
            process_wait(P, _) ), _, true),
    catch(delete_directory_and_contents(Dir), _, true).

%!  tmpfs_fill(+Dir) is det.
%
%   Fill the file system of Dir to the last byte (the file Dir/filler).

tmpfs_fill(Dir) :-
    format(atom(F), '~w/filler', [Dir]),
    length(Cs, 4096),
    maplist(=(0'x), Cs),
    string_codes(Block, Cs),
    catch(setup_call_cleanup(open(F, write, S, [type(binary)]),
                             forall(between(1, 1000000, _), write(S, Block)),
                             close(S, [force(true)])),
          _, true),
    % the last bytes one at a time (an unbuffered put may fail, not raise)
    ignore(catch(setup_call_cleanup(open(F, append, S2, [type(binary)]),
                                    forall(between(1, 4096, _),
                                           ( put_byte(S2, 0'x),
                                             flush_output(S2) )),
                                    close(S2, [force(true)])),
                 _, true)).

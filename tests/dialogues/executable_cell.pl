/*  The cell of the executable dialogue (tests/dialogues/executable.txt):
    the demo cell with camera 2 straight over the disk.  In
    prolog/cells/demo.pl the disk lies across the edge of camera 2's
    image (its centre 19 pixels from the edge, its radius 32 pixels), so
    the station sees a cut blob it cannot identify.  Written as a cell
    file, since the simulator and the station read cell files.
*/
:- module(executable_cell,
          [ executable_cell_file/1,    % -File
            write_executable_cell/1    % +File
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module('../../prolog/paths').

%!  executable_cell_file(-File) is det.
%
%   A temporary cell file (deleted when the process ends): see
%   write_executable_cell/1.

executable_cell_file(File) :-
    tmp_file_stream(File, Out, [extension(pl)]),
    close(Out),
    write_executable_cell(File).

%!  write_executable_cell(+File) is det.
%
%   Write prolog/cells/demo.pl with camera 2 at
%   xyzrpy(431.8, 0, 1200, 0, 0, 180), above the disk, to File.  From
%   the shell: swipl tests/dialogues/executable_cell.pl FILE

write_executable_cell(File) :-
    absolute_file_name(tskmstr(cells/demo), Demo,
                       [file_type(prolog), access(read)]),
    read_file_to_terms(Demo, Terms0, []),
    maplist(over_disk_, Terms0, Terms),
    setup_call_cleanup(
        open(File, write, Out),
        forall(member(T, Terms), portray_clause(Out, T)),
        close(Out)).

over_disk_(camera(2, Props0), camera(2, Props)) :-
    !,
    once(select(pose(_), Props0, pose(xyzrpy(431.8, 0, 1200, 0, 0, 180)),
                Props)).
over_disk_(T, T).

/*  What a REPL process leaves behind (issue 17): the simulated cell's
    camera-frame folders, and the exit status of a batch run.

    The launcher's frame folders are tmp_file/2 names,
    `TMP/swipl_tskmstr_frames_PID_N`: the process that made one is in
    its name.  At every exit (the end of input, `exit`, halt, SIGTERM,
    SIGHUP) this process's folders are removed; a process that was
    killed (kill -9, a crash) cannot, so at the start the folders of
    processes that no longer run are swept.
*/
:- module(lifetime,
          [ lifetime_sweep_frames/1,   % -Removed
            lifetime_remove_own_frames/0,
            lifetime_frames_of/2,      % +Pid, -Dirs
            lifetime_on_terminate/0,
            lifetime_error_count/1,    % -N
            lifetime_count_error/0
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).

%!  lifetime_sweep_frames(-Removed) is det.
%
%   Remove the frame folders of processes that are no longer running;
%   Removed lists them.

lifetime_sweep_frames(Removed) :-
    frames_pattern_('*', Pattern),
    expand_file_name(Pattern, Dirs),
    include(dead_owner_, Dirs, Removed),
    forall(member(D, Removed),
           catch(delete_directory_and_contents(D), _, true)).

dead_owner_(Dir) :-
    exists_directory(Dir),
    file_base_name(Dir, Base),
    atomic_list_concat(Parts, '_', Base),
    append(_, [PidA, _], Parts),
    atom_number(PidA, Pid),
    integer(Pid),
    format(atom(Proc), '/proc/~d', [Pid]),
    \+ exists_directory(Proc).

%!  lifetime_remove_own_frames is det.
%
%   Remove this process's frame folders (at halt).

lifetime_remove_own_frames :-
    current_prolog_flag(pid, Pid),
    lifetime_frames_of(Pid, Dirs),
    forall(member(D, Dirs),
           catch(delete_directory_and_contents(D), _, true)).

%!  lifetime_frames_of(+Pid, -Dirs) is det.
%
%   The frame folders process Pid made.

lifetime_frames_of(Pid, Dirs) :-
    frames_pattern_(Pid, Pattern),
    expand_file_name(Pattern, Dirs0),
    include(exists_directory, Dirs0, Dirs).

frames_pattern_(Pid, Pattern) :-
    tmp_file(probe, Probe),
    file_directory_name(Probe, Tmp),
    format(atom(Pattern), '~w/swipl_tskmstr_frames_~w_*', [Tmp, Pid]).

%!  lifetime_on_terminate is det.
%
%   SIGTERM and SIGHUP end the process through halt/1 (status 143 and
%   129), so the at_halt/1 hooks run: the frame folders and the journal
%   lock are removed.

lifetime_on_terminate :-
    on_signal(term, _, lifetime:terminate_),
    on_signal(hup, _, lifetime:terminate_).

terminate_(term) :-
    halt(143).
terminate_(hup) :-
    halt(129).

%!  lifetime_count_error is det.
%!  lifetime_error_count(-N) is det.
%
%   The errors reported in this process (dialogue_message/3 with kind
%   error counts each): a --batch run exits 1 when there was any.

lifetime_count_error :-
    flag(tskmstr_errors, N, N + 1).

lifetime_error_count(N) :-
    flag(tskmstr_errors, N, N).

/*  The task journal (prolog/tasks/journal.pl, issue 17): self-checking
    records, a torn tail dropped and reported while every complete entry
    is kept, a full disk (a real tmpfs, mounted here when the tests run
    as root; else the TSKMSTR_JOURNAL_FAIL_AFTER hook of journal4pl.c),
    a read-only file system, broken files moved aside, nothing appended
    to a torn file, and sessions that never touch each other's entries.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(library(process)).
:- use_module('../../prolog/tasks/journal').
:- use_module('../../prolog/tasks/task_file').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../tmpfs').

task(N, task(com(v(lift, []), nil, f(P, [loc(of, P, [])]), nil),
             [com(v(open, []), nil, f(gripper, [loc(of, gripper, [])]),
                  nil)], [])) :-
    format(atom(P), 'part~d', [N]).

% A task of 60 steps (a record of about 6 KB: more than a page).
big_task(task(com(v(stack, []), nil, f(plate, []), nil), Body, [])) :-
    length(Body, 60),
    maplist(=(com(v(open, []), nil, f(gripper, [loc(of, gripper, [])]),
                  nil)), Body).

fresh_dir(Dir) :-
    tmp_file(jtest, Dir),
    make_directory(Dir).

rm(Dir) :-
    catch(delete_directory_and_contents(Dir), _, true).

payload(N, Text) :-
    task(N, T),
    with_output_to(string(Text), task_file_write_tasks(current_output, [T])).

:- begin_tests(tasks_journal).

test(record_round_trip) :-
    payload(1, P1), payload(2, P2),
    journal_record(P1, R1), journal_record(P2, R2),
    string_concat(R1, R2, Bytes),
    journal_scan_bytes(Bytes, Ps, Dropped),
    assertion(Ps == [P1, P2]),
    assertion(Dropped == []).

test(record_holds_non_ascii_text_as_utf8) :-
    journal_record("x \u00b0 y\n", R),
    journal_scan_bytes(R, Ps, []),
    assertion(Ps == ["x \u00b0 y\n"]).

% Two complete records and the third cut at every byte: both complete
% ones are kept, the cut one is dropped and reported at its offset.
test(torn_tail_at_every_byte_drops_only_the_tail) :-
    payload(1, P1), payload(2, P2), payload(3, P3),
    journal_record(P1, R1), journal_record(P2, R2), journal_record(P3, R3),
    atomics_to_string([R1, R2], Good),
    string_length(Good, GL),
    string_length(R3, L3),
    Last is L3 - 1,
    forall(between(1, Last, Cut),
           ( sub_string(R3, 0, Cut, _, Part),
             string_concat(Good, Part, Bytes),
             journal_scan_bytes(Bytes, Ps, Dropped),
             assertion(Ps == [P1, P2]),
             assertion(Dropped == [dropped(GL, Cut)])
           )).

% A corrupted byte inside a record: that record is dropped, the ones
% after it are still taken.
test(corrupt_record_in_the_middle_others_kept) :-
    payload(1, P1), payload(2, P2), payload(3, P3),
    journal_record(P1, R1), journal_record(P2, R2), journal_record(P3, R3),
    string_length(R1, L1),
    sub_string(R2, 0, 60, _, A), sub_string(R2, 61, _, 0, B),
    atomics_to_string([R1, A, "#", B, R3], Bytes),
    journal_scan_bytes(Bytes, Ps, Dropped),
    assertion(Ps == [P1, P3]),
    string_length(R2, L2),
    assertion(Dropped == [dropped(L1, L2)]).

test(append_writes_a_record_and_close_keeps_entries,
     [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    journal_open(D, J),
    task(1, T),
    journal_append(J, T, R),
    assertion(R == ok),
    journal_own_files(J, [F]),
    journal_scan_file(F, [P], []),
    payload(1, P0),
    assertion(P == P0),
    journal_close(J),
    assertion(exists_file(F)),
    journal_open(D, J2),
    journal_orphans(J2, [orphan(_, [segment(F, [P], [])])], []),
    journal_close(J2).

test(close_without_entries_leaves_nothing,
     [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    journal_open(D, J),
    journal_close(J),
    directory_files(D, Fs),
    assertion(subtract(Fs, ['.', '..'], [])).

% A running session's entries are never an orphan; a dead one's are.
test(running_sessions_are_not_orphans,
     [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    journal_open(D, A), journal_open(D, B),
    task(1, T1), task(2, T2),
    journal_append(A, T1, ok), journal_append(B, T2, ok),
    journal_orphans(A, OA, []),
    assertion(OA == []),
    journal_clear(B),
    journal_own_files(B, FB),
    assertion(FB == []),
    journal_own_files(A, [_]),
    journal_close(A),
    journal_orphans(B, [orphan(_, [segment(_, [P], [])])], []),
    payload(1, P1),
    assertion(P == P1),
    journal_close(B).

% A file that holds no complete record is moved aside, not loaded and
% not appended to.
test(unreadable_file_moved_aside, [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    format(atom(F), '~w/s1-1.1.jnl', [D]),
    setup_call_cleanup(open(F, write, S), format(S, "garbage~n", []),
                       close(S)),
    journal_open(D, J),
    journal_orphans(J, Os, Broken),
    assertion(Os == []),
    Broken = [broken(F, New, no_complete_record)],
    assertion(\+ exists_file(F)),
    assertion(exists_file(New)),
    assertion(sub_atom(New, _, _, _, '.broken-')),
    journal_close(J).

% The session's own last file has a torn tail: the next entry goes to a
% new file, the torn one is left as it is.
test(nothing_appended_to_a_torn_file, [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    journal_open(D, J),
    task(1, T1), task(2, T2),
    journal_append(J, T1, ok),
    journal_own_files(J, [F1]),
    size_file(F1, Size1),
    setup_call_cleanup(open(F1, append, S), format(S, "%% tskmstr-jour", []),
                       close(S)),
    size_file(F1, Size2),
    journal_append(J, T2, ok),
    journal_own_files(J, [F1, F2]),
    assertion(size_file(F1, Size2)),
    assertion(Size2 > Size1),
    journal_scan_file(F2, [P2], []),
    payload(2, P2e),
    assertion(P2 == P2e),
    journal_close(J).

% The full disk, for real when a tmpfs can be mounted: the append says
% enospc, the file is exactly as it was, the entries before are whole,
% and once space is free the next entry is written.
test(full_disk_tmpfs_keeps_the_file_whole,
     [condition(tmpfs_mount('64k', M)), cleanup(tmpfs_unmount(M))]) :-
    format(atom(D), '~w/journal', [M]),
    journal_open(D, J),
    task(1, T1), big_task(T2), task(3, T3),
    journal_append(J, T1, ok),
    journal_own_files(J, [F]),
    read_file_to_string(F, Before, [encoding(octet)]),
    tmpfs_fill(M),
    journal_append(J, T2, R),
    assertion(R = error(tskmstr(journal_write(_, enospc, restored)), _)),
    read_file_to_string(F, After, [encoding(octet)]),
    assertion(After == Before),
    format(atom(Filler), '~w/filler', [M]),
    delete_file(Filler),
    journal_append(J, T3, ok),
    journal_own_files(J, Fs),
    findall(P, ( member(F1, Fs), journal_scan_file(F1, Ps, []),
                 member(P, Ps) ), All),
    payload(1, P1), payload(3, P3),
    assertion(All == [P1, P3]),
    journal_close(J).

% A read-only file system: no journal can be opened there (the launcher
% then runs without one and says so, test_repl_journal.pl).
test(read_only_file_system_refuses_the_journal,
     [condition(tmpfs_mount('64k', M)), cleanup(tmpfs_unmount(M)),
      error(_)]) :-
    process_create(path(mount), ['-o', 'remount,ro', M], [process(P)]),
    process_wait(P, exit(0)),
    format(atom(D), '~w/journal', [M]),
    journal_open(D, _).

% The hook of journal4pl.c: a write that fails after 10 bytes (EIO) is
% truncated back.
test(failing_write_hook_truncates_back,
     [setup(fresh_dir(D)),
      cleanup((rm(D), unsetenv('TSKMSTR_JOURNAL_FAIL_AFTER')))]) :-
    journal_open(D, J),
    task(1, T1), task(2, T2),
    journal_append(J, T1, ok),
    journal_own_files(J, [F]),
    size_file(F, S0),
    setenv('TSKMSTR_JOURNAL_FAIL_AFTER', 10),
    journal_append(J, T2, R),
    unsetenv('TSKMSTR_JOURNAL_FAIL_AFTER'),
    assertion(R = error(tskmstr(journal_write(F, eio, restored)), _)),
    assertion(size_file(F, S0)),
    journal_close(J).

test(adopt_makes_an_orphan_own, [setup(fresh_dir(D)), cleanup(rm(D))]) :-
    journal_open(D, A),
    task(1, T1),
    journal_append(A, T1, ok),
    journal_close(A),
    journal_open(D, B),
    journal_orphans(B, [O], []),
    journal_adopt(B, O),
    journal_orphans(B, [], []),
    journal_own_files(B, [F]),
    journal_scan_file(F, [_], []),
    journal_clear(B),
    journal_own_files(B, []),
    journal_close(B),
    directory_files(D, Fs),
    assertion(subtract(Fs, ['.', '..'], [])).

test(journal_folder_that_is_a_file_refused,
     [setup(tmp_file(jf, F)), cleanup(catch(delete_file(F), _, true)),
      error(type_error(journal_folder, _))]) :-
    setup_call_cleanup(open(F, write, S), true, close(S)),
    journal_open(F, _).

:- end_tests(tasks_journal).

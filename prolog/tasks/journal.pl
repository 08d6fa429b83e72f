/*  The task journal (issue 9, issue 17): every task is written to disk
    the moment it is taught, so that nothing taught is lost when the
    session dies before `save`.

    A journal is a folder.  Each session has its own files in it:

        ID.lock        held locked (open/4's lock(exclusive)) while the
                       session runs; removed when it ends
        ID.N.jnl       its entries, N = 1, 2, ... (a new file is begun
                       when the last one has a torn tail: nothing is
                       ever appended to a broken file)

    ID is `s<pid>-<milliseconds>-<k>` (k counts the journals this process
    opened).  Each entry is a self-checking record

        %% tskmstr-journal 1 LENGTH SHA1
        PAYLOAD                   LENGTH bytes of UTF-8: one task clause
        %% end SHA1               as task_file_write_tasks/2 writes it

    appended with one write, then fsync'ed (journal4pl.c), so a file is
    also a readable (and consultable) task file.  A record whose length,
    end line or checksum does not match is torn: reading takes every
    complete record and reports each torn piece with its byte offset.
*/
:- module(journal,
          [ journal_open/2,            % +Dir, -Journal
            journal_close/1,           % +Journal
            journal_dir/2,             % +Journal, -Dir
            journal_append/3,          % +Journal, +Task, -Result
            journal_clear/1,           % +Journal
            journal_own_files/2,       % +Journal, -Files
            journal_orphans/3,         % +Journal, -Orphans, -Broken
            journal_adopt/2,           % +Journal, +Orphan
            journal_scan_file/3,       % +File, -Payloads, -Dropped
            journal_record/2,          % +Payload, -Bytes
            journal_scan_bytes/3,      % +Bytes, -Payloads, -Dropped
            journal_move_aside/2       % +File, -NewFile
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module(library(sha)).
:- use_module(library(utf8)).
:- use_module('../paths').
:- use_module(task_file, [task_file_write_tasks/2]).

:- use_foreign_library(tskmstr_foreign(journal4pl)).

/** <module> The task journal: a folder, one set of files per session

Journal is `journal(Dir, Id)`.  The one process-wide fact is
open_journal_/3, the journals this process holds open (a lock held by
this process cannot be tested from this process: fcntl locks never
conflict with their own process).

An orphan is `orphan(Id, Segments)`, the files of a session that is no
longer running (its lock file is gone or not locked), Segments a list
of `segment(File, Payloads, Dropped)` in order, Payloads the complete
records' texts, Dropped a list of `dropped(Offset, Bytes)`.
*/

:- dynamic open_journal_/3.                % Dir, Id, LockStream

%!  journal_open(+Dir, -Journal) is det.
%
%   A new session journal in Dir (made when missing), its lock held.
%
%   @error the file system's error when Dir or the lock cannot be made.

journal_open(Dir0, journal(Dir, Id)) :-
    must_be(atom, Dir0),
    absolute_file_name(Dir0, Dir),
    (   exists_file(Dir)
    ->  type_error(journal_folder, Dir)
    ;   true
    ),
    make_directory_path(Dir),
    current_prolog_flag(pid, Pid),
    get_time(T),
    Ms is round(T * 1000),
    flag(journal_opened_, K, K + 1),
    format(atom(Id), 's~w-~w-~d', [Pid, Ms, K]),
    lock_file_(Dir, Id, Lock),
    open(Lock, write, S, [lock(exclusive), wait(false)]),
    format(S, "~w~n", [Pid]),
    flush_output(S),
    assertz(open_journal_(Dir, Id, S)).

%!  journal_dir(+Journal, -Dir) is det.

journal_dir(journal(Dir, _), Dir).

%!  journal_close(+Journal) is det.
%
%   The session ends: its lock is released and removed, and its entry
%   files are removed when they hold no entries.  Files with entries
%   stay: their tasks were never saved, and the next session offers
%   them.

journal_close(journal(Dir, Id)) :-
    (   retract(open_journal_(Dir, Id, S))
    ->  catch(close(S, [force(true)]), _, true)
    ;   true
    ),
    lock_file_(Dir, Id, Lock),
    catch(delete_file(Lock), _, true),
    journal_own_files(journal(Dir, Id), Files),
    forall(( member(F, Files),
             journal_scan_file(F, [], _) ),
           catch(delete_file(F), _, true)).

%!  journal_append(+Journal, +Task, -Result) is det.
%
%   Append Task as one record and sync it.  Result is `ok` or
%   error(tskmstr(journal_write(File, Errno, Kept)), _), Kept `restored`
%   (the file is as it was) or `torn`; never an exception.

journal_append(J, Task, Result) :-
    catch(append_(J, Task, Result), E, Result = E).

append_(J, Task, Result) :-
    with_output_to(string(Text),
                   task_file_write_tasks(current_output, [Task])),
    journal_record(Text, Bytes),
    writable_segment_(J, File),
    journal_append_bytes(File, Bytes, R),
    (   R == ok
    ->  Result = ok
    ;   R = error(Errno, Kept),
        Result = error(tskmstr(journal_write(File, Errno, Kept)), _)
    ).

% The last own segment, unless it has a torn tail (or cannot be read):
% then the next one.  Nothing is appended to a broken file.
writable_segment_(journal(Dir, Id), File) :-
    own_segments_(Dir, Id, Numbered),
    (   last(Numbered, N-Last)
    ->  (   catch(journal_scan_file(Last, _, []), _, fail)
        ->  File = Last
        ;   N1 is N + 1,
            segment_file_(Dir, Id, N1, File)
        )
    ;   segment_file_(Dir, Id, 1, File)
    ).

%!  journal_clear(+Journal) is det.
%
%   After a `save`: remove this session's entry files (only its own;
%   other sessions' files are never touched).

journal_clear(J) :-
    journal_own_files(J, Files),
    forall(member(F, Files), catch(delete_file(F), _, true)).

%!  journal_own_files(+Journal, -Files) is det.
%
%   The session's entry files, in order.

journal_own_files(journal(Dir, Id), Files) :-
    own_segments_(Dir, Id, Numbered),
    pairs_values(Numbered, Files).

own_segments_(Dir, Id, Sorted) :-
    format(atom(Pattern), '~w/~w.*.jnl', [Dir, Id]),
    expand_file_name(Pattern, Files),
    atom_length(Dir, DL),
    atom_length(Id, IL),
    Skip is DL + IL + 2,
    findall(N-F, ( member(F, Files),
                   sub_atom(F, Skip, _, 4, NA),
                   atom_number(NA, N),
                   integer(N) ),
            Pairs),
    keysort(Pairs, Sorted).

%!  journal_orphans(+Journal, -Orphans, -Broken) is det.
%
%   The entry files of the sessions in Journal's folder that are no
%   longer running (never this journal's own), read.  A file that
%   cannot be read at all, or holds no complete record, is moved aside
%   (journal_move_aside/2) and listed in Broken as
%   broken(File, NewFile, Why); it is not an orphan's segment.

journal_orphans(journal(Dir, Own), Orphans, Broken) :-
    format(atom(Pattern), '~w/*.jnl', [Dir]),
    expand_file_name(Pattern, Files),
    findall(Id-F, ( member(F, Files),
                    file_base_name(F, B),
                    atomic_list_concat([Id|_], '.', B),
                    Id \== Own ), Pairs0),
    msort(Pairs0, Pairs),
    pairs_keys(Pairs, Ids0),
    sort(Ids0, Ids),
    include(session_dead_(Dir), Ids, Dead),
    foldl(orphan_(Dir, Pairs), Dead, Orphans0, [], Broken),
    exclude(==(none), Orphans0, Orphans).

orphan_(Dir, Pairs, Id, Orphan, B0, B) :-
    own_segments_(Dir, Id, Numbered0),
    pairs_values(Numbered0, Numbered),
    findall(F, member(Id-F, Pairs), All),
    subtract(All, Numbered, Odd),
    append(Numbered, Odd, Files),
    foldl(segment_, Files, Segs0, B0, B),
    exclude(==(none), Segs0, Segs),
    (   Segs == []
    ->  Orphan = none
    ;   Orphan = orphan(Id, Segs)
    ).

segment_(File, Seg, B0, B) :-
    catch(journal_scan_file(File, Payloads, Dropped), E, true),
    (   var(E),
        Payloads \== []
    ->  Seg = segment(File, Payloads, Dropped),
        B = B0
    ;   var(E),
        size_file(File, 0)
    ->  catch(delete_file(File), _, true),
        Seg = none,
        B = B0
    ;   (   var(E)
        ->  Why = no_complete_record
        ;   Why = E
        ),
        catch(journal_move_aside(File, New), _, New = File),
        Seg = none,
        B = [broken(File, New, Why)|B0]
    ).

% A session is running when this process holds its journal, or its lock
% file is locked by another process.
session_dead_(Dir, Id) :-
    \+ open_journal_(Dir, Id, _),
    lock_file_(Dir, Id, Lock),
    (   exists_file(Lock)
    ->  catch(( open(Lock, append, S, [lock(exclusive), wait(false)]),
                close(S) ),
              _, fail)
    ;   true
    ).

%!  journal_adopt(+Journal, +Orphan) is det.
%
%   Make an orphan's files this session's own (renamed after its last
%   segment, nothing written): its tasks are then this session's to
%   save, and its `save` clears them.  The orphan's lock file is
%   removed.

journal_adopt(journal(Dir, Id), orphan(OId, Segs)) :-
    foldl(adopt_(Dir, Id), Segs, _, _),
    lock_file_(Dir, OId, Lock),
    catch(delete_file(Lock), _, true),
    catch(journal_fsync_path(Dir, _), _, true).

adopt_(Dir, Id, segment(File, _, _), _, _) :-
    own_segments_(Dir, Id, Numbered),
    (   last(Numbered, N-_)
    ->  N1 is N + 1
    ;   N1 = 1
    ),
    segment_file_(Dir, Id, N1, New),
    rename_file(File, New).

%!  journal_scan_file(+File, -Payloads, -Dropped) is det.
%
%   The complete records of File (their payload texts, in order) and
%   the torn or foreign pieces (dropped(Offset, Bytes)).
%
%   @error the file system's error when File cannot be read

journal_scan_file(File, Payloads, Dropped) :-
    read_file_to_string(File, Bytes, [encoding(octet)]),
    journal_scan_bytes(Bytes, Payloads, Dropped).

%!  journal_record(+Payload, -Bytes) is det.
%
%   The record of Payload (text), as a string of bytes (UTF-8 encoded).

journal_record(Payload, Bytes) :-
    must_be(text, Payload),
    string_codes(Payload, Cs),
    phrase(utf8_codes(Cs), BCs),
    string_codes(PB, BCs),
    string_length(PB, Len),
    sha_hash(PB, H, [algorithm(sha1), encoding(octet)]),
    hash_atom(H, Hex),
    format(string(Bytes), "%% tskmstr-journal 1 ~d ~w\n~s%% end ~w\n",
           [Len, Hex, BCs, Hex]).

%!  journal_scan_bytes(+Bytes, -Payloads, -Dropped) is det.
%
%   As journal_scan_file/3 on a string of bytes.

journal_scan_bytes(Bytes, Payloads, Dropped) :-
    must_be(string, Bytes),
    string_length(Bytes, Len),
    scan_(Bytes, 0, Len, Payloads, Dropped0),
    merge_dropped_(Dropped0, Dropped).

scan_(_, Off, Len, [], []) :-
    Off >= Len,
    !.
scan_(Bytes, Off, Len, Ps, Ds) :-
    (   record_at_(Bytes, Off, Len, P, Next)
    ->  Ps = [P|Ps1],
        scan_(Bytes, Next, Len, Ps1, Ds)
    ;   next_header_(Bytes, Off, Len, Next),
        Skip is Next - Off,
        Ds = [dropped(Off, Skip)|Ds1],
        scan_(Bytes, Next, Len, Ps, Ds1)
    ).

header_("%% tskmstr-journal 1 ").

record_at_(Bytes, Off, Len, Payload, Next) :-
    header_(H),
    string_length(H, HL),
    Off + HL =< Len,
    sub_string(Bytes, Off, HL, _, H),
    A is Off + HL,
    Max is min(80, Len - A),
    sub_string(Bytes, A, Max, _, Window),
    sub_string(Window, NL, 1, _, "\n"),
    !,
    sub_string(Window, 0, NL, _, Line),
    split_string(Line, " ", "", [LenS, Hex]),
    number_string(PLen, LenS),
    integer(PLen), PLen >= 0,
    string_length(Hex, 40),
    PStart is A + NL + 1,
    PStart + PLen =< Len,
    sub_string(Bytes, PStart, PLen, _, PB),
    format(string(End), "%% end ~s\n", [Hex]),
    string_length(End, EL),
    EStart is PStart + PLen,
    EStart + EL =< Len,
    sub_string(Bytes, EStart, EL, _, End),
    sha_hash(PB, Hash, [algorithm(sha1), encoding(octet)]),
    hash_atom(Hash, HexA),
    atom_string(HexA, Hex),
    string_codes(PB, BCs),
    phrase(utf8_codes(Cs), BCs),
    string_codes(Payload, Cs),
    Next is EStart + EL.

% The next record header after Off (a torn record or foreign bytes lie
% between), or the end.
next_header_(Bytes, Off, Len, Next) :-
    From is Off + 1,
    (   From >= Len
    ->  Next = Len
    ;   Rest is Len - From,
        sub_string(Bytes, From, Rest, 0, Tail),
        header_(H),
        string_concat("\n", H, NH),
        (   sub_string(Tail, B, _, _, NH)
        ->  Next is From + B + 1
        ;   Next = Len
        )
    ).

merge_dropped_([], []).
merge_dropped_([dropped(O1, L1), dropped(O2, L2)|T], M) :-
    O2 =:= O1 + L1,
    !,
    L is L1 + L2,
    merge_dropped_([dropped(O1, L)|T], M).
merge_dropped_([D|T], [D|M]) :-
    merge_dropped_(T, M).

%!  journal_move_aside(+File, -NewFile) is det.
%
%   Rename File to `File.broken-TIMESTAMP` (UTC, to the second; a
%   counter is added when that name exists).

journal_move_aside(File, New) :-
    get_time(T),
    format_time(atom(Stamp), '%Y%m%dT%H%M%SZ', T, posix),
    stamp_name_(File, Stamp, 0, New),
    rename_file(File, New).

stamp_name_(File, Stamp, K, New) :-
    (   K =:= 0
    ->  format(atom(N0), '~w.broken-~w', [File, Stamp])
    ;   format(atom(N0), '~w.broken-~w-~d', [File, Stamp, K])
    ),
    (   exists_file(N0)
    ->  K1 is K + 1,
        stamp_name_(File, Stamp, K1, New)
    ;   New = N0
    ).

lock_file_(Dir, Id, Lock) :-
    format(atom(Lock), '~w/~w.lock', [Dir, Id]).

segment_file_(Dir, Id, N, File) :-
    format(atom(File), '~w/~w.~d.jnl', [Dir, Id, N]).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(journal_write(File, Errno, Kept)), _)) -->
    [ 'the journal could not be written (~w, ~w)'-[File, Errno] ],
    kept_(Kept).

kept_(restored) --> [].
kept_(torn) --> [ '; its last entry may be torn (it will not be loaded)' ].

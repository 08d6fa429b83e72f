/*  The journal as the session sees it (issue 17): what is said when a
    task is journaled or cannot be, and the recovery at the start of the
    tasks of sessions that are no longer running.

    prolog/tasks/journal.pl keeps the files; this module talks.
*/
:- module(recovery,
          [ recovery_offer/6,          % +Journal, +Dialogue, +Mode,
                                       % +KnownVerbs, +Library0, -Library
            recovery_journal_task/3,   % +Journal, +Dialogue, +Task
            recovery_clear/2           % +Journal, +Dialogue
          ]).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(dialogue).
:- use_module('../tasks/journal').
:- use_module('../tasks/task_file').
:- use_module('../tasks/task_library').

%!  recovery_offer(+Journal, +Dialogue, +Mode, +KnownVerbs, +Library0,
%!                 -Library) is det.
%
%   The tasks journaled by sessions that are no longer running, not yet
%   in Library0, offered back.  Mode: `ask` (a y/n question), `yes`
%   (taken, and said so), `no` (left untouched in the journal, and said
%   so in one line).  Taken tasks join Library and their files become
%   this session's own (journal_adopt/2): its `save` clears them, and a
%   crash of this session offers them again.  Torn pieces are reported
%   (dropped, byte offset and length); an unreadable file is moved
%   aside and reported.  Never raises: a journal that cannot be read
%   is reported and the session starts without it.

recovery_offer(J, D, Mode, Known, Lib0, Lib) :-
    must_be(oneof([ask, yes, no]), Mode),
    catch(offer_(J, D, Mode, Known, Lib0, Lib), E,
          ( (   E == interrupted
            ->  journal_dir(J, Dir),
                dialogue_note(D, "not recovered: left in the journal ~w",
                              [Dir])
            ;   dialogue_message(D, warning, E)
            ),
            Lib = Lib0
          )).

offer_(J, D, Mode, Known, Lib0, Lib) :-
    journal_orphans(J, Orphans, Broken),
    forall(member(B, Broken), broken_note_(D, B)),
    forall(( member(orphan(_, Segs), Orphans),
             member(segment(F, _, Dropped), Segs),
             member(dropped(Off, Len), Dropped) ),
           dialogue_note(D, "journal ~w: ~d byte(s) at byte ~d are not a \c
                             complete entry (torn): dropped", [F, Len, Off])),
    load_orphans_(Orphans, D, Known, Lib0, Lib1, Taken, N),
    length(Taken, K),
    journal_dir(J, Dir),
    (   N =:= 0
    ->  Lib = Lib0
    ;   Mode == no
    ->  dialogue_note(D, "~d task clause(s) of ~d session(s) no longer \c
                          running are in the journal ~w: left untouched \c
                          (--recover yes takes them)", [N, K, Dir]),
        Lib = Lib0
    ;   (   Mode == yes
        ->  Answer = yes,
            dialogue_note(D, "~d task clause(s) were taught in ~d session(s) \c
                              no longer running and not saved (journal \c
                              ~w): recovered (--recover yes)", [N, K, Dir])
        ;   format(string(Q), "~d task clause(s) were taught and not saved \c
                               (journal ~w, ~d session(s) no longer \c
                               running): recover them?(y/n)", [N, Dir, K]),
            dialogue_ask_yn(D, Q, Answer)
        ),
        (   Answer == yes
        ->  Lib = Lib1,
            forall(member(O, Taken), adopt_(J, D, O))
        ;   Lib = Lib0,
            dialogue_note(D, "not recovered: left in the journal ~w", [Dir])
        )
    ).

broken_note_(D, broken(File, New, Why)) :-
    (   Why == no_complete_record
    ->  Reason = "no complete entry"
    ;   message_text_(Why, Reason)
    ),
    dialogue_note(D, "journal file ~w cannot be read (~s): moved aside \c
                      as ~w", [File, Reason, New]).

message_text_(E, Text) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  with_output_to(string(Text),
                       print_message_lines(current_output, '', Lines))
    ;   format(string(Text), "~q", [E])
    ).

% Each orphan session's records, consulted in order (oldest session
% first); Taken the orphans whose records loaded; an orphan whose
% records are refused is reported and left alone.
load_orphans_([], _, _, Lib, Lib, [], 0).
load_orphans_([O|Os], D, Known, Lib0, Lib, Taken, N) :-
    O = orphan(_, Segs),
    findall(P, ( member(segment(_, Ps, _), Segs), member(P, Ps) ), Payloads),
    atomics_to_string(Payloads, Text),
    Segs = [segment(F1, _, _)|_],
    catch(setup_call_cleanup(
              open_string(Text, In),
              task_file_consult_stream(In, F1, Known, [], Lib0, Lib1, N1),
              close(In)),
          E, true),
    (   var(E)
    ->  Taken = [O|Taken1],
        load_orphans_(Os, D, Known, Lib1, Lib, Taken1, N2),
        N is N1 + N2
    ;   dialogue_message(D, error, E),
        load_orphans_(Os, D, Known, Lib0, Lib, Taken, N)
    ).

adopt_(J, D, O) :-
    catch(journal_adopt(J, O), E,
          dialogue_message(D, warning, E)).

%!  recovery_journal_task(+Journal, +Dialogue, +Task) is det.
%
%   Journal Task; when the journal cannot be written the session goes
%   on and says that the task is taught but not journaled.

recovery_journal_task(J, D, Task) :-
    journal_append(J, Task, R),
    (   R == ok
    ->  true
    ;   dialogue_message(D, warning, R),
        dialogue_note(D, "the task is taught (it is in this session's \c
                          library) but NOT journaled: a crash would lose \c
                          it; save it now with save FILE", [])
    ).

%!  recovery_clear(+Journal, +Dialogue) is det.
%
%   After a save: this session's journal entries are cleared.

recovery_clear(J, D) :-
    catch(journal_clear(J), E, dialogue_message(D, warning, E)).

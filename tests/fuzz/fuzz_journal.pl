/*  make fuzz-journal: the task journal under kill -9 and a full disk.

        swipl tests/fuzz/fuzz_journal.pl [SEED [KILLS [DISKS]]]
                                    (default: a new seed, 200 kills, 50
                                     full-disk points)

    One simulated controller (time scale 0, TCP) serves every trial; each
    trial is a real REPL (prolog/tskmstr.pl --robot tcp:...) with a
    journal folder of its own, taught 30 distinct tasks from its
    standard input as fast as it reads them.

    - kills: the REPL is killed (SIGKILL) at a random moment while it
      teaches and journals;
    - full disk: the journal folder is on a small tmpfs (mounted here;
      the fuzzer runs as root) that is filled to the last byte at a
      random moment of the run; the REPL must go on to the end.

    After each trial the journal is recovered with the session's own
    recovery (prolog/repl/recovery.pl, --recover yes) and compared with
    what is on the disk and what the REPL said:

    - a complete entry is lost when a record that reads as complete, or
      a task the REPL announced as taught (and did not say was not
      journaled), is not recovered;
    - a torn entry is loaded when a recovered task is not one that was
      taught.

    Targets: 0 lost, 0 torn loaded.
*/
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../../prolog/tasks/journal').
:- use_module('../../prolog/tasks/task_file').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/recovery').
:- use_module(fuzz_args).
:- use_module('../tmpfs').

:- initialization(main, main).

tasks(30).

main(Argv) :-
    fuzz_args(fuzz_journal, Argv, [200, 50], _-[Kills, Disks]),
    sim_start([time_scale(0), tcp(0)], Sim),
    sim_robot_tcp_spec(Sim, Spec),
    tmp_file(fuzzj, Root),
    make_directory(Root),
    call_cleanup(run_all_(Spec, Root, Kills, Disks, Bad),
                 ( sim_stop(Sim),
                   catch(delete_directory_and_contents(Root), _, true) )),
    (   Bad =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

run_all_(Spec, Root, Kills, Disks, Bad) :-
    calibrate_(Spec, Root, T),
    format("fuzz_journal: teaching 30 tasks takes ~3f s; kills and full \c
            disks fall in [0, ~3f] s after the REPL is ready~n", [T, T]),
    numlist(1, Kills, Ks),
    foldl(kill_trial_(Spec, Root, T), Ks, r(0, 0, 0), r(KE, KL, KT)),
    format("fuzz_journal: ~d kill -9 trials: ~d complete entries, ~d lost, \c
            ~d torn loaded (targets 0, 0)~n", [Kills, KE, KL, KT]),
    (   tmpfs_mount('1m', Mnt)
    ->  numlist(1, Disks, Ds),
        call_cleanup(foldl(disk_trial_(Spec, Mnt, T), Ds, d(0, 0, 0, 0),
                           d(DE, DL, DT, DR)),
                     tmpfs_unmount(Mnt)),
        format("fuzz_journal: ~d full-disk points (tmpfs): ~d complete \c
                entries, ~d writes refused with the session going on, ~d \c
                lost, ~d torn loaded (targets 0, 0)~n",
               [Disks, DE, DR, DL, DT])
    ;   format("fuzz_journal: no tmpfs could be mounted (not root?): the \c
                full-disk points were not run~n", []),
        DL = 0, DT = 0
    ),
    Bad is KL + KT + DL + DT.

script_(Text) :-
    tasks(N),
    numlist(1, N, Is),
    maplist([I, S]>>( verb_(I, V),
                      format(string(S), "~w the plate.~ny~ny~nn~n\c
                                         open the gripper ~d units.~n\c
                                         end~nn~n", [V, I]) ),
            Is, Ss),
    atomics_to_string(Ss, Text).

% The verb of task I: a word the dictionary does not know (zzab, zzac,
% ...), taught as a new verb, so that every task is a clause of its own.
verb_(I, V) :-
    A is 0'a + I // 26,
    B is 0'a + I mod 26,
    atom_codes(V, [0'z, 0'z, A, B]).

repl_(Spec, Dir, Out, In, Pid) :-
    format(atom(Cmd), 'exec swipl prolog/tskmstr.pl --robot ~w \c
                       --vision none --journal ~w --recover no >~w 2>&1',
           [Spec, Dir, Out]),
    process_create(path(sh), ['-c', Cmd], [stdin(pipe(In)), process(Pid)]).

calibrate_(Spec, Root, T) :-
    format(atom(Dir), '~w/calibrate', [Root]),
    format(atom(Out), '~w/calibrate.out', [Root]),
    script_(S),
    repl_(Spec, Dir, Out, In, Pid),
    ready_(Out, 300),
    get_time(T0),
    format(In, "~sexit~n", [S]),
    close(In),
    process_wait(Pid, _),
    get_time(T1),
    T is T1 - T0.

% A REPL on journal Dir is given the 30 tasks to teach, and Delay (at
% random in [0, T]) seconds pass after it was ready.
teach_for_(Spec, Dir, Out, T, In, Pid, Delay) :-
    script_(S),
    random(R),
    Delay is R * T,
    repl_(Spec, Dir, Out, In, Pid),
    ready_(Out, 300),
    format(In, "~s", [S]),
    flush_output(In),
    sleep(Delay).

kill_trial_(Spec, Root, T, K, r(E0, L0, X0), r(E, L, X)) :-
    format(atom(Dir), '~w/k~d', [Root, K]),
    format(atom(Out), '~w/k~d.out', [Root, K]),
    teach_for_(Spec, Dir, Out, T, In, Pid, Delay),
    process_kill(Pid, kill),
    process_wait(Pid, _),
    catch(close(In), _, true),
    check_(Dir, Out, Complete, Lost, Torn, _),
    report_(kill(K, Delay), Lost, Torn),
    E is E0 + Complete, L is L0 + Lost, X is X0 + Torn,
    catch(delete_directory_and_contents(Dir), _, true),
    catch(delete_file(Out), _, true).

disk_trial_(Spec, Mnt, T, K, d(E0, L0, X0, R0), d(E, L, X, R)) :-
    format(atom(Dir), '~w/journal', [Mnt]),
    format(atom(Out), '/tmp/fuzzj_disk_~d.out', [K]),
    format(atom(Filler), '~w/filler', [Mnt]),
    teach_for_(Spec, Dir, Out, T, In, Pid, Delay),
    tmpfs_fill(Mnt),
    format(In, "exit~n", []),
    close(In),
    process_wait(Pid, _),
    catch(delete_file(Filler), _, true),
    read_file_to_string(Out, Text, []),
    (   sub_string(Text, _, _, _, "Shutting down the cell")
    ->  Went = true
    ;   Went = false,
        format("WRONG: full disk at ~3f s ended the session:~n~s~n",
               [Delay, Text])
    ),
    check_(Dir, Out, Complete, Lost0, Torn, Refused),
    (   Went == true
    ->  Lost = Lost0
    ;   Lost is Lost0 + 1
    ),
    report_(disk(K, Delay), Lost, Torn),
    E is E0 + Complete, L is L0 + Lost, X is X0 + Torn, R is R0 + Refused,
    catch(delete_directory_and_contents(Dir), _, true),
    catch(delete_file(Out), _, true).

% The REPL is ready: it said where the arm is (at most N tenths of a
% second).
ready_(Out, N) :-
    (   exists_file(Out),
        read_file_to_string(Out, T, []),
        sub_string(T, _, _, _, "arm at the controller's joints")
    ->  true
    ;   N > 0
    ->  sleep(0.02),
        N1 is N - 1,
        ready_(Out, N1)
    ;   true
    ).

report_(_, 0, 0) :- !.
report_(Trial, Lost, Torn) :-
    format("WRONG: ~p: ~d lost, ~d torn loaded~n", [Trial, Lost, Torn]).

% check_(+Dir, +Out, -Complete, -Lost, -Torn, -Refused)
check_(Dir, Out, Complete, Lost, Torn, Refused) :-
    announced_(Out, Announced, Refused),
    on_disk_(Dir, OnDisk),
    length(OnDisk, Complete),
    recovered_(Dir, Recovered),
    subtract(OnDisk, Recovered, LostDisk),
    subtract(Announced, Recovered, LostSaid),
    union(LostDisk, LostSaid, LostAll),
    length(LostAll, Lost),
    tasks(N),
    include(foreign_(N), Recovered, Foreign),
    subtract(Recovered, OnDisk, NotOnDisk),
    union(Foreign, NotOnDisk, TornAll),
    length(TornAll, Torn).

foreign_(N, I) :-
    \+ between(1, N, I).

% The tasks (their gripper units) the REPL said it taught and journaled,
% and how many it said were taught but not journaled.
announced_(Out, Announced, Refused) :-
    (   exists_file(Out)
    ->  read_file_to_string(Out, Text, [])
    ;   Text = ""
    ),
    split_string(Text, "\n", "", Lines),
    foldl(line_, Lines, s(none, [], 0), s(_, Rev, Refused)),
    reverse(Rev, Announced0),
    sort(Announced0, Announced).

% The REPL says "NOT journaled" before "task V taught" (the task is
% journaled as its teach session ends): Cur is the units of the task
% being taught, or not_journaled(Units) after the warning.
line_(L, s(Cur0, A0, R0), s(Cur, A, R)) :-
    (   sub_string(L, B, _, _, "teach 0> open the gripper "),
        B0 is B + 26,
        sub_string(L, B0, _, 0, Rest),
        split_string(Rest, " ", "", [NS|_]),
        number_string(I, NS)
    ->  Cur = I, A = A0, R = R0
    ;   sub_string(L, _, _, _, "NOT journaled"),
        integer(Cur0)
    ->  Cur = not_journaled(Cur0), A = A0, R is R0 + 1
    ;   sub_string(L, _, _, _, " taught: 1 step(s)"),
        integer(Cur0)
    ->  Cur = none, A = [Cur0|A0], R = R0
    ;   Cur = Cur0, A = A0, R = R0
    ).

% The complete records in the journal folder, as gripper units.
on_disk_(Dir, Units) :-
    format(atom(P), '~w/*.jnl', [Dir]),
    expand_file_name(P, Fs),
    findall(I, ( member(F, Fs),
                 catch(journal_scan_file(F, Ps, _), _, fail),
                 member(Pl, Ps),
                 payload_units_(Pl, I) ),
            Units0),
    sort(Units0, Units).

payload_units_(Payload, I) :-
    sub_string(Payload, B, _, _, "adj2("),
    B0 is B + 5,
    sub_string(Payload, B0, _, 0, R),
    sub_string(R, E, _, _, ")"),
    !,
    sub_string(R, 0, E, _, NS),
    number_string(I, NS).

% What the session's recovery takes from the folder (--recover yes).
recovered_(Dir, Units) :-
    (   exists_directory(Dir)
    ->  open_null_stream(Null),
        open_string("", In),
        dialogue_open([in(In), out(Null), mode(batch)], D),
        journal_open(Dir, J),
        task_file_primitive_verbs(Verbs),
        task_library_empty(L0),
        recovery_offer(J, D, yes, Verbs, L0, Lib),
        journal_close(J),
        close(Null),
        task_library_tasks(Lib, Tasks),
        findall(I, ( member(task(_, Body, _), Tasks),
                     with_output_to(string(S), print(Body)),
                     payload_units_(S, I) ),
                Units0),
        sort(Units0, Units)
    ;   Units = []
    ).

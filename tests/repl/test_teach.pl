/*  Teach mode (thesis 5.5.1, figures 5.11-5.15): the teach dialogue of
    tests/dialogues/teach.txt on the simulated cell, generalisation, a
    task taught without generalising, explanations checked against a
    copy of the world model, save and consult, abandoning at the end of
    input.
*/
:- use_module(library(plunit)).
:- use_module(library(memfile)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/composition_root').
:- use_module('../../prolog/repl/teach').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../../prolog/tasks/journal').
:- use_module(library(yall)).
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').
:- use_module('../fixtures/repl_fixture').

% session(+Script, +Options, -Out, -Session, -SentLines): a session on
% the cell the tests share, with the lines the controller received.
session(Script, Options, Out, Session, Sent) :-
    cell_script_sent([vision(none)], Script, Options, Out, Session, Sent).

% count/3 with N given: an assertion (so a failing count is reported).
count_is(Out, Sub, N) :-
    count(Out, Sub, N0),
    assertion(N0 == N).

script(Script) :-
    read_file_to_string('tests/dialogues/teach.txt', Script, []).

kinds(Sent, Kinds) :-
    maplist([L, K]>>split_string(L, " ", "", [K|_]), Sent, Kinds).

:- begin_tests(repl_teach, [cleanup(close_shared_cells)]).

test(teach_dialogue_of_figures_5_11_to_5_15) :-
    script(Script),
    session(Script, [], Out, Session, Sent),
    assertion(\+ has(Out, "Error")),
    assertion(has(Out, "* Unknown Task: insert Do you wish to enter Teach mode?(y/n)y")),
    assertion(has(Out, "* Unknown Task: grasp Do you wish to enter Teach mode?(y/n)y")),
    assertion(has(Out, "----- Teach Interface 1 -----\n? grasp the head of bolt1.")),
    assertion(has(Out, "task grasp taught: 4 step(s)")),
    assertion(has(Out, "task insert taught: 5 step(s)")),
    % nothing was sent while teaching: the first command sent is the
    % executed insert's OPEN
    once(sub_string(Out, E, _, _, "* Execute?(y/n)y")),
    once(sub_string(Out, F, _, _, "<open gripper 100> OPEN 100")),
    assertion(E < F),
    % insert for bolt1/hole1, a move up, insert for bolt2/hole2
    kinds(Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO", "CLOSE", "MOVETO", "OPEN",
                        "MOVETO",
                        "OPEN", "MOVETO", "CLOSE", "MOVETO", "OPEN"]),
    count(Out, "\nOk\n", Oks),
    assertion(Oks == 3),
    session_library(Session, Lib),
    task_library_verbs(Lib, Verbs),
    assertion(Verbs == [grasp, insert]).

test(taught_task_is_generalised_with_named_variables) :-
    script(Script),
    once(sub_string(Script, B, _, _, "% Execute?")),
    sub_string(Script, 0, B, _, Teach),
    string_concat(Teach, "n\nlist\n", Script1),
    session(Script1, [], Out, _, Sent),
    assertion(Sent == []),
    assertion(has(Out, "com(v(insert, []), nil, f(SHAFT, [loc(of, BOLT1, BOLT1_LOC)])")),
    assertion(has(Out, "com(v(grasp, []), nil, f(HEAD, [loc(of, BOLT1, BOLT1_LOC)]), nil)")).

test(task_taught_without_generalising_is_for_its_own_nouns) :-
    session("find it.\n\c
             check the plate.\ny\nn\nfind the plate.\nend\nn\n\c
             check the plate.\ncheck the t_section.\nn\n", [], Out, _, _),
    % once while teaching (the dry run), once when executed
    count(Out, "The plate is at :", N),
    assertion(N == 2),
    assertion(has(Out, "* Unknown Task: check Do you wish to enter Teach mode?(y/n)n")).

test(explanation_checked_against_the_world_copy) :-
    session("lift the plate.\ny\nn\n\c
             move the gripper to the nowhere.\n\c
             assign far to xyzrpyg(60,0,0,0,0,0).\n\c
             move the gripper to the far.\n\c
             open the gripper.\nend\nn\n", [], Out, Session, Sent),
    assertion(has(Out, "Unknown word 'nowhere'")),
    assertion(has(Out, "Cannot move the gripper to the far: Out of reach")),
    assertion(has(Out, "not added to the task")),
    assertion(has(Out, "task lift taught: 2 step(s)")),
    assertion(Sent == []),
    session_library(Session, Lib),
    task_library_verb_tasks(Lib, lift, [task(_, Body, _)]),
    assertion(length(Body, 2)).

test(end_of_input_abandons_teaching) :-
    session("lift the plate.\ny\nn\nopen the gripper.\n", [], Out, Session, _),
    assertion(has(Out, "teaching abandoned: nothing was added")),
    session_library(Session, Lib),
    task_library_verbs(Lib, Vs),
    assertion(Vs == []).

% Issue 12, 4: in teach mode help, log, world, save, cancel and exit
% are keywords, never new verbs or steps: cancel abandons the innermost
% explanation (its task is not added), exit abandons teaching and the
% session goes on with the next line.
test(teach_mode_keywords) :-
    session("lift the plate.\ny\nn\nhelp\nopen the gripper.\nlog\n\c
             world\nsave\ngrasp the plate.\ny\nn\ncancel\nlog\nexit\n\c
             find the plate.\n", [], Out, Session, Sent),
    assertion(has(Out, "Teach mode: type the explanation")),
    count_is(Out, "1 step(s) explained so far", 2),
    assertion(has(Out, "The world model knows")),
    assertion(has(Out, "save: finish the explanation first")),
    assertion(has(Out, "explanation of grasp cancelled: not added")),
    assertion(has(Out, "exit: teaching abandoned")),
    assertion(has(Out, "The plate is at")),
    forall(member(K, ["help", "log", "world", "save", "cancel", "exit"]),
           ( format(string(U), "Unknown Task: ~s ", [K]),
             format(string(W), "Unknown word '~s'", [K]),
             assertion(\+ has(Out, U)),
             assertion(\+ has(Out, W)) )),
    assertion(Sent == []),
    session_library(Session, Lib),
    task_library_verbs(Lib, Vs),
    assertion(Vs == []).

test(save_restart_consult_execute_same_commands,
     [setup(tmp_file(tasks, F)), cleanup(delete_file(F))]) :-
    script(Script),
    once(sub_string(Script, B, _, _, "% Execute?")),
    sub_string(Script, 0, B, _, Teach),
    format(string(Script1), "~sn\nsave ~w\n\c
                            insert the shaft of bolt1 into hole1 on the plate.\n",
           [Teach, F]),
    session(Script1, [], _, _, Sent1),
    format(string(Script2), "consult ~w\n\c
                            insert the shaft of bolt1 into hole1 on the plate.\n",
           [F]),
    session(Script2, [], Out2, _, Sent2),
    assertion(has(Out2, "consulted")),
    assertion(Sent1 \== []),
    assertion(Sent1 == Sent2).

test(generalise_noun_and_locatives,
     [T =@= f(SHAFT, [loc(of, BOLT, BOLT_LOC)])-gl(into, hole1, [loc(of, P, PL)])]) :-
    generalise([w(shaft, SHAFT, _), w(bolt1, BOLT, BOLT_LOC), w(plate, P, PL)],
               f(shaft, [loc(of, bolt1, [])])-gl(into, hole1, [loc(of, plate, [])]),
               T, _).

test(generalise_unmodified_noun_gets_a_loc_variable,
     [T-Names =@= f(B, BL)-['BOX' = B, 'BOX_LOC' = BL]]) :-
    generalise([w(box, B0, L0)], f(box, []), T, Names),
    B = B0, BL = L0.

test(alternative_clause_for_another_case_tried_after) :-
    session("check the plate.\ny\nn\nfind the plate.\nend\nn\n\c
             check the t_section.\ny\nn\nfind the t_section.\nend\nn\n\c
             check the plate.\ncheck the t_section.\n", [], Out, Session, _),
    session_library(Session, Lib),
    task_library_verb_tasks(Lib, check,
                            [task(com(_, _, f(plate, _), _), _, _),
                             task(com(_, _, f(t_section, _), _), _, _)]),
    count(Out, "The t_section is at :", N),
    assertion(N == 2).

% Recursion with a cut: `inspect the bolt2` (cut, then find) is the base
% case; `inspect X` finds X and then inspects the bolt2.
test(recursion_with_a_cut) :-
    session("inspect the bolt2.\ny\nn\ncut\nfind the bolt2.\nend\nn\n\c
             inspect the bolt1.\ny\ny\ny\nfind the bolt1.\n\c
             inspect the bolt2.\nend\nn\n\c
             inspect the nut.\n", [], Out, Session, _),
    session_library(Session, Lib),
    task_library_verb_tasks(Lib, inspect, [task(_, [!|_], _), task(_, B2, _)]),
    assertion(B2 = [_, com(v(inspect, _), _, _, _)]),
    once(sub_string(Out, I, _, _, "> inspect the nut.")),
    sub_string(Out, I, _, 0, Last),
    assertion(has(Last, "The nut is at :")),
    assertion(has(Last, "The bolt2 is at :")),
    assertion(has(Last, "\nOk\n")).

% A task that calls itself with nothing to stop it is taught (the call is
% not run while teaching) and stopped by the depth limit when executed.
test(runaway_recursion_stopped) :-
    session("check the gripper.\ny\nn\nfind the gripper.\n\c
             check the gripper.\nend\ny\nfind the plate.\n", [], Out, _, _),
    assertion(has(Out, "a call of check, being taught: not run while teaching")),
    assertion(has(Out, "runaway recursion")),
    assertion(has(Out, "The plate is at :")).

% The process is killed right after `end`: the task is in the journal,
% and the next start offers it back (in batch mode: --recover yes).
test(task_recoverable_after_a_crash,
     [setup(tmp_file(journal, J)), cleanup(delete_tree_(J))]) :-
    process_create(path(swipl),
                   ['prolog/tskmstr.pl', '--vision', none, '--journal', J],
                   [stdin(pipe(In)), stdout(null), stderr(null),
                    process(Pid)]),
    format(In, "lift the plate.~ny~nn~nopen the gripper.~nend~n", []),
    flush_output(In),
    (   wait_journal_(J, 300)
    ->  Found = true
    ;   Found = false
    ),
    process_kill(Pid, kill),
    process_wait(Pid, _),
    catch(close(In), _, true),
    remove_frames_of_(Pid),
    assertion(Found == true),
    tmp_file(script, Sc),
    setup_call_cleanup(open(Sc, write, SO),
                       format(SO, "list~nexit~n", []),
                       close(SO)),
    process_create(path(swipl),
                   ['prolog/tskmstr.pl', '--vision', none, '--journal', J,
                    '--batch', Sc, '--recover', yes],
                   [stdout(pipe(Out)), process(Pid2)]),
    read_string(Out, _, Text),
    close(Out),
    process_wait(Pid2, _),
    delete_file(Sc),
    assertion(has(Text, "were taught in 1 session(s) no longer running")),
    assertion(has(Text, "com(v(lift, []), nil, f(plate, [loc(of, plate, \c
                         [])]), nil) :-")).

% The killed launcher could not remove its simulator's frame folder.
remove_frames_of_(Pid) :-
    tmp_file(x, Probe),
    file_directory_name(Probe, Tmp),
    format(atom(Pattern), '~w/swipl_tskmstr_frames_~w_*', [Tmp, Pid]),
    expand_file_name(Pattern, Dirs),
    forall(member(D, Dirs), catch(delete_directory_and_contents(D), _, true)).

% The journal folder J holds an entry naming `lift`.
wait_journal_(J, N) :-
    (   journal_text_(J, T),
        sub_string(T, _, _, _, "lift")
    ->  true
    ;   N > 0,
        sleep(0.1),
        N1 is N - 1,
        wait_journal_(J, N1)
    ).

% All entry files of the journal folder J, one text.
journal_text_(J, Text) :-
    exists_directory(J),
    format(atom(P), '~w/*.jnl', [J]),
    expand_file_name(P, Fs),
    maplist([F, T]>>read_file_to_string(F, T, []), Fs, Ts),
    atomics_to_string(Ts, Text).

delete_tree_(D) :-
    catch(delete_directory_and_contents(D), _, true).

% A scripted session with a journal of its own in the folder Dir, which
% ends (its lock released) with the script.
journal_session(Dir, Script, Options, Out, Session, Sent) :-
    journal_open(Dir, J),
    call_cleanup(session(Script, [journal(J)|Options], Out, Session, Sent),
                 journal_close(J)).

delete_existing_(F) :-
    (   exists_file(F)
    ->  delete_file(F)
    ;   true
    ).

% Issue 9: a verb the dictionary does not know.  "stack" is no word of
% the dictionary; the command fails only because of it, so the session
% offers to make it a verb, and then to teach it.
stack_teach("stack the bolt1 onto the plate.\ny\ny\ny\ny\nn\n\c
             open the gripper.\n\c
             move the gripper onto the head of bolt1.\nend\nn\n").

test(unknown_verb_taught_as_a_new_verb) :-
    stack_teach(Teach),
    string_concat(Teach, "stack the bolt2 onto the plate.\n", Script),
    session(Script, [], Out, Session, Sent),
    assertion(has(Out, "* Unknown word 'stack' at column 0: teach it as a \c
                        new verb?(y/n)y")),
    assertion(has(Out, "* Unknown Task: stack Do you wish to enter Teach \c
                        mode?(y/n)y")),
    assertion(has(Out, "task stack taught: 2 step(s)")),
    % the second command is known: no question, and it runs for bolt2
    count_is(Out, "teach it as a new verb", 1),
    assertion(has(Out, "pallet.slot2 . on^ . bolt2.head")),
    kinds(Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO"]),
    session_library(Session, Lib),
    assertion(task_library_has_verb(Lib, stack)).

test(unknown_verb_declined_is_the_syntax_error) :-
    session("stack the bolt1 onto the plate.\nn\n", [], Out, _, _),
    assertion(has(Out, "teach it as a new verb?(y/n)n")),
    assertion(has(Out, "Error: Unknown word 'stack' at column 0")),
    assertion(\+ has(Out, "Unknown Task")).

% A stray answer line (y, n, yes, no) is not offered as a verb.
test(stray_answer_is_not_offered_as_a_verb) :-
    session("lift the plate.\nn\ny\nfind the plate.\n", [], Out, _, _),
    assertion(\+ has(Out, "teach it as a new verb")),
    % y is a word of coordinates (x 400 y 0 z 300 mm): refused as one
    assertion(has(Out, "'y' is a word of coordinates")),
    assertion(has(Out, "The plate is at :")).

% Not offered when an unknown word is not the verb, or when the line has
% another unknown word too.
test(unknown_word_that_is_not_the_verb_is_not_offered) :-
    session("move the gripper to the wibble.\n\c
             stack the wibble onto the plate.\n", [], Out, _, _),
    assertion(\+ has(Out, "teach it as a new verb")),
    assertion(has(Out, "Unknown word 'wibble'")),
    assertion(has(Out, "Unknown word 'stack'")).

test(new_verb_inside_an_explanation) :-
    session("lift the plate.\ny\nn\nstack the bolt1 onto the plate.\ny\ny\nn\n\c
             open the gripper.\nend\nend\nn\nstack the bolt1 onto the plate.\n",
            [], Out, Session, Sent),
    assertion(has(Out, "----- Teach Interface 1 -----\n? stack the bolt1")),
    assertion(has(Out, "task stack taught: 1 step(s)")),
    assertion(has(Out, "task lift taught: 1 step(s)")),
    assertion(Sent == ["OPEN 100"]),
    session_library(Session, Lib),
    task_library_verbs(Lib, Verbs),
    assertion(Verbs == [stack, lift]).

% A saved file of a new verb's task works in a fresh session: consulting
% it makes the verb a word again.
test(new_verb_saved_and_consulted_in_a_fresh_session,
     [setup(tmp_file(tasks, F)), cleanup(delete_existing_(F))]) :-
    stack_teach(Teach),
    format(string(S1), "~ssave ~w\n", [Teach, F]),
    session(S1, [], _, _, []),
    read_file_to_string(F, Text, []),
    assertion(has(Text, "com(v(stack, []), nil, f(BOLT1, [loc(of, BOLT1, BOLT1_LOC)])")),
    format(string(S2), "consult ~w\nstack the bolt2 onto the plate.\n", [F]),
    session(S2, [], Out, _, Sent),
    assertion(\+ has(Out, "teach it as a new verb")),
    assertion(\+ has(Out, "Unknown")),
    kinds(Sent, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO"]).

% Journal: declining the recovery and teaching the same task again puts
% it twice in the journal; the next recovery offers and adds it once.
% Its verb (new to the dictionary) works after the recovery.
test(journal_recovery_does_not_duplicate_tasks,
     [setup(tmp_file(journal, J)), cleanup(delete_tree_(J))]) :-
    stack_teach(Teach),
    journal_session(J, Teach, [], _, _, _),
    format(string(S2), "n\n~s", [Teach]),
    journal_session(J, S2, [recover(ask)], Out2, _, _),
    assertion(has(Out2, "1 task clause(s) were taught and not saved")),
    assertion(has(Out2, "task stack taught")),
    journal_text_(J, JT),
    count_is(JT, "com(v(stack", 2),
    journal_session(J, "y\nlist\nstack the bolt2 onto the plate.\n",
                    [recover(ask)], Out3, Session3, Sent3),
    assertion(has(Out3, "1 task clause(s) were taught and not saved")),
    count_is(Out3, "com(v(stack, [])", 1),
    session_library(Session3, Lib),
    task_library_verb_tasks(Lib, stack, Tasks),
    assertion(length(Tasks, 1)),
    kinds(Sent3, Kinds),
    assertion(Kinds == ["OPEN", "MOVETO"]).

% After a recovery, the journal's tasks are in the library: consulting
% a file with the same tasks adds nothing.
test(recovered_tasks_not_offered_again_once_known,
     [setup(tmp_file(journal, J)), cleanup(delete_tree_(J))]) :-
    stack_teach(Teach),
    journal_session(J, Teach, [], _, _, _),
    journal_text_(J, JT),
    tmp_file(tasks, F),
    setup_call_cleanup(open(F, write, FO), write(FO, JT), close(FO)),
    format(string(S2), "y\nconsult ~w\nlist\n", [F]),
    journal_session(J, S2, [recover(ask)], Out, _, _),
    delete_file(F),
    assertion(has(Out, ": 0 task clause(s)")),
    count_is(Out, "com(v(stack, [])", 1).

% Conditions inside an explanation are refused with a clear message
% and not added; the explanation goes on.
test(condition_inside_an_explanation_is_refused) :-
    session("lift the plate.\ny\nn\n\c
             if the bolt1 is on the pallet, find the bolt1.\n\c
             open the gripper.\nend\nn\n", [], Out, Session, _),
    assertion(has(Out, "Conditions (\"if ...\") are not supported inside \c
                        a task explanation")),
    assertion(has(Out, "not added to the task")),
    assertion(has(Out, "task lift taught: 1 step(s)")),
    session_library(Session, Lib),
    task_library_verb_tasks(Lib, lift, [task(_, [Step], _)]),
    assertion(Step = com(v(open, _), _, _, _)).

:- end_tests(repl_teach).

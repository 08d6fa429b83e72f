/*  The session loop and its dialogue (thesis 5.1) on stand-in
    services: keywords, yes/no questions, unknown tasks, errors, EOF.
    The real language and cell are exercised by tests/repl/test_dialogue.pl.
*/
:- use_module(library(plunit)).
:- use_module(library(memfile)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).
:- use_module('../../prolog/repl/dialogue').
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/tasks/task_library').
:- use_module('../../prolog/tasks/task_file').
:- use_module('../../prolog/tasks/port').
:- use_module('../fixtures/repl_fixture').

% Stand-in language: "VERB WORD." is com(v(VERB,[]),nil,f(WORD,[]),...);
% anything else is a syntax error.
% "do it." refers to the word of the previous command (the context).
parse(Text, C0, [T], C) :-
    split_string(Text, " ", " .", Parts),
    exclude(==(""), Parts, [V, X]),
    !,
    atom_string(Verb, V),
    atom_string(Word0, X),
    (   Word0 == it
    ->  C0 = last(Word)
    ;   Word = Word0
    ),
    C = last(Word),
    T = com(v(Verb, []), nil, f(Word, []), tskpln([], [], [])).
parse(Text, _, _, _) :-
    throw(error(syntax_error(not_a_sentence), string(Text, 0))).

% Stand-in primitives (the interpreter's closure, given the port): `do X`
% records X; `fail X` raises when planned; `wait X` tells the test it
% started and then waits to be interrupted.
prims(_, form, T, T) :-
    T = com(v(V, _), _, _, _),
    memberchk(V, [do, fail, wait]).
prims(_, begin, S, S).
prims(_, resolve, T, T, S, S).
prims(_, plan, com(v(do, _), _, f(X, _), _), S0, [X|S0], do(X)).
prims(_, plan, com(v(wait, _), _, _, _), S, S, wait).
prims(_, plan, com(v(fail, _), _, f(X, _), _), _, _, _) :-
    throw(error(tskmstr(test_failure(X)), _)).
prims(_, run, wait, S, done(S)) :-
    thread_send_message(main, waiting),
    sleep(30).
prims(P, run, do(X), S0, done([X|S0])) :-
    port_emit(P, io(done, X)).
prims(_, keep, S, _, S).
prims(_, reverse, Done, _, Steps) :-
    reverse(Done, Rev),
    findall(undo_to(S), member(done(_, _, S), Rev), Steps).
prims(P, run, undo_to(S), _, done(S)) :-
    port_emit(P, io(undone, S)).

shutdown(S) :-
    nb_setval(test_shutdown, S),
    (   thread_self(main)
    ->  true
    ;   thread_send_message(main, shutdown(S))
    ).

% Stand-in teach service: says it was called.
teach(S, Verb, _, S) :-
    session_dialogue(S, D),
    dialogue_note(D, "stand-in teach: ~w", [Verb]).

run_script(Script, Out, Session) :-
    run_script(Script, [], Out, Session).
run_script(Script, Opts, Out, Session) :-
    run_script(Script, [teach(teach)], Opts, Out, Session).
run_script(Script, Services, Opts, Out, Session) :-
    nb_setval(test_shutdown, none),
    append([parse(parse), primitives(prims), shutdown(shutdown),
            primitive_verbs([do, fail])], Services, Parts),
    services(Sv, Parts),
    new_memory_file(M),
    setup_call_cleanup(
        ( open_string(Script, In),
          open_memory_file(M, write, OutS)
        ),
        ( dialogue_open([in(In), out(OutS), mode(batch)], D),
          session_new(D, Sv, [state([])|Opts], S0),
          session_run(S0, Session)
        ),
        ( close(In), close(OutS) )),
    memory_file_to_string(M, Out),
    free_memory_file(M).

:- begin_tests(repl_session).

% In a terminal the prompt goes through prompt/2 (for editline); a string
% prompt is fine there, and the old prompt is back after the read.
test(terminal_mode_reads_after_its_prompt, [Line-P == "find the plate."-Old]) :-
    prompt(Old, Old),
    open_string("  find the plate.\n", In),
    with_output_to(string(_),
                   ( current_output(Out),
                     dialogue_open([in(In), out(Out), mode(terminal)], D),
                     dialogue_read_command(D, "> ", Line)
                   )),
    prompt(P, P).

test(english_command_runs_and_says_ok, [S == [a]]) :-
    run_script("do a.\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "> do a.")),
    assertion(has(Out, "    * Syntax : ok")),
    assertion(has(Out, "      - <done> a")),
    assertion(has(Out, "\nOk\n")).

test(system_messages_are_marked_and_indented) :-
    run_script("do a.\n", Out, _),
    split_string(Out, "\n", "", Lines),
    forall(( member(L, Lines), sub_string(L, _, _, _, "Syntax") ),
           sub_string(L, 0, _, _, "    * ")).

test(language_context_threads_from_command_to_command, [S == [a, a]]) :-
    run_script("do a.\ndo it.\n", Out, Session),
    session_state(Session, S),
    assertion(\+ has(Out, "Error")).

test(failed_parse_keeps_language_context, [S == [a, a]]) :-
    run_script("do a.\n@@@\ndo it.\n", _, Session),
    session_state(Session, S).

test(eof_ends_session_and_shuts_down, [Sh == [b, a]]) :-
    run_script("do a.\ndo b.\n", Out, _),
    nb_getval(test_shutdown, Sh),
    assertion(has(Out, "end of input")).

test(exit_ends_session_before_later_lines, [S == [a]]) :-
    run_script("do a.\nexit\ndo b.\n", Out, Session),
    session_state(Session, S),
    nb_getval(test_shutdown, Sh),
    assertion(Sh == [a]),
    assertion(\+ has(Out, "do b")).

test(keywords_any_case, [S == [a]]) :-
    run_script("do a.\nEXIT\ndo b.\n", _, Session),
    session_state(Session, S).

test(empty_and_blank_lines_are_ignored, [S == [a]]) :-
    run_script("\n   \n\ndo a.\n\n", Out, Session),
    session_state(Session, S),
    assertion(\+ has(Out, "Error")).

test(garbage_reports_and_session_continues, [S == [b]]) :-
    run_script("$#@ garbage here !!\ndo b.\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "    * Error: ")).

test(comment_lines_skipped_in_batch) :-
    run_script("% a comment\ndo a.\n", Out, _),
    assertion(\+ has(Out, "a comment")).

test(unknown_task_asks_teach_and_no_continues, [S == [b]]) :-
    run_script("grasp bolt.\nn\ndo b.\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out,
        "* Unknown Task: grasp Do you wish to enter Teach mode?(y/n)n")).

test(yes_calls_the_teach_service) :-
    run_script("grasp bolt.\ny\n", Out, _),
    assertion(has(Out, "stand-in teach: grasp")).

% Without a teach service (teach(none), the default) there is no
% question: the unknown task is reported, and the next line is a command.
test(no_teach_service_no_question, [S == [b]]) :-
    run_script("grasp bolt.\ndo b.\n", [], [], Out, Session),
    session_state(Session, S),
    assertion(has(Out, "Unknown Task: grasp (this session has no teach \c
                        mode)")),
    assertion(has(Out, "Not done")),
    assertion(\+ has(Out, "(y/n)")).

% Batch: an answer that is not y/n abandons the question with a message,
% and the line is a command.
test(batch_non_answer_abandons_question_line_is_a_command, [S == [b]]) :-
    run_script("grasp bolt.\ndo b.\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "(y/n)do b.")),
    assertion(has(Out, "'do b.' is not an answer (y/n): the question is \c
                        abandoned")),
    assertion(has(Out, "\n> do b.\n")),
    assertion(\+ has(Out, "Please answer y or n.")),
    assertion(\+ has(Out, "stand-in teach")).

test(cancel_at_a_question_abandons_the_command, [S == [c]]) :-
    run_script("grasp bolt.\ncancel\ndo c.\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "cancel: the question is abandoned")),
    assertion(has(Out, "Not done")).

test(terminal_non_answer_asks_again, [A == yes]) :-
    open_string("maybe\nYES\n", In),
    with_output_to(string(Out),
                   ( current_output(O),
                     dialogue_open([in(In), out(O), mode(terminal)], D),
                     dialogue_ask_yn(D, "Go?(y/n)", A)
                   )),
    assertion(has(Out, "Please answer y or n.")).

test(declining_teach_prints_an_outcome) :-
    run_script("grasp bolt.\nn\n", Out, _),
    assertion(has(Out, "(y/n)n\nNot done\n")).

test(undo_walks_back_the_stack, [S == []]) :-
    run_script("do a.\ndo b.\nundo\nundo that\nundo\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "undone: do b.")),
    assertion(has(Out, "undone: do a.")),
    assertion(has(Out, "Nothing to undo.")).

test(again_repeats_the_last_command, [S == [a, a, a]]) :-
    run_script("do a.\nagain\ndo it again\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "again: do a.")).

test(keywords_never_offered_as_verbs) :-
    forall(member(W, ["undo", "again", "stop", "cancel", "repeat that",
                      "stop the robot", "undo that", "do it again"]),
           ( run_script(W, Out, _),
             assertion(\+ has(Out, "new verb")),
             assertion(\+ has(Out, "Imperative Command")) )).

test(stop_at_the_prompt_says_nothing_moves) :-
    run_script("stop\n", Out, _),
    assertion(has(Out, "nothing is moving")).

test(quit_is_exit) :-
    forall(member(W, ["quit\nopen the gripper.\n", "Bye.\nopen the gripper.\n",
                      "goodbye\nopen the gripper.\n"]),
           ( run_script(W, Out, _),
             assertion(has(Out, "Shutting down the cell (exit).")),
             assertion(\+ has(Out, "new verb")),
             % the session ended there: the next line is not read
             assertion(\+ has(Out, "open the gripper")) )).

test(failed_plan_is_not_on_the_undo_stack, [S == []]) :-
    run_script("do a.\nfail x.\nundo\nundo\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "undone: do a.")),
    assertion(\+ has(Out, "undone: fail x.")),
    assertion(has(Out, "Nothing to undo.")).

test(yes_no_eof_is_no) :-
    run_script("grasp bolt.\n", Out, _),
    assertion(has(Out, "end of input: taken as no")),
    assertion(\+ has(Out, "stand-in teach")).

test(yes_no_answers, [As == [yes, yes, yes, no, no, no]]) :-
    maplist(yes_no_answer, ["y", "Yes", " YES ", "n", "No", "nO"], As).

test(yes_no_rejects_other, [fail]) :-
    yes_no_answer("yep", _).

test(failure_stops_rest_of_compound, [S == [a]]) :-
    % the stand-in parser gives one template per line, so use a task
    % whose body fails in the middle.
    task_library_empty(L0),
    Do = [X]>>(X = com(v(do, []), nil, f(_, []), tskpln([], [], []))),
    call(Do, A), A = com(_, _, f(a, _), _),
    call(Do, C), C = com(_, _, f(c, _), _),
    B = com(v(fail, []), nil, f(b, []), tskpln([], [], [])),
    task_library_add(task(com(v(three, []), nil, f(x, []), tskpln([], [], [])),
                          [A, B, C], []), L0, L),
    run_script("three x.\n", [library(L)], Out, Session),
    session_state(Session, S0),
    S = [a|S0],
    assertion(has(Out, "test_failure")),
    assertion(has(Out, "\nFailed\n")).

% An interrupt (the launcher's SIGINT handler throws `interrupted` in
% the session's thread) stops the command, not the session.
test(interrupt_stops_the_command_not_the_session, [S == [b, a]]) :-
    thread_create(run_script("do a.\nwait x.\ndo b.\n", Out, Session), T,
                  []),
    thread_get_message(main, waiting, [timeout(20)]),
    thread_signal(T, throw(interrupted)),
    thread_get_message(main, shutdown(S), [timeout(20)]),
    thread_join(T, Status),
    assertion(Status == true),
    _ = Out, _ = Session.

test(log_shows_history_templates_trace) :-
    run_script("do a.\nlog\n", Out, _),
    assertion(has(Out, "1: do a.")),
    assertion(has(Out, "template com(v(do,[]),nil,f(a,[])")),
    assertion(has(Out, "primitive com(v(do,[])")),
    assertion(has(Out, "tskpln([],[],[]))\n    Ok\n")).

test(templates_option_shows_templates) :-
    run_script("do a.\n", [templates(true)], Out, _),
    assertion(has(Out, "    * template com(v(do,[]),nil,f(a,[]),tskpln([],[],[]))")).

test(templates_not_shown_by_default) :-
    run_script("do a.\n", Out, _),
    assertion(\+ has(Out, "* template")).

test(help_lists_keywords) :-
    run_script("help\n", Out, _),
    forall(member(K, ["world", "log", "list", "save", "consult", "end",
                      "exit", "help"]),
           assertion(has(Out, K))).

test(end_outside_teach_says_so) :-
    run_script("end\n", Out, _),
    assertion(has(Out, "no teach session open")).

test(world_without_model) :-
    run_script("world\n", Out, _),
    assertion(has(Out, "No world model")).

test(list_without_tasks) :-
    run_script("list\n", Out, _),
    assertion(has(Out, "No tasks have been taught.")).

test(save_then_consult_round_trip,
     [setup(tmp_file(tasks, F)), cleanup(delete_existing_(F))]) :-
    task_library_empty(L0),
    Head = com(v(grasp, []), nil, f(H, [loc(of, B, BL)]), tskpln([], [], [])),
    Body = [com(v(do, []), nil, f(H, [loc(of, B, BL)]), tskpln([], [], []))],
    task_library_add(task(Head, Body, ['HEAD'=H, 'BOLT'=B, 'BOLT_LOC'=BL]),
                     L0, L),
    format(string(Script), "save ~w\n", [F]),
    run_script(Script, [library(L)], Out, _),
    assertion(has(Out, "saved 1 task clause(s)")),
    read_file_to_string(F, Text, []),
    assertion(has(Text, "f(HEAD, [loc(of, BOLT, BOLT_LOC)])")),
    task_file_consult(F, [do], L0, L1, N),
    assertion(N == 1),
    task_library_tasks(L1, [task(H1, B1, _)]),
    assertion(H1-B1 =@= Head-Body).

test(consult_keyword_asks_for_file_and_loads,
     [setup(tmp_file(tasks, F)), cleanup(delete_existing_(F))]) :-
    write_file_(F, "com(v(two,[]),nil,f(X,[]),tskpln([],[],[])) :-\n\c
                    com(v(do,[]),nil,f(X,[]),tskpln([],[],[])).\n"),
    format(string(Script), "consult\n~w\nlist\n", [F]),
    run_script(Script, Out, Session),
    session_library(Session, Lib),
    task_library_verbs(Lib, Vs),
    assertion(Vs == [two]),
    assertion(has(Out, "consulted")),
    assertion(has(Out, "com(v(two, []), nil, f(X, []), tskpln([], [], []))")),
    assertion(has(Out, "    com(v(do, []), nil, f(X, []), tskpln([], [], [])).")).

test(tasks_option_consults_at_start,
     [setup(tmp_file(tasks, F)), cleanup(delete_existing_(F))]) :-
    write_file_(F, "com(v(two,[]),nil,f(X,[]),tskpln([],[],[])) :-\n\c
                    com(v(do,[]),nil,f(X,[]),tskpln([],[],[])), !.\n"),
    run_script("two z.\n", [tasks(F)], _, Session),
    session_state(Session, S),
    assertion(S == [z]).

test(hostile_file_refused_with_line_and_library_unchanged,
     [setup(tmp_file(tasks, F)), cleanup(delete_existing_(F))]) :-
    write_file_(F, "com(v(ok,[]),nil,nil,tskpln([],[],[])) :-\n\c
                    com(v(do,[]),nil,nil,tskpln([],[],[])).\n\c
                    :- shell('touch /tmp/pwned').\n"),
    format(string(Script), "consult ~w\n", [F]),
    run_script(Script, Out, Session),
    session_library(Session, Lib),
    task_library_verbs(Lib, Vs),
    assertion(Vs == []),
    assertion(has(Out, ":3: task file refused, nothing loaded: a directive")).

test(file_refuses_arbitrary_goal, [error(tskmstr(bad_task_file(_, 1, R)))]) :-
    tmp_file(tasks, F),
    write_file_(F, "com(v(ok,[]),nil,nil,tskpln([],[],[])) :- halt.\n"),
    task_library_empty(L0),
    call_cleanup(task_file_consult(F, L0, _, _), delete_file(F)),
    assertion(R = not_a_command(halt)).

test(file_refuses_unknown_verb,
     [error(tskmstr(bad_task_file(_, 1, unknown_verb(fly))))]) :-
    tmp_file(tasks, F),
    write_file_(F, "com(v(ok,[]),nil,nil,tskpln([],[],[])) :-\n\c
                    com(v(fly,[]),nil,nil,tskpln([],[],[])).\n"),
    task_library_empty(L0),
    call_cleanup(task_file_consult(F, L0, _, _), delete_file(F)).

test(file_refuses_syntax_error,
     [error(tskmstr(bad_task_file(_, _, syntax_error(_))))]) :-
    tmp_file(tasks, F),
    write_file_(F, "com(v(ok,[]),nil,nil :- .\n"),
    task_library_empty(L0),
    call_cleanup(task_file_consult(F, L0, _, _), delete_file(F)).

test(missing_file_reported_session_continues, [S == [a]]) :-
    run_script("consult /nonexistent/tasks.pl\ndo a.\n", Out, Session),
    session_state(Session, S),
    assertion(has(Out, "* Error: ")).

:- end_tests(repl_session).

write_file_(F, Text) :-
    setup_call_cleanup(open(F, write, S), write(S, Text), close(S)).

delete_existing_(F) :-
    (   exists_file(F)
    ->  delete_file(F)
    ;   true
    ).

% Every line the dialogue writes is an event its subscribers get too
% (line/2, prompt/2): rendered in order they are the output, byte for
% byte, with each line on its channel.
:- begin_tests(repl_dialogue_events).

events_script_(Script, Out, Events) :-
    services(Sv, [parse(parse), primitives(prims), shutdown(shutdown),
                 primitive_verbs([do, fail])]),
    port_collector([], Sub),
    new_memory_file(M),
    setup_call_cleanup(
        ( open_string(Script, In),
          open_memory_file(M, write, OutS)
        ),
        ( dialogue_open([in(In), out(OutS), mode(batch),
                         subscribers([Sub])], D),
          session_new(D, Sv, [state([])], S0),
          session_run(S0, _)
        ),
        ( close(In), close(OutS) )),
    memory_file_to_string(M, Out),
    free_memory_file(M),
    port_events(Sub, Events).

rendered_(line(_, Text), S) :-
    format(string(S), "~s~n", [Text]).
rendered_(prompt(P, L), S) :-
    format(string(S), "~w~s~n", [P, L]).

test(the_events_are_the_output) :-
    events_script_("do a.\nhelp\nbad.\nundo\nfoo bar baz\n", Out, Es),
    maplist(rendered_, Es, Ss),
    atomic_list_concat(Ss, All),
    atom_string(All, AllS),
    assertion(AllS == Out),
    assertion(memberchk(prompt("> ", "do a."), Es)),
    assertion(memberchk(line(system, "    * Syntax : ok"), Es)),
    assertion(memberchk(line(system, "      - <done> a"), Es)),
    assertion(memberchk(line(command, "Ok"), Es)).

test(a_line_event_is_rendered_and_passed_on) :-
    port_collector([], Sub),
    open_string("", In),
    with_output_to(string(Out),
                   ( current_output(O),
                     dialogue_open([in(In), out(O), mode(batch),
                                    subscribers([Sub])], D),
                     dialogue_port(D, P),
                     port_emit(P, line(command, "T6 = up")),
                     port_emit(P, line(system, "    * tool affixed")),
                     port_emit(P, prompt("> ", "find the disk."))
                   )),
    assertion(Out == "T6 = up\n    * tool affixed\n> find the disk.\n"),
    port_events(Sub, Es),
    assertion(Es == [ line(command, "T6 = up"),
                      line(system, "    * tool affixed"),
                      prompt("> ", "find the disk.")
                    ]).

test(a_line_on_no_channel, [error(domain_error(dialogue_channel, other))]) :-
    open_string("", In),
    open_null_stream(O),
    dialogue_open([in(In), out(O), mode(batch)], D),
    dialogue_event(D, line(other, "x")).

test(subscribers_must_be_a_list, [error(type_error(list, x))]) :-
    dialogue_open([subscribers(x)], _).

% In a terminal the prompt and the line are editline's and the
% terminal's: nothing is written, the subscribers are told.
test(a_terminal_line_is_told_not_written) :-
    port_collector([], Sub),
    open_string("find the plate.\n", In),
    prompt(Old, Old),
    with_output_to(string(Out),
                   ( current_output(O),
                     dialogue_open([in(In), out(O), mode(terminal),
                                    subscribers([Sub])], D),
                     dialogue_read_command(D, "> ", _)
                   )),
    assertion(Out == ""),
    port_events(Sub, Es),
    assertion(Es == [prompt("> ", "find the plate.")]).

:- end_tests(repl_dialogue_events).

:- begin_tests(repl_dialogue_output).

test(dialogue_output_is_its_stream, S == Out) :-
    open_string("", In),
    open_null_stream(Out),
    dialogue_open([in(In), out(Out), mode(batch)], D),
    dialogue_output(D, S),
    close(Out).

:- end_tests(repl_dialogue_output).

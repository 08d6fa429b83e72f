/*  The launcher on a real terminal (a pseudo-terminal whose slave is the
    REPL's controlling terminal, `stty sane`, editline on): Ctrl-C at the
    empty prompt draws the prompt again, Ctrl-C at a y/n question cancels
    it (the next line is not its answer), and answers are kept out of the
    editline history (prolog/repl/terminal_input.pl, issue 17).
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(lists)).
:- use_module('../../prolog/links/link').
:- use_module('../fixtures/repl_fixture').
:- use_module(library(http/websocket)).

% A REPL on a new pty: term(In, Out, Pid, Link), once its prompt is up
% (Start: what it wrote until then).
terminal(T) :-
    terminal('--no-view', T, _).

terminal(ViewArgs, term(In, Out, Pid, L), Start) :-
    link_create_pty(L, Slave, []),
    L = link(_, In, Out, _, _, _),
    format(atom(Cmd), 'exec setsid -c sh -c "stty sane; exec swipl \c
                       prolog/tskmstr.pl --vision none --journal none \c
                       ~w" <~w >~w 2>&1', [ViewArgs, Slave, Slave]),
    process_create(path(sh), ['-c', Cmd], [process(Pid)]),
    until(In, "> ", 30, Start).

close_terminal(term(_, Out, Pid, L)) :-
    catch(( format(Out, "exit\r", []), flush_output(Out) ), _, true),
    catch(process_wait(Pid, _, [timeout(10)]), _, true),
    catch(process_kill(Pid, kill), _, true),
    catch(link_close(L), _, true).

% (A pause first: the REPL is reading, not only showing its prompt.)
type(term(_, Out, _, _), Text) :-
    sleep(0.3),
    format(Out, "~s", [Text]),
    flush_output(Out).

% until(+In, +Sub, +Seconds, -Text): read until Text (all read) ends with
% Sub (a prompt or a question: the REPL then waits), or Seconds pass.
until(In, Sub, Secs, Text) :-
    get_time(T0),
    End is T0 + Secs,
    until_(In, Sub, End, [], Codes),
    string_codes(Text, Codes).

until_(In, Sub, End, Acc, Codes) :-
    string_codes(S, Acc),
    (   sub_string(S, _, _, 0, Sub)
    ->  Codes = Acc
    ;   get_time(Now),
        Left is End - Now,
        Left > 0,
        wait_for_input([In], [_], Left)
    ->  get_code(In, C),
        (   C == -1
        ->  Codes = Acc
        ;   read_pending_codes(In, More, []),
            append([Acc, [C], More], Acc1),
            until_(In, Sub, End, Acc1, Codes)
        )
    ;   Codes = Acc
    ).

:- begin_tests(repl_terminal, [condition(tools_)]).

tools_ :-
    forall(member(T, [setsid, stty]),
           catch(absolute_file_name(path(T), _, [access(execute)]), _, fail)).

test(ctrl_c_at_the_empty_prompt_draws_the_prompt_again,
     [setup(terminal(T)), cleanup(close_terminal(T))]) :-
    T = term(In, _, _, _),
    type(T, "\x03\"),
    until(In, "> ", 3, After),
    assertion(has(After, "> ")),
    type(T, "find the plate.\r"),
    until(In, "Ok\r\n> ", 10, Out),
    assertion(has(Out, "The plate is at :")).

% Before: the line typed after the Ctrl-C was taken as the answer.
test(ctrl_c_at_a_question_cancels_it,
     [setup(terminal(T)), cleanup(close_terminal(T))]) :-
    T = term(In, _, _, _),
    type(T, "lift the plate.\r"),
    until(In, "Teach mode?(y/n)", 10, _),
    type(T, "\x03\"),
    until(In, "(press Enter)\r\n", 3, C),
    assertion(has(C, "question cancelled")),
    type(T, "\r"),
    until(In, "> ", 5, I),
    assertion(has(I, "Interrupted")),
    type(T, "find the plate.\r"),
    until(In, "Ok\r\n> ", 10, Out),
    assertion(has(Out, "The plate is at :")),
    assertion(\+ has(Out, "Please answer y or n")).

% Before: the up arrow after answering n recalled "n".
test(answers_are_kept_out_of_the_history,
     [setup(terminal(T)), cleanup(close_terminal(T))]) :-
    T = term(In, _, _, _),
    type(T, "lift the plate.\r"),
    until(In, "Teach mode?(y/n)", 10, _),
    type(T, "n\r"),
    until(In, "> ", 5, _),
    type(T, "\e[A"),
    until(In, "lift the plate.", 3, Recalled),
    assertion(has(Recalled, "lift the plate.")),
    type(T, "\x15\"),                      % ^U: the line is not run
    until(In, "> ", 2, _).

% The view's transcript of a terminal session: the prompt and the line
% typed (editline's and the terminal's echo, not written by the
% session) and Ctrl-C's line come as the dialogue's events all the same.
test(the_views_transcript_of_a_terminal,
     [setup(terminal('--view 0', T, Start)), cleanup(close_terminal(T))]) :-
    T = term(In, _, _, _),
    once(sub_string(Start, B, _, _, "http://")),
    sub_string(Start, B, _, 0, Rest0),
    split_string(Rest0, "\r\n", "", [URL|_]),
    type(T, "lift the plate.\r"),
    until(In, "Teach mode?(y/n)", 10, _),
    type(T, "\x03\"),
    until(In, "(press Enter)\r\n", 3, _),
    type(T, "\r"),
    until(In, "> ", 5, _),
    view_lines_(URL, Lines),
    assertion(memberchk("> lift the plate.", Lines)),
    assertion(memberchk("    * question cancelled: the command is \c
                         stopped (press Enter)", Lines)),
    assertion(memberchk("    * Interrupted: the rest of the command was \c
                         not executed", Lines)).

:- end_tests(repl_terminal).

% The transcript a websocket client of the view at URL gets on joining.
view_lines_(URL, Lines) :-
    atomic_list_concat([Base, Query], '/?', URL),
    atomic_list_concat([_, HostPort], '//', Base),
    format(atom(WSU), "ws://~w/ws?~w", [HostPort, Query]),
    http_open_websocket(WSU, WS, []),
    call_cleanup(ws_lines_(WS, Lines),
                 catch(ws_close(WS, 1000, "done"), _, true)).

ws_lines_(WS, Lines) :-
    ws_receive(WS, M, [format(json)]),
    (   get_dict(data, M, D),
        is_dict(D),
        get_dict(kind, D, "lines")
    ->  get_dict(lines, D, Lines)
    ;   ws_lines_(WS, Lines)
    ).

/*  The input guard (prolog/language/input_guard.pl, issue 17) and the
    dialogue reading through it: control characters refused whole and
    shown escaped, long lines and words refused at once, a NUL no longer
    splits a line.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(memfile)).
:- use_module('../../prolog/language/input_guard').
:- use_module('../../prolog/repl/dialogue').
:- use_module('../fixtures/repl_fixture').

% The lines a batch dialogue reads from Text, and what it wrote.
dialogue_lines(Text, Lines, Out) :-
    new_memory_file(M),
    open_string(Text, In),
    setup_call_cleanup(
        open_memory_file(M, write, O),
        ( dialogue_open([in(In), out(O), mode(batch)], D),
          read_all_(D, Lines) ),
        close(O)),
    memory_file_to_string(M, Out),
    free_memory_file(M).

read_all_(D, Lines) :-
    dialogue_read_command(D, "> ", L),
    (   L == end_of_file
    ->  Lines = []
    ;   Lines = [L|Ls],
        read_all_(D, Ls)
    ).

no_raw_controls(S) :-
    string_codes(S, Cs),
    \+ ( member(C, Cs), C < 32, C \== 0'\n ).

:- begin_tests(repl_input_guard).

test(plain_line_accepted, [R == ok("open the gripper.")]) :-
    string_codes("open the gripper.", Cs),
    input_guard_check(Cs, R).

test(tab_is_a_blank_and_crlf_end_dropped, [R == ok("open the gripper.")]) :-
    string_codes("open the\tgripper.\r", Cs),
    input_guard_check(Cs, R).

test(nul_refused_with_its_column, [R == refused(control(0, 16))]) :-
    string_codes("open the gripper\u0000 10 units.", Cs),
    input_guard_check(Cs, R).

test(controls_refused, [Rs == [control(1, 1), control(27, 0), control(127, 2),
                               control(0x9b, 0), control(0'\r, 1)]]) :-
    maplist([S, R]>>( string_codes(S, Cs), input_guard_check(Cs, refused(R)) ),
            ["a\u0001b", "\e[2J", "ab\u007f", "\u009b2J", "a\rb"], Rs).

test(escapes, [Ts == ["\\x00", "^A", "^[", "^?", "\\x9b", "a"]]) :-
    maplist(input_guard_escape, [0, 1, 27, 127, 0x9b, 0'a], Ts).

test(long_line_refused, [R == refused(too_long(5000, 2000))]) :-
    length(Cs, 5000),
    maplist(=(0'a), Cs),
    input_guard_check(Cs, R).

test(long_word_refused, [R == refused(word_too_long(300, 256, 4))]) :-
    length(W, 300),
    maplist(=(0'x), W),
    append(`the `, W, Cs0),
    append(Cs0, ` end`, Cs),
    input_guard_check(Cs, R).

test(shown_is_cut_short_and_escaped) :-
    length(W, 100000),
    maplist(=(0'x), W),
    input_guard_shown([0'a, 0|W], S),
    assertion(string_length(S, L)), string_length(S, L),
    assertion(L < 120),
    assertion(has(S, "a\\x00xxx")),
    assertion(has(S, "(100,002 characters)")).

% Through the dialogue: the NUL line is refused whole (nothing of it is
% returned) and echoed escaped; the next line is read in its place.
test(dialogue_refuses_a_nul_line_whole) :-
    dialogue_lines("open the gripper\u0000 10 units.\nfind the plate.\n",
                   Lines, Out),
    assertion(Lines == ["find the plate."]),
    assertion(has(Out, "> open the gripper\\x00 10 units.\n")),
    assertion(has(Out, "Error: Line refused, nothing was run: a control \c
                        character \\x00 at column 16")),
    assertion(no_raw_controls(Out)).

test(dialogue_never_echoes_escape_sequences) :-
    dialogue_lines("\e[2J\e]0;title\u0007\nexit\n", Lines, Out),
    assertion(Lines == ["exit"]),
    assertion(no_raw_controls(Out)),
    assertion(has(Out, "^[[2J^[]0;title^G")).

test(dialogue_refuses_a_100kb_word_without_echoing_it) :-
    length(W, 100000),
    maplist(=(0'x), W),
    string_codes(Word, W),
    format(string(In), "open the ~s.\nexit\n", [Word]),
    dialogue_lines(In, Lines, Out),
    assertion(Lines == ["exit"]),
    string_length(Out, L),
    assertion(L < 1000),
    assertion(has(Out, "more than the 2,000 a line may have")).

test(yes_no_question_refuses_a_control_answer) :-
    new_memory_file(M),
    open_string("y\u0000\nn\n", In),
    setup_call_cleanup(
        open_memory_file(M, write, O),
        ( dialogue_open([in(In), out(O), mode(batch)], D),
          dialogue_ask_yn(D, "Go?(y/n)", A) ),
        close(O)),
    memory_file_to_string(M, Out),
    assertion(A == no),
    assertion(has(Out, "Line refused")).

:- end_tests(repl_input_guard).

/*  The templates tool behind `tskmstr --templates` (issue 4).
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(memfile)).
:- use_module('../../prolog/language/templates_tool').

:- begin_tests(language_templates_tool).

run_tool_(Input, Out, Err, Errors) :-
    open_string(Input, In),
    new_memory_file(MO), new_memory_file(ME),
    open_memory_file(MO, write, O),
    open_memory_file(ME, write, E),
    templates_tool(In, O, E, [], Errors),
    close(O), close(E), close(In),
    memory_file_to_string(MO, Out),
    memory_file_to_string(ME, Err),
    free_memory_file(MO), free_memory_file(ME).

test(templates_one_per_line_and_errors_go_on,
     [Out, Err, Errors] ==
     [ "com(v(grasp,[]),nil,f(box,[]),nil).\ncom(v(place,[]),nil,f(box,[loc(on,pallet,[])]),nil).\ncom(v(open,[]),nil,f(box,[loc(on,pallet,[])]),nil).\n",
       "Line 3: Unknown word 'gripepr' at column 9; did you mean 'gripper'?\n",
       1 ]) :-
    run_tool_("Grasp the box and place it on the pallet.\n\nmove the gripepr.\nopen it.\n",
              Out, Err, Errors).

test(output_reads_back_as_terms, Ts == [com(v(move, []), nil, f(handle, []),
                                        tskpln(nil, nil, [gl1(to, dim7(17, 0, 0, 0, 180, 0, 0))]))]) :-
    run_tool_("Move the handle to xyzrpyg(17,0,0,0,180,0,0).\n", Out, "", 0),
    term_string(T, Out),
    Ts = [T].

test(syntax_error_with_column_on_stderr, Err == "Line 1: Syntax error at column 8: the sentence ends too early; expected an adjective, an adverb, a coordinate space (xyzrpyg, position), a noun, a pronoun, a number or a vector such as (1,2,3)\n") :-
    run_tool_("move the\n", "", Err, 1).

test(streams_are_checked, error(type_error(stream, nowhere), _)) :-
    templates_tool(user_input, nowhere, user_error, [], _).

test(command_line_exit_status, Status-Out == 1-"com(v(close,[]),nil,f(gripper,[]),nil).\n") :-
    process_create(path(swipl), ['prolog/tskmstr.pl', '--templates'],
                   [stdin(pipe(In)), stdout(pipe(O)), stderr(null),
                    process(Pid)]),
    format(In, "close the gripper.~ngrasp it zz.~n", []),
    close(In),
    read_string(O, _, Out),
    close(O),
    process_wait(Pid, exit(Status)).

:- end_tests(language_templates_tool).

/*  make fuzz-input: 100,000 random input lines through what the session
    does with a line before anything moves, in process: the input guard
    (prolog/language/input_guard.pl), the session's parse service (scanner,
    parser, semantics with the demo cell's words, prolog/repl/parse_service.pl)
    and the primitive forms (prolog/tasks/primitive_forms.pl: the action
    each template asks for, in mm and degrees).

        swipl tests/fuzz/fuzz_input.pl [SEED [N]]   (default: a new seed,
                                                     100,000 lines)

    Lines mix dictionary words, the cell's nouns, numbers (huge, tiny,
    negative, 40-digit, exponents), punctuation, control bytes, NULs,
    escape sequences, C1 controls, long words and long lines.  Every line
    must end, within 2 s, in: refused by the guard, a syntax error, a
    documented error (error(tskmstr(_), _)), or templates whose
    primitive actions are computed or refused with a documented error.
    Anything else (another exception, a failure, a timeout) is a crash.
    A line with a control character that passes the guard is a crash
    too.  Target: 0 crashes.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module('../../prolog/paths').
:- use_module('../../prolog/language/input_guard').
:- use_module('../../prolog/repl/parse_service').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/language/dictionary').
:- use_module('../../prolog/tasks/primitive_forms').
:- use_module(fuzz_args).

:- initialization(main, main).

main(Argv) :-
    fuzz_args(fuzz_input, Argv, [100000], Seed-[N]),
    cell_load(tskmstr(cells/demo), Cell),
    language_parser(Cell, Parser),
    cell_dictionary(Cell, Dict),
    dictionary_words(Dict, Words),
    Pool =.. [pool|Words],
    get_time(T0),
    numlist(1, N, Is),
    foldl(one_(Parser, Pool), Is, c(0, 0, 0, 0, 0, 0.0), C),
    get_time(T1),
    C = c(Refused, Syntax, Doc, Ran, Crashes, Max),
    Secs is T1 - T0,
    format("fuzz_input: ~D lines in ~1f s: ~D refused by the input guard, \c
            ~D syntax errors, ~D documented errors, ~D parsed to actions; \c
            slowest ~3f s; ~d crashes (target 0); seed ~d~n",
           [N, Secs, Refused, Syntax, Doc, Ran, Max, Crashes, Seed]),
    (   Crashes =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

one_(Parser, Pool, I, c(R0, S0, D0, A0, X0, M0), c(R, S, D, A, X, M)) :-
    random_line_(Pool, Codes),
    statistics(cputime, T0),
    catch(call_with_time_limit(2.0, line_(Parser, Codes, Kind)), E,
          Kind = crash(E)),
    statistics(cputime, T1),
    M is max(M0, T1 - T0),
    count_(Kind, I, Codes, c(R0, S0, D0, A0, X0), c(R, S, D, A, X)).

count_(refused, _, _, c(R0, S, D, A, X), c(R, S, D, A, X)) :- R is R0 + 1.
count_(syntax, _, _, c(R, S0, D, A, X), c(R, S, D, A, X)) :- S is S0 + 1.
count_(documented, _, _, c(R, S, D0, A, X), c(R, S, D, A, X)) :- D is D0 + 1.
count_(actions, _, _, c(R, S, D, A0, X), c(R, S, D, A, X)) :- A is A0 + 1.
count_(crash(E), I, Codes, c(R, S, D, A, X0), c(R, S, D, A, X)) :-
    X is X0 + 1,
    input_guard_shown(Codes, Shown),
    format("CRASH on line ~d: \"~s\": ~q~n", [I, Shown, E]).

% What happens to one line; Kind refused | syntax | documented | actions,
% or an exception.
line_(Parser, Codes, Kind) :-
    input_guard_check(Codes, R),
    (   R = refused(_)
    ->  Kind = refused
    ;   R = ok(Line),
        (   member(C, Codes), control_code_(C)
        ->  throw(control_passed_the_guard)
        ;   true
        ),
        catch(call(Parser, Line, none, Templates, _), E, true),
        (   var(Templates), var(E)
        ->  throw(parse_failed)
        ;   nonvar(E)
        ->  error_kind_(E, Kind)
        ;   catch(( maplist(action_, Templates), Kind = actions ), E2,
                  error_kind_(E2, Kind))
        )
    ).

control_code_(C) :- C < 32, C =\= 0'\t, C =\= 0'\r.
control_code_(127).
control_code_(C) :- C >= 0x80, C =< 0x9f.

error_kind_(error(syntax_error(_), _), syntax) :- !.
error_kind_(error(tskmstr(_), _), documented) :- !.
error_kind_(E, _) :-
    throw(E).

% The action a primitive template asks for (non-primitive templates are
% taught tasks: nothing to compute here).
action_(T) :-
    (   T = com(v(V, _), _, _, _),
        atom(V),
        primitive_verb(V)
    ->  (   catch(primitive_action(T, _), E, true)
        ->  (   var(E)
            ->  true
            ;   E = error(tskmstr(_), _)
            ->  true
            ;   throw(E)
            )
        ;   true                      % not a form of that primitive
        )
    ;   true
    ).

% A random line: a command of table 5.5 with random numbers (huge ones
% too), word salad, word salad with control bytes, now and then a long
% word or a long line.
random_line_(Pool, Codes) :-
    random(P),
    (   P < 0.002
    ->  random_between(300, 120000, L),
        length(Codes, L),
        maplist(=(0'x), Codes)
    ;   P < 0.004
    ->  random_between(2001, 20000, K),
        findall(C, ( between(1, K, J), C is 0'a + J mod 3 ), Codes)
    ;   P < 0.40
    ->  command_line_(Codes0),
        maybe_control_(0.2, Codes0, Codes)
    ;   random_between(1, 25, N),
        length(Pieces, N),
        maplist(piece_(Pool), Pieces),
        atomic_list_concat(Pieces, Atom),
        atom_codes(Atom, Codes0),
        maybe_control_(0.35, Codes0, Codes)
    ).

% With probability P, a control piece inserted at a random place.
maybe_control_(P, Codes0, Codes) :-
    random(X),
    (   X < P
    ->  control_piece_(CP),
        atom_codes(CP, CC),
        length(Codes0, L),
        random_between(0, L, At),
        length(Front, At),
        append(Front, Back, Codes0),
        append([Front, CC, Back], Codes)
    ;   Codes = Codes0
    ).

command_line_(Codes) :-
    random_member(Form,
        [ "roll the gripper ~w degrees.", "pitch the gripper ~w radians.",
          "yaw the gripper ~w degrees clockwise.",
          "open the gripper ~w units.", "close the gripper ~w units.",
          "move the gripper up ~w inches.", "move the disk left ~w cm.",
          "move the gripper forward ~w mm.",
          "move the robot to position(~w,~w,~w,~w,~w,~w).",
          "move the robot to position(~w,~w,~w,~w,~w,~w,~w).",
          "move the gripper to xyzrpyg(~w,~w,~w,~w,~w,~w).",
          "move the gripper to xyzrpyg(~w,~w,~w,~w,~w,~w,~w).",
          "assign far to xyzrpyg(~w,~w,~w,~w,~w,~w).",
          "open and close the gripper ~w units and ~w units.",
          "if the bolt1 is on the pallet, roll the gripper ~w degrees."
        ]),
    aggregate_all(count, sub_string(Form, _, _, _, "~w"), K),
    length(Ns, K),
    maplist([N]>>( number_piece_(P0), atom_string(P0, S0),
                   split_string(S0, "", " ", [N]) ), Ns),
    format(string(S), Form, Ns),
    string_codes(S, Codes).

piece_(Pool, Piece) :-
    random_between(1, 100, K),
    (   K =< 50
    ->  functor(Pool, _, PN),
        random_between(1, PN, I),
        arg(I, Pool, W),
        atom_concat(W, ' ', Piece)
    ;   K =< 65
    ->  number_piece_(Piece)
    ;   K =< 75
    ->  random_member(Piece, ['. ', ', ', ' and ', ' then ', '(', ')',
                              ',', '.', ' the ', ' of ', ' if ', ' not ',
                              ' units', ' degrees', ' inches', ' mm',
                              ' radians', ' cm', 'xyzrpyg(', 'position('])
    ;   K =< 95
    ->  random_between(32, 126, C),
        atom_codes(Piece, [C])
    ;   random_between(0xa0, 0x2fff, C),
        atom_codes(Piece, [C])
    ).

number_piece_(Piece) :-
    random_member(F, [int, huge, float, exp, neg, digits, tiny]),
    (   F == int
    ->  random_between(0, 1000, N)
    ;   F == huge
    ->  random_member(N, [99999999999999999999, 1.0e308,
                          1.7976931348623157e308,
                          18446744073709551616, 2147483648])
    ;   F == float
    ->  random(X), N is X * 1000
    ;   F == exp
    ->  random_member(N, ['1e999', '1.5e-400', '2e10', '1E+5', '.5e3'])
    ;   F == neg
    ->  random_between(-100000, -1, N)
    ;   F == digits
    ->  length(Ds, 40),
        maplist([D]>>random_between(0'0, 0'9, D), Ds),
        atom_codes(N, Ds)
    ;   random_member(N, ['0.0000000000000000001', '-0', '0x1F', '1_000',
                          'inf', 'nan', '1.0Inf'])
    ),
    format(atom(Piece), '~w ', [N]).

control_piece_(Piece) :-
    random_member(Piece0, [nul, soh, esc_csi, esc_osc, del, c1, bell, bs,
                           cr, vt, ff, ctrl_z]),
    control_text_(Piece0, Codes),
    atom_codes(Piece, Codes).

control_text_(nul, [0]).
control_text_(soh, [1]).
control_text_(esc_csi, [27, 0'[, 0'2, 0'J]).
control_text_(esc_osc, [27, 0'], 0'0, 0';, 0'x, 7]).
control_text_(del, [127]).
control_text_(c1, [0x9b]).
control_text_(bell, [7]).
control_text_(bs, [8]).
control_text_(cr, [13, 0'x]).
control_text_(vt, [11]).
control_text_(ff, [12]).
control_text_(ctrl_z, [26]).

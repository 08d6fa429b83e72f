/*  Issue 17, section 2: values out of any sane range, fractional units,
    the --templates guard and `list FILE`.  The motions run as English
    sessions on the simulated cell; the simulator's log shows that no
    controller byte was sent for a refused value.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module('../../prolog/repl/session').
:- use_module('../../prolog/language/input_guard').
:- use_module('../../prolog/sim/sim_cell').
:- use_module('../dialogues/run_session').
:- use_module('../fixtures/repl_fixture').

% sent(+Script, -Out, -Lines): Script as a session on the shared cell;
% Lines the lines the simulated controller received meanwhile (but
% MANIP, the host's question of where the arm is).
sent(Script, Out, Lines) :-
    cell_script_sent([vision(none)], Script, [], Out, _, Lines).

:- begin_tests(repl_ranges, [cleanup(close_shared_cells)]).

% It ran as a turn of -80 degrees.
test(huge_roll_refused_nothing_sent) :-
    sent("roll the gripper 99999999999999999999 degrees.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "99999999999999999999 degrees is more than a \c
                        full turn (at most 360 degrees")),
    assertion(\+ has(Out, "T6 =")).

test(radians_beyond_a_turn_refused) :-
    sent("roll the gripper 7 radians.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "7 radians is more than a full turn")).

test(a_full_turn_is_allowed) :-
    sent("pitch the gripper 360 degrees.\n", Out, Lines),
    assertion(has(Out, "Ok")),
    assertion(Lines = [_|_]).

test(xyzrpy_angle_beyond_a_turn_refused) :-
    sent("move the gripper to xyzrpy(17, 0, 10, 0, 0, 720).\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "720 degrees is more than a full turn")).

% It went to the IK, which said only that the target is out of reach.
test(huge_move_by_refused_before_the_ik) :-
    sent("move the gripper 99999 mm up.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "A move by (0.0, 0.0, 99999.0) mm is 99999.0 mm \c
                        long, beyond the cell's extent (3000 mm")),
    assertion(\+ has(Out, "Out of reach")).

test(huge_inches_move_by_refused) :-
    sent("move the gripper forward 99999999999999999999 inches.\n", Out,
         Lines),
    assertion(Lines == []),
    assertion(has(Out, "beyond the cell's extent")).

test(far_xyzrpy_refused_before_the_ik) :-
    sent("move the gripper to xyzrpy(200, 0, 10, 0, 0, 180).\n", Out,
         Lines),
    assertion(Lines == []),
    assertion(has(Out, "The position x 200.00 y 0.00 z 10.00 in is \c
                        5086.3 mm from the robot's base, beyond")).

test(small_move_by_still_runs) :-
    sent("move the gripper 2 inches up.\nmove the gripper 2 inches down.\n",
         Out, Lines),
    assertion(\+ has(Out, "extent")),
    assertion(Lines = [_, _|_]).

% make fuzz-input: the conversion to mm or degrees overflowed a float
% (evaluation_error(float_overflow), not a documented error).
test(number_beyond_a_float_refused) :-
    sent("move the gripper up 1.0e+308 inches.\n\c
          pitch the gripper 1.7976931348623157e+308 radians.\n\c
          move the gripper to xyzrpy(1.0e307, 0, 0, 0, 0, 0).\n", Out,
         Lines),
    assertion(Lines == []),
    assertion(has(Out, "1.0e+308 inches is too large a number")),
    assertion(has(Out, "1.7976931348623157e+308 radians is too large")),
    assertion(has(Out, "1.0e+307 inches is too large")),
    assertion(\+ has(Out, "float_overflow")).

% The parser's metres (N*1000 mm) overflowed a float too.
test(metres_beyond_a_float_refused) :-
    sent("move the gripper up 1.0e308 m.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "1.0e+308 metres is too large a number")),
    assertion(\+ has(Out, "float_overflow")).

% The squares of a large move are beyond a float: refused without them.
test(move_too_large_to_square_refused) :-
    sent("move the gripper up 1.0e+300 inches.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "A move by (0.0, 0.0, 2.540e+301) mm is longer than \c
                        the cell's extent")),
    assertion(\+ has(Out, "float_overflow")).

% It sent OPEN 11.
test(fractional_gripper_units_refused) :-
    sent("open the gripper 10.5 units.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "10.5 gripper units: the gripper takes whole \c
                        units")).

test(whole_float_gripper_units_accepted) :-
    sent("open the gripper 40.0 units.\n", Out, Lines),
    assertion(has(Out, "Ok")),
    assertion(memberchk("OPEN 40", Lines)).

% A whole number written as a float, however large, is a whole number:
% the gripper's range refuses it, not the fraction check.
test(huge_whole_float_gripper_units_out_of_range) :-
    sent("open the gripper 100000000000000000000.0 units.\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "gripper value 100000000000000000000 is outside")).

% Joints in hundredths of a degree: 0.5 was divided and rounded again.
test(fractional_joint_units_refused) :-
    sent("move the robot to position(0, 0, -9000, 0, -9000, 0.5).\n", Out,
         Lines),
    assertion(Lines == []),
    assertion(has(Out, "0.5: a robot position gives each joint in whole \c
                        hundredths")).

test(fractional_gripper_in_a_position_refused) :-
    sent("move the robot to position(0, 0, -9000, 0, -9000, 0, 10.5).\n",
         Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "10.5 gripper units")).

% The teach-time dry run refuses the same values, and nothing is sent.
test(teach_dry_run_refuses_a_huge_roll) :-
    sent("twirl the gripper.\ny\ny\ny\ny\nroll the gripper 99999 degrees.\n\c
          move the gripper 99999 mm up.\nroll the gripper 5 degrees.\n\c
          end\nn\n", Out, Lines),
    assertion(Lines == []),
    assertion(has(Out, "99999 degrees is more than a full turn")),
    assertion(has(Out, "beyond the cell's extent")),
    assertion(has(Out, "task twirl taught: 1 step(s)")).

% `list FILE` printed the file's bytes raw.
test(list_escapes_control_bytes) :-
    tmp_file(ctl, F),
    setup_call_cleanup(open(F, write, S),
                       format(S, "a\tb\e[31mred\u0000z\r\nnext\u0007~n", []),
                       close(S)),
    format(string(Script), "list ~w\n", [F]),
    sent(Script, Out, _),
    delete_file(F),
    assertion(has(Out, "a\tb^[[31mred\\x00z\nnext^G\n")),
    assertion(\+ has(Out, "\e")),
    assertion(\+ has(Out, "\u0000")),
    assertion(\+ has(Out, "\u0007")),
    assertion(\+ has(Out, "\r")).

test(text_escape) :-
    input_guard_text("x\u0001y\r\n\u009bz\n", T),
    assertion(T == "x^Ay\n\\x9bz\n").

% --templates split a line at a NUL and parsed the first half.
test(templates_tool_refuses_a_nul_line) :-
    launcher_run_split(['--templates'],
                       "open the gripper\u0000 10 units.\nclose the gripper.\n",
                       Out, Err, St),
    assertion(St == exit(1)),
    assertion(has(Err, "Line 1: Line refused, nothing was run: a control \c
                        character \\x00 at column 16")),
    assertion(\+ has(Out, "open")),
    assertion(has(Out, "com(v(close,[]),nil,f(gripper,[]),nil).")).

:- end_tests(repl_ranges).

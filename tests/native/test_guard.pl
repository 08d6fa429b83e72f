/*  The native boundary (c_ext/native_guard.hpp, c_ext/native_error.h,
    prolog/native.pl): each way a C++ core can fail reaches Prolog as
    error(tskmstr(native(Library, What, Detail)), _) with its words;
    nothing escapes; blob payloads are freed by atom garbage collection.
    The failures are real (a throw, an Eigen size check, ...) inside the
    test library c_ext/native_guard_test4pl.cpp; the kinematics and
    serial libraries' own use is tested in tests/kinematics/test_robot.pl and
    tests/links/test_link.pl.
*/
:- use_module('../../prolog/paths').
:- use_module('../../prolog/native').
:- use_module(library(plunit)).
:- use_foreign_library(tskmstr_foreign(native_guard_test4pl)).

native_error_(Goal, What, Detail) :-
    catch(Goal, error(tskmstr(native(Lib, What, Detail)), _), true),
    Lib == native_guard_test4pl.

words_(E, Text) :-
    phrase(prolog:message(E), Lines),
    with_output_to(string(Text0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Text0, "", "\n", [Text]).

:- begin_tests(native_guard).

test(success_and_failure_pass_through) :-
    native_test_raise(ok),
    \+ native_test_raise(fail).

test(std_exception, [W-D == exception-"the core gave up"]) :-
    native_error_(native_test_raise(exception), W, D).

test(bad_alloc_is_memory, [W-D == memory-"std::bad_alloc"]) :-
    native_error_(native_test_raise(memory), W, D).

test(eigen_size_check_is_assertion, [W == assertion]) :-
    native_error_(native_test_raise(assertion_size), W, D),
    assertion(sub_string(D, _, _, _, "rows()")).

test(eigen_index_check_is_assertion, [W == assertion]) :-
    native_error_(native_test_raise(assertion_index), W, D),
    assertion(string(D)).

% A short comma initializer is checked in a destructor: still caught.
test(eigen_comma_initializer_check_is_assertion, [W == assertion]) :-
    native_error_(native_test_raise(assertion_comma), W, D),
    assertion(sub_string(D, _, _, _, "Too few coefficients")).

test(failure_carries_its_what, [W-D == camera-"no frame in 2 s"]) :-
    native_error_(native_test_raise(failure), W, D).

test(non_std_exception_is_unknown, [W == unknown]) :-
    native_error_(native_test_raise(unknown), W, _).

test(classifier_names_the_what,
     [W-D == classified-"out of the camera's field"]) :-
    native_error_(native_test_classified, W, D).

test(errno_names_call_and_culprit,
     [W-D == open-"/dev/nothing: No such file or directory"]) :-
    native_error_(native_test_raise(errno), W, D).

test(argument_errors_stay_iso, [error(domain_error(native_test_kind, x))]) :-
    native_test_raise(x).

test(message_words) :-
    words_(error(tskmstr(native(kinematics4pl, memory, "std::bad_alloc")),
                 _), M),
    assertion(M == "kinematics4pl: out of memory"),
    words_(error(tskmstr(native(serial4pl, open, "/tmp: Is a directory")),
                 _), O),
    assertion(O == "serial4pl: open failed: /tmp: Is a directory"),
    words_(error(tskmstr(native(kinematics4pl, assertion, "a == b (x:1)")),
                 _), A),
    assertion(sub_string(A, _, _, _, "internal check failed")),
    words_(error(tskmstr(native(vision4pl, exception, "bad frame")), _), X),
    assertion(X == "vision4pl: bad frame").

test(blob_holds_its_payload, [V-S == 42-"<native_test_payload>(42)"]) :-
    native_test_payload(42, B),
    native_test_payload_value(B, V),
    format(string(S), "~w", [B]).

test(blob_type_is_checked, [error(type_error(native_test_payload, foo))]) :-
    native_test_payload_value(foo, _).

% Payloads no term refers to any more are destroyed by atom GC.
test(blob_payloads_freed_by_atom_gc) :-
    garbage_collect_atoms,
    native_test_payloads_alive(N0),
    forall(between(1, 1000, I), native_test_payload(I, _)),
    native_test_payloads_alive(N1),
    assertion(N1 >= N0 + 1000),
    Most is N0 + 10,
    assertion(payloads_collected_(Most, 50)).

% Atom GC may be deferred (another thread, e.g. the gc thread, scanning):
% ask again, a little later, up to Tries times.
payloads_collected_(Most, Tries) :-
    garbage_collect,
    garbage_collect_atoms,
    native_test_payloads_alive(N),
    (   N < Most
    ->  true
    ;   Tries > 1
    ->  sleep(0.02),
        T1 is Tries - 1,
        payloads_collected_(Most, T1)
    ).

:- end_tests(native_guard).

/*  TSKMSTR launcher (placeholder until the REPL lands, issue 8).
*/
:- initialization(main, main).

main(_) :-
    format("TSKMSTR: a natural-language interface to a robotic work cell.~n"),
    format("The REPL on the simulated cell is not built yet.~n"),
    format("What is here: see README.md; `make test` runs the suite.~n").

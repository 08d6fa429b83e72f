/*  The command line of the fuzzers of issue 17 (fuzz_links.pl,
    fuzz_journal.pl, fuzz_input.pl):

        swipl tests/fuzz/NAME.pl [SEED [COUNT ...]]

    An empty or missing SEED draws a new one; the seed is printed, and
    the random generator is seeded with it, so SEED=N replays a run.
*/
:- module(fuzz_args, [fuzz_args/4]).   % +Name, +Argv, +Defaults, -Counts
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  fuzz_args(+Name, +Argv, +Defaults, -Seed-Counts) is det.
%
%   Seed from the first argument (or a new one), printed as
%   `Name: seed S (SEED=S replays this run)`; Counts the numbers that
%   follow, each defaulting to its place in Defaults.

fuzz_args(Name, Argv, Defaults, Seed-Counts) :-
    (   Argv = [S|Rest]
    ->  true
    ;   S = '', Rest = []
    ),
    (   S \== ''
    ->  atom_number(S, Seed)
    ;   set_random(seed(random)),
        random_between(1, 1000000000, Seed)
    ),
    length(Defaults, N),
    length(Counts, N),
    foldl(count_, Defaults, Counts, Rest, _),
    format("~w: seed ~d (SEED=~d replays this run)~n", [Name, Seed, Seed]),
    flush_output,
    set_random(seed(Seed)).

count_(Default, Count, Args0, Args) :-
    (   Args0 = [A|Args]
    ->  atom_number(A, Count)
    ;   Count = Default,
        Args = []
    ).

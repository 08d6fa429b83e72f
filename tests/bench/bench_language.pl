/*  make bench (language): scan + parse, and scan + parse + templates, of
    the chapter 5 sentences; growth on long compound commands.

    Targets (issues 3 and 4): median scan+parse <= 50 us per sentence;
    median scan+parse+templates <= 100 us; time linear in sentence length.
    Baseline: general CFG parsers (Lark Earley, NLTK chart) take 4-5 ms
    per chapter 5 sentence on this grammar; the thesis quotes < 0.5 s on a
    16 MHz 80386.
*/
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module('../../prolog/language/parser').
:- use_module('../../prolog/language/semantics').
:- use_module('../language/chapter5').
:- use_module('../../prolog/world/cell').
:- use_module('../../prolog/repl/parse_service').
:- use_module(library(readutil)).

:- initialization(main, main).

% Mean microseconds of one call of Goal, over enough repetitions to take
% at least ~20 ms.
time_us_(Goal, Us) :-
    reps_(Goal, 1, Reps),
    statistics(cputime, T0),
    forall(between(1, Reps, _), once(Goal)),
    statistics(cputime, T1),
    Us is (T1-T0)/Reps*1.0e6.

reps_(Goal, R0, R) :-
    statistics(cputime, T0),
    forall(between(1, R0, _), once(Goal)),
    statistics(cputime, T1),
    (   T1-T0 >= 0.02
    ->  R = R0
    ;   R1 is R0*4,
        reps_(Goal, R1, R)
    ).

% The same in wall-clock time: the tabled parser runs in a thread of its
% own, whose CPU time the caller's cputime does not include.
wall_us_(Goal, Us) :-
    get_time(T0),
    forall(between(1, 5, _), once(Goal)),
    get_time(T1),
    Us is (T1-T0)/5*1.0e6.

median_(Xs, M) :-
    msort(Xs, S),
    length(S, N),
    (   N mod 2 =:= 1
    ->  I is N//2,
        nth0(I, S, M)
    ;   I is N//2 - 1,
        nth0(I, S, A),
        I1 is I+1,
        nth0(I1, S, B),
        M is (A+B)/2
    ).

sentences_(Ss) :-
    findall(S, ch5_sentence(_, S), Ss).

main :-
    sentences_(Ss),
    length(Ss, N),
    format("language bench: ~d chapter 5 sentences, CPU time per sentence~n", [N]),
    maplist([S, F]>>time_us_(parse_command(S, _, [parser(factored)]), F), Ss, Fs),
    maplist([S, P]>>time_us_(parse_command(S, _, [parser(plain), search_limit(infinite)]), P), Ss, Ps),
    maplist([S, T]>>time_us_(sentence_templates(S, _), T), Ss, Ts),
    median_(Fs, MF), median_(Ps, MP), median_(Ts, MT),
    max_list(Fs, XF), max_list(Ps, XP), max_list(Ts, XT),
    Ratio is MP/MF,
    format("  scan+parse      median ~1f us (max ~1f)  factored   target <= 50 us~n", [MF, XF]),
    format("  scan+parse      median ~1f us (max ~1f)  plain      (unfactored)~n", [MP, XP]),
    format("  plain/factored  ~1fx~n", [Ratio]),
    format("  scan+parse+templates median ~1f us (max ~1f)  target <= 50 us (issue 13)~n", [MT, XT]),
    format("  baseline: Earley/chart parsers 4000-5000 us; thesis < 500000 us~n"),
    forall(member(F, ['tests/dialogues/operator_corpus.txt',
                      'tests/dialogues/operator_corpus2.txt']),
           corpus_(F, MT)),
    growth_.

% The operator corpus (issue 13): scan+parse+templates of the sentences
% that give templates, the refusals, and the all-parses mode, each
% beside the chapter 5 figure of this run.
corpus_(File, MT) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "\r", Lines),
    findall(S, ( member(L, Lines),
                 L \== "",
                 \+ sub_string(L, 0, _, _, "#"),
                 split_string(L, "\t", "", [S|_]) ),
            Ss0),
    sort(Ss0, Ss),
    cell_load('prolog/cells/demo.pl', Cell),
    cell_dictionary(Cell, D),
    O = [dictionary(D)],
    partition([S]>>catch(sentence_templates(S, _, O), _, fail), Ss, Ok, Bad),
    length(Ok, NOk),
    length(Bad, NBad),
    maplist([S, T]>>time_us_(sentence_templates(S, _, O), T), Ok, Ts),
    median_(Ts, M), max_list(Ts, X),
    file_base_name(File, Base),
    format("~w: ~d distinct sentences, ~d with templates, \c
            ~d without (refused, or a pronoun with no context)~n",
           [Base, NOk+NBad, NOk, NBad]),
    format("  scan+parse+templates median ~1f us (max ~1f)  target <= 100 us; \c
            chapter 5 median ~1f us~n", [M, X, MT]),
    maplist([S, T]>>wall_us_(catch(sentence_templates(S, _, O), _, true), T),
            Bad, Rs),
    median_(Rs, MR), max_list(Rs, XR),
    format("  refusal (error message) median ~0f us (max ~0f) wall~n",
           [MR, XR]),
    maplist([S, T]>>time_us_(parse_command(S, _, O), T), Ok, Fs),
    maplist([S, T]>>time_us_(parse_command_all(S, _, O), T), Ok, As),
    maplist([S, N]>>( parse_command_all(S, Tr, O), length(Tr, N) ), Ok, Ns),
    median_(Fs, MF), median_(As, MA), max_list(As, XA),
    max_list(Ns, XN), sum_list(Ns, SN), Avg is SN/NOk,
    format("  all parses: median ~1f us (worst ~1f)  beside the first \c
            parse: median ~1f us~n", [MA, XA, MF]),
    format("  parses per sentence: mean ~2f, most ~d~n", [Avg, XN]).

% Long compound commands: K conjoined clauses, verbs, objects.
growth_ :-
    format("growth (factored scan+parse+templates, us; us per clause/verb/object):~n"),
    forall(member(Kind, [clauses, verbs, objects]),
           ( format("  ~w:", [Kind]),
             forall(member(K, [5, 10, 20, 40]),
                    ( compound_(Kind, K, S),
                      time_us_(sentence_templates(S, _), Us),
                      Per is Us/K,
                      format("  ~d: ~0f (~1f)", [K, Us, Per]) )),
             nl )),
    format("  plain parser, conjoined verbs:"),
    forall(member(K, [2, 4, 6, 8]),
           ( compound_(verbs, K, S),
             time_us_(parse_command(S, _, [parser(plain), search_limit(infinite)]), Us),
             format("  ~d: ~0f", [K, Us]) )),
    nl,
    format("a mistake after K prepositional phrases (syntax error), wall us:~n"),
    format("  full depth-first search, then the error:"),
    forall(member(K, [4, 8, 12]),
           ( mistake_(K, S),
             wall_us_(catch(parse_command(S, _, [search_limit(infinite)]), _, true), Us),
             format("  ~d: ~0f", [K, Us]) )),
    nl,
    format("  default (search limit, then the tabled parser):"),
    forall(member(K, [4, 8, 12, 20, 40]),
           ( mistake_(K, S),
             wall_us_(catch(parse_command(S, _), _, true), Us),
             format("  ~d: ~0f", [K, Us]) )),
    nl.

mistake_(K, S) :-
    length(L, K), maplist(=(" via the door"), L),
    atomic_list_concat(["move the box"|L], S0),
    atom_concat(S0, ' the.', S).

compound_(clauses, K, S) :-
    length(L, K), maplist(=("move the disk up 5 inches"), L),
    atomic_list_concat(L, ' and ', S0),
    atom_concat(S0, '.', S).
compound_(verbs, K, S) :-
    length(L, K), maplist(=(roll), L),
    atomic_list_concat(L, ', ', S0),
    format(atom(S), "~w and yaw the disk 12 degrees.", [S0]).
compound_(objects, K, S) :-
    length(L, K), maplist(=("the box"), L),
    atomic_list_concat(L, ', ', S0),
    format(atom(S), "find ~w and the jug.", [S0]).

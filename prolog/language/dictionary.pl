/*  The TSKMSTR dictionary: word classes of thesis table 5.3.

    The dictionary is a value (not a database), threaded into the scanner:
    the world model's part and feature names and a user's word file are
    added with dictionary_add_words/4 and dictionary_load_file/4, without
    editing this file.  A word with more than one class is a "dual" word
    (5.3.4); the parser decides which class it takes.
*/
:- module(dictionary,
          [ dictionary_class/1,            % ?Class
            default_dictionary/1,          % -Dict
            dictionary_add_words/4,        % +Class, +Words, +Dict0, -Dict
            dictionary_load_file/4,        % +File, +Options, +Dict0, -Dict
            dictionary_word_classes/3,     % +Dict, +Word, -Classes
            dictionary_words/2,            % +Dict, -Words
            dictionary_nearest_word/3,     % +Dict, +Word, -Nearest
            dictionary_near_words/3,       % +Dict, +Word, -Near
            dictionary_max_edits/2         % +Length, -Max
          ]).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(error)).
:- use_module(library(readutil)).

/** <module> Word classes for the scanner

A dictionary is an SWI-Prolog dict with tag `lexicon`, mapping each word
(a lower-case atom) to the ordered set of its classes.  Treat it as opaque:
build it with default_dictionary/1 and extend it with
dictionary_add_words/4 or dictionary_load_file/4.

Word classes (table 5.3, plus `coord`, `auxverb` and `pronoun`, and the
operator-English classes of issue 13):

    verb adverb noun coord adjective source path goal locative article
    subconj coordconj auxverb pronoun
    filler modal addressee seq relpos quant wh fixed

Numbers are class `real` and plural nouns class `plural` (both made by
the scanner, not listed here).  `filler` words (please, kindly, now, just;
sitting, resting, lying, about: 'what is the plate sitting on?', 'what
parts do you know about?') are dropped by the parser; `fixed` words (after, front, number, by, there,
many, line) only occur inside fixed phrases the parser rewrites (after
that, in front of, bolt number 2, up by 2 inches, how many ... are there,
in a straight line), or in the question forms that measure and compare
(tall, high, far, apart, closer, nearest, farthest, between ...: how tall
is the nut, which bolt is closer to the plate).
*/

%!  dictionary_class(?Class) is nondet.
%
%   Class is a token class of a dictionary word, or `real`.
dictionary_class(Class) :-
    class_(Class).

class_(verb).
class_(adverb).
class_(noun).
class_(coord).
class_(adjective).
class_(real).
class_(source).
class_(path).
class_(goal).
class_(locative).
class_(article).
class_(subconj).
class_(coordconj).
class_(auxverb).
class_(pronoun).
class_(filler).
class_(modal).
class_(addressee).
class_(seq).
class_(relpos).
class_(quant).
class_(wh).
class_(fixed).
class_(plural).

% words_(Class, Words): the built-in vocabulary: every word of the
% thesis's examples and the robot's vocabulary.
words_(verb,
       [ move, affix, unfix, find, assign, roll, pitch, yaw, open, close,
         grasp, insert, place, put, clean, dry, release, rotate, turn,
         start, assemble, pick, lift, lower, raise, push, pull, get, take,
         hold, drop, mount, remove, fasten, attach, detach, screw, unscrew,
         tighten, loosen, slide, align, locate, set, translate, shift,
         paint, fill, empty, check, inspect, go, stop, wait, is, are, was,
         were, be, holding, carrying, mean, fail, happen, know, grab, use,
         reach,
         % questions of the cell (issue 13, 3): what do you see, list the
         % parts, show me the world, what is the gripper opening
         see, list, show, display, opening
       ]).
words_(auxverb,
       [ is, are, was, were, be, been, being, has, have, had, does, do,
         did, am
       ]).
words_(adverb,
       [ completely, up, down, left, right, forward, forwards, backward,
         backwards, clockwise, anticlockwise, counterclockwise, not,
         slowly, quickly, carefully, gently, firmly, partially, fully,
         partly, again, away, back, sideways, upward, upwards, downward,
         downwards, outward, inward, straight, tightly, loosely, off,
         home, halfway, together, simultaneously, once, upright
       ]).
words_(noun,
       [ gripper, robot, disk, box, peg, hole, hole1, hole2, hole3, bolt,
         bolt1, bolt2, bolt3, plate, head, shaft, grasp_point, safe_place,
         handle, pallet, floor, window, closet, jug, pot, glazer, drier,
         kiln, feeder, washer, top, bottom, side, truck, keys, key, ring,
         pocket, engine, table, tool, camera, world, base, lid, cup, block,
         part, target, site, door, conveyor, fixture, jaw, jaws, tray,
         inches, inch, cm, mm, centimetres, centimeters, centimetre,
         centimeter, millimetres, millimeters, millimetre, millimeter,
         degrees, degree, radians, radian, units, unit, m, metre, metres,
         meter, meters, deg, degs, rad, rads, slot, feature, task, command,
         object, hand, one, disc, cell, world_model,
         height, width, length, size, depth, thickness, diameter, distance,
         reach, opening, thing
       ]).
words_(coord, [ xyzrpyg, xyzrpy, xyz, position, joints ]).
% left and right are direction adverbs only: as adjectives too they would
% be dual words, and the parser, trying adjectives first, would read 'move
% the box left 5 inches' as '5 left inches' and lose the direction.  A
% left or right frame is named as one word (left_jaw), as 5.5.2 suggests
% for adjectives.
words_(adjective,
       [ open, closed, clean, dry, empty, full, blue, red, green, black,
         white, yellow, square, round, large, small, big, little, long,
         short, first, second, third, fourth, fifth, last, upper, loose,
         tight, free, other, next, middle, fixed, occupied, vacant,
         unoccupied, reachable, previous, opened
       ]).
words_(source, [ from ]).
words_(path, [ via, through ]).
words_(goal, [ to, into, onto ]).
words_(locative, [ at, in, on, of ]).
words_(article, [ the, a, an, my, your, this ]).
words_(subconj, [ if, until, when ]).
words_(coordconj, [ and ]).
words_(pronoun, [ it, them, that, they ]).
% Issue 13: operator English.
words_(filler, [ please, kindly, now, just, thanks, ok, okay,
                 sitting, resting, lying, about, me,
                 pls, plz, thx ]).          % chat spellings
words_(modal, [ can, could, would, will ]).
words_(addressee, [ you, u ]).     % u: chat spelling
words_(seq, [ then ]).
words_(relpos, [ above, below, behind, beside, over, under, beneath,
                  underneath ]).
words_(quant, [ all, both, every, each ]).
words_(wh, [ where, what, how, why, which ]).
words_(fixed, [ after, front, number, by, there, many, thank, half, more,
                 let, its, inside, quarter, anything, something, line,
                 % measures and comparisons in questions (how tall is X,
                 % how far apart, which bolt is closer to X, between)
                 tall, high, wide, deep, thick, far, apart, near, nearer,
                 nearest, closer, closest, farther, farthest, further,
                 furthest, between, within, i, like, want, need,
                 % the instrument: with (using) the gripper
                 with, using,
                 % coordinates in words (x 400 y 0 z 300 mm)
                 x, y, z ]).

%!  default_dictionary(-Dict) is det.
%
%   The built-in dictionary.  (The constant is cached in a global
%   variable per thread: fetching it from its clause would copy it on
%   every call.  The cache never changes once set, so this is no state:
%   every call gives the same value.)
default_dictionary(Dict) :-
    (   nb_current(tskmstr_default_dictionary, Dict0)
    ->  Dict = Dict0
    ;   default_dictionary_(Dict),
        nb_setval(tskmstr_default_dictionary, Dict)
    ).

%!  dictionary_add_words(+Class, +Words, +Dict0, -Dict) is det.
%
%   Dict is Dict0 with each of Words (atoms or strings, folded to lower
%   case) given the class Class as well.  This is how the world model's
%   part and feature names become nouns:
%
%       dictionary_add_words(noun, [bracket, slot2], D0, D)
%
%   @error type_error(dict, Dict0), type_error(list, Words),
%          domain_error(tskmstr_word_class, Class),
%          domain_error(tskmstr_word, Word) for a word the scanner could
%          never produce (it must be a letter followed by letters, digits
%          or underscores).
dictionary_add_words(Class, Words, Dict0, Dict) :-
    must_be(atom, Class),
    (   class_(Class), Class \== real, Class \== plural
    ->  true
    ;   domain_error(tskmstr_word_class, Class)
    ),
    must_be(list, Words),
    must_be(dict, Dict0),
    maplist(word_atom_, Words, Atoms),
    add_class_words_(Class-Atoms, Dict0, Dict).

word_atom_(W, A) :-
    must_be(text, W),
    atom_string(A0, W),
    downcase_atom(A0, A),
    atom_codes(A, Cs),
    (   Cs = [C|Rest],
        letter_(C),
        maplist(word_code_, Rest)
    ->  true
    ;   domain_error(tskmstr_word, W)
    ).

letter_(C) :- between(0'a, 0'z, C).
word_code_(C) :- ( letter_(C) ; between(0'0, 0'9, C) ; C == 0'_ ), !.

add_class_words_(Class-Words, Dict0, Dict) :-
    foldl(add_word_(Class), Words, Dict0, Dict).

add_word_(Class, Word, Dict0, Dict) :-
    (   get_dict(Word, Dict0, Classes0)
    ->  ord_add_element_(Classes0, Class, Classes)
    ;   Classes = [Class]
    ),
    put_dict(Word, Dict0, Classes, Dict).

ord_add_element_(Set0, E, Set) :-
    sort([E|Set0], Set).

%!  dictionary_load_file(+File, +Options, +Dict0, -Dict) is det.
%
%   Add the words of a user's word file: Prolog terms, each
%   `word(Class, Word).` or `words(Class, [Word, ...]).`; `%` comments.
%   No options yet (pass []).
%   @error existence_error(source_sink, File); syntax errors of read/2;
%          domain_error(tskmstr_word_file_term, Term) for any other term;
%          the errors of dictionary_add_words/4.
dictionary_load_file(File, Options, Dict0, Dict) :-
    must_be(list, Options),
    must_be(atomic, File),
    setup_call_cleanup(
        open(File, read, In),
        read_word_terms_(In, Terms),
        close(In)),
    foldl(word_term_, Terms, Dict0, Dict).

read_word_terms_(In, Terms) :-
    read_term(In, T, []),
    (   T == end_of_file
    ->  Terms = []
    ;   Terms = [T|Ts],
        read_word_terms_(In, Ts)
    ).

word_term_(T, D0, D) :-
    (   T = word(Class, Word)
    ->  dictionary_add_words(Class, [Word], D0, D)
    ;   T = words(Class, Words)
    ->  dictionary_add_words(Class, Words, D0, D)
    ;   domain_error(tskmstr_word_file_term, T)
    ).

%!  dictionary_word_classes(+Dict, +Word, -Classes) is semidet.
%
%   Classes is the ordered set of classes of Word; fails for an unknown
%   word.
%   @error type_error(dict, Dict), type_error(atom, Word).
dictionary_word_classes(Dict, Word, Classes) :-
    must_be(dict, Dict),
    must_be(atom, Word),
    get_dict(Word, Dict, Classes).

%!  dictionary_words(+Dict, -Words) is det.
%
%   Words is the ordered set of the words in Dict.
%   @error type_error(dict, Dict).
dictionary_words(Dict, Words) :-
    must_be(dict, Dict),
    dict_keys(Dict, Words).

%!  dictionary_nearest_word(+Dict, +Word, -Nearest) is semidet.
%
%   Nearest is the known word closest to Word by optimal string alignment
%   distance (edits, and swaps of neighbours: 'gripepr' -> 'gripper'),
%   within dictionary_max_edits/2 of Word's length.  Ties go to the
%   alphabetically first word.  The first of dictionary_near_words/3.
%   @error type_error(dict, Dict), type_error(atom, Word).
dictionary_nearest_word(Dict, Word, Nearest) :-
    dictionary_near_words(Dict, Word, [Nearest|_]).

%!  dictionary_near_words(+Dict, +Word, -Near) is det.
%
%   Near is the list of the known words within dictionary_max_edits/2 of
%   Word, nearest first (then alphabetically).  Word itself is left out.
%   @error type_error(dict, Dict), type_error(atom, Word).
dictionary_near_words(Dict, Word, Near) :-
    must_be(dict, Dict),
    must_be(atom, Word),
    atom_codes(Word, Cs),
    length(Cs, Len),
    dictionary_max_edits(Len, Max),
    dict_keys(Dict, Words),
    convlist(near_(Cs, Len, Max, Word), Words, Keyed0),
    keysort(Keyed0, Keyed),
    pairs_values(Keyed, Near).

%!  dictionary_max_edits(+Length, -Max) is det.
%
%   The edits a word of Length letters may be from a suggestion: a third
%   of its length, at most 3 (none for 1 or 2 letters, 1 for 3 to 5, 2 for
%   6 to 8): 'mvoe' -> 'move' and 'gripepr' -> 'gripper', but not 'above'
%   -> 'bore' (2 edits in 5 letters).
dictionary_max_edits(Len, Max) :-
    must_be(nonneg, Len),
    Max is min(3, Len // 3).

near_(Cs, L1, Max, Word, W, D-W) :-
    W \== Word,
    Max > 0,
    atom_length(W, L2),
    abs(L1-L2) =< Max,
    atom_codes(W, Ws),
    osa_distance_(Cs, Ws, D),
    D =< Max.

dict_keys(Dict, Keys) :-
    dict_pairs(Dict, _, Pairs),
    pairs_keys(Pairs, Keys).

% osa_distance_(+As, +Bs, -D): optimal string alignment distance, row by
% row; each row is a list, and the row before the previous one is kept for
% the swap of two neighbours.
osa_distance_(As, Bs, D) :-
    length(Bs, N),
    numlist(0, N, Row0),
    osa_rows_(As, none, -1, Bs, Row0, 1, Row),
    last(Row, D).

osa_rows_([], _, _, _, Row, _, Row).
osa_rows_([A|As], Prev2, PrevA, Bs, Prev, I, Row) :-
    (   Prev2 == none
    ->  P2 = none
    ;   P2 = pending(Prev2)
    ),
    osa_row_(Bs, -1, A, PrevA, Prev, P2, I, Cur),
    I1 is I+1,
    osa_rows_(As, Prev, A, Bs, Cur, I1, Row).

% osa_row_(+Bs, +PrevB, +A, +PrevA, +PrevWalk, +P2Walk, +Left, -Cells)
% PrevWalk starts at Prev[j-1]; P2Walk is none, pending(Row) (j < 2) or
% the row before the previous one from index j-2.
osa_row_([], _, _, _, _, _, Left, [Left]).
osa_row_([B|Bs], PrevB, A, PrevA, [Diag, Up|PrevRest], P2W, Left,
         [Left|Cells]) :-
    (   A == B
    ->  Cost = 0
    ;   Cost = 1
    ),
    V0 is min(min(Up+1, Left+1), Diag+Cost),
    (   P2W = [P2|_], A == PrevB, B == PrevA
    ->  V is min(V0, P2+1)
    ;   V = V0
    ),
    (   P2W = pending(Row2)
    ->  P2W1 = Row2
    ;   P2W = [_|P2Rest]
    ->  P2W1 = P2Rest
    ;   P2W1 = P2W
    ),
    osa_row_(Bs, B, A, PrevA, [Up|PrevRest], P2W1, V, Cells).

% The built-in dictionary, computed once when this file is compiled (the
% predicates it uses are defined above).
term_expansion(default_dictionary_, default_dictionary_(Dict)) :-
    findall(Class-Words, words_(Class, Words), ClassWords),
    foldl(add_class_words_, ClassWords, lexicon{}, Dict).

default_dictionary_.

/*  Record the controller bytes of the scripted dialogues again
    (tests/dialogues/dialogue_bytes.pl): swipl tests/dialogues/record_bytes.pl
*/
:- use_module(dialogue_bytes).
:- initialization(record_bytes, main).

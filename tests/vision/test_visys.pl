/*  The visys program's local-mode subcommands: features (JSON), orient,
    teach (from image files and from a cell's silhouettes), edit (the
    shape editor), and its errors.
*/
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(filesex)).
:- use_module(library(http/json)).
:- use_module('../../vision/vision').

:- begin_tests(vision_visys).

% Run visys with Args; Out is its standard output, Status its exit.
visys_(Args, Out, Status) :-
    process_create(path(swipl), ['vision/visys.pl'|Args],
                   [stdout(pipe(O)), stderr(null), process(Pid)]),
    read_string(O, _, Out),
    close(O),
    process_wait(Pid, Status).

tmp_dir_(Dir) :-
    tmp_file(visys, Dir),
    make_directory(Dir).

frame_(Dir, Name, Shapes, File) :-
    directory_file_path(Dir, Name, File),
    vision_render(512, 128, Shapes, File).

test(features_json_per_blob,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    frame_(D, 'f.pgm', [circle(100, 64, 30), hole(circle(115, 64, 5)),
                        rect(300, 60, 80, 30, 20)], F),
    visys_([features, F, '--scale=1.25'], Out, Status),
    assertion(Status == exit(0)),
    split_string(Out, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    length(Lines, 2),
    maplist([L, J]>>( open_string(L, S), json_read_dict(S, J) ), Lines,
            Jsons),
    forall(member(J, Jsons),
           forall(member(K, [area, centroid, holes, perimeter, 'I1', 'S1',
                             density, orientation, touches_border]),
                  assertion(get_dict(K, J, _)))),
    Jsons = [Rect, Disk],
    assertion(Disk.holes == 1),
    assertion(Rect.holes == 0),
    % --scale: mm, from the image corner
    Disk.centroid = [X, _],
    assertion(X > 100*1.25),
    assertion(abs(Rect.orientation - 20) < 1.5).

% Grey 150 on 220: with --invert the parts are darker than the
% threshold only when it is raised above the default 128, so both
% options must be honoured (and `--threshold N` as two words).
% Without a calibration the centroids are pixels.
test(features_invert_and_threshold,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    directory_file_path(D, 'dark.png', F),
    vision_render(200, 100, [circle(60, 50, 20), circle(140, 50, 20)], F,
                  [foreground(150), background(220)]),
    visys_([features, F, '--invert', '--threshold', '180'], Out, exit(0)),
    split_string(Out, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    maplist([L, J]>>( open_string(L, S), json_read_dict(S, J) ), Lines,
            Jsons),
    maplist([J, C]>>get_dict(centroid, J, C), Jsons, Cs),
    assertion(Cs == [[60.0, 50.0], [140.0, 50.0]]),
    visys_([features, F, '--invert'], Default, exit(0)),
    assertion(Default == ""),
    visys_([features, F, '--threshold=180'], Plain, exit(0)),
    split_string(Plain, "\n", "", PlainLines0),
    exclude(==(""), PlainLines0, [PlainLine]),
    open_string(PlainLine, PS),
    json_read_dict(PS, Background),
    assertion(Background.holes == 2),
    assertion(Background.touches_border == true).

test(features_with_calibration,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)),
       [A, C] == [200.0, [25.25, 10.0]] ]) :-
    frame_(D, 'c.pgm', [rect(50.5, 20.5, 20, 20, 0)], F),
    visys_([features, F, '--calibration=0.5,1,0,10.5'], Out, exit(0)),
    open_string(Out, S),
    json_read_dict(S, J),
    A = J.area,
    C = J.centroid.

test(features_missing_image_fails, [Status == exit(1)]) :-
    visys_([features, '/no/such/image.pgm'], _, Status).

test(unknown_subcommand_fails, [Status == exit(1)]) :-
    visys_([paint], _, Status).

test(no_subcommand_usage, [Status == exit(2)]) :-
    visys_([], _, Status).

test(orient_lists_every_method,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    frame_(D, 'o.pgm', [circle(100, 64, 30), hole(circle(115, 64, 5))], F),
    visys_([orient, F], Out, exit(0)),
    forall(member(M, ["HOLE", "PRAX", "MAX", "MIN", "SYMM"]),
           assertion(sub_string(Out, _, _, _, M))),
    assertion(sub_string(Out, _, _, _, "HOLE  0.00")).

teach_frames_(Dir, Files) :-
    findall(F, ( between(1, 4, I),
                 X is 100 + 40*I, A is 25*I,
                 format(atom(N), 'shot~d.pgm', [I]),
                 frame_(Dir, N, [rect(X, 64, 60, 20, A)], F) ),
            Files).

test(teach_from_images_then_edit,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    teach_frames_(D, Files),
    directory_file_path(D, 'lib.shapes', Lib),
    atom_concat('--library=', Lib, LibOpt),
    visys_([teach, LibOpt, '--name=bar', '--method=prax'|Files], _, S1),
    assertion(S1 == exit(0)),
    vision_library_load(Lib, [shape(bar, Props)]),
    assertion(memberchk(holes(0), Props)),
    assertion(memberchk(method(prax), Props)),
    % the shape editor: create, set, show, list, delete
    visys_([edit, LibOpt, create, peg, 'holes=0', 'area=10:20',
            'perimeter=1:2', 'i1=0.1:0.2', 's1=1:2', 'density=0.5:1',
            'method=symm(2.0,0.1)'], _, S2),
    assertion(S2 == exit(0)),
    visys_([edit, LibOpt, set, peg, 'area=11:21', 'offset=-90'], _, S3),
    assertion(S3 == exit(0)),
    vision_library_load(Lib, Lib1),
    assertion(memberchk(shape(peg, PegProps), Lib1)),
    assertion(memberchk(area(11, 21), PegProps)),
    assertion(memberchk(offset(-90), PegProps)),
    assertion(memberchk(method(symm(2.0, 0.1)), PegProps)),
    visys_([edit, LibOpt, list], ListOut, exit(0)),
    assertion(sub_string(ListOut, _, _, _, "bar")),
    assertion(sub_string(ListOut, _, _, _, "peg")),
    visys_([edit, LibOpt, show, peg], ShowOut, exit(0)),
    assertion(sub_string(ShowOut, _, _, _, "area(11,21)")),
    visys_([edit, LibOpt, delete, bar], _, exit(0)),
    vision_library_load(Lib, Lib2),
    assertion(\+ memberchk(shape(bar, _), Lib2)),
    % errors: a missing record, a bad field, an incomplete create
    visys_([edit, LibOpt, delete, bar], _, S4),
    assertion(S4 == exit(1)),
    visys_([edit, LibOpt, set, peg, 'colour=red'], _, S5),
    assertion(S5 == exit(1)),
    visys_([edit, LibOpt, create, stub, 'holes=0'], _, S6),
    assertion(S6 == exit(1)),
    vision_library_load(Lib, Lib3),
    assertion(Lib3 == Lib2).

% One image at 25 degrees, its true angle given: the record has the
% spread of the synthesised views and the offset; the bar turned to 70
% degrees is named with its angle, a disk is UNKNOWN and its JSON names
% the nearest record and its distance.
test(teach_one_image_any_angle_then_identify,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    frame_(D, 'shot.pgm', [rect(160.3, 64.2, 60, 20, 25)], Shot),
    directory_file_path(D, 'lib.shapes', Lib),
    atom_concat('--library=', Lib, LibOpt),
    visys_([teach, LibOpt, '--name=bar', '--method=prax', '--angles=25',
            Shot], _, S1),
    assertion(S1 == exit(0)),
    vision_library_load(Lib, [shape(bar, Props)]),
    assertion(memberchk(spread(_), Props)),
    memberchk(offset(Off), Props),
    assertion(abs(Off) < 0.5),
    frame_(D, 'seen.pgm', [rect(300.7, 60.4, 60, 20, 70),
                           circle(80, 64, 25)], Seen),
    visys_([features, LibOpt, Seen], Out, exit(0)),
    split_string(Out, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    maplist([L, J]>>atom_json_dict(L, J, [value_string_as(atom)]),
            Lines, Jsons),
    once(( member(Bar, Jsons), get_dict(name, Bar, bar) )),
    get_dict(orientation, Bar, A),
    assertion(abs(A - 70) < 1),
    get_dict(distance, Bar, DB),
    assertion(DB < 5),
    once(( member(Disk, Jsons), get_dict(name, Disk, 'UNKNOWN') )),
    assertion(get_dict(nearest, Disk, bar)),
    get_dict(distance, Disk, DD),
    assertion(DD > 5).

test(teach_angles_one_per_image, [ setup(tmp_dir_(D)),
                                   cleanup(delete_directory_and_contents(D)),
                                   Status == exit(1) ]) :-
    frame_(D, 'shot.pgm', [rect(160, 64, 60, 20, 0)], Shot),
    directory_file_path(D, 'x.shapes', Lib),
    atom_concat('--library=', Lib, LibOpt),
    visys_([teach, LibOpt, '--name=x', '--angles=0,90', Shot], _, Status).

test(perimeter_estimator_option,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    frame_(D, 'p.pgm', [rect(160.3, 64.2, 60, 20, 30)], F),
    visys_([features, '--perimeter=raw', F], Raw, exit(0)),
    visys_([features, F], Smooth, exit(0)),
    assertion(Raw \== Smooth),
    visys_([features, '--perimeter=kulpa', F], _, S),
    assertion(S \== exit(0)).

test(teach_from_cell_silhouette,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)) ]) :-
    directory_file_path(D, 'cell.shapes', Lib),
    atom_concat('--library=', Lib, LibOpt),
    visys_([teach, LibOpt, '--cell=prolog/cells/demo.pl', '--type=disk',
            '--method=hole', '--shots=6'], _, Status),
    assertion(Status == exit(0)),
    vision_library_load(Lib, [shape(disk, Props)]),
    assertion(memberchk(holes(1), Props)),
    assertion(memberchk(offset(_), Props)).

test(teach_needs_an_object,
     [ setup(tmp_dir_(D)), cleanup(delete_directory_and_contents(D)),
       Status == exit(1) ]) :-
    frame_(D, 'empty.pgm', [], F),
    directory_file_path(D, 'x.shapes', Lib),
    atom_concat('--library=', Lib, LibOpt),
    visys_([teach, LibOpt, '--name=x', F, F], _, Status).


test(unknown_option_fails, [Status == exit(1)]) :-
    visys_([features, '--colour=red', 'x.pgm'], _, Status).

test(bad_option_value_fails, [Status == exit(1)]) :-
    visys_([features, '--clean=many', 'x.pgm'], _, Status).

:- end_tests(vision_visys).

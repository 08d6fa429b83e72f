/*  Pictures of the cell from the REPL: the `picture FILE` keyword writes
    the top and side views (view_svg.pl) of the session's world model, or
    of teach mode's dry-run world, to an SVG file, or a PNG through
    rsvg-convert (Debian's librsvg2-bin) when it is installed.
*/
:- module(view_picture,
          [ view_picture_file/4,       % +File, +World, +Gripper, +Options
            view_png_converter/1       % -Program
          ]).
:- use_module(library(error)).
:- use_module(library(option)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(view_svg).

%!  view_picture_file(+File, +World, +Gripper, +Options) is det.
%
%   Write the top and side views of World (the gripper at set point
%   Gripper, controller units) to File: SVG when File ends in .svg, PNG
%   when it ends in .png (converted by rsvg-convert).  Options are
%   passed to view_svg/3 (table(Area) ...).
%
%   @error domain_error(picture_file, File) for another extension
%   @error existence_error(program, 'rsvg-convert') for a PNG when the
%          converter is not installed
%   @error tskmstr(picture_failed(File, Status)) when the converter fails

view_picture_file(File0, World, Gripper, Options) :-
    must_be(atomic, File0),
    atom_string(File, File0),
    file_name_extension(_, Ext0, File),
    downcase_atom(Ext0, Ext),
    (   memberchk(Ext, [svg, png])
    ->  true
    ;   domain_error(picture_file, File)
    ),
    (   number(Gripper)
    ->  Opts = [gripper(Gripper)|Options]
    ;   Opts = Options
    ),
    view_svg(World, Opts, SVG),
    (   Ext == svg
    ->  write_text_(File, SVG)
    ;   (   view_png_converter(Prog)
        ->  true
        ;   existence_error(program, 'rsvg-convert')
        ),
        tmp_file_stream(text, Tmp, Out0),
        close(Out0),
        call_cleanup(
            ( write_text_(Tmp, SVG),
              process_create(Prog, ['-f', png, '-o', File, Tmp],
                             [stderr(null), process(Pid)]),
              process_wait(Pid, Status)
            ),
            delete_file(Tmp)),
        (   Status == exit(0)
        ->  true
        ;   throw(error(tskmstr(picture_failed(File, Status)), _))
        )
    ).

write_text_(File, Text) :-
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       write(Out, Text),
                       close(Out)).

%!  view_png_converter(-Program) is semidet.
%
%   The SVG to PNG converter, rsvg-convert, when it is on the PATH.

view_png_converter(Prog) :-
    absolute_file_name(path('rsvg-convert'), Prog,
                       [access(execute), file_errors(fail)]).

:- multifile prolog:message//1.

prolog:message(error(tskmstr(picture_failed(File, Status)), _)) -->
    [ 'The picture ~w could not be made (rsvg-convert: ~w)'-[File, Status] ].

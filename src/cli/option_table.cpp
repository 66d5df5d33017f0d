// The option table (cli/option_table.hpp): each option once. The order is that of each command's
// --help; the man page's OPTIONS lists the rows by subsection (their commands) in this order too.
#include "cli/option_table.hpp"

#include "core/form.hpp"

namespace rotconv::cli {

namespace {

using C = Command;
using K = ValueKind;
using O = Options;

// The help lines two rows share (identify's -i and --keep-going are those of every command, but
// come later in its --help).
const char* const kInputHelp = "Read records from FILE ('-': standard input) when no NUMBERs are given";
const char* const kKeepGoingHelp = "Report each bad record, skip it and go on (exit status 1 at the end)";

// -t: what each command writes by default, and the pseudo-forms it takes.
constexpr Word kAngle[] = {{"angle", "the rotation's angle, in [0, 180] degrees"}};
constexpr Word kApplyExtras[] = {{"angle", "the rotation's angle, in [0, 180] degrees"},
                                 {"vector", "the rotated vector R v (the default of apply)"}};
constexpr Word kRates[] = {{"angle", "the rotation's angle, in [0, 180] degrees"},
                           {"angvel", "angular velocity w, world frame (dR/dt R^T = [w]x)"},
                           {"angvel:body", "angular velocity W, body frame (R^T dR/dt = [W]x)"},
                           {"angacc", "angular acceleration dw/dt, world frame"},
                           {"angacc:body", "angular acceleration dW/dt, body frame"}};
constexpr HelpVariant kToVariants[] = {
    {kSequenceCommands,
     "Forms to write, comma-separated (default: the input's form); also angvel, angvel:body, angacc, angacc:body: "
     "the curve's angular velocity and acceleration, world or body frame",
     kRates},
    {of(C::Compose),
     "Forms to write, comma-separated, in that order (default: the first input form); angle: the rotation's angle",
     kAngle},
    {of(C::Inverse, C::Diff, C::Mean),
     "Forms to write, comma-separated, in that order (default: the input form); angle: the rotation's angle", kAngle},
    {of(C::Align, C::Random),
     "Forms to write, comma-separated, in that order (default: quat); angle: the rotation's angle", kAngle},
    {of(C::Apply),
     "What to write, comma-separated, in that order (default: vector, the rotated vector; also forms of the "
     "rotation, angle)",
     kApplyExtras},
};
constexpr Refusal kFromRefusals[] = {
    {of(C::Align), "{}: align reads pairs of vectors (a x y z, then b x y z), not rotations"},
    {of(C::Random), "{}: random reads nothing: -t names the forms to write"},
};
// The options of reading records, which random (it reads none) refuses.
constexpr Refusal kReadsNothing[] = {{of(C::Random), "{}: random reads no records: -n N says how many rotations to draw"}};
constexpr Refusal kInputRefusals[] = {{of(C::Random), "random reads no records: -n N says how many rotations to draw"}};
constexpr HelpVariant kColsVariants[] = {
    {kSequenceCommands,
     "Fields holding the rotation: 1-based numbers, ranges (2-5) or header names; no other field passes through. "
     "JSON input: the member PATH (pose.orientation)"},
};
constexpr HelpVariant kUnwrapVariants[] = {
    {kSequenceCommands, "Continuous Euler angles and quaternion signs (the default here)"},
};
constexpr HelpVariant kNoUnwrapVariants[] = {
    {kSequenceCommands, "Canonical Euler angles and quaternion signs instead"},
};
constexpr HelpVariant kWeightVariants[] = {
    {of(C::Align), "The field holding each pair's weight, at least 0 (default: all 1)"},
};

// identify's words.
constexpr Word kFamilies[] = {{"euler", "3 numbers"}, {"quat", "4 numbers"}, {"axisangle", "4 numbers"},
                              {"rotvec", "3 numbers"}, {"matrix", "9 numbers"}};
std::span<const Word> family_words() { return kFamilies; }
constexpr Word kIdentifyFormats[] = {{"text", "one line per group of readings (default)"},
                                     {"json", "an array of the groups"}};
std::span<const Word> identify_format_words() { return kIdentifyFormats; }

const OptionSpec kOptions[] = {
    // The answers in place of a command (options.cpp's top_level_answer).
    {.names = "-h,--help", .value = nullptr, .help = "Print a summary of the commands and forms", .commands = kTopLevel,
     .kind = K::Flag, .man = R"roff(Print a summary of the commands and forms, and exit (so does
.BR "rotconv help" ;
.BI "rotconv help " COMMAND
prints that command's options, as
.IB COMMAND " \-\-help"
does).)roff"},
    {.names = "-V,--version", .value = nullptr, .help = "Print the version", .commands = kTopLevel, .kind = K::Flag,
     .man = R"roff(Print the version and exit.)roff"},
    {.names = "--list-forms", .value = nullptr, .help = "Print every form spelling", .commands = kTopLevel,
     .kind = K::Flag, .man = R"roff(Print every FORM spelling that
.B \-f
and
.B \-t
accept, one per line, and exit.)roff"},
    {.names = "--list-commands", .value = nullptr, .help = "Print every command name", .commands = kTopLevel,
     .kind = K::Flag, .man = R"roff(Print the name of every command, one per line, and exit.)roff"},

    // Every command's help flag (CLI11's).
    {.names = "-h,--help", .value = nullptr, .help = "Print this help and exit", .commands = kEveryCommand,
     .kind = K::Flag, .man = R"roff(Print the command's options and exit.)roff"},

    // The options of the commands that read or write rotations.
    {.names = "-f,--from", .value = "FORM",
     .help = "Form of the input (required): {forms}",
     .commands = kRotationCommands, .kind = K::Form, .text = &O::from, .refusals = kFromRefusals,
     .man = R"roff(Form of the input (required): one of the spellings of
.BR FORMS .
.B compose
and
.B diff
take several, comma-separated (see
.BR Algebra );
.B align
and
.B random
take none (giving it is a usage error).)roff"},
    {.names = "-t,--to", .value = "FORM[,FORM...]",
     .help = "Forms to write, comma-separated, in that order (default: every form, pretty)",
     .commands = kRotationCommands, .kind = K::FormList, .text = &O::to, .extras = kAngle, .variants = kToVariants,
     .man = R"roff(Forms to write, comma-separated, in that order.
Default: for
.BR convert ,
every form but
.BR euler:unity ,
.BR euler:unreal ,
.B mrp
and
.BR gibbs ,
in the
.B pretty
format; for
.BR interp ,
.BR resample ,
.BR compose ,
.BR inverse ,
.B diff
and
.BR mean ,
the (first) input form; for
.BR apply ,
.BR vector ;
for
.B align
and
.BR random ,
.BR quat .
Besides the forms,
.B angle
(and, for
.BR apply ,
.BR vector )
may be listed (see
.BR "Pseudo-forms of \-t" ).)roff"},
    {.names = "-i,--input", .value = "FILE", .help = kInputHelp, .commands = kRotationCommands, .kind = K::File,
     .text = &O::input, .refusals = kInputRefusals, .man = R"roff(Read records from
.I FILE
.RB ( \- :
standard input) when no
.IR NUMBER s
are given.
Giving both is a usage error.)roff"},
    {.names = "--input-format", .value = "FMT",
     .help = "How the input is read: auto (default: JSON if it starts with '{', or '[' then '{'), text, json",
     .commands = kRotationCommands, .kind = K::Choice, .text = &O::input_format, .choices = input_format_words, .refusals = kReadsNothing,
     .man = R"roff(How the input is read (see
.BR "JSON input" ):
.B auto
(the default: JSON if it starts with
.BR { ,
or with
.B [
and then
.BR { ;
else text),
.B text
or
.BR json .
It applies to
.BI \-i " FILE"
and standard input;
.B json
with
.IR NUMBER s
is a usage error.)roff"},
    {.names = "--cols", .value = "LIST",
     .help = "Fields holding the rotation: 1-based numbers, ranges (2-5) or header names; other fields pass "
             "through. JSON input: the member PATH (pose.orientation)",
     .commands = kRotationCommands, .text = &O::cols, .variants = kColsVariants, .refusals = kReadsNothing,
     .man = R"roff(Fields holding the rotation: 1\-based numbers, ranges
.RB ( 2\-5 )
or header names.
The other fields pass through in
.BR convert ;
.B interp
and
.B resample
pass none through (see
.BR INPUT ).
With JSON input, the dotted PATH of the member that holds the rotation
.RB ( pose.orientation ),
one PATH for each operand, comma-separated.)roff"},
    {.names = "--delimiter", .value = "D",
     .help = "What separates the fields of input lines: auto (default: the first line's comma or semicolon "
             "alone, else any), comma, semicolon, tab, space, any (white space, commas and semicolons)",
     .commands = kRotationCommands, .kind = K::Choice, .text = &O::delimiter, .choices = delimiter_words, .refusals = kReadsNothing,
     .man = R"roff(What separates the fields of input lines (see
.BR INPUT ):
.B auto
(the default: the first line's comma or semicolon alone, else any),
.BR comma ,
.BR semicolon ,
.B tab
(that character alone, fields trimmed),
.B space
(white space alone: commas and semicolons are text) or
.B any
(white space, commas and semicolons, in any mixture).
It applies to
.BI \-i " FILE"
and standard input; giving it with
.IR NUMBER s
is a usage error.)roff"},
    {.names = "--decimal-comma", .value = nullptr,
     .help = "Input numbers have a decimal comma (0,5), as spreadsheets in many locales write; fields are then "
             "split at semicolons, tabs or white space",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::decimal_comma, .refusals = kReadsNothing,
     .man = R"roff(Read input numbers with a decimal comma
.RB ( 0,5
is 0.5), as spreadsheets in many locales export them.
The fields of a line are then separated by semicolons, tabs or white space,
never by commas: with
.B \-\-delimiter auto
the first line's semicolon, else its tab, else white space; giving
.B \-\-delimiter comma
or
.B any
is a usage error, and so is giving it with
.IR NUMBER s.
Output is unchanged (a decimal point).
Without it, a first line that has a semicolon or a tab and a field such as
.B 0,5
is an error that names this option, so that such a file is never read as
more numbers than it holds.)roff"},
    {.names = "--format", .value = "FMT", .help = "Output format: text, pretty, csv, json, jsonl",
     .commands = kRotationCommands, .kind = K::Choice, .text = &O::format, .choices = format_words,
     .man = R"roff(Output format:
.BR text ,
.BR pretty ,
.BR csv ,
.B json
or
.B jsonl
(see
.BR OUTPUT ).
Default:
.B text
when
.B \-t
is given or the command is not
.BR convert ,
else
.BR pretty .)roff"},
    {.names = "--no-header", .value = nullptr, .help = "Omit the CSV header row", .commands = kRotationCommands,
     .kind = K::Flag, .flag = &O::no_header, .man = R"roff(Omit the CSV header row.)roff"},
    {.names = "--units", .value = "UNIT",
     .help = "Angle unit of input and output: deg (default) or rad (or degrees, radians)",
     .commands = kRotationCommands, .kind = K::Choice, .text = &O::units, .choices = unit_words,
     .man = R"roff(Angle unit of input and output:
.B deg
(default) or
.B rad
.RB ( degrees " and " radians
are accepted too).)roff"},
    {.names = "--in-units", .value = "UNIT", .help = "Angle unit of the input alone", .commands = kRotationCommands,
     .kind = K::Choice, .text = &O::in_units, .choices = unit_words, .refusals = kReadsNothing,
     .man = R"roff(Angle unit of the input alone.)roff"},
    {.names = "--out-units", .value = "UNIT", .help = "Angle unit of the output alone", .commands = kRotationCommands,
     .kind = K::Choice, .text = &O::out_units, .choices = unit_words,
     .man = R"roff(Angle unit of the output alone.)roff"},
    {.names = "--in-frame", .value = "FRAME[/BODY]",
     .help = "Frames the input is written in, world/body (a plain FRAME is both): three letters for +x +y +z "
             "from F/B L/R U/D (E/W/N/S for world frames), e.g. FLU, NED, or flu, enu, ned, frd, opencv, opengl, "
             "gltf, unity, unreal, or a system's pair: ros (enu/flu), px4 (ned/frd); with --out-frame",
     .commands = kRotationCommands, .kind = K::Frame, .text = &O::in_frame, .given = &O::in_frame_given,
     .man = R"roff(The frames the input is written in: a world frame and a body frame, or one
.I FRAME
for both (see
.BR FRAMES ):
three letters for where +x, +y and +z point, from F/B, L/R and U/D (E/W/N/S
for R/L/F/B), such as
.B FLU
or
.BR NED ,
or a name:
.BR flu ,
.BR enu ,
.BR ned ,
.BR frd ,
.BR opencv ,
.BR opengl ,
.BR gltf ,
.B unity
or
.BR unreal ;
or a system's world/body pair:
.B ros
(enu/flu) or
.B px4
(ned/frd), also as either half of a pair
.RB ( ros/opencv
is enu/opencv).
Needs
.BR \-\-out\-frame .)roff"},
    {.names = "--out-frame", .value = "FRAME[/BODY]",
     .help = "Frames to re-express every rotation in (R_out = M_w R M_b^T); with --in-frame",
     .commands = kRotationCommands, .kind = K::Frame, .text = &O::out_frame, .given = &O::out_frame_given,
     .man = R"roff(The frames to re-express every rotation in, written likewise: R_out = M_w R_in
M_b\(haT, and a
.B matrix4
translation t_out = M_w t_in.
Needs
.BR \-\-in\-frame ;
world and body must change hand alike.)roff"},
    {.names = "--precision", .value = "N", .help = "Significant digits of output numbers, 1 to 17 (default 15)",
     .commands = kRotationCommands, .text = &O::precision, .man = R"roff(Significant digits of output numbers, 1 to 17 (default 15).
Below 17, a number below 10\(ha(1\-N) of the largest in its group is written 0
(see
.BR CONVENTIONS ,
Rounding noise).)roff"},
    {.names = "--lossless", .value = nullptr, .help = "Write the shortest text that reads back to the same double",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::lossless,
     .man = R"roff(Write the shortest text that reads back to the same double, every number
exactly (none written 0 as rounding noise).)roff"},
    {.names = "--unwrap", .value = nullptr,
     .help = "Make each record's Euler angles (and quaternion sign) the equivalent nearest the previous record's",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::unwrap, .variants = kUnwrapVariants,
     .man = R"roff(Make each record's Euler angles (and quaternion sign) the equivalent nearest
the previous record's (see
.BR CONVENTIONS ).
The default of
.B interp
and
.BR resample .)roff"},
    {.names = "--no-unwrap", .value = nullptr, .help = "Canonical angles and signs (the default)",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::no_unwrap, .variants = kNoUnwrapVariants,
     .man = R"roff(Canonical angles and signs.
The default of
.BR convert .)roff"},
    {.names = "-q,--quiet", .value = nullptr, .help = "Do not warn (gimbal lock, a header with no record after it)",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::quiet,
     .man = R"roff(Do not warn (gimbal lock, a header with no record after it).)roff"},
    {.names = "--keep-going", .value = nullptr, .help = kKeepGoingHelp, .commands = kRotationCommands,
     .kind = K::Flag, .flag = &O::keep_going, .man = R"roff(Report each bad record, skip it and go on; the exit status is then 1 at the
end.)roff"},
    {.names = "--strict", .value = nullptr,
     .help = "A quaternion (or axis) whose norm is not 1 within the tolerance is an error",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::strict,
     .man = R"roff(A quaternion (or axis) whose norm is not 1 within the tolerance is an error.)roff"},
    {.names = "--tolerance", .value = "X",
     .help = "Largest |R^T R - I| of an input matrix, and |norm - 1| under --strict (default 1e-6)",
     .commands = kRotationCommands, .text = &O::tolerance, .man = R"roff(Largest |R\(haT R \- I| of an input matrix, and |norm \- 1| under
.B \-\-strict
(default 1e\-6); also how far the last row of a
.B matrix4
may be from 0 0 0 1.)roff"},
    {.names = "--orthonormalize", .value = nullptr,
     .help = "Replace each input matrix by the nearest rotation instead of rejecting it",
     .commands = kRotationCommands, .kind = K::Flag, .flag = &O::orthonormalize,
     .man = R"roff(Replace each input matrix by the nearest rotation instead of rejecting it (a
reflection is still an error).)roff"},

    // The commands that write a result a record.
    {.names = "-j,--threads", .value = "N",
     .help = "Work on a regular file's records on N threads, 1 to 64 (0: one per core); the output is the same",
     .commands = of(C::Convert, C::Compose, C::Inverse, C::Apply, C::Diff), .text = &O::threads,
     .man = R"roff(Work on the records of a regular file (\-i FILE, or standard input
redirected from a file) on N threads, 1 to 64, or 0 for one per core
(default 1).
The lines after the first record are cut into chunks at line ends, worked on
in parallel and written in their order, each message where it belongs: the
output is the same, byte for byte, as with one thread.
It has no effect on a pipe or a terminal (the records then stream as they
come), on NUMBERs, on JSON input, or where each record depends on the one
before: with
.BR \-\-unwrap ,
.B compose \-\-running
and
.BR "diff \-\-consecutive" .)roff"},

    // interp and resample
    {.names = "--method", .value = "M",
     .help = "Interpolation: slerp (default), nlerp, squad, bezier, cubic, cubic:symmetric; channels:linear, "
             "channels:cubic (Euler input: each angle as a number, linear or a natural cubic spline)",
     .commands = kSequenceCommands, .kind = K::Choice, .text = &O::method, .choices = method_words,
     .man = R"roff(Interpolation:
.B slerp
(default),
.BR nlerp ,
.BR squad ,
.BR bezier ,
.BR cubic ,
.BR cubic:symmetric ,
.B channels:linear
or
.B channels:cubic
(see
.BR "INTERPOLATION METHODS" ;
the channel methods take an Euler input form).)roff"},
    {.names = "--long-way", .value = nullptr,
     .help = "Go the long way round between keys (q or -q, whichever is farther; not for channels:*)",
     .commands = kSequenceCommands, .kind = K::Flag, .flag = &O::long_way,
     .man = R"roff(Go the long way round between keys (q or \-q, whichever is farther).
Not with the channel methods (a usage error).)roff"},
    // interp
    {.names = "--steps", .value = "N", .help = "Write N samples evenly over u = 0..1, both ends included (N >= 2)",
     .commands = of(C::Interp), .text = &O::steps, .man = R"roff(Write N samples evenly over u = 0..1, both ends included (N \(>= 2).)roff"},
    {.names = "--at", .value = "U[,U...]", .help = "Write samples at these u values in [0, 1], comma-separated",
     .commands = of(C::Interp), .text = &O::at, .man = R"roff(Write samples at these u values in [0, 1], comma-separated.)roff"},
    // resample
    {.names = "--fps", .value = "F", .help = "Samples at t0, t0 + 1/F, ... up to the last key",
     .commands = of(C::Resample), .text = &O::fps, .man = R"roff(Samples at t0, t0 + 1/F, ... up to the last key (F > 0).
A sample within a billionth of 1/F of a key is that key.)roff"},
    {.names = "--dt", .value = "S", .help = "Samples at t0, t0 + S, ... up to the last key",
     .commands = of(C::Resample), .text = &O::dt, .man = R"roff(Samples at t0, t0 + S, ... up to the last key (S > 0).
F is per second and S in seconds whatever
.B \-\-time\-unit
says.
With either (and the others), a segment between two keys that would get more
than
.B \-\-max\-samples
samples is an error (exit status 1), found as the keys are read: see
.BR "Sample times" .)roff"},
    {.names = "--count", .value = "N",
     .help = "N samples evenly from the first key to the last, both included (N >= 2)", .commands = of(C::Resample),
     .text = &O::count, .man = R"roff(N samples evenly from the first key to the last, both included (N \(>= 2).)roff"},
    {.names = "--times", .value = "T[,T...]", .help = "Samples at these times, comma-separated",
     .commands = of(C::Resample), .text = &O::times, .man = R"roff(Samples at these times, comma-separated.
The times are in the keys' unit
.RB ( \-\-time\-unit ).)roff"},
    {.names = "--key-fps", .value = "F",
     .help = "The keys' times are frame numbers at F per second: --fps, --dt and --times are then in seconds, and "
             "the output's times are frames at --fps, numbered on from the first key's (else seconds)",
     .commands = of(C::Resample), .text = &O::key_fps, .man = R"roff(The keys' times are frame numbers at F frames per second (F > 0; zero, a
negative number or a word is a usage error).
.BR \-\-fps ,
.B \-\-dt
and
.B \-\-times
are then in seconds; the times written are frame numbers at the
.B \-\-fps
rate, numbered on from the first key's frame, or seconds with the other ways
of sampling (see
.BR resample ).)roff"},
    {.names = "--start-frame", .value = "N",
     .help = "With --key-fps and --fps: the first output frame's number (default: the first key's frame number)",
     .commands = of(C::Resample), .text = &O::start_frame, .man = R"roff(With
.B \-\-key\-fps
and
.BR \-\-fps :
the number of the first output frame (default: the first key's frame number);
output frame N\~+\~k is k/G seconds after the first key.
A number (not necessarily whole); without
.B \-\-key\-fps
and
.B \-\-fps
it is a usage error.)roff"},
    {.names = "--time-unit", .value = "UNIT",
     .help = "What the keys' times count: s (default), ms, us or ns; --fps and --dt stay per second and in "
             "seconds, --times is in the keys' unit, rates are per second",
     .commands = of(C::Resample), .kind = K::Choice, .text = &O::time_unit, .choices = time_unit_words,
     .man = R"roff(What the keys' times count:
.B s
(seconds, the default),
.BR ms ,
.B us
or
.BR ns .
.B \-\-fps
and
.B \-\-dt
stay per second and in seconds,
.B \-\-times
is in the keys' unit, times are written in the keys' unit, and rates are per
second (see
.BR "Sample times" ).
Another word, or
.B \-\-time\-unit
with
.BR \-\-key\-fps ,
is a usage error.)roff"},
    {.names = "--max-samples", .value = "N",
     .help = "The most samples between two keys (default 100000000): more is refused before the first is written",
     .commands = of(C::Resample), .text = &O::max_samples, .man = R"roff(The most samples one segment between two keys may get (a whole number, at
least 1; default 100000000): more is refused before the first is written
(exit status 1; see
.BR "Sample times" ).)roff"},
    {.names = "--clamp", .value = nullptr,
     .help = "Times outside the keys' span take the end keys instead of being an error", .commands = of(C::Resample),
     .kind = K::Flag, .flag = &O::clamp, .man = R"roff(Times outside the keys' span take the end keys instead of being an error.)roff"},
    {.names = "--time-col", .value = "N|NAME",
     .help = "The field holding the time: a 1-based number or a header name (default: the first)",
     .commands = of(C::Resample), .text = &O::time_col, .man = R"roff(The field that holds the time: a 1\-based number or a header name (default:
the first); with JSON input, the dotted PATH of its member (default:
.BR t ).)roff"},

    // compose
    {.names = "--left", .value = "'FORM N...'",
     .help = "A fixed rotation multiplied on the left of every product: 'FORM N N ...'", .commands = of(C::Compose),
     .text = &O::left, .given = &O::left_given, .man = R"roff(A fixed rotation multiplied on the left of every product: a form and its
numbers in one argument, such as
.BR "\-\-left \(aqeuler:ZYX 90 0 0\(aq" .)roff"},
    {.names = "--right", .value = "'FORM N...'",
     .help = "A fixed rotation multiplied on the right of every product: 'FORM N N ...'", .commands = of(C::Compose),
     .text = &O::right, .given = &O::right_given, .man = R"roff(A fixed rotation multiplied on the right of every product, written likewise.)roff"},
    {.names = "--running", .value = nullptr,
     .help = "Write the cumulative product R_1 R_2 ... R_k of the records so far", .commands = of(C::Compose),
     .kind = K::Flag, .flag = &O::running, .man = R"roff(Write the cumulative product R_1 R_2 ... R_k of the records so far, at each
record k.)roff"},

    // apply
    {.names = "--vector", .value = "X,Y,Z",
     .help = "The vector for every record (else each record holds x y z after the rotation)",
     .commands = of(C::Apply), .text = &O::vector, .man = R"roff(The vector for every record; without it, each record holds x y z after the
rotation.)roff"},
    {.names = "--direction", .value = nullptr, .help = "A matrix4 turns the vector without adding its translation",
     .commands = of(C::Apply), .kind = K::Flag, .flag = &O::direction,
     .man = R"roff(A
.B matrix4
turns the vector without adding its translation.)roff"},

    // diff
    {.names = "--consecutive", .value = nullptr,
     .help = "One rotation a record: write the difference from the previous record to this one",
     .commands = of(C::Diff), .kind = K::Flag, .flag = &O::consecutive,
     .man = R"roff(One rotation a record: write the difference from the previous record to this
one (from the second record on; a single record writes nothing, with a
warning).)roff"},

    // mean and align
    {.names = "--weight-col", .value = "N|NAME",
     .help = "The field holding each record's weight, at least 0 (default: all 1)",
     .commands = of(C::Mean, C::Align), .text = &O::weight_col, .variants = kWeightVariants,
     .man = R"roff(The field that holds each record's (each pair's) weight: a 1\-based number or
a header name; with JSON input, the dotted PATH of its member.
Weights must be finite and at least 0, and not all zero (default: every
weight 1).)roff"},

    // random
    {.names = "-n,--count", .value = "N", .help = "How many rotations (default 1)", .commands = of(C::Random),
     .text = &O::count_n, .man = R"roff(How many rotations to draw, 0 to 1000000000000 (default 1).)roff"},
    {.names = "--seed", .value = "S",
     .help = "The generator's seed, 0 to 2^64-1: the same rotations on every machine", .commands = of(C::Random),
     .text = &O::seed, .man = R"roff(The generator's seed, a whole number from 0 to 2\(ha64\-1
(18446744073709551615): the same seed gives the same rotations on every
machine.
Without it, a seed is drawn and said on standard error.)roff"},

    // identify: its own -f and --tolerance, and the shared options it takes, in its order.
    {.names = "-f,--from", .value = "FAMILY",
     .help = "Family of the unknown numbers (required): euler (3), quat (4), axisangle (4), rotvec (3), matrix (9)",
     .commands = of(C::Identify), .kind = K::Choice, .text = &O::from, .choices = family_words,
     .man = R"roff(The family of the unknown numbers (required):
.BR euler ,
.BR quat ,
.BR axisangle ,
.B rotvec
or
.BR matrix .)roff"},
    {.names = "-k,--known", .value = "FORM",
     .help = "Form of the known rotation that follows them in each record (required)", .commands = of(C::Identify),
     .kind = K::Form, .text = &O::known, .man = R"roff(The form of the known rotation that follows them in each record (required):
any FORM.)roff"},
    {.names = "--frames", .value = nullptr,
     .help = "Also try each reading under the 48 changes of axes (--in-frame T --out-frame FLU)",
     .commands = of(C::Identify), .kind = K::Flag, .flag = &O::frames,
     .man = R"roff(Also try each reading under the 48 changes of axes.)roff"},
    {.names = "--tolerance", .value = "X",
     .help = "Largest worst error (radians) of a reading that explains the data (default 1e-3); also bounds how far "
             "from orthonormal a matrix may be",
     .commands = of(C::Identify), .text = &O::tolerance, .man = R"roff(The largest worst error, in radians, of a reading that explains the data
(default 1e\-3); it also bounds how far from orthonormal a matrix may be.)roff"},
    {.names = "--orthonormalize", .value = nullptr,
     .help = "Replace each known matrix by the nearest rotation instead of rejecting it", .commands = of(C::Identify),
     .kind = K::Flag, .flag = &O::orthonormalize},
    {.names = "--format", .value = "FMT", .help = "Output format: text (default) or json", .commands = of(C::Identify),
     .kind = K::Choice, .text = &O::format, .choices = identify_format_words},
    {.names = "--in-units", .value = "UNIT", .help = "Angle unit of the known side: deg (default) or rad",
     .commands = of(C::Identify), .kind = K::Choice, .text = &O::in_units, .choices = unit_words},
    {.names = "-i,--input", .value = "FILE", .help = kInputHelp, .commands = of(C::Identify), .kind = K::File,
     .text = &O::input},
    {.names = "--cols", .value = "LIST",
     .help = "Fields holding the unknown numbers, then the known ones: 1-based numbers, ranges (2-5) or header "
             "names",
     .commands = of(C::Identify), .text = &O::cols},
    {.names = "--delimiter", .value = "D",
     .help = "What separates the fields of input lines: auto (default), comma, semicolon, tab, space, any",
     .commands = of(C::Identify), .kind = K::Choice, .text = &O::delimiter, .choices = delimiter_words},
    {.names = "-q,--quiet", .value = nullptr, .help = "Do not warn (a header with no record after it)",
     .commands = of(C::Identify), .kind = K::Flag, .flag = &O::quiet},
    {.names = "--keep-going", .value = nullptr, .help = kKeepGoingHelp, .commands = of(C::Identify), .kind = K::Flag,
     .flag = &O::keep_going},
};

// The text of a man page subsection before its first option.
struct SectionIntro {
  CommandSet commands;
  const char* intro;
};
const SectionIntro kSectionIntros[] = {
    {of(C::Interp), R"roff(One of
.B \-\-steps
and
.B \-\-at
is required.)roff"},
    {of(C::Resample), R"roff(One of
.BR \-\-fps ,
.BR \-\-dt ,
.B \-\-count
and
.B \-\-times
is required.)roff"},
    {kTopLevel, R"roff(As the first argument, in place of a command:)roff"},
};

}  // namespace

std::span<const OptionSpec> option_table() { return kOptions; }

std::string help_for(const OptionSpec& o, Command c) {
  std::string help = o.help;
  for (const HelpVariant& v : o.variants)
    if (takes(v.commands, c)) {
      help = v.help;
      break;
    }
  constexpr std::string_view kForms = "{forms}";
  if (const auto at = help.find(kForms); at != std::string::npos) help.replace(at, kForms.size(), core::form_list());
  return help;
}

const char* refusal(const OptionSpec& o, Command c) {
  for (const Refusal& r : o.refusals)
    if (takes(r.commands, c)) return r.message;
  return nullptr;
}

bool offers(const OptionSpec& o, Command c) { return takes(o.commands, c) && refusal(o, c) == nullptr; }

std::span<const Word> extras_for(const OptionSpec& o, Command c) {
  for (const HelpVariant& v : o.variants)
    if (takes(v.commands, c)) return v.extras.empty() ? o.extras : v.extras;
  return o.extras;
}

std::vector<std::string_view> option_names(const OptionSpec& o) {
  std::vector<std::string_view> names;
  std::string_view s = o.names;
  for (;;) {
    const std::size_t comma = s.find(',');
    names.push_back(s.substr(0, comma));
    if (comma == std::string_view::npos) return names;
    s.remove_prefix(comma + 1);
  }
}

const char* man_section_intro(CommandSet commands) {
  for (const SectionIntro& s : kSectionIntros)
    if (s.commands == commands) return s.intro;
  return nullptr;
}

}  // namespace rotconv::cli

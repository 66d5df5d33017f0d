# fish completion for rotconv. Install as ~/.config/fish/completions/rotconv.fish (or in
# /usr/share/fish/vendor_completions.d).
#
# tests/docs checks that the options here are those of `rotconv ... --help` and that the forms
# are those of core::form_spellings() (src/core/form.cpp).

# The command: the first argument if it names one, else convert (the default).
function __rotconv_command
    set -l tokens (commandline -opc)
    if set -q tokens[2]; and contains -- $tokens[2] convert interp resample compose inverse apply diff mean align random identify
        echo $tokens[2]
    else
        echo convert
    end
end

function __rotconv_using
    contains -- (__rotconv_command) $argv
end

# Nothing typed after "rotconv" yet: the place of a command, or of --version.
function __rotconv_at_start
    set -l tokens (commandline -opc)
    test (count $tokens) -eq 1
end

# Every FORM spelling, with a description.
function __rotconv_forms
    printf '%s\n' \
        'quat	unit quaternion, scalar first: w x y z' \
        'quat:wxyz	unit quaternion, scalar first: w x y z' \
        'quat:xyzw	unit quaternion, scalar last: x y z w' \
        'rpy	roll pitch yaw about fixed X, Y, Z (= euler:xyz)' \
        "ypr	yaw pitch roll, intrinsic Z-Y'-X'' (= euler:ZYX)" \
        "euler:unity	x y z as Unity's Transform.eulerAngles (= euler:zxy, listed x y z)" \
        "euler:unreal	roll pitch yaw as Unreal's FRotator (= euler:ZYX of yaw, -pitch, -roll)" \
        'axisangle	axis x y z, then the angle' \
        'rotvec	rotation vector: unit axis times angle' \
        'mrp	modified Rodrigues parameters, n tan(angle/4)' \
        'gibbs	Gibbs vector, n tan(angle/2)' \
        'matrix	3x3 rotation matrix, row-major' \
        'matrix:row	3x3 rotation matrix, row-major' \
        'matrix:col	3x3 rotation matrix, column-major' \
        'matrix4	4x4 homogeneous matrix, row-major' \
        'matrix4:row	4x4 homogeneous matrix, row-major' \
        'matrix4:col	4x4 homogeneous matrix, column-major'
    for s in xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz
        set -l S (string upper -- $s)
        printf '%s\n' \
            "euler:$S	intrinsic $S (rotating axes)" \
            "euler:$s	extrinsic $s (fixed axes)" \
            "euler:r$s	intrinsic $S (transforms3d spelling of euler:$S)" \
            "euler:s$s	extrinsic $s (transforms3d spelling of euler:$s)"
    end
end

# -t takes a comma-separated list: offer each form after the items already typed, and the
# pseudo-forms angle (every command), vector (apply alone) and the rates (interp and resample).
function __rotconv_form_list
    set -l token (string replace -r -- '^--to=' '' (commandline -ct))
    set -l before (string match -r -- '^.*,' $token)
    set -l pseudo "angle	the rotation's angle, in [0, 180] degrees"
    __rotconv_using apply; and set -a pseudo 'vector	the rotated vector R v (the default of apply)'
    if __rotconv_using interp; or __rotconv_using resample
        set -a pseudo 'angvel	angular velocity w, world frame (dR/dt R^T = [w]x)' \
            'angvel:body	angular velocity W, body frame (R^T dR/dt = [W]x)' \
            'angacc	angular acceleration dw/dt, world frame' \
            'angacc:body	angular acceleration dW/dt, body frame'
    end
    for form in (__rotconv_forms) $pseudo
        echo "$before$form"
    end
end

# --in-frame and --out-frame take FRAME or FRAME/BODY: offer the names (src/core/frame.hpp)
# after the part up to the slash already typed. Three letters such as FLU work too.
function __rotconv_frames
    set -l token (string replace -r -- '^--(in|out)-frame=' '' (commandline -ct))
    set -l before (string match -r -- '^[^/]*/' $token)
    for frame in \
        'flu	FLU, right-handed: ROS body frames (base_link)' \
        'enu	ENU, right-handed: ROS world frames (map, odom)' \
        'ned	NED, right-handed: aerospace and PX4 world frames' \
        'frd	FRD, right-handed: aerospace and PX4 body frames' \
        'opencv	RDF, right-handed: OpenCV cameras, ROS _optical frames' \
        'opengl	RUB, right-handed: OpenGL, three.js and Blender cameras' \
        'gltf	LUF, right-handed: glTF 2.0' \
        'unity	RUF, left-handed: Unity' \
        'unreal	FRU, left-handed: Unreal Engine' \
        "ros	ENU/FLU, a system's world/body pair: ROS REP 103" \
        "px4	NED/FRD, a system's world/body pair: PX4"
        echo "$before$frame"
    end
end

# The arguments are numbers: no file names unless an option asks for one.
complete -c rotconv -f

complete -c rotconv -n __rotconv_at_start -a convert -d 'Convert each record (the default command)'
complete -c rotconv -n __rotconv_at_start -a interp -d 'Interpolate between keys spaced evenly over u = 0..1'
complete -c rotconv -n __rotconv_at_start -a resample -d 'Resample timed keys (time, then rotation) at new times'
complete -c rotconv -n __rotconv_at_start -a compose -d "The product of each record's rotations (-f A,B,...)"
complete -c rotconv -n __rotconv_at_start -a inverse -d "The inverse of each record's rotation"
complete -c rotconv -n __rotconv_at_start -a apply -d "Each record's rotation applied to a vector: R v"
complete -c rotconv -n __rotconv_at_start -a diff -d "The rotation from a to b of each record's two: a^-1 b"
complete -c rotconv -n __rotconv_at_start -a mean -d "One rotation: the weighted mean of all the records' (Markley)"
complete -c rotconv -n __rotconv_at_start -a align -d 'One rotation: the best fit of R a to b over pairs of vectors (Wahba)'
complete -c rotconv -n __rotconv_at_start -a random -d 'Rotations drawn uniformly (-n N, --seed S)'
complete -c rotconv -n __rotconv_at_start -l version -d 'Print the version and exit'
complete -c rotconv -n __rotconv_at_start -l list-forms -d 'Print every form spelling and exit'
complete -c rotconv -n __rotconv_at_start -l list-commands -d 'Print every command name and exit'

# Options of every command.
complete -c rotconv -s f -l from -x -a '(__rotconv_forms)' -d 'Form of the input (required)'
complete -c rotconv -n 'not __rotconv_using identify' -s t -l to -x -a '(__rotconv_form_list)' -d 'Forms to write, comma-separated'
complete -c rotconv -s i -l input -r -F -d "Read records from FILE ('-': standard input)"
complete -c rotconv -n 'not __rotconv_using identify' -l input-format -x -a 'auto text json' -d 'How the input is read (auto: JSON if it starts with {)'
complete -c rotconv -l cols -x -d 'Fields holding the rotation: numbers, ranges or header names (JSON: member paths)'
complete -c rotconv -l delimiter -x -a 'auto comma semicolon tab space any' -d 'What separates the fields of input lines'
complete -c rotconv -l format -x -a 'text pretty csv json jsonl' -d 'Output format'
complete -c rotconv -n 'not __rotconv_using identify' -l no-header -d 'Omit the CSV header row'
complete -c rotconv -n 'not __rotconv_using identify' -l units -x -a 'deg rad' -d 'Angle unit of input and output'
complete -c rotconv -l in-units -x -a 'deg rad' -d 'Angle unit of the input alone'
complete -c rotconv -n 'not __rotconv_using identify' -l out-units -x -a 'deg rad' -d 'Angle unit of the output alone'
complete -c rotconv -n 'not __rotconv_using identify' -l in-frame -x -a '(__rotconv_frames)' -d 'Frames the input is written in, FRAME[/BODY] (with --out-frame)'
complete -c rotconv -n 'not __rotconv_using identify' -l out-frame -x -a '(__rotconv_frames)' -d 'Frames to re-express every rotation in, FRAME[/BODY] (with --in-frame)'
complete -c rotconv -n 'not __rotconv_using identify' -l precision -x -d 'Significant digits of output numbers, 1 to 17'
complete -c rotconv -n 'not __rotconv_using identify' -l lossless -d 'Write the shortest text that reads back to the same double'
complete -c rotconv -n 'not __rotconv_using identify' -l unwrap -d 'Continuous Euler angles and quaternion signs'
complete -c rotconv -n 'not __rotconv_using identify' -l no-unwrap -d 'Canonical Euler angles and quaternion signs'
complete -c rotconv -s q -l quiet -d 'Do not warn (gimbal lock, a header alone)'
complete -c rotconv -l keep-going -d 'Report each bad record, skip it and go on'
complete -c rotconv -n 'not __rotconv_using identify' -l strict -d 'A quaternion or axis whose norm is not 1 is an error'
complete -c rotconv -l tolerance -x -d 'Largest |R^T R - I| of an input matrix, |norm - 1| under --strict'
complete -c rotconv -l orthonormalize -d 'Replace each input matrix by the nearest rotation'
complete -c rotconv -s h -l help -d 'Print the help and exit'

# convert alone.
complete -c rotconv -n '__rotconv_using convert' -s j -l threads -x -d 'Convert a regular file on N threads (0: one per core)'

# interp and resample.
complete -c rotconv -n '__rotconv_using interp resample' -l method -x -d 'Interpolation method' -a "
    slerp\t'great arc, constant angular speed (default)'
    nlerp\t'normalized linear'
    squad\t'Shoemake\'s spherical quadrangle'
    bezier\t'Shoemake\'s quaternion Bezier curves'
    cubic\t'C2 rotation spline (scipy\'s RotationSpline)'
    cubic:symmetric\t'C2 rotation spline, symmetric under reversal'
    channels:linear\t'Each Euler angle linearly, as a number'
    channels:cubic\t'Each Euler angle by a natural cubic spline'"
complete -c rotconv -n '__rotconv_using interp resample' -l long-way -d 'Go the long way round between keys'

# interp alone.
complete -c rotconv -n '__rotconv_using interp' -l steps -x -d 'N samples evenly over u = 0..1, both ends included'
complete -c rotconv -n '__rotconv_using interp' -l at -x -d 'Samples at these u values in [0, 1], comma-separated'

# resample alone.
complete -c rotconv -n '__rotconv_using resample' -l fps -x -d 'Samples at t0, t0 + 1/F, ... up to the last key'
complete -c rotconv -n '__rotconv_using resample' -l dt -x -d 'Samples at t0, t0 + S, ... up to the last key'
complete -c rotconv -n '__rotconv_using resample' -l count -x -d 'N samples evenly from the first key to the last'
complete -c rotconv -n '__rotconv_using resample' -l times -x -d 'Samples at these times, comma-separated'
complete -c rotconv -n '__rotconv_using resample' -l clamp -d "Times outside the keys' span take the end keys"
complete -c rotconv -n '__rotconv_using resample' -l time-col -x -d 'The field that holds the time (number or header name)'
complete -c rotconv -n '__rotconv_using resample' -l key-fps -x -d "The keys' times are frame numbers at F per second"
complete -c rotconv -n '__rotconv_using resample' -l start-frame -x -d "With --key-fps and --fps: the first output frame's number"
complete -c rotconv -n '__rotconv_using resample' -l time-unit -x -d "What the keys' times count" -a "
    s\t'seconds (default)'
    ms\t'milliseconds'
    us\t'microseconds'
    ns\t'nanoseconds'"
complete -c rotconv -n '__rotconv_using resample' -l max-samples -x -d 'The most samples between two keys (default 100000000)'

# compose alone.
complete -c rotconv -n '__rotconv_using compose' -l left -x -d "A fixed rotation multiplied on the left of every product: 'FORM N...'"
complete -c rotconv -n '__rotconv_using compose' -l right -x -d "A fixed rotation multiplied on the right of every product: 'FORM N...'"
complete -c rotconv -n '__rotconv_using compose' -l running -d 'Write the cumulative product of the records so far'

# apply alone.
complete -c rotconv -n '__rotconv_using apply' -l vector -x -d 'The vector for every record: X,Y,Z'
complete -c rotconv -n '__rotconv_using apply' -l direction -d 'A matrix4 turns the vector without adding its translation'

# diff alone.
complete -c rotconv -n '__rotconv_using diff' -l consecutive -d 'One rotation a record: the difference from the previous record'

# mean and align.
complete -c rotconv -n '__rotconv_using mean align' -l weight-col -x -d 'The field holding the weights (number or header name)'

# random alone.
complete -c rotconv -n '__rotconv_using random' -s n -l count -x -d 'How many rotations (default 1)'
complete -c rotconv -n '__rotconv_using random' -l seed -x -d "The generator's seed, 0 to 2^64-1"
# ---- identify (begin) ------------------------------------------------------------------------
# identify: a FAMILY for -f, the known FORM for -k, and options of its own. (The options of
# every command above are offered after identify too; it rejects those it does not take.)
function __rotconv_identify
    set -l tokens (commandline -opc)
    set -q tokens[2]; and test "$tokens[2]" = identify
end
complete -c rotconv -n __rotconv_at_start -a identify -d 'Which convention are these numbers in?'
complete -c rotconv -n __rotconv_identify -s k -l known -x -a '(__rotconv_forms)' -d 'Form of the known rotation that follows them (required)'
complete -c rotconv -n __rotconv_identify -l frames -d 'Also try each reading under the 48 changes of axes'
complete -c rotconv -n __rotconv_identify -s f -l from -x -a 'euler quat axisangle rotvec matrix' -d 'Family of the unknown numbers (required)'
# ---- identify (end) --------------------------------------------------------------------------

#!/usr/bin/env python3
"""Writes fuzz_command's seed corpus (tests/fuzz/corpus/command) from the seeds listed below.

Each seed is a command line (a command, -f, -t, options from fuzz_command.cpp's table) with a
mode and a body; this script encodes it as fuzz_command.cpp's header says, finding each option's
index in that file's table, so the seeds keep their meaning when the table changes (run it again
then). Usage: gen_command_corpus.py ROTCONV [FUZZ_COMMAND]
ROTCONV (the built binary) gives the form spellings; with FUZZ_COMMAND (the built target) each
seed is decoded again (FUZZ_COMMAND_SHOW) and must give the command line it was made from.
"""
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
source = open(os.path.join(here, "fuzz_command.cpp")).read()

# The registry's order of commands (cli::commands(), src/cli/commands.cpp) and the enum's.
registry = ["convert", "interp", "resample", "identify", "compose", "inverse", "apply", "diff", "mean", "align",
            "random"]
enum = ["Convert", "Interp", "Resample", "Compose", "Inverse", "Apply", "Diff", "Mean", "Align", "Random",
        "Identify"]
bit = {name.lower(): 1 << i for i, name in enumerate(enum)}
masks = {"kSequences": bit["interp"] | bit["resample"],
         "kPerRecord": bit["convert"] | bit["compose"] | bit["inverse"] | bit["apply"] | bit["diff"],
         "kReducers": bit["mean"] | bit["align"]}
masks["kCommon"] = masks["kSequences"] | masks["kPerRecord"] | masks["kReducers"] | bit["random"]
masks["kReading"] = masks["kCommon"] & ~bit["random"]
masks["kIdentify"] = bit["identify"]
masks["kAll"] = masks["kCommon"] | masks["kIdentify"]


def mask_of(expr):
    value = 0
    for term in expr.split("|"):
        term = term.strip()
        m = re.fullmatch(r"bit\(Command::(\w+)\)", term)
        if m:
            value |= bit[m.group(1).lower()]
        elif term.startswith("kCommon & ~bit"):
            value |= masks["kCommon"] & ~bit[re.search(r"Command::(\w+)", term).group(1).lower()]
        else:
            value |= masks[term]
    return value


def parse_table():
    block = source[source.index("static const std::vector<Option> table = {"):]
    block = block[block.index("{") + 1:block.index("\n  };")]
    block = re.sub(r"//[^\n]*", "", block)
    entries = []
    for m in re.finditer(r'\{"([^"]+)",\s*\{((?:[^{}]|\n)*?)\},\s*([^}]+?)\},', block):
        values = re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(2))
        entries.append((m.group(1), values, mask_of(m.group(3))))
    return entries


def extras(marker):
    at = source.index(marker)
    chunk = source[at:source.index("})", at)]
    return re.findall(r'"((?:[^"\\]|\\.)*)"', chunk[chunk.index("{"):])


table = parse_table()
forms = subprocess.run([sys.argv[1], "--list-forms"], capture_output=True, text=True, check=True).stdout.split()
from_values = forms + extras("for (const char* more : {\"quat,quat\"")
to_values = forms + extras("for (const char* more : {\"angle\"")
families = ["euler", "quat", "axisangle", "rotvec", "matrix"]


def encode(command, args, body, compare=0, positional=False, grow=0, three=False, ones=False, param=7):
    """args: -f and -t (if any) first, then options as (name, value) pairs (value None for flags)."""
    c = registry.index(command)
    mode = compare | (4 if positional else 0) | (grow << 3) | (0x40 if three else 0) | (0x80 if ones else 0)
    f = t = None
    rest = []
    for name, value in args:
        if name == "-f":
            f = value
        elif name == "-t":
            t = value
        else:
            rest.append((name, value))
    if f is None:
        fb = 255
    else:
        values = families if command == "identify" else from_values
        fb = values.index(f)
    tb = 0 if t is None else 1 + to_values.index(t)
    own = [e for e in table if e[2] & bit[command]]
    picks = []
    for name, value in rest:
        for i, (n, values, _) in enumerate(own):
            if n == name and (value is None and not values or value in values):
                picks += [i, 0 if value is None else values.index(value)]
                break
        else:
            raise SystemExit(f"{command}: {name} {value} is not in the table")
    assert len(picks) // 2 < 16
    return bytes([c, mode, param, fb, tb, len(picks) // 2] + picks) + body.encode()


def line_of(command, args):
    words = ["rotconv", command]
    firsts = [a for a in args if a[0] == "-f"] + [a for a in args if a[0] == "-t"]
    for name, value in firsts + [a for a in args if a[0] not in ("-f", "-t")]:
        if name == "frames":
            words += value.split(" ")
        else:
            words.append(name)
            if value is not None:
                words.append(value)
    return words


seeds = {}


def seed(name, command, args, body, **mode):
    seeds[name] = (command, args, body, mode)


# Per command: a CSV file with a header, --cols naming the fields, a bad record in the middle;
# fail-fast and --keep-going; JSON lines with a truncated line in the middle; one JSON array;
# blank lines and comments; NUMBERs on the command line.
kg = ("--keep-going", None)
csv_quat = "name,qw,qx,qy,qz\na,1,0,0,0\nb,0.5,0.5,0.5,0.5\nc,1,x,0,0\nd,0,1,0,0\n\ne,0.9,0.1,0,0\n"
jsonl_quat = ('{"name":"a","quat":{"w":1,"x":0,"y":0,"z":0}}\n{"name":"b","quat":[0.5,0.5,0.5,0.5]}\n'
              '{"name":"c","quat":[1,0,\n{"name":"d","quat":{"w":0,"x":1,"y":0,"z":0}}\n\n'
              '{"name":"e","quat":[0.9,0.1,0,0]}\n')
array_quat = '[{"quat":[1,0,0,0]},\n {"quat":[0.5,0.5,0.5,0.5]},\n {"quat":[0,"x",0,0]},\n {"quat":[0,1,0,0]}]\n'
text_quat = "# keys\n1 0 0 0\n\n0.5 0.5 0.5 0.5\n1 0 0\n0 1 0 0\n  \n0.9, 0.1, 0, 0\n"

per_command = {
    "convert": ([("-f", "quat"), ("-t", "ypr")], "qw,qx,qy,qz"),
    "inverse": ([("-f", "quat"), ("-t", "quat")], "qw,qx,qy,qz"),
    "mean": ([("-f", "quat")], "qw,qx,qy,qz"),
}
for command, (args, cols) in per_command.items():
    seed(f"{command}_csv_header_cols", command, args + [("--cols", cols)], csv_quat)
    seed(f"{command}_csv_header_cols_keep_going_json", command,
         args + [("--cols", cols), kg, ("--format", "json")], csv_quat)
    seed(f"{command}_jsonl_truncated_keep_going", command, args + [kg, ("--format", "jsonl")], jsonl_quat)
    seed(f"{command}_json_array", command, args + [kg, ("--format", "csv")], array_quat)
    seed(f"{command}_text_blank_lines", command, args + [kg], text_quat, compare=2, param=1)
    seed(f"{command}_numbers", command, args, "1 0 0 0 0.5 0.5 0.5 0.5 1 x 0 0 0 1 0 0", positional=True)

csv_timed = "time,qw,qx,qy,qz\n0,1,0,0,0\n0.5,0.5,0.5,0.5,0.5\n0.7,1,x,0,0\n1,0,1,0,0\n\n2,0.9,0.1,0,0\n"
jsonl_timed = ('{"t":0,"quat":[1,0,0,0]}\n{"t":0.5,"quat":[0.5,0.5,0.5,0.5]}\n{"t":0.7,"quat":[1,0,\n'
               '{"t":1,"quat":{"w":0,"x":1,"y":0,"z":0}}\n{"t":2,"quat":[0.9,0.1,0,0]}\n')
for method in ["slerp", "squad", "cubic", "channels:cubic"]:
    f = "euler:ZYX" if method.startswith("channels") else "quat"
    seed(f"interp_{method}_csv_header_cols", "interp",
         [("-f", "quat"), ("--cols", "qw,qx,qy,qz"), ("--steps", "5"), ("--method", method), kg], csv_quat)
    seed(f"resample_{method}_csv_header_cols", "resample",
         [("-f", "quat"), ("--time-col", "time"), ("--cols", "qw,qx,qy,qz"), ("--fps", "10"), ("--method", method),
          kg, ("-t", "angvel,quat,angacc:body")], csv_timed)
seed("interp_jsonl_truncated", "interp", [("-f", "quat"), ("--at", "0,0.5,1"), kg, ("--format", "json")], jsonl_quat)
seed("interp_json_array", "interp", [("-f", "quat"), ("--steps", "5")], array_quat)
seed("interp_text_fail_fast", "interp", [("-f", "quat"), ("--steps", "50")], text_quat, compare=3)
seed("interp_numbers", "interp", [("-f", "quat"), ("--steps", "5")], "1 0 0 0 0 1 0 0 0 0 1 0", positional=True)
seed("resample_jsonl_truncated", "resample", [("-f", "quat"), ("--count", "5"), kg, ("--format", "jsonl")],
     jsonl_timed)
seed("resample_channels_euler", "resample",
     [("-f", "euler:ZYX"), ("--method", "channels:cubic"), ("--key-fps", "24"), ("--fps", "30")],
     "1 0 0 0\n13 270 0 0\n25 540 0 0\n")
seed("resample_numbers", "resample", [("-f", "rpy"), ("--times", "0.25,0.75")], "0 0 0 0 1 90 0 0",
     positional=True)

csv_two = ("name,qw,qx,qy,qz,rw,rx,ry,rz\na,1,0,0,0,0,1,0,0\nb,0.5,0.5,0.5,0.5,1,0,0,0\n"
           "c,1,0,0,0,1,0,y,0\nd,0,0,1,0,0,0,0,1\n")
jsonl_two = ('{"a":[1,0,0,0],"b":{"w":0,"x":1,"y":0,"z":0}}\n{"a":[1,0,\n'
             '{"a":[0.5,0.5,0.5,0.5],"b":[1,0,0,0]}\n')
for command in ["compose", "diff"]:
    args = [("-f", "quat,quat")]
    seed(f"{command}_csv_header_cols", command, args + [("--cols", "qw,qx,qy,qz,rw,rx,ry,rz")], csv_two)
    seed(f"{command}_csv_keep_going_jsonl", command,
         args + [("--cols", "qw,qx,qy,qz,rw,rx,ry,rz"), kg, ("--format", "jsonl")], csv_two, compare=1)
    seed(f"{command}_jsonl_paths", command, args + [("--cols", "a,b"), kg], jsonl_two)
    seed(f"{command}_numbers", command, args + [("-t", "ypr")], "1 0 0 0 0 1 0 0 0.5 0.5 0.5 0.5 1 0 0 0",
         positional=True)
seed("compose_running_frames", "compose",
     [("-f", "ypr"), ("-t", "ypr"), ("--right", "euler:ZYX 0 -30 0"), ("frames", "--in-frame enu/flu --out-frame ned/frd"),
      ("--running", None)], "90 0 0\n0 10 0\n0 0 x\n45 0 0\n")
seed("compose_matrix4_overflow", "compose", [("-f", "matrix4,matrix4"), ("--format", "json")],
     "1 0 0 -1e308 0 1 0 0 0 0 1 0 0 0 0 1 1 0 0 -1e308 0 1 0 0 0 0 1 0 0 0 0 1\n")
seed("diff_matrix4_overflow", "diff", [("-f", "matrix4,matrix4")],
     "1 0 0 -1e308 0 1 0 0 0 0 1 0 0 0 0 1 1 0 0 1e308 0 1 0 0 0 0 1 0 0 0 0 1\n")
seed("diff_consecutive", "diff", [("-f", "rotvec"), ("--consecutive", None), kg], "0 0 0\n0 0 90\nx\n0 90 0\n")

csv_vec = "name,qw,qx,qy,qz,vx,vy,vz\na,1,0,0,0,1,0,0\nb,0.5,0.5,0.5,0.5,0,0,1\nc,1,0,0,0,1,z,0\nd,0,1,0,0,0,1,0\n"
seed("apply_csv_header_cols", "apply", [("-f", "quat"), ("--cols", "2-8")], csv_vec)
seed("apply_csv_keep_going_json", "apply", [("-f", "quat"), ("--cols", "2-8"), kg, ("--format", "json")], csv_vec,
     compare=1, three=True)
seed("apply_jsonl", "apply", [("-f", "quat"), ("--vector", "1,0,0"), kg], jsonl_quat)
# 45 degrees about z: x + y overflows.
seed("apply_overflow", "apply", [("-f", "quat"), ("--vector", "1.7e308,1.7e308,0")],
     "0.923879532511287 0 0 0.38268343236509\n")
seed("apply_numbers", "apply", [("-f", "rotvec")], "0 0 90 1 0 0 0 0 180 0 1 0", positional=True)
seed("apply_matrix4_frames", "apply", [("-f", "matrix4"), ("frames", "--in-frame ros --out-frame px4")],
     "1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1 1 2 3\n")

csv_mean = "name,qw,qx,qy,qz,weight\na,1,0,0,0,1\nb,0.5,0.5,0.5,0.5,2\nc,1,0,0,0,-1\nd,0,1,0,0,0.5\n"
seed("mean_weights", "mean", [("-f", "quat"), ("--cols", "qw,qx,qy,qz"), ("--weight-col", "weight"), kg], csv_mean)
seed("mean_weights_fail_fast", "mean", [("-f", "quat"), ("--cols", "qw,qx,qy,qz"), ("--weight-col", "weight")],
     csv_mean)

csv_pairs = "a1,a2,a3,b1,b2,b3,weight\n1,0,0,0,1,0,1\n0,1,0,-1,0,0,2\n0,0,0,1,0,0,1\n0,0,1,0,0,1,1\n"
seed("align_csv_header_cols", "align", [("--cols", "a1,a2,a3,b1,b2,b3"), ("--weight-col", "weight")], csv_pairs)
seed("align_keep_going_json", "align", [("--cols", "a1,a2,a3,b1,b2,b3"), ("--weight-col", "weight"), kg,
                                        ("--format", "json")], csv_pairs)
seed("align_jsonl", "align", [("--cols", "a1,a2,a3,b1,b2,b3"), kg],
     '{"a1":1}\n{"a":[1,0,0],"b":[0,1,0]}\n{"a":[0,0,1],"b":[0,0,1]}\n')
seed("align_one_pair", "align", [], "1 0 0 0 1 0", positional=True)

csv_identify = "u1,u2,u3,k1,k2,k3,k4\n90,0,0,0.707106781186548,0,0,0.707106781186548\n10,20,x,1,0,0,0\n" \
               "0,90,0,0.707106781186548,0,0.707106781186548,0\n30,20,10,0.9515485,0.0381346,0.1893079,0.2392983\n"
seed("identify_csv_header_cols", "identify",
     [("-f", "euler"), ("-k", "quat"), ("--cols", "u1,u2,u3,k1,k2,k3,k4")], csv_identify)
seed("identify_keep_going_json", "identify",
     [("-f", "euler"), ("-k", "quat"), ("--cols", "u1,u2,u3,k1,k2,k3,k4"), kg, ("--format", "json")], csv_identify)
seed("identify_quat_numbers", "identify", [("-f", "quat"), ("-k", "matrix")],
     "0 0 0 1 1 0 0 0 -1 0 0 0 -1", positional=True)

# Control bytes in a header that a message lists (issue 20, item 14: escaped, as 'x\x1b').
seed("convert_header_control_bytes", "convert", [("-f", "quat"), ("-t", "ypr"), ("--cols", "qw,qx,qy,qz")],
     "q\x1b[31mw,qx,qy,qz\n1,0,0,0\n")
seed("random_json", "random", [("-n", "20"), ("--seed", "42"), ("-t", "quat,rpy"), ("--format", "json")], "",
     compare=3)
seed("random_closed", "random", [("-n", "20"), ("-t", "matrix")], "", compare=2, param=3)

# Growing buffers past their sizes (the target's modes; the seeds stay small): a line of 70000
# blanks after the first, the body repeated past 280 KiB (600 KiB, two chunks, for -j), the
# second line repeated on itself past 64 KiB (many JSON records on one line, a line of many
# numbers, a long pass-through field).
seed("convert_long_line", "convert", [("-f", "quat"), ("-t", "rpy"), ("--cols", "qw,qx,qy,qz"), kg], csv_quat,
     grow=5)
seed("convert_jsonl_long_line", "convert", [("-f", "quat"), ("-t", "rpy"), kg, ("--format", "jsonl")],
     jsonl_quat, grow=5)
seed("convert_repeated_threads", "convert", [("-f", "quat"), ("-t", "ypr"), ("--cols", "qw,qx,qy,qz"), kg],
     csv_quat, grow=6, compare=1)
seed("convert_repeated_threads_fail_fast", "convert", [("-f", "quat"), ("-t", "matrix")], text_quat, grow=6,
     compare=1, three=True)
seed("inverse_repeated_pipe", "inverse", [("-f", "quat"), kg], text_quat, grow=6, param=200)
seed("convert_jsonl_repeated_pipe", "convert", [("-f", "quat"), ("-t", "quat"), kg, ("--format", "json")],
     jsonl_quat, grow=6)
seed("convert_unwrap_pipe_ones", "convert", [("-f", "ypr"), ("-t", "ypr"), ("--unwrap", None), kg],
     "0 0 0\n170 0 0\n-170 0 0\nq\n90 89.9999999 0\n", ones=True)
seed("convert_jsonl_records_on_one_line", "convert", [("-f", "quat"), ("-t", "rpy"), kg, ("--format", "jsonl")],
     '{"quat":[1,0,0,0]}\n{"quat":[0,1,0,0]}{"quat":[0.5,0.5,0.5,0.5]}\n{"quat":[0,0,1,\n{"quat":[0,0,0,1]}\n',
     grow=7)
seed("convert_many_numbers_on_one_line", "convert", [("-f", "quat"), ("-t", "rpy"), kg], text_quat, grow=7)
seed("convert_long_passthrough", "convert", [("-f", "quat"), ("-t", "rpy"), ("--cols", "2-5"), kg],
     "name,qw,qx,qy,qz\npppppppppp\nx,1,0,y,0\nz,0,1,0,0\n", grow=7)
seed("mean_csv_long_line", "mean", [("-f", "quat"), ("--cols", "qw,qx,qy,qz"), kg], csv_quat, grow=7)

out = os.path.join(here, "corpus", "command")
os.makedirs(out, exist_ok=True)
for old in os.listdir(out):
    os.remove(os.path.join(out, old))
for name, (command, args, body, mode) in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(encode(command, args, body, **mode))

if len(sys.argv) > 2:  # each seed decoded again by the target: the command line it was made from
    bad = 0
    for name, (command, args, body, mode) in seeds.items():
        env = dict(os.environ, FUZZ_COMMAND_SHOW="/dev/null")
        r = subprocess.run([sys.argv[2], "-runs=1", os.path.join(out, name)], capture_output=True, text=True, env=env)
        shown = [line for line in r.stderr.splitlines() if line.startswith("rotconv ")]
        words = line_of(command, args)
        want = " ".join(words[:1] + [f"'{w}'" for w in words[1:]])
        if not shown or not shown[0].startswith(want):
            print(f"{name}: decoded as {shown[:1]}, made from {want}")
            bad = 1
    sys.exit(bad)

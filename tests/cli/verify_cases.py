#!/usr/bin/python3
"""Recompute golden cases' numbers with scipy, independently of rotconv's maths.

Run by hand (not by ctest: the tests must not need Python), with Debian's scipy 1.10:

    /usr/bin/python3 tests/cli/verify_cases.py BIN_DIR [CASE...]

Each case's `cmd` runs in its folder, as run_case.sh runs it, but with a `rotconv` first on PATH
that records every call (its arguments, its standard input, what it wrote) and then runs the real
one. Each call this script understands is then recomputed with scipy.spatial.transform.Rotation:
convert, compose (--left, --right, --running), inverse, diff (--consecutive), apply (--vector,
--direction), mean (--weight-col), align (--weight-col), interp and resample with slerp. What it
understands: text output (the default format), positional numbers or records of plain numbers
(standard input or -i FILE), the forms quat, quat:xyzw, rpy, ypr, euler:SEQ (and the
transforms3d spellings), axisangle, rotvec, mrp, gibbs, matrix, matrix:row, matrix:col,
matrix4 (translation too), angle and vector, in degrees or radians. Frames, --cols, CSV or JSON
input or output, euler:unity and euler:unreal are not recomputed (the call is "skipped", with the
reason).

A call's numbers agree when every number written is scipy's within 10^-(P-2) relative (P the
digits written, 15 by default; 17 with --lossless) or 1e-12 absolute, after scipy's numbers are
zeroed by the rounding noise rule (below 10^(1-P) of the largest magnitude in their group). Where scipy's convention
differs from the contract's on a choice that is not numeric (the quaternion's sign, Euler angles
at gimbal lock or at +-180, an axis of a zero rotation), the call agrees "as rotations" when the
written numbers read back (by scipy) to scipy's rotation within 1e-9 rad. The case's golden
output is the real rotconv's (ctest compares it byte by byte), so a case all of whose numeric
calls agree has expected numbers that scipy reproduces.

Prints one line a case: NAME: agree N | as-rotations N | differ N | skipped N (reasons), then
the differing calls. Exit status 0.
"""
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial.transform import Rotation as R
from scipy.spatial.transform import Slerp

CASES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases")

WRAPPER = r"""#!/usr/bin/env bash
n=$(mktemp -d "$VERIFY_LOG/call.XXXXXXXX")
date +%s%N > "$n/order"
printf '%s\0' "$@" > "$n/args"
pwd > "$n/cwd"
if [ -t 0 ]; then : > "$n/stdin"; exec 0</dev/null; fi
tee "$n/stdin" | "$VERIFY_REAL" "$@" > "$n/stdout"
status=${PIPESTATUS[1]}
echo "$status" > "$n/status"
cat "$n/stdout"
exit "$status"
"""

VALUE_OPTIONS = {
    "-f", "--from", "-t", "--to", "-i", "--input", "--input-format", "--cols", "--delimiter", "--format",
    "--units", "--in-units", "--out-units", "--in-frame", "--out-frame", "--precision", "--tolerance",
    "--left", "--right", "--vector", "--weight-col", "--times", "--fps", "--dt", "--count", "--method",
    "--time-col", "--key-fps", "--start-frame", "--time-unit", "--max-samples", "--steps", "--at", "-j",
    "--threads", "-n", "--seed", "--family", "-k", "--known", "--fit-tolerance", "--generate",
}
COMMANDS = {"convert", "interp", "resample", "compose", "inverse", "apply", "diff", "mean", "align", "random",
            "identify", "help"}
# Options that change nothing this script recomputes (messages, failure handling).
HARMLESS = {"-q", "--quiet", "--keep-going", "--no-unwrap", "--no-header", "--strict", "--tolerance",
            "--delimiter", "-j", "--threads", "--max-samples"}


class Skip(Exception):
    pass


UNKNOWN = "unknown"  # a record scipy cannot take (rotconv may: a zero axis of a zero angle)


def unit_rad(word):
    if word in ("rad", "radians"):
        return True
    if word in ("deg", "degrees"):
        return False
    raise Skip(f"unit {word}")


SIZES = {"quat": 4, "quat:wxyz": 4, "quat:xyzw": 4, "rpy": 3, "ypr": 3, "axisangle": 4, "rotvec": 3, "mrp": 3,
         "gibbs": 3, "matrix": 9, "matrix:row": 9, "matrix:col": 9, "matrix4": 16, "matrix4:row": 16,
         "matrix4:col": 16}


def euler_seq(form):
    if not form.startswith("euler:"):
        return None
    s = form[6:]
    if len(s) == 4 and s[0] in "rs" and all(c in "xyz" for c in s[1:]):
        return s[1:].upper() if s[0] == "r" else s[1:]
    if len(s) == 3 and (all(c in "XYZ" for c in s) or all(c in "xyz" for c in s)) and s[0] != s[1] and s[1] != s[2]:
        return s
    raise Skip(f"form {form}")


def size(form):
    if euler_seq(form):
        return 3
    if form in SIZES:
        return SIZES[form]
    raise Skip(f"form {form}")


def decode(form, v, rad):
    """(Rotation, translation) from the numbers of one form."""
    t = np.zeros(3)
    seq = euler_seq(form)
    if seq:
        return R.from_euler(seq, v, degrees=not rad), t
    if form in ("quat", "quat:wxyz"):
        return R.from_quat([v[1], v[2], v[3], v[0]]), t
    if form == "quat:xyzw":
        return R.from_quat(v), t
    if form == "rpy":
        return R.from_euler("xyz", v, degrees=not rad), t
    if form == "ypr":
        return R.from_euler("ZYX", v, degrees=not rad), t
    if form == "axisangle":
        n = np.linalg.norm(v[:3])
        if not (n > 1e-150 and math.isfinite(n)):
            raise Skip("an axis scipy's arithmetic cannot normalise (zero or denormal)")
        axis = np.array(v[:3]) / n
        angle = v[3] if rad else math.radians(v[3])
        return R.from_rotvec(axis * angle), t
    if form == "rotvec":
        return R.from_rotvec(v, degrees=not rad), t
    if form == "mrp":
        return R.from_mrp(v), t
    if form == "gibbs":
        g = np.array(v)
        n = np.linalg.norm(g)
        return (R.identity() if n == 0 else R.from_rotvec(g / n * 2 * math.atan(n))), t
    if form in ("matrix", "matrix:row"):
        return R.from_matrix(np.array(v).reshape(3, 3)), t
    if form == "matrix:col":
        return R.from_matrix(np.array(v).reshape(3, 3).T), t
    if form in ("matrix4", "matrix4:row", "matrix4:col"):
        m = np.array(v).reshape(4, 4)
        if form == "matrix4:col":
            m = m.T
        return R.from_matrix(m[:3, :3]), m[:3, 3].copy()
    raise Skip(f"form {form}")


def encode(form, rot, t, rad):
    """The numbers of one output form (scipy's conventions), and whether only the rotation
    they stand for is to be compared when they differ (a choice scipy makes otherwise)."""
    seq = euler_seq(form)
    if seq:
        return list(rot.as_euler(seq, degrees=not rad))
    q = rot.as_quat()  # x y z w
    if form in ("quat", "quat:wxyz"):
        return [q[3], q[0], q[1], q[2]]
    if form == "quat:xyzw":
        return list(q)
    if form == "rpy":
        return list(rot.as_euler("xyz", degrees=not rad))
    if form == "ypr":
        return list(rot.as_euler("ZYX", degrees=not rad))
    rv = rot.as_rotvec()
    angle = float(np.linalg.norm(rv))
    if form == "axisangle":
        axis = rv / angle if angle > 0 else np.array([1.0, 0, 0])
        return list(axis) + [angle if rad else math.degrees(angle)]
    if form == "rotvec":
        return list(rv if rad else np.degrees(rv))
    if form == "mrp":
        return list(rot.as_mrp())
    if form == "gibbs":
        return list(rv / angle * math.tan(angle / 2)) if angle > 0 else [0.0, 0.0, 0.0]
    if form == "angle":
        return [angle if rad else math.degrees(angle)]
    if form in ("matrix", "matrix:row"):
        return list(rot.as_matrix().reshape(9))
    if form == "matrix:col":
        return list(rot.as_matrix().T.reshape(9))
    if form in ("matrix4", "matrix4:row", "matrix4:col"):
        m = np.eye(4)
        m[:3, :3] = rot.as_matrix()
        m[:3, 3] = t
        return list((m.T if form == "matrix4:col" else m).reshape(16))
    raise Skip(f"output form {form}")


def out_size(form):
    return 1 if form == "angle" else 3 if form == "vector" else size(form)


def noise_groups(form, n):
    """The groups of a form's numbers that rounding noise is zeroed in (shared/CLI.md, "More of
    what people paste"): lists of indices; an angle or a time alone is in none."""
    if form in ("angle", "time"):
        return []
    if form == "axisangle":
        return [[0, 1, 2]]
    if form in ("matrix4", "matrix4:row"):
        return [[0, 1, 2, 4, 5, 6, 8, 9, 10], [3, 7, 11]]
    if form == "matrix4:col":
        return [[0, 1, 2, 4, 5, 6, 8, 9, 10], [12, 13, 14]]
    return [list(range(n))]


def zeroed(form, numbers, digits):
    """scipy's numbers as rotconv writes them at `digits` significant digits: below 10^(1-p) of
    the largest magnitude of its group, a number is written 0 (none at 17 digits)."""
    if digits >= 17:
        return numbers
    out = list(numbers)
    for g in noise_groups(form, len(numbers)):
        largest = max(abs(numbers[i]) for i in g)
        for i in g:
            if abs(numbers[i]) < 10.0 ** (1 - digits) * largest:
                out[i] = 0.0
    return out


def close(a, b, rel):
    return abs(a - b) <= max(1e-12, rel * max(abs(a), abs(b)))


def numbers_agree(got, want, rel):
    return len(got) == len(want) and all(close(a, b, rel) for a, b in zip(got, want))


def parse_call(args):
    o = {"command": "convert", "values": {}, "flags": set(), "positional": []}
    i = 0
    if args and args[0] in COMMANDS:
        o["command"] = args[0]
        i = 1
    only_positional = False
    while i < len(args):
        a = args[i]
        if not only_positional and a == "--":
            only_positional = True
        elif not only_positional and a.startswith("-") and not re.match(r"^-[0-9.]", a) and not a.startswith("-inf"):
            name, eq, value = a.partition("=")
            if name in VALUE_OPTIONS:
                if not eq:
                    i += 1
                    if i >= len(args):
                        raise Skip("option without value")
                    value = args[i]
                o["values"][name] = value
            else:
                o["flags"].add(name)
        else:
            o["positional"].append(a)
        i += 1
    return o


def tokens_to_numbers(text):
    out = []
    for w in re.split(r"[\s,;\[\]()]+", text):
        if not w:
            continue
        try:
            x = float(w)
        except ValueError:
            raise Skip("a field that is not a number")
        if not math.isfinite(x):
            raise Skip("a number that is not finite")
        if abs(x) > 1e9:
            raise Skip("a huge number (scipy reduces angles and squares norms in doubles)")
        out.append(x)
    return out


def records_of(o, stdin, cwd):
    if o["positional"]:
        nums = tokens_to_numbers(" ".join(o["positional"]))
        return None, nums
    path = o["values"].get("-i") or o["values"].get("--input")
    if path and path != "-":
        with open(os.path.join(cwd, path), "rb") as f:
            data = f.read()
    else:
        data = stdin
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        raise Skip("input not ASCII")
    if text.lstrip().startswith(("{", "[")) and "{" in text:
        raise Skip("JSON input")
    lines = []
    for line in text.splitlines():
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        s = re.sub(r"(^|[\s\]])#.*", r"\1", s).strip()  # a comment after a blank or a bracket
        if not s:
            continue
        try:
            lines.append(tokens_to_numbers(s))
        except Skip:
            if not o.get("tolerant"):
                raise
            lines.append(UNKNOWN)  # not plain numbers: rotconv may refuse it or read it (NAME=NUMBER)
    return lines, None


def split_records(lines, flat, width, command, tolerant=False):
    if lines is not None:
        for k, r in enumerate(lines):
            if r is not UNKNOWN and len(r) != width:
                if not tolerant:
                    raise Skip("a record of another size")
                lines[k] = UNKNOWN
        if not tolerant and UNKNOWN in lines:
            raise Skip("a field that is not a number")
        return lines
    if width == 0 or len(flat) % width:
        raise Skip("positional numbers not a multiple of the record")
    return [flat[k:k + width] for k in range(0, len(flat), width)]


def predict(o, stdin, cwd):
    """The lines of numbers scipy writes, each a list of (numbers, form) chunks."""
    v, flags, cmd = o["values"], o["flags"], o["command"]
    for name in list(v) + list(flags):
        if name in HARMLESS or name in ("-f", "--from", "-t", "--to", "-i", "--input", "--units", "--in-units",
                                        "--out-units", "--precision", "--lossless", "--left", "--right",
                                        "--running", "--vector", "--direction", "--consecutive", "--weight-col",
                                        "--times", "--fps", "--dt", "--count", "--method", "--steps", "--at"):
            continue
        if name == "--format" and v[name] in ("text", "csv", "json", "jsonl"):
            continue
        if name == "--input-format" and v[name] in ("auto", "text"):
            continue
        raise Skip(f"option {name}")
    if cmd not in ("convert", "compose", "inverse", "diff", "apply", "mean", "align", "interp", "resample"):
        raise Skip(f"command {cmd}")
    if v.get("--method", "slerp") != "slerp":
        raise Skip(f"method {v['--method']}")
    rad_in = rad_out = False
    if "--units" in v:
        rad_in = rad_out = unit_rad(v["--units"])
    if "--in-units" in v:
        rad_in = unit_rad(v["--in-units"])
    if "--out-units" in v:
        rad_out = unit_rad(v["--out-units"])
    froms = (v.get("-f") or v.get("--from") or "").split(",") if cmd != "align" else []
    if cmd != "align" and froms == [""]:
        raise Skip("no -f")
    to = v.get("-t") or v.get("--to")
    if to is None:
        if cmd == "convert":
            raise Skip("convert without -t (pretty)")
        to = "quat" if cmd == "align" else "vector" if cmd == "apply" else froms[0]
    tos = to.split(",")
    for f in tos:
        if f != "vector" or cmd != "apply":
            out_size(f)

    def write(rot, t, vec=None):
        chunks = []
        for f in tos:
            if f == "vector":
                if vec is None:
                    raise Skip("vector outside apply")
                chunks.append((list(vec), "vector", None))
            else:
                chunks.append((encode(f, rot, t, rad_out), f, rot))
        return chunks

    lines, flat = records_of(o, stdin, cwd)

    if cmd == "align":
        weight_col = v.get("--weight-col")
        width = 6 + (1 if weight_col else 0)
        recs = split_records(lines, flat, width, cmd)
        if weight_col and weight_col != "7":
            raise Skip("weight column not the 7th")
        a = np.array([r[0:3] for r in recs])
        b = np.array([r[3:6] for r in recs])
        w = np.array([r[6] for r in recs]) if weight_col else None
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            # scipy's align_vectors(a, b): the rotation that takes b onto a; rotconv's takes a
            # onto b (CLI.md: align writes R with R a = b): scipy's with the pairs swapped.
            rot, _ = R.align_vectors(b, a, weights=w)
        return [write(rot, np.zeros(3))]

    if cmd in ("interp", "resample"):
        if o.get("tolerant"):
            raise Skip("a refused record in a sequence")
        if len(froms) != 1:
            raise Skip("several forms")
        f = froms[0]
        n = size(f)
        if cmd == "resample":
            if "--time-col" in v or "--key-fps" in v or "--time-unit" in v or "--clamp" in flags:
                raise Skip("resample's time options")
            recs = split_records(lines, flat, n + 1, cmd)
            times = np.array([r[0] for r in recs])
            rots = [decode(f, r[1:], rad_in)[0] for r in recs]
            t0, t1 = times[0], times[-1]
            if "--times" in v:
                ts = [float(x) for x in v["--times"].split(",")]
            elif "--fps" in v or "--dt" in v:
                step = 1 / float(v["--fps"]) if "--fps" in v else float(v["--dt"])
                ts = []
                k = 0
                while t0 + k * step <= t1 * (1 + 1e-15) + 1e-300:
                    ts.append(t0 + k * step)
                    k += 1
                    if k > 10000:
                        raise Skip("over 10000 samples")
            elif "--count" in v:
                c = int(v["--count"])
                ts = [t0 + (t1 - t0) * k / (c - 1) for k in range(c)]
            else:
                raise Skip("no sampling")
        else:
            recs = split_records(lines, flat, n, cmd)
            rots = [decode(f, r, rad_in)[0] for r in recs]
            times = np.linspace(0, 1, len(recs))
            if "--steps" in v:
                c = int(v["--steps"])
                ts = [k / (c - 1) for k in range(c)]
            elif "--at" in v:
                ts = [float(x) for x in v["--at"].split(",")]
            else:
                raise Skip("no sampling")
        if len(rots) < 2:
            raise Skip("fewer than 2 keys")
        # The short way from key to key (the quaternion sign nearest the previous key's), as
        # rotconv's slerp takes it; scipy's Slerp takes the short way too.
        for a, b in zip(rots, rots[1:]):
            if (a.inv() * b).magnitude() > math.pi - 1e-9:
                raise Skip("keys a half turn apart (either way is the short way)")
        slerp = Slerp(times, R.concatenate(rots))
        out = []
        for t in ts:
            rot = slerp([t])[0]
            line = write(rot, np.zeros(3))
            line = [([t], "time", None)] + line  # resample's time, interp's u
            out.append(line)
        return out

    sizes = [size(f) for f in froms]
    if cmd == "diff" and len(froms) == 1 and "--consecutive" not in flags:
        froms, sizes = froms * 2, sizes * 2
    if cmd == "compose" and len(froms) == 1:
        pass
    extra = 0
    vector = None
    if cmd == "apply":
        if "--vector" in v:
            vector = np.array([float(x) for x in v["--vector"].split(",")])
        else:
            extra = 3
    width = sum(sizes) + extra
    tolerant = bool(o.get("tolerant")) and lines is not None
    if tolerant and (cmd not in ("convert", "inverse", "apply", "compose", "diff") or "--running" in flags
                     or "--consecutive" in flags):
        raise Skip("a refused record in a sequence")
    recs = split_records(lines, flat, width, cmd, tolerant)

    def operands(r):
        out, k = [], 0
        for f, n in zip(froms, sizes):
            out.append(decode(f, r[k:k + n], rad_in))
            k += n
        return out, r[k:]

    def fixed(text):
        parts = text.split()
        return decode(parts[0], [float(x) for x in parts[1:]], rad_in)

    def mul(a, b):  # transforms: [Ra ta][Rb tb] = [Ra Rb, Ra tb + ta]
        return a[0] * b[0], a[0].apply(b[1]) + a[1]

    out = []
    if cmd == "mean":
        if "--weight-col" in v:
            raise Skip("mean's weight column")
        rots = [operands(r)[0][0][0] for r in recs]
        return [write(R.concatenate(rots).mean(), np.zeros(3))]
    total = None
    previous = None
    for r in recs:
        if r is UNKNOWN:
            out.append(UNKNOWN)
            continue
        written = len(out)
        try:
            ops, rest = operands(r)
            if cmd == "convert":
                if len(ops) != 1:
                    raise Skip("several forms")
                out.append(write(*ops[0]))
            elif cmd == "inverse":
                rot, t = ops[0]
                out.append(write(rot.inv(), -rot.inv().apply(t)))
            elif cmd == "compose":
                p = ops[0]
                for q in ops[1:]:
                    p = mul(p, q)
                if "--running" in flags:
                    total = p if total is None else mul(total, p)
                    p = total
                if "--left" in v:
                    p = mul(fixed(v["--left"]), p)
                if "--right" in v:
                    p = mul(p, fixed(v["--right"]))
                out.append(write(*p))
            elif cmd == "diff":
                if "--consecutive" in flags:
                    cur = ops[0]
                    if previous is not None:
                        d = previous[0].inv() * cur[0]
                        out.append(write(d, np.zeros(3)))
                    previous = cur
                else:
                    a, b = ops[0], ops[1]
                    if np.any(a[1]) or np.any(b[1]):
                        raise Skip("diff of translations")
                    out.append(write(a[0].inv() * b[0], np.zeros(3)))
            elif cmd == "apply":
                rot, t = ops[0]
                x = vector if vector is not None else np.array(rest)
                y = rot.apply(x) + (0 if "--direction" in flags else t)
                out.append(write(rot, t, y))
        except Exception:
            # Each record alone when some are refused: one scipy cannot take writes nothing
            # here either, and compare() matches the written records to these in order.
            if not tolerant:
                raise
            del out[written:]
            out.append(UNKNOWN)
    return out


def flatten(x, out):
    if isinstance(x, bool) or x is None or isinstance(x, str):
        return out  # "units": "deg" and the like
    if isinstance(x, (int, float)):
        out.append(float(x))
    elif isinstance(x, list):
        for y in x:
            flatten(y, out)
    elif isinstance(x, dict):
        for k, y in x.items():
            if k != "rms":  # align's fit, not recomputed
                flatten(y, out)
    return out


def output_rows(o, text):
    """Each written record's numbers, in order: text lines, CSV rows (after the header), or the
    members of each JSON record in their order."""
    fmt = o["values"].get("--format", "text")
    if fmt in ("json", "jsonl"):
        import json
        if fmt == "jsonl":
            records = [json.loads(l) for l in text.splitlines() if l.strip()]
        else:
            records = json.loads(text)
            if isinstance(records, dict):
                records = [records]
        return [flatten(r, []) for r in records]
    lines = [l for l in text.splitlines() if l.strip()]
    if fmt == "csv":
        if "--no-header" not in o["flags"]:
            lines = lines[1:]
        return [[float(x) for x in l.split(",")] for l in lines]
    return [[float(x) for x in l.split()] for l in lines]


def compare(o, want_lines, got_text):
    lossless = "--lossless" in o["flags"]
    digits = 17 if lossless else int(o["values"].get("--precision", "15"))
    rel = max(10.0 ** -(digits - 2), 1e-15)
    try:
        rows = output_rows(o, got_text)
    except (ValueError, TypeError):
        return "skip", "output not plain numbers"
    if o.get("tolerant"):
        # Some records were refused: each written record must be scipy's for the next good one.
        exact = True
        k = 0
        for got in rows:
            unknown = False
            while k < len(want_lines):
                wl = want_lines[k]
                k += 1
                if wl is None:
                    continue
                if wl is UNKNOWN:
                    unknown = True
                    continue
                verdict, _ = compare_row(o, got, wl, rel, digits)
                if verdict != "differ":
                    exact = exact and verdict == "agree"
                    break
            else:
                if unknown:
                    return "skip", "records scipy cannot take"
                return "differ", f"a written record scipy does not give: {got}"
        return ("agree" if exact else "as-rotations"), ""
    if len(rows) != len(want_lines):
        return "differ", f"{len(rows)} records written, scipy {len(want_lines)}"
    exact = True
    for got, wl in zip(rows, want_lines):
        verdict, why = compare_row(o, got, wl, rel, digits)
        if verdict == "differ":
            return verdict, why
        exact = exact and verdict == "agree"
    return ("agree" if exact else "as-rotations"), ""


def compare_row(o, got, wl, rel, digits):
    exact = True
    if True:
        k = 0
        for numbers, form, rot in wl:
            if o["values"].get("--format") in ("json", "jsonl"):
                if form == "quat:xyzw":
                    form, numbers = "quat", numbers[3:] + numbers[:3]  # JSON's "quat" is w x y z always
                elif form in ("matrix:col", "matrix4:col"):  # and its matrices rows of rows
                    n = 3 if form == "matrix:col" else 4
                    form = form.split(":")[0]
                    numbers = list(np.array(numbers).reshape(n, n).T.reshape(n * n))
            g = got[k:k + len(numbers)]
            k += len(numbers)
            numbers = zeroed(form, numbers, digits)
            if numbers_agree(g, numbers, rel):
                continue
            if form in ("quat", "quat:wxyz", "quat:xyzw") and numbers_agree(g, [-x for x in numbers], rel):
                exact = False
                continue
            if form in ("time", "vector", "angle") or len(g) != len(numbers):
                return "differ", f"{form}: wrote {g}, scipy {numbers}"
            v = o["values"]
            rad = unit_rad(v["--out-units"]) if "--out-units" in v else "--units" in v and unit_rad(v["--units"])
            try:
                back = decode(form, g, rad)[0]
            except (Skip, ValueError):
                return "differ", f"{form}: wrote {g}, scipy {numbers}"
            # The written numbers read back against scipy's rotation itself (not its own numbers
            # for it: near gimbal lock scipy's as_euler is the less accurate one).
            if (back.inv() * rot).magnitude() < max(1e-9, rel * 100):
                exact = False
                continue
            return "differ", f"{form}: wrote {g}, scipy {numbers}"
        if k != len(got):
            return "differ", f"wrote {len(got)} numbers, scipy {k}"
    return ("agree" if exact else "as-rotations"), ""


def run_case(bin_dir, name):
    case = os.path.join(CASES, name)
    with tempfile.TemporaryDirectory() as tmp:
        wrap_dir = os.path.join(tmp, "bin")
        log = os.path.join(tmp, "log")
        os.makedirs(wrap_dir)
        os.makedirs(log)
        with open(os.path.join(wrap_dir, "rotconv"), "w") as f:
            f.write(WRAPPER)
        os.chmod(os.path.join(wrap_dir, "rotconv"), 0o755)
        env = dict(os.environ, PATH=wrap_dir + ":" + bin_dir + ":" + os.environ["PATH"], LC_ALL="C",
                   VERIFY_LOG=log, VERIFY_REAL=os.path.join(bin_dir, "rotconv"))
        stdin_path = os.path.join(case, "stdin")
        with open(os.path.join(case, "cmd")) as f:
            cmd = f.read()
        with open(stdin_path if os.path.exists(stdin_path) else os.devnull, "rb") as stdin:
            try:
                subprocess.run(["bash", "-c", cmd], cwd=case, env=env, stdin=stdin, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, timeout=60)
            except subprocess.TimeoutExpired:
                return {"skip": 1}, ["the case took over 60 s"]
        calls = sorted(os.listdir(log), key=lambda c: open(os.path.join(log, c, "order")).read())
        counts = {"agree": 0, "as-rotations": 0, "differ": 0, "skip": 0}
        notes = []
        for c in calls:
            d = os.path.join(log, c)
            args = open(os.path.join(d, "args"), "rb").read().decode("utf-8", "replace").split("\0")[:-1]
            stdin = open(os.path.join(d, "stdin"), "rb").read()
            got = open(os.path.join(d, "stdout"), "rb").read().decode("utf-8", "replace")
            cwd = open(os.path.join(d, "cwd")).read().strip()
            shown = "rotconv " + " ".join(shlex.quote(a) for a in args)
            status = open(os.path.join(d, "status")).read().strip()
            if not got.strip():
                counts["skip"] += 1
                notes.append(f"  skipped (nothing written): {shown}")
                continue
            if len(got) > 100000 or len(stdin) > 100000:
                counts["skip"] += 1
                notes.append(f"  skip (over 100 kB of input or output, a test of volume): {shown}")
                continue
            try:
                o = parse_call(args)
                # Exit status 1: some records were refused (the case's messages say which); the
                # records written are matched, in order, to scipy's for the good ones.
                o["tolerant"] = status != "0"
                want = predict(o, stdin, cwd)
                verdict, why = compare(o, want, got)
            except Skip as e:
                verdict, why = "skip", str(e)
            except Exception as e:  # scipy refusing the input (a zero quaternion, ...)
                verdict, why = "skip", f"scipy: {type(e).__name__}: {e}"
            counts[verdict] += 1
            if verdict != "agree":
                notes.append(f"  {verdict} ({why}): {shown}" if why else f"  {verdict}: {shown}")
        return counts, notes


def main():
    import warnings
    warnings.simplefilter("ignore")  # scipy's gimbal-lock warnings: the comparison says what matters
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    bin_dir = os.path.abspath(sys.argv[1])
    names = sys.argv[2:] or sorted(d for d in os.listdir(CASES) if os.path.isdir(os.path.join(CASES, d)))
    verbose = bool(sys.argv[2:])
    for name in names:
        counts, notes = run_case(bin_dir, name)
        summary = " | ".join(f"{k} {counts.get(k, 0)}" for k in ("agree", "as-rotations", "differ", "skip"))
        print(f"{name}: {summary}", flush=True)
        for n in notes:
            if verbose or n.startswith("  differ") or n.startswith("  as-rotations"):
                print(n)


if __name__ == "__main__":
    main()

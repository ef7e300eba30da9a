#!/usr/bin/python3
"""Mutation fuzzing of freerun's input readers (docs/verification.md, "Robustness: fuzzing
and oversized inputs").

Takes every deck under cases/ and tests/data/ (flow, manoeuvre and propeller decks, vehicle files)
and the mesh files of tests/data/ plus a small OpenFOAM polyMesh, a Gmsh file and a hull
profile table made here, mutates one of them at a time (lines deleted, duplicated,
swapped; numbers changed to 0, -1, huge, NaN, words; scalars made lists or maps; keys
renamed; indentation changed; bytes flipped; bad UTF-8; truncation; YAML anchors, deep
nesting, ...) and runs `freerun check` (`freerun manoeuvre --check` for manoeuvre decks,
`freerun propeller --check` for propeller decks)
on each mutant, in a temporary folder, with a time limit.

Good outcomes: exit 0 (the mutant is still a valid deck) and exit 2 (bad input, with a
message). Anything else is a failure: another exit code, a signal, a timeout, a message
that shows C++ internals (std::..., what(), terminate), exit 2 without a message, or a
file written by the check. Failing mutants are saved with the command, the mutations and
the output, and can be made again alone with --only.

  /usr/bin/python3 tests/fuzz/fuzz_check.py --mutants 3000 --seed 1 --jobs 2
  /usr/bin/python3 tests/fuzz/fuzz_check.py --seed 1 --only 1234 --verbose

Standard library only. Exit code: 0 when every outcome was good (or without --strict),
1 when some were not (--strict), 2 on bad usage.
"""

import argparse
import collections
import concurrent.futures
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))


def default_freerun():
    """build/freerun (a plain CMake build) or build/release/freerun (setup.sh)."""
    for b in ("build", os.path.join("build", "release")):
        if os.access(os.path.join(SOURCE, b, "freerun"), os.X_OK):
            return os.path.join(SOURCE, b, "freerun")
    return os.path.join(SOURCE, "build", "freerun")

# what a message must not show the user
LEAKS = [b"std::", b"what()", b"terminate called", b"basic_string", b"vector::",
         b"bad_alloc", b"Aborted", b"core dumped", b"Segmentation", b"YAML::", b"yaml-cpp"]

# replacements for a number
NUMBERS = ["0", "-1", "1", "-0", "0.0", "1e308", "-1e308", "1e309", "1e-308", "4.9e-324",
           "nan", ".nan", "NaN", "inf", "-inf", ".inf", "-.inf", "2147483647", "2147483648",
           "-2147483649", "4294967296", "9223372036854775807", "9223372036854775808",
           "1e10", "1e18", "100000", "65536", "1000000000", "123456789012345678901234567890",
           "0x10", "1_000", "+5", "1e", "1.2.3", "--1", "abc", "true", "null", "~", "''",
           "'1'", "3.5", "-3.5", "1e-12", "7", "1000", "99999", "2", "3", "4", "8", "12",
           "16", "0.5", "0.999999", "1.000001", "1e-5", "1e5"]
# replacements for any value
VALUES = ["[]", "{}", "~", "null", "''", '""', "[1, 2]", "[1, 2, 3]", "[1, 2, 3, 4]",
          "{a: 1}", "[[1, 2, 3]]", "[a, b, c]", "true", "false", "yes", "text", "!!binary aGk=",
          "&a 1", "*a", "*undefined", "!tag x", "'a: b'", "|\n  block\n", ">\n  folded\n",
          "[1, [2, [3]]]", "{x: {y: {z: 1}}}", "2001-12-14", "0o17", "=", "-", "? x",
          "'" + "x" * 5000 + "'", "[" + ", ".join(["1"] * 2000) + "]"]
KEYS = ["type", "name", "cells", "min", "max", "file", "path", "velocity", "pressure",
        "patches", "mesh", "fluid", "solver", "boundary", "output", "time", "step", "end",
        "points", "lines", "forces", "scale", "density", "kinematic_viscosity", "vehicle",
        "manoeuvres", "duration", "time_step", "speed", "cells_around", "derivatives",
        "mass", "length", "<<", "", "0", "typ", "Type", "mesh.cells", "a b", "é"]
NUMBER_RE = re.compile(rb"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?(?![\w.])")
KEYLINE_RE = re.compile(rb"^(\s*-?\s*)([^\s:#][^:#]*?):(\s+|$)(.*)$")


# ---------------------------------------------------------------------------------------
# seeds: what is mutated, and how a mutant is checked


class Target:
    """One file to mutate. kind: flow | manoeuvre | vehicle | plot3d | polymesh | gmsh |
    table. A deck target is the deck itself; the others are mutated as a copy, with `deck`
    the text of a deck that reads the copy as `name` in the mutant's folder (for a polyMesh
    file, the copy goes to polyMesh/<name> with the other files unmutated)."""

    def __init__(self, kind, path, name, deck=None, deck_name="case.yaml", others=None):
        self.kind, self.path, self.name = kind, path, name
        self.deck, self.deck_name, self.others = deck, deck_name, others or {}
        self.coarse = False  # a coarse copy of a propeller-mesh deck (COARSE)
        with open(path, "rb") as f:
            self.text = f.read()

    def label(self):
        name = os.path.relpath(self.path, SOURCE) if self.path.startswith(SOURCE) else \
            self.kind + ":" + self.name
        return name + (" (coarse copy)" if self.coarse else "")


def absolute_references(text, deck_dir):
    """The deck with relative file references (mesh.file, mesh.path, table file, vehicle)
    made absolute, so the deck can be checked from another folder."""
    out = []
    for line in text.split(b"\n"):
        m = re.match(rb"^(\s*(?:file|path|vehicle):\s*)([^\s#{\[]+)(.*)$", line)
        if m:
            ref = os.path.join(deck_dir, m.group(2).decode("utf-8", "replace"))
            if os.path.exists(ref):
                line = m.group(1) + os.path.abspath(ref).encode() + m.group(3)
        out.append(line)
    return b"\n".join(out)


# Propeller-mesh decks are fuzzed as coarse copies: a check builds the mesh (CAD booleans in
# OpenCASCADE, Gmsh, prism layers), about 60 s for the open-water case as it is and 5 s with
# these lines, so the mutants that stay valid do not take most of the fuzzing's time. The
# keys and their checks are the same; only the sizes differ (each copy still gives exit 0).
COARSE = {
    os.path.join("cases", "open-water-b4-70", "case.yaml"): [
        (rb"(?m)^  cad: .*$", b"  cad: {sections: 5, chord_points: 10}"),
        (rb"(?m)^  sizes: .*$",
         b"  sizes: {blade: 0.02, edge: 0.01, region: 0.06, far: 0.4, curvature_points: 6}"),
        (rb"(?m)^(  layers: \{count: )\d+", rb"\g<1>2")],
    os.path.join("cases", "thruster-bollard", "case.yaml"): [
        (rb"(?m)^  cad: .*$", b"  cad: {sections: 5, chord_points: 10}"),
        (rb"(?m)^  sizes: .*$",
         b"  sizes: {blade: 0.006, edge: 0.002, region: 0.015, far: 0.1, curvature_points: 6}")],
}


def coarse_copy(text, path):
    """The deck with COARSE's lines for it (each must match once), else as it is."""
    for pattern, line in COARSE.get(os.path.relpath(path, SOURCE), []):
        text, n = re.subn(pattern, line, text)
        if n != 1:
            raise SystemExit("fuzz: %s: %r matched %d times (COARSE is out of date)" % (
                path, pattern, n))
    return text


def deck_kind(text):
    if re.search(rb"^manoeuvres:", text, re.M):
        return "manoeuvre"
    if re.search(rb"^propeller:", text, re.M):
        return "propeller"
    if re.search(rb"^mesh:", text, re.M):
        return "flow"
    if re.search(rb"^derivatives:", text, re.M):
        return "vehicle"
    return "flow"


GMSH_GEO = """SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 2, 0, 0, 0.5};
Physical Surface("wall") = {1};
Physical Surface("ends") = {2, 3};
Physical Volume("fluid") = {1};
"""

GMSH_DECK = b"""mesh: {type: gmsh, file: pipe.msh, patch_types: {wall: wall}}
fluid: {density: 1, kinematic_viscosity: 0.1}
boundary:
  ends: {type: velocity_inlet, velocity: [1, 0, 0]}
  wall: {type: wall}
"""

TABLE_DECK = b"""mesh:
  type: hull
  profile: table
  table: {file: profile.csv}
  cells_around: 8
  cells_along: 8
  cells_normal: 4
  first_cell_height: 0.01
  farfield: {shape: sphere, radius: 3}
fluid: {density: 1000, kinematic_viscosity: 1e-6}
boundary:
  hull: {type: wall}
  farfield: {type: velocity_inlet, velocity: [1, 0, 0]}
"""


def make_generated(freerun, work):
    """Mesh files made here: a polyMesh of tests/data/deck/cavity.yaml's box (4 x 3 cells)
    written by `freerun mesh --openfoam`, a Gmsh file (if gmsh is installed) and a hull
    profile table. Returns the targets."""
    targets = []
    box = os.path.join(work, "box")
    os.makedirs(box)
    cavity = os.path.join(SOURCE, "tests", "data", "deck", "cavity.yaml")
    r = subprocess.run([freerun, "mesh", cavity, "--set", "mesh.cells=[4,3,1]", "--set",
                        "output.directory=" + os.path.join(box, "out"), "--openfoam", "foam"],
                       cwd=box, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    poly = os.path.join(box, "foam", "constant", "polyMesh")
    if r.returncode == 0 and os.path.isdir(poly):
        text = open(cavity, "rb").read()
        deck = b"mesh: {type: openfoam, path: polyMesh}\n" + text[text.index(b"\nfluid:") + 1:]
        files = {n: open(os.path.join(poly, n), "rb").read() for n in sorted(os.listdir(poly))}
        for n in files:
            targets.append(Target("polymesh", os.path.join(poly, n), n, deck, others=files))
    else:
        print("fuzz: no polyMesh seed (freerun mesh --openfoam failed)", file=sys.stderr)
    if shutil.which("gmsh"):
        g = os.path.join(work, "gmsh")
        os.makedirs(g)
        with open(os.path.join(g, "pipe.geo"), "w") as f:
            f.write(GMSH_GEO)
        r = subprocess.run(["gmsh", "-3", "-clmax", "0.4", "-format", "msh41", "pipe.geo", "-o",
                            "pipe.msh"],
                           cwd=g, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        if r.returncode == 0:
            targets.append(Target("gmsh", os.path.join(g, "pipe.msh"), "pipe.msh", GMSH_DECK))
    else:
        print("fuzz: no Gmsh seed (gmsh not installed)", file=sys.stderr)
    t = os.path.join(work, "table")
    os.makedirs(t)
    with open(os.path.join(t, "profile.csv"), "w") as f:
        f.write("# x, r of a spheroid 1 m long, 0.2 m across\n")
        for k in range(21):
            x = k / 20
            f.write("%.4f, %.5f\n" % (x, 0.1 * max(0.0, 1 - (2 * x - 1) ** 2) ** 0.5))
    targets.append(Target("table", os.path.join(t, "profile.csv"), "profile.csv", TABLE_DECK))
    return targets


def find_targets(freerun, work):
    targets = []
    decks = []
    for top in ("cases", os.path.join("tests", "data")):
        for dirpath, dirnames, filenames in os.walk(os.path.join(SOURCE, top)):
            dirnames.sort()
            for n in sorted(filenames):
                if n.endswith((".yaml", ".yml")):
                    decks.append(os.path.join(dirpath, n))
    manoeuvre_decks = []
    for d in decks:
        t = Target("flow", d, os.path.basename(d))
        t.kind = deck_kind(t.text)
        t.text = absolute_references(t.text, os.path.dirname(d))
        t.coarse = t.text != coarse_copy(t.text, d)
        t.text = coarse_copy(t.text, d)
        targets.append(t)
        if t.kind == "manoeuvre":
            manoeuvre_decks.append(t)
    # a vehicle file is checked through a manoeuvre deck that names it
    for t in targets:
        if t.kind != "vehicle":
            continue
        for m in manoeuvre_decks:
            if os.path.dirname(m.path) == os.path.dirname(t.path):
                t.deck = re.sub(rb"(?m)^vehicle:.*$", b"vehicle: " + t.name.encode(), m.text)
                t.deck_name = os.path.basename(m.path)
                break
    targets = [t for t in targets if t.kind != "vehicle" or t.deck is not None]
    # PLOT3D grids of tests/data, through the flat-plate deck
    plate = os.path.join(SOURCE, "tests", "data", "deck", "flatplate.yaml")
    plate_deck = open(plate, "rb").read()
    for dirpath, dirnames, filenames in os.walk(os.path.join(SOURCE, "tests", "data")):
        dirnames.sort()
        for n in sorted(filenames):
            if n.endswith(".p2dfmt"):
                deck = re.sub(rb"(?m)^  file:.*$", b"  file: " + n.encode(), plate_deck)
                targets.append(Target("plot3d", os.path.join(dirpath, n), n, deck))
    return targets + make_generated(freerun, work)


# ---------------------------------------------------------------------------------------
# mutations: each takes (rng, data) and returns (data, description)


def lines_of(data):
    return data.split(b"\n")


def pick_line(rng, lines, want=None):
    idx = [i for i, l in enumerate(lines) if l.strip() and (want is None or want(l))]
    return rng.choice(idx) if idx else None


def m_delete_line(rng, data):
    lines = lines_of(data)
    i = pick_line(rng, lines)
    if i is None:
        return data, "delete line (none)"
    desc = "delete line %d %r" % (i + 1, lines[i][:60])
    del lines[i]
    return b"\n".join(lines), desc


def m_duplicate_line(rng, data):
    lines = lines_of(data)
    i = pick_line(rng, lines)
    if i is None:
        return data, "duplicate line (none)"
    n = rng.choice([1, 1, 2, 50])
    lines[i + 1:i + 1] = [lines[i]] * n
    return b"\n".join(lines), "duplicate line %d x%d" % (i + 1, n)


def m_swap_lines(rng, data):
    lines = lines_of(data)
    if len(lines) < 2:
        return data, "swap lines (too short)"
    i = rng.randrange(len(lines))
    j = min(len(lines) - 1, max(0, i + rng.choice([-1, 1, rng.randrange(-20, 21)])))
    lines[i], lines[j] = lines[j], lines[i]
    return b"\n".join(lines), "swap lines %d and %d" % (i + 1, j + 1)


def m_move_line(rng, data):
    lines = lines_of(data)
    if len(lines) < 2:
        return data, "move line (too short)"
    i = rng.randrange(len(lines))
    line = lines.pop(i)
    j = rng.randrange(len(lines) + 1)
    lines.insert(j, line)
    return b"\n".join(lines), "move line %d to %d" % (i + 1, j + 1)


def number_spans(data, head=None):
    part = data if head is None else data[:head]
    return [m.span() for m in NUMBER_RE.finditer(part)]


def m_number(rng, data, early=False):
    # mesh files: counts are in the first lines; prefer them half the time
    spans = number_spans(data, 400) if early else []
    if not spans:
        spans = number_spans(data)
    if not spans:
        return data, "change number (none)"
    a, b = rng.choice(spans)
    new = rng.choice(NUMBERS).encode()
    if rng.random() < 0.1:
        new = data[a:b] * rng.choice([2, 10])  # digits repeated: a longer number
    return data[:a] + new + data[b:], "number at %d %r -> %r" % (a, data[a:b], new[:40])


def m_scale(rng, data):
    """A number times 10, 0.1, -1, 1000, 1e-6 or plus one: values a deck may well have,
    which go past the validator into the mesh generators and the setup."""
    spans = number_spans(data)
    if not spans:
        return data, "scale number (none)"
    a, b = rng.choice(spans)
    try:
        v = float(data[a:b].replace(b"d", b"e").replace(b"D", b"e"))
    except ValueError:
        return data, "scale number (not one)"
    f = rng.choice(["*10", "*0.1", "*-1", "*1000", "*1e-6", "+1", "-1", "*3", "*0.5"])
    w = v * float(f[1:]) if f[0] == "*" else v + float(f)
    integral = re.fullmatch(rb"[-+]?\d+", data[a:b]) is not None and w == int(w)
    new = (b"%d" % int(w)) if integral else repr(w).encode()
    return data[:a] + new + data[b:], "number at %d %r %s -> %r" % (a, data[a:b], f, new)


def m_number_early(rng, data):
    return m_number(rng, data, early=True)


def key_line_mutation(change):
    """A mutation of one random `key: value` line: change(rng, match, lines) returns the
    new line and what was done."""
    def mutation(rng, data):
        lines = lines_of(data)
        i = pick_line(rng, lines, lambda l: KEYLINE_RE.match(l) is not None)
        if i is None:
            return data, "%s (no key line)" % change.__name__
        lines[i], desc = change(rng, KEYLINE_RE.match(lines[i]), lines)
        return b"\n".join(lines), "%s on line %d" % (desc, i + 1)
    return mutation


def new_value(rng, m, lines):
    old = m.group(4)
    if rng.random() < 0.3 and old.strip():  # scalar <-> list <-> map around the old value
        body = old.split(b"#")[0].strip()
        new = rng.choice([b"[" + body + b"]", b"{x: " + body + b"}", b"[[" + body + b"]]",
                          body.strip(b"[]{}"), b"- " + body])
    else:
        new = rng.choice(VALUES).encode()
    return m.group(1) + m.group(2) + b": " + new, "value of %r -> %r" % (m.group(2)[:30],
                                                                        new[:40])


def new_key(rng, m, lines):
    key = m.group(2)
    r = rng.random()
    if r < 0.4:
        new = rng.choice(KEYS).encode()
    elif r < 0.7 and len(key) > 1:  # a typo
        k = rng.randrange(len(key))
        new = key[:k] + key[k + 1:] if rng.random() < 0.5 else key[:k] + b"x" + key[k:]
    elif r < 0.85:
        others = [KEYLINE_RE.match(l).group(2) for l in lines if KEYLINE_RE.match(l)]
        new = rng.choice(others)
    else:
        new = key.upper()
    return m.group(1) + new + b":" + m.group(3) + m.group(4), "key %r -> %r" % (key[:30],
                                                                                new[:30])


m_value = key_line_mutation(new_value)
m_key = key_line_mutation(new_key)


def m_indent(rng, data):
    lines = lines_of(data)
    i = pick_line(rng, lines)
    if i is None:
        return data, "indent (none)"
    r = rng.random()
    if r < 0.4:
        lines[i] = b" " * rng.choice([1, 2, 3, 4, 8]) + lines[i]
    elif r < 0.7:
        lines[i] = lines[i].lstrip()
    elif r < 0.85:
        lines[i] = b"\t" + lines[i]
    else:
        lines[i] = lines[i][1:]
    return b"\n".join(lines), "indentation of line %d" % (i + 1)


def m_truncate(rng, data):
    n = rng.randrange(len(data) + 1) if data else 0
    return data[:n], "truncate at %d of %d" % (n, len(data))


def m_flip(rng, data):
    if not data:
        return data, "flip (empty)"
    b = bytearray(data)
    k = rng.choice([1, 1, 2, 8])
    for _ in range(k):
        p = rng.randrange(len(b))
        b[p] ^= 1 << rng.randrange(8)
    return bytes(b), "flip %d bits" % k


def m_insert_bytes(rng, data):
    p = rng.randrange(len(data) + 1)
    junk = rng.choice([b"\0", b"\xff", b"\xc3\x28", b"\xed\xa0\x80", b"\xef\xbb\xbf", b"\r",
                       b"\t", b"\x1b[2J", b"\xf0\x9f\x92\xa9", b"\xe2\x80\xa8", b"#", b":",
                       b"{", b"[", b"]", b"}", b"'", b'"', b"&", b"*", b"!", b"%", b"@", b"`",
                       b"|", b">", b",", b"(", b")", b";", b"$", bytes(rng.randrange(256)
                                                                      for _ in range(8))])
    return data[:p] + junk + data[p:], "insert %r at %d" % (junk, p)


def m_bad_utf8(rng, data):
    p = rng.randrange(len(data) + 1)
    junk = rng.choice([b"\xff\xfe", b"\xc0\xaf", b"\x80", b"\xe2\x82", b"\xf5\x80\x80\x80"])
    return data[:p] + junk + data[p:], "bad UTF-8 %r at %d" % (junk, p)


def m_empty(rng, data):
    return rng.choice([b"", b"\n", b" ", b"---\n", b"# only a comment\n", b"\0"]), "emptied"


def m_chunk(rng, data):
    if len(data) < 2:
        return data, "chunk (too short)"
    a = rng.randrange(len(data))
    b = min(len(data), a + rng.randrange(1, 200))
    if rng.random() < 0.5:
        return data[:a] + data[b:], "delete bytes %d..%d" % (a, b)
    n = rng.choice([2, 10, 1000])
    return data[:b] + data[a:b] * n + data[b:], "repeat bytes %d..%d x%d" % (a, b, n)


def m_yaml_special(rng, data):
    specials = [
        b"a: &a [x, x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
        b"c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c]\n"
        b"e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: &f [*e, *e, *e, *e, *e, *e, *e, *e]\n"
        b"g: [*f, *f, *f, *f, *f, *f, *f, *f, *f]\n",
        b"x: " + b"[" * 20000 + b"]" * 20000 + b"\n",
        b"x: " + b"{a: " * 5000 + b"1" + b"}" * 5000 + b"\n",
        b"- " * 3000 + b"x\n",
        b"---\n",
        b"...\n",
        b"%YAML 1.2\n---\n",
        b"%TAG ! tag:x,2000:\n---\n",
        b"? [a, b]\n: c\n",
        b"<<: {a: 1}\n",
        b"mesh: &m {type: box}\nfluid: *m\n",
        b"!!map {a: 1}\n",
        b"key: !!float abc\n",
        b"key: !!int 1.5\n",
        b"key: \"\\u0000\\x00\"\n",
        b"\xef\xbb\xbf",
        b"key: " + b"9" * 5000 + b"\n",
    ]
    s = rng.choice(specials)
    lines = lines_of(data)
    i = rng.randrange(len(lines) + 1)
    lines.insert(i, s.rstrip(b"\n"))
    return b"\n".join(lines), "YAML special %r at line %d" % (s[:30], i + 1)


def m_alias_value(rng, data):
    lines = lines_of(data)
    keyed = [i for i, l in enumerate(lines) if KEYLINE_RE.match(l)]
    if len(keyed) < 2:
        return data, "alias (too few keys)"
    i, j = sorted(rng.sample(keyed, 2))
    mi, mj = KEYLINE_RE.match(lines[i]), KEYLINE_RE.match(lines[j])
    lines[i] = mi.group(1) + mi.group(2) + b": &anc " + mi.group(4)
    lines[j] = mj.group(1) + mj.group(2) + b": *anc"
    return b"\n".join(lines), "alias line %d to anchor on line %d" % (j + 1, i + 1)


def m_long_line(rng, data):
    lines = lines_of(data)
    i = pick_line(rng, lines)
    if i is None:
        return data, "long line (none)"
    lines[i] = lines[i] + b" " + b"x" * rng.choice([1000, 100000])
    return b"\n".join(lines), "long line %d" % (i + 1)


GENERIC = [(m_delete_line, 3), (m_duplicate_line, 2), (m_swap_lines, 2), (m_move_line, 1),
           (m_number, 6), (m_truncate, 2), (m_flip, 2), (m_insert_bytes, 2), (m_bad_utf8, 1),
           (m_empty, 0.3), (m_chunk, 2), (m_indent, 1), (m_long_line, 0.3)]
DECK = GENERIC + [(m_value, 6), (m_key, 4), (m_yaml_special, 1.5), (m_alias_value, 1),
                  (m_indent, 2), (m_scale, 8)]
MESH = GENERIC + [(m_number_early, 6), (m_scale, 4)]


def mutate(rng, target):
    table = MESH if target.kind in ("plot3d", "polymesh", "gmsh", "table") else DECK
    funcs, weights = zip(*table)
    data, steps = target.text, []
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3])):
        f = rng.choices(funcs, weights)[0]
        data, desc = f(rng, data)
        steps.append(desc)
    return data, steps


# ---------------------------------------------------------------------------------------
# running a mutant


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def lay_out(target, data, folder):
    """Writes the mutant into folder; returns (command args after freerun, deck path)."""
    if target.kind in ("flow", "manoeuvre", "propeller"):
        deck = os.path.join(folder, target.name)
        write(deck, data)
    else:
        deck = os.path.join(folder, target.deck_name)
        write(deck, target.deck)
        if target.kind == "polymesh":
            for n, text in target.others.items():
                write(os.path.join(folder, "polyMesh", n), data if n == target.name else text)
        else:
            write(os.path.join(folder, target.name), data)
    manoeuvre = target.kind in ("manoeuvre", "vehicle")
    if manoeuvre:
        args = ["manoeuvre", os.path.basename(deck), "--check"]
    elif target.kind == "propeller":
        args = ["propeller", os.path.basename(deck), "--check"]
    else:
        args = ["check", os.path.basename(deck)]
    return args, deck


def listing(folder):
    out = set()
    for dirpath, dirnames, filenames in os.walk(folder):
        for n in filenames + dirnames:
            out.add(os.path.relpath(os.path.join(dirpath, n), folder))
    return out


def limit_memory(mb):
    def f():
        os.setsid()
        if mb > 0:
            resource.setrlimit(resource.RLIMIT_AS, (mb << 20, mb << 20))
    return f


def run_one(freerun, args, folder, timeout, memory_mb):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    for k in list(env):
        if k.startswith(("OMPI_COMM_WORLD", "PMI_", "PMIX_")):
            del env[k]  # never a rank of the caller's MPI job
    before = listing(folder)
    t0 = time.monotonic()
    p = subprocess.Popen([freerun] + args, cwd=folder, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, env=env, preexec_fn=limit_memory(memory_mb))
    try:
        out, _ = p.communicate(timeout=timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        timed_out = True
    elapsed = time.monotonic() - t0
    written = sorted(listing(folder) - before)
    if timed_out:
        outcome = "timeout"
    elif p.returncode < 0:
        outcome = "signal %s" % signal.Signals(-p.returncode).name
    elif p.returncode not in (0, 2):
        outcome = "exit %d" % p.returncode
    elif any(s in out for s in LEAKS):
        outcome = "exit %d leaking internals" % p.returncode
    elif p.returncode == 2 and not out.strip():
        outcome = "exit 2 without a message"
    elif written:
        outcome = "exit %d wrote %s" % (p.returncode, ", ".join(written[:3]))
    else:
        outcome = "exit %d" % p.returncode
    return outcome, out, elapsed


GOOD = ("exit 0", "exit 2")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--freerun", default=default_freerun(),
                    help="the freerun executable (default: build/freerun)")
    ap.add_argument("--mutants", type=int, default=1000, help="how many (default 1000)")
    ap.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    ap.add_argument("--only", default="",
                    help="comma-separated mutant numbers to make and run alone")
    ap.add_argument("--timeout", type=float, default=20, help="seconds per run (default 20)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once (default 2)")
    ap.add_argument("--memory-mb", type=int, default=8192,
                    help="address-space limit of each run, MB (default 8192; 0 = none)")
    ap.add_argument("--save", default="fuzz-failures",
                    help="folder for failing mutants (default ./fuzz-failures)")
    ap.add_argument("--strict", action="store_true", help="exit 1 if any outcome is bad")
    ap.add_argument("--verbose", action="store_true", help="print every mutant")
    ap.add_argument("--list", action="store_true", help="list the seed files and stop")
    ap.add_argument("--unmutated", action="store_true",
                    help="run each seed file once as it is (all should give exit 0)")
    a = ap.parse_args()
    if not os.access(a.freerun, os.X_OK):
        print("fuzz: %s is not an executable (build first, or give --freerun)" % a.freerun,
              file=sys.stderr)
        return 2
    work = tempfile.mkdtemp(prefix="freerun-fuzz-")
    try:
        # a copy, so a rebuild during a long run does not pull the executable away
        exe = os.path.join(work, "freerun")
        shutil.copy2(a.freerun, exe)
        a.freerun = exe
        targets = find_targets(a.freerun, os.path.join(work, "seeds"))
        if a.list:
            for t in targets:
                print("%-9s %s" % (t.kind, t.label()))
            return 0
        numbers = [int(x) for x in a.only.split(",") if x.strip()] or list(range(a.mutants))
        if a.unmutated:
            numbers = list(range(len(targets)))
        counts = collections.Counter()
        bad = []
        t_start = time.monotonic()

        def one(i):
            rng = random.Random("%d-%d" % (a.seed, i))
            target = targets[i % len(targets)]  # every seed file in turn
            data, steps = (target.text, ["unmutated"]) if a.unmutated else mutate(rng, target)
            folder = os.path.join(work, "m%06d" % i)
            os.makedirs(folder)
            args, deck = lay_out(target, data, folder)
            # a propeller mesh is built by Gmsh from its CAD model, which a check does too:
            # about 5 s for the coarse copies (COARSE) alone, more for a mutant with finer
            # sizes, and up to three times that beside the other fuzz job and another test
            slow = target.kind == "flow" and re.search(rb"(?m)^  type: propeller\b", target.text)
            try:
                outcome, out, elapsed = run_one(a.freerun, args, folder,
                                                a.timeout * (25 if slow else 1), a.memory_mb)
            except OSError as e:  # the harness, not freerun: still a bad outcome, shown
                outcome, out, elapsed = "harness error", str(e).encode(), 0.0
            return i, target, steps, args, folder, outcome, out, elapsed

        with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
            for i, target, steps, args, folder, outcome, out, elapsed in pool.map(one,
                                                                                  numbers):
                counts[outcome if outcome in GOOD else outcome.split(" wrote")[0]] += 1
                first = out.decode("utf-8", "replace").strip().split("\n")[-1][:160]
                if a.verbose or outcome not in GOOD:
                    print("mutant %d (%s; %s): %s in %.1f s: %s" % (
                        i, target.label(), "; ".join(steps), outcome, elapsed, first),
                        flush=True)
                if outcome not in GOOD:
                    bad.append(i)
                    dest = os.path.join(a.save, "seed%d-mutant%d" % (a.seed, i))
                    shutil.rmtree(dest, ignore_errors=True)
                    shutil.copytree(folder, dest, symlinks=True)
                    with open(os.path.join(dest, "FUZZ.txt"), "w") as f:
                        f.write("seed file: %s\nmutations: %s\ncommand: freerun %s (in this "
                                "folder)\noutcome: %s after %.1f s\nagain: %s --seed %d "
                                "--only %d\n--- output\n%s\n" % (
                                    target.label(), "; ".join(steps), " ".join(args), outcome,
                                    elapsed, os.path.relpath(__file__), a.seed, i,
                                    out.decode("utf-8", "replace")))
                shutil.rmtree(folder, ignore_errors=True)
        total = sum(counts.values())
        print("fuzz: %d mutants of %d seed files, seed %d, %.0f s: %s" % (
            total, len(targets), a.seed, time.monotonic() - t_start,
            ", ".join("%s: %d" % kv for kv in sorted(counts.items()))))
        if bad:
            print("fuzz: %d bad outcomes (mutants %s), saved in %s" % (
                len(bad), ", ".join(map(str, bad[:50])), os.path.abspath(a.save)))
        print("%d passed, %d failed" % (total - len(bad), len(bad)))
        return 1 if bad and a.strict else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Seed 000's Table 5 prints its coupled derivatives without a consistent sign (README.md,
"Signs"). This runs the 25 deg turning circle of case.yaml, and the linear stability, for
every sign choice of the four couplings the table leaves open, N'_v, Y'_r, N'_vdot and
Y'_rdot (each with its vertical mirror of a body of revolution: M'_w = -N'_v,
Z'_q = -Y'_r, M'_wdot = -N'_vdot, Z'_qdot = -Y'_rdot), and writes the steady diameter of
each against the seed's 65 m. The damping and the added masses on the diagonal keep the
sign physics gives them (negative), as the deck has them.

  /usr/bin/python3 cases/manoeuvre-large-auv/sign_study.py [--freerun build/release/freerun]
                                                           [--output DIR]

Writes DIR/sign_study.csv (default results/sign-study next to this script) and prints the
table as Markdown. Standard library only.
"""

import argparse
import csv
import itertools
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
# the couplings left open, and the vertical-plane derivative each one fixes
OPEN = [("Nv", "Mw"), ("Yr", "Zq"), ("Nvdot", "Mwdot"), ("Yrdot", "Zqdot")]
SEED_DIAMETER = 65.0  # m, seed 000 section 5.2, 25 deg rudder

DECK = """vehicle: vehicle.yaml
manoeuvres:
  - {type: turning_circle, name: turn, speed: 2.5, rudder_deg: 25}
  - {type: stability, speed: 2.5}
output: {directory: out, plots: false}
"""


def with_signs(text, signs):
    """The vehicle file with |value| of each open derivative given the sign asked (+1/-1)
    and its vertical mirror the opposite sign."""
    for (horizontal, vertical), sign in zip(OPEN, signs):
        for name, s in ((horizontal, sign), (vertical, -sign)):
            pattern = re.compile(r"(?m)^(  %s:\s*)(-?)([0-9.eE+-]+)" % name)
            if not pattern.search(text):
                raise SystemExit("sign_study: %s not in vehicle.yaml" % name)
            text = pattern.sub(lambda m: m.group(1) + ("-" if s < 0 else "") + m.group(3), text,
                               count=1)
    return text


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--freerun", default=os.path.join(SOURCE, "build", "release", "freerun"))
    ap.add_argument("--output", default=os.path.join(HERE, "results", "sign-study"))
    a = ap.parse_args()
    a.freerun = os.path.abspath(a.freerun)
    base = open(os.path.join(HERE, "vehicle.yaml")).read()
    deck_signs = []
    for horizontal, _ in OPEN:
        m = re.search(r"(?m)^  %s:\s*(-?)[0-9.]" % horizontal, base)
        deck_signs.append(-1 if m.group(1) else 1)
    rows = []
    for signs in itertools.product((1, -1), repeat=len(OPEN)):
        folder = os.path.join(a.output, "".join("+" if s > 0 else "-" for s in signs))
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "vehicle.yaml"), "w") as f:
            f.write(with_signs(base, signs))
        with open(os.path.join(folder, "case.yaml"), "w") as f:
            f.write(DECK)
        r = subprocess.run([a.freerun, "manoeuvre", "case.yaml"], cwd=folder,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        row = {h: s for (h, _), s in zip(OPEN, signs)}
        row["deck"] = "yes" if list(signs) == deck_signs else ""
        if r.returncode != 0:
            row.update(diameter_m="", versus_seed="", speed_ratio="", verdict="",
                       max_real_part="", note=r.stdout.strip().split("\n")[-1][:120])
        else:
            summary = json.load(open(os.path.join(folder, "out", "summary.json")))
            turn = next(m for m in summary["manoeuvres"] if m["name"] == "turn")
            stab = next(m for m in summary["manoeuvres"] if m["type"] == "stability")
            d = turn["metrics"]["steady_diameter_m"]
            row.update(diameter_m="%.1f" % d, versus_seed="%+.0f %%" % (100 * (d / SEED_DIAMETER - 1)),
                       speed_ratio="%.2f" % turn["metrics"]["speed_ratio"],
                       verdict=stab["verdict"], max_real_part="%.3f" % stab["max_real_part"],
                       note="")
        rows.append(row)
    columns = [h for h, _ in OPEN] + ["deck", "diameter_m", "versus_seed", "speed_ratio",
                                      "verdict", "max_real_part", "note"]
    with open(os.path.join(a.output, "sign_study.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, columns)
        w.writeheader()
        w.writerows(rows)
    print("| N'_v | Y'_r | N'_v̇ | Y'_ṙ | deck | steady diameter | vs 65 m | speed ratio | "
          "linear stability (largest real part, 1/s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        sign = lambda s: "+" if s > 0 else "−"
        result = ("%s m | %s | %s | %s (%s)" % (row["diameter_m"], row["versus_seed"],
                                                row["speed_ratio"], row["verdict"],
                                                row["max_real_part"])
                  if row["diameter_m"] else "failed: %s | | | %s" % (row["note"], row["verdict"]))
        print("| %s | %s | %s | %s | %s | %s |" % (sign(row["Nv"]), sign(row["Yr"]),
                                                   sign(row["Nvdot"]), sign(row["Yrdot"]),
                                                   row["deck"], result))
    print("sign_study: wrote %s" % os.path.join(a.output, "sign_study.csv"), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""How the cost per cell grows with the mesh: the 3D lid-driven cavity of bench/cavity3d.yaml
(steady SIMPLEC, Re 100, hypre BoomerAMG-PCG for p with one setup per 10 solves, DILU-BiCGStab
for U) from about 50k to 2M cells, serial, one thread.

For each size N^3 it runs freerun for K0 and K1 iterations (K1 > K0) with the same final
write; the time per iteration is (t(K1) - t(K0)) / (K1 - K0), so mesh generation, setup
and output cancel. Peak resident memory is the maximum resident set of the K1 run
(/usr/bin/time -v), per cell; the same less the peak of an 8^3 run (the executable, its
libraries and MPI: what does not grow with the mesh) is given beside it. The pressure
solver's iterations per solve are the mean over the K1 run's iterations (residuals.csv).

  /usr/bin/python3 bench/growth.py [--freerun build/release/freerun] [--sizes 37,60,100,126]
      [--k0 3] [--k1 13] [--doc docs/performance.md]

Prints a table and rewrites the growth section of docs/performance.md (between the
<!-- bench:growth begin --> and <!-- bench:growth end --> markers). Standard library only.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
import time

from doc_section import replace_section

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(SOURCE, "bench", "cavity3d.yaml")
MARKERS = ("<!-- bench:growth begin -->", "<!-- bench:growth end -->")


def run(freerun, n, iterations, out):
    """Runs the N^3 cavity for `iterations`; returns (wall s, peak kB, p iterations/solve)."""
    cmd = ["/usr/bin/time", "-v", freerun, "run", DECK, "--threads", "1",
           "--set", "mesh.cells=[%d,%d,%d]" % (n, n, n),
           "--set", "solver.max_iterations=%d" % iterations,
           "--set", "solver.tolerance=1e-30",
           "--set", "output.directory=" + out]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    if p.returncode not in (0, 1):  # 1: stopped at max_iterations, as asked
        sys.exit("growth.py: %s failed (exit %d):\n%s" % (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr)
    peak = int(m.group(1)) if m else float("nan")
    with open(os.path.join(out, "residuals.csv")) as f:
        rows = list(csv.DictReader(f))
    pits = sum(float(r["iterations_p"]) for r in rows) / max(len(rows), 1)
    with open(os.path.join(out, "summary.json")) as f:
        done = json.load(f)["iterations"]
    if done != iterations:
        sys.exit("growth.py: N=%d ran %d iterations, not %d" % (n, done, iterations))
    return wall, peak, pits


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    default = os.path.join(SOURCE, "build", "release", "freerun")
    ap.add_argument("--freerun", default=default)
    ap.add_argument("--sizes", default="37,60,100,126", help="cells per side, comma-separated")
    ap.add_argument("--k0", type=int, default=3)
    ap.add_argument("--k1", type=int, default=13)
    ap.add_argument("--doc", default=os.path.join(SOURCE, "docs", "performance.md"))
    a = ap.parse_args()
    try:
        sizes = [int(s) for s in a.sizes.split(",")]
    except ValueError:
        print("growth.py: --sizes must be integers separated by commas, found '%s'" % a.sizes)
        sys.exit(2)
    if not (0 < a.k0 < a.k1) or any(n < 8 for n in sizes):
        print("growth.py: need 0 < k0 < k1 and sizes >= 8")
        sys.exit(2)
    if not os.access(a.freerun, os.X_OK):
        print("growth.py: no freerun executable at %s" % a.freerun)
        sys.exit(2)
    load0 = open("/proc/loadavg").read().split()[0]
    work = tempfile.mkdtemp(prefix="freerun-growth-")
    _, base, _ = run(a.freerun, 8, a.k0, os.path.join(work, "base"))
    rows = []
    for n in sizes:
        t0, _, _ = run(a.freerun, n, a.k0, os.path.join(work, "n%d-a" % n))
        t1, peak, pits = run(a.freerun, n, a.k1, os.path.join(work, "n%d-b" % n))
        cells = n ** 3
        per_iter = (t1 - t0) / (a.k1 - a.k0)
        rows.append(dict(n=n, cells=cells, iter_s=per_iter, us=1e6 * per_iter / cells,
                         peak_mb=peak / 1024, kb=peak * 1.024 / cells,
                         kb_net=(peak - base) * 1.024 / cells, pits=pits))
        print("N=%d: %d cells, %.3f s/iteration, %.3f us per cell-iteration, peak %.1f MB "
              "(%.2f kB/cell, %.2f less the base), %.2f p iterations per solve"
              % (n, cells, per_iter, rows[-1]["us"], rows[-1]["peak_mb"], rows[-1]["kb"],
                 rows[-1]["kb_net"], pits), flush=True)
    load1 = open("/proc/loadavg").read().split()[0]
    ref = rows[0]
    lines = [MARKERS[0],
             "Measured %s by `bench/growth.py` on this %d-core machine (load average %s at the "
             "start, %s at the end), serial, one thread: the 3D cavity of bench/cavity3d.yaml "
             "(steady SIMPLEC, hypre BoomerAMG-PCG for p with `amg_reuse: 10`, DILU-BiCGStab for "
             "U). Time per iteration = (t(%d) - t(%d)) / %d from whole runs of %d and %d "
             "iterations, so setup and output cancel. Peak memory: maximum resident set of the "
             "%d-iteration run; \"less the base\" subtracts the peak of an 8^3 run (%.1f MB: the "
             "executable, its libraries, MPI)."
             % (time.strftime("%Y-%m-%d"), os.cpu_count(), load0, load1, a.k1, a.k0,
                a.k1 - a.k0, a.k0, a.k1, a.k1, base / 1024),
             "",
             "| cells | time per iteration (s) | per cell-iteration (µs) | vs smallest | peak memory (MB) "
             "| per cell (kB) | vs smallest | per cell less the base (kB) | p iterations per solve |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %d (%d^3) | %.3f | %.3f | %.2f | %.1f | %.2f | %.2f | %.2f | %.2f |"
                     % (r["cells"], r["n"], r["iter_s"], r["us"], r["us"] / ref["us"],
                        r["peak_mb"], r["kb"], r["kb"] / ref["kb"], r["kb_net"], r["pits"]))
    lines.append(MARKERS[1])
    table = "\n".join(lines)
    print(table)
    replace_section(a.doc, MARKERS, table)


if __name__ == "__main__":
    main()

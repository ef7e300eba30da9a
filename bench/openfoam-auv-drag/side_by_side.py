#!/usr/bin/python3
"""freerun against OpenFOAM simpleFoam on the AUV drag case (bench/openfoam-auv-drag/Allrun
with FREERUN_SIDE=1): time to converge, time per iteration, peak memory and drag, printed
and written into the auv-drag section of docs/performance.md (between the
<!-- bench:auv-drag begin --> and <!-- bench:auv-drag end --> markers)."""
import argparse
import json
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
from doc_section import replace_section  # noqa: E402

MARKERS = ('<!-- bench:auv-drag begin -->', '<!-- bench:auv-drag end -->')


def peak_kb(path):
    m = re.search(r'Maximum resident set size \(kbytes\): (\d+)', open(path).read())
    return int(m.group(1)) if m else float('nan')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case')
    ap.add_argument('--openfoam-wall', type=float, required=True)
    ap.add_argument('--freerun-wall', type=float, required=True)
    ap.add_argument('--load', default='')
    ap.add_argument('--freerun-set', default='')
    ap.add_argument('--doc')
    a = ap.parse_args()
    log = open(os.path.join(a.case, 'log.simpleFoam')).read()
    m = re.search(r'SIMPLE solution converged in (\d+) iterations', log)
    of_iters = int(m.group(1)) if m else len(re.findall(r'^Time = ', log, re.M))
    of_status = 'converged' if m else 'not converged'
    summary = open(os.path.join(a.case, 'summary.txt')).read()
    of_fx = float(re.search(r'Fx total\s+=\s+([-0-9.eE+]+)', summary).group(1))
    cells = int(re.search(r'cells:\s+(\d+)', open(os.path.join(a.case, 'log.checkMesh')).read()).group(1))
    fr = json.load(open(os.path.join(a.case, 'freerun', 'summary.json')))
    fr_fx = fr['forces']['hull']['force'][0]
    rows = [
        ('iterations to 1e-6', of_iters, fr['iterations'], '%d', ' (%s)' % of_status,
         ' (%s)' % fr['status']),
        ('time to converge (s)', a.openfoam_wall, a.freerun_wall, '%.2f', '', ''),
        ('time per iteration (ms)', 1e3 * a.openfoam_wall / of_iters,
         1e3 * a.freerun_wall / fr['iterations'], '%.2f', '', ''),
        ('peak memory (MB)', peak_kb(os.path.join(a.case, 'time.simpleFoam')) / 1024,
         peak_kb(os.path.join(a.case, 'time.freerun')) / 1024, '%.1f', '', ''),
        ('peak memory per cell (kB)', peak_kb(os.path.join(a.case, 'time.simpleFoam')) * 1.024 / cells,
         peak_kb(os.path.join(a.case, 'time.freerun')) * 1.024 / cells, '%.2f', '', ''),
        ('drag Fx (N)', of_fx, fr_fx, '%.4f', '', ''),
    ]
    lines = [MARKERS[0],
             'Measured %s by `FREERUN_SIDE=1 bash bench/openfoam-auv-drag/Allrun` on this %d-core '
             'machine (load average %s), one after the other, serial, one thread each: the AUV '
             'of cases/auv-drag on the %d-cell y+ ~ 16 mesh that freerun builds and exports, SST '
             'k-omega, SIMPLEC with U relaxation 0.9 and 0.7 on k and omega. OpenFOAM v1912 '
             'simpleFoam: Spalding wall functions, GAMG for p (relTol 0.01), smoothSolver '
             'Gauss-Seidel for U, k, omega (relTol 0.1), consistent SIMPLE, stopping when every '
             'initial residual is below 1e-6; freerun: the deck (all-y+ wall treatment, '
             'BoomerAMG-PCG for p, DILU-BiCGStab for U) with the mesh and free-stream overrides '
             'of the script%s, stopping at the same residual. Times are whole processes (mesh '
             'reading, setup, output included); peak memory is the maximum resident set '
             '(`/usr/bin/time -v`). The wall treatments differ, so the drag does too.'
             % (time.strftime('%Y-%m-%d'), os.cpu_count(), a.load or 'not recorded', cells,
                ' and ' + ', '.join('`%s`' % s for s in a.freerun_set.split()) if a.freerun_set else ''),
             '',
             '| | OpenFOAM v1912 simpleFoam | freerun | freerun / OpenFOAM |',
             '|---|---|---|---|']
    for name, o, f, fmt, so, sf in rows:
        lines.append('| %s | %s%s | %s%s | %.2f |' % (name, fmt % o, so, fmt % f, sf, f / o))
    lines.append(MARKERS[1])
    text = '\n'.join(lines)
    print(text)
    if a.doc:
        replace_section(a.doc, MARKERS, text)


if __name__ == '__main__':
    main()

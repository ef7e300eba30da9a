#!/usr/bin/env python3
"""Summarise an OpenFOAM v1912 pimpleFoam run of the cylinder at Re = 100.

usage: summarize.py CASE --freerun PATH [--t-start 70] [--wall-time SECONDS] [--ddt NAME]

Reads CASE/postProcessing/forceCoeffs/0/coefficient.dat (the forceCoeffs function object of
system/controlDict), writes CASE/openfoam-forces.csv (time,Cd,Cl), analyses the periodic
part of the signal (shedding_statistics) and the Courant numbers of CASE/log.pimpleFoam, and
writes CASE/summary.txt, which it also prints.

The shedding statistics are `freerun shedding` on openfoam-forces.csv (the same analysis as
for freerun's forces.csv); they are also written to CASE/shedding.json.
"""
import argparse
import glob
import json
import time
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
from doc_section import replace_section  # noqa: E402


def read_force_coefficients(case):
    """time, Cd, Cl from the forceCoeffs output, columns found by their header names."""
    dirs = sorted(glob.glob(os.path.join(case, 'postProcessing', 'forceCoeffs', '*')),
                  key=lambda d: float(os.path.basename(d)))
    if not dirs:
        sys.exit('summarize.py: no postProcessing/forceCoeffs/<time> directory in %s' % case)
    rows, header = [], None
    for d in dirs:  # a restarted run writes one directory per start time
        path = None
        for name in ('coefficient.dat', 'forceCoeffs.dat'):  # v1912 / older versions
            if os.path.exists(os.path.join(d, name)):
                path = os.path.join(d, name)
                break
        if path is None:
            sys.exit('summarize.py: no coefficient.dat in %s' % d)
        for line in open(path):
            if line.startswith('#'):
                words = line.lstrip('#').split()
                if words and words[0] == 'Time':
                    header = words
            elif line.strip():
                rows.append([float(v) for v in line.split()])
    if header is None:
        sys.exit('summarize.py: no "# Time ..." header line in the force coefficient file')
    data = np.array(rows)
    t = data[:, header.index('Time')]
    # later start directories overwrite earlier ones from their start time on
    t_unique, last = np.unique(t[::-1], return_index=True)
    idx = len(t) - 1 - last
    return t_unique, data[idx, header.index('Cd')], data[idx, header.index('Cl')]


def shedding_statistics(freerun, forces_csv, t_start, output):
    """St, mean Cd and the Cl and Cd amplitudes over the whole lift periods after t_start,
    by `freerun shedding` (postproc/Oscillation: the one implementation of the analysis,
    the same for freerun's forces.csv and OpenFOAM's coefficients)."""
    r = subprocess.run([freerun, 'shedding', forces_csv, '--time', 'time', '--lift', 'Cl',
                        '--drag', 'Cd', '--from', str(t_start), '--output', output],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise ValueError(r.stderr.strip() or r.stdout.strip())
    with open(output) as f:
        return json.load(f)


def courant_numbers(log, t_start):
    """Courant numbers from pimpleFoam's log: (max, time of the max, mean at that step, max
    for t >= t_start). Each "Courant Number" line is printed at the start of a step, for
    the velocity at the time level of the preceding "Time =" line (0 before the first)."""
    time, all_max, at, mean_at_max, window_max = 0.0, 0.0, 0.0, 0.0, None
    number = re.compile(r'Courant Number mean: (\S+) max: (\S+)')
    for line in open(log):
        if line.startswith('Time = '):
            time = float(line.split()[2])
        else:
            m = number.match(line)
            if m:
                mean, co = float(m.group(1)), float(m.group(2))
                if co > all_max:
                    all_max, at, mean_at_max = co, time, mean
                if time >= t_start:
                    window_max = co if window_max is None else max(window_max, co)
    return all_max, at, mean_at_max, window_max


SECTION = ('<!-- bench:cylinder-re100 begin -->', '<!-- bench:cylinder-re100 end -->')


def write_doc_section(a, fr, of):
    """Replaces the text between the SECTION markers of a.doc with the side-by-side table."""
    scheme = {'Euler': ('Euler', 'BDF1'), 'backward': ('backward', 'BDF2')}.get(a.ddt, (a.ddt, a.ddt))
    rows = [('wall time, whole run (s)', a.freerun_wall_time, a.wall_time, '%.1f')]
    if a.steps:
        rows.append(('time per step (ms)', 1e3 * a.freerun_wall_time / a.steps,
                     1e3 * a.wall_time / a.steps, '%.2f'))
    rows += [('St', fr['strouhal'], of['strouhal'], '%.5f'),
             ('mean Cd', fr['drag']['mean'], of['drag']['mean'], '%.5f'),
             ('Cl amplitude', fr['lift']['amplitude'], of['lift']['amplitude'], '%.5f')]
    lines = [SECTION[0],
             'Measured %s by `FREERUN_SIDE=1 bash bench/openfoam-cylinder-re100/Allrun` on this '
             '%d-core machine (load average %s), one after the other, one thread each: '
             'cases/cylinder-re100 (12 288 cells), one outer and two pressure correctors, one '
             'non-orthogonal corrector%s. OpenFOAM v1912 pimpleFoam with %s, freerun with %s '
             '(the like-for-like pair). OpenFOAM: GAMG for p (tolerance 1e-7, relTol 0.01, '
             'pFinal 0), GaussSeidel for U to 1e-8; freerun: the deck\'s defaults (BoomerAMG-PCG '
             'for p, DILU-BiCGStab for U, both relTol 0.01). St, Cd and Cl are the statistics '
             'over t >= %g s (`freerun shedding` for both).'
             % (time.strftime('%Y-%m-%d'), os.cpu_count(), a.load or 'not recorded',
                ', %d steps' % a.steps if a.steps else '', scheme[0], scheme[1], a.t_start),
             '',
             '| | pimpleFoam | freerun | freerun / pimpleFoam |',
             '|---|---|---|---|']
    for name, x, y, fmt in rows:
        lines.append('| %s | %s | %s | %.4f |' % (name, fmt % y, fmt % x, x / y))
    lines.append(SECTION[1])
    replace_section(a.doc, SECTION, '\n'.join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case', nargs='?', default='.')
    ap.add_argument('--t-start', type=float, default=70.0,
                    help='start of the analysis window in s (default 70)')
    ap.add_argument('--wall-time', type=float, help='pimpleFoam wall time in s, reported')
    ap.add_argument('--ddt', help='time scheme, reported')
    ap.add_argument('--freerun', default='freerun', help='the freerun executable')
    ap.add_argument('--compare', help="freerun's shedding.json of the same case: print both")
    ap.add_argument('--freerun-wall-time', type=float, help="freerun's wall time in s")
    ap.add_argument('--doc', help='with --compare: rewrite the cylinder section of this '
                    'Markdown file (docs/performance.md)')
    ap.add_argument('--steps', type=int, help='time steps of each run (time per step)')
    ap.add_argument('--load', default='', help='load averages at the start and the end, reported')
    a = ap.parse_args()

    t, cd, cl = read_force_coefficients(a.case)
    with open(os.path.join(a.case, 'openfoam-forces.csv'), 'w') as f:
        f.write('time,Cd,Cl\n')
        for row in zip(t, cd, cl):
            f.write('%.6g,%.10g,%.10g\n' % row)

    out = ['OpenFOAM v1912 pimpleFoam, cylinder Re = 100: %s' % os.path.abspath(a.case)]
    if a.ddt:
        out.append('ddt scheme             %s' % a.ddt)
    out.append('samples                %d, t = %g .. %g s, deltaT %g s'
               % (len(t), t[0], t[-1], t[1] - t[0] if len(t) > 1 else 0))
    s = None
    try:
        s = shedding_statistics(a.freerun, os.path.join(a.case, 'openfoam-forces.csv'),
                                a.t_start, os.path.join(a.case, 'shedding.json'))
        out += [
            'window                 t >= %g s: %d whole periods, %.4f .. %.4f s'
            % (a.t_start, s['periods'], s['window'][0], s['window'][1]),
            'St                     %.4f   (period %.4f s)' % (s['strouhal'], 1 / s['frequency']),
            'Cd_mean                %.4f' % s['drag']['mean'],
            'Cd_amplitude           %.4f' % s['drag']['amplitude'],
            'Cl_amplitude           %.4f' % s['lift']['amplitude'],
            'Cl_mean                %.4f' % s['lift']['mean'],
        ]
    except ValueError as e:
        out.append('shedding statistics    not available: %s' % e)
    log = os.path.join(a.case, 'log.pimpleFoam')
    if os.path.exists(log):
        co, co_at, co_mean, co_window = courant_numbers(log, a.t_start)
        out.append('Courant_max            %.4f   (at t = %g s, mean there %.4f; max for t >= %g s: %s)'
                   % (co, co_at, co_mean, a.t_start,
                      'none' if co_window is None else '%.4f' % co_window))
    if a.wall_time is not None:
        out.append('wall_time              %.1f s' % a.wall_time)
    if a.compare and s is not None:
        with open(a.compare) as f:
            fr = json.load(f)
        of = s
        out += ['', 'side by side (t >= %g s)     freerun    OpenFOAM   freerun/OpenFOAM' % a.t_start]
        for name, x, y in [('St', fr['strouhal'], of['strouhal']),
                           ('Cd_mean', fr['drag']['mean'], of['drag']['mean']),
                           ('Cl_amplitude', fr['lift']['amplitude'], of['lift']['amplitude']),
                           ('Cd_amplitude', fr['drag']['amplitude'], of['drag']['amplitude'])]:
            out.append('%-28s %9.5f  %9.5f   %.4f' % (name, x, y, x / y))
        if a.wall_time and a.freerun_wall_time:
            out.append('%-28s %9.1f  %9.1f   %.3f' % ('wall time (s, 1 thread)', a.freerun_wall_time,
                                                      a.wall_time, a.freerun_wall_time / a.wall_time))
    if a.doc and a.compare and s is not None:
        write_doc_section(a, fr, of)
    text = '\n'.join(out) + '\n'
    name = 'comparison.txt' if a.compare else 'summary.txt'
    with open(os.path.join(a.case, name), 'w') as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == '__main__':
    main()

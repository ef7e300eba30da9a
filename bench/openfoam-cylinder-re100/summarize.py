#!/usr/bin/env python3
"""Summarise an OpenFOAM v1912 pimpleFoam run of the cylinder at Re = 100.

usage: summarize.py CASE [--t-start 70] [--wall-time SECONDS] [--ddt NAME]

Reads CASE/postProcessing/forceCoeffs/0/coefficient.dat (the forceCoeffs function object of
system/controlDict), writes CASE/openfoam-forces.csv (time,Cd,Cl), analyses the periodic
part of the signal (shedding_statistics) and the Courant numbers of CASE/log.pimpleFoam, and
writes CASE/summary.txt, which it also prints.

shedding_statistics() is the whole analysis and depends only on the three arrays, so it can
be replaced by (or checked against) a freerun command reading openfoam-forces.csv.
"""
import argparse
import glob
import os
import re
import sys

import numpy as np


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


def _trapezoid(y, x):
    """integral of y over x by the trapezoidal rule (np.trapz is deprecated in NumPy 2)."""
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def shedding_statistics(time, cd, cl, t_start, diameter=1.0, speed=1.0):
    """Periodic-state statistics of the force coefficients from t >= t_start.

    The shedding period comes from the upward crossings of the lift coefficient through its
    mean over the window, located by linear interpolation between samples. Only whole
    periods are used: from the first to the last upward crossing in the window.
      St           f D / U with f = (number of whole periods) / (their total duration)
      Cd_mean      time average of Cd over the whole periods (trapezoidal rule)
      Cl_amplitude half the peak-to-peak of Cl in each period, averaged over the periods
      Cd_amplitude the same for Cd (Cd oscillates twice per lift period)
    """
    time, cd, cl = (np.asarray(a, dtype=float) for a in (time, cd, cl))
    w = time >= t_start
    t, d, l = time[w], cd[w], cl[w]
    if len(t) < 3:
        raise ValueError('fewer than 3 samples after t = %g' % t_start)
    level = l.mean()
    up = np.nonzero((l[:-1] < level) & (l[1:] >= level))[0]
    crossings = t[up] + (level - l[up]) / (l[up + 1] - l[up]) * (t[up + 1] - t[up])
    periods = len(crossings) - 1
    if periods < 1:
        raise ValueError('fewer than two upward mean crossings of Cl after t = %g' % t_start)
    frequency = periods / (crossings[-1] - crossings[0])

    def on(t0, t1, y):
        """samples of y in [t0, t1], with the end points interpolated."""
        inside = (t > t0) & (t < t1)
        tt = np.concatenate(([t0], t[inside], [t1]))
        yy = np.concatenate(([np.interp(t0, t, y)], y[inside], [np.interp(t1, t, y)]))
        return tt, yy

    tt, dd = on(crossings[0], crossings[-1], d)
    cd_mean = _trapezoid(dd, tt) / (tt[-1] - tt[0])
    cl_half, cd_half, cl_mean = [], [], []
    for t0, t1 in zip(crossings[:-1], crossings[1:]):
        tl, yl = on(t0, t1, l)
        _, yd = on(t0, t1, d)
        cl_half.append(0.5 * (yl.max() - yl.min()))
        cd_half.append(0.5 * (yd.max() - yd.min()))
        cl_mean.append(_trapezoid(yl, tl) / (t1 - t0))
    period = 1.0 / frequency
    return {
        'window_start': t_start,
        'first_crossing': crossings[0],
        'last_crossing': crossings[-1],
        'periods': periods,
        'period': period,
        'period_spread': float(np.ptp(np.diff(crossings))) if periods > 1 else 0.0,
        'St': frequency * diameter / speed,
        'Cd_mean': cd_mean,
        'Cd_amplitude': float(np.mean(cd_half)),
        'Cl_amplitude': float(np.mean(cl_half)),
        'Cl_amplitude_spread': float(np.ptp(cl_half)),
        'Cl_mean': float(np.mean(cl_mean)),
    }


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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case', nargs='?', default='.')
    ap.add_argument('--t-start', type=float, default=70.0,
                    help='start of the analysis window in s (default 70)')
    ap.add_argument('--wall-time', type=float, help='pimpleFoam wall time in s, reported')
    ap.add_argument('--ddt', help='time scheme, reported')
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
    try:
        s = shedding_statistics(t, cd, cl, a.t_start)
        out += [
            'window                 t >= %g s: %d whole periods, %.4f .. %.4f s'
            % (s['window_start'], s['periods'], s['first_crossing'], s['last_crossing']),
            'St                     %.4f   (period %.4f s, spread of periods %.2e s)'
            % (s['St'], s['period'], s['period_spread']),
            'Cd_mean                %.4f' % s['Cd_mean'],
            'Cd_amplitude           %.4f' % s['Cd_amplitude'],
            'Cl_amplitude           %.4f   (spread over periods %.2e)'
            % (s['Cl_amplitude'], s['Cl_amplitude_spread']),
            'Cl_mean                %.4f' % s['Cl_mean'],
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
    text = '\n'.join(out) + '\n'
    with open(os.path.join(a.case, 'summary.txt'), 'w') as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == '__main__':
    main()

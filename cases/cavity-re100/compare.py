#!/usr/bin/env python3
"""The default case of `bash setup.sh`, in one paragraph: the velocities of
cases/cavity-re100 on the cavity's centrelines against Ghia, Ghia & Shin (1982), and how
to look at the result.

usage: /usr/bin/python3 compare.py RESULTS
"""
import csv
import json
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
reference = os.path.join(here, '..', '..', 'tests', 'data', 'ghia1982-cavity.csv')


def line(results, name, coordinate, component):
    rows = list(csv.DictReader(open(os.path.join(results, 'lines', name + '.csv'))))
    return [float(r[coordinate]) for r in rows], [float(r[component]) for r in rows]


def interpolate(xs, ys, x):
    for i in range(1, len(xs)):
        if xs[i] >= x:
            w = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + w * (ys[i] - ys[i - 1])
    return ys[-1]


def main():
    results = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, 'results')
    ghia = [r for r in csv.DictReader(l for l in open(reference) if not l.startswith('#'))
            if r['Re'] == '100']
    worst = {}
    for name, coordinate, component in (('u_vertical', 'y', 'Ux'), ('v_horizontal', 'x', 'Uy')):
        xs, ys = line(results, name, coordinate, component)
        worst[name] = max(abs(interpolate(xs, ys, float(r['coordinate'])) - float(r['value']))
                          for r in ghia if r['line'] == name)
    s = json.load(open(os.path.join(results, 'summary.json')))
    print('\ncases/cavity-re100: lid-driven cavity at Re = 100 (129 x 129 cells), %s after %d '
          'iterations in %.0f s.' % (s['status'], s['iterations'], s['wall_time_s']))
    print('Against Ghia, Ghia & Shin (1982), Table I: max |u - u_Ghia| on x = 0.5 is %.4f, '
          'max |v - v_Ghia| on y = 0.5 is %.4f (lid speed 1; the tests require 0.01).'
          % (worst['u_vertical'], worst['v_horizontal']))
    print('Look at it:  paraview %s' % os.path.join(os.path.relpath(results), 'fields.pvd'))
    print('Tests:       bash setup.sh test')


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""Drag and lift coefficients of cases/cylinder-re100 against time: RESULTS/forces.csv
to forces.png next to this script (or --output FILE).

usage: /usr/bin/python3 plot.py RESULTS [--output forces.png]
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('results')
    ap.add_argument('--output', default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                     'forces.png'))
    a = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(a.results, 'forces.csv'))))
    t = [float(r['time']) for r in rows]
    cd = [float(r['cylinder_Cx']) for r in rows]
    cl = [float(r['cylinder_Cy']) for r in rows]
    fig, ax = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    ax[0].plot(t, cd, lw=0.8)
    ax[0].set_ylabel('Cd')
    ax[0].set_ylim(1.2, 1.5)
    ax[1].plot(t, cl, lw=0.8)
    ax[1].set_ylabel('Cl')
    ax[1].set_ylim(-0.5, 0.5)
    ax[1].set_xlabel('t (s)')
    for x in ax:
        x.axvline(70, color='grey', lw=0.6, ls='--')
        x.grid(alpha=0.3)
    ax[0].set_title('Cylinder, Re = 100: freerun, BDF2, dt = 0.025 s (statistics after t = 70 s)')
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print('wrote', a.output)


if __name__ == '__main__':
    main()

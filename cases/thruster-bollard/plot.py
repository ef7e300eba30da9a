#!/usr/bin/env python3
"""Thrust and torque against rpm of cases/thruster-bollard, beside seed 004's fit.

    /usr/bin/python3 plot.py SWEEP_DIR   # after the README's `freerun sweep ... --output SWEEP_DIR`

Reads SWEEP_DIR/sweep.csv (rotating_zones.0.rpm and the force groups' x force and moment)
and writes SWEEP_DIR/thrust_rpm.csv with the columns rpm, n (rev/s), the thrust of the
blades, duct, hub and of the whole thruster (N), the torque on the blades (N m), KT0 and
KQ0 of the thruster (T / (rho n^2 D^4), Q / (rho n^2 D^5)) and seed 004's fit
T = 3e-6 w^2 + 0.0014 w + 0.1525 N (w in rpm, its section 3.4.1), and
SWEEP_DIR/thrust_rpm.png. Needs matplotlib (python3-matplotlib).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RHO, D = 997.0, 0.076  # kg/m^3, m: as case.yaml


def seed004(rpm):
    return 3e-6 * rpm**2 + 0.0014 * rpm + 0.1525


def main(folder):
    with open(os.path.join(folder, "sweep.csv"), newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    out = []
    for r in rows:
        rpm = r["rotating_zones.0.rpm"]
        n = rpm / 60.0
        T = r["forces.thruster.force.x"]
        Q = -r["forces.blades.moment.x"]  # the water turns the propeller backwards
        out.append({
            "rpm": rpm, "n": n,
            "T_blades": r["forces.blades.force.x"], "T_duct": r["forces.duct.force.x"],
            "T_hub": r["forces.hub.force.x"], "T": T, "Q": Q,
            "KT0": T / (RHO * n**2 * D**4), "KQ0": Q / (RHO * n**2 * D**5),
            "T_seed004": seed004(rpm),
        })
    with open(os.path.join(folder, "thrust_rpm.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
        w.writeheader()
        for o in out:
            w.writerow({k: f"{v:.6g}" for k, v in o.items()})
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    rpm = [o["rpm"] for o in out]
    fine = [300 + i * 3500 / 100 for i in range(101)]
    a.plot(rpm, [o["T"] for o in out], "o-", label="freerun: thruster (blades + duct + hub)")
    a.plot(rpm, [o["T_blades"] for o in out], "s--", label="freerun: blades")
    a.plot(rpm, [o["T_duct"] for o in out], "^--", label="freerun: duct")
    a.plot(fine, [seed004(x) for x in fine], "k-", label="seed 004 fit (T200 bench)")
    a.set_xlabel("rpm")
    a.set_ylabel("thrust (N)")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    b.plot(rpm, [o["KT0"] for o in out], "o-", label="KT0 (thruster)")
    b.plot(rpm, [10 * o["KQ0"] for o in out], "s-", label="10 KQ0 (blades)")
    b.set_xlabel("rpm")
    b.set_ylabel("coefficient at J = 0")
    b.legend(fontsize=8)
    b.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "thrust_rpm.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

#!/usr/bin/env python3
"""cases/auv-free-running: the run's numbers and plot, from its motion.csv, propulsors.csv
and residuals.csv (Debian's /usr/bin/python3 with matplotlib):
    /usr/bin/python3 cases/auv-free-running/plot.py [RESULTS] [CAPTIVE_SUMMARY.json]
prints the terminal speed, thrust, resistance, the times to 95 and 99 % of the terminal
speed, the outer iterations and the coupling residual, and writes speed.png next to this
script: the speed, the thrust against the resistance, and J, against time, with the
captive point's values."""
import csv, json, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
res = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "results")
captive = None
if len(sys.argv) > 2:
    captive = json.load(open(sys.argv[2]))
rd = lambda name: list(csv.DictReader(open(os.path.join(res, name))))
mo, pr = rd("motion.csv"), rd("propulsors.csv")
t = [float(r["time"]) for r in mo]
u = [float(r["u"]) for r in mo]
T = [float(r["X_propulsor"]) for r in mo]   # the disk's reaction on the body, body x
R = [-float(r["X_fluid"]) for r in mo]      # the fluid's force against body x
outer = [int(float(r["outer_iterations"])) for r in mo]
cres = [float(r["coupling_residual"]) for r in mo]
J = [float(r["propeller_J"]) for r in pr]
tp = [float(r["time"]) for r in pr]

uT = u[-1]
def first(frac):
    return next(ti for ti, ui in zip(t, u) if ui >= frac * uT)
# time constant of the approach from the last 2 s: (uT - u) decays as exp(-t/tau)
import math
i1 = max(i for i, ti in enumerate(t) if ti <= t[-1] - 4.0)
i2 = max(i for i, ti in enumerate(t) if ti <= t[-1] - 2.0)
tau = float("nan")
if uT - u[i1] > 0 and uT - u[i2] > 0 and u[i1] < u[i2]:
    tau = (t[i2] - t[i1]) / math.log((uT - u[i1]) / (uT - u[i2]))
def at(time):
    return next(ui for ti, ui in zip(t, u) if ti >= time - 1e-9)
print(f"steps {len(t)}, end {t[-1]:.3f} s")
print(f"terminal speed u(end) {uT:.5f} m/s; u(end - 2 s) {at(t[-1] - 2):.5f}, "
      f"u(end - 4 s) {at(t[-1] - 4):.5f} (change over the last 4 s "
      f"{(uT - at(t[-1] - 4)) / uT * 100:.3f} %)")
print(f"thrust {T[-1]:.5f} N, resistance -X_fluid {R[-1]:.5f} N, "
      f"(T - R)/R {(T[-1] - R[-1]) / R[-1]:.2e}, J {J[-1]:.4f}")
print(f"t95 {first(0.95):.2f} s, t99 {first(0.99):.2f} s, t99.5 {first(0.995):.2f} s")
print(f"thrust at rest {T[0]:.4f} N; largest acceleration "
      f"{max((u[i+1]-u[i])/(t[i+1]-t[i]) for i in range(len(t)-1)):.4f} m/s^2")
print(f"outer iterations per step: mean {sum(outer)/len(outer):.2f}, max {max(outer)}, "
      f"steps at the limit {sum(1 for o in outer if o >= max(outer))}; "
      f"coupling residual max {max(cres[1:]):.2e} (after step 1), step 1 {cres[0]:.2e}, "
      f"last {cres[-1]:.2e}")
print(f"distance {abs(float(mo[-1]['x']) - float(mo[0]['x'])) + u[0]*t[0]/2:.3f} m (x)")

fig, (a1, a2, a3) = plt.subplots(3, 1, sharex=True, figsize=(7, 8))
a1.plot(t, u, label="free run")
a1.axhline(1.5, c="k", lw=0.8, ls=":", label="captive point: 1.5 m/s")
a1.set_ylabel("speed u (m/s)")
a1.set_title("auv-free-running: B4-55 disk at a fixed 1040.05 rpm, from rest", fontsize=9)
a1.legend(fontsize=8, loc="lower right")
a2.plot(t, T, label="thrust T (disk on the body)")
a2.plot(t, R, "--", label="resistance -X_fluid (hull with the disk)")
if captive:
    Tc = captive["propulsors"]["propeller"]["thrust"]
    a2.axhline(Tc, c="k", lw=0.8, ls=":", label=f"captive T = R_T at 1.5 m/s ({Tc:.4f} N)")
a2.set_ylabel("force (N)")
a2.set_ylim(0, 6)
a2.legend(fontsize=8)
a3.plot(tp, J)
a3.set_ylabel("advance ratio J")
a3.set_xlabel("time (s)")
fig.tight_layout()
out = os.path.join(here, "speed.png")
fig.savefig(out, dpi=110)
print("wrote", out)

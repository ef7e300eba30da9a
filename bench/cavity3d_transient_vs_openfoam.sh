#!/usr/bin/env bash
# Benchmark: time per time step of freerun PIMPLE vs OpenFOAM v1912 pimpleFoam on the 3D
# lid-driven cavity of bench/cavity3d_vs_openfoam.sh (N^3 cells in the unit cube, lid 1 m/s
# along x, nu = 0.01 m^2/s, Re = 100), started impulsively: the fluid is at rest at t = 0.
# freerun's box generator makes the mesh, `freerun mesh --openfoam` exports it, and both
# codes run from that one polyMesh with the same settings: laminar, linear-upwind
# convection, least-squares gradients, Euler = BDF1 with a fixed step DT, one outer
# corrector, two pressure correctors, no non-orthogonal corrector, no under-relaxation;
# BiCGStab-DILU for U (relTol 0.01) in both, OpenFOAM's GAMG vs freerun's hypre
# BoomerAMG-PCG for p (relTol 0.01, for the last corrector of a step too).
# Each code runs STEPS1 and STEPS2 steps, serial and on NP ranks, and the time per step is
# (t(STEPS2) - t(STEPS1)) / (STEPS2 - STEPS1): start-up, mesh reading and the one final
# write cancel. The kinetic energy 1/2 sum |U|^2 V after STEPS2 steps checks that both
# computed the same flow. The table replaces the bench:cavity3d-transient section of
# docs/performance.md.
#   usage: [N=60] [NP=2] [STEPS1=5] [STEPS2=25] [DT=0.01] [AMG_REUSE=10] [REPEAT=1] \
#          [FREERUN=path/to/freerun] [DOC=docs/performance.md] \
#          bash bench/cavity3d_transient_vs_openfoam.sh
#   N: cells per side (60: 216,000 cells); DT in s (0.01: lid Courant number 0.6);
#   REPEAT: every run is made that many times, interleaved, and the fastest kept (on a
#   shared machine one descheduled stretch slows a single run);
#   FREERUN defaults to build/release/freerun, built with `cmake --preset release` if
#   missing; DOC is the markdown file to update. At the defaults the script takes about
#   5 minutes on 2 idle cores.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$here/lib.sh" # capacity, openfoam_cavity_fields
root="$(dirname "$here")"
n="${N:-60}"
np="${NP:-2}"
s1="${STEPS1:-5}"
s2="${STEPS2:-25}"
dt="${DT:-0.01}"
# pressure solves sharing one BoomerAMG setup, as the steady benchmark (GAMG keeps its
# agglomeration between solves)
amg_reuse="${AMG_REUSE:-10}"
repeat="${REPEAT:-1}"
exe="${FREERUN:-$root/build/release/freerun}"
doc="${DOC:-$root/docs/performance.md}"
int='^[0-9]+$'
[[ "$n" =~ $int && "$n" -ge 2 && "$np" =~ $int && "$np" -ge 2 ]] ||
  { echo "bench: N (cells per side) and NP (ranks) must be integers >= 2"; exit 2; }
[[ "$s1" =~ $int && "$s2" =~ $int && "$s1" -ge 1 && "$s2" -gt "$s1" ]] ||
  { echo "bench: STEPS1 and STEPS2 must be integers with 1 <= STEPS1 < STEPS2"; exit 2; }
[[ "$amg_reuse" =~ $int && "$amg_reuse" -ge 1 && "$repeat" =~ $int && "$repeat" -ge 1 ]] ||
  { echo "bench: AMG_REUSE and REPEAT must be integers >= 1"; exit 2; }
/usr/bin/python3 -c "import sys; v = float(sys.argv[1]); sys.exit(0 if v > 0 and v == v and v != float('inf') else 1)" "$dt" 2> /dev/null ||
  { echo "bench: DT must be a number > 0 (the time step in s)"; exit 2; }
doc="$(realpath -m "$doc")"
openfoam_side_by_side_setup pimpleFoam
py=/usr/bin/python3
work="$(mktemp -d /tmp/freerun-bench-cavity3d-transient.XXXX)"
load0="$(cut -d' ' -f1 /proc/loadavg)"  # the timings mean little on a loaded machine
echo "bench: load average $load0 at the start"
echo "bench: ${n}^3 = $((n * n * n)) cells, $s1 and $s2 steps of $dt s, serial and $np ranks," \
     "freerun $exe, work files in $work"
# end times as decimal strings both codes read the same way (25 x 0.01 -> 0.25)
end1=$($py -c "print(repr(round($s1 * $dt, 12)))")
end2=$($py -c "print(repr(round($s2 * $dt, 12)))")

cap0=$(capacity)
echo "bench: parallel capacity $cap0 (two CPU-bound processes against one; 2 = two full cores)"

# --- the freerun decks: the box of bench/cavity3d.yaml to export the mesh, and the
# transient case on the exported polyMesh
sed -e "s/cells: \[60, 60, 60\]/cells: [${n}, ${n}, ${n}]/" "$here/cavity3d.yaml" > "$work/mesh.yaml"
$py - "$work/mesh.yaml" "$work/case.yaml" "$dt" "$amg_reuse" <<'PY'
import re, sys
src, dst, dt, reuse = sys.argv[1:]
text = open(src).read()
text = re.sub(r"^mesh:\n(  .*\n)+", "mesh:\n  type: openfoam\n  path: of\n", text, flags=re.M)
# PIMPLE as pimpleFoam's: one outer corrector (so outer_tolerance cannot end a step early,
# and that one iteration is the final, unrelaxed one), two pressure correctors, none for
# non-orthogonality (an orthogonal box)
solver = f"""solver:
  algorithm: pimple
  outer_correctors: 1
  inner_correctors: 2
  non_orthogonal_correctors: 0
  relaxation: {{U: 1, p: 1}}
  linear:
    U: {{solver: bicgstab, preconditioner: ilu, tolerance: 1e-12, relative_tolerance: 0.01}}
    p: {{solver: cg, preconditioner: amg, tolerance: 1e-12, relative_tolerance: 0.01, amg_reuse: {reuse}}}
"""
text = re.sub(r"^solver:\n(  .*\n)+", solver, text, flags=re.M)
# least_squares for grad p and the diffusion correction, and the default
# least_squares_weighted (OpenFOAM's leastSquares) for the convection, as the steady deck
text = re.sub(r"^schemes:\n(  .*\n)+",
              "schemes:\n  convection: linear_upwind\n  gradient: least_squares\n  time: bdf1\n",
              text, flags=re.M)
# fields are written once, at time.end (write_interval defaults to it), like OpenFOAM's
# single write below; STEPS1 / STEPS2 set time.end on the command line
text += f"time:\n  step: {dt}\n  end: {dt}\n"
open(dst, "w").write(text)
PY
# --- the OpenFOAM case on the polyMesh freerun exports
# at rest at t = 0, the lid moving from the first step on: the impulsive start
openfoam_cavity_case "$work"
of="$work/of"
head='FoamFile { version 2.0; format ascii; class dictionary; object'
# controlDict END STEPS: fixed deltaT, one write at END (freerun writes once at time.end)
control_dict() {
  cat <<EOF
$head controlDict; }
application pimpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime $1; deltaT $dt;
adjustTimeStep no;
writeControl timeStep; writeInterval $2; purgeWrite 0;
writeFormat ascii; writePrecision 10; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false;
EOF
}
openfoam_cavity_schemes "$of" Euler
# pimpleFoam solves the last pressure corrector of a step with pFinal and the momentum
# predictor of the final outer corrector (the only one here) with UFinal: both get the
# same relTol as the others, so every solve stops as freerun's does. No relaxationFactors:
# none on the final outer iteration, as in freerun.
cat > "$of/system/fvSolution" <<EOF
$head fvSolution; }
solvers
{
    "(p|pFinal)" { solver GAMG; smoother GaussSeidel; tolerance 1e-12; relTol 0.01; }
    "(U|UFinal)" { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0.01; }
}
PIMPLE
{
    momentumPredictor yes;
    nOuterCorrectors 1;
    nCorrectors 2;
    nNonOrthogonalCorrectors 0;
    pRefCell 0;
    pRefValue 0;
}
EOF
# Debian's v1912 ships scotch and metis as stubs; `simple` cuts the cube into NP slabs
cat > "$of/system/decomposeParDict" <<EOF
$head decomposeParDict; }
numberOfSubdomains ${np};
method simple;
simpleCoeffs { n (${np} 1 1); delta 0.001; }
EOF
control_dict "$end2" "$s2" > "$of/system/controlDict"
cp -r "$of" "$work/ofN"
(cd "$work/ofN" && decomposePar -force > log.decomposePar 2>&1)

# --- the runs: wall time of the whole process, in s. The two codes alternate, so that a
# change of the machine's load hits both.
now() { echo "$EPOCHREALTIME"; }
foam_mpirun=(mpirun --allow-run-as-root --oversubscribe -np "$np")
declare -A wall
# foam RANKS STEPS END
foam() {
  local r=$1 s=$2 e=$3 dir=$of t0
  [ "$r" -gt 1 ] && dir="$work/ofN"
  cd "$dir"
  control_dict "$e" "$s" > system/controlDict
  # only the 0 directory: every run starts from rest
  find . -path ./0 -prune -o -regextype posix-extended -regex '.*/[0-9.e+-]+' -type d \
    -not -name 0 -print0 | xargs -0 rm -rf
  t0=$(now)
  if [ "$r" -gt 1 ]; then
    "${foam_mpirun[@]}" pimpleFoam -parallel > "log.pimpleFoam-$s" 2>&1
  else
    pimpleFoam > "log.pimpleFoam-$s" 2>&1
  fi
  wall[of,$r,$s]=$($py -c "print(min($(now) - $t0, ${wall[of,$r,$s]:-1e30}))")
  cd "$work"
}
# fr RANKS STEPS END
fr() {
  local r=$1 s=$2 e=$3 t0
  local cmd=("$exe" run "$work/case.yaml" --threads 1 --set time.end="$e"
             --set output.directory="$work/fr$r-$s")
  [ "$r" -gt 1 ] && cmd+=(--np "$r")
  t0=$(now)
  "${cmd[@]}" > "$work/log.freerun$r-$s" 2>&1 ||
    { echo "bench: freerun on $r rank(s), $s steps failed, see $work/log.freerun$r-$s"; exit 1; }
  wall[fr,$r,$s]=$($py -c "print(min($(now) - $t0, ${wall[fr,$r,$s]:-1e30}))")
}
# (wall keeps the fastest of the REPEAT runs; the last run's files are the ones read below)
for rep in $(seq "$repeat"); do
  for r in 1 "$np"; do
    for s in "$s1" "$s2"; do
      e=$end1; [ "$s" = "$s2" ] && e=$end2
      foam "$r" "$s" "$e"
      echo "bench: run $rep/$repeat, pimpleFoam, $r rank(s), $s steps: fastest ${wall[of,$r,$s]} s"
      fr "$r" "$s" "$e"
      echo "bench: run $rep/$repeat, freerun,    $r rank(s), $s steps: fastest ${wall[fr,$r,$s]} s"
    done
  done
done
(cd "$work/ofN" && reconstructPar -latestTime > log.reconstructPar 2>&1)
cap1=$(capacity)
load1="$(cut -d' ' -f1 /proc/loadavg)"
echo "bench: parallel capacity $cap1 at the end, load average $load1"

# --- the table
table=$($py - "$work" "$np" "$s1" "$s2" \
  "${wall[of,1,$s1]}" "${wall[of,1,$s2]}" "${wall[of,$np,$s1]}" "${wall[of,$np,$s2]}" \
  "${wall[fr,1,$s1]}" "${wall[fr,1,$s2]}" "${wall[fr,$np,$s1]}" "${wall[fr,$np,$s2]}" <<'PY'
import csv, json, math, os, re, sys
work, np_, s1, s2 = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
w = list(map(float, sys.argv[5:13]))
walls = {("of", 1): w[0:2], ("of", np_): w[2:4], ("fr", 1): w[4:6], ("fr", np_): w[6:8]}

note = open(f"{work}/of/constant/polyMesh/owner").read(2000)
cells = int(re.search(r"nCells:\s*(\d+)", note).group(1))

def foam_log(path):
    """steps, GAMG iterations per step (the two p solves), mean (DILU)PBiCGStab iterations
    per U component solve, largest Courant number"""
    txt = open(path).read()
    steps = len(re.findall(r"^Time = ", txt, re.M))
    itp = [int(x) for x in re.findall(r"GAMG:\s+Solving for p,.*No Iterations (\d+)", txt)]
    itu = [int(x) for x in re.findall(r"PBiCGStab:\s+Solving for U[xyz],.*No Iterations (\d+)", txt)]
    # one outer corrector: a step solves Ux, Uy, Uz once each, in this order
    itu3 = [max(itu[i:i + 3]) for i in range(0, len(itu) - 2, 3)]
    co = [float(x) for x in re.findall(r"^Courant Number mean: \S+ max: (\S+)", txt, re.M)]
    return (steps, sum(itp) / max(steps, 1), sum(itu) / max(len(itu), 1),
            sum(itu3) / max(len(itu3), 1), max(co or [0]))

def foam_U(case):
    tdirs = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"]
    body = open(f"{case}/{max(tdirs, key=float)}/U").read()
    body = body[body.index("internalField"):]
    cnt = int(re.search(r"List<vector>\s*(\d+)", body).group(1))
    vals = re.findall(r"\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)", body)[:cnt]
    assert len(vals) == cells, f"{case}: {len(vals)} velocities for {cells} cells"
    return [[float(a) for a in v] for v in vals]

def energy(U):  # V = 1/cells: a uniform unit box
    return 0.5 * sum(a * a + b * b + c * c for a, b, c in U) / cells

runs = {}
for k, case in ((1, "of"), (np_, "ofN")):
    st1 = foam_log(f"{work}/{case}/log.pimpleFoam-{s1}")[0]
    st2, itp, itu, itu3, co = foam_log(f"{work}/{case}/log.pimpleFoam-{s2}")
    runs["of", k] = dict(steps=(st1, st2), itp=itp, itu=itu, itu3=itu3, co=co,
                         ke=energy(foam_U(f"{work}/{case}")))
for k in (1, np_):
    sa = json.load(open(f"{work}/fr{k}-{s1}/summary.json"))
    sb = json.load(open(f"{work}/fr{k}-{s2}/summary.json"))
    rows = list(csv.DictReader(open(f"{work}/fr{k}-{s2}/residuals.csv")))
    # residuals.csv, a row per step: the largest BiCGStab count of the three U components
    # and the PCG iterations of the step's pressure solves (both correctors together)
    itp = sum(float(r["iterations_p"]) for r in rows) / max(len(rows), 1)
    itu = sum(float(r["iterations_U"]) for r in rows) / max(len(rows), 1)
    runs["fr", k] = dict(steps=(sa["steps"], sb["steps"]), itp=itp, itu=itu,
                         ke=sb["volume_integrals"]["kinetic_energy"], ranks=sb.get("ranks"))
for key, r in runs.items():
    a, b = walls[key]
    r["wall"] = (a, b)
    r["per"] = (b - a) / (r["steps"][1] - r["steps"][0])

warn = []
for key, r in runs.items():
    if r["steps"] != (s1, s2):
        warn.append(f"Warning: {key[0]} on {key[1]} rank(s) ran {r['steps']} steps, not ({s1}, {s2}).")
if runs["fr", np_]["ranks"] != np_:
    warn.append(f"Warning: freerun's {np_}-rank summary.json reports ranks = {runs['fr', np_]['ranks']}.")

ms = lambda x: f"{1000 * x:.1f}"
lines = [f"| | pimpleFoam, 1 rank | freerun, 1 rank | freerun / OpenFOAM, 1 rank "
         f"| pimpleFoam, {np_} ranks | freerun, {np_} ranks | freerun / OpenFOAM, {np_} ranks |",
         "|---|---|---|---|---|---|---|"]
def row(label, fn, fmt, ratio=True):
    cols = []
    for k in (1, np_):
        o, f = runs["of", k], runs["fr", k]
        cols += [fmt(fn(o)), fmt(fn(f)), f"{fn(f) / fn(o):.2f}" if ratio else ""]
    lines.append(f"| {label} | " + " | ".join(cols) + " |")
row("time per step (ms)", lambda r: r["per"], ms)
row(f"wall time, {s1} steps (s)", lambda r: r["wall"][0], lambda x: f"{x:.2f}")
row(f"wall time, {s2} steps (s)", lambda r: r["wall"][1], lambda x: f"{x:.2f}")
row(f"kinetic energy ½ΣU²V after {s2} steps (m⁵/s²)", lambda r: r["ke"], lambda x: f"{x:.6f}")
sp = ", ".join(f"{name} {runs[c, 1]['per'] / runs[c, np_]['per']:.2f}×"
               for c, name in (("of", "pimpleFoam"), ("fr", "freerun")))
o1, f1 = runs["of", 1], runs["fr", 1]
notes = [f"{cells} cells. Time per step = (t({s2}) - t({s1})) / {s2 - s1}, t(n) the wall "
         f"time of a whole run of n steps (start-up, mesh reading and the one final write "
         f"included, so they cancel). Speed-up of the time per step on {np_} ranks: {sp}.",
         f"Linear iterations, means of the serial {s2}-step runs: p, per step (both "
         f"correctors), pimpleFoam {o1['itp']:.2f} GAMG and freerun {f1['itp']:.2f} "
         f"BoomerAMG-PCG iterations; U, BiCGStab-DILU iterations per step, the largest of "
         f"the three components, pimpleFoam {o1['itu3']:.2f} (mean of all components "
         f"{o1['itu']:.2f}), freerun {f1['itu']:.2f}. Largest Courant number (pimpleFoam's log): {o1['co']:.3f}.",
         f"Same answer: after {s2} steps the serial kinetic energies differ by "
         f"{100 * (f1['ke'] / o1['ke'] - 1):+.2f}% (freerun against pimpleFoam)."]
print("\n".join(lines))
print()
print("\n\n".join(notes + warn))
print("@@KE@@")
print(f"{o1['ke']} {f1['ke']} {runs['of', np_]['ke']} {runs['fr', np_]['ke']}")
PY
)
ke="${table#*@@KE@@}"
table="${table%%@@KE@@*}"
echo
echo "$table"
read -r ke_of ke_fr _ _ <<< "$(echo "$ke" | tail -n 1)"
# the answer check: the two codes discretise the walls differently (see the section), so
# a few percent, not round-off
if ! $py -c "import sys; a, b = map(float, sys.argv[1:]); sys.exit(0 if abs(b / a - 1) < 0.05 else 1)" "$ke_of" "$ke_fr"; then
  echo "bench: the kinetic energies differ by more than 5% (pimpleFoam $ke_of, freerun $ke_fr)"
  fail=1
fi

[ -f "$doc" ] || printf '# Performance\n' > "$doc"
$py - "$doc" "$table" "$(date -u +%Y-%m-%d)" "$(env -u OMP_NUM_THREADS nproc)" "$n" "$np" \
  "$load0" "$load1" "$cap0" "$cap1" "$s1" "$s2" "$dt" "$amg_reuse" "$repeat" <<'PY'
import os, re, sys, tempfile
doc, table, day, cores, n, np_, load0, load1, cap0, cap1, s1, s2, dt, reuse, repeat = sys.argv[1:]
text = open(doc).read()
section = (
    f"<!-- bench:cavity3d-transient begin -->\n"
    f"Measured {day} by `bench/cavity3d_transient_vs_openfoam.sh` (N={n}, STEPS1={s1}, "
    f"STEPS2={s2}, DT={dt}, REPEAT={repeat}) on this {cores}-core machine: load average {load0} at the start "
    f"and {load1} at the end; parallel capacity (two CPU-bound processes at once against "
    f"one, 2 = two full cores, as in `bench/strong_scaling.sh`) {cap0}× at the start and "
    f"{cap1}× at the end. 3D lid-driven cavity, unit cube, {n}^3 cells from freerun's box "
    f"generator, exported with `freerun mesh --openfoam` and run by both codes from that "
    f"polyMesh; lid 1 m/s along x, nu = 0.01 m^2/s (Re = 100), laminar, the fluid at rest "
    f"at t = 0 (started impulsively). Both: fixed Δt = {dt} s (lid Courant number "
    f"{float(dt) * int(n):.2f}), OpenFOAM Euler = freerun `schemes.time: bdf1`, one outer "
    f"corrector, two pressure correctors, no non-orthogonal corrector, no under-relaxation, "
    f"linear-upwind convection (`Gauss linearUpwind grad(U)`), least-squares gradients "
    f"(OpenFOAM `leastSquares`; freerun `least_squares` for grad p and the diffusion "
    f"correction, weighted for the convection). OpenFOAM v1912 pimpleFoam: p and pFinal "
    f"GAMG (GaussSeidel smoother, tolerance 1e-12, relTol 0.01), U and UFinal PBiCGStab with "
    f"DILU (tolerance 1e-12, relTol 0.01), momentumPredictor yes. freerun "
    f"(`solver.algorithm: pimple`, `outer_correctors: 1`, `inner_correctors: 2`, "
    f"`non_orthogonal_correctors: 0`): U bicgstab + ilu (DILU, relTol 0.01), p cg + amg "
    f"(hypre BoomerAMG-PCG, relTol 0.01, one AMG setup per {reuse} solves, `amg_reuse: "
    f"{reuse}`), tolerances 1e-12. Fields are written once, at the end, by both. One thread "
    f"per process (`OMP_NUM_THREADS=1`, `freerun run --threads 1`); {np_} ranks with "
    f"`mpirun -np {np_} pimpleFoam -parallel` after `decomposePar` ({np_} slabs, method "
    f"simple; its time is not counted) and `freerun run --np {np_} --threads 1` (which "
    f"decomposes inside its run). The runs of the two codes alternate; each is "
    f"made {repeat} time(s) and the fastest kept.\n\n"
    f"{table.strip()}\n"
    f"<!-- bench:cavity3d-transient end -->")
pat = re.compile(r"<!-- bench:cavity3d-transient begin -->.*?<!-- bench:cavity3d-transient end -->", re.S)
heading = "## Transient: 3D cavity started impulsively, freerun vs pimpleFoam\n\n"
if pat.search(text):
    text = pat.sub(lambda _: section, text)
elif "<!-- bench:cylinder-re100 end -->" in text:
    text = text.replace("<!-- bench:cylinder-re100 end -->\n",
                        "<!-- bench:cylinder-re100 end -->\n\n" + heading + section + "\n", 1)
elif "## Where the time goes" in text:
    text = text.replace("## Where the time goes", heading + section + "\n\n## Where the time goes", 1)
else:
    text = text.rstrip() + "\n\n" + heading + section + "\n"
# a temporary file in the same directory, renamed over the document: an interrupted run
# never leaves it half written
fd, tmp = tempfile.mkstemp(dir=os.path.dirname(doc), prefix=".performance.", suffix=".tmp")
with os.fdopen(fd, "w") as f:
    f.write(text)
os.chmod(tmp, 0o644)
os.replace(tmp, doc)
PY
echo "bench: wrote $doc (work files in $work)"
exit "${fail:-0}"

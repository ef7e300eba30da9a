#!/usr/bin/env bash
# Benchmark: freerun SIMPLEC vs OpenFOAM v1912 simpleFoam (laminar, consistent SIMPLE) on a
# 3D lid-driven cavity, N^3 cells in the unit cube, lid speed 1 m/s, nu = 0.01 (Re = 100).
# freerun's box generator makes the mesh, `freerun mesh --openfoam` exports it, and both
# codes run on that one polyMesh: same linear-upwind convection, U relaxation 0.9 and no
# p relaxation, BiCGStab-DILU for U (relTol 0.01) in both, OpenFOAM's GAMG vs freerun's
# hypre BoomerAMG-PCG for p (relTol 0.01), and both stop when the initial residuals of all
# U components and of p fall below 1e-5 (the same normalised residual, docs/theory.md).
# Each code runs serial and on NP ranks (OpenFOAM: decomposePar + mpirun -parallel;
# freerun: `freerun run --np NP`, skipped with a message while this freerun does not take
# --np). Peak memory: /usr/bin/time -v for serial runs; for NP ranks the sum of the ranks'
# VmHWM sampled from /proc (OpenFOAM's ranks are also wrapped in /usr/bin/time as a check).
# Also prints the memory-traffic floor of a freerun SIMPLEC iteration (bytes moved per cell
# and face, counted from the code, over the STREAM triad bandwidth of docs/performance.md).
# The tables replace the cavity3d section of docs/performance.md.
#   usage: [N=60] [NP=2] [FREERUN=path/to/freerun] [DOC=docs/performance.md] \
#          bash bench/cavity3d_vs_openfoam.sh
#   N: cells per side (60: 216,000 cells); FREERUN defaults to build/release/freerun, built
#   with `cmake --preset release` if missing; DOC is the markdown file to update.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$here/lib.sh" # capacity, openfoam_cavity_fields
root="$(dirname "$here")"
n="${N:-60}"
np="${NP:-2}"
max_iters="${MAX_ITERS:-5000}"
# pressure solves sharing one BoomerAMG setup (GAMG keeps its agglomeration between solves)
amg_reuse="${AMG_REUSE:-10}"
exe="${FREERUN:-$root/build/release/freerun}"
doc="${DOC:-$root/docs/performance.md}"
[[ "$n" =~ ^[0-9]+$ && "$n" -ge 2 && "$np" =~ ^[0-9]+$ && "$np" -ge 2 ]] ||
  { echo "bench: N (cells per side) and NP (ranks) must be integers >= 2"; exit 2; }
doc="$(realpath -m "$doc")"
openfoam_side_by_side_setup simpleFoam
py=/usr/bin/python3
work="$(mktemp -d /tmp/freerun-bench-cavity3d.XXXX)"
load0="$(cut -d' ' -f1 /proc/loadavg)"  # the timings mean little on a loaded machine
echo "bench: load average $load0 at the start"
echo "bench: ${n}^3 = $((n * n * n)) cells, serial and $np ranks, freerun $exe, work files in $work"

# --- the freerun decks (bench/cavity3d.yaml): the box, to export the mesh, and the same
# case on the exported polyMesh
sed -e "s/cells: \[60, 60, 60\]/cells: [${n}, ${n}, ${n}]/" \
    -e "s/max_iterations: 5000/max_iterations: ${max_iters}/" \
    -e "s/amg_reuse: 10/amg_reuse: ${amg_reuse}/" "$here/cavity3d.yaml" > "$work/mesh.yaml"
/usr/bin/python3 - "$work/mesh.yaml" "$work/case.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
text = re.sub(r"^mesh:\n(  .*\n)+", "mesh:\n  type: openfoam\n  path: of\n", text, flags=re.M)
open(sys.argv[2], "w").write(text)
PY
# --- the OpenFOAM case on the polyMesh freerun exports
openfoam_cavity_case "$work"
of="$work/of"
head='FoamFile { version 2.0; format ascii; class dictionary; object'
# controlDict END: run to END iterations (or convergence) and write once, at the end
control_dict() {
  cat <<EOF
$head controlDict; }
application simpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime $1; deltaT 1;
writeControl timeStep; writeInterval $1; purgeWrite 0;
writeFormat ascii; writePrecision 10; writeCompression off;
timeFormat general; timePrecision 6; runTimeModifiable false;
EOF
}
control_dict "$max_iters" > "$of/system/controlDict"
openfoam_cavity_schemes "$of" steadyState
cat > "$of/system/fvSolution" <<EOF
$head fvSolution; }
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-12; relTol 0.01; }
    U { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0.01; }
}
SIMPLE
{
    nNonOrthogonalCorrectors 0;
    consistent yes;
    pRefCell 0;
    pRefValue 0;
    residualControl { p 1e-5; U 1e-5; }
}
relaxationFactors { equations { U 0.9; } }
EOF
# Debian's v1912 ships scotch and metis as stubs; `simple` cuts the cube into NP slabs
cat > "$of/system/decomposeParDict" <<EOF
$head decomposeParDict; }
numberOfSubdomains ${np};
method simple;
simpleCoeffs { n (${np} 1 1); delta 0.001; }
EOF
cp -r "$of" "$work/ofN"

# --- memory of a process tree: the ranks' VmHWM (peak resident set, kept by the kernel),
# sampled from /proc every 0.05 s by bench/peakmem.py

# --- the runs. Each code also runs 2 iterations (with the same final write), so that
# time per iteration = (t(converged) - t(2)) / (iterations - 2) has setup and output out.
# OpenFOAM serial and on NP ranks
foam_mpirun=(mpirun --allow-run-as-root --oversubscribe -np "$np")
cd "$of"
control_dict 2 > system/controlDict
/usr/bin/time -v simpleFoam > log.simpleFoam-2 2> time.simpleFoam-2
rm -rf 2
control_dict "$max_iters" > system/controlDict
/usr/bin/time -v simpleFoam > log.simpleFoam 2> time.simpleFoam
cd "$work/ofN"
decomposePar -force > log.decomposePar 2>&1
control_dict 2 > system/controlDict
$py "$here/peakmem.py" mem-2.json simpleFoam 0.05 -- "${foam_mpirun[@]}" simpleFoam -parallel \
  > log.simpleFoam-2 2>&1
rm -rf processor*/2
control_dict "$max_iters" > system/controlDict
# the ranks under /usr/bin/time too: a check of the sampled peak memory (the rank number
# is expanded by the sh of each rank)
# shellcheck disable=SC2016
$py "$here/peakmem.py" mem.json simpleFoam 0.05 -- "${foam_mpirun[@]}" \
  sh -c 'exec /usr/bin/time -v -o "time.rank$OMPI_COMM_WORLD_RANK" simpleFoam -parallel' \
  > log.simpleFoam 2>&1
reconstructPar -latestTime > log.reconstructPar 2>&1

# freerun serial and on NP ranks; the 2-iteration run on NP ranks is also the probe of --np
cd "$work"
/usr/bin/time -v "$exe" run case.yaml --threads 1 --set solver.max_iterations=2 \
  --set output.directory="$work/fr1-2" > log.freerun-2 2> time.freerun-2
/usr/bin/time -v "$exe" run case.yaml --threads 1 --set output.directory="$work/fr1" \
  > log.freerun 2> time.freerun
frN=run
if ! $py "$here/peakmem.py" "$work/mem.freerun-2.json" freerun 0.05 -- \
  "$exe" run case.yaml --np "$np" --threads 1 --set solver.max_iterations=2 \
  --set output.directory="$work/frN-2" > log.freerunN-2 2>&1; then
  if grep -q -- "unknown option '--np'" log.freerunN-2; then
    frN="skipped: this freerun does not take --np ($(grep -m1 -- '--np' log.freerunN-2))"
  else
    frN="skipped: the 2-iteration run with --np $np failed: $(grep -m1 . log.freerunN-2 || true)"
  fi
  echo "bench: freerun on $np ranks $frN"
fi
if [ "$frN" = run ]; then
  if ! $py "$here/peakmem.py" "$work/mem.freerun.json" freerun 0.05 -- \
    "$exe" run case.yaml --np "$np" --threads 1 --set output.directory="$work/frN" \
    > log.freerunN 2>&1; then
    frN="failed: exit code $($py -c "import json;print(json.load(open('$work/mem.freerun.json'))['rc'])"), see $work/log.freerunN"
    echo "bench: freerun on $np ranks $frN"
  fi
fi

# --- tables and the traffic model
report=$($py - "$work" "$n" "$np" "$frN" "$doc" <<'PY'
import csv, glob, json, math, os, re, sys
work, n, np_, frN, doc = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]

def secs(t):
    p = [float(x) for x in t.split(":")]
    return sum(v * 60 ** i for i, v in enumerate(reversed(p)))

def gnu_time(path):
    txt = open(path).read()
    wall = secs(re.search(r"Elapsed \(wall clock\).*: (\S+)", txt).group(1))
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", txt).group(1))
    return wall, rss

def foam_iters(log):
    txt = open(log).read()
    m = re.search(r"SIMPLE solution converged in (\d+) iterations", txt)
    if m:
        return int(m.group(1)), "converged"
    return len(re.findall(r"^Time = ", txt, re.M)), "max_iterations"

note = open(f"{work}/of/constant/polyMesh/owner").read(2000)
cells = int(re.search(r"nCells:\s*(\d+)", note).group(1))
internal = int(re.search(r"nInternalFaces:\s*(\d+)", note).group(1))

runs = {}  # (code, ranks) -> dict
it, st = foam_iters(f"{work}/of/log.simpleFoam")
wall, rss = gnu_time(f"{work}/of/time.simpleFoam")
runs["of", 1] = dict(iters=it, status=st, wall=wall, mem=rss,
                     wall2=gnu_time(f"{work}/of/time.simpleFoam-2")[0])
it, st = foam_iters(f"{work}/ofN/log.simpleFoam")
mem = json.load(open(f"{work}/ofN/mem.json"))
ranks_time = [gnu_time(p)[1] for p in sorted(glob.glob(f"{work}/ofN/time.rank*"))]
runs["of", np_] = dict(iters=it, status=st, wall=mem["wall_s"], mem=mem["sum_hwm_kB"],
                       check=sum(ranks_time), nranks=len(mem["ranks_hwm_kB"]),
                       wall2=json.load(open(f"{work}/ofN/mem-2.json"))["wall_s"])
s1 = json.load(open(f"{work}/fr1/summary.json"))
wall, rss = gnu_time(f"{work}/time.freerun")
runs["fr", 1] = dict(iters=s1["iterations"], status=s1["status"], wall=wall, mem=rss,
                     wall2=gnu_time(f"{work}/time.freerun-2")[0])
if frN == "run":
    sN = json.load(open(f"{work}/frN/summary.json"))
    mem = json.load(open(f"{work}/mem.freerun.json"))
    runs["fr", np_] = dict(iters=sN["iterations"], status=sN["status"], wall=mem["wall_s"],
                           mem=mem["sum_hwm_kB"], nranks=len(mem["ranks_hwm_kB"]),
                           ranks_reported=sN.get("ranks"),
                           wall2=json.load(open(f"{work}/mem.freerun-2.json"))["wall_s"])
for r in runs.values():
    r["per_it"] = (r["wall"] - r["wall2"]) / max(r["iters"] - 2, 1)

# same answer? serial fields cell by cell (both keep the polyMesh cell order), and the
# kinetic energy 1/2 sum |U|^2 V of every run (V = 1/cells: a uniform unit box)
def foam_U(case):
    tdirs = [d for d in os.listdir(case) if re.fullmatch(r"\d+", d) and d != "0"]
    body = open(f"{case}/{max(tdirs, key=int)}/U").read()
    body = body[body.index("internalField"):]
    cnt = int(re.search(r"List<vector>\s*(\d+)", body).group(1))
    vals = re.findall(r"\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)", body)[:cnt]
    return [[float(a) for a in v] for v in vals]
def energy(U):
    return 0.5 * sum(a * a + b * b + c * c for a, b, c in U) / cells
import vtk
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(f"{work}/fr1/fields_1.vtu"); r.Update()
Ufr = r.GetOutput().GetCellData().GetArray("U")
Uof = foam_U(f"{work}/of")
d = [math.dist(Uof[i], Ufr.GetTuple3(i)) for i in range(cells)]
du_max, du_rms = max(d), math.sqrt(sum(x * x for x in d) / cells)
worst = r.GetOutput().GetCell(d.index(du_max)).GetBounds()
worst = [(worst[2 * k] + worst[2 * k + 1]) / 2 for k in range(3)]
runs["of", 1]["ke"] = energy(Uof)
runs["of", np_]["ke"] = energy(foam_U(f"{work}/ofN"))
runs["fr", 1]["ke"] = s1["volume_integrals"]["kinetic_energy"]
if ("fr", np_) in runs:
    runs["fr", np_]["ke"] = sN["volume_integrals"]["kinetic_energy"]

# mean linear iterations per solve of freerun's serial run (residuals.csv: the largest
# BiCGStab count of the three U components, which are solved together, the PCG count of
# the one p solve)
rows = list(csv.DictReader(open(f"{work}/fr1/residuals.csv")))
itU = sum(float(x["iterations_U"]) for x in rows) / len(rows)
itP = sum(float(x["iterations_p"]) for x in rows) / len(rows)

# STREAM triad bandwidth (GB/s) per thread count from the bench:stream section
bw = {}
if os.path.exists(doc):
    m = re.search(r"<!-- bench:stream begin -->(.*?)<!-- bench:stream end -->", open(doc).read(), re.S)
    if m:
        for t, b in re.findall(r"^\| (\d+) \| ([0-9.]+) \|", m.group(1), re.M):
            bw[int(t)] = float(b)

# ---- bytes a freerun SIMPLEC iteration moves (steady, orthogonal unskewed mesh, no
# non-orthogonal correctors, alpha_U < 1, alpha_p = 1), counted from
# solver/flow/IncompressibleFlow.cpp (outerIteration), solver/core/Operators.cpp,
# Gradient.cpp, LduMatrix.cpp, LinearSolver.cpp and HypreAmg.cpp. Rules: a double is 8 B,
# a Vec3 24, a Matrix3d 72, a label 4; every array a kernel uses is read or written once
# (neighbour values hit the cache: this is the compulsory traffic, a floor); a
# read-modify-write counts twice; a std::vector<double>(n) or zero<T>() fill is a write
# (Eigen vectors/matrices are not zero-filled); write-allocate is not counted, as in the
# STREAM triad. A cell gather over Mesh::cellFaces reads cellFaceOffsets (4 B per cell)
# and cellFaces + cellFaceSign (5 B) from both sides of an internal face (10 B per face).
# Boundary faces (6 N^2, 3% of the faces at N = 60) are left out. Each entry: B per cell,
# B per internal face.
own = [
    ("copies of U and phi (Uprev, phiPrev)", 48, 16),
    ("grad U of both fits, least squares (diffusion) and weighted (convection), in one pass: "
     "U, two packed lsInverse (48 each), delta, owner/neighbour, write two 3x3 gradients",
     264, 42),
    ("grad p once (after the correction; the next iteration reuses it), with the snapshot of p "
     "that proves p unchanged (copy, compare)", 156, 42),
    ("convection matrix: zero-filled LDU + source (56 B/cell, 16 B/face); face loop phi, "
     "weight, Cf, neighbourShift, U, C, grad U, upper/lower, correction; cell gather", 212, 186),
    ("diffusion matrix: zero fill; face loop Sf, delta, nu_f, weight, grad U, upper/lower, "
     "correction; cell gather", 188, 186),
    ("UEqn = convection - diffusion (read-modify-write of one, read of the other)", 168, 48),
    ("implicit relaxation (sum |off-diagonal|, diag, bDiag, source, U)", 164, 26),
    ("U solve (the three components together, Vec3 values), setup: D = diag + bDiag and "
     "b = source - V grad p, Ax, r, residual norms (mean, sum of off-diagonals), DILU "
     "factors, BiCGStab vectors", 728, 78),
    ("pressure-equation inputs: A, rAU, H(U), HbyA, H1 = sum of off-diagonals, rAtU", 320, 60),
    ("face fluxes: phiHbyA, rA_f, Majumdar relaxation term, SIMPLEC shift, div phiHbyA", 204, 306),
    ("pressure matrix: Laplacian (zero fill, face loop, gather), moved (not copied), negation, "
     "pPrev", 124, 162),
    ("p solve, freerun's part: initial residual and norm, CSR rows for hypre (12 B per "
     "non-zero, written in blocks straight into hypre's matrix), update, final residual", 340, 214),
    ("flux correction (laplacianFlux), phi = phiHbyA - flux, continuity error, U = HbyA - rA grad p", 116, 130),
]
bicg = (3 * 384, 132)  # one BiCGStab-DILU iteration of the three components together: 4
                       # dots, 2 sumMag, 3 vector updates, 2 DILU applications (forward +
                       # backward sweep), 2 products A x; Vec3 cell arrays, the face
                       # coefficients read once for all three
# hypre BoomerAMG-PCG, not counted from hypre's code but estimated: a pass over the fine
# matrix is 12 B per non-zero (value + 4-byte column), 1 + 2 per internal face per row;
# C_op = operator complexity (all levels / fine non-zeros); a V-cycle is 5 matrix passes per
# level (one hybrid symmetric Gauss-Seidel sweep = forward + backward, before and after
# the coarse grid, and the residual), restriction and interpolation (P, <= 4 + 1 entries a
# row, 60 B a row each) and 168 B/cell of vectors; one PCG iteration adds A x, 3 updates and
# 2 dots (132 B/cell); the setup (strength, HMIS coarsening, ext+i interpolation, RAP),
# redone every SIMPLE iteration, is taken as S fine-matrix passes times C_op.
C_op = float(os.environ.get("AMG_COMPLEXITY", "1.5"))
S = float(os.environ.get("AMG_SETUP_PASSES", "20"))
fpc = internal / cells
per = lambda c, f: c + f * fpc          # B per cell at this mesh's faces per cell
mat = per(12, 24)
own_b = sum(per(c, f) for _, c, f in own) + itU * per(*bicg)
amg_setup = S * C_op * mat
amg_iter = C_op * (5 * mat + 120 + 168) + per(132, 24)
amg_b = amg_setup + itP * amg_iter
total_b = own_b + amg_b

def ms(x): return f"{1000 * x:.2f}"
tbl = []
tbl.append(f"| | OpenFOAM v1912 simpleFoam, 1 rank | freerun, 1 rank | freerun / OpenFOAM, 1 rank "
           f"| OpenFOAM, {np_} ranks | freerun, {np_} ranks | freerun / OpenFOAM, {np_} ranks |")
tbl.append("|---|---|---|---|---|---|---|")
def row(label, fn, fmt, status=False, ratio=True):
    cols = []
    for k in (1, np_):
        o, f = runs["of", k], runs.get(("fr", k))
        cell = lambda r: fmt(fn(r)) + (f" ({r['status']})" if status else "")
        cols += [cell(o), cell(f) if f else "not run",
                 f"{fn(f) / fn(o):.2f}" if f and ratio else ""]
    tbl.append(f"| {label} | " + " | ".join(cols) + " |")
row("iterations to 1e-5", lambda r: r["iters"], str, status=True)
row("time to converge (s)", lambda r: r["wall"], lambda x: f"{x:.2f}")
row("time per iteration (ms)", lambda r: r["per_it"], ms)
row("setup + 2 iterations + output (s)", lambda r: r["wall2"], lambda x: f"{x:.2f}")
row("peak memory (MB)", lambda r: r["mem"] / 1024, lambda x: f"{x:.1f}")
row("peak memory per cell (kB)", lambda r: r["mem"] / cells, lambda x: f"{x:.2f}")
row("kinetic energy ½ΣU²V (m⁵/s²)", lambda r: r["ke"], lambda x: f"{x:.6f}")

oN = runs["of", np_]
notes = [f"{cells} cells, {internal} internal faces. Time to converge and memory are whole "
         f"processes (mesh reading, setup and the final write included). Time per iteration = "
         f"(t(converged) - t(2)) / (iterations - 2), t(2) the time of a run of 2 iterations with "
         f"the same final write, so setup and output cancel. Serial peak memory: maximum resident set size from "
         f"`/usr/bin/time -v`. {np_} ranks: the sum over the ranks of their peak resident set "
         f"(VmHWM) sampled from /proc every 0.05 s (`mpirun` and launchers not counted); for "
         f"OpenFOAM's ranks, each also run under `/usr/bin/time -v`, that sum is "
         f"{oN['check'] / 1024:.1f} MB against {oN['mem'] / 1024:.1f} MB sampled. OpenFOAM's "
         f"{np_}-rank time excludes decomposePar ({np_} slabs, `method simple`); freerun "
         f"decomposes inside its run."]
if ("fr", np_) not in runs:
    notes.append(f"freerun on {np_} ranks {frN}.")
elif runs["fr", np_].get("ranks_reported") != np_:
    notes.append(f"Warning: freerun's {np_}-rank summary.json reports ranks = "
                 f"{runs['fr', np_].get('ranks_reported')}.")
for code, name in (("of", "OpenFOAM"), ("fr", "freerun")):
    if (code, np_) in runs and runs[code, np_]["nranks"] != np_:
        notes.append(f"Warning: the memory sampler saw {runs[code, np_]['nranks']} {name} "
                     f"processes, not {np_}.")
sp = [f"{name} {runs[c, 1]['wall'] / runs[c, np_]['wall']:.2f}×"
      for c, name in (("of", "OpenFOAM"), ("fr", "freerun")) if (c, np_) in runs]
notes.append(f"Speed-up of the time to converge on {np_} ranks: " + ", ".join(sp) + ".")
notes.append(f"Same answer: the serial velocity fields differ cell by cell by at most "
             f"{du_max:.2e} m/s (in the cell at ({worst[0]:.3f}, {worst[1]:.3f}, {worst[2]:.3f}) m; "
             f"the lid's downstream edge is at x = 1, y = 1) and by {du_rms:.2e} m/s rms (lid speed "
             f"1 m/s). The discretisations differ at the walls: freerun extrapolates p to walls "
             f"with its gradient where OpenFOAM takes zero gradient, OpenFOAM adds the explicit "
             f"div(nu dev2(grad(U)^T)) that freerun omits, and the least-squares gradients "
             f"differ in wall cells.")

# the floor
mod = []
mod.append("| part of a freerun SIMPLEC iteration | bytes per cell | share |")
mod.append("|---|---|---|")
groups = [("freerun's own kernels: assembly, gradients, fluxes, corrections (counted)",
           sum(per(c, f) for _, c, f in own)),
          (f"BiCGStab-DILU iterations of the U solve ({itU:.2f} per solve, counted)",
           itU * per(*bicg)),
          (f"hypre AMG setup (estimated: {S:g} matrix passes × C_op {C_op:g})", amg_setup),
          (f"hypre PCG-AMG iterations ({itP:.2f} per solve, estimated)", itP * amg_iter)]
for name, b in groups:
    mod.append(f"| {name} | {b:.0f} | {100 * b / total_b:.0f}% |")
mod.append(f"| total | {total_b:.0f} | |")
mod.append("")
mod.append("| run | bytes per iteration (MB) | triad bandwidth (GB/s) | floor per iteration (ms) "
           "| freerun measured (ms) | measured / floor | OpenFOAM measured (ms) |")
mod.append("|---|---|---|---|---|---|---|")
for k in (1, np_):
    f = runs.get(("fr", k))
    mb = total_b * cells / 1e6
    if k not in bw:
        mod.append(f"| freerun, {k} rank{'s' if k > 1 else ''} | {mb:.1f} | no STREAM row for {k} "
                   f"threads (bench/stream_triad.sh) | | | | |")
        continue
    floor = total_b * cells / (bw[k] * 1e9)
    meas = f["per_it"] if f else None
    mod.append(f"| {k} rank{'s' if k > 1 else ''} | {mb:.1f} | {bw[k]:.1f} | {ms(floor)} | "
               + (f"{ms(meas)} | {meas / floor:.1f} |" if meas else "not run | |")
               + f" {ms(runs['of', k]['per_it'])} |")
model_text = (
    "Floor: the bytes a freerun SIMPLEC iteration must move, counted array by array from "
    "`solver/flow/IncompressibleFlow.cpp`, `solver/core/Operators.cpp`, `Gradient.cpp`, "
    "`LduMatrix.cpp` and `LinearSolver.cpp` (the list with its rules is in "
    "`bench/cavity3d_vs_openfoam.sh`): every array a kernel uses read or written once "
    "(neighbour values assumed in cache), zero fills counted as writes, boundary faces left "
    "out; doubles 8 B, vectors 24 B, 3×3 gradients 72 B. The hypre pressure solve is an "
    f"estimate, not a count: operator complexity C_op = {C_op:g}, setup = {S:g} passes over "
    "the fine matrix × C_op, a V-cycle = 5 matrix passes + interpolation per level "
    "(AMG_COMPLEXITY, AMG_SETUP_PASSES). Linear iterations per solve are the serial run's means. "
    "Divided by the STREAM triad bandwidth of the memory-bandwidth section (1 thread for "
    f"serial, {np_} threads for {np_} ranks), this is the time an iteration cannot beat "
    "while it is memory bound.")

# the floor assumes the arrays come from DRAM (the triad's 805 MB do); a run whose whole
# resident set fits in the last-level cache can beat it
llc = 0
for d in glob.glob("/sys/devices/system/cpu/cpu0/cache/index*"):
    try:
        lvl, size = int(open(f"{d}/level").read()), open(f"{d}/size").read().strip()
    except OSError:
        continue
    kb = int(size[:-1]) * (1024 if size.endswith("M") else 1) if size[-1] in "KM" else int(size) // 1024
    llc = max(llc, kb) if lvl >= 2 else llc
if llc:
    fit = runs["fr", 1]["mem"] < llc
    model_text += (f" The last-level cache of this machine is {llc / 1024:.0f} MB (shared with "
                   f"whatever else runs); freerun's serial peak resident set, {runs['fr', 1]['mem'] / 1024:.0f} MB, "
                   + ("fits in it, so much of the traffic can come from the cache and the "
                      "measured time may undercut this DRAM floor." if fit else
                      "does not fit in it."))

print("\n".join(tbl))
print()
print("\n\n".join(notes))
print("@@DETAIL@@")
print(f"per-kernel count (B per cell + B per internal face x {fpc:.3f} internal faces per cell):")
for name, c, f in own:
    print(f"  {per(c, f):7.0f}  = {c:4d} + {f:3d} x {fpc:.2f}  {name}")
print(f"  {itU * per(*bicg):7.0f}  = {itU:.2f} x ({bicg[0]} + {bicg[1]} x {fpc:.2f})  "
      f"BiCGStab-DILU iterations of the 3 components together (4 dots, 2 sumMag, 3 updates, "
      f"2 DILU applications, 2 A x)")
print(f"  {amg_setup:7.0f}  hypre AMG setup, estimated: {S:g} x C_op {C_op:g} x fine matrix "
      f"{mat:.0f} B/cell (12 B per non-zero)")
print(f"  {itP * amg_iter:7.0f}  = {itP:.2f} x {amg_iter:.0f}  hypre PCG-AMG iterations, estimated")
print(f"  {total_b:7.0f}  B per cell in all = {total_b * cells / 1e6:.1f} MB per iteration")
print("@@MODEL@@")
print("\n".join(mod))
print()
print(model_text)
PY
)
table="${report%%@@DETAIL@@*}"
detail="${report#*@@DETAIL@@}"; detail="${detail%%@@MODEL@@*}"
model="${report#*@@MODEL@@}"
echo
echo "$table"
echo
echo "--- traffic model: bytes a SIMPLEC iteration must move (freerun) ---"
echo "$detail"
echo "$model"

[ -f "$doc" ] || printf '# Performance\n' > "$doc"
$py - "$doc" "$table" "$model" "$(date -u +%Y-%m-%d)" "$(env -u OMP_NUM_THREADS nproc)" "$n" "$np" "$load0" "$amg_reuse" <<'PY'
import sys, re
doc, table, model, day, cores, n, np_, load0, amg_reuse = sys.argv[1:]
text = open(doc).read()
load = open("/proc/loadavg").read().split()[0]
section = (f"<!-- cavity3d:begin -->\n"
           f"Measured {day} by `bench/cavity3d_vs_openfoam.sh` (N={n}) on this {cores}-core "
           f"machine (load average {load0} at the start, {load} when it finished). 3D lid-driven cavity, unit cube, "
           f"{n}^3 cells from freerun's box generator, exported with `freerun mesh --openfoam` "
           f"and run by both codes from that polyMesh; lid 1 m/s, nu = 0.01 m^2/s (Re = 100), "
           f"steady laminar, linear-upwind convection, SIMPLEC / consistent SIMPLE with U "
           f"relaxation 0.9 and none on p, no non-orthogonal correctors. U: BiCGStab-DILU, relTol "
           f"0.01, in both; p: OpenFOAM GAMG (GaussSeidel smoother, agglomeration kept between "
           f"solves) and freerun hypre BoomerAMG-PCG with one setup per {amg_reuse} solves "
           f"(`amg_reuse: {amg_reuse}`), relTol 0.01. Both stop when the initial (normalised) residuals of "
           f"all U components and of p are below 1e-5. One thread per process; {np_} ranks "
           f"with `mpirun -np {np_} simpleFoam -parallel` and `freerun run --np {np_}`.\n\n"
           f"{table.strip()}\n\n"
           f"### Memory-traffic floor of a SIMPLEC iteration\n\n"
           f"{model.strip()}\n"
           f"<!-- cavity3d:end -->")
pat = re.compile(r"<!-- cavity3d:begin -->.*?<!-- cavity3d:end -->", re.S)
if pat.search(text):
    text = pat.sub(lambda _: section, text)
else:
    text = text.rstrip() + "\n\n## 3D lid-driven cavity: freerun vs simpleFoam\n\n" + section + "\n"
open(doc, "w").write(text)
PY
echo "bench: wrote $doc (work files in $work)"

#!/usr/bin/env bash
# Benchmark: freerun SIMPLEC vs OpenFOAM v1912 simpleFoam (laminar, consistent SIMPLE) on
# OpenFOAM's pitzDaily polyMesh, same convection order (linear upwind), same relaxation
# and the same residual target (initial residuals of U and p below 1e-5). Both are timed
# in this one run on this machine, serial and on NP ranks (OpenFOAM: decomposePar, method
# simple, + mpirun -parallel; freerun: --np NP). Peak memory: /usr/bin/time for serial
# runs, the sum of the ranks' peaks (bench/peakmem.py) on NP ranks. The table replaces the
# pitzDaily section of docs/performance.md.
#   usage: [NP=2] bash bench/pitzdaily_vs_openfoam.sh [build-dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="${1:-$root/build/release}"
work="$(mktemp -d /tmp/freerun-bench-pitzDaily.XXXX)"
np="${NP:-2}"
load0="$(cut -d' ' -f1 /proc/loadavg)"  # the timings mean little on a loaded machine
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tutorial=/usr/share/doc/openfoam-examples/examples/incompressible/simpleFoam/pitzDaily
export WM_PROJECT_DIR=/usr/share/openfoam
[ -d "$tutorial" ] || { echo "bench: $tutorial missing (apt-get install openfoam-examples)"; exit 2; }

# --- OpenFOAM case: the tutorial switched to laminar with nu = 1e-3
cp -r "$tutorial" "$work/of"
cd "$work/of"
sed -i 's/^simulationType.*/simulationType laminar;/' constant/turbulenceProperties
sed -i 's/^nu .*/nu              [0 2 -1 0 0 0 0] 1e-03;/' constant/transportProperties
grep -q "^nu" constant/transportProperties || echo "nu [0 2 -1 0 0 0 0] 1e-03;" >> constant/transportProperties
sed -i '/^functions/,$d' system/controlDict  # no streamlines: k does not exist in a laminar run
sed -i 's/^endTime .*/endTime         5000;/; s/^writeInterval .*/writeInterval   5000;/' system/controlDict
cat > system/fvSchemes <<'FV'
FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linearUpwind grad(U);
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
FV
sed -i 's/p               1e-2;/p               1e-5;/; s/U               1e-3;/U               1e-5;/' system/fvSolution
blockMesh > log.blockMesh 2>&1
/usr/bin/time -v simpleFoam > log.simpleFoam 2> time.simpleFoam
of_iters=$(grep -c "^Time = " log.simpleFoam)
of_time=$(grep "Elapsed (wall clock)" time.simpleFoam | awk '{print $NF}')
of_mem=$(grep "Maximum resident set size" time.simpleFoam | awk '{print $NF}')
of_cells=$(grep -m1 "cells:" log.blockMesh | awk '{print $2}' || true)
# the same on NP ranks
cp -r "$work/of" "$work/ofN"
rm -rf "$work/ofN"/[1-9]*
cd "$work/ofN"
cat > system/decomposeParDict <<DP
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains ${np};
method simple;
simpleCoeffs { n (${np} 1 1); delta 0.001; }
DP
decomposePar > log.decomposePar 2>&1
/usr/bin/python3 "$here/peakmem.py" mem.json simpleFoam 0.05 -- \
  mpirun --allow-run-as-root --oversubscribe -np "$np" simpleFoam -parallel > log.simpleFoam 2>&1
ofN_iters=$(grep -c "^Time = " log.simpleFoam)
read -r ofN_s ofN_mem < <(/usr/bin/python3 -c "import json;d=json.load(open('mem.json'));print(d['wall_s'], d['sum_hwm_kB'])")

# --- freerun on the same polyMesh
cd "$work"
cp "$here/pitzDaily-laminar.yaml" "$work/case.yaml"
/usr/bin/time -v "$build/freerun" run case.yaml --threads 1 --set mesh.path="$work/of" \
  --set output.directory="$work/fr" > log.freerun 2> time.freerun
fr_iters=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/fr/summary.json'))['iterations'])")
fr_status=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/fr/summary.json'))['status'])")
fr_time=$(grep "Elapsed (wall clock)" time.freerun | awk '{print $NF}')
fr_mem=$(grep "Maximum resident set size" time.freerun | awk '{print $NF}')
/usr/bin/python3 "$here/peakmem.py" mem.json freerun 0.05 -- "$build/freerun" run case.yaml \
  --np "$np" --threads 1 --set mesh.path="$work/of" --set output.directory="$work/frN" > log.freerunN 2>&1
frN_iters=$(/usr/bin/python3 -c "import json;print(json.load(open('$work/frN/summary.json'))['iterations'])")
read -r frN_s frN_mem < <(/usr/bin/python3 -c "import json;d=json.load(open('mem.json'));print(d['wall_s'], d['sum_hwm_kB'])")

# --- same answer? cell-by-cell velocity difference (both keep the polyMesh cell order)
cmp=$(/usr/bin/python3 - "$work/of/$of_iters/U" "$work/fr/fields_1.vtu" <<'PY'
import sys, re, math
import vtk
txt = open(sys.argv[1]).read()
body = txt[txt.index("internalField"):]
n = int(re.search(r"List<vector>\s*(\d+)", body).group(1))
vals = re.findall(r"\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)", body)[:n]
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(sys.argv[2]); r.Update()
U = r.GetOutput().GetCellData().GetArray("U")
d = [math.dist([float(a) for a in vals[i]], U.GetTuple3(i)) for i in range(n)]
print(f"{max(d)/10:.4f} {math.sqrt(sum(x*x for x in d)/n)/10:.5f}")
PY
)
du_max=${cmp% *}; du_rms=${cmp#* }

secs() { echo "$1" | awk -F: '{ if (NF==3) print $1*3600+$2*60+$3; else if (NF==2) print $1*60+$2; else print $1 }'; }
of_s=$(secs "$of_time"); fr_s=$(secs "$fr_time")
cd "$work"
table=$(/usr/bin/python3 - "$of_iters" "$of_s" "$of_mem" "$fr_iters" "$fr_s" "$fr_mem" "$fr_status" "$du_max" "$du_rms" "$ofN_iters" "$ofN_s" "$ofN_mem" "$frN_iters" "$frN_s" "$frN_mem" "$np" <<'PY'
import sys
oi, os_, om, fi, fs, fm, st, dmax, drms, oiN, osN, omN, fiN, fsN, fmN, np_ = sys.argv[1:]
oi, fi, oiN, fiN = int(oi), int(fi), int(oiN), int(fiN)
os_, fs, osN, fsN = float(os_), float(fs), float(osN), float(fsN)
om, fm, omN, fmN = int(om), int(fm), int(omN), int(fmN)
cells = 12225
print(f"| | OpenFOAM, 1 rank | freerun, 1 rank | ratio | OpenFOAM, {np_} ranks | freerun, {np_} ranks | ratio |")
print("|---|---|---|---|---|---|---|")
print(f"| iterations to 1e-5 | {oi} | {fi} ({st}) | {fi/oi:.2f} | {oiN} | {fiN} | {fiN/oiN:.2f} |")
print(f"| time to converge (s) | {os_:.2f} | {fs:.2f} | {fs/os_:.2f} | {osN:.2f} | {fsN:.2f} | {fsN/osN:.2f} |")
print(f"| time per iteration (ms) | {1000*os_/oi:.2f} | {1000*fs/fi:.2f} | {(fs/fi)/(os_/oi):.2f} | {1000*osN/oiN:.2f} | {1000*fsN/fiN:.2f} | {(fsN/fiN)/(osN/oiN):.2f} |")
print(f"| peak memory (MB) | {om/1024:.1f} | {fm/1024:.1f} | {fm/om:.2f} | {omN/1024:.1f} | {fmN/1024:.1f} | {fmN/omN:.2f} |")
print(f"| peak memory per cell (kB) | {om/cells:.2f} | {fm/cells:.2f} | | {omN/cells:.2f} | {fmN/cells:.2f} | |")
print()
print(f"Times are whole runs (start-up and output included). On {np_} ranks peak memory is the sum "
      f"of the ranks' peaks; OpenFOAM's {np_}-rank time leaves out decomposePar, freerun's includes "
      f"its partitioning.")
print(f"Same answer: the converged velocity fields differ by at most {dmax} and by {drms} rms "
      f"(cell by cell, relative to the 10 m/s inlet speed).")
PY
)
echo "$table"
doc="$root/docs/performance.md"
[ -f "$doc" ] || printf '# Performance\n\n' > "$doc"
/usr/bin/python3 - "$doc" "$table" "$(date -u +%Y-%m-%d)" "$(env -u OMP_NUM_THREADS nproc)" \
    "$load0" "$(cut -d' ' -f1 /proc/loadavg)" <<'PY'
import sys, re
doc, table, day, cores, load0, load1 = sys.argv[1:]
text = open(doc).read()
section = (f"<!-- bench:pitzDaily-laminar begin -->\n"
           f"Measured {day} by `bench/pitzdaily_vs_openfoam.sh` on this {cores}-core machine (load average {load0} at "
           f"the start, {load1} at the end), one core per process. Laminar pitzDaily (12225 cells, OpenFOAM's blockMesh), linear-upwind "
           f"convection, SIMPLEC/consistent SIMPLE with U relaxation 0.9, both stopped when the "
           f"initial residuals of U and p fall below 1e-5. OpenFOAM uses the tutorial's GAMG for p "
           f"(relTol 0.1) and symGaussSeidel for U; freerun uses hypre BoomerAMG-PCG for p (relTol 0.01, one setup per 10 solves) and "
           f"DILU-BiCGStab for U. Peak memory is the whole process (maximum resident set size).\n\n"
           f"{table}\n<!-- bench:pitzDaily-laminar end -->")
pat = re.compile(r"<!-- bench:pitzDaily-laminar begin -->.*?<!-- bench:pitzDaily-laminar end -->", re.S)
text = pat.sub(section, text) if pat.search(text) else text.rstrip() + "\n\n## Laminar pitzDaily: freerun vs simpleFoam\n\n" + section + "\n"
open(doc, "w").write(text)
PY
echo "bench: wrote $doc (work files in $work)"

# Shared by the bench scripts (sourced): the machine's parallel capacity and the OpenFOAM
# side of the 3D lid-driven cavity.

# What the machine gives two processes at a time (a shared VM may give less than 2 cores):
# a CPU-bound loop alone and as two copies at once; capacity = 2 t(alone) / t(two at once).
# It bounds the speed-up of any 2-thread or 2-rank run.
capacity() {
  /usr/bin/python3 - <<'PY'
import subprocess, sys, time
loop = "s=0\nfor i in range(20_000_000): s+=i"
def run(n):
    t = time.monotonic()
    ps = [subprocess.Popen([sys.executable, "-c", loop]) for _ in range(n)]
    for p in ps: p.wait()
    return time.monotonic() - t
one = min(run(1) for _ in range(2))
two = min(run(2) for _ in range(2))
print(f"{2 * one / two:.2f}")
PY
}

# The OpenFOAM case WORK/of of the cavity: the polyMesh of the box deck WORK/mesh.yaml,
# exported by $exe (`freerun mesh --openfoam`), and the fields of openfoam_cavity_fields.
openfoam_cavity_case() {
  "$exe" mesh "$1/mesh.yaml" --openfoam "$1/of" --set output.directory="$1/mesh" > "$1/log.mesh" 2>&1
  openfoam_cavity_fields "$1/of"
}

# The constant/ and 0/ files of the cavity in the OpenFOAM case DIR (its polyMesh from
# `freerun mesh --openfoam`): nu = 0.01 m^2/s, laminar, at rest, the lid at 1 m/s along x.
openfoam_cavity_fields() {
  local of=$1
  local head='FoamFile { version 2.0; format ascii; class dictionary; object'
  mkdir -p "$of/0" "$of/system" "$of/constant"
  cat > "$of/constant/transportProperties" <<EOF
$head transportProperties; }
transportModel Newtonian;
nu [0 2 -1 0 0 0 0] 0.01;
EOF
  cat > "$of/constant/turbulenceProperties" <<EOF
$head turbulenceProperties; }
simulationType laminar;
EOF
  cat > "$of/0/U" <<'EOF'
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    lid   { type fixedValue; value uniform (1 0 0); }
    walls { type noSlip; }
}
EOF
  cat > "$of/0/p" <<'EOF'
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    lid   { type zeroGradient; }
    walls { type zeroGradient; }
}
EOF
}

# The environment of a side-by-side run with OpenFOAM (SOLVER: its solver binary): one
# thread per process (serial is one core, NP ranks are NP cores), mpirun as root (CI and
# these machines run as root, also for the mpirun freerun starts), and the tools present.
# Makes $exe absolute (the runs change directory) and builds it if FREERUN did not name it
# and it is missing.
openfoam_side_by_side_setup() {
  local solver=$1
  [[ "$exe" == */* ]] && exe="$(realpath -m "$exe")"
  export WM_PROJECT_DIR=/usr/share/openfoam
  export OMP_NUM_THREADS=1
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_rmaps_base_oversubscribe=1
  local t
  for t in "$solver" decomposePar reconstructPar mpirun; do
    command -v "$t" > /dev/null || { echo "bench: $t missing (apt-get install openfoam openmpi-bin)"; exit 2; }
  done
  if [ ! -x "$exe" ]; then
    if [ -n "${FREERUN:-}" ]; then echo "bench: FREERUN=$exe is not an executable"; exit 2; fi
    echo "bench: $exe missing, building it (cmake --preset release)"
    (cd "$root" && cmake --preset release > /dev/null && cmake --build --preset release --target freerun)
  fi
}

# system/fvSchemes of the cavity in the OpenFOAM case DIR with the time scheme DDT
# (steadyState or Euler). leastSquares (weights 1/|d|^2) is freerun's convection_gradient;
# freerun's unweighted least squares for grad p has no OpenFOAM twin (they differ in the
# wall cells only here). The mesh is orthogonal, so the corrected Laplacians have no
# correction in either code. freerun's convection is the unbounded Gauss form (no div(phi)
# U term).
openfoam_cavity_schemes() {
  local head='FoamFile { version 2.0; format ascii; class dictionary; object'
  cat > "$1/system/fvSchemes" <<EOF
$head fvSchemes; }
ddtSchemes { default $2; }
gradSchemes { default leastSquares; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U);
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOF
}

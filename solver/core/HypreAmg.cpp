#include "HypreAmg.hpp"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace freerun::core {

namespace {} // namespace

// A BoomerAMG setup kept for later solves, with the matrix it was built on (its finest
// level refers to it). Never destroyed at exit: hypre objects may not outlive MPI.
struct AmgHierarchy {
    const Mesh* mesh = nullptr;
    HYPRE_IJMatrix A = nullptr;
    HYPRE_Solver amg = nullptr;
    int uses = 0;
    void reset() {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (A) HYPRE_IJMatrixDestroy(A);
        amg = nullptr;
        A = nullptr;
        uses = 0;
    }
    ~AmgHierarchy() { reset(); }
};

std::shared_ptr<AmgHierarchy> makeAmgHierarchy() {
    return std::make_shared<AmgHierarchy>();
}

namespace {

// The preconditioner "setup" of a solve that reuses a kept hierarchy: nothing to do.
HYPRE_Int keptSetup(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) {
    return 0;
}

// hypre objects for one solve; destroyed in reverse order.
struct HypreSystem {
    HYPRE_IJMatrix A = nullptr;
    HYPRE_IJVector b = nullptr, x = nullptr;
    ~HypreSystem() {
        if (x) HYPRE_IJVectorDestroy(x);
        if (b) HYPRE_IJVectorDestroy(b);
        if (A) HYPRE_IJMatrixDestroy(A);
    }
};

// The LDU matrix as CSR rows of this rank: the diagonal first, then the face couplings.
// Rows are numbered contiguously by rank (rank r owns [first_r, first_r + nCells_r)); a
// ghost's column is its owner's row number, fetched through the halo.
struct RowNumbering {
    HYPRE_BigInt first = 0, last = -1;
    std::vector<HYPRE_BigInt> rows; ///< owned rows
    std::vector<HYPRE_BigInt> cols; ///< per local cell, owned and ghost
};

RowNumbering numberRows(const Mesh& m) {
    RowNumbering rn;
    long long n = m.nCells, before = 0;
    if (m.comm.parallel()) MPI_Exscan(&n, &before, 1, MPI_LONG_LONG, MPI_SUM, m.comm.comm());
    if (m.comm.rank() == 0) before = 0;
    rn.first = static_cast<HYPRE_BigInt>(before);
    rn.last = rn.first + static_cast<HYPRE_BigInt>(n) - 1;
    std::vector<double> id(static_cast<std::size_t>(m.nCellsWithGhosts()));
    for (Label c = 0; c < m.nCells; ++c) id[c] = static_cast<double>(rn.first + c);
    m.halo.exchange(id); // exact: row numbers are far below 2^53
    rn.cols.assign(id.begin(), id.end());
    rn.rows.assign(rn.cols.begin(), rn.cols.begin() + m.nCells);
    return rn;
}

// The rows go to hypre in blocks, each the diagonal first and then the cell's internal
// faces in increasing face id (Mesh::cellFaces). With the row sizes split into the
// diagonal block (owned columns) and the off-rank part, hypre writes the rows straight
// into its CSR arrays instead of into per-row buffers it copies at assembly: the pressure
// matrix is held once, not three times, at the peak of a solve.
void assemble(const LduMatrix& L, HypreSystem& sys, const std::vector<double>& rhs,
              const RowNumbering& rn) {
    const Mesh& m = L.mesh();
    const MPI_Comm comm = m.comm.comm();
    const Label n = m.nCells, ni = m.nInternalFaces();
    std::vector<HYPRE_Int> diagSize(static_cast<std::size_t>(n), 1),
        offdSize(static_cast<std::size_t>(n), 0);
    for (Label f = 0; f < ni; ++f) {
        const Label nb = m.neighbour[f];
        if (nb < n) {
            ++diagSize[m.owner[f]];
            ++diagSize[nb];
        } else {
            ++offdSize[m.owner[f]];
        }
    }
    HYPRE_IJMatrixCreate(comm, rn.first, rn.last, rn.first, rn.last, &sys.A);
    HYPRE_IJMatrixSetObjectType(sys.A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetDiagOffdSizes(sys.A, diagSize.data(), offdSize.data());
    HYPRE_IJMatrixInitialize(sys.A);
    constexpr Label block = 4096;
    std::vector<HYPRE_Int> rowSize;
    std::vector<HYPRE_BigInt> cols;
    std::vector<double> vals;
    for (Label r0 = 0; r0 < n; r0 += block) {
        const Label r1 = std::min(n, r0 + block);
        rowSize.clear();
        cols.clear();
        vals.clear();
        for (Label r = r0; r < r1; ++r) {
            rowSize.push_back(diagSize[r] + offdSize[r]);
            cols.push_back(rn.cols[r]);
            vals.push_back(L.diag[r]);
            for (const Label f : m.cellFaceRange(r)) {
                if (f >= ni) break; // a cell's internal faces come before its boundary faces
                const bool owned = m.owner[f] == r;
                cols.push_back(rn.cols[owned ? m.neighbour[f] : m.owner[f]]);
                vals.push_back(owned ? L.upper[f] : L.lower[f]);
            }
        }
        HYPRE_IJMatrixSetValues(sys.A, static_cast<HYPRE_Int>(r1 - r0), rowSize.data(),
                                rn.rows.data() + r0, cols.data(), vals.data());
    }
    HYPRE_IJMatrixAssemble(sys.A);

    const std::vector<double> zero(static_cast<std::size_t>(n), 0.0);
    for (auto [vec, values] : {std::pair{&sys.b, &rhs}, std::pair{&sys.x, &zero}}) {
        HYPRE_IJVectorCreate(comm, rn.first, rn.last, vec);
        HYPRE_IJVectorSetObjectType(*vec, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(*vec);
        HYPRE_IJVectorSetValues(*vec, static_cast<HYPRE_Int>(n), rn.rows.data(), values->data());
        HYPRE_IJVectorAssemble(*vec);
    }
}

// BoomerAMG as a preconditioner: one V-cycle, HMIS coarsening with extended+i
// interpolation (truncated to 4 entries) and hybrid symmetric Gauss-Seidel smoothing, the
// settings hypre's documentation recommends for 3D scalar elliptic problems.
HYPRE_Solver makeAmg(bool threeD) {
    HYPRE_Solver amg;
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10); // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);   // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetAggNumLevels(amg, 1); // aggressive coarsening on the first level
    HYPRE_BoomerAMGSetStrongThreshold(amg, threeD ? 0.5 : 0.25);
    HYPRE_BoomerAMGSetRelaxType(amg, 6); // hybrid symmetric Gauss-Seidel
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    return amg;
}

} // namespace

SolverStats solveHypreAmg(const LduMatrix& A, std::vector<double>& x, const std::vector<double>& b,
                          const SolverSettings& s) {
    mesh::ensureMpi();
    const Mesh& m = A.mesh();
    const MPI_Comm comm = m.comm.comm();
    const auto n = static_cast<std::size_t>(m.nCells);
    x.resize(static_cast<std::size_t>(m.nCellsWithGhosts()));
    SolverStats st;
    std::vector<double> Ax(n), r(n);
    m.halo.exchange(x);
    A.multiply(x, Ax);
    for (std::size_t c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    const double norm = residualNorm(A, x, b, Ax);
    st.initialResidual = st.finalResidual = sumMag(m, r) / norm;
    if (st.initialResidual < s.tolerance) {
        st.converged = true;
        return st;
    }
    // Solve for the correction A dx = r with dx0 = 0, so hypre's relative tolerance is
    // relative to the initial residual; the absolute one bounds the normalised residual
    // (sum |r| <= sqrt(n) |r|_2).
    HypreSystem sys;
    const RowNumbering rn = numberRows(m);
    assemble(A, sys, r, rn);
    HYPRE_ParCSRMatrix parA;
    HYPRE_ParVector parB, parX;
    HYPRE_IJMatrixGetObject(sys.A, reinterpret_cast<void**>(&parA));
    HYPRE_IJVectorGetObject(sys.b, reinterpret_cast<void**>(&parB));
    HYPRE_IJVectorGetObject(sys.x, reinterpret_cast<void**>(&parX));
    if (s.solver != "cg" && s.solver != "bicgstab")
        throw SolverError("preconditioner amg works with solver cg or bicgstab, not '" + s.solver +
                          "'");
    // a kept setup (amgReuse > 1) serves until it has served amgReuse solves; the decision is
    // the same on every rank (the counter is)
    AmgHierarchy* kept = s.amgReuse > 1 ? s.amgCache.get() : nullptr;
    const bool reuse = kept && kept->amg && kept->mesh == &m && kept->uses < s.amgReuse;
    HYPRE_Solver amg = nullptr;
    if (reuse) {
        amg = kept->amg;
    } else {
        if (kept) kept->reset();
        amg = makeAmg(A.mesh().dimension == 3);
    }
    const auto setup = reuse ? reinterpret_cast<HYPRE_PtrToSolverFcn>(keptSetup)
                             : reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup);
    const auto apply = reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve);
    HYPRE_Solver krylov;
    const double nGlobal = static_cast<double>(m.comm.sum(static_cast<std::int64_t>(n)));
    const double atol = s.tolerance * norm / std::sqrt(nGlobal);
    HYPRE_Int iterations = 0;
    if (s.solver == "cg") {
        HYPRE_ParCSRPCGCreate(comm, &krylov);
        HYPRE_PCGSetMaxIter(krylov, s.maxIterations);
        HYPRE_PCGSetTol(krylov, s.relativeTolerance);
        HYPRE_PCGSetAbsoluteTol(krylov, atol);
        HYPRE_PCGSetTwoNorm(krylov, 1);
        HYPRE_PCGSetPrecond(krylov, apply, setup, amg);
        HYPRE_ParCSRPCGSetup(krylov, parA, parB, parX);
        HYPRE_ParCSRPCGSolve(krylov, parA, parB, parX);
        HYPRE_PCGGetNumIterations(krylov, &iterations);
        HYPRE_ParCSRPCGDestroy(krylov);
    } else {
        HYPRE_ParCSRBiCGSTABCreate(comm, &krylov);
        HYPRE_BiCGSTABSetMaxIter(krylov, s.maxIterations);
        HYPRE_BiCGSTABSetTol(krylov, s.relativeTolerance);
        HYPRE_BiCGSTABSetAbsoluteTol(krylov, atol);
        HYPRE_BiCGSTABSetPrecond(krylov, apply, setup, amg);
        HYPRE_ParCSRBiCGSTABSetup(krylov, parA, parB, parX);
        HYPRE_ParCSRBiCGSTABSolve(krylov, parA, parB, parX);
        HYPRE_BiCGSTABGetNumIterations(krylov, &iterations);
        HYPRE_ParCSRBiCGSTABDestroy(krylov);
    }
    if (kept) {
        if (!reuse) { // keep the new setup and the matrix its finest level refers to
            kept->mesh = &m;
            kept->amg = amg;
            kept->A = sys.A;
            sys.A = nullptr;
        }
        ++kept->uses;
    } else {
        HYPRE_BoomerAMGDestroy(amg);
    }
    HYPRE_ClearAllErrors(); // a non-converged Krylov solve is reported by our own residual

    std::vector<double> dx(n);
    HYPRE_IJVectorGetValues(sys.x, static_cast<HYPRE_Int>(n), rn.rows.data(), dx.data());
    Label bad = -1;
    for (std::size_t c = 0; c < n && bad < 0; ++c)
        if (!std::isfinite(dx[c])) bad = static_cast<Label>(c);
    raiseIfAny(m, bad, "AMG solver produced a non-finite value");
    for (std::size_t c = 0; c < n; ++c) x[c] += dx[c];
    m.halo.exchange(x);
    A.multiply(x, Ax);
    for (std::size_t c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    st.finalResidual = sumMag(m, r) / norm;
    st.iterations = static_cast<int>(iterations);
    st.converged = st.finalResidual < s.tolerance ||
                   st.finalResidual <= s.relativeTolerance * st.initialResidual * 1.000001;
    return st;
}

} // namespace freerun::core

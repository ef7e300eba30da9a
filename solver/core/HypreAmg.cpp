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

// An assembled hypre copy of an LDU matrix, with the values it was assembled from, so that a
// solve of the same matrix (the pressure correctors and non-orthogonal passes of a time step
// share one) takes it as it is.
struct KeptMatrix {
    HYPRE_IJMatrix A = nullptr;
    std::vector<double> values; ///< diag, upper, lower

    bool holds(const LduMatrix& L) const {
        if (!A || values.size() != L.diag.size() + L.upper.size() + L.lower.size()) return false;
        const double* v = values.data();
        for (const auto* part : {&L.diag, &L.upper, &L.lower}) {
            if (!std::equal(part->begin(), part->end(), v)) return false;
            v += part->size();
        }
        return true;
    }
    void keep(HYPRE_IJMatrix ij, const LduMatrix& L) {
        reset();
        A = ij;
        values.clear();
        values.reserve(L.diag.size() + L.upper.size() + L.lower.size());
        for (const auto* part : {&L.diag, &L.upper, &L.lower})
            values.insert(values.end(), part->begin(), part->end());
    }
    void reset() {
        if (A) HYPRE_IJMatrixDestroy(A);
        A = nullptr;
        values.clear();
    }
};

// A BoomerAMG setup kept for later solves, with the matrix it was built on (its finest
// level refers to it), and the matrix of the last solve. Never destroyed at exit: hypre
// objects may not outlive MPI.
struct AmgHierarchy {
    const Mesh* mesh = nullptr;
    HYPRE_Solver amg = nullptr;
    KeptMatrix setupMatrix, lastMatrix;
    int uses = 0;
    void reset() {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        amg = nullptr;
        setupMatrix.reset();
        lastMatrix.reset();
        uses = 0;
        mesh = nullptr;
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

// hypre vectors for one solve
struct HypreVectors {
    HYPRE_IJVector b = nullptr, x = nullptr;
    ~HypreVectors() {
        if (x) HYPRE_IJVectorDestroy(x);
        if (b) HYPRE_IJVectorDestroy(b);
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
HYPRE_IJMatrix assemble(const LduMatrix& L, const RowNumbering& rn) {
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
    HYPRE_IJMatrix A;
    HYPRE_IJMatrixCreate(comm, rn.first, rn.last, rn.first, rn.last, &A);
    HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetDiagOffdSizes(A, diagSize.data(), offdSize.data());
    HYPRE_IJMatrixInitialize(A);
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
        HYPRE_IJMatrixSetValues(A, static_cast<HYPRE_Int>(r1 - r0), rowSize.data(),
                                rn.rows.data() + r0, cols.data(), vals.data());
    }
    HYPRE_IJMatrixAssemble(A);
    return A;
}

void assemble(const Mesh& m, HypreVectors& v, const std::vector<double>& rhs,
              const RowNumbering& rn) {
    const MPI_Comm comm = m.comm.comm();
    const Label n = m.nCells;
    const std::vector<double> zero(static_cast<std::size_t>(n), 0.0);
    for (auto [vec, values] : {std::pair{&v.b, &rhs}, std::pair{&v.x, &zero}}) {
        HYPRE_IJVectorCreate(comm, rn.first, rn.last, vec);
        HYPRE_IJVectorSetObjectType(*vec, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(*vec);
        HYPRE_IJVectorSetValues(*vec, static_cast<HYPRE_Int>(n), rn.rows.data(), values->data());
        HYPRE_IJVectorAssemble(*vec);
    }
}

// BoomerAMG as a preconditioner: one V-cycle, HMIS coarsening with extended+i
// interpolation (truncated to 4 entries), the settings hypre's documentation recommends
// for 3D scalar elliptic problems, smoothed by hybrid Gauss-Seidel forward on the way down
// and backward on the way up: the V-cycle stays symmetric (a preconditioner for CG) with
// half the sweeps of symmetric Gauss-Seidel on both sides. Measured on the 60^3 cavity: 4.68
// instead of 4.00 PCG iterations per solve, 6-8 % less time per SIMPLEC iteration; on the
// Re 100 cylinder 7 % less time per step.
HYPRE_Solver makeAmg(bool threeD) {
    HYPRE_Solver amg;
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10); // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);   // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetAggNumLevels(amg, 1); // aggressive coarsening on the first level
    HYPRE_BoomerAMGSetStrongThreshold(amg, threeD ? 0.5 : 0.25);
    HYPRE_BoomerAMGSetRelaxType(amg, 6);         // hybrid symmetric Gauss-Seidel (coarsest)
    HYPRE_BoomerAMGSetCycleRelaxType(amg, 3, 1); // down: hybrid Gauss-Seidel forward
    HYPRE_BoomerAMGSetCycleRelaxType(amg, 4, 2); // up: hybrid Gauss-Seidel backward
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
    if (s.solver != "cg" && s.solver != "bicgstab")
        throw SolverError("preconditioner amg works with solver cg or bicgstab, not '" + s.solver +
                          "'");
    const RowNumbering rn = numberRows(m);
    HypreVectors v;
    assemble(m, v, r, rn);
    // A kept setup serves until it has served amgReuse solves, and always for the matrix it
    // was built on (a setup on the same values would be the same). The hypre matrix of the
    // last solve is kept too: the pressure correctors and non-orthogonal passes of a time
    // step solve one matrix several times. All decisions are the same on every rank: the
    // counter is, and a matrix is the same only if it is on every rank.
    AmgHierarchy* kept = s.amgCache.get();
    auto everywhere = [&](bool b) { return !m.comm.any(!b); };
    if (kept && kept->mesh != &m) kept->reset();
    const bool sameAsSetup = kept && everywhere(kept->setupMatrix.holds(A));
    const bool reuse = kept && kept->amg && (sameAsSetup || kept->uses < s.amgReuse);
    HYPRE_IJMatrix ij = nullptr, own = nullptr; // own: assembled here, not kept
    if (sameAsSetup) {
        ij = kept->setupMatrix.A;
    } else if (kept && everywhere(kept->lastMatrix.holds(A))) {
        ij = kept->lastMatrix.A;
    } else {
        ij = assemble(A, rn);
        if (kept)
            kept->lastMatrix.keep(ij, A);
        else
            own = ij;
    }
    HYPRE_Solver amg = nullptr;
    if (reuse) {
        amg = kept->amg;
    } else {
        if (kept && kept->amg) { // the old setup and its matrix go before the new one is built
            HYPRE_BoomerAMGDestroy(kept->amg);
            kept->amg = nullptr;
            kept->setupMatrix.reset();
        }
        amg = makeAmg(A.mesh().dimension == 3);
    }
    HYPRE_ParCSRMatrix parA;
    HYPRE_ParVector parB, parX;
    HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&parA));
    HYPRE_IJVectorGetObject(v.b, reinterpret_cast<void**>(&parB));
    HYPRE_IJVectorGetObject(v.x, reinterpret_cast<void**>(&parX));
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
            kept->uses = 0;
            if (ij == kept->lastMatrix.A) std::swap(kept->setupMatrix, kept->lastMatrix);
            kept->lastMatrix.reset();
        }
        ++kept->uses;
    } else {
        HYPRE_BoomerAMGDestroy(amg);
    }
    if (own) HYPRE_IJMatrixDestroy(own);
    HYPRE_ClearAllErrors(); // a non-converged Krylov solve is reported by our own residual

    std::vector<double> dx(n);
    HYPRE_IJVectorGetValues(v.x, static_cast<HYPRE_Int>(n), rn.rows.data(), dx.data());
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

#include "HypreAmg.hpp"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <numeric>

namespace freerun::core {

void ensureMpi() {
    int started = 0;
    MPI_Initialized(&started);
    if (started) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit([] {
        int finished = 0;
        MPI_Finalized(&finished);
        if (!finished) MPI_Finalize();
    });
}

namespace {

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

// The LDU matrix as CSR rows: the diagonal first, then the face couplings.
void assemble(const LduMatrix& L, HypreSystem& sys, const std::vector<double>& rhs) {
    const Mesh& m = L.mesh();
    const HYPRE_BigInt n = static_cast<HYPRE_BigInt>(L.diag.size());
    std::vector<HYPRE_Int> rowSize(static_cast<std::size_t>(n), 1);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        ++rowSize[m.owner[f]];
        ++rowSize[m.neighbour[f]];
    }
    std::vector<HYPRE_Int> start(static_cast<std::size_t>(n) + 1, 0);
    for (HYPRE_BigInt r = 0; r < n; ++r) start[r + 1] = start[r] + rowSize[r];
    std::vector<HYPRE_BigInt> cols(static_cast<std::size_t>(start[n]));
    std::vector<double> vals(cols.size());
    std::vector<HYPRE_Int> fill(start.begin(), start.end() - 1);
    for (HYPRE_BigInt r = 0; r < n; ++r) {
        cols[fill[r]] = r;
        vals[fill[r]++] = L.diag[r];
    }
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], nb = m.neighbour[f];
        cols[fill[o]] = nb;
        vals[fill[o]++] = L.upper[f];
        cols[fill[nb]] = o;
        vals[fill[nb]++] = L.lower[f];
    }
    std::vector<HYPRE_BigInt> rows(static_cast<std::size_t>(n));
    std::iota(rows.begin(), rows.end(), 0);

    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &sys.A);
    HYPRE_IJMatrixSetObjectType(sys.A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(sys.A, rowSize.data());
    HYPRE_IJMatrixInitialize(sys.A);
    HYPRE_IJMatrixSetValues(sys.A, static_cast<HYPRE_Int>(n), rowSize.data(), rows.data(),
                            cols.data(), vals.data());
    HYPRE_IJMatrixAssemble(sys.A);

    const std::vector<double> zero(static_cast<std::size_t>(n), 0.0);
    for (auto [vec, values] : {std::pair{&sys.b, &rhs}, std::pair{&sys.x, &zero}}) {
        HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, vec);
        HYPRE_IJVectorSetObjectType(*vec, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(*vec);
        HYPRE_IJVectorSetValues(*vec, static_cast<HYPRE_Int>(n), rows.data(), values->data());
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
    ensureMpi();
    const std::size_t n = x.size();
    SolverStats st;
    std::vector<double> Ax(n), r(n);
    A.multiply(x, Ax);
    for (std::size_t c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    const double norm = residualNorm(A, x, b, Ax);
    st.initialResidual = st.finalResidual = sumMag(r) / norm;
    if (n == 0 || st.initialResidual < s.tolerance) {
        st.converged = true;
        return st;
    }
    // Solve for the correction A dx = r with dx0 = 0, so hypre's relative tolerance is
    // relative to the initial residual; the absolute one bounds the normalised residual
    // (sum |r| <= sqrt(n) |r|_2).
    HypreSystem sys;
    assemble(A, sys, r);
    HYPRE_ParCSRMatrix parA;
    HYPRE_ParVector parB, parX;
    HYPRE_IJMatrixGetObject(sys.A, reinterpret_cast<void**>(&parA));
    HYPRE_IJVectorGetObject(sys.b, reinterpret_cast<void**>(&parB));
    HYPRE_IJVectorGetObject(sys.x, reinterpret_cast<void**>(&parX));
    const bool threeD = A.mesh().dimension == 3;
    HYPRE_Solver amg = makeAmg(threeD);
    HYPRE_Solver krylov;
    const double atol = s.tolerance * norm / std::sqrt(static_cast<double>(n));
    HYPRE_Int iterations = 0;
    if (s.solver == "cg") {
        HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &krylov);
        HYPRE_PCGSetMaxIter(krylov, s.maxIterations);
        HYPRE_PCGSetTol(krylov, s.relativeTolerance);
        HYPRE_PCGSetAbsoluteTol(krylov, atol);
        HYPRE_PCGSetTwoNorm(krylov, 1);
        HYPRE_PCGSetPrecond(krylov, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                            reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
        HYPRE_ParCSRPCGSetup(krylov, parA, parB, parX);
        HYPRE_ParCSRPCGSolve(krylov, parA, parB, parX);
        HYPRE_PCGGetNumIterations(krylov, &iterations);
        HYPRE_ParCSRPCGDestroy(krylov);
    } else if (s.solver == "bicgstab") {
        HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_WORLD, &krylov);
        HYPRE_BiCGSTABSetMaxIter(krylov, s.maxIterations);
        HYPRE_BiCGSTABSetTol(krylov, s.relativeTolerance);
        HYPRE_BiCGSTABSetAbsoluteTol(krylov, atol);
        HYPRE_BiCGSTABSetPrecond(krylov,
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
        HYPRE_ParCSRBiCGSTABSetup(krylov, parA, parB, parX);
        HYPRE_ParCSRBiCGSTABSolve(krylov, parA, parB, parX);
        HYPRE_BiCGSTABGetNumIterations(krylov, &iterations);
        HYPRE_ParCSRBiCGSTABDestroy(krylov);
    } else {
        HYPRE_BoomerAMGDestroy(amg);
        throw SolverError("preconditioner amg works with solver cg or bicgstab, not '" + s.solver +
                          "'");
    }
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_ClearAllErrors(); // a non-converged Krylov solve is reported by our own residual

    std::vector<HYPRE_BigInt> rows(n);
    std::iota(rows.begin(), rows.end(), 0);
    std::vector<double> dx(n);
    HYPRE_IJVectorGetValues(sys.x, static_cast<HYPRE_Int>(n), rows.data(), dx.data());
    for (std::size_t c = 0; c < n; ++c) {
        if (!std::isfinite(dx[c]))
            throw SolverError("AMG solver produced a non-finite value", static_cast<Label>(c));
        x[c] += dx[c];
    }
    A.multiply(x, Ax);
    for (std::size_t c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    st.finalResidual = sumMag(r) / norm;
    st.iterations = static_cast<int>(iterations);
    st.converged = st.finalResidual < s.tolerance ||
                   st.finalResidual <= s.relativeTolerance * st.initialResidual * 1.000001;
    return st;
}

} // namespace freerun::core

// Linear solvers (solver/core/LinearSolver): every solver/preconditioner pair on a 2D
// Poisson problem, BiCGStab on an asymmetric convection-diffusion matrix, and the errors
// for bad names and zero diagonals.

#include "mesh/generators/BoxMesh.hpp"
#include "solver/core/LinearSolver.hpp"
#include "solver/core/Operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace freerun;
using namespace freerun::core;

namespace {

mesh::Mesh square(int n) {
    mesh::BoxSpec s;
    s.cells = {n, n, 1};
    s.twoD = true;
    return mesh::makeBox(s);
}

double exactPoisson(const Vec3& p) {
    const double pi = std::numbers::pi;
    return std::sin(pi * p.x()) * std::sin(pi * p.y()) + p.x() + 2 * p.y();
}

/// -laplacian(T) = 2 pi^2 sin(pi x) sin(pi y) with T exact on the four sides, negated so
/// the matrix is symmetric positive definite.
struct Poisson {
    mesh::Mesh m = square(64);
    ScalarField T{"T", m};
    FvMatrix<double> M{m};
    Poisson() {
        for (std::size_t p = 0; p < m.patches.size(); ++p) {
            if (T.patches[p].kind == BcKind::empty) continue;
            T.patches[p].kind = BcKind::fixedValue;
            const auto& pa = m.patches[p];
            for (Label i = 0; i < pa.size; ++i)
                T.patches[p].value[i] = exactPoisson(m.Cf[pa.start + i]);
        }
        T.correctBoundary();
        const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 1.0);
        M = fvm::laplacian(gamma, T, std::vector<Vec3>{});
        const double pi = std::numbers::pi;
        std::vector<double> f(static_cast<std::size_t>(m.nCells));
        for (Label c = 0; c < m.nCells; ++c)
            f[c] = -2 * pi * pi * std::sin(pi * m.C[c].x()) * std::sin(pi * m.C[c].y());
        M.addVolumeSource(f); // laplacian(T) == f
        M *= -1.0;
    }
};

/// Normalised residual |b - A x|_1 / norm, with norm from the initial guess x0 (as solve).
double normalisedResidual(const LduMatrix& A, const std::vector<double>& x,
                          const std::vector<double>& b, const std::vector<double>& x0) {
    std::vector<double> Ax0, Ax;
    A.multiply(x0, Ax0);
    A.multiply(x, Ax);
    double r = 0;
    for (std::size_t c = 0; c < x.size(); ++c) r += std::abs(b[c] - Ax[c]);
    return r / residualNorm(A, x0, b, Ax0);
}

SolverSettings settings(const std::string& solver, const std::string& pc, double tol, double relTol,
                        int maxIt) {
    SolverSettings s;
    s.solver = solver;
    s.preconditioner = pc;
    s.tolerance = tol;
    s.relativeTolerance = relTol;
    s.maxIterations = maxIt;
    return s;
}

/// Upwind convection by the uniform stream (1, 0.5) with diffusivity 0.01 m^2/s: an
/// asymmetric matrix (cell Peclet number 2.1 on 48^2 cells of the unit square).
FvMatrix<double> convectionDiffusion(const ScalarField& T) {
    const Mesh& m = T.mesh();
    VectorField U("U", m, Vec3(1.0, 0.5, 0.0));
    for (std::size_t p = 0; p < m.patches.size(); ++p)
        if (U.patches[p].kind != BcKind::empty) U.setPatch(p, BcKind::fixedValue, U.cells[0]);
    U.correctBoundary();
    const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 0.01);
    return fvm::div(fvc::flux(U), T, ConvectionScheme::upwind, std::vector<Vec3>{}) -
           fvm::laplacian(gamma, T, std::vector<Vec3>{});
}

} // namespace

TEST(LinearSolvers, EveryPairSolvesPoissonToTheRequestedTolerance) {
    Poisson P;
    ASSERT_TRUE(P.M.A.symmetric());
    const std::vector<double> x0(static_cast<std::size_t>(P.m.nCells), 0.0);
    const double tol = 1e-9;
    struct Case {
        const char* solver;
        const char* pc;
        int maxIt;
    };
    const Case cases[] = {{"cg", "ic", 2000},           {"cg", "jacobi", 2000},
                          {"cg", "none", 2000},         {"bicgstab", "ilu", 2000},
                          {"bicgstab", "jacobi", 2000}, {"gauss_seidel", "none", 20000}};
    int itIC = 0, itNone = 0;
    std::vector<double> reference;
    for (const auto& k : cases) {
        std::vector<double> x = x0;
        const auto st = solve(P.M.A, x, P.M.source, settings(k.solver, k.pc, tol, 0.0, k.maxIt));
        double err = 0;
        for (Label c = 0; c < P.m.nCells; ++c)
            err = std::max(err, std::abs(x[c] - exactPoisson(P.m.C[c])));
        const double trueFinal = normalisedResidual(P.M.A, x, P.M.source, x0);
        const double trueInitial = normalisedResidual(P.M.A, x0, P.M.source, x0);
        std::printf("poisson 64^2, %-12s + %-6s: %5d iterations, residual %.3e -> %.3e "
                    "(recomputed %.3e), max |T - T_exact| %.3e\n",
                    k.solver, k.pc, st.iterations, st.initialResidual, st.finalResidual, trueFinal,
                    err);
        EXPECT_TRUE(st.converged) << k.solver << "+" << k.pc;
        EXPECT_GT(st.iterations, 0);
        EXPECT_LT(st.iterations, k.maxIt);
        EXPECT_LE(st.finalResidual, tol);
        EXPECT_NEAR(st.initialResidual, trueInitial, 1e-12 * trueInitial);
        // the reported final residual is the recurrence of the Krylov method; it must agree
        // with the residual of the returned solution (to 10 % and within the tolerance)
        EXPECT_NEAR(st.finalResidual, trueFinal, 0.1 * trueFinal + 1e-12);
        EXPECT_LE(trueFinal, 1.1 * tol);
        // O(h^2) discretisation error: 2 pi^2 h^2 / 24 ~ 2e-4 at h = 1/64
        EXPECT_LT(err, 5e-4);
        if (reference.empty()) {
            reference = x;
        } else {
            double diff = 0;
            for (std::size_t c = 0; c < x.size(); ++c)
                diff = std::max(diff, std::abs(x[c] - reference[c]));
            EXPECT_LT(diff, 1e-6) << k.solver << "+" << k.pc << " differs from cg+ic";
        }
        if (std::string(k.solver) == "cg" && std::string(k.pc) == "ic") itIC = st.iterations;
        if (std::string(k.solver) == "cg" && std::string(k.pc) == "none") itNone = st.iterations;
    }
    EXPECT_LT(itIC, itNone) << "DIC should cut CG iterations";
}

TEST(LinearSolvers, RelativeToleranceStopsEarly) {
    Poisson P;
    for (const char* solver : {"cg", "bicgstab", "gauss_seidel"}) {
        std::vector<double> x(static_cast<std::size_t>(P.m.nCells), 0.0);
        const auto st = solve(P.M.A, x, P.M.source, settings(solver, "jacobi", 0.0, 1e-3, 20000));
        EXPECT_TRUE(st.converged) << solver;
        EXPECT_LE(st.finalResidual, 1e-3 * st.initialResidual) << solver;
        EXPECT_GT(st.finalResidual, 1e-6 * st.initialResidual) << solver << " went too far";
    }
    // an already converged system returns without iterating
    std::vector<double> x(static_cast<std::size_t>(P.m.nCells), 0.0);
    solve(P.M.A, x, P.M.source, settings("cg", "ic", 1e-12, 0.0, 2000));
    const auto again = solve(P.M.A, x, P.M.source, settings("cg", "ic", 1e-6, 0.0, 2000));
    EXPECT_EQ(again.iterations, 0);
    EXPECT_TRUE(again.converged);
}

TEST(LinearSolvers, BiCGStabSolvesAsymmetricConvectionDiffusion) {
    const mesh::Mesh m = square(48);
    ScalarField T("T", m);
    for (std::size_t p = 0; p < m.patches.size(); ++p)
        if (T.patches[p].kind != BcKind::empty)
            T.setPatch(p, BcKind::fixedValue, m.patches[p].name == "xmin" ? 1.0 : 0.0);
    T.correctBoundary();
    const auto M = convectionDiffusion(T);
    ASSERT_FALSE(M.A.symmetric());
    const std::vector<double> x0(static_cast<std::size_t>(m.nCells), 0.0);
    for (const char* pc : {"ilu", "jacobi", "none"}) {
        std::vector<double> x = x0;
        const auto st = solve(M.A, x, M.source, settings("bicgstab", pc, 1e-10, 0.0, 1000));
        const double trueFinal = normalisedResidual(M.A, x, M.source, x0);
        std::printf("convection-diffusion 48^2 (cell Peclet 2.1), bicgstab + %-6s: %4d "
                    "iterations, residual %.3e -> %.3e (recomputed %.3e)\n",
                    pc, st.iterations, st.initialResidual, st.finalResidual, trueFinal);
        EXPECT_TRUE(st.converged) << pc;
        EXPECT_LE(trueFinal, 1.1e-10) << pc;
        // upwind + diffusion is an M-matrix: the solution stays within the boundary values
        for (double v : x) {
            EXPECT_GE(v, -1e-8);
            EXPECT_LE(v, 1 + 1e-8);
        }
    }
}

TEST(LinearSolvers, UnknownNamesThrow) {
    Poisson P;
    std::vector<double> x(static_cast<std::size_t>(P.m.nCells), 0.0);
    EXPECT_THROW(solve(P.M.A, x, P.M.source, settings("gmres", "none", 1e-8, 0, 10)), SolverError);
    for (const char* solver : {"cg", "bicgstab", "gauss_seidel"})
        EXPECT_THROW(solve(P.M.A, x, P.M.source, settings(solver, "multigrid", 1e-8, 0, 10)),
                     SolverError)
            << solver;
    // hypre's AMG preconditions the Krylov solvers only
    EXPECT_THROW(solve(P.M.A, x, P.M.source, settings("gauss_seidel", "amg", 1e-8, 0, 10)),
                 SolverError);
}

TEST(LinearSolvers, ZeroDiagonalThrowsInsteadOfReturningNaN) {
    const mesh::Mesh m = square(4);
    // a diagonally dominant matrix with one empty (singular) row
    LduMatrix A(m);
    for (Label f = 0; f < m.nInternalFaces(); ++f) A.upper[f] = A.lower[f] = -1.0;
    for (auto& d : A.diag) d = 4.5;
    const Label bad = 5;
    A.diag[bad] = 0;
    for (Label f = 0; f < m.nInternalFaces(); ++f)
        if (m.owner[f] == bad || m.neighbour[f] == bad) A.upper[f] = A.lower[f] = 0.0;
    const std::vector<double> b(static_cast<std::size_t>(m.nCells), 1.0);
    struct Case {
        const char* solver;
        const char* pc;
    };
    for (const Case k :
         {Case{"cg", "ic"}, Case{"cg", "jacobi"}, Case{"cg", "none"}, Case{"bicgstab", "ilu"},
          Case{"bicgstab", "jacobi"}, Case{"bicgstab", "none"}, Case{"gauss_seidel", "none"}}) {
        std::vector<double> x(b.size(), 0.0);
        try {
            solve(A, x, b, settings(k.solver, k.pc, 1e-10, 0, 100));
            ADD_FAILURE() << k.solver << "+" << k.pc << " returned on a singular matrix";
        } catch (const SolverError& e) {
            EXPECT_EQ(e.row(), bad) << k.solver << "+" << k.pc << ": " << e.what();
        }
        for (double v : x) EXPECT_TRUE(std::isfinite(v)) << k.solver << "+" << k.pc;
    }
    // the all-zero matrix (the singular extreme) too
    LduMatrix Z(m);
    std::vector<double> x(b.size(), 0.0);
    EXPECT_THROW(solve(Z, x, b, settings("bicgstab", "none", 1e-10, 0, 100)), SolverError);
}

// The three components of a vector equation solved together (one pass over the face
// coefficients for all three) are the same solves as one at a time: the same iterations and
// the same numbers to the last bit, for components whose diagonals differ (a symmetry plane's
// implicit part), one that starts converged and one that is not solved.
TEST(LinearSolvers, ComponentsSolvedTogetherAreTheScalarSolvesBitForBit) {
    const mesh::Mesh m = square(48);
    const ScalarField T("T", m);
    const auto M = convectionDiffusion(T);
    const Label n = m.nCells;
    std::vector<Vec3> D(static_cast<std::size_t>(n)), b(D.size()), x0(D.size());
    for (Label c = 0; c < n; ++c) {
        const Vec3& C = m.C[c];
        // component 1's diagonal is larger near x = 0 (as a wall's implicit part)
        D[c] = Vec3(M.A.diag[c], M.A.diag[c] * (1 + 2 * (C.x() < 0.1)), M.A.diag[c] * 1.5);
        b[c] = Vec3(std::sin(7 * C.x()), C.x() * C.y(), 0.0);
        x0[c] = Vec3(0.0, 0.1 * C.y(), 0.0); // component 2 starts at its solution b = 0
    }
    for (const char* pc : {"ilu", "jacobi", "none"})
        for (const auto& solved :
             {std::array<bool, 3>{true, true, true}, std::array<bool, 3>{true, false, true}}) {
            for (double relTol : {0.0, 0.01}) {
                const auto s = settings("bicgstab", pc, 1e-11, relTol, 1000);
                std::vector<Vec3> x = x0;
                const auto st = solve(M.A, D, x, b, solved, s);
                for (int k = 0; k < 3; ++k) {
                    if (!solved[k]) {
                        for (Label c = 0; c < n; ++c) EXPECT_EQ(x[c][k], x0[c][k]);
                        continue;
                    }
                    LduMatrix Ak = M.A;
                    std::vector<double> xk(static_cast<std::size_t>(n)), bk(xk.size());
                    for (Label c = 0; c < n; ++c) {
                        Ak.diag[c] = D[c][k];
                        xk[c] = x0[c][k];
                        bk[c] = b[c][k];
                    }
                    const auto sk = solve(Ak, xk, bk, s);
                    EXPECT_EQ(st[k].iterations, sk.iterations) << pc << " component " << k;
                    EXPECT_EQ(st[k].initialResidual, sk.initialResidual) << pc << " " << k;
                    EXPECT_EQ(st[k].finalResidual, sk.finalResidual) << pc << " " << k;
                    EXPECT_EQ(st[k].converged, sk.converged) << pc << " " << k;
                    Label differ = 0;
                    for (Label c = 0; c < n; ++c) differ += x[c][k] != xk[c];
                    EXPECT_EQ(differ, 0) << pc << " component " << k;
                }
                // the components really took different paths
                if (solved[1] && relTol == 0) {
                    EXPECT_NE(st[0].iterations, st[1].iterations) << pc;
                    EXPECT_EQ(st[2].iterations, 0) << pc;
                }
            }
        }
}

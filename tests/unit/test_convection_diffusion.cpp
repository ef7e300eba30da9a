// fvm operators (solver/core/Operators): the Laplacian's exactness and its flux, steady
// advection with every convection scheme by deferred correction, and the BDF coefficients.
// An FvMatrix M stands for M(x) = (A + bDiag) x - source.

#include "mesh/generators/BoxMesh.hpp"
#include "solver/core/LinearSolver.hpp"
#include "solver/core/Operators.hpp"

#include "SampledField.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

using namespace freerun;
using namespace freerun::core;

namespace {

mesh::Mesh box(std::array<int, 3> n, double perturbation, bool twoD = false) {
    mesh::BoxSpec s;
    s.cells = n;
    s.perturbation = perturbation;
    s.twoD = twoD;
    return mesh::makeBox(s);
}

ScalarField sampled(const Mesh& m, const std::function<double(const Vec3&)>& f) {
    return freerun::testing::sampled<double>(m, f);
}

/// M(x) = (A + bDiag) x - source, per cell.
template <class T> std::vector<T> residual(const FvMatrix<T>& M, const std::vector<T>& x) {
    const Mesh& m = M.A.mesh();
    std::vector<T> y(x.size());
    for (std::size_t c = 0; c < x.size(); ++c)
        y[c] = cmul(T(M.bDiag[c]), x[c]) + M.A.diag[c] * x[c] - M.source[c];
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        y[m.owner[f]] += M.A.upper[f] * x[m.neighbour[f]];
        y[m.neighbour[f]] += M.A.lower[f] * x[m.owner[f]];
    }
    return y;
}

std::vector<char> boundaryCells(const Mesh& m) {
    std::vector<char> b(static_cast<std::size_t>(m.nCells), 0);
    for (const auto& p : m.patches)
        if (p.type != mesh::PatchType::empty)
            for (Label f = p.start; f < p.start + p.size; ++f) b[m.owner[f]] = 1;
    return b;
}

std::vector<Vec3> uniformGradient(const Mesh& m, const Vec3& g) {
    return std::vector<Vec3>(static_cast<std::size_t>(m.nCells), g);
}

const Vec3 kGrad(2.0, -3.0, 0.5);
double linear(const Vec3& x) {
    return 1.0 + kGrad.dot(x);
}

} // namespace

// ---------------------------------------------------------------------------- Laplacian

TEST(Laplacian, LinearFieldGivesZeroOnUniformAndGradedBoxes) {
    for (double grading : {1.0, 4.0}) {
        mesh::BoxSpec s;
        s.cells = {6, 7, 8};
        s.grading = {grading, 1.0 / grading, 1.0};
        const Mesh m = mesh::makeBox(s);
        const ScalarField x = sampled(m, linear);
        const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 1.3);
        const auto r = residual(fvm::laplacian(gamma, x, std::vector<Vec3>{}), x.cells);
        double worst = 0;
        for (Label c = 0; c < m.nCells; ++c) worst = std::max(worst, std::abs(r[c]) / m.V[c]);
        std::printf("laplacian(linear), grading %.0f: max |M(x)|/V = %.3e\n", grading, worst);
        // orthogonal mesh: two-point differences are exact for linear fields; the per-volume
        // residual is round-off of face sums of size |grad| |Sf| / V ~ 3 * 8
        EXPECT_LT(worst, 1e-11);
    }
}

TEST(Laplacian, NonOrthogonalCorrectionMakesLinearFieldExactOnPerturbedBox) {
    const Mesh m = box({8, 8, 8}, 0.2);
    const ScalarField x = sampled(m, linear);
    std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()));
    for (Label f = 0; f < m.nFaces(); ++f) gamma[f] = 1.0; // uniform: the field stays harmonic
    const auto rCorr = residual(fvm::laplacian(gamma, x, uniformGradient(m, kGrad)), x.cells);
    const auto rNone = residual(fvm::laplacian(gamma, x, std::vector<Vec3>{}), x.cells);
    double worstCorr = 0, worstNone = 0;
    for (Label c = 0; c < m.nCells; ++c) {
        worstCorr = std::max(worstCorr, std::abs(rCorr[c]) / m.V[c]);
        worstNone = std::max(worstNone, std::abs(rNone[c]) / m.V[c]);
    }
    std::printf("laplacian(linear), perturbed 8^3: max |M(x)|/V corrected %.3e, uncorrected "
                "%.3e\n",
                worstCorr, worstNone);
    // with the exact gradient, E.grad + T.grad = Sf.grad on every face: exact fluxes
    EXPECT_LT(worstCorr, 1e-10);
    EXPECT_GT(worstNone, 1e-2); // the correction is what makes it exact
}

TEST(Laplacian, QuadraticFieldGivesItsConstantLaplacian) {
    auto q = [](const Vec3& p) { return p.squaredNorm(); }; // laplacian = 6
    auto gq = [](const Vec3& p) { return Vec3(2 * p); };
    {
        const Mesh m = box({8, 8, 8}, 0.0);
        const ScalarField x = sampled(m, q);
        const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 1.0);
        const auto r = residual(fvm::laplacian(gamma, x, std::vector<Vec3>{}), x.cells);
        const auto bc = boundaryCells(m);
        double worstInterior = 0, worstBoundary = 0;
        for (Label c = 0; c < m.nCells; ++c) {
            double& slot = bc[c] ? worstBoundary : worstInterior;
            // a boundary cell's Dirichlet faces use the one-sided difference over h/2, which
            // misses the face gradient of a quadratic by h/2 (f'' h / 4): each such face
            // lowers the per-volume value by 1/2 on a cube
            int nb = 0;
            for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) nb += m.owner[f] == c;
            slot = std::max(slot, std::abs(r[c] / m.V[c] - (6.0 - 0.5 * nb)));
        }
        std::printf("laplacian(x^2+y^2+z^2), uniform 8^3: interior max |M(x)/V - 6| = %.3e; "
                    "boundary cells match 6 - n_wallfaces/2 to %.3e\n",
                    worstInterior, worstBoundary);
        EXPECT_LT(worstInterior, 1e-10);
        EXPECT_LT(worstBoundary, 1e-10);
    }
    {
        const Mesh m = box({8, 8, 8}, 0.2);
        const ScalarField x = sampled(m, q);
        const std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()), 1.0);
        std::vector<Vec3> g(static_cast<std::size_t>(m.nCells));
        for (Label c = 0; c < m.nCells; ++c) g[c] = gq(m.C[c]);
        const auto r = residual(fvm::laplacian(gamma, x, g), x.cells);
        const auto bc = boundaryCells(m);
        double maxInterior = 0, l1Interior = 0;
        int n = 0;
        for (Label c = 0; c < m.nCells; ++c) {
            if (bc[c]) continue;
            const double e = std::abs(r[c] / m.V[c] - 6.0);
            maxInterior = std::max(maxInterior, e);
            l1Interior += e;
            ++n;
        }
        std::printf("laplacian(x^2+y^2+z^2), perturbed 8^3 with exact cell gradients: interior "
                    "|M(x)/V - 6| max %.3e, mean %.3e\n",
                    maxInterior, l1Interior / n);
        // skewness: the face value of grad is interpolated to the face with the weight, and
        // the two-point difference is taken between centres not aligned with Cf; for a
        // quadratic both give O(1) errors in the per-volume value (O(h) in the flux)
        EXPECT_LT(l1Interior / n, 1.0);
    }
}

TEST(Laplacian, FluxSummedPerCellEqualsMatrixResidual) {
    const Mesh m = box({7, 6, 5}, 0.2);
    auto f = [](const Vec3& p) { return std::sin(3 * p.x()) * std::cos(2 * p.y()) + p.z(); };
    ScalarField x = sampled(m, f);
    // mix conditions: zero-gradient patches carry no diffusive flux in either form
    x.patches[static_cast<std::size_t>(m.patchIndex("ymax"))].kind = BcKind::zeroGradient;
    x.patches[static_cast<std::size_t>(m.patchIndex("zmin"))].kind = BcKind::zeroGradient;
    x.correctBoundary();
    std::vector<double> gamma(static_cast<std::size_t>(m.nFaces()));
    for (Label i = 0; i < m.nFaces(); ++i) gamma[i] = 1.0 + m.Cf[i].x();
    const auto g = GradientScheme(m, GradientMethod::leastSquares)(x);
    for (bool correct : {false, true}) {
        const std::vector<Vec3> gg = correct ? g : std::vector<Vec3>{};
        const auto flux = laplacianFlux(gamma, x, gg);
        const auto sum = fvc::div(m, flux);
        const auto r = residual(fvm::laplacian(gamma, x, gg), x.cells);
        double worst = 0, scale = 0;
        for (Label c = 0; c < m.nCells; ++c) {
            worst = std::max(worst, std::abs(sum[c] - r[c]));
            scale = std::max(scale, std::abs(r[c]));
        }
        EXPECT_LT(worst, 1e-13 * std::max(scale, 1.0)) << "correction " << correct;
        // the zero-gradient faces carry nothing
        const auto& p = m.patch("ymax");
        for (Label i = p.start; i < p.start + p.size; ++i) EXPECT_EQ(flux[i], 0.0);
    }
}

// ---------------------------------------------------------------------------- advection

namespace {

struct AdvectionResult {
    std::vector<double> T;
    int outerIterations = 0;
    bool converged = false;
    double lastChange = 0;
};

/// Steady div(U T) = 0 on the unit square with U uniform, inflow values from `inlet` on the
/// xmin and ymin sides and zero-gradient outflow on xmax/ymax, solved by deferred
/// correction: upwind implicit, the scheme's correction explicit from the last iterate.
AdvectionResult advect(const Mesh& m, const Vec3& Uin, ConvectionScheme scheme,
                       const std::function<double(const Vec3&)>& inlet, int maxOuter = 400) {
    VectorField U("U", m, Uin);
    for (std::size_t p = 0; p < m.patches.size(); ++p)
        if (U.patches[p].kind != BcKind::empty) U.setPatch(p, BcKind::fixedValue, Uin);
    U.correctBoundary();
    const auto phi = fvc::flux(U);
    ScalarField T("T", m);
    for (const char* side : {"xmin", "ymin"}) {
        const auto pi = static_cast<std::size_t>(m.patchIndex(side));
        const auto& pa = m.patches[pi];
        T.patches[pi].kind = BcKind::fixedValue;
        for (Label i = 0; i < pa.size; ++i) T.patches[pi].value[i] = inlet(m.Cf[pa.start + i]);
    }
    T.correctBoundary();
    // the gradient the flow solver gives its convection schemes (IncompressibleFlow.hpp)
    const GradientScheme grad(m, GradientMethod::leastSquaresWeighted);
    SolverSettings ss;
    ss.solver = "bicgstab";
    ss.preconditioner = "ilu";
    ss.tolerance = 1e-15;
    ss.relativeTolerance = 0;
    AdvectionResult res;
    for (res.outerIterations = 1; res.outerIterations <= maxOuter; ++res.outerIterations) {
        const auto g = grad(T);
        auto M = fvm::div(phi, T, scheme, g);
        // Deferred correction with a limiter is a non-smooth fixed-point map: unrelaxed it
        // limit-cycles (change stuck at ~1e-4, iterates overshoot by ~5e-3). Implicit
        // under-relaxation (same fixed point) makes it converge.
        if (scheme != ConvectionScheme::upwind) M.relax(0.5, T.cells);
        std::vector<double> x = T.cells;
        solve(M.A, x, M.source, ss);
        double change = 0;
        for (Label c = 0; c < m.nCells; ++c) change = std::max(change, std::abs(x[c] - T.cells[c]));
        T.cells = x;
        T.correctBoundary();
        res.lastChange = change;
        if (change < 1e-12) {
            res.converged = true;
            break;
        }
    }
    res.T = T.cells;
    return res;
}

const char* name(ConvectionScheme s) {
    switch (s) {
    case ConvectionScheme::upwind:
        return "upwind";
    case ConvectionScheme::linear:
        return "linear";
    case ConvectionScheme::linearUpwind:
        return "linear_upwind";
    case ConvectionScheme::limitedLinear:
        return "limited_linear";
    case ConvectionScheme::vanLeer:
        return "van_leer";
    }
    return "?";
}

const ConvectionScheme kSchemes[] = {ConvectionScheme::upwind, ConvectionScheme::linear,
                                     ConvectionScheme::linearUpwind,
                                     ConvectionScheme::limitedLinear, ConvectionScheme::vanLeer};

} // namespace

TEST(Advection, StepStaysBoundedWithUpwindAndTvdSchemesOnly) {
    // oblique step: T = 1 enters through xmin, T = 0 through ymin; the discontinuity runs
    // along the diagonal y = x
    const Mesh m = box({40, 40, 1}, 0.0, true);
    const Vec3 U(1.0, 1.0, 0.0);
    auto inlet = [](const Vec3& p) { return p.x() < 1e-12 ? 1.0 : 0.0; };
    for (auto s : kSchemes) {
        const auto r = advect(m, U, s, inlet);
        const auto [lo, hi] = std::minmax_element(r.T.begin(), r.T.end());
        std::printf("step, %-14s: outer iterations %3d%s (last change %.1e), min %+.3e, "
                    "max 1%+.3e\n",
                    name(s), r.outerIterations, r.converged ? "" : " (not converged)", r.lastChange,
                    *lo, *hi - 1);
        const bool bounded = *lo >= -1e-10 && *hi <= 1 + 1e-10;
        if (s == ConvectionScheme::linear || s == ConvectionScheme::linearUpwind) {
            // Unbounded schemes: a few per cent past the inlet range. Linear (central) pure
            // advection does not converge by deferred correction (no dissipation for the
            // odd-even mode); its iterates overshoot all along, so that is what is asserted.
            EXPECT_FALSE(bounded) << name(s) << " should over/undershoot at the step";
            EXPECT_GT(std::max(-*lo, *hi - 1), 1e-2) << name(s);
            if (s == ConvectionScheme::linearUpwind) {
                EXPECT_TRUE(r.converged);
            }
        } else {
            EXPECT_TRUE(r.converged) << name(s);
            EXPECT_TRUE(bounded) << name(s) << ": [" << *lo << ", " << *hi << "]";
        }
    }
}

TEST(Advection, HigherOrderSchemesBeatUpwindOnASmoothProfile) {
    // T = f(y - x) is the exact solution for U = (1, 1)
    auto f = [](double s) { return std::exp(-std::pow((s - 0.1) / 0.25, 2)); };
    auto exact = [&](const Vec3& p) { return f(p.y() - p.x()); };
    const Mesh m = box({40, 40, 1}, 0.0, true);
    const Vec3 U(1.0, 1.0, 0.0);
    double errUpwind = 0;
    for (auto s : kSchemes) {
        const auto r = advect(m, U, s, exact, 2000);
        double l1 = 0;
        for (Label c = 0; c < m.nCells; ++c) l1 += std::abs(r.T[c] - exact(m.C[c])) * m.V[c];
        std::printf("smooth, %-14s: outer iterations %3d%s (last change %.1e), L1 error %.3e\n",
                    name(s), r.outerIterations, r.converged ? "" : " (not converged)", r.lastChange,
                    l1);
        if (s == ConvectionScheme::upwind) errUpwind = l1;
        if (s == ConvectionScheme::linear) continue; // not converged, see above
        // limitedLinear's kinks (psi = min(2r, 1)) at the profile's extremum slow deferred
        // correction down: after 2000 iterations the change is ~4e-8, far below its error
        EXPECT_LT(r.lastChange, s == ConvectionScheme::limitedLinear ? 1e-6 : 1e-12) << name(s);
        if (s != ConvectionScheme::upwind) {
            // measured: linear_upwind 0.035, van_leer 0.077, limited_linear 0.15 of upwind
            EXPECT_LT(l1, 0.25 * errUpwind) << name(s) << " should be more accurate than upwind";
        }
    }
}

// ---------------------------------------------------------------------------- ddt

TEST(Ddt, BackwardDifferencesAreExactForTheirPolynomialDegree) {
    const Mesh m = box({4, 3, 2}, 0.2);
    const double dt = 0.1, t1 = 1.3; // levels t1 - 2 dt, t1 - dt, t1
    // per-cell coefficients so the test cannot pass by a uniform accident
    auto a = [&](Label c) { return 1.0 + m.C[c].x(); };
    auto b = [&](Label c) { return -2.0 + 3 * m.C[c].y(); };
    auto cq = [&](Label c) { return 0.7 + m.C[c].z(); };
    auto levels = [&](bool quadratic, double dt0 = 0.1) { // dt0 = dt: a fixed step
        std::array<std::vector<double>, 3> x;             // x^{n-1}, x^n, x^{n+1}
        for (int k = 0; k < 3; ++k) {
            const double t = k == 2 ? t1 : k == 1 ? t1 - dt : t1 - dt - dt0;
            for (Label c = 0; c < m.nCells; ++c)
                x[k].push_back(a(c) + b(c) * t + (quadratic ? cq(c) * t * t : 0.0));
        }
        return x;
    };
    ScalarField x("x", m);
    {
        const auto L = levels(true);
        x.cells = L[2];
        const auto r = residual(fvm::ddt(x, L[1], L[0], TimeStep{dt, dt, TimeScheme::bdf2}), L[2]);
        double worst = 0;
        for (Label c = 0; c < m.nCells; ++c)
            worst = std::max(worst, std::abs(r[c] - m.V[c] * (b(c) + 2 * cq(c) * t1)) / m.V[c]);
        EXPECT_LT(worst, 1e-12) << "BDF2 on a quadratic";
        // BDF1 on the same quadratic is first order: it sees dx/dt at t1 - dt/2
        const auto r1 = residual(fvm::ddt(x, L[1], L[0], TimeStep{dt, dt, TimeScheme::bdf1}), L[2]);
        // and BDF2 on its first step falls back to BDF1
        const auto r1f = residual(fvm::ddt(x, L[1], L[0], TimeStep{dt, 0, TimeScheme::bdf2}), L[2]);
        for (Label c = 0; c < m.nCells; ++c) {
            EXPECT_NEAR(r1[c] / m.V[c], b(c) + 2 * cq(c) * (t1 - dt / 2), 1e-12);
            EXPECT_NEAR(r1f[c], r1[c], 1e-15);
        }
    }
    for (double dt0 : {0.04, 0.25}) {
        // a variable step (adaptive time stepping): BDF2 with r = dt/dt0 is still exact on
        // a quadratic
        const auto L = levels(true, dt0);
        x.cells = L[2];
        const auto r = residual(fvm::ddt(x, L[1], L[0], TimeStep{dt, dt0, TimeScheme::bdf2}), L[2]);
        for (Label c = 0; c < m.nCells; ++c)
            EXPECT_NEAR(r[c] / m.V[c], b(c) + 2 * cq(c) * t1, 1e-11) << "dt0 = " << dt0;
    }
    {
        const auto L = levels(false);
        x.cells = L[2];
        const auto r = residual(fvm::ddt(x, L[1], L[0], TimeStep{dt, dt, TimeScheme::bdf1}), L[2]);
        for (Label c = 0; c < m.nCells; ++c) EXPECT_NEAR(r[c] / m.V[c], b(c), 1e-12);
    }
    {
        // vector fields share the coefficients, component by component
        VectorField U("U", m);
        std::vector<Vec3> o0, o1, o2;
        for (Label c = 0; c < m.nCells; ++c) {
            auto u = [&](double t) { return Vec3(t * t, 2 * t, a(c) - t * t * cq(c)); };
            o0.push_back(u(t1 - 2 * dt));
            o1.push_back(u(t1 - dt));
            o2.push_back(u(t1));
        }
        U.cells = o2;
        const auto r = residual(fvm::ddt(U, o1, o0, TimeStep{dt, dt, TimeScheme::bdf2}), o2);
        for (Label c = 0; c < m.nCells; ++c)
            EXPECT_LT((r[c] / m.V[c] - Vec3(2 * t1, 2.0, -2 * t1 * cq(c))).norm(), 1e-12);
    }
}

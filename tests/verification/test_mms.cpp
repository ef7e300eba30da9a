// Method of manufactured solutions for the steady incompressible Navier-Stokes equations
// (SIMPLEC, least-squares gradients, linear-upwind convection) on the unit square.
//
// Manufactured solution from a separable stream function psi = f(x) g(y):
//     u = f g',   v = -f' g          (divergence-free by construction)
// with f = sin(pi x) + x^2, g = sin(pi y)/pi, and p = cos(pi x) sin(pi y) + x y / 2.
// The x^2 term keeps (u.grad)u from being a pure gradient (as it would be for
// Taylor-Green-like fields), so convection is not absorbed by the pressure.
// Kinematic source S = (u.grad)u - nu lap(u) + grad(p), evaluated at cell centres.
// Re = U L / nu = 1 * 1 / 0.02 = 50.
//
// Observed order is measured in the volume-weighted L2 norm on 24^2, 48^2 and 96^2 cells of
// uniform and of randomly perturbed (interior points moved by up to 20% of the spacing)
// hexahedra; 16^2 is still pre-asymptotic (velocity orders above 3). The perturbed meshes
// are drawn afresh at each size (not nested), so their orders scatter a little more. Second-order
// schemes must give >= 1.8 for velocity and >= 1.5 for pressure on both refinement pairs (the
// pressure converges a little below 2: near the boundary its gradient is reconstructed
// one-sidedly). The pressure has no boundary condition of its own (zero gradient, level
// pinned in one cell), so it is compared as p - mean(p).
//
// What the perturbed family needs (measured 2026-12-12, 48->96, seeds 12345 / 1): with
// 1/|d|^2-weighted least-squares gradients everywhere the orders were U 1.15-1.29,
// p 1.39-1.46 once SIMPLEC was made consistent with SIMPLE (an inconsistent SIMPLEC had
// hidden this behind extra dissipation); unweighted least squares for the pressure and
// diffusion-correction gradients, with the weighted one kept for convection, gives
// U 1.93 / 1.87 and p 1.74 / 1.73.
#include "FlowTestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace freerun;
using core::BcKind;
using test::Label;
using test::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNu = 0.02;

struct Exact {
    // f and derivatives
    static double f(double x) { return std::sin(kPi * x) + x * x; }
    static double f1(double x) { return kPi * std::cos(kPi * x) + 2 * x; }
    static double f2(double x) { return -kPi * kPi * std::sin(kPi * x) + 2; }
    static double f3(double x) { return -kPi * kPi * kPi * std::cos(kPi * x); }
    // g and derivatives
    static double g(double y) { return std::sin(kPi * y) / kPi; }
    static double g1(double y) { return std::cos(kPi * y); }
    static double g2(double y) { return -kPi * std::sin(kPi * y); }
    static double g3(double y) { return -kPi * kPi * std::cos(kPi * y); }

    static Vec3 U(const Vec3& r) {
        const double x = r.x(), y = r.y();
        return {f(x) * g1(y), -f1(x) * g(y), 0.0};
    }
    static double p(const Vec3& r) {
        return std::cos(kPi * r.x()) * std::sin(kPi * r.y()) + 0.5 * r.x() * r.y();
    }
    static Vec3 gradP(const Vec3& r) {
        const double x = r.x(), y = r.y();
        return {-kPi * std::sin(kPi * x) * std::sin(kPi * y) + 0.5 * y,
                kPi * std::cos(kPi * x) * std::cos(kPi * y) + 0.5 * x, 0.0};
    }
    static Vec3 source(const Vec3& r) {
        const double x = r.x(), y = r.y();
        const double u = f(x) * g1(y), v = -f1(x) * g(y);
        const double ux = f1(x) * g1(y), uy = f(x) * g2(y);
        const double vx = -f2(x) * g(y), vy = -f1(x) * g1(y);
        const double lapU = f2(x) * g1(y) + f(x) * g3(y);
        const double lapV = -f3(x) * g(y) - f1(x) * g2(y);
        const Vec3 gp = gradP(r);
        return {u * ux + v * uy - kNu * lapU + gp.x(), u * vx + v * vy - kNu * lapV + gp.y(), 0.0};
    }
};

struct MmsError {
    double eU = 0, eP = 0;
    int iterations = 0;
    double residual = 0, seconds = 0;
};

MmsError solveMms(int n, double perturbation) {
    using mesh::PatchType;
    const mesh::Mesh m = test::makeBox2D(
        n, n, Vec3(0, 0, 0), Vec3(1, 1, 1.0 / n),
        {PatchType::wall, PatchType::wall, PatchType::wall, PatchType::wall}, perturbation);
    flow::FlowSettings s;
    s.nu = kNu;
    s.algorithm = flow::Algorithm::simplec;
    s.alphaU = 0.9;
    s.alphaP = 1.0;
    s.convection = core::ConvectionScheme::linearUpwind;
    s.gradient = core::GradientMethod::leastSquares;
    s.nonOrthCorrectors = perturbation > 0 ? 1 : 0;
    flow::IncompressibleFlow solver(m, s);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        const auto& patch = m.patches[p];
        if (patch.type == PatchType::empty) continue;
        auto& pf = solver.U.patches[p];
        pf.kind = BcKind::fixedValue;
        for (Label i = 0; i < patch.size; ++i)
            pf.value[static_cast<std::size_t>(i)] = Exact::U(m.Cf[patch.start + i]);
    }
    solver.momentumSource.resize(static_cast<std::size_t>(m.nCells));
    for (Label c = 0; c < m.nCells; ++c) solver.momentumSource[c] = Exact::source(m.C[c]);
    solver.initialise();
    const auto run = test::runSteady(solver, 1e-9, 20000);

    MmsError e;
    e.iterations = run.iterations;
    e.residual = run.residuals.max();
    e.seconds = run.seconds;
    e.eU = test::l2Norm(
        m, [&](Label c) { return (solver.U.cells[c] - Exact::U(m.C[c])).squaredNorm(); });
    const double pMean = test::volumeMean(m, [&](Label c) { return solver.p.cells[c]; });
    const double peMean = test::volumeMean(m, [&](Label c) { return Exact::p(m.C[c]); });
    e.eP = test::l2Norm(m, [&](Label c) {
        const double d = (solver.p.cells[c] - pMean) - (Exact::p(m.C[c]) - peMean);
        return d * d;
    });
    return e;
}

void checkFamily(const char* family, double perturbation) {
    const int sizes[3] = {24, 48, 96};
    MmsError e[3];
    for (int i = 0; i < 3; ++i) {
        e[i] = solveMms(sizes[i], perturbation);
        std::printf("MMS %s %3dx%-3d: L2(U) %.4e  L2(p) %.4e  (%d iterations, residual %.1e, "
                    "%.1f s)\n",
                    family, sizes[i], sizes[i], e[i].eU, e[i].eP, e[i].iterations, e[i].residual,
                    e[i].seconds);
        EXPECT_LT(e[i].residual, 1e-9) << "not converged on " << sizes[i] << "^2";
    }
    for (int i = 0; i < 2; ++i) {
        const double oU = test::observedOrder(e[i].eU, e[i + 1].eU);
        const double oP = test::observedOrder(e[i].eP, e[i + 1].eP);
        std::printf("MMS %s order %d->%d: U %.3f  p %.3f\n", family, sizes[i], sizes[i + 1], oU,
                    oP);
        EXPECT_GE(oU, 1.8);
        EXPECT_GE(oP, 1.5);
    }
}

} // namespace

TEST(Mms, SteadyNavierStokesUniformHexes) {
    checkFamily("uniform  ", 0.0);
}

TEST(Mms, SteadyNavierStokesPerturbedHexes) {
    checkFamily("perturbed", 0.2);
}

// Two-dimensional Taylor-Green vortex on a doubly periodic box [0, 2 pi/k]^2 (cyclic
// pairs in x and y), an exact solution of the Navier-Stokes equations:
//     u = -cos(kx) sin(ky) F(t),  v = sin(kx) cos(ky) F(t),  F = exp(-2 nu k^2 t)
//     p = -(cos(2kx) + cos(2ky)) F^2 / 4
// (the sign of p follows from (u.grad)u = -grad p, since the field is an eigenfunction of
// the Laplacian). The kinetic energy decays as exp(-4 nu k^2 t).
//
// PIMPLE with converged outer iterations per step. Checks:
//  - BDF2 on 32^2 cells: kinetic energy within 1% of exp(-4 nu k^2 t) down to 50%;
//  - observed temporal order from dt, dt/2, dt/4 on one mesh by Richardson
//    (|u_dt - u_dt/2| / |u_dt/2 - u_dt/4|, so the spatial error cancels): BDF2 >= 1.8,
//    BDF1 in [0.8, 1.2], so the test tells the schemes apart.
#include "FlowTestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace freerun;
using test::Label;
using test::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kK = 1.0;  // wavenumber
constexpr double kNu = 0.1; // Re = U0 / (k nu) = 10
// time for the kinetic energy to halve: exp(-4 nu k^2 T) = 1/2
const double kEndTime = std::log(2.0) / (4 * kNu * kK * kK);

Vec3 exactU(const Vec3& r, double t) {
    const double F = std::exp(-2 * kNu * kK * kK * t);
    return {-std::cos(kK * r.x()) * std::sin(kK * r.y()) * F,
            std::sin(kK * r.x()) * std::cos(kK * r.y()) * F, 0.0};
}
double exactP(const Vec3& r, double t) {
    const double F = std::exp(-2 * kNu * kK * kK * t);
    return -0.25 * (std::cos(2 * kK * r.x()) + std::cos(2 * kK * r.y())) * F * F;
}

mesh::Mesh periodicBox(int n) {
    using mesh::PatchType;
    const double L = 2 * kPi / kK;
    return test::makeBox2D(
        n, n, Vec3(0, 0, 0), Vec3(L, L, L / n),
        {PatchType::cyclic, PatchType::cyclic, PatchType::cyclic, PatchType::cyclic});
}

double kineticEnergy(const mesh::Mesh& m, const std::vector<Vec3>& U) {
    double e = 0;
    for (Label c = 0; c < m.nCells; ++c) e += 0.5 * m.V[c] * U[c].squaredNorm();
    return e;
}

struct TgvRun {
    std::vector<Vec3> U;           // at the end time
    double maxEnergyDeviation = 0; // max over steps of |E/E0 - exact| / exact
    double finalEnergyRatio = 0;
    double seconds = 0;
};

TgvRun runTaylorGreen(const mesh::Mesh& m, int steps, core::TimeScheme scheme) {
    flow::FlowSettings s;
    s.nu = kNu;
    s.algorithm = flow::Algorithm::pimple;
    s.timeScheme = scheme;
    s.alphaU = 1.0;
    s.alphaP = 1.0;
    s.outerCorrectors = 4;
    s.outerTolerance = 1e-300; // all four, whatever the residuals
    s.innerCorrectors = 2;
    s.nonOrthCorrectors = 0;
    s.convection = core::ConvectionScheme::linear;
    // tight linear solves so iteration error stays far below the dt/4 time error
    s.linearU = {"bicgstab", "ilu", 1e-14, 1e-8, 500};
    s.linearP = {"cg", "ic", 1e-14, 1e-8, 2000};
    flow::IncompressibleFlow solver(m, s);
    for (Label c = 0; c < m.nCells; ++c) {
        solver.U.cells[c] = exactU(m.C[c], 0.0);
        solver.p.cells[c] = exactP(m.C[c], 0.0);
    }
    solver.initialise();
    flow::FlowDriver driver(solver);
    const auto t0 = std::chrono::steady_clock::now();
    const double e0 = kineticEnergy(m, solver.U.cells);
    TgvRun r;
    for (int n = 0; n < steps; ++n) {
        driver.step(kEndTime / steps);
        const double ratio = kineticEnergy(m, solver.U.cells) / e0;
        const double exact = std::exp(-4 * kNu * kK * kK * solver.time());
        r.maxEnergyDeviation = std::max(r.maxEnergyDeviation, std::abs(ratio - exact) / exact);
        r.finalEnergyRatio = ratio;
    }
    r.U = solver.U.cells;
    r.seconds = test::secondsSince(t0);
    return r;
}

double difference(const mesh::Mesh& m, const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return test::l2Norm(m, [&](Label c) { return (a[c] - b[c]).squaredNorm(); });
}

double temporalOrder(core::TimeScheme scheme, const char* name) {
    const mesh::Mesh m = periodicBox(32);
    const int steps[3] = {10, 20, 40};
    TgvRun r[3];
    for (int i = 0; i < 3; ++i) {
        r[i] = runTaylorGreen(m, steps[i], scheme);
        std::printf("TGV %s dt = T/%d: E/E0 = %.6f (exact %.6f), %.2f s\n", name, steps[i],
                    r[i].finalEnergyRatio, std::exp(-4 * kNu * kK * kK * kEndTime), r[i].seconds);
    }
    const double d01 = difference(m, r[0].U, r[1].U), d12 = difference(m, r[1].U, r[2].U);
    const double order = test::observedOrder(d01, d12);
    std::printf("TGV %s: |u_dt - u_dt/2| = %.4e, |u_dt/2 - u_dt/4| = %.4e, observed order %.3f\n",
                name, d01, d12, order);
    return order;
}

} // namespace

TEST(TaylorGreen, KineticEnergyDecayBdf2) {
    const mesh::Mesh m = periodicBox(32);
    const TgvRun r = runTaylorGreen(m, 40, core::TimeScheme::bdf2);
    const double exact = std::exp(-4 * kNu * kK * kK * kEndTime);
    std::printf("TGV energy: E/E0 at t = %.4f is %.6f, exact %.6f; max deviation over the run "
                "%.3f%% (%.2f s)\n",
                kEndTime, r.finalEnergyRatio, exact, 100 * r.maxEnergyDeviation, r.seconds);
    EXPECT_LT(r.maxEnergyDeviation, 0.01);
}

TEST(TaylorGreen, Bdf2IsSecondOrderInTime) {
    EXPECT_GE(temporalOrder(core::TimeScheme::bdf2, "BDF2"), 1.8);
}

TEST(TaylorGreen, Bdf1IsFirstOrderInTime) {
    const double order = temporalOrder(core::TimeScheme::bdf1, "BDF1");
    EXPECT_GE(order, 0.8);
    EXPECT_LE(order, 1.2);
}

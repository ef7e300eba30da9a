// Consistency of the pressure-velocity coupling: the converged state of a steady problem
// must not depend on how it was reached. Problem: 32x32 lid-driven cavity at Re 100
// (linear-upwind), converged until every initial residual is below 1e-10. Differences
// are maxima over cells/faces of |dU| / U_lid, |dp - mean| / U_lid^2 (the level of a
// closed cavity is arbitrary) and |dphi| / (U_lid |S_f|).
//  (a) Relaxation independence (Rhie-Chow flux with Majumdar's 1988 correction): SIMPLE
//      at alpha_U = 0.5 and 0.9 give the same U, p, phi.
//      Measured: SIMPLE 0.5 vs 0.9: dU 4.7e-9, dp 1.5e-9, dphi 4.7e-9 (the iteration error left at
//      residual 1e-10). Asserted below 5e-8. Without the Majumdar term (measured once by
//      removing it): dU 1.5e-2, dp 1.4e-2, dphi 5.4e-3.
//      SIMPLEC (consistent form: the (rAtU - rAU) pressure flux enters phiHbyA with the
//      same face gradient as the pressure equation) at alpha_U = 0.9 equals SIMPLE 0.5:
//      dU 4.2e-9, dp 1.3e-9, dphi 4.2e-9. Before that fix (HbyA shifted by
//      (rAU - rAtU) grad p before its interpolation) the difference was dU 3.8e-2,
//      dp 4.7e-2, dphi 2.9e-2.
//  (b) Time-step independence (the ddt consistency correction): PIMPLE (one outer, two
//      pressure correctors) with BDF1 and BDF2 at dt = 0.25 and 4 dt = 1 s (CFL 8 and 32)
//      marched to steady state, compared with each other and with SIMPLE. Measured with
//      the correction (BDF1 / BDF2): dt vs 4 dt dU 6.0e-5 / 8.7e-5, dt vs SIMPLE 8.1e-5 /
//      1.2e-4, 4 dt vs SIMPLE 2.1e-5 / 3.1e-5; without it (measured once): 1.3e-3 /
//      1.8e-3, 1.7e-3 / 2.5e-3, 4.4e-4 / 6.5e-4. Asserted below 1.5e-4, which every run
//      without the correction fails. Scaled by OpenFOAM's coupling coefficient
//      1 - min(|d|/|phi|, 1) (tried in issue 11) the differences were three times larger
//      (2.4e-4 / 3.5e-4 dt vs SIMPLE) and the lift of a shedding cylinder noisy; the
//      correction stays unscaled. It is not exact in this (OpenFOAM-like) form: it
//      multiplies the old-time flux defect by the interpolated rAU_f, while the Rhie-Chow
//      term interpolates rAU grad p cell by cell, so a defect of order (dt-term / A) times
//      the squared relative jump of A between neighbours (the wall cells) remains; it falls
//      as 1/dt (dt vs SIMPLE is 3.8 times 4 dt vs SIMPLE).
#include "FlowTestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace freerun;
using core::BcKind;
using mesh::PatchType;
using test::Label;
using test::Vec3;

namespace {

constexpr double kLid = 1.0; // lid speed, m/s
constexpr double kNu = 0.01; // Re = U L / nu = 100 on the unit square
constexpr int kN = 32;

const mesh::Mesh& cavityMesh() {
    static const mesh::Mesh m =
        test::makeBox2D(kN, kN, Vec3(0, 0, 0), Vec3(1, 1, 1.0 / kN),
                        {PatchType::wall, PatchType::wall, PatchType::wall, PatchType::wall});
    return m;
}

struct State {
    std::vector<Vec3> U;
    std::vector<double> p, phi;
    int iterations = 0;
    double residual = 0;
    double seconds = 0;
};

flow::FlowSettings cavitySettings(flow::Algorithm algorithm, double alphaU) {
    flow::FlowSettings s;
    s.nu = kNu;
    s.algorithm = algorithm;
    s.alphaU = alphaU;
    s.alphaP = algorithm == flow::Algorithm::simple ? 1.0 - alphaU : 1.0;
    s.nonOrthCorrectors = 0;
    s.convection = core::ConvectionScheme::linearUpwind;
    return s;
}

void setCavityBoundaries(flow::IncompressibleFlow& solver) {
    const mesh::Mesh& m = solver.mesh();
    for (const char* wall : {"xmin", "xmax", "ymin"})
        solver.U.setPatch(static_cast<std::size_t>(m.patchIndex(wall)), BcKind::fixedValue,
                          Vec3::Zero());
    solver.U.setPatch(static_cast<std::size_t>(m.patchIndex("ymax")), BcKind::fixedValue,
                      Vec3(kLid, 0, 0));
}

State capture(const flow::IncompressibleFlow& solver) {
    State st;
    st.U = solver.U.cells;
    st.p = solver.p.cells;
    st.phi = solver.phi;
    return st;
}

State runSimple(flow::Algorithm algorithm, double alphaU) {
    flow::IncompressibleFlow solver(cavityMesh(), cavitySettings(algorithm, alphaU));
    setCavityBoundaries(solver);
    solver.initialise();
    const auto run = test::runSteady(solver, 1e-10, 20000);
    State st = capture(solver);
    st.iterations = run.iterations;
    st.residual = run.residuals.max();
    st.seconds = run.seconds;
    return st;
}

State runPimple(core::TimeScheme scheme, double dt) {
    flow::FlowSettings s = cavitySettings(flow::Algorithm::pimple, 1.0);
    s.alphaP = 1.0;
    s.timeScheme = scheme;
    s.outerCorrectors = 1;
    s.innerCorrectors = 2;
    flow::IncompressibleFlow solver(cavityMesh(), s);
    setCavityBoundaries(solver);
    solver.initialise();
    flow::FlowDriver driver(solver);
    const auto t0 = std::chrono::steady_clock::now();
    State st;
    for (st.iterations = 1; st.iterations <= 20000; ++st.iterations) {
        st.residual = driver.step(dt).first.max();
        if (st.residual < 1e-10 || !std::isfinite(st.residual)) break;
    }
    st.seconds = test::secondsSince(t0);
    const int steps = st.iterations;
    const double residual = st.residual, seconds = st.seconds;
    st = capture(solver);
    st.iterations = steps;
    st.residual = residual;
    st.seconds = seconds;
    return st;
}

struct Difference {
    double U = 0, p = 0, phi = 0;
    double max() const { return std::max({U, p, phi}); }
};

double meanOf(const std::vector<double>& v) {
    const mesh::Mesh& m = cavityMesh();
    return test::volumeMean(m, [&](Label c) { return v[c]; });
}

Difference difference(const State& a, const State& b) {
    const mesh::Mesh& m = cavityMesh();
    Difference d;
    // the pressure level is arbitrary in a closed cavity: compare deviations from the mean
    const double pa = meanOf(a.p), pb = meanOf(b.p);
    for (Label c = 0; c < m.nCells; ++c) {
        d.U = std::max(d.U, (a.U[c] - b.U[c]).norm() / kLid);
        d.p = std::max(d.p, std::abs((a.p[c] - pa) - (b.p[c] - pb)) / (kLid * kLid));
    }
    for (Label f = 0; f < m.nFaces(); ++f)
        d.phi = std::max(d.phi, std::abs(a.phi[f] - b.phi[f]) / (kLid * m.magSf[f]));
    return d;
}

void report(const char* what, const State& s) {
    std::printf("%-22s %5d iterations/steps, residual %.1e, %.2f s\n", what, s.iterations,
                s.residual, s.seconds);
}
void report(const char* what, const Difference& d) {
    std::printf("%-34s max |dU| %.2e  |dp| %.2e  |dphi| %.2e\n", what, d.U, d.p, d.phi);
}

const State& simpleHalf() {
    static const State s = runSimple(flow::Algorithm::simple, 0.5);
    return s;
}

} // namespace

TEST(FlowConsistency, SteadyStateIndependentOfRelaxation) {
    const State& a = simpleHalf();
    const State b = runSimple(flow::Algorithm::simple, 0.9);
    report("SIMPLE alpha_U 0.5", a);
    report("SIMPLE alpha_U 0.9", b);
    const Difference ab = difference(a, b);
    report("SIMPLE 0.5 vs SIMPLE 0.9", ab);
    ASSERT_LT(a.residual, 1e-10);
    ASSERT_LT(b.residual, 1e-10);
    EXPECT_LT(ab.max(), 5e-8);
}

TEST(FlowConsistency, SimplecSteadyStateEqualsSimple) {
    const State& a = simpleHalf();
    const State c = runSimple(flow::Algorithm::simplec, 0.9);
    report("SIMPLEC alpha_U 0.9", c);
    const Difference ac = difference(a, c);
    report("SIMPLE 0.5 vs SIMPLEC 0.9", ac);
    ASSERT_LT(c.residual, 1e-10);
    EXPECT_LT(ac.max(), 5e-8);
}

TEST(FlowConsistency, PimpleSteadyStateIndependentOfTimeStep) {
    const State& ref = simpleHalf();
    const double dt = 0.25;
    for (auto scheme : {core::TimeScheme::bdf1, core::TimeScheme::bdf2}) {
        const char* name = scheme == core::TimeScheme::bdf1 ? "BDF1" : "BDF2";
        const State a = runPimple(scheme, dt);
        const State b = runPimple(scheme, 4 * dt);
        std::printf("PIMPLE %s:\n", name);
        report("  dt", a);
        report("  4 dt", b);
        const Difference ab = difference(a, b), ar = difference(a, ref), br = difference(b, ref);
        report("  dt vs 4 dt", ab);
        report("  dt vs SIMPLE", ar);
        report("  4 dt vs SIMPLE", br);
        ASSERT_LT(a.residual, 1e-10);
        ASSERT_LT(b.residual, 1e-10);
        EXPECT_LT(ab.max(), 1.5e-4);
        EXPECT_LT(ar.max(), 1.5e-4);
        EXPECT_LT(br.max(), 1.5e-4);
        // the remaining defect vanishes as dt grows: 4 dt is closer to SIMPLE than dt
        EXPECT_LT(br.max(), 0.5 * ar.max());
    }
}

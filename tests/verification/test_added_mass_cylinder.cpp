// Strong CFD-6DOF coupling on a body of small and of large mass ratio (issue 14, the 2D
// counterpart of the sphere tests): a circular cylinder (D = 1 m, one cell layer 0.1 m thick)
// at rest in still fluid (rho = 1 kg/m^3, nu = 1e-3 m^2/s), free in surge only, pushed from
// t = 0 by a constant force F. Potential flow gives it the added mass m_a = rho pi R^2 (per
// unit length; C_a = 1), so it starts with a(0+) = F / (m + m_a) (the viscous force is
// O(sqrt(nu t)) smaller at the start; the far field 10 D away adds ~ 2 (R/10D)^2 = 0.5 %).
// The mesh moves with the body (flow::MovingMesh through coupling::BodyCoupling); the
// outer boundary holds the fluid at rest.
//   m / (rho V) = 1 (mu = 1) and 0.1 (mu = 10, where a load exchange without relaxation
//   diverges: tests/unit/test_coupling_relaxation.cpp): a after the first step within 3 %
//   of F / (m + m_a), the coupling converged (residual < 1e-8) in every step, and the
//   acceleration over 20 steps smooth (no sign change of a_{n+1} - a_n that grows).
// Measured (BDF2, dt = 0.01 s, Aitken from 0.5): mu = 1: a(0+) -0.82 %, <= 7 outer
// iterations, residual <= 9.7e-10; mu = 10: -1.49 %, <= 15 iterations, 7.2e-11. With the body
// on Crank-Nicolson instead of the flow's backward difference (measured once) the mesh moved
// by the trapezoid of the velocities, the walls saw half the body's velocity in the first step
// and a(0+) came out +32 % and +80 % (half the added mass).
#include "../verification/FlowTestSupport.hpp"

#include "solver/coupling/BodyCoupling.hpp"
#include "solver/motion/PointForce.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace freerun;
using core::BcKind;
using test::Vec3;

namespace {

struct Result {
    std::vector<double> u, a;
    int maxIterations = 0;
    double maxResidual = 0;
};

Result release(double massRatio, int steps) {
    mesh::Mesh m = test::smallCylinderGrid(10, 0.01);
    flow::FlowSettings s;
    s.nu = 1e-3;
    s.algorithm = flow::Algorithm::pimple;
    s.timeScheme = core::TimeScheme::bdf2;
    s.outerCorrectors = 30;
    s.innerCorrectors = 2;
    s.outerTolerance = 1e-9;
    s.alphaU = 1; // the outer iterations unrelaxed: the pressure answers the body at once
    s.alphaP = 1;
    flow::IncompressibleFlow fl(m, s);
    const auto patch = [&](const char* n) { return static_cast<std::size_t>(m.patchIndex(n)); };
    fl.U.setPatch(patch("cylinder"), BcKind::fixedValue, Vec3::Zero());
    for (const char* side : {"inlet", "outlet", "top", "bottom"})
        fl.U.setPatch(patch(side), BcKind::fixedValue, Vec3::Zero());
    fl.initialise();

    const double R = 0.5, V = M_PI * R * R * 0.1, // the O-grid is 0.1 m thick
        mass = massRatio * V;
    coupling::BodySpec body;
    body.name = "cylinder";
    body.patches = {patch("cylinder")};
    body.mass.mass = mass;
    body.mass.inertiaCg = motion::Mat3::Identity() * 0.5 * mass * R * R;
    body.constraints = motion::Constraints::onlyFree({motion::Dof::surge});
    const double F = 0.01; // N
    body.applied = {
        {"force", std::make_shared<const motion::PointForce>(motion::PointForce::constant(
                      Vec3(F, 0, 0), motion::ForceFrame::earth, Vec3::Zero()))}};
    body.relaxation = coupling::RelaxationSettings::fromName("aitken", 0.5);
    body.buoyancy = false;
    mesh::RigidMeshMotion motion(m);
    coupling::BodyCoupling coupled(fl, motion, body);
    flow::FlowDriver driver(fl);
    driver.add(coupled);

    Result r;
    double u0 = 0;
    const double dt = 0.01;
    for (int n = 0; n < steps; ++n) {
        driver.step(dt);
        const double u = coupled.state().linearVelocity.x();
        r.u.push_back(u);
        r.a.push_back((F + coupled.fluidWrench()[0]) / mass);
        r.maxIterations = std::max(r.maxIterations, coupled.iterations());
        r.maxResidual = std::max(r.maxResidual, coupled.residual());
        u0 = u;
    }
    (void)u0;
    const double expected = F / (mass + V);
    std::printf("m/(rho V) = %.2f: a(0+) = %.6f m/s^2 vs F/(m + m_a) = %.6f (%+.2f %%); a(20 dt) "
                "%.6f; u(20 dt) %.3e; outer iterations <= %d, coupling residual <= %.1e\n",
                massRatio, r.a.front(), expected, 100 * (r.a.front() / expected - 1), r.a.back(),
                r.u.back(), r.maxIterations, r.maxResidual);
    return r;
}

void check(double massRatio) {
    const Result r = release(massRatio, 20);
    const double R = 0.5, V = M_PI * R * R * 0.1, mass = massRatio * V;
    EXPECT_NEAR(r.a.front(), 0.01 / (mass + V), 0.03 * 0.01 / (mass + V));
    EXPECT_LT(r.maxResidual, 1e-8);
    // smooth: no growing alternation in the acceleration
    for (std::size_t n = 2; n < r.a.size(); ++n) {
        const double d1 = r.a[n] - r.a[n - 1], d0 = r.a[n - 1] - r.a[n - 2];
        EXPECT_FALSE(d1 * d0 < 0 && std::abs(d1) > std::abs(d0)) << "step " << n;
    }
}

TEST(AddedMassCylinder, NeutralBody) {
    check(1.0);
}

TEST(AddedMassCylinder, LightBody) {
    check(0.1);
}

} // namespace

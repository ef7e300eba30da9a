// Galilean invariance of the moving-mesh (ALE) flow (issue 14, short version): a laminar
// cylinder (Re 40, D = 1 m) towed at 1 m/s through still fluid on a mesh that moves with it
// against the fixed cylinder in a 1 m/s stream, on the same O-grid (64 x 48 cells, far field
// 10 D upstream, 20 D downstream, 10 D to the sides), the start of the flow (t = 0..10 s,
// 200 BDF2 steps of 0.05 s, two outer iterations). In the towed run the inlet gives the
// fluid at rest, the wall moves with the mesh and convection takes the relative flux; the
// two runs solve the same equations in two frames, so the force histories must agree to
// what the linear solvers leave (their continuity error convected with the frame velocity).
// Measured: Cd(10 s) 1.7012880 fixed, 1.7012788 towed; |dFx|/Fx 4.3e-4 in the first step,
// at most 6.4e-5 after t = 1 s, 5.4e-6 at t = 10 s; |dFy| 2.4e-12 N. The first steps differ
// because the impulsive start is not solenoidal: the conservative convection sum_f F_f U_f
// of the two frames differs by U_frame sum_f F_f, large only until the pressure has made the
// flux divergence-free (the difference scales with the frame speed: 4e-7 at 1 mm/s). The
// issue's Re 100 version (Cd and St of the shedding within 0.5 %) is test_towed_cylinder_re100
// (label slow): St and mean Cd agree to 3e-7.
#include "../verification/FlowTestSupport.hpp"

#include "solver/flow/Forces.hpp"
#include "solver/flow/MovingMesh.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace freerun;
using core::BcKind;
using test::Vec3;

namespace {

struct History {
    std::vector<Vec3> force;
};

History run(bool towed) {
    mesh::Mesh m = test::smallCylinderGrid(20, 0.02);
    flow::FlowSettings s;
    s.nu = 1.0 / 40;
    s.algorithm = flow::Algorithm::pimple;
    s.timeScheme = core::TimeScheme::bdf2;
    s.outerCorrectors = 2;
    s.innerCorrectors = 2;
    s.outerTolerance = 0;
    // linear solves to the absolute tolerance: a relative one stops the two frames at
    // different errors (their initial residuals differ), 1e-3 of the drag at the start
    s.linearU.relativeTolerance = 0;
    s.linearP.relativeTolerance = 0;
    flow::IncompressibleFlow fl(m, s);
    const Vec3 Uinf(1, 0, 0), frame = towed ? Vec3(-1, 0, 0) : Vec3::Zero();
    const auto patch = [&](const char* n) { return static_cast<std::size_t>(m.patchIndex(n)); };
    fl.U.setPatch(patch("cylinder"), BcKind::fixedValue, frame);
    fl.U.setPatch(patch("inlet"), BcKind::fixedValue, Uinf + frame);
    fl.U.setPatch(patch("outlet"), BcKind::inletOutlet);
    fl.p.setPatch(patch("outlet"), BcKind::fixedValue, 0.0);
    for (const char* side : {"top", "bottom"}) fl.U.setPatch(patch(side), BcKind::symmetry);
    for (auto& u : fl.U.cells) u = Uinf + frame;
    fl.initialise();

    mesh::RigidMeshMotion motion(m);
    flow::MovingMesh moving(fl, motion,
                            [&](double t) {
                                flow::MeshKinematics k;
                                k.transform.translation = frame * t;
                                k.velocity = frame;
                                return k;
                            },
                            {patch("cylinder")});
    flow::FlowDriver driver(fl);
    if (towed) driver.add(moving);
    flow::ForceGroup g{"cylinder", {patch("cylinder")}, Vec3::Zero(), 0.1, 1, 1};
    History h;
    for (int step = 0; step < 200; ++step) {
        driver.step(0.05);
        h.force.push_back(flow::computeForces(fl, g).force());
    }
    return h;
}

TEST(TowedCylinder, ForcesAreTheFixedCylindersInAStream) {
    const History fixed = run(false), towed = run(true);
    // relative differences of the drag, in the first step and from t = 1 s on
    const auto dFx = [&](std::size_t i) {
        return std::abs(towed.force[i].x() - fixed.force[i].x()) / std::abs(fixed.force[i].x());
    };
    double later = 0, dFy = 0;
    for (std::size_t i = 20; i < fixed.force.size(); ++i) later = std::max(later, dFx(i));
    for (std::size_t i = 0; i < fixed.force.size(); ++i)
        dFy = std::max(dFy, std::abs(towed.force[i].y() - fixed.force[i].y()));
    const double cd = fixed.force.back().x() / (0.5 * 0.1);
    std::printf("Re 40, t = 10 s: Cd fixed %.7f towed %.7f; |dFx|/Fx first step %.2e, after "
                "t = 1 s at most %.2e, at t = 10 s %.2e; max |dFy| %.2e N\n",
                cd, towed.force.back().x() / (0.5 * 0.1), dFx(0), later,
                dFx(fixed.force.size() - 1), dFy);
    EXPECT_GT(cd, 1.5); // the drag of the developing wake (steady Re 40: 1.53)
    EXPECT_LT(dFx(0), 1e-3);
    EXPECT_LT(later, 1e-4);
    EXPECT_LT(dFx(fixed.force.size() - 1), 1e-5);
    EXPECT_LT(dFy, 1e-10);
}

} // namespace

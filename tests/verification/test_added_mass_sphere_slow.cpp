// ctest-labels: slow
// Added mass of a sphere in small-amplitude oscillation (issue 14; ~90 s, hence slow; the
// released and the spring-mounted sphere are in test_added_mass_sphere.cpp): a sphere of
// D = 2R = 1 m in fluid (rho = 1 kg/m^3) at rest on the far field, the whole mesh moved
// rigidly (flow::MovingMesh; the wall moves with it, the far field holds the fluid at rest)
// along x(t) = A (1 - cos omega t), so that the velocity u = A omega sin omega t starts from
// zero, with the acceleration a = A omega^2 cos omega t. A/R = 0.02, omega = 2 pi rad/s and
// R/delta = 20, delta = sqrt(2 nu/omega) the Stokes-layer thickness (nu = 1.96e-3 m^2/s).
//
// Stokes (1851); Landau & Lifshitz, Fluid Mechanics, sec. 24 (problems): the force of the
// fluid on a sphere oscillating with u = Re(u0 e^{-i omega t}) is
//     F = -6 pi mu R (1 + R/delta) u - 3 pi R^2 sqrt(2 mu rho/omega) (1 + 2R/(9 delta)) du/dt,
// i.e. F = -C_a rho V du/dt - c u with C_a = 1/2 + 9/4 delta/R = 0.6125 and the damping
// c = 6 pi mu R (1 + R/delta).
//
// Extraction: F_n is the x-force of flow::computeForces on the sphere's patch (pressure and
// wall shear) at the end t_n = n dt of step n, a_n = a(t_n), u_n = u(t_n) the prescribed
// (exact) acceleration and velocity. Over the N = T/dt samples of one whole period,
//     C_a = -sum F_n a_n / (rho V sum a_n^2),   c = -sum F_n u_n / sum u_n^2;
// since sum sin(omega t_n) cos(omega t_n) = 0 exactly over N equally spaced samples of a
// period, a force -C_a rho V a - c u returns both coefficients exactly (the drag part does
// not leak into C_a, nor the inertia into c). The first period carries the start-up
// transient (the Stokes layer grows from rest): it is reported, the second is asserted.
//
// Mesh: test::smallSphereGrid(32, 16), 32 x 16 cells on the surface plus two 8 x 8 caps, 24
// layers from 2.5 mm = delta/10 growing by 1.2, spherical far field of radius b = 5 m = 10 R:
// 15 360 cells. Gauss gradients (curved wall layers: test_added_mass_sphere.cpp). BDF2,
// dt = T/100, 200 steps; PIMPLE outer iterations unrelaxed to the outer tolerance 1e-4
// (1e-3 and 1e-5 give the same C_a to 5 digits on the 24-cell mesh).
// Required: C_a within 2 % of 0.6125 and c within 2 % of Stokes' damping (period 2), every
// step's outer loop converged.
// Measured: C_a = 0.61082 (-0.27 %), c = 0.38712 vs 0.38862 (-0.38 %); first period 0.60523
// (-1.19 %) and -6.6 %; <= 6 outer iterations; 88 s.
// Error budget (the coefficient, at this dt unless said): confinement in the far-field sphere,
// potential flow in concentric spheres, C_a = (1 + 2 (R/b)^3) / (2 (1 - (R/b)^3)) = 0.5 +
// 1.5e-3 (Lamb, Hydrodynamics, art. 92): +0.24 %. Faceting: the surface of 32 cells around
// holds 1.09 % less volume than the sphere (24: 1.93 %, 16: 4.28 %). dt: the BDF2 velocity
// of the mesh and the fluid's BDF2 acceleration each carry an amplitude error (omega dt)^2/3
// in phase, +0.26 % together at T/100 (+1.05 % at T/50). Measured on coarser settings
// (second period): 24 cells around (8640 cells): dt = T/25, T/50, T/100: 0.62216, 0.60565,
// 0.60139 (second order; 0.5999 = -2.1 % at dt -> 0); 16 cells around (3840 cells), T/50:
// 0.57963 (-5.4 %); 32 cells, T/50: 0.61509 (+0.42 %). The third period differs from the
// second by 1e-4 (24 cells, T/50). Wall-normal layers (16 cells, T/50): first cell delta/20
// +0.8 %, 32 layers -0.9 %, far field at 10 m +0.3 %.
#include "../verification/FlowTestSupport.hpp"

#include "solver/flow/Forces.hpp"
#include "solver/flow/MovingMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace freerun;
using test::Vec3;

namespace {

TEST(AddedMassSphere, OscillatingSphereHasStokesAddedMass) {
    const double R = 0.5, V = 4.0 / 3.0 * M_PI * R * R * R;
    const double omega = 2 * M_PI, delta = R / 20, nu = 0.5 * omega * delta * delta;
    const double A = 0.02 * R, T = 2 * M_PI / omega;
    const double CaStokes = 0.5 + 2.25 * delta / R, cStokes = 6 * M_PI * nu * R * (1 + R / delta);

    mesh::Mesh m = test::smallSphereGrid(32, 16);
    flow::IncompressibleFlow fl(m, test::sphereFlow(nu, 1e-4));
    const std::size_t hull = test::stillFluidAroundSphere(fl);

    mesh::RigidMeshMotion motion(m);
    flow::MovingMesh moving(fl, motion,
                            [&](double t) {
                                flow::MeshKinematics k;
                                k.transform.translation = Vec3(A * (1 - std::cos(omega * t)), 0, 0);
                                k.velocity = Vec3(A * omega * std::sin(omega * t), 0, 0);
                                return k;
                            },
                            {hull});
    flow::FlowDriver driver(fl);
    driver.add(moving);
    const flow::ForceGroup group{"sphere", {hull}, Vec3::Zero(), 1, 1, 1};

    const int perPeriod = 100, periods = 2;
    const double dt = T / perPeriod;
    std::vector<double> F, a, u;
    int maxOuter = 0;
    bool allConverged = true;
    for (int n = 1; n <= periods * perPeriod; ++n) {
        const flow::StepResult st = driver.step(dt);
        maxOuter = std::max(maxOuter, st.outerIterations);
        allConverged = allConverged && st.converged;
        const double t = n * dt;
        F.push_back(flow::computeForces(fl, group).force().x());
        a.push_back(A * omega * omega * std::cos(omega * t));
        u.push_back(A * omega * std::sin(omega * t));
    }
    // projections over period p (samples n = p N + 1 ... (p + 1) N)
    const auto coefficients = [&](int p) {
        double Fa = 0, aa = 0, Fu = 0, uu = 0;
        for (int i = p * perPeriod; i < (p + 1) * perPeriod; ++i) {
            Fa += F[i] * a[i];
            aa += a[i] * a[i];
            Fu += F[i] * u[i];
            uu += u[i] * u[i];
        }
        return std::pair{-Fa / (aa * fl.settings().density * V), -Fu / uu};
    };
    const auto [Ca1, c1] = coefficients(0);
    const auto [Ca, c] = coefficients(1);
    std::printf("oscillating sphere (%d cells, nu %.4e, dt T/%d): C_a %.5f vs Stokes %.5f "
                "(%+.2f %%), damping %.5f vs %.5f (%+.2f %%); first period C_a %+.2f %%, c "
                "%+.2f %%; outer iterations <= %d\n",
                static_cast<int>(m.nCells), nu, perPeriod, Ca, CaStokes, 100 * (Ca / CaStokes - 1),
                c, cStokes, 100 * (c / cStokes - 1), 100 * (Ca1 / CaStokes - 1),
                100 * (c1 / cStokes - 1), maxOuter);
    EXPECT_NEAR(Ca, CaStokes, 0.02 * CaStokes);
    EXPECT_NEAR(c, cStokes, 0.02 * cStokes);
    EXPECT_TRUE(allConverged);
}

} // namespace

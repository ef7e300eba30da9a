// The sphere tests of issue 14, strongly coupled (coupling::BodyCoupling: the body carries
// the whole mesh, free in surge only, gravity 0, no buoyancy): a sphere of D = 2R = 1 m,
// V = pi D^3/6, in fluid of rho = 1 kg/m^3 held at rest on the far field, on the hull-of-
// revolution mesh test::smallSphereGrid(24, 12) (ellipsoid L = D; 24 x 12 cells on the sides
// plus two 6 x 6 caps, 24 layers from 2.5 mm growing by 1.2, spherical far field of radius
// b = 5 m = 10 R: 8640 cells; the faceted surface holds 1.93 % less than V). BDF2, PIMPLE
// outer iterations unrelaxed (alphaU = alphaP = 1), Aitken from 0.5. The prescribed
// oscillation (C_a = 0.6125) is test_added_mass_sphere_slow.cpp.
//
// Gradients are Gauss (pressure and convection), as the deck's `auto` picks on a mesh with
// curved wall layers (docs/meshing.md): with the C++ default, the unweighted least-squares
// pressure gradient, the 16-cell mesh gave a(0+) -5.0 % (nu = 1e-3; Gauss +0.41 %) and the
// oscillating sphere diverged within its first period.
//
// (a) Released from rest under a constant force F = 0.01 N (nu = 1e-4 m^2/s, dt = 0.01 s, 12
//     steps, outer tolerance 1e-9). Potential flow gives the sphere the added mass
//     m_a = rho V/2 (Lamb, Hydrodynamics, 6th ed. 1932, art. 92), so a(0+) = F/(m + rho V/2).
//     Required: the acceleration after the first step within 3 % of it for m/(rho V) = 1
//     (mu = m_a/m = 0.5) and m/(rho V) = 0.1 (mu = 5, where a plain exchange of loads
//     diverges), the coupling converged (residual < 1e-8, outer loop converged) in every
//     step, and no growing alternation of the acceleration.
//     Measured: m/(rho V) = 1: a(0+) +0.05 %, 10 outer iterations in the first step, <= 11
//     after it, coupling residual <= 4.1e-10; m/(rho V) = 0.1: +0.14 %, 19 then <= 12,
//     <= 3.5e-10. Both imply the same added mass, F/a(0+) - m = 0.49918 rho V. a then falls
//     smoothly (-1.35 % and -3.36 % by step 12) as the history force grows with sqrt(t).
//     Budget: the faceting takes 0.8 % off m_a (a(0+) +0.26 % at nu = 1e-5); the history
//     (Basset) force of the first step, 12 R^2 sqrt(pi rho mu t) a (Landau & Lifshitz, Fluid
//     Mechanics, sec. 24, problems), would add 2 % to m_a at nu = 1e-4, t = dt, but
//     sqrt(nu dt) = 1 mm is below the first cell and it is resolved in part (-0.2 % from
//     nu = 1e-5); the far field adds 1.5 (R/b)^3 = 1.5e-3 to C_a (Lamb, art. 92). On 16 cells
//     around (3840 cells, the volume -4.3 %) a(0+) was +1.33 % and +3.39 % (m/(rho V) = 1 and
//     0.1), hence 24.
//
// (c) Spring-mounted (motion::SpringDamper on surge, no damper), released at rest from
//     x0 = A = 0.02 R: m = rho V and k = omega^2 (m + m_a) for omega = 2 pi rad/s, with nu such
//     that R/delta = 20 (delta = sqrt(2 nu/omega), the Stokes layer; nu = 1.96e-3 m^2/s) and
//     m_a = C_a rho V, C_a = 1/2 + 9/4 delta/R = 0.6125 of Stokes (1851) at that frequency
//     (Landau & Lifshitz, sec. 24: F = -6 pi mu R (1 + R/delta) u - 3 pi R^2 sqrt(2 mu rho/
//     omega) (1 + 2R/(9 delta)) du/dt). The C_a of the oscillation's own frequency, because a
//     sphere oscillating at omega has exactly that force in phase with its acceleration (the
//     potential 1/2 plus the in-phase part of the history force), and the free oscillation
//     runs at omega up to its damping ratio zeta = 0.037 (a period shift of zeta^2/2 =
//     0.07 %); C_a = 1/2 would give a period 3.55 % shorter. BDF2, dt = T/50, 100 steps, outer
//     tolerance 1e-6.
//     Required: the period between the first and the third zero crossing of x - x_eq (linear
//     between steps) within 1 % of 2 pi sqrt((m + m_a)/k) = 1 s; the amplitude ratio over the
//     first period (third extreme over the first, parabolic peaks) within 2 % of the free
//     decay e^{st} of the Stokes-Boussinesq-Basset equation (Landau & Lifshitz, sec. 24, the
//     force for an arbitrary u(t), Laplace transformed),
//         (m + rho V/2) s^2 + 6 pi mu R s + 6 pi R^2 sqrt(rho mu) s^(3/2) + k = 0,
//     whose root gives a period 1.00138 T and 0.7911 per period; the coupling converged
//     (residual < 1e-6) in every step.
//     Measured: period +0.25 % (crossings 0-2: +0.36 %), amplitude ratio 0.7941 (+0.37 %),
//     <= 11 outer iterations, coupling residual <= 9.9e-7. Budget: BDF2 lengthens the period
//     of an oscillator at omega dt = 2 pi/50 by 0.52 % (the root of its characteristic
//     polynomial), the mesh's C_a (-2.1 % on this mesh at dt -> 0, the slow test's budget)
//     shortens it by about 0.4 %, the history force lengthens it by 0.14 %. On 16 cells
//     around: -0.57 % (dt = T/50) and -0.97 % (T/100; the BDF2 part 0.13 %).
#include "../verification/FlowTestSupport.hpp"

#include "solver/coupling/BodyCoupling.hpp"
#include "solver/motion/PointForce.hpp"
#include "solver/motion/SpringDamper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>

using namespace freerun;
using test::Vec3;

namespace {

constexpr double R = 0.5;                          // m
constexpr double V = 4.0 / 3.0 * M_PI * R * R * R; // m^3
const Vec3 centre(0.5, 0, 0);                      // of the sphere in the mesh as built

/// The sphere free in surge only (or as `constraints` say), at rest at `centre`, with the fluid at
/// rest on the far field.
struct CoupledSphere {
    mesh::Mesh m = test::smallSphereGrid(24, 12);
    flow::IncompressibleFlow fl;
    mesh::RigidMeshMotion meshMotion;
    std::optional<coupling::BodyCoupling> body;
    std::optional<flow::FlowDriver> driver;

    CoupledSphere(
        double nu, double outerTolerance, double mass, std::shared_ptr<const motion::LoadTerm> load,
        motion::Constraints constraints = motion::Constraints::onlyFree({motion::Dof::surge}),
        const std::string& relaxation = "aitken")
        : fl(m, test::sphereFlow(nu, outerTolerance)), meshMotion(m) {
        const std::size_t hull = test::stillFluidAroundSphere(fl);
        coupling::BodySpec spec;
        spec.name = "sphere";
        spec.patches = {hull};
        spec.mass.mass = mass;
        spec.mass.inertiaCg = motion::Mat3::Identity() * 0.4 * mass * R * R;
        spec.initial.position = centre;
        spec.constraints = std::move(constraints);
        spec.applied = {{"load", std::move(load)}};
        spec.relaxation = coupling::RelaxationSettings::fromName(relaxation, 0.5);
        spec.buoyancy = false;
        body.emplace(fl, meshMotion, std::move(spec));
        driver.emplace(fl);
        driver->add(*body);
    }
};

struct Release {
    std::vector<double> a; ///< m/s^2, at the end of each step
    int firstIterations = 0, laterIterations = 0;
    double maxResidual = 0;
    bool allConverged = true;
};

Release release(double massRatio, int steps) {
    const double mass = massRatio * V, F = 0.01; // N
    CoupledSphere s(1e-4, 1e-9, mass,
                    std::make_shared<const motion::PointForce>(motion::PointForce::constant(
                        Vec3(F, 0, 0), motion::ForceFrame::earth, Vec3::Zero())));
    Release r;
    for (int n = 0; n < steps; ++n) {
        const flow::StepResult st = s.driver->step(0.01);
        r.allConverged = r.allConverged && st.converged;
        r.a.push_back((F + s.body->fluidWrench()[0]) / mass);
        if (n == 0)
            r.firstIterations = s.body->iterations();
        else
            r.laterIterations = std::max(r.laterIterations, s.body->iterations());
        r.maxResidual = std::max(r.maxResidual, s.body->residual());
    }
    const double expected = F / (mass + 0.5 * V);
    std::printf("m/(rho V) = %.2f (%d cells): a(0+) = %.6f m/s^2 vs F/(m + rho V/2) = %.6f "
                "(%+.2f %%), implied C_a %.5f; a(%d dt) %+.2f %%; outer iterations %d in the "
                "first step, <= %d after it; coupling residual <= %.1e\n",
                massRatio, static_cast<int>(s.m.nCells), r.a.front(), expected,
                100 * (r.a.front() / expected - 1), (F / r.a.front() - mass) / V, steps,
                100 * (r.a.back() / expected - 1), r.firstIterations, r.laterIterations,
                r.maxResidual);
    return r;
}

void checkRelease(double massRatio) {
    const Release r = release(massRatio, 12);
    const double expected = 0.01 / (massRatio * V + 0.5 * V);
    EXPECT_NEAR(r.a.front(), expected, 0.03 * expected);
    EXPECT_LT(r.maxResidual, 1e-8);
    EXPECT_TRUE(r.allConverged);
    // smooth: no growing alternation in the acceleration
    for (std::size_t n = 2; n < r.a.size(); ++n) {
        const double d1 = r.a[n] - r.a[n - 1], d0 = r.a[n - 1] - r.a[n - 2];
        EXPECT_FALSE(d1 * d0 < 0 && std::abs(d1) > std::abs(d0)) << "step " << n;
    }
}

// (b) The light sphere (m/(rho V) = 0.1) free in all six DOFs, pushed by F = 0.01 N along
//     (1, 1, 1)/sqrt(3) at a point 0.25 m above its centre (a torque r x F): its
//     translational a(0+) along F within 3 % of F/(m + rho V/2) and within 1 deg of F's
//     direction (the mesh is a hull of revolution about x: sway and heave see slightly other
//     cells than surge), its angular acceleration at most the rigid body's |r x F|/I (the
//     viscous torque of the Stokes layer resists) and about F's torque axis, the coupling
//     converged in every step, no growing alternation in either. IQN-ILS: one matrix
//     for the six DOFs' different added masses (Aitken's single factor took 24-30 outer
//     iterations a step, IQN-ILS 16-27). Measured: a(0+) -0.26 %, 0.157 deg off F; angular
//     a(0+) 0.942 of |r x F|/I, 0.009 deg off its axis; <= 27 outer iterations, coupling
//     residual <= 6.4e-10.
TEST(AddedMassSphere, LightBodyFreeInEveryDofIsStable) {
    const double mass = 0.1 * V, F = 0.01, I = 0.4 * mass * R * R;
    const Vec3 dir = Vec3(1, 1, 1).normalized(), r(0, 0, 0.25);
    CoupledSphere s(1e-4, 1e-9, mass,
                    std::make_shared<const motion::PointForce>(
                        motion::PointForce::constant(F * dir, motion::ForceFrame::earth, r)),
                    motion::Constraints(), "iqn-ils");
    std::vector<double> a, alpha;
    bool converged = true;
    int iterations = 0;
    double residual = 0, angle = 0, axisAngle = 0;
    const Vec3 torque = r.cross(F * dir);
    for (int n = 0; n < 12; ++n) {
        const flow::StepResult st = s.driver->step(0.01);
        converged = converged && st.converged;
        iterations = std::max(iterations, s.body->iterations());
        residual = std::max(residual, s.body->residual());
        const motion::Vector6 acc = s.body->acceleration();
        const Vec3 lin = acc.head<3>(), ang = acc.tail<3>();
        a.push_back(lin.dot(dir));
        alpha.push_back(ang.norm());
        if (n == 0) {
            angle = std::acos(std::min(1.0, lin.normalized().dot(dir))) * 180 / M_PI;
            axisAngle =
                std::acos(std::min(1.0, ang.normalized().dot(torque.normalized()))) * 180 / M_PI;
        }
    }
    const double expected = F / (mass + 0.5 * V), rigid = torque.norm() / I;
    std::printf("m/(rho V) = 0.1, all DOFs free: a(0+) along F %+.2f %% of F/(m + rho V/2), "
                "%.3f deg off F; angular a(0+) %.4f rad/s^2 = %.3f of |r x F|/I, %.3f deg off "
                "its axis; <= %d outer iterations, coupling residual <= %.1e\n",
                100 * (a.front() / expected - 1), angle, alpha.front(), alpha.front() / rigid,
                axisAngle, iterations, residual);
    EXPECT_NEAR(a.front(), expected, 0.03 * expected);
    EXPECT_LT(angle, 1.0);
    EXPECT_LT(alpha.front(), rigid);
    EXPECT_GT(alpha.front(), 0.0);
    EXPECT_LT(axisAngle, 1.0);
    EXPECT_TRUE(converged);
    EXPECT_LT(residual, 1e-8);
    for (const auto* h : {&a, &alpha})
        for (std::size_t n = 2; n < h->size(); ++n) {
            const double d1 = (*h)[n] - (*h)[n - 1], d0 = (*h)[n - 1] - (*h)[n - 2];
            EXPECT_FALSE(d1 * d0 < 0 && std::abs(d1) > std::abs(d0)) << "step " << n;
        }
}

TEST(AddedMassSphere, NeutralBodyStartsWithHalfTheDisplacedMass) {
    checkRelease(1.0);
}

TEST(AddedMassSphere, LightBodyStartsWithHalfTheDisplacedMassStably) {
    checkRelease(0.1);
}

TEST(AddedMassSphere, SpringMountedPeriodCarriesStokesAddedMass) {
    const double omega = 2 * M_PI, delta = R / 20, nu = 0.5 * omega * delta * delta;
    const double Ca = 0.5 + 2.25 * delta / R, mass = V, k = omega * omega * (mass + Ca * V);
    const double A = 0.02 * R, xEq = centre.x() - A;
    motion::Vector6 stiffness = motion::Vector6::Zero(), equilibrium = motion::Vector6::Zero();
    stiffness[0] = k;
    equilibrium[0] = xEq;
    CoupledSphere s(nu, 1e-6, mass,
                    std::make_shared<const motion::SpringDamper>(stiffness, motion::Vector6::Zero(),
                                                                 equilibrium));

    const double T = 2 * M_PI * std::sqrt((mass + Ca * V) / k);
    const int perPeriod = 50, steps = 2 * perPeriod;
    const double dt = T / perPeriod;
    std::vector<double> x{A};
    int maxIterations = 0;
    double maxResidual = 0;
    bool allConverged = true;
    for (int n = 1; n <= steps; ++n) {
        const flow::StepResult st = s.driver->step(dt);
        allConverged = allConverged && st.converged;
        maxIterations = std::max(maxIterations, s.body->iterations());
        maxResidual = std::max(maxResidual, s.body->residual());
        x.push_back(s.body->state().position.x() - xEq);
    }
    // zero crossings of x - x_eq, linear between the steps
    std::vector<double> crossings;
    for (std::size_t i = 1; i < x.size(); ++i)
        if ((x[i - 1] < 0) != (x[i] < 0))
            crossings.push_back(dt * (static_cast<double>(i - 1) + x[i - 1] / (x[i - 1] - x[i])));
    ASSERT_GE(crossings.size(), 4u);
    // extremes of x (parabola through the largest |x| of a half period and its neighbours)
    std::vector<double> extremes{A};
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
        if (std::abs(x[i]) >= std::abs(x[i - 1]) && std::abs(x[i]) > std::abs(x[i + 1])) {
            const double c = 0.5 * (x[i + 1] + x[i - 1]) - x[i], b = 0.5 * (x[i + 1] - x[i - 1]);
            extremes.push_back(x[i] - b * b / (4 * c));
        }
    // the free decay e^{st} of the Stokes-Boussinesq-Basset equation (see the header)
    const double mu = nu; // rho = 1
    std::complex<double> root(0, omega);
    for (int it = 0; it < 50; ++it) {
        const std::complex<double> f = (mass + 0.5 * V) * root * root + 6 * M_PI * mu * R * root +
                                       6 * M_PI * R * R * std::sqrt(mu) * root * std::sqrt(root) +
                                       k,
                                   df = 2 * (mass + 0.5 * V) * root + 6 * M_PI * mu * R +
                                        9 * M_PI * R * R * std::sqrt(mu) * std::sqrt(root);
        root -= f / df;
    }
    const double decay = std::exp(2 * M_PI * root.real() / root.imag());
    const double ratio = std::abs(extremes.at(2) / extremes[0]);
    const double period = crossings[3] - crossings[1], first = crossings[2] - crossings[0];
    const double potential = 2 * M_PI * std::sqrt((mass + 0.5 * V) / k);
    std::printf("spring-mounted sphere (%d cells, nu %.4e): period (crossings 1-3) %.5f s vs "
                "2 pi sqrt((m + m_a)/k) = %.5f s (%+.2f %%; crossings 0-2 %+.2f %%; with C_a = "
                "1/2 %.5f s); free decay's root: period %.5f s, amplitude ratio over a period "
                "%.4f, measured %.4f (%+.2f %%); outer iterations <= %d, coupling residual <= "
                "%.1e\n",
                static_cast<int>(s.m.nCells), nu, period, T, 100 * (period / T - 1),
                100 * (first / T - 1), potential, 2 * M_PI / root.imag(), decay, ratio,
                100 * (ratio / decay - 1), maxIterations, maxResidual);
    EXPECT_NEAR(period, T, 0.01 * T);
    EXPECT_NEAR(ratio, decay, 0.02 * decay);
    EXPECT_LT(maxResidual, 1e-6);
    EXPECT_TRUE(allConverged);
}

} // namespace

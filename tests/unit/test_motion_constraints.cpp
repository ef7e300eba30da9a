// DOF constraints in earth axes (solver/motion/Constraints.hpp, translationFrame): a body
// pitching with its depth held (earth z) against the same body with body heave held, a
// body towed along earth x at a given speed while it swings as a pendulum, the reaction
// that holds the depth of a pitched body under its weight, and the body-axes default.
#include "MotionBodies.hpp"
#include "solver/motion/BackwardDifferenceIntegrator.hpp"
#include "solver/motion/Hydrostatics.hpp"
#include "solver/motion/Integrators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace freerun::motion;
using freerun::testing::diagonalBody;

namespace {

// whole steps of the CFD coupling's integrator: BDF1 first, then BDF2, sub-iterations
// converged
struct Bdf2Stepper {
    explicit Bdf2Stepper(BackwardDifferenceIntegrator integrator) : bdf(std::move(integrator)) {}
    BackwardDifferenceIntegrator bdf;
    RigidBodyState prev;
    bool first = true;
    RigidBodyState operator()(const RigidBodyState& s, double t, double dt) {
        BackwardDifferenceIntegrator::Coefficients c;
        if (!first) c = {1.5, 2.0, -0.5};
        bdf.beginStep(s, t, dt, c, first ? s : prev);
        for (int k = 0; k < 200 && (k == 0 || bdf.correction() > 1e-15); ++k) bdf.predict();
        first = false;
        prev = s;
        return bdf.accept();
    }
};

// the pitching body: CG at the reference point, pitch angle theta0, pitch rate q0, speed U0
// along body x; sway, roll and yaw held (in whichever frame the translations are)
constexpr double pitchMass = 50.0, theta0 = 0.2, q0 = 0.3, speed0 = 2.0, depth0 = -3.0;

RigidBody pitchingBody() {
    return RigidBody(diagonalBody(pitchMass, {2.0, 8.0, 8.5}));
}

RigidBodyState pitchingStart() {
    RigidBodyState s;
    s.position = {0.0, 0.0, depth0};
    s.attitude = quaternionFromEulerZyx(0.0, theta0, 0.0);
    s.linearVelocity = {speed0, 0.0, 0.0};
    s.angularVelocity = {0.0, q0, 0.0};
    return s;
}

struct PitchRun {
    double maxDepthChange = 0.0;   // max |z - z0|, m
    double maxVxError = 0.0;       // max |earth x velocity - its initial value|, m/s
    double maxAttitudeError = 0.0; // max angle to Ry(theta0 + q0 t), rad
    double finalDepth = 0.0;       // z at the end, m
};

// (the start as the constraints leave it: BDF2's first history state)
template <class Stepper>
PitchRun pitch(Stepper step, const Constraints& c, double vx0, double dt, int n) {
    PitchRun r;
    RigidBodyState s = pitchingStart();
    c.apply(s, 0.0);
    for (int i = 0; i < n; ++i) {
        s = step(s, i * dt, dt);
        const double t = (i + 1) * dt;
        r.maxDepthChange = std::max(r.maxDepthChange, std::abs(s.position.z() - depth0));
        r.maxVxError =
            std::max(r.maxVxError, std::abs((s.rotation() * s.linearVelocity).x() - vx0));
        r.maxAttitudeError =
            std::max(r.maxAttitudeError,
                     s.attitude.angularDistance(quaternionFromEulerZyx(0.0, theta0 + q0 * t, 0.0)));
    }
    r.finalDepth = s.position.z();
    return r;
}

} // namespace

// Earth z held, earth x free, pitch free, under gravity; 5 s at dt = 1e-3 s (theta from
// 0.2 to 1.7 rad). The constraint holds the depth; gravity and the constraint act at the CG,
// so nothing turns the body (q stays q0) or pushes it along earth x (its earth x velocity
// stays U0 cos(theta0), what remains of the body velocity once its earth z part is removed).
// With body heave held instead (no gravity, else it drives surge), u stays U0 and the body
// dives along its pitching x axis: z(t) = z0 + U0 (cos(theta0 + q0 t) - cos theta0) / q0,
// -7.39 m at 5 s. Measured: earth depth change 0 (RK4 and BDF2); earth x velocity 2.1e-12 m/s
// (RK4, round-off), 1.3e-7 m/s (BDF2, its truncation of v_dot = -w x v); attitude 1.7e-14,
// 1.1e-13 rad; body-heave z error 3.0e-14 m (RK4), 2.2e-7 m (BDF2).
TEST(MotionConstraints, EarthDepthHeldWhilePitching) {
    const double dt = 1e-3;
    const int n = 5000;
    const double vx0 = speed0 * std::cos(theta0);
    Loads gravity;
    gravity.emplace<Gravity>();
    Constraints earth = Constraints::onlyFree({Dof::surge, Dof::pitch});
    earth.translationFrame(Frame::earth);
    EXPECT_EQ(earth.translationFrame(), Frame::earth);

    const RungeKutta4 rk(pitchingBody(), earth, gravity);
    const PitchRun a =
        pitch([&](const RigidBodyState& s, double t, double h) { return rk.step(s, t, h); }, earth,
              vx0, dt, n);
    Bdf2Stepper bdf({pitchingBody(), earth, gravity});
    const PitchRun b = pitch(bdf, earth, vx0, dt, n);
    std::printf("earth z held: RK4 |dz| %.3e m, |dvx| %.3e m/s, attitude %.3e rad; "
                "BDF2 |dz| %.3e m, |dvx| %.3e m/s, attitude %.3e rad\n",
                a.maxDepthChange, a.maxVxError, a.maxAttitudeError, b.maxDepthChange, b.maxVxError,
                b.maxAttitudeError);
    EXPECT_LT(a.maxDepthChange, 1e-12);
    EXPECT_LT(b.maxDepthChange, 1e-12);
    EXPECT_LT(a.maxVxError, 1e-11); // round-off, accumulated over 5000 steps
    EXPECT_LT(b.maxVxError, 1e-6);
    EXPECT_LT(a.maxAttitudeError, 1e-12);
    EXPECT_LT(b.maxAttitudeError, 1e-12);

    // the same body with body-frame heave held
    const Constraints body = Constraints::onlyFree({Dof::surge, Dof::pitch});
    const double zExact =
        depth0 + speed0 * (std::cos(theta0 + q0 * n * dt) - std::cos(theta0)) / q0;
    const RungeKutta4 rkBody(pitchingBody(), body, Loads());
    const PitchRun c =
        pitch([&](const RigidBodyState& s, double t, double h) { return rkBody.step(s, t, h); },
              body, vx0, dt, n);
    Bdf2Stepper bdfBody({pitchingBody(), body, Loads()});
    const PitchRun d = pitch(bdfBody, body, vx0, dt, n);
    std::printf("body heave held: z(5 s) - z0 = %.6f m (exact %.6f); error RK4 %.3e, BDF2 %.3e m\n",
                c.finalDepth - depth0, zExact - depth0, std::abs(c.finalDepth - zExact),
                std::abs(d.finalDepth - zExact));
    EXPECT_GT(c.maxDepthChange, 2.0);
    EXPECT_GT(d.maxDepthChange, 2.0);
    EXPECT_LT(std::abs(c.finalDepth - zExact), 1e-10);
    EXPECT_LT(std::abs(d.finalDepth - zExact), 1e-5);
}

// A carriage tows the reference point along earth x at U = 1.5 m/s (earth y, z held, roll and
// yaw held) while the body, its CG 0.2 m below the reference point, swings in pitch from
// theta = 0.35 rad as a pendulum in the carriage's (inertial) frame. At every step the earth
// velocity of the reference point is (U, 0, 0), so the body velocities are
// R^T (U, 0, 0) = (U cos theta, 0, U sin theta) (R = Ry(theta), z up: theta > 0 bow down),
// and the pendulum's energy 1/2 I_o,yy q^2 + m g (R r_g)_z is conserved (RK4, dt = 1e-3 s,
// 5 s: about two periods). Measured: velocities to 4.4e-16 m/s (both integrators), energy
// relative 2.3e-15 (RK4).
TEST(MotionConstraints, TowedAlongEarthXWhilePitching) {
    const double m = 40.0, zg = -0.2, iyyG = 8.0, speed = 1.5, dt = 1e-3;
    const RigidBody body(diagonalBody(m, {2.0, iyyG, 8.5}, {0.0, 0.0, zg}));
    Constraints towed = Constraints::onlyFree({Dof::pitch});
    towed.translationFrame(Frame::earth).prescribe(Dof::surge, [=](double) { return speed; });
    Loads gravity;
    gravity.emplace<Gravity>();
    const RungeKutta4 rk(body, towed, gravity);
    Bdf2Stepper bdf({body, towed, gravity});

    const auto energy = [&](const RigidBodyState& s) {
        const double iyyO = iyyG + m * zg * zg;
        const double q = s.angularVelocity.y();
        return 0.5 * iyyO * q * q + m * standardGravity * (s.rotation() * Vec3(0, 0, zg)).z();
    };
    RigidBodyState start;
    start.attitude = quaternionFromEulerZyx(0.0, 0.35, 0.0);
    RigidBodyState a = start, b = start;
    const double e0 = energy(start); // (its velocity set by the constraints is not in it)
    double velocityError = 0.0, energyError = 0.0, thetaMin = 1.0, thetaMax = -1.0;
    for (int i = 0; i < 5000; ++i) {
        a = rk.step(a, i * dt, dt);
        b = bdf(b, i * dt, dt);
        for (const RigidBodyState* s : {&a, &b}) {
            const double theta = eulerAnglesZyx(s->attitude)[1];
            const Vec3 ve = s->rotation() * s->linearVelocity;
            velocityError = std::max({velocityError, std::abs(ve.x() - speed), std::abs(ve.y()),
                                      std::abs(ve.z()),
                                      std::abs(s->linearVelocity.x() - speed * std::cos(theta)),
                                      std::abs(s->linearVelocity.y()),
                                      std::abs(s->linearVelocity.z() - speed * std::sin(theta))});
        }
        const double theta = eulerAnglesZyx(a.attitude)[1];
        thetaMin = std::min(thetaMin, theta);
        thetaMax = std::max(thetaMax, theta);
        energyError = std::max(energyError, std::abs(energy(a) - e0) / std::abs(e0));
    }
    std::printf("towed at U: max velocity error %.3e m/s, energy %.3e (relative), theta in "
                "[%.4f, %.4f] rad, x(5 s) = %.12f m\n",
                velocityError, energyError, thetaMin, thetaMax, a.position.x());
    EXPECT_LT(velocityError, 1e-12);
    EXPECT_LT(energyError, 1e-10);
    EXPECT_NEAR(thetaMin, -0.35, 1e-3); // it swings through to the other side
    EXPECT_NEAR(a.position.x(), speed * 5.0, 1e-12);
    EXPECT_NEAR(b.position.x(), speed * 5.0, 1e-12);
    EXPECT_NEAR(a.position.z(), 0.0, 1e-12);
}

// A body at rest under its weight, pitched 0.3 rad and yawed 0.5 rad, CG at the reference
// point, its depth held in earth axes and all else free: nothing moves (a = 0), and the
// reaction is the force (0, 0, +m g) in the earth frame, the weight's opposite, with no
// moment. With body heave held instead, the reaction is m g cos(theta) along body z and the
// body slides down its x axis at g sin(theta). Measured: the reaction's earth z is m g to
// 1e-13 N of 392.266 N, its earth y 1.4e-14 N, |a| 5.3e-16.
TEST(MotionConstraints, ReactionHoldingDepthBalancesWeight) {
    const double m = 40.0, theta = 0.3;
    const RigidBody body(diagonalBody(m, {2.0, 8.0, 8.5}));
    Loads gravity;
    gravity.emplace<Gravity>();
    RigidBodyState s;
    s.attitude = quaternionFromEulerZyx(0.0, theta, 0.5);
    const Vector6 rhs = gravity.wrench(body, s, 0.0); // at rest, C(nu) nu = 0
    const Vec3 weight(0.0, 0.0, -m * standardGravity);

    Constraints earth;
    earth.translationFrame(Frame::earth).fix(Dof::heave);
    const Vector6 a = earth.accelerations(body.massMatrix(), rhs, s, 0.0);
    const Vector6 r = earth.reactions(body.massMatrix(), rhs, s, a);
    const Vec3 force = s.rotation() * r.head<3>();
    std::printf("earth z held: |a| %.3e, reaction (earth) %.15f %.15f %.15f N, moment %.3e\n",
                a.norm(), force.x(), force.y(), force.z(), r.tail<3>().norm());
    const double tol = 1e-12 * m * standardGravity;
    EXPECT_LT(a.norm(), 1e-12);
    EXPECT_NEAR(force.z(), m * standardGravity, tol);
    EXPECT_LT((force + weight).norm(), tol);
    EXPECT_LT(r.tail<3>().norm(), tol);

    Constraints bodyAxes;
    bodyAxes.fix(Dof::heave);
    const Vector6 ab = bodyAxes.accelerations(body.massMatrix(), rhs, s, 0.0);
    const Vector6 rb = bodyAxes.reactions(body.massMatrix(), rhs, s, ab);
    EXPECT_NEAR(ab[0], standardGravity * std::sin(theta), 1e-12);
    EXPECT_NEAR(rb[2], m * standardGravity * std::cos(theta), tol);
    EXPECT_LT((rb - wrench({0.0, 0.0, rb[2]}, Vec3::Zero())).norm(), tol);
}

// The body-axes default, and where the two frames part. At a level attitude with w = 0 the
// earth-axes constraints (here: heave, roll held; a prescribed surge) are those of body axes
// for a body that does not rotate, and give the same accelerations exactly; once it pitches
// (q = 0.4 rad/s at u = 2 m/s) holding earth z asks for w_dot = -(w x v)_z = q u = 0.8 m/s^2,
// holding body heave for w_dot = 0. The body-axes path is the old one: the other motion tests
// run unchanged (and an RK4/CN/BDF2 trajectory with prescribed, fixed and free DOFs agreed
// bit for bit before and after the earth-axes option was added).
TEST(MotionConstraints, BodyAxesDefaultAndLevelAttitude) {
    const RigidBody body(diagonalBody(12.0, {2.0, 3.0, 4.0}, {0.05, -0.02, -0.1}));
    Constraints bodyAxes;
    EXPECT_EQ(bodyAxes.translationFrame(), Frame::body);
    bodyAxes.fix(Dof::heave)
        .fix(Dof::roll)
        .prescribe(
            Dof::surge, [](double t) { return 2.0 + t; }, [](double) { return 1.0; });
    Constraints earth = bodyAxes;
    earth.translationFrame(Frame::earth);

    RigidBodyState s;
    s.linearVelocity = {2.0, 0.3, 0.0};
    s.angularVelocity = {0.0, 0.0, 0.0};
    Vector6 rhs;
    rhs << 3.0, -1.0, 5.0, 0.2, -0.7, 0.4;
    const Vector6 ab = bodyAxes.accelerations(body.massMatrix(), rhs, s, 0.0);
    const Vector6 ae = earth.accelerations(body.massMatrix(), rhs, s, 0.0);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(ab[i], ae[i]) << "component " << i;
    EXPECT_EQ(ab[0], 1.0);
    EXPECT_EQ(ab[2], 0.0);

    RigidBodyState pitching;
    pitching.linearVelocity = {2.0, 0.0, 0.0};
    pitching.angularVelocity = {0.0, 0.4, 0.0};
    Constraints depth = Constraints::onlyFree({Dof::surge, Dof::heave, Dof::pitch});
    depth.translationFrame(Frame::earth).fix(Dof::heave);
    const Constraints heave = Constraints::onlyFree({Dof::surge, Dof::pitch});
    const RigidBody round(diagonalBody(12.0, {2.0, 3.0, 4.0}));
    const Vector6 zero = Vector6::Zero();
    EXPECT_NEAR(depth.accelerations(round.massMatrix(), zero, pitching, 0.0)[2], 0.8, 1e-15);
    EXPECT_EQ(heave.accelerations(round.massMatrix(), zero, pitching, 0.0)[2], 0.0);

    // apply: the earth velocity's constrained components, mapped back to body axes
    RigidBodyState pitched;
    pitched.attitude = quaternionFromEulerZyx(0.0, 0.6, 0.0);
    pitched.linearVelocity = {1.0, 0.5, -2.0};
    depth.apply(pitched, 0.0);
    const Vec3 ve = pitched.rotation() * pitched.linearVelocity;
    const Vec3 ve0 = pitched.rotation() * Vec3(1.0, 0.5, -2.0);
    EXPECT_NEAR(ve.x(), ve0.x(), 1e-15);
    EXPECT_NEAR(ve.y(), 0.0, 1e-15);
    EXPECT_NEAR(ve.z(), 0.0, 1e-15);
}

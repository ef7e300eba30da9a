#include "solver/motion/BackwardDifferenceIntegrator.hpp"

#include "solver/motion/Integrators.hpp"

#include <cmath>
#include <string>

namespace freerun::motion {

BackwardDifferenceIntegrator::BackwardDifferenceIntegrator(RigidBody body, Constraints constraints,
                                                           Loads loads)
    : body_(std::move(body)), constraints_(std::move(constraints)), loads_(std::move(loads)) {}

void BackwardDifferenceIntegrator::beginStep(const RigidBodyState& s0, double t0, double dt,
                                             Coefficients c, const RigidBodyState& sPrev,
                                             const Vector6& extraOld) {
    if (!std::isfinite(t0) || !std::isfinite(dt) || !(dt > 0.0))
        throw MotionError("integrator: the time step must be positive and finite (dt = " +
                          std::to_string(dt) + ")");
    if (!(c.c0 > 0) || std::abs(c.c0 - c.c1 - c.c2) > 1e-12 * c.c0)
        throw MotionError(
            "backward difference: c0 - c1 - c2 must vanish (c0 = " + std::to_string(c.c0) +
            ", c1 = " + std::to_string(c.c1) + ", c2 = " + std::to_string(c.c2) + ")");
    c_ = c;
    s0_ = s0;
    s0_.normalise();
    constraints_.apply(s0_, t0);
    sPrev_ = sPrev;
    sPrev_.normalise();
    psiPrev_ = c_.c2 != 0 ? quaternionToRotationVector(s0_.attitude.conjugate() * sPrev_.attitude)
                          : Vec3::Zero();
    t0_ = t0;
    dt_ = dt;
    iterations_ = 0;
    correction_ = 0;
    inStep_ = true;
    s1_ = s0_;
    // explicit predictor: the acceleration at s0 carried over the step
    const Vector6 a0 =
        body_.derivative(s0_, loads_.wrench(body_, s0_, t0) + extraOld, constraints_, t0)
            .acceleration;
    update(s0_.nu() + dt * a0);
}

// the pose at t1 that the backward difference gives for the velocities nu1
void BackwardDifferenceIntegrator::update(const Vector6& nu1) {
    // the rates' constraints (body axes) first, the attitude from them, then those of the
    // velocities, which in earth axes refer to the new attitude
    s1_.setNu(nu1);
    constraints_.apply(s1_, t0_ + dt_);
    const double c0 = c_.c0, c1 = c_.c1, c2 = c_.c2;
    const Vec3 psi = (dt_ * s1_.angularVelocity + c2 * psiPrev_) / c0;
    s1_.attitude = s0_.attitude * rotationVectorToQuaternion(psi);
    s1_.normalise();
    s1_.linearVelocity = nu1.head<3>();
    constraints_.apply(s1_, t0_ + dt_);
    s1_.position =
        (dt_ * (s1_.rotation() * s1_.linearVelocity) + c1 * s0_.position + c2 * sPrev_.position) /
        c0;
}

const RigidBodyState& BackwardDifferenceIntegrator::predict(const Vector6& extraNew) {
    if (!inStep_) throw MotionError("backward difference: predict called outside a step");
    const double t1 = t0_ + dt_;
    a1_ = body_.derivative(s1_, loads_.wrench(body_, s1_, t1) + extraNew, constraints_, t1)
              .acceleration;
    const Vector6 nuOld = s1_.nu();
    update((dt_ * a1_ + c_.c1 * s0_.nu() + c_.c2 * sPrev_.nu()) / c_.c0);
    correction_ = (s1_.nu() - nuOld).cwiseAbs().maxCoeff() / (1.0 + s1_.nu().cwiseAbs().maxCoeff());
    ++iterations_;
    return s1_;
}

RigidBodyState BackwardDifferenceIntegrator::accept() {
    if (!inStep_) throw MotionError("backward difference: accept called outside a step");
    inStep_ = false;
    return s1_;
}

} // namespace freerun::motion

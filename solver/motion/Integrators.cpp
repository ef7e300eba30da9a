#include "solver/motion/Integrators.hpp"

#include <cmath>
#include <string>

namespace freerun::motion {

namespace {

void checkStep(double t, double dt) {
    if (!std::isfinite(t) || !std::isfinite(dt) || !(dt > 0.0))
        throw MotionError("integrator: the time step must be positive and finite (dt = " +
                          std::to_string(dt) + ")");
}

RigidBodyState advance(const RigidBodyState& s, const StateDerivative& d, double h) {
    RigidBodyState r;
    r.position = s.position + h * d.positionRate;
    const Eigen::Quaterniond& q = s.attitude;
    r.attitude = Eigen::Quaterniond(q.w() + h * d.attitudeRate[0], q.x() + h * d.attitudeRate[1],
                                    q.y() + h * d.attitudeRate[2], q.z() + h * d.attitudeRate[3]);
    r.setNu(s.nu() + h * d.acceleration);
    return r;
}

} // namespace

Eigen::Quaterniond rotationVectorToQuaternion(const Vec3& phi) {
    const double angle = phi.norm();
    if (angle < 1e-300) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}

Vec3 quaternionToRotationVector(const Eigen::Quaterniond& q) {
    // the shorter way round: q and -q are the same rotation
    Eigen::Quaterniond u = q.normalized();
    if (u.w() < 0) u.coeffs() = -u.coeffs();
    const double s = u.vec().norm();
    if (s < 1e-300) return Vec3::Zero();
    const double angle = 2 * std::atan2(s, u.w());
    return angle / s * u.vec();
}

RungeKutta4::RungeKutta4(RigidBody body, Constraints constraints, Loads loads)
    : body_(std::move(body)), constraints_(std::move(constraints)), loads_(std::move(loads)) {}

StateDerivative RungeKutta4::rate(const RigidBodyState& s, double t) const {
    return body_.derivative(s, loads_.wrench(body_, s, t), constraints_, t);
}

RigidBodyState RungeKutta4::step(const RigidBodyState& s, double t, double dt) const {
    checkStep(t, dt);
    RigidBodyState s0 = s;
    constraints_.apply(s0, t);
    const StateDerivative k1 = rate(s0, t);
    RigidBodyState s2 = advance(s0, k1, 0.5 * dt);
    constraints_.apply(s2, t + 0.5 * dt);
    const StateDerivative k2 = rate(s2, t + 0.5 * dt);
    RigidBodyState s3 = advance(s0, k2, 0.5 * dt);
    constraints_.apply(s3, t + 0.5 * dt);
    const StateDerivative k3 = rate(s3, t + 0.5 * dt);
    RigidBodyState s4 = advance(s0, k3, dt);
    constraints_.apply(s4, t + dt);
    const StateDerivative k4 = rate(s4, t + dt);

    StateDerivative k;
    k.positionRate =
        (k1.positionRate + 2 * k2.positionRate + 2 * k3.positionRate + k4.positionRate) / 6.0;
    k.attitudeRate =
        (k1.attitudeRate + 2 * k2.attitudeRate + 2 * k3.attitudeRate + k4.attitudeRate) / 6.0;
    k.acceleration =
        (k1.acceleration + 2 * k2.acceleration + 2 * k3.acceleration + k4.acceleration) / 6.0;
    RigidBodyState r = advance(s0, k, dt);
    r.normalise();
    constraints_.apply(r, t + dt);
    return r;
}

CrankNicolson::CrankNicolson(RigidBody body, Constraints constraints, Loads loads)
    : CrankNicolson(std::move(body), std::move(constraints), std::move(loads), Settings{}) {}

CrankNicolson::CrankNicolson(RigidBody body, Constraints constraints, Loads loads,
                             Settings settings)
    : body_(std::move(body)), constraints_(std::move(constraints)), loads_(std::move(loads)),
      settings_(settings) {
    if (settings_.maxIterations < 1)
        throw MotionError("CrankNicolson: maxIterations must be at least 1");
    if (!(settings_.tolerance > 0.0))
        throw MotionError("CrankNicolson: the tolerance must be positive");
    if (!(settings_.relaxation > 0.0 && settings_.relaxation <= 1.0))
        throw MotionError("CrankNicolson: the relaxation factor must be in (0, 1]");
}

void CrankNicolson::beginStep(const RigidBodyState& s0, double t0, double dt,
                              const Vector6& extraOld) {
    checkStep(t0, dt);
    s0_ = s0;
    s0_.normalise();
    constraints_.apply(s0_, t0);
    t0_ = t0;
    dt_ = dt;
    a0_ = body_.derivative(s0_, loads_.wrench(body_, s0_, t0) + extraOld, constraints_, t0)
              .acceleration;
    iterations_ = 0;
    correction_ = 0.0;
    inStep_ = true;
    update(s0_.nu() + dt * a0_); // explicit predictor
}

// the state at t1 for the new-time velocities nu1 (constrained entries overwritten)
void CrankNicolson::update(const Vector6& nu1) {
    // the rates' constraints (body axes) first, the attitude from them, then those of the
    // velocities, which in earth axes refer to the new attitude
    s1_.setNu(nu1);
    constraints_.apply(s1_, t0_ + dt_);
    const Vec3 meanOmega = 0.5 * (s0_.angularVelocity + s1_.angularVelocity);
    s1_.attitude = s0_.attitude * rotationVectorToQuaternion(dt_ * meanOmega);
    s1_.normalise();
    s1_.linearVelocity = nu1.head<3>();
    constraints_.apply(s1_, t0_ + dt_);
    s1_.position =
        s0_.position +
        0.5 * dt_ * (s0_.rotation() * s0_.linearVelocity + s1_.rotation() * s1_.linearVelocity);
}

const RigidBodyState& CrankNicolson::predict(const Vector6& extraNew) {
    if (!inStep_) throw MotionError("CrankNicolson::predict called outside a step");
    const double t1 = t0_ + dt_;
    const Vector6 a1 =
        body_.derivative(s1_, loads_.wrench(body_, s1_, t1) + extraNew, constraints_, t1)
            .acceleration;
    const Vector6 nuOld = s1_.nu();
    const Vector6 nuTrap = s0_.nu() + 0.5 * dt_ * (a0_ + a1);
    const Vector6 nuNew = nuOld + settings_.relaxation * (nuTrap - nuOld);
    update(nuNew);
    correction_ = (s1_.nu() - nuOld).cwiseAbs().maxCoeff() / (1.0 + s1_.nu().cwiseAbs().maxCoeff());
    ++iterations_;
    return s1_;
}

RigidBodyState CrankNicolson::accept() {
    if (!inStep_) throw MotionError("CrankNicolson::accept called outside a step");
    inStep_ = false;
    return s1_;
}

RigidBodyState CrankNicolson::step(const RigidBodyState& s0, double t0, double dt) {
    beginStep(s0, t0, dt);
    for (int it = 0; it < settings_.maxIterations; ++it) {
        predict();
        if (correction_ <= settings_.tolerance) return accept();
    }
    inStep_ = false;
    throw MotionError("CrankNicolson: sub-iterations did not converge in " +
                      std::to_string(settings_.maxIterations) + " iterations (correction " +
                      std::to_string(correction_) + "); reduce the time step or relax");
}

} // namespace freerun::motion

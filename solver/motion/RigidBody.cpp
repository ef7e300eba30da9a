#include "solver/motion/RigidBody.hpp"

#include "solver/motion/Constraints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace freerun::motion {

namespace {

void checkInertia(const Mat3& inertia) {
    const double scale = inertia.cwiseAbs().maxCoeff();
    if (!inertia.allFinite() || !(scale > 0.0))
        throw MotionError("RigidBody: the inertia tensor about the CG must be finite and non-zero");
    if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        throw MotionError("RigidBody: the inertia tensor about the CG must be symmetric");
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
    const Vec3 l = eig.eigenvalues(); // ascending
    if (!(l[0] > 0.0)) {
        std::ostringstream os;
        os << "RigidBody: the inertia tensor about the CG must be positive definite; its "
              "principal moments are "
           << l.transpose() << " kg m^2";
        throw MotionError(os.str());
    }
    // a real mass distribution has I1 + I2 >= I3 for its principal moments
    if (l[0] + l[1] < l[2] * (1.0 - 1e-12)) {
        std::ostringstream os;
        os << "RigidBody: principal moments " << l.transpose()
           << " kg m^2 violate the triangle inequality I1 + I2 >= I3";
        throw MotionError(os.str());
    }
}

} // namespace

RigidBody::RigidBody(const MassProperties& properties) : properties_(properties) {
    const double m = properties_.mass;
    if (!std::isfinite(m) || !(m > 0.0))
        throw MotionError("RigidBody: the mass must be positive and finite");
    if (!properties_.centreOfGravity.allFinite() || !properties_.centreOfBuoyancy.allFinite())
        throw MotionError("RigidBody: centre of gravity and buoyancy must be finite");
    if (!std::isfinite(properties_.displacedVolume) || properties_.displacedVolume < 0.0)
        throw MotionError("RigidBody: the displaced volume must be finite and >= 0");
    checkInertia(properties_.inertiaCg);

    const Mat3 sg = skew(properties_.centreOfGravity);
    inertiaOrigin_ = properties_.inertiaCg - m * sg * sg; // parallel-axis theorem
    massMatrix_.topLeftCorner<3, 3>() = m * Mat3::Identity();
    massMatrix_.topRightCorner<3, 3>() = -m * sg;
    massMatrix_.bottomLeftCorner<3, 3>() = m * sg;
    massMatrix_.bottomRightCorner<3, 3>() = inertiaOrigin_;
    massFactor_.compute(massMatrix_);
}

Matrix6 RigidBody::coriolisMatrix(const Vector6& nu) const {
    const double m = properties_.mass;
    const Mat3 sw = skew(nu.tail<3>());
    const Mat3 sg = skew(properties_.centreOfGravity);
    Matrix6 c;
    c.topLeftCorner<3, 3>() = m * sw;
    c.topRightCorner<3, 3>() = -m * sw * sg;
    c.bottomLeftCorner<3, 3>() = m * sg * sw;
    c.bottomRightCorner<3, 3>() = -skew(inertiaOrigin_ * nu.tail<3>());
    return c;
}

// C_RB(nu) nu without forming the matrix
Vector6 RigidBody::coriolisForce(const Vector6& nu) const {
    const double m = properties_.mass;
    const Vec3 v = nu.head<3>();
    const Vec3 w = nu.tail<3>();
    const Vec3& rg = properties_.centreOfGravity;
    const Vec3 wxv = w.cross(v);
    const Vec3 force = m * (wxv + w.cross(w.cross(rg)));
    const Vec3 moment = m * rg.cross(wxv) + w.cross(inertiaOrigin_ * w);
    return wrench(force, moment);
}

void RigidBody::kinematics(const RigidBodyState& s, StateDerivative& d) const {
    d.positionRate = s.rotation() * s.linearVelocity;
    // q_dot = 1/2 q (x) (0, w), components (w, x, y, z)
    const Eigen::Quaterniond& q = s.attitude;
    const Vec3& w = s.angularVelocity;
    d.attitudeRate << -0.5 * (q.x() * w.x() + q.y() * w.y() + q.z() * w.z()),
        0.5 * (q.w() * w.x() + q.y() * w.z() - q.z() * w.y()),
        0.5 * (q.w() * w.y() + q.z() * w.x() - q.x() * w.z()),
        0.5 * (q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
}

StateDerivative RigidBody::derivative(const RigidBodyState& s, const Vector6& tau) const {
    StateDerivative d;
    kinematics(s, d);
    d.acceleration = massFactor_.solve(tau - coriolisForce(s.nu()));
    return d;
}

StateDerivative RigidBody::derivative(const RigidBodyState& s, const Vector6& tau,
                                      const Constraints& constraints, double t) const {
    StateDerivative d;
    kinematics(s, d);
    d.acceleration = constraints.accelerations(massMatrix_, tau - coriolisForce(s.nu()), s, t);
    return d;
}

double RigidBody::kineticEnergy(const RigidBodyState& s) const {
    const Vector6 nu = s.nu();
    return 0.5 * nu.dot(massMatrix_ * nu);
}

Vec3 RigidBody::linearMomentum(const RigidBodyState& s) const {
    const Vec3 vg = s.linearVelocity + s.angularVelocity.cross(properties_.centreOfGravity);
    return properties_.mass * (s.rotation() * vg);
}

Vec3 RigidBody::angularMomentum(const RigidBodyState& s) const {
    const Mat3 r = s.rotation();
    const Vec3 xg = s.position + r * properties_.centreOfGravity;
    return xg.cross(linearMomentum(s)) + r * (properties_.inertiaCg * s.angularVelocity);
}

Vec3 RigidBody::pointPosition(const RigidBodyState& s, const Vec3& bodyPoint) const {
    return s.position + s.rotation() * bodyPoint;
}

Vec3 eulerAnglesZyx(const Eigen::Quaterniond& q) {
    const Mat3 r = q.normalized().toRotationMatrix();
    const double roll = std::atan2(r(2, 1), r(2, 2));
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    return {roll, pitch, yaw};
}

Vec3 eulerAnglesZyxDegrees(const Eigen::Quaterniond& q) {
    return eulerAnglesZyx(q) * (180.0 / std::numbers::pi);
}

Eigen::Quaterniond quaternionFromEulerZyx(double roll, double pitch, double yaw) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

} // namespace freerun::motion

#pragma once
// Small dense types of the 6-DOF module and the error it throws.
//
// Generalised vectors follow Fossen (2011) §2: nu = [u v w p q r] (body-frame linear and
// angular velocity of the reference point) and tau = [X Y Z K M N] (body-frame force and
// moment about the reference point).

#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace freerun::motion {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// The six degrees of freedom, in the order of nu and tau.
enum class Dof { surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5 };

inline constexpr int index(Dof d) {
    return static_cast<int>(d);
}

/// The frame a vector is resolved in: the earth-fixed inertial frame or the body frame.
enum class Frame { earth, body };

/// Bad input to the motion module (non-physical mass properties, ill-formed tables, ...).
class MotionError : public std::runtime_error {
public:
    explicit MotionError(const std::string& what) : std::runtime_error(what) {}
};

/// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b) (Fossen's S(a)).
inline Mat3 skew(const Vec3& a) {
    Mat3 s;
    s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return s;
}

/// A generalised force from a force and a moment (both body frame).
inline Vector6 wrench(const Vec3& force, const Vec3& moment) {
    Vector6 w;
    w << force, moment;
    return w;
}

} // namespace freerun::motion

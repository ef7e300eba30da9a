#pragma once
// A rigid body whose Newton-Euler equations are written about its reference point o (the
// origin of the body frame), not about the centre of gravity, as in Fossen (2011),
// "Handbook of Marine Craft Hydrodynamics and Motion Control", §3.3:
//
//     M_RB nu_dot + C_RB(nu) nu = tau,            nu = [u v w p q r], tau = [X Y Z K M N]
//
//     M_RB = [ m I3        -m S(r_g) ]            I_o = I_g - m S(r_g)^2 (parallel axes)
//            [ m S(r_g)     I_o      ]
//
//     C_RB = [ m S(w)         -m S(w) S(r_g) ]    (w = [p q r]; the parametrisation that
//            [ m S(r_g) S(w)  -S(I_o w)      ]     does not depend on the linear velocity)
//
// Frames (docs/motion.md): earth frame z up with gravity (0, 0, -g); body frame x forward,
// y to port, z up. The attitude is the unit quaternion that rotates body vectors into the
// earth frame; the kinematics are p_dot = R(q) v and q_dot = 1/2 q (x) (0, w).

#include "solver/motion/Types.hpp"

#include <Eigen/Geometry>

namespace freerun::motion {

/// Mass properties in body axes; positions are relative to the body reference point.
struct MassProperties {
    double mass = 0.0;                    ///< kg
    Mat3 inertiaCg = Mat3::Zero();        ///< inertia tensor about the CG, body axes, kg m^2
    Vec3 centreOfGravity = Vec3::Zero();  ///< r_g, m
    Vec3 centreOfBuoyancy = Vec3::Zero(); ///< r_b, m
    double displacedVolume = 0.0;         ///< m^3 (for buoyancy)
};

/// Kinematic state of one body.
struct RigidBodyState {
    Vec3 position = Vec3::Zero();                                 ///< reference point, earth frame
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity(); ///< body -> earth
    Vec3 linearVelocity = Vec3::Zero();  ///< [u v w], body frame, of the reference point
    Vec3 angularVelocity = Vec3::Zero(); ///< [p q r], body frame

    Vector6 nu() const { return wrench(linearVelocity, angularVelocity); }
    void setNu(const Vector6& nu) {
        linearVelocity = nu.head<3>();
        angularVelocity = nu.tail<3>();
    }
    /// Rotation matrix body -> earth.
    Mat3 rotation() const { return attitude.normalized().toRotationMatrix(); }
    /// Project the attitude back onto the unit sphere (done by the integrators every step).
    void normalise() { attitude.normalize(); }
};

/// Time derivative of RigidBodyState: position rate in the earth frame, quaternion rate
/// (w, x, y, z) and nu_dot.
struct StateDerivative {
    Vec3 positionRate = Vec3::Zero();
    Eigen::Vector4d attitudeRate = Eigen::Vector4d::Zero();
    Vector6 acceleration = Vector6::Zero();
};

class Constraints;

class RigidBody {
public:
    /// Throws MotionError unless the mass is positive and the inertia tensor about the CG
    /// is symmetric positive definite and satisfies the triangle inequalities.
    explicit RigidBody(const MassProperties& properties);

    const MassProperties& properties() const { return properties_; }
    double mass() const { return properties_.mass; }
    const Vec3& centreOfGravity() const { return properties_.centreOfGravity; }
    const Vec3& centreOfBuoyancy() const { return properties_.centreOfBuoyancy; }
    double displacedVolume() const { return properties_.displacedVolume; }
    /// Inertia tensor about the reference point, body axes.
    const Mat3& inertiaOrigin() const { return inertiaOrigin_; }

    /// M_RB about the reference point (constant in the body frame).
    const Matrix6& massMatrix() const { return massMatrix_; }
    /// C_RB(nu), skew-symmetric, so nu^T C_RB nu = 0.
    Matrix6 coriolisMatrix(const Vector6& nu) const;

    /// State derivative of the free body under the generalised force tau (body frame,
    /// about the reference point).
    StateDerivative derivative(const RigidBodyState& s, const Vector6& tau) const;
    /// The same with constrained DOFs: their accelerations are prescribed and only the
    /// free ones are solved for (Constraints::accelerations).
    StateDerivative derivative(const RigidBodyState& s, const Vector6& tau,
                               const Constraints& constraints, double t) const;

    /// 1/2 nu^T M_RB nu, J.
    double kineticEnergy(const RigidBodyState& s) const;
    /// Angular momentum about the earth origin, earth frame, kg m^2/s:
    /// x_g x (m v_g) + R I_g w (x_g, v_g: position and velocity of the CG).
    Vec3 angularMomentum(const RigidBodyState& s) const;
    /// Linear momentum m v_g, earth frame.
    Vec3 linearMomentum(const RigidBodyState& s) const;
    /// Earth-frame position of a point given in body axes.
    Vec3 pointPosition(const RigidBodyState& s, const Vec3& bodyPoint) const;

private:
    MassProperties properties_;
    Mat3 inertiaOrigin_;
    Matrix6 massMatrix_;
    Eigen::LDLT<Matrix6> massFactor_;
    Vector6 coriolisForce(const Vector6& nu) const;
    void kinematics(const RigidBodyState& s, StateDerivative& d) const;
};

/// Roll, pitch, yaw (phi, theta, psi) of the ZYX convention, R = Rz(psi) Ry(theta) Rx(phi),
/// in radians; pitch in [-pi/2, pi/2].
Vec3 eulerAnglesZyx(const Eigen::Quaterniond& q);
/// The same in degrees (as reported in outputs, docs/architecture.md).
Vec3 eulerAnglesZyxDegrees(const Eigen::Quaterniond& q);
/// The quaternion of given ZYX angles (radians).
Eigen::Quaterniond quaternionFromEulerZyx(double roll, double pitch, double yaw);

} // namespace freerun::motion

#pragma once
// Conversions from the marine (Fossen, SNAME 1950) axes used by manoeuvring coefficients —
// earth NED (x north, y east, z down) and body FRD (x forward, y starboard, z down) — to
// freerun's axes (docs/architecture.md): earth z up, body x forward, y port, z up.
//
// Both changes are the same proper rotation, by pi about x: T = diag(1, -1, -1) (T = T^-1),
// so every vector (position, velocity, force, moment, angular velocity) converts as T a,
// tensors as T I T, and the attitude as R = T R_marine T. With freerun earth x = north and
// y = west, the ZYX angles convert as (roll, pitch, yaw) = (phi, -theta, -psi): marine
// pitch is positive bow up and heading clockwise seen from above, freerun's pitch
// positive bow down and yaw anticlockwise about z up.

#include "solver/motion/RigidBody.hpp"

namespace freerun::motion {

/// T a: marine (NED/FRD) vector to freerun axes, and back (T is its own inverse).
inline Vec3 fromMarineAxes(const Vec3& a) {
    return {a.x(), -a.y(), -a.z()};
}
inline Vec3 toMarineAxes(const Vec3& a) {
    return fromMarineAxes(a);
}
/// [X Y Z K M N] or [u v w p q r] in marine axes to freerun axes (and back).
inline Vector6 fromMarineAxes(const Vector6& a) {
    Vector6 r;
    r << fromMarineAxes(Vec3(a.head<3>())), fromMarineAxes(Vec3(a.tail<3>()));
    return r;
}
inline Vector6 toMarineAxes(const Vector6& a) {
    return fromMarineAxes(a);
}
/// T I T: an inertia tensor given in FRD body axes (products of inertia I_xy, I_xz change
/// sign, I_yz does not).
Mat3 inertiaFromMarineAxes(const Mat3& inertia);
/// Attitude (body FRD -> earth NED) to freerun's (body -> earth): q T-conjugated.
Eigen::Quaterniond attitudeFromMarineAxes(const Eigen::Quaterniond& q);
Eigen::Quaterniond attitudeToMarineAxes(const Eigen::Quaterniond& q);
/// Mass properties with CG, CB and inertia in FRD axes to freerun body axes.
MassProperties fromMarineAxes(const MassProperties& p);
/// A state in NED/FRD to freerun axes, and back.
RigidBodyState fromMarineAxes(const RigidBodyState& s);
RigidBodyState toMarineAxes(const RigidBodyState& s);

} // namespace freerun::motion

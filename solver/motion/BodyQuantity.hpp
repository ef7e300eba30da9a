#pragma once
// The body states a controller can hold (issue 5: PID on position, speed, heading, depth,
// pitch), measured from a RigidBodyState in freerun's axes (docs/architecture.md, docs/motion.md):
// earth x, y, z (z up) of the reference point; depth = -z; body-frame velocities u, v, w
// and rates p, q, r; the ZYX angles roll, pitch (positive bow down, about body y = port)
// and yaw (anticlockwise about z up); heading is the marine heading, clockwise from the
// earth x axis, -yaw. Angles in rad. A deck names them by these words.
#include "solver/motion/RigidBody.hpp"

#include <string>
#include <vector>

namespace freerun::motion {

enum class BodyQuantity { x, y, z, depth, u, v, w, p, q, r, roll, pitch, yaw, heading, speed };

/// The quantity's value in state s (speed: |(u, v, w)|).
double measure(const RigidBodyState& s, BodyQuantity what);

/// The deck word of a quantity ("depth", "heading", ...), and back; the reverse throws
/// MotionError listing the words for an unknown one.
std::string bodyQuantityName(BodyQuantity what);
BodyQuantity bodyQuantityFromName(const std::string& name);
const std::vector<std::string>& bodyQuantityNames();

} // namespace freerun::motion

#pragma once
// A force applied at a point fixed in the body, its direction either fixed in the earth
// frame (a tow line, a table of measured forces) or turning with the body (a thruster).
// Its magnitude and direction come from a function of time: a constant, a LinearTable of
// force against time, or any callable.

#include "solver/motion/LinearTable.hpp"
#include "solver/motion/Loads.hpp"

#include <functional>

namespace freerun::motion {

/// The frame a force's direction is fixed in.
using ForceFrame = Frame;

class PointForce : public LoadTerm {
public:
    using History = std::function<Vec3(double)>;
    /// point: application point in body axes relative to the reference point.
    PointForce(History force, ForceFrame frame, const Vec3& point);

    static PointForce constant(const Vec3& force, ForceFrame frame, const Vec3& point);
    static PointForce table(LinearTable table, ForceFrame frame, const Vec3& point);

    Vector6 wrench(const RigidBody& body, const RigidBodyState& s, double t) const override;

private:
    History force_;
    ForceFrame frame_;
    Vec3 point_;
};

} // namespace freerun::motion

#pragma once
// A mesh that moves rigidly, in the flow's steps (docs/coupling.md, "Mesh motion"): at the
// start of each outer iteration the mesh is placed where its kinematics put it at the end
// of the step, the flow takes the mesh flux of the volumes its faces swept since the step
// began, and the walls that move with the mesh take its velocity.
//
// The kinematics come from a function of the time at the end of the step: a prescribed
// motion (tests, towed and oscillating bodies) or a body's predicted state (the coupling,
// which changes from one outer iteration to the next).

#include "FlowDriver.hpp"

#include "mesh/Motion.hpp"

#include <functional>
#include <vector>

namespace freerun::flow {

/// Where the mesh is and how fast it moves: x = T(X) for a reference point X; every point
/// moves at velocity + omega x (x - T(0)), earth frame (m/s, rad/s).
struct MeshKinematics {
    mesh::RigidTransform transform;
    Vec3 velocity = Vec3::Zero(); ///< of the point T(0), the reference origin carried along
    Vec3 omega = Vec3::Zero();
    Vec3 pointVelocity(const Vec3& x) const {
        return velocity + omega.cross(x - transform.translation);
    }
};

/// Sets a wall patch's velocity to the mesh's rigid-body velocity at its face centres, with
/// the normal component corrected so that the face flux U_b.S_f equals the mesh flux (no
/// fluid crosses a wall that moves with the mesh, to round-off; as OpenFOAM's
/// movingWallVelocity).
void setMovingWallVelocity(IncompressibleFlow& flow, std::size_t patch, const MeshKinematics& k);

class MovingMesh : public StepParticipant {
public:
    using Kinematics = std::function<MeshKinematics(double time)>;
    /// `walls`: patch indices of the walls that move with the mesh.
    MovingMesh(IncompressibleFlow& flow, mesh::RigidMeshMotion& motion, Kinematics kinematics,
               std::vector<std::size_t> walls);

    void beginStep(const core::TimeStep& ts) override;
    void beforeOuterIteration() override;
    /// The kinematics last applied.
    const MeshKinematics& kinematics() const { return present_; }

private:
    IncompressibleFlow& flow_;
    mesh::RigidMeshMotion& motion_;
    Kinematics kinematics_;
    std::vector<std::size_t> walls_;
    core::TimeStep ts_;
    double stepEnd_ = 0;
    MeshKinematics present_;
    std::vector<Vec3> SfBefore_; ///< the area vectors before a move (kept: no allocation)
};

} // namespace freerun::flow

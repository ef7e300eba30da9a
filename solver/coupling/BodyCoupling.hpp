#pragma once
// A rigid body in the flow, strongly coupled (docs/coupling.md, "The coupling algorithm"):
// the body carries the whole mesh, and inside every time step each PIMPLE outer iteration
//   1. places the mesh at the body's predicted pose (flow::MovingMesh: mesh flux, walls
//      moving with v + omega x r),
//   2. solves the flow there,
//   3. integrates the fluid wrench on the body's patches about its reference point
//      (pressure without its hydrostatic part, wall shear) and adds the buoyancy rho g V
//      of the closed body surface at its centre of buoyancy, once,
//   4. relaxes the wrench (LoadRelaxation: Aitken or IQN-ILS) and advances the body from
//      the start of the step with it, in the flow's own backward difference (motion::
//      BackwardDifferenceIntegrator, its own loads converged: the mesh then moves at the
//      body's velocity in the flow's scheme, and the added mass meets the body's inertia
//      in the same difference),
// and the coupling residual joins the outer loop's convergence test as "body <name>".
// The step ends with the body's last prediction accepted.
//
// Frames: the mesh as built is the body at its initial pose (p0, q0); the pose (p, q) puts
// the mesh at x = R(q) R(q0)^T (X - p0) + p. The body's reference point is its CG.

#include "solver/coupling/LoadRelaxation.hpp"
#include "solver/flow/MovingMesh.hpp"
#include "solver/motion/BackwardDifferenceIntegrator.hpp"
#include "solver/motion/Constraints.hpp"
#include "solver/motion/Loads.hpp"
#include "solver/motion/Ramp.hpp"
#include "solver/sources/MomentumSource.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace freerun::coupling {

using flow::FlowSettings;
using motion::Vec3;

struct AppliedLoad {
    std::string name;
    std::shared_ptr<const motion::LoadTerm> term;
};

struct BodySpec {
    std::string name = "body";
    std::vector<std::size_t> patches; ///< the body's wall patches
    motion::MassProperties mass;      ///< about the CG (centreOfGravity must be zero)
    motion::RigidBodyState initial;   ///< position: the CG in the earth frame
    motion::Constraints constraints;  ///< per DOF
    /// Point forces, springs and dampers (motion.csv's columns X_<name> ... N_<name>). Not
    /// the fluid, the propulsors or the weight: the weight is m g with the flow's gravity.
    std::vector<AppliedLoad> applied;
    RelaxationSettings relaxation;
    /// Buoyancy rho g V added analytically; needs a closed body surface. Without gravity it
    /// is zero and not needed.
    bool buoyancy = true;
    /// Held at its initial pose until releaseTime (s); then the fluid wrench rises linearly
    /// over rampTime (s) (seed 004 eq. 32, motion::Ramp).
    double releaseTime = 0, rampTime = 0;
};

class BodyCoupling : public flow::StepParticipant {
public:
    /// Throws std::invalid_argument for a patch that is not a wall with a given velocity,
    /// a body surface that does not close (when buoyancy is needed) or bad mass properties.
    BodyCoupling(flow::IncompressibleFlow& flow, mesh::RigidMeshMotion& motion, BodySpec spec);

    /// A propulsor (an actuator disk) on this body: it moves with the body, and its reaction,
    /// minus the force and moment it puts on the fluid, pushes the body. It must outlive this.
    void addPropulsor(sources::MomentumSource& source);

    void beginStep(const core::TimeStep& ts) override;
    void beforeOuterIteration() override;
    void afterOuterIteration(flow::Residuals& r) override;
    void endIteration(const core::TimeStep& ts, flow::Residuals& r) override;

    const std::string& name() const { return spec_.name; }
    /// The body's state at the end of the last step (or the initial one).
    const motion::RigidBodyState& state() const { return state_; }
    /// The wrench of the fluid and the propulsors (body frame, about the CG) the last step
    /// ended with, relaxed, with the buoyancy.
    const motion::Vector6& fluidWrench() const { return fluid_; }
    /// Buoyancy force, earth frame, N (zero without gravity).
    const Vec3& buoyancy() const { return buoyancyForce_; }
    /// The loads of the last outer iteration of the last step, body frame about the CG, as
    /// integrated (not relaxed): the fluid's (pressure and shear, times the release ramp,
    /// plus the buoyancy), the propulsors' reactions, and the weight.
    const motion::Vector6& hydrodynamicWrench() const { return hydro_; }
    const motion::Vector6& propulsorWrench() const { return propulsor_; }
    motion::Vector6 gravityWrench() const;
    /// Each applied load's wrench on state() at its time t (body frame, about the CG), in
    /// the order of BodySpec::applied.
    std::vector<motion::Vector6> appliedWrenches(double t) const;
    const std::vector<AppliedLoad>& appliedLoads() const { return spec_.applied; }
    /// The generalised acceleration of the last step's end state (body frame).
    const motion::Vector6& acceleration() const { return acceleration_; }
    /// The release ramp's factor of the last step (0 while held).
    double rampFactor() const { return rampFactor_; }
    /// Outer iterations and coupling residual of the last step.
    int iterations() const { return relax_.iterations(); }
    double residual() const { return relax_.residual(); }
    double relaxationFactor() const { return relax_.relaxationFactor(); }
    /// Extrema over the steps taken (restored with the state): largest speed |v| (m/s),
    /// largest distance of the CG from its initial position (m), largest |roll|, |pitch|,
    /// |yaw| (deg).
    double maxSpeed() const { return maxSpeed_; }
    double maxDisplacement() const { return maxDisplacement_; }
    const Vec3& maxEulerAngles() const { return maxAngles_; }
    /// Everything a restart needs, as numbers: the body's last two states, its wrenches, the
    /// extrema, the mesh motion's poses and the relaxation's state. setCheckpointState throws
    /// std::invalid_argument for a list state() did not make for this body.
    std::vector<double> checkpointState() const;
    void setCheckpointState(const std::vector<double>& numbers);
    /// The mesh transform of a body pose.
    mesh::RigidTransform transformOf(const motion::RigidBodyState& s) const;

private:
    flow::IncompressibleFlow& flow_;
    mesh::RigidMeshMotion& motion_;
    BodySpec spec_;
    motion::RigidBody body_;
    motion::BackwardDifferenceIntegrator cn_; ///< in the flow's time scheme
    LoadRelaxation relax_;
    std::optional<flow::MovingMesh> moving_;
    motion::RigidBodyState state_, statePrev_; ///< at the end of the last two steps
    motion::RigidBodyState flowState_;         ///< the pose the flow is solved at
    motion::Vector6 fluid_ = motion::Vector6::Zero(), raw_ = motion::Vector6::Zero();
    motion::Vector6 hydro_ = motion::Vector6::Zero(), propulsor_ = motion::Vector6::Zero();
    std::vector<sources::MomentumSource*> propulsors_;
    motion::Vector6 acceleration_ = motion::Vector6::Zero();
    motion::Ramp ramp_;
    double rampFactor_ = 0;
    double maxSpeed_ = 0, maxDisplacement_ = 0;
    Vec3 maxAngles_ = Vec3::Zero();
    bool held_ = false;                   ///< the step in progress ends before the release
    double volume_ = 0;                   ///< displaced volume, m^3
    Vec3 buoyancyCentre0_ = Vec3::Zero(); ///< centre of buoyancy in the initial mesh, m
    Vec3 buoyancyForce_ = Vec3::Zero();
    double time0_ = 0, dt_ = 0;
    /// Sets hydro_ and propulsor_ at the pose s (collective) and returns their sum.
    motion::Vector6 loadsAt(const motion::RigidBodyState& s);
    void moveBody(const motion::Vector6& wrench);
};

} // namespace freerun::coupling

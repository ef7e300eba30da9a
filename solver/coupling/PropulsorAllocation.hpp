#pragma once
// Thrust allocation of the body's controllers over its propulsors (issue 14): each
// controller demands one generalised force of the body (its DOF: X, Y, Z in N or K, M, N in
// N m, body axes about the CG), and the propulsors of all controllers share the demands by
// motion::ThrustAllocation (Fossen 2011 §12.3): the weighted least-norm thrusts f with
// B f = tau in the controlled rows, column i of B being [d_i; r_i x d_i] for a propulsor
// pushing along d_i at r_i (body axes, from its line of thrust in the mesh as built), with
// thrust limits and redistribution. One controller on coaxial propulsors of equal weights
// gives each an equal share; twin propulsors beside the axis under a surge and a yaw
// controller give their sum to X and their difference to N.

#include "solver/coupling/PropulsorController.hpp"
#include "solver/motion/ThrustAllocation.hpp"

#include <functional>
#include <limits>
#include <optional>

namespace freerun::coupling {

/// What a controller demands: a generalised force in one DOF, read at each step's start.
struct Demand {
    std::string controller;
    motion::Dof dof = motion::Dof::surge;
    std::function<double()> output; ///< N (X Y Z) or N m (K M N)
};

struct AllocatedPropulsor {
    sources::MomentumSource* source = nullptr;
    double weight = 1; ///< W_ii: a larger weight makes it work less
    double minThrust = -std::numeric_limits<double>::infinity(); ///< N
    double maxThrust = std::numeric_limits<double>::infinity();  ///< N
};

class PropulsorAllocation : public flow::StepParticipant {
public:
    /// Hands each propulsor its share of the demands' present values (0 in a fresh run, the
    /// checkpoint's after a restart). Throws std::invalid_argument for a propulsor without a
    /// line of thrust or that takes no demand, two demands on one DOF, or no propulsor. The
    /// propulsors (and what the demands read) must outlive this; add it to the flow driver
    /// after the controllers.
    PropulsorAllocation(const motion::RigidBodyState& initialPose, std::vector<Demand> demands,
                        std::vector<AllocatedPropulsor> propulsors);
    /// The demands of PID controllers (PropulsorController::output in its DOF).
    static std::vector<Demand> of(const std::vector<const PropulsorController*>& controllers);

    void beginStep(const core::TimeStep& ts) override;

    /// The last allocation: the thrusts (N, in the order given) and whether the demand was met.
    const motion::AllocationResult& result() const { return result_; }
    const std::vector<AllocatedPropulsor>& propulsors() const { return propulsors_; }

private:
    std::vector<Demand> demands_;
    std::vector<AllocatedPropulsor> propulsors_;
    std::optional<motion::ThrustAllocation> allocation_;
    motion::AllocationResult result_;
    void demand();
};

} // namespace freerun::coupling

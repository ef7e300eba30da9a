#pragma once
// A PID controller on a body quantity (issue 14, seed 004 sub-project 5, eqs. 36-37 and
// 40): at the start of every time step the controller measures the body's state at the end
// of the last one, and its PID (motion::Pid: derivative on the measurement,
// conditional-integration anti-windup) gives the generalised force it demands in its DOF
// (a thrust along body x for surge; a yaw moment for a heading controller).
// PropulsorAllocation shares the demands among the propulsors (a thrust-driven disk takes
// its share as its thrust, an rpm-driven one the rate its thrust curve's inverse gives:
// MomentumSource::demandThrust).

#include "solver/coupling/BodyCoupling.hpp"
#include "solver/motion/BodyQuantity.hpp"
#include "solver/motion/Pid.hpp"

#include <string>
#include <vector>

namespace freerun::coupling {

struct ControllerSpec {
    std::string name;
    motion::BodyQuantity quantity = motion::BodyQuantity::x;
    double setpoint = 0; ///< in the quantity's SI unit (rad for angles)
    motion::PidSettings pid;
    /// Seed 004 eq. 40: T = F_drag + PID, the feed-forward F_drag the fluid's force against
    /// the body's x axis at the end of the last step (minus X_fluid); in another DOF minus
    /// the fluid's load in it.
    bool dragFeedforward = false;
    /// The generalised force demanded: X, Y, Z (N) or K, M, N (N m), body axes, about the CG.
    motion::Dof dof = motion::Dof::surge;
};

class PropulsorController : public flow::StepParticipant {
public:
    /// The body must outlive this.
    PropulsorController(ControllerSpec spec, const BodyCoupling& body);

    void beginStep(const core::TimeStep& ts) override;

    const std::string& name() const { return spec_.name; }
    const ControllerSpec& spec() const { return spec_; }
    double measurement() const { return measurement_; }
    double output() const { return output_; } ///< force (N) or moment (N m) demanded
    const motion::Pid& pid() const { return pid_; }
    /// Everything a restart needs, as numbers (the PID's integral and memory, the output).
    std::vector<double> checkpointState() const;
    void setCheckpointState(const std::vector<double>& numbers);

private:
    ControllerSpec spec_;
    const BodyCoupling& body_;
    motion::Pid pid_;
    double measurement_ = 0, output_ = 0;
};

} // namespace freerun::coupling

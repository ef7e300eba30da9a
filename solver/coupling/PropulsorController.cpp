#include "PropulsorController.hpp"

#include <stdexcept>

namespace freerun::coupling {

PropulsorController::PropulsorController(ControllerSpec spec, const BodyCoupling& body)
    : spec_(std::move(spec)), body_(body), pid_(spec_.pid) {
    measurement_ = motion::measure(body_.state(), spec_.quantity);
}

void PropulsorController::beginStep(const core::TimeStep& ts) {
    measurement_ = motion::measure(body_.state(), spec_.quantity);
    const double feedforward =
        spec_.dragFeedforward ? -body_.hydrodynamicWrench()[static_cast<int>(spec_.dof)] : 0.0;
    output_ = pid_.update(spec_.setpoint, measurement_, ts.dt, feedforward);
}

std::vector<double> PropulsorController::checkpointState() const {
    const motion::PidState s = pid_.state();
    return {s.integral,
            s.previousMeasurement,
            s.unsaturated,
            s.hasPrevious ? 1.0 : 0.0,
            s.saturated ? 1.0 : 0.0,
            measurement_,
            output_};
}

void PropulsorController::setCheckpointState(const std::vector<double>& v) {
    if (v.size() != 7)
        throw std::invalid_argument("controller state: 7 numbers expected, found " +
                                    std::to_string(v.size()));
    pid_.setState({v[0], v[1], v[2], v[3] != 0, v[4] != 0});
    measurement_ = v[5];
    output_ = v[6];
}

} // namespace freerun::coupling

#include "TimeControl.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freerun::flow {

TimeControl::TimeControl(TimeControlSettings s) : s_(s) {
    if (!(s_.step > 0) || !(s_.endTime > 0) || !(s_.writeInterval > 0))
        throw std::invalid_argument("time control: step, end time and write interval must be "
                                    "positive");
    if (s_.adaptive() && !(s_.maxStep > 0))
        throw std::invalid_argument("time control: the largest step must be positive");
    if (s_.adaptive() && !(s_.maxGrowth > 1))
        throw std::invalid_argument("time control: the growth limit must exceed 1");
}

double TimeControl::tolerance() const {
    return 1e-9 * std::min(s_.step, s_.writeInterval);
}

double TimeControl::writeTimeAfter(double t) const {
    const double w = s_.writeInterval;
    double k = std::floor((t + tolerance()) / w) + 1;
    return k * w;
}

NextStep TimeControl::next(double t, double lastStep, double lastCourant, double nextWrite) const {
    double dt = s_.step;
    if (s_.adaptive() && lastStep > 0) {
        // Co scales with the step: aim at max_courant, within the growth and shrink limits
        const double factor = lastCourant > 0 ? s_.maxCourant / lastCourant : s_.maxGrowth;
        dt = lastStep * std::clamp(factor, 1 / s_.maxShrink, s_.maxGrowth);
    }
    if (s_.adaptive()) dt = std::min(dt, s_.maxStep);
    NextStep n;
    const bool writeFirst = nextWrite < s_.endTime - tolerance();
    const double target = writeFirst ? nextWrite : s_.endTime;
    const double remaining = target - t;
    if (remaining <= dt + tolerance()) {
        // a fixed step that reaches the target to rounding keeps its size (bit for bit, so
        // a run stopped there and restarted takes the steps of one that went on); only the
        // time lands exactly
        n.dt = (!s_.adaptive() && remaining >= dt - tolerance()) ? dt : remaining;
    } else if (s_.adaptive()) {
        // the fewest equal steps to the target no larger than dt
        const double steps = std::ceil(remaining / dt - 1e-9);
        n.dt = remaining / steps;
        if (steps > 1) {
            n.end = t + n.dt;
            return n;
        }
    } else {
        n.dt = dt;
        n.end = t + dt;
        return n;
    }
    n.end = target;
    n.write = writeFirst || std::abs(nextWrite - s_.endTime) <= tolerance();
    n.last = !writeFirst;
    return n;
}

} // namespace freerun::flow

#pragma once
// The size of the next time step: fixed (time.step), or adaptive on the Courant number as
// pimpleFoam's adjustTimeStep (time.max_courant, time.max_step), and in both cases sized to
// land exactly on the next write time and on the end time.
//
// Adaptive rule: the step is scaled by max_courant / Co of the last step (the Courant
// number is proportional to the step for the same fluxes), but by no more than the growth
// limit (1.2, OpenFOAM's) up and a factor 5 down per step, and never above max_step. When
// the next target (write or end time) is within reach, the remaining interval is divided
// into the fewest equal steps no larger than that (OpenFOAM's adjustDeltaT), so the step
// changes smoothly into a write instead of a short last step.

#include <limits>

namespace freerun::flow {

struct TimeControlSettings {
    double step = 0;          ///< fixed step, or the first step of an adaptive run, s
    double endTime = 0;       ///< s
    double writeInterval = 0; ///< s between field writes (written at its multiples)
    double maxCourant = 0;    ///< > 0: adaptive step for this maximum Courant number
    double maxStep = std::numeric_limits<double>::infinity(); ///< adaptive: largest step, s
    double maxGrowth = 1.2;                ///< adaptive: largest ratio of a step to the one before
    static constexpr double maxShrink = 5; ///< adaptive: largest ratio of a step to the next
    bool adaptive() const { return maxCourant > 0; }
};

struct NextStep {
    double dt = 0;
    double end = 0;     ///< the time the step ends at (exactly the target if it lands on it)
    bool write = false; ///< it ends on a write time
    bool last = false;  ///< it ends on the end time
};

class TimeControl {
public:
    explicit TimeControl(TimeControlSettings s);
    const TimeControlSettings& settings() const { return s_; }

    /// The step after time t, given the size of the last step (0 before the first), its
    /// largest Courant number, and the next write time.
    NextStep next(double t, double lastStep, double lastCourant, double nextWrite) const;
    /// The first write time after t (a multiple of the write interval).
    double writeTimeAfter(double t) const;
    /// Times closer than this count as equal (rounding of sums of steps).
    double tolerance() const;

private:
    TimeControlSettings s_;
};

} // namespace freerun::flow

// The time controller (solver/flow/TimeControl): fixed steps land on write and end times;
// adaptive steps follow the Courant number within the growth and shrink limits, never above
// max_step, and land on write times exactly.

#include "solver/flow/TimeControl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace freerun::flow;

namespace {

struct Taken {
    std::vector<double> dt, end, courant;
    std::vector<double> writes;
    bool ended = false;
};

// Runs the controller to the end with Co = speed(t) * dt (a flow whose fastest cell has
// the speed over the cell size given by speed(t)).
template <class Speed> Taken run(const TimeControl& tc, Speed speed) {
    Taken r;
    double t = 0, last = 0, co = 0;
    double nextWrite = tc.writeTimeAfter(0);
    for (int n = 0; n < 100000 && !r.ended; ++n) {
        const NextStep s = tc.next(t, last, co, nextWrite);
        EXPECT_GT(s.dt, 0);
        t = s.end;
        last = s.dt;
        co = speed(t) * s.dt;
        r.dt.push_back(s.dt);
        r.end.push_back(t);
        r.courant.push_back(co);
        if (s.write) r.writes.push_back(t);
        if (s.write && !s.last) nextWrite = tc.writeTimeAfter(t);
        r.ended = s.last;
    }
    return r;
}

} // namespace

TEST(TimeControl, FixedStepLandsOnWriteAndEndTimes) {
    TimeControlSettings s;
    s.step = 0.1;
    s.endTime = 1.0;
    s.writeInterval = 0.25;
    const Taken r = run(TimeControl(s), [](double) { return 1.0; });
    ASSERT_TRUE(r.ended);
    EXPECT_EQ(r.end.back(), 1.0); // exactly, not 0.9999999999999999
    const std::vector<double> writes{0.25, 0.5, 0.75, 1.0};
    EXPECT_EQ(r.writes, writes);
    for (double dt : r.dt) EXPECT_LE(dt, 0.1 + 1e-15);
    // a fixed step that divides the interval: every step the same, ends exact
    s.writeInterval = 0.5;
    const Taken q = run(TimeControl(s), [](double) { return 1.0; });
    EXPECT_EQ(q.dt.size(), 10u);
    for (double dt : q.dt) EXPECT_NEAR(dt, 0.1, 1e-12);
    EXPECT_EQ(q.writes, (std::vector<double>{0.5, 1.0}));
}

TEST(TimeControl, AdaptiveStepFollowsTheCourantNumber) {
    TimeControlSettings s;
    s.step = 1e-4;
    s.endTime = 10;
    s.writeInterval = 1;
    s.maxCourant = 2;
    s.maxStep = 0.05;
    // the speed varies slowly (a shedding wake: +-10 %, a fraction of a per cent a step),
    // drops until dt is capped by max_step, then jumps up sevenfold at t = 5 (a gust): dt
    // must shrink within a few steps
    auto speed = [](double t) { return t < 3 ? 80 + 8 * std::sin(3 * t) : t < 5 ? 30.0 : 210.0; };
    const Taken r = run(TimeControl(s), speed);
    ASSERT_TRUE(r.ended);
    EXPECT_EQ(r.end.back(), 10.0);
    std::vector<double> expected;
    for (int k = 1; k <= 10; ++k) expected.push_back(k);
    EXPECT_EQ(r.writes, expected); // every write time exactly
    int settledSteps = 0, offTarget = 0;
    double lowestOnApproach = 1e300;
    for (std::size_t i = 1; i < r.dt.size(); ++i) {
        const double ratio = r.dt[i] / r.dt[i - 1];
        EXPECT_LE(ratio, s.maxGrowth * (1 + 1e-12)) << "step " << i;
        EXPECT_GE(ratio, 1 / TimeControlSettings::maxShrink * (1 - 1e-12)) << "step " << i;
        EXPECT_LE(r.dt[i], s.maxStep * (1 + 1e-12));
        const double t = r.end[i];
        if (!(t > 0.5 && (t < 3 || t > 5.2) && r.dt[i] < 0.95 * s.maxStep)) continue;
        // away from the ramp, the jumps of the speed and the cap: Co within 5 % of the
        // target, but in the last steps to a write, which keep their planned equal size
        // while the flow changes, or were re-planned with one step more (TimeControl.hpp):
        // no higher than the lag of one step, no lower than 1 - 1/(n + 1) for n >= 5
        const double co = r.courant[i] / s.maxCourant;
        const double toWrite = std::ceil(t - 1e-9) - t;
        if (toWrite < 12 * r.dt[i]) {
            lowestOnApproach = std::min(lowestOnApproach, co);
            EXPECT_LT(co, 1.02) << "t = " << t;
            continue;
        }
        ++settledSteps;
        if (std::abs(co - 1) > 0.05) ++offTarget;
    }
    EXPECT_GT(settledSteps, 100);
    EXPECT_EQ(offTarget, 0);
    EXPECT_GT(lowestOnApproach, 1 - 1.0 / 6);
    // after the gust the Courant number came back under the target within 3 steps
    std::size_t gust = 0;
    while (r.end[gust] < 5) ++gust;
    EXPECT_LT(r.courant[gust + 3], s.maxCourant * 1.05);
}

TEST(TimeControl, WriteTimesAfter) {
    TimeControlSettings s;
    s.step = 0.01;
    s.endTime = 3;
    s.writeInterval = 0.3;
    const TimeControl tc(s);
    EXPECT_DOUBLE_EQ(tc.writeTimeAfter(0), 0.3);
    EXPECT_DOUBLE_EQ(tc.writeTimeAfter(0.3), 0.6);         // a write just made
    EXPECT_DOUBLE_EQ(tc.writeTimeAfter(0.6 - 1e-14), 0.9); // rounding of a sum
    EXPECT_DOUBLE_EQ(tc.writeTimeAfter(0.65), 0.9);
}

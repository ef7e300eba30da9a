// Shedding statistics (postproc/Oscillation): frequency, mean and amplitude over whole
// periods of a lift signal, the drag over the same window, and the Strouhal number.

#include "postproc/Oscillation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace freerun::postproc;

TEST(Oscillation, SineWithOffsetAndDrift) {
    // lift 0.05 + 0.33 sin(2 pi f t) after a start-up transient; samples at an uneven step
    const double f = 0.1648, pi = std::acos(-1.0);
    std::vector<double> t, cl, cd;
    double s = 0;
    for (int i = 0; s < 150; ++i) {
        t.push_back(s);
        const double envelope = s < 40 ? s / 40 : 1.0;
        cl.push_back(0.05 + 0.33 * envelope * std::sin(2 * pi * f * s));
        cd.push_back(1.34 + 0.01 * std::sin(4 * pi * f * s + 0.3));
        s += 0.02 + 0.005 * std::sin(0.37 * i); // an adaptive step
    }
    const Shedding r = analyseShedding(t, cl, cd, 50, 1.0, 1.0);
    EXPECT_NEAR(r.strouhal, f, 2e-6);
    EXPECT_NEAR(r.lift.mean, 0.05, 1e-5);
    EXPECT_NEAR(r.lift.amplitude, 0.33, 1e-4); // sampling misses the peak by < 1e-4
    EXPECT_GE(r.lift.periods, 15);
    EXPECT_GE(r.lift.start, 50);
    // the drag over whole lift periods: its mean, not biased by the window
    EXPECT_NEAR(r.drag.mean, 1.34, 1e-5);
    EXPECT_NEAR(r.drag.amplitude, 0.01, 1e-5);
    // St scales with L / U
    EXPECT_NEAR(analyseShedding(t, cl, cd, 50, 2.0, 0.5).strouhal, 4 * f, 1e-5);
}

TEST(Oscillation, BadInput) {
    const std::vector<double> t{0, 1, 2, 3}, x{0, 1, 0, -1};
    EXPECT_THROW(analyseOscillation(t, x, 0), OscillationError); // under two periods
    EXPECT_THROW(analyseOscillation({0, 1}, {0}, 0), OscillationError);
    EXPECT_THROW(analyseOscillation({0, 2, 1}, {0, 1, 0}, 0), OscillationError);
    EXPECT_THROW(analyseOscillation(t, x, 5), OscillationError); // nothing after `from`
    EXPECT_THROW(analyseShedding(t, x, x, 0, 0, 1), OscillationError);
}

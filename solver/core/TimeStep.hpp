#pragma once
// One time step of a transient run: its size, the size of the step before it and the
// backward-difference scheme, which together give the coefficients of ddt. Steps may vary
// (adaptive time stepping): BDF2 then takes the coefficients of the quadratic through the
// three time levels, so it stays second order (for step ratios r = dt/dt0 below 1 + sqrt 2,
// where it is also zero-stable; the time controller keeps r <= its growth limit).

#include <string>

namespace freerun::core {

enum class TimeScheme { bdf1, bdf2 };
TimeScheme timeSchemeFromString(const std::string& s);

/// ddt(x) at t^{n+1} ~ (c0 x^{n+1} - c1 x^n - c2 x^{n-1}) / dt.
struct BackwardDifference {
    double c0 = 1, c1 = 1, c2 = 0;
};

struct TimeStep {
    double dt = 0;  ///< this step, s (0: a steady iteration, no time derivative)
    double dt0 = 0; ///< the step before, s (0: none, the first step, which takes BDF1)
    TimeScheme scheme = TimeScheme::bdf2;

    bool transient() const { return dt > 0; }
    bool secondOrder() const { return scheme == TimeScheme::bdf2 && dt0 > 0; }
    /// BDF1: (1, 1, 0). BDF2 with r = dt/dt0 (the derivative at t^{n+1} of the quadratic
    /// through x^{n-1}, x^n, x^{n+1}): c0 = (1 + 2r)/(1 + r), c1 = 1 + r, c2 = -r^2/(1 + r);
    /// r = 1 gives the familiar (3/2, 2, -1/2).
    BackwardDifference coefficients() const {
        if (!secondOrder()) return {};
        const double r = dt / dt0;
        return {(1 + 2 * r) / (1 + r), 1 + r, -r * r / (1 + r)};
    }
};

} // namespace freerun::core

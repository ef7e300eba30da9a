#include "Oscillation.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::postproc {

namespace {

void checkSeries(const std::vector<double>& t, const std::vector<double>& x) {
    if (t.size() != x.size())
        throw OscillationError("found " + std::to_string(t.size()) + " times and " +
                               std::to_string(x.size()) + " values, expected as many of each");
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]) || !std::isfinite(x[i]))
            throw OscillationError("sample " + std::to_string(i) + " is not finite");
        if (i > 0 && !(t[i] > t[i - 1]))
            throw OscillationError("times are not increasing at sample " + std::to_string(i));
    }
}

double lerp(double t0, double x0, double t1, double x1, double t) {
    return x0 + (x1 - x0) * (t - t0) / (t1 - t0);
}

// Trapezoidal integral of x over [a, b], the ends interpolated.
double integral(const std::vector<double>& t, const std::vector<double>& x, double a, double b) {
    double s = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double lo = std::max(t[i - 1], a), hi = std::min(t[i], b);
        if (hi <= lo) continue;
        const double xlo = lerp(t[i - 1], x[i - 1], t[i], x[i], lo);
        const double xhi = lerp(t[i - 1], x[i - 1], t[i], x[i], hi);
        s += 0.5 * (xlo + xhi) * (hi - lo);
    }
    return s;
}

// Upward crossings of the level m at or after `from`.
std::vector<double> upwardCrossings(const std::vector<double>& t, const std::vector<double>& x,
                                    double m, double from) {
    std::vector<double> c;
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i - 1] < from) continue;
        const double a = x[i - 1] - m, b = x[i] - m;
        if (a < 0 && b >= 0) c.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
    }
    return c;
}

} // namespace

Oscillation windowStatistics(const std::vector<double>& t, const std::vector<double>& x,
                             double start, double end) {
    checkSeries(t, x);
    if (t.empty() || !(end > start) || start < t.front() || end > t.back())
        throw OscillationError("the window does not lie inside the samples");
    Oscillation o;
    o.start = start;
    o.end = end;
    o.mean = integral(t, x, start, end) / (end - start);
    o.min = 1e300;
    o.max = -1e300;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= start && t[i] <= end) {
            o.min = std::min(o.min, x[i]);
            o.max = std::max(o.max, x[i]);
        }
    o.amplitude = 0.5 * (o.max - o.min);
    return o;
}

Oscillation analyseOscillation(const std::vector<double>& t, const std::vector<double>& x,
                               double from) {
    checkSeries(t, x);
    if (t.size() < 2 || from >= t.back())
        throw OscillationError("no samples after t = " + std::to_string(from));
    // start from the mean after `from`, then the mean over the whole periods it crosses
    double m = integral(t, x, from, t.back()) / (t.back() - std::max(from, t.front()));
    std::vector<double> c;
    for (int pass = 0; pass < 20; ++pass) {
        c = upwardCrossings(t, x, m, from);
        if (c.size() < 3)
            throw OscillationError("found " + std::to_string(c.empty() ? 0 : c.size() - 1) +
                                   " whole periods after t = " + std::to_string(from) +
                                   ", expected at least 2");
        const double next = integral(t, x, c.front(), c.back()) / (c.back() - c.front());
        const bool settled = std::abs(next - m) <= 1e-12 * (1 + std::abs(m));
        m = next;
        if (settled) break;
    }
    Oscillation o = windowStatistics(t, x, c.front(), c.back());
    o.crossings = c;
    o.periods = static_cast<int>(c.size()) - 1;
    o.period = (c.back() - c.front()) / o.periods;
    o.frequency = 1 / o.period;
    // the amplitude of each period, averaged (a slow drift does not widen it)
    double sum = 0;
    for (std::size_t k = 1; k < c.size(); ++k)
        sum += windowStatistics(t, x, c[k - 1], c[k]).amplitude;
    o.amplitude = sum / o.periods;
    return o;
}

Shedding analyseShedding(const std::vector<double>& t, const std::vector<double>& lift,
                         const std::vector<double>& drag, double from, double length,
                         double speed) {
    if (!(length > 0) || !(speed > 0))
        throw OscillationError("the reference length and speed must be positive");
    Shedding s;
    s.lift = analyseOscillation(t, lift, from);
    s.drag = windowStatistics(t, drag, s.lift.start, s.lift.end);
    s.drag.periods = s.lift.periods;
    double sum = 0;
    for (std::size_t k = 1; k < s.lift.crossings.size(); ++k)
        sum += windowStatistics(t, drag, s.lift.crossings[k - 1], s.lift.crossings[k]).amplitude;
    s.drag.amplitude = sum / s.lift.periods;
    s.strouhal = s.lift.frequency * length / speed;
    return s;
}

} // namespace freerun::postproc

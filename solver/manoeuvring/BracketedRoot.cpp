#include "solver/manoeuvring/BracketedRoot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freerun::manoeuvring {

std::variant<BracketedRoot, NoBracket> risingRoot(const std::function<double(double)>& f,
                                                  double start, double lower, double upper,
                                                  double ftol) {
    BracketedRoot out;
    auto eval = [&](double x) {
        ++out.evaluations;
        return f(x);
    };
    // bracket: step away from the start, towards where f changes sign, doubling the step
    double a = std::clamp(start, lower, upper), fa = eval(a);
    if (std::abs(fa) <= ftol) return BracketedRoot{a, fa, out.evaluations};
    const double direction = fa < 0 ? 1 : -1; // f rises: up while negative
    double step = std::max(std::abs(a), 1.0), b = a, fb = fa;
    for (int k = 0;; ++k) {
        b = std::clamp(a + direction * step, lower, upper);
        if (b == a || !std::isfinite(b) || k > 200) return NoBracket{a, fa}; // at a bound
        fb = eval(b);
        if (std::isnan(fb)) return NoBracket{a, fa};
        if ((fb < 0) != (fa < 0) || fb == 0) break;
        a = b, fa = fb;
        step *= 2;
    }
    double lo = fa < 0 ? a : b, flo = fa < 0 ? fa : fb;
    double hi = fa < 0 ? b : a, fhi = fa < 0 ? fb : fa;
    // Illinois: regula falsi whose retained end's value is halved when the same end is
    // kept twice, so both ends move; a bisection when three steps did not halve the bracket
    int side = 0, sinceHalved = 0;
    double width = std::abs(hi - lo);
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (int it = 0; it < 400; ++it) {
        double x = (lo * fhi - hi * flo) / (fhi - flo);
        if (sinceHalved >= 3 || !(x > std::min(lo, hi) && x < std::max(lo, hi))) {
            x = 0.5 * (lo + hi);
            sinceHalved = 0;
        }
        const double fx = eval(x);
        if (std::abs(fx) <= ftol) return BracketedRoot{x, fx, out.evaluations};
        if (fx < 0) {
            lo = x, flo = fx;
            if (side == -1) fhi *= 0.5;
            side = -1;
        } else {
            hi = x, fhi = fx;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
        const double w = std::abs(hi - lo);
        if (w <= 0.5 * width) {
            width = w;
            sinceHalved = 0;
        } else {
            ++sinceHalved;
        }
        if (w <= 4 * eps * std::max(std::abs(lo), std::abs(hi))) break;
    }
    // as narrow as doubles allow: the end nearer zero
    const double x = std::abs(flo) < std::abs(fhi) ? lo : hi;
    const double fx = eval(x);
    return BracketedRoot{x, fx, out.evaluations};
}

} // namespace freerun::manoeuvring

#pragma once
// A root of a scalar function of one unknown that rises through zero (a propeller's surge
// acceleration against its rate or thrust): bracketed from any start by steps that double,
// then closed by the Illinois variant of regula falsi with a bisection whenever it stalls
// (Dowell & Jarratt 1971, BIT 11). It converges for any continuous f with a sign change,
// so a trim cannot diverge as a plain Newton step may from a start far from the answer.

#include <functional>
#include <variant>

namespace freerun::manoeuvring {

struct BracketedRoot {
    double x = 0, f = 0; ///< the root found and f there
    int evaluations = 0;
};

/// Where the bracketing stopped without a sign change: at a bound of [lower, upper], with
/// f still of the sign it had at the start.
struct NoBracket {
    double x = 0, f = 0;
};

/// f rising through zero in [lower, upper] (either may be infinite): searches from
/// `start` (clamped into the interval) upwards while f < 0 and downwards while f > 0,
/// the step doubling from max(|start|, 1), then narrows the bracket until |f| <= ftol or
/// it is a few rounding units wide. Returns NoBracket when f keeps its sign up to a bound.
std::variant<BracketedRoot, NoBracket> risingRoot(const std::function<double(double)>& f,
                                                  double start, double lower, double upper,
                                                  double ftol);

} // namespace freerun::manoeuvring

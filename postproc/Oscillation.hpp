#pragma once
// Periodic signals of a transient run (forces.csv): the frequency, mean and amplitude of a
// lift signal over whole periods, and the Strouhal number St = f L / U of vortex shedding.
//
// The window starts at the first upward crossing of the signal's mean after `from` and ends
// at the last one, so it holds whole periods only: a mean over a fraction of a period is
// biased by as much as the amplitude times that fraction. Crossings are found by linear
// interpolation between samples; the mean they cross is the mean over the window, found by
// fixed-point iteration (it converges in a few passes: moving the mean moves the crossings
// by a small fraction of a period).

#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::postproc {

class OscillationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Oscillation {
    int periods = 0;               ///< whole periods in the window
    double start = 0, end = 0;     ///< the window: first and last upward mean crossing, s
    double period = 0;             ///< mean period, s
    double frequency = 0;          ///< 1 / period, Hz
    double mean = 0;               ///< time average over the window
    double amplitude = 0;          ///< half the peak-to-peak of each period, averaged
    double min = 0, max = 0;       ///< extremes in the window
    std::vector<double> crossings; ///< analyseOscillation: the upward mean crossings, s
};

/// The oscillation of x(t) after time `from` (t increasing). Throws OscillationError if
/// the sizes differ, t is not increasing, or fewer than two whole periods follow `from`.
Oscillation analyseOscillation(const std::vector<double>& t, const std::vector<double>& x,
                               double from);

/// Mean, extremes and amplitude ((max - min) / 2) of x(t) over [start, end] (e.g. the drag
/// over the lift's window: it oscillates at twice the shedding frequency).
Oscillation windowStatistics(const std::vector<double>& t, const std::vector<double>& x,
                             double start, double end);

/// Vortex shedding from force coefficients: St from the lift's frequency, the lift's
/// amplitude and the drag's mean and amplitude over the lift's window (the amplitude of
/// each lift period, averaged, as the lift's).
struct Shedding {
    Oscillation lift, drag;
    double strouhal = 0; ///< f L / U
};
Shedding analyseShedding(const std::vector<double>& t, const std::vector<double>& lift,
                         const std::vector<double>& drag, double from, double length, double speed);

} // namespace freerun::postproc

#pragma once
// `freerun captive`: the virtual captive tests of a hull deck (seed 002): straight-drift runs
// at drift angles beta and rotating-arm runs at radii R and drift angles beta (the domain in
// the frame turning with the arm), one `freerun run` each; then the manoeuvring derivatives
// fitted by least squares with their standard errors (postproc/CaptiveRegression.hpp).
// docs/rotating-frames.md, "Captive tests".

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::app {

/// A bad option or test matrix of `freerun captive`: exit code 2.
class CaptiveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const char* captiveUsage();

/// Runs `freerun captive <args>` (the arguments after "captive"). Everything is validated
/// before anything runs: the deck with every run's settings (io::DeckError), the captive
/// section and whether the matrix can give every derivative (CaptiveError); with
/// captive.grids also the three grids' overrides, that they differ and that their meshes
/// (built, not run) have fewer cells from grid 1 to 3. With grids the matrix runs on each,
/// then the GCI of every derivative is written (postproc/CaptiveGci.hpp). Returns 0, or the
/// exit code of the first run that failed (captive.csv keeps the runs before it).
int runCaptive(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

} // namespace freerun::app

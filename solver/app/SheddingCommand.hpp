#pragma once
// `freerun shedding`: Strouhal number, mean drag and lift amplitude of vortex shedding from
// the force coefficients of a transient run (forces.csv, or any CSV with a time column).

#include <ostream>
#include <string>
#include <vector>

namespace freerun::app {

/// Runs `freerun shedding <args>` (the arguments after "shedding"): prints the report (or
/// the usage for --help) to `out` and writes the JSON file of --output. Returns 0; throws
/// postproc::OscillationError for bad input and options (exit code 2).
int runShedding(const std::vector<std::string>& args, std::ostream& out);

} // namespace freerun::app

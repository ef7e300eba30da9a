#pragma once
// Drivers of several runs (`freerun sweep`, `freerun captive`) start `freerun run` as child
// processes of the same executable, one after the other, and pass a stop request on to the
// run in progress.

#include "solver/io/Json.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace freerun::app {

/// The path of the running freerun executable (/proc/self/exe).
std::filesystem::path selfExecutable();

/// From now on SIGINT and SIGTERM sent to this process (kill, a batch system) are passed on
/// to the run in progress, which finishes its iteration, writes a checkpoint and exits 4;
/// Ctrl-C at a terminal reaches the run directly (same process group) and is not sent twice.
void forwardStopSignals();
/// Whether a stop was requested since forwardStopSignals().
bool stopRequested();

/// Runs `self <args>` as a child with this process's stdout and stderr; its exit code (128 +
/// the signal when it was killed).
int runChild(const std::filesystem::path& self, const std::vector<std::string>& args,
             std::ostream& out);

/// " (bad input)", " (diverged)", ... for a run's exit code (empty for others).
std::string exitMeaning(int code);

/// The summary.json a child run left; a missing or unreadable file is the driver's `Error`
/// (exit 2), naming the file.
template <class Error> io::Json readRunSummary(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string() + ": found no summary.json, expected the run's summary");
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return io::parseJson(text.str());
    } catch (const io::JsonError& e) {
        throw Error(file.string() + ": " + e.what() + " (expected a summary.json)");
    }
}

} // namespace freerun::app

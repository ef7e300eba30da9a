#include "ManoeuvreCommand.hpp"
#include "solver/run/PythonScript.hpp"

#include "solver/io/AtomicFile.hpp"
#include "solver/io/Csv.hpp"
#include "solver/io/Json.hpp"
#include "solver/manoeuvring/ManoeuvreDeck.hpp"
#include "solver/manoeuvring/ManoeuvringError.hpp"

#include <chrono>
#include <filesystem>

namespace freerun::app {

using run::postprocScript;
using run::runPythonScript;

namespace {

void writeSummary(io::Json& summary, std::chrono::steady_clock::time_point start,
                  const std::filesystem::path& file) {
    summary["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::writeJsonAtomically(file, summary);
}

// The PNGs come from postproc/plot_manoeuvre.py (PythonScript.hpp). Returns what to report:
// the number of plots or why none.
std::string drawPlots(const std::filesystem::path& directory) {
    const std::string failed = runPythonScript(postprocScript("plot_manoeuvre.py"),
                                               {directory.string()}, directory / "plots.log");
    if (!failed.empty()) return "skipped: " + failed;
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(directory))
        if (e.path().extension() == ".png") ++n;
    return std::to_string(n) + " PNG plots";
}

} // namespace

const char* manoeuvreUsage() {
    return R"(freerun manoeuvre: standard manoeuvres and linear stability of a vehicle given by its
hydrodynamic coefficients (docs/manoeuvring.md)

usage:
  freerun manoeuvre DECK.yaml [--check] [--set key.path=value ...]

The deck (docs/manoeuvre-deck-reference.md) names the vehicle (a vehicle.yaml, or the
vehicle inline) and lists the manoeuvres: acceleration, turning_circle, zigzag,
vertical_trapezoid, space_spiral, current_drift, stability. The deck, the vehicle and every
trim are checked before anything runs. Results go to output.directory (default: results/
next to the deck): <name>.csv per manoeuvre (<name>_<input>_step.csv per step response)
and summary.json, and <name>.png drawn by postproc/plot_manoeuvre.py (output.plots; Python 3
with matplotlib, FREERUN_PYTHON names the interpreter). --check validates the deck, the
vehicle and the trims, prints what would run and writes nothing. --set key.path=value
overrides a deck key as for freerun run (e.g. --set manoeuvres.0.speed=2, or
--set vehicle=other.yaml); a vehicle written inline is edited in the deck.

exit codes: 0 success, 2 bad input (deck, vehicle, options), 3 a simulation failed
            (non-finite state: the manoeuvres before it are written, and summary.json
            with status "failed" and the error)
)";
}

int checkManoeuvreDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                       std::ostream& out) {
    const manoeuvring::ManoeuvreDeck deck = manoeuvring::loadManoeuvreDeck(deckFile, overrides);
    out << "freerun manoeuvre: case " << deck.name << ", vehicle " << deck.vehicle.name << " ("
        << deck.vehicleSource << ")\n";
    for (const auto& spec : deck.manoeuvres) out << "  " << spec.name << " (" << spec.type << ")\n";
    out << "# deck OK\n";
    return 0;
}

int runManoeuvreDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                     std::ostream& out) {
    using namespace freerun::manoeuvring;
    const auto start = std::chrono::steady_clock::now();
    // everything is validated (deck, vehicle, trims) before the output folder exists
    const ManoeuvreDeck deck = loadManoeuvreDeck(deckFile, overrides);
    out << "freerun manoeuvre: case " << deck.name << ", vehicle " << deck.vehicle.name << ", "
        << deck.manoeuvres.size() << " manoeuvres, results in " << deck.outputDirectory.string()
        << "\n";
    std::filesystem::create_directories(deck.outputDirectory);
    io::Json summary = io::Json::object();
    summary["case"] = deck.name;
    summary["status"] = "completed";
    summary["vehicle"] = deck.vehicle.name;
    summary["vehicle_file"] = deck.vehicleSource;
    io::Json& all = summary["manoeuvres"];
    all = io::Json::array();
    std::size_t k = 0;
    for (const ManoeuvreSpec& spec : deck.manoeuvres) {
        ManoeuvreOutcome r;
        try {
            r = runManoeuvre(deck, spec);
        } catch (const ManoeuvringError& e) {
            // the manoeuvres done so far stay, with a summary that says what failed
            const std::string what = spec.name + " (" + spec.type + "): " + e.what();
            summary["status"] = "failed";
            summary["error"] = what;
            writeSummary(summary, start, deck.outputDirectory / "summary.json");
            throw ManoeuvreFailed(what);
        }
        io::Json entry = r.summary;
        io::Json files = io::Json::array();
        for (const auto& t : r.tables) {
            const auto file = deck.outputDirectory / (spec.name + t.suffix + ".csv");
            io::writeAtomically(file, [&](const std::filesystem::path& tmp) {
                io::CsvWriter csv(tmp, t.columns);
                for (const auto& row : t.rows) csv.row(row);
            });
            files.push_back(file.filename().string());
        }
        entry["files"] = files;
        all.push_back(entry);
        out << "[" << ++k << "/" << deck.manoeuvres.size() << "] " << spec.name << " (" << spec.type
            << "): " << r.headline << "\n";
    }
    const auto file = deck.outputDirectory / "summary.json";
    writeSummary(summary, start, file);
    if (deck.plots) { // after summary.json: the script takes its titles from it
        const std::string plots = drawPlots(deck.outputDirectory);
        summary["plots"] = plots;
        out << "freerun manoeuvre: " << plots << "\n";
        writeSummary(summary, start, file);
    }
    out << "freerun manoeuvre: wrote " << file.string() << "\n";
    return 0;
}

} // namespace freerun::app

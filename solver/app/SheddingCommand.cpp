#include "SheddingCommand.hpp"

#include "postproc/Oscillation.hpp"
#include "solver/io/Csv.hpp"
#include "solver/io/Json.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <sstream>

namespace freerun::app {

namespace {

using postproc::OscillationError;

const char* kSheddingUsage = R"(freerun shedding: vortex shedding from force coefficients

usage:
  freerun shedding FORCES.csv [--lift COLUMN] [--drag COLUMN] [--time COLUMN] [--from T]
                   [--length L] [--speed U] [--output shedding.json]

Reads a history written by `freerun run` (forces.csv) or any CSV with a header line. Over
the whole periods of the lift signal after --from (upward crossings of its mean, linearly
interpolated) it reports the shedding frequency f and the Strouhal number St = f L / U,
the lift's mean and amplitude (half the peak-to-peak, averaged per period) and the drag's
mean and amplitude over the same window.

options:
  --lift COLUMN   lift coefficient column (default: the one column ending in _Cy)
  --drag COLUMN   drag coefficient column (default: the one column ending in _Cx)
  --time COLUMN   time column (default: time)
  --from T        start of the analysis window, s (default: half the record)
  --length L      reference length of St, m (default 1)
  --speed U       reference speed of St, m/s (default 1)
  --output FILE   also write the numbers as JSON

exit codes: 0 report written, 2 bad input (file, columns, fewer than two periods, options)
)";

struct SheddingArgs {
    std::string file, lift, drag, time = "time", output;
    std::optional<double> from;
    double length = 1, speed = 1;
    bool help = false;
};

double number(const std::string& opt, const std::string& text) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || !std::isfinite(x))
        throw OscillationError(opt + ": found '" + text + "', expected a number");
    return x;
}

SheddingArgs parseShedding(const std::vector<std::string>& v) {
    SheddingArgs a;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string& s = v[i];
        auto value = [&]() {
            if (i + 1 >= v.size()) throw OscillationError(s + " needs a value");
            return v[++i];
        };
        if (s == "--help" || s == "-h")
            a.help = true;
        else if (s == "--lift")
            a.lift = value();
        else if (s == "--drag")
            a.drag = value();
        else if (s == "--time")
            a.time = value();
        else if (s == "--output")
            a.output = value();
        else if (s == "--from")
            a.from = number(s, value());
        else if (s == "--length")
            a.length = number(s, value());
        else if (s == "--speed")
            a.speed = number(s, value());
        else if (!s.empty() && s[0] == '-')
            throw OscillationError("unknown option '" + s + "'");
        else if (a.file.empty())
            a.file = s;
        else
            throw OscillationError("found a second file '" + s + "', expected one CSV file");
    }
    if (!a.help && a.file.empty()) throw OscillationError("expected a CSV file (forces.csv)");
    if (!a.help && (!(a.length > 0) || !(a.speed > 0)))
        throw OscillationError("--length and --speed must be positive");
    return a;
}

// The column named `given`, else the only one ending in `suffix`.
std::size_t columnOf(const io::CsvTable& t, const std::string& given, const std::string& suffix,
                     const std::string& option, const std::string& file) {
    if (!given.empty()) {
        for (std::size_t i = 0; i < t.columns.size(); ++i)
            if (t.columns[i] == given) return i;
        throw OscillationError(file + ": found no column '" + given + "' (" + option + ")");
    }
    std::vector<std::size_t> hits;
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
        const std::string& c = t.columns[i];
        if (c.size() >= suffix.size() &&
            c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0)
            hits.push_back(i);
    }
    if (hits.size() != 1)
        throw OscillationError(file + ": found " + std::to_string(hits.size()) +
                               " columns ending in '" + suffix + "', expected one; name it with " +
                               option);
    return hits[0];
}

io::Json toJson(const postproc::Oscillation& o) {
    io::Json j = io::Json::object();
    j["mean"] = o.mean;
    j["amplitude"] = o.amplitude;
    j["min"] = o.min;
    j["max"] = o.max;
    return j;
}

} // namespace

int runShedding(const std::vector<std::string>& args, std::ostream& out) {
    const SheddingArgs a = parseShedding(args);
    if (a.help) {
        out << kSheddingUsage;
        return 0;
    }
    io::CsvTable t;
    try {
        t = io::readCsv(a.file);
    } catch (const io::CsvError& e) {
        throw OscillationError(e.what());
    }
    const std::size_t ct = columnOf(t, a.time, "time", "--time", a.file);
    const std::size_t cl = columnOf(t, a.lift, "_Cy", "--lift", a.file);
    const std::size_t cd = columnOf(t, a.drag, "_Cx", "--drag", a.file);
    std::vector<double> time, lift, drag;
    for (const auto& row : t.rows) {
        time.push_back(row[ct]);
        lift.push_back(row[cl]);
        drag.push_back(row[cd]);
    }
    if (time.empty()) throw OscillationError(a.file + ": no rows");
    const double from = a.from ? *a.from : 0.5 * (time.front() + time.back());
    postproc::Shedding s;
    try {
        s = postproc::analyseShedding(time, lift, drag, from, a.length, a.speed);
    } catch (const OscillationError& e) {
        throw OscillationError(a.file + ": " + e.what());
    }
    std::ostringstream r;
    r << std::setprecision(6);
    r << "window          t = " << s.lift.start << " .. " << s.lift.end << " s (" << s.lift.periods
      << " periods after " << from << " s)\n"
      << "frequency       " << s.lift.frequency << " Hz (period " << s.lift.period << " s)\n"
      << "Strouhal        " << s.strouhal << "  (L = " << a.length << " m, U = " << a.speed
      << " m/s)\n"
      << "lift  " << t.columns[cl] << "  mean " << s.lift.mean << "  amplitude " << s.lift.amplitude
      << "\n"
      << "drag  " << t.columns[cd] << "  mean " << s.drag.mean << "  amplitude " << s.drag.amplitude
      << "\n";
    out << r.str();
    if (!a.output.empty()) {
        io::Json j = io::Json::object();
        j["file"] = a.file;
        j["window"] = io::Json::array();
        j["window"].push_back(s.lift.start);
        j["window"].push_back(s.lift.end);
        j["periods"] = s.lift.periods;
        j["frequency"] = s.lift.frequency;
        j["strouhal"] = s.strouhal;
        j["lift"] = toJson(s.lift);
        j["drag"] = toJson(s.drag);
        io::writeJsonAtomically(a.output, j);
        out << "wrote " << a.output << "\n";
    }
    return 0;
}

} // namespace freerun::app

#include "GciCommand.hpp"

#include "postproc/GciStudy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace freerun::app {

namespace {

using postproc::GciError;

const char* kGciUsage = R"(freerun gci: grid convergence index of one quantity on three grids
(Celik et al. 2008, J. Fluids Eng. 130(7), 078001)

usage:
  freerun gci --key KEY.PATH FINE/summary.json MEDIUM/summary.json COARSE/summary.json
              [--dimension 2|3] [--volume V | --h h1,h2,h3] [--output gci.json]
  freerun gci --phi phi1,phi2,phi3 (--h h1,h2,h3 | --cells N1,N2,N3 --volume V)
              [--dimension 2|3] [--output gci.json]

Give the grids fine to coarse (grid 1 finest); the order is checked, not sorted. Each
summary.json gives the value at KEY.PATH, the cell count N (`cells`) and the total volume V
(`volume`, else `volume_integrals.volume`), so that h = (V/N)^(1/dimension).

options:
  --key KEY.PATH     dotted key path of a number in each summary.json, e.g.
                     forces.hull.coefficient.0 (a whole number indexes a list; x, y, z
                     the components of a vector: forces.hull.coefficient.x)
  --dimension D      2 or 3 (default 3); with 2, V is an area (or any volume proportional
                     to it: only ratios of h count)
  --volume V         total volume, one value for all grids or V1,V2,V3; replaces the
                     summaries' volume
  --h h1,h2,h3       representative cell sizes, instead of (V/N)^(1/D)
  --cells N1,N2,N3   cell counts for --phi
  --phi a,b,c        the quantity on grids 1, 2, 3 given directly, instead of summaries
  --output FILE      also write every number of the report as JSON (relative errors and
                     GCI as fractions, undefined values as null)

exit codes: 0 report written (the convergence type and its notes carry the verdict),
            2 bad input (files, keys, values, options)
)";

struct GciArgs {
    std::vector<std::string> files;
    std::string key;
    std::optional<std::vector<double>> h, phi, cells, volume;
    int dimension = 3;
    std::string output;
    bool help = false;
};

/// "a,b,c" as numbers; `counts` lists how many values the option takes.
std::vector<double> numberList(const std::string& opt, const std::string& text,
                               std::initializer_list<std::size_t> counts, const char* expected) {
    std::vector<double> xs;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        char* end = nullptr;
        const double x = std::strtod(item.c_str(), &end);
        if (item.empty() || *end || !std::isfinite(x))
            throw GciError(opt + ": found '" + text + "', expected " + expected);
        xs.push_back(x);
        start = comma + 1;
    }
    for (std::size_t n : counts)
        if (xs.size() == n) return xs;
    throw GciError(opt + ": found " + std::to_string(xs.size()) + " values in '" + text +
                   "', expected " + expected);
}

GciArgs parseGci(const std::vector<std::string>& v) {
    GciArgs a;
    const char* three = "three numbers separated by commas, grid 1 (finest) first";
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string& s = v[i];
        auto value = [&]() {
            if (i + 1 >= v.size()) throw GciError(s + " needs a value");
            return v[++i];
        };
        if (s == "--help" || s == "-h")
            a.help = true;
        else if (s == "--key")
            a.key = value();
        else if (s == "--h")
            a.h = numberList(s, value(), {3}, three);
        else if (s == "--phi")
            a.phi = numberList(s, value(), {3}, three);
        else if (s == "--cells")
            a.cells = numberList(s, value(), {3}, three);
        else if (s == "--volume")
            a.volume = numberList(s, value(), {1, 3}, "one volume, or three separated by commas");
        else if (s == "--output")
            a.output = value();
        else if (s == "--dimension") {
            const std::string d = value();
            if (d != "2" && d != "3")
                throw GciError("--dimension: found '" + d + "', expected 2 or 3");
            a.dimension = d == "2" ? 2 : 3;
        } else if (!s.empty() && s[0] == '-')
            throw GciError("unknown option '" + s + "'");
        else
            a.files.push_back(s);
    }
    return a;
}

double volumeOf(const GciArgs& a, int i) {
    return (*a.volume)[a.volume->size() == 3 ? i : 0];
}

std::array<postproc::GciGrid, 3> gridsFromSummaries(const GciArgs& a) {
    if (a.files.size() != 3)
        throw GciError("found " + std::to_string(a.files.size()) +
                       " summary files, expected 3 (fine, medium, coarse)");
    if (a.key.empty()) throw GciError("summary files need --key KEY.PATH (the quantity)");
    if (a.phi || a.cells)
        throw GciError("--phi and --cells are for numbers given directly, not with summary files");
    std::array<postproc::GciGrid, 3> g;
    for (int i = 0; i < 3; ++i) {
        const auto s = postproc::readSummaryGrid(a.files[i], a.key);
        if (a.h) {
            g[i] = {(*a.h)[i], s.phi, s.cells, a.files[i]};
            continue;
        }
        g[i] = postproc::gciGridOf(s, a.files[i], a.dimension,
                                   a.volume ? std::optional(volumeOf(a, i)) : std::nullopt,
                                   "; or give --volume V or --h h1,h2,h3");
    }
    return g;
}

std::array<postproc::GciGrid, 3> gridsFromNumbers(const GciArgs& a) {
    if (!a.phi)
        throw GciError("expected three summary.json files with --key KEY.PATH, or --phi "
                       "phi1,phi2,phi3");
    if (!a.key.empty()) throw GciError("--key needs three summary.json files");
    if (!a.h && !(a.cells && a.volume))
        throw GciError("--phi needs --h h1,h2,h3, or --cells N1,N2,N3 with --volume V");
    std::array<postproc::GciGrid, 3> g;
    for (int i = 0; i < 3; ++i) {
        g[i].phi = (*a.phi)[i];
        if (a.cells) g[i].cells = (*a.cells)[i];
        g[i].h = a.h ? (*a.h)[i]
                     : postproc::representativeCellSize(volumeOf(a, i), (*a.cells)[i], a.dimension);
    }
    return g;
}

} // namespace

int runGci(const std::vector<std::string>& args, std::ostream& out) {
    const GciArgs a = parseGci(args);
    if (a.help) {
        out << kGciUsage;
        return 0;
    }
    const auto grids = a.files.empty() ? gridsFromNumbers(a) : gridsFromSummaries(a);
    const std::string quantity = a.key.empty() ? "phi" : a.key;
    const auto r = postproc::gridConvergenceIndex(grids);
    out << postproc::formatGciReport(r, quantity);
    if (!a.output.empty()) {
        io::writeJsonAtomically(a.output, postproc::toJson(r, quantity));
        out << "wrote " << a.output << "\n";
    }
    return 0;
}

} // namespace freerun::app

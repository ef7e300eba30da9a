#include "postproc/CaptiveGci.hpp"

#include "postproc/GciStudy.hpp"
#include "solver/io/AtomicFile.hpp"
#include "solver/io/Csv.hpp"
#include "solver/io/Json.hpp"
#include "solver/io/Schema.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace freerun::postproc {

namespace {

// CSV cells: the shortest round-trip text, nan for what the procedure leaves undefined
std::string cell(double v) {
    return std::isnan(v) ? "nan" : io::formatNumber(v);
}

std::string shown(double v, const char* format) {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

} // namespace

std::vector<DerivativeGci> derivativeGci(const std::array<CaptiveFit, 3>& fits,
                                         const std::array<GciGrid, 3>& grids,
                                         const GciOptions& options) {
    const std::size_t count = fits[0].derivatives().size();
    for (int i = 1; i < 3; ++i)
        if (fits[i].derivatives().size() != count)
            throw std::invalid_argument("derivative GCI: grid " + std::to_string(i + 1) + " has " +
                                        std::to_string(fits[i].derivatives().size()) +
                                        " derivatives, grid 1 " + std::to_string(count) +
                                        ", expected one model on all grids");
    std::vector<DerivativeGci> out;
    for (const auto& eq : fits[0].equations)
        for (const auto& d : eq.derivatives) {
            std::array<GciGrid, 3> g = grids;
            // derivative() throws std::invalid_argument when a fit lacks the name
            for (int i = 0; i < 3; ++i) g[i].phi = fits[i].derivative(d.name).value;
            out.push_back({d.name, eq.equation, gridConvergenceIndex(g, options)});
        }
    return out;
}

void writeDerivativeGciJson(const std::filesystem::path& path,
                            const std::vector<DerivativeGci>& gci, std::string_view source) {
    io::Json j = io::Json::object();
    j["method"] = "Celik et al. (2008), J. Fluids Eng. 130(7), 078001; each derivative is a "
                  "least-squares fit of the captive matrix on that grid";
    j["source"] = source;
    // the grids as toJson writes them (a cell count as an integer), without the phi of one
    io::Json grids = gci.empty() ? io::Json::array() : toJson(gci.front().result, "").at("grids");
    for (auto& g : grids) g.erase("phi");
    j["grids"] = std::move(grids);
    io::Json derivatives = io::Json::object();
    for (const auto& d : gci) {
        io::Json o = io::Json::object();
        o["equation"] = std::string(toString(d.equation));
        o["values"] = io::Json::array();
        for (const auto& g : d.result.grids) o["values"].push_back(g.phi);
        o["gci"] = toJson(d.result, d.name);
        derivatives[d.name] = std::move(o);
    }
    j["derivatives"] = std::move(derivatives);
    io::writeJsonAtomically(path, j);
}

void writeDerivativeGciCsv(const std::filesystem::path& path,
                           const std::vector<DerivativeGci>& gci) {
    io::writeTextAtomically(path, [&](std::ostream& os) {
        os << io::csvHeader({"derivative", "phi1", "phi2", "phi3", "p", "phi_ext21",
                             "gci_fine21_percent", "convergence"})
           << "\n";
        for (const auto& d : gci) {
            const GciResult& r = d.result;
            os << d.name;
            for (double v : {r.grids[0].phi, r.grids[1].phi, r.grids[2].phi, r.p, r.phiExt21,
                             100.0 * r.gciFine21})
                os << "," << cell(v);
            os << "," << toString(r.convergence) << "\n";
        }
    });
}

std::string formatDerivativeGciTable(const std::vector<DerivativeGci>& gci) {
    std::ostringstream os;
    if (gci.empty()) return {};
    const GciResult& first = gci.front().result;
    os << "grid convergence of the derivatives (Celik et al. 2008), grid 1 finest: N = ";
    for (int i = 0; i < 3; ++i) os << (i ? ", " : "") << shown(first.grids[i].cells, "%.0f");
    os << "; r21 = " << shown(first.r21, "%.4g") << ", r32 = " << shown(first.r32, "%.4g") << "\n";
    os << std::left << std::setw(8) << "" << std::setw(14) << "grid 1" << std::setw(14) << "grid 2"
       << std::setw(14) << "grid 3" << std::setw(9) << "p" << std::setw(14) << "phi_ext21"
       << std::setw(12) << "GCI21 %"
       << "convergence\n";
    for (const auto& d : gci) {
        const GciResult& r = d.result;
        os << std::setw(8) << d.name;
        for (const auto& g : r.grids) os << std::setw(14) << shown(g.phi, "%.5e");
        os << std::setw(9) << shown(r.p, "%.3g") << std::setw(14) << shown(r.phiExt21, "%.5e")
           << std::setw(12) << shown(100.0 * r.gciFine21, "%.3g") << toString(r.convergence)
           << "\n";
    }
    return os.str();
}

} // namespace freerun::postproc

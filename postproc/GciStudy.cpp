#include "GciStudy.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace freerun::postproc {

namespace {

[[noreturn]] void fail(const std::string& file, std::string_view keyPath, const std::string& found,
                       const std::string& expected) {
    throw GciError(file + ": " + std::string(keyPath) + ": found " + found + ", expected " +
                   expected);
}

std::string str(double x) {
    std::ostringstream os;
    os << std::setprecision(10) << x;
    return os.str();
}

std::string describe(const io::Json& v) {
    if (v.is_string()) return "a string \"" + v.get<std::string>() + "\"";
    // freerun writes NaN and Inf as null (Json.hpp), so say what a null may stand for
    if (v.is_null()) return "null (a value that was not a finite number)";
    return std::string(v.is_object() || v.is_array() ? "an " : "a ") + v.type_name();
}

std::string keysOf(const io::Json& object) {
    if (object.size() == 0) return " (it is empty)";
    std::string s = " (its keys:";
    std::size_t shown = 0;
    for (const auto& [k, v] : object.items()) {
        if (++shown > 12) {
            s += " ...";
            break;
        }
        s += (shown > 1 ? ", " : " ") + k;
    }
    return s + ")";
}

/// A part of a key path that indexes an array: digits only.
bool isIndex(const std::string& part) {
    return !part.empty() && part.size() < 10 &&
           part.find_first_not_of("0123456789") == std::string::npos;
}

} // namespace

double numberAt(const io::Json& doc, std::string_view keyPath, const std::string& file) {
    const io::Json* node = &doc;
    std::string walked; // the key path up to `node`
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = keyPath.find('.', start);
        const std::string part(keyPath.substr(
            start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
        const std::string where = walked.empty() ? "the top level" : "'" + walked + "'";
        if (part.empty())
            fail(file, keyPath, "an empty part in the key path",
                 "parts separated by single dots, e.g. forces.hull.coefficient.0");
        if (node->is_object()) {
            if (!node->contains(part))
                fail(file, keyPath, "no key '" + part + "' in " + where + keysOf(*node),
                     "a key path to a number");
            node = &node->at(part);
        } else if (node->is_array()) {
            // a vector (force, moment, ...) is an array of 3: x, y, z name its components
            const bool vector = node->size() == 3;
            const std::string range = "an index from 0 to " + std::to_string(node->size() - 1) +
                                      (vector ? " or x, y, z" : "");
            const bool component = vector && (part == "x" || part == "y" || part == "z");
            if (!component && !isIndex(part))
                fail(file, keyPath,
                     "'" + part + "' for " + where + ", an array of " +
                         std::to_string(node->size()),
                     node->size() > 0 ? range : "a non-empty array");
            const std::size_t i =
                component ? static_cast<std::size_t>(part[0] - 'x') : std::stoul(part);
            if (i >= node->size())
                fail(file, keyPath,
                     "index " + part + " in " + where + ", an array of " +
                         std::to_string(node->size()),
                     node->size() > 0 ? range : "a non-empty array");
            node = &node->at(i);
        } else {
            fail(file, keyPath, describe(*node) + " at " + where,
                 "an object or an array to look up '" + part + "' in");
        }
        walked += (walked.empty() ? "" : ".") + part;
        if (dot == std::string_view::npos) break;
        start = dot + 1;
    }
    if (!node->is_number()) fail(file, keyPath, describe(*node), "a number");
    return node->get<double>();
}

SummaryGrid readSummaryGrid(const std::filesystem::path& file, std::string_view keyPath) {
    const std::string name = file.string();
    const std::string what = "a summary.json written by freerun run";
    if (!std::filesystem::is_regular_file(file))
        throw GciError(name + ": found no such file, expected " + what);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw GciError(name + ": cannot be read, expected " + what);
    io::Json doc;
    try {
        doc = io::parseJson(text.str());
    } catch (const io::JsonError& e) {
        throw GciError(name + ": " + e.what() + " (expected " + what + ")");
    }
    SummaryGrid g;
    g.phi =
        keyPath.empty() ? std::numeric_limits<double>::quiet_NaN() : numberAt(doc, keyPath, name);
    g.cells = numberAt(doc, "cells", name);
    if (!(g.cells >= 1.0) || g.cells != std::floor(g.cells))
        fail(name, "cells", str(g.cells), "a whole number of cells >= 1");
    const char* volumeKey = nullptr;
    if (doc.is_object() && doc.contains("volume"))
        volumeKey = "volume";
    else if (doc.is_object() && doc.contains("volume_integrals") &&
             doc.at("volume_integrals").is_object() &&
             doc.at("volume_integrals").contains("volume"))
        volumeKey = "volume_integrals.volume";
    if (volumeKey) {
        g.volume = numberAt(doc, volumeKey, name);
        if (!(*g.volume > 0.0)) fail(name, volumeKey, str(*g.volume), "a total volume > 0");
    }
    return g;
}

GciGrid gciGridOf(const SummaryGrid& s, const std::string& file, int dimension,
                  std::optional<double> volume, std::string_view remedy) {
    if (!volume && !s.volume)
        throw GciError(file +
                       ": found no key 'volume' (nor 'volume_integrals.volume'), expected the "
                       "total volume for h = (V/N)^(1/dimension)" +
                       std::string(remedy));
    GciGrid g;
    g.phi = s.phi;
    g.cells = s.cells;
    g.source = file;
    g.h = representativeCellSize(volume ? *volume : *s.volume, s.cells, dimension);
    return g;
}

io::Json toJson(const GciResult& r, std::string_view quantity) {
    io::Json j = io::Json::object();
    j["method"] = "Celik et al. (2008), J. Fluids Eng. 130(7), 078001";
    j["quantity"] = quantity;
    io::Json grids = io::Json::array();
    for (const auto& g : r.grids) {
        io::Json o = io::Json::object();
        o["source"] = g.source.empty() ? io::Json() : io::Json(g.source);
        // a count, so 1024 rather than 1024.0 (NaN, unknown, is null)
        if (std::isfinite(g.cells) && g.cells == std::floor(g.cells) && std::abs(g.cells) < 1e15)
            o["cells"] = static_cast<std::int64_t>(g.cells);
        else
            o["cells"] = g.cells;
        o["h"] = g.h;
        o["phi"] = g.phi;
        grids.push_back(std::move(o));
    }
    j["grids"] = std::move(grids);
    j["r21"] = r.r21;
    j["r32"] = r.r32;
    j["epsilon21"] = r.epsilon21;
    j["epsilon32"] = r.epsilon32;
    j["R"] = r.R;
    j["convergence"] = toString(r.convergence);
    j["p"] = r.p;
    j["iterations"] = r.iterations;
    j["order_converged"] = r.orderConverged;
    const std::pair<const char*, double> estimates[] = {{"phi_ext21", r.phiExt21},
                                                        {"phi_ext32", r.phiExt32},
                                                        {"e_a21", r.ea21},
                                                        {"e_a32", r.ea32},
                                                        {"e_ext21", r.eext21},
                                                        {"e_ext32", r.eext32},
                                                        {"gci_fine21", r.gciFine21},
                                                        {"gci_fine32", r.gciFine32},
                                                        {"safety_factor", r.safetyFactor}};
    for (const auto& [key, value] : estimates) j[key] = value;
    io::Json notes = io::Json::array();
    for (const auto& n : r.notes) notes.push_back(n);
    j["notes"] = std::move(notes);
    return j;
}

} // namespace freerun::postproc

#pragma once
// A grid convergence study from the summary.json files of runs on three grids (docs/architecture.md
// "Interfaces users touch": summary.json holds `cells` and the results), and the JSON form
// of its result.

#include "Gci.hpp"

#include "solver/io/Json.hpp"

#include <filesystem>
#include <optional>
#include <string_view>

namespace freerun::postproc {

/// What one grid's summary.json says.
struct SummaryGrid {
    double phi = 0.0;   ///< the number at the key path
    double cells = 0.0; ///< `cells`
    /// `volume`, else `volume_integrals.volume` (what `freerun run` writes), if either exists
    std::optional<double> volume;
};

/// The number at a dotted key path, e.g. "forces.hull.coefficient.0": each part names a
/// member of an object, or is a whole number indexing an array; x, y and z index an array
/// of 3 (a vector: "forces.hull.force.x"). Throws GciError naming `file`, the key path,
/// what was found, the keys at the last level found and what was expected.
double numberAt(const io::Json& doc, std::string_view keyPath, const std::string& file);

/// Reads `file` (a summary.json); throws GciError when it is missing, is not JSON, or lacks
/// a number at `keyPath` or a cell count. An empty `keyPath` reads the grid alone (cells and
/// volume; phi is then NaN), for a quantity computed elsewhere from the runs on that grid.
SummaryGrid readSummaryGrid(const std::filesystem::path& file, std::string_view keyPath);

/// The grid of a study that `s` (read from `file`) describes: its phi, cells, `file` as the
/// source and h = (V/N)^(1/dimension), with V = `volume` when given, else the summary's.
/// Throws GciError naming the file when neither gives V; `remedy` ends that message (the
/// options that would give one, e.g. "; or give --volume V").
GciGrid gciGridOf(const SummaryGrid& s, const std::string& file, int dimension,
                  std::optional<double> volume = std::nullopt, std::string_view remedy = {});

/// Every field of the result (relative errors and GCI as fractions; NaN as null), with the
/// quantity's name and the method's reference.
io::Json toJson(const GciResult& r, std::string_view quantity);

} // namespace freerun::postproc

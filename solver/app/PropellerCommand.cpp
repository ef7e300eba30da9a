#include "PropellerCommand.hpp"

#include "solver/io/Json.hpp"
#include "solver/io/PropellerDeck.hpp"

#include <chrono>
#include <cstdio>

namespace freerun::app {

namespace {

/// What the blade measures as, from its generated sections: the expanded area ratio of the
/// table, and chord and pitch at 0.7 R from the 3D points of the section there.
io::Json geometry(const mesh::PropellerModel& m) {
    const mesh::BladeSections s = mesh::bladeSections(m.blade, m.sections, m.chordPoints);
    const mesh::SectionMeasure at07 = mesh::measureSection(s.back[s.at07], s.face[s.at07]);
    const mesh::BladeRow row = mesh::bladeRowAt(m.blade, 0.7);
    io::Json g;
    g["diameter_m"] = m.blade.diameter;
    g["blades"] = m.blade.blades;
    g["hand"] = m.blade.rightHanded ? "right" : "left";
    g["expanded_area_ratio"] = mesh::expandedAreaRatio(m.blade);
    g["chord_07R_m"] = at07.chord;
    g["pitch_07R_m"] = at07.pitch;
    g["pitch_ratio_07R"] = at07.pitch / m.blade.diameter;
    g["thickness_ratio_07R"] = row.tc;
    g["camber_ratio_07R"] = row.fc;
    g["skew_07R_deg"] = row.skewDeg;
    return g;
}

void report(const io::Json& g, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "  D %.4g m, Z %d, %s-handed, AE/A0 %.4f; at 0.7 R: chord %.5g m, P/D %.4f, "
                  "t/c %.4f, f/c %.4f, skew %.2f deg\n",
                  g["diameter_m"].get<double>(), g["blades"].get<int>(),
                  g["hand"].get<std::string>().c_str(), g["expanded_area_ratio"].get<double>(),
                  g["chord_07R_m"].get<double>(), g["pitch_ratio_07R"].get<double>(),
                  g["thickness_ratio_07R"].get<double>(), g["camber_ratio_07R"].get<double>(),
                  g["skew_07R_deg"].get<double>());
    out << line;
}

} // namespace

const char* propellerUsage() {
    return R"(freerun propeller: a propeller from a blade description to a CAD solid (docs/propellers.md)

usage:
  freerun propeller DECK.yaml [--check] [--set key.path=value ...]

The deck (docs/propeller-deck-reference.md) gives the propeller: a Wageningen B-series
(blades, P/D, AE/A0) or a radial blade table (r/R, c/D, P/D, t/c, f/c, skew, rake) with
NACA 66 or NACA 4-digit sections, the hub and an optional duct. The blades are lofted
through their sections and fused with the hub by Gmsh's OpenCASCADE kernel; results go to
output.directory (default: results/ next to the deck): <case>.step, <case>.stl and
summary.json (the geometry measured back from the blade, the solid's volume and checks).
--check validates the deck and prints the geometry; it writes nothing. --set key.path=value
overrides a deck key as for freerun run (e.g. --set propeller.blade.pitch_ratio=1.2).

exit codes: 0 success, 2 bad input (deck, blade table, hub or duct that does not fit)
)";
}

int checkPropellerDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                       std::ostream& out) {
    const io::PropellerDeck d = io::loadPropellerDeck(deckFile, overrides);
    out << "propeller deck " << deckFile << ": valid\n";
    report(geometry(d.model), out);
    return 0;
}

int runPropellerDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                     std::ostream& out) {
    const auto start = std::chrono::steady_clock::now();
    const io::PropellerDeck d = io::loadPropellerDeck(deckFile, overrides);
    io::Json summary;
    summary["case"] = d.name;
    summary["geometry"] = geometry(d.model);
    report(summary["geometry"], out);
    out << "  building the solid (" << d.model.sections << " sections x " << d.model.chordPoints
        << " chordwise intervals)...\n"
        << std::flush;
    const std::filesystem::path step = d.step ? d.outputDirectory / (d.name + ".step") : "";
    const std::filesystem::path stl = d.stl ? d.outputDirectory / (d.name + ".stl") : "";
    const mesh::PropellerCadReport r = mesh::writePropellerCad(d.model, step, stl, d.stlSize);
    io::Json cad;
    cad["solids"] = r.solids;
    cad["volume_m3"] = r.volume;
    cad["hub_volume_m3"] = r.hubVolume;
    cad["blade_volume_from_sections_m3"] = r.bladeVolume;
    if (d.model.duct) cad["duct_volume_m3"] = r.ductVolume;
    cad["open_boundary_curves"] = r.openCurves;
    if (d.stl) {
        cad["stl_triangles"] = r.triangles;
        cad["stl_open_edges"] = r.openEdges;
        cad["stl_non_manifold_edges"] = r.nonManifoldEdges;
    }
    cad["step"] = step.string();
    cad["stl"] = stl.string();
    summary["cad"] = cad;
    summary["status"] = "written";
    summary["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::writeJsonAtomically(d.outputDirectory / "summary.json", summary);
    out << "  " << r.solids << " solid(s), volume " << r.volume << " m^3 (blades "
        << r.volume - r.hubVolume << " m^3 outside the hub against "
        << d.model.blade.blades * r.bladeVolume << " from the sections)\n";
    if (d.step) out << "  wrote " << step.string() << "\n";
    if (d.stl)
        out << "  wrote " << stl.string() << " (" << r.triangles << " triangles, " << r.openEdges
            << " open edges)\n";
    return 0;
}

} // namespace freerun::app

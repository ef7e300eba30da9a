#include "PropellerCad.hpp"

#include "GmshPropeller.hpp"
#include "MessageText.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <unistd.h>

namespace freerun::mesh {

namespace fs = std::filesystem;

namespace {

using gmshprop::fail;

constexpr double pi = std::numbers::pi;

/// Volume of one blade outside the hub: the section areas (on their cylinders) integrated
/// over the radius by the trapezoidal rule, from the hub radius.
double bladeVolume(const BladeSpec& spec, const BladeSections& s, int chordPoints) {
    const double rh = 0.5 * spec.hubRatio * spec.diameter, R = 0.5 * spec.diameter;
    auto area = [&](double r) {
        const BladeRow row = bladeRowAt(spec, r / R);
        const double c = row.cD * spec.diameter;
        return sectionArea(bladeSectionOutline(spec, row, chordPoints)) * c * c;
    };
    std::vector<double> r{rh};
    for (double x : s.radius)
        if (x > rh) r.push_back(x);
    double v = 0;
    for (std::size_t k = 1; k < r.size(); ++k)
        v += 0.5 * (area(r[k]) + area(r[k - 1])) * (r[k] - r[k - 1]);
    return v;
}

/// Edges of a triangulation not shared by exactly two triangles: (open, non-manifold).
std::pair<std::size_t, std::size_t> badEdges(const std::vector<std::size_t>& tri) {
    std::map<std::pair<std::size_t, std::size_t>, int> uses;
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            std::size_t a = tri[t + e], b = tri[t + (e + 1) % 3];
            if (a > b) std::swap(a, b);
            ++uses[{a, b}];
        }
    std::size_t open = 0, many = 0;
    for (const auto& [edge, n] : uses) {
        if (n == 1) ++open;
        if (n > 2) ++many;
    }
    return {open, many};
}

} // namespace

void validate(const PropellerModel& m) {
    validate(m.blade);
    const double D = m.blade.diameter;
    if (!(std::isfinite(m.hub.forward) && std::isfinite(m.hub.aft) && m.hub.forward > 0 &&
          m.hub.aft > 0))
        fail("hub: forward " + numberText(m.hub.forward) + " m and aft " + numberText(m.hub.aft) +
             " m must both be positive lengths");
    if (m.sections < 5 || m.sections > 200)
        fail("sections " + std::to_string(m.sections) + ", expected 5 to 200");
    if (m.chordPoints < 8 || m.chordPoints > 400)
        fail("chord points " + std::to_string(m.chordPoints) + ", expected 8 to 400");
    // the blade root (first section, inside the hub) must lie on the hub's length
    const BladeSections s = bladeSections(m.blade, m.sections, m.chordPoints);
    double lo = 1e300, hi = -1e300;
    for (const auto* side : {&s.back.front(), &s.face.front()})
        for (const Vec3& p : *side) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
    if (lo < -m.hub.aft || hi > m.hub.forward)
        fail("hub: the blade root spans x = " + numberText(lo) + " to " + numberText(hi) +
             " m, outside the hub (from " + numberText(-m.hub.aft) + " to " +
             numberText(m.hub.forward) + " m)");
    if (m.duct) {
        const DuctSpec& d = *m.duct;
        if (!(std::isfinite(d.innerDiameter) && d.innerDiameter > D))
            fail("duct: inner diameter " + numberText(d.innerDiameter) +
                 " m is not larger than the propeller diameter " + numberText(D) +
                 " m (the blade tips would cut the duct)");
        if (!(std::isfinite(d.length) && d.length > 0))
            fail("duct: length " + numberText(d.length) + " m, expected a positive length");
        if (!(d.thicknessRatio > 0 && d.thicknessRatio < 0.4))
            fail("duct: thickness ratio " + numberText(d.thicknessRatio) +
                 ", expected t / length in (0, 0.4)");
        if (!std::isfinite(d.centre)) fail("duct: centre is not a finite number");
    }
}

PropellerCadReport writePropellerCad(const PropellerModel& m, const fs::path& step,
                                     const fs::path& stl, double stlSize) {
    validate(m);
    const BladeSpec& b = m.blade;
    const BladeSections s = bladeSections(b, m.sections, m.chordPoints);
    PropellerCadReport report;
    gmshprop::Session session("propeller");
    gmshprop::guarded("OpenCASCADE/Gmsh could not build the propeller", [&] {
        namespace occ = gmsh::model::occ;
        const gmshprop::Solids solids = gmshprop::addSolids(m, s);
        gmsh::vectorpair volumes;
        gmsh::model::getEntities(volumes, 3);
        report.solids = int(volumes.size());
        for (const auto& [dim, tag] : volumes) {
            double mass = 0;
            occ::getMass(dim, tag, mass);
            (tag == solids.propeller ? report.volume : report.ductVolume) += mass;
        }
        // closed solids: every curve of a volume's boundary bounds exactly two of its faces
        for (const auto& v : volumes) {
            gmsh::vectorpair faces;
            gmsh::model::getBoundary({v}, faces, false, false, false);
            std::map<int, int> uses;
            for (const auto& f : faces) {
                gmsh::vectorpair curves;
                gmsh::model::getBoundary({f}, curves, false, false, false);
                for (const auto& c : curves) ++uses[std::abs(c.second)];
            }
            for (const auto& [curve, n] : uses)
                if (n != 2) ++report.openCurves;
        }
        report.bladeVolume = bladeVolume(b, s, m.chordPoints);
        const double rh = 0.5 * b.hubRatio * b.diameter;
        report.hubVolume = pi * rh * rh * (m.hub.forward + m.hub.aft);
        gmshprop::writeAtomically(step);
        if (!stl.empty()) {
            const double h = stlSize > 0 ? stlSize : b.diameter / 60;
            gmsh::option::setNumber("Mesh.MeshSizeMax", h);
            gmsh::option::setNumber("Mesh.MeshSizeMin", h / 20);
            gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 24);
            gmsh::model::mesh::generate(2);
            std::vector<std::size_t> tri, nodesOf;
            gmsh::model::mesh::getElementsByType(2, tri, nodesOf);
            report.triangles = tri.size();
            std::tie(report.openEdges, report.nonManifoldEdges) = badEdges(nodesOf);
            gmshprop::writeAtomically(stl);
        }
    });
    return report;
}

std::vector<double> stepSolidVolumes(const fs::path& step) {
    if (!fs::is_regular_file(step)) fail("no STEP file " + step.string());
    gmshprop::Session session("step");
    std::vector<double> volumes;
    try {
        gmsh::vectorpair shapes;
        gmsh::model::occ::importShapes(step.string(), shapes, true, "step");
        gmsh::model::occ::synchronize();
        for (const auto& [dim, tag] : shapes)
            if (dim == 3) {
                double v = 0;
                gmsh::model::occ::getMass(dim, tag, v);
                volumes.push_back(v);
            }
    } catch (const std::string& e) {
        fail("could not read the STEP file " + step.string() + ": " + e);
    }
    return volumes;
}

} // namespace freerun::mesh

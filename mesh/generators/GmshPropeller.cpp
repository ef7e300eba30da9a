#include "GmshPropeller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <numbers>
#include <unistd.h>

namespace freerun::mesh::gmshprop {

namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;

/// A section as a closed wire of three edges: a spline along the back from the trailing
/// edge to the leading edge, one along the face back to the trailing edge, and a line across
/// the open trailing edge. The vertex at the leading edge lets the loft pair the sections'
/// edges one to one (with a single spline round the nose, OpenCASCADE paired them so that
/// the blade's volume was 15 % off the integral of its section areas).
/// With a sharp trailing edge (back and face ending at one point) the wire has two edges.
int sectionWire(const std::vector<Vec3>& back, const std::vector<Vec3>& face) {
    auto point = [](const Vec3& p) { return gmsh::model::occ::addPoint(p.x(), p.y(), p.z()); };
    const bool sharp = (back.back() - face.back()).norm() == 0;
    std::vector<int> b, f;
    for (std::size_t i = back.size(); i-- > 0;) b.push_back(point(back[i]));
    f.push_back(b.back()); // the leading edge, shared
    for (std::size_t i = 1; i + (sharp ? 1 : 0) < face.size(); ++i) f.push_back(point(face[i]));
    if (sharp) f.push_back(b.front()); // the trailing edge, shared
    const int sb = gmsh::model::occ::addSpline(b), sf = gmsh::model::occ::addSpline(f);
    if (sharp) return gmsh::model::occ::addWire({sb, sf});
    const int edge = gmsh::model::occ::addLine(f.back(), b.front());
    return gmsh::model::occ::addWire({sb, sf, edge});
}

/// Closes a section's trailing edge: back and face moved towards each other in proportion
/// to the chord fraction from the leading edge (as the closed-TE NACA 4-digit form does),
/// so they meet half way across the open trailing edge.
void closeTrailingEdge(std::vector<Vec3>& back, std::vector<Vec3>& face) {
    const Vec3 le = back.front(), gap = back.back() - face.back();
    const Vec3 chord = 0.5 * (back.back() + face.back()) - le;
    auto fraction = [&](const Vec3& p) {
        return std::clamp((p - le).dot(chord) / chord.squaredNorm(), 0.0, 1.0);
    };
    for (Vec3& p : back) p -= 0.5 * fraction(p) * gap;
    for (Vec3& p : face) p += 0.5 * fraction(p) * gap;
    face.back() = back.back();
}

/// One blade as a closed solid: one loft through all the sections, the end sections capped
/// by filling surfaces, sewn into a shell. (Lofts through a few sections each fuse faster
/// with the hub, but their volumes scattered by +-3 % with how the sections were split;
/// one loft is within 0.3-0.6 % of the integral of the section areas.)
int bladeSolid(const BladeSections& s) {
    namespace occ = gmsh::model::occ;
    std::vector<int> wires;
    for (std::size_t k = 0; k < s.radius.size(); ++k)
        wires.push_back(sectionWire(s.back[k], s.face[k]));
    std::vector<int> faces;
    gmsh::vectorpair out;
    occ::addThruSections(wires, out, -1, false, false);
    for (const auto& [dim, tag] : out)
        if (dim == 2) faces.push_back(tag);
    faces.push_back(occ::addSurfaceFilling(wires.front()));
    faces.push_back(occ::addSurfaceFilling(wires.back()));
    const int solid = occ::addVolume({occ::addSurfaceLoop(faces, -1, true)});
    // sewing made the solid's own faces: the loose ones it was sewn from go
    gmsh::vectorpair loose;
    for (int f : faces) loose.push_back({2, f});
    occ::remove(loose, true);
    return solid;
}

} // namespace

void fail(const std::string& what) {
    throw MeshError("propeller: " + what);
}

Session::Session(const char* model) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh::model::add(model);
}

Session::~Session() {
    try {
        gmsh::finalize();
    } catch (...) { // Gmsh throws std::string; a destructor must not throw
    }
}

namespace {
/// OpenCASCADE's STEP writer reports to standard output ("WorkSession : Sending all data")
/// whatever Gmsh's verbosity; the library must not print, so standard output goes to
/// /dev/null while it writes.
class QuietStdout {
public:
    QuietStdout() {
        std::fflush(stdout);
        saved_ = ::dup(1);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, 1);
        if (null >= 0) ::close(null);
    }
    ~QuietStdout() {
        std::fflush(stdout);
        if (saved_ >= 0) {
            ::dup2(saved_, 1);
            ::close(saved_);
        }
    }
    QuietStdout(const QuietStdout&) = delete;
    QuietStdout& operator=(const QuietStdout&) = delete;

private:
    int saved_ = -1;
};
} // namespace

void writeAtomically(const fs::path& target) {
    if (target.empty()) return;
    if (target.has_parent_path()) fs::create_directories(target.parent_path());
    const fs::path tmp = target.parent_path() /
                         (".tmp-" + std::to_string(::getpid()) + "-" + target.filename().string());
    {
        QuietStdout quiet;
        gmsh::write(tmp.string());
    }
    fs::rename(tmp, target);
}

std::pair<int, int> halfCylinders(double x0, double x1, double radius) {
    namespace occ = gmsh::model::occ;
    const int half = occ::addCylinder(x0, 0, 0, x1 - x0, 0, 0, radius, -1, pi);
    gmsh::vectorpair other;
    occ::copy({{3, half}}, other);
    occ::rotate(other, 0, 0, 0, 1, 0, 0, pi);
    return {half, other.front().second};
}

Solids addSolids(const PropellerModel& m, const BladeSections& s) {
    const BladeSpec& b = m.blade;
    Solids solids;
    namespace occ = gmsh::model::occ;
    gmsh::option::setNumber("Geometry.OCCParallel", 1);
    BladeSections closed;
    if (m.sharpTrailingEdge) {
        closed = s;
        for (std::size_t k = 0; k < closed.back.size(); ++k)
            closeTrailingEdge(closed.back[k], closed.face[k]);
    }
    const gmsh::vectorpair blade{{3, bladeSolid(m.sharpTrailingEdge ? closed : s)}};
    gmsh::vectorpair blades = blade;
    for (int k = 1; k < b.blades; ++k) {
        gmsh::vectorpair copy;
        occ::copy(blade, copy);
        occ::rotate(copy, 0, 0, 0, 1, 0, 0, 2 * pi * k / b.blades);
        blades.insert(blades.end(), copy.begin(), copy.end());
    }
    const double rh = 0.5 * b.hubRatio * b.diameter;
    // the hub as two half cylinders, fused with the blades
    const auto [half, other] = halfCylinders(-m.hub.aft, m.hub.forward, rh);
    blades.push_back({3, other});
    gmsh::vectorpair fused;
    std::vector<gmsh::vectorpair> map;
    occ::fuse({{3, half}}, blades, fused, map);
    gmsh::vectorpair ducts;
    if (m.duct) {
        const DuctSpec& d = *m.duct;
        // the section in the plane z = 0, chord along x with its leading edge upstream (+x,
        // where the water comes from), thickness towards +y (radius); its chord line at the
        // radius that puts the narrowest inner radius at D_in / 2
        const double tc = d.thicknessRatio, L = d.length;
        const double rc = 0.5 * d.innerDiameter + L * halfThickness(ThicknessForm::naca4, 0.3, tc);
        const SectionOutline o = sectionOutline(ThicknessForm::naca4, MeanLine::naca4, tc, 0.0, 60);
        const double xLe = d.centre + 0.5 * L;
        std::vector<Vec3> back, face;
        for (std::size_t i = 0; i < o.x.size(); ++i) {
            back.emplace_back(xLe - L * o.x[i], rc + L * o.back[i], 0);
            face.emplace_back(xLe - L * o.x[i], rc + L * o.face[i], 0);
        }
        if (m.sharpTrailingEdge) closeTrailingEdge(back, face);
        const int section = occ::addPlaneSurface({sectionWire(back, face)});
        // revolved in two halves: a whole turn makes a periodic face that Gmsh meshes
        // badly, as the hub's
        gmsh::vectorpair first, second;
        occ::revolve({{2, section}}, 0, 0, 0, 1, 0, 0, pi, first);
        gmsh::vectorpair other;
        occ::copy({{2, section}}, other);
        occ::rotate(other, 0, 0, 0, 1, 0, 0, pi);
        occ::revolve(other, 0, 0, 0, 1, 0, 0, pi, second);
        gmsh::vectorpair halves;
        for (const auto* out : {&first, &second})
            for (const auto& dt : *out)
                if (dt.first == 3) halves.push_back(dt);
        std::vector<gmsh::vectorpair> ductMap;
        occ::fuse({halves.front()}, {halves.back()}, ducts, ductMap);
    }
    occ::synchronize();
    solids.propeller = fused.front().second;
    if (!ducts.empty()) solids.duct = ducts.front().second;
    return solids;
}

} // namespace freerun::mesh::gmshprop

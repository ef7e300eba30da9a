#include "PropellerMesh.hpp"

#include "../MeshBuilder.hpp"
#include "GmshPropeller.hpp"
#include "MessageText.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace freerun::mesh {

namespace {

using gmshprop::fail;
constexpr double pi = std::numbers::pi;

/// The propeller's extent: x range and largest radius of its blades, hub and duct.
struct Extent {
    double xMin = 1e300, xMax = -1e300, radius = 0;
};

Extent propellerExtent(const PropellerModel& m, const BladeSections& s) {
    Extent e;
    for (const auto* side : {&s.back, &s.face})
        for (const auto& section : *side)
            for (const Vec3& p : section) {
                e.xMin = std::min(e.xMin, p.x());
                e.xMax = std::max(e.xMax, p.x());
                e.radius = std::max(e.radius, std::hypot(p.y(), p.z()));
            }
    e.xMin = std::min(e.xMin, -m.hub.aft);
    e.xMax = std::max(e.xMax, m.hub.forward);
    if (m.duct) {
        const DuctSpec& d = *m.duct;
        e.xMin = std::min(e.xMin, d.centre - 0.5 * d.length);
        e.xMax = std::max(e.xMax, d.centre + 0.5 * d.length);
        // the section's outer side: the chord line's radius plus its half thickness
        const double rc = 0.5 * d.innerDiameter +
                          d.length * halfThickness(ThicknessForm::naca4, 0.3, d.thicknessRatio);
        e.radius = std::max(
            e.radius, rc + d.length * halfThickness(ThicknessForm::naca4, 0.3, d.thicknessRatio));
    }
    return e;
}

/// A cylinder on the x axis from x0 to x1, fused from two half cylinders.
int axisCylinder(double x0, double x1, double radius) {
    const auto [half, other] = gmshprop::halfCylinders(x0, x1, radius);
    gmsh::vectorpair fused;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::fuse({{3, half}}, {{3, other}}, fused, map);
    return fused.front().second;
}

std::set<int> boundarySurfaces(int volume) {
    gmsh::vectorpair faces;
    gmsh::model::getBoundary({{3, volume}}, faces, false, false, false);
    std::set<int> tags;
    for (const auto& f : faces) tags.insert(std::abs(f.second));
    return tags;
}

double measure(int dim, int tag) {
    double m = 0;
    gmsh::model::occ::getMass(dim, tag, m);
    return m;
}

std::vector<int> tagsOf(const gmsh::vectorpair& dimTags, int dim) {
    std::vector<int> t;
    for (const auto& [d, tag] : dimTags)
        if (d == dim) t.push_back(tag);
    return t;
}

/// Prism layers on the walls (PrismLayers.hpp) inside the session's model, meshed in 2-D:
/// the walls' triangles are grown into the rotating region's fluid, the layers' top becomes
/// a discrete surface with new Gmsh nodes, and the region's fluid volume is replaced by a
/// discrete volume between that top and the region's interface, which Gmsh then fills with
/// tetrahedra (only entities without a mesh are meshed).
struct WallLayers {
    WallTriangles wall;                ///< oriented into the fluid
    std::vector<std::size_t> wallTags; ///< Gmsh node of each wall point
    std::vector<std::size_t> topTags;  ///< Gmsh node of each point of the top layer
    GrownLayers grown;
    int volume = -1; ///< the discrete volume of the rotating fluid above the layers
};

WallLayers growWallLayers(const LayerSpec& spec, const std::vector<int>& wallFaces,
                          int fluidRegion) {
    WallLayers L;
    std::vector<std::size_t> tags;
    std::vector<double> xyz, uvw;
    gmsh::model::mesh::getNodes(tags, xyz, uvw, -1, -1, true, false);
    std::map<std::size_t, std::size_t> at;
    std::size_t maxTag = 0;
    for (std::size_t i = 0; i < tags.size(); ++i) {
        at[tags[i]] = i;
        maxTag = std::max(maxTag, tags[i]);
    }
    std::map<std::size_t, Label> local;
    for (int f : wallFaces) {
        std::vector<std::size_t> elements, nodes;
        gmsh::model::mesh::getElementsByType(2, elements, nodes, f); // 3-node triangles
        for (std::size_t k = 0; k + 2 < nodes.size(); k += 3) {
            std::array<Label, 3> t{};
            for (int j = 0; j < 3; ++j) {
                const auto [it, added] =
                    local.emplace(nodes[k + j], static_cast<Label>(L.wallTags.size()));
                if (added) {
                    const std::size_t i = at.at(nodes[k + j]);
                    L.wall.points.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
                    L.wallTags.push_back(nodes[k + j]);
                }
                t[j] = it->second;
            }
            L.wall.triangles.push_back(t);
        }
    }
    // out of the solids is into the fluid
    orientOutOfSolids(L.wall);
    L.grown = growLayers(L.wall, spec);
    const std::size_t n = L.wall.points.size();
    const int top = gmsh::model::addDiscreteEntity(2);
    std::vector<double> coords;
    for (std::size_t i = 0; i < n; ++i) {
        L.topTags.push_back(maxTag + 1 + i);
        const Vec3& p = L.grown.points[(spec.count - 1) * n + i];
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    }
    gmsh::model::mesh::addNodes(2, top, L.topTags, coords);
    std::vector<std::size_t> triangles;
    for (const auto& t : L.wall.triangles)
        for (Label v : t) triangles.push_back(L.topTags[static_cast<std::size_t>(v)]);
    gmsh::model::mesh::addElementsByType(top, 2, {}, triangles);
    std::vector<int> bounding{top};
    for (int f : boundarySurfaces(fluidRegion))
        if (std::count(wallFaces.begin(), wallFaces.end(), f) == 0) bounding.push_back(f);
    gmsh::model::removeEntities({{3, fluidRegion}}, false);
    L.volume = gmsh::model::addDiscreteEntity(3, -1, bounding);
    gmsh::option::setNumber("Mesh.MeshOnlyEmpty", 1);
    return L;
}

} // namespace

PropellerMeshSpec propellerMeshDefaults(const PropellerModel& propeller) {
    PropellerMeshSpec s;
    s.propeller = propeller;
    const double D = propeller.blade.diameter;
    const Extent e = propellerExtent(
        propeller, bladeSections(propeller.blade, propeller.sections, propeller.chordPoints));
    s.regionDiameter = 2 * (e.radius + 0.1 * D);
    s.regionForward = e.xMax + 0.1 * D;
    s.regionAft = -e.xMin + 0.1 * D;
    s.domainDiameter = 8 * D;
    s.upstream = 4 * D;
    s.downstream = 8 * D;
    s.bladeSize = 0.03 * D;
    s.edgeSize = 0.25 * s.bladeSize;
    s.regionSize = 0.06 * D;
    s.farSize = 0.5 * D;
    return s;
}

void validate(const PropellerMeshSpec& s) {
    validate(s.propeller);
    if (s.layers.count > 0) validate(s.layers);
    auto positive = [](double v, const char* what) {
        if (!(std::isfinite(v) && v > 0))
            fail(std::string(what) + " " + numberText(v) + " m, expected a positive length");
    };
    positive(s.regionDiameter, "rotating region: diameter");
    positive(s.regionForward, "rotating region: forward");
    positive(s.regionAft, "rotating region: aft");
    positive(s.domainDiameter, "domain: diameter");
    positive(s.upstream, "domain: upstream");
    positive(s.downstream, "domain: downstream");
    positive(s.bladeSize, "sizes: blade");
    positive(s.edgeSize, "sizes: edge");
    positive(s.regionSize, "sizes: region");
    positive(s.farSize, "sizes: far");
    if (!(s.edgeSize <= s.bladeSize && s.bladeSize <= s.regionSize && s.regionSize <= s.farSize))
        fail("sizes: edge " + numberText(s.edgeSize) + ", blade " + numberText(s.bladeSize) +
             ", region " + numberText(s.regionSize) + ", far " + numberText(s.farSize) +
             " m, expected edge <= blade <= region <= far");
    // Gmsh refines by curvature down to the edge size at the sharp trailing edges; far below
    // the blade size that is where the elements would go (and the size estimate miss them)
    if (!(s.edgeSize >= s.bladeSize / 20))
        fail("sizes: edge " + numberText(s.edgeSize) +
             " m, expected at least a twentieth of "
             "the blade size (" +
             numberText(s.bladeSize / 20) + " m)");
    if (!(std::isfinite(s.clocking) && std::abs(s.clocking) <= 2 * pi))
        fail("clocking " + numberText(s.clocking * 180 / pi) +
             " deg, expected a turn of at most 360 deg either way");
    if (!(std::isfinite(s.curvaturePoints) && s.curvaturePoints >= 0 && s.curvaturePoints <= 100))
        fail("sizes: curvature points " + numberText(s.curvaturePoints) +
             ", expected 0 (off) to 100 elements per 2 pi radius of curvature");
    const BladeSections sections =
        bladeSections(s.propeller.blade, s.propeller.sections, s.propeller.chordPoints);
    const Extent e = propellerExtent(s.propeller, sections);
    // a clearance of a blade size between the propeller and the region's surface, so the
    // interface does not cut the elements of the blade's surface
    const double gap = s.bladeSize;
    if (!(0.5 * s.regionDiameter >= e.radius + gap))
        fail("rotating region: diameter " + numberText(s.regionDiameter) +
             " m, expected at least " + numberText(2 * (e.radius + gap)) +
             " m (the propeller's largest radius " + numberText(e.radius) +
             " m and a blade size of clearance)");
    if (!(s.regionForward >= e.xMax + gap))
        fail("rotating region: forward " + numberText(s.regionForward) + " m, expected at least " +
             numberText(e.xMax + gap) + " m (the propeller reaches x = " + numberText(e.xMax) +
             " m)");
    if (!(s.regionAft >= -e.xMin + gap))
        fail("rotating region: aft " + numberText(s.regionAft) + " m, expected at least " +
             numberText(-e.xMin + gap) + " m (the propeller reaches x = " + numberText(e.xMin) +
             " m)");
    if (!(s.domainDiameter > s.regionDiameter + 2 * s.regionSize))
        fail("domain: diameter " + numberText(s.domainDiameter) + " m, expected more than " +
             numberText(s.regionDiameter + 2 * s.regionSize) +
             " m (the rotating region's and two region sizes)");
    if (!(s.upstream > s.regionForward + s.regionSize))
        fail("domain: upstream " + numberText(s.upstream) + " m, expected more than " +
             numberText(s.regionForward + s.regionSize) + " m (ahead of the rotating region)");
    if (!(s.downstream > s.regionAft + s.regionSize))
        fail("domain: downstream " + numberText(s.downstream) + " m, expected more than " +
             numberText(s.regionAft + s.regionSize) + " m (behind the rotating region)");
}

MeshSize propellerMeshSize(const PropellerMeshSpec& s) {
    const double D = s.propeller.blade.diameter, R = 0.5 * D;
    const double region =
        pi * 0.25 * s.regionDiameter * s.regionDiameter * (s.regionForward + s.regionAft);
    const double domain =
        pi * 0.25 * s.domainDiameter * s.domainDiameter * (s.upstream + s.downstream);
    // the wetted area: the blades' both sides (Z times the expanded area, twice) and the hub
    const PropellerModel& m = s.propeller;
    const double hubRadius = 0.5 * m.blade.hubRatio * D;
    double walls = 2 * expandedAreaRatio(m.blade) * pi * (R * R - hubRadius * hubRadius) +
                   2 * pi * hubRadius * (m.hub.forward + m.hub.aft);
    if (m.duct) walls += 2 * pi * m.duct->innerDiameter * m.duct->length; // inside and out
    auto tets = [](double volume, double h) { return volume / (h * h * h / (6 * std::sqrt(2.0))); };
    // the layers: a stack of prisms on each wall triangle (of area sqrt(3) h^2 / 4)
    const double prisms = s.layers.count * walls / (std::sqrt(3.0) / 4 * s.bladeSize * s.bladeSize);
    const double cells = 1.3 * (tets(region, s.regionSize) + tets(domain - region, s.farSize) +
                                tets(walls * s.regionSize, s.bladeSize) + prisms);
    MeshSize size;
    const auto clamp = [](double v) { return std::int64_t(std::min(v, 9e18)); };
    size.cells = clamp(cells);
    size.faces = clamp(2 * cells);      // four faces a tetrahedron, each shared by two
    size.points = clamp(cells / 5);     // about five and a half tetrahedra a node
    size.facePoints = clamp(6 * cells); // three nodes a face
    return size;
}

Mesh makePropellerMesh(const PropellerMeshSpec& spec, PropellerMeshReport* report) {
    validate(spec);
    const auto start = std::chrono::steady_clock::now();
    PropellerModel m = spec.propeller;
    m.sharpTrailingEdge = true; // the open edge's thin face makes slivers (docs/propellers.md)
    const BladeSections sections = bladeSections(m.blade, m.sections, m.chordPoints);
    PropellerMeshReport rep;
    gmshprop::Session session("propeller-mesh");
    return gmshprop::guarded("Gmsh could not mesh the propeller", [&] {
        namespace occ = gmsh::model::occ;
        const gmshprop::Solids solids = gmshprop::addSolids(m, sections);
        if (spec.clocking != 0) {
            gmsh::vectorpair turned{{3, solids.propeller}};
            if (solids.duct >= 0) turned.push_back({3, solids.duct});
            occ::rotate(turned, 0, 0, 0, 1, 0, 0, spec.clocking);
        }
        const int region =
            axisCylinder(-spec.regionAft, spec.regionForward, 0.5 * spec.regionDiameter);
        const int domain = axisCylinder(-spec.downstream, spec.upstream, 0.5 * spec.domainDiameter);
        gmsh::vectorpair tools{{3, region}, {3, solids.propeller}};
        if (solids.duct >= 0) tools.push_back({3, solids.duct});
        gmsh::vectorpair pieces;
        std::vector<gmsh::vectorpair> map;
        occ::fragment({{3, domain}}, tools, pieces, map);
        occ::synchronize();
        // map[i]: the pieces of input i (the domain, then the tools in order)
        const std::vector<int> inDomain = tagsOf(map[0], 3), inRegion = tagsOf(map[1], 3);
        const std::vector<int> propeller = tagsOf(map[2], 3);
        const std::vector<int> duct = solids.duct >= 0 ? tagsOf(map[3], 3) : std::vector<int>{};
        auto isSolid = [&](int t) {
            return std::count(propeller.begin(), propeller.end(), t) +
                       std::count(duct.begin(), duct.end(), t) >
                   0;
        };
        std::vector<int> fluidRegion, fluidOuter;
        for (int t : inRegion)
            if (!isSolid(t)) fluidRegion.push_back(t);
        for (int t : inDomain)
            if (!isSolid(t) && std::count(inRegion.begin(), inRegion.end(), t) == 0)
                fluidOuter.push_back(t);
        if (fluidRegion.size() != 1 || fluidOuter.size() != 1 || propeller.size() != 1)
            fail("OpenCASCADE split the domain into " + std::to_string(fluidRegion.size()) +
                 " rotating and " + std::to_string(fluidOuter.size()) +
                 " stationary pieces "
                 "around " +
                 std::to_string(propeller.size()) + " propeller solids, expected one of each");
        rep.regionVolume = measure(3, fluidRegion.front());
        rep.domainVolume = rep.regionVolume + measure(3, fluidOuter.front());

        // the walls: the propeller's faces are the hub's where they stay within its radius
        const double rh = 0.5 * m.blade.hubRatio * m.blade.diameter;
        std::vector<int> blades, hub, ductFaces, inlet, outlet, farfield;
        for (int f : boundarySurfaces(propeller.front())) {
            double x0, y0, z0, x1, y1, z1;
            gmsh::model::getBoundingBox(2, f, x0, y0, z0, x1, y1, z1);
            const double r = std::max({std::abs(y0), std::abs(y1), std::abs(z0), std::abs(z1)});
            (r < 1.02 * rh ? hub : blades).push_back(f);
        }
        for (int d : duct)
            for (int f : boundarySurfaces(d)) ductFaces.push_back(f);
        const std::set<int> interface = boundarySurfaces(fluidRegion.front());
        const double tol = 1e-4 * spec.domainDiameter; // OpenCASCADE's boxes are a little loose
        for (int f : boundarySurfaces(fluidOuter.front())) {
            if (interface.count(f)) continue;
            double x0, y0, z0, x1, y1, z1;
            gmsh::model::getBoundingBox(2, f, x0, y0, z0, x1, y1, z1);
            (x0 > spec.upstream - tol      ? inlet
             : x1 < -spec.downstream + tol ? outlet
                                           : farfield)
                .push_back(f);
        }
        if (blades.empty() || hub.empty() || inlet.empty() || outlet.empty() || farfield.empty())
            fail("could not tell the domain's faces apart (blades " +
                 std::to_string(blades.size()) + ", hub " + std::to_string(hub.size()) +
                 ", inlet " + std::to_string(inlet.size()) + ", outlet " +
                 std::to_string(outlet.size()) + ", farfield " + std::to_string(farfield.size()) +
                 ")");
        for (int f : blades) rep.bladeArea += measure(2, f);
        for (int f : hub) rep.hubArea += measure(2, f);
        for (int f : ductFaces) rep.ductArea += measure(2, f);

        const std::vector<std::pair<const char*, const std::vector<int>*>> patches = {
            {"blades", &blades}, {"hub", &hub},       {"duct", &ductFaces},
            {"inlet", &inlet},   {"outlet", &outlet}, {"farfield", &farfield}};
        // sizes: the walls' points at the blade size, refined by curvature down to the edge
        // size; the rotating region at the region size, growing to the far size outside
        gmsh::vectorpair wallPoints;
        gmsh::vectorpair solidsDimTags;
        for (int t : propeller) solidsDimTags.push_back({3, t});
        for (int t : duct) solidsDimTags.push_back({3, t});
        gmsh::model::getBoundary(solidsDimTags, wallPoints, false, false, true);
        gmsh::model::mesh::setSize(wallPoints, spec.bladeSize);
        gmsh::model::removeEntities(solidsDimTags, false);
        namespace field = gmsh::model::mesh::field;
        const int cylinder = field::add("Cylinder");
        const double length = spec.regionForward + spec.regionAft;
        field::setNumber(cylinder, "Radius", 0.5 * spec.regionDiameter);
        field::setNumber(cylinder, "XAxis", length);
        field::setNumber(cylinder, "YAxis", 0);
        field::setNumber(cylinder, "ZAxis", 0);
        field::setNumber(cylinder, "XCenter", 0.5 * (spec.regionForward - spec.regionAft));
        field::setNumber(cylinder, "VIn", spec.regionSize);
        field::setNumber(cylinder, "VOut", spec.farSize);
        field::setAsBackgroundMesh(cylinder);
        gmsh::option::setNumber("Mesh.MeshSizeMin", spec.edgeSize);
        gmsh::option::setNumber("Mesh.MeshSizeMax", spec.farSize);
        gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", spec.curvaturePoints);
        gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
        gmsh::option::setNumber("Mesh.Algorithm3D", 1); // Delaunay: fewer slivers than HXT here
        gmsh::option::setNumber("Mesh.Optimize", 1);
        std::vector<int> rotatingVolumes = fluidRegion;
        WallLayers layers;
        if (spec.layers.count > 0) {
            gmsh::model::mesh::generate(2);
            std::vector<int> walls = blades;
            walls.insert(walls.end(), hub.begin(), hub.end());
            walls.insert(walls.end(), ductFaces.begin(), ductFaces.end());
            layers = growWallLayers(spec.layers, walls, fluidRegion.front());
            rotatingVolumes = {layers.volume};
        }
        gmsh::model::mesh::generate(3);

        // the elements, into the face-based mesh; nodes no tetrahedron uses (on the removed
        // solids' edges) are left out
        std::vector<std::size_t> nodeTags;
        std::vector<double> xyz, uvw;
        gmsh::model::mesh::getNodes(nodeTags, xyz, uvw, -1, -1, false, false);
        std::size_t maxTag = 0;
        for (std::size_t t : nodeTags) maxTag = std::max(maxTag, t);
        auto tetsOf = [](const std::vector<int>& volumes) {
            std::vector<std::size_t> all;
            for (int v : volumes) {
                std::vector<std::size_t> elements, nodes;
                gmsh::model::mesh::getElementsByType(4, elements, nodes, v); // 4-node tets
                all.insert(all.end(), nodes.begin(), nodes.end());
            }
            return all;
        };
        const std::vector<std::size_t> rotatingTets = tetsOf(rotatingVolumes),
                                       stationaryTets = tetsOf(fluidOuter);
        std::vector<Label> index(maxTag + 1, -1);
        for (const auto* tets : {&rotatingTets, &stationaryTets,
                                 static_cast<const std::vector<std::size_t>*>(&layers.wallTags)})
            for (std::size_t t : *tets) index[t] = 0;
        std::vector<Vec3> points;
        for (std::size_t i = 0; i < nodeTags.size(); ++i)
            if (index[nodeTags[i]] == 0) {
                index[nodeTags[i]] = static_cast<Label>(points.size());
                points.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
            }
        // the layers between the wall and the top (Gmsh has neither's points in between)
        const Label between = static_cast<Label>(points.size());
        const std::size_t nWall = layers.wall.points.size();
        for (int k = 1; k < spec.layers.count; ++k)
            for (std::size_t i = 0; i < nWall; ++i)
                points.push_back(layers.grown.points[(k - 1) * nWall + i]);
        auto layerPointIndex = [&](Label i, int k) {
            const auto u = static_cast<std::size_t>(i);
            if (k == 0) return index[layers.wallTags[u]];
            if (k == spec.layers.count) return index[layers.topTags[u]];
            return between + static_cast<Label>((k - 1) * nWall + u);
        };
        MeshBuilder b(std::move(points));
        auto isWall = [](const std::string& name) {
            return name == "blades" || name == "hub" || name == "duct";
        };
        for (const auto& [name, faces] : patches)
            if (!faces->empty())
                b.addPatch(name, isWall(name) ? PatchType::wall : PatchType::patch);
        auto addCells = [&](const std::vector<std::size_t>& nodes) {
            std::vector<Label> cells;
            for (std::size_t k = 0; k + 3 < nodes.size(); k += 4) {
                const Label tet[4] = {index[nodes[k]], index[nodes[k + 1]], index[nodes[k + 2]],
                                      index[nodes[k + 3]]};
                cells.push_back(b.addCell(CellShape::tetrahedron, tet));
            }
            return cells;
        };
        std::vector<Label> rotatingCells = addCells(rotatingTets);
        for (const auto& t : layers.wall.triangles)
            for (int k = 0; k < spec.layers.count; ++k) {
                const Label prism[6] = {layerPointIndex(t[0], k),     layerPointIndex(t[1], k),
                                        layerPointIndex(t[2], k),     layerPointIndex(t[0], k + 1),
                                        layerPointIndex(t[1], k + 1), layerPointIndex(t[2], k + 1)};
                rotatingCells.push_back(b.addCell(CellShape::prism, prism));
                ++rep.prisms;
            }
        rep.thinnedPoints = layers.grown.thinned;
        std::vector<Label> stationaryCells = addCells(stationaryTets);
        for (const auto& [name, faces] : patches)
            for (int f : *faces) {
                std::vector<std::size_t> elements, nodes;
                gmsh::model::mesh::getElementsByType(2, elements, nodes, f); // 3-node triangles
                if (isWall(name)) rep.triangles += elements.size();
                for (std::size_t k = 0; k + 2 < nodes.size(); k += 3) {
                    const Label tri[3] = {index[nodes[k]], index[nodes[k + 1]],
                                          index[nodes[k + 2]]};
                    b.tagBoundaryFace(name, tri);
                }
            }
        b.addZone("rotating", std::move(rotatingCells));
        b.addZone("stationary", std::move(stationaryCells));
        rep.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (report) *report = rep;
        return b.build();
    });
}

} // namespace freerun::mesh

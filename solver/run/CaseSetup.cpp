#include "CaseSetup.hpp"

#include "BodySetup.hpp"

#include "mesh/Decompose.hpp"
#include "mesh/MeshSize.hpp"
#include "mesh/Quality.hpp"
#include "mesh/generators/Annulus.hpp"
#include "mesh/generators/BoxMesh.hpp"
#include "mesh/generators/CylinderOGrid.hpp"
#include "mesh/generators/HullOfRevolution.hpp"
#include "mesh/readers/FoamPolyMesh.hpp"
#include "mesh/readers/GmshMsh.hpp"
#include "mesh/readers/Plot3d.hpp"
#include "solver/core/Gradient.hpp"
#include "solver/flow/BoundaryConditions.hpp"
#include "solver/io/DeckSchema.hpp"
#include "solver/io/PropellerDeck.hpp"
#include "solver/turbulence/WallDistance.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

namespace freerun::run {

using io::DeckNode;
using mesh::Vec3;

namespace {

std::array<int, 3> cells3(const DeckNode& n) {
    const auto v = n.integers();
    return {v[0], v[1], v[2]};
}

mesh::HullProfilePtr hullProfile(const io::Deck& deck, const DeckNode& m) {
    const std::string profile = m["profile"].string();
    if (profile == "ellipsoid")
        return mesh::makeEllipsoidProfile(m["length"].number(), m["diameter"].number());
    if (profile == "suboff")
        return mesh::makeSuboffProfile(m.has("length") ? m["length"].number() : mesh::suboffLength);
    if (profile == "myring") {
        const DeckNode p = m["myring"];
        mesh::MyringParameters q;
        q.a = p["a"].number();
        q.aOffset = p["a_offset"].number();
        q.b = p["b"].number();
        q.c = p["c"].number();
        q.cOffset = p["c_offset"].number();
        q.d = p["d"].number();
        q.n = p["n"].number();
        q.theta = p["theta"].number();
        try {
            return mesh::makeMyringProfile(q);
        } catch (const mesh::MeshError& e) {
            throw p.error(e.what(), "Myring parameters that describe a hull");
        }
    }
    const DeckNode t = m["table"];
    try {
        return mesh::readTableProfile(deck.resolve(t["file"].string()), t["scale"].number());
    } catch (const mesh::MeshError& e) {
        throw t["file"].error(e.what(), "a CSV of x, r rows describing a hull");
    }
}

mesh::HullSpec hullSpec(const io::Deck& deck, const DeckNode& m) {
    mesh::HullSpec s;
    s.profile = hullProfile(deck, m);
    s.cellsAround = m["cells_around"].integer();
    s.cellsAlong = m["cells_along"].integer();
    s.cellsNormal = m["cells_normal"].integer();
    s.growthRatio = m["growth_ratio"].number();
    if (m.has("first_cell_height")) {
        s.firstCellHeight = m["first_cell_height"].number();
    } else {
        const double nu = deck.root()["fluid"]["kinematic_viscosity"].number();
        try {
            s.firstCellHeight = mesh::firstCellHeightForYPlus(
                m["target_yplus"].number(), m["speed"].number(), s.profile->length(), nu);
        } catch (const mesh::MeshError& e) {
            throw m["target_yplus"].error(e.what(), "a y+ target at a turbulent Reynolds number");
        }
    }
    const DeckNode f = m["farfield"];
    s.farField =
        f["shape"].string() == "box" ? mesh::HullFarField::box : mesh::HullFarField::sphere;
    s.farFieldRadius = f["radius"].number();
    s.upstream = f["upstream"].number();
    s.downstream = f["downstream"].number();
    s.halfWidth = f["half_width"].number();
    return s;
}

mesh::AnnulusSpec annulusSpec(const DeckNode& m) {
    mesh::AnnulusSpec s;
    s.centre = m["centre"].vec3();
    s.innerRadius = m["inner_radius"].number();
    s.outerRadius = m["outer_radius"].number();
    s.cellsAround = m["cells_around"].integer();
    s.cellsRadial = m["cells_radial"].integer();
    s.grading = m["grading"].number();
    s.thickness = m["thickness"].number();
    return s;
}

mesh::PropellerMeshSpec propellerSpec(const io::Deck& deck) {
    return io::readPropellerMesh(deck.root()["mesh"],
                                 deck.root()["fluid"]["kinematic_viscosity"].number());
}

std::unique_ptr<mesh::Mesh> makeMesh(const io::Deck& deck) {
    const DeckNode m = deck.root()["mesh"];
    const std::string type = m["type"].string();
    if (type == "box") {
        mesh::BoxSpec s;
        s.min = m["min"].vec3();
        s.max = m["max"].vec3();
        s.cells = cells3(m["cells"]);
        const auto g = m["grading"].numbers();
        s.grading = {g[0], g[1], g[2]};
        for (int a = 0; a < 3; ++a) s.segments[a] = io::boxAxisSegments(m, a);
        s.twoD = m["two_d"].flag();
        s.perturbation = m["perturbation"].number();
        s.seed = static_cast<unsigned>(m["seed"].integer());
        static const char* sides[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
        if (m.has("patches")) {
            const DeckNode p = m["patches"];
            for (int i = 0; i < 6; ++i) {
                if (!p.has(sides[i])) continue;
                const DeckNode side = p[sides[i]];
                s.patchNames[i] = side["name"].string();
                s.patchTypes[i] = mesh::patchTypeFromString(side["type"].string());
            }
        }
        if (s.twoD && s.cells[2] != 1)
            throw m["cells"].error(std::to_string(s.cells[2]) + " cells in z",
                                   "1 cell in z for a two_d box");
        return std::make_unique<mesh::Mesh>(mesh::makeBox(s));
    }
    if (type == "cylinder") {
        mesh::CylinderSpec s;
        s.diameter = m["diameter"].number();
        s.centre = m["centre"].vec3();
        s.upstream = m["upstream"].number();
        s.downstream = m["downstream"].number();
        s.halfHeight = m["half_height"].number();
        s.cellsAround = m["cells_around"].integer();
        s.cellsRadial = m["cells_radial"].integer();
        s.firstCellHeight = m["first_cell_height"].number();
        s.thickness = m["thickness"].number();
        return std::make_unique<mesh::Mesh>(mesh::makeCylinderOGrid(s));
    }
    if (type == "annulus") return std::make_unique<mesh::Mesh>(mesh::makeAnnulus(annulusSpec(m)));
    if (type == "hull")
        return std::make_unique<mesh::Mesh>(mesh::makeHullOfRevolution(hullSpec(deck, m)));
    if (type == "openfoam") {
        const auto path = deck.resolve(m["path"].string());
        return std::make_unique<mesh::Mesh>(mesh::readFoamPolyMesh(path, m["scale"].number()));
    }
    if (type == "gmsh") {
        const auto path = deck.resolve(m["file"].string());
        std::map<std::string, mesh::PatchType> types;
        if (m.has("patch_types")) {
            const DeckNode pt = m["patch_types"];
            for (const auto& k : pt.keys()) types[k] = mesh::patchTypeFromString(pt[k].string());
        }
        return std::make_unique<mesh::Mesh>(mesh::readGmshMsh(path, m["scale"].number(), types));
    }
    if (type == "propeller")
        return std::make_unique<mesh::Mesh>(mesh::makePropellerMesh(propellerSpec(deck)));
    if (type == "plot3d") {
        mesh::Plot3dSpec s;
        s.scale = m["scale"].number();
        s.thickness = m["thickness"].number();
        if (m.has("sides")) {
            const DeckNode sides = m["sides"];
            const std::pair<const char*, std::vector<mesh::Plot3dSegment>*> lists[4] = {
                {"imin", &s.imin}, {"imax", &s.imax}, {"jmin", &s.jmin}, {"jmax", &s.jmax}};
            for (const auto& [side, segments] : lists) {
                if (!sides.has(side)) continue;
                const DeckNode l = sides[side];
                for (std::size_t k = 0; k < l.size(); ++k) {
                    const DeckNode seg = l.at(k);
                    segments->push_back(
                        {seg["name"].string(), mesh::patchTypeFromString(seg["type"].string()),
                         seg.has("until") ? std::optional(seg["until"].number()) : std::nullopt});
                }
            }
        }
        return std::make_unique<mesh::Mesh>(mesh::readPlot3d(deck.resolve(m["file"].string()), s));
    }
    throw m["type"].error(type,
                          "box, cylinder, annulus, openfoam, gmsh, plot3d, propeller or hull");
}

// ---- will the mesh fit (docs/architecture.md, "Reliability rules")

// A generated mesh's counts from its deck keys, the key to blame and what it says.
struct PlannedMesh {
    mesh::MeshSize size;
    DeckNode at;
    std::string found;
};

std::optional<PlannedMesh> plannedMesh(const io::Deck& deck) {
    const DeckNode m = deck.root()["mesh"];
    const std::string type = m["type"].string();
    if (type == "box") {
        const auto c = cells3(m["cells"]);
        return PlannedMesh{mesh::boxMeshSize(c), m["cells"],
                           "[" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
                               std::to_string(c[2]) + "]"};
    }
    if (type == "cylinder") {
        mesh::CylinderSpec s;
        s.cellsAround = m["cells_around"].integer();
        s.cellsRadial = m["cells_radial"].integer();
        return PlannedMesh{mesh::cylinderMeshSize(s), m["cells_around"],
                           std::to_string(s.cellsAround) + " (x cells_radial " +
                               std::to_string(s.cellsRadial) + ")"};
    }
    if (type == "annulus") {
        const mesh::AnnulusSpec s = annulusSpec(m);
        return PlannedMesh{mesh::annulusMeshSize(s), m["cells_around"],
                           std::to_string(s.cellsAround) + " (x cells_radial " +
                               std::to_string(s.cellsRadial) + ")"};
    }
    if (type == "hull") {
        mesh::HullSpec s;
        s.cellsAround = m["cells_around"].integer();
        s.cellsAlong = m["cells_along"].integer();
        s.cellsNormal = m["cells_normal"].integer();
        return PlannedMesh{mesh::hullMeshSize(s), m["cells_around"],
                           std::to_string(s.cellsAround) + " (with cells_along " +
                               std::to_string(s.cellsAlong) + ", cells_normal " +
                               std::to_string(s.cellsNormal) + ")"};
    }
    if (type == "propeller") {
        const mesh::MeshSize size = mesh::propellerMeshSize(propellerSpec(deck));
        return PlannedMesh{size, m.has("sizes") ? m["sizes"] : m["type"],
                           "sizes that make about " + mesh::formatCount(double(size.cells)) +
                               " tetrahedra"};
    }
    return std::nullopt; // read from a file: known once read
}

// This process's resident set now, bytes (0 if unknown).
double residentBytes() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return 1024 * std::atof(line.c_str() + 6);
    return 0;
}

// Refuses `cells` cells when they would not fit: the bytes per cell of `use`, for every
// rank on this node (each holds the whole mesh while it is built), less `held` bytes
// already resident, against the memory left (the least over the ranks, so all decide
// alike).
void requireMemory(const DeckNode& at, const std::string& found, double cells, double held,
                   MeshUse use, const mesh::Communicator& comm) {
    const double perCell = use == MeshUse::run ? runBytesPerCell : meshBytesPerCell;
    const int ranks = comm.ranksOnThisNode();
    const double need = ranks * (cells * perCell);
    const mesh::MemoryLimit limit = mesh::availableMemory();
    const double room = comm.min(limit.known ? limit.bytes : 1e300);
    if (need - ranks * held <= room) return;
    const std::string node =
        ranks > 1 ? " for " + std::to_string(ranks) + " ranks on this node" : std::string();
    const double fits = (room + ranks * held) / (ranks * perCell);
    throw at.error(found + ": " + mesh::formatCount(cells) + " cells, needing about " +
                       mesh::formatBytes(need) + " of memory" +
                       (use == MeshUse::run ? " to run" : "") + node,
                   "a mesh that fits in memory: " + limit.what + ", room for about " +
                       mesh::formatCount(std::floor(fits)) + " cells");
}

std::string patchList(const mesh::Mesh& m) {
    std::string s;
    for (const auto& p : m.patches) s += (s.empty() ? "" : ", ") + p.name;
    return s;
}

core::SolverSettings linearSettings(const DeckNode& n) {
    core::SolverSettings s;
    s.solver = n["solver"].string();
    s.preconditioner = n["preconditioner"].string();
    s.tolerance = n["tolerance"].number();
    s.relativeTolerance = n["relative_tolerance"].number();
    s.maxIterations = n["max_iterations"].integer();
    if (n.has("amg_reuse")) s.amgReuse = static_cast<int>(n["amg_reuse"].integer());
    if (s.preconditioner == "amg") s.amgCache = core::makeAmgHierarchy();
    return s;
}

turbulence::PatchRole turbulenceRole(const std::string& bc) {
    using turbulence::PatchRole;
    if (bc == "wall") return PatchRole::wall;
    if (bc == "velocity_inlet" || bc == "fixed_value" || bc == "pressure_outlet" ||
        bc == "hydrostatic")
        return PatchRole::freestream;
    if (bc == "cyclic" || bc == "empty") return PatchRole::empty;
    return PatchRole::zeroGradient; // symmetry, slip, zero_gradient
}

// The deck's largest inlet or wall speed (what a free-stream intensity refers to), 0 if none.
double largestBoundarySpeed(const CaseSetup& c) {
    double u = 0;
    const mesh::Mesh& m = *c.mesh;
    for (const auto& [p, spec] : c.boundaries) {
        if (spec.type == "wall" || spec.type == "velocity_inlet" || spec.type == "fixed_value")
            u = std::max(u, spec.velocity.norm());
        if (!spec.rotation) continue;
        // a turning wall: its fastest face
        const auto& pa = m.patches[p];
        const Vec3 w = spec.rotation->angularVelocity();
        double fastest = 0;
        for (mesh::Label f = pa.start; f < pa.start + pa.size; ++f)
            fastest = std::max(fastest, w.cross(m.Cf[f] - spec.rotation->origin).norm());
        u = std::max(u, spec.velocity.norm() + m.comm.max(fastest));
    }
    return u;
}

std::string nineDigits(double v) {
    std::ostringstream o;
    o << std::setprecision(9) << v;
    return o.str();
}

// A hydrostatic boundary is the still water under the free surface: a face above it (most
// likely a free_surface_z of the wrong sign) would get a pressure below the atmosphere's.
// Tolerance: 1e-9 of the mesh's height, for a top boundary placed on the surface.
void requireHydrostaticBelowSurface(const DeckNode& root, const mesh::Mesh& m, const CaseSetup& c) {
    if (!c.flow.freeSurfaceZ) return;
    double zLo = 1e300, zHi = -1e300;
    for (const Vec3& x : m.points) {
        zLo = std::min(zLo, x.z());
        zHi = std::max(zHi, x.z());
    }
    const double tol = 1e-9 * std::max(m.comm.max(zHi) - m.comm.min(zLo), 1e-300);
    const double zs = *c.flow.freeSurfaceZ;
    const DeckNode fluid = root["fluid"];
    const DeckNode surface =
        fluid.has("free_surface_z") ? fluid["free_surface_z"] : fluid["reference_depth"];
    for (const auto& [pi, spec] : c.boundaries) {
        if (spec.type != "hydrostatic") continue;
        const auto& pa = m.patches[pi];
        double top = -1e300;
        for (mesh::Label f = pa.start; f < pa.start + pa.size; ++f)
            top = std::max(top, m.Cf[f].z());
        top = m.comm.max(top);
        if (top > zs + tol)
            throw surface.error(
                "a free surface at z = " + io::formatNumber(zs) + " m, below hydrostatic patch '" +
                    pa.name + "' (its faces reach z = " + nineDigits(top) + " m)",
                "hydrostatic boundaries at or below the free surface (the fluid is the water "
                "under it)");
    }
}

// The largest speed the deck sets: boundary speeds, the initial field and what its
// momentum sources can drive (MomentumSource::drivenSpeed). No physical flow of the deck
// exceeds this by an order of magnitude.
double speedScale(const DeckNode& root, const CaseSetup& c) {
    double u = largestBoundarySpeed(c);
    const DeckNode init = root["initial"];
    u = std::max(u, init["U"].vec3().norm());
    if (init["field"].string() != "none") u = std::max(u, init["amplitude"].number());
    for (const auto& s : c.sources) u = std::max(u, s->drivenSpeed(*c.mesh, c.flow));
    return u;
}

void setupTurbulence(const DeckNode& root, CaseSetup& c) {
    auto& t = c.turbulence;
    const DeckNode tn = root["turbulence"];
    t.model = tn["model"].string();
    t.nu = c.flow.nu;
    t.ft2 = tn["spalart_allmaras"]["ft2"].flag();
    t.sstV = tn["sst"]["variant"].string() == "sst_v";
    const DeckNode fs = tn["freestream"];
    t.nuTildaRatio = fs["nu_tilda_ratio"].number();
    t.intensity = fs["intensity"].number();
    t.viscosityRatio = fs["viscosity_ratio"].number();
    const double boundarySpeed = largestBoundarySpeed(c);
    t.speed = fs.has("speed") ? fs["speed"].number() : boundarySpeed;
    if (t.model == "sst" && !(t.speed > 0))
        throw fs.error("no inlet or moving wall to take the free-stream speed from",
                       "turbulence.freestream.speed (m/s) for the intensity of k");
    const DeckNode sol = root["solver"];
    t.relaxation = sol["relaxation"]["turbulence"].number();
    t.linear = linearSettings(sol["linear"]["turbulence"]);
    t.convection = core::convectionSchemeFromString(root["schemes"]["turbulence"].string());
    t.gradient = c.flow.gradient;
    c.turbulenceRoles.assign(c.mesh->patches.size(), turbulence::PatchRole::empty);
    for (const auto& [p, spec] : c.boundaries) c.turbulenceRoles[p] = turbulenceRole(spec.type);
    const DeckNode out = root["output"];
    c.referenceSpeed = out.has("reference_speed") ? out["reference_speed"].number()
                       : fs.has("speed")          ? t.speed
                       : boundarySpeed > 0        ? boundarySpeed
                                                  : 1.0;
}

// MRF zones: sources of their own deck section, each with the force group of its walls.
void setupRotatingZones(const io::Deck& deck, CaseSetup& c, const sources::SourceContext& ctx) {
    const DeckNode root = deck.root();
    const DeckNode list = root["rotating_zones"];
    if (list.size() == 0) return;
    const mesh::Mesh& m = *c.mesh;
    if (c.frame)
        throw list.error("rotating_zones in a rotating frame",
                         "either rotating_zones (MRF in the earth frame) or frame.type rotating");
    if (root.has("bodies") && root["bodies"].size() > 0)
        throw list.error("rotating_zones with a moving body",
                         "rotating zones on a mesh at rest (zones that ride on a body are not "
                         "supported yet)");
    std::vector<bool> isWall(m.patches.size(), false);
    for (const auto& [p, spec] : c.boundaries) isWall[p] = spec.type == "wall";
    // which zone each cell is in (owned and ghost), for the overlap check
    std::vector<int> zoneOf(static_cast<std::size_t>(m.nCellsWithGhosts()), -1);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const DeckNode z = list.at(i);
        auto zone = sources::makeRotatingZone(z, ctx, isWall);
        const std::string name = zone->name();
        for (const auto& other : names)
            if (other == name)
                throw z["name"].error(name + " a second time", "a name not used by another zone");
        for (const auto& src : c.sources)
            if (src->name() == name)
                throw z["name"].error(name + ", the name of a source",
                                      "a name not used by a source");
        const sources::CellSet& set = *zone->spec().set;
        // overlapping zones: a cell can turn with one frame only
        int clash = -1;
        for (mesh::Label cell : set.cells) {
            int& owner = zoneOf[static_cast<std::size_t>(cell)];
            if (owner >= 0) clash = owner;
            owner = static_cast<int>(i);
        }
        clash = static_cast<int>(m.comm.max(static_cast<double>(clash)));
        if (clash >= 0)
            throw z["cell_set"].error(
                "cells of " + set.name + " also in zone " + names[static_cast<std::size_t>(clash)],
                "zones that do not overlap: each cell turns with one frame at most");
        for (std::size_t p : zone->turningWalls()) {
            for (const auto& [bp, spec] : c.boundaries)
                if (bp == p && spec.rotation)
                    throw z.error("wall " + m.patches[p].name +
                                      " turning with the zone and with its own rotation",
                                  "the wall in the zone without `rotation` (it turns with the "
                                  "zone), or listed in `stationary`");
        }
        for (const auto& g : c.forces)
            if (g.name == name)
                throw z["name"].error(name + ", the name of a force group",
                                      "a zone name not used by forces (the zone reports its "
                                      "walls' forces as a group of its name)");
        if (!zone->turningWalls().empty()) {
            flow::ForceGroup g;
            g.name = name;
            g.patches = zone->turningWalls();
            g.referencePoint = zone->spec().origin;
            c.forces.push_back(g);
        }
        names.push_back(name);
        c.sources.push_back(std::move(zone));
    }
}

// Cell sets, then the momentum sources that use them (each validates its own keys).
void setupSources(const io::Deck& deck, CaseSetup& c) {
    const DeckNode root = deck.root();
    const mesh::Mesh& m = *c.mesh;
    const DeckNode sets = root["cell_sets"];
    for (std::size_t i = 0; i < sets.size(); ++i) {
        const DeckNode s = sets.at(i);
        const std::string name = s["name"].string();
        for (const auto& other : c.cellSets)
            if (other.name == name)
                throw s["name"].error(name + " a second time", "a name not used by another set");
        const std::string type = s["type"].string();
        sources::Shape shape;
        if (type == "cylinder") {
            const Vec3 axis = s["axis"].direction();
            const double ri = s["inner_radius"].number(), ro = s["outer_radius"].number();
            if (!(ro > ri))
                throw s["outer_radius"].error(io::formatNumber(ro),
                                              "more than inner_radius = " + io::formatNumber(ri));
            shape = sources::CylinderShape{s["centre"].vec3(), axis, ri, ro, s["length"].number()};
        } else if (type == "box") {
            const Vec3 lo = s["min"].vec3(), hi = s["max"].vec3();
            if (!(hi.array() > lo.array()).all())
                throw s["max"].error("max not above min in every direction",
                                     "max > min in x, y and z");
            shape = sources::BoxShape{lo, hi};
        } else if (type == "sphere") {
            shape = sources::SphereShape{s["centre"].vec3(), s["radius"].number()};
        } else {
            shape = sources::ZoneShape{s.has("zone") ? s["zone"].string() : name};
        }
        sources::CellSet set;
        try {
            set = sources::makeCellSet(m, name, shape,
                                       s.has("sampling") ? s["sampling"].integer() : 0);
        } catch (const sources::CellSetError& e) {
            throw s.error(e.what(), "a zone of the mesh");
        }
        if (set.globalCount == 0)
            throw s.error("cell set " + name +
                              " holds no cell (outside the mesh, or smaller than its cells "
                              "with sampling 0)",
                          "a set with at least one cell: inside the mesh, or sampling > 0");
        c.cellSets.push_back(std::move(set));
    }
    const DeckNode list = root["sources"];
    const sources::SourceContext ctx{
        m, c.cellSets, c.flow, c.forces, deck.file().parent_path(), c.transient};
    for (std::size_t i = 0; i < list.size(); ++i) {
        const DeckNode s = list.at(i);
        for (const auto& other : c.sources)
            if (other->name() == s["name"].string())
                throw s["name"].error(s["name"].string() + " a second time",
                                      "a name not used by another source");
        c.sources.push_back(sources::makeSource(s, ctx));
    }
    setupRotatingZones(deck, c, ctx);
    if (c.frame) c.sources.push_back(std::make_unique<sources::RotatingFrame>(m, *c.frame));
}

} // namespace

std::unique_ptr<mesh::Mesh> buildMesh(const io::Deck& deck, const mesh::Communicator& comm,
                                      MeshUse use) {
    const DeckNode n = deck.root()["mesh"];
    const std::string type = n["type"].string();
    // read meshes: the key that names the file, else the mesh type
    const char* key = type == "openfoam"                   ? "path"
                      : type == "gmsh" || type == "plot3d" ? "file"
                                                           : "type";
    const auto planned = plannedMesh(deck);
    if (planned) {
        // memory first: what the user can act on, and what binds on any real machine
        requireMemory(planned->at, planned->found, double(planned->size.cells), 0, use, comm);
        const std::string problem = mesh::indexRangeProblem(planned->size);
        if (!problem.empty())
            throw planned->at.error(planned->found + ": " + problem, "a smaller mesh");
    }
    std::unique_ptr<mesh::Mesh> m;
    try {
        m = makeMesh(deck);
        mesh::requireValidMesh(*m);
    } catch (const mesh::MeshError& e) {
        throw n[key].error(std::string("a mesh that cannot be used: ") + e.what(), "a valid mesh");
    }
    if (!planned)
        requireMemory(n[key], n[key].string(), double(m->nCells), residentBytes(), use, comm);
    return m;
}

CaseSetup setupCase(const io::Deck& deck, const mesh::Communicator& comm) {
    const DeckNode root = deck.root();
    CaseSetup c;
    c.name = root["case"].string();
    c.outputDirectory = deck.resolve(root["output"]["directory"].string());
    c.mesh = buildMesh(deck, comm);
    c.meshIdentity = io::meshIdentity(*c.mesh);
    if (comm.parallel()) {
        try {
            c.mesh = std::make_unique<mesh::Mesh>(mesh::distribute(std::move(*c.mesh), comm));
        } catch (const mesh::MeshError& e) {
            throw root["mesh"].error(std::string("cannot be partitioned: ") + e.what(),
                                     "a mesh with at least as many cells as ranks");
        }
    }
    const mesh::Mesh& m = *c.mesh;

    // ---- physics and numerics
    auto& f = c.flow;
    const DeckNode fluid = root["fluid"];
    f.density = fluid["density"].number();
    f.nu = fluid["kinematic_viscosity"].number();
    f.gravity = fluid["gravity"].vec3();
    f.referencePoint = fluid["reference_point"].vec3();
    // the free surface (DeckSchema's checkFreeSurface: given once, gravity along -z)
    if (fluid.has("free_surface_z")) f.freeSurfaceZ = fluid["free_surface_z"].number();
    if (fluid.has("reference_depth"))
        f.freeSurfaceZ = f.referencePoint.z() + fluid["reference_depth"].number();
    if (f.freeSurfaceZ)
        f.atmosphericPressure = fluid.has("atmospheric_pressure")
                                    ? fluid["atmospheric_pressure"].number()
                                    : standardAtmosphere;
    const DeckNode sol = root["solver"];
    f.algorithm = flow::algorithmFromString(sol["algorithm"].string());
    f.alphaU = sol["relaxation"]["U"].number();
    f.alphaP = sol["relaxation"]["p"].number();
    f.outerCorrectors = sol["outer_correctors"].integer();
    f.innerCorrectors = sol["inner_correctors"].integer();
    f.nonOrthCorrectors = sol["non_orthogonal_correctors"].integer();
    f.linearU = linearSettings(sol["linear"]["U"]);
    f.linearP = linearSettings(sol["linear"]["p"]);
    const DeckNode sch = root["schemes"];
    f.convection = core::convectionSchemeFromString(sch["convection"].string());
    // auto: the unweighted pressure gradient and the 1/|d|^2-weighted convection gradient,
    // except on meshes with curved wall layers (core::leastSquaresExtrapolates), where the
    // first diverges and the second amplifies face reconstructions up to a hundredfold: there
    // Gauss for both. Gauss is also closer to OpenFOAM there than the weighted pressure fit
    // (docs/verification.md, "Hull meshes": sphere 1.790 against 1.795, OpenFOAM 1.789).
    const std::string gradient = sch["gradient"].string();
    const std::string convectionGradient = sch["convection_gradient"].string();
    c.curvedWallLayers = core::leastSquaresExtrapolates(m);
    const bool curved = c.curvedWallLayers;
    c.gradient = gradient == "auto" ? (curved ? "gauss" : "least_squares") : gradient;
    c.convectionGradient = convectionGradient == "auto"
                               ? (curved ? "gauss" : "least_squares_weighted")
                               : convectionGradient;
    f.gradient = core::gradientMethodFromString(c.gradient);
    f.convectionGradient = core::gradientMethodFromString(c.convectionGradient);
    f.limiter = core::gradientLimiterFromString(sch["gradient_limiter"].string());
    f.timeScheme = core::timeSchemeFromString(sch["time"].string());
    f.extrapolatedPredictor = sch["time_predictor"].string() == "extrapolated";
    c.maxIterations = sol["max_iterations"].integer();
    c.tolerance = sol["tolerance"].number();
    c.transient = f.algorithm == flow::Algorithm::pimple;
    if (c.transient) {
        if (!root.has("time"))
            throw sol["algorithm"].error("algorithm pimple without a `time` section",
                                         "time.step and time.end (s) for a transient run");
        const DeckNode t = root["time"];
        auto& tc = c.time;
        tc.step = t["step"].number();
        tc.endTime = t["end"].number();
        tc.writeInterval = t.has("write_interval") ? t["write_interval"].number() : tc.endTime;
        if (t.has("max_courant")) tc.maxCourant = t["max_courant"].number();
        if (t.has("max_step")) tc.maxStep = t["max_step"].number();
        tc.maxGrowth = t["max_step_growth"].number();
        f.outerTolerance = sol["outer_tolerance"].number();
    }
    c.writeEvery = root["output"]["write_interval"].integer();
    c.checkpointInterval = root["output"]["checkpoint_interval"].integer();

    // ---- the frame of the equations (the boundary velocities below are given in it)
    if (root.has("frame")) {
        const DeckNode fr = root["frame"];
        c.frame = sources::FrameRotation{fr["origin"].vec3(), fr["axis"].direction(),
                                         fr["omega"].number()};
    }

    // ---- boundary conditions: every deck entry names a mesh patch, every patch has one
    const DeckNode bnd = root["boundary"];
    std::vector<bool> covered(m.patches.size(), false);
    for (const auto& name : bnd.keys()) {
        const DeckNode b = bnd[name];
        const int pi = m.patchIndex(name);
        if (pi < 0)
            throw b.error("a boundary condition for patch '" + name + "'",
                          "one of the mesh's patches: " + patchList(m));
        const auto& type = flow::boundaryType(b["type"].string());
        std::string expected;
        if (!flow::boundaryFitsPatch(type, m.patches[static_cast<std::size_t>(pi)].type, expected))
            throw b["type"].error(type.name + " on mesh patch '" + name + "' of type " +
                                      mesh::toString(m.patches[static_cast<std::size_t>(pi)].type),
                                  expected);
        flow::BoundarySpec spec;
        spec.type = type.name;
        if (b.has("velocity")) spec.velocity = b["velocity"].vec3();
        if (b.has("pressure")) spec.pressure = b["pressure"].number();
        if (b.has("rotation")) {
            const DeckNode r = b["rotation"];
            if (c.frame)
                throw r.error("a turning wall in a rotating frame",
                              "the wall's velocity relative to the frame as `velocity` "
                              "(velocity_frame: relative), or no frame and `rotation` in the "
                              "earth frame");
            spec.rotation =
                flow::WallRotation{r["origin"].vec3(), r["axis"].direction(), r["omega"].number()};
        }
        if (b.has("velocity_frame")) {
            if (!c.frame)
                throw b["velocity_frame"].error(
                    "velocity_frame " + b["velocity_frame"].string() + " without a rotating frame",
                    "no velocity_frame: without frame.type rotating every velocity is in the "
                    "earth frame");
        }
        if (c.frame && b.has("velocity"))
            spec.earthFrameVelocity = b.has("velocity_frame")
                                          ? b["velocity_frame"].string() == "absolute"
                                          : type.name != "wall";
        c.boundaries.emplace_back(static_cast<std::size_t>(pi), spec);
        covered[static_cast<std::size_t>(pi)] = true;
    }
    requireHydrostaticBelowSurface(root, m, c);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        if (covered[p]) continue;
        const auto pt = m.patches[p].type;
        if (pt == mesh::PatchType::empty || pt == mesh::PatchType::cyclic) {
            // the only condition such a patch can have; no need to spell it out
            flow::BoundarySpec spec;
            spec.type = mesh::toString(pt);
            c.boundaries.emplace_back(p, spec);
            continue;
        }
        throw bnd.error("no condition for mesh patch '" + m.patches[p].name + "'",
                        "an entry boundary." + m.patches[p].name +
                            " (mesh patches: " + patchList(m) + ")");
    }

    // ---- forces
    const DeckNode forces = root["forces"];
    for (std::size_t i = 0; i < forces.size(); ++i) {
        const DeckNode g = forces.at(i);
        flow::ForceGroup fg;
        fg.name = g["name"].string();
        for (const auto& pn : g["patches"].strings()) {
            const int pi = m.patchIndex(pn);
            if (pi < 0)
                throw g["patches"].error("patch '" + pn + "'",
                                         "one of the mesh's patches: " + patchList(m));
            fg.patches.push_back(static_cast<std::size_t>(pi));
        }
        const DeckNode r = g["reference"];
        fg.referencePoint = r["point"].vec3();
        fg.area = r["area"].number();
        fg.length = r["length"].number();
        fg.speed = r["speed"].number();
        c.forces.push_back(fg);
    }

    // ---- outputs
    const DeckNode out = root["output"];
    const auto surfaces = out["surfaces"].strings();
    for (const auto& pn : surfaces) {
        const int pi = m.patchIndex(pn);
        if (pi < 0)
            throw out["surfaces"].error("patch '" + pn + "'",
                                        "one of the mesh's patches: " + patchList(m));
        c.surfacePatches.push_back(pi);
    }
    if (surfaces.empty())
        for (const auto& [p, spec] : c.boundaries)
            if (spec.type == "wall") c.surfacePatches.push_back(static_cast<int>(p));
    std::sort(c.surfacePatches.begin(), c.surfacePatches.end());
    setupTurbulence(root, c);
    setupSources(deck, c);
    setupBodies(deck, c);
    // the growth guard's scale: none with a body, whose speed the run finds
    c.speedScale = c.bodies.empty() ? speedScale(root, c) : 0.0;
    if (out.has("lines")) {
        const DeckNode lines = out["lines"];
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const DeckNode l = lines.at(i);
            c.lines.push_back(
                {l["name"].string(), l["start"].vec3(), l["end"].vec3(), l["points"].integer()});
        }
    }
    return c;
}

std::unique_ptr<flow::IncompressibleFlow> makeFlow(const io::Deck& deck, const CaseSetup& c) {
    auto fl = std::make_unique<flow::IncompressibleFlow>(*c.mesh, c.flow);
    for (const auto& [p, spec] : c.boundaries) flow::boundaryType(spec.type).apply(*fl, p, spec);
    const DeckNode init = deck.root()["initial"];
    const Vec3 U0 = init["U"].vec3();
    const mesh::Mesh& m = *c.mesh;
    // in a rotating frame: earth-frame velocities to the frame's, u_r = u - Omega x r
    if (c.frame)
        for (const auto& [p, spec] : c.boundaries) {
            if (!spec.earthFrameVelocity) continue;
            const auto& pa = m.patches[p];
            auto& values = fl->U.patches[p].value;
            for (core::Label i = 0; i < pa.size; ++i)
                values[static_cast<std::size_t>(i)] -= c.frame->frameVelocity(m.Cf[pa.start + i]);
            // a wall at rest (or translating) in the earth frame turns at -Omega in the frame's
            if (spec.type == "wall") fl->setWallAngularVelocity(p, -c.frame->angularVelocity());
        }
    const auto& s = c.flow;
    // with a free surface pressures are absolute: still water's by default
    const double p0 = init.has("p")    ? init["p"].number()
                      : s.freeSurfaceZ ? flow::hydrostaticPressure(s, s.referencePoint)
                                       : 0.0;
    for (core::Label i = 0; i < m.nCells; ++i) {
        // initial.U is in the earth frame (a rotating frame's far field at rest: -Omega x r)
        fl->U.cells[i] = c.frame ? Vec3(U0 - c.frame->frameVelocity(m.C[i])) : U0;
        // hydrostatic start: uniform p_rgh, so a fluid at rest stays at rest
        fl->p.cells[i] = p0 / s.density;
    }
    if (init["field"].string() == "taylor_green") {
        // u = A (-cos kx sin ky, sin kx cos ky), p = -A^2/4 (cos 2kx + cos 2ky) (Taylor & Green
        // 1937)
        const double k = init["wavenumber"].number(), A = init["amplitude"].number();
        for (core::Label i = 0; i < m.nCells; ++i) {
            const double x = m.C[i].x(), y = m.C[i].y();
            fl->U.cells[i] =
                A * Vec3(-std::cos(k * x) * std::sin(k * y), std::sin(k * x) * std::cos(k * y), 0);
            fl->p.cells[i] = -0.25 * A * A * (std::cos(2 * k * x) + std::cos(2 * k * y));
        }
    }
    fl->initialise();
    return fl;
}

std::unique_ptr<turbulence::TurbulenceModel> makeTurbulence(const CaseSetup& c,
                                                            flow::IncompressibleFlow& fl) {
    if (c.turbulence.model == "none") return nullptr;
    std::vector<int> walls;
    for (std::size_t p = 0; p < c.turbulenceRoles.size(); ++p)
        if (c.turbulenceRoles[p] == turbulence::PatchRole::wall)
            walls.push_back(static_cast<int>(p));
    auto tm = turbulence::makeTurbulenceModel(*c.mesh, c.turbulence, c.turbulenceRoles,
                                              turbulence::wallDistance(*c.mesh, walls));
    tm->setWallAngularVelocity(&fl.wallAngularVelocity);
    tm->updateViscosity(fl.U);
    fl.setEddyViscosity(tm->nut(), tm->nutBoundary());
    return tm;
}

std::string describeFreeSurface(const CaseSetup& c) {
    const auto& s = c.flow;
    if (!s.freeSurfaceZ) return {};
    std::ostringstream o;
    o << std::setprecision(10) << "# free surface at z = " << *s.freeSurfaceZ
      << " m, atmospheric pressure " << s.atmosphericPressure << " Pa; at the reference point ("
      << *s.freeSurfaceZ - s.referencePoint.z() << " m deep) still water's static pressure is "
      << flow::hydrostaticPressure(s, s.referencePoint) << " Pa\n";
    return o.str();
}

std::string describeSources(const CaseSetup& c) {
    std::ostringstream o;
    o << std::setprecision(6);
    for (const auto& set : c.cellSets) {
        o << "# cell set " << set.name << " (" << sources::shapeName(set.shape)
          << "): " << set.globalCount << " cells, volume " << set.volume << " m^3";
        const double v = sources::geometricVolume(set.shape);
        if (std::isfinite(v))
            o << " against the shape's " << v << " m^3 (" << std::showpos
              << 100 * (set.volume / v - 1) << std::noshowpos << " %)";
        o << (set.sampling > 0 ? ", sampled " + std::to_string(set.sampling) + "^3 per tetrahedron"
                               : ", by cell centre")
          << "\n";
    }
    for (const auto& src : c.sources) {
        o << "# source " << src->name() << ": " << src->type();
        const std::string d = src->describe();
        if (!d.empty()) o << ", " << d;
        o << "\n";
    }
    return o.str();
}

} // namespace freerun::run

#include "BodySetup.hpp"

#include "mesh/ClosedSurface.hpp"
#include "solver/core/Gradient.hpp"
#include "solver/io/Csv.hpp"
#include "solver/motion/Hydrostatics.hpp"
#include "solver/motion/Interpolation.hpp"
#include "solver/motion/PointForce.hpp"
#include "solver/motion/SpringDamper.hpp"

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace freerun::run {

namespace {

using io::DeckNode;
using mesh::Vec3;
constexpr double kDeg = M_PI / 180;
constexpr const char* kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// x(t) = A sin(2 pi f t + phase): the velocity and the acceleration the constraint takes
void prescribeSinusoid(motion::Constraints& k, motion::Dof d, double A, double f, double phase) {
    const double w = 2 * M_PI * f;
    k.prescribe(
        d, [=](double t) { return A * w * std::cos(w * t + phase); },
        [=](double t) { return -A * w * w * std::sin(w * t + phase); });
}

// A CSV table of `columns` against strictly increasing time, at least two rows.
struct TimeTable {
    std::vector<double> times;
    std::vector<std::vector<double>> values; ///< per row, one per column
};

TimeTable readTimeTable(const io::Deck& deck, const DeckNode& node,
                        const std::vector<std::string>& columns) {
    std::string wanted = "time (s)";
    for (const auto& c : columns) wanted += ", " + c;
    const auto file = deck.resolve(node.string());
    io::CsvTable t;
    try {
        t = io::readCsv(file);
    } catch (const io::CsvError& e) {
        throw node.error(std::string("a table that cannot be read: ") + e.what(),
                         "a CSV file with columns " + wanted);
    }
    std::vector<std::size_t> at;
    try {
        at.push_back(t.column("time"));
        for (const auto& c : columns) at.push_back(t.column(c));
    } catch (const std::exception&) {
        throw node.error("a table without the columns " + wanted,
                         "a CSV file with columns " + wanted);
    }
    TimeTable out;
    for (const auto& row : t.rows) {
        const double time = row[at[0]];
        if (!out.times.empty() && !(time > out.times.back()))
            throw node.error("times that do not increase (" + std::to_string(time) + " after " +
                                 std::to_string(out.times.back()) + ")",
                             "strictly increasing times");
        out.times.push_back(time);
        std::vector<double> v;
        for (std::size_t j = 1; j < at.size(); ++j) v.push_back(row[at[j]]);
        out.values.push_back(std::move(v));
    }
    if (out.times.size() < 2) throw node.error("fewer than 2 rows", "at least 2 rows");
    return out;
}

void prescribeTable(const io::Deck& deck, const DeckNode& node, motion::Constraints& k,
                    motion::Dof d, double scale) {
    const TimeTable t = readTimeTable(deck, node, {"velocity"});
    std::vector<double> values;
    for (const auto& v : t.values) values.push_back(scale * v[0]);
    k.prescribe(d, [times = t.times, values](double x) {
        const auto [j, w] = motion::locateInterval(times, x);
        return (1 - w) * values[j] + w * values[j + 1];
    });
}

// The deck's bodies[i].loads: point forces (their points from the mesh as built into body
// axes about the CG) and springs and dampers (their equilibrium by default the initial pose)
std::vector<coupling::AppliedLoad> appliedLoads(const io::Deck& deck, const DeckNode& b,
                                                const motion::RigidBodyState& initial) {
    std::vector<coupling::AppliedLoad> out;
    const DeckNode loads = b["loads"];
    for (std::size_t i = 0; i < loads.size(); ++i) {
        const DeckNode l = loads.at(i);
        coupling::AppliedLoad a;
        a.name = l["name"].string();
        if (l["type"].string() == "point_force") {
            const auto frame = l["frame"].string() == "earth" ? motion::ForceFrame::earth
                                                              : motion::ForceFrame::body;
            const Vec3 X = l.has("point") ? l["point"].vec3() : initial.position;
            const Vec3 r = initial.rotation().transpose() * (X - initial.position);
            if (l.has("force")) {
                a.term = std::make_shared<const motion::PointForce>(
                    motion::PointForce::constant(l["force"].vec3(), frame, r));
            } else {
                const TimeTable t = readTimeTable(deck, l["table"], {"fx", "fy", "fz"});
                std::vector<Vec3> f;
                for (const auto& v : t.values) f.emplace_back(v[0], v[1], v[2]);
                a.term = std::make_shared<const motion::PointForce>(
                    motion::PointForce::table(motion::LinearTable(t.times, f), frame, r));
            }
        } else {
            const auto k = l["stiffness"].numbers(), c = l["damping"].numbers();
            motion::Vector6 K, C, eta0;
            for (int j = 0; j < 6; ++j) {
                K[j] = k[j];
                C[j] = c[j];
                if (K[j] < 0)
                    throw l["stiffness"].error("a negative stiffness", "k >= 0 for every DOF");
                if (C[j] < 0)
                    throw l["damping"].error("a negative damping", "c >= 0 for every DOF");
            }
            const Vec3 x0 =
                l.has("equilibrium_position") ? l["equilibrium_position"].vec3() : initial.position;
            const Vec3 e0 = l.has("equilibrium_orientation")
                                ? Vec3(l["equilibrium_orientation"].vec3() * kDeg)
                                : motion::eulerAnglesZyx(initial.attitude);
            eta0 << x0, e0;
            a.term = std::make_shared<const motion::SpringDamper>(K, C, eta0);
        }
        out.push_back(std::move(a));
    }
    return out;
}

} // namespace

void setupBodies(const io::Deck& deck, CaseSetup& c) {
    const DeckNode root = deck.root();
    const DeckNode bodies = root["bodies"];
    if (bodies.size() == 0) {
        if (root["controllers"].size() > 0)
            throw root["controllers"].error("a controller without a body",
                                            "a body in `bodies` whose motion it controls");
        if (!root["thrust_allocation"].keys().empty())
            throw root["thrust_allocation"].error("a thrust allocation without a body",
                                                  "controllers of a body and their propulsors");
        return;
    }
    const mesh::Mesh& m = *c.mesh;
    const Vec3 g = c.flow.gravity;
    if (g.norm() > 0 &&
        (std::abs(g.x()) > 1e-12 * g.norm() || std::abs(g.y()) > 1e-12 * g.norm() || !(g.z() < 0)))
        throw root["fluid"]["gravity"].error("gravity not along -z with a body",
                                             "[0, 0, -g] (earth z up) or zero");
    for (std::size_t i = 0; i < bodies.size(); ++i) {
        const DeckNode b = bodies.at(i);
        coupling::BodySpec spec;
        spec.name = b["name"].string();
        for (const auto& pn : b["patches"].strings()) {
            const int pi = m.patchIndex(pn);
            bool wall = false;
            for (const auto& [p, bs] : c.boundaries)
                wall = wall || (static_cast<int>(p) == pi && bs.type == "wall");
            if (pi < 0 || !wall)
                throw b["patches"].error("patch '" + pn + "'" + (pi < 0 ? "" : " (not a wall)"),
                                         "a wall patch of the mesh");
            spec.patches.push_back(static_cast<std::size_t>(pi));
        }
        spec.mass.mass = b["mass"].number();
        const auto I = b["inertia"].numbers();
        spec.mass.inertiaCg << I[0], -I[3], -I[4], -I[3], I[1], -I[5], -I[4], -I[5], I[2];
        try {
            const motion::RigidBody check(spec.mass);
        } catch (const motion::MotionError& e) {
            throw b["inertia"].error(e.what(), "a symmetric positive definite inertia tensor "
                                               "whose principal moments satisfy the triangle "
                                               "inequalities");
        }
        const Vec3 o = b["orientation"].vec3() * kDeg;
        spec.initial.position = b["centre_of_gravity"].vec3();
        spec.initial.attitude = motion::quaternionFromEulerZyx(o.x(), o.y(), o.z());
        spec.initial.linearVelocity = b["velocity"].vec3();
        spec.initial.angularVelocity = b["angular_velocity"].vec3() * kDeg;
        // a 2D mesh (one cell layer, empty direction z): the body stays in the x-y plane
        if (m.dimension == 2) {
            const Vec3 n = core::emptyDirection(m);
            if (std::abs(std::abs(n.z()) - 1) > 1e-9 || o.x() != 0 || o.y() != 0)
                throw b.error("a body on a 2D mesh whose empty direction is not z, or tilted",
                              "a 2D mesh in the x-y plane and a body with roll = pitch = 0");
            for (const char* dof : {"heave", "roll", "pitch"})
                if (b["dof"][dof].string() != "fixed")
                    throw b["dof"][dof].error(b["dof"][dof].string() + " on a 2D mesh",
                                              "fixed (the motion stays in the x-y plane)");
        }
        if (b["dof"]["translation_frame"].string() == "earth")
            spec.constraints.translationFrame(motion::Frame::earth);
        for (int d = 0; d < 6; ++d) {
            const auto dof = static_cast<motion::Dof>(d);
            const std::string mode = b["dof"][kDofNames[d]].string();
            if (mode == "fixed") spec.constraints.fix(dof);
            if (mode != "prescribed") continue;
            const DeckNode pm = b["prescribed"][kDofNames[d]];
            const double unit = d < 3 ? 1.0 : kDeg;
            if (pm.has("table"))
                prescribeTable(deck, pm["table"], spec.constraints, dof, unit);
            else
                prescribeSinusoid(spec.constraints, dof, unit * pm["amplitude"].number(),
                                  pm["frequency"].number(), pm["phase"].number() * kDeg);
        }
        spec.applied = appliedLoads(deck, b, spec.initial);
        if (g.norm() > 0) {
            const mesh::ClosedSurface cs = mesh::closedSurface(m, spec.patches);
            if (!cs.closed)
                throw b["patches"].error("patches that do not close (" + cs.problem +
                                             "): the buoyancy rho g V "
                                             "needs the body's volume",
                                         "wall patches that enclose the body");
        }
        spec.buoyancy = g.norm() > 0;
        spec.releaseTime = b["release"]["time"].number();
        spec.rampTime = b["release"]["ramp"].number();
        const DeckNode cp = b["coupling"];
        spec.relaxation = coupling::RelaxationSettings::fromName(cp["relaxation"].string(),
                                                                 cp["initial_factor"].number());
        c.bodies.push_back(std::move(spec));
    }
    // the outer iterations of a coupled step unrelaxed unless asked for: relaxed, the
    // pressure answers the body's motion only in part per iteration and the fluid wrench is
    // not a function of the motion alone (docs/coupling.md, measured on the cylinder)
    const DeckNode rel = root["solver"]["relaxation"];
    if (rel["U"].isDefault()) c.flow.alphaU = 1;
    if (rel["p"].isDefault()) c.flow.alphaP = 1;
    // controllers: a body quantity (deck units: deg, deg/s for angles and rates) held by
    // the thrust of propulsors that take a demand
    const DeckNode ctrls = root["controllers"];
    for (std::size_t i = 0; i < ctrls.size(); ++i) {
        const DeckNode k = ctrls.at(i);
        CaseSetup::Controller ctl;
        ctl.spec.name = k["name"].string();
        ctl.spec.quantity = motion::bodyQuantityFromName(k["quantity"].string());
        const std::string q = k["quantity"].string();
        const bool angular = q == "p" || q == "q" || q == "r" || q == "roll" || q == "pitch" ||
                             q == "yaw" || q == "heading";
        ctl.spec.setpoint = k["setpoint"].number() * (angular ? kDeg : 1.0);
        // gains per deck unit: per rad is per deg over kDeg
        const double per = angular ? 1.0 / kDeg : 1.0;
        ctl.spec.pid.kp = k["kp"].number() * per;
        ctl.spec.pid.ki = k["ki"].number() * per;
        ctl.spec.pid.kd = k["kd"].number() * per;
        ctl.spec.dragFeedforward = k["drag_feedforward"].flag();
        for (int d = 0; d < 6; ++d)
            if (k["dof"].string() == kDofNames[d]) ctl.spec.dof = static_cast<motion::Dof>(d);
        for (std::size_t j = 0; j < i; ++j)
            if (ctrls.at(j)["dof"].string() == k["dof"].string())
                throw k["dof"].error("a second controller on " + k["dof"].string(),
                                     "one controller per DOF (the allocation meets each demand)");
        if (k.has("output_min")) ctl.spec.pid.outputMin = k["output_min"].number();
        if (k.has("output_max")) ctl.spec.pid.outputMax = k["output_max"].number();
        if (!(ctl.spec.pid.outputMin < ctl.spec.pid.outputMax))
            throw k.error("output_min >= output_max", "output_min < output_max (N)");
        for (const auto& pn : k["propulsors"].strings()) {
            std::size_t found = c.sources.size();
            for (std::size_t j = 0; j < c.sources.size(); ++j)
                if (c.sources[j]->name() == pn) found = j;
            if (found == c.sources.size())
                throw k["propulsors"].error("propulsor '" + pn + "'",
                                            "the name of an actuator disk in sources");
            std::string why;
            if (!c.sources[found]->demandThrust(0.0, why))
                throw k["propulsors"].error("propulsor '" + pn + "': " + why,
                                            "a disk of mode thrust or thrust_curve");
            ctl.propulsors.push_back(found);
            bool listed = false;
            for (const auto& a : c.allocation) listed = listed || a.source == found;
            if (!listed) c.allocation.push_back({found});
        }
        c.controllers.push_back(std::move(ctl));
    }
    // the weights and limits of the allocation
    const DeckNode alloc = root["thrust_allocation"];
    for (const auto& name : alloc.keys()) {
        const DeckNode a = alloc[name];
        CaseSetup::Allocated* entry = nullptr;
        for (auto& e : c.allocation)
            if (c.sources[e.source]->name() == name) entry = &e;
        if (!entry)
            throw a.error("propulsor '" + name + "'", "a propulsor of one of the controllers");
        entry->weight = a["weight"].number();
        if (a.has("min_thrust")) entry->minThrust = a["min_thrust"].number();
        if (a.has("max_thrust")) entry->maxThrust = a["max_thrust"].number();
        if (!(entry->minThrust < entry->maxThrust))
            throw a.error("min_thrust >= max_thrust", "min_thrust < max_thrust (N)");
    }

    // the body carries the mesh, so every propulsor in it rides on the body
    for (const auto& src : c.sources)
        if (src->ridesOnBody() && !src->bodyName().empty() &&
            src->bodyName() != c.bodies.front().name)
            throw root["sources"].error("source '" + src->name() + "' on body '" + src->bodyName() +
                                            "'",
                                        "the body '" + c.bodies.front().name +
                                            "' (it carries the mesh and every propulsor in it)");
}

namespace {
std::string point(const Vec3& x) {
    std::ostringstream s;
    s << std::setprecision(10) << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    return s.str();
}
} // namespace

std::string describeBodies(const CaseSetup& c) {
    std::ostringstream out;
    out << std::setprecision(10);
    for (const auto& b : c.bodies) {
        const mesh::ClosedSurface cs = mesh::closedSurface(*c.mesh, b.patches);
        const double g = c.flow.gravity.norm(), rho = c.flow.density;
        out << "# body " << b.name << ": mass " << b.mass.mass << " kg (weight " << b.mass.mass * g
            << " N), CG " << point(b.initial.position) << " m; ";
        if (cs.closed)
            out << "closed surface: volume " << cs.volume << " m^3, centre of buoyancy "
                << point(cs.centroid) << " m, buoyancy " << rho * g * cs.volume << " N";
        else
            out << "open surface (" << cs.problem << ")";
        out << "; DOFs ("
            << (b.constraints.translationFrame() == motion::Frame::earth ? "earth" : "body")
            << " axes for the translations)";
        for (int d = 0; d < 6; ++d) {
            const auto mode = b.constraints.mode(static_cast<motion::Dof>(d));
            out << " " << kDofNames[d] << "="
                << (mode == motion::DofMode::free    ? "free"
                    : mode == motion::DofMode::fixed ? "fixed"
                                                     : "prescribed");
        }
        if (!b.applied.empty()) {
            out << "; loads";
            for (const auto& l : b.applied) out << " " << l.name;
        }
        out << "; released at " << b.releaseTime << " s, ramp " << b.rampTime << " s\n";
    }
    return out.str();
}

} // namespace freerun::run

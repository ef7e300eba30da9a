// Bodies in the deck (issue 14) through `freerun`:
//  (a) A neutrally buoyant sphere at rest (D = 1 m, water, all six DOFs free, gravity on,
//      hydrostatic far field, the sphere 20 m deep), 100 steps of 0.01 s: it must move less
//      than 1e-6 D (issue 14). Its mass is rho V of its closed surface as `freerun check`
//      prints it (the buoyancy added analytically from that volume, exactly once), and its
//      CG the printed centre of buoyancy. summary.json reports the buoyancy rho g V and the
//      displacement. Measured: see the printed line.
//  (b) Bad input: exit 2, the key named, nothing written.
#include "CaseTestSupport.hpp"

#include <gtest/gtest.h>

#include "solver/io/Checkpoint.hpp"

#include <regex>

#include <vtkPointSet.h>
#include <vtkSmartPointer.h>
#include <vtkXMLGenericDataObjectReader.h>

using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

const char* kSphere = R"(mesh:
  type: hull
  profile: ellipsoid
  length: 1.0
  diameter: 1.0
  cells_around: 16
  cells_along: 16
  cells_normal: 12
  first_cell_height: 0.02
  farfield: {shape: sphere, radius: 4}
fluid:
  density: 1000
  kinematic_viscosity: 1e-6
  free_surface_z: 20
solver:
  algorithm: pimple
  outer_correctors: 10
  outer_tolerance: 1e-8
time: {step: 0.01, end: 1.0}
boundary:
  hull: {type: wall}
  farfield: {type: hydrostatic}
bodies:
  - name: sphere
    patches: [hull]
    mass: 523.6
    centre_of_gravity: [0.5, 0, 0]
    inertia: [52.36, 52.36, 52.36, 0, 0, 0]
)";

// A cylinder coasting through still fluid (2D, D = 1 m, rho = 1, nu = 0.01: Re 10 at the
// start), free in surge, sway and yaw: the coupled steps decelerate it by its drag.
const char* kCoasting = R"(mesh:
  type: cylinder
  diameter: 1
  upstream: 6
  downstream: 6
  half_height: 6
  cells_around: 32
  cells_radial: 24
  first_cell_height: 0.03
  thickness: 0.1
fluid:
  density: 1
  kinematic_viscosity: 0.01
  gravity: [0, 0, 0]
solver:
  algorithm: pimple
  outer_correctors: 20
  outer_tolerance: 1e-9
time: {step: 0.05, end: 0.5}
boundary:
  cylinder: {type: wall}
  inlet: {type: velocity_inlet, velocity: [0, 0, 0]}
  outlet: {type: velocity_inlet, velocity: [0, 0, 0]}
  top: {type: velocity_inlet, velocity: [0, 0, 0]}
  bottom: {type: velocity_inlet, velocity: [0, 0, 0]}
bodies:
  - name: cylinder
    patches: [cylinder]
    mass: 0.0785
    centre_of_gravity: [0, 0, 0.05]
    inertia: [0.005, 0.005, 0.005, 0, 0, 0]
    velocity: [0.1, 0, 0]
    dof: {heave: fixed, roll: fixed, pitch: fixed}
)";

fs::path writeDeck(const std::string& name, const std::string& text) {
    const fs::path dir = scratch("bodies_" + name);
    writeFile(dir / "case.yaml", text);
    return dir / "case.yaml";
}

} // namespace

TEST(Bodies, NeutrallyBuoyantSphereStaysAtRest) {
    const fs::path deck = writeDeck("neutral", kSphere);
    const auto check = runFreerun("check " + deck.string());
    ASSERT_EQ(check.exitCode, 0) << check.output;
    std::smatch m;
    const std::regex re(
        R"(# body sphere: .*volume ([0-9.e+-]+) m\^3, centre of buoyancy \(([^,]+), ([^,]+), ([^)]+)\) m, buoyancy ([0-9.e+-]+) N)");
    ASSERT_TRUE(std::regex_search(check.output, m, re)) << check.output;
    const double V = std::stod(m[1]);
    const std::string cb =
        "[" + std::string(m[2]) + "," + std::string(m[3]) + "," + std::string(m[4]) + "]";
    EXPECT_NEAR(V, M_PI / 6, 0.05 * M_PI / 6); // the faceted sphere, 16 faces round: -3.7 %
    char mass[64];
    std::snprintf(mass, sizeof mass, "%.17g", 1000 * V);
    const fs::path out = deck.parent_path() / "results";
    const auto r = runFreerun("run " + deck.string() + " --set bodies.0.mass=" + mass +
                              " --set bodies.0.centre_of_gravity=" + cb);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto s = readJson(out / "summary.json");
    const auto& b = s.at("bodies").at(0);
    const double moved = b.at("extrema").at("displacement_max").get<double>();
    const double buoyancy = b.at("buoyancy").at(2).get<double>();
    const auto motion = freerun::io::readCsv(out / "motion.csv");
    std::printf("neutral sphere (V = %.6f m^3): buoyancy %.4f N (rho g V %.4f N), moved %.3e m "
                "in %zu steps, max speed %.3e m/s\n",
                V, buoyancy, 1000 * 9.81 * V, moved, motion.rows.size(),
                b.at("extrema").at("max_speed").get<double>());
    EXPECT_EQ(motion.rows.size(), 100u);
    EXPECT_NEAR(buoyancy, 1000 * 9.81 * V, 1e-9 * 1000 * 9.81 * V);
    EXPECT_LT(moved, 1e-6);
}

TEST(Bodies, BadInput) {
    const std::string good = kSphere;
    auto with = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return t.replace(at, from.size(), to);
    };
    struct Case {
        std::string name, deck;
        std::vector<std::string> fragments;
    };
    const std::vector<Case> cases{
        {"steady",
         with("  algorithm: pimple\n", "  algorithm: simple\n"),
         {"bodies", "a body in a steady run"}},
        {"patch",
         with("patches: [hull]", "patches: [hul]"),
         {"bodies.0.patches", "patch 'hul'", "a wall patch"}},
        {"not_wall",
         with("patches: [hull]", "patches: [farfield]"),
         {"bodies.0.patches", "not a wall"}},
        {"inertia",
         with("inertia: [52.36, 52.36, 52.36, 0, 0, 0]", "inertia: [1, 1, 5, 0, 0, 0]"),
         {"bodies.0.inertia", "triangle"}},
        {"inertia_zero",
         with("inertia: [52.36, 52.36, 52.36, 0, 0, 0]", "inertia: [0, 52.36, 52.36, 0, 0, 0]"),
         {"bodies.0.inertia", "positive definite"}},
        {"open_surface",
         replaceFirst(kCoasting, "gravity: [0, 0, 0]", "gravity: [0, 0, -9.81]"),
         {"bodies.0.patches", "do not close", "frontAndBack"}},
        {"prescribed",
         with("    inertia:", "    dof: {surge: prescribed}\n    inertia:"),
         {"bodies.0.dof.surge", "prescribed without its motion"}},
        {"force_and_table",
         good + "    loads:\n      - {type: point_force, name: tow, force: [1, 0, 0], "
                "table: tow.csv}\n",
         {"bodies.0.loads.0", "both force and table"}},
        {"table_missing",
         good + "    loads:\n      - {type: point_force, name: tow, table: missing.csv}\n",
         {"bodies.0.loads.0.table", "cannot be read"}},
        {"negative_spring",
         good + "    loads:\n      - {type: spring_damper, name: s, stiffness: [1, 1, -1, 0, 0, "
                "0]}\n",
         {"bodies.0.loads.0.stiffness", "negative stiffness"}},
        {"allocation_unknown",
         good + "thrust_allocation:\n  thruster: {weight: 2}\n",
         {"thrust_allocation.thruster", "propulsor 'thruster'",
          "a propulsor of one of the "
          "controllers"}},
        {"two",
         good + "  - {name: b, patches: [hull], mass: 1, centre_of_gravity: [0, 0, 0], "
                "inertia: [1, 1, 1, 0, 0, 0]}\n",
         {"bodies.1", "a second body"}},
    };
    for (const auto& c : cases) {
        const fs::path deck = writeDeck("bad_" + c.name, c.deck);
        const auto r = runFreerun("run " + deck.string());
        EXPECT_EQ(r.exitCode, 2) << c.name << ": " << r.output;
        for (const auto& f : c.fragments)
            EXPECT_NE(r.output.find(f), std::string::npos)
                << c.name << ": missing '" << f << "' in:\n"
                << r.output;
        EXPECT_FALSE(fs::exists(deck.parent_path() / "results")) << c.name << ": output written";
    }
}

// The coasting cylinder: 10 steps, against 5 steps, a restart from their checkpoint and 5
// more: motion.csv, summary.json's body and the checkpoint equal to the last bit (one
// thread); the same on 2 ranks within 1e-8 of the speed (issue 14). The cylinder slows
// down (its drag is real) and moves.
TEST(Bodies, CoastingCylinderRestartsBitIdenticallyAndAgreesOnTwoRanks) {
    const fs::path deck = writeDeck("coasting", kCoasting);
    const fs::path full = deck.parent_path() / "full", part = deck.parent_path() / "part",
                   two = deck.parent_path() / "two";
    const std::string base = "run " + deck.string() + " --threads 1";
    auto r = runFreerun(base + " --set output.directory=" + full.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runFreerun(base + " --set time.end=0.25 --set output.directory=" + part.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runFreerun(base + " --set output.directory=" + part.string() + " --restart " +
                   (part / "checkpoint.h5").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(slurp(full / "motion.csv"), slurp(part / "motion.csv"));
    const auto a = readJson(full / "summary.json"), b = readJson(part / "summary.json");
    EXPECT_EQ(a.at("bodies").dump(), b.at("bodies").dump());
    const auto ca = freerun::io::readCheckpoint(full / "checkpoint.h5");
    const auto cb = freerun::io::readCheckpoint(part / "checkpoint.h5");
    ASSERT_TRUE(ca.arrays.count("body_cylinder"));
    EXPECT_EQ(ca.arrays.at("body_cylinder").values, cb.arrays.at("body_cylinder").values);
    EXPECT_EQ(ca.arrays.at("U_cells").values, cb.arrays.at("U_cells").values);

    r = runFreerun(base + " --np 2 --set output.directory=" + two.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto m1 = freerun::io::readCsv(full / "motion.csv");
    const auto m2 = freerun::io::readCsv(two / "motion.csv");
    ASSERT_EQ(m1.rows.size(), 10u);
    ASSERT_EQ(m2.rows.size(), 10u);
    const auto iu = m1.column("u"), ix = m1.column("x");
    double du = 0;
    for (std::size_t i = 0; i < m1.rows.size(); ++i)
        du = std::max(du, std::abs(m1.rows[i][iu] - m2.rows[i][iu]));
    const double u0 = 0.1, u1 = m1.rows.back()[iu];
    std::printf("coasting cylinder: u %.6f -> %.6f m/s in 0.5 s, x %.6f m; 2 ranks: max |du| "
                "%.2e m/s\n",
                u0, u1, m1.rows.back()[ix], du);
    EXPECT_LT(u1, 0.99 * u0); // it slows down
    EXPECT_GT(u1, 0.2 * u0);
    EXPECT_GT(m1.rows.back()[ix], 0.02);
    EXPECT_LT(du, 1e-8 * u0);
}

namespace {
// the coasting cylinder's deck, open at its ends, ten times heavier, at rest, all DOFs free
std::string loadedDeck() {
    std::string d = kCoasting;
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"  inlet: {type: velocity_inlet, velocity: [0, 0, 0]}",
              "  inlet: {type: pressure_outlet}"},
             {"  outlet: {type: velocity_inlet, velocity: [0, 0, 0]}",
              "  outlet: {type: pressure_outlet}"},
             {"end: 0.5}", "end: 4}"},
             {"mass: 0.0785\n", "mass: 0.785398\n"},
             {"inertia: [0.005, 0.005, 0.005, 0, 0, 0]", "inertia: [0.05, 0.05, 0.05, 0, 0, 0]"},
             {"    velocity: [0.1, 0, 0]\n    dof: {heave: fixed, roll: fixed, pitch: fixed}\n",
              ""}})
        d = replaceFirst(d, from, to);
    return d;
}

struct LoadedRun {
    freerun::io::CsvTable motion;
    fs::path results;
};

// runs loadedDeck() with `more` appended (the body's dof and loads) to time `end`, and
// returns its motion.csv
LoadedRun runLoaded(const std::string& name, const std::string& more, const std::string& end) {
    const fs::path deck = writeDeck(name, loadedDeck() + more);
    const auto r = runFreerun("run " + deck.string() + " --threads 1 --set time.end=" + end);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const fs::path out = deck.parent_path() / "results";
    return {freerun::io::readCsv(out / "motion.csv"), out};
}

// the bounds [xmin xmax ymin ymax zmin zmax] of the points of a .vtu or .vtp file
std::array<double, 6> pointBounds(const fs::path& file) {
    vtkSmartPointer<vtkXMLGenericDataObjectReader> r =
        vtkSmartPointer<vtkXMLGenericDataObjectReader>::New();
    r->SetFileName(file.string().c_str());
    r->Update();
    std::array<double, 6> b{};
    vtkPointSet::SafeDownCast(r->GetOutput())->GetBounds(b.data());
    return b;
}

} // namespace

// Loads in the deck (issue 14): the coasting cylinder's mesh, gravity off, m/(rho V) = 10.
//  (a) Surge only, on a spring and damper (k = 8.52 N/m, c = 0.05 N s/m) from its
//      equilibrium at 0.05 m/s: motion.csv's X_mooring is -k (x - x0) - c u in every row,
//      and the period is 2 pi sqrt((m + C_a rho V)/k) within 1.5 %, C_a the oscillating
//      cylinder's of Stokes (1851) and Wang (1968), C_a = 1 + 4 (pi beta)^-1/2 +
//      (pi beta)^-3/2 with beta = D^2/(nu T) (Sarpkaya 1986, J. Fluid Mech. 165: its C_m
//      minus the Froude-Krylov 1): beta = 49, C_a = 1.32 here (against the potential-flow
//      C_a = 1 the measured period is 2.3 % longer). Measured: period 2.0466 s, +0.82 % (the Stokes
//      layer, delta = 0.08 m, spans three cells); the column to 0 N. The last fields and
//      surfaces files show the mesh where the body left it (centres of their points'
//      bounds at the body's x to 1e-12 m; measured: equal to the printed digits).
//  (b) Yaw only, a body-axes force of 0.02 N along y at 0.5 m ahead of the CG (a yaw moment
//      of 0.01 N m) and an earth-axes tow of 0.01 N along x at the CG: their columns are the
//      analytic wrenches in body axes at the row's yaw (the tow turns against the body), to
//      round-off, and the body turns by less than the rigid body alone would (1.432 deg)
//      and more than 90 % of that (the viscous torque; measured 1.3638 deg).
//  (c) The same yawing cylinder with its translations in earth axes, earth x fixed and earth
//      y free under an earth-axes push of 0.01 N (and the thruster's 0.02 N): earth x stays
//      0 while it yaws (in body axes a fixed surge would drag x along with the turning
//      sway), and y moves by less than F t^2 / (2 (m + rho V)) with F = 0.03 N and more than
//      80 % of it (the history force; measured 98.3 %).
TEST(Bodies, SpringDamperAndPointForcesFromTheDeck) {
    const double m = 0.785398, rhoV = 0.0785398, k = 8.52, c = 0.05, u0 = 0.05;
    {
        const LoadedRun run =
            runLoaded("spring",
                      "    velocity: [0.05, 0, 0]\n"
                      "    dof: {sway: fixed, heave: fixed, roll: fixed, pitch: fixed, yaw: "
                      "fixed}\n"
                      "    loads:\n"
                      "      - {type: spring_damper, name: mooring, stiffness: [8.52, 0, 0, "
                      "0, 0, 0], damping: [0.05, 0, 0, 0, 0, 0]}\n",
                      "4");
        const auto& t = run.motion;
        const auto it = t.column("time"), ix = t.column("x"), iu = t.column("u"),
                   iX = t.column("X_mooring"), iN = t.column("N_mooring");
        ASSERT_EQ(t.rows.size(), 80u);
        // the outputs show the moved mesh: the last surface and field files are the
        // cylinder and the domain where the body left them
        const double xEnd = t.rows.back()[ix];
        const auto wall = pointBounds(run.results / "surfaces_1.vtp");
        const auto domain = pointBounds(run.results / "fields_1.vtu");
        std::printf("moved outputs: wall centre x %.3e m, domain centre x %.3e m, body x %.3e m\n",
                    0.5 * (wall[0] + wall[1]), 0.5 * (domain[0] + domain[1]), xEnd);
        EXPECT_GT(std::abs(xEnd), 1e-3);
        EXPECT_NEAR(0.5 * (wall[0] + wall[1]), xEnd, 1e-12);
        EXPECT_NEAR(0.5 * (domain[0] + domain[1]), xEnd, 1e-12);
        double worst = 0;
        std::vector<double> crossings; // downward zero crossings of x - x0, interpolated
        double xPrev = 0, tPrev = 0;
        for (const auto& row : t.rows) {
            const double X = -k * row[ix] - c * row[iu];
            worst = std::max({worst, std::abs(row[iX] - X), std::abs(row[iN])});
            if (xPrev > 0 && row[ix] <= 0)
                crossings.push_back(tPrev + (row[it] - tPrev) * xPrev / (xPrev - row[ix]));
            xPrev = row[ix];
            tPrev = row[it];
        }
        ASSERT_EQ(crossings.size(), 2u);
        const double T = crossings[1] - crossings[0];
        const double piBeta = M_PI * 1.0 / (0.01 * T); // D = 1 m, nu = 0.01 m^2/s
        const double Ca = 1 + 4 / std::sqrt(piBeta) + std::pow(piBeta, -1.5);
        const double T0 = 2 * M_PI * std::sqrt((m + Ca * rhoV) / k);
        std::printf("spring-mounted cylinder: period %.5f s, 2 pi sqrt((m + C_a rho V)/k) %.5f s "
                    "with the Stokes C_a %.4f (%+.2f %%), |X_mooring + k x + c u| <= %.2e N\n",
                    T, T0, Ca, 100 * (T / T0 - 1), worst);
        EXPECT_LT(worst, 1e-12 * k * u0);
        EXPECT_NEAR(T, T0, 0.015 * T0);
    }
    {
        const auto t =
            runLoaded("forces",
                      "    dof: {surge: fixed, sway: fixed, heave: fixed, roll: fixed, pitch: "
                      "fixed}\n"
                      "    loads:\n"
                      "      - {type: point_force, name: thruster, force: [0, 0.02, 0], point: "
                      "[0.5, 0, 0.05]}\n"
                      "      - {type: point_force, name: tow, force: [0.01, 0, 0], frame: "
                      "earth}\n",
                      "0.5")
                .motion;
        ASSERT_EQ(t.rows.size(), 10u);
        double worst = 0;
        for (const auto& row : t.rows) {
            const double psi = row[t.column("yaw")] * M_PI / 180;
            const double thruster[6] = {0, 0.02, 0, 0, 0, 0.01};
            const double tow[6] = {0.01 * std::cos(psi), -0.01 * std::sin(psi), 0, 0, 0, 0};
            int i = 0;
            for (const char* q : {"X", "Y", "Z", "K", "M", "N"}) {
                worst = std::max(
                    worst, std::abs(row[t.column(std::string(q) + "_thruster")] - thruster[i]));
                worst = std::max(worst, std::abs(row[t.column(std::string(q) + "_tow")] - tow[i]));
                ++i;
            }
        }
        const double yaw = t.rows.back()[t.column("yaw")];
        std::printf("point forces on a yawing cylinder: yaw %.4f deg after 0.5 s, columns within "
                    "%.2e of the analytic wrenches\n",
                    yaw, worst);
        EXPECT_LT(worst, 1e-15);
        // the rigid body alone: N t^2 / (2 Izz) = 1.432 deg; the fluid's viscous torque less
        EXPECT_LT(yaw, 0.01 * 0.25 / (2 * 0.05) * 180 / M_PI);
        EXPECT_GT(yaw, 0.9 * 0.01 * 0.25 / (2 * 0.05) * 180 / M_PI);
    }
    {
        const auto t = runLoaded("earth_axes",
                                 "    dof: {surge: fixed, heave: fixed, roll: fixed, pitch: "
                                 "fixed, translation_frame: earth}\n"
                                 "    loads:\n"
                                 "      - {type: point_force, name: thruster, force: [0, 0.02, 0], "
                                 "point: [0.5, 0, 0.05]}\n"
                                 "      - {type: point_force, name: push, force: [0, 0.01, 0], "
                                 "frame: earth}\n",
                                 "0.5")
                           .motion;
        ASSERT_EQ(t.rows.size(), 10u);
        double xMax = 0;
        for (const auto& row : t.rows) xMax = std::max(xMax, std::abs(row[t.column("x")]));
        const auto& last = t.rows.back();
        const double y = last[t.column("y")], yaw = last[t.column("yaw")];
        // F t^2 / (2 (m + m_a)), F the push and the thruster's 0.02 N (it turns by 1.4 deg)
        const double yRigid = 0.03 * 0.25 / (2 * (m + rhoV));
        std::printf("earth axes: earth x held to %.2e m while yawing to %.3f deg; y %.4e m "
                    "(F t^2 / (2 (m + rho V)) %.4e m)\n",
                    xMax, yaw, y, yRigid);
        EXPECT_LT(xMax, 1e-12);
        EXPECT_GT(yaw, 1.0);
        EXPECT_LT(y, yRigid);
        EXPECT_GT(y, 0.8 * yRigid);
    }
}

// An actuator disk rides on its body: the sphere of the neutral test (no gravity) yawing in
// a prescribed sinusoid (30 deg, 1 Hz), a disk behind it (thrust 10 N, torque 1 N m). The
// disk's reaction on the body, in body axes, must stay the thrust along the body's x and
// the torque about it, whatever the yaw (the disk's centre, axis and cell forces turn with
// the mesh), to round-off; and the body must have turned.
TEST(Bodies, ActuatorDiskRidesOnItsBody) {
    std::string deck = kSphere;
    deck = replaceFirst(deck, "  free_surface_z: 20\n", "  gravity: [0, 0, 0]\n");
    deck = replaceFirst(deck, "  farfield: {type: hydrostatic}",
                        "  farfield: {type: velocity_inlet, velocity: [0, 0, 0]}");
    deck = replaceFirst(deck, "time: {step: 0.01, end: 1.0}", "time: {step: 0.01, end: 0.2}");
    deck = replaceFirst(
        deck, "    inertia:",
        "    dof: {surge: fixed, sway: fixed, heave: fixed, roll: fixed, pitch: fixed, "
        "yaw: prescribed}\n    prescribed: {yaw: {amplitude: 30, frequency: 1}}\n    inertia:");
    deck += R"(sources:
  - type: actuator_disk
    name: disk
    centre: [1.15, 0, 0]
    direction: [1, 0, 0]
    tip_radius: 0.3
    thickness: 0.1
    loading: uniform
    mode: thrust
    thrust: 10
    torque: 1
)";
    const fs::path file = writeDeck("disk", deck);
    const auto r = runFreerun("run " + file.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto m = freerun::io::readCsv(file.parent_path() / "results" / "motion.csv");
    ASSERT_EQ(m.rows.size(), 20u);
    double worst = 0, yaw = 0;
    for (const auto& row : m.rows) {
        const double X = row[m.column("X_propulsor")], Y = row[m.column("Y_propulsor")],
                     Z = row[m.column("Z_propulsor")], K = row[m.column("K_propulsor")];
        worst = std::max({worst, std::abs(X - 10) / 10, std::abs(Y) / 10, std::abs(Z) / 10,
                          std::abs(std::abs(K) - 1)});
        yaw = std::max(yaw, std::abs(row[m.column("yaw")]));
    }
    std::printf("disk on a yawing body: largest yaw %.2f deg; propulsor wrench in body axes off "
                "(10 N, 0, 0; |K| = 1 N m) by at most %.2e (relative)\n",
                yaw, worst);
    EXPECT_GT(yaw, 20);
    EXPECT_LT(worst, 1e-10);
}

// A PID controller on the body's x drives the thrust of its disk (seed 004 sub-project 5 in
// small): the sphere in a fluid of density 1 (m = rho V, added mass 0.5 rho V), free in surge
// only, to move 0.2 m and stop (kp = 1 N/m, kd = 1.5 N s/m: omega_n ~ 1.1 rad/s, damping
// ~ 0.8 with the added mass). Every step the disk's reaction on the body equals the thrust
// the controller demanded; the body gets there (|x - x_set| < 10 % of the move after 6 s)
// without overshooting by more than 20 %; 10 + 10 steps restart bit-identically (the PID's
// integral and memory are in the checkpoint).
TEST(Bodies, PidOnPositionDrivesTheDisk) {
    std::string deck = kSphere;
    deck =
        replaceFirst(deck, "  density: 1000\n  kinematic_viscosity: 1e-6\n  free_surface_z: 20\n",
                     "  density: 1\n  kinematic_viscosity: 0.01\n  gravity: [0, 0, 0]\n");
    deck = replaceFirst(deck, "  farfield: {type: hydrostatic}",
                        "  farfield: {type: velocity_inlet, velocity: [0, 0, 0]}");
    deck = replaceFirst(deck, "time: {step: 0.01, end: 1.0}", "time: {step: 0.05, end: 6.0}");
    deck = replaceFirst(deck, "    mass: 523.6", "    mass: 0.5236");
    deck =
        replaceFirst(deck, "    inertia: [52.36, 52.36, 52.36, 0, 0, 0]",
                     "    inertia: [0.05, 0.05, 0.05, 0, 0, 0]\n"
                     "    dof: {sway: fixed, heave: fixed, roll: fixed, pitch: fixed, yaw: fixed}");
    deck += R"(sources:
  - {type: actuator_disk, name: disk, centre: [1.15, 0, 0], direction: [1, 0, 0],
     tip_radius: 0.3, thickness: 0.1, loading: uniform, mode: thrust, thrust: 0}
controllers:
  - {name: surge, quantity: x, setpoint: 0.7, kp: 1, kd: 1.5, output_min: -1, output_max: 1,
     propulsors: [disk]}
)";
    const fs::path file = writeDeck("pid", deck);
    const fs::path dir = file.parent_path();
    auto r = runFreerun("run " + file.string() + " --threads 1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto m = freerun::io::readCsv(dir / "results" / "motion.csv");
    double mismatch = 0, xmax = 0;
    for (const auto& row : m.rows) {
        mismatch = std::max(mismatch,
                            std::abs(row[m.column("X_propulsor")] - row[m.column("surge_thrust")]));
        xmax = std::max(xmax, row[m.column("x")]);
    }
    const double x = m.rows.back()[m.column("x")];
    const double overshoot = (xmax - 0.7) / 0.2;
    std::printf("PID surge: x(6 s) = %.4f m (set 0.7 m, from 0.5 m), overshoot %.1f %%; disk "
                "reaction vs demanded thrust: max |diff| %.2e N\n",
                x, 100 * overshoot, mismatch);
    EXPECT_LT(mismatch, 1e-9);
    EXPECT_LT(std::abs(x - 0.7), 0.1 * 0.2);
    EXPECT_LT(overshoot, 0.2);

    // restart: 10 steps, against 5, a restart and 5 more
    const std::string base = "run " + file.string() + " --threads 1 --set time.end=0.5";
    r = runFreerun(base + " --set output.directory=" + (dir / "full").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runFreerun(base + " --set time.end=0.25 --set output.directory=" + (dir / "part").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runFreerun(base + " --set output.directory=" + (dir / "part").string() + " --restart " +
                   (dir / "part" / "checkpoint.h5").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(slurp(dir / "full" / "motion.csv"), slurp(dir / "part" / "motion.csv"));
}

// A time step the coupling cannot converge (a light cylinder, m / (rho V) = 0.1, with one
// outer iteration a step): exit 3, the message names the body, its residual and its state.
TEST(Bodies, UnconvergedCouplingExits3WithTheBodyState) {
    std::string deck = replaceFirst(kCoasting, "  outer_correctors: 20", "  outer_correctors: 1");
    deck = replaceFirst(deck, "    mass: 0.0785", "    mass: 0.00785");
    const fs::path file = writeDeck("unconverged", deck);
    const auto r = runFreerun("run " + file.string());
    EXPECT_EQ(r.exitCode, 3) << r.output;
    for (const char* f : {"coupling of body 'cylinder' did not converge", "residual", "velocity ("})
        EXPECT_NE(r.output.find(f), std::string::npos) << f << " in:\n" << r.output;
    const auto s = readJson(file.parent_path() / "results" / "summary.json");
    EXPECT_EQ(s.at("status").get<std::string>(), "diverged");
}

// A towed body (every DOF fixed or prescribed) moves the same whatever its loads, so its
// steps have no coupling to converge: the coasting cylinder towed at 0.1 m/s with one outer
// iteration a step must run (it stopped at step 1, "the coupling did not converge", before
// BodyCoupling knew), move exactly as prescribed and report the fluid's drag unrelaxed.
TEST(Bodies, TowedBodyNeedsNoCouplingIterations) {
    std::string deck = kCoasting;
    deck = replaceFirst(deck, "  outer_correctors: 20\n  outer_tolerance: 1e-9\n",
                        "  outer_correctors: 1\n");
    deck = replaceFirst(deck, "    dof: {heave: fixed, roll: fixed, pitch: fixed}\n",
                        "    dof: {surge: prescribed, sway: fixed, heave: fixed, roll: fixed, "
                        "pitch: fixed, yaw: fixed}\n"
                        "    prescribed: {surge: {table: towing.csv}}\n");
    const fs::path file = writeDeck("towed", deck);
    writeFile(file.parent_path() / "towing.csv", "time,velocity\n0,0.1\n1,0.1\n");
    const auto r = runFreerun("run " + file.string() + " --threads 1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto m = freerun::io::readCsv(file.parent_path() / "results" / "motion.csv");
    ASSERT_EQ(m.rows.size(), 10u);
    double dx = 0;
    for (const auto& row : m.rows) {
        dx = std::max(dx, std::abs(row[m.column("x")] - 0.1 * row[m.column("time")]));
        EXPECT_EQ(row[m.column("coupling_residual")], 0);
    }
    std::printf("towed cylinder: x off 0.1 t by at most %.2e m; X_fluid %.4e N at t = 0.5 s\n", dx,
                m.rows.back()[m.column("X_fluid")]);
    EXPECT_LT(dx, 1e-14);
    // the drag, against the motion (once the impulsive start's pressure pulse has passed)
    EXPECT_LT(m.rows.back()[m.column("X_fluid")], 0);
}

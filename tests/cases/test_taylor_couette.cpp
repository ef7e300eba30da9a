// Taylor-Couette flow (cases/taylor-couette; issue 15): the inner cylinder (r1 = 1 m) turning
// at omega = 1 rad/s inside the outer one (r2 = 2 m) at rest, laminar (nu = 0.1 m^2/s), with
// the inner cylinder as a rotating wall, with the inner half of the gap (r < 1.5 m) in an MRF
// zone turning with it, and in a rotating frame. Each must match the exact
// u_theta = A r + B / r (A = -1/3 1/s, B = 4/3 m^2/s) with observed order >= 1.8 on three
// grids, the others to within the discretisation error, and the exact torque on each
// cylinder, 4 pi rho nu B per unit length, within 0.5 %.
#include "CaseTestSupport.hpp"

#include "mesh/generators/Annulus.hpp"
#include "solver/io/Checkpoint.hpp"

#include <gtest/gtest.h>

#include <numbers>

using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

constexpr double A = -1.0 / 3, B = 4.0 / 3;
// on the 0.1 m span, N m
const double exactTorque = 4 * std::numbers::pi * 1.0 * 0.1 * B * 0.1;

struct Solution {
    double error = 0;                        ///< volume-weighted L2 of u_theta - exact, m/s
    std::vector<double> uTheta;              ///< per cell
    double innerTorque = 0, outerTorque = 0; ///< z moments on the cylinders, N m
};

// The cell values (the checkpoint's, in the mesh's own cell order) against the exact
// u_theta at the cell centres, on the annulus the deck builds. (The line probes reconstruct
// from the nearest cell with its gradient, which adds an error of its own.)
// `frameOmega`: the deck solves in a frame turning at that rate (rad/s) about z, its U the
// velocity relative to it, u_theta = u_theta,r + Omega r.
Solution solve(const std::string& deck, int around, int radial, double frameOmega) {
    const std::string name = fs::path(deck).stem().string() + "-" + std::to_string(radial);
    const fs::path dir = scratch("taylor-couette/" + name);
    const auto r = runFreerun("run " + std::string(FREERUN_SOURCE_DIR) + "/cases/taylor-couette/" +
                              deck + " --set mesh.cells_around=" + std::to_string(around) +
                              " --set mesh.cells_radial=" + std::to_string(radial) +
                              " --set output.directory=" + dir.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto s = readJson(dir / "summary.json");
    EXPECT_EQ(s.at("status").get<std::string>(), "converged");
    Solution out;
    out.innerTorque = s.at("forces").at("inner").at("moment").at(2).get<double>();
    out.outerTorque = s.at("forces").at("outer").at("moment").at(2).get<double>();
    freerun::mesh::AnnulusSpec spec;
    spec.cellsAround = around;
    spec.cellsRadial = radial;
    const freerun::mesh::Mesh m = freerun::mesh::makeAnnulus(spec);
    const freerun::io::CheckpointData data = freerun::io::readCheckpoint(dir / "checkpoint.h5");
    const auto& U = data.arrays.at("U_cells").values;
    EXPECT_EQ(U.size(), 3 * static_cast<std::size_t>(m.nCells));
    double sum = 0, volume = 0;
    for (freerun::mesh::Label c = 0; c < m.nCells; ++c) {
        const double x = m.C[c].x(), y = m.C[c].y(), rr = std::hypot(x, y);
        const double ut = (-y * U[3 * c] + x * U[3 * c + 1]) / rr + frameOmega * rr;
        out.uTheta.push_back(ut);
        sum += m.V[c] * std::pow(ut - (A * rr + B / rr), 2);
        volume += m.V[c];
    }
    out.error = std::sqrt(sum / volume);
    return out;
}

// 32 x 8 to 128 x 32: the orders are 2.00 from the coarsest pair on (a 256 x 64 grid, which
// the test ran before, took 1870 iterations and 90 % of its time to give 2.00 again)
std::array<Solution, 3> threeGrids(const std::string& deck, double frameOmega = 0) {
    return {solve(deck, 32, 8, frameOmega), solve(deck, 64, 16, frameOmega),
            solve(deck, 128, 32, frameOmega)};
}

void expectConverges(const std::string& what, const std::array<Solution, 3>& g) {
    const double p1 = std::log2(g[0].error / g[1].error), p2 = std::log2(g[1].error / g[2].error);
    std::printf("%s: L2 |u_theta - exact| %.3e, %.3e, %.3e m/s (orders %.2f, %.2f); torque "
                "inner %.6f, outer %.6f N m on the finest grid against %.6f (%+.3f %%, %+.3f %%)\n",
                what.c_str(), g[0].error, g[1].error, g[2].error, p1, p2, g[2].innerTorque,
                g[2].outerTorque, exactTorque, 100 * (-g[2].innerTorque / exactTorque - 1),
                100 * (g[2].outerTorque / exactTorque - 1));
    EXPECT_GE(p1, 1.8);
    EXPECT_GE(p2, 1.8);
    // the fluid holds the inner cylinder back (-z) and drags the outer one along (+z)
    EXPECT_NEAR(-g[2].innerTorque, exactTorque, 0.005 * exactTorque);
    EXPECT_NEAR(g[2].outerTorque, exactTorque, 0.005 * exactTorque);
}

void expectSameFlow(const std::string& what, const std::array<Solution, 3>& a,
                    const std::array<Solution, 3>& b) {
    for (std::size_t k = 0; k < 3; ++k) {
        double d = 0;
        for (std::size_t i = 0; i < a[k].uTheta.size(); ++i)
            d = std::max(d, std::abs(a[k].uTheta[i] - b[k].uTheta[i]));
        std::printf("grid %zu: max |u_theta(wall) - u_theta(%s)| = %.2e m/s (discretisation "
                    "error, L2, %.2e)\n",
                    k, what.c_str(), d, a[k].error);
        EXPECT_LT(d, 0.1 * a[k].error);
    }
}

} // namespace

// The rotating wall, the MRF zone, and the whole gap in the frame turning with the inner
// cylinder (relative velocity with Coriolis and centrifugal forces, the outer wall at rest in
// the earth frame): each converges to the exact flow, and they agree far inside the
// discretisation error.
TEST(TaylorCouette, RotatingWallMrfZoneAndRotatingFrameMatchTheExactFlow) {
    const auto wall = threeGrids("case.yaml");
    const auto mrf = threeGrids("case-mrf.yaml");
    const auto frame = threeGrids("case-frame.yaml", 1.0);
    expectConverges("rotating wall", wall);
    expectConverges("MRF zone r < 1.5", mrf);
    expectConverges("rotating frame", frame);
    expectSameFlow("MRF", wall, mrf);
    expectSameFlow("frame", wall, frame);
}

namespace {

// one run of a deck of cases/taylor-couette with extra options, its output folder
fs::path runTc(const std::string& deck, const std::string& name, const std::string& options) {
    const fs::path dir = scratch("taylor-couette/" + name);
    const auto r = runFreerun("run " + std::string(FREERUN_SOURCE_DIR) + "/cases/taylor-couette/" +
                              deck + " " + options + " --set output.directory=" + dir.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return dir;
}

std::vector<double> innerTorqueHistory(const fs::path& dir) {
    const auto t = freerun::io::readCsv(dir / "forces.csv");
    std::vector<double> m;
    for (const auto& row : t.rows) m.push_back(row[t.column("inner_Mz")]);
    return m;
}

double innerTorque(const fs::path& dir) {
    return readJson(dir / "summary.json").at("forces").at("inner").at("moment").at(2).get<double>();
}

} // namespace

// The MRF zone in a transient run (the spin-up from rest, impulsive, PIMPLE BDF2) follows the
// rotating wall's torque history step by step, and with SST (Re = omega r1 (r2 - r1) / nu =
// 1e4) gives the rotating wall's torque.
TEST(TaylorCouette, MrfZoneFollowsTheRotatingWallInTransientAndSstRuns) {
    const std::string grid = "--set mesh.cells_around=64 --set mesh.cells_radial=16 ";
    const std::string transient = grid + "--set solver.algorithm=pimple --set \"time={step: "
                                         "0.25, end: 20}\" --set solver.outer_correctors=3";
    const auto wall = innerTorqueHistory(runTc("case.yaml", "transient-wall", transient));
    const auto mrf = innerTorqueHistory(runTc("case-mrf.yaml", "transient-mrf", transient));
    ASSERT_EQ(wall.size(), 80u);
    ASSERT_EQ(mrf.size(), wall.size());
    double d = 0;
    for (std::size_t i = 0; i < wall.size(); ++i) d = std::max(d, std::abs(wall[i] - mrf[i]));
    const double steady = innerTorque(runTc("case.yaml", "steady-wall-64", grid));
    std::printf("spin-up: torque at 0.25 s %.5f (wall) %.5f (MRF) N m; max difference over 80 "
                "steps %.2e N m; at 20 s %.7f, %.7f against the steady %.7f\n",
                wall.front(), mrf.front(), d, wall.back(), mrf.back(), steady);
    // the impulsive start differs most (the first steps resolve the wall layer differently:
    // the zone's walls take their velocity at the first outer iteration); by 20 s (twenty
    // viscous times nu / (r2 - r1)^2) both are the steady torque
    EXPECT_LT(d, 3e-3 * std::abs(steady));
    EXPECT_NEAR(wall.back(), steady, 1e-5 * std::abs(steady));
    EXPECT_NEAR(mrf.back(), steady, 1e-5 * std::abs(steady));

    const std::string sst = "--set mesh.cells_around=64 --set mesh.cells_radial=32 --set "
                            "fluid.kinematic_viscosity=1e-4 --set \"turbulence={model: sst, "
                            "freestream: {speed: 1}}\" --set solver.tolerance=1e-8 --set "
                            "solver.relaxation.turbulence=0.7";
    const double tWall = innerTorque(runTc("case.yaml", "sst-wall", sst));
    const double tMrf = innerTorque(runTc("case-mrf.yaml", "sst-mrf", sst));
    std::printf("SST, Re 1e4: inner torque %.7f (wall), %.7f (MRF) N m (%+.2e)\n", tWall, tMrf,
                tMrf / tWall - 1);
    EXPECT_LT(tWall, 0);
    EXPECT_NEAR(tMrf, tWall, 1e-3 * std::abs(tWall));
}

namespace {

std::vector<double> checkpointU(const fs::path& dir) {
    return freerun::io::readCheckpoint(dir / "checkpoint.h5").arrays.at("U_cells").values;
}

double outerTorque(const fs::path& dir) {
    return readJson(dir / "summary.json").at("forces").at("outer").at("moment").at(2).get<double>();
}

} // namespace

// Several zones at once: the MRF zone r < 1.5 split into a core r < 1.25 and a band
// 1.25 < r < 1.5, both turning at 1 rad/s (the band's given in rpm), is the same zone: the
// faces between the two are inside a frame turning at the same rate on both sides, so the
// discrete equations are the same and so is the solution, to round-off.
TEST(TaylorCouette, TwoZonesTurningTogetherAreOneZone) {
    const std::string grid = "--set mesh.cells_around=64 --set mesh.cells_radial=16";
    const fs::path one = runTc("case-mrf.yaml", "one-zone", grid);
    const fs::path two = runTc(
        "case-mrf.yaml", "two-zones",
        grid + " --set \"cell_sets=[{type: cylinder, name: core, centre: [0, 0, 0.05], axis: [0, "
               "0, 1], outer_radius: 1.25, length: 1}, {type: cylinder, name: band, centre: [0, 0, "
               "0.05], axis: [0, 0, 1], inner_radius: 1.25, outer_radius: 1.5, length: 1}]\" --set "
               "\"rotating_zones=[{name: core, cell_set: core, origin: [0, 0, 0], axis: [0, 0, 1], "
               "omega: 1}, {name: band, cell_set: band, origin: [0, 0, 0], axis: [0, 0, 1], rpm: "
               "9.549296585513721}]\"");
    const auto u1 = checkpointU(one), u2 = checkpointU(two);
    ASSERT_EQ(u1.size(), u2.size());
    double d = 0, scale = 0;
    for (std::size_t i = 0; i < u1.size(); ++i) {
        d = std::max(d, std::abs(u1[i] - u2[i]));
        scale = std::max(scale, std::abs(u1[i]));
    }
    const auto p = freerun::io::readCsv(two / "propulsors.csv");
    std::printf("two zones against one: max |dU| %.2e m/s (max |U| %.3f); inner torque %.9f, "
                "%.9f N m\n",
                d, scale, innerTorque(one), innerTorque(two));
    EXPECT_LT(d, 1e-12 * scale);
    EXPECT_NEAR(innerTorque(two), innerTorque(one), 1e-12);
    EXPECT_NEAR(p.rows.back()[p.column("band_omega")], 1.0, 1e-12);
    // the zone that holds the inner wall reports its torque as a force group of its own name
    EXPECT_EQ(
        readJson(two / "summary.json").at("forces").at("core").at("moment").at(2).get<double>(),
        innerTorque(two));
}

// MRF with Spalart-Allmaras (Re 1e4, 64 x 32): the zone converges (with U relaxation 0.7: at
// 0.9 the explicit Coriolis force of the zone stalls the SA iterations near residual 0.1) to
// the rotating wall's flow within the discretisation error of this grid. That error is large
// at the inner wall: the first cell's u_theta drops by a third to the next cell, the linear
// face values of the curved cells then miss the profile by a few per cent, and the zone's
// Coriolis force at the cell centre and the wall case's convective turning weigh that error
// differently (docs/rotating-frames.md, "Turbulent flow on coarse curved wall layers":
// measured 5.9 % on the inner torque, 1.7 % on the outer; SST 3e-4 on the same grid, laminar
// 2.5e-8).
TEST(TaylorCouette, MrfZoneWithSpalartAllmarasGivesTheRotatingWallFlow) {
    const std::string sa = "--set mesh.cells_around=64 --set mesh.cells_radial=32 --set "
                           "fluid.kinematic_viscosity=1e-4 --set turbulence.model=spalart_allmaras "
                           "--set solver.tolerance=1e-8 --set solver.max_iterations=8000 --set "
                           "solver.relaxation.U=0.7 --set solver.relaxation.turbulence=0.5";
    const fs::path wall = runTc("case.yaml", "sa-wall", sa);
    const fs::path mrf = runTc("case-mrf.yaml", "sa-mrf", sa);
    for (const auto& d : {wall, mrf})
        EXPECT_EQ(readJson(d / "summary.json").at("status").get<std::string>(), "converged");
    std::printf("SA, Re 1e4: inner torque %.7f (wall), %.7f (MRF) N m (%+.2e); outer %.7f, "
                "%.7f (%+.2e)\n",
                innerTorque(wall), innerTorque(mrf), innerTorque(mrf) / innerTorque(wall) - 1,
                outerTorque(wall), outerTorque(mrf), outerTorque(mrf) / outerTorque(wall) - 1);
    EXPECT_LT(innerTorque(wall), 0);
    EXPECT_NEAR(innerTorque(mrf), innerTorque(wall), 0.08 * std::abs(innerTorque(wall)));
    EXPECT_NEAR(outerTorque(mrf), outerTorque(wall), 0.03 * outerTorque(wall));
}

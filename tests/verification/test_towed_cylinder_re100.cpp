// ctest-labels: slow
// Galilean invariance of the moving-mesh (ALE) flow (issue 14): the laminar cylinder of
// cases/cylinder-re100 (Re 100, D = 1 m, its 128 x 96 O-grid, BDF2, dt 0.025 s, 150 s) run
// twice with `freerun run`, once as the case stands (fixed in a 1 m/s stream) and once towed
// at 1 m/s through still fluid: the deck gets a body on the cylinder patch whose surge is
// prescribed at -1 m/s from t = 0 (a table) and whose other DOFs are fixed, so the whole mesh
// translates with it (flow::MovingMesh through coupling::BodyCoupling, which gives a body
// without a free DOF no coupling to converge: the case's one outer iteration a step), and
// the inlet gives the fluid at rest. The shedding is triggered the same way in both frames: the
// case's initial field (1, 0.2, 0) m/s becomes (0, 0.2, 0) m/s, the same cross-flow relative to the
// cylinder. Both runs record the force on the cylinder at the same times (frame-invariant:
// the shear of the velocity relative to the wall, the pressure up to a constant the closed
// wall does not feel), analysed alike over whole lift periods after t = 70 s (the case's
// window; postproc/Oscillation, as `freerun shedding`).
// Required: St and mean Cd of the two runs within 0.5 % of each other (the issue), and,
// since the two frames solve the same equations and differ only by what the linear solvers
// leave (test_towed_cylinder: at most 6.4e-5 of the drag after the start), St, mean Cd and
// the lift amplitude within 1e-4; each run shedding as the case does (README: St 0.16517,
// mean Cd 1.3445): St in 0.16..0.17, mean Cd in 1.3..1.4; the same sampling times; the body
// at x = -150 m at the end (the mesh did move).
// Measured (12 lift periods, t = 72.26..144.91 s fixed, 72.25..144.90 s towed: the towed
// shedding runs 0.01 s ahead, from the first steps' difference): St 0.16517 both (relative
// difference 2.4e-7), mean Cd 1.34452 both (2.8e-7), Cl amplitude 0.32389 (1.1e-6), Cd
// amplitude 0.00907 (4.7e-6), the fixed run the case's README numbers; the body at x =
// -150.000000000001 m. Run time on one core: 10.7 min (fixed 291 s, towed 348 s: the mesh
// motion's geometry costs 20 %), 17.9 min when the machine was shared with other jobs.

#include "../cases/CaseTestSupport.hpp"

#include "postproc/Oscillation.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace freerun;
using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

struct RunResult {
    fs::path dir;
    double seconds = 0;
};

RunResult run(const std::string& deck, const fs::path& dir) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r =
        runFreerun("run " + deck + " --threads 1 --set output.directory=" + dir.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return {dir, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

// The case's deck seen from the cylinder: fluid at rest, the cylinder towed at -1 m/s.
std::string towedDeck(const fs::path& dir) {
    std::string deck = slurp(caseDeck("cylinder-re100"));
    deck = replaceFirst(deck, "U: [1, 0.2, 0]", "U: [0, 0.2, 0]");
    deck = replaceFirst(deck, "inlet: {type: velocity_inlet, velocity: [1, 0, 0]}",
                        "inlet: {type: velocity_inlet, velocity: [0, 0, 0]}");
    deck += R"(bodies:
  - name: cylinder
    patches: [cylinder]
    mass: 1
    centre_of_gravity: [0, 0, 0.05]
    inertia: [1, 1, 1, 0, 0, 0]
    velocity: [-1, 0, 0]
    dof: {surge: prescribed, sway: fixed, heave: fixed, roll: fixed, pitch: fixed, yaw: fixed}
    prescribed: {surge: {table: towing.csv}}
)";
    writeFile(dir / "towing.csv", "time,velocity\n0,-1\n1,-1\n"); // held beyond its ends
    writeFile(dir / "case.yaml", deck);
    return (dir / "case.yaml").string();
}

double relative(double a, double b) {
    return std::abs(a - b) / std::abs(b);
}

} // namespace

TEST(TowedCylinderRe100, SheddingIsTheFixedCylindersInAStream) {
    const fs::path root = scratch("towed-cylinder-re100");
    const RunResult fixed = run(caseDeck("cylinder-re100"), root / "fixed");
    const RunResult towed = run(towedDeck(root), root / "towed");

    // the same sampling times, and the body where the towing puts it
    const io::CsvTable ff = io::readCsv(fixed.dir / "forces.csv");
    const io::CsvTable ft = io::readCsv(towed.dir / "forces.csv");
    ASSERT_EQ(ff.rows.size(), ft.rows.size());
    double dt = 0;
    for (std::size_t i = 0; i < ff.rows.size(); ++i)
        dt = std::max(dt, std::abs(ff.rows[i][ff.column("time")] - ft.rows[i][ft.column("time")]));
    EXPECT_LT(dt, 1e-9);
    const io::CsvTable motion = io::readCsv(towed.dir / "motion.csv");
    const double x = motion.rows.back()[motion.column("x")];
    EXPECT_NEAR(x, -150, 1e-9);

    const postproc::Shedding f = cylinderShedding(fixed.dir, 70),
                             t = cylinderShedding(towed.dir, 70);
    const auto print = [](const char* name, const postproc::Shedding& s, double seconds) {
        std::printf("Re 100 %s: St %.5f, mean Cd %.5f, Cl amplitude %.5f, Cd amplitude %.5f over "
                    "%d periods (t = %.2f..%.2f s); %.0f s\n",
                    name, s.strouhal, s.drag.mean, s.lift.amplitude, s.drag.amplitude,
                    s.lift.periods, s.lift.start, s.lift.end, seconds);
    };
    print("fixed", f, fixed.seconds);
    print("towed", t, towed.seconds);
    std::printf("towed against fixed: St %.2e, mean Cd %.2e, Cl amplitude %.2e, Cd amplitude "
                "%.2e (relative); body at x = %.12f m\n",
                relative(t.strouhal, f.strouhal), relative(t.drag.mean, f.drag.mean),
                relative(t.lift.amplitude, f.lift.amplitude),
                relative(t.drag.amplitude, f.drag.amplitude), x);
    EXPECT_LT(relative(t.strouhal, f.strouhal), 0.005);
    EXPECT_LT(relative(t.drag.mean, f.drag.mean), 0.005);
    EXPECT_LT(relative(t.strouhal, f.strouhal), 1e-4);
    EXPECT_LT(relative(t.drag.mean, f.drag.mean), 1e-4);
    EXPECT_LT(relative(t.lift.amplitude, f.lift.amplitude), 1e-4);
    for (const postproc::Shedding* s : {&f, &t}) {
        EXPECT_GT(s->strouhal, 0.16);
        EXPECT_LT(s->strouhal, 0.17);
        EXPECT_GT(s->drag.mean, 1.3);
        EXPECT_LT(s->drag.mean, 1.4);
    }
}

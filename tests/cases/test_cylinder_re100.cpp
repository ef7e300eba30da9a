// Laminar vortex shedding behind a circular cylinder at Re 100 (cases/cylinder-re100, issue
// 11), on a coarser O-grid than the case's (96 x 64 cells instead of 128 x 96) so that it
// fits the default test set:
//  * the shedding against the literature: St within 3 % of 0.164 (Williamson 1988's fit
//    St = -3.3265/Re + 0.1816 + 1.6e-4 Re gives 0.1643 at Re 100; Liu, Zheng & Sung 1998:
//    0.164) and the mean drag within 3 % of 1.35 (Liu, Zheng & Sung 1998: 1.350; Braza,
//    Chassaing & Ha Minh 1986: 1.364; Park, Kwon & Choi 1998: 1.33). Measured
//    (2026-12-18): St 0.1625 (-0.9 %), Cd 1.3320 (-1.3 %).
//  * stability at large Courant numbers: restarted from the developed shedding at t = 100 s
//    for 20 s with adaptive steps for max Co 1 (one outer corrector) and max Co 5 (three
//    outer correctors), the lift amplitude stays within 5 % of that at max Co 0.5, the
//    small-step limit (BDF2 is second order here: max Co 1 and 0.25 differed by 0.15 %, so
//    0.5 is within 0.05 % of the limit). Measured: +0.12 % at max Co 1, +1.69 % at max Co 5.
//    The adaptive step holds the largest Courant number within 5 % of its target after the
//    first steps (measured: 2.7 % at max Co 0.5, 3.4 % at 1, 2.9 % at 5).
// The full case and the comparison with pimpleFoam on the case's mesh are
// test_cylinder_re100_full (label slow).

#include "CaseTestSupport.hpp"

#include "postproc/Oscillation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace freerun;
using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

const std::string kMesh = " --set mesh.cells_around=96 --set mesh.cells_radial=64";

// The developed shedding at t = 100 s (checkpoint.h5 in the returned folder), run once.
const fs::path& developed() {
    static const fs::path dir = [] {
        const fs::path d = scratch("cylinder-re100/developed");
        const auto r = runFreerun("run " + caseDeck("cylinder-re100") + kMesh +
                                  " --set time.step=0.05 --set time.end=100"
                                  " --set time.write_interval=100 --set output.directory=" +
                                  d.string());
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return d;
    }();
    return dir;
}

struct Restart {
    postproc::Shedding shedding;
    double courantWorst = 0; ///< largest |Co_max / target - 1| after the first steps
    int steps = 0;
};

// 20 s (three periods) from the developed state with an adaptive step.
Restart restartAt(double maxCourant, int outer, const std::string& name) {
    const fs::path d = scratch("cylinder-re100/" + name);
    fs::copy_file(developed() / "checkpoint.h5", d / "start.h5");
    const auto r = runFreerun(
        "run " + caseDeck("cylinder-re100") + kMesh + " --set time.end=120" +
        " --set time.write_interval=120 --set time.max_courant=" + std::to_string(maxCourant) +
        " --set solver.outer_correctors=" + std::to_string(outer) +
        " --set output.directory=" + d.string() + " --restart " + (d / "start.h5").string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    Restart out;
    out.shedding = cylinderShedding(d, 100);
    // the Courant number of each step against the target, once the step has adapted from
    // the checkpoint's (10 steps), and before the last 20 steps: those are planned to land
    // on t = 120 s in equal steps, which keep their size while the Courant number of the
    // shedding wake changes (TimeControl.hpp)
    const io::CsvTable res = io::readCsv(d / "residuals.csv");
    const auto ico = res.column("Co_max");
    for (std::size_t i = 10; i + 20 < res.rows.size(); ++i)
        out.courantWorst = std::max(out.courantWorst, std::abs(res.rows[i][ico] / maxCourant - 1));
    out.steps = static_cast<int>(res.rows.size());
    return out;
}

} // namespace

TEST(CylinderRe100, SheddingAgainstTheLiterature) {
    const postproc::Shedding s = cylinderShedding(developed(), 60);
    std::printf("cylinder Re 100 on 96 x 64, dt 0.05 s: St %.4f (%+.2f %% from 0.164), mean Cd "
                "%.4f (%+.2f %% from 1.35), Cl amplitude %.4f over %d periods\n",
                s.strouhal, 100 * (s.strouhal / 0.164 - 1), s.drag.mean,
                100 * (s.drag.mean / 1.35 - 1), s.lift.amplitude, s.lift.periods);
    EXPECT_NEAR(s.strouhal, 0.164, 0.03 * 0.164);
    EXPECT_NEAR(s.drag.mean, 1.35, 0.03 * 1.35);
    EXPECT_NEAR(s.lift.mean, 0.0, 0.01); // the wake sheds symmetrically
}

TEST(CylinderRe100, StableAtLargeCourantNumbers) {
    const Restart ref = restartAt(0.5, 1, "co0.5");
    const Restart co1 = restartAt(1, 1, "co1");
    const Restart co5 = restartAt(5, 3, "co5-outer3");
    for (const auto& [name, r] : {std::pair<const char*, const Restart&>{"max Co 0.5", ref},
                                  {"max Co 1, 1 outer", co1},
                                  {"max Co 5, 3 outer", co5}})
        std::printf("%-18s %5d steps: St %.4f, Cl amplitude %.4f (%+.2f %%), mean Cd %.4f, "
                    "largest |Co/target - 1| %.3f\n",
                    name, r.steps, r.shedding.strouhal, r.shedding.lift.amplitude,
                    100 * (r.shedding.lift.amplitude / ref.shedding.lift.amplitude - 1),
                    r.shedding.drag.mean, r.courantWorst);
    for (const Restart* r : {&co1, &co5}) {
        EXPECT_NEAR(r->shedding.lift.amplitude, ref.shedding.lift.amplitude,
                    0.05 * ref.shedding.lift.amplitude);
        EXPECT_LT(r->courantWorst, 0.05);
    }
    EXPECT_LT(ref.courantWorst, 0.05);
}

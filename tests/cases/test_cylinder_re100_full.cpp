// ctest-labels: slow
// cases/cylinder-re100 as it stands (128 x 96 O-grid, dt 0.025 s, 150 s, about 6 min per
// run on one core) against the literature and against pimpleFoam on the same mesh, whose
// numbers are cases/cylinder-re100/openfoam-v1912.csv (measured by
// bench/openfoam-cylinder-re100/Allrun, 2026-12-18; analysis window t >= 70 s for both, by
// postproc/Oscillation, i.e. `freerun shedding`):
//  * like for like at the same step: BDF1 against Euler, and BDF2 started from the last
//    step's fields (schemes.time_predictor: previous, as pimpleFoam) against backward: St
//    and mean Cd within 1 %;
//  * the case's default, BDF2 with the extrapolated predictor: St within 3 % of 0.164 and
//    mean Cd within 3 % of 1.35 (sources in test_cylinder_re100.cpp), and St and mean Cd
//    within 1 % of pimpleFoam backward at half the step (0.0125 s), where pimpleFoam's
//    first-order lag of its explicit terms is half as large.

#include "CaseTestSupport.hpp"

#include "postproc/Oscillation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace freerun;
using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

postproc::Shedding runCase(const std::string& name, const std::string& options) {
    const fs::path d = scratch("cylinder-re100-full/" + name);
    const auto r = runFreerun("run " + caseDeck("cylinder-re100") + " " + options +
                              " --set output.directory=" + d.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return cylinderShedding(d, 70);
}

struct OpenFoam {
    double St, Cd, Cl;
};

// pimpleFoam's row of the given time-scheme order (1 Euler, 2 backward) and step.
OpenFoam openfoam(int order, double dt) {
    const io::CsvTable t = io::readCsv(fs::path(FREERUN_SOURCE_DIR) / "cases" / "cylinder-re100" /
                                       "openfoam-v1912.csv");
    for (const auto& row : t.rows)
        if (row[t.column("order")] == order && std::abs(row[t.column("dt")] - dt) < 1e-9)
            return {row[t.column("St")], row[t.column("Cd_mean")], row[t.column("Cl_amplitude")]};
    ADD_FAILURE() << "no pimpleFoam row of order " << order << " and dt " << dt;
    return {};
}

void compare(const char* what, const postproc::Shedding& s, const OpenFoam& o) {
    std::printf("%s: St %.5f (pimpleFoam %.5f, %+.2f %%), mean Cd %.5f (%.5f, %+.2f %%), Cl "
                "amplitude %.5f (%.5f, %+.2f %%), %d periods\n",
                what, s.strouhal, o.St, 100 * (s.strouhal / o.St - 1), s.drag.mean, o.Cd,
                100 * (s.drag.mean / o.Cd - 1), s.lift.amplitude, o.Cl,
                100 * (s.lift.amplitude / o.Cl - 1), s.lift.periods);
    EXPECT_NEAR(s.strouhal, o.St, 0.01 * o.St) << what;
    EXPECT_NEAR(s.drag.mean, o.Cd, 0.01 * o.Cd) << what;
}

} // namespace

TEST(CylinderRe100Full, LikeForLikeWithPimpleFoam) {
    compare("BDF1 vs Euler, dt 0.025 s", runCase("bdf1", "--set schemes.time=bdf1"),
            openfoam(1, 0.025));
    compare("BDF2 (previous predictor) vs backward, dt 0.025 s",
            runCase("bdf2-previous", "--set schemes.time_predictor=previous"), openfoam(2, 0.025));
}

TEST(CylinderRe100Full, DefaultAgainstTheLiteratureAndPimpleFoam) {
    const postproc::Shedding s = runCase("default", "");
    compare("BDF2 (extrapolated predictor), dt 0.025 s, vs backward at dt 0.0125 s", s,
            openfoam(2, 0.0125));
    EXPECT_NEAR(s.strouhal, 0.164, 0.03 * 0.164);
    EXPECT_NEAR(s.drag.mean, 1.35, 0.03 * 1.35);
}

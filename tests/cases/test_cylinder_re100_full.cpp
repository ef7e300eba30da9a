// ctest-labels: slow
// cases/cylinder-re100 as it stands (128 x 96 O-grid, dt 0.025 s, 150 s, about 6 min per
// run on one core): the shedding of BDF2 against the literature (St within 3 % of 0.164,
// mean Cd within 3 % of 1.35; sources in test_cylinder_re100.cpp), and BDF1 and BDF2
// against pimpleFoam's Euler and backward on the same mesh and step (St and mean Cd within
// 1 %). The OpenFOAM numbers are cases/cylinder-re100/openfoam-v1912.csv, measured by
// bench/openfoam-cylinder-re100/Allrun (2026-12-18); the analysis window is t >= 70 s for
// both, by postproc/Oscillation (`freerun shedding`).

#include "CaseTestSupport.hpp"

#include "postproc/Oscillation.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace freerun;
using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

postproc::Shedding runCase(const std::string& scheme) {
    const fs::path d = scratch("cylinder-re100-full/" + scheme);
    const auto r =
        runFreerun("run " + caseDeck("cylinder-re100") + " --set schemes.time=" + scheme +
                   " --set output.directory=" + d.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const io::CsvTable f = io::readCsv(d / "forces.csv");
    std::vector<double> t, cd, cl;
    for (const auto& row : f.rows) {
        t.push_back(row[f.column("time")]);
        cd.push_back(row[f.column("cylinder_Cx")]);
        cl.push_back(row[f.column("cylinder_Cy")]);
    }
    return postproc::analyseShedding(t, cl, cd, 70, 1.0, 1.0);
}

// St, mean Cd and the lift amplitude of pimpleFoam by the order of its time scheme (the
// file's column `order`: 1 Euler, 2 backward).
std::map<int, std::vector<double>> openfoam() {
    const io::CsvTable t = io::readCsv(fs::path(FREERUN_SOURCE_DIR) / "cases" / "cylinder-re100" /
                                       "openfoam-v1912.csv");
    std::map<int, std::vector<double>> m;
    for (const auto& row : t.rows)
        m[static_cast<int>(row[t.column("order")])] = {
            row[t.column("St")], row[t.column("Cd_mean")], row[t.column("Cl_amplitude")]};
    return m;
}

} // namespace

TEST(CylinderRe100Full, AgainstTheLiteratureAndPimpleFoam) {
    const auto of = openfoam();
    ASSERT_EQ(of.size(), 2u);
    for (const auto& [scheme, ddt] :
         {std::pair<std::string, std::string>{"bdf1", "Euler"}, {"bdf2", "backward"}}) {
        const postproc::Shedding s = runCase(scheme);
        const auto& o = of.at(scheme == "bdf1" ? 1 : 2);
        std::printf("%s: St %.5f (pimpleFoam %s %.5f, %+.2f %%), mean Cd %.5f (%.5f, %+.2f %%), "
                    "Cl amplitude %.5f (%.5f, %+.2f %%), %d periods\n",
                    scheme.c_str(), s.strouhal, ddt.c_str(), o[0], 100 * (s.strouhal / o[0] - 1),
                    s.drag.mean, o[1], 100 * (s.drag.mean / o[1] - 1), s.lift.amplitude, o[2],
                    100 * (s.lift.amplitude / o[2] - 1), s.lift.periods);
        EXPECT_NEAR(s.strouhal, o[0], 0.01 * o[0]);
        EXPECT_NEAR(s.drag.mean, o[1], 0.01 * o[1]);
        if (scheme == "bdf2") {
            EXPECT_NEAR(s.strouhal, 0.164, 0.03 * 0.164);
            EXPECT_NEAR(s.drag.mean, 1.35, 0.03 * 1.35);
        }
    }
}

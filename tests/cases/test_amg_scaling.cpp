// hypre BoomerAMG-preconditioned CG for the pressure equation: the iterations per solve
// must stay nearly constant under refinement (issue 3: growth below 30% from a 64^2 to a
// 256^2 cavity), which is what makes it scale where DIC-PCG does not.
#include "CaseTestSupport.hpp"

#include <gtest/gtest.h>

using namespace freerun::testing;

namespace {

// Mean pressure iterations per solve over the first SIMPLEC iterations of the cavity.
double meanPressureIterations(int n, const std::string& preconditioner) {
    const auto dir = scratch("amg_" + preconditioner + std::to_string(n));
    const auto r =
        runFreerun("run " + caseDeck("cavity-re100") + " --set mesh.cells=[" + std::to_string(n) +
                   "," + std::to_string(n) + ",1] --set solver.max_iterations=30" +
                   " --set solver.linear.p.preconditioner=" + preconditioner +
                   " --set output.directory=" + dir.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto t = freerun::io::readCsv(dir / "residuals.csv");
    double sum = 0;
    for (const auto& row : t.rows) sum += row[t.column("iterations_p")];
    EXPECT_EQ(t.rows.size(), 30u);
    return sum / static_cast<double>(t.rows.size());
}

} // namespace

TEST(Amg, PressureIterationsNearlyIndependentOfMeshSize) {
    const double amg64 = meanPressureIterations(64, "amg");
    const double amg256 = meanPressureIterations(256, "amg");
    const double dic64 = meanPressureIterations(64, "ic");
    const double dic256 = meanPressureIterations(256, "ic");
    std::printf("pressure iterations per solve, 64^2 -> 256^2 cavity: AMG-CG %.2f -> %.2f "
                "(%+.0f%%), DIC-CG %.1f -> %.1f (%+.0f%%)\n",
                amg64, amg256, 100 * (amg256 / amg64 - 1), dic64, dic256,
                100 * (dic256 / dic64 - 1));
    EXPECT_LT(amg256, 1.3 * amg64);
    // the test can tell: the single-level preconditioner's count grows with the mesh
    EXPECT_GT(dic256, 2.0 * dic64);
}

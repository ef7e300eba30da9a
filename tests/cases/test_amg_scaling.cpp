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

TEST(Amg, ReusedSetupConvergesToTheSameState) {
    // solver.linear.p.amg_reuse: 10 pressure solves share one BoomerAMG setup, built on the
    // first matrix; the later ones are preconditioned by it. The converged state must not
    // change (it is the discrete equations' solution) and the iterations per solve stay low.
    auto run = [](int reuse) {
        const auto dir = scratch("amg_reuse" + std::to_string(reuse));
        const auto r = runFreerun("run " + caseDeck("cavity-re100") +
                                  " --set mesh.cells=[48,48,1] --set solver.tolerance=1e-9" +
                                  " --set solver.linear.p.amg_reuse=" + std::to_string(reuse) +
                                  " --set output.directory=" + dir.string());
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return dir;
    };
    const auto fresh = run(1), reused = run(10);
    const auto a = freerun::io::readCsv(fresh / "residuals.csv");
    const auto b = freerun::io::readCsv(reused / "residuals.csv");
    auto perSolve = [](const freerun::io::CsvTable& t) {
        double s = 0;
        for (const auto& row : t.rows) s += row[t.column("iterations_p")];
        return s / static_cast<double>(t.rows.size());
    };
    auto lines = [](const std::filesystem::path& d) {
        return freerun::io::readCsv(d / "lines" / "u_vertical.csv");
    };
    const auto la = lines(fresh), lb = lines(reused);
    double du = 0;
    for (std::size_t i = 0; i < la.rows.size(); ++i)
        du = std::max(du, std::abs(la.rows[i][la.column("Ux")] - lb.rows[i][lb.column("Ux")]));
    std::printf("AMG setup every solve: %zu iterations, %.2f p iterations per solve; every 10th: "
                "%zu iterations, %.2f per solve; max |dUx| on the centreline %.1e\n",
                a.rows.size(), perSolve(a), b.rows.size(), perSolve(b), du);
    EXPECT_LE(du, 1e-7);
    EXPECT_LE(perSolve(b), 1.5 * perSolve(a));
    EXPECT_NEAR(double(b.rows.size()), double(a.rows.size()), 0.1 * double(a.rows.size()));
}

// ctest-labels: slow
// cases/auv-free-running run whole through `freerun` (320 steps, 17 408 cells; 4 min of CPU
// on one thread, 7.6 min wall on the shared 2-core machine), against the numbers of its README
// (measured 2026-12-18): the auv-drag hull free in surge with the B4-55 disk at a fixed
// 1040.05 rpm, released from rest in still water, reaches u = 1.42448 m/s, where its thrust
// (1.7472 N) balances its resistance; 95 % of it at 4.55 s; the captive self-propulsion point
// at that rpm on the same mesh (steady, towed) is at 1.4213 m/s. Asserted: the bollard thrust
// KT(0) rho n^2 D^4 while the slipstream builds up (J = 0, never below), the terminal speed
// within 0.3 % of the README's and within 0.5 % of the captive point's, settled (change
// below 0.1 % over the last 4 s, about 3 time constants), thrust = resistance within 0.1 %,
// t95 within 0.2 s, the coupling residual at most 1e-4 in every step after the first.
#include "CaseTestSupport.hpp"
#include "solver/sources/OpenWater.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace freerun::testing;
namespace fs = std::filesystem;

TEST(AuvFreeRunning, ReachesTheCaptiveSelfPropulsionSpeed) {
    const fs::path dir = scratch("auv-free-running");
    const auto r = runFreerun("run " + caseDeck("auv-free-running") +
                              " --threads 1 --set output.directory=" + dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto m = freerun::io::readCsv(dir / "motion.csv");
    const auto p = freerun::io::readCsv(dir / "propulsors.csv");
    ASSERT_EQ(m.rows.size(), 320u);
    ASSERT_EQ(p.rows.size(), 320u);
    const auto it = m.column("time"), iu = m.column("u"), iT = m.column("X_propulsor"),
               iX = m.column("X_fluid"), ires = m.column("coupling_residual");
    const double n = 1040.05 / 60, D = 0.08, rho = 997.0;
    const double bollard =
        freerun::sources::bSeriesKT(0, 1.0, 0.55, 4) * rho * n * n * std::pow(D, 4);
    const double uT = m.rows.back()[iu];
    double t95 = -1, u4 = 0, worst = 0, jMin = 1;
    for (std::size_t k = 0; k < m.rows.size(); ++k) {
        const auto& row = m.rows[k];
        if (t95 < 0 && row[iu] >= 0.95 * uT) t95 = row[it];
        if (std::abs(row[it] - (m.rows.back()[it] - 4)) < 1e-6) u4 = row[iu];
        if (k > 0) worst = std::max(worst, row[ires]);
        jMin = std::min(jMin, p.rows[k][p.column("propeller_J")]);
    }
    const double T = m.rows.back()[iT], R = -m.rows.back()[iX];
    std::printf("auv-free-running: u %.5f m/s (u(end - 4 s) %.5f), T %.5f N, R %.5f N, t95 %.2f "
                "s, thrust at rest %.5f N (bollard %.5f N), min J %.3g, coupling residual <= "
                "%.2e\n",
                uT, u4, T, R, t95, m.rows.front()[iT], bollard, jMin, worst);
    EXPECT_NEAR(m.rows.front()[iT] / bollard, 1.0, 1e-12);
    EXPECT_GE(jMin, 0.0);
    EXPECT_NEAR(uT, 1.42448, 0.003 * 1.42448);
    EXPECT_NEAR(uT, 1.4213, 0.005 * 1.4213) << "the captive self-propulsion speed at 1040.05 rpm";
    EXPECT_LT(std::abs(uT - u4) / uT, 1e-3) << "not settled";
    EXPECT_LT(std::abs(T - R) / R, 1e-3);
    EXPECT_NEAR(t95, 4.55, 0.2);
    EXPECT_LE(worst, 1e-4);
}

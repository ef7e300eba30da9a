// The open-water test of the B4-70 propeller (cases/open-water-b4-70, issue 17) at one
// coarse advance ratio, J = 0.5, run as a user would: the propeller meshed from the deck
// (mesh.type: propeller), a steady MRF zone with SST; KT, 10 KQ and eta0 of the blades
// against the Wageningen B-series polynomials (Oosterveld & van Oossanen 1975) within the
// issue's 5 % and 8 %, and the split of thrust and torque into pressure and friction and
// into blades and hub (docs/propellers.md, "Open water").
#include "CaseTestSupport.hpp"

#include "solver/sources/OpenWater.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fs = std::filesystem;
using namespace freerun;
using freerun::testing::caseDeck;
using freerun::testing::runFreerun;

TEST(OpenWater, B470AtJ05MatchesTheBSeries) {
    const fs::path out = fs::path(FREERUN_BINARY_DIR) / "open_water_b4_70" / "j05";
    fs::remove_all(out);
    // one thread: ctest runs two tests at once on two cores; 300 iterations (the loads settle
    // to 0.1 % by 250 on the layered mesh; the deck runs 450)
    const auto r = runFreerun("run " + caseDeck("open-water-b4-70") +
                              " --threads 1 --set solver.max_iterations=300 --set " +
                              "output.directory=" + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const io::CsvTable f = io::readCsv(out / "forces.csv");
    ASSERT_GT(f.rows.size(), 100u);
    // the mean of the last 50 iterations (the loads wander by < 0.1 % there)
    auto mean = [&](const char* column) {
        double s = 0;
        for (std::size_t i = f.rows.size() - 50; i < f.rows.size(); ++i)
            s += f.rows[i][f.column(column)];
        return s / 50;
    };
    const double rho = 998.2, n = 38, D = 0.25, J = 0.5;
    const double scale = rho * n * n * std::pow(D, 4); // N
    const double KT = mean("blades_Fx") / scale, KQ = -mean("blades_Mx") / (scale * D);
    const double eta = J * KT / (2 * std::numbers::pi * KQ);
    const double KTb = sources::bSeriesKT(J, 1.0, 0.70, 4),
                 KQb = sources::bSeriesKQ(J, 1.0, 0.70, 4);
    const double etab = J * KTb / (2 * std::numbers::pi * KQb);
    std::printf("J 0.5: KT %.4f (B-series %.4f, %+.1f %%), 10KQ %.4f (%.4f, %+.1f %%), eta0 "
                "%.4f (%.4f)\n",
                KT, KTb, 100 * (KT / KTb - 1), 10 * KQ, 10 * KQb, 100 * (KQ / KQb - 1), eta, etab);
    std::printf("blades: pressure thrust %.2f N, friction %.2f N; hub %.2f N (pressure %.2f)\n",
                mean("blades_Fpx"), mean("blades_Fvx"), mean("hub_Fx"), mean("hub_Fpx"));
    EXPECT_NEAR(KT / KTb, 1, 0.05);
    EXPECT_NEAR(KQ / KQb, 1, 0.08);
    // friction: a drag along the stream (-x) and a few per cent of the thrust
    EXPECT_LT(mean("blades_Fvx"), 0);
    EXPECT_GT(mean("blades_Fvx"), -0.05 * mean("blades_Fx"));
    // the hub: a drag of a few per cent of the blades' thrust
    EXPECT_LT(mean("hub_Fx"), 0);
    EXPECT_GT(mean("hub_Fx"), -0.05 * mean("blades_Fx"));
}

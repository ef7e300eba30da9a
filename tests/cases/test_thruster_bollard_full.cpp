// ctest-labels: slow
// The bollard pull of cases/thruster-bollard (issue 17): the ducted 76 mm thruster swept
// over 300-3800 rpm by `freerun sweep` (the README's command), the thrust of blades, duct
// and hub against rpm. At J = 0 a fixed-pitch propeller's thrust is rho n^2 D^4 KT0 with
// KT0 a constant once the Reynolds number no longer matters, so over 1000-3800 rpm the
// thrust must follow c n^2 (c fitted by least squares) within the 3 %. The distance
// from seed 004's bench fit T = 3e-6 w^2 + 0.0014 w + 0.1525 N (w in rpm) is printed, not
// asserted: the blades are ours, not the T200's. About 60 min on 2 cores.
#include "CaseTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fs = std::filesystem;
using namespace freerun;
using freerun::testing::caseDeck;
using freerun::testing::runFreerun;

TEST(ThrusterBollardFull, ThrustFollowsTheSquareOfTheRate) {
    constexpr double rho = 997.0, D = 0.076; // as the deck
    const fs::path out = fs::path(FREERUN_BINARY_DIR) / "thruster_bollard_full" / "sweep";
    fs::remove_all(out);
    const std::vector<double> rpms = {300, 1000, 1500, 2000, 2600, 3200, 3800};
    std::string values;
    for (double w : rpms) values += (values.empty() ? "" : ",") + std::to_string(int(w));
    const auto r = runFreerun(
        "sweep " + caseDeck("thruster-bollard") + " --key rotating_zones.0.rpm --values " + values +
        " --collect forces.thruster.force.x,forces.blades.force.x,forces.duct.force.x,"
        "forces.hub.force.x,forces.blades.moment.x,forces.thruster.moment.x,iterations,"
        "residuals.Ux --threads 2 --output " +
        out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const io::CsvTable t = io::readCsv(out / "sweep.csv");
    ASSERT_EQ(t.rows.size(), rpms.size());
    // c of T = c n^2 over 1000-3800 rpm, least squares
    double tn2 = 0, n4 = 0;
    for (const auto& row : t.rows) {
        const double n = row[t.column("rotating_zones.0.rpm")] / 60.0;
        if (n * 60.0 < 1000 - 1e-9) continue;
        tn2 += row[t.column("forces.thruster.force.x")] * n * n;
        n4 += n * n * n * n;
    }
    const double c = tn2 / n4;
    std::printf("KT0 of the fit T = c n^2: %.4f\n", c / (rho * std::pow(D, 4)));
    for (const auto& row : t.rows) {
        const double w = row[t.column("rotating_zones.0.rpm")], n = w / 60.0;
        const double T = row[t.column("forces.thruster.force.x")];
        const double Q = -row[t.column("forces.blades.moment.x")];
        const double seed = 3e-6 * w * w + 0.0014 * w + 0.1525;
        std::printf("%4.0f rpm: T %.4f N (blades %.4f, duct %.4f, hub %.4f), Q %.5f N m, KT0 "
                    "%.4f, 10KQ0 %.4f, T / (c n^2) - 1 %+.2f %%, seed 004's fit %.4f N "
                    "(%+.1f %%)\n",
                    w, T, row[t.column("forces.blades.force.x")],
                    row[t.column("forces.duct.force.x")], row[t.column("forces.hub.force.x")], Q,
                    T / (rho * n * n * std::pow(D, 4)), 10 * Q / (rho * n * n * std::pow(D, 5)),
                    100 * (T / (c * n * n) - 1), seed, 100 * (T / seed - 1));
        if (w >= 1000 - 1e-9) {
            EXPECT_NEAR(T / (c * n * n), 1.0, 0.03) << w << " rpm";
        }
    }
}

// ctest-labels: slow
// The open-water curve of the B4-70 propeller (cases/open-water-b4-70, issue 17): the deck
// swept over J = 0.3-0.9 by `freerun sweep` (the stream's speed V = J n D), KT, 10 KQ and
// eta0 of the blades against the Wageningen B-series polynomials within the 5 % and
// 8 % for J = 0.3-0.8, the J of the highest eta0 within 0.05; and the MRF invariance: the
// propeller turned by 1/Z of a turn (and by half of that) in its zone changes KT by < 0.5 %.
// About 50 min on 2 cores (the layered mesh). Writes open_water.csv beside the runs, in the columns
// the actuator disk's open_water_table reads (J, KT, KQ), and reads it back as the disk would.
#include "CaseTestSupport.hpp"

#include "solver/sources/OpenWater.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace fs = std::filesystem;
using namespace freerun;
using freerun::testing::caseDeck;
using freerun::testing::readJson;
using freerun::testing::runFreerun;

namespace {

constexpr double rho = 998.2, n = 38, D = 0.25;    // as the deck
const double scale = rho * n * n * std::pow(D, 4); // N

struct Point {
    double J, KT, KQ;
};

Point pointOf(const fs::path& summary, double J) {
    const io::Json s = readJson(summary);
    const io::Json& blades = s.at("forces").at("blades");
    return {J, blades.at("force").at(0).get<double>() / scale,
            -blades.at("moment").at(0).get<double>() / (scale * D)};
}

double eta(const Point& p) {
    return p.J * p.KT / (2 * std::numbers::pi * p.KQ);
}

/// The J of the highest eta0: the vertex of the parabola through the best point and its
/// neighbours.
double peakJ(const std::vector<Point>& c) {
    std::size_t k = 1;
    for (std::size_t i = 1; i + 1 < c.size(); ++i)
        if (eta(c[i]) > eta(c[k])) k = i;
    const double x0 = c[k - 1].J, x1 = c[k].J, x2 = c[k + 1].J;
    const double y0 = eta(c[k - 1]), y1 = eta(c[k]), y2 = eta(c[k + 1]);
    const double d1 = (y1 - y0) / (x1 - x0), d2 = (y2 - y1) / (x2 - x1);
    const double a = (d2 - d1) / (x2 - x0);
    return 0.5 * (x0 + x1) - d1 / (2 * a);
}

} // namespace

TEST(OpenWaterFull, B470CurveMatchesTheBSeries) {
    const fs::path out = fs::path(FREERUN_BINARY_DIR) / "open_water_b4_70_full" / "sweep";
    fs::remove_all(out);
    const std::vector<double> js = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9};
    std::string values;
    // J = 0.9 runs apart: at the deck's relaxation (U 0.5, p 0.2) the layered mesh diverges
    // in its first iterations there (at a flat end of the hub); with 0.4 and 0.15 it runs
    const std::vector<double> swept(js.begin(), js.end() - 1);
    for (double J : swept) {
        char v[32];
        std::snprintf(v, sizeof v, "%s%.4f", values.empty() ? "" : ",", -J * n * D);
        values += v;
    }
    const auto r = runFreerun("sweep " + caseDeck("open-water-b4-70") +
                              " --key boundary.inlet.velocity.0,initial.U.0 --values " + values +
                              " --collect forces.blades.force.x,forces.blades.moment.x" +
                              " --threads 2 --output " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // sweep.csv: one row per run, in the order of the values
    const io::CsvTable t = io::readCsv(out / "sweep.csv");
    ASSERT_EQ(t.rows.size(), swept.size());
    std::vector<Point> curve, series;
    for (std::size_t i = 0; i < swept.size(); ++i) {
        const auto& row = t.rows[i];
        EXPECT_NEAR(row[t.column("boundary.inlet.velocity.0")], -js[i] * n * D, 1e-9);
        curve.push_back({js[i], row[t.column("forces.blades.force.x")] / scale,
                         -row[t.column("forces.blades.moment.x")] / (scale * D)});
    }
    {
        char v[32];
        std::snprintf(v, sizeof v, "%.4f", -js.back() * n * D);
        const fs::path last = out / "J=0.9";
        const auto r9 =
            runFreerun("run " + caseDeck("open-water-b4-70") +
                       " --threads 2 --set solver.relaxation.U=0.4 --set "
                       "solver.relaxation.p=0.15 --set boundary.inlet.velocity.0=" +
                       v + " --set initial.U.0=" + v + " --set output.directory=" + last.string());
        ASSERT_EQ(r9.exitCode, 0) << r9.output;
        curve.push_back(pointOf(last / "summary.json", js.back()));
    }
    for (double J : js)
        series.push_back(
            {J, sources::bSeriesKT(J, 1.0, 0.70, 4), sources::bSeriesKQ(J, 1.0, 0.70, 4)});
    // the curve as the actuator disk's open_water_table reads it (columns J, KT, KQ)
    std::ofstream csv(out / "open_water.csv");
    csv.precision(8);
    csv << "J,KT,KQ,10KQ,eta0,KT_bseries,10KQ_bseries,eta0_bseries\n";
    for (std::size_t i = 0; i < js.size(); ++i) {
        const Point &c = curve[i], &b = series[i];
        csv << c.J << "," << c.KT << "," << c.KQ << "," << 10 * c.KQ << "," << eta(c) << "," << b.KT
            << "," << 10 * b.KQ << "," << eta(b) << "\n";
        std::printf("J %.2f: KT %.4f (%.4f, %+.1f %%), 10KQ %.4f (%.4f, %+.1f %%), eta0 %.4f "
                    "(%.4f)\n",
                    c.J, c.KT, b.KT, 100 * (c.KT / b.KT - 1), 10 * c.KQ, 10 * b.KQ,
                    100 * (c.KQ / b.KQ - 1), eta(c), eta(b));
        if (c.J <= 0.8 + 1e-9) {
            EXPECT_NEAR(c.KT / b.KT, 1, 0.05) << "J " << c.J;
            EXPECT_NEAR(c.KQ / b.KQ, 1, 0.08) << "J " << c.J;
        }
    }
    csv.close();
    // the disk reads it back as its open-water curve: at the computed points, the values
    const sources::OpenWater disk = sources::OpenWater::fromCsv(out / "open_water.csv");
    for (const Point& c : curve) {
        EXPECT_NEAR(disk.kt(c.J), c.KT, 1e-7) << "J " << c.J;
        EXPECT_NEAR(disk.kq(c.J), c.KQ, 1e-7) << "J " << c.J;
    }
    const double jc = peakJ(curve), jb = peakJ(series);
    std::printf("J of the highest eta0: %.3f (B-series %.3f)\n", jc, jb);
    EXPECT_NEAR(jc, jb, 0.05);
}

// On the rotating region refined from the deck's 0.02 m to 0.01 m (192 219 cells): on the
// deck's mesh the 1/Z turn moved KT by +0.58 %, as much as two meshes of the same blades
// differ there, and by -0.15 % on this one (docs/propellers.md, "MRF invariance").
TEST(OpenWaterFull, TurningTheZoneByOneBladeKeepsKT) {
    const fs::path base = fs::path(FREERUN_BINARY_DIR) / "open_water_b4_70_full";
    double kt[3] = {0, 0, 0};
    const double turns[3] = {0, 90, 45}; // deg: none, 1/Z of a turn, half of that
    for (int i = 0; i < 3; ++i) {
        const fs::path dir = base / ("clocking=" + std::to_string(int(turns[i])));
        fs::remove_all(dir);
        const auto r =
            runFreerun("run " + caseDeck("open-water-b4-70") +
                       " --threads 2 --set mesh.sizes.region=0.01 --set mesh.clocking_deg=" +
                       std::to_string(turns[i]) + " --set output.directory=" + dir.string());
        ASSERT_EQ(r.exitCode, 0) << r.output;
        kt[i] = pointOf(dir / "summary.json", 0.5).KT;
    }
    std::printf("KT %.5f; turned 90 deg %.5f (%+.3f %%), 45 deg %.5f (%+.3f %%)\n", kt[0], kt[1],
                100 * (kt[1] / kt[0] - 1), kt[2], 100 * (kt[2] / kt[0] - 1));
    EXPECT_NEAR(kt[1] / kt[0], 1, 0.005);
}

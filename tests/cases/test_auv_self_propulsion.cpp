// Captive self-propulsion (issue 13) on a coarse version of cases/auv-self-propulsion's
// mesh (16 x 32 x 32 cells around, along and normal: 17 408 cells); what is asserted:
// SelfPropulsionSupport.hpp. The bare hull stops at 300 iterations: its resistance has
// settled to 1e-6 by 300 (a slow cross-flow mode keeps its residuals near 1e-5 for 1500
// more); the propelled hull converges in about 170. The case's own mesh:
// test_propulsor_cases_full (slow).
#include "SelfPropulsionSupport.hpp"

TEST(AuvSelfPropulsion, CoarseMeshControllerFindsTheSelfPropulsionPoint) {
    freerun::testing::expectSelfPropulsionPoint(
        "auv_self_propulsion",
        " --set mesh.cells_around=16 --set mesh.cells_along=32 --set "
        "mesh.cells_normal=32 --threads 2",
        " --set solver.max_iterations=300");
}

namespace {

// linear in J between the rows, as the disk's open_water_table is (OpenWater::kt)
double interpolate(const freerun::io::CsvTable& t, const std::string& column, double J) {
    const std::size_t cJ = t.column("J"), c = t.column(column);
    for (std::size_t k = 0; k + 1 < t.rows.size(); ++k) {
        const double a = t.rows[k][cJ], b = t.rows[k + 1][cJ];
        if (J >= a && J <= b)
            return t.rows[k][c] + (J - a) / (b - a) * (t.rows[k + 1][c] - t.rows[k][c]);
    }
    ADD_FAILURE() << "J " << J << " outside the table";
    return 0;
}

} // namespace

// Issue 17, "disk from propeller": the open-water curve that freerun computed for the
// resolved B4-70 (cases/open-water-b4-70/open_water.csv, written by
// test_open_water_b4_70_full) drives the case's disk in place of a B-series polynomial.
// Two self-propulsion runs on the coarse mesh, one with the B4-70 polynomials and one with
// the computed table: the table's run must report the table's KT and KQ at its J, and
// settle at the rate that the table gives for the polynomial run's inflow speed and thrust
// (solve n^2 rho D^4 KT(V_A / (n D)) = T): the computed KT is about 1 % above the polynomial's
// near J = 0.78, which lowers the rate by 0.5 %, so a tolerance of 0.1 % tells the two
// curves apart while leaving room for the hull's small response to the changed rate.
TEST(AuvSelfPropulsion, ComputedPropellerCurveDrivesTheDisk) {
    using namespace freerun::testing;
    namespace io = freerun::io;
    namespace fs = std::filesystem;
    const fs::path dir = scratch("auv_self_propulsion_computed");
    const fs::path src = FREERUN_SOURCE_DIR;
    const fs::path table = src / "cases" / "open-water-b4-70" / "open_water.csv";
    const std::string text = slurp(src / "cases" / "auv-self-propulsion" / "case.yaml");
    const std::string given = "b_series: {blades: 4, pitch_ratio: 1.0, area_ratio: 0.55}";
    ASSERT_NE(text.find(given), std::string::npos);
    writeFile(
        dir / "polynomial.yaml",
        replaceFirst(text, given, "b_series: {blades: 4, pitch_ratio: 1.0, area_ratio: 0.70}"));
    writeFile(dir / "computed.yaml",
              replaceFirst(text, given, "open_water_table: " + table.string()));
    const std::string options = " --set mesh.cells_around=16 --set mesh.cells_along=32 --set "
                                "mesh.cells_normal=32 --threads 2 --set output.directory=";
    io::Json p[2];
    const char* names[2] = {"polynomial", "computed"};
    for (int i = 0; i < 2; ++i) {
        const auto r = runFreerun("run " + (dir / (std::string(names[i]) + ".yaml")).string() +
                                  options + (dir / names[i]).string());
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const io::Json s = readJson(dir / names[i] / "summary.json");
        ASSERT_EQ(s.at("status").get<std::string>(), "converged");
        p[i] = s.at("propulsors").at("propeller");
        EXPECT_EQ(p[i].at("converged").get<double>(), 1.0);
        EXPECT_LT(std::abs(p[i].at("force_balance").get<double>()), 5e-3);
    }
    const io::CsvTable curve = io::readCsv(table);
    const double J = p[1].at("J").get<double>();
    EXPECT_NEAR(p[1].at("KT").get<double>(), interpolate(curve, "KT", J), 1e-12);
    EXPECT_NEAR(p[1].at("KQ").get<double>(), interpolate(curve, "KQ", J), 1e-12);

    const double rho = 997.0, D = 0.08; // the deck's density and tip radius 0.04 m
    const double Va = p[0].at("inflow_speed").get<double>(), T = p[0].at("thrust").get<double>();
    // rev/s over the table's J range; the disk's thrust rises with n at fixed V_A
    double lo = Va / (curve.rows.back()[curve.column("J")] * D),
           hi = Va / (curve.rows.front()[curve.column("J")] * D);
    for (int k = 0; k < 200; ++k) {
        const double n = 0.5 * (lo + hi);
        (rho * n * n * std::pow(D, 4) * interpolate(curve, "KT", Va / (n * D)) > T ? hi : lo) = n;
    }
    const double predicted = 30.0 * (lo + hi), rpm = p[1].at("rpm").get<double>();
    const double polynomial = p[0].at("rpm").get<double>();
    std::printf("B4-70 polynomial: %.2f rpm, J %.4f, KT %.4f, 10KQ %.4f; computed curve: %.2f "
                "rpm (predicted %.2f), J %.4f, KT %.4f, 10KQ %.4f\n",
                polynomial, p[0].at("J").get<double>(), p[0].at("KT").get<double>(),
                10 * p[0].at("KQ").get<double>(), rpm, predicted, J, p[1].at("KT").get<double>(),
                10 * p[1].at("KQ").get<double>());
    EXPECT_NEAR(rpm / predicted, 1.0, 1e-3);
    EXPECT_GT(std::abs(polynomial / predicted - 1.0), 2e-3) << "the two curves too close to tell";
}

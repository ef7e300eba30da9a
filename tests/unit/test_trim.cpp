// The straight-run trim (trimStraightLevel): the propeller rate for a speed converges for
// five different thrust tables and curves, from 1 rev/s and from 100 times the answer, to
// 1e-10 in speed, and a thrust that cannot balance the resistance is said to be so.
#include "solver/manoeuvring/BracketedRoot.hpp"
#include "solver/manoeuvring/LinearStability.hpp"
#include "solver/manoeuvring/ManoeuvringError.hpp"
#include "solver/manoeuvring/VehicleDeck.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace freerun::manoeuvring;

namespace {

// seed 000's large AUV (cases/manoeuvre-large-auv), its propulsion replaced; at 2.5 m/s
// its resistance is about 635 N
VehicleConfig largeAuv(const Propulsion& p, double heavy = 0) {
    VehicleConfig c = loadVehicle(FREERUN_SOURCE_DIR "/cases/manoeuvre-large-auv/vehicle.yaml");
    c.propulsion = p;
    c.displacedVolume *= 1 - heavy; // weight exceeds buoyancy by that fraction
    return c;
}

Propulsion table(std::vector<double> rates, std::vector<double> speeds,
                 const std::function<double(double, double)>& thrust) {
    std::vector<std::vector<double>> rows;
    for (double n : rates) {
        rows.emplace_back();
        for (double u : speeds) rows.back().push_back(thrust(n, u));
    }
    Propulsion p;
    p.kind = Propulsion::Kind::thrustTable;
    p.thrustTable = Table2D(rates, speeds, rows, "test");
    return p;
}

Propulsion openWater(std::vector<double> J, std::vector<double> kt) {
    Propulsion p;
    p.kind = Propulsion::Kind::openWater;
    p.diameter = 0.6;
    p.wakeFraction = 0.2;
    p.thrustDeduction = 0.1;
    p.kt = Table1D(J, kt, "test");
    return p;
}

std::vector<std::pair<std::string, Propulsion>> fiveThrustCurves() {
    const std::vector<double> rates = {0, 2, 5, 10, 15, 20, 40}, speeds = {0, 1, 2, 3, 4};
    return {
        {"T = c n^2", table(rates, speeds, [](double n, double) { return 6.3 * n * n; })},
        {"T = c n^2 - d n u",
         table(rates, speeds, [](double n, double u) { return 9.0 * n * n - 12.0 * n * u; })},
        // steep, then flat, then steep: monotone, kinked, coarse
        {"kinked rows", table({0, 2, 3, 30, 60}, {0, 5},
                              [](double n, double) {
                                  return n <= 2    ? 2.5 * n
                                         : n <= 3  ? 5 + 395 * (n - 2)
                                         : n <= 30 ? 400 + 500 * (n - 3) / 27
                                                   : 900 + 4100 * (n - 30) / 30;
                              })},
        {"KT linear in J", openWater({0, 1.2}, {0.42, 0.0})},
        {"KT of a B-series-like curve",
         openWater({0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.1}, {0.45, 0.40, 0.33, 0.25, 0.16, 0.06, 0.0})},
    };
}

} // namespace

TEST(Trim, ConvergesForFiveThrustCurvesFromAnyStart) {
    constexpr double U = 2.5;
    for (const auto& [what, propulsion] : fiveThrustCurves()) {
        // 0.5 % heavy: the stern planes and the pitch carry 630 N, the rate trims with them
        const SubmarineModel model(largeAuv(propulsion, 0.005));
        const TrimState first = trimStraightLevel(model, U, 0, 1.0);
        const double n = first.controls.propellerRate;
        EXPECT_GT(n, 1.5) << what; // a real answer, not the start
        EXPECT_GT(std::abs(first.state(state::theta)), 1e-4) << what;
        const TrimState far = trimStraightLevel(model, U, 0, 100 * n);
        EXPECT_NEAR(far.controls.propellerRate, n, 1e-9 * n) << what;
        for (const TrimState* t : {&first, &far}) {
            // the speed error the surge residual stands for: du/dt over d(du/dt)/du
            Eigen::VectorXd x = t->state;
            const double h = 1e-6;
            x(state::u) += h;
            const double dp = model.derivative(x, t->controls)(state::u);
            x(state::u) -= 2 * h;
            const double dm = model.derivative(x, t->controls)(state::u);
            const double slope = (dp - dm) / (2 * h);
            const double uDot = model.derivative(t->state, t->controls)(state::u);
            EXPECT_LT(slope, 0) << what; // faster is slowed: the trim is stable in surge
            EXPECT_LT(std::abs(uDot / slope), 1e-10 * U) << what;
            const double speed = std::hypot(t->state(state::u), t->state(state::w));
            EXPECT_NEAR(speed, U, 1e-12 * U) << what;
        }
        std::printf("%-28s n = %.10f rev/s (from 1: %d pitch iterations, from %.0f: %d)\n",
                    what.c_str(), n, first.iterations, 100 * n, far.iterations);
    }
}

TEST(Trim, SaysWhenTheThrustCannotBalanceTheResistance) {
    auto message = [](const Propulsion& p) {
        try {
            trimStraightLevel(SubmarineModel(largeAuv(p)), 2.5);
        } catch (const ManoeuvringError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const auto cn2 = [](double n, double) { return 6.3 * n * n; };
    Propulsion limited = table({0, 2, 5, 10, 20, 40}, {0, 4}, cn2);
    limited.maxRate = 5; // 158 N at most against 635 N
    EXPECT_NE(message(limited).find("at the largest rate, max_rate 5 rev/s, the thrust 157.5 N "
                                    "does not overcome the resistance"),
              std::string::npos)
        << message(limited);
    const Propulsion small = table({0, 2, 4, 8}, {0, 4}, cn2);
    EXPECT_NE(message(small).find("at the largest rate, the thrust table's last, 8 rev/s, the "
                                  "thrust 403.2 N"),
              std::string::npos)
        << message(small);
    EXPECT_EQ(message(table({0, 2, 5, 10, 20, 40}, {0, 4}, cn2)), "no error");
}

TEST(Trim, RisingRootBracketsFromEitherSide) {
    const auto f = [](double x) { return std::tanh(x - 3.0) * 10; };
    for (double start : {-1e6, 0.0, 2.99, 1e9}) {
        const auto r = risingRoot(f, start, -1e12, 1e12, 1e-14);
        ASSERT_TRUE(std::holds_alternative<BracketedRoot>(r)) << start;
        EXPECT_NEAR(std::get<BracketedRoot>(r).x, 3.0, 1e-14) << start;
        EXPECT_LT(std::get<BracketedRoot>(r).evaluations, 160) << start;
    }
    const auto none = risingRoot([](double x) { return x + 1; }, 5, 0, 10, 1e-12);
    ASSERT_TRUE(std::holds_alternative<NoBracket>(none));
    EXPECT_EQ(std::get<NoBracket>(none).x, 0);
    EXPECT_EQ(std::get<NoBracket>(none).f, 1);
}

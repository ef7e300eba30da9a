// Temporal order of PIMPLE on transients that are not periodic in space (issue 11), run as
// a user runs them (`freerun run`), with fixed and with adaptive time steps.
//
//  * cases/stokes-first-problem: a plate started impulsively under fluid at rest; exact
//    u = U erfc(y / 2 sqrt(nu t)) and wall shear rho nu U / sqrt(pi nu t). Fixed steps
//    T/10, T/20, T/40.
//  * cases/vortex-box: the Taylor-Green vortex in a box of free-slip walls, an exact
//    decaying solution (kinetic energy exp(-4 nu k^2 t)). Fixed steps T/20, T/40, T/80 and
//    adaptive steps for max_courant 1, 0.5, 0.25, which grow as the vortex decays (the
//    variable-step BDF2 coefficients).
//
// The order comes from the differences of successive solutions on the same mesh (the
// spatial error cancels): p = log2(|u_dt - u_dt/2| / |u_dt/2 - u_dt/4|), L2 over the cells
// of a line probe. Measured (2026-12-18): Stokes BDF1 0.980, BDF2 2.188; vortex box fixed
// BDF1 1.253, BDF2 2.053; adaptive BDF1 1.194, BDF2 2.104. Asserted: BDF1 >= 0.9, BDF2 >=
// 1.8 (the bounds).

#include "CaseTestSupport.hpp"

#include <cmath>
#include <string>
#include <vector>

using namespace freerun;
using namespace freerun::testing;
namespace fs = std::filesystem;

namespace {

struct Profile {
    std::vector<double> y, u; ///< along the line probe: position, and all velocity components
};

Profile runProfile(const std::string& deck, const std::string& opts, const fs::path& out,
                   const std::string& line) {
    const auto r =
        runFreerun("run " + deck + " " + opts + " --set output.directory=" + out.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const io::CsvTable t = io::readCsv(out / "lines" / (line + ".csv"));
    Profile p;
    for (const auto& row : t.rows) {
        p.y.push_back(row[t.column("y")]);
        for (const char* c : {"Ux", "Uy"}) p.u.push_back(row[t.column(c)]);
    }
    return p;
}

double l2(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s / double(a.size()));
}

// Orders from three runs, dt halved each time.
std::vector<double> orders(const std::vector<Profile>& p) {
    const double d01 = l2(p[0].u, p[1].u), d12 = l2(p[1].u, p[2].u);
    std::printf("    |u1 - u2| = %.4e, |u2 - u3| = %.4e\n", d01, d12);
    return {std::log2(d01 / d12)};
}

std::string str(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

} // namespace

TEST(TransientOrder, StokesFirstProblemFixedStep) {
    const std::string deck = caseDeck("stokes-first-problem");
    const double nu = 0.01, T = 1.0, U = 1.0;
    for (const char* scheme : {"bdf1", "bdf2"}) {
        std::vector<Profile> p;
        fs::path finest;
        for (int n : {10, 20, 40}) {
            finest = scratch(std::string("stokes/") + scheme + "-" + std::to_string(n));
            p.push_back(runProfile(deck,
                                   std::string("--set schemes.time=") + scheme +
                                       " --set time.step=" + str(T / n),
                                   finest, "profile"));
        }
        const double order = orders(p)[0];
        std::printf("Stokes' first problem, %s, dt = T/10, T/20, T/40: order %.3f\n", scheme,
                    order);
        EXPECT_GE(order, std::string(scheme) == "bdf1" ? 0.9 : 1.8);
        // the profile and the wall shear against the exact solution (finest step)
        std::vector<double> exact;
        for (double y : p.back().y)
            exact.insert(exact.end(), {U * std::erfc(y / (2 * std::sqrt(nu * T))), 0.0});
        const double e = l2(p.back().u, exact);
        const io::CsvTable f = io::readCsv(finest / "forces.csv");
        const double fx = f.rows.back()[f.column("plate_Fx")];
        const double tau = nu * U / std::sqrt(std::acos(-1.0) * nu * T); // rho = 1
        const double area = 0.1 * 0.1;
        std::printf("  T/40: L2 error against erfc %.3e U; wall force %.6e N, exact %.6e N "
                    "(%+.3f %%)\n",
                    e, fx, -tau * area, 100 * (-fx / (tau * area) - 1));
        // BDF1's time error at T/40 is 1.2e-3 U, BDF2's 4.5e-5 U over a spatial floor of 3e-5
        EXPECT_LT(e, std::string(scheme) == "bdf1" ? 2e-3 : 1e-4);
        EXPECT_NEAR(-fx / (tau * area), 1.0, std::string(scheme) == "bdf1" ? 0.02 : 0.002);
    }
}

TEST(TransientOrder, VortexBoxFixedAndAdaptiveSteps) {
    const std::string deck = caseDeck("vortex-box");
    const double T = 5.0, nu = 0.1;
    // the first step's Courant number is 10.06 dt (max over the cells of (|u| + |v|) dt/dx):
    // adaptive runs start at their target, so the step sequences scale with max_courant
    const double courantPerStep = 10.06;
    for (const char* scheme : {"bdf1", "bdf2"}) {
        const double bound = std::string(scheme) == "bdf1" ? 0.9 : 1.8;
        std::vector<Profile> fixed, adaptive;
        for (int n : {20, 40, 80})
            fixed.push_back(runProfile(
                deck,
                std::string("--set schemes.time=") + scheme + " --set time.step=" + str(T / n),
                scratch(std::string("vortex-box/") + scheme + "-fixed-" + std::to_string(n)),
                "diagonal"));
        const double fixedOrder = orders(fixed)[0];
        std::printf("vortex box, %s, fixed dt = T/20, T/40, T/80: order %.3f\n", scheme,
                    fixedOrder);
        EXPECT_GE(fixedOrder, bound);
        std::vector<double> dtMin, dtMax;
        fs::path finest;
        for (double c : {1.0, 0.5, 0.25}) {
            finest = scratch(std::string("vortex-box/") + scheme + "-adaptive-" + str(c));
            adaptive.push_back(runProfile(deck,
                                          std::string("--set schemes.time=") + scheme +
                                              " --set time.max_courant=" + str(c) +
                                              " --set time.step=" + str(c / courantPerStep),
                                          finest, "diagonal"));
            const io::Json s = readJson(finest / "summary.json");
            dtMin.push_back(s.at("time_step").at("min").asNumber());
            dtMax.push_back(s.at("time_step").at("max").asNumber());
            EXPECT_TRUE(s.at("time_step").at("adaptive").asBool());
            // the Courant number never ran above its target (the prediction lags a decaying
            // flow, so it runs under it, and under it again where steps land on the end)
            EXPECT_LT(s.at("courant").at("max_over_run").asNumber(), 1.01 * c);
        }
        const double adaptiveOrder = orders(adaptive)[0];
        std::printf("vortex box, %s, adaptive max_courant 1, 0.5, 0.25: order %.3f; dt from "
                    "%.4f to %.4f s at max_courant 0.25\n",
                    scheme, adaptiveOrder, dtMin.back(), dtMax.back());
        EXPECT_GE(adaptiveOrder, bound);
        // the steps did vary: the vortex decays to exp(-1) of its speed, and dt grows with it
        EXPECT_GT(dtMax.back() / dtMin.back(), 2.0);
        // the kinetic energy against the exact decay (finest adaptive run)
        const io::Json s = readJson(finest / "summary.json");
        const double ratio = s.at("volume_integrals").at("kinetic_energy").asNumber() /
                             s.at("volume_integrals").at("kinetic_energy_initial").asNumber();
        const double exact = std::exp(-4 * nu * T);
        std::printf("  kinetic energy E/E0 = %.6f, exact %.6f (%+.3f %%)\n", ratio, exact,
                    100 * (ratio / exact - 1));
        // BDF1 +0.97 %, BDF2 +0.14 % (measured)
        EXPECT_NEAR(ratio / exact, 1.0, std::string(scheme) == "bdf1" ? 0.02 : 0.005);
    }
}

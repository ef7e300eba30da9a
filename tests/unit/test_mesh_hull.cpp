// Hull-of-revolution mesh (mesh/generators/HullOfRevolution): the profiles against their
// defining formulas, the enclosed volume and wetted area against quadrature of the analytic
// profiles, checkMesh quality of the default settings, patches and closure, the first-cell
// height, the y+ estimate, errors for bad input, and the deck's `mesh: {type: hull}`.
#include "../cases/CaseTestSupport.hpp"
#include "mesh/Quality.hpp"
#include "mesh/generators/HullOfRevolution.hpp"
#include "mesh/generators/HullProfiles.hpp"
#include "solver/io/Deck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

using namespace freerun::mesh;
using freerun::testing::runFreerun;
using freerun::testing::scratch;
using freerun::testing::writeFile;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double ft = 0.3048;

struct Enclosed {
    double volume = 0, area = 0;
};

// Volume and wetted area of the hull patch. Sf points out of the fluid cell, i.e. into the
// body, so the divergence theorem V = 1/3 sum x_f . n_out A_f gives V = -1/3 sum Cf . Sf.
Enclosed enclosed(const Mesh& m, const std::string& patch = "hull") {
    const Patch& p = m.patch(patch);
    Enclosed e;
    for (Label f = p.start; f < p.start + p.size; ++f) {
        e.volume -= m.Cf[f].dot(m.Sf[f]) / 3;
        e.area += m.magSf[f];
    }
    return e;
}

// Volume and wetted area of the surface of revolution by Simpson's rule in t with
// x = L (1 - cos(pi t)) / 2, which clusters points at both tips: at a blunt tip r ~ t and
// r' ~ 1/t, so both integrands (times dx/dt) stay bounded.
Enclosed quadrature(const HullProfile& p, int intervals = 20000) {
    const double L = p.length();
    auto f = [&](double t, bool area) {
        const double x = 0.5 * L * (1 - std::cos(pi * t)), dxdt = 0.5 * pi * L * std::sin(pi * t);
        const ProfilePoint q = p.at(x);
        if (dxdt <= 0 || q.r <= 0) return 0.0; // the tips (where r' is infinite)
        return area ? 2 * pi * q.r * std::sqrt(1 + q.drdx * q.drdx) * dxdt : pi * q.r * q.r * dxdt;
    };
    Enclosed e;
    const double h = 1.0 / intervals;
    for (int i = 0; i <= intervals; ++i) {
        const double w = (i == 0 || i == intervals) ? 1 : (i % 2 ? 4 : 2);
        e.volume += w * f(i * h, false) * h / 3;
        e.area += w * f(i * h, true) * h / 3;
    }
    // flat end faces
    e.area += pi * (p.at(0).r * p.at(0).r + p.at(L).r * p.at(L).r);
    return e;
}

void report(const char* label, const QualityReport& r) {
    std::printf("%s: %d cells, max non-orthogonality %.2f deg (mean %.2f), max skewness %.3f, "
                "boundary non-orthogonality %.2f deg, max aspect ratio %.0f\n",
                label, r.cells, r.maxNonOrthogonality, r.meanNonOrthogonality, r.maxSkewness,
                r.maxBoundaryNonOrthogonality, r.maxAspectRatio);
}

template <class F> void expectMeshError(F&& f, const std::string& fragment) {
    try {
        f();
        ADD_FAILURE() << "no MeshError; expected one mentioning '" << fragment << "'";
    } catch (const MeshError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << "message '" << e.what() << "' does not mention '" << fragment << "'";
    }
}

HullSpec fineSurface(HullProfilePtr p) {
    // fine on the surface (the faceting error of the volume falls as cellsAround^-2:
    // 0.7 % at 32, 0.04 % at 128), few layers: the volume test looks at the wall only
    HullSpec s;
    s.profile = std::move(p);
    s.cellsAround = 128;
    s.cellsAlong = 256;
    s.cellsNormal = 4;
    s.firstCellHeight = 1e-3 * s.profile->length();
    return s;
}

} // namespace

// ---- profiles ------------------------------------------------------------------------

TEST(HullProfiles, EllipsoidIsTheSpheroid) {
    const auto p = makeEllipsoidProfile(2.0, 0.4);
    EXPECT_DOUBLE_EQ(p->length(), 2.0);
    EXPECT_NEAR(p->at(1.0).r, 0.2, 1e-15);
    EXPECT_NEAR(p->at(0.5).r, 0.2 * std::sqrt(0.75), 1e-15);
    // slope of r = b sqrt(1 - u^2), u = (x - a)/a: dr/dx = -b u / (a sqrt(1 - u^2))
    EXPECT_NEAR(p->at(0.5).drdx, 0.2 * 0.5 / std::sqrt(0.75), 1e-14);
    EXPECT_EQ(p->at(0.0).r, 0.0);
    EXPECT_TRUE(std::isinf(p->at(0.0).drdx) && p->at(0.0).drdx > 0);
    EXPECT_TRUE(std::isinf(p->at(2.0).drdx) && p->at(2.0).drdx < 0);
}

TEST(HullProfiles, Remus100IsPresterosMyringBody) {
    const MyringParameters m = MyringParameters::remus100();
    const auto p = makeMyringProfile(m);
    // Prestero (2001) Table 2.1: l = 1.33 m (0.191 - 0.0165 + 0.654 + 0.541 - 0.0368)
    EXPECT_NEAR(p->length(), 1.3327, 1e-12);
    EXPECT_NEAR(p->at(0.5).r, 0.0955, 1e-15);
    // truncated nose face: r = d/2 sqrt(1 - ((a_offset - a)/a)^2)
    const double u = (m.aOffset - m.a) / m.a;
    EXPECT_NEAR(p->at(0).r, 0.0955 * std::sqrt(1 - u * u), 1e-15);
    // nose and tail meet the cylinder with zero slope; the tail cubic reaches r = 0 with
    // slope -tan(theta) at its (cut off) tip
    const double xn = m.a - m.aOffset, xt = xn + m.b;
    EXPECT_NEAR(p->at(xn - 1e-7).r, 0.0955, 1e-9);
    EXPECT_NEAR(p->at(xn - 1e-7).drdx, 0.0, 1e-5);
    EXPECT_NEAR(p->at(xt + 1e-7).drdx, 0.0, 1e-5);
    const auto full = makeMyringProfile({m.a, 0.0, m.b, m.c, 0.0, m.d, m.n, m.theta});
    EXPECT_NEAR(full->at(full->length()).r, 0.0, 1e-15);
    EXPECT_NEAR(full->at(full->length()).drdx, -std::tan(m.theta), 1e-12);
    EXPECT_GT(p->at(p->length()).r, 0.01); // REMUS's flat tail face (propeller hub)
    expectMeshError([&] { makeMyringProfile({0.1, 0.2, 0.5, 0.5, 0, 0.2, 2, 0.4}); }, "a_offset");
}

TEST(HullProfiles, SuboffIsTable1OfGrovesHuangChang) {
    const auto p = makeSuboffProfile();
    const double L = 14.291667 * ft, rMax = 5.0 / 6.0 * ft;
    EXPECT_NEAR(p->length(), L, 1e-12);
    EXPECT_NEAR(p->length(), 4.356, 5e-4);
    EXPECT_EQ(p->at(0).r, 0.0);
    EXPECT_EQ(p->at(L).r, 0.0);
    // the pieces join with equal radius and zero slope at x_b, x_m and x_a
    for (double xf : {3.333333, 10.645833, 13.979167}) {
        const double x = xf * ft;
        EXPECT_NEAR(p->at(x - 1e-9).r, p->at(x + 1e-9).r, 1e-7 * rMax) << "x = " << xf << " ft";
        EXPECT_NEAR(p->at(x - 1e-9).drdx, 0.0, 1e-4) << "x = " << xf << " ft";
        EXPECT_NEAR(p->at(x + 1e-9).drdx, 0.0, 1e-4) << "x = " << xf << " ft";
    }
    EXPECT_NEAR(p->at(7 * ft).r, rMax, 1e-15);
    // aft cap radius r_h R_max where it starts
    EXPECT_NEAR(p->at(13.979167 * ft + 1e-9).r, 0.1175 * rMax, 1e-8);
    // the bow at x = 1 ft, by hand from Table 1: (0.3 - 1) = -0.7
    const double A = -0.7;
    const double bow = std::pow(1.126395101 * std::pow(A, 4) + 0.442874707 * std::pow(A, 3) + 1 -
                                    std::pow(A, 4) * 2.2,
                                1 / 2.1);
    EXPECT_NEAR(p->at(1 * ft).r, rMax * bow, 1e-14);
    // scaled hull
    EXPECT_NEAR(makeSuboffProfile(1.0)->at(0.5).r, rMax / L, 1e-14);
}

TEST(HullProfiles, TableKeepsBluntTipsAndInterpolatesTheData) {
    // 41 rows of the ellipse r = b sqrt(1 - u^2), L = 2, b = 0.2
    std::vector<double> x, r;
    for (int i = 0; i <= 40; ++i) {
        const double xi = 2.0 * (1 - std::cos(pi * i / 40)) / 2 + 3.0; // shifted: nose at 3
        const double u = xi - 3.0 - 1.0;
        x.push_back(xi);
        r.push_back(0.2 * std::sqrt(std::max(0.0, 1 - u * u)));
    }
    const auto p = makeTableProfile(x, r, "test");
    EXPECT_NEAR(p->length(), 2.0, 1e-14);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(p->at(x[i] - 3.0).r, r[i], 1e-14);
    const auto exact = makeEllipsoidProfile(2.0, 0.4);
    double maxErr = 0, maxR = 0;
    for (int i = 0; i <= 1000; ++i) {
        const double xi = 2.0 * i / 1000;
        maxErr = std::max(maxErr, std::abs(p->at(xi).r - exact->at(xi).r));
        maxR = std::max(maxR, p->at(xi).r);
    }
    EXPECT_LT(maxErr, 2e-3 * 0.2); // r^2 of an ellipse is a parabola: the cubic nearly hits it
    EXPECT_LE(maxR, 0.2 + 1e-12);  // shape-preserving: no overshoot of the data's maximum
    EXPECT_TRUE(std::isinf(p->at(0).drdx) && p->at(0).drdx > 0); // blunt nose stays blunt
    EXPECT_TRUE(std::isinf(p->at(2).drdx) && p->at(2).drdx < 0);
}

TEST(HullProfiles, BadTablesThrowWithTheirRow) {
    expectMeshError(
        [] {
            makeTableProfile({0, 1, 0.5, 2}, {0, 1, 1, 0}, "t");
        },
        "row 3: x = 0.5 is not greater than the previous x = 1");
    expectMeshError(
        [] {
            makeTableProfile({0, 1, 2}, {0, -1, 0}, "t");
        },
        "row 2: r = -1 is negative");
    expectMeshError(
        [] {
            makeTableProfile({0, 1, 2, 3}, {0, 1, 0, 0}, "t");
        },
        "row 3: r = 0 inside the table");
    expectMeshError([] { makeTableProfile({0, 1}, {0, 0}, "t"); }, "at least 3");
    expectMeshError(
        [] {
            makeTableProfile({0, 1, 2}, {0, std::nan(""), 0}, "t");
        },
        "not a finite number");

    const auto dir = std::filesystem::temp_directory_path() / "freerun_test_mesh_hull";
    std::filesystem::create_directories(dir);
    const auto good = dir / "good.csv", bad = dir / "bad.csv";
    {
        std::ofstream(good) << "# hull\nx, r\n0, 0\n0.5, 0.1\n1.0, 0.1\n1.5, 0\n";
        std::ofstream(bad) << "x,r\n0,0\n0.5,0.1,7\n1,0\n";
    }
    const auto p = readTableProfile(good, 2.0);
    EXPECT_NEAR(p->length(), 3.0, 1e-15);
    EXPECT_NEAR(p->at(1.5).r, 0.2, 1e-15);
    expectMeshError([&] { readTableProfile(bad); }, "bad.csv:3: found '0.5,0.1,7'");
    expectMeshError([&] { readTableProfile(dir / "missing.csv"); }, "cannot open");
    std::filesystem::remove_all(dir);
}

// ---- volume and area -------------------------------------------------------------------

TEST(HullMesh, EllipsoidVolumeAndAreaWithinATenthOfAPercent) {
    const double L = 2.0, D = 0.4, a = 1.0, b = 0.2, e = std::sqrt(1 - b * b / (a * a));
    const double V = pi / 6 * L * D * D;
    const double S = 2 * pi * b * b * (1 + a / (b * e) * std::asin(e));
    const Mesh m = makeHullOfRevolution(fineSurface(makeEllipsoidProfile(L, D)));
    const Enclosed got = enclosed(m);
    std::printf("ellipsoid: volume %.7f m3 (exact %.7f, %+.4f %%), area %.7f m2 (exact %.7f, "
                "%+.4f %%)\n",
                got.volume, V, 100 * (got.volume / V - 1), got.area, S, 100 * (got.area / S - 1));
    // Tolerance 0.1 %: the inscribed facets' error at 128 cells around, (2 pi/128)^2 / 6
    // = 0.04 % of the volume, with room for the meridian's chords.
    EXPECT_NEAR(got.volume / V, 1.0, 1e-3);
    EXPECT_NEAR(got.area / S, 1.0, 1e-3);
    const Enclosed q = quadrature(*makeEllipsoidProfile(L, D));
    EXPECT_NEAR(q.volume / V, 1.0, 1e-8);
    EXPECT_NEAR(q.area / S, 1.0, 1e-6);
}

// The fine-surface mesh's enclosed volume and wetted area against quadrature of its profile,
// within 0.1 % (the facets' error, see fineSurface).
Enclosed expectMatchesQuadrature(const char* label, const HullProfilePtr& p) {
    const Enclosed q = quadrature(*p);
    const Enclosed got = enclosed(makeHullOfRevolution(fineSurface(p)));
    std::printf("%s: volume %.7f m3 (quadrature %.7f, %+.4f %%), area %.7f m2 (quadrature "
                "%.7f, %+.4f %%)\n",
                label, got.volume, q.volume, 100 * (got.volume / q.volume - 1), got.area, q.area,
                100 * (got.area / q.area - 1));
    EXPECT_NEAR(got.volume / q.volume, 1.0, 1e-3) << label;
    EXPECT_NEAR(got.area / q.area, 1.0, 1e-3) << label;
    return q;
}

TEST(HullMesh, SuboffVolumeAndAreaWithinATenthOfAPercent) {
    // Reference: quadrature of the profile, checked against an independent transcription of
    // Table 1 (Simpson's rule with 2e5 panels, substitution at the bow tip): V = 0.699211 m3,
    // S = 5.98827 m2; the wetted area is the 5.988 m2 quoted for the bare hull.
    const Enclosed q = expectMatchesQuadrature("SUBOFF", makeSuboffProfile());
    EXPECT_NEAR(q.volume, 0.699211, 2e-6);
    EXPECT_NEAR(q.area, 5.98827, 2e-5);
}

TEST(HullMesh, Remus100VolumeAndArea) {
    // the flat end faces are meshed exactly (the rims are rings of nodes)
    expectMatchesQuadrature("REMUS 100", makeMyringProfile(MyringParameters::remus100()));
}

// ---- quality, patches, closure ------------------------------------------------------------

struct Case {
    const char* name;
    std::function<HullProfilePtr()> profile;
};

class DefaultHullMesh : public ::testing::TestWithParam<std::tuple<int, HullFarField>> {};

TEST_P(DefaultHullMesh, IsValidClosedAndWithinCheckMeshLimits) {
    const Case cases[] = {
        {"ellipsoid", [] { return makeEllipsoidProfile(2.0, 0.4); }},
        {"REMUS 100", [] { return makeMyringProfile(MyringParameters::remus100()); }},
        {"SUBOFF", [] { return makeSuboffProfile(); }}};
    const auto [which, far] = GetParam();
    const Case& c = cases[which];
    HullSpec s; // the defaults, with a first cell for y+ ~ 1 at Re ~ 1e7
    s.profile = c.profile();
    s.farField = far;
    s.firstCellHeight = 2e-6 * s.profile->length();
    const Mesh m = makeHullOfRevolution(s);
    const QualityReport r = checkHullQuality(m); // throws if a check fails
    const std::string label =
        std::string(c.name) + (far == HullFarField::sphere ? ", sphere" : ", box");
    report(label.c_str(), r);

    const int N = s.cellsAround, n = N / 4;
    EXPECT_EQ(m.nCells, (N * s.cellsAlong + 2 * n * n) * s.cellsNormal);
    EXPECT_EQ(r.hexahedra, m.nCells);
    EXPECT_EQ(r.nonPositiveVolumeCells, 0);
    EXPECT_EQ(r.openCells, 0);
    EXPECT_LE(r.maxNonOrthogonality, 70.0);

    // patches in the documented order and types
    const std::vector<std::string> names =
        far == HullFarField::sphere
            ? std::vector<std::string>{"hull", "farfield"}
            : std::vector<std::string>{"hull", "inlet", "outlet", "farfield"};
    ASSERT_EQ(m.patches.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(m.patches[i].name, names[i]);
    EXPECT_EQ(m.patches[0].type, PatchType::wall);
    for (std::size_t i = 1; i < names.size(); ++i) EXPECT_EQ(m.patches[i].type, PatchType::patch);
    EXPECT_EQ(m.patches[0].size, N * s.cellsAlong + 2 * n * n);

    // closed: the cells fill exactly the space between the far-field surface and the hull
    double outer = 0;
    for (std::size_t i = 1; i < names.size(); ++i) outer -= enclosed(m, names[i]).volume;
    const double hull = enclosed(m).volume;
    EXPECT_NEAR(r.totalVolume / (outer - hull), 1.0, 1e-10);
    const double L = s.profile->length();
    if (far == HullFarField::box) {
        const double box = (s.upstream + 1 + s.downstream) * L * std::pow(2 * s.halfWidth * L, 2);
        EXPECT_NEAR(outer / box, 1.0, 1e-12);
        EXPECT_NEAR(r.boundsMin.x(), -s.upstream * L, 1e-12 * L);
        EXPECT_NEAR(r.boundsMax.x(), (1 + s.downstream) * L, 1e-12 * L);
        EXPECT_NEAR(r.boundsMax.y(), s.halfWidth * L, 1e-12 * L);
    } else {
        // inscribed polyhedron of the sphere: a little less than 4/3 pi R^3
        const double R = s.farFieldRadius * L, ball = 4.0 / 3 * pi * R * R * R;
        EXPECT_LT(outer, ball);
        EXPECT_GT(outer, 0.98 * ball);
    }
}

INSTANTIATE_TEST_SUITE_P(Profiles, DefaultHullMesh,
                         ::testing::Combine(::testing::Values(0, 1, 2),
                                            ::testing::Values(HullFarField::sphere,
                                                              HullFarField::box)));

// ---- first cell and y+ -------------------------------------------------------------------

TEST(HullMesh, FirstCellHeightFromTargetYPlus) {
    // Schlichting's Cf = (2 log10 Re - 0.65)^-2.3 at U = 2 m/s, L = 4.356 m, nu = 1e-6 m2/s:
    // Re = 8.712e6, Cf = 2.63266e-3, u_tau = 0.0725625 m/s, y(y+ = 1) = 1.378122e-5 m
    const double h = firstCellHeightForYPlus(1.0, 2.0, 4.356, 1e-6);
    EXPECT_NEAR(h, 1.378122e-5, 1e-10);
    EXPECT_NEAR(firstCellHeightForYPlus(30.0, 2.0, 4.356, 1e-6), 30 * h, 1e-15);
    expectMeshError([] { firstCellHeightForYPlus(1, -2, 4, 1e-6); }, "speed = -2");
    expectMeshError([] { firstCellHeightForYPlus(0, 2, 4, 1e-6); }, "target y+ = 0");

    for (HullFarField far : {HullFarField::sphere, HullFarField::box}) {
        HullSpec s;
        s.profile = makeEllipsoidProfile(2.0, 0.4);
        s.farField = far;
        s.cellsAround = 16;
        s.cellsAlong = 32;
        s.cellsNormal = 24;
        s.firstCellHeight = firstCellHeightForYPlus(1.0, 2.0, 2.0, 1e-6);
        const Mesh m = makeHullOfRevolution(s);
        // wall node i and its first-layer node nSurface + i (documented numbering); the wall
        // normal there from the hull faces around the node
        const int N = s.cellsAround, n = N / 4;
        const std::size_t nSurf = static_cast<std::size_t>(N) * (s.cellsAlong + 1) +
                                  2 * static_cast<std::size_t>(n - 1) * (n - 1);
        std::vector<Vec3> normal(nSurf, Vec3::Zero());
        const Patch& hull = m.patch("hull");
        for (Label f = hull.start; f < hull.start + hull.size; ++f)
            for (Label p : m.face(f)) normal[static_cast<std::size_t>(p)] -= m.Sf[f];
        double worstLength = 0, worstHeight = 0;
        for (std::size_t i = 0; i < nSurf; ++i) {
            const Vec3 step = m.points[nSurf + i] - m.points[i];
            worstLength = std::max(worstLength, std::abs(step.norm() / s.firstCellHeight - 1));
            const double height = step.dot(normal[i].normalized());
            worstHeight = std::max(worstHeight, std::abs(height / s.firstCellHeight - 1));
        }
        std::printf("first cell height %.4g m: largest deviation of the first step %.3f %%, of "
                    "its height normal to the facets %.3f %%\n",
                    s.firstCellHeight, 100 * worstLength, 100 * worstHeight);
        // the first step is h1 along the exact normal; its height over the facets differs by
        // 1 - cos of the angle between exact and facet normals (largest at the coarse caps)
        EXPECT_LT(worstLength, 1e-3);
        EXPECT_LT(worstHeight, 0.03);
    }
}

TEST(HullMesh, InvalidSpecsThrowNamingTheParameter) {
    HullSpec s;
    s.profile = makeEllipsoidProfile(2.0, 0.4);
    s.cellsAround = 30;
    expectMeshError([&] { makeHullOfRevolution(s); }, "cellsAround = 30");
    s.cellsAround = 32;
    s.cellsAlong = 6;
    expectMeshError([&] { makeHullOfRevolution(s); }, "cellsAlong = 6");
    s.cellsAlong = 64;
    s.firstCellHeight = 0.05;
    expectMeshError([&] { makeHullOfRevolution(s); }, "firstCellHeight = 0.05");
    s.firstCellHeight = 1e-4;
    s.farFieldRadius = 0.5;
    expectMeshError([&] { makeHullOfRevolution(s); }, "farFieldRadius = 0.5");
    s.profile = nullptr;
    expectMeshError([&] { makeHullOfRevolution(s); }, "no hull profile");
}

// ---- deck -------------------------------------------------------------------------------

namespace {

const std::filesystem::path deckDir =
    std::filesystem::path(FREERUN_SOURCE_DIR) / "tests" / "data" / "deck";

// A deck around a mesh section given as YAML flow-map entries.
std::string hullDeck(const std::string& meshKeys) {
    return "mesh: {type: hull, " + meshKeys +
           "}\nfluid: {density: 1000, kinematic_viscosity: 1e-6}\n"
           "boundary: {hull: {type: wall}, farfield: {type: slip}}\n";
}

void expectDeckError(const std::string& meshKeys, const std::string& fragment) {
    try {
        freerun::io::Deck::parse(hullDeck(meshKeys), "hull.yaml");
        ADD_FAILURE() << "no DeckError for {" << meshKeys << "}";
    } catch (const freerun::io::DeckError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << "message '" << e.what() << "' does not mention '" << fragment << "'";
    }
}

} // namespace

TEST(HullDeck, KeysMustFitTheProfile) {
    EXPECT_NO_THROW(freerun::io::Deck::parse(
        hullDeck("profile: ellipsoid, length: 2, diameter: 0.4, first_cell_height: 1e-4"),
        "hull.yaml"));
    EXPECT_NO_THROW(freerun::io::Deck::parse(
        hullDeck("profile: suboff, length: 2, target_yplus: 1, speed: 2"), "hull.yaml"));
    expectDeckError("profile: ellipsoid, length: 2, first_cell_height: 1e-4",
                    "mesh.diameter for profile ellipsoid");
    expectDeckError("profile: suboff, diameter: 0.5, first_cell_height: 1e-4",
                    "no diameter: it is set by the suboff profile");
    expectDeckError("profile: myring, length: 1, first_cell_height: 1e-4", "no length");
    expectDeckError("profile: suboff, myring: {a: 0.2}, first_cell_height: 1e-4",
                    "mesh.myring only with profile myring");
    expectDeckError("profile: table, first_cell_height: 1e-4", "mesh.table for profile table");
    expectDeckError("profile: suboff", "neither first_cell_height nor target_yplus");
    expectDeckError("profile: suboff, first_cell_height: 1e-4, target_yplus: 1",
                    "both first_cell_height and target_yplus");
    expectDeckError("profile: suboff, target_yplus: 1", "target_yplus without speed");
    expectDeckError("profile: suboff, cells_around: 30, first_cell_height: 1e-4",
                    "a multiple of 4");
}

TEST(HullDeck, FreerunMeshBuildsTheExampleDeck) {
    const auto dir = scratch("hull_mesh");
    const auto deck = (deckDir / "hull.yaml").string();
    const auto r = runFreerun("mesh " + deck + " --set output.directory=" + dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Mesh OK."), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("cells:            13056"), std::string::npos) << r.output;
    for (const char* patch : {"hull", "inlet", "outlet", "farfield"})
        EXPECT_NE(r.output.find(patch), std::string::npos) << patch;
    EXPECT_TRUE(std::filesystem::exists(dir / "mesh.vtu"));

    // a table profile read relative to the deck, and its errors pointing at the file key
    writeFile(dir / "body.csv", "x, r\n0, 0\n0.1, 0.08\n0.5, 0.1\n0.9, 0.08\n1.0, 0\n");
    writeFile(dir / "table.yaml",
              hullDeck("profile: table, table: {file: body.csv}, cells_around: 16, "
                       "cells_along: 32, cells_normal: 8, first_cell_height: 1e-3"));
    const auto t = runFreerun("mesh " + (dir / "table.yaml").string() +
                              " --set output.directory=" + (dir / "out").string());
    EXPECT_EQ(t.exitCode, 0) << t.output;
    writeFile(dir / "body.csv", "x, r\n0, 0\n0.5, 0.1\n0.4, 0.1\n1.0, 0\n");
    const auto bad = runFreerun("check " + (dir / "table.yaml").string());
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("mesh.table.file"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("row 3: x = 0.4 is not greater than the previous x = 0.5"),
              std::string::npos)
        << bad.output;
}

// Few cells along a body with many around: the band between the caps may have two cells or
// fewer, whose sizes no growth ratio can make fill it (the search for the ratio never
// ended: the mesh of 24 around and 8 along hung). The mesh is built, closed and of the
// body's volume within its faceting.
TEST(HullMesh, FewCellsAlongAndManyAroundStillBuild) {
    HullSpec spec;
    spec.profile = makeEllipsoidProfile(1.0, 1.0);
    spec.cellsAround = 24;
    spec.cellsAlong = 8;
    spec.cellsNormal = 8;
    spec.firstCellHeight = 0.01;
    spec.farField = HullFarField::sphere;
    spec.farFieldRadius = 4.0;
    const Mesh m = makeHullOfRevolution(spec);
    EXPECT_GT(m.nCells, 0);
    const Enclosed e = enclosed(m);
    EXPECT_NEAR(e.volume, M_PI / 6, 0.05 * M_PI / 6);
}

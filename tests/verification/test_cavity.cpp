// Lid-driven cavity against Ghia, Ghia & Shin (1982), Tables I-II (data copied into
// tests/data/ghia1982-cavity.csv). 129x129 cells, lid speed 1, side 1.
#include "mesh/generators/BoxMesh.hpp"
#include "solver/flow/IncompressibleFlow.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace freerun;
using core::BcKind;
using mesh::Label;
using mesh::Vec3;

namespace {

struct RefPoint {
    double coord, value;
};

std::vector<RefPoint> ghia(int re, const std::string& line) {
    std::ifstream in(std::string(FREERUN_SOURCE_DIR) + "/tests/data/ghia1982-cavity.csv");
    EXPECT_TRUE(in.good());
    std::vector<RefPoint> out;
    std::string s;
    while (std::getline(in, s)) {
        if (s.empty() || s[0] == '#' || s.rfind("Re", 0) == 0) continue;
        std::stringstream ss(s);
        std::string a, b, c, d;
        std::getline(ss, a, ',');
        std::getline(ss, b, ',');
        std::getline(ss, c, ',');
        std::getline(ss, d, ',');
        if (std::stoi(a) == re && b == line) out.push_back({std::stod(c), std::stod(d)});
    }
    return out;
}

// Linear interpolation of a cell-centre profile including the wall values.
double sample(const std::vector<double>& pos, const std::vector<double>& val, double x) {
    for (std::size_t i = 0; i + 1 < pos.size(); ++i)
        if (x >= pos[i] && x <= pos[i + 1])
            return val[i] + (val[i + 1] - val[i]) * (x - pos[i]) / (pos[i + 1] - pos[i]);
    return x <= pos.front() ? val.front() : val.back();
}

void runCavity(int re, double tolU, int maxIter) {
    const int n = 129;
    mesh::BoxSpec spec;
    spec.cells = {n, n, 1};
    spec.max = Vec3(1, 1, 0.1);
    spec.twoD = true;
    spec.patchNames = {"walls", "walls", "walls", "lid", "frontAndBack", "frontAndBack"};
    spec.patchTypes = {mesh::PatchType::wall, mesh::PatchType::wall,  mesh::PatchType::wall,
                       mesh::PatchType::wall, mesh::PatchType::empty, mesh::PatchType::empty};
    const mesh::Mesh m = mesh::makeBox(spec);

    flow::FlowSettings s;
    s.nu = 1.0 / re;
    s.algorithm = flow::Algorithm::simplec;
    s.alphaU = 0.9;
    s.alphaP = 1.0;
    s.nonOrthCorrectors = 0;
    s.convection = core::ConvectionScheme::linearUpwind;
    flow::IncompressibleFlow solver(m, s);
    const auto lid = static_cast<std::size_t>(m.patchIndex("lid"));
    const auto walls = static_cast<std::size_t>(m.patchIndex("walls"));
    solver.U.setPatch(lid, BcKind::fixedValue, Vec3(1, 0, 0));
    solver.U.setPatch(walls, BcKind::fixedValue, Vec3::Zero());
    solver.initialise();
    int it = 0;
    flow::Residuals r;
    for (it = 1; it <= maxIter; ++it) {
        r = solver.iterate();
        if (r.max() < 1e-7) break;
    }
    std::printf("Re %d: %d iterations, residuals U %.2e %.2e p %.2e\n", re, it, r.Ux, r.Uy, r.p);
    EXPECT_LT(r.max(), 1e-5) << "not converged";

    // centreline profiles: u(y) along x = 0.5, v(x) along y = 0.5 (cell column/row 64)
    std::vector<double> y{0}, u{0}, x{0}, v{0};
    for (int j = 0; j < n; ++j) {
        const Label c = j * n + 64;
        y.push_back(m.C[c].y());
        u.push_back(solver.U.cells[c].x());
    }
    y.push_back(1);
    u.push_back(1);
    for (int i = 0; i < n; ++i) {
        const Label c = 64 * n + i;
        x.push_back(m.C[c].x());
        v.push_back(solver.U.cells[c].y());
    }
    x.push_back(1);
    v.push_back(0);
    double eu = 0, ev = 0;
    for (auto [c, val] : ghia(re, "u_vertical")) eu = std::max(eu, std::abs(sample(y, u, c) - val));
    for (auto [c, val] : ghia(re, "v_horizontal"))
        ev = std::max(ev, std::abs(sample(x, v, c) - val));
    std::printf("Re %d: max |u - u_Ghia| = %.4f, max |v - v_Ghia| = %.4f\n", re, eu, ev);
    EXPECT_LE(eu, tolU);
    EXPECT_LE(ev, tolU);
}

} // namespace

TEST(Cavity, Re100MatchesGhia) {
    runCavity(100, 0.01, 5000);
}
TEST(Cavity, Re1000MatchesGhia) {
    runCavity(1000, 0.02, 10000);
}

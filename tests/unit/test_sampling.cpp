// Point sampling (solver/core/Sampling): gradient reconstruction is exact for linear fields
// anywhere inside a skewed mesh, points on walls read the wall value, and line points.

#include "mesh/generators/BoxMesh.hpp"
#include "solver/core/Sampling.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace freerun;
using namespace freerun::core;

namespace {

mesh::Mesh perturbedBox() {
    mesh::BoxSpec s;
    s.min = Vec3(-1, 0, 0);
    s.max = Vec3(1, 1, 0.5);
    s.cells = {10, 6, 4};
    s.perturbation = 0.2;
    return mesh::makeBox(s);
}

const Vec3 kGrad(2.0, -3.0, 0.5);
double linear(const Vec3& x) {
    return 1.0 + kGrad.dot(x);
}

ScalarField linearField(const Mesh& m) {
    ScalarField x("x", m);
    for (Label c = 0; c < m.nCells; ++c) x.cells[c] = linear(m.C[c]);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        x.patches[p].kind = BcKind::fixedValue;
        const auto& pa = m.patches[p];
        for (Label i = 0; i < pa.size; ++i) x.patches[p].value[i] = linear(m.Cf[pa.start + i]);
    }
    x.correctBoundary();
    return x;
}

} // namespace

TEST(Sampling, LinearFieldIsExactAtRandomInteriorPoints) {
    const Mesh m = perturbedBox();
    const ScalarField x = linearField(m);
    const auto g = GradientScheme(m, GradientMethod::leastSquares)(x);
    const PointLocator loc(m);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0;
    int nearWall = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        // strictly inside, including points close to walls and corners
        const Vec3 p(-1 + 2 * u(rng), u(rng), 0.5 * u(rng));
        if (loc.nearest(p) < 0) ++nearWall;
        worst = std::max(worst, std::abs(sampleAt(loc, x, g, p) - linear(p)));
    }
    std::printf("linear field at %d random points of a perturbed box: max error %.3e (%d "
                "points nearest to a boundary face centre)\n",
                n, worst, nearWall);
    EXPECT_GT(nearWall, 0); // the test covers the wall-side branch
    EXPECT_LT(worst, 1e-10);

    // vector fields reconstruct with the Jacobian the same way
    VectorField U("U", m);
    auto uf = [](const Vec3& p) { return Vec3(p.y(), -p.x() + 2 * p.z(), 3.0); };
    for (Label c = 0; c < m.nCells; ++c) U.cells[c] = uf(m.C[c]);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        U.patches[p].kind = BcKind::fixedValue;
        const auto& pa = m.patches[p];
        for (Label i = 0; i < pa.size; ++i) U.patches[p].value[i] = uf(m.Cf[pa.start + i]);
    }
    U.correctBoundary();
    const auto gU = GradientScheme(m, GradientMethod::leastSquares)(U);
    double worstU = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 p(-1 + 2 * u(rng), u(rng), 0.5 * u(rng));
        worstU = std::max(worstU, (sampleAt(loc, U, gU, p) - uf(p)).norm());
    }
    EXPECT_LT(worstU, 1e-10);
}

TEST(Sampling, PointsOnAWallReadTheWallValue) {
    const Mesh m = perturbedBox();
    // a field that varies inside, with a uniform fixed value on the wall x = -1 (no-slip-like:
    // the cell next to it holds something else)
    ScalarField x = linearField(m);
    const auto wall = static_cast<std::size_t>(m.patchIndex("xmin"));
    x.setPatch(wall, BcKind::fixedValue, 42.0);
    x.correctBoundary();
    const auto g = GradientScheme(m, GradientMethod::leastSquares)(x);
    const PointLocator loc(m);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        const Vec3 p(-1.0, u(rng), 0.5 * u(rng));
        EXPECT_DOUBLE_EQ(sampleAt(loc, x, g, p), 42.0) << p.transpose();
    }
    // face centres of every wall read exactly their face value
    const ScalarField xl = linearField(m);
    const auto gl = GradientScheme(m, GradientMethod::leastSquares)(xl);
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f)
        EXPECT_DOUBLE_EQ(sampleAt(loc, xl, gl, m.Cf[f]), xl.bface(f));
}

TEST(Sampling, LinePointsAreEvenAndInclusive) {
    const Vec3 a(0, 1, 2), b(3, -1, 2);
    const auto pts = linePoints(a, b, 7);
    ASSERT_EQ(pts.size(), 7u);
    EXPECT_EQ(pts.front(), a);
    EXPECT_LT((pts.back() - b).norm(), 1e-15);
    for (std::size_t i = 1; i < pts.size(); ++i)
        EXPECT_NEAR((pts[i] - pts[i - 1]).norm(), (b - a).norm() / 6, 1e-14);
    const auto one = linePoints(a, b, 1);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0], a);
    EXPECT_TRUE(linePoints(a, b, 0).empty());
}

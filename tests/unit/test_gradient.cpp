// Cell gradients (solver/core/Gradient): exactness of least squares and Gauss on linear
// fields, the 2D projection, the Jacobian layout of vector gradients, the bounds the
// Barth-Jespersen and Venkatakrishnan limiters promise, and what each least-squares
// weighting does on curved wall layers (the measure behind the auto schemes).

#include "mesh/generators/BoxMesh.hpp"
#include "mesh/generators/CylinderOGrid.hpp"
#include "mesh/generators/HullOfRevolution.hpp"
#include "solver/core/Gradient.hpp"

#include "SampledField.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>

using namespace freerun;
using namespace freerun::core;
using Mat3 = Eigen::Matrix3d;

namespace {

mesh::Mesh box(std::array<int, 3> n, double perturbation, bool twoD = false) {
    mesh::BoxSpec s;
    s.cells = n;
    s.perturbation = perturbation;
    s.twoD = twoD;
    return mesh::makeBox(s);
}

using freerun::testing::sampled;

bool isBoundaryCell(const Mesh& m, Label c, std::vector<char>& cache) {
    if (cache.empty()) {
        cache.assign(static_cast<std::size_t>(m.nCells), 0);
        for (const auto& p : m.patches)
            if (p.type != mesh::PatchType::empty)
                for (Label f = p.start; f < p.start + p.size; ++f) cache[m.owner[f]] = 1;
    }
    return cache[c] != 0;
}

const Vec3 kGrad(2.0, -3.0, 0.5);
double linear(const Vec3& x) {
    return 1.0 + kGrad.dot(x);
}

} // namespace

TEST(Gradient, LeastSquaresExactForLinearFieldOnPerturbedBox) {
    const Mesh m = box({8, 8, 8}, 0.2);
    const ScalarField x = sampled<double>(m, linear);
    const auto g = GradientScheme(m, GradientMethod::leastSquares)(x);
    double err = 0;
    for (Label c = 0; c < m.nCells; ++c) err = std::max(err, (g[c] - kGrad).norm());
    std::printf("least squares, perturbed 8^3 box: max |g - g_exact| = %.3e (all cells)\n", err);
    // first-order exact by construction; round-off of a 3x3 solve with |g| ~ 3
    EXPECT_LT(err, 1e-12);
}

// The momentum predictor takes grad U of two schemes from one pass over the faces; the
// converged results and restarts stay the same only if each is what the scheme gives alone,
// to the last bit.
TEST(Gradient, TwoSchemesAtOnceEqualEachAloneBitForBit) {
    auto f = [](const Vec3& p) { return std::sin(3.0 * p.x()) * std::cos(2.0 * p.y()) + p.z(); };
    auto u = [&](const Vec3& p) -> Vec3 { return {f(p), p.x() * p.y(), std::exp(p.z() - p.x())}; };
    const GradientMethod methods[] = {GradientMethod::gauss, GradientMethod::leastSquares,
                                      GradientMethod::leastSquaresWeighted};
    const GradientLimiter limiters[] = {GradientLimiter::none, GradientLimiter::barthJespersen,
                                        GradientLimiter::venkatakrishnan};
    auto same = [](const auto& x, const auto& y) {
        return x.size() == y.size() &&
               std::equal(x.begin(), x.end(), y.begin(), [](const auto& p, const auto& q) {
                   return std::memcmp(p.data(), q.data(), sizeof(p)) == 0;
               });
    };
    for (const bool twoD : {false, true}) {
        const Mesh m = twoD ? box({9, 8, 1}, 0.2, true) : box({7, 6, 5}, 0.25);
        const ScalarField s = sampled<double>(m, f);
        const VectorField U = sampled<Vec3>(m, u);
        for (auto ma : methods)
            for (auto mb : methods)
                for (auto la : limiters)
                    for (auto lb : limiters) {
                        const GradientScheme a(m, ma, la), b(m, mb, lb);
                        const auto [sa, sb] = gradients(a, b, s);
                        const auto [ua, ub] = gradients(a, b, U);
                        const std::string what = std::to_string(int(ma)) + std::to_string(int(la)) +
                                                 " with " + std::to_string(int(mb)) +
                                                 std::to_string(int(lb)) + (twoD ? " 2D" : " 3D");
                        EXPECT_TRUE(same(sa, a(s))) << what;
                        EXPECT_TRUE(same(sb, b(s))) << what;
                        EXPECT_TRUE(same(ua, a(U))) << what;
                        EXPECT_TRUE(same(ub, b(U))) << what;
                    }
    }
}

// The flow reuses grad p while p has not changed; any change of a cell, ghost or boundary
// value, or a moved mesh, must show.
TEST(Gradient, SnapshotTellsAnyChangeOfTheValuesOrTheGeometry) {
    Mesh m = box({4, 3, 2}, 0.1);
    ScalarField x = sampled<double>(m, linear);
    FieldSnapshot<double> s;
    EXPECT_FALSE(s.matches(x)); // nothing taken yet
    s.take(x);
    EXPECT_TRUE(s.matches(x));
    x.cells[5] = std::nextafter(x.cells[5], 1e300);
    EXPECT_FALSE(s.matches(x));
    s.take(x);
    x.boundary.back() = -x.boundary.back();
    EXPECT_FALSE(s.matches(x));
    s.take(x);
    EXPECT_TRUE(s.matches(x));
    ++m.geometryVersion;
    EXPECT_FALSE(s.matches(x));
    s.take(x);
    s.clear();
    EXPECT_FALSE(s.matches(x));
}

TEST(Gradient, GaussExactForLinearFieldOnUniformBoxNotOnPerturbed) {
    const Mesh m = box({6, 7, 5}, 0.0);
    const ScalarField x = sampled<double>(m, linear);
    const auto g = GradientScheme(m, GradientMethod::gauss)(x);
    std::vector<char> bc;
    double errInterior = 0, errBoundary = 0;
    for (Label c = 0; c < m.nCells; ++c) {
        double& slot = isBoundaryCell(m, c, bc) ? errBoundary : errInterior;
        slot = std::max(slot, (g[c] - kGrad).norm());
    }
    std::printf("gauss, uniform box: interior %.3e, boundary cells (exact face values) %.3e\n",
                errInterior, errBoundary);
    EXPECT_LT(errInterior, 1e-12);
    // with exact boundary values the face values are exact everywhere, so boundary cells too
    EXPECT_LT(errBoundary, 1e-12);

    // On a skewed mesh the weight-interpolated face value is not the value at the face
    // centre, so Gauss loses exactness: this is why least squares is the skewed-mesh choice.
    const Mesh mp = box({8, 8, 8}, 0.2);
    const ScalarField xp = sampled<double>(mp, linear);
    const auto gp = GradientScheme(mp, GradientMethod::gauss)(xp);
    double errP = 0;
    for (Label c = 0; c < mp.nCells; ++c) errP = std::max(errP, (gp[c] - kGrad).norm());
    std::printf("gauss, perturbed 8^3 box: max |g - g_exact| = %.3e\n", errP);
    EXPECT_GT(errP, 1e-3);
}

TEST(Gradient, TwoDimensionalMeshHasNoZComponent) {
    const Mesh m = box({10, 9, 1}, 0.2, true);
    ASSERT_EQ(m.dimension, 2);
    // a z term in the field must not leak into the gradient of a 2D mesh
    auto f = [](const Vec3& p) { return 1.0 + 2.0 * p.x() - 3.0 * p.y() + 7.0 * p.z(); };
    const ScalarField x = sampled<double>(m, f);
    for (auto method : {GradientMethod::leastSquares, GradientMethod::gauss}) {
        const auto g = GradientScheme(m, method)(x);
        double errXY = 0;
        for (Label c = 0; c < m.nCells; ++c) {
            EXPECT_EQ(g[c].z(), 0.0);
            errXY = std::max(errXY, std::hypot(g[c].x() - 2.0, g[c].y() + 3.0));
        }
        if (method == GradientMethod::leastSquares) {
            EXPECT_LT(errXY, 1e-12);
        }
    }
}

TEST(Gradient, VectorGradientIsJacobianTransposeLayout) {
    // u = A x + b, so d u_j / d x_i = A(j, i) and the documented layout G(i, j) = d u_j/d x_i
    // means G = A^T.
    Mat3 A;
    A << 1.0, 2.0, 3.0, 4.0, -1.0, 0.5, -2.0, 3.0, 1.0;
    const Vec3 b(0.3, -0.2, 1.0);
    auto u = [&](const Vec3& p) -> Vec3 { return A * p + b; };
    const Mat3 expected = A.transpose();
    {
        const Mesh m = box({7, 6, 5}, 0.2);
        const VectorField U = sampled<Vec3>(m, u);
        const auto g = GradientScheme(m, GradientMethod::leastSquares)(U);
        double err = 0;
        for (Label c = 0; c < m.nCells; ++c) err = std::max(err, (g[c] - expected).norm());
        EXPECT_LT(err, 1e-12);
        // the directional derivative reconstructs the field: u(C + r) = u(C) + G^T r
        const Vec3 r(0.01, -0.02, 0.03);
        EXPECT_LT((U.cells[0] + dotGrad(r, g[0]) - u(m.C[0] + r)).norm(), 1e-13);
    }
    {
        const Mesh m = box({5, 5, 5}, 0.0);
        const VectorField U = sampled<Vec3>(m, u);
        const auto g = GradientScheme(m, GradientMethod::gauss)(U);
        double err = 0;
        for (Label c = 0; c < m.nCells; ++c) err = std::max(err, (g[c] - expected).norm());
        EXPECT_LT(err, 1e-12);
    }
}

namespace {

// Min/max over the cell, its face neighbours and its boundary-face values (the set the
// limiters bound by), and the worst excursion of phi_c + g.(Cf - C) outside it, per cell.
struct Excursion {
    double maxOvershoot = 0; ///< worst (reconstructed - bound) over all faces
    double maxRatio = 0;     ///< worst overshoot / sqrt(V_c / 8) (Venkatakrishnan bound)
};

Excursion excursion(const Mesh& m, const ScalarField& x, const std::vector<Vec3>& g) {
    std::vector<double> lo = x.cells, hi = x.cells;
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        lo[o] = std::min(lo[o], x.cells[n]);
        hi[o] = std::max(hi[o], x.cells[n]);
        lo[n] = std::min(lo[n], x.cells[o]);
        hi[n] = std::max(hi[n], x.cells[o]);
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        lo[m.owner[f]] = std::min(lo[m.owner[f]], x.bface(f));
        hi[m.owner[f]] = std::max(hi[m.owner[f]], x.bface(f));
    }
    Excursion e;
    auto check = [&](Label c, const Vec3& r) {
        const double v = x.cells[c] + g[c].dot(r);
        const double out = std::max(v - hi[c], lo[c] - v);
        e.maxOvershoot = std::max(e.maxOvershoot, out);
        e.maxRatio = std::max(e.maxRatio, out / std::sqrt(m.V[c] / 8));
    };
    for (Label f = 0; f < m.nFaces(); ++f) {
        check(m.owner[f], m.Cf[f] - m.C[m.owner[f]]);
        if (f < m.nInternalFaces()) check(m.neighbour[f], m.Cf[f] - m.C[m.neighbour[f]]);
    }
    return e;
}

double step(const Vec3& p) {
    return p.x() + 0.7 * p.y() + 0.3 * p.z() > 0.9 ? 1.0 : 0.0;
}

} // namespace

TEST(Gradient, LimitersBoundFaceReconstructionOfAStep) {
    const Mesh m = box({10, 10, 10}, 0.2);
    const ScalarField x = sampled<double>(m, step);
    const auto e0 = excursion(m, x, GradientScheme(m, GradientMethod::leastSquares)(x));
    const auto eBJ = excursion(
        m, x, GradientScheme(m, GradientMethod::leastSquares, GradientLimiter::barthJespersen)(x));
    const auto eV = excursion(
        m, x, GradientScheme(m, GradientMethod::leastSquares, GradientLimiter::venkatakrishnan)(x));
    const auto eGaussBJ = excursion(
        m, x, GradientScheme(m, GradientMethod::gauss, GradientLimiter::barthJespersen)(x));
    std::printf("step, perturbed 10^3: overshoot unlimited %.3e, BJ %.3e (gauss+BJ %.3e), "
                "venkatakrishnan %.3e (= %.3f of its bound sqrt(eps^2/8), eps^2 = V)\n",
                e0.maxOvershoot, eBJ.maxOvershoot, eGaussBJ.maxOvershoot, eV.maxOvershoot,
                eV.maxRatio);
    EXPECT_GT(e0.maxOvershoot, 0.1); // the test sees an unlimited overshoot
    EXPECT_LE(eBJ.maxOvershoot, 1e-14);
    EXPECT_LE(eGaussBJ.maxOvershoot, 1e-14);
    // Venkatakrishnan trades strict bounds for smoothness: with eps^2 = (K h)^3 = V
    // (K = 1, h = V^(1/3)) its formula allows at most sqrt(eps^2 / 8) past the bound
    // ((eps^2 (b - a) - a^3) / (a^2 + 2 b^2 + a b + eps^2) <= eps^2 b / (2 b^2 + eps^2)).
    EXPECT_LE(eV.maxRatio, 1.0);
    EXPECT_LT(eV.maxOvershoot, e0.maxOvershoot);
}

TEST(Gradient, BarthJespersenBoundsEachVectorComponent) {
    const Mesh m = box({8, 8, 8}, 0.2);
    auto u = [](const Vec3& p) { return Vec3(step(p), -2.0 * step(p), p.x()); };
    const VectorField U = sampled<Vec3>(m, u);
    const auto g =
        GradientScheme(m, GradientMethod::leastSquares, GradientLimiter::barthJespersen)(U);
    for (int k = 0; k < 3; ++k) {
        ScalarField xk("xk", m);
        for (Label c = 0; c < m.nCells; ++c) xk.cells[c] = U.cells[c][k];
        for (std::size_t i = 0; i < xk.boundary.size(); ++i) xk.boundary[i] = U.boundary[i][k];
        std::vector<Vec3> gk(g.size());
        for (std::size_t c = 0; c < g.size(); ++c) gk[c] = g[c].col(k);
        EXPECT_LE(excursion(m, xk, gk).maxOvershoot, 1e-14) << "component " << k;
    }
}

TEST(Gradient, BarthJespersenLeavesLinearFieldOnUniformMeshUnchanged) {
    const Mesh m = box({8, 8, 8}, 0.0);
    const ScalarField x = sampled<double>(m, linear);
    const auto g0 = GradientScheme(m, GradientMethod::leastSquares)(x);
    const auto g =
        GradientScheme(m, GradientMethod::leastSquares, GradientLimiter::barthJespersen)(x);
    std::vector<char> bc;
    double changeInterior = 0, changeBoundary = 0;
    for (Label c = 0; c < m.nCells; ++c) {
        const double d = (g[c] - g0[c]).norm() / g0[c].norm();
        double& slot = isBoundaryCell(m, c, bc) ? changeBoundary : changeInterior;
        slot = std::max(slot, d);
    }
    std::printf("BJ on a linear field, uniform 8^3: relative change interior %.3e, boundary "
                "%.3e\n",
                changeInterior, changeBoundary);
    // interior: the neighbour across each face sits twice as far as the face centre, so the
    // limiter ratio is >= 2 and the gradient is untouched (exactly)
    EXPECT_EQ(changeInterior, 0.0);
    // boundary cells: the face value is the extreme, the ratio is 1 up to round-off
    EXPECT_LT(changeBoundary, 1e-14);

    // On the perturbed mesh BJ clips some linear gradients (it is not linearity preserving
    // on irregular cells); report by how much.
    const Mesh mp = box({8, 8, 8}, 0.2);
    const ScalarField xp = sampled<double>(mp, linear);
    const auto gp =
        GradientScheme(mp, GradientMethod::leastSquares, GradientLimiter::barthJespersen)(xp);
    int clipped = 0;
    double worst = 0;
    for (Label c = 0; c < mp.nCells; ++c) {
        const double d = (gp[c] - kGrad).norm() / kGrad.norm();
        if (d > 1e-12) ++clipped;
        worst = std::max(worst, d);
    }
    std::printf("BJ on a linear field, perturbed 8^3: %d of %d cells clipped, worst %.3f\n",
                clipped, mp.nCells, worst);
}

// Curved wall layers (leastSquaresExtrapolation in Gradient.hpp, docs/verification.md "Hull
// meshes"). On a cylinder O-grid with 32 cells around and a first cell of 0.001 D the wall
// cells' tangential neighbours lie d_t^2 / (2 R) = 0.0096 D off the cells' plane, ten cell
// heights, and the unweighted fit takes the normal gradient from them: the radial derivative
// of f = r (exactly 1) comes out near 0; the 1/|d|^2 weights take it from the normal
// neighbours. The weighted fit fails in the tangential direction instead: on a hull's y+ ~ 1
// wall layers the face reconstruction g.(Cf - C) of cell values in [-1, 1] reaches far
// outside that range (the linear-upwind deferred correction built on it diverges at high
// Reynolds number), which Gauss and the unweighted fit do not. The extrapolation measure
// flags both meshes and neither the 128-around O-grid nor a randomly distorted box.
TEST(Gradient, CurvedWallLayersNeedTheDistanceWeightsForTheNormalGradient) {
    mesh::CylinderSpec spec;
    spec.upstream = spec.halfHeight = 5;
    spec.downstream = 10;
    spec.cellsAround = 32;
    spec.cellsRadial = 32;
    spec.firstCellHeight = 0.001;
    const Mesh m = mesh::makeCylinderOGrid(spec);
    const auto radius = [](const Vec3& p) { return std::hypot(p.x(), p.y()); };
    const ScalarField r = sampled<double>(m, radius);
    const Label wall = m.patchIndex("cylinder");
    ASSERT_GE(wall, 0);
    const auto& patch = m.patches[static_cast<std::size_t>(wall)];
    const auto gu = GradientScheme(m, GradientMethod::leastSquares)(r);
    const auto gw = GradientScheme(m, GradientMethod::leastSquaresWeighted)(r);
    double worstU = 1, worstW = 1;
    for (Label f = patch.start; f < patch.start + patch.size; ++f) {
        const Label c = m.owner[f];
        const Vec3 er(m.C[c].x(), m.C[c].y(), 0);
        worstU = std::min(worstU, gu[c].dot(er.normalized()));
        worstW = std::min(worstW, gw[c].dot(er.normalized()));
    }
    std::printf("O-grid 32 around, first cell 0.001 D, wall cells: d r / d n = %.3f unweighted, "
                "%.3f weighted (exact 1)\n",
                worstU, worstW);
    EXPECT_LT(worstU, 0.1);         // measured 0.008: the O(1) error
    EXPECT_NEAR(worstW, 1.0, 0.05); // measured 0.990

    // face reconstruction of cell values drawn from [-1, 1], on a hull mesh with wall cells
    // of y+ ~ 1 at Re 1e6 (aspect ratio up to 2000 at the caps' skewed corners)
    mesh::HullSpec hs;
    hs.profile = mesh::makeEllipsoidProfile(1.0, 0.2);
    hs.cellsAround = 16;
    hs.cellsAlong = 24;
    hs.cellsNormal = 16;
    hs.firstCellHeight = 2e-5;
    const Mesh h = mesh::makeHullOfRevolution(hs);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    ScalarField x("x", h);
    for (auto& v : x.cells) v = u(rng);
    x.correctBoundary();
    auto worstReach = [&](GradientMethod method) {
        const auto g = GradientScheme(h, method)(x);
        double worst = 0;
        for (Label f = 0; f < h.nInternalFaces(); ++f)
            for (Label c : {h.owner[f], h.neighbour[f]})
                worst = std::max(worst, std::abs(g[c].dot(h.Cf[f] - h.C[c])));
        return worst;
    };
    const double reachG = worstReach(GradientMethod::gauss);
    const double reachU = worstReach(GradientMethod::leastSquares);
    const double reachW = worstReach(GradientMethod::leastSquaresWeighted);
    std::printf("hull wall layers, face reconstruction |g.(Cf - C)| of values in [-1, 1]: gauss "
                "%.2f, unweighted %.2f, weighted %.2f\n",
                reachG, reachU, reachW);
    EXPECT_LT(reachG, 2.0); // measured 1.41
    EXPECT_LT(reachU, 2.0); // 1.52
    EXPECT_GT(reachW, 5.0); // 61
    EXPECT_TRUE(leastSquaresExtrapolates(h));

    const auto e = leastSquaresExtrapolation(m);
    const double eMax = *std::max_element(e.begin(), e.end());
    EXPECT_TRUE(leastSquaresExtrapolates(m)) << eMax;
    EXPECT_GT(eMax, 1.5);
    spec.cellsAround = 128;
    spec.firstCellHeight = 0.01;
    EXPECT_FALSE(leastSquaresExtrapolates(mesh::makeCylinderOGrid(spec)));
    EXPECT_FALSE(leastSquaresExtrapolates(box({8, 8, 8}, 0.2)));
    const auto eBox = leastSquaresExtrapolation(box({8, 8, 8}, 0.2));
    std::printf("extrapolation measure: O-grid 32 around %.2f, distorted box %.2f\n", eMax,
                *std::max_element(eBox.begin(), eBox.end()));
}

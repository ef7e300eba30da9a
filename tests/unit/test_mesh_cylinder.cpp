#include "mesh/Quality.hpp"
#include "mesh/generators/CylinderOGrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace freerun::mesh;

namespace {

constexpr double pi = std::numbers::pi;

Label pointId(const CylinderSpec& s, int i, int j, int k) {
    return static_cast<Label>((k * (s.cellsRadial + 1) + j) * s.cellsAround + i);
}

// Where the worst non-orthogonality sits (diagnostic output for the log).
void printWorst(const Mesh& m, const QualityReport& r, const char* label) {
    Label worst = 0;
    for (Label c = 0; c < m.nCells; ++c)
        if (r.nonOrthogonality[c] > r.nonOrthogonality[worst]) worst = c;
    std::printf("%s: %d cells, max non-orthogonality %.3f deg at cell %d (%.3f, %.3f), "
                "average %.3f; max skewness %.4f; max aspect ratio %.1f; boundary "
                "non-orthogonality %.3f\n",
                label, r.cells, r.maxNonOrthogonality, worst, m.C[worst].x(), m.C[worst].y(),
                r.meanNonOrthogonality, r.maxSkewness, r.maxAspectRatio,
                r.maxBoundaryNonOrthogonality);
}

void checkGrid(const CylinderSpec& s, const char* label) {
    const Mesh m = makeCylinderOGrid(s);
    const QualityReport r = assessQuality(m);
    printWorst(m, r, label);
    const int N = s.cellsAround;
    const double rad = 0.5 * s.diameter;

    EXPECT_EQ(m.nCells, s.cellsAround * s.cellsRadial);
    EXPECT_EQ(r.hexahedra, m.nCells);
    EXPECT_EQ(m.dimension, 2);
    EXPECT_EQ(r.nSolutionDirections, 2);

    // volume: rectangle minus the inscribed polygon, times the thickness
    const double rect = (s.upstream + s.downstream) * 2 * s.halfHeight;
    const double polygon = 0.5 * N * rad * rad * std::sin(2 * pi / N);
    const double volume = (rect - polygon) * s.thickness;
    EXPECT_NEAR(r.totalVolume / volume, 1.0, 1e-10);
    EXPECT_EQ(r.nonPositiveVolumeCells, 0);
    EXPECT_EQ(r.openCells, 0);
    EXPECT_GT(r.minVolume, 0);

    // patches in the documented order, corners on grid points (exact side areas)
    ASSERT_EQ(m.patches.size(), 6u);
    const char* names[] = {"cylinder", "inlet", "outlet", "top", "bottom", "frontAndBack"};
    for (int p = 0; p < 6; ++p) EXPECT_EQ(m.patches[p].name, names[p]);
    EXPECT_EQ(m.patches[0].type, PatchType::wall);
    EXPECT_EQ(m.patches[1].type, PatchType::patch);
    EXPECT_EQ(m.patches[5].type, PatchType::empty);
    EXPECT_EQ(m.patches[0].size, N);
    EXPECT_EQ(m.patches[1].size + m.patches[2].size + m.patches[3].size + m.patches[4].size, N);
    EXPECT_EQ(m.patches[3].size, m.patches[4].size);
    EXPECT_EQ(m.patches[5].size, 2 * m.nCells);
    const double perimeter = N * 2 * rad * std::sin(pi / N);
    EXPECT_NEAR(r.patches[0].area / (perimeter * s.thickness), 1.0, 1e-12);
    EXPECT_NEAR(r.patches[1].area, 2 * s.halfHeight * s.thickness, 1e-10);
    EXPECT_NEAR(r.patches[2].area, 2 * s.halfHeight * s.thickness, 1e-10);
    EXPECT_NEAR(r.patches[3].area, (s.upstream + s.downstream) * s.thickness, 1e-10);
    EXPECT_NEAR(r.patches[4].area, (s.upstream + s.downstream) * s.thickness, 1e-10);

    // wall points on the circle; first cell height and radial first layer
    const Vec3 c(s.centre.x(), s.centre.y(), 0);
    double maxAngle = 0, maxHeightErr = 0, maxRadiusErr = 0;
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < N; ++i) {
            Vec3 w = m.points[pointId(s, i, 0, k)] - c;
            Vec3 p = m.points[pointId(s, i, 1, k)] - c;
            EXPECT_NEAR(w.z(), k * s.thickness, 1e-15);
            w.z() = p.z() = 0;
            maxRadiusErr = std::max(maxRadiusErr, std::abs(w.norm() - rad) / rad);
            const Vec3 e = p - w;
            maxHeightErr =
                std::max(maxHeightErr, std::abs(e.norm() - s.firstCellHeight) / s.firstCellHeight);
            const double cosine = e.dot(w) / (e.norm() * w.norm());
            maxAngle = std::max(maxAngle, std::acos(std::min(1.0, cosine)) * 180 / pi);
        }
    std::printf("%s: first layer: max angle to the radius %.3g deg, relative height error %.3g, "
                "wall radius error %.3g\n",
                label, maxAngle, maxHeightErr, maxRadiusErr);
    EXPECT_LT(maxRadiusErr, 1e-14);
    EXPECT_LT(maxHeightErr, 1e-10);
    EXPECT_LT(maxAngle, 1.0);

    EXPECT_LT(r.maxNonOrthogonality, 45.0);
    EXPECT_EQ(r.severelyNonOrthogonalFaces, 0);
    EXPECT_LT(r.maxSkewness, 4.0);
    EXPECT_TRUE(r.ok());
    EXPECT_NO_THROW(requireValidMesh(m));
}

} // namespace

TEST(CylinderOGrid, DefaultGridGeometryAndQuality) {
    checkGrid(CylinderSpec{}, "default");
}

TEST(CylinderOGrid, CoarseOffsetGridGeometryAndQuality) {
    CylinderSpec s;
    s.diameter = 2;
    s.centre = Vec3(3, -1, 0);
    s.upstream = 15;
    s.downstream = 30;
    s.halfHeight = 12;
    s.cellsAround = 32;
    s.cellsRadial = 24;
    s.firstCellHeight = 0.05;
    s.thickness = 0.5;
    checkGrid(s, "coarse");
}

TEST(CylinderOGrid, GridIsMirrorSymmetric) {
    CylinderSpec s;
    s.cellsAround = 64;
    s.cellsRadial = 40;
    const Mesh m = makeCylinderOGrid(s);
    double err = 0;
    for (int j = 0; j <= s.cellsRadial; ++j)
        for (int i = 1; i < s.cellsAround; ++i) {
            const Vec3& p = m.points[pointId(s, i, j, 0)];
            const Vec3& q = m.points[pointId(s, s.cellsAround - i, j, 0)];
            err = std::max(err, (p - Vec3(q.x(), -q.y(), q.z())).norm());
        }
    EXPECT_LT(err, 1e-12);
}

TEST(CylinderOGrid, InvalidSpecsNameTheParameter) {
    auto expectError = [](CylinderSpec s, const std::string& word) {
        try {
            makeCylinderOGrid(s);
            ADD_FAILURE() << "no error for " << word;
        } catch (const MeshError& e) {
            EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
        }
    };
    CylinderSpec s;
    s.cellsAround = 30;
    expectError(s, "cellsAround");
    s = {};
    s.cellsAround = 4;
    expectError(s, "cellsAround");
    s = {};
    s.firstCellHeight = 0.5;
    expectError(s, "firstCellHeight");
    s = {};
    s.firstCellHeight = -0.01;
    expectError(s, "firstCellHeight");
    s = {};
    s.upstream = 0.4;
    expectError(s, "upstream");
    s = {};
    s.halfHeight = 0.2;
    expectError(s, "halfHeight");
    s = {};
    s.diameter = 0;
    expectError(s, "diameter");
    s = {};
    s.thickness = std::nan("");
    expectError(s, "thickness");
}

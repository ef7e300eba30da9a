#include "mesh/generators/BoxMesh.hpp"

#include <gtest/gtest.h>

using namespace freerun::mesh;

TEST(BoxMesh, CountsVolumeAndClosedCells) {
    BoxSpec s;
    s.min = Vec3(0, 0, 0);
    s.max = Vec3(2, 1, 0.5);
    s.cells = {4, 3, 2};
    s.grading = {3.0, 1.0, 0.5};
    Mesh m = makeBox(s);
    EXPECT_EQ(m.nCells, 24);
    EXPECT_EQ(m.nInternalFaces(), 3 * 3 * 2 + 4 * 2 * 2 + 4 * 3 * 1);
    EXPECT_NEAR(m.totalVolume(), 1.0, 1e-13);
    // closed cells: the area vectors of each cell sum to zero
    std::vector<Vec3> sum(m.nCells, Vec3::Zero());
    for (Label f = 0; f < m.nFaces(); ++f) sum[m.owner[f]] += m.Sf[f];
    for (Label f = 0; f < m.nInternalFaces(); ++f) sum[m.neighbour[f]] -= m.Sf[f];
    for (const auto& v : sum) EXPECT_LT(v.norm(), 1e-14);
    // normals point from owner to neighbour
    for (Label f = 0; f < m.nInternalFaces(); ++f) EXPECT_GT(m.Sf[f].dot(m.delta[f]), 0);
    // grading: last/first cell width along x is 3
    const auto x = gradedSpacing(0, 2, 4, 3.0);
    EXPECT_NEAR((x[4] - x[3]) / (x[1] - x[0]), 3.0, 1e-12);
}

TEST(BoxMesh, PerturbedPointsKeepVolume) {
    BoxSpec s;
    s.cells = {8, 8, 8};
    s.perturbation = 0.2;
    Mesh m = makeBox(s);
    EXPECT_NEAR(m.totalVolume(), 1.0, 1e-12);
    for (double v : m.V) EXPECT_GT(v, 0);
}

TEST(BoxMesh, CyclicPairsBecomeInternalFaces) {
    BoxSpec s;
    s.cells = {4, 4, 1};
    s.twoD = true;
    s.patchNames = {"left", "right", "bottom", "top", "frontAndBack", "frontAndBack"};
    s.patchTypes = {PatchType::cyclic, PatchType::cyclic, PatchType::cyclic,
                    PatchType::cyclic, PatchType::empty,  PatchType::empty};
    Mesh m = makeBox(s);
    EXPECT_EQ(m.dimension, 2);
    ASSERT_EQ(m.cyclics.size(), 2u);
    EXPECT_EQ(m.nInternalFaces(), 3 * 4 * 2 + 4 * 2);
    EXPECT_EQ(m.patch("left").size, 0);
    EXPECT_EQ(m.patch("left").type, PatchType::cyclic);
    EXPECT_EQ(m.patch("frontAndBack").size, 32);
    // every periodic face has a delta of one cell width and weight 1/2
    for (const auto& cp : m.cyclics)
        for (Label f : cp.faces) {
            EXPECT_NEAR(m.delta[f].norm(), 0.25, 1e-14);
            EXPECT_NEAR(m.weight[f], 0.5, 1e-14);
        }
    EXPECT_NEAR(m.totalVolume(), 1.0, 1e-13);
}

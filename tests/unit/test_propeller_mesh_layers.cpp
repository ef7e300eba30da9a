// ctest-labels: slow
// Prism layers on a whole propeller mesh (mesh/generators/PropellerMesh with
// mesh/generators/PrismLayers): the ducted thruster of cases/thruster-bollard, layered on
// its blades, hub and duct (about 50 s; slow: the default open-water test,
// tests/cases/test_open_water_b4_70, already meshes and runs a layered propeller, and
// tests/unit/test_prism_layers checks the layers on a box in a second).
#include "PropellerMeshSpecs.hpp"
#include "mesh/Quality.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace freerun::mesh;

// Prism layers (mesh/generators/PrismLayers) on the thruster's blades, hub and duct: every
// wall triangle under a stack of `count` prisms in the rotating zone, the first layer's
// height where the wall is smooth (twice the distance of the wall cell's centre from its
// face: the median over the blades), the tetrahedra above filling the rest, the mesh valid.
TEST(PropellerMesh, PrismLayersOnTheWalls) {
    // as the case: at 9 x 12 the trailing edge is faceted so that some of its points see no
    // direction out of all their faces (refused, docs/propellers.md)
    PropellerMeshSpec s = freerun::testing::thrusterSpec(13, 16);
    const double h1 = 2e-5;
    s.layers = LayerSpec{5, h1, 1.3};
    PropellerMeshReport r;
    const Mesh mesh = makePropellerMesh(s, &r);
    EXPECT_EQ(r.prisms, 5 * r.triangles);
    std::vector<double> heights;
    const Patch& blades = mesh.patches[static_cast<std::size_t>(mesh.patchIndex("blades"))];
    for (Label f = blades.start; f < blades.start + blades.size; ++f) {
        const Vec3 n = mesh.Sf[f] / mesh.magSf[f];
        heights.push_back(2 * std::abs((mesh.C[mesh.owner[f]] - mesh.Cf[f]).dot(n)));
    }
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    const double median = heights[heights.size() / 2];
    Label inZone = 0;
    for (const auto& z : mesh.zones)
        if (z.name == "rotating") inZone = static_cast<Label>(z.cells.size());
    const QualityReport q = assessQuality(mesh);
    std::printf("%d cells, %zu prisms on %zu wall triangles, %d points thinned, first layer "
                "(median on the blades) %.4g m, max non-orthogonality %.2f deg\n",
                mesh.nCells, r.prisms, r.triangles, r.thinnedPoints, median, q.maxNonOrthogonality);
    EXPECT_NEAR(median / h1, 1, 0.05);
    EXPECT_GT(inZone, static_cast<Label>(r.prisms)); // the prisms and the tetrahedra above
    EXPECT_TRUE(q.ok()) << formatQualityReport(q);
    EXPECT_LT(r.thinnedPoints, static_cast<int>(r.triangles / 4));
}

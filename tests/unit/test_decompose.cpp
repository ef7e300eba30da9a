// ctest-mpi-ranks: 3
// Domain decomposition: every rank's part, ghosts included, reproduces the geometry of the
// whole mesh, the halo delivers the owners' values, and a partition boundary may cut a
// periodic pair.
#include "mesh/Decompose.hpp"
#include "mesh/generators/BoxMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace freerun::mesh;

namespace {
Mesh periodicBox() {
    BoxSpec s;
    s.cells = {12, 10, 1};
    s.twoD = true;
    s.perturbation = 0.2;
    s.patchTypes = {PatchType::cyclic, PatchType::cyclic, PatchType::wall,
                    PatchType::wall,   PatchType::empty,  PatchType::empty};
    return makeBox(s);
}
double close(const Vec3& a, const Vec3& b) {
    return (a - b).norm();
}
} // namespace

// x slabs of 4 cells: cells i = 11 and i = 0, coupled through the periodic pair, land on
// ranks 2 and 0, so the pair's faces are processor faces (flipped on rank 2)
std::vector<int> slabs(const Mesh& whole) {
    std::vector<int> part(static_cast<std::size_t>(whole.nCells));
    for (Label c = 0; c < whole.nCells; ++c)
        part[c] = std::min(2, static_cast<int>(whole.C[c].x() * 12.0) / 4);
    return part;
}

void expectSameGeometry(const Mesh& whole, const Mesh& m, const Communicator& world,
                        bool mustCutPeriodic) {
    EXPECT_EQ(world.sum(std::int64_t{m.nCells}), whole.nCells);
    EXPECT_NEAR(m.totalVolume(), whole.totalVolume(), 1e-14);
    EXPECT_GT(m.nGhostCells, 0);
    for (Label c = 0; c < m.nCellsWithGhosts(); ++c) {
        const auto g = static_cast<Label>(m.globalCell[c]);
        EXPECT_LT(close(m.C[c], whole.C[g]), 1e-15) << "cell " << c;
        EXPECT_NEAR(m.V[c], whole.V[g], 1e-17);
    }
    // each face as in the whole mesh, reversed where flipped; processor faces included
    int processorFaces = 0, periodicProcessorFaces = 0;
    std::vector<char> periodic(static_cast<std::size_t>(m.nInternalFaces()), 0);
    for (const auto& cp : m.cyclics)
        for (Label f : cp.faces) periodic[f] = 1;
    for (Label f = 0; f < m.nFaces(); ++f) {
        const auto g = static_cast<Label>(m.globalFace[f]);
        const double s = m.faceFlipped[f] ? -1.0 : 1.0;
        EXPECT_LT(close(m.Sf[f], s * whole.Sf[g]), 1e-14) << "face " << f;
        EXPECT_LT(close(m.delta[f], s * whole.delta[g]), 1e-14) << "face " << f;
        if (f < m.nInternalFaces()) {
            EXPECT_NEAR(m.weight[f], m.faceFlipped[f] ? 1 - whole.weight[g] : whole.weight[g],
                        1e-13);
            if (m.neighbour[f] >= m.nCells) {
                ++processorFaces;
                periodicProcessorFaces += periodic[f];
            }
        }
    }
    EXPECT_GT(processorFaces, 0);
    const auto cutPeriodic = world.sum(std::int64_t{periodicProcessorFaces});
    if (mustCutPeriodic) {
        EXPECT_GT(cutPeriodic, 0)
            << "the partition does not cut the periodic pair; the test would not cover it";
    }
    // the flipped sides of processor faces are exactly the other ranks' unflipped ones
    std::int64_t counted = 0;
    for (Label f = 0; f < m.nFaces(); ++f) counted += m.countsFace(f);
    EXPECT_EQ(world.sum(counted), whole.nFaces());
}

TEST(Decompose, MetisPartsReproduceTheWholeMeshGeometry) {
    const Communicator world(MPI_COMM_WORLD);
    ASSERT_EQ(world.size(), 3);
    expectSameGeometry(periodicBox(), distribute(periodicBox(), world), world, false);
}

TEST(Decompose, PartitionCutThroughAPeriodicPair) {
    const Communicator world(MPI_COMM_WORLD);
    const Mesh whole = periodicBox();
    expectSameGeometry(whole, extractPart(whole, slabs(whole), world), world, true);
}

TEST(Decompose, HaloDeliversTheOwnersValues) {
    const Communicator world(MPI_COMM_WORLD);
    const Mesh m = distribute(periodicBox(), world);
    std::vector<double> x(static_cast<std::size_t>(m.nCellsWithGhosts()), -1.0);
    std::vector<Vec3> v(x.size(), Vec3::Constant(-1.0));
    for (Label c = 0; c < m.nCells; ++c) {
        x[c] = static_cast<double>(m.globalCell[c]);
        v[c] = Vec3(1.0, 2.0, 3.0) * x[c];
    }
    m.halo.exchange(x);
    m.halo.exchange(v);
    for (Label c = m.nCells; c < m.nCellsWithGhosts(); ++c) {
        EXPECT_EQ(x[c], static_cast<double>(m.globalCell[c]));
        EXPECT_EQ(v[c], Vec3(1.0, 2.0, 3.0) * static_cast<double>(m.globalCell[c]));
    }
}

TEST(Decompose, TooManyRanksIsAClearError) {
    BoxSpec s;
    s.cells = {2, 1, 1};
    EXPECT_THROW(partitionCells(makeBox(s), 3), MeshError);
}

TEST(Decompose, FaceFluxIsMadeSingleValuedAcrossRanks) {
    // the reversed side of each processor face takes minus the stored side's value
    const Communicator world(MPI_COMM_WORLD);
    const Mesh whole = periodicBox();
    const Mesh m = extractPart(whole, slabs(whole), world);
    auto value = [](std::int64_t g) { return 0.5 + static_cast<double>(g % 97); };
    std::vector<double> phi(static_cast<std::size_t>(m.nFaces()));
    for (Label f = 0; f < m.nFaces(); ++f) phi[f] = m.faceFlipped[f] ? 1e9 : value(m.globalFace[f]);
    m.halo.unifyFaceFlux(phi);
    int flipped = 0;
    for (Label f = 0; f < m.nFaces(); ++f) {
        EXPECT_EQ(phi[f], (m.faceFlipped[f] ? -1.0 : 1.0) * value(m.globalFace[f])) << f;
        flipped += m.faceFlipped[f];
    }
    EXPECT_GT(world.sum(std::int64_t{flipped}), 0);
}

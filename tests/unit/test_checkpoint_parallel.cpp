// ctest-mpi-ranks: 2
// The HDF5 checkpoint on 2 ranks (issue: "a checkpoint written on N ranks restarts on M
// ranks"): the file written on 2 ranks holds exactly what the serial writer writes for the
// same state; it reads back on 2 ranks partitioned otherwise and on 1 rank, every local row
// right (ghost cells, processor faces stored reversed, boundary faces); a serial file, with
// or without the index attributes, reads on 2 ranks; and when one rank fails, every rank
// throws the same error instead of hanging.
#include "mesh/Decompose.hpp"
#include "mesh/generators/BoxMesh.hpp"
#include "solver/io/Checkpoint.hpp"

#include "../TestFiles.hpp"
#include "CheckpointState.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace freerun;
namespace fs = std::filesystem;
using freerun::testing::expectSameContents;
using freerun::testing::expectStateOn;
using freerun::testing::stateOn;

namespace {

const mesh::Communicator& world() {
    static const mesh::Communicator w(MPI_COMM_WORLD);
    return w;
}

// 6 x 4 x 3 skewed cells, periodic in x (a partition may cut the periodic pair), walls in y,
// plain patches in z
mesh::Mesh wholeMesh() {
    mesh::BoxSpec s;
    s.cells = {6, 4, 3};
    s.perturbation = 0.15;
    s.patchTypes = {mesh::PatchType::cyclic, mesh::PatchType::cyclic, mesh::PatchType::wall,
                    mesh::PatchType::wall,   mesh::PatchType::patch,  mesh::PatchType::patch};
    return mesh::makeBox(s);
}

// Unlike METIS's: neighbouring cells (by cell id, which runs x fastest) on different ranks,
// so most internal faces are processor faces, stored reversed on one rank or the other
std::vector<int> checkerboard(const mesh::Mesh& whole) {
    std::vector<int> part(static_cast<std::size_t>(whole.nCells));
    for (mesh::Label c = 0; c < whole.nCells; ++c) part[c] = (c % 6 + c / 6 % 4 + c / 24) % 2;
    return part;
}

std::int64_t flippedFaces(const mesh::Mesh& m) {
    return std::count(m.faceFlipped.begin(), m.faceFlipped.end(), std::uint8_t{1});
}

// The test covers what it claims: ghosts on every rank, faces stored reversed on some rank
// (on every rank if `flippedOnEveryRank`)
void expectCoverage(const mesh::Mesh& m, const std::string& what, bool flippedOnEveryRank) {
    EXPECT_GT(m.nGhostCells, 0) << what << ", rank " << world().rank();
    EXPECT_LT(m.nCells, m.nGlobalCells) << what;
    EXPECT_GT(world().sum(flippedFaces(m)), 0) << what;
    if (flippedOnEveryRank) {
        EXPECT_GT(flippedFaces(m), 0) << what << ", rank " << world().rank();
    }
}

// A fresh folder under the build tree, made by rank 0, seen by both
fs::path sharedScratch(const std::string& name) {
    if (world().master()) freerun::testing::scratch(name);
    MPI_Barrier(world().comm());
    return fs::path(FREERUN_BINARY_DIR) / "tests" / "scratch" / name;
}

std::vector<std::string> filesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

std::string onRank() {
    return " on rank " + std::to_string(world().rank());
}

// f must throw a CheckpointError holding every one of `parts` on this rank, and on the other
// rank too (both get here: neither hangs)
template <class F>
void expectBothRanksFail(const std::string& what, F f, const std::vector<std::string>& parts) {
    bool threw = false;
    try {
        f();
    } catch (const io::CheckpointError& e) {
        threw = true;
        const std::string m = e.what();
        for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << what << ": " << m;
    }
    EXPECT_TRUE(threw) << what << ": no error" << onRank();
    EXPECT_EQ(world().sum(std::int64_t{threw ? 1 : 0}), 2) << what << ": not every rank threw";
}

} // namespace

TEST(CheckpointParallel, TwoRankFileHoldsWhatTheSerialWriterWrites) {
    ASSERT_EQ(world().size(), 2);
    const auto dir = sharedScratch("checkpoint-parallel/same");
    const mesh::Mesh whole = wholeMesh();
    const io::MeshIdentity id = io::meshIdentity(whole);
    const mesh::Mesh m = mesh::extractPart(whole, mesh::partitionCells(whole, 2), world());
    expectCoverage(m, "METIS parts", false);

    // ghost rows and the far sides of processor faces hold kNotWritten: only owned rows count
    io::CheckpointData d = stateOn(m, id);
    io::writeCheckpoint(dir / "two.h5", d, m);
    d.localMesh = &m; // the two-argument writer writes data that names its mesh collectively
    io::writeCheckpoint(dir / "two-b.h5", d);
    if (world().master()) io::writeCheckpoint(dir / "one.h5", stateOn(whole, id), whole);
    MPI_Barrier(world().comm());

    const io::CheckpointData two = io::readCheckpoint(dir / "two.h5");
    const io::CheckpointData one = io::readCheckpoint(dir / "one.h5");
    expectStateOn(whole, two, "2-rank file, global rows" + onRank());
    expectSameContents(two, one);
    expectSameContents(io::readCheckpoint(dir / "two-b.h5"), one);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"one.h5", "two-b.h5", "two.h5"}))
        << "a temporary file was left behind";
    MPI_Barrier(world().comm());
}

TEST(CheckpointParallel, ReadsOnAnotherPartitionAndOnOneRank) {
    const auto dir = sharedScratch("checkpoint-parallel/repartition");
    const mesh::Mesh whole = wholeMesh();
    const io::MeshIdentity id = io::meshIdentity(whole);
    const std::vector<int> metis = mesh::partitionCells(whole, 2), board = checkerboard(whole);
    ASSERT_NE(metis, board);
    const mesh::Mesh a = mesh::extractPart(whole, metis, world());
    const mesh::Mesh b = mesh::extractPart(whole, board, world());
    expectCoverage(b, "checkerboard parts", true);
    const auto file = dir / "checkpoint.h5";
    io::writeCheckpoint(file, stateOn(a, id), a);

    io::CheckpointReadOptions o;
    o.mesh = &id;
    const io::CheckpointData rb = io::readCheckpoint(file, b, o);
    EXPECT_EQ(rb.localMesh, &b);
    expectStateOn(b, rb, "checkerboard part" + onRank());
    expectStateOn(a, io::readCheckpoint(file, a, o), "METIS part" + onRank());
    // one rank: each rank alone, the whole mesh on MPI_COMM_SELF
    expectStateOn(whole, io::readCheckpoint(file, whole, o), "whole mesh" + onRank());
    MPI_Barrier(world().comm());
}

TEST(CheckpointParallel, SerialFilesReadOnTwoRanks) {
    const auto dir = sharedScratch("checkpoint-parallel/serial");
    const mesh::Mesh whole = wholeMesh();
    const io::MeshIdentity id = io::meshIdentity(whole);
    const mesh::Mesh b = mesh::extractPart(whole, checkerboard(whole), world());
    if (world().master()) {
        io::writeCheckpoint(dir / "serial.h5", stateOn(whole, id), whole);
        fs::copy_file(dir / "serial.h5", dir / "untagged.h5");
        freerun::testing::stripIndexAttributes(dir / "untagged.h5");
    }
    MPI_Barrier(world().comm());
    expectStateOn(b, io::readCheckpoint(dir / "serial.h5", b), "serial file" + onRank());

    // a file from before the index attribute, told the indices by name
    io::CheckpointReadOptions o;
    o.untagged = freerun::testing::stateIndices();
    expectStateOn(b, io::readCheckpoint(dir / "untagged.h5", b, o), "untagged file" + onRank());
    // not told: every dataset is read whole, as not mesh data
    const io::CheckpointData g = io::readCheckpoint(dir / "untagged.h5", b);
    EXPECT_EQ(g.arrays.at("phi").index, io::CheckpointIndex::global);
    EXPECT_EQ(g.arrays.at("phi").rows(), static_cast<std::size_t>(whole.nFaces()));
    MPI_Barrier(world().comm());
}

TEST(CheckpointParallel, WhenOneRankFailsEveryRankThrows) {
    const auto dir = sharedScratch("checkpoint-parallel/errors");
    const mesh::Mesh whole = wholeMesh();
    const io::MeshIdentity id = io::meshIdentity(whole);
    const mesh::Mesh b = mesh::extractPart(whole, checkerboard(whole), world());
    const auto good = dir / "good.h5";
    io::writeCheckpoint(good, stateOn(b, id), b);
    if (world().master()) {
        freerun::testing::writeFile(dir / "text.h5", "not hdf5\n");
        const std::string bytes = freerun::testing::slurp(good);
        freerun::testing::writeFile(dir / "cut.h5", bytes.substr(0, bytes.size() / 2));
    }
    MPI_Barrier(world().comm());
    const bool rank1 = world().rank() == 1;

    // reading: every rank, or only rank 1, gets a bad file
    const auto missing = dir / "nothere.h5";
    expectBothRanksFail("missing", [&] { io::readCheckpoint(missing, b); },
                        {missing.string(), "no such file"});
    expectBothRanksFail("missing on rank 1", [&] { io::readCheckpoint(rank1 ? missing : good, b); },
                        {missing.string(), "no such file"});
    expectBothRanksFail("text on rank 1",
                        [&] { io::readCheckpoint(rank1 ? dir / "text.h5" : good, b); },
                        {(dir / "text.h5").string(), "not an HDF5 file"});
    expectBothRanksFail("truncated", [&] { io::readCheckpoint(dir / "cut.h5", b); },
                        {(dir / "cut.h5").string()});
    mesh::BoxSpec other;
    other.cells = {6, 4, 2};
    const io::MeshIdentity otherId = io::meshIdentity(mesh::makeBox(other));
    io::CheckpointReadOptions o;
    o.mesh = &otherId;
    expectBothRanksFail("another mesh", [&] { io::readCheckpoint(good, b, o); },
                        {good.string(), "different mesh", "48 cells", "72 cells"});
    // ... or a mesh part without global ids, on rank 1 only
    mesh::Mesh broken = b;
    if (rank1) broken.globalCell.clear();
    expectBothRanksFail("no global ids on rank 1", [&] { io::readCheckpoint(good, broken); },
                        {good.string(), "no global cell and face numbering"});

    // writing: one rank's arrays do not fit its mesh, or the ranks disagree
    const auto out = dir / "out.h5";
    io::CheckpointData d = stateOn(b, id);
    if (rank1) d.arrays["p_cells"].values.push_back(1.0);
    expectBothRanksFail("rows on rank 1", [&] { io::writeCheckpoint(out, d, b); },
                        {out.string(), "'p_cells'", "on rank 1"});
    d = stateOn(b, id);
    if (rank1) d.time += 1e-15;
    expectBothRanksFail("attributes differ", [&] { io::writeCheckpoint(out, d, b); },
                        {out.string(), "rank 1 has other attributes"});
    d = stateOn(b, id);
    if (rank1) d.arrays.erase("history");
    expectBothRanksFail("datasets differ", [&] { io::writeCheckpoint(out, d, b); },
                        {out.string(), "rank 1 has other attributes or datasets"});
    MPI_Barrier(world().comm());
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"cut.h5", "good.h5", "text.h5"}))
        << "a refused write left a file behind";
    MPI_Barrier(world().comm());
}

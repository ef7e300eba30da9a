// io::Checkpoint: the HDF5 file reads back exactly what was written, tells meshes apart,
// and refuses files that are not freerun checkpoints with a message naming the file. Mesh
// arrays (cells, signed face fluxes, boundary faces) keep the global layout in serial;
// test_checkpoint_parallel covers other partitions.
#include "mesh/generators/BoxMesh.hpp"
#include "solver/io/Checkpoint.hpp"

#include "../TestFiles.hpp"
#include "CheckpointState.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace freerun;
using freerun::testing::scratch;
namespace fs = std::filesystem;

namespace {
mesh::Mesh box(int n, double shift = 0) {
    mesh::BoxSpec s;
    s.cells = {n, n, 1};
    s.max = mesh::Vec3(1 + shift, 1, 0.1);
    return mesh::makeBox(s);
}

std::vector<std::string> filesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

// Calls f, expecting a CheckpointError whose message holds every one of `parts`.
template <class F> void expectError(F f, const std::vector<std::string>& parts) {
    try {
        f();
        ADD_FAILURE() << "no error (expected one about " << parts.back() << ")";
    } catch (const io::CheckpointError& e) {
        const std::string m = e.what();
        for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << m;
    }
}
} // namespace

TEST(Checkpoint, RoundTripIsExact) {
    const auto dir = scratch("checkpoint/roundtrip");
    const auto m = box(4);
    io::CheckpointData d;
    d.mesh = io::meshIdentity(m);
    d.transient = true;
    d.algorithm = "pimple";
    d.time = 0.1 + 0.2; // not a short decimal
    d.step = 15;
    d.iteration = 15;
    d.fieldWriteIndex = 3;
    d.nextWriteTime = 1.0 / 3.0;
    d.firstResidual = 0.7071067811865476;
    d.kineticEnergyInitial = 9.869604401089358;
    io::CheckpointArray vec{3, {}}, sc{1, {}}, empty{3, {}};
    for (int i = 0; i < 16 * 3; ++i) vec.values.push_back(std::sin(i) * 1e-300 + std::cos(i));
    for (int i = 0; i < 80; ++i) sc.values.push_back(std::exp(-i) * (i % 2 ? -1 : 1));
    sc.values[5] = std::numeric_limits<double>::denorm_min();
    d.arrays["U_cells"] = vec;
    d.arrays["phi"] = sc;
    d.arrays["grad_p"] = empty;
    const auto file = dir / "checkpoint.h5";
    io::writeCheckpoint(file, d);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename(), "checkpoint.h5") << "a temporary file was left behind";

    const io::CheckpointData r = io::readCheckpoint(file);
    EXPECT_EQ(r.mesh, d.mesh);
    EXPECT_EQ(r.transient, true);
    EXPECT_EQ(r.algorithm, "pimple");
    EXPECT_EQ(r.time, d.time);
    EXPECT_EQ(r.step, 15);
    EXPECT_EQ(r.iteration, 15);
    EXPECT_EQ(r.fieldWriteIndex, 3);
    EXPECT_EQ(r.nextWriteTime, d.nextWriteTime);
    EXPECT_EQ(r.firstResidual, d.firstResidual);
    EXPECT_EQ(r.kineticEnergyInitial, d.kineticEnergyInitial);
    ASSERT_EQ(r.arrays.size(), 3u);
    EXPECT_EQ(r.arrays.at("phi").index, io::CheckpointIndex::global); // untagged = global
    EXPECT_EQ(r.array("U_cells", 16, 3).values, vec.values);
    EXPECT_EQ(r.array("phi", 80, 1).values, sc.values);
    EXPECT_EQ(r.arrays.at("grad_p").values.size(), 0u);
    EXPECT_THROW(r.array("phi", 81, 1), io::CheckpointError);
    EXPECT_THROW(r.array("U_cells", 16, 1), io::CheckpointError);
    EXPECT_THROW(r.array("nothere", 1, 1), io::CheckpointError);

    // writing again replaces the file (still atomically)
    d.step = 16;
    io::writeCheckpoint(file, d);
    EXPECT_EQ(io::readCheckpoint(file).step, 16);
}

TEST(Checkpoint, MeshIdentityTellsMeshesApart) {
    const auto a = io::meshIdentity(box(4));
    EXPECT_EQ(a, io::meshIdentity(box(4)));
    EXPECT_EQ(a.cells, 16);
    // same counts, points moved by 1e-12 of the size: only the checksum differs
    const auto b = io::meshIdentity(box(4, 1e-12));
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.faces, b.faces);
    EXPECT_NE(a.checksum, b.checksum);
    EXPECT_FALSE(a == b);
    EXPECT_FALSE(a == io::meshIdentity(box(5)));
    EXPECT_NE(io::describe(a).find("16 cells"), std::string::npos) << io::describe(a);
}

TEST(Checkpoint, RefusesWhatIsNotACheckpoint) {
    const auto dir = scratch("checkpoint/bad");
    auto expectError = [](const fs::path& f, const std::string& what) {
        try {
            io::readCheckpoint(f);
            ADD_FAILURE() << f << " was accepted";
        } catch (const io::CheckpointError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(f.string()), std::string::npos) << m;
            EXPECT_NE(m.find(what), std::string::npos) << m;
        }
    };
    expectError(dir / "missing.h5", "no such file");
    freerun::testing::writeFile(dir / "text.h5", "not hdf5\n");
    expectError(dir / "text.h5", "not an HDF5 file");
    // a real checkpoint cut short (as a copy interrupted half-way)
    io::CheckpointData d;
    d.arrays["x"] = {1, std::vector<double>(5000, 1.0)};
    io::writeCheckpoint(dir / "good.h5", d);
    const std::string bytes = freerun::testing::slurp(dir / "good.h5");
    freerun::testing::writeFile(dir / "cut.h5", bytes.substr(0, bytes.size() / 2));
    try {
        io::readCheckpoint(dir / "cut.h5");
        ADD_FAILURE() << "a truncated checkpoint was accepted";
    } catch (const io::CheckpointError& e) {
        EXPECT_NE(std::string(e.what()).find("cut.h5"), std::string::npos) << e.what();
    }
}

TEST(Checkpoint, MeshArraysKeepTheGlobalLayoutInSerial) {
    const auto dir = scratch("checkpoint/layout");
    mesh::BoxSpec s;
    s.cells = {4, 3, 2};
    s.perturbation = 0.1;
    const mesh::Mesh whole = mesh::makeBox(s);
    io::CheckpointData d = freerun::testing::stateOn(whole, io::meshIdentity(whole));
    io::writeCheckpoint(dir / "mesh.h5", d, whole);
    // the same arrays taken as global rows (the writer without a mesh), and the two-argument
    // writer of data that names its mesh: the same contents
    io::writeCheckpoint(dir / "global.h5", d);
    d.localMesh = &whole;
    io::writeCheckpoint(dir / "local.h5", d);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"global.h5", "local.h5", "mesh.h5"}));

    const io::CheckpointData g = io::readCheckpoint(dir / "mesh.h5");
    EXPECT_EQ(g.localMesh, nullptr);
    EXPECT_EQ(g.mesh, io::meshIdentity(whole));
    freerun::testing::expectStateOn(whole, g, "whole file");
    freerun::testing::expectSameContents(g, io::readCheckpoint(dir / "global.h5"));
    freerun::testing::expectSameContents(g, io::readCheckpoint(dir / "local.h5"));

    io::CheckpointReadOptions o;
    const io::MeshIdentity id = io::meshIdentity(whole);
    o.mesh = &id;
    const io::CheckpointData r = io::readCheckpoint(dir / "mesh.h5", whole, o);
    EXPECT_EQ(r.localMesh, &whole);
    freerun::testing::expectStateOn(whole, r, "read on the mesh");
}

TEST(Checkpoint, RowsMustFitTheMesh) {
    const auto dir = scratch("checkpoint/rows");
    const mesh::Mesh four = box(4), five = box(5);
    const io::MeshIdentity id4 = io::meshIdentity(four), id5 = io::meshIdentity(five);
    const auto file = dir / "four.h5";

    io::CheckpointData d = freerun::testing::stateOn(four, id4);
    d.arrays["p_cells"].values.push_back(1.0); // 17 rows on 16 cells
    expectError([&] { io::writeCheckpoint(file, d, four); },
                {file.string(), "'p_cells' has 17 rows", "16"});
    d = freerun::testing::stateOn(four, id4);
    d.arrays["phi"].values.pop_back();
    expectError([&] { io::writeCheckpoint(file, d, four); }, {file.string(), "'phi'", "face"});
    EXPECT_TRUE(filesIn(dir).empty()) << "a refused write left a file behind";

    io::writeCheckpoint(file, freerun::testing::stateOn(four, id4), four);
    // the 4x4 file on a 5x5 mesh: a dataset of the wrong size, or (told the mesh) another mesh
    expectError([&] { io::readCheckpoint(file, five); }, {file.string(), "rows, expected one per"});
    io::CheckpointReadOptions o;
    o.mesh = &id5;
    expectError([&] { io::readCheckpoint(file, five, o); },
                {file.string(), "different mesh", "25 cells", "16 cells"});
    // an index nobody knows
    fs::copy_file(file, dir / "bad-index.h5");
    freerun::testing::setIndexAttribute(dir / "bad-index.h5", "phi", "edges");
    expectError([&] { io::readCheckpoint(dir / "bad-index.h5", four); },
                {(dir / "bad-index.h5").string(), "/data/phi", "index 'edges'"});
}

TEST(Checkpoint, FilesWithoutIndexAttributesReadWithTheIndicesGiven) {
    // files written before the index attribute: the reader is told the indices by name
    const auto dir = scratch("checkpoint/untagged");
    const mesh::Mesh whole = box(4);
    const auto file = dir / "old.h5";
    io::writeCheckpoint(file, freerun::testing::stateOn(whole, io::meshIdentity(whole)), whole);
    freerun::testing::stripIndexAttributes(file);
    const io::CheckpointData g = io::readCheckpoint(file);
    for (const auto& [name, a] : g.arrays)
        EXPECT_EQ(a.index, io::CheckpointIndex::global) << name << " kept its index attribute";
    freerun::testing::expectStateOn(whole, g, "untagged, whole file", false);

    io::CheckpointReadOptions o;
    o.untagged = freerun::testing::stateIndices();
    freerun::testing::expectStateOn(whole, io::readCheckpoint(file, whole, o), "untagged");
}

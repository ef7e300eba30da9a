// io::Checkpoint: the HDF5 file reads back exactly what was written, tells meshes apart,
// and refuses files that are not freerun checkpoints with a message naming the file.
#include "mesh/generators/BoxMesh.hpp"
#include "solver/io/Checkpoint.hpp"

#include "../TestFiles.hpp"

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

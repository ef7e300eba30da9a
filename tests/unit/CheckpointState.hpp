#pragma once
// A checkpoint state defined from global ids, so that what any rank must read is known
// exactly: cell values f(global cell), face values g(global face) (fluxes signed with the
// face's orientation, others not), boundary-face values h(global boundary face) and an
// array that is not mesh data. All values are exact in binary, so comparisons are exact.

#include "mesh/Mesh.hpp"
#include "solver/io/Checkpoint.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace freerun::testing {

inline double cellValue(std::int64_t g, int j) {
    return 1000.0 + 3.0 * double(g) + double(j) + 0.25;
}
inline double fluxValue(std::int64_t g) {
    return 0.5 + 0.75 * double(g); // never 0, so a wrong sign shows
}
inline double faceValue(std::int64_t g, int j) {
    return -10.0 - double(g) - 0.5 * double(j);
}
inline double boundaryValue(std::int64_t b, int j) {
    return 7.0 + 2.0 * double(b) + 0.125 * double(j);
}
inline const std::vector<double>& historyValues() {
    static const std::vector<double> h{1.5, 2.5, -3.5};
    return h;
}
/// Stands in the rows a rank must not write (ghosts, the far side of processor faces).
constexpr double kNotWritten = -999.0;

/// The state on mesh part `m` as a writer holds it: "U_cells" with ghost rows (holding
/// kNotWritten), "p_cells" without, "phi" signed per face, "face_values" unsigned per face
/// (faces the rank does not count hold kNotWritten), "U_boundary", "history" (global) and
/// an empty "grad_p".
inline io::CheckpointData stateOn(const mesh::Mesh& m, const io::MeshIdentity& whole) {
    using io::CheckpointIndex;
    io::CheckpointData d;
    d.mesh = whole;
    d.transient = true;
    d.algorithm = "pimple";
    d.time = 0.1 + 0.2;
    d.step = 7;
    d.iteration = 7;
    d.fieldWriteIndex = 2;
    d.nextWriteTime = 1.0 / 3.0;
    d.firstResidual = 0.125;
    d.kineticEnergyInitial = 2.0 / 3.0;
    io::CheckpointArray U{3, {}, CheckpointIndex::cell}, p{1, {}, CheckpointIndex::cell};
    for (mesh::Label c = 0; c < m.nCellsWithGhosts(); ++c)
        for (int j = 0; j < 3; ++j)
            U.values.push_back(c < m.nCells ? cellValue(m.globalCell[c], j) : kNotWritten);
    for (mesh::Label c = 0; c < m.nCells; ++c) p.values.push_back(cellValue(m.globalCell[c], 0));
    io::CheckpointArray phi{1, {}, CheckpointIndex::signedFace};
    io::CheckpointArray fv{3, {}, CheckpointIndex::face};
    for (mesh::Label f = 0; f < m.nFaces(); ++f) {
        const bool counts = m.countsFace(f);
        phi.values.push_back(counts ? fluxValue(m.globalFace[f]) : kNotWritten);
        for (int j = 0; j < 3; ++j)
            fv.values.push_back(counts ? faceValue(m.globalFace[f], j) : kNotWritten);
    }
    io::CheckpointArray ub{3, {}, CheckpointIndex::boundaryFace};
    for (mesh::Label f = m.nInternalFaces(); f < m.nFaces(); ++f)
        for (int j = 0; j < 3; ++j)
            ub.values.push_back(boundaryValue(m.globalFace[f] - m.nGlobalInternalFaces, j));
    d.arrays["U_cells"] = U;
    d.arrays["p_cells"] = p;
    d.arrays["phi"] = phi;
    d.arrays["face_values"] = fv;
    d.arrays["U_boundary"] = ub;
    d.arrays["history"] = {1, historyValues(), CheckpointIndex::global};
    d.arrays["grad_p"] = {3, {}, CheckpointIndex::cell};
    return d;
}

/// The names and indices of stateOn's arrays (for files without the index attribute).
inline std::map<std::string, io::CheckpointIndex> stateIndices() {
    using io::CheckpointIndex;
    return {{"U_cells", CheckpointIndex::cell},
            {"p_cells", CheckpointIndex::cell},
            {"phi", CheckpointIndex::signedFace},
            {"face_values", CheckpointIndex::face},
            {"U_boundary", CheckpointIndex::boundaryFace},
            {"history", CheckpointIndex::global},
            {"grad_p", CheckpointIndex::cell}};
}

/// Counts the values of `name` that differ from `expected(row, column)`.
template <class F>
void expectArray(const io::CheckpointData& r, const std::string& name, std::size_t rows,
                 int columns, F expected, const std::string& where) {
    const auto it = r.arrays.find(name);
    ASSERT_NE(it, r.arrays.end()) << where << ": " << name << " missing";
    const io::CheckpointArray& a = it->second;
    ASSERT_EQ(a.columns, columns) << where << ": " << name;
    ASSERT_EQ(a.rows(), rows) << where << ": " << name;
    std::size_t bad = 0, firstBad = rows;
    for (std::size_t i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j)
            if (a.values[i * std::size_t(columns) + std::size_t(j)] != expected(i, j)) {
                ++bad;
                firstBad = std::min(firstBad, i);
            }
    EXPECT_EQ(bad, 0u) << where << ": " << name << ", first wrong row " << firstBad;
}

/// What a reader on mesh part `m` must hold, every local row: cells with ghosts, every face
/// in the local orientation (fluxes negated on flipped faces), the boundary faces. For the
/// whole mesh (serial) this is the file's global layout.
inline void expectStateOn(const mesh::Mesh& m, const io::CheckpointData& r,
                          const std::string& where, bool indices = true) {
    using io::CheckpointIndex;
    const auto nc = static_cast<std::size_t>(m.nCellsWithGhosts());
    const auto nf = static_cast<std::size_t>(m.nFaces());
    const auto nb = static_cast<std::size_t>(m.nFaces() - m.nInternalFaces());
    const mesh::Label ni = m.nInternalFaces();
    EXPECT_EQ(r.time, 0.1 + 0.2) << where;
    EXPECT_EQ(r.step, 7) << where;
    EXPECT_EQ(r.nextWriteTime, 1.0 / 3.0) << where;
    EXPECT_EQ(r.arrays.size(), 7u) << where;
    expectArray(
        r, "U_cells", nc, 3, [&](std::size_t c, int j) { return cellValue(m.globalCell[c], j); },
        where);
    expectArray(
        r, "p_cells", nc, 1, [&](std::size_t c, int) { return cellValue(m.globalCell[c], 0); },
        where);
    expectArray(
        r, "phi", nf, 1,
        [&](std::size_t f, int) {
            const double s = !m.faceFlipped.empty() && m.faceFlipped[f] ? -1.0 : 1.0;
            return s * fluxValue(m.globalFace[f]);
        },
        where);
    expectArray(
        r, "face_values", nf, 3,
        [&](std::size_t f, int j) { return faceValue(m.globalFace[f], j); }, where);
    expectArray(
        r, "U_boundary", nb, 3,
        [&](std::size_t b, int j) {
            return boundaryValue(m.globalFace[ni + mesh::Label(b)] - m.nGlobalInternalFaces, j);
        },
        where);
    expectArray(
        r, "history", historyValues().size(), 1,
        [&](std::size_t i, int) { return historyValues()[i]; }, where);
    ASSERT_EQ(r.arrays.count("grad_p"), 1u) << where;
    EXPECT_TRUE(r.arrays.at("grad_p").values.empty()) << where;
    EXPECT_EQ(r.arrays.at("grad_p").columns, 3) << where;
    if (indices) {
        for (const auto& [name, index] : stateIndices())
            EXPECT_EQ(r.arrays.at(name).index, index) << where << ": " << name;
    }
}

/// Every dataset and attribute of two files' contents equal to the last bit.
inline void expectSameContents(const io::CheckpointData& a, const io::CheckpointData& b) {
    EXPECT_EQ(a.mesh, b.mesh);
    EXPECT_EQ(a.transient, b.transient);
    EXPECT_EQ(a.algorithm, b.algorithm);
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.iteration, b.iteration);
    EXPECT_EQ(a.fieldWriteIndex, b.fieldWriteIndex);
    EXPECT_EQ(a.nextWriteTime, b.nextWriteTime);
    EXPECT_EQ(a.firstResidual, b.firstResidual);
    EXPECT_EQ(a.kineticEnergyInitial, b.kineticEnergyInitial);
    ASSERT_EQ(a.arrays.size(), b.arrays.size());
    for (const auto& [name, x] : a.arrays) {
        ASSERT_EQ(b.arrays.count(name), 1u) << name;
        const auto& y = b.arrays.at(name);
        EXPECT_EQ(x.columns, y.columns) << name;
        EXPECT_EQ(x.index, y.index) << name;
        EXPECT_EQ(x.values, y.values) << name;
    }
}

/// Removes the datasets' `index` attributes, as in files written before it existed.
inline void stripIndexAttributes(const std::filesystem::path& file) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0) << file;
    for (const auto& [name, index] : stateIndices()) {
        const std::string path = "/data/" + name;
        if (H5Aexists_by_name(f, path.c_str(), "index", H5P_DEFAULT) > 0) {
            EXPECT_GE(H5Adelete_by_name(f, path.c_str(), "index", H5P_DEFAULT), 0) << name;
        }
    }
    H5Fclose(f);
}

/// Sets the `index` attribute of one dataset to `value` (a malformed file).
inline void setIndexAttribute(const std::filesystem::path& file, const std::string& dataset,
                              const std::string& value) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0) << file;
    const std::string path = "/data/" + dataset;
    H5Adelete_by_name(f, path.c_str(), "index", H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate_by_name(f, path.c_str(), "index", type, space, H5P_DEFAULT,
                                      H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Awrite(a, type, value.data()), 0);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(f);
}

} // namespace freerun::testing

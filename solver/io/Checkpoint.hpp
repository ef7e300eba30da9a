#pragma once
// HDF5 checkpoint (DESIGN.md outputs, issue 3): one file, checkpoint.h5, holding everything
// a run needs to continue exactly as the uninterrupted run would (bit-identical in serial).
//
// Layout (partition-independent: every dataset is indexed by global cell or face id, which
// in serial are the local ids; a parallel writer gathers into the same layout):
//   /                 attributes: format ("freerun-checkpoint"), version, transient (0/1),
//                     algorithm, time, step, iteration, field_write_index, next_write_time,
//                     first_residual, kinetic_energy_initial
//   /mesh             attributes: cells, faces, internal_faces, points, checksum
//   /data/<name>      float64 datasets, shape [n] or [n, 3], indexed by global cell id
//                     (U_cells, U_old, U_old_old, p_cells, grad_p), global face id (phi,
//                     phi_old, phi_old_old) or boundary face id = face id - internal_faces
//                     (U_boundary, U_patch_values, p_boundary, p_patch_values); the names
//                     and their meaning are app::makeCheckpoint's, this file stores any.
// Written to a temporary name and renamed (io::writeAtomically).

#include "mesh/Mesh.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::io {

class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// What identifies a mesh: counts and a checksum of its points and face connectivity.
struct MeshIdentity {
    std::int64_t cells = 0, faces = 0, internalFaces = 0, points = 0;
    std::uint64_t checksum = 0;
    bool operator==(const MeshIdentity&) const = default;
};
MeshIdentity meshIdentity(const mesh::Mesh& m);
/// "cells 4096, faces 16512 (8192 internal), points 8450, checksum 0x..."
std::string describe(const MeshIdentity& id);

/// One dataset: `columns` values per row (1 for scalars, 3 for vectors), row-major.
struct CheckpointArray {
    int columns = 1;
    std::vector<double> values;
    std::size_t rows() const { return columns > 0 ? values.size() / std::size_t(columns) : 0; }
};

struct CheckpointData {
    MeshIdentity mesh;
    bool transient = false;
    std::string algorithm;            ///< simple | simplec | pimple
    double time = 0;                  ///< simulated time, s (transient)
    std::int64_t step = 0;            ///< time steps taken by the solver (transient)
    std::int64_t iteration = 0;       ///< run-loop counter: iterations (steady) or steps
    std::int64_t fieldWriteIndex = 0; ///< index of the last fields_<i>.vtu written
    double nextWriteTime = 0;         ///< transient: time of the next field write
    double firstResidual = -1;        ///< first-iteration max residual (divergence test)
    double kineticEnergyInitial = 0;  ///< for summary.json
    std::map<std::string, CheckpointArray> arrays;

    /// The array `name`, checked to have `rows` rows of `columns`; throws CheckpointError.
    const CheckpointArray& array(const std::string& name, std::size_t rows, int columns) const;
};

/// Writes `data` to `path` atomically; throws CheckpointError.
void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data);

/// Reads a file written by writeCheckpoint; throws CheckpointError naming the file and
/// what is wrong (missing, not HDF5, not a freerun checkpoint, a malformed dataset).
CheckpointData readCheckpoint(const std::filesystem::path& path);

} // namespace freerun::io

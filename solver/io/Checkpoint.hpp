#pragma once
// HDF5 checkpoint (docs/architecture.md, "Reliability rules"; issue 3): one file, checkpoint.h5,
// holding everything a run needs to continue exactly as the uninterrupted run would (bit-identical
// in serial).
//
// Layout (partition-independent: every mesh dataset is indexed by global cell or face id, so
// a file written on N ranks is the file written serially, and restarts on M ranks):
//   /                 attributes: format ("freerun-checkpoint"), version, transient (0/1),
//                     algorithm, time, step, iteration, field_write_index, next_write_time,
//                     first_residual, kinetic_energy_initial
//   /mesh             attributes: cells, faces, internal_faces, points, checksum (of the
//                     whole mesh)
//   /data/<name>      float64 datasets, shape [n] or [n, 3], with a string attribute `index`
//                     saying what a row is (CheckpointIndex): "cell" (global cell id),
//                     "face" or "signed_face" (global face id; signed values follow the
//                     face's orientation, as fluxes), "boundary_face" (global face id -
//                     internal_faces) or "global" (not mesh data: the same rows on every
//                     rank). Files from before the attribute (same version) lack it; readers
//                     are told the index of those datasets by name (CheckpointReadOptions).
//                     The names and their meaning are app::makeCheckpoint's; this file
//                     stores any.
//
// Parallel: one file, opened collectively with the MPI-IO driver; each rank writes the
// rows it owns (its cells, the faces it counts, its boundary faces) at their global
// positions and reads the rows of all its local cells (ghosts included) and faces. Written
// to a temporary name that rank 0 renames once every rank has closed the file. Every rank
// reaches the same outcome: if one rank fails, all throw the same CheckpointError.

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

/// What a row of a dataset is. On a rank, arrays hold local rows (local cell or face ids);
/// in the file, rows are global ids.
enum class CheckpointIndex {
    global,       ///< not mesh data: the same rows on every rank (rank 0's are written)
    cell,         ///< per cell: nCells or nCellsWithGhosts local rows (owned rows written,
                  ///< owned and ghost rows read)
    face,         ///< per face: nFaces local rows
    signedFace,   ///< per face, the sign follows the face orientation (fluxes): the value
                  ///< is negated on faces stored reversed (Mesh::faceFlipped)
    boundaryFace, ///< per boundary face: nFaces - nInternalFaces local rows
};
/// "global", "cell", "face", "signed_face", "boundary_face" (the `index` attribute).
const char* toString(CheckpointIndex i);

/// One dataset: `columns` values per row (1 for scalars, 3 for vectors), row-major.
struct CheckpointArray {
    int columns = 1;
    std::vector<double> values;
    CheckpointIndex index = CheckpointIndex::global;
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
    /// The rank's mesh the arrays are local to (set by readCheckpoint(path, mesh) and by
    /// app::makeCheckpoint; it must outlive the data). Null: the arrays hold global rows,
    /// as readCheckpoint(path) returns them.
    const mesh::Mesh* localMesh = nullptr;

    /// The array `name`, checked to have `rows` rows of `columns`; throws CheckpointError.
    const CheckpointArray& array(const std::string& name, std::size_t rows, int columns) const;
};

/// Writes `data`, whose arrays are local to `m` (this rank's part of the mesh), to `path`
/// atomically. Collective over m.comm: every rank calls it with the same attributes and
/// the same dataset names, columns and indices. Throws CheckpointError naming the file (on
/// every rank if any rank fails: an array with the wrong number of rows, ranks that
/// disagree, an I/O error).
void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data,
                     const mesh::Mesh& m);

/// writeCheckpoint(path, data, *data.localMesh) if the data has a local mesh; else a serial
/// write of arrays that hold global rows.
void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data);

struct CheckpointReadOptions {
    /// If set, the file must have been written on this mesh (the whole mesh's identity),
    /// checked before any dataset is read ("written on a different mesh").
    const MeshIdentity* mesh = nullptr;
    /// The index of datasets that have no `index` attribute (files written before it); an
    /// untagged dataset not listed here is read as CheckpointIndex::global.
    std::map<std::string, CheckpointIndex> untagged;
};

/// Reads the rows of `m`'s local cells (owned and ghosts), faces (signed values negated on
/// flipped faces) and boundary faces; arrays of index `global` are read whole. Collective
/// over m.comm. Throws CheckpointError naming the file and what is wrong (missing, not
/// HDF5, not a freerun checkpoint, another mesh, a malformed dataset) on every rank if any
/// rank fails. The result's localMesh is &m.
CheckpointData readCheckpoint(const std::filesystem::path& path, const mesh::Mesh& m,
                              const CheckpointReadOptions& options = {});

/// Reads a whole file on the calling rank alone (arrays hold global rows, localMesh null):
/// for tools and tests. Throws CheckpointError as above.
CheckpointData readCheckpoint(const std::filesystem::path& path);

} // namespace freerun::io

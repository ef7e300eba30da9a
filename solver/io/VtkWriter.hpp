#pragma once
// ParaView output (docs/architecture.md, "Interfaces users touch"): time series of cell fields as
// `<basename>_<index>.vtu` and of boundary-face fields as `<basename>_<index>.vtp`, each
// series listed with its times in `<basename>.pvd`. Written through VTK's XML writers
// (binary appended data, zlib level 1 by default: small and fast), every file to a
// temporary name and renamed, so an interrupted run never leaves a half-written file.
//
// Cells are written as VTK_HEXAHEDRON / VTK_WEDGE / VTK_PYRAMID / VTK_TETRA when the cell's
// faces are exactly those of that shape (checked against VTK's own face tables, so ParaView
// sees the same faces the solver uses), otherwise as VTK_POLYHEDRON with a face stream.
// Periodic (cyclic) faces use the neighbour cell's own copy of the face, so cells on both
// sides of a period stay closed.
//
// Parallel output: on a mesh distributed over N > 1 ranks (mesh.comm), every write is
// collective. Each rank writes its owned cells (never ghosts) as the piece
// `<basename>_<index>/<basename>_<index>_<rank>.vtu` with the same builder and the points
// those cells use, and rank 0 writes `<basename>_<index>.pvtu` naming the N pieces with the
// PDataArray declarations; surfaces likewise (`.vtp` pieces of each rank's own faces, possibly
// none, and a `.pvtp`). Rank 0 alone writes the .pvd, which lists the .pvtu/.pvtp; every rank
// keeps the same steps(). A processor face belongs to its local owner only; a periodic
// processor face is stored from the owner's side, so the cyclic shadow logic still closes
// the cells. The pieces go through VTK's serial XML writers and the small summary file is
// written here: VTK's parallel writers would need a vtkMultiProcessController to learn which
// pieces the other ranks wrote, and would name the pieces after the temporary file name.
// Every file is written to a temporary name and renamed; if any rank fails, all ranks throw
// the same error and no summary names a missing piece. One rank (N = 1) writes exactly the
// serial files above.

#include "mesh/Mesh.hpp"

#include <Eigen/Dense>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace freerun::io {

/// A named field to write: exactly one of `scalar` (one value per cell or face) and
/// `vector` (one Vector3d per cell or face) is non-empty. Cell fields hold nCells or
/// nCellsWithGhosts() values (ghost values are ignored); face fields one value per written
/// local face. The data are read during the call only (no copy is kept). On a distributed
/// mesh every rank passes the same names in the same order (a rank without faces on the
/// written patches passes empty spans).
struct FieldView {
    std::string name;
    std::span<const double> scalar;
    std::span<const Eigen::Vector3d> vector;
};

enum class VtkCompression { none, zlib, lz4 };

struct VtkOptions {
    /// zlib is read by every ParaView; lz4 is faster but needs ParaView >= 5.6.
    VtkCompression compression = VtkCompression::zlib;
    int compressionLevel = 1; ///< 1 (fast) .. 9 (small)
    /// false: every cell is a VTK_POLYHEDRON (for testing the polyhedron path).
    bool nativeCellTypes = true;
};

/// One time series of output files in one directory.
class VtkSeries {
public:
    struct Step {
        int index;
        double time;
        std::string file; ///< relative to the directory
    };

    /// Creates `directory` if needed. `basename` is e.g. "fields" or "surfaces".
    VtkSeries(std::filesystem::path directory, std::string basename, VtkOptions options = {});
    ~VtkSeries();
    VtkSeries(VtkSeries&&) noexcept;
    VtkSeries& operator=(VtkSeries&&) noexcept;

    /// Writes `<basename>_<index>.vtu` with all cells and `cellFields` as cell data (one
    /// value per cell), then rewrites `<basename>.pvd`. Writing an index again replaces it.
    /// The cell topology is cached between calls on the same mesh; points are always taken
    /// fresh, so a moving mesh needs nothing special. Throws std::runtime_error.
    /// Distributed mesh: collective; this rank's piece and, on rank 0, `<basename>_<index>.pvtu`.
    void writeCells(const mesh::Mesh& mesh, double time, int index,
                    const std::vector<FieldView>& cellFields);

    /// Writes `<basename>_<index>.vtp`: one polygon per boundary face of the patches
    /// `patchIds`, in that order (faces of a patch in mesh order), with an integer cell
    /// array "patch" (the mesh patch index) and `faceFields` (one value per such face in
    /// the same order); then rewrites `<basename>.pvd`.
    /// Distributed mesh: collective; this rank's faces as a piece and, on rank 0, the .pvtp.
    void writeSurfaces(const mesh::Mesh& mesh, double time, int index,
                       const std::vector<int>& patchIds, const std::vector<FieldView>& faceFields);

    /// For a restart: reads the existing `<basename>.pvd` (if any) and keeps its steps with
    /// time <= `time`, so the collection continues instead of starting over. With a parallel
    /// `comm` (the mesh's): collective; rank 0 reads and rewrites the .pvd and sends its steps
    /// to the others. A collection may mix .vtu and .pvtu steps (a restart on another number
    /// of ranks).
    void resume(double time, const mesh::Communicator& comm = mesh::Communicator());

    /// Forget the cached cell topology (call if the same Mesh object changes topology).
    void invalidateTopology();

    const std::vector<Step>& steps() const { return steps_; }
    std::filesystem::path collectionFile() const { return dir_ / (basename_ + ".pvd"); }
    const std::filesystem::path& directory() const { return dir_; }

private:
    struct Topology;
    enum class Kind { unset, cells, surfaces };

    const Topology& topology(const mesh::Mesh& m);
    void addStep(int index, double time, const std::string& file);
    /// Distributed write: records the step on every rank, writes the .pvd on rank 0.
    void finishStep(const mesh::Communicator& comm, Kind kind, int index, double time,
                    const std::string& file);
    void writeCollection() const;
    void readCollection(double time);

    std::filesystem::path dir_;
    std::string basename_;
    VtkOptions options_;
    Kind kind_ = Kind::unset;
    std::vector<Step> steps_;
    std::unique_ptr<Topology> topo_;
};

/// One-off volume file (for `freerun mesh`): all cells with `cellFields`, written atomically.
/// Distributed mesh: collective; the pieces `<stem>/<stem>_<rank>.vtu` next to `file` and,
/// on rank 0, `<stem>.pvtu` in place of `file`. Returns the file that names the whole mesh.
std::filesystem::path writeMeshVtu(const mesh::Mesh& mesh, const std::filesystem::path& file,
                                   const std::vector<FieldView>& cellFields,
                                   const VtkOptions& options = {});

} // namespace freerun::io

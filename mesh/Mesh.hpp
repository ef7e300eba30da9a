#pragma once
// The face-based polyhedral mesh (docs/architecture.md, "Core data structures").
//
// Faces are stored as a CSR list of point ids. Internal faces come first, ordered by
// (owner, neighbour) with owner < neighbour ("upper-triangular", as OpenFOAM's polyMesh),
// then boundary faces grouped by patch in patch order. The face normal points out of the
// owner cell. Periodic (cyclic) face pairs are merged into single internal faces whose
// neighbour cell centre is shifted by the period; the original two patches survive as
// zero-size patch entries of type `cyclic` so decks and writers still see them.
// Geometry is structure-of-arrays and is recomputed only when the mesh moves.

#include "Parallel.hpp"

#include <Eigen/Dense>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::mesh {

using Vec3 = Eigen::Vector3d;
using Label = std::int32_t;

enum class PatchType { patch, wall, symmetry, empty, cyclic };

const char* toString(PatchType t);
/// Parses "patch", "wall", "symmetry"/"symmetryPlane", "empty", "cyclic"; throws MeshError.
PatchType patchTypeFromString(const std::string& s);

struct Patch {
    std::string name;
    PatchType type = PatchType::patch;
    Label start = 0; ///< first face id
    Label size = 0;  ///< number of faces (0 for a merged cyclic patch)
};

/// A pair of periodic patches merged into internal faces.
struct CyclicPair {
    std::string patchA, patchB;
    Vec3 separation = Vec3::Zero();     ///< x_B = x_A + separation
    std::vector<Label> faces;           ///< internal face ids
    std::vector<std::uint8_t> ownerOnA; ///< 1 if the stored face (owner side) lies on patch A
    /// Point lists of the partner face (the side not stored), for writers.
    std::vector<Label> shadowOffsets{0}, shadowPoints;
};

struct CellZone {
    std::string name;
    std::vector<Label> cells;
};

class MeshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Mesh {
public:
    // ---- topology
    std::vector<Vec3> points;
    std::vector<Label> faceOffsets{0}; ///< size nFaces+1
    std::vector<Label> facePoints;
    std::vector<Label> owner;     ///< size nFaces
    std::vector<Label> neighbour; ///< size nInternalFaces
    Label nCells = 0;             ///< cells this rank owns (all cells in a serial run)
    Label nGhostCells = 0;        ///< one layer of other ranks' cells, stored after the owned ones
    std::vector<Patch> patches;
    std::vector<CellZone> zones;
    std::vector<CyclicPair> cyclics;
    /// 2 for a one-cell-thick mesh with `empty` patches (the empty direction is `emptyAxis`).
    int dimension = 3;

    // ---- distribution (Decompose.hpp; identity in a serial run)
    // Processor faces are internal faces whose neighbour is a ghost (>= nCells); their owner
    // is always the local cell, so each of the two ranks stores the face from its own side.
    // Cell values of ghosts are refreshed by `halo`; cell gathers and matrix rows cover the
    // owned cells only.
    Communicator comm;
    Halo halo;
    std::vector<std::int64_t> globalCell; ///< per local cell (owned + ghost): id in the whole mesh
    std::vector<std::int64_t> globalFace; ///< per local face: id in the whole mesh
    /// 1 where the local face is the whole mesh's face reversed (a processor face whose
    /// global owner is the ghost). Sums over faces skip these, so each face counts once.
    std::vector<std::uint8_t> faceFlipped;
    std::int64_t nGlobalCells = 0, nGlobalFaces = 0, nGlobalInternalFaces = 0;

    // ---- geometry (computeGeometry)
    std::vector<Vec3> Cf;       ///< face centres
    std::vector<Vec3> Sf;       ///< face area vectors (out of the owner)
    std::vector<double> magSf;  ///< |Sf|
    std::vector<Vec3> C;        ///< cell centres (owned and ghost)
    std::vector<double> V;      ///< cell volumes (owned and ghost)
    std::vector<double> weight; ///< owner interpolation weight (internal); 1 on boundary
    std::vector<Vec3> delta;    ///< owner centre to neighbour centre (internal), to Cf (boundary)
    /// Per internal face: add to C[neighbour] for its periodic image. Empty on a mesh (or
    /// part) without periodic faces, where it would be zero on every face (24 B a face);
    /// read it through neighbourShiftOf.
    std::vector<Vec3> neighbourShift;
    /// Counters that caches of geometry compare with the value they were built at (mesh/
    /// Motion.hpp). geometryVersion changes whenever points move; shapeVersion only when
    /// distances within the mesh change, not under a rigid motion of the whole mesh (which
    /// keeps volumes, areas, weights and wall distances, and turns every vector).
    std::uint64_t geometryVersion = 0, shapeVersion = 0;

    // ---- cell-to-face addressing (computeGeometry)
    // Kernels loop over faces writing one value per face, then over cells gathering their
    // faces' values (docs/architecture.md, "Performance rules"): both loops thread without atomics,
    // and each cell sums in the order of this list (increasing face id: internal faces first, then
    // its boundary faces), whatever the number of threads.
    std::vector<Label> cellFaceOffsets{0}; ///< size nCells+1: cell c's faces are
                                           ///< cellFaces[cellFaceOffsets[c] .. [c+1])
    std::vector<Label> cellFaces;          ///< face ids, increasing per cell
    std::vector<std::int8_t> cellFaceSign; ///< +1 if the cell owns the face (Sf points out)
    std::vector<Label> boundaryFacePatch;  ///< patch index per boundary face (f - nInternal)

    Label nFaces() const { return static_cast<Label>(owner.size()); }
    Vec3 neighbourShiftOf(Label f) const {
        return neighbourShift.empty() ? Vec3::Zero() : neighbourShift[f];
    }
    Label nCellsWithGhosts() const { return nCells + nGhostCells; }
    /// The rank stores this face's global orientation (false on the far side of a processor
    /// face): reductions over faces count a face where this holds.
    bool countsFace(Label f) const { return faceFlipped.empty() || !faceFlipped[f]; }
    Label nInternalFaces() const { return static_cast<Label>(neighbour.size()); }
    std::span<const Label> face(Label f) const {
        return {facePoints.data() + faceOffsets[f],
                static_cast<std::size_t>(faceOffsets[f + 1] - faceOffsets[f])};
    }
    const Patch& patch(const std::string& name) const;
    int patchIndex(const std::string& name) const; ///< -1 if absent
    /// Which patch a boundary face belongs to.
    int patchOfFace(Label f) const;

    std::span<const Label> cellFaceRange(Label c) const {
        return {cellFaces.data() + cellFaceOffsets[c],
                static_cast<std::size_t>(cellFaceOffsets[c + 1] - cellFaceOffsets[c])};
    }

    /// Face centres/areas, cell centres/volumes, weights, deltas, cell-to-face addressing.
    void computeGeometry();
    /// The cell-to-face addressing alone (called by computeGeometry).
    void computeCellFaces();
    /// Topology consistency (sizes, ranges, ordering, closed cells); throws MeshError.
    void checkTopology() const;
    /// Volume of the whole mesh (summed over ranks).
    double totalVolume() const;
    /// Marks a one-rank mesh as the whole mesh: global ids are the local ones.
    void setSerialIdentity();
    /// Frees the geometry, the cell-to-face addressing and the global numbering, keeping the
    /// topology (points, faces, owner, neighbour, patches, zones, cyclics): what a whole mesh
    /// needs while the parts are cut from it, at a quarter of its memory.
    void releaseGeometry();
};

} // namespace freerun::mesh

#pragma once
// OpenFOAM polyMesh (ASCII) reader and writer.
//
// The reader accepts what blockMesh, snappyHexMesh and friends write: a FoamFile header,
// C/C++ comments, counted parenthesised lists, faces as `n(a b ...)` (faceList) or the
// two-list faceCompactList form. Cells are rebuilt from owner/neighbour and passed through
// MeshBuilder, so face ordering, orientation and periodic merging are the shared ones.
// Patch types: wall, symmetry/symmetryPlane, empty and cyclic map to their own kind;
// processor patches are an error (decomposed cases are not read); anything else is `patch`.

#include "../Mesh.hpp"

#include <filesystem>

namespace freerun::mesh {

/// `dir` is a polyMesh directory or a case directory (then dir/constant/polyMesh is read).
/// Coordinates are multiplied by `scale`. Throws MeshError naming file, line, found and
/// expected.
Mesh readFoamPolyMesh(const std::filesystem::path& dir, double scale = 1.0);

/// Writes caseDir/constant/polyMesh/{points,faces,owner,neighbour,boundary} (ASCII, read by
/// OpenFOAM v1912). Merged periodic pairs are written as two `cyclic` patches with
/// `neighbourPatch` and a translational `separationVector`. Files are written to a
/// temporary name and renamed. Throws MeshError on I/O failure.
void writeFoamPolyMesh(const Mesh& m, const std::filesystem::path& caseDir);

} // namespace freerun::mesh

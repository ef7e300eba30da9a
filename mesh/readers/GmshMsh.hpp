#pragma once
// Gmsh MSH 4.1 ASCII reader.
//
// 3D elements (tetrahedron, hexahedron, prism, pyramid; for curved/high-order elements
// only the corner nodes are used) become cells. 2D elements (triangle, quadrangle) on an
// entity in a physical group become boundary faces of the patch named after the group
// (its physical name, or the group number if unnamed); if an entity is in several
// physical groups the first one listed wins. Boundary faces in no group go to the patch
// "defaultFaces" (present only when it has faces). 3D physical groups become cell zones.
// Unknown sections are skipped. Nodes used by no cell are dropped.

#include "../Mesh.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace freerun::mesh {

/// Name of the patch that receives boundary faces in no physical group.
inline constexpr const char* gmshDefaultPatch = "defaultFaces";

/// Reads `file`; coordinates are multiplied by `scale`. `patchTypes` sets the type of
/// named patches (default `patch`); naming a patch the file lacks, or asking for
/// `cyclic`, is an error. A non-empty `empty` patch makes the mesh two-dimensional.
/// Throws MeshError naming file:line, what was found and what was expected.
Mesh readGmshMsh(const std::filesystem::path& file, double scale = 1.0,
                 const std::map<std::string, PatchType>& patchTypes = {});

} // namespace freerun::mesh

#pragma once
// Builds a face-based Mesh from cells given as vertex lists of standard shapes (hexahedron,
// prism, tetrahedron, pyramid) or as explicit polyhedra, plus boundary faces tagged with
// patch names. Shared by the generators and the Gmsh reader, so every source of cells gets
// the same face matching, ordering and orientation.

#include "Mesh.hpp"

#include <map>
#include <string>
#include <vector>

namespace freerun::mesh {

enum class CellShape { tetrahedron, pyramid, prism, hexahedron };

class MeshBuilder {
public:
    explicit MeshBuilder(std::vector<Vec3> points) : points_(std::move(points)) {}

    /// Vertex ordering as in Gmsh/VTK: hex 0-3 bottom, 4-7 top; prism 0-2 bottom, 3-5 top;
    /// pyramid 0-3 base, 4 apex. Orientation is fixed from geometry, so either winding works.
    Label addCell(CellShape shape, std::span<const Label> vertices);
    /// A polyhedron given by its faces: in any orientation (fixed from the geometry about
    /// the vertex average), or, with orientFromGeometry = false, each face already ordered
    /// so its normal points out of the cell (as polyMesh stores them).
    Label addPolyhedron(const std::vector<std::vector<Label>>& faces,
                        bool orientFromGeometry = true);

    /// Declares a patch (order of declaration = order in the mesh).
    void addPatch(const std::string& name, PatchType type);
    /// Tags a boundary face (by its vertices, any order) with a declared patch.
    void tagBoundaryFace(const std::string& patch, std::span<const Label> vertices);
    /// Boundary faces left untagged go to this patch (declared on first use); if unset,
    /// an untagged face is an error.
    void setDefaultPatch(const std::string& name, PatchType type);
    /// Merge two declared patches into periodic internal faces: x_B = x_A + separation.
    void addCyclic(const std::string& patchA, const std::string& patchB, const Vec3& separation);
    void addZone(const std::string& name, std::vector<Label> cells);
    void setDimension(int d) { dimension_ = d; }

    /// Matches faces, orders them, computes geometry. Throws MeshError on open cells,
    /// faces shared by more than two cells, or unmatched periodic faces. Consumes the
    /// builder: its arrays are released as soon as the mesh no longer needs them, so the
    /// peak memory of a build is not the builder's and the mesh's together.
    Mesh build();

private:
    std::vector<Vec3> points_;
    // Every face of every cell, outward, as one CSR list (entry e has the vertices
    // entryVerts_[entryStart_[e] .. entryStart_[e+1])): one allocation instead of one per
    // face, which for hexahedra cost more than the vertices themselves.
    std::vector<Label> entryVerts_;
    std::vector<std::size_t> entryStart_{0};
    std::vector<Label> faceCell_; // cell of each entry
    Label nCells_ = 0;
    std::vector<std::pair<std::string, PatchType>> patchDecl_;
    std::map<std::vector<Label>, int> boundaryTag_; // sorted vertices -> patch index
    int defaultPatch_ = -1;
    struct Cyc {
        std::string a, b;
        Vec3 sep;
    };
    std::vector<Cyc> cyclic_;
    std::vector<CellZone> zones_;
    int dimension_ = 3;
    int declaredPatch(const std::string& name) const;
    void addCellFace(Label cell, std::span<const Label> face, const Vec3& cellAverage,
                     bool orientFromGeometry);
    std::span<const Label> entry(std::size_t e) const {
        return {entryVerts_.data() + entryStart_[e], entryStart_[e + 1] - entryStart_[e]};
    }
};

} // namespace freerun::mesh

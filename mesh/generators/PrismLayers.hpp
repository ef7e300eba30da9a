#pragma once
// Prism layers grown from a triangulated wall into the fluid (docs/propellers.md,
// "Prism layers"): each wall point moves along its normal (the angle-weighted mean of its
// triangles' normals) by the layers' heights, so every wall triangle becomes a stack of
// prisms whose first cell has a chosen height (for a target y+) and whose heights grow
// geometrically away from the wall. The top of the stack is the surface a tetrahedral
// mesher fills the rest of the fluid from.
//
// Where the wall has edges (a trailing edge, a tip, a blade root on its hub) the normal of
// a point is the mean of faces that disagree: its height is raised by 1 / min(n . n_f)
// (capped at 2) so each face keeps its layer thickness, and the whole stack is kept below
// half of the shortest wall edge at the point. A point whose prisms come out inverted has
// its thickness halved (and its neighbours' eased towards it) until every prism is valid.

#include "../Mesh.hpp"

#include <array>
#include <vector>

namespace freerun::mesh {

struct LayerSpec {
    int count = 0;          ///< layers (0: none)
    double firstHeight = 0; ///< m, of the layer on the wall
    double growth = 1.2;    ///< height of a layer over the one below it
};

/// Total thickness of the layers, firstHeight (growth^count - 1) / (growth - 1).
double layersThickness(const LayerSpec& spec);

/// Checks count in [1, 50], a positive first height and growth in [1, 3]; throws MeshError
/// naming the value.
void validate(const LayerSpec& spec);

struct WallTriangles {
    std::vector<Vec3> points;
    std::vector<std::array<Label, 3>> triangles;
};

/// Orients every closed shell of `wall` so that neighbouring triangles traverse their shared
/// edge in opposite directions and the normals ((b - a) x (c - a)) point out of the solid
/// the shell encloses (its signed volume positive). Throws MeshError for an edge not shared
/// by exactly two triangles (an open or non-manifold wall).
void orientOutOfSolids(WallTriangles& wall);

struct GrownLayers {
    int count = 0; ///< layers
    /// the point of layer k = 1..count above wall point i: points[(k - 1) n + i], n the
    /// number of wall points (layer 0 is the wall)
    std::vector<Vec3> points;
    std::vector<double> thickness; ///< m, of the stack at each wall point
    int thinned = 0;               ///< wall points whose stack is thinner than the spec's
    double minPrismVolume = 0;     ///< m^3, of the smallest tetrahedron of any prism's split
};

/// Grows `spec`'s layers from `wall` (oriented: normals into the fluid). Throws MeshError if
/// some prism cannot be made valid.
GrownLayers growLayers(const WallTriangles& wall, const LayerSpec& spec);

/// The point index of layer k (0 = wall) above wall point i, in a numbering where the wall
/// points come first and layer k's follow as GrownLayers::points has them.
inline Label layerPoint(Label i, int k, Label wallPoints) {
    return k == 0 ? i : wallPoints * k + i;
}

} // namespace freerun::mesh

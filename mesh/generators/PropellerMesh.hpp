#pragma once
// A propeller in open water as a finite-volume mesh (docs/propellers.md, "Meshing"): the
// propeller solid of PropellerCad.hpp inside a cylindrical rotating region, inside a
// cylindrical stationary domain on the same axis, meshed with Gmsh from the OpenCASCADE
// model (tetrahedra; surface sizes from the blade's chord, refined where the blade curves:
// its leading and trailing edges and tip). The two regions share their interface nodes
// (one conforming mesh), so the rotating region is a cell zone an MRF zone can turn.
//
// Frame: the propeller's (PropellerBlade.hpp): its plane at x = 0, thrust along +x, so the
// water comes from +x in open water. The domain spans x = -downstream to +upstream.
// Patches: blades and hub (walls, turning with the zone), duct (a wall, with a duct only),
// inlet (x = +upstream), outlet (x = -downstream), farfield (the domain's side). Zones:
// rotating, stationary.

#include "../Mesh.hpp"
#include "../MeshSize.hpp"
#include "PrismLayers.hpp"
#include "PropellerCad.hpp"

namespace freerun::mesh {

struct PropellerMeshSpec {
    PropellerModel propeller;
    // the rotating region, a cylinder on the axis holding the propeller (and its duct)
    double regionDiameter = 0; ///< m
    double regionForward = 0;  ///< m, its end ahead of the propeller plane (x > 0)
    double regionAft = 0;      ///< m, its end behind the plane (x = -regionAft)
    // the domain, a cylinder on the axis
    double domainDiameter = 0; ///< m
    double upstream = 0;       ///< m, inlet at x = +upstream
    double downstream = 0;     ///< m, outlet at x = -downstream
    // element sizes (m): on the blades, the hub and the duct; least, where the surface
    // curves; in the rotating region; at the domain's far boundary
    double bladeSize = 0;
    double edgeSize = 0;
    double regionSize = 0;
    double farSize = 0;
    double curvaturePoints = 12; ///< elements per 2 pi radius of curvature (Gmsh)
    /// rad: the propeller turned about +x in the mesh (blade 0 off +y by this angle), e.g.
    /// a 1/Z turn to check that the MRF result does not depend on where the blades sit
    double clocking = 0;
    /// prism layers on the blades, hub and duct (PrismLayers.hpp); count 0: tetrahedra only
    LayerSpec layers;
};

/// The defaults for `propeller`: a rotating region 0.1 D clear of the propeller (blades with
/// their rake and skew, hub, duct), a domain 8 D across from 4 D upstream to 8 D downstream,
/// sizes 0.03 D on the walls (down to a quarter of that where they curve), 0.06 D in the
/// rotating region, 0.5 D far away.
PropellerMeshSpec propellerMeshDefaults(const PropellerModel& propeller);

/// The spec's sizes and extents: positive, ordered (edge <= blade <= region <= far), and the
/// propeller (with rake and skew, hub and duct) inside the rotating region, the region
/// inside the domain. Throws MeshError naming the value, what was found and what was
/// expected.
void validate(const PropellerMeshSpec& spec);

/// The mesh's size before it is built, from its volumes and sizes: tetrahedra of the region
/// size in the rotating region, of the far size outside it, and the layer from the walls'
/// size to the region's (regular tetrahedra of edge h have the volume h^3 / (6 sqrt 2)),
/// times 1.3 for the refinement where the walls curve (the case's coarse mesh: 61 207
/// cells, estimated 56 816), and the layers' prisms on wall triangles of the blade size.
/// For the memory and index checks before Gmsh runs. It misses where the refinement by
/// curvature dominates: the small ducted thruster of test_propeller_mesh has 4x the wall
/// triangles it assumes (126 266 cells with layers, estimated about 32 000).
MeshSize propellerMeshSize(const PropellerMeshSpec& spec);

struct PropellerMeshReport {
    double seconds = 0;        ///< Gmsh's time (CAD and mesh)
    double regionVolume = 0;   ///< m^3, of the rotating region's fluid (OpenCASCADE)
    double domainVolume = 0;   ///< m^3, of all the fluid (OpenCASCADE)
    double bladeArea = 0;      ///< m^2, of the blades' surface (OpenCASCADE)
    double hubArea = 0;        ///< m^2, wetted
    double ductArea = 0;       ///< m^2
    std::size_t triangles = 0; ///< on the walls
    std::size_t prisms = 0;    ///< in the layers
    int thinnedPoints = 0;     ///< wall points whose layers were thinned (PrismLayers.hpp)
};

/// Builds the mesh (Gmsh session of its own; see PropellerCad.hpp). Throws MeshError when
/// the spec is invalid or OpenCASCADE or Gmsh fail.
Mesh makePropellerMesh(const PropellerMeshSpec& spec, PropellerMeshReport* report = nullptr);

} // namespace freerun::mesh

// Propeller mesh specs shared by the propeller-mesh tests (test_propeller_mesh and the slow
// test_propeller_mesh_layers): the defaults with a domain and sizes, and the T200-size
// ducted thruster of cases/thruster-bollard.
#pragma once

#include "mesh/generators/PropellerMesh.hpp"

#include <array>

namespace freerun::testing {

/// The default spec for `m` with the domain (diameter, upstream, downstream) and the sizes
/// (blade, edge, region, far; m) given.
inline mesh::PropellerMeshSpec specOf(const mesh::PropellerModel& m, std::array<double, 3> domain,
                                      std::array<double, 4> sizes, double curvaturePoints) {
    mesh::PropellerMeshSpec s = mesh::propellerMeshDefaults(m);
    s.domainDiameter = domain[0];
    s.upstream = domain[1];
    s.downstream = domain[2];
    s.bladeSize = sizes[0];
    s.edgeSize = sizes[1];
    s.regionSize = sizes[2];
    s.farSize = sizes[3];
    s.curvaturePoints = curvaturePoints;
    return s;
}

/// The thruster of cases/thruster-bollard: a B3-65, P/D 1.0, D 76 mm, hub ratio 0.18, in a
/// NACA 0012 duct of 80 mm inner diameter and 38 mm length, blades of `sections` x
/// `chordPoints`; meshed coarser than the case (sizes 4/1.2/8/40 mm, domain 0.3 m).
inline mesh::PropellerMeshSpec thrusterSpec(int sections, int chordPoints) {
    mesh::PropellerModel m;
    m.blade = mesh::bSeriesBlade(0.076, 3, 1.0, 0.65, 0.18);
    m.hub.forward = 0.016;
    m.hub.aft = 0.02;
    m.duct = mesh::DuctSpec{0.080, 0.038, 0.12, 0.0};
    m.sections = sections;
    m.chordPoints = chordPoints;
    return specOf(m, {0.3, 0.15, 0.3}, {0.004, 0.0012, 0.008, 0.04}, 4);
}

} // namespace freerun::testing

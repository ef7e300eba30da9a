// The propeller in open water as a finite-volume mesh (mesh/generators/PropellerMesh): a
// B4-70 in its rotating region inside a cylindrical domain, meshed by Gmsh. The mesh fills
// the fluid the CAD model leaves (volumes and wetted areas against OpenCASCADE's), the
// rotating region is a cell zone of exactly the cells inside it, the tetrahedra are good
// enough for the solver, and bad specs are refused with the value named
// (docs/propellers.md, "Meshing").
#include "../TestFiles.hpp"
#include "PropellerMeshSpecs.hpp"
#include "mesh/Quality.hpp"
#include "mesh/generators/PropellerMesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace freerun::mesh;
using freerun::testing::specOf;
using freerun::testing::thrusterSpec;

namespace {

PropellerMeshSpec coarseB470() {
    PropellerModel m;
    m.blade = bSeriesBlade(0.25, 4, 1.0, 0.70, 0.167);
    m.hub.forward = 0.05;
    m.hub.aft = 0.06;
    m.sections = 13;
    m.chordPoints = 16;
    return specOf(m, {1.25, 1.0, 2.0}, {0.01, 0.0025, 0.02, 0.12}, 6);
}

std::string failure(const PropellerMeshSpec& s) {
    return freerun::testing::errorText<MeshError>([&] { validate(s); });
}

double zoneVolume(const Mesh& m, const std::string& name) {
    for (const auto& z : m.zones)
        if (z.name == name) {
            double v = 0;
            for (Label c : z.cells) v += m.V[c];
            return v;
        }
    return -1;
}

double patchArea(const Mesh& m, const std::string& name) {
    const int p = m.patchIndex(name);
    if (p < 0) return -1;
    const Patch& pa = m.patches[static_cast<std::size_t>(p)];
    double a = 0;
    for (Label f = pa.start; f < pa.start + pa.size; ++f) a += m.magSf[f];
    return a;
}

} // namespace

TEST(PropellerMesh, FillsTheFluidWithARotatingZone) {
    const PropellerMeshSpec s = coarseB470();
    PropellerMeshReport r;
    const Mesh m = makePropellerMesh(s, &r);
    // every cell a tetrahedron, in exactly one of the two zones
    ASSERT_EQ(m.zones.size(), 2u);
    EXPECT_EQ(m.zones[0].name, "rotating");
    EXPECT_EQ(m.zones[1].name, "stationary");
    EXPECT_EQ(Label(m.zones[0].cells.size() + m.zones[1].cells.size()), m.nCells);
    EXPECT_GT(m.nCells, 30000);
    EXPECT_LT(m.nCells, 120000);
    // the zones' volumes are OpenCASCADE's fluid volumes less what the tetrahedra's flat
    // faces cut off the cylinders, O((h / R)^2) of the volume (measured: rotating -0.73 %,
    // all -0.45 %)
    EXPECT_NEAR(zoneVolume(m, "rotating") / r.regionVolume - 1, -0.0073, 0.005);
    double total = 0;
    for (Label c = 0; c < m.nCells; ++c) total += m.V[c];
    EXPECT_NEAR(total / r.domainVolume - 1, -0.0045, 0.003);
    // and the region's is its cylinder's less the propeller's solid
    const double pi = std::numbers::pi;
    const double cylinder =
        pi * 0.25 * s.regionDiameter * s.regionDiameter * (s.regionForward + s.regionAft);
    EXPECT_GT(r.regionVolume, cylinder - 3.5e-4); // the B4-70 solid is 2.8e-4 m^3
    EXPECT_LT(r.regionVolume, cylinder - 2.5e-4);
    // wetted areas: the triangles' against the CAD surfaces' (measured: blades -0.08 %, hub
    // -0.82 %, the inlet's disk -0.60 %: chords of the circles)
    EXPECT_NEAR(patchArea(m, "blades") / r.bladeArea - 1, 0, 1e-2);
    EXPECT_NEAR(patchArea(m, "hub") / r.hubArea - 1, 0, 1e-2);
    EXPECT_NEAR(patchArea(m, "inlet") / (pi * 0.25 * 1.25 * 1.25) - 1, 0, 2e-2);
    EXPECT_EQ(m.patches[static_cast<std::size_t>(m.patchIndex("blades"))].type, PatchType::wall);
    EXPECT_EQ(m.patches[static_cast<std::size_t>(m.patchIndex("farfield"))].type, PatchType::patch);
    // quality: closed cells, positive volumes, the solver's limits on non-orthogonality
    const QualityReport q = assessQuality(m);
    EXPECT_TRUE(q.ok()) << formatQualityReport(q);
    EXPECT_LT(q.maxNonOrthogonality, 85.0); // measured 82.66 deg with the sharp trailing edge
    // the estimate before meshing (the memory check's) is within 30 % of the count
    const double planned = double(propellerMeshSize(s).cells);
    std::printf("%d cells (estimated %.0f), rotating %+.3f %%, all %+.3f %% of the CAD volumes, "
                "max non-orthogonality %.2f deg\n",
                m.nCells, planned, 100 * (zoneVolume(m, "rotating") / r.regionVolume - 1),
                100 * (total / r.domainVolume - 1), q.maxNonOrthogonality);
    EXPECT_NEAR(planned / m.nCells, 1, 0.3);
}

TEST(PropellerMesh, RefusesBadSpecs) {
    PropellerMeshSpec s = coarseB470();
    s.regionDiameter = 0.26; // the tip radius is 0.125 m plus a blade size
    EXPECT_NE(failure(s).find("rotating region: diameter 0.26 m, expected at least"),
              std::string::npos)
        << failure(s);
    s = coarseB470();
    s.regionAft = 0.03; // the hub reaches x = -0.06 m
    EXPECT_NE(failure(s).find("rotating region: aft 0.03 m"), std::string::npos) << failure(s);
    s = coarseB470();
    s.domainDiameter = 0.3;
    EXPECT_NE(failure(s).find("domain: diameter 0.3 m"), std::string::npos) << failure(s);
    s = coarseB470();
    s.bladeSize = 0.05; // larger than the region's size
    EXPECT_NE(failure(s).find("expected edge <= blade <= region <= far"), std::string::npos)
        << failure(s);
    s = coarseB470();
    s.edgeSize = 1e-5; // Gmsh would refine the sharp trailing edges down to it
    EXPECT_NE(failure(s).find("sizes: edge 1e-05 m, expected at least a twentieth"),
              std::string::npos)
        << failure(s);
    s = coarseB470();
    s.farSize = -1;
    EXPECT_NE(failure(s).find("sizes: far -1 m, expected a positive length"), std::string::npos)
        << failure(s);
}

// The ducted thruster of cases/thruster-bollard, coarser: the duct is a wall patch of the
// CAD's area, its section's leading edge upstream (+x, where the water comes from), its
// narrowest inner radius D_in / 2 at 0.3 of the chord from the leading edge (NACA 4-digit:
// the largest thickness), and its trailing edge closed for meshing (the open NACA edge's
// thin face made slivers: 110 faces above 70 deg on a ducted mesh of 148 k cells).
TEST(PropellerMesh, DuctedThrusterHasItsDuctUpstreamAndClosed) {
    const PropellerMeshSpec s = thrusterSpec(9, 12);
    const double L = s.propeller.duct->length, innerRadius = 0.5 * s.propeller.duct->innerDiameter;
    PropellerMeshReport r;
    const Mesh mesh = makePropellerMesh(s, &r);
    const int d = mesh.patchIndex("duct");
    ASSERT_GE(d, 0);
    const Patch& duct = mesh.patches[static_cast<std::size_t>(d)];
    EXPECT_EQ(duct.type, PatchType::wall);
    EXPECT_NEAR(patchArea(mesh, "duct") / r.ductArea - 1, 0, 1e-2);
    // the duct's points: the narrowest radius and where it is, and the spread of radii at
    // the trailing edge (x = -L/2)
    double rMin = 1e9, xAtMin = 0, xMin = 1e9, xMax = -1e9;
    for (Label f = duct.start; f < duct.start + duct.size; ++f)
        for (Label k = mesh.faceOffsets[f]; k < mesh.faceOffsets[f + 1]; ++k) {
            const Vec3& p = mesh.points[mesh.facePoints[k]];
            const double rad = std::hypot(p.y(), p.z());
            if (rad < rMin) rMin = rad, xAtMin = p.x();
            xMin = std::min(xMin, p.x());
            xMax = std::max(xMax, p.x());
        }
    double teLow = 1e9, teHigh = 0;
    for (Label f = duct.start; f < duct.start + duct.size; ++f)
        for (Label k = mesh.faceOffsets[f]; k < mesh.faceOffsets[f + 1]; ++k) {
            const Vec3& p = mesh.points[mesh.facePoints[k]];
            if (p.x() > xMin + 1e-6) continue;
            teLow = std::min(teLow, std::hypot(p.y(), p.z()));
            teHigh = std::max(teHigh, std::hypot(p.y(), p.z()));
        }
    std::printf("duct: x %.5f to %.5f m, narrowest radius %.5f m at x %.5f m; trailing edge "
                "radii %.6f to %.6f m; %d cells\n",
                xMin, xMax, rMin, xAtMin, teLow, teHigh, mesh.nCells);
    EXPECT_NEAR(xMin, -0.5 * L, 1e-6);
    EXPECT_NEAR(xMax, 0.5 * L, 1e-6);
    // the chords of the inner circle put the triangles' points on it, not inside
    EXPECT_NEAR(rMin, innerRadius, 2e-5);
    EXPECT_NEAR(xAtMin, 0.5 * L - 0.3 * L, 0.1 * L);
    EXPECT_LT(teHigh - teLow, 1e-6) << "the trailing edge is open";
    const QualityReport q = assessQuality(mesh);
    EXPECT_TRUE(q.ok()) << formatQualityReport(q);
}

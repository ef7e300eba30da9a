#pragma once
// Shared pieces of the flow verification tests: 2D boxes, volume-weighted norms, observed
// orders and a steady driver with a residual target.

#include "mesh/generators/BoxMesh.hpp"
#include "mesh/generators/CylinderOGrid.hpp"
#include "mesh/generators/HullOfRevolution.hpp"
#include "solver/flow/FlowDriver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <vector>

namespace freerun::test {

using mesh::Label;
using mesh::PatchType;
using mesh::Vec3;

/// A one-cell-thick box in the x-y plane; zmin/zmax are one `empty` patch "frontAndBack".
inline mesh::Mesh makeBox2D(int nx, int ny, const Vec3& lo, const Vec3& hi,
                            std::array<PatchType, 4> sides, double perturbation = 0.0,
                            unsigned seed = 12345) {
    mesh::BoxSpec spec;
    spec.min = lo;
    spec.max = hi;
    spec.cells = {nx, ny, 1};
    spec.twoD = true;
    spec.patchNames = {"xmin", "xmax", "ymin", "ymax", "frontAndBack", "frontAndBack"};
    spec.patchTypes = {sides[0], sides[1], sides[2], sides[3], PatchType::empty, PatchType::empty};
    spec.perturbation = perturbation;
    spec.seed = seed;
    return mesh::makeBox(spec);
}

/// A small O-grid round a cylinder of diameter 1 m at the origin (64 x 48 cells, far field
/// 10 D upstream and to the sides): the moving-body tests.
inline mesh::Mesh smallCylinderGrid(double downstream, double firstCellHeight) {
    mesh::CylinderSpec spec;
    spec.upstream = 10;
    spec.downstream = downstream;
    spec.halfHeight = 10;
    spec.cellsAround = 64;
    spec.cellsRadial = 48;
    spec.firstCellHeight = firstCellHeight;
    return mesh::makeCylinderOGrid(spec);
}

/// A sphere of diameter 1 m (the hull-of-revolution mesh of an ellipsoid with L = D, nose at
/// x = 0, centre at (0.5, 0, 0)) in a spherical far field of radius 5 m about its centre, 24
/// cell layers from a first cell of 2.5 mm growing by 1.2: the added-mass tests. Patches
/// "hull" and "farfield"; (cellsAround cellsAlong + (cellsAround/4)^2 2) 24 cells.
inline mesh::Mesh smallSphereGrid(int cellsAround, int cellsAlong) {
    mesh::HullSpec spec;
    spec.profile = mesh::makeEllipsoidProfile(1.0, 1.0);
    spec.cellsAround = cellsAround;
    spec.cellsAlong = cellsAlong;
    spec.cellsNormal = 24;
    spec.firstCellHeight = 2.5e-3;
    spec.growthRatio = 1.2;
    spec.farField = mesh::HullFarField::sphere;
    spec.farFieldRadius = 5.0;
    return mesh::makeHullOfRevolution(spec);
}

/// The added-mass tests' flow about smallSphereGrid: PIMPLE with BDF2, up to 30 outer
/// iterations unrelaxed (the pressure answers the body at once), Gauss gradients (curved
/// wall layers, docs/meshing.md); the fluid at rest on the hull and the far field.
inline flow::FlowSettings sphereFlow(double nu, double outerTolerance) {
    flow::FlowSettings s;
    s.nu = nu;
    s.algorithm = flow::Algorithm::pimple;
    s.timeScheme = core::TimeScheme::bdf2;
    s.outerCorrectors = 30;
    s.innerCorrectors = 2;
    s.outerTolerance = outerTolerance;
    s.alphaU = 1;
    s.alphaP = 1;
    s.gradient = core::GradientMethod::gauss;
    s.convectionGradient = core::GradientMethod::gauss;
    return s;
}

/// The hull and the far field of smallSphereGrid at rest (the hull's velocity is set by the
/// motion after this), then initialised; returns the hull patch.
inline std::size_t stillFluidAroundSphere(flow::IncompressibleFlow& fl) {
    const mesh::Mesh& m = fl.mesh();
    const auto hull = static_cast<std::size_t>(m.patchIndex("hull"));
    fl.U.setPatch(hull, core::BcKind::fixedValue, Vec3::Zero());
    fl.U.setPatch(static_cast<std::size_t>(m.patchIndex("farfield")), core::BcKind::fixedValue,
                  Vec3::Zero());
    fl.initialise();
    return hull;
}

/// sqrt( sum V |e|^2 / sum V ) of a per-cell error.
inline double l2Norm(const mesh::Mesh& m, const std::function<double(Label)>& errSq) {
    double s = 0, v = 0;
    for (Label c = 0; c < m.nCells; ++c) {
        s += m.V[c] * errSq(c);
        v += m.V[c];
    }
    return std::sqrt(s / v);
}

/// Volume-weighted mean of a per-cell quantity.
inline double volumeMean(const mesh::Mesh& m, const std::function<double(Label)>& q) {
    double s = 0, v = 0;
    for (Label c = 0; c < m.nCells; ++c) {
        s += m.V[c] * q(c);
        v += m.V[c];
    }
    return s / v;
}

/// Observed order from errors on two meshes (or steps) refined by `ratio`.
inline double observedOrder(double eCoarse, double eFine, double ratio = 2.0) {
    return std::log(eCoarse / eFine) / std::log(ratio);
}

struct SteadyResult {
    int iterations = 0;
    flow::Residuals residuals;
    double seconds = 0;
};

/// SIMPLE/SIMPLEC iterations until every initial residual is below `tol` (or maxIter).
inline SteadyResult runSteady(flow::IncompressibleFlow& solver, double tol, int maxIter) {
    const auto t0 = std::chrono::steady_clock::now();
    SteadyResult r;
    for (r.iterations = 1; r.iterations <= maxIter; ++r.iterations) {
        r.residuals = solver.iterate();
        if (r.residuals.max() < tol) break;
        if (!std::isfinite(r.residuals.max())) break;
    }
    r.iterations = std::min(r.iterations, maxIter);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace freerun::test

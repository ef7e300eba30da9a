#pragma once
// Mesh motion (docs/coupling.md, "Mesh motion and the geometric conservation law").
//
// A body carries its mesh rigidly: every point is placed at x = R X + t from its reference
// position X (the mesh as built or read), never moved incrementally, so no round-off
// accumulates over a run and a restart places the mesh bit for bit where it was. Under a
// rigid motion of the whole mesh the geometry is transformed, not recomputed (the fast path
// of docs/architecture.md): centres and area vectors turn and move, volumes, areas and
// interpolation weights stay as they are, bit for bit.
//
// The moving faces sweep volumes. The ALE form of a conservation law over a moving cell,
//     d/dt int_V u dV + sum_f u_f (phi_f - phiMesh_f) = ...,
// keeps a uniform field uniform only if the mesh fluxes satisfy the discrete geometric
// conservation law (Thomas & Lombard 1979; Demirdzic & Peric 1988, Int. J. Numer. Meth.
// Fluids 8): with the time derivative (c0 V^{n+1} - c1 V^n - c2 V^{n-1}) / dt of
// core::TimeStep,
//     sum_f phiMesh_f dt = c0 V^{n+1} - c1 V^n - c2 V^{n-1} = c0 dV^{n+1} + c2 dV^n,
// which holds cell by cell when phiMesh_f = (c0 dV_f^{n+1} + c2 dV_f^n) / dt, dV_f being the
// volume face f sweeps in a step (OpenFOAM's meshPhi, fvMesh::movePoints, does the same for
// its backward scheme). BDF1 is c0 = 1, c2 = 0. The swept volume of a face is the signed
// volume of the solid between its old and new positions: its two fans of triangles about
// the point average (the triangles Mesh::computeGeometry measures the face and the cells
// with) and a ruled quadrilateral per edge split into four triangles about its centre, so
// the two faces that share an edge see the same surface and the swept volumes of a closed
// cell add up to the change of its volume.
//
// A zone (a sub-mesh: a propeller's region, an overset component) will move on its own
// through the same interface: its points transformed, the faces it touches re-measured.

#include "Mesh.hpp"

#include <Eigen/Dense>

namespace freerun::mesh {

/// x -> R x + t, earth frame.
struct RigidTransform {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 translation = Vec3::Zero();
    Vec3 operator()(const Vec3& x) const { return rotation * x + translation; }
    bool operator==(const RigidTransform&) const = default;
};

/// Signed volume face f of `m` sweeps moving from point positions `from` to `to` (indexed
/// as m.points), m^3: positive when the face moves along its area vector (out of its owner).
double sweptVolume(const Mesh& m, Label f, const std::vector<Vec3>& from,
                   const std::vector<Vec3>& to);

/// Rigid motion of a whole mesh, step by step.
class RigidMeshMotion {
public:
    /// The mesh as it is now becomes the reference configuration (transform identity).
    explicit RigidMeshMotion(Mesh& m);

    /// Places the mesh at `T` applied to its reference configuration: points, face and cell
    /// centres (ghosts included), area vectors, centre-to-centre vectors, periodic shifts;
    /// bumps Mesh::geometryVersion (not shapeVersion). The swept volumes of the step (from
    /// its start to here) are recomputed.
    void moveTo(const RigidTransform& T);
    /// A time step begins where the mesh is now; the swept volumes of the step that ended
    /// become the previous step's (for BDF2).
    void beginStep();

    const RigidTransform& transform() const { return present_; }
    /// Where the step in progress (or the next) started.
    const RigidTransform& stepStart() const { return start_; }
    /// Swept volume per face (m^3) from the step's start to the present position.
    const std::vector<double>& sweptVolumes() const { return swept_; }
    /// The same for the step before (zero before the second step).
    const std::vector<double>& previousSweptVolumes() const { return sweptOld_; }
    /// Mesh flux per face, m^3/s, of a step of size dt with backward-difference coefficients
    /// c0 and c2 (see the header comment): (c0 dV + c2 dV_old) / dt.
    void meshFlux(double dt, double c0, double c2, std::vector<double>& phi) const;

    /// What a restart needs: the present pose, the step's start and the previous step's
    /// start (the swept volumes are recomputed from them, bit for bit).
    struct State {
        RigidTransform present, start, previousStart;
        bool previousValid = false;
    };
    State state() const { return {present_, start_, previousStart_, previousValid_}; }
    void setState(const State& s);

private:
    Mesh& m_;
    std::vector<Vec3> X_, Cf0_, Sf0_, C0_, delta0_, shift0_;
    std::vector<Vec3> separation0_; ///< per cyclic pair
    RigidTransform present_, start_, previousStart_;
    bool previousValid_ = false;
    std::vector<double> swept_, sweptOld_;
    std::vector<Vec3> startPoints_; ///< the points at the step's start (start_ of X_)
    void place(const RigidTransform& T);
    void sweep(const RigidTransform& from, const RigidTransform& to, std::vector<double>& v) const;
};

} // namespace freerun::mesh

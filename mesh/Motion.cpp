#include "Motion.hpp"

#include <algorithm>

namespace freerun::mesh {

namespace {
// Six times the signed volume of the tetrahedron (o, a, b, c): positive when the triangle
// (a, b, c) turns anticlockwise seen from outside, o inside.
inline double tet6(const Vec3& o, const Vec3& a, const Vec3& b, const Vec3& c) {
    return (a - o).dot((b - o).cross(c - o));
}
} // namespace

double sweptVolume(const Mesh& m, Label f, const std::vector<Vec3>& from,
                   const std::vector<Vec3>& to) {
    const auto pts = m.face(f);
    const std::size_t n = pts.size();
    Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
    for (Label p : pts) {
        c0 += from[p];
        c1 += to[p];
    }
    c0 /= static_cast<double>(n);
    c1 /= static_cast<double>(n);
    // the closed surface of the swept solid, oriented outwards: the new face along its area
    // vector, the old one against it, and per edge the ruled quadrilateral (a, b, b', a')
    // in four triangles about its centre; volumes about the old apex (small lever arms)
    const Vec3& o = c0;
    double v = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Label ia = pts[i], ib = pts[(i + 1) % n];
        const Vec3 &a = from[ia], &b = from[ib], &a1 = to[ia], &b1 = to[ib];
        v += tet6(o, c1, a1, b1); // new face
        v -= tet6(o, c0, a, b);   // old face, reversed (zero: o is its apex)
        const Vec3 q = ((a + b) + (a1 + b1)) * 0.25;
        v += tet6(o, q, a, b) + tet6(o, q, b, b1) + tet6(o, q, b1, a1) + tet6(o, q, a1, a);
    }
    return v / 6.0;
}

RigidMeshMotion::RigidMeshMotion(Mesh& m)
    : m_(m), X_(m.points), Cf0_(m.Cf), Sf0_(m.Sf), C0_(m.C), delta0_(m.delta),
      shift0_(m.neighbourShift), swept_(static_cast<std::size_t>(m.nFaces()), 0.0),
      sweptOld_(swept_), startPoints_(m.points) {
    for (const auto& cp : m.cyclics) separation0_.push_back(cp.separation);
}

void RigidMeshMotion::place(const RigidTransform& T) {
    const Eigen::Matrix3d& R = T.rotation;
    const Vec3& t = T.translation;
    for (std::size_t i = 0; i < X_.size(); ++i) m_.points[i] = R * X_[i] + t;
    for (std::size_t f = 0; f < Cf0_.size(); ++f) {
        m_.Cf[f] = R * Cf0_[f] + t;
        m_.Sf[f] = R * Sf0_[f];
        m_.delta[f] = R * delta0_[f];
    }
    for (std::size_t c = 0; c < C0_.size(); ++c) m_.C[c] = R * C0_[c] + t;
    for (std::size_t f = 0; f < shift0_.size(); ++f) m_.neighbourShift[f] = R * shift0_[f];
    for (std::size_t k = 0; k < separation0_.size(); ++k)
        m_.cyclics[k].separation = R * separation0_[k];
    ++m_.geometryVersion;
    present_ = T;
}

void RigidMeshMotion::sweep(const RigidTransform& from, const RigidTransform& to,
                            std::vector<double>& v) const {
    v.resize(static_cast<std::size_t>(m_.nFaces()));
    if (from == to) { // exactly nothing swept (the fans would give round-off)
        std::fill(v.begin(), v.end(), 0.0);
        return;
    }
    std::vector<Vec3> a(X_.size()), b(X_.size());
    for (std::size_t i = 0; i < X_.size(); ++i) {
        a[i] = from(X_[i]);
        b[i] = to(X_[i]);
    }
    for (Label f = 0; f < m_.nFaces(); ++f) v[f] = sweptVolume(m_, f, a, b);
}

void RigidMeshMotion::moveTo(const RigidTransform& T) {
    place(T);
    // from the step start's points (kept) to the points just placed: no transform here
    if (start_ == present_) {
        std::fill(swept_.begin(), swept_.end(), 0.0);
        return;
    }
    for (Label f = 0; f < m_.nFaces(); ++f) swept_[f] = sweptVolume(m_, f, startPoints_, m_.points);
}

void RigidMeshMotion::beginStep() {
    sweptOld_ = swept_;
    previousStart_ = start_;
    previousValid_ = true;
    start_ = present_;
    startPoints_ = m_.points;
    std::fill(swept_.begin(), swept_.end(), 0.0);
}

void RigidMeshMotion::meshFlux(double dt, double c0, double c2, std::vector<double>& phi) const {
    phi.resize(swept_.size());
    for (std::size_t f = 0; f < swept_.size(); ++f)
        phi[f] = (c0 * swept_[f] + c2 * sweptOld_[f]) / dt;
    // the two ranks of a processor face measured it from their own sides: one value
    m_.halo.unifyFaceFlux(phi);
}

void RigidMeshMotion::setState(const State& s) {
    previousStart_ = s.previousStart;
    previousValid_ = s.previousValid;
    start_ = s.start;
    if (previousValid_)
        sweep(previousStart_, start_, sweptOld_);
    else
        std::fill(sweptOld_.begin(), sweptOld_.end(), 0.0);
    for (std::size_t i = 0; i < X_.size(); ++i) startPoints_[i] = start_(X_[i]);
    place(s.present);
    sweep(start_, present_, swept_);
}

} // namespace freerun::mesh

#include "Gradient.hpp"

#include "Threading.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freerun::core {

GradientMethod gradientMethodFromString(const std::string& s) {
    if (s == "gauss") return GradientMethod::gauss;
    if (s == "least_squares") return GradientMethod::leastSquares;
    if (s == "least_squares_weighted") return GradientMethod::leastSquaresWeighted;
    throw std::invalid_argument("unknown gradient scheme '" + s + "'");
}

GradientLimiter gradientLimiterFromString(const std::string& s) {
    if (s == "none") return GradientLimiter::none;
    if (s == "barth_jespersen") return GradientLimiter::barthJespersen;
    if (s == "venkatakrishnan") return GradientLimiter::venkatakrishnan;
    throw std::invalid_argument("unknown gradient limiter '" + s + "'");
}

Vec3 emptyDirection(const Mesh& m) {
    for (const auto& p : m.patches)
        if (p.type == mesh::PatchType::empty && p.size > 0) {
            Vec3 n = m.Sf[p.start].normalized();
            return n.cwiseAbs();
        }
    return Vec3::Zero();
}

std::vector<double> leastSquaresExtrapolation(const Mesh& m) {
    const Label ni = m.nInternalFaces();
    auto emptyFace = [&](Label f) {
        return f >= ni && m.patches[static_cast<std::size_t>(m.boundaryFacePatch[f - ni])].type ==
                              mesh::PatchType::empty;
    };
    // In 2D the empty direction's n n^T keeps G invertible; it does not enter T, since d has
    // no component along it.
    const Vec3 e = emptyDirection(m);
    const Eigen::Matrix3d nn = e * e.transpose();
    const double r2 = std::sqrt(0.5);
    std::vector<double> reach(static_cast<std::size_t>(m.nCells), 0.0);
    for (Label c = 0; c < m.nCells; ++c) {
        // S maps the unit basis of symmetric H (e_i e_i, (e_i e_j + e_j e_i) / sqrt 2) to
        // sum_f d_f (d_f . H d_f) / 2
        Eigen::Matrix3d G = nn;
        Eigen::Matrix<double, 3, 6> S = Eigen::Matrix<double, 3, 6>::Zero();
        double dMax = 0;
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (emptyFace(f)) return;
            const Vec3 d = owned ? m.delta[f] : Vec3(-m.delta[f]);
            Eigen::Matrix<double, 1, 6> q;
            q << 0.5 * d.x() * d.x(), 0.5 * d.y() * d.y(), 0.5 * d.z() * d.z(), r2 * d.x() * d.y(),
                r2 * d.x() * d.z(), r2 * d.y() * d.z();
            G += d * d.transpose();
            S += d * q;
            dMax = std::max(dMax, d.norm());
        });
        const Eigen::Matrix<double, 3, 6> T = G.inverse() * S;
        const double norm2 = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(T * T.transpose(),
                                                                            Eigen::EigenvaluesOnly)
                                 .eigenvalues()
                                 .maxCoeff();
        reach[c] = dMax > 0 ? std::sqrt(std::max(norm2, 0.0)) / dMax : 0.0;
    }
    return reach;
}

bool leastSquaresExtrapolates(const Mesh& m) {
    const std::vector<double> r = leastSquaresExtrapolation(m);
    return m.comm.any(std::any_of(r.begin(), r.end(), [](double v) { return v > 1.5; }));
}

GradientScheme::GradientScheme(const Mesh& m, GradientMethod method, GradientLimiter limiter)
    : mesh_(&m), method_(method), limiter_(limiter) {
    build();
}

void GradientScheme::build() const {
    const Mesh& m = *mesh_;
    version_ = m.geometryVersion;
    emptyNormal_ = emptyDirection(m);
    if (method_ == GradientMethod::gauss) return;
    const bool weighted = method_ == GradientMethod::leastSquaresWeighted;
    std::vector<Eigen::Matrix3d> G(static_cast<std::size_t>(m.nCells), Eigen::Matrix3d::Zero());
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Vec3& d = m.delta[f];
        const Eigen::Matrix3d dd = d * d.transpose() / (weighted ? d.squaredNorm() : 1.0);
        G[m.owner[f]] += dd;
        if (m.neighbour[f] < m.nCells) G[m.neighbour[f]] += dd;
    }
    for (const auto& p : m.patches) {
        if (p.type == mesh::PatchType::empty) continue;
        for (Label f = p.start; f < p.start + p.size; ++f) {
            const Vec3& d = m.delta[f];
            G[m.owner[f]] += d * d.transpose() / (weighted ? d.squaredNorm() : 1.0);
        }
    }
    lsInverse_.resize(G.size());
    const Eigen::Matrix3d nn = emptyNormal_ * emptyNormal_.transpose();
    for (std::size_t c = 0; c < G.size(); ++c) {
        const Eigen::Matrix3d inv = (G[c] + nn).inverse();
        lsInverse_[c] = {inv(0, 0), inv(0, 1), inv(0, 2), inv(1, 1), inv(1, 2), inv(2, 2)};
    }
}

namespace {
using Mat3 = Eigen::Matrix3d;
// the symmetric 3x3 matrix of its upper triangle xx, xy, xz, yy, yz, zz (lsInverse_)
inline Mat3 unpackSymmetric(const std::array<double, 6>& s) {
    Mat3 m;
    m << s[0], s[1], s[2], s[1], s[3], s[4], s[2], s[4], s[5];
    return m;
}
// acc += d v^T element by element: each element takes the one product and the one sum it
// takes through a temporary d v^T, without the temporary, which the compiler built on the
// stack with mixed store widths so that the loads summing it stalled (half the time of the
// least-squares loop)
inline void addOuter(Vec3& acc, const Vec3& d, double v) {
    acc += d * v;
}
inline void addOuter(Mat3& acc, const Vec3& d, const Vec3& v) {
    for (int j = 0; j < 3; ++j) acc.col(j) += d * v[j];
}
inline void project(Vec3& g, const Vec3& n) {
    g -= n * n.dot(g);
}
inline void project(Mat3& g, const Vec3& n) {
    g -= n * (n.transpose() * g);
}
inline bool onEmptyPatch(const Mesh& m, Label boundaryFace) {
    const Label i = boundaryFace - m.nInternalFaces();
    return m.patches[static_cast<std::size_t>(m.boundaryFacePatch[i])].type ==
           mesh::PatchType::empty;
}
} // namespace

// Both gradients are cell gathers over Mesh::cellFaces: each cell sums its faces'
// contributions in increasing face order, so the result does not depend on the number of
// threads. The face values (the interpolated value of Gauss, the weighted difference of
// least squares) cost less than a face array would in memory traffic, so each side of an
// internal face recomputes them, from the same operands in the same order: both sides see
// bit-identical face values.
template <class T> CellGradients<T> GradientScheme::operator()(const VolField<T>& fld) const {
    using G = typename GradType<T>::type;
    const Mesh& m = *mesh_;
    if (m.geometryVersion != version_) build();
    CellGradients<T> g(static_cast<std::size_t>(m.nCellsWithGhosts()), G::Zero());
    if (method_ != GradientMethod::gauss) {
        leastSquares<T, 1>({this}, fld, {&g});
        finish(fld, g);
        return g;
    }
    const Label nc = m.nCells;
    const Label ni = m.nInternalFaces();
    const auto& x = fld.cells;
    const bool project2D = emptyNormal_.squaredNorm() > 0;
#pragma omp parallel for schedule(static) if (nc > minParallelLoop())
    for (Label c = 0; c < nc; ++c) {
        G acc = G::Zero();
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f < ni) {
                const double w = m.weight[f];
                const T xf = w * x[m.owner[f]] + (1 - w) * x[m.neighbour[f]];
                // a + (-b) is a - b exactly
                addOuter(acc, owned ? m.Sf[f] : Vec3(-m.Sf[f]), xf);
            } else if (!onEmptyPatch(m, f)) {
                addOuter(acc, m.Sf[f], fld.bface(f));
            }
        });
        acc /= m.V[c];
        if (project2D) project(acc, emptyNormal_);
        g[c] = acc;
    }
    finish(fld, g);
    return g;
}

// One pass for several fits: they differ only in the weight of a face's difference, so one
// read of the addressing, the geometry and the cell values serves all (two fits of grad U:
// a fifth less time than two passes). Each fit sums exactly the terms it sums alone, in the
// same order.
template <class T, std::size_t N>
void GradientScheme::leastSquares(const std::array<const GradientScheme*, N>& schemes,
                                  const VolField<T>& fld,
                                  const std::array<CellGradients<T>*, N>& g) {
    using G = typename GradType<T>::type;
    const Mesh& m = *schemes[0]->mesh_;
    std::array<bool, N> weighted;
    for (std::size_t i = 0; i < N; ++i) {
        if (m.geometryVersion != schemes[i]->version_) schemes[i]->build();
        weighted[i] = schemes[i]->method_ == GradientMethod::leastSquaresWeighted;
    }
    const Label nc = m.nCells;
    const Label ni = m.nInternalFaces();
    const auto& x = fld.cells;
    const Vec3& n2D = schemes[0]->emptyNormal_; // a property of the mesh
    const bool project2D = n2D.squaredNorm() > 0;
    // the fit's term of a face with difference dx along d: d dx, or d dx / |d|^2
    auto addTerm = [](G& acc, bool w, const Vec3& d, const T& dx) {
        addOuter(acc, w ? Vec3(d / d.squaredNorm()) : d, dx);
    };
#pragma omp parallel for schedule(static) if (nc > minParallelLoop())
    for (Label c = 0; c < nc; ++c) {
        std::array<G, N> acc;
        acc.fill(G::Zero());
        forEachCellFace(m, c, [&](Label f, bool) {
            const Vec3& d = m.delta[f];
            if (f < ni) {
                // the same term for owner and neighbour: d and the difference both flip
                const T dx = x[m.neighbour[f]] - x[m.owner[f]];
                for (std::size_t i = 0; i < N; ++i) addTerm(acc[i], weighted[i], d, dx);
            } else if (!onEmptyPatch(m, f)) {
                const T dx = fld.bface(f) - x[c];
                for (std::size_t i = 0; i < N; ++i) addTerm(acc[i], weighted[i], d, dx);
            }
        });
        for (std::size_t i = 0; i < N; ++i) {
            G gc = (unpackSymmetric(schemes[i]->lsInverse_[c]) * acc[i]).eval();
            if (project2D) project(gc, n2D);
            (*g[i])[c] = gc;
        }
    }
}

template <class T> void GradientScheme::finish(const VolField<T>& fld, CellGradients<T>& g) const {
    if (limiter_ != GradientLimiter::none) limit(fld, g);
    mesh_->halo.exchange(g); // face loops use the gradient on both sides of processor faces
}

template <class T>
std::pair<CellGradients<T>, CellGradients<T>>
gradients(const GradientScheme& a, const GradientScheme& b, const VolField<T>& f) {
    using G = typename GradType<T>::type;
    if (&a.mesh() != &b.mesh())
        throw std::logic_error("gradients: two schemes on one mesh expected");
    if (a.sameAs(b)) {
        CellGradients<T> g = a(f);
        return {g, g};
    }
    if (a.method_ == GradientMethod::gauss || b.method_ == GradientMethod::gauss)
        return {a(f), b(f)};
    const auto n = static_cast<std::size_t>(a.mesh().nCellsWithGhosts());
    std::pair<CellGradients<T>, CellGradients<T>> g{CellGradients<T>(n, G::Zero()),
                                                    CellGradients<T>(n, G::Zero())};
    GradientScheme::leastSquares<T, 2>({&a, &b}, f, {&g.first, &g.second});
    a.finish(f, g.first);
    b.finish(f, g.second);
    return g;
}

// Limiters scale each component's gradient so the reconstruction at face centres stays
// within the min/max of the cell and its neighbours. One cell gather: the bounds, then the
// factor over the cell's faces, then the scaling of the cell's own gradient (min and max are
// exact, so the result is independent of any order).
template <class T> void GradientScheme::limit(const VolField<T>& fld, CellGradients<T>& g) const {
    const Mesh& m = *mesh_;
    constexpr int nc = Components<T>::n;
    const Label ncell = m.nCells;
    const Label ni = m.nInternalFaces();
    const auto& x = fld.cells;
    const bool bj = limiter_ == GradientLimiter::barthJespersen;
#pragma omp parallel for schedule(static) if (ncell > minParallelLoop())
    for (Label c = 0; c < ncell; ++c) {
        T lo = x[c], hi = x[c];
        forEachCellFace(m, c, [&](Label f, bool owned) {
            const T& v = f >= ni ? fld.bface(f) : x[owned ? m.neighbour[f] : m.owner[f]];
            for (int k = 0; k < nc; ++k) {
                Components<T>::get(lo, k) =
                    std::min(Components<T>::get(lo, k), Components<T>::get(v, k));
                Components<T>::get(hi, k) =
                    std::max(Components<T>::get(hi, k), Components<T>::get(v, k));
            }
        });
        T lim = zero<T>();
        for (int k = 0; k < nc; ++k) Components<T>::get(lim, k) = 1.0;
        // Venkatakrishnan with eps^2 = (K h)^3, K = 1 (Venkatakrishnan 1995)
        const double eps2 = bj ? 0.0 : std::pow(std::cbrt(m.V[c]), 3);
        const auto& gc = g[c];
        forEachCellFace(m, c, [&](Label f, bool owned) {
            const Vec3 r =
                owned ? Vec3(m.Cf[f] - m.C[c]) : Vec3(m.Cf[f] - m.neighbourShiftOf(f) - m.C[c]);
            const T dv = dotGrad(r, gc);
            for (int k = 0; k < nc; ++k) {
                const double d2 = Components<T>::get(dv, k);
                const double pc = Components<T>::get(x[c], k);
                const double dmax = Components<T>::get(hi, k) - pc;
                const double dmin = Components<T>::get(lo, k) - pc;
                double phi = 1.0;
                if (bj) {
                    if (d2 > 1e-300)
                        phi = std::min(1.0, dmax / d2);
                    else if (d2 < -1e-300)
                        phi = std::min(1.0, dmin / d2);
                } else {
                    const double d1 = d2 > 0 ? dmax : dmin;
                    if (std::abs(d2) > 1e-300)
                        phi = ((d1 * d1 + eps2) + 2 * d2 * d1) /
                              (d1 * d1 + 2 * d2 * d2 + d1 * d2 + eps2);
                    phi = std::min(phi, 1.0);
                }
                double& l = Components<T>::get(lim, k);
                l = std::min(l, std::max(phi, 0.0));
            }
        });
        if constexpr (nc == 1)
            g[c] *= lim;
        else
            for (int k = 0; k < 3; ++k) g[c].col(k) *= lim[k];
    }
}

template CellGradients<double> GradientScheme::operator()(const VolField<double>&) const;
template CellGradients<Vec3> GradientScheme::operator()(const VolField<Vec3>&) const;
template std::pair<CellGradients<double>, CellGradients<double>>
gradients(const GradientScheme&, const GradientScheme&, const VolField<double>&);
template std::pair<CellGradients<Vec3>, CellGradients<Vec3>>
gradients(const GradientScheme&, const GradientScheme&, const VolField<Vec3>&);

} // namespace freerun::core

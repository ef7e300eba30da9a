#include "Gradient.hpp"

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

GradientScheme::GradientScheme(const Mesh& m, GradientMethod method, GradientLimiter limiter)
    : mesh_(&m), method_(method), limiter_(limiter), emptyNormal_(emptyDirection(m)) {
    if (method_ == GradientMethod::gauss) return;
    const bool weighted = method_ == GradientMethod::leastSquaresWeighted;
    std::vector<Eigen::Matrix3d> G(static_cast<std::size_t>(m.nCells), Eigen::Matrix3d::Zero());
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Vec3& d = m.delta[f];
        const Eigen::Matrix3d dd = d * d.transpose() / (weighted ? d.squaredNorm() : 1.0);
        G[m.owner[f]] += dd;
        G[m.neighbour[f]] += dd;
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
    for (std::size_t c = 0; c < G.size(); ++c) lsInverse_[c] = (G[c] + nn).inverse();
}

namespace {
using Mat3 = Eigen::Matrix3d;
inline Vec3 outer(const Vec3& d, double v) {
    return d * v;
}
inline Mat3 outer(const Vec3& d, const Vec3& v) {
    return d * v.transpose();
}
inline void project(Vec3& g, const Vec3& n) {
    g -= n * n.dot(g);
}
inline void project(Mat3& g, const Vec3& n) {
    g -= n * (n.transpose() * g);
}
} // namespace

template <class T>
std::vector<typename GradType<T>::type> GradientScheme::operator()(const VolField<T>& fld) const {
    using G = typename GradType<T>::type;
    const Mesh& m = *mesh_;
    std::vector<G> g(static_cast<std::size_t>(m.nCells), G::Zero());
    const auto& x = fld.cells;
    if (method_ == GradientMethod::gauss) {
        for (Label f = 0; f < m.nInternalFaces(); ++f) {
            const double w = m.weight[f];
            const T xf = w * x[m.owner[f]] + (1 - w) * x[m.neighbour[f]];
            const G flux = outer(m.Sf[f], xf);
            g[m.owner[f]] += flux;
            g[m.neighbour[f]] -= flux;
        }
        for (const auto& p : m.patches) {
            if (p.type == mesh::PatchType::empty) continue;
            for (Label f = p.start; f < p.start + p.size; ++f)
                g[m.owner[f]] += outer(m.Sf[f], fld.bface(f));
        }
        for (Label c = 0; c < m.nCells; ++c) g[c] /= m.V[c];
    } else {
        const bool weighted = method_ == GradientMethod::leastSquaresWeighted;
        for (Label f = 0; f < m.nInternalFaces(); ++f) {
            const Vec3& d = m.delta[f];
            const G r = outer(Vec3(weighted ? Vec3(d / d.squaredNorm()) : d),
                              T(x[m.neighbour[f]] - x[m.owner[f]]));
            g[m.owner[f]] += r;
            g[m.neighbour[f]] += r;
        }
        for (const auto& p : m.patches) {
            if (p.type == mesh::PatchType::empty) continue;
            for (Label f = p.start; f < p.start + p.size; ++f) {
                const Vec3& d = m.delta[f];
                g[m.owner[f]] += outer(Vec3(weighted ? Vec3(d / d.squaredNorm()) : d),
                                       T(fld.bface(f) - x[m.owner[f]]));
            }
        }
        for (Label c = 0; c < m.nCells; ++c) g[c] = (lsInverse_[c] * g[c]).eval();
    }
    if (emptyNormal_.squaredNorm() > 0)
        for (auto& gc : g) project(gc, emptyNormal_);
    if (limiter_ != GradientLimiter::none) limit(fld, g);
    return g;
}

// Limiters scale each component's gradient so the reconstruction at face centres stays
// within the min/max of the cell and its neighbours.
template <class T>
void GradientScheme::limit(const VolField<T>& fld,
                           std::vector<typename GradType<T>::type>& g) const {
    const Mesh& m = *mesh_;
    constexpr int nc = Components<T>::n;
    const std::size_t n = static_cast<std::size_t>(m.nCells);
    std::vector<T> lo = fld.cells, hi = fld.cells;
    auto widen = [&](std::size_t c, const T& v) {
        for (int k = 0; k < nc; ++k) {
            Components<T>::get(lo[c], k) =
                std::min(Components<T>::get(lo[c], k), Components<T>::get(v, k));
            Components<T>::get(hi[c], k) =
                std::max(Components<T>::get(hi[c], k), Components<T>::get(v, k));
        }
    };
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        widen(m.owner[f], fld.cells[m.neighbour[f]]);
        widen(m.neighbour[f], fld.cells[m.owner[f]]);
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) widen(m.owner[f], fld.bface(f));
    std::vector<T> lim(n, T(zero<T>()));
    for (auto& l : lim)
        for (int k = 0; k < nc; ++k) Components<T>::get(l, k) = 1.0;
    auto apply = [&](Label c, const Vec3& r) {
        const T dv = dotGrad(r, g[c]);
        for (int k = 0; k < nc; ++k) {
            const double d2 = Components<T>::get(dv, k);
            const double pc = Components<T>::get(fld.cells[c], k);
            const double dmax = Components<T>::get(hi[c], k) - pc;
            const double dmin = Components<T>::get(lo[c], k) - pc;
            double phi = 1.0;
            if (limiter_ == GradientLimiter::barthJespersen) {
                if (d2 > 1e-300)
                    phi = std::min(1.0, dmax / d2);
                else if (d2 < -1e-300)
                    phi = std::min(1.0, dmin / d2);
            } else {
                // Venkatakrishnan with eps^2 = (K h)^3, K = 1 (Venkatakrishnan 1995)
                const double eps2 = std::pow(std::cbrt(m.V[c]), 3);
                const double d1 = d2 > 0 ? dmax : dmin;
                if (std::abs(d2) > 1e-300)
                    phi =
                        ((d1 * d1 + eps2) + 2 * d2 * d1) / (d1 * d1 + 2 * d2 * d2 + d1 * d2 + eps2);
                phi = std::min(phi, 1.0);
            }
            double& l = Components<T>::get(lim[c], k);
            l = std::min(l, std::max(phi, 0.0));
        }
    };
    for (Label f = 0; f < m.nFaces(); ++f) {
        apply(m.owner[f], Vec3(m.Cf[f] - m.C[m.owner[f]]));
        if (f < m.nInternalFaces())
            apply(m.neighbour[f], Vec3(m.Cf[f] - m.neighbourShift[f] - m.C[m.neighbour[f]]));
    }
    for (std::size_t c = 0; c < n; ++c) {
        if constexpr (nc == 1)
            g[c] *= lim[c];
        else
            for (int k = 0; k < 3; ++k) g[c].col(k) *= lim[c][k];
    }
}

template std::vector<Vec3> GradientScheme::operator()(const VolField<double>&) const;
template std::vector<Eigen::Matrix3d> GradientScheme::operator()(const VolField<Vec3>&) const;

} // namespace freerun::core

#include "Operators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freerun::core {

ConvectionScheme convectionSchemeFromString(const std::string& s) {
    if (s == "upwind") return ConvectionScheme::upwind;
    if (s == "linear") return ConvectionScheme::linear;
    if (s == "linear_upwind") return ConvectionScheme::linearUpwind;
    if (s == "limited_linear") return ConvectionScheme::limitedLinear;
    if (s == "van_leer") return ConvectionScheme::vanLeer;
    throw std::invalid_argument("unknown convection scheme '" + s + "'");
}

TimeScheme timeSchemeFromString(const std::string& s) {
    if (s == "bdf1") return TimeScheme::bdf1;
    if (s == "bdf2") return TimeScheme::bdf2;
    throw std::invalid_argument("unknown time scheme '" + s + "'");
}

namespace fvc {

std::vector<double> flux(const VectorField& U) {
    const Mesh& m = U.mesh();
    std::vector<double> phi(static_cast<std::size_t>(m.nFaces()), 0.0);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const double w = m.weight[f];
        phi[f] = (w * U.cells[m.owner[f]] + (1 - w) * U.cells[m.neighbour[f]]).dot(m.Sf[f]);
    }
    for (const auto& p : m.patches) {
        if (p.type == mesh::PatchType::empty) continue;
        for (Label f = p.start; f < p.start + p.size; ++f) phi[f] = U.bface(f).dot(m.Sf[f]);
    }
    return phi;
}

std::vector<double> div(const Mesh& m, const std::vector<double>& phi) {
    std::vector<double> d(static_cast<std::size_t>(m.nCells), 0.0);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        d[m.owner[f]] += phi[f];
        d[m.neighbour[f]] -= phi[f];
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) d[m.owner[f]] += phi[f];
    return d;
}

template <class T> std::vector<T> interpolate(const VolField<T>& x) {
    const Mesh& m = x.mesh();
    std::vector<T> xf(static_cast<std::size_t>(m.nFaces()), zero<T>());
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const double w = m.weight[f];
        xf[f] = w * x.cells[m.owner[f]] + (1 - w) * x.cells[m.neighbour[f]];
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) xf[f] = x.bface(f);
    return xf;
}
template std::vector<double> interpolate(const VolField<double>&);
template std::vector<Vec3> interpolate(const VolField<Vec3>&);

std::vector<double> interpolate(const Mesh& m, const std::vector<double>& cells,
                                const std::vector<double>& boundary) {
    std::vector<double> xf(static_cast<std::size_t>(m.nFaces()), 0.0);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const double w = m.weight[f];
        xf[f] = w * cells[m.owner[f]] + (1 - w) * cells[m.neighbour[f]];
    }
    for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f)
        xf[f] = boundary[static_cast<std::size_t>(f - m.nInternalFaces())];
    return xf;
}

} // namespace fvc

namespace {
// Over-relaxed split of an internal face, S_f = E_f + T_f with E_f = d |S_f|^2 / (S_f . d)
// (Jasak 1996): the implicit coefficient |S_f|^2 / (S_f . d) per unit diffusivity, and T_f
// for the explicit non-orthogonal correction.
struct InternalSplit {
    double coeff;
    Vec3 T;
};
inline InternalSplit overRelaxedSplit(const Mesh& m, Label f) {
    const Vec3& Sf = m.Sf[f];
    const Vec3& d = m.delta[f];
    const double c = Sf.squaredNorm() / Sf.dot(d);
    return {c, Sf - d * c};
}
// A boundary face: the coefficient |S_f| / d_n with the normal distance d_n of the cell
// centre, and k = d - d_n n, which moves the cell value onto the face normal through C_f.
struct BoundarySplit {
    double coeff;
    Vec3 k;
};
inline BoundarySplit boundarySplit(const Mesh& m, Label f) {
    const Vec3 n = m.Sf[f] / m.magSf[f];
    const Vec3& db = m.delta[f];
    const double dn = n.dot(db);
    return {m.magSf[f] / dn, db - dn * n};
}
} // namespace

namespace fvm {

template <class T>
FvMatrix<T> ddt(const VolField<T>& x, const std::vector<T>& old, const std::vector<T>& oldOld,
                double dt, TimeScheme scheme, bool firstStep) {
    const Mesh& m = x.mesh();
    FvMatrix<T> M(m);
    const bool bdf2 = scheme == TimeScheme::bdf2 && !firstStep;
    const double c0 = bdf2 ? 1.5 : 1.0, c1 = bdf2 ? 2.0 : 1.0, c2 = bdf2 ? -0.5 : 0.0;
    for (Label c = 0; c < m.nCells; ++c) {
        const double vdt = m.V[c] / dt;
        M.A.diag[c] = c0 * vdt;
        M.source[c] = vdt * (c1 * old[c] + (bdf2 ? T(c2 * oldOld[c]) : zero<T>()));
    }
    return M;
}

namespace {
// TVD limiter psi(r) (Sweby diagram); r from the upwind-cell gradient (Jasak 1996).
inline double psi(ConvectionScheme s, double r) {
    switch (s) {
    case ConvectionScheme::vanLeer:
        return (r + std::abs(r)) / (1 + std::abs(r));
    case ConvectionScheme::limitedLinear:
        return std::max(std::min(2 * r, 1.0), 0.0);
    default:
        return 1.0;
    }
}
inline double project(double a, double b) {
    return a * b;
}
inline double project(const Vec3& a, const Vec3& b) {
    return a.dot(b);
}
} // namespace

template <class T>
FvMatrix<T> div(const std::vector<double>& phi, const VolField<T>& x, ConvectionScheme scheme,
                const std::vector<typename GradType<T>::type>& grad) {
    const Mesh& m = x.mesh();
    FvMatrix<T> M(m);
    auto& A = M.A;
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const double F = phi[f];
        A.diag[o] += std::max(F, 0.0);
        A.upper[f] += std::min(F, 0.0);
        A.diag[n] += std::max(-F, 0.0);
        A.lower[f] += -std::max(F, 0.0);
        if (scheme == ConvectionScheme::upwind) continue;
        const T& xo = x.cells[o];
        const T& xn = x.cells[n];
        const double w = m.weight[f];
        const T xLin = w * xo + (1 - w) * xn;
        const bool fromOwner = F >= 0;
        const T& xu = fromOwner ? xo : xn;
        T xHo;
        if (scheme == ConvectionScheme::linear) {
            xHo = xLin;
        } else if (scheme == ConvectionScheme::linearUpwind) {
            const Vec3 r =
                fromOwner ? Vec3(m.Cf[f] - m.C[o]) : Vec3(m.Cf[f] - m.neighbourShift[f] - m.C[n]);
            xHo = xu + dotGrad(r, grad[fromOwner ? o : n]);
        } else {
            const T dx = fromOwner ? T(xn - xo) : T(xo - xn);
            const Vec3 d = fromOwner ? m.delta[f] : Vec3(-m.delta[f]);
            const double dd = project(dx, dx);
            double lim = 1.0;
            if (dd > 1e-300) {
                const double r = 2 * project(dotGrad(d, grad[fromOwner ? o : n]), dx) / dd - 1;
                lim = psi(scheme, r);
            }
            xHo = xu + lim * (xLin - xu);
        }
        const T corr = F * (xHo - xu);
        M.source[o] -= corr;
        M.source[n] += corr;
    }
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        const auto& patch = m.patches[p];
        const auto kind = x.patches[p].kind;
        if (kind == BcKind::empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const Label o = m.owner[f];
            const double F = phi[f];
            const bool implicitOut =
                F > 0 && (kind == BcKind::zeroGradient || kind == BcKind::inletOutlet);
            if (implicitOut)
                A.diag[o] += F;
            else
                M.source[o] -= F * x.bface(f);
        }
    }
    return M;
}

template <class T>
FvMatrix<T> laplacian(const std::vector<double>& gammaFace, const VolField<T>& x,
                      const std::vector<typename GradType<T>::type>& grad) {
    const Mesh& m = x.mesh();
    FvMatrix<T> M(m);
    auto& A = M.A;
    const bool correct = !grad.empty();
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const InternalSplit split = overRelaxedSplit(m, f);
        const double a = gammaFace[f] * split.coeff;
        A.upper[f] += a;
        A.lower[f] += a;
        A.diag[o] -= a;
        A.diag[n] -= a;
        if (correct) {
            const double w = m.weight[f];
            const typename GradType<T>::type gf = w * grad[o] + (1 - w) * grad[n];
            const T c = gammaFace[f] * dotGrad(split.T, gf);
            M.source[o] -= c;
            M.source[n] += c;
        }
    }
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        const auto& patch = m.patches[p];
        const auto kind = x.patches[p].kind;
        if (kind == BcKind::empty || kind == BcKind::zeroGradient || kind == BcKind::inletOutlet)
            continue; // zero normal gradient (inletOutlet: inflow faces are lagged in value only)
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const Label o = m.owner[f];
            const BoundarySplit split = boundarySplit(m, f);
            const double a = gammaFace[f] * split.coeff;
            if (kind == BcKind::fixedValue) {
                A.diag[o] -= a;
                M.source[o] -= a * x.bface(f);
                if (correct) M.source[o] += a * dotGrad(split.k, grad[o]);
            } else if (kind == BcKind::symmetry) {
                if constexpr (std::is_same_v<T, Vec3>) {
                    // value = -a (x_P . n) n: implicit n_i^2 part, explicit cross terms
                    const Vec3 n = m.Sf[f] / m.magSf[f];
                    const Vec3& xp = x.cells[o];
                    for (int i = 0; i < 3; ++i) {
                        M.bDiag[o][i] -= a * n[i] * n[i];
                        double cross = 0;
                        for (int j = 0; j < 3; ++j)
                            if (j != i) cross += n[j] * xp[j];
                        M.source[o][i] += a * n[i] * cross;
                    }
                }
            }
        }
    }
    return M;
}

template FvMatrix<double> ddt(const VolField<double>&, const std::vector<double>&,
                              const std::vector<double>&, double, TimeScheme, bool);
template FvMatrix<Vec3> ddt(const VolField<Vec3>&, const std::vector<Vec3>&,
                            const std::vector<Vec3>&, double, TimeScheme, bool);
template FvMatrix<double> div(const std::vector<double>&, const VolField<double>&, ConvectionScheme,
                              const std::vector<Vec3>&);
template FvMatrix<Vec3> div(const std::vector<double>&, const VolField<Vec3>&, ConvectionScheme,
                            const std::vector<Eigen::Matrix3d>&);
template FvMatrix<double> laplacian(const std::vector<double>&, const VolField<double>&,
                                    const std::vector<Vec3>&);
template FvMatrix<Vec3> laplacian(const std::vector<double>&, const VolField<Vec3>&,
                                  const std::vector<Eigen::Matrix3d>&);

} // namespace fvm

std::vector<double> laplacianFlux(const std::vector<double>& gammaFace, const ScalarField& x,
                                  const std::vector<Vec3>& grad) {
    const Mesh& m = x.mesh();
    std::vector<double> flux(static_cast<std::size_t>(m.nFaces()), 0.0);
    const bool correct = !grad.empty();
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const InternalSplit split = overRelaxedSplit(m, f);
        double v = gammaFace[f] * split.coeff * (x.cells[n] - x.cells[o]);
        if (correct) {
            const double w = m.weight[f];
            v += gammaFace[f] * split.T.dot(w * grad[o] + (1 - w) * grad[n]);
        }
        flux[f] = v;
    }
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
        const auto& patch = m.patches[p];
        if (x.patches[p].kind != BcKind::fixedValue) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const Label o = m.owner[f];
            const BoundarySplit split = boundarySplit(m, f);
            double xp = x.cells[o];
            if (correct) xp += split.k.dot(grad[o]);
            flux[f] = gammaFace[f] * split.coeff * (x.bface(f) - xp);
        }
    }
    return flux;
}

} // namespace freerun::core

#include "Operators.hpp"

#include "Threading.hpp"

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

// Face loops write their own face; cell loops gather (Threading.hpp).
namespace {
bool emptyFace(const Mesh& m, Label f) {
    return m.patches[static_cast<std::size_t>(m.boundaryFacePatch[f - m.nInternalFaces()])].type ==
           mesh::PatchType::empty;
}
} // namespace

std::vector<double> flux(const VectorField& U) {
    const Mesh& m = U.mesh();
    const Label ni = m.nInternalFaces(), nf = m.nFaces();
    std::vector<double> phi(static_cast<std::size_t>(nf));
#pragma omp parallel for schedule(static) if (nf > minParallelLoop())
    for (Label f = 0; f < nf; ++f) {
        if (f < ni) {
            const double w = m.weight[f];
            phi[f] = (w * U.cells[m.owner[f]] + (1 - w) * U.cells[m.neighbour[f]]).dot(m.Sf[f]);
        } else {
            phi[f] = emptyFace(m, f) ? 0.0 : U.bface(f).dot(m.Sf[f]);
        }
    }
    return phi;
}

std::vector<double> div(const Mesh& m, const std::vector<double>& phi) {
    const Label nc = m.nCells, ni = m.nInternalFaces();
    std::vector<double> d(static_cast<std::size_t>(nc));
#pragma omp parallel for schedule(static) if (nc > minParallelLoop())
    for (Label c = 0; c < nc; ++c) {
        double s = 0.0;
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (owned || f >= ni)
                s += phi[f];
            else
                s -= phi[f];
        });
        d[c] = s;
    }
    return d;
}

template <class T> std::vector<T> interpolate(const VolField<T>& x) {
    const Mesh& m = x.mesh();
    const Label ni = m.nInternalFaces(), nf = m.nFaces();
    std::vector<T> xf(static_cast<std::size_t>(nf));
#pragma omp parallel for schedule(static) if (nf > minParallelLoop())
    for (Label f = 0; f < nf; ++f) {
        if (f < ni) {
            const double w = m.weight[f];
            xf[f] = w * x.cells[m.owner[f]] + (1 - w) * x.cells[m.neighbour[f]];
        } else {
            xf[f] = x.bface(f);
        }
    }
    return xf;
}
template std::vector<double> interpolate(const VolField<double>&);
template std::vector<Vec3> interpolate(const VolField<Vec3>&);

std::vector<double> interpolate(const Mesh& m, const std::vector<double>& cells,
                                const std::vector<double>& boundary) {
    const Label ni = m.nInternalFaces(), nf = m.nFaces();
    std::vector<double> xf(static_cast<std::size_t>(nf));
#pragma omp parallel for schedule(static) if (nf > minParallelLoop())
    for (Label f = 0; f < nf; ++f) {
        if (f < ni) {
            const double w = m.weight[f];
            xf[f] = w * cells[m.owner[f]] + (1 - w) * cells[m.neighbour[f]];
        } else {
            xf[f] = boundary[static_cast<std::size_t>(f - ni)];
        }
    }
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
                const TimeStep& ts) {
    if (!ts.transient()) throw std::invalid_argument("ddt needs a positive time step");
    const Mesh& m = x.mesh();
    FvMatrix<T> M(m);
    const bool bdf2 = ts.secondOrder();
    const BackwardDifference k = ts.coefficients();
    const double c0 = k.c0, c1 = k.c1, c2 = k.c2;
    const Label nc = m.nCells;
#pragma omp parallel for schedule(static) if (nc > minParallelLoop())
    for (Label c = 0; c < nc; ++c) {
        const double vdt = m.V[c] / ts.dt;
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

// Convection: a face loop writes the upwind coefficients and the deferred correction of
// each internal face; a cell loop gathers the diagonal and the source, adding the boundary
// faces (which have one cell) in place.
template <class T>
FvMatrix<T> div(const std::vector<double>& phi, const VolField<T>& x, ConvectionScheme scheme,
                const std::vector<typename GradType<T>::type>& grad) {
    const Mesh& m = x.mesh();
    FvMatrix<T> M(m);
    auto& A = M.A;
    const Label ni = m.nInternalFaces(), nc = m.nCells;
    const bool upwind = scheme == ConvectionScheme::upwind;
    std::vector<T> corr(upwind ? 0 : static_cast<std::size_t>(ni));
#pragma omp parallel for schedule(static) if (ni > minParallelLoop())
    for (Label f = 0; f < ni; ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const double F = phi[f];
        A.upper[f] += std::min(F, 0.0);
        A.lower[f] += -std::max(F, 0.0);
        if (upwind) continue;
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
                fromOwner ? Vec3(m.Cf[f] - m.C[o]) : Vec3(m.Cf[f] - m.neighbourShiftOf(f) - m.C[n]);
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
        corr[f] = F * (xHo - xu);
    }
#pragma omp parallel for schedule(static) if (nc > minParallelLoop())
    for (Label c = 0; c < nc; ++c) {
        double diag = 0.0;
        T src = zero<T>();
        forEachCellFace(m, c, [&](Label f, bool owned) {
            const double F = phi[f];
            if (f < ni) {
                diag += owned ? std::max(F, 0.0) : std::max(-F, 0.0);
                if (upwind) return;
                src += owned ? T(-corr[f]) : corr[f];
                return;
            }
            const auto kind = x.kindAt(f);
            if (kind == BcKind::empty) return;
            const bool implicitOut =
                F > 0 && (kind == BcKind::zeroGradient || kind == BcKind::inletOutlet);
            if (implicitOut)
                diag += F;
            else
                src -= F * x.bface(f);
        });
        A.diag[c] = diag;
        M.source[c] = src;
    }
    return M;
}

// Diffusion: the face loop writes the coefficient (upper = lower) and the non-orthogonal
// correction of each internal face; the cell loop gathers them with the boundary faces.
template <class T>
FvMatrix<T> laplacian(const std::vector<double>& gammaFace, const VolField<T>& x,
                      const std::vector<typename GradType<T>::type>& grad) {
    const Mesh& m = x.mesh();
    FvMatrix<T> M(m);
    auto& A = M.A;
    const bool correct = !grad.empty();
    const Label ni = m.nInternalFaces(), nc = m.nCells;
    std::vector<T> corr(correct ? static_cast<std::size_t>(ni) : 0);
#pragma omp parallel for schedule(static) if (ni > minParallelLoop())
    for (Label f = 0; f < ni; ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const InternalSplit split = overRelaxedSplit(m, f);
        const double a = gammaFace[f] * split.coeff;
        A.upper[f] += a;
        A.lower[f] += a;
        if (correct) {
            const double w = m.weight[f];
            const typename GradType<T>::type gf = w * grad[o] + (1 - w) * grad[n];
            corr[f] = gammaFace[f] * dotGrad(split.T, gf);
        }
    }
#pragma omp parallel for schedule(static) if (nc > minParallelLoop())
    for (Label c = 0; c < nc; ++c) {
        double diag = 0.0;
        T src = zero<T>();
        T bDiag = zero<T>();
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f < ni) {
                diag -= A.upper[f]; // the coefficient a of the face loop
                if (!correct) return;
                src += owned ? T(-corr[f]) : corr[f];
                return;
            }
            const auto kind = x.kindAt(f);
            if (kind == BcKind::empty || kind == BcKind::zeroGradient ||
                kind == BcKind::inletOutlet)
                return; // zero normal gradient (inletOutlet: inflow faces are lagged in value only)
            const BoundarySplit split = boundarySplit(m, f);
            const double a = gammaFace[f] * split.coeff;
            if (kind == BcKind::fixedValue) {
                diag -= a;
                src -= a * x.bface(f);
                if (correct) src += a * dotGrad(split.k, grad[c]);
            } else if (kind == BcKind::symmetry) {
                if constexpr (std::is_same_v<T, Vec3>) {
                    // value = -a (x_P . n) n: implicit n_i^2 part, explicit cross terms
                    const Vec3 n = m.Sf[f] / m.magSf[f];
                    const Vec3& xp = x.cells[c];
                    for (int i = 0; i < 3; ++i) {
                        bDiag[i] -= a * n[i] * n[i];
                        double cross = 0;
                        for (int j = 0; j < 3; ++j)
                            if (j != i) cross += n[j] * xp[j];
                        src[i] += a * n[i] * cross;
                    }
                }
            }
        });
        A.diag[c] = diag;
        M.source[c] = src;
        M.bDiag[c] = bDiag;
    }
    return M;
}

template FvMatrix<double> ddt(const VolField<double>&, const std::vector<double>&,
                              const std::vector<double>&, const TimeStep&);
template FvMatrix<Vec3> ddt(const VolField<Vec3>&, const std::vector<Vec3>&,
                            const std::vector<Vec3>&, const TimeStep&);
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
    const Label ni = m.nInternalFaces(), nf = m.nFaces();
    std::vector<double> flux(static_cast<std::size_t>(nf));
    const bool correct = !grad.empty();
#pragma omp parallel for schedule(static) if (nf > minParallelLoop())
    for (Label f = 0; f < nf; ++f) {
        if (f < ni) {
            const Label o = m.owner[f], n = m.neighbour[f];
            const InternalSplit split = overRelaxedSplit(m, f);
            double v = gammaFace[f] * split.coeff * (x.cells[n] - x.cells[o]);
            if (correct) {
                const double w = m.weight[f];
                v += gammaFace[f] * split.T.dot(w * grad[o] + (1 - w) * grad[n]);
            }
            flux[f] = v;
            continue;
        }
        const auto kind = x.kindAt(f);
        if (kind != BcKind::fixedValue) {
            flux[f] = 0.0;
            continue;
        }
        const Label o = m.owner[f];
        const BoundarySplit split = boundarySplit(m, f);
        double xp = x.cells[o];
        if (correct) xp += split.k.dot(grad[o]);
        flux[f] = gammaFace[f] * split.coeff * (x.bface(f) - xp);
    }
    return flux;
}

} // namespace freerun::core

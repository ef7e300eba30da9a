#include "LinearSolver.hpp"

#include "HypreAmg.hpp"
#include "Threading.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace freerun::core {

namespace {
// Sums over the owned cells in fixed blocks: each block is summed in order (threads share
// the blocks), then the block sums in order, so the result is the same for any number of
// threads (Threading.hpp) and only the final reduction crosses ranks.
// V is double or Vec3 (three sums at once, each formed in the same order as a double's).
template <class V = double, class Term> V blockedSum(Label n, Term&& term) {
    constexpr Label block = 4096;
    const Label nb = (n + block - 1) / block;
    thread_local std::vector<V> buffer; // the calling thread's; workers write into it
    std::vector<V>& part = buffer;
    part.assign(static_cast<std::size_t>(nb), zero<V>());
#pragma omp parallel for schedule(static) if (n > minParallelLoop())
    for (Label b = 0; b < nb; ++b) {
        V s = zero<V>();
        const Label end = std::min(n, (b + 1) * block);
        for (Label c = b * block; c < end; ++c) s += term(c);
        part[b] = s;
    }
    V s = zero<V>();
    for (const V& v : part) s += v;
    return s;
}

template <class Fn> void forOwned(Label n, Fn&& fn) {
#pragma omp parallel for schedule(static) if (n > minParallelLoop())
    for (Label c = 0; c < n; ++c) fn(c);
}
} // namespace

double sumMag(const Mesh& m, const std::vector<double>& v) {
    return m.comm.sum(blockedSum(m.nCells, [&](Label c) { return std::abs(v[c]); }));
}

void raiseIfAny(const Mesh& m, Label badRow, const std::string& what) {
    if (m.comm.any(badRow >= 0)) throw SolverError(what, badRow);
}

namespace {

// Component-wise helpers for values of type T (double, or Vec3 for the three components of
// a vector equation solved together).
template <class T> constexpr int nComp = Components<T>::n;
template <class T> using PerComponent = std::array<double, nComp<T>>;
template <class T> using Mask = std::array<bool, nComp<T>>;
template <class T> double& at(T& v, int k) {
    return Components<T>::get(v, k);
}
template <class T> double at(const T& v, int k) {
    return Components<T>::get(v, k);
}
inline double absolute(double v) {
    return std::abs(v);
}
inline Vec3 absolute(const Vec3& v) {
    return v.cwiseAbs();
}
/// s / v, component by component
inline double quotient(double s, double v) {
    return s / v;
}
inline Vec3 quotient(double s, const Vec3& v) {
    return {s / v[0], s / v[1], s / v[2]};
}
template <class T> bool anyOf(const Mask<T>& m) {
    for (bool b : m)
        if (b) return true;
    return false;
}

// Incomplete factorisation on the LDU pattern: reciprocal of the modified diagonal.
// Symmetric (DIC) and asymmetric (DILU) share the form rD_N -= l_f u_f / rD_O.
//
// The factorisation and the two triangular sweeps are cell gathers over Mesh::cellFaces
// (a cell's faces in increasing face id, the order of the face-loop form), restricted to
// couplings within fixed blocks of kBlock consecutive cells: the blocks are independent,
// so they are shared out between threads, and since they do not depend on the number of
// threads neither does the result. Couplings between blocks (and processor faces, whose
// neighbour is a ghost) are left out: block Jacobi over incomplete factorisations, which for
// meshes below kBlock cells is the plain DIC/DILU.
//
// For T = Vec3 the three components share the off-diagonal coefficients and have their own
// diagonal D: each component's factor and sweeps are the numbers of a scalar factorisation
// of its own matrix, computed in one pass over the coefficients.
template <class T> class Preconditioner {
public:
    static constexpr Label kBlock = 16384;

    /// D: the diagonal (A.diag for a scalar equation); `check`: the components whose
    /// factorisation is used (a zero pivot there is an error).
    Preconditioner(const LduMatrix& A, const std::vector<T>& D, const std::string& kind,
                   const Mask<T>& check)
        : A_(A), kind_(kind) {
        const Mesh& m = A.mesh();
        const Label n = m.nCells;
        rD_.assign(D.begin(), D.begin() + n);
        if (kind == "ic" || kind == "ilu") {
            forBlocks(n, [&](Label c, Label first) {
                T d = rD_[c];
                forEachCellFace(m, c, [&](Label f, bool owned) {
                    if (owned || f >= m.nInternalFaces() || m.owner[f] < first) return;
                    d -= quotient(A.upper[f] * A.lower[f], rD_[m.owner[f]]);
                });
                rD_[c] = d;
            });
        }
        for (int k = 0; k < nComp<T>; ++k) {
            if (!check[k]) continue;
            Label bad = -1;
            for (Label c = 0; c < n && bad < 0; ++c)
                if (at(rD_[c], k) == 0) bad = c;
            raiseIfAny(m, bad, "linear solver: zero diagonal in the preconditioner");
        }
        for (auto& d : rD_) d = quotient(1.0, d);
    }
    void apply(const std::vector<T>& r, std::vector<T>& w) const {
        const Mesh& m = A_.mesh();
        const Label n = m.nCells;
        if (kind_ == "none") {
            forOwned(n, [&](Label c) { w[c] = r[c]; });
            return;
        }
        if (kind_ == "jacobi") {
            forOwned(n, [&](Label c) { w[c] = cmul(rD_[c], r[c]); });
            return;
        }
        const Label ni = m.nInternalFaces();
        const Label* own = m.owner.data();
        const Label* nei = m.neighbour.data();
        // forward: w_c = rD_c r_c - rD_c sum (lower w_owner) over the lower faces of c
        forBlocks(n, [&](Label c, Label first) {
            T x = cmul(rD_[c], r[c]);
            forEachCellFace(m, c, [&](Label f, bool owned) {
                if (!owned && f < ni && own[f] >= first)
                    x -= cmul(T(rD_[c] * A_.lower[f]), w[own[f]]);
            });
            w[c] = x;
        });
        // backward, cells and their upper faces in decreasing order
        forBlocks(
            n,
            [&](Label c, Label last) {
                T x = w[c];
                const Label b = m.cellFaceOffsets[c], e = m.cellFaceOffsets[c + 1];
                for (Label k = e; k-- > b;) {
                    const Label f = m.cellFaces[k];
                    if (m.cellFaceSign[k] > 0 && f < ni && nei[f] < last)
                        x -= cmul(T(rD_[c] * A_.upper[f]), w[nei[f]]);
                }
                w[c] = x;
            },
            true);
    }

private:
    // fn(c, bound) for every owned cell, block by block (blocks in parallel), in increasing
    // cell order within a block with bound = the block's first cell, or with `backward` in
    // decreasing order with bound = one past the block's last cell
    template <class Fn> static void forBlocks(Label n, Fn&& fn, bool backward = false) {
        const Label nb = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static) if (nb > 1 && n > minParallelLoop())
        for (Label b = 0; b < nb; ++b) {
            const Label first = b * kBlock, end = std::min(n, first + kBlock);
            if (!backward)
                for (Label c = first; c < end; ++c) fn(c, first);
            else
                for (Label c = end; c-- > first;) fn(c, end);
        }
    }

    const LduMatrix& A_;
    std::string kind_;
    std::vector<T> rD_;
};

// Vectors of the Krylov methods: owned cells first, room for the ghosts of the vectors
// that are multiplied by A. Dot products and norms are per component.
template <class T> struct Distributed {
    const Mesh& m;
    Label n;
    PerComponent<T> global(const T& local) const {
        PerComponent<T> v;
        for (int k = 0; k < nComp<T>; ++k) v[k] = at(local, k);
        m.comm.sum(v.data(), nComp<T>);
        return v;
    }
    PerComponent<T> dot(const std::vector<T>& a, const std::vector<T>& b) const {
        return global(blockedSum<T>(n, [&](Label c) { return T(cmul(a[c], b[c])); }));
    }
    PerComponent<T> sumMag(const std::vector<T>& a) const {
        return global(blockedSum<T>(n, [&](Label c) { return T(absolute(a[c])); }));
    }
    void multiply(const LduMatrix& A, const std::vector<T>& D, std::vector<T>& x,
                  std::vector<T>& y) const {
        m.halo.exchange(x);
        A.multiply(D, x, y);
    }
    std::vector<T> vector() const {
        return std::vector<T>(static_cast<std::size_t>(m.nCellsWithGhosts()), zero<T>());
    }
};

// OpenFOAM's normalisation factor sum(|Ax - A xbar| + |b - A xbar|) per component, with the
// diagonal D
template <class T>
PerComponent<T> residualNorms(const LduMatrix& A, const std::vector<T>& D, const std::vector<T>& x,
                              const std::vector<T>& b, const std::vector<T>& Ax) {
    const Mesh& m = A.mesh();
    const Label n = m.nCells;
    const double count = static_cast<double>(m.comm.sum(std::int64_t{n}));
    PerComponent<T> mean{}, norm{};
    for (int k = 0; k < nComp<T>; ++k) {
        double s = 0;
        for (Label c = 0; c < n; ++c) s += at(x[c], k);
        mean[k] = count > 0 ? m.comm.sum(s) / count : 0;
    }
    const auto off = A.sumOffDiag();
    for (int k = 0; k < nComp<T>; ++k) {
        double s = 0;
        for (Label c = 0; c < n; ++c) {
            const double axbar = (at(D[c], k) + off[c]) * mean[k];
            s += std::abs(at(Ax[c], k) - axbar) + std::abs(at(b[c], k) - axbar);
        }
        norm[k] = m.comm.sum(s) + 1e-300;
    }
    return norm;
}

// van der Vorst's BiCGStab (1992), right-preconditioned, on the components `active` of
// (D + A - diag A) x = b at once. Each component has its own scalars and stops on its own
// (it is then left alone), so every component gets the numbers of a solve on its own, while
// the matrix, the factorisation and the halo are passed once for all. Returns per component
// the stats; r holds b - Ax on entry, norm the normalisation factors.
template <class T>
std::array<SolverStats, nComp<T>>
bicgstab(const LduMatrix& A, const std::vector<T>& D, std::vector<T>& x, std::vector<T>& r,
         const PerComponent<T>& norm, Mask<T> active, const Mask<T>& solved, const std::string& pk,
         const SolverSettings& s, std::array<SolverStats, nComp<T>> st) {
    constexpr int N = nComp<T>;
    const Mesh& m = A.mesh();
    const Label n = m.nCells;
    const Distributed<T> V{m, n};
    auto done = [&](int k, double res) {
        return res < s.tolerance || res <= s.relativeTolerance * st[k].initialResidual;
    };
    // fn(c, k) over the owned cells and the components in `mask`
    auto update = [&](const Mask<T>& mask, auto&& fn) {
        forOwned(n, [&](Label c) {
            for (int k = 0; k < N; ++k)
                if (mask[k]) fn(c, k);
        });
    };
    auto stop = [&](int k, int iteration) {
        st[k].iterations = iteration;
        active[k] = false;
    };
    const Preconditioner<T> M(A, D, pk, solved);
    const std::size_t nn = static_cast<std::size_t>(n);
    std::vector<T> r0 = r, p(nn, zero<T>()), v(nn, zero<T>()), y = V.vector(), sv(nn),
                   zv = V.vector(), t(nn);
    PerComponent<T> rho, alpha, omega, beta{};
    rho.fill(1);
    alpha.fill(1);
    omega.fill(1);
    for (int it = 1; it <= s.maxIterations && anyOf<T>(active); ++it) {
        const auto rhoNew = V.dot(r0, r);
        for (int k = 0; k < N; ++k) {
            if (!active[k]) continue;
            if (rhoNew[k] == 0) {
                stop(k, it);
                continue;
            }
            beta[k] = (rhoNew[k] / rho[k]) * (alpha[k] / omega[k]);
            rho[k] = rhoNew[k];
        }
        if (!anyOf<T>(active)) break;
        update(active, [&](Label c, int k) {
            at(p[c], k) = at(r[c], k) + beta[k] * (at(p[c], k) - omega[k] * at(v[c], k));
        });
        M.apply(p, y);
        V.multiply(A, D, y, v);
        const auto r0v = V.dot(r0, v);
        for (int k = 0; k < N; ++k) {
            if (!active[k]) continue;
            if (r0v[k] == 0)
                stop(k, it);
            else
                alpha[k] = rho[k] / r0v[k];
        }
        update(active,
               [&](Label c, int k) { at(sv[c], k) = at(r[c], k) - alpha[k] * at(v[c], k); });
        // the half step may already meet the tolerances (absolute or relative, as OpenFOAM's
        // PBiCGStab checks it): then x + alpha y is the solution and the second half, a
        // preconditioner sweep and a product with A, is not needed
        const auto svMag = V.sumMag(sv);
        Mask<T> early{};
        for (int k = 0; k < N; ++k)
            if (active[k] && done(k, svMag[k] / norm[k])) {
                early[k] = true;
                st[k].finalResidual = svMag[k] / norm[k];
                stop(k, it);
            }
        if (anyOf<T>(early))
            update(early, [&](Label c, int k) {
                at(x[c], k) += alpha[k] * at(y[c], k);
                at(r[c], k) = at(sv[c], k);
            });
        if (!anyOf<T>(active)) break;
        M.apply(sv, zv);
        V.multiply(A, D, zv, t);
        const auto tt = V.dot(t, t), tsv = V.dot(t, sv);
        for (int k = 0; k < N; ++k)
            if (active[k]) omega[k] = tt[k] > 0 ? tsv[k] / tt[k] : 0.0;
        update(active, [&](Label c, int k) {
            at(x[c], k) += alpha[k] * at(y[c], k) + omega[k] * at(zv[c], k);
            at(r[c], k) = at(sv[c], k) - omega[k] * at(t[c], k);
        });
        const auto rMag = V.sumMag(r);
        for (int k = 0; k < N; ++k) {
            if (!active[k]) continue;
            st[k].finalResidual = rMag[k] / norm[k];
            if (done(k, st[k].finalResidual) || omega[k] == 0) stop(k, it);
        }
    }
    for (int k = 0; k < N; ++k) {
        if (active[k]) st[k].iterations = s.maxIterations;
        if (solved[k]) st[k].converged = done(k, st[k].finalResidual);
    }
    return st;
}

// Raises SolverError if x has a non-finite value in a component of `solved`; then refreshes
// the ghosts.
template <class T> void finish(const Mesh& m, std::vector<T>& x, const Mask<T>& solved) {
    for (int k = 0; k < nComp<T>; ++k) {
        if (!solved[k]) continue;
        Label bad = -1;
        for (Label c = 0; c < m.nCells && bad < 0; ++c)
            if (!std::isfinite(at(x[c], k))) bad = c;
        raiseIfAny(m, bad, "linear solver produced a non-finite value");
    }
    m.halo.exchange(x);
}

} // namespace

double residualNorm(const LduMatrix& A, const std::vector<double>& x, const std::vector<double>& b,
                    const std::vector<double>& Ax) {
    return residualNorms<double>(A, A.diag, x, b, Ax)[0];
}

namespace {
// The names are checked before anything else: an unknown preconditioner would otherwise run
// the DILU sweeps on an unfactored diagonal, and an already converged system would hide a bad
// solver name.
void checkNames(const SolverSettings& s) {
    if (s.solver != "cg" && s.solver != "bicgstab" && s.solver != "gauss_seidel")
        throw SolverError("unknown linear solver '" + s.solver + "'");
    if (s.preconditioner == "amg") {
        if (s.solver == "gauss_seidel")
            throw SolverError("preconditioner amg works with solver cg or bicgstab");
        return;
    }
    if (s.preconditioner != "ic" && s.preconditioner != "ilu" && s.preconditioner != "jacobi" &&
        s.preconditioner != "none")
        throw SolverError("unknown preconditioner '" + s.preconditioner + "'");
}
} // namespace

SolverStats solve(const LduMatrix& A, std::vector<double>& x, const std::vector<double>& b,
                  const SolverSettings& s) {
    checkNames(s);
    if (s.preconditioner == "amg") return solveHypreAmg(A, x, b, s);
    const Mesh& m = A.mesh();
    const Label n = m.nCells;
    const Distributed<double> D{m, n};
    x.resize(static_cast<std::size_t>(m.nCellsWithGhosts()));
    SolverStats st;
    std::vector<double> Ax(static_cast<std::size_t>(n)), r(static_cast<std::size_t>(n));
    D.multiply(A, A.diag, x, Ax);
    for (Label c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    const double norm = residualNorm(A, x, b, Ax);
    st.initialResidual = st.finalResidual = sumMag(m, r) / norm;
    auto done = [&](double res) {
        return res < s.tolerance || res <= s.relativeTolerance * st.initialResidual;
    };
    if (st.initialResidual < s.tolerance) {
        st.converged = true;
        return st;
    }

    if (s.solver == "gauss_seidel") {
        Label bad = -1;
        for (Label c = 0; c < n && bad < 0; ++c)
            if (A.diag[c] == 0) bad = c;
        raiseIfAny(m, bad, "linear solver: zero diagonal in Gauss-Seidel");
        // symmetric Gauss-Seidel sweeps using face-to-cell addressing; ghost values are
        // those of the previous sweep (processor-block Gauss-Seidel)
        std::vector<std::vector<std::pair<Label, double>>> rows; // built once per solve
        rows.resize(static_cast<std::size_t>(n));
        for (Label f = 0; f < m.nInternalFaces(); ++f) {
            rows[m.owner[f]].push_back({m.neighbour[f], A.upper[f]});
            if (m.neighbour[f] < n) rows[m.neighbour[f]].push_back({m.owner[f], A.lower[f]});
        }
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            m.halo.exchange(x);
            for (Label c = 0; c < n; ++c) {
                double sum = b[c];
                for (auto [j, a] : rows[c]) sum -= a * x[j];
                x[c] = sum / A.diag[c];
            }
            for (Label c = n; c-- > 0;) {
                double sum = b[c];
                for (auto [j, a] : rows[c]) sum -= a * x[j];
                x[c] = sum / A.diag[c];
            }
            D.multiply(A, A.diag, x, Ax);
            for (Label c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
            st.finalResidual = sumMag(m, r) / norm;
            if (done(st.finalResidual)) break;
        }
        if (st.iterations > s.maxIterations) st.iterations = s.maxIterations;
        st.converged = done(st.finalResidual);
    } else if (s.solver == "cg") {
        const std::string pk = s.preconditioner == "ilu" ? "ic" : s.preconditioner;
        const Preconditioner<double> M(A, A.diag, pk, {true});
        std::vector<double> z = D.vector(), p = D.vector(), q(static_cast<std::size_t>(n));
        M.apply(r, z);
        std::copy(z.begin(), z.begin() + n, p.begin());
        double rz = D.dot(r, z)[0];
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            D.multiply(A, A.diag, p, q);
            const double pq = D.dot(p, q)[0];
            if (pq == 0) break;
            const double alpha = rz / pq;
            forOwned(n, [&](Label c) {
                x[c] += alpha * p[c];
                r[c] -= alpha * q[c];
            });
            st.finalResidual = sumMag(m, r) / norm;
            if (done(st.finalResidual)) break;
            M.apply(r, z);
            const double rzNew = D.dot(r, z)[0];
            const double beta = rzNew / rz;
            rz = rzNew;
            forOwned(n, [&](Label c) { p[c] = z[c] + beta * p[c]; });
        }
        if (st.iterations > s.maxIterations) st.iterations = s.maxIterations;
        st.converged = done(st.finalResidual);
    } else {
        const std::string pk = s.preconditioner == "ic" ? "ilu" : s.preconditioner;
        st = bicgstab<double>(A, A.diag, x, r, {norm}, {true}, {true}, pk, s, {st})[0];
    }
    finish<double>(m, x, {true});
    return st;
}

std::array<SolverStats, 3> solve(const LduMatrix& A, const std::vector<Vec3>& D,
                                 std::vector<Vec3>& x, const std::vector<Vec3>& b,
                                 const std::array<bool, 3>& solved, const SolverSettings& s) {
    checkNames(s);
    const Mesh& m = A.mesh();
    const Label n = m.nCells;
    std::array<SolverStats, 3> st;
    x.resize(static_cast<std::size_t>(m.nCellsWithGhosts()));
    if (s.solver != "bicgstab" || s.preconditioner == "amg") {
        // one component after the other, each with its own copy of the matrix
        LduMatrix Ak = A;
        std::vector<double> xk(x.size()), bk(static_cast<std::size_t>(n));
        for (int k = 0; k < 3; ++k) {
            if (!solved[k]) continue;
            for (Label c = 0; c < n; ++c) {
                Ak.diag[c] = D[c][k];
                bk[c] = b[c][k];
            }
            for (std::size_t c = 0; c < x.size(); ++c) xk[c] = x[c][k];
            st[k] = solve(Ak, xk, bk, s);
            for (std::size_t c = 0; c < x.size(); ++c) x[c][k] = xk[c];
        }
        return st;
    }
    const Distributed<Vec3> V{m, n};
    std::vector<Vec3> Ax(static_cast<std::size_t>(n)), r(static_cast<std::size_t>(n));
    V.multiply(A, D, x, Ax);
    for (Label c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    const auto norm = residualNorms<Vec3>(A, D, x, b, Ax);
    const auto rMag = V.sumMag(r);
    std::array<bool, 3> active{};
    for (int k = 0; k < 3; ++k) {
        if (!solved[k]) continue;
        st[k].initialResidual = st[k].finalResidual = rMag[k] / norm[k];
        st[k].converged = st[k].initialResidual < s.tolerance;
        active[k] = !st[k].converged;
    }
    if (!anyOf<Vec3>(active)) return st;
    const std::string pk = s.preconditioner == "ic" ? "ilu" : s.preconditioner;
    st = bicgstab<Vec3>(A, D, x, r, norm, active, active, pk, s, st);
    finish<Vec3>(m, x, active);
    return st;
}

} // namespace freerun::core

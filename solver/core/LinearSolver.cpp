#include "LinearSolver.hpp"

#include "HypreAmg.hpp"
#include "Threading.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace freerun::core {

namespace {
// Sums over the owned cells in fixed blocks: each block is summed in order (threads share
// the blocks), then the block sums in order, so the result is the same for any number of
// threads (Threading.hpp) and only the final reduction crosses ranks.
template <class Term> double blockedSum(Label n, Term&& term) {
    constexpr Label block = 4096;
    const Label nb = (n + block - 1) / block;
    thread_local std::vector<double> buffer; // the calling thread's; workers write into it
    std::vector<double>& part = buffer;
    part.assign(static_cast<std::size_t>(nb), 0.0);
#pragma omp parallel for schedule(static) if (n > minParallelLoop())
    for (Label b = 0; b < nb; ++b) {
        double s = 0;
        const Label end = std::min(n, (b + 1) * block);
        for (Label c = b * block; c < end; ++c) s += term(c);
        part[b] = s;
    }
    double s = 0;
    for (double v : part) s += v;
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
class Preconditioner {
public:
    static constexpr Label kBlock = 16384;

    Preconditioner(const LduMatrix& A, const std::string& kind) : A_(A), kind_(kind) {
        const Mesh& m = A.mesh();
        const Label n = m.nCells;
        rD_ = A.diag;
        if (kind == "ic" || kind == "ilu") {
            forBlocks(n, [&](Label c, Label first) {
                double d = rD_[c];
                forEachCellFace(m, c, [&](Label f, bool owned) {
                    if (owned || f >= m.nInternalFaces() || m.owner[f] < first) return;
                    d -= A.upper[f] * A.lower[f] / rD_[m.owner[f]];
                });
                rD_[c] = d;
            });
        }
        Label bad = -1;
        for (Label c = 0; c < n && bad < 0; ++c)
            if (rD_[c] == 0) bad = c;
        raiseIfAny(m, bad, "linear solver: zero diagonal in the preconditioner");
        for (auto& d : rD_) d = 1.0 / d;
    }
    void apply(const std::vector<double>& r, std::vector<double>& w) const {
        const Mesh& m = A_.mesh();
        const Label n = m.nCells;
        if (kind_ == "none") {
            forOwned(n, [&](Label c) { w[c] = r[c]; });
            return;
        }
        if (kind_ == "jacobi") {
            forOwned(n, [&](Label c) { w[c] = rD_[c] * r[c]; });
            return;
        }
        const Label ni = m.nInternalFaces();
        const Label* own = m.owner.data();
        const Label* nei = m.neighbour.data();
        // forward: w_c = rD_c r_c - rD_c sum (lower w_owner) over the lower faces of c
        forBlocks(n, [&](Label c, Label first) {
            double x = rD_[c] * r[c];
            forEachCellFace(m, c, [&](Label f, bool owned) {
                if (!owned && f < ni && own[f] >= first) x -= rD_[c] * A_.lower[f] * w[own[f]];
            });
            w[c] = x;
        });
        // backward, cells and their upper faces in decreasing order
        forBlocks(
            n,
            [&](Label c, Label last) {
                double x = w[c];
                const Label b = m.cellFaceOffsets[c], e = m.cellFaceOffsets[c + 1];
                for (Label k = e; k-- > b;) {
                    const Label f = m.cellFaces[k];
                    if (m.cellFaceSign[k] > 0 && f < ni && nei[f] < last)
                        x -= rD_[c] * A_.upper[f] * w[nei[f]];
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
    std::vector<double> rD_;
};

// Vectors of the Krylov methods: owned cells first, room for the ghosts of the vectors
// that are multiplied by A.
struct Distributed {
    const Mesh& m;
    Label n;
    double dot(const std::vector<double>& a, const std::vector<double>& b) const {
        return m.comm.sum(blockedSum(n, [&](Label c) { return a[c] * b[c]; }));
    }
    void multiply(const LduMatrix& A, std::vector<double>& x, std::vector<double>& y) const {
        m.halo.exchange(x);
        A.multiply(x, y);
    }
    std::vector<double> vector() const {
        return std::vector<double>(static_cast<std::size_t>(m.nCellsWithGhosts()), 0.0);
    }
};

} // namespace

double residualNorm(const LduMatrix& A, const std::vector<double>& x, const std::vector<double>& b,
                    const std::vector<double>& Ax) {
    const Mesh& m = A.mesh();
    const Label n = m.nCells;
    const double count = static_cast<double>(m.comm.sum(std::int64_t{n}));
    const double mean =
        count > 0 ? m.comm.sum(std::accumulate(x.begin(), x.begin() + n, 0.0)) / count : 0;
    const auto off = A.sumOffDiag();
    double norm = 0;
    for (Label c = 0; c < n; ++c) {
        const double axbar = (A.diag[c] + off[c]) * mean;
        norm += std::abs(Ax[c] - axbar) + std::abs(b[c] - axbar);
    }
    return m.comm.sum(norm) + 1e-300;
}

SolverStats solve(const LduMatrix& A, std::vector<double>& x, const std::vector<double>& b,
                  const SolverSettings& s) {
    // Names are checked before anything else: an unknown preconditioner would otherwise run
    // the DILU sweeps on an unfactored diagonal, and an already converged system would hide
    // a bad solver name.
    if (s.solver != "cg" && s.solver != "bicgstab" && s.solver != "gauss_seidel")
        throw SolverError("unknown linear solver '" + s.solver + "'");
    if (s.preconditioner == "amg") {
        if (s.solver == "gauss_seidel")
            throw SolverError("preconditioner amg works with solver cg or bicgstab");
        return solveHypreAmg(A, x, b, s);
    }
    if (s.preconditioner != "ic" && s.preconditioner != "ilu" && s.preconditioner != "jacobi" &&
        s.preconditioner != "none")
        throw SolverError("unknown preconditioner '" + s.preconditioner + "'");
    const Mesh& m = A.mesh();
    const Label n = m.nCells;
    const Distributed D{m, n};
    x.resize(static_cast<std::size_t>(m.nCellsWithGhosts()));
    SolverStats st;
    std::vector<double> Ax(static_cast<std::size_t>(n)), r(static_cast<std::size_t>(n));
    D.multiply(A, x, Ax);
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
            D.multiply(A, x, Ax);
            for (Label c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
            st.finalResidual = sumMag(m, r) / norm;
            if (done(st.finalResidual)) break;
        }
    } else if (s.solver == "cg") {
        const std::string pk = s.preconditioner == "ilu" ? "ic" : s.preconditioner;
        Preconditioner M(A, pk);
        std::vector<double> z = D.vector(), p = D.vector(), q(static_cast<std::size_t>(n));
        M.apply(r, z);
        std::copy(z.begin(), z.begin() + n, p.begin());
        double rz = D.dot(r, z);
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            D.multiply(A, p, q);
            const double pq = D.dot(p, q);
            if (pq == 0) break;
            const double alpha = rz / pq;
            forOwned(n, [&](Label c) {
                x[c] += alpha * p[c];
                r[c] -= alpha * q[c];
            });
            st.finalResidual = sumMag(m, r) / norm;
            if (done(st.finalResidual)) break;
            M.apply(r, z);
            const double rzNew = D.dot(r, z);
            const double beta = rzNew / rz;
            rz = rzNew;
            forOwned(n, [&](Label c) { p[c] = z[c] + beta * p[c]; });
        }
    } else if (s.solver == "bicgstab") {
        // van der Vorst (1992), right-preconditioned
        const std::string pk = s.preconditioner == "ic" ? "ilu" : s.preconditioner;
        Preconditioner M(A, pk);
        const std::size_t nn = static_cast<std::size_t>(n);
        std::vector<double> r0 = r, p(nn, 0.0), v(nn, 0.0), y = D.vector(), sv(nn), zv = D.vector(),
                            t(nn);
        double rho = 1, alpha = 1, omega = 1;
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            const double rhoNew = D.dot(r0, r);
            if (rhoNew == 0) break;
            const double beta = (rhoNew / rho) * (alpha / omega);
            rho = rhoNew;
            forOwned(n, [&](Label c) { p[c] = r[c] + beta * (p[c] - omega * v[c]); });
            M.apply(p, y);
            D.multiply(A, y, v);
            const double r0v = D.dot(r0, v);
            if (r0v == 0) break;
            alpha = rho / r0v;
            forOwned(n, [&](Label c) { sv[c] = r[c] - alpha * v[c]; });
            if (sumMag(m, sv) / norm < s.tolerance) {
                for (Label c = 0; c < n; ++c) x[c] += alpha * y[c];
                r = sv;
                st.finalResidual = sumMag(m, r) / norm;
                break;
            }
            M.apply(sv, zv);
            D.multiply(A, zv, t);
            const double tt = D.dot(t, t);
            omega = tt > 0 ? D.dot(t, sv) / tt : 0.0;
            forOwned(n, [&](Label c) {
                x[c] += alpha * y[c] + omega * zv[c];
                r[c] = sv[c] - omega * t[c];
            });
            st.finalResidual = sumMag(m, r) / norm;
            if (done(st.finalResidual) || omega == 0) break;
        }
    } else {
        throw SolverError("unknown linear solver '" + s.solver + "'");
    }
    if (st.iterations > s.maxIterations) st.iterations = s.maxIterations;
    st.converged = done(st.finalResidual);
    Label bad = -1;
    for (Label c = 0; c < n && bad < 0; ++c)
        if (!std::isfinite(x[c])) bad = c;
    raiseIfAny(m, bad, "linear solver produced a non-finite value");
    m.halo.exchange(x);
    return st;
}

} // namespace freerun::core

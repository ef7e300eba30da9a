#include "LinearSolver.hpp"

#include "HypreAmg.hpp"

#include <cmath>
#include <numeric>

namespace freerun::core {

double sumMag(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += std::abs(x);
    return s;
}

namespace {

// Incomplete factorisation on the LDU pattern: reciprocal of the modified diagonal.
// Symmetric (DIC) and asymmetric (DILU) share the form rD_N -= l_f u_f / rD_O.
class Preconditioner {
public:
    Preconditioner(const LduMatrix& A, const std::string& kind) : A_(A), kind_(kind) {
        const Mesh& m = A.mesh();
        rD_ = A.diag;
        if (kind == "ic" || kind == "ilu") {
            for (Label f = 0; f < m.nInternalFaces(); ++f)
                rD_[m.neighbour[f]] -= A.upper[f] * A.lower[f] / rD_[m.owner[f]];
        }
        for (auto& d : rD_) {
            if (d == 0)
                throw SolverError("linear solver: zero diagonal in the preconditioner",
                                  static_cast<Label>(&d - rD_.data()));
            d = 1.0 / d;
        }
    }
    void apply(const std::vector<double>& r, std::vector<double>& w) const {
        const std::size_t n = r.size();
        w.resize(n);
        if (kind_ == "none") {
            w = r;
            return;
        }
        for (std::size_t c = 0; c < n; ++c) w[c] = rD_[c] * r[c];
        if (kind_ == "jacobi") return;
        const Mesh& m = A_.mesh();
        const Label nf = m.nInternalFaces();
        const Label* own = m.owner.data();
        const Label* nei = m.neighbour.data();
        for (Label f = 0; f < nf; ++f) w[nei[f]] -= rD_[nei[f]] * A_.lower[f] * w[own[f]];
        for (Label f = nf - 1; f >= 0; --f) w[own[f]] -= rD_[own[f]] * A_.upper[f] * w[nei[f]];
    }

private:
    const LduMatrix& A_;
    std::string kind_;
    std::vector<double> rD_;
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
    return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

} // namespace

double residualNorm(const LduMatrix& A, const std::vector<double>& x, const std::vector<double>& b,
                    const std::vector<double>& Ax) {
    const std::size_t n = x.size();
    const double mean = n ? std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(n) : 0;
    const auto off = A.sumOffDiag();
    double norm = 0;
    for (std::size_t c = 0; c < n; ++c) {
        const double axbar = (A.diag[c] + off[c]) * mean;
        norm += std::abs(Ax[c] - axbar) + std::abs(b[c] - axbar);
    }
    return norm + 1e-300;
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
    const std::size_t n = x.size();
    SolverStats st;
    std::vector<double> Ax(n), r(n);
    A.multiply(x, Ax);
    for (std::size_t c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
    const double norm = residualNorm(A, x, b, Ax);
    st.initialResidual = st.finalResidual = sumMag(r) / norm;
    auto done = [&](double res) {
        return res < s.tolerance || res <= s.relativeTolerance * st.initialResidual;
    };
    if (n == 0 || st.initialResidual < s.tolerance) {
        st.converged = true;
        return st;
    }

    if (s.solver == "gauss_seidel") {
        const Mesh& m = A.mesh();
        for (std::size_t c = 0; c < n; ++c)
            if (A.diag[c] == 0)
                throw SolverError("linear solver: zero diagonal in Gauss-Seidel",
                                  static_cast<Label>(c));
        // symmetric Gauss-Seidel sweeps using face-to-cell addressing
        std::vector<std::vector<std::pair<Label, double>>> rows; // built once per solve
        rows.resize(n);
        for (Label f = 0; f < m.nInternalFaces(); ++f) {
            rows[m.owner[f]].push_back({m.neighbour[f], A.upper[f]});
            rows[m.neighbour[f]].push_back({m.owner[f], A.lower[f]});
        }
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            for (std::size_t c = 0; c < n; ++c) {
                double sum = b[c];
                for (auto [j, a] : rows[c]) sum -= a * x[j];
                x[c] = sum / A.diag[c];
            }
            for (std::size_t c = n; c-- > 0;) {
                double sum = b[c];
                for (auto [j, a] : rows[c]) sum -= a * x[j];
                x[c] = sum / A.diag[c];
            }
            A.multiply(x, Ax);
            for (std::size_t c = 0; c < n; ++c) r[c] = b[c] - Ax[c];
            st.finalResidual = sumMag(r) / norm;
            if (done(st.finalResidual)) break;
        }
    } else if (s.solver == "cg") {
        const std::string pk = s.preconditioner == "ilu" ? "ic" : s.preconditioner;
        Preconditioner M(A, pk);
        std::vector<double> z(n), p(n), q(n);
        M.apply(r, z);
        p = z;
        double rz = dot(r, z);
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            A.multiply(p, q);
            const double pq = dot(p, q);
            if (pq == 0) break;
            const double alpha = rz / pq;
            for (std::size_t c = 0; c < n; ++c) {
                x[c] += alpha * p[c];
                r[c] -= alpha * q[c];
            }
            st.finalResidual = sumMag(r) / norm;
            if (done(st.finalResidual)) break;
            M.apply(r, z);
            const double rzNew = dot(r, z);
            const double beta = rzNew / rz;
            rz = rzNew;
            for (std::size_t c = 0; c < n; ++c) p[c] = z[c] + beta * p[c];
        }
    } else if (s.solver == "bicgstab") {
        // van der Vorst (1992), right-preconditioned
        const std::string pk = s.preconditioner == "ic" ? "ilu" : s.preconditioner;
        Preconditioner M(A, pk);
        std::vector<double> r0 = r, p(n, 0.0), v(n, 0.0), y(n), sv(n), zv(n), t(n);
        double rho = 1, alpha = 1, omega = 1;
        for (st.iterations = 1; st.iterations <= s.maxIterations; ++st.iterations) {
            const double rhoNew = dot(r0, r);
            if (rhoNew == 0) break;
            const double beta = (rhoNew / rho) * (alpha / omega);
            rho = rhoNew;
            for (std::size_t c = 0; c < n; ++c) p[c] = r[c] + beta * (p[c] - omega * v[c]);
            M.apply(p, y);
            A.multiply(y, v);
            const double r0v = dot(r0, v);
            if (r0v == 0) break;
            alpha = rho / r0v;
            for (std::size_t c = 0; c < n; ++c) sv[c] = r[c] - alpha * v[c];
            if (sumMag(sv) / norm < s.tolerance) {
                for (std::size_t c = 0; c < n; ++c) x[c] += alpha * y[c];
                r = sv;
                st.finalResidual = sumMag(r) / norm;
                break;
            }
            M.apply(sv, zv);
            A.multiply(zv, t);
            const double tt = dot(t, t);
            omega = tt > 0 ? dot(t, sv) / tt : 0.0;
            for (std::size_t c = 0; c < n; ++c) {
                x[c] += alpha * y[c] + omega * zv[c];
                r[c] = sv[c] - omega * t[c];
            }
            st.finalResidual = sumMag(r) / norm;
            if (done(st.finalResidual) || omega == 0) break;
        }
    } else {
        throw SolverError("unknown linear solver '" + s.solver + "'");
    }
    if (st.iterations > s.maxIterations) st.iterations = s.maxIterations;
    st.converged = done(st.finalResidual);
    for (std::size_t c = 0; c < n; ++c)
        if (!std::isfinite(x[c]))
            throw SolverError("linear solver produced a non-finite value", static_cast<Label>(c));
    return st;
}

} // namespace freerun::core

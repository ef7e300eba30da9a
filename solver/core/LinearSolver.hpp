#pragma once
// Linear solvers on the LDU matrix behind one interface: preconditioned CG (symmetric
// systems such as pressure), preconditioned BiCGStab (momentum, transport) and symmetric
// Gauss-Seidel. Preconditioners: DIC/DILU (incomplete Cholesky/LU with no fill on the LDU
// pattern, Jacobs 1980 as used by OpenFOAM), Jacobi, none; BoomerAMG (hypre) as the
// preconditioner "amg" of CG/BiCGStab.
//
// On several ranks the rows are the owned cells; x carries ghost entries, refreshed through
// the halo before every matrix product and at the end of the solve. Dot products and
// residual norms are global. The incomplete factorisations act within each rank (processor
// faces are left out: block Jacobi across ranks, as OpenFOAM's), so iteration counts depend
// on the partition but the converged solution does not. A failure on one rank (zero pivot,
// non-finite value) is raised on every rank.

#include "LduMatrix.hpp"

#include <array>
#include <memory>
#include <string>

namespace freerun::core {

struct AmgHierarchy; // hypre's BoomerAMG setup kept between solves (HypreAmg.cpp)

struct SolverSettings {
    std::string solver = "bicgstab";    ///< cg | bicgstab | gauss_seidel
    std::string preconditioner = "ilu"; ///< ic | ilu | jacobi | none (ic/ilu = DIC/DILU)
    double tolerance = 1e-12;           ///< absolute, on the normalised residual
    double relativeTolerance = 0.01;    ///< relative to the initial residual
    int maxIterations = 1000;
    /// AMG only: solves that share one BoomerAMG setup (1 = set up for every new matrix).
    /// The setup is kept in `amgCache` (shared by copies of these settings), built on the
    /// matrix of the first of them; later solves use it as the preconditioner of their own
    /// matrix. A solve of the very matrix the setup was built on always reuses it (a new
    /// setup would be the same), and the hypre copy of the last solve's matrix is kept for
    /// the next solve if that has the same matrix. Without a cache every solve sets up anew.
    int amgReuse = 1;
    std::shared_ptr<AmgHierarchy> amgCache = nullptr;
};

/// An empty hierarchy cache for SolverSettings::amgCache.
std::shared_ptr<AmgHierarchy> makeAmgHierarchy();

struct SolverStats {
    double initialResidual = 0; ///< normalised (OpenFOAM definition)
    double finalResidual = 0;
    int iterations = 0;
    bool converged = false;
};

/// Solves A x = b with x as initial guess (x holds owned and ghost cells, b owned ones).
SolverStats solve(const LduMatrix& A, std::vector<double>& x, const std::vector<double>& b,
                  const SolverSettings& s);

/// The three components of a vector equation (D + A - diag A) x_k = b_k, which share A's
/// face coefficients and have their own diagonal D (per cell and component, A.diag unused),
/// for the components with `solved` true (the others are left as they are). With BiCGStab
/// they are solved together: every component takes exactly the iterations, and gives the
/// numbers, of solve() on its own matrix, but the coefficients, the factorisation and the
/// halo are passed once for all three. Other solvers solve one component after another.
std::array<SolverStats, 3> solve(const LduMatrix& A, const std::vector<Vec3>& D,
                                 std::vector<Vec3>& x, const std::vector<Vec3>& b,
                                 const std::array<bool, 3>& solved, const SolverSettings& s);

/// Sum of absolute values over the owned cells of all ranks (the numerator of the
/// normalised residual).
double sumMag(const Mesh& m, const std::vector<double>& v);

/// Raises SolverError(what, row) on every rank if any rank has badRow >= 0 (the row is
/// reported where it was found, -1 elsewhere). Collective.
void raiseIfAny(const Mesh& m, Label badRow, const std::string& what);

/// Normalisation factor of OpenFOAM's residual: sum(|Ax - A xbar| + |b - A xbar|).
double residualNorm(const LduMatrix& A, const std::vector<double>& x, const std::vector<double>& b,
                    const std::vector<double>& Ax);

class SolverError : public std::runtime_error {
public:
    explicit SolverError(const std::string& what, Label row = -1)
        : std::runtime_error(what), row_(row) {}
    /// The first row (cell) where the failure showed, -1 if not tied to one.
    Label row() const { return row_; }

private:
    Label row_;
};

} // namespace freerun::core

#pragma once
// Algebraic multigrid through hypre (Falgout & Yang 2002): BoomerAMG as the preconditioner
// of CG (symmetric systems, the pressure equation) or BiCGStab, on a ParCSR copy of the
// LDU matrix. One rank for now; the IJ interface takes global row numbers, so a
// partitioned matrix (issue 3) only changes the row range and the halo columns.

#include "LinearSolver.hpp"

namespace freerun::core {

/// Solves A x = b with hypre; same settings and statistics as core::solve (which calls it
/// for preconditioner "amg").
SolverStats solveHypreAmg(const LduMatrix& A, std::vector<double>& x, const std::vector<double>& b,
                          const SolverSettings& s);

/// MPI is started on first use when the caller has not (serial runs, tests) and finalised
/// at exit.
void ensureMpi();

} // namespace freerun::core

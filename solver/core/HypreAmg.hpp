#pragma once
// Algebraic multigrid through hypre (Falgout & Yang 2002): BoomerAMG as the preconditioner
// of CG (symmetric systems, the pressure equation) or BiCGStab, on a ParCSR copy of the
// LDU matrix on the mesh's communicator: each rank gives its owned rows with global column
// numbers (ghost columns through the halo). MPI is started on first use (mesh::ensureMpi).

#include "LinearSolver.hpp"

namespace freerun::core {

/// Solves A x = b with hypre; same settings and statistics as core::solve (which calls it
/// for preconditioner "amg").
SolverStats solveHypreAmg(const LduMatrix& A, std::vector<double>& x, const std::vector<double>& b,
                          const SolverSettings& s);

} // namespace freerun::core

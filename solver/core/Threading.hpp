#pragma once
// Loop-level OpenMP threading of the kernels (docs/architecture.md, "Performance rules").
//
// Every threaded kernel is a face loop writing one value per face and/or a cell loop that
// gathers its faces' values through Mesh::cellFaces in increasing face order. No two
// iterations write the same entry, so there are no atomics, and each cell's sum is formed in
// the same order for any thread count: results are bit-identical for 1, 2, ... threads.
//
// Loops shorter than minParallelLoop() items run on one thread. A parallel region costs a
// few microseconds on an idle machine, but when the cores are shared (ctest -j2 on two
// cores, another job) every join waits for a descheduled thread, and the spinning thread
// steals the core the other process needs: measured on this 2-core machine, the MMS test
// took 750 s instead of 35 s with all loops of > 4096 items threaded. Only meshes of tens of
// thousands of cells gain from threads, so that is the default. The threshold only decides
// who computes, never what is computed (tests lower it to thread small meshes).

#include "Types.hpp"

namespace freerun::core {

inline Label& minParallelLoop() {
    static Label n = 50000;
    return n;
}

/// fn(i) for i in [0, n), shared out between threads: for loops whose iterations are
/// independent (each writes only its own entries), so the result is the serial loop's.
template <class Fn> inline void parallelFor(Label n, Fn&& fn) {
#pragma omp parallel for schedule(static) if (n > minParallelLoop())
    for (Label i = 0; i < n; ++i) fn(i);
}

/// Calls fn(face, owned) for each face of cell c in increasing face order; `owned` is true
/// where c is the face's owner (its area vector points out of c).
template <class Fn> inline void forEachCellFace(const Mesh& m, Label c, Fn&& fn) {
    const Label end = m.cellFaceOffsets[c + 1];
    for (Label k = m.cellFaceOffsets[c]; k < end; ++k) fn(m.cellFaces[k], m.cellFaceSign[k] > 0);
}

} // namespace freerun::core

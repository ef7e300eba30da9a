#pragma once
// Domain decomposition (docs/architecture.md, "Core data structures"): a METIS k-way partition of
// the cell graph, and the extraction of one rank's part with one layer of ghost cells.
//
// Every rank builds or reads the whole mesh (readers and generators are deterministic), rank
// 0 partitions it and broadcasts the cell-to-rank map, and each rank keeps its part; the
// whole mesh is then freed. This needs the whole mesh in memory once per rank at start-up,
// which limits the size of a case to what one node can hold (a parallel reader would lift
// that). Cyclic faces are internal faces of the graph, so a partition boundary may cut
// through a periodic pair like any other face.

#include "Mesh.hpp"

#include <vector>

namespace freerun::mesh {

/// Part id (0 .. nParts-1) per cell: METIS k-way, minimum edge cut, fixed seed.
/// Throws MeshError if the mesh has fewer cells than parts.
std::vector<int> partitionCells(const Mesh& whole, int nParts);

/// The part `comm.rank()` of `whole` under `part`: owned cells in increasing global id,
/// then ghosts by (rank, global id); geometry and halo ready. Collective over comm.
Mesh extractPart(const Mesh& whole, const std::vector<int>& part, const Communicator& comm);

/// partitionCells on rank 0, broadcast, extractPart. One rank: the mesh itself.
Mesh distribute(Mesh whole, const Communicator& comm);

} // namespace freerun::mesh

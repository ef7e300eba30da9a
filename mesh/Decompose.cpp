#include "Decompose.hpp"

#include <metis.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

namespace freerun::mesh {

std::vector<int> partitionCells(const Mesh& whole, int nParts) {
    const Label n = whole.nCells;
    if (nParts < 1) throw MeshError("partition: the number of parts must be at least 1");
    if (n < nParts)
        throw MeshError("partition: the mesh has " + std::to_string(n) + " cells, fewer than the " +
                        std::to_string(nParts) + " ranks");
    std::vector<int> part(static_cast<std::size_t>(n), 0);
    if (nParts == 1) return part;
    // the cell graph in CSR form; two cells coupled by several faces (a short periodic
    // direction) get one edge
    std::vector<std::vector<idx_t>> adj(static_cast<std::size_t>(n));
    for (Label f = 0; f < whole.nInternalFaces(); ++f) {
        adj[whole.owner[f]].push_back(whole.neighbour[f]);
        adj[whole.neighbour[f]].push_back(whole.owner[f]);
    }
    std::vector<idx_t> xadj{0}, adjncy;
    for (auto& a : adj) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
        adjncy.insert(adjncy.end(), a.begin(), a.end());
        xadj.push_back(static_cast<idx_t>(adjncy.size()));
    }
    idx_t nv = n, ncon = 1, np = nParts, cut = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    options[METIS_OPTION_CONTIG] = 0;
    std::vector<idx_t> p(static_cast<std::size_t>(n));
    const int rc = METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr,
                                       nullptr, &np, nullptr, nullptr, options, &cut, p.data());
    if (rc != METIS_OK) throw MeshError("partition: METIS_PartGraphKway failed");
    for (Label c = 0; c < n; ++c) part[c] = static_cast<int>(p[c]);
    for (int q = 0; q < nParts; ++q)
        if (std::find(part.begin(), part.end(), q) == part.end())
            throw MeshError("partition: METIS left rank " + std::to_string(q) +
                            " without cells; use fewer ranks");
    return part;
}

Mesh extractPart(const Mesh& whole, const std::vector<int>& part, const Communicator& comm) {
    const int me = comm.rank();
    const Label nG = whole.nCells, niG = whole.nInternalFaces();
    Mesh m;
    m.comm = comm;
    m.dimension = whole.dimension;
    m.nGlobalCells = nG;
    m.nGlobalFaces = whole.nFaces();
    m.nGlobalInternalFaces = niG;

    // ---- cells: owned in global order, then ghosts by (rank, global id)
    std::vector<Label> loc(static_cast<std::size_t>(nG), -1);
    for (Label c = 0; c < nG; ++c)
        if (part[c] == me) {
            loc[c] = static_cast<Label>(m.globalCell.size());
            m.globalCell.push_back(c);
        }
    m.nCells = static_cast<Label>(m.globalCell.size());
    std::vector<std::pair<int, Label>> ghosts;
    std::map<int, std::vector<Label>> sendTo;
    for (Label f = 0; f < niG; ++f) {
        const Label o = whole.owner[f], n = whole.neighbour[f];
        const bool mo = part[o] == me, mn = part[n] == me;
        if (mo == mn) continue;
        const Label mine = mo ? o : n, other = mo ? n : o;
        ghosts.push_back({part[other], other});
        sendTo[part[other]].push_back(mine);
    }
    std::sort(ghosts.begin(), ghosts.end());
    ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
    m.nGhostCells = static_cast<Label>(ghosts.size());
    m.halo.comm = comm.comm();
    m.halo.firstGhost = m.nCells;
    for (std::size_t k = 0; k < ghosts.size(); ++k) {
        const auto [r, c] = ghosts[k];
        loc[c] = m.nCells + static_cast<Label>(k);
        m.globalCell.push_back(c);
        if (m.halo.neighbours.empty() || m.halo.neighbours.back() != r) {
            if (!m.halo.neighbours.empty()) m.halo.recvOffsets.push_back(static_cast<Label>(k));
            m.halo.neighbours.push_back(r);
        }
    }
    if (!m.halo.neighbours.empty()) m.halo.recvOffsets.push_back(m.nGhostCells);
    for (int r : m.halo.neighbours) {
        auto& s = sendTo[r];
        std::sort(s.begin(), s.end());
        s.erase(std::unique(s.begin(), s.end()), s.end());
        for (Label c : s) m.halo.sendCells.push_back(loc[c]);
        m.halo.sendOffsets.push_back(static_cast<Label>(m.halo.sendCells.size()));
    }

    // ---- faces. A processor face whose global owner is a ghost is stored reversed, so the
    // local cell owns it. Of a periodic face the stored side is the one touching the local
    // owner: the partner (shadow) face when reversed.
    std::vector<int> cycPair(static_cast<std::size_t>(niG), -1),
        cycSlot(static_cast<std::size_t>(niG), -1);
    for (std::size_t p = 0; p < whole.cyclics.size(); ++p)
        for (std::size_t k = 0; k < whole.cyclics[p].faces.size(); ++k) {
            cycPair[whole.cyclics[p].faces[k]] = static_cast<int>(p);
            cycSlot[whole.cyclics[p].faces[k]] = static_cast<int>(k);
        }
    struct LFace {
        Label own, nei, global;
        bool flip;
    };
    std::vector<LFace> internal;
    for (Label f = 0; f < niG; ++f) {
        const Label o = whole.owner[f], n = whole.neighbour[f];
        if (part[o] != me && part[n] != me) continue;
        const bool flip = part[o] != me;
        internal.push_back(flip ? LFace{loc[n], loc[o], f, true} : LFace{loc[o], loc[n], f, false});
    }
    std::stable_sort(internal.begin(), internal.end(), [](const LFace& a, const LFace& b) {
        return a.own != b.own ? a.own < b.own : a.nei < b.nei;
    });

    std::vector<Label> pointLoc(whole.points.size(), -1);
    auto pushFace = [&](std::span<const Label> pts, bool reversed, Label own, Label global,
                        bool flip) {
        const std::size_t at = m.facePoints.size();
        for (Label p : pts) m.facePoints.push_back(p); // global ids; renumbered below
        if (reversed)
            std::reverse(m.facePoints.begin() + static_cast<std::ptrdiff_t>(at),
                         m.facePoints.end());
        m.faceOffsets.push_back(static_cast<Label>(m.facePoints.size()));
        m.owner.push_back(own);
        m.globalFace.push_back(global);
        m.faceFlipped.push_back(flip ? 1 : 0);
    };
    for (const auto& cp : whole.cyclics)
        m.cyclics.push_back({cp.patchA, cp.patchB, cp.separation, {}, {}, {0}, {}});
    for (const auto& lf : internal) {
        const Label id = m.nFaces();
        const int cp = cycPair[lf.global];
        if (cp < 0) {
            pushFace(whole.face(lf.global), lf.flip, lf.own, lf.global, lf.flip);
        } else {
            const auto& wc = whole.cyclics[static_cast<std::size_t>(cp)];
            const auto k = static_cast<std::size_t>(cycSlot[lf.global]);
            std::span<const Label> shadow(
                wc.shadowPoints.data() + wc.shadowOffsets[k],
                static_cast<std::size_t>(wc.shadowOffsets[k + 1] - wc.shadowOffsets[k]));
            auto stored = whole.face(lf.global);
            auto& lc = m.cyclics[static_cast<std::size_t>(cp)];
            pushFace(lf.flip ? shadow : stored, false, lf.own, lf.global, lf.flip);
            const auto& sp = lf.flip ? stored : shadow;
            lc.faces.push_back(id);
            lc.ownerOnA.push_back(static_cast<std::uint8_t>((wc.ownerOnA[k] != 0) != lf.flip));
            lc.shadowPoints.insert(lc.shadowPoints.end(), sp.begin(), sp.end());
            lc.shadowOffsets.push_back(static_cast<Label>(lc.shadowPoints.size()));
        }
        m.neighbour.push_back(lf.nei);
    }
    for (const auto& wp : whole.patches) {
        Patch p{wp.name, wp.type, m.nFaces(), 0};
        for (Label f = wp.start; f < wp.start + wp.size; ++f)
            if (part[whole.owner[f]] == me)
                pushFace(whole.face(f), false, loc[whole.owner[f]], f, false);
        p.size = m.nFaces() - p.start;
        m.patches.push_back(p);
    }
    for (const auto& z : whole.zones) {
        CellZone lz{z.name, {}};
        for (Label c : z.cells)
            if (part[c] == me) lz.cells.push_back(loc[c]);
        m.zones.push_back(std::move(lz));
    }

    // ---- points: those the local faces use, in global order
    auto mark = [&](const std::vector<Label>& pts) {
        for (Label p : pts) pointLoc[p] = 0;
    };
    mark(m.facePoints);
    for (const auto& cp : m.cyclics) mark(cp.shadowPoints);
    for (std::size_t p = 0; p < whole.points.size(); ++p)
        if (pointLoc[p] == 0) {
            pointLoc[p] = static_cast<Label>(m.points.size());
            m.points.push_back(whole.points[p]);
        } else {
            pointLoc[p] = -1;
        }
    // the marking above reset unused entries to -1 and numbered used ones in order
    for (Label& p : m.facePoints) p = pointLoc[p];
    for (auto& cp : m.cyclics)
        for (Label& p : cp.shadowPoints) p = pointLoc[p];

    // processor faces per neighbour rank, by global id, for Halo::unifyFaceFlux
    {
        std::map<int, std::vector<std::pair<Label, Label>>> send, recv; // (global, local)
        for (Label f = 0; f < m.nInternalFaces(); ++f) {
            if (m.neighbour[f] < m.nCells) continue;
            const int r = part[m.globalCell[m.neighbour[f]]];
            (m.faceFlipped[f] ? recv : send)[r].push_back({static_cast<Label>(m.globalFace[f]), f});
        }
        for (int r : m.halo.neighbours) {
            for (auto [lists, faces, offsets] :
                 {std::tuple{&send, &m.halo.faceSend, &m.halo.faceSendOffsets},
                  std::tuple{&recv, &m.halo.faceRecv, &m.halo.faceRecvOffsets}}) {
                auto& l = (*lists)[r];
                std::sort(l.begin(), l.end());
                for (const auto& gf : l) faces->push_back(gf.second);
                offsets->push_back(static_cast<Label>(faces->size()));
            }
        }
    }
    m.computeGeometry();
    return m;
}

Mesh distribute(Mesh whole, const Communicator& comm) {
    if (!comm.parallel()) {
        whole.comm = comm;
        return whole;
    }
    std::vector<int> part;
    std::string error;
    if (comm.master()) {
        try {
            part = partitionCells(whole, comm.size());
        } catch (const MeshError& e) {
            error = e.what();
        }
    }
    if (const auto first = comm.firstError(error); first.rank >= 0) throw MeshError(first.message);
    // the parts are cut from the topology alone: without its geometry the whole mesh is a
    // quarter of its size while every rank holds it next to its part
    whole.releaseGeometry();
    part.resize(static_cast<std::size_t>(whole.nCells));
    MPI_Bcast(part.data(), whole.nCells, MPI_INT, 0, comm.comm());
    return extractPart(whole, part, comm);
}

} // namespace freerun::mesh

#include "Mesh.hpp"

#include <algorithm>
#include <numeric>
#include <type_traits>

namespace freerun::mesh {

const char* toString(PatchType t) {
    switch (t) {
    case PatchType::patch:
        return "patch";
    case PatchType::wall:
        return "wall";
    case PatchType::symmetry:
        return "symmetry";
    case PatchType::empty:
        return "empty";
    case PatchType::cyclic:
        return "cyclic";
    }
    return "patch";
}

PatchType patchTypeFromString(const std::string& s) {
    if (s == "patch") return PatchType::patch;
    if (s == "wall") return PatchType::wall;
    if (s == "symmetry" || s == "symmetryPlane") return PatchType::symmetry;
    if (s == "empty") return PatchType::empty;
    if (s == "cyclic") return PatchType::cyclic;
    throw MeshError("unknown patch type '" + s +
                    "' (expected patch, wall, symmetry, symmetryPlane, empty or cyclic)");
}

int Mesh::patchIndex(const std::string& name) const {
    for (std::size_t i = 0; i < patches.size(); ++i)
        if (patches[i].name == name) return static_cast<int>(i);
    return -1;
}

const Patch& Mesh::patch(const std::string& name) const {
    const int i = patchIndex(name);
    if (i < 0) throw MeshError("mesh has no patch '" + name + "'");
    return patches[static_cast<std::size_t>(i)];
}

int Mesh::patchOfFace(Label f) const {
    for (std::size_t i = 0; i < patches.size(); ++i)
        if (f >= patches[i].start && f < patches[i].start + patches[i].size)
            return static_cast<int>(i);
    return -1;
}

// Face centre and area by triangles fanned about the point average: exact for planar
// polygons and the usual definition for warped ones (Ferziger & Peric, ch. 8).
static void faceGeometry(const Mesh& m, Label f, Vec3& centre, Vec3& area) {
    const auto pts = m.face(f);
    const std::size_t n = pts.size();
    if (n == 3) {
        const Vec3& a = m.points[pts[0]];
        const Vec3& b = m.points[pts[1]];
        const Vec3& c = m.points[pts[2]];
        centre = (a + b + c) / 3.0;
        area = 0.5 * (b - a).cross(c - a);
        return;
    }
    Vec3 avg = Vec3::Zero();
    for (Label p : pts) avg += m.points[p];
    avg /= static_cast<double>(n);
    Vec3 sumA = Vec3::Zero();
    Vec3 sumAc = Vec3::Zero();
    double sumMag = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& a = m.points[pts[i]];
        const Vec3& b = m.points[pts[(i + 1) % n]];
        const Vec3 tri = 0.5 * (a - avg).cross(b - avg);
        const Vec3 c = (a + b + avg) / 3.0;
        sumA += tri;
        // weight by projection onto the total normal so warped faces stay consistent
        const double w = tri.norm();
        sumAc += w * c;
        sumMag += w;
    }
    area = sumA;
    centre = sumMag > 0 ? Vec3(sumAc / sumMag) : avg;
}

void Mesh::computeGeometry() {
    const Label nf = nFaces();
    const Label ni = nInternalFaces();
    Cf.assign(nf, Vec3::Zero());
    Sf.assign(nf, Vec3::Zero());
    magSf.assign(nf, 0.0);
    for (Label f = 0; f < nf; ++f) {
        faceGeometry(*this, f, Cf[f], Sf[f]);
        magSf[f] = Sf[f].norm();
    }

    // Cell centre estimate: average of face centres; then pyramid decomposition.
    // Owned cells only: a ghost's faces are not all here, its geometry comes from its owner.
    const Label nAll = nCellsWithGhosts();
    std::vector<Vec3> est(nAll, Vec3::Zero());
    std::vector<int> nfc(nAll, 0);
    for (Label f = 0; f < nf; ++f) {
        est[owner[f]] += Cf[f];
        ++nfc[owner[f]];
    }
    for (Label f = 0; f < ni; ++f) {
        // periodic faces: the neighbour sees its own copy of the face, shifted
        est[neighbour[f]] += Cf[f];
        ++nfc[neighbour[f]];
    }
    bool periodic = false;
    for (const auto& cp : cyclics) periodic = periodic || !cp.faces.empty();
    if (periodic)
        neighbourShift.assign(ni, Vec3::Zero());
    else
        std::vector<Vec3>().swap(neighbourShift);
    for (const auto& cp : cyclics) {
        for (std::size_t k = 0; k < cp.faces.size(); ++k) {
            const Label f = cp.faces[k];
            // owner on A: the neighbour lives at B = A + separation; its image is C - sep
            neighbourShift[f] = cp.ownerOnA[k] ? Vec3(-cp.separation) : cp.separation;
            est[neighbour[f]] -= neighbourShift[f];
        }
    }
    for (Label c = 0; c < nCells; ++c) est[c] /= std::max(nfc[c], 1);

    C.assign(nAll, Vec3::Zero());
    V.assign(nAll, 0.0);
    auto addPyramid = [&](Label c, const Vec3& fc, const Vec3& sf) {
        // 3*pyramid volume = Sf.(Cf - est); centroid of pyramid at 3/4 from apex
        const double pv = sf.dot(fc - est[c]);
        V[c] += pv;
        C[c] += pv * (0.75 * fc + 0.25 * est[c]);
    };
    for (Label f = 0; f < nf; ++f) addPyramid(owner[f], Cf[f], Sf[f]);
    for (Label f = 0; f < ni; ++f)
        addPyramid(neighbour[f], Vec3(Cf[f] - neighbourShiftOf(f)), Vec3(-Sf[f]));
    for (Label c = 0; c < nCells; ++c) {
        if (std::abs(V[c]) > 0)
            C[c] /= V[c];
        else
            C[c] = est[c];
        V[c] /= 3.0;
    }
    halo.exchange(C);
    halo.exchange(V);

    weight.assign(nf, 1.0);
    delta.assign(nf, Vec3::Zero());
    for (Label f = 0; f < ni; ++f) {
        const Vec3 cn = C[neighbour[f]] + neighbourShiftOf(f);
        const Vec3& co = C[owner[f]];
        const double dOwn = std::abs(Sf[f].dot(Cf[f] - co));
        const double dNei = std::abs(Sf[f].dot(cn - Cf[f]));
        weight[f] = (dOwn + dNei) > 0 ? dNei / (dOwn + dNei) : 0.5;
        delta[f] = cn - co;
    }
    for (Label f = ni; f < nf; ++f) delta[f] = Cf[f] - C[owner[f]];
    computeCellFaces();
    ++geometryVersion;
    ++shapeVersion;
    if (!comm.parallel() && globalFace.size() != static_cast<std::size_t>(nf)) setSerialIdentity();
}

void Mesh::computeCellFaces() {
    const Label nf = nFaces();
    const Label ni = nInternalFaces();
    // counting sort of (cell, face) pairs; visiting faces in increasing order keeps each
    // cell's list increasing
    cellFaceOffsets.assign(static_cast<std::size_t>(nCells) + 1, 0);
    for (Label f = 0; f < nf; ++f) ++cellFaceOffsets[owner[f] + 1];
    for (Label f = 0; f < ni; ++f)
        if (neighbour[f] < nCells) ++cellFaceOffsets[neighbour[f] + 1];
    for (Label c = 0; c < nCells; ++c) cellFaceOffsets[c + 1] += cellFaceOffsets[c];
    cellFaces.assign(static_cast<std::size_t>(cellFaceOffsets[nCells]), 0);
    cellFaceSign.assign(cellFaces.size(), 0);
    std::vector<Label> next(cellFaceOffsets.begin(), cellFaceOffsets.end() - 1);
    for (Label f = 0; f < nf; ++f) {
        const Label ko = next[owner[f]]++;
        cellFaces[ko] = f;
        cellFaceSign[ko] = 1;
        if (f < ni && neighbour[f] < nCells) {
            const Label kn = next[neighbour[f]]++;
            cellFaces[kn] = f;
            cellFaceSign[kn] = -1;
        }
    }
    boundaryFacePatch.assign(static_cast<std::size_t>(nf - ni), -1);
    for (std::size_t p = 0; p < patches.size(); ++p)
        for (Label f = patches[p].start; f < patches[p].start + patches[p].size; ++f)
            boundaryFacePatch[f - ni] = static_cast<Label>(p);
}

double Mesh::totalVolume() const {
    return comm.sum(std::accumulate(V.begin(), V.begin() + nCells, 0.0));
}

void Mesh::setSerialIdentity() {
    globalCell.resize(static_cast<std::size_t>(nCells));
    std::iota(globalCell.begin(), globalCell.end(), std::int64_t{0});
    globalFace.resize(static_cast<std::size_t>(nFaces()));
    std::iota(globalFace.begin(), globalFace.end(), std::int64_t{0});
    faceFlipped.assign(static_cast<std::size_t>(nFaces()), 0);
    nGlobalCells = nCells;
    nGlobalFaces = nFaces();
    nGlobalInternalFaces = nInternalFaces();
}

void Mesh::releaseGeometry() {
    auto release = [](auto& v) { std::decay_t<decltype(v)>().swap(v); };
    for (auto* v : {&Cf, &Sf, &C, &delta, &neighbourShift}) release(*v);
    for (auto* v : {&magSf, &V, &weight}) release(*v);
    for (auto* v : {&cellFaceOffsets, &cellFaces, &boundaryFacePatch}) release(*v);
    for (auto* v : {&globalCell, &globalFace}) release(*v);
    release(cellFaceSign);
    release(faceFlipped);
}

void Mesh::checkTopology() const {
    const Label nf = nFaces();
    if (static_cast<Label>(faceOffsets.size()) != nf + 1)
        throw MeshError("mesh: face list and owner list differ in size");
    const Label np = static_cast<Label>(points.size());
    for (Label p : facePoints)
        if (p < 0 || p >= np)
            throw MeshError("mesh: face refers to point " + std::to_string(p) +
                            " but the mesh has " + std::to_string(np));
    for (Label f = 0; f < nf; ++f) {
        if (faceOffsets[f + 1] - faceOffsets[f] < 3)
            throw MeshError("mesh: face " + std::to_string(f) + " has fewer than 3 points");
        if (owner[f] < 0 || owner[f] >= nCells)
            throw MeshError("mesh: face " + std::to_string(f) + " has owner out of range");
    }
    for (Label f = 0; f < nInternalFaces(); ++f)
        if (neighbour[f] < 0 || neighbour[f] >= nCellsWithGhosts() || neighbour[f] == owner[f])
            throw MeshError("mesh: internal face " + std::to_string(f) + " has a bad neighbour");
    Label next = nInternalFaces();
    for (const auto& p : patches) {
        if (p.size == 0) continue;
        if (p.start != next)
            throw MeshError("mesh: patch '" + p.name + "' does not follow the previous patch");
        next += p.size;
    }
    if (next != nf) throw MeshError("mesh: patches do not cover all boundary faces");
}

} // namespace freerun::mesh

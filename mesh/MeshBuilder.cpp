#include "MeshBuilder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace freerun::mesh {

namespace {
// Local faces of the standard shapes (Gmsh/VTK vertex order).
const std::vector<std::vector<int>> hexFaces{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
const std::vector<std::vector<int>> prismFaces{
    {0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
const std::vector<std::vector<int>> tetFaces{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
const std::vector<std::vector<int>> pyramidFaces{
    {0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

std::size_t shapeVertices(CellShape s) {
    switch (s) {
    case CellShape::tetrahedron:
        return 4;
    case CellShape::pyramid:
        return 5;
    case CellShape::prism:
        return 6;
    case CellShape::hexahedron:
        return 8;
    }
    return 0;
}

Vec3 polygonNormal(const std::vector<Vec3>& pts, std::span<const Label> f, Vec3& centre) {
    centre = Vec3::Zero();
    for (Label p : f) centre += pts[p];
    centre /= static_cast<double>(f.size());
    Vec3 n = Vec3::Zero();
    for (std::size_t i = 0; i < f.size(); ++i)
        n += (pts[f[i]] - centre).cross(pts[f[(i + 1) % f.size()]] - centre);
    return 0.5 * n;
}

std::vector<Label> sortedKey(std::span<const Label> v) {
    std::vector<Label> k(v.begin(), v.end());
    std::sort(k.begin(), k.end());
    return k;
}

// Releases a vector's memory now (clear() keeps the capacity).
template <class T> void release(std::vector<T>& v) {
    std::vector<T>().swap(v);
}
} // namespace

void MeshBuilder::addCellFace(Label cell, std::span<const Label> f, const Vec3& cellAverage,
                              bool orientFromGeometry) {
    Vec3 fc;
    const Vec3 nrm = polygonNormal(points_, f, fc);
    const auto at = static_cast<std::ptrdiff_t>(entryVerts_.size());
    entryVerts_.insert(entryVerts_.end(), f.begin(), f.end());
    if (orientFromGeometry && nrm.dot(fc - cellAverage) < 0)
        std::reverse(entryVerts_.begin() + at, entryVerts_.end());
    entryStart_.push_back(entryVerts_.size());
    faceCell_.push_back(cell);
}

Label MeshBuilder::addPolyhedron(const std::vector<std::vector<Label>>& faces,
                                 bool orientFromGeometry) {
    const Label cell = nCells_++;
    Vec3 cc = Vec3::Zero();
    std::size_t n = 0;
    for (const auto& f : faces)
        for (Label p : f) {
            cc += points_.at(static_cast<std::size_t>(p));
            ++n;
        }
    cc /= static_cast<double>(n);
    for (const auto& f : faces) addCellFace(cell, f, cc, orientFromGeometry);
    return cell;
}

Label MeshBuilder::addCell(CellShape shape, std::span<const Label> v) {
    if (v.size() != shapeVertices(shape))
        throw MeshError("mesh builder: cell with wrong number of vertices");
    const auto& table = shape == CellShape::hexahedron ? hexFaces
                        : shape == CellShape::prism    ? prismFaces
                        : shape == CellShape::pyramid  ? pyramidFaces
                                                       : tetFaces;
    // the vertex average over the faces' vertex lists, as addPolyhedron takes it
    const Label cell = nCells_++;
    Vec3 cc = Vec3::Zero();
    std::size_t n = 0;
    for (const auto& lf : table)
        for (int i : lf) {
            cc += points_.at(static_cast<std::size_t>(v[static_cast<std::size_t>(i)]));
            ++n;
        }
    cc /= static_cast<double>(n);
    std::array<Label, 4> face{};
    for (const auto& lf : table) {
        for (std::size_t i = 0; i < lf.size(); ++i) face[i] = v[static_cast<std::size_t>(lf[i])];
        addCellFace(cell, std::span<const Label>(face.data(), lf.size()), cc, true);
    }
    return cell;
}

int MeshBuilder::declaredPatch(const std::string& name) const {
    for (std::size_t i = 0; i < patchDecl_.size(); ++i)
        if (patchDecl_[i].first == name) return static_cast<int>(i);
    return -1;
}

void MeshBuilder::addPatch(const std::string& name, PatchType type) {
    if (declaredPatch(name) >= 0) throw MeshError("mesh builder: patch '" + name + "' twice");
    patchDecl_.emplace_back(name, type);
}

void MeshBuilder::tagBoundaryFace(const std::string& patch, std::span<const Label> vertices) {
    const int p = declaredPatch(patch);
    if (p < 0) throw MeshError("mesh builder: undeclared patch '" + patch + "'");
    boundaryTag_[sortedKey(vertices)] = p;
}

void MeshBuilder::setDefaultPatch(const std::string& name, PatchType type) {
    defaultPatch_ = declaredPatch(name);
    if (defaultPatch_ < 0) {
        addPatch(name, type);
        defaultPatch_ = static_cast<int>(patchDecl_.size()) - 1;
    }
}

void MeshBuilder::addCyclic(const std::string& a, const std::string& b, const Vec3& sep) {
    if (declaredPatch(a) < 0 || declaredPatch(b) < 0)
        throw MeshError("mesh builder: cyclic pair names an undeclared patch");
    cyclic_.push_back({a, b, sep});
}

void MeshBuilder::addZone(const std::string& name, std::vector<Label> cells) {
    zones_.push_back({name, std::move(cells)});
}

Mesh MeshBuilder::build() {
    entryVerts_.shrink_to_fit(); // before the arrays below, so the slack is not held with them
    entryStart_.shrink_to_fit();
    faceCell_.shrink_to_fit();
    const std::size_t nEntries = faceCell_.size();
    // each entry's vertices sorted: the key that finds the two cells of a face
    std::vector<Label> keyVerts(entryVerts_);
    for (std::size_t e = 0; e < nEntries; ++e)
        std::sort(keyVerts.begin() + static_cast<std::ptrdiff_t>(entryStart_[e]),
                  keyVerts.begin() + static_cast<std::ptrdiff_t>(entryStart_[e + 1]));
    auto key = [&](std::size_t e) {
        return std::span<const Label>(keyVerts.data() + entryStart_[e],
                                      entryStart_[e + 1] - entryStart_[e]);
    };
    auto sameKey = [&](std::size_t a, std::size_t b) {
        const auto ka = key(a), kb = key(b);
        return std::equal(ka.begin(), ka.end(), kb.begin(), kb.end());
    };
    std::vector<std::size_t> order(nEntries);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const auto ka = key(a), kb = key(b);
        if (std::equal(ka.begin(), ka.end(), kb.begin(), kb.end())) return a < b;
        return std::lexicographical_compare(ka.begin(), ka.end(), kb.begin(), kb.end());
    });

    struct IFace {
        std::size_t entry;      // vertices of the owner side
        std::size_t shadow = 0; // of the partner side of a periodic face
        Label own, nei;
        int cyc = -1; // cyclic pair index
        bool ownerOnA = true;
    };
    std::vector<IFace> internal;
    {
        std::size_t pairs = 0;
        for (std::size_t i = 0; i + 1 < nEntries; ++i)
            if (sameKey(order[i], order[i + 1])) ++pairs;
        internal.reserve(pairs);
    }
    std::vector<std::vector<std::size_t>> boundaryOf(patchDecl_.size());

    for (std::size_t i = 0; i < nEntries;) {
        std::size_t j = i + 1;
        while (j < nEntries && sameKey(order[j], order[i])) ++j;
        if (j - i > 2) throw MeshError("mesh builder: a face is shared by more than two cells");
        if (j - i == 2) {
            std::size_t ea = order[i], eb = order[i + 1];
            if (faceCell_[ea] > faceCell_[eb]) std::swap(ea, eb);
            if (faceCell_[ea] == faceCell_[eb])
                throw MeshError("mesh builder: a cell has the same face twice");
            internal.push_back({ea, 0, faceCell_[ea], faceCell_[eb]});
        } else {
            const std::size_t e = order[i];
            const auto k = key(e);
            auto it = boundaryTag_.find(std::vector<Label>(k.begin(), k.end()));
            int p = it != boundaryTag_.end() ? it->second : defaultPatch_;
            if (p < 0) {
                std::string v;
                for (Label q : entry(e)) v += " " + std::to_string(q);
                throw MeshError("mesh builder: boundary face with vertices" + v +
                                " belongs to no patch");
            }
            boundaryOf[static_cast<std::size_t>(p)].push_back(e);
        }
        i = j;
    }
    release(order);
    release(keyVerts);
    boundaryTag_.clear();

    Mesh m;
    m.dimension = dimension_;
    // Merge periodic pairs: match face centres of B against A + separation.
    std::vector<bool> merged(patchDecl_.size(), false);
    auto centreOf = [&](std::size_t e) {
        Vec3 c = Vec3::Zero();
        for (Label p : entry(e)) c += points_[p];
        return Vec3(c / static_cast<double>(entry(e).size()));
    };
    double diag = 0;
    if (!points_.empty()) {
        Vec3 lo = points_[0], hi = points_[0];
        for (const auto& p : points_) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        diag = (hi - lo).norm();
    }
    for (std::size_t c = 0; c < cyclic_.size(); ++c) {
        const int pa = declaredPatch(cyclic_[c].a), pb = declaredPatch(cyclic_[c].b);
        auto& fa = boundaryOf[static_cast<std::size_t>(pa)];
        auto& fb = boundaryOf[static_cast<std::size_t>(pb)];
        if (fa.size() != fb.size())
            throw MeshError("mesh builder: cyclic patches '" + cyclic_[c].a + "' and '" +
                            cyclic_[c].b + "' have different face counts");
        const double q = 1e-7 * diag + 1e-300;
        auto key = [&](const Vec3& x) {
            return std::array<long long, 3>{std::llround(x.x() / q), std::llround(x.y() / q),
                                            std::llround(x.z() / q)};
        };
        struct H {
            std::size_t operator()(const std::array<long long, 3>& k) const {
                return std::hash<long long>()(k[0] * 73856093LL ^ k[1] * 19349663LL ^
                                              k[2] * 83492791LL);
            }
        };
        std::unordered_map<std::array<long long, 3>, std::size_t, H> byCentre;
        for (std::size_t k = 0; k < fb.size(); ++k) byCentre[key(centreOf(fb[k]))] = k;
        std::vector<bool> used(fb.size(), false);
        for (std::size_t e : fa) {
            const auto k0 = key(centreOf(e) + cyclic_[c].sep);
            std::size_t found = fb.size();
            for (long long dx = -1; dx <= 1 && found == fb.size(); ++dx)
                for (long long dy = -1; dy <= 1 && found == fb.size(); ++dy)
                    for (long long dz = -1; dz <= 1 && found == fb.size(); ++dz) {
                        auto it = byCentre.find({k0[0] + dx, k0[1] + dy, k0[2] + dz});
                        if (it != byCentre.end() && !used[it->second]) found = it->second;
                    }
            if (found == fb.size())
                throw MeshError("mesh builder: cyclic patch '" + cyclic_[c].a +
                                "' has a face with no partner on '" + cyclic_[c].b +
                                "' at the given separation");
            used[found] = true;
            const std::size_t eb = fb[found];
            IFace f{e, eb, faceCell_[e], faceCell_[eb], static_cast<int>(c), true};
            if (f.own > f.nei) {
                std::swap(f.own, f.nei);
                std::swap(f.entry, f.shadow);
                f.ownerOnA = false;
            }
            if (f.own == f.nei)
                throw MeshError("mesh builder: cyclic pair couples a cell to itself; the mesh "
                                "needs at least two cells across the period");
            internal.push_back(f);
        }
        fa.clear();
        fb.clear();
        merged[static_cast<std::size_t>(pa)] = merged[static_cast<std::size_t>(pb)] = true;
        m.cyclics.push_back({cyclic_[c].a, cyclic_[c].b, cyclic_[c].sep, {}, {}, {0}, {}});
    }

    std::stable_sort(internal.begin(), internal.end(), [](const IFace& a, const IFace& b) {
        return a.own != b.own ? a.own < b.own : a.nei < b.nei;
    });

    m.points = std::move(points_);
    m.nCells = nCells_;
    // exact sizes: the mesh keeps these arrays for the whole run
    std::size_t nFaces = internal.size(), nFacePoints = 0;
    for (const auto& f : internal) nFacePoints += entry(f.entry).size();
    for (const auto& faces : boundaryOf) {
        nFaces += faces.size();
        for (std::size_t e : faces) nFacePoints += entry(e).size();
    }
    m.facePoints.reserve(nFacePoints);
    m.faceOffsets.reserve(nFaces + 1);
    m.owner.reserve(nFaces);
    m.neighbour.reserve(internal.size());
    auto pushFace = [&](std::span<const Label> v, Label own) {
        m.facePoints.insert(m.facePoints.end(), v.begin(), v.end());
        m.faceOffsets.push_back(static_cast<Label>(m.facePoints.size()));
        m.owner.push_back(own);
    };
    for (const auto& f : internal) {
        const Label id = static_cast<Label>(m.owner.size());
        pushFace(entry(f.entry), f.own);
        m.neighbour.push_back(f.nei);
        if (f.cyc >= 0) {
            auto& cp = m.cyclics[static_cast<std::size_t>(f.cyc)];
            cp.faces.push_back(id);
            cp.ownerOnA.push_back(f.ownerOnA ? 1 : 0);
            const auto sv = entry(f.shadow);
            cp.shadowPoints.insert(cp.shadowPoints.end(), sv.begin(), sv.end());
            cp.shadowOffsets.push_back(static_cast<Label>(cp.shadowPoints.size()));
        }
    }
    release(internal);
    for (std::size_t p = 0; p < patchDecl_.size(); ++p) {
        Patch patch{patchDecl_[p].first, patchDecl_[p].second, m.nFaces(), 0};
        if (merged[p]) patch.type = PatchType::cyclic;
        for (std::size_t e : boundaryOf[p]) pushFace(entry(e), faceCell_[e]);
        patch.size = m.nFaces() - patch.start;
        m.patches.push_back(patch);
    }
    release(boundaryOf);
    release(entryVerts_);
    release(entryStart_);
    release(faceCell_);
    m.zones = std::move(zones_);
    m.checkTopology();
    m.computeGeometry();
    return m;
}

} // namespace freerun::mesh

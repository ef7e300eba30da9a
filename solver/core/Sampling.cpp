#include "Sampling.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace freerun::core {

namespace {
struct Cloud {
    std::vector<Vec3> pts;
    std::vector<Label> id; // cell id, or -(face + 1)
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
    template <class B> bool kdtree_get_bbox(B&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                   Cloud, 3, std::size_t>;
} // namespace

struct PointLocator::Tree {
    Cloud cloud;
    std::unique_ptr<KdTree> index;
};

// The tree is built on the first search: a run that samples nothing (no lines, probes or
// disks) does not hold a copy of every cell centre.
PointLocator::PointLocator(const Mesh& m) : mesh_(&m) {}

void PointLocator::build() const {
    const Mesh& m = *mesh_;
    version_ = m.geometryVersion;
    tree_ = std::make_unique<Tree>();
    auto& c = tree_->cloud;
    for (Label i = 0; i < m.nCells; ++i) {
        c.pts.push_back(m.C[i]);
        c.id.push_back(i);
    }
    for (const auto& p : m.patches) {
        if (p.type == mesh::PatchType::empty) continue;
        for (Label f = p.start; f < p.start + p.size; ++f) {
            c.pts.push_back(m.Cf[f]);
            c.id.push_back(-(f + 1));
        }
    }
    tree_->index = std::make_unique<KdTree>(3, c, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree_->index->buildIndex();
}

PointLocator::~PointLocator() = default;

Label PointLocator::nearest(const Vec3& x) const {
    return find(x).id;
}

PointLocator::Hit PointLocator::find(const Vec3& x) const {
    if (!tree_ || mesh_->geometryVersion != version_) build(); // first search, or the mesh moved
    const auto& cloud = tree_->cloud;
    constexpr std::size_t kMax = 8;
    const std::size_t k = std::min(kMax, cloud.pts.size());
    std::array<std::size_t, kMax> idx{};
    std::array<double, kMax> d2{};
    const std::size_t found = tree_->index->knnSearch(x.data(), k, idx.data(), d2.data());
    const Mesh& m = *mesh_;
    auto key = [&](Label id) {
        return id >= 0 ? m.globalCell[id] : m.nGlobalCells + m.globalFace[-id - 1];
    };
    Hit best{-1, 0.0, 0};
    const double near = d2[0] * (1 + 1e-10);
    for (std::size_t i = 0; i < found; ++i) {
        if (d2[i] > near) break; // sorted by distance
        const Label id = cloud.id[idx[i]];
        if (best.id == -1 && i == 0) best = {id, std::sqrt(d2[0]), key(id)};
        if (key(id) < best.key) best = {id, std::sqrt(d2[0]), key(id)};
    }
    return best;
}

template <class T>
T sampleAt(const PointLocator& loc, const VolField<T>& f,
           const std::vector<typename GradType<T>::type>& grad, const Vec3& x) {
    const Mesh& m = loc.mesh();
    Label k = loc.nearest(x);
    if (k < 0) {
        // A point on the face reads the boundary value; one inside the cell, merely closer
        // to the face centre than to any cell centre, is reconstructed from the face's
        // cell (returning the face value there was an O(h) error next to every wall).
        const Label bf = -k - 1;
        const Vec3 n = m.Sf[bf] / m.magSf[bf];
        const double dn = std::abs(n.dot(m.delta[bf]));
        if (std::abs(n.dot(x - m.Cf[bf])) <= 1e-9 * dn) return f.bface(bf);
        k = m.owner[bf];
    }
    return f.cells[k] + dotGrad(Vec3(x - m.C[k]), grad[k]);
}

template double sampleAt(const PointLocator&, const VolField<double>&, const std::vector<Vec3>&,
                         const Vec3&);
template Vec3 sampleAt(const PointLocator&, const VolField<Vec3>&,
                       const std::vector<Eigen::Matrix3d>&, const Vec3&);

std::vector<Vec3> linePoints(const Vec3& a, const Vec3& b, int n) {
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) pts.push_back(a + (b - a) * (n > 1 ? double(i) / (n - 1) : 0.0));
    return pts;
}

} // namespace freerun::core

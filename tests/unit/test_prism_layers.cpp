// Prism layers grown from a closed triangulated wall (mesh/generators/PrismLayers): the
// shells oriented out of their solids whatever the triangles' order, the first layer's
// height and the geometric growth where the wall is flat, the stretch at edges, every prism
// valid, the stack thinned where the wall is too small for it (docs/propellers.md, "Prism
// layers").
#include "../TestFiles.hpp"
#include "mesh/generators/PrismLayers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace freerun::mesh;

namespace {

/// A box [0, a] x [0, b] x [0, c], each face split into n x n squares of two triangles;
/// every other triangle reversed, so the orientation has to be found.
WallTriangles box(double a, double b, double c, int n) {
    WallTriangles w;
    std::map<std::array<long, 3>, Label> index;
    auto point = [&](double x, double y, double z) {
        const std::array<long, 3> key{std::lround(x * 1e9), std::lround(y * 1e9),
                                      std::lround(z * 1e9)};
        const auto it = index.find(key);
        if (it != index.end()) return it->second;
        w.points.emplace_back(x, y, z);
        return index[key] = static_cast<Label>(w.points.size() - 1);
    };
    const Vec3 size(a, b, c);
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            auto at = [&](int i, int j) {
                Vec3 p;
                p[axis] = side * size[axis];
                p[u] = size[u] * i / n;
                p[v] = size[v] * j / n;
                return point(p.x(), p.y(), p.z());
            };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const Label p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1),
                                p01 = at(i, j + 1);
                    w.triangles.push_back({p00, p10, p11});
                    w.triangles.push_back({p00, p01, p11}); // reversed against the first
                }
        }
    return w;
}

Vec3 centroid(const WallTriangles& w, const std::array<Label, 3>& t) {
    return (w.points[t[0]] + w.points[t[1]] + w.points[t[2]]) / 3.0;
}

} // namespace

TEST(PrismLayers, ShellsPointOutOfTheirSolids) {
    WallTriangles w = box(1, 2, 3, 4);
    // a second box inside nothing: beside the first
    WallTriangles other = box(0.5, 0.5, 0.5, 2);
    const Label offset = static_cast<Label>(w.points.size());
    for (Vec3 p : other.points) w.points.push_back(p + Vec3(5, 0, 0));
    for (auto t : other.triangles)
        w.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    orientOutOfSolids(w);
    for (const auto& t : w.triangles) {
        const Vec3 n = (w.points[t[1]] - w.points[t[0]]).cross(w.points[t[2]] - w.points[t[0]]);
        const Vec3 centre = t[0] < offset ? Vec3(0.5, 1, 1.5) : Vec3(5.25, 0.25, 0.25);
        EXPECT_GT(n.dot(centroid(w, t) - centre), 0);
    }
    // an open wall is refused
    WallTriangles open = box(1, 1, 1, 2);
    open.triangles.pop_back();
    EXPECT_NE(freerun::testing::errorText<MeshError>([&] {
                  orientOutOfSolids(open);
              }).find("belongs to 1 triangles, expected 2"),
              std::string::npos);
}

TEST(PrismLayers, HeightsGrowFromTheWallAndEdgesStretch) {
    WallTriangles w = box(1, 1, 1, 8);
    orientOutOfSolids(w);
    const LayerSpec spec{5, 1e-3, 1.3};
    const GrownLayers g = growLayers(w, spec);
    const double H = 1e-3 * (std::pow(1.3, 5) - 1) / 0.3;
    EXPECT_NEAR(layersThickness(spec), H, 1e-15);
    EXPECT_EQ(g.count, 5);
    EXPECT_GT(g.minPrismVolume, 0);
    // thinned only at corners whose triangles' angles lean the normal off the diagonal (to
    // n . n_f < 0.5; measured: 6 corners, to 0.93 of the stack)
    EXPECT_LE(g.thinned, 8);
    for (std::size_t i = 0; i < w.points.size(); ++i) {
        const Vec3& p = w.points[i];
        const bool corner = (p.array() * (1 - p.array())).abs().maxCoeff() < 1e-12;
        if (g.thickness[i] < H * (1 - 1e-12)) {
            EXPECT_TRUE(corner) << p.transpose();
            EXPECT_GT(g.thickness[i], 0.9 * H);
        }
    }
    const std::size_t n = w.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = w.points[i];
        // a point inside the face x = 1 (not on an edge): the layers' heights off the face
        // exact (the normal leans towards the edges' where smoothing moved it, and the
        // height along it is stretched to keep them)
        if (std::abs(p.x() - 1) < 1e-12 && p.y() > 0.01 && p.y() < 0.99 && p.z() > 0.01 &&
            p.z() < 0.99) {
            double h = 1e-3, top = 0;
            for (int k = 1; k <= 5; ++k) {
                top += h;
                const Vec3& q = g.points[(k - 1) * n + i];
                EXPECT_NEAR(q.x() - 1, top, 1e-12);
                h *= 1.3;
            }
            // the middle of the face: straight out
            if (std::abs(p.y() - 0.5) < 1e-12 && std::abs(p.z() - 0.5) < 1e-12) {
                // (the diagonal split leans it by 1.6e-4 of the stack)
                EXPECT_NEAR((g.points[4 * n + i] - p - Vec3(H, 0, 0)).norm(), 0, 1e-3 * H);
            }
        }
        // a corner: along the diagonal, stretched so each face's layer keeps its thickness
        // (1 / (n . n_f) = sqrt 3, capped at 2)
        if ((p - Vec3(1, 1, 1)).norm() < 1e-12) {
            const Vec3 q = g.points[4 * n + i];
            EXPECT_NEAR(q.x() - 1, H, 1e-12);
            EXPECT_NEAR(q.y() - 1, H, 1e-12);
            EXPECT_NEAR(q.z() - 1, H, 1e-12);
        }
    }
}

TEST(PrismLayers, StackIsThinnedOnASmallWall) {
    WallTriangles w = box(0.01, 0.01, 0.01, 2); // edges of 5 mm
    orientOutOfSolids(w);
    const GrownLayers g = growLayers(w, LayerSpec{5, 1e-3, 1.3}); // a 9 mm stack
    EXPECT_EQ(g.thinned, static_cast<int>(w.points.size()));
    for (double t : g.thickness) EXPECT_LE(t, 0.5 * 0.005 + 1e-15);
    EXPECT_GT(g.minPrismVolume, 0);
}

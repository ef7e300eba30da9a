#include "PrismLayers.hpp"

#include "MessageText.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <string>

namespace freerun::mesh {

namespace {

[[noreturn]] void fail(const std::string& what) {
    throw MeshError("prism layers: " + what);
}

using Edge = std::pair<Label, Label>;

Edge undirected(Label a, Label b) {
    return a < b ? Edge{a, b} : Edge{b, a};
}

Vec3 normalOf(const WallTriangles& w, const std::array<Label, 3>& t) {
    const Vec3 &a = w.points[t[0]], &b = w.points[t[1]], &c = w.points[t[2]];
    return (b - a).cross(c - a);
}

double tetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return (b - a).cross(c - a).dot(d - a) / 6.0;
}

/// The smallest volume of the tetrahedra that check a prism (bottom a b c, normal towards the
/// top a' b' c'): its split into three, and each end triangle with each vertex of the other.
double prismCheck(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& A, const Vec3& B,
                  const Vec3& C) {
    double v = std::min({tetVolume(a, b, c, C), tetVolume(a, b, C, B), tetVolume(a, B, C, A)});
    for (const Vec3* top : {&A, &B, &C}) v = std::min(v, tetVolume(a, b, c, *top));
    for (const Vec3* bottom : {&a, &b, &c}) v = std::min(v, -tetVolume(A, B, C, *bottom));
    return v;
}

} // namespace

double layersThickness(const LayerSpec& s) {
    if (s.count <= 0) return 0;
    if (std::abs(s.growth - 1) < 1e-12) return s.firstHeight * s.count;
    return s.firstHeight * (std::pow(s.growth, s.count) - 1) / (s.growth - 1);
}

void validate(const LayerSpec& s) {
    if (!(s.count >= 1 && s.count <= 50))
        fail("count " + std::to_string(s.count) + ", expected 1 to 50 layers");
    if (!(std::isfinite(s.firstHeight) && s.firstHeight > 0))
        fail("first height " + numberText(s.firstHeight) + " m, expected a positive length");
    if (!(std::isfinite(s.growth) && s.growth >= 1 && s.growth <= 3))
        fail("growth ratio " + numberText(s.growth) + ", expected 1 to 3");
}

void orientOutOfSolids(WallTriangles& w) {
    const std::size_t nt = w.triangles.size();
    std::map<Edge, std::vector<std::size_t>> edges;
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k)
            edges[undirected(w.triangles[t][k], w.triangles[t][(k + 1) % 3])].push_back(t);
    for (const auto& [e, ts] : edges)
        if (ts.size() != 2)
            fail("wall edge between points " + std::to_string(e.first) + " and " +
                 std::to_string(e.second) + " belongs to " + std::to_string(ts.size()) +
                 " triangles, expected 2 (a closed wall)");
    // does triangle t run from a to b?
    auto runs = [&](std::size_t t, Label a, Label b) {
        const auto& v = w.triangles[t];
        for (int k = 0; k < 3; ++k)
            if (v[k] == a && v[(k + 1) % 3] == b) return true;
        return false;
    };
    std::vector<int> shell(nt, -1);
    int shells = 0;
    for (std::size_t seed = 0; seed < nt; ++seed) {
        if (shell[seed] >= 0) continue;
        std::vector<std::size_t> members{seed};
        std::queue<std::size_t> todo;
        todo.push(seed);
        shell[seed] = shells;
        while (!todo.empty()) {
            const std::size_t t = todo.front();
            todo.pop();
            for (int k = 0; k < 3; ++k) {
                const Label a = w.triangles[t][k], b = w.triangles[t][(k + 1) % 3];
                const auto& pair = edges[undirected(a, b)];
                const std::size_t u = pair[0] == t ? pair[1] : pair[0];
                if (shell[u] >= 0) continue;
                // consistent: u runs the shared edge from b to a
                if (runs(u, a, b)) std::swap(w.triangles[u][1], w.triangles[u][2]);
                shell[u] = shells;
                members.push_back(u);
                todo.push(u);
            }
        }
        // the signed volume (divergence theorem, about the shell's first point)
        const Vec3 o = w.points[w.triangles[seed][0]];
        double volume = 0;
        for (std::size_t t : members) {
            const auto& v = w.triangles[t];
            volume += tetVolume(o, w.points[v[0]], w.points[v[1]], w.points[v[2]]);
        }
        if (volume < 0)
            for (std::size_t t : members) std::swap(w.triangles[t][1], w.triangles[t][2]);
        ++shells;
    }
}

GrownLayers growLayers(const WallTriangles& w, const LayerSpec& spec) {
    validate(spec);
    const std::size_t np = w.points.size();
    // point normals: the triangles' unit normals weighted by their angles at the point
    std::vector<Vec3> normal(np, Vec3::Zero());
    std::vector<double> shortest(np, 1e300);
    std::vector<std::vector<std::size_t>> around(np);
    std::vector<Vec3> unit(w.triangles.size());
    for (std::size_t t = 0; t < w.triangles.size(); ++t) {
        const auto& v = w.triangles[t];
        unit[t] = normalOf(w, v).normalized();
        for (int k = 0; k < 3; ++k) {
            const Vec3 &p = w.points[v[k]], &q = w.points[v[(k + 1) % 3]],
                       &r = w.points[v[(k + 2) % 3]];
            const double angle =
                std::acos(std::clamp((q - p).normalized().dot((r - p).normalized()), -1.0, 1.0));
            normal[v[k]] += angle * unit[t];
            shortest[v[k]] = std::min({shortest[v[k]], (q - p).norm(), (r - p).norm()});
            around[v[k]].push_back(t);
        }
    }
    // the least n . n_f over the faces round point i, and the face that gives it
    auto leastOf = [&](std::size_t i, const Vec3& n, std::size_t& worst) {
        double least = 2;
        for (std::size_t t : around[i])
            if (n.dot(unit[t]) < least) least = n.dot(unit[t]), worst = t;
        return least;
    };
    for (std::size_t i = 0; i < np; ++i) {
        const double len = normal[i].norm();
        if (!(len > 0)) fail("a wall point has no normal (its triangles cancel)");
        normal[i] /= len;
        // at a sharp edge (a closed trailing edge: a wedge of a few degrees) the mean may
        // lean out of a face's half space; move it towards the faces it leans from until
        // it sees all of them (the best is the wedge's bisector, n . n_f = sin(angle / 2))
        std::size_t worst = 0;
        double least = leastOf(i, normal[i], worst);
        // start from the best of the faces' normals and their pairs' bisectors
        if (least < 0.1)
            for (std::size_t a : around[i])
                for (std::size_t b : around[i]) {
                    const Vec3 c = unit[a] + unit[b];
                    if (!(c.norm() > 1e-9)) continue;
                    std::size_t wc = 0;
                    const double lc = leastOf(i, c.normalized(), wc);
                    if (lc > least) normal[i] = c.normalized(), least = lc, worst = wc;
                }
        double step = 0.05;
        for (int it = 0; it < 400 && least < 0.1 && step > 1e-6; ++it) {
            const Vec3 moved = (normal[i] + step * unit[worst]).normalized();
            std::size_t w2 = 0;
            const double l2 = leastOf(i, moved, w2);
            if (l2 > least)
                normal[i] = moved, least = l2, worst = w2;
            else
                step *= 0.5; // overshot towards that face: smaller steps
        }
        if (!(least > 0))
            fail("a wall point at (" + numberText(w.points[i].x()) + ", " +
                 numberText(w.points[i].y()) + ", " + numberText(w.points[i].z()) +
                 ") m sees no direction out of all its faces (a sharp edge faceted too coarsely: "
                 "more points along it)");
    }
    // smoothed towards the neighbours' normals, so neighbouring stacks do not twist the
    // prisms between them (where the wall turns sharply), as long as each point still sees
    // its faces nearly as well (n . n_f at least 0.9 of what it was, or 0.5)
    std::vector<std::vector<Label>> neighbours(np);
    for (const auto& v : w.triangles)
        for (int k = 0; k < 3; ++k) neighbours[v[k]].push_back(v[(k + 1) % 3]);
    for (int pass = 0; pass < 10; ++pass) {
        std::vector<Vec3> next = normal;
        for (std::size_t i = 0; i < np; ++i) {
            Vec3 mean = Vec3::Zero();
            for (Label j : neighbours[i]) mean += normal[j];
            const Vec3 candidate = (normal[i] + mean.normalized()).normalized();
            std::size_t worst = 0;
            const double now = leastOf(i, normal[i], worst);
            if (leastOf(i, candidate, worst) >= std::min(0.9 * now, 0.5)) next[i] = candidate;
        }
        normal = next;
    }
    const double full = layersThickness(spec);
    std::vector<double> stretch(np, 1.0), thickness(np, full);
    for (std::size_t i = 0; i < np; ++i) {
        std::size_t worst = 0;
        const double least = leastOf(i, normal[i], worst);
        // so each face keeps its layer's thickness at an edge, up to twice the height
        stretch[i] = least > 0.5 ? 1 / least : 2.0;
        // where the wall turns sharply (least < 0.5: faces more than 60 deg off the mean)
        // one normal shears the prisms; their stack thins in proportion, as layers stop at
        // sharp features in other meshers
        thickness[i] = std::min(full, 0.5 * shortest[i]) * std::clamp(least / 0.5, 0.25, 1.0);
    }
    // the stack's top may tilt by at most atan(0.3) against the wall between points
    for (int pass = 0; pass < 50; ++pass) {
        bool changed = false;
        for (const auto& v : w.triangles)
            for (int k = 0; k < 3; ++k) {
                const Label a = v[k], b = v[(k + 1) % 3];
                const double d = 0.3 * (w.points[a] - w.points[b]).norm();
                for (auto [p, q] : {std::pair{a, b}, std::pair{b, a}})
                    if (thickness[q] > thickness[p] + d) {
                        thickness[q] = thickness[p] + d;
                        changed = true;
                    }
            }
        if (!changed) break;
    }
    // the layers' heights as fractions of the stack
    std::vector<double> level(static_cast<std::size_t>(spec.count) + 1, 0.0);
    for (int k = 1; k <= spec.count; ++k)
        level[k] = level[k - 1] + spec.firstHeight * std::pow(spec.growth, k - 1) / full;
    GrownLayers g;
    g.count = spec.count;
    g.points.resize(np * static_cast<std::size_t>(spec.count));
    auto place = [&] {
        for (int k = 1; k <= spec.count; ++k)
            for (std::size_t i = 0; i < np; ++i)
                g.points[(k - 1) * np + i] =
                    w.points[i] + level[k] * thickness[i] * stretch[i] * normal[i];
    };
    auto at = [&](Label i, int k) -> const Vec3& {
        return k == 0 ? w.points[i] : g.points[(k - 1) * np + i];
    };
    for (int pass = 0;; ++pass) {
        place();
        std::vector<char> bad(np, 0);
        std::size_t nBad = 0;
        g.minPrismVolume = 1e300;
        for (const auto& v : w.triangles)
            for (int k = 0; k < spec.count; ++k) {
                const double vol = prismCheck(at(v[0], k), at(v[1], k), at(v[2], k),
                                              at(v[0], k + 1), at(v[1], k + 1), at(v[2], k + 1));
                g.minPrismVolume = std::min(g.minPrismVolume, vol);
                if (!(vol > 0)) {
                    for (Label p : v) bad[p] = 1;
                    ++nBad;
                }
            }
        if (nBad == 0) break;
        if (pass == 30)
            fail(std::to_string(nBad) + " prisms still inverted after thinning the layers " +
                 "30 times");
        // halve the stack where a prism failed and ease its neighbours towards it
        for (std::size_t i = 0; i < np; ++i)
            if (bad[i]) thickness[i] *= 0.5;
        std::vector<double> eased = thickness;
        for (std::size_t t = 0; t < w.triangles.size(); ++t)
            for (Label a : w.triangles[t])
                for (Label b : w.triangles[t])
                    if (bad[a] && !bad[b]) eased[b] = std::min(eased[b], 2 * thickness[a]);
        thickness = eased;
    }
    g.thickness = thickness;
    for (std::size_t i = 0; i < np; ++i)
        if (thickness[i] < full * (1 - 1e-12)) ++g.thinned;
    return g;
}

} // namespace freerun::mesh

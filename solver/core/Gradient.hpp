#pragma once
// Cell gradients: Gauss (linear face interpolation) and weighted least squares (weights
// 1/|d|^2, first-order exact on any mesh, so the solution stays second order on skewed and
// distorted cells), optionally limited (Barth & Jespersen 1989; Venkatakrishnan 1995).

#include "Field.hpp"

#include <array>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace freerun::core {

/// leastSquares: unweighted (Barth 1991); leastSquaresWeighted: weights 1/|d|^2.
enum class GradientMethod { gauss, leastSquares, leastSquaresWeighted };
enum class GradientLimiter { none, barthJespersen, venkatakrishnan };

GradientMethod gradientMethodFromString(const std::string& s);
GradientLimiter gradientLimiterFromString(const std::string& s);

/// Cell gradients of a field of T, owned and ghost cells.
template <class T> using CellGradients = std::vector<typename GradType<T>::type>;

/// Precomputed geometry of a gradient scheme (least-squares inverse matrices), built once
/// per mesh motion: rebuilt on first use after Mesh::geometryVersion changed.
class GradientScheme {
public:
    GradientScheme(const Mesh& m, GradientMethod method,
                   GradientLimiter limiter = GradientLimiter::none);
    template <class T> CellGradients<T> operator()(const VolField<T>& f) const;
    const Mesh& mesh() const { return *mesh_; }
    /// Whether o gives the same gradients, bit for bit: the same mesh, method and limiter.
    bool sameAs(const GradientScheme& o) const {
        return mesh_ == o.mesh_ && method_ == o.method_ && limiter_ == o.limiter_;
    }

    /// {a(f), b(f)}, bit for bit, for two schemes on the same mesh. Two least-squares
    /// schemes of different methods share one pass over the faces: each face difference is
    /// read once and enters both fits, each summed in the order it has alone. The same
    /// scheme twice is evaluated once; Gauss with another method, in turn.
    template <class T>
    friend std::pair<CellGradients<T>, CellGradients<T>>
    gradients(const GradientScheme& a, const GradientScheme& b, const VolField<T>& f);

private:
    const Mesh* mesh_;
    GradientMethod method_;
    GradientLimiter limiter_;
    /// Least squares: each cell's inverse normal matrix, which is symmetric to the bit (the
    /// matrix is a sum of d d^T, and Eigen's cofactors of a symmetric 3x3 pair up exactly),
    /// so its upper triangle xx, xy, xz, yy, yz, zz is kept: 48 B a cell instead of 72.
    mutable std::vector<std::array<double, 6>> lsInverse_;
    mutable Vec3 emptyNormal_ = Vec3::Zero(); ///< 2D: the direction without gradient
    mutable std::uint64_t version_ = 0;       ///< Mesh::geometryVersion built at
    void build() const;
    /// The unlimited least-squares fits of N schemes on one mesh, from one pass over the
    /// faces, into g[i] (owned cells).
    template <class T, std::size_t N>
    static void leastSquares(const std::array<const GradientScheme*, N>& schemes,
                             const VolField<T>& f, const std::array<CellGradients<T>*, N>& g);
    /// Limiting, then the halo exchange: what every gradient ends with.
    template <class T> void finish(const VolField<T>& f, CellGradients<T>& g) const;
    template <class T> void limit(const VolField<T>& f, CellGradients<T>& g) const;
};

template <class T>
std::pair<CellGradients<T>, CellGradients<T>>
gradients(const GradientScheme& a, const GradientScheme& b, const VolField<T>& f);

/// A field's values (cells with ghosts, boundary faces) and its mesh's geometry at one
/// moment: whether a gradient taken then still holds. Fields are public arrays with many
/// writers (solvers, boundary updates, restarts, recovery from divergence), so comparing
/// the values, one read of them, is safer than tracking every write, and costs a fraction
/// of the gradient, which reads them and the geometry several times over.
template <class T> class FieldSnapshot {
public:
    void take(const VolField<T>& f) {
        cells_ = f.cells;
        boundary_ = f.boundary;
        geometry_ = f.mesh().geometryVersion;
        taken_ = true;
    }
    void clear() { // and free the copies
        taken_ = false;
        cells_ = std::vector<T>();
        boundary_ = std::vector<T>();
    }
    /// Collective: whether, on every rank, f has the values taken, bit for bit, and the mesh
    /// has not moved since.
    bool matches(const VolField<T>& f) const {
        auto same = [](const std::vector<T>& a, const std::vector<T>& b) {
            return a.size() == b.size() &&
                   (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
        };
        const bool mine = taken_ && geometry_ == f.mesh().geometryVersion &&
                          same(cells_, f.cells) && same(boundary_, f.boundary);
        return !f.mesh().comm.any(!mine);
    }

private:
    std::vector<T> cells_, boundary_;
    std::uint64_t geometry_ = 0;
    bool taken_ = false;
};

/// Unit normal of the mesh's empty direction (zero for 3D meshes).
Vec3 emptyDirection(const Mesh& m);

/// Per owned cell: how far the unweighted least-squares fit reaches beyond its stencil. The
/// fit's leading error is T H with T = G^-1 sum_f d_f (d_f . H d_f) / 2 for a Hessian H
/// (G = sum_f d_f d_f^T, boundary faces included); the value is the largest |T H| for
/// |H|_F = 1 over the cell's largest neighbour distance. A one-sided difference scores 0.5.
/// Large values come from thin cells on curved walls: the distant tangential neighbours lie
/// off the cell's plane by about d_t^2 / (2 R) and, weighted by |d|^2, outweigh the close
/// wall-normal ones, so the normal gradient comes from tangential second differences and is
/// wrong by O(1) (docs/verification.md, "Hull meshes").
std::vector<double> leastSquaresExtrapolation(const Mesh& m);

/// True on every rank when some cell's leastSquaresExtrapolation exceeds 1.5 (three times a
/// one-sided difference): a mesh with curved wall layers, on which the unweighted
/// least-squares pressure gradient makes the pressure-velocity coupling diverge and the
/// 1/|d|^2-weighted gradient amplifies face reconstructions (the `auto` schemes, CaseSetup).
/// Measured: every hull mesh 2.1-5.4 (thousands of cells above 1.5); isotropic, randomly
/// distorted and flat stretched meshes at most 0.6, OpenFOAM's graded pitzDaily blocks 1.2.
bool leastSquaresExtrapolates(const Mesh& m);

} // namespace freerun::core

#pragma once
// Cell gradients: Gauss (linear face interpolation) and weighted least squares (weights
// 1/|d|^2, first-order exact on any mesh, so the solution stays second order on skewed and
// distorted cells), optionally limited (Barth & Jespersen 1989; Venkatakrishnan 1995).

#include "Field.hpp"

#include <array>
#include <string>
#include <vector>

namespace freerun::core {

/// leastSquares: unweighted (Barth 1991); leastSquaresWeighted: weights 1/|d|^2.
enum class GradientMethod { gauss, leastSquares, leastSquaresWeighted };
enum class GradientLimiter { none, barthJespersen, venkatakrishnan };

GradientMethod gradientMethodFromString(const std::string& s);
GradientLimiter gradientLimiterFromString(const std::string& s);

/// Precomputed geometry of a gradient scheme (least-squares inverse matrices), built once
/// per mesh motion: rebuilt on first use after Mesh::geometryVersion changed.
class GradientScheme {
public:
    GradientScheme(const Mesh& m, GradientMethod method,
                   GradientLimiter limiter = GradientLimiter::none);
    template <class T>
    std::vector<typename GradType<T>::type> operator()(const VolField<T>& f) const;
    const Mesh& mesh() const { return *mesh_; }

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
    template <class T>
    void limit(const VolField<T>& f, std::vector<typename GradType<T>::type>& g) const;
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

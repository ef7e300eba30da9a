#pragma once
// Cell gradients: Gauss (linear face interpolation) and weighted least squares (weights
// 1/|d|^2, first-order exact on any mesh, so the solution stays second order on skewed and
// distorted cells), optionally limited (Barth & Jespersen 1989; Venkatakrishnan 1995).

#include "Field.hpp"

#include <string>
#include <vector>

namespace freerun::core {

/// leastSquares: unweighted (Barth 1991); leastSquaresWeighted: weights 1/|d|^2.
enum class GradientMethod { gauss, leastSquares, leastSquaresWeighted };
enum class GradientLimiter { none, barthJespersen, venkatakrishnan };

GradientMethod gradientMethodFromString(const std::string& s);
GradientLimiter gradientLimiterFromString(const std::string& s);

/// Precomputed geometry of a gradient scheme (least-squares inverse matrices), built once
/// per mesh motion.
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
    std::vector<Eigen::Matrix3d> lsInverse_;
    Vec3 emptyNormal_ = Vec3::Zero(); ///< 2D: the direction without gradient
    template <class T>
    void limit(const VolField<T>& f, std::vector<typename GradType<T>::type>& g) const;
};

/// Unit normal of the mesh's empty direction (zero for 3D meshes).
Vec3 emptyDirection(const Mesh& m);

} // namespace freerun::core

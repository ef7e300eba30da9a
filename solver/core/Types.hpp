#pragma once
// Value-type helpers shared by scalar and vector fields: fields hold `double` or
// `Eigen::Vector3d`, and the operators are written once for both.

#include "mesh/Mesh.hpp"

namespace freerun::core {

using mesh::Label;
using mesh::Mesh;
using mesh::Vec3;

template <class T> inline T zero();
template <> inline double zero<double>() {
    return 0.0;
}
template <> inline Vec3 zero<Vec3>() {
    return Vec3::Zero();
}

/// Number of components and component access, so solvers can loop component-wise.
template <class T> struct Components;
template <> struct Components<double> {
    static constexpr int n = 1;
    static double& get(double& v, int) { return v; }
    static double get(const double& v, int) { return v; }
};
template <> struct Components<Vec3> {
    static constexpr int n = 3;
    static double& get(Vec3& v, int i) { return v[i]; }
    static double get(const Vec3& v, int i) { return v[i]; }
};

/// Component-wise product (a coefficient times a value).
inline double cmul(double a, double b) {
    return a * b;
}
inline Vec3 cmul(const Vec3& a, const Vec3& b) {
    return a.cwiseProduct(b);
}

/// Gradient type of a value type.
template <class T> struct GradType;
template <> struct GradType<double> { using type = Vec3; };
template <> struct GradType<Vec3> { using type = Eigen::Matrix3d; }; // G(i,j) = d u_j / d x_i

/// (d . grad) phi for a gradient of either rank.
inline double dotGrad(const Vec3& d, const Vec3& g) {
    return d.dot(g);
}
inline Vec3 dotGrad(const Vec3& d, const Eigen::Matrix3d& g) {
    return g.transpose() * d;
}

inline double magnitude(double v) {
    return std::abs(v);
}
inline double magnitude(const Vec3& v) {
    return v.norm();
}

} // namespace freerun::core

#pragma once
// Finite-volume operators. `fvm::` returns an FvMatrix (implicit), `fvc::` returns fields
// (explicit). An FvMatrix M stands for the operator value M(x) = A x - source, so that
// equations compose as in the mathematics:
//     auto UEqn = fvm::ddt(...) + fvm::div(phi, U, conv) - fvm::laplacian(nu, U, grad);
// and "UEqn == s" means A x = source + V s.

#include "Field.hpp"
#include "Gradient.hpp"
#include "LduMatrix.hpp"
#include "TimeStep.hpp"

#include <string>
#include <vector>

namespace freerun::core {

enum class ConvectionScheme { upwind, linear, linearUpwind, limitedLinear, vanLeer };
ConvectionScheme convectionSchemeFromString(const std::string& s);

// `a` is returned by name, so it is moved out; `return a += b` would copy the whole matrix
template <class T> FvMatrix<T> operator+(FvMatrix<T> a, const FvMatrix<T>& b) {
    a += b;
    return a;
}
template <class T> FvMatrix<T> operator-(FvMatrix<T> a, const FvMatrix<T>& b) {
    a -= b;
    return a;
}

namespace fvc {
/// Face flux U_f . Sf on every face (linear interpolation inside, boundary values outside).
std::vector<double> flux(const VectorField& U);
/// Sum of outgoing face fluxes per cell (the integral of the divergence, not divided by V).
std::vector<double> div(const Mesh& m, const std::vector<double>& phi);
/// Linear interpolation to internal faces; boundary faces take the boundary value.
template <class T> std::vector<T> interpolate(const VolField<T>& f);
std::vector<double> interpolate(const Mesh& m, const std::vector<double>& cells,
                                const std::vector<double>& boundary);
} // namespace fvc

namespace fvm {
/// Backward differences (TimeStep::coefficients). `old` is x^n, `oldOld` x^{n-1} (ignored
/// by BDF1 and on the first step, which falls back to BDF1).
template <class T>
FvMatrix<T> ddt(const VolField<T>& x, const std::vector<T>& old, const std::vector<T>& oldOld,
                const TimeStep& ts);

/// Convection div(phi x): upwind implicit, the chosen scheme by deferred correction.
/// `grad` is the gradient of x (needed by linear-upwind and the TVD schemes).
template <class T>
FvMatrix<T> div(const std::vector<double>& phi, const VolField<T>& x, ConvectionScheme scheme,
                const std::vector<typename GradType<T>::type>& grad);

/// Diffusion laplacian(gamma, x) with over-relaxed non-orthogonal correction (Jasak 1996)
/// from `grad` (pass an empty vector to switch the correction off). gammaFace is given on
/// every face.
template <class T>
FvMatrix<T> laplacian(const std::vector<double>& gammaFace, const VolField<T>& x,
                      const std::vector<typename GradType<T>::type>& grad);
} // namespace fvm

/// The face fluxes gamma grad(x).Sf consistent with fvm::laplacian(gammaFace, x, grad).
std::vector<double> laplacianFlux(const std::vector<double>& gammaFace, const ScalarField& x,
                                  const std::vector<Vec3>& grad);

} // namespace freerun::core

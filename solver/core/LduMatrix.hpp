#pragma once
// The face-based LDU matrix (docs/architecture.md): a diagonal per cell, an upper and a lower
// coefficient per internal face (upper couples owner row to neighbour column), and a
// source. Built by face loops; no per-cell objects. Vector equations share one set of
// coefficients and carry a component-wise extra diagonal from boundary conditions such as
// symmetry, whose implicit part differs per component.

#include "Types.hpp"

#include <vector>

namespace freerun::core {

class LduMatrix {
    const Mesh* mesh_;

public:
    explicit LduMatrix(const Mesh& m)
        : mesh_(&m), diag(static_cast<std::size_t>(m.nCells), 0.0),
          upper(static_cast<std::size_t>(m.nInternalFaces()), 0.0),
          lower(static_cast<std::size_t>(m.nInternalFaces()), 0.0) {}

    const Mesh& mesh() const { return *mesh_; }
    std::vector<double> diag, upper, lower;

    bool symmetric() const { return upper == lower; }
    /// y = A x
    void multiply(const std::vector<double>& x, std::vector<double>& y) const;
    /// y = (D + A - diag(A)) x for values of type T (double or Vec3) with their own diagonal
    /// D per cell (per component for Vec3): the components of a vector equation share the
    /// face coefficients and differ in the boundary part of the diagonal. x holds owned and
    /// ghost cells, y the owned ones.
    template <class T>
    void multiply(const std::vector<T>& D, const std::vector<T>& x, std::vector<T>& y) const;
    /// y = (A - D) x : the off-diagonal product (sum over neighbours a_N x_N)
    void offDiagMultiply(const std::vector<double>& x, std::vector<double>& y) const;
    /// Sum of |off-diagonal| coefficients of each row.
    std::vector<double> sumMagOffDiag() const;
    /// Sum of off-diagonal coefficients of each row (H1 of SIMPLEC).
    std::vector<double> sumOffDiag() const;
};

/// A finite-volume equation for a field of value type T: the shared matrix, a per-cell
/// component-wise diagonal from boundary conditions and a source, so that
/// (diag + bDiag) x_P + sum a_N x_N = source.
template <class T> class FvMatrix {
public:
    explicit FvMatrix(const Mesh& m)
        : A(m), bDiag(static_cast<std::size_t>(m.nCells), zero<T>()),
          source(static_cast<std::size_t>(m.nCells), zero<T>()) {}
    LduMatrix A;
    std::vector<T> bDiag;
    std::vector<T> source;

    FvMatrix& operator+=(const FvMatrix& o);
    FvMatrix& operator-=(const FvMatrix& o);
    FvMatrix& operator*=(double s);
    /// Adds sources: source += V * s (s per cell), i.e. "== s" on the right-hand side.
    void addVolumeSource(const std::vector<T>& s);

    /// Implicit under-relaxation (Patankar): diag/alpha, source += (1-alpha)/alpha diag x.
    /// The diagonal is first made at least the sum of |off-diagonals| (diagonal dominance).
    void relax(double alpha, const std::vector<T>& x);

    /// Central coefficient per cell: diag plus the component average of bDiag (the A of
    /// the pressure equation).
    std::vector<double> centralCoeffs() const;
    /// H(x) = source - sum a_N x_N - (bDiag - avg(bDiag)) x : everything but the central
    /// coefficient, per unit cell (not divided by V).
    std::vector<T> H(const std::vector<T>& x) const;

    /// Frees the coefficients of an equation that is done with, so they are not held
    /// through the solves that follow; the matrix is empty afterwards.
    void release() {
        for (auto* v : {&A.diag, &A.upper, &A.lower}) std::vector<double>().swap(*v);
        std::vector<T>().swap(bDiag);
        std::vector<T>().swap(source);
    }
};

} // namespace freerun::core

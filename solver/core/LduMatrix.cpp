#include "LduMatrix.hpp"

#include "Threading.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::core {

// Row sums over the off-diagonal coefficients are cell gathers: an owner row takes the
// face's upper coefficient (times the neighbour value), a neighbour row its lower one
// (times the owner value), in increasing face order. That is the order the serial face
// loop added them in, and it does not depend on the number of threads.
namespace {
template <class Fn> inline void forEachRow(Label n, Fn&& fn) {
#pragma omp parallel for schedule(static) if (n > minParallelLoop())
    for (Label c = 0; c < n; ++c) fn(c);
}
} // namespace

void LduMatrix::multiply(const std::vector<double>& x, std::vector<double>& y) const {
    multiply(diag, x, y);
}

template <class T>
void LduMatrix::multiply(const std::vector<T>& D, const std::vector<T>& x,
                         std::vector<T>& y) const {
    const Mesh& m = *mesh_;
    y.resize(diag.size());
    const Label* own = m.owner.data();
    const Label* nei = m.neighbour.data();
    const Label ni = m.nInternalFaces();
    forEachRow(static_cast<Label>(diag.size()), [&](Label c) {
        T s = cmul(D[c], x[c]);
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f >= ni) return;
            if (owned)
                s += upper[f] * x[nei[f]];
            else
                s += lower[f] * x[own[f]];
        });
        y[c] = s;
    });
}
template void LduMatrix::multiply(const std::vector<double>&, const std::vector<double>&,
                                  std::vector<double>&) const;
template void LduMatrix::multiply(const std::vector<Vec3>&, const std::vector<Vec3>&,
                                  std::vector<Vec3>&) const;

void LduMatrix::offDiagMultiply(const std::vector<double>& x, std::vector<double>& y) const {
    const Mesh& m = *mesh_;
    y.resize(diag.size());
    const Label ni = m.nInternalFaces();
    forEachRow(static_cast<Label>(diag.size()), [&](Label c) {
        double s = 0.0;
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f >= ni) return;
            if (owned)
                s += upper[f] * x[m.neighbour[f]];
            else
                s += lower[f] * x[m.owner[f]];
        });
        y[c] = s;
    });
}

std::vector<double> LduMatrix::sumMagOffDiag() const {
    const Mesh& m = *mesh_;
    std::vector<double> s(diag.size());
    const Label ni = m.nInternalFaces();
    forEachRow(static_cast<Label>(diag.size()), [&](Label c) {
        double v = 0.0;
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f < ni) v += std::abs(owned ? upper[f] : lower[f]);
        });
        s[c] = v;
    });
    return s;
}

std::vector<double> LduMatrix::sumOffDiag() const {
    const Mesh& m = *mesh_;
    std::vector<double> s(diag.size());
    const Label ni = m.nInternalFaces();
    forEachRow(static_cast<Label>(diag.size()), [&](Label c) {
        double v = 0.0;
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f < ni) v += owned ? upper[f] : lower[f];
        });
        s[c] = v;
    });
    return s;
}

namespace {
double average(double v) {
    return v;
}
double average(const Vec3& v) {
    return v.sum() / 3.0;
}
} // namespace

namespace {
/// a[i] = fn(i) style element-wise loops over cells or faces.
template <class Fn> inline void forEach(std::size_t n, Fn&& fn) {
    const Label nl = static_cast<Label>(n);
#pragma omp parallel for schedule(static) if (nl > minParallelLoop())
    for (Label i = 0; i < nl; ++i) fn(static_cast<std::size_t>(i));
}
} // namespace

template <class T> FvMatrix<T>& FvMatrix<T>::operator+=(const FvMatrix& o) {
    forEach(A.diag.size(), [&](std::size_t i) {
        A.diag[i] += o.A.diag[i];
        bDiag[i] += o.bDiag[i];
        source[i] += o.source[i];
    });
    forEach(A.upper.size(), [&](std::size_t i) {
        A.upper[i] += o.A.upper[i];
        A.lower[i] += o.A.lower[i];
    });
    return *this;
}

template <class T> FvMatrix<T>& FvMatrix<T>::operator*=(double s) {
    forEach(A.diag.size(), [&](std::size_t i) {
        A.diag[i] *= s;
        bDiag[i] *= s;
        source[i] *= s;
    });
    forEach(A.upper.size(), [&](std::size_t i) {
        A.upper[i] *= s;
        A.lower[i] *= s;
    });
    return *this;
}

// a - b as a + (-1 b), as before, without the temporary copy of b (negation is exact, so
// the sum is the same number).
template <class T> FvMatrix<T>& FvMatrix<T>::operator-=(const FvMatrix& o) {
    forEach(A.diag.size(), [&](std::size_t i) {
        A.diag[i] += o.A.diag[i] * -1.0;
        bDiag[i] += o.bDiag[i] * -1.0;
        source[i] += o.source[i] * -1.0;
    });
    forEach(A.upper.size(), [&](std::size_t i) {
        A.upper[i] += o.A.upper[i] * -1.0;
        A.lower[i] += o.A.lower[i] * -1.0;
    });
    return *this;
}

template <class T> void FvMatrix<T>::addVolumeSource(const std::vector<T>& s) {
    const auto& V = A.mesh().V;
    forEach(source.size(), [&](std::size_t c) { source[c] += V[c] * s[c]; });
}

template <class T> void FvMatrix<T>::relax(double alpha, const std::vector<T>& x) {
    const auto off = A.sumMagOffDiag();
    forEach(A.diag.size(), [&](std::size_t c) {
        // full diagonal per component including boundary parts, made dominant
        const double d0 = A.diag[c];
        double d = std::max(d0, off[c]);
        const double dNew = d / alpha;
        // the increase goes into diag; the source gets (dNew - d0) x so the solution at
        // convergence is unchanged
        A.diag[c] = dNew;
        source[c] += (dNew - d0) * x[c];
        if constexpr (std::is_same_v<T, Vec3>) {
            // boundary diagonal parts are relaxed too (component-wise)
            const Vec3 b = bDiag[c];
            bDiag[c] = b / alpha;
            source[c] += cmul(Vec3(b / alpha - b), x[c]);
        } else {
            const double b = bDiag[c];
            bDiag[c] = b / alpha;
            source[c] += (b / alpha - b) * x[c];
        }
    });
}

template <class T> std::vector<double> FvMatrix<T>::centralCoeffs() const {
    std::vector<double> a(A.diag.size());
    forEach(a.size(), [&](std::size_t c) { a[c] = A.diag[c] + average(bDiag[c]); });
    return a;
}

template <class T> std::vector<T> FvMatrix<T>::H(const std::vector<T>& x) const {
    const Mesh& m = A.mesh();
    std::vector<T> h(source.size());
    const Label ni = m.nInternalFaces();
    forEach(h.size(), [&](std::size_t cs) {
        const Label c = static_cast<Label>(cs);
        T hc = source[cs];
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f >= ni) return;
            if (owned)
                hc -= A.upper[f] * x[m.neighbour[f]];
            else
                hc -= A.lower[f] * x[m.owner[f]];
        });
        if constexpr (std::is_same_v<T, Vec3>) {
            const Vec3 extra = bDiag[cs] - Vec3::Constant(average(bDiag[cs]));
            hc -= cmul(extra, x[cs]);
        }
        h[cs] = hc;
    });
    return h;
}

template class FvMatrix<double>;
template class FvMatrix<Vec3>;

} // namespace freerun::core

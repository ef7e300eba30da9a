#include "LduMatrix.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::core {

void LduMatrix::multiply(const std::vector<double>& x, std::vector<double>& y) const {
    const Mesh& m = *mesh_;
    const std::size_t n = diag.size();
    y.resize(n);
    for (std::size_t c = 0; c < n; ++c) y[c] = diag[c] * x[c];
    const Label* own = m.owner.data();
    const Label* nei = m.neighbour.data();
    const Label nf = m.nInternalFaces();
    for (Label f = 0; f < nf; ++f) {
        y[own[f]] += upper[f] * x[nei[f]];
        y[nei[f]] += lower[f] * x[own[f]];
    }
}

void LduMatrix::offDiagMultiply(const std::vector<double>& x, std::vector<double>& y) const {
    const Mesh& m = *mesh_;
    y.assign(diag.size(), 0.0);
    const Label nf = m.nInternalFaces();
    for (Label f = 0; f < nf; ++f) {
        y[m.owner[f]] += upper[f] * x[m.neighbour[f]];
        y[m.neighbour[f]] += lower[f] * x[m.owner[f]];
    }
}

std::vector<double> LduMatrix::sumMagOffDiag() const {
    const Mesh& m = *mesh_;
    std::vector<double> s(diag.size(), 0.0);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        s[m.owner[f]] += std::abs(upper[f]);
        s[m.neighbour[f]] += std::abs(lower[f]);
    }
    return s;
}

std::vector<double> LduMatrix::sumOffDiag() const {
    const Mesh& m = *mesh_;
    std::vector<double> s(diag.size(), 0.0);
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        s[m.owner[f]] += upper[f];
        s[m.neighbour[f]] += lower[f];
    }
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

template <class T> FvMatrix<T>& FvMatrix<T>::operator+=(const FvMatrix& o) {
    for (std::size_t i = 0; i < A.diag.size(); ++i) A.diag[i] += o.A.diag[i];
    for (std::size_t i = 0; i < A.upper.size(); ++i) {
        A.upper[i] += o.A.upper[i];
        A.lower[i] += o.A.lower[i];
    }
    for (std::size_t i = 0; i < source.size(); ++i) {
        bDiag[i] += o.bDiag[i];
        source[i] += o.source[i];
    }
    return *this;
}

template <class T> FvMatrix<T>& FvMatrix<T>::operator*=(double s) {
    for (auto& v : A.diag) v *= s;
    for (auto& v : A.upper) v *= s;
    for (auto& v : A.lower) v *= s;
    for (auto& v : bDiag) v *= s;
    for (auto& v : source) v *= s;
    return *this;
}

template <class T> FvMatrix<T>& FvMatrix<T>::operator-=(const FvMatrix& o) {
    FvMatrix tmp = o;
    tmp *= -1.0;
    return *this += tmp;
}

template <class T> void FvMatrix<T>::addVolumeSource(const std::vector<T>& s) {
    const auto& V = A.mesh().V;
    for (std::size_t c = 0; c < source.size(); ++c) source[c] += V[c] * s[c];
}

template <class T> void FvMatrix<T>::relax(double alpha, const std::vector<T>& x) {
    const auto off = A.sumMagOffDiag();
    for (std::size_t c = 0; c < A.diag.size(); ++c) {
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
    }
}

template <class T> std::vector<double> FvMatrix<T>::centralCoeffs() const {
    std::vector<double> a(A.diag.size());
    for (std::size_t c = 0; c < a.size(); ++c) a[c] = A.diag[c] + average(bDiag[c]);
    return a;
}

template <class T> std::vector<T> FvMatrix<T>::H(const std::vector<T>& x) const {
    const Mesh& m = A.mesh();
    std::vector<T> h = source;
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        h[m.owner[f]] -= A.upper[f] * x[m.neighbour[f]];
        h[m.neighbour[f]] -= A.lower[f] * x[m.owner[f]];
    }
    if constexpr (std::is_same_v<T, Vec3>) {
        for (std::size_t c = 0; c < h.size(); ++c) {
            const Vec3 extra = bDiag[c] - Vec3::Constant(average(bDiag[c]));
            h[c] -= cmul(extra, x[c]);
        }
    }
    return h;
}

template class FvMatrix<double>;
template class FvMatrix<Vec3>;

} // namespace freerun::core

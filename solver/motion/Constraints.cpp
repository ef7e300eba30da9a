#include "solver/motion/Constraints.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace freerun::motion {

namespace {
// T = blockdiag(R, I) of the header comment: nu' = T nu has the translational velocity in
// earth axes
Matrix6 earthTranslation(const RigidBodyState& s) {
    Matrix6 t = Matrix6::Identity();
    t.topLeftCorner<3, 3>() = s.rotation();
    return t;
}
} // namespace

Constraints Constraints::onlyFree(std::initializer_list<Dof> freeDofs) {
    Constraints c;
    for (int i = 0; i < 6; ++i) c.fix(static_cast<Dof>(i));
    for (Dof d : freeDofs) c.free(d);
    return c;
}

Constraints& Constraints::free(Dof d) {
    modes_[index(d)] = DofMode::free;
    velocity_[index(d)] = nullptr;
    acceleration_[index(d)] = nullptr;
    return *this;
}

Constraints& Constraints::fix(Dof d) {
    modes_[index(d)] = DofMode::fixed;
    velocity_[index(d)] = nullptr;
    acceleration_[index(d)] = nullptr;
    return *this;
}

Constraints& Constraints::prescribe(Dof d, History velocity, History acceleration) {
    if (!velocity) throw MotionError("Constraints::prescribe: empty velocity history");
    modes_[index(d)] = DofMode::prescribed;
    velocity_[index(d)] = std::move(velocity);
    acceleration_[index(d)] = std::move(acceleration);
    return *this;
}

Constraints& Constraints::translationFrame(Frame frame) {
    translationFrame_ = frame;
    return *this;
}

bool Constraints::primed() const {
    return translationFrame_ == Frame::earth && !(isFree(0) && isFree(1) && isFree(2));
}

int Constraints::freeCount() const {
    int n = 0;
    for (int i = 0; i < 6; ++i) n += isFree(i) ? 1 : 0;
    return n;
}

double Constraints::velocity(Dof d, double t) const {
    const int i = index(d);
    return modes_[i] == DofMode::prescribed ? velocity_[i](t) : 0.0;
}

double Constraints::acceleration(Dof d, double t) const {
    const int i = index(d);
    if (modes_[i] != DofMode::prescribed) return 0.0;
    if (acceleration_[i]) return acceleration_[i](t);
    // five-point stencil: truncation h^4 f^(5)/30 and round-off ~eps (1 + |t|)/h both near
    // 1e-13 for h = 1e-3 s; h grows beyond t = 1000 s to keep the round-off there bounded
    const History& f = velocity_[i];
    const double h = 1e-3 * std::max(1.0, 1e-3 * std::abs(t));
    return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}

void Constraints::apply(RigidBodyState& s, double t) const {
    if (!primed()) {
        Vector6 nu = s.nu();
        for (int i = 0; i < 6; ++i)
            if (!isFree(i)) nu[i] = velocity(static_cast<Dof>(i), t);
        s.setNu(nu);
        return;
    }
    const Matrix6 T = earthTranslation(s);
    Vector6 nuPrimed = T * s.nu();
    for (int i = 0; i < 6; ++i)
        if (!isFree(i)) nuPrimed[i] = velocity(static_cast<Dof>(i), t);
    s.setNu(T.transpose() * nuPrimed);
}

Vector6 Constraints::accelerations(const Matrix6& massMatrix, const Vector6& rhs,
                                   const RigidBodyState& s, double t) const {
    if (!primed()) return partitionedSolve(massMatrix, rhs, t);
    // nu_dot = T^T a' - c with c = [w x v; 0], from d/dt(R v) = R (v_dot + w x v)
    const Matrix6 T = earthTranslation(s);
    const Vector6 c = wrench(s.angularVelocity.cross(s.linearVelocity), Vec3::Zero());
    const Vector6 aPrimed =
        partitionedSolve(T * massMatrix * T.transpose(), T * (rhs + massMatrix * c), t);
    return T.transpose() * aPrimed - c;
}

Vector6 Constraints::partitionedSolve(const Matrix6& massMatrix, const Vector6& rhs,
                                      double t) const {
    Vector6 a = Vector6::Zero();
    std::vector<int> freeIdx;
    for (int i = 0; i < 6; ++i) {
        if (isFree(i))
            freeIdx.push_back(i);
        else
            a[i] = acceleration(static_cast<Dof>(i), t);
    }
    const int nf = static_cast<int>(freeIdx.size());
    if (nf == 0) return a;
    Eigen::MatrixXd mff(nf, nf);
    Eigen::VectorXd b(nf);
    for (int r = 0; r < nf; ++r) {
        const int i = freeIdx[r];
        // rhs_F - M_FP a_P (a is zero in the free entries still)
        b[r] = rhs[i] - massMatrix.row(i).dot(a);
        for (int c = 0; c < nf; ++c) mff(r, c) = massMatrix(i, freeIdx[c]);
    }
    // M_FF is a principal submatrix of the SPD M_RB (or M' = T M_RB T^T), so SPD itself
    const Eigen::VectorXd af = mff.ldlt().solve(b);
    for (int r = 0; r < nf; ++r) a[freeIdx[r]] = af[r];
    return a;
}

Vector6 Constraints::reactions(const Matrix6& massMatrix, const Vector6& rhs,
                               const RigidBodyState& s, const Vector6& a) const {
    Vector6 r = massMatrix * a - rhs;
    if (!primed()) {
        for (int i = 0; i < 6; ++i)
            if (isFree(i)) r[i] = 0.0;
        return r;
    }
    // G^T lambda = T^T [lambda]_P: zero in the free primed components
    const Matrix6 T = earthTranslation(s);
    Vector6 rPrimed = T * r;
    for (int i = 0; i < 6; ++i)
        if (isFree(i)) rPrimed[i] = 0.0;
    return T.transpose() * rPrimed;
}

} // namespace freerun::motion

#include "solver/motion/ThrustAllocation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace freerun::motion {

namespace {

// f_U minimising f^T W f among the (least-squares) solutions of B_U f = tau
Eigen::VectorXd weightedInverse(const Eigen::MatrixXd& bu, const Eigen::VectorXd& w,
                                const Eigen::VectorXd& tau) {
    const Eigen::VectorXd wInv = w.cwiseInverse();
    const Eigen::MatrixXd bwInv = bu * wInv.asDiagonal();
    const Eigen::MatrixXd gram = bwInv * bu.transpose(); // B W^-1 B^T
    Eigen::LDLT<Eigen::MatrixXd> ldlt(gram);
    // full row rank: the closed form; else the pseudo-inverse of B W^-1/2
    if (ldlt.info() == Eigen::Success && ldlt.isPositive() &&
        ldlt.vectorD().minCoeff() > 1e-12 * ldlt.vectorD().maxCoeff())
        return bwInv.transpose() * ldlt.solve(tau);
    const Eigen::VectorXd wInvSqrt = wInv.cwiseSqrt();
    const Eigen::MatrixXd scaled = bu * wInvSqrt.asDiagonal();
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(scaled);
    cod.setThreshold(1e-12);
    return wInvSqrt.asDiagonal() * cod.solve(tau);
}

// the rows of x (6 long) that are controlled
Eigen::VectorXd rows(const Vector6& x, const std::array<bool, 6>& controlled) {
    Eigen::VectorXd r(std::count(controlled.begin(), controlled.end(), true));
    for (int i = 0, k = 0; i < 6; ++i)
        if (controlled[static_cast<std::size_t>(i)]) r[k++] = x[i];
    return r;
}

} // namespace

ThrustAllocation::ThrustAllocation(std::vector<Thruster> thrusters, std::array<bool, 6> controlled)
    : thrusters_(std::move(thrusters)), controlled_(controlled) {
    const int n = static_cast<int>(thrusters_.size());
    if (n == 0) throw MotionError("ThrustAllocation: no thrusters");
    if (std::count(controlled_.begin(), controlled_.end(), true) == 0)
        throw MotionError("ThrustAllocation: no controlled DOF");
    b_.resize(6, n);
    for (int i = 0; i < n; ++i) {
        Thruster& t = thrusters_[static_cast<std::size_t>(i)];
        const std::string id = "ThrustAllocation: thruster " + std::to_string(i) + ": ";
        const double len = t.direction.norm();
        if (!t.position.allFinite() || !std::isfinite(len) || !(len > 0.0))
            throw MotionError(id + "position and a non-zero direction are required");
        if (!(t.minThrust < t.maxThrust))
            throw MotionError(id + "minThrust must be below maxThrust");
        if (!std::isfinite(t.weight) || !(t.weight > 0.0))
            throw MotionError(id + "the weight must be positive");
        t.direction /= len;
        b_.col(i) << t.direction, t.position.cross(t.direction);
    }
    bc_.resize(std::count(controlled_.begin(), controlled_.end(), true), n);
    for (int i = 0, k = 0; i < 6; ++i)
        if (controlled_[static_cast<std::size_t>(i)]) bc_.row(k++) = b_.row(i);
    rank_ = static_cast<int>(Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(bc_).rank());
}

Vector6 ThrustAllocation::wrench(const Eigen::VectorXd& thrust) const {
    if (thrust.size() != b_.cols())
        throw MotionError("ThrustAllocation::wrench: " + std::to_string(thrust.size()) +
                          " thrusts for " + std::to_string(b_.cols()) + " thrusters");
    return b_ * thrust;
}

AllocationResult ThrustAllocation::allocate(const Vector6& demand) const {
    if (!demand.allFinite()) throw MotionError("ThrustAllocation: non-finite demand");
    const int n = static_cast<int>(b_.cols());
    AllocationResult r;
    r.thrust = Eigen::VectorXd::Zero(n);
    r.saturated.assign(static_cast<std::size_t>(n), false);
    const Eigen::VectorXd wanted = rows(demand, controlled_);
    for (int pass = 0; pass <= n; ++pass) {
        std::vector<int> free;
        Eigen::VectorXd remainder = wanted;
        for (int i = 0; i < n; ++i) {
            if (r.saturated[static_cast<std::size_t>(i)])
                remainder -= bc_.col(i) * r.thrust[i];
            else
                free.push_back(i);
        }
        r.iterations = pass + 1;
        if (free.empty()) break;
        const int nf = static_cast<int>(free.size());
        Eigen::MatrixXd bu(bc_.rows(), nf);
        Eigen::VectorXd w(nf);
        for (int k = 0; k < nf; ++k) {
            bu.col(k) = bc_.col(free[k]);
            w[k] = thrusters_[static_cast<std::size_t>(free[k])].weight;
        }
        const Eigen::VectorXd fu = weightedInverse(bu, w, remainder);
        bool clipped = false;
        for (int k = 0; k < nf; ++k) {
            const int i = free[k];
            const Thruster& t = thrusters_[static_cast<std::size_t>(i)];
            r.thrust[i] = fu[k];
            if (fu[k] > t.maxThrust || fu[k] < t.minThrust) {
                r.thrust[i] = fu[k] > t.maxThrust ? t.maxThrust : t.minThrust;
                r.saturated[static_cast<std::size_t>(i)] = true;
                clipped = true;
            }
        }
        if (!clipped) break;
    }
    r.achieved = b_ * r.thrust;
    r.exact = (bc_ * r.thrust - wanted).norm() <= 1e-9 * (1.0 + wanted.norm());
    return r;
}

} // namespace freerun::motion

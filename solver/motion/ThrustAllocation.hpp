#pragma once
// Thrust allocation: the thrusts f (N) of N fixed thrusters that produce a demanded
// generalised force tau (body frame, about the reference point), B f = tau, where column i
// of the 6 x N configuration matrix is [d_i; r_i x d_i] for a thruster at r_i pushing along
// the unit vector d_i (Fossen 2011, §12.3 control allocation).
//
// Unconstrained: the weighted least-norm solution, minimising f^T W f subject to B f = tau,
//     f = W^-1 B^T (B W^-1 B^T)^-1 tau            (W = diag(weights) > 0)
// (Fossen 2011 §12.3.2, the generalised inverse). A large weight makes a thruster work less.
// Saturation: thrusts beyond their limits are clipped and held, and the remaining wrench
// tau - B_S f_S is redistributed over the unsaturated set with the same formula; repeated
// until no thrust exceeds its limit (the redistributed pseudo-inverse). When the
// unsaturated columns no longer span the six DOFs the remainder is met in the least-squares
// sense (minimum weighted norm among least-squares solutions) and `exact` is false.

#include "solver/motion/Types.hpp"

#include <array>
#include <vector>

namespace freerun::motion {

struct Thruster {
    Vec3 position = Vec3::Zero();   ///< body axes, relative to the reference point, m
    Vec3 direction = Vec3::UnitX(); ///< thrust direction for positive thrust (normalised)
    double minThrust = -1e300;      ///< N (negative: reverse thrust)
    double maxThrust = 1e300;       ///< N
    double weight = 1.0;            ///< W_ii
};

struct AllocationResult {
    Eigen::VectorXd thrust;      ///< N, one per thruster
    Vector6 achieved;            ///< B f (all six rows)
    std::vector<bool> saturated; ///< at a limit
    bool exact = false;          ///< achieved == demanded in the controlled rows (1e-9)
    int iterations = 0;          ///< redistribution passes
};

class ThrustAllocation {
public:
    /// Throws MotionError for no thrusters, a zero direction, minThrust >= maxThrust or a
    /// weight <= 0. `controlled`: the DOFs (X Y Z K M N) whose generalised force is
    /// demanded; the others are left to what the thrusts give (a surge controller with
    /// thrusters off the axis: only X is allocated, not a zero yaw moment as well). B f =
    /// tau is then solved in the controlled rows only.
    explicit ThrustAllocation(std::vector<Thruster> thrusters,
                              std::array<bool, 6> controlled = {true, true, true, true, true,
                                                                true});

    const std::vector<Thruster>& thrusters() const { return thrusters_; }
    /// B (6 x N).
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& configuration() const { return b_; }
    int rank() const { return rank_; }
    /// B f.
    Vector6 wrench(const Eigen::VectorXd& thrust) const;
    AllocationResult allocate(const Vector6& demand) const;

private:
    std::vector<Thruster> thrusters_;
    std::array<bool, 6> controlled_;
    Eigen::Matrix<double, 6, Eigen::Dynamic> b_;
    Eigen::MatrixXd bc_; ///< the controlled rows of b_
    int rank_ = 0;
};

} // namespace freerun::motion

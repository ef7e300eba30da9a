#pragma once
// Which of the six velocity components move freely, are held at zero, or follow a
// prescribed velocity history. The rotational DOFs (roll, pitch, yaw) are always the body
// rates [p q r]. The translational DOFs (surge, sway, heave) are the body-frame velocity
// [u v w] of the reference point by default; with translationFrame(Frame::earth) they are
// its earth-frame velocity v_e = R(q) [u v w] instead, and Dof::surge, sway, heave then name
// the earth x, y, z components: a captive rig holding the depth while the body pitches, a
// carriage towing along earth x at a given speed.
//
// The rotations stay about body axes in both cases. A single free rotation, the other two
// rates fixed, turns about a body axis that stays fixed in the earth frame (R_dot = R S(w)
// with w along that axis leaves it unrotated), so it is then also a rotation about an earth
// axis; with more than one free rotation the body rates are not the Euler-angle rates.
//
// Body axes. Constrained equations are removed from the solve rather than penalised: with
// F the free and P the constrained DOFs, M_RB nu_dot = rhs is partitioned and only
//     M_FF a_F = rhs_F - M_FP a_P
// is solved, a_P being the prescribed accelerations (zero for fixed DOFs). The rows P then
// give the generalised constraint reaction M_P. a - rhs_P that holds the constraint.
//
// Earth axes. The constraints are the rows P of G(q) nu = g(t), whose translational rows are
// e_k^T [R 0], and the constrained equations M_RB nu_dot = rhs + G^T lambda: the reaction is
// a force along the constrained earth axes at the reference point. In the velocities
// nu' = T nu, T = blockdiag(R, I) (orthogonal), every constraint is one component of nu'
// again. With R_dot = R S(w) (Fossen 2011, §2.2), d/dt(R v) = R (v_dot + w x v), so
//     nu_dot = T^T a' - c,      c = [w x v; 0],
// and multiplying the equations by T (T T^T = I carries G^T lambda into the rows P alone)
//     M' a' = rhs' + [lambda]_P,      M' = T M_RB T^T,      rhs' = T (rhs + M_RB c):
// the partition above in the primed components (M' is SPD as M_RB is), a'_P being the
// prescribed earth-frame accelerations and the body rates' accelerations. This is the
// solution of the saddle-point system [M_RB G^T; G 0] [nu_dot; -lambda] = [rhs; gamma],
// gamma = g_dot - G_dot nu, without forming it.

#include "solver/motion/RigidBody.hpp"
#include "solver/motion/Types.hpp"

#include <array>
#include <functional>
#include <initializer_list>

namespace freerun::motion {

enum class DofMode { free, fixed, prescribed };

class Constraints {
public:
    using History = std::function<double(double)>;

    /// All six DOFs free.
    Constraints() = default;
    /// Every DOF fixed but the listed ones (e.g. {Dof::surge} for a towed 1-DOF body).
    static Constraints onlyFree(std::initializer_list<Dof> freeDofs);

    Constraints& free(Dof d);
    Constraints& fix(Dof d);
    /// The DOF's velocity is velocity(t) (m/s or rad/s; for surge, sway, heave in the
    /// translation frame, see translationFrame). The acceleration is
    /// acceleration(t) if given, else a fourth-order central difference of velocity with
    /// step 1e-3 s (1e-6 |t| beyond t = 1000 s): give it where the history has kinks.
    Constraints& prescribe(Dof d, History velocity, History acceleration = {});

    /// The frame of the translational DOFs: Frame::body (the default) constrains the body
    /// velocity [u v w] of the reference point, Frame::earth its earth-frame velocity
    /// R(q) [u v w] (surge, sway, heave = earth x, y, z). The rotational DOFs stay body rates.
    Constraints& translationFrame(Frame frame);
    Frame translationFrame() const { return translationFrame_; }

    DofMode mode(Dof d) const { return modes_[index(d)]; }
    bool isFree(int i) const { return modes_[i] == DofMode::free; }
    int freeCount() const;

    /// Prescribed velocity of a constrained DOF at t (0 for a fixed one).
    double velocity(Dof d, double t) const;
    /// Prescribed acceleration of a constrained DOF at t (0 for a fixed one).
    double acceleration(Dof d, double t) const;

    /// Overwrite the constrained velocity components of s with their values at t (in earth
    /// axes: those of R(q) [u v w] at s's attitude, mapped back to body velocities).
    void apply(RigidBodyState& s, double t) const;
    /// nu_dot of the body in state s (its attitude and nu enter the earth-axes constraints)
    /// given the mass matrix and rhs = tau - C(nu) nu (see the header comment).
    Vector6 accelerations(const Matrix6& massMatrix, const Vector6& rhs, const RigidBodyState& s,
                          double t) const;
    /// The generalised force G^T lambda the constraints exert on the body in state s with
    /// acceleration a: M a - rhs, body frame, about the reference point, without its part
    /// along the free DOFs. In earth axes, R(q) times its force is the earth-frame force.
    Vector6 reactions(const Matrix6& massMatrix, const Vector6& rhs, const RigidBodyState& s,
                      const Vector6& a) const;

private:
    std::array<DofMode, 6> modes_{DofMode::free, DofMode::free, DofMode::free,
                                  DofMode::free, DofMode::free, DofMode::free};
    std::array<History, 6> velocity_{};
    std::array<History, 6> acceleration_{};
    Frame translationFrame_ = Frame::body;

    /// Whether the primed components of the header comment differ from nu: earth axes
    /// with a translational DOF constrained (with all three free both frames are the same).
    bool primed() const;
    /// The partition of the header comment in the components the constraints refer to.
    Vector6 partitionedSolve(const Matrix6& massMatrix, const Vector6& rhs, double t) const;
};

} // namespace freerun::motion

#pragma once
// Backward differences (BDF1, BDF2 on variable steps) of the rigid-body equations, for the
// CFD coupling: the body takes the time scheme of the flow, so that the two halves of the
// coupled problem are one discretisation (docs/coupling.md, "Time levels").
//
// With the coefficients (c0, c1, c2) of the flow's ddt ((c0 x1 - c1 x0 - c2 x_-1) / dt):
//     velocities   (c0 nu1 - c1 nu0 - c2 nu_-1) / dt = a(t1, s1)          (free DOFs)
//     position     (c0 p1 - c1 p0 - c2 p_-1) / dt   = R(q1) v1             (earth frame)
//     attitude     q1 = q0 exp(psi1),  (c0 psi1 - c2 psi_-1) / dt = w1      (body frame at q0,
//                  psi_-1 = log(q0^-1 q_-1); second order, as the rotation vector's
//                  derivative is w + O(|psi| |w|))
// The mesh the body carries then moves by exactly the volumes a face sweeps at the body's
// velocity in the flow's scheme: the walls' velocity that the geometric conservation law
// gives (mesh flux / area) is the body's velocity, and the fluid's added-mass reaction
// -M_A (c0 u1 - c1 u0 - c2 u_-1) / dt meets the body's own inertia in the same difference:
// the coupled step is that of a body of mass M_RB + M_A. Crank-Nicolson instead moves the
// mesh by the trapezoid of the velocities, which the flow's backward differences read as
// a different velocity: with BDF1 the first step of a body released from rest sees half
// its velocity at the wall, and half the added mass (measured: 0.51 rho V for a cylinder).
//
// Usage per time step (as CrankNicolson):
//     bdf.beginStep(s0, t0, dt, {c0, c1, c2}, sPrev, extraOld);
//     while (...) { s = bdf.predicted(); bdf.predict(fluidWrenchAt(s)); }
//     s1 = bdf.accept();
#include "solver/motion/Constraints.hpp"
#include "solver/motion/Loads.hpp"
#include "solver/motion/RigidBody.hpp"

namespace freerun::motion {

class BackwardDifferenceIntegrator {
public:
    struct Coefficients {
        double c0 = 1, c1 = 1, c2 = 0; ///< BDF1 by default
    };
    BackwardDifferenceIntegrator(RigidBody body, Constraints constraints, Loads loads);

    /// Start a step from s0 at t0; sPrev is the state a step before (used if c2 != 0), its
    /// velocity satisfying the constraints at its time (as an accepted state does): with the
    /// translations constrained in earth axes, the body velocities of the free DOFs depend on
    /// the constrained ones, and a velocity the constraints would change costs an O(dt) error;
    /// extraOld the caller's wrench at s0 (for the explicit predictor). Throws MotionError
    /// for dt <= 0 or coefficients that are not a consistent difference (c0 - c1 - c2 = 0).
    void beginStep(const RigidBodyState& s0, double t0, double dt, Coefficients c,
                   const RigidBodyState& sPrev, const Vector6& extraOld = Vector6::Zero());
    const RigidBodyState& predicted() const { return s1_; }
    /// One sub-iteration: loads at the current estimate plus extraNew give a new estimate.
    const RigidBodyState& predict(const Vector6& extraNew = Vector6::Zero());
    /// Change of nu in the last predict(), relative: max |dnu| / (1 + max |nu|).
    double correction() const { return correction_; }
    int iterations() const { return iterations_; }
    /// The generalised acceleration of the estimate (the last predict's right-hand side).
    const Vector6& acceleration() const { return a1_; }
    RigidBodyState accept();

private:
    RigidBody body_;
    Constraints constraints_;
    Loads loads_;
    Coefficients c_;
    bool inStep_ = false;
    RigidBodyState s0_, sPrev_, s1_;
    Vec3 psiPrev_ = Vec3::Zero();
    double t0_ = 0, dt_ = 0, correction_ = 0;
    int iterations_ = 0;
    Vector6 a1_ = Vector6::Zero();
    void update(const Vector6& nu1);
};

} // namespace freerun::motion

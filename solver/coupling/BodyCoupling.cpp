#include "BodyCoupling.hpp"

#include "mesh/ClosedSurface.hpp"
#include "solver/flow/Forces.hpp"
#include "solver/motion/Hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freerun::coupling {

namespace {
// The integrator's own loads (gravity, springs, Coriolis) converged for a given wrench: a
// function of the wrench alone, which is what the relaxation iterates on (LoadRelaxation.hpp)
void converge(motion::BackwardDifferenceIntegrator& cn, const motion::Vector6& wrench) {
    for (int k = 0; k < 100; ++k) {
        cn.predict(wrench);
        if (cn.correction() < 1e-15) return;
    }
}

// The body's own loads for its integrator: the weight with the flow's g (one value for
// the flow and the body; earth z up) and the applied loads.
motion::Loads ownLoads(const BodySpec& spec, const Vec3& g) {
    if (std::abs(g.x()) > 1e-12 * g.norm() || std::abs(g.y()) > 1e-12 * g.norm() || g.z() > 0)
        throw std::invalid_argument("body '" + spec.name + "': gravity must point along -z");
    motion::Loads loads;
    if (g.norm() > 0) loads.emplace<motion::Gravity>(g.norm());
    for (const AppliedLoad& l : spec.applied) loads.add(l.term);
    return loads;
}

// A body whose DOFs are all fixed or prescribed (towed, forced to oscillate) moves the same
// whatever its loads: there is no coupling to converge, and its wrench is the fluid's as
// integrated, unrelaxed.
bool movedByItsLoads(const motion::Constraints& k) {
    return k.freeCount() > 0;
}
} // namespace

BodyCoupling::BodyCoupling(flow::IncompressibleFlow& flow, mesh::RigidMeshMotion& motion,
                           BodySpec spec)
    : flow_(flow), motion_(motion), spec_(std::move(spec)), body_(spec_.mass),
      cn_(body_, spec_.constraints, ownLoads(spec_, flow.settings().gravity)),
      relax_(body_.massMatrix(), spec_.relaxation), state_(spec_.initial),
      statePrev_(spec_.initial), ramp_(spec_.releaseTime, spec_.rampTime) {
    if (spec_.mass.centreOfGravity.norm() > 0)
        throw std::invalid_argument("body '" + spec_.name +
                                    "': the reference point must be the centre of gravity");
    if (spec_.patches.empty()) throw std::invalid_argument("body '" + spec_.name + "': no patches");
    const Vec3 g = flow_.settings().gravity;
    if (spec_.buoyancy && g.norm() > 0) {
        const mesh::ClosedSurface cs = mesh::closedSurface(flow_.mesh(), spec_.patches);
        if (!cs.closed)
            throw std::invalid_argument("body '" + spec_.name +
                                        "': its patches do not close, so its buoyancy is not "
                                        "defined: " +
                                        cs.problem);
        volume_ = cs.volume;
        buoyancyCentre0_ = cs.centroid;
    }
    moving_.emplace(
        flow_, motion_,
        [this](double) {
            const motion::RigidBodyState& s = held_ ? state_ : cn_.predicted();
            flow::MeshKinematics k;
            k.transform = transformOf(s);
            const motion::Mat3 R = s.rotation();
            const Vec3 v = R * s.linearVelocity, w = R * s.angularVelocity;
            k.velocity = v + w.cross(k.transform.translation - s.position);
            k.omega = w;
            if (held_) k.velocity = k.omega = Vec3::Zero(); // at rest until released
            return k;
        },
        spec_.patches);
}

mesh::RigidTransform BodyCoupling::transformOf(const motion::RigidBodyState& s) const {
    mesh::RigidTransform T;
    T.rotation = s.rotation() * spec_.initial.rotation().transpose();
    T.translation = s.position - T.rotation * spec_.initial.position;
    return T;
}

void BodyCoupling::addPropulsor(sources::MomentumSource& source) {
    propulsors_.push_back(&source);
}

motion::Vector6 BodyCoupling::loadsAt(const motion::RigidBodyState& s) {
    flow::ForceGroup group{spec_.name, spec_.patches, s.position, 1, 1, 1};
    group.hydrostatic = false; // the buoyancy below instead, exactly once
    const flow::ForceResult f = flow::computeForces(flow_, group);
    const FlowSettings& st = flow_.settings();
    // the release ramp (seed 004 eq. 32) on the hydrodynamic loads only: the buoyancy
    // balances the weight from the start, and a propulsor has its own ramp
    Vec3 force = rampFactor_ * f.force(), moment = rampFactor_ * f.moment();
    const Vec3 B = -st.density * volume_ * st.gravity;
    force += B;
    moment += (transformOf(s)(buoyancyCentre0_) - s.position).cross(B);
    Vec3 pf = Vec3::Zero(), pm = Vec3::Zero();
    for (const sources::MomentumSource* p : propulsors_) {
        const auto [onFluid, momentOnFluid] = p->load(flow_.mesh(), s.position, st.density);
        pf -= onFluid;
        pm -= momentOnFluid;
    }
    const motion::Mat3 Rt = s.rotation().transpose();
    hydro_ = motion::wrench(Rt * force, Rt * moment);
    propulsor_ = motion::wrench(Rt * pf, Rt * pm);
    return hydro_ + propulsor_;
}

motion::Vector6 BodyCoupling::gravityWrench() const {
    const Vec3 W = spec_.mass.mass * flow_.settings().gravity;
    return motion::wrench(state_.rotation().transpose() * W, Vec3::Zero()); // at the CG
}

std::vector<motion::Vector6> BodyCoupling::appliedWrenches(double t) const {
    std::vector<motion::Vector6> w;
    for (const AppliedLoad& l : spec_.applied) w.push_back(l.term->wrench(body_, state_, t));
    return w;
}

void BodyCoupling::beginStep(const core::TimeStep& ts) {
    time0_ = flow_.time();
    dt_ = ts.dt;
    // held until the release (a small tolerance: the release is usually a step's end)
    held_ = flow_.stepEnd() <= spec_.releaseTime * (1 + 1e-12);
    rampFactor_ = held_ ? 0.0 : ramp_(flow_.stepEnd());
    if (held_) {
        moving_->beginStep(ts);
        return;
    }
    const core::BackwardDifference k = ts.coefficients(); // the flow's scheme (see the header)
    cn_.beginStep(state_, time0_, dt_, {k.c0, k.c1, k.c2}, statePrev_, fluid_);
    relax_.beginStep(fluid_);
    converge(cn_, fluid_);
    moving_->beginStep(ts);
}

void BodyCoupling::beforeOuterIteration() {
    if (!(dt_ > 0)) throw std::logic_error("body '" + spec_.name + "' in a steady iteration");
    flowState_ = held_ ? state_ : cn_.predicted();
    moving_->beforeOuterIteration();
    for (sources::MomentumSource* p : propulsors_) p->moveWith(moving_->kinematics());
}

void BodyCoupling::afterOuterIteration(flow::Residuals& r) {
    raw_ = loadsAt(flowState_);
    if (held_) return; // nothing moves: no coupling residual
    if (!movedByItsLoads(spec_.constraints)) {
        converge(cn_, raw_); // the constraint reactions of this wrench; no residual
        return;
    }
    const motion::Vector6 relaxed = relax_.next(raw_);
    converge(cn_, relaxed);
    r.transport.emplace_back("body " + spec_.name, relax_.residual());
}

void BodyCoupling::endIteration(const core::TimeStep&, flow::Residuals&) {
    if (held_) {
        // still held: the state of a body at rest (its history too, for BDF2 after release)
        statePrev_ = state_;
        spec_.constraints.apply(statePrev_, time0_);
        fluid_ = raw_;
        return;
    }
    acceleration_ = cn_.acceleration();
    // BDF2's history: the step's start with the velocity the constraints gave it (in earth
    // axes they change the body components of the free DOFs too; the first start, the initial
    // state, may not satisfy them)
    statePrev_ = state_;
    spec_.constraints.apply(statePrev_, time0_);
    state_ = cn_.accept();
    fluid_ = movedByItsLoads(spec_.constraints) ? relax_.current() : raw_;
    maxSpeed_ = std::max(maxSpeed_, state_.linearVelocity.norm());
    maxDisplacement_ =
        std::max(maxDisplacement_, (state_.position - spec_.initial.position).norm());
    maxAngles_ = maxAngles_.cwiseMax(motion::eulerAnglesZyxDegrees(state_.attitude).cwiseAbs());
    const FlowSettings& st = flow_.settings();
    buoyancyForce_ = -st.density * volume_ * st.gravity;
}

namespace {
constexpr double kStateVersion = 1;
void put(std::vector<double>& v, const motion::RigidBodyState& s) {
    v.insert(v.end(), {s.position.x(), s.position.y(), s.position.z(), s.attitude.w(),
                       s.attitude.x(), s.attitude.y(), s.attitude.z()});
    for (int i = 0; i < 6; ++i) v.push_back(s.nu()[i]);
}
void put(std::vector<double>& v, const motion::Vector6& w) {
    for (int i = 0; i < 6; ++i) v.push_back(w[i]);
}
void put(std::vector<double>& v, const mesh::RigidTransform& T) {
    for (int i = 0; i < 9; ++i) v.push_back(T.rotation.data()[i]);
    for (int i = 0; i < 3; ++i) v.push_back(T.translation[i]);
}
struct Reader {
    const std::vector<double>& v;
    std::size_t at = 0;
    double next() {
        if (at >= v.size()) throw std::invalid_argument("body state: too few numbers");
        return v[at++];
    }
    // one number after the other (the arguments of one call have no order)
    Vec3 vec() {
        Vec3 x;
        for (int i = 0; i < 3; ++i) x[i] = next();
        return x;
    }
    void get(motion::RigidBodyState& s) {
        s.position = vec();
        const double w = next(), x = next(), y = next(), z = next();
        s.attitude = Eigen::Quaterniond(w, x, y, z);
        motion::Vector6 nu;
        get(nu);
        s.setNu(nu);
    }
    void get(motion::Vector6& w) {
        for (int i = 0; i < 6; ++i) w[i] = next();
    }
    void get(mesh::RigidTransform& T) {
        for (int i = 0; i < 9; ++i) T.rotation.data()[i] = next();
        for (int i = 0; i < 3; ++i) T.translation[i] = next();
    }
};
} // namespace

std::vector<double> BodyCoupling::checkpointState() const {
    std::vector<double> v{kStateVersion};
    put(v, state_);
    put(v, statePrev_);
    put(v, fluid_);
    put(v, raw_);
    put(v, acceleration_);
    v.insert(v.end(), {rampFactor_, maxSpeed_, maxDisplacement_, maxAngles_.x(), maxAngles_.y(),
                       maxAngles_.z()});
    const mesh::RigidMeshMotion::State m = motion_.state();
    put(v, m.present);
    put(v, m.start);
    put(v, m.previousStart);
    v.push_back(m.previousValid ? 1.0 : 0.0);
    const std::vector<double> r = relax_.state().toNumbers();
    v.insert(v.end(), r.begin(), r.end());
    return v;
}

void BodyCoupling::setCheckpointState(const std::vector<double>& numbers) {
    Reader in{numbers};
    if (in.next() != kStateVersion)
        throw std::invalid_argument("body state: not a state of this version");
    in.get(state_);
    in.get(statePrev_);
    in.get(fluid_);
    in.get(raw_);
    in.get(acceleration_);
    rampFactor_ = in.next();
    maxSpeed_ = in.next();
    maxDisplacement_ = in.next();
    maxAngles_ = in.vec();
    mesh::RigidMeshMotion::State m;
    in.get(m.present);
    in.get(m.start);
    in.get(m.previousStart);
    m.previousValid = in.next() != 0;
    relax_.setState(RelaxationState::fromNumbers(
        std::vector<double>(numbers.begin() + static_cast<long>(in.at), numbers.end())));
    // the mesh where the body left it, its fluxes on those faces (the flow's state follows)
    motion_.setState(m);
}

} // namespace freerun::coupling

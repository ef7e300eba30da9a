#include "PropulsorAllocation.hpp"

#include <stdexcept>

namespace freerun::coupling {

std::vector<Demand>
PropulsorAllocation::of(const std::vector<const PropulsorController*>& controllers) {
    std::vector<Demand> d;
    for (const PropulsorController* k : controllers)
        d.push_back({k->name(), k->spec().dof, [k] { return k->output(); }});
    return d;
}

PropulsorAllocation::PropulsorAllocation(const motion::RigidBodyState& initialPose,
                                         std::vector<Demand> demands,
                                         std::vector<AllocatedPropulsor> propulsors)
    : demands_(std::move(demands)), propulsors_(std::move(propulsors)) {
    if (propulsors_.empty()) throw std::invalid_argument("thrust allocation: no propulsor");
    std::array<bool, 6> controlled{};
    for (const Demand& k : demands_) {
        const auto d = static_cast<std::size_t>(k.dof);
        if (controlled[d])
            throw std::invalid_argument("controller '" + k.controller +
                                        "': a second controller on the same DOF");
        controlled[d] = true;
    }
    // the thrust lines in body axes about the CG, from the mesh as built (the body's
    // initial pose): they ride on the body, so they stay there
    const motion::Mat3 Rt = initialPose.rotation().transpose();
    std::vector<motion::Thruster> thrusters;
    for (const AllocatedPropulsor& p : propulsors_) {
        Vec3 point, direction;
        if (!p.source->thrustLine(point, direction))
            throw std::invalid_argument("propulsor '" + p.source->name() +
                                        "' has no line of thrust to allocate on");
        motion::Thruster t;
        t.position = Rt * (point - initialPose.position);
        t.direction = Rt * direction;
        t.weight = p.weight;
        t.minThrust = p.minThrust;
        t.maxThrust = p.maxThrust;
        thrusters.push_back(t);
    }
    try {
        allocation_.emplace(std::move(thrusters), controlled);
    } catch (const motion::MotionError& e) {
        throw std::invalid_argument(std::string("thrust allocation: ") + e.what());
    }
    demand(); // each propulsor told it is controlled (and checked that it can be)
}

void PropulsorAllocation::demand() {
    motion::Vector6 tau = motion::Vector6::Zero();
    for (const Demand& k : demands_) tau[static_cast<int>(k.dof)] = k.output();
    result_ = allocation_->allocate(tau);
    for (std::size_t i = 0; i < propulsors_.size(); ++i) {
        std::string why;
        sources::MomentumSource& p = *propulsors_[i].source;
        if (!p.demandThrust(result_.thrust[static_cast<long>(i)], why))
            throw std::invalid_argument("thrust allocation cannot drive '" + p.name() +
                                        "': " + why);
    }
}

void PropulsorAllocation::beginStep(const core::TimeStep&) {
    demand();
}

} // namespace freerun::coupling

// Thrust allocation of controllers over propulsors (issue 14; coupling::PropulsorAllocation
// on motion::ThrustAllocation, Fossen 2011 §12.3), with propulsors that record the thrust
// they are given (their lines of thrust as an actuator disk reports them):
//  (a) one surge demand of 12 N on three coaxial propulsors of equal weight: 4 N each, to
//      round-off (the equal shares the controllers used before);
//  (b) weights 1 and 3 on two coaxial propulsors: thrusts in the ratio 3 : 1 (f_i ~ 1/w_i,
//      the weighted least norm of a single row), 7.5 N and 2.5 N for 10 N;
//  (c) twin propulsors at y = +-0.1 m under a surge demand of 10 N and a yaw demand of
//      0.5 N m: f1 + f2 = 10, 0.1 (f2 - f1) = 0.5, so 2.5 N and 7.5 N; a limit of 6 N on the
//      second one cannot meet both: it is held at 6 N and the surge row keeps the rest;
//  (d) one propulsor off the axis (y = 0.3 m) under a surge demand: all of it, no yaw
//      compromise (only the controlled rows are allocated);
//  (e) the body's initial pose turns the thrust lines into body axes (a body yawed 90 deg
//      in the mesh as built with its propulsor pushing along mesh y);
//  (f) two demands on one DOF, a source without a line of thrust: refused.
#include "solver/coupling/PropulsorAllocation.hpp"
#include "solver/motion/RigidBody.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace freerun;
using motion::Dof;
using Vec3 = Eigen::Vector3d;

namespace {

class RecordingPropulsor : public sources::MomentumSource {
public:
    RecordingPropulsor(const std::string& name, const Vec3& point, const Vec3& direction,
                       bool hasLine = true)
        : MomentumSource(name), point_(point), direction_(direction), hasLine_(hasLine) {}
    const char* type() const override { return "recording"; }
    void update(const flow::IncompressibleFlow&) override {}
    void add(std::vector<Vec3>&, std::vector<double>&) const override {}
    double drivenSpeed(const mesh::Mesh&, const flow::FlowSettings&) const override { return 0; }
    bool thrustLine(Vec3& point, Vec3& direction) const override {
        point = point_;
        direction = direction_;
        return hasLine_;
    }
    bool demandThrust(double T, std::string&) override {
        thrust = T;
        return true;
    }
    double thrust = std::nan("");

private:
    Vec3 point_, direction_;
    bool hasLine_;
};

coupling::Demand constant(Dof d, double value) {
    return {"k", d, [value] { return value; }};
}

motion::RigidBodyState at(const Vec3& cg, double yawDeg = 0) {
    motion::RigidBodyState s;
    s.position = cg;
    s.attitude = motion::quaternionFromEulerZyx(0, 0, yawDeg * M_PI / 180);
    return s;
}

} // namespace

TEST(PropulsorAllocation, CoaxialPropulsorsShareBySurgeAndWeight) {
    const Vec3 cg(1, 0, 0);
    RecordingPropulsor a("a", Vec3(0.2, 0, 0), Vec3::UnitX()),
        b("b", Vec3(0.1, 0, 0), Vec3::UnitX()), c("c", Vec3(0.0, 0, 0), Vec3::UnitX());
    const coupling::PropulsorAllocation equal(at(cg), {constant(Dof::surge, 12.0)},
                                              {{&a}, {&b}, {&c}});
    EXPECT_NEAR(a.thrust, 4.0, 1e-14);
    EXPECT_NEAR(b.thrust, 4.0, 1e-14);
    EXPECT_NEAR(c.thrust, 4.0, 1e-14);
    EXPECT_TRUE(equal.result().exact);

    coupling::AllocatedPropulsor pa{&a}, pb{&b};
    pb.weight = 3;
    const coupling::PropulsorAllocation weighted(at(cg), {constant(Dof::surge, 10.0)}, {pa, pb});
    std::printf("weights 1, 3: thrusts %.15g N, %.15g N\n", a.thrust, b.thrust);
    EXPECT_NEAR(a.thrust, 7.5, 1e-14);
    EXPECT_NEAR(b.thrust, 2.5, 1e-14);
}

TEST(PropulsorAllocation, TwinPropulsorsGiveSurgeAndYawWithinLimits) {
    const Vec3 cg(0, 0, 0);
    RecordingPropulsor p1("starboard", Vec3(-0.5, 0.1, 0), Vec3::UnitX()),
        p2("port", Vec3(-0.5, -0.1, 0), Vec3::UnitX());
    const std::vector<coupling::Demand> demands{constant(Dof::surge, 10.0),
                                                constant(Dof::yaw, 0.5)};
    const coupling::PropulsorAllocation twin(at(cg), demands, {{&p1}, {&p2}});
    std::printf("surge 10 N, yaw 0.5 N m: starboard %.15g N, port %.15g N\n", p1.thrust, p2.thrust);
    EXPECT_NEAR(p1.thrust, 2.5, 1e-13);
    EXPECT_NEAR(p2.thrust, 7.5, 1e-13);
    EXPECT_TRUE(twin.result().exact);
    EXPECT_NEAR(twin.result().achieved[5], 0.5, 1e-13);

    coupling::AllocatedPropulsor q2{&p2};
    q2.maxThrust = 6;
    const coupling::PropulsorAllocation limited(at(cg), demands, {{&p1}, q2});
    std::printf("port limited to 6 N: starboard %.15g N, port %.15g N\n", p1.thrust, p2.thrust);
    EXPECT_EQ(p2.thrust, 6.0);
    EXPECT_TRUE(limited.result().saturated[1]);
    EXPECT_FALSE(limited.result().exact);
    // the remainder (4 N, 0.5 - 0.6 = -0.1 N m) on the starboard one alone (column X = 1,
    // N = -0.1) in the least-squares sense: minimising (f - 4)^2 + (-0.1 f + 0.1)^2 gives
    // f = 4.01 / 1.01
    EXPECT_NEAR(p1.thrust, 4.01 / 1.01, 1e-12);
}

TEST(PropulsorAllocation, OnlyTheControlledRowsAndBodyAxes) {
    RecordingPropulsor off("off", Vec3(-0.4, 0.3, 0), Vec3::UnitX());
    const coupling::PropulsorAllocation one(at(Vec3::Zero()), {constant(Dof::surge, 3.0)},
                                            {{&off}});
    EXPECT_EQ(off.thrust, 3.0);
    EXPECT_TRUE(one.result().exact);
    EXPECT_NEAR(one.result().achieved[5], -0.9, 1e-15); // N = -y f, left as it comes

    // yawed 90 deg as built: body x is mesh y; a propulsor pushing along mesh y pushes along
    // body x, one pushing along mesh -x along body y
    RecordingPropulsor fwd("fwd", Vec3(2, 1, 0), Vec3::UnitY()),
        side("side", Vec3(2, 2, 0), -Vec3::UnitX());
    const coupling::PropulsorAllocation yawed(at(Vec3(2, 2, 0), 90),
                                              {constant(Dof::surge, 5.0), constant(Dof::sway, 2.0)},
                                              {{&fwd}, {&side}});
    std::printf("yawed body: fwd %.15g N, side %.15g N\n", fwd.thrust, side.thrust);
    EXPECT_NEAR(fwd.thrust, 5.0, 1e-13);
    EXPECT_NEAR(side.thrust, 2.0, 1e-13);
}

TEST(PropulsorAllocation, RefusesTwoDemandsOnADofAndSourcesWithoutALine) {
    RecordingPropulsor a("a", Vec3::Zero(), Vec3::UnitX()),
        none("none", Vec3::Zero(), Vec3::UnitX(), false);
    EXPECT_THROW(coupling::PropulsorAllocation(
                     at(Vec3::Zero()), {constant(Dof::surge, 1), constant(Dof::surge, 2)}, {{&a}}),
                 std::invalid_argument);
    EXPECT_THROW(
        coupling::PropulsorAllocation(at(Vec3::Zero()), {constant(Dof::surge, 1)}, {{&none}}),
        std::invalid_argument);
    EXPECT_THROW(coupling::PropulsorAllocation(at(Vec3::Zero()), {constant(Dof::surge, 1)}, {}),
                 std::invalid_argument);
}

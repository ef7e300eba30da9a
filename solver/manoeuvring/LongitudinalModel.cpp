#include "solver/manoeuvring/LongitudinalModel.hpp"

#include <cmath>

namespace freerun::manoeuvring {

LinearSystem longitudinalStateSpace(const VehicleConfig& c, double U0, double thetaE) {
    const HydroDerivatives& d = c.derivatives;
    const double h = 0.5 * c.density, L = c.length;
    const double h2 = h * L * L, h3 = h2 * L, h4 = h3 * L, h5 = h4 * L;
    const double m = c.mass, xg = c.cg.x(), zg = c.cg.z(), xb = c.cb.x(), zb = c.cb.z();
    const double W = m * c.gravity, B = c.density * c.gravity * c.displacedVolume;

    Eigen::Matrix3d M;
    M << m - h3 * d["Xudot"], 0, m * zg,                   //
        0, m - h3 * d["Zwdot"], -m * xg - h4 * d["Zqdot"], //
        m * zg, -m * xg - h4 * d["Mwdot"], c.inertia.y() - h5 * d["Mqdot"];

    // right-hand side on [u, w, q, θ]
    Eigen::Matrix<double, 3, 4> F = Eigen::Matrix<double, 3, 4>::Zero();
    F(0, 0) = 2 * h2 * d["Xuu"] * U0; // d(X'_uu u|u|)/du at U0 > 0
    F(0, 3) = -(W - B) * std::cos(thetaE);
    F(1, 1) = h2 * d["Zw"] * U0;
    F(1, 2) = h3 * d["Zq"] * U0 + m * U0;
    F(1, 3) = -(W - B) * std::sin(thetaE);
    F(2, 1) = h3 * d["Mw"] * U0;
    F(2, 2) = h4 * d["Mq"] * U0 - m * xg * U0;
    F(2, 3) = -(zg * W - zb * B) * std::cos(thetaE) + (xg * W - xb * B) * std::sin(thetaE);
    Eigen::Matrix<double, 3, 2> G;
    G << 0, 1,                      //
        h2 * d["Zds"] * U0 * U0, 0, //
        h3 * d["Mds"] * U0 * U0, 0;

    LinearSystem s;
    s.A = Eigen::MatrixXd::Zero(4, 4);
    s.B = Eigen::MatrixXd::Zero(4, 2);
    const auto lu = M.partialPivLu();
    s.A.topRows(3) = lu.solve(F);
    s.B.topRows(3) = lu.solve(G);
    s.A(3, 2) = 1; // θ̇ = q
    s.states = {"u", "w", "q", "theta"};
    s.inputs = {"stern_planes", "thrust"};
    return s;
}

} // namespace freerun::manoeuvring

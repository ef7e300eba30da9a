// Spalart-Allmaras one-equation model in the form the NASA Turbulence Modeling Resource
// documents as "SA" (turbmodels.larc.nasa.gov/spalart.html; Spalart & Allmaras 1994,
// La Recherche Aerospatiale 1, 5-21), incompressible, without the trip term ft1:
//
//   D nuTilda/Dt = cb1 (1 - ft2) S~ nuTilda - (cw1 fw - cb1/kappa^2 ft2) (nuTilda/d)^2
//                  + 1/sigma [div((nu + nuTilda) grad nuTilda) + cb2 |grad nuTilda|^2]
//   nu_t = nuTilda fv1,  fv1 = chi^3/(chi^3 + cv1^3),  chi = nuTilda/nu,
//   S~ = Omega + S_bar, S_bar = nuTilda fv2/(kappa^2 d^2), fv2 = 1 - chi/(1 + chi fv1),
//   with TMR note 1(c): S~ = Omega + Omega (cv2^2 Omega + cv3 S_bar)/((cv3 - 2 cv2) Omega
//   - S_bar) where S_bar < -cv2 Omega, so S~ stays positive;
//   fw = g [(1 + cw3^6)/(g^6 + cw3^6)]^(1/6), g = r + cw2 (r^6 - r),
//   r = min(nuTilda/(S~ kappa^2 d^2), 10),  ft2 = ct3 exp(-ct4 chi^2).
//
// Deck keys: turbulence.model: spalart_allmaras; turbulence.spalart_allmaras.ft2 (true =
// TMR "SA", false = "SA-noft2"); turbulence.freestream.nu_tilda_ratio (TMR: 3).
// Walls: nuTilda = 0. The wall treatment uses SA's own law of the wall (saUPlus), and
// wall cells take its inner-layer nuTilda = kappa u_tau y, so any first-cell y+ works.

#include "TurbulenceModel.hpp"

#include "solver/core/Threading.hpp"

#include <cmath>
#include <limits>

namespace freerun::turbulence {

using namespace core;

namespace {

// TMR "SA" constants
constexpr double cb1 = 0.1355, sigma = 2.0 / 3.0, cb2 = 0.622;
constexpr double cw2 = 0.3, cw3 = 2.0, cv1 = 7.1, ct3 = 1.2, ct4 = 0.5;
constexpr double cv2 = 0.7, cv3 = 0.9;
constexpr double cw1 = cb1 / (kappa * kappa) + (1.0 + cb2) / sigma;

class SpalartAllmaras final : public TurbulenceModel {
public:
    SpalartAllmaras(const Mesh& m, const TurbulenceSettings& s, const std::vector<PatchRole>& r,
                    std::vector<double> y)
        : TurbulenceModel(m, s, r, std::move(y), WallLaw::spalartAllmaras),
          nuTilda_(makeField("nuTilda", s.nuTildaRatio * s.nu, 0.0)) {
        registerField(nuTilda_);
    }

private:
    ScalarField nuTilda_;

    double fv1(double chi) const {
        const double c3 = chi * chi * chi;
        return c3 / (c3 + cv1 * cv1 * cv1);
    }

    std::vector<TransportResidual> solve(const VectorField&,
                                         const std::vector<Eigen::Matrix3d>& gradU,
                                         const std::vector<double>& phi,
                                         const core::TimeStep& ts) override {
        const Mesh& m = mesh_;
        const Label nc = m.nCells, nAll = m.nCellsWithGhosts();
        const double nu = s_.nu;
        const auto gradNt = grad_(nuTilda_);
        std::vector<double> Su(static_cast<std::size_t>(nc)), Sp(static_cast<std::size_t>(nc));
        parallelFor(nc, [&](Label c) {
            const double nt = nuTilda_.cells[c];
            const double d = std::max(y_[c], std::numeric_limits<double>::min());
            const double chi = nt / nu;
            const double f1 = fv1(chi);
            const double fv2 = 1.0 - chi / (1.0 + chi * f1);
            const double ft2 = s_.ft2 ? ct3 * std::exp(-ct4 * chi * chi) : 0.0;
            const int w = wall_.cellWallFace[static_cast<std::size_t>(c)];
            const double omega = w >= 0 ? wall_.wallGradient(c, nt * f1) : vorticity(gradU[c]);
            const double kd2 = kappa * kappa * d * d;
            const double sBar = nt * fv2 / kd2;
            const double sTilde = sBar >= -cv2 * omega
                                      ? omega + sBar
                                      : omega + omega * (cv2 * cv2 * omega + cv3 * sBar) /
                                                    ((cv3 - 2.0 * cv2) * omega - sBar);
            const double r = sTilde > 0 ? std::min(nt / (sTilde * kd2), 10.0) : 10.0;
            const double g = r + cw2 * (std::pow(r, 6) - r);
            const double cw36 = std::pow(cw3, 6);
            const double fw = g * std::pow((1.0 + cw36) / (std::pow(g, 6) + cw36), 1.0 / 6.0);
            const double production = cb1 * (1.0 - ft2) * sTilde * nt;
            const double destruction = (cw1 * fw - cb1 / (kappa * kappa) * ft2) / (d * d);
            // production explicit, destruction implicit (nuTilda^2/d^2 = (nuTilda/d^2) x)
            Su[c] = production + cb2 / sigma * gradNt[c].squaredNorm();
            Sp[c] = 0.0;
            if (destruction > 0)
                Sp[c] = -destruction * nt;
            else
                Su[c] -= destruction * nt * nt;
        });
        std::vector<double> gamma(static_cast<std::size_t>(nAll));
        parallelFor(nAll, [&](Label c) { gamma[c] = (nu + nuTilda_.cells[c]) / sigma; });
        // wall cells take SA's inner-layer solution nuTilda = kappa u_tau y (Allmaras et al.
        // 2012), exact in the sublayer and the log layer alike: the wall-function value of
        // nuTilda. Solving for it there instead lets the steep fw(r) of a coarse wall cell
        // flip between two states from one iteration to the next.
        const auto& wallCells = wall_.wallCells;
        std::vector<double> wallValues(wallCells.size());
        for (std::size_t i = 0; i < wallCells.size(); ++i) {
            const auto w = static_cast<std::size_t>(
                wall_.cellWallFace[static_cast<std::size_t>(wallCells[i])]);
            wallValues[i] = kappa * wall_.uTau[w] * wall_.y[w];
        }
        return {solveTransport(nuTilda_, gradNt, 0, phi, faceDiffusivity(gamma, nu / sigma), Su, Sp,
                               ts, 0.0, wallCells, wallValues)};
    }

    void computeViscosity(const VectorField&, const std::vector<Eigen::Matrix3d>&) override {
        for (Label c = 0; c < mesh_.nCells; ++c) {
            const double nt = nuTilda_.cells[c];
            nut_[c] = nt * fv1(nt / s_.nu);
        }
    }
};

} // namespace

const MakeModel makeSpalartAllmaras = makeModel<SpalartAllmaras>;

} // namespace freerun::turbulence

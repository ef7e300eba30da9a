// Menter SST k-omega in the form the NASA Turbulence Modeling Resource documents as
// "SST-2003" (turbmodels.larc.nasa.gov/sst.html; Menter, Kuntz & Langtry 2003, "Ten years
// of industrial experience with the SST turbulence model"), incompressible:
//
//   Dk/Dt     = P - beta* omega k + div((nu + sigma_k nu_t) grad k)
//   Domega/Dt = gamma/nu_t P - beta omega^2 + div((nu + sigma_w nu_t) grad omega)
//               + 2 (1 - F1) sigma_w2 / omega grad k . grad omega
//   P = min(nu_t S^2, 10 beta* omega k)       (the SST-2003 production limiter)
//   nu_t = a1 k / max(a1 omega, S F2)         (S = strain rate magnitude, SST-2003)
//   F1 = tanh(arg1^4), arg1 = min(max(sqrt(k)/(beta* omega d), 500 nu/(d^2 omega)),
//                                4 sigma_w2 k/(CD_kw d^2)),
//   CD_kw = max(2 sigma_w2 / omega grad k . grad omega, 1e-10),
//   F2 = tanh(arg2^2), arg2 = max(2 sqrt(k)/(beta* omega d), 500 nu/(d^2 omega)),
//   constants phi = F1 phi1 + (1 - F1) phi2 with set 1 (sigma_k, sigma_w, beta, gamma) =
//   (0.85, 0.5, 0.075, 5/9), set 2 = (1, 0.856, 0.0828, 0.44), beta* = 0.09, a1 = 0.31.
// "SST-V" (TMR: the original SST of Menter 1994, AIAA J. 32(8), with the production from
// the vorticity magnitude, P = nu_t Omega^2) differs from SST-2003 in four places:
//   gamma_1,2 = beta_1,2/beta* - sigma_w1,2 kappa^2/sqrt(beta*) (0.5532, 0.4403; so that
//   the inner layer has kappa = 0.41 exactly), the production limiter 20 beta* omega k,
//   CD_kw floor 1e-20, and nu_t = a1 k / max(a1 omega, Omega F2).
//
// Deck keys: turbulence.model: sst; turbulence.sst.variant (sst_2003 | sst_v);
// turbulence.freestream.intensity and .viscosity_ratio (TMR: k = 9e-9 a^2 and
// omega = 1e-6 a^2/nu at Mach 0.2, i.e. 0.0387 % and nu_t/nu = 0.009).
// Walls: k = 0, and omega of each wall cell is Menter's blend of the viscous-sublayer and
// log-layer values, sqrt(omega_vis^2 + omega_log^2), omega_vis = 6 nu/(beta1 y^2),
// omega_log = u_tau/(sqrt(beta*) kappa y) (Menter et al. 2003, automatic wall treatment).

#include "TurbulenceModel.hpp"

#include "solver/core/Threading.hpp"

#include <cmath>
#include <limits>

namespace freerun::turbulence {

using namespace core;

namespace {

constexpr double sigmaK1 = 0.85, sigmaW1 = 0.5, beta1 = 0.075;
constexpr double sigmaK2 = 1.0, sigmaW2 = 0.856, beta2 = 0.0828;
constexpr double betaStar = 0.09, a1 = 0.31;

/// The constants where SST-2003 and SST-V (the 1994 model) differ.
struct SstVariant {
    double gamma1, gamma2, limiter, cdFloor;
    bool vorticity; ///< production and nu_t from |Omega| instead of |S|
};
constexpr SstVariant sst2003{5.0 / 9.0, 0.44, 10.0, 1e-10, false};
// gamma = beta/beta* - sigma_w kappa^2 / sqrt(beta*) with kappa = 0.41 (Menter 1994)
constexpr SstVariant sstV{0.075 / 0.09 - 0.5 * 0.41 * 0.41 / 0.3,
                          0.0828 / 0.09 - 0.856 * 0.41 * 0.41 / 0.3, 20.0, 1e-20, true};

class KOmegaSST final : public TurbulenceModel {
public:
    KOmegaSST(const Mesh& m, const TurbulenceSettings& s, const std::vector<PatchRole>& r,
              std::vector<double> y)
        : TurbulenceModel(m, s, r, std::move(y)), k_(makeField("k", kInf(s), 0.0)),
          omega_(makeField("omega", kInf(s) / (s.viscosityRatio * s.nu),
                           std::numeric_limits<double>::quiet_NaN())),
          F1_(static_cast<std::size_t>(m.nCellsWithGhosts()), 1.0) {
        registerField(k_);
        registerField(omega_);
    }

private:
    ScalarField k_, omega_;
    std::vector<double> F1_;

    static double kInf(const TurbulenceSettings& s) {
        const double u = s.intensity * s.speed;
        return 1.5 * u * u;
    }
    double blend(Label c, double phi1, double phi2) const {
        return F1_[c] * phi1 + (1.0 - F1_[c]) * phi2;
    }
    const SstVariant& v_ = s_.sstV ? sstV : sst2003;
    double rate(const Eigen::Matrix3d& G) const {
        return v_.vorticity ? vorticity(G) : strainRate(G);
    }

    std::vector<TransportResidual> solve(const VectorField&,
                                         const std::vector<Eigen::Matrix3d>& gradU,
                                         const std::vector<double>& phi,
                                         const core::TimeStep& ts) override {
        const Mesh& m = mesh_;
        const Label nc = m.nCells, nAll = m.nCellsWithGhosts();
        const double nu = s_.nu;
        // also the gradients of the transport equations: omega's is solved before k changes
        const auto gradK = grad_(k_);
        const auto gradW = grad_(omega_);
        std::vector<double> SuK(static_cast<std::size_t>(nc)), SpK(SuK.size()), SuW(SuK.size()),
            SpW(SuK.size());
        parallelFor(nc, [&](Label c) {
            const double k = k_.cells[c], w = omega_.cells[c];
            const double d = std::max(y_[c], std::numeric_limits<double>::min());
            const double kw = gradK[c].dot(gradW[c]);
            const double cdkw = std::max(2.0 * sigmaW2 / w * kw, v_.cdFloor);
            const double sqk = std::sqrt(k);
            const double arg1 =
                std::min(std::max(sqk / (betaStar * w * d), 500.0 * nu / (d * d * w)),
                         4.0 * sigmaW2 * k / (cdkw * d * d));
            F1_[c] = std::tanh(std::pow(arg1, 4));
            const double nut = nut_[c];
            const int wf = wall_.cellWallFace[static_cast<std::size_t>(c)];
            // in wall cells the wall-normal gradient of the constant-stress layer
            const double S = wf >= 0 ? wall_.wallGradient(c, nut) : rate(gradU[c]);
            const double P = std::min(nut * S * S, v_.limiter * betaStar * w * k);
            SuK[c] = P;
            SpK[c] = -betaStar * w;
            const double beta = blend(c, beta1, beta2), gamma = blend(c, v_.gamma1, v_.gamma2);
            // gamma/nu_t P = gamma S^2 unless the limiter acts
            SuW[c] = nut > 0 ? gamma * P / nut : gamma * S * S;
            SpW[c] = -beta * w;
            const double cross = 2.0 * (1.0 - F1_[c]) * sigmaW2 / w * kw;
            if (cross > 0)
                SuW[c] += cross;
            else
                SpW[c] += cross / w;
        });
        m.halo.exchange(F1_);
        std::vector<double> gk(static_cast<std::size_t>(nAll)), gw(gk.size());
        parallelFor(nAll, [&](Label c) {
            gk[c] = nu + blend(c, sigmaK1, sigmaK2) * nut_[c];
            gw[c] = nu + blend(c, sigmaW1, sigmaW2) * nut_[c];
        });
        // omega of the wall cells: the blend of the sublayer and log-layer values
        std::vector<Label> wallCells = wall_.wallCells;
        std::vector<double> wallOmega(wallCells.size());
        for (std::size_t i = 0; i < wallCells.size(); ++i) {
            const Label c = wallCells[i];
            const auto wf =
                static_cast<std::size_t>(wall_.cellWallFace[static_cast<std::size_t>(c)]);
            const double yc = wall_.y[wf];
            const double wVis = 6.0 * nu / (beta1 * yc * yc);
            const double wLog = wall_.uTau[wf] / (std::sqrt(betaStar) * kappa * yc);
            wallOmega[i] = std::sqrt(wVis * wVis + wLog * wLog);
        }
        const double wFloor = 1e-12 * kInf(s_) / (s_.viscosityRatio * nu);
        std::vector<TransportResidual> res;
        res.push_back(solveTransport(omega_, gradW, 1, phi, faceDiffusivity(gw, nu), SuW, SpW, ts,
                                     wFloor, wallCells, wallOmega));
        res.push_back(
            solveTransport(k_, gradK, 0, phi, faceDiffusivity(gk, nu), SuK, SpK, ts, 0.0));
        return res;
    }

    void computeViscosity(const VectorField&, const std::vector<Eigen::Matrix3d>& gradU) override {
        const Mesh& m = mesh_;
        const double nu = s_.nu;
        parallelFor(m.nCells, [&](Label c) {
            const double k = k_.cells[c], w = omega_.cells[c];
            const double d = std::max(y_[c], std::numeric_limits<double>::min());
            const double arg2 =
                std::max(2.0 * std::sqrt(k) / (betaStar * w * d), 500.0 * nu / (d * d * w));
            const double F2 = std::tanh(arg2 * arg2);
            nut_[c] = a1 * k / std::max(a1 * w, rate(gradU[c]) * F2);
        });
    }
};

} // namespace

const MakeModel makeKOmegaSST = makeModel<KOmegaSST>;

} // namespace freerun::turbulence

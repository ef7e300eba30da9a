#pragma once
// RANS closures behind one interface: a model transports its own fields (nuTilda, or k and
// omega) from the flow's velocity and face fluxes, and returns the eddy viscosity the
// momentum equation uses, including the wall-function value on wall faces (all-y+ wall
// treatment, WallTreatment.hpp).
//
// The models are listed by deck name in TurbulenceModel.cpp (`turbulenceModels()`); a model
// is one file (SpalartAllmaras.cpp, KOmegaSST.cpp) with its constants and their source.
// Nothing here depends on the flow solver: the app passes U and phi in and the eddy
// viscosity out (dependencies app -> {flow, turbulence} -> core).

#include "WallTreatment.hpp"

#include "solver/core/Field.hpp"
#include "solver/core/Gradient.hpp"
#include "solver/core/LinearSolver.hpp"
#include "solver/core/Operators.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace freerun::turbulence {

using core::Label;
using core::Mesh;
using core::ScalarField;
using core::Vec3;
using core::VectorField;

/// What a mesh patch is for the turbulence fields, from the flow's boundary condition.
enum class PatchRole {
    wall, ///< no-slip wall: model wall conditions and the wall treatment
    /// inlets and outlets: free-stream values on the faces the flow enters by, zero
    /// gradient on those it leaves by. Fixed values on outflow faces (a velocity inlet over a
    /// whole far-field sphere) would be convected in from downstream: the upwind matrix then
    /// has a negative source there, and omega in a wake reaching the far field went negative
    /// every iteration (clipped by the floor, so the residual stalled).
    freestream,
    zeroGradient, ///< symmetry, slip, zero-gradient patches
    empty,        ///< the unused direction of a 2-D case (and cyclic: merged into the mesh)
};

struct TurbulenceSettings {
    std::string model = "none"; ///< deck name: none | spalart_allmaras | sst
    double nu = 1e-6;           ///< molecular kinematic viscosity, m^2/s
    // Spalart-Allmaras
    bool ft2 = true; ///< the trip term's ft2 (TMR "SA"; false = "SA-noft2")
    // SST
    bool sstV = false; ///< TMR "SST-V" (Menter 1994, vorticity production) instead of "SST-2003"
    // free stream (TMR defaults, see the deck schema)
    double nuTildaRatio = 3.0;     ///< SA: nuTilda / nu
    double intensity = 3.873e-4;   ///< SST: sqrt(2k/3) / U
    double viscosityRatio = 0.009; ///< SST: nu_t / nu
    double speed = 1.0;            ///< free-stream speed that `intensity` refers to, m/s
    // numerics
    double relaxation = 0.7;
    core::SolverSettings linear{"bicgstab", "ilu", 1e-14, 0.01, 200};
    core::ConvectionScheme convection = core::ConvectionScheme::upwind;
    core::GradientMethod gradient = core::GradientMethod::leastSquares;
};

/// Initial normalised residual of one transported field in one iteration.
struct TransportResidual {
    std::string field;
    double residual = 0;
    int iterations = 0;
};

class TurbulenceModel {
public:
    TurbulenceModel(const Mesh& mesh, TurbulenceSettings settings,
                    const std::vector<PatchRole>& roles, std::vector<double> wallDistance,
                    WallLaw law = WallLaw::spalding);
    virtual ~TurbulenceModel() = default;

    const Mesh& mesh() const { return mesh_; }
    const TurbulenceSettings& settings() const { return s_; }

    /// One steady iteration (ts.dt = 0) or one time step ts: solves the model's equations
    /// with the current U and face fluxes, then updates the eddy viscosity. `gradU`, if
    /// given, receives the model's grad U (gradientScheme()), for the flow's next outer
    /// iteration, which starts from the same U.
    std::vector<TransportResidual> correct(const VectorField& U, const std::vector<double>& phi,
                                           const core::TimeStep& ts = {},
                                           std::vector<Eigen::Matrix3d>* gradU = nullptr);
    /// The scheme of the model's gradients (of U and of the transported fields).
    const core::GradientScheme& gradientScheme() const { return grad_; }
    /// Transient runs: keep the present fields as the old time levels (before a step).
    void storeOldTime();

    /// Eddy viscosity nu_t (m^2/s) per cell, owned and ghost.
    const std::vector<double>& nut() const { return nut_; }
    /// nu_t per boundary face as momentum sees it: the wall-function value on walls, the
    /// owner's value elsewhere.
    const std::vector<double>& nutBoundary() const { return nutBoundary_; }
    const WallTreatment& wall() const { return wall_; }
    const std::vector<double>& wallDistance() const { return y_; }

    /// The transported fields (for output and checkpoints), with their old time levels.
    std::vector<ScalarField*> fields();
    std::vector<std::vector<double>*> oldFields();
    /// A restart: the eddy viscosity as saved (the fields are set through fields() and
    /// oldFields()); the wall treatment is brought up to date with U.
    void setViscosity(std::vector<double> nutCells, std::vector<double> nutBoundary,
                      const VectorField& U);
    /// nu_t from the present fields (also after initial values were set).
    void updateViscosity(const VectorField& U);

    /// Sources of the transported fields from outside the model (momentum sources that
    /// also act on turbulence, sources::MomentumSource::addTurbulence): called with the
    /// field's name and its explicit Su (per unit volume) and implicit Sp (<= 0) per owned
    /// cell, to add to them, every time the field is solved. None by default.
    using ExternalSource = std::function<void(const std::string& field, std::vector<double>& Su,
                                              std::vector<double>& Sp)>;
    void setExternalSource(ExternalSource s) { external_ = std::move(s); }
    /// The walls' angular velocities per boundary face, for the wall treatment's slip
    /// (WallTreatment::setWallAngularVelocity); must outlive the model.
    void setWallAngularVelocity(const std::vector<Vec3>* omega) {
        wall_.setWallAngularVelocity(omega);
    }

protected:
    const Mesh& mesh_;
    TurbulenceSettings s_;
    std::vector<PatchRole> roles_;
    std::vector<double> y_; ///< wall distance per cell (owned and ghost), m
    /// Mesh::shapeVersion y_ holds for: a rigid motion of the whole mesh keeps the wall
    /// distance (the walls move with it), a mesh that changes shape would need it anew.
    std::uint64_t shapeVersion_ = 0;
    core::GradientScheme grad_;
    WallTreatment wall_;
    std::vector<double> nut_, nutBoundary_;
    std::vector<ScalarField*> fields_;
    std::vector<std::vector<double>> old_, oldOld_;
    ExternalSource external_;

    /// A transported scalar with the model's boundary conditions: `wallValue` on walls,
    /// `freestream` on inlets and for outlet backflow.
    ScalarField makeField(const std::string& name, double freestream, double wallValue);
    void registerField(ScalarField& f);

    /// The model's equations, once per iteration.
    virtual std::vector<TransportResidual> solve(const VectorField& U,
                                                 const std::vector<Eigen::Matrix3d>& gradU,
                                                 const std::vector<double>& phi,
                                                 const core::TimeStep& ts) = 0;
    /// nu_t per owned cell from the model's fields.
    virtual void computeViscosity(const VectorField& U,
                                  const std::vector<Eigen::Matrix3d>& gradU) = 0;

    /// The transport equation ddt(x) + div(phi x) - div(gamma grad x) = Su + Sp x of a
    /// field, with Su (explicit, per unit volume) and Sp <= 0 (implicit) per cell; cells
    /// listed in `fixedCells` take `fixedValues` (e.g. omega next to walls). Relaxed,
    /// solved, then bounded below by `floor`. `gradX` is grad_(x) of the present x, which
    /// the model has already taken for its sources.
    TransportResidual solveTransport(ScalarField& x, const std::vector<Vec3>& gradX,
                                     std::size_t fieldIndex, const std::vector<double>& phi,
                                     const std::vector<double>& gammaFace,
                                     const std::vector<double>& Su, const std::vector<double>& Sp,
                                     const core::TimeStep& ts, double floor,
                                     const std::vector<Label>& fixedCells = {},
                                     const std::vector<double>& fixedValues = {});

    /// gamma at every face from per-cell values (owned and ghost): linear inside; on
    /// boundary faces `wallValue` on walls, the owner's value elsewhere.
    std::vector<double> faceDiffusivity(const std::vector<double>& cellGamma,
                                        double wallValue) const;

private:
    void finishViscosity();
};

/// |S| = sqrt(2 S_ij S_ij) (strain rate) and |Omega| = sqrt(2 W_ij W_ij) (vorticity) of a
/// velocity gradient G(i,j) = du_j/dx_i.
double strainRate(const Eigen::Matrix3d& G);
double vorticity(const Eigen::Matrix3d& G);

struct TurbulenceModelType {
    std::string name;
    std::string doc;
    std::function<std::unique_ptr<TurbulenceModel>(
        const Mesh&, const TurbulenceSettings&, const std::vector<PatchRole>&, std::vector<double>)>
        make;
};

/// The models by deck name (without "none").
const std::vector<TurbulenceModelType>& turbulenceModels();
/// Creates the model of settings.model; throws std::invalid_argument for an unknown name.
std::unique_ptr<TurbulenceModel> makeTurbulenceModel(const Mesh& mesh,
                                                     const TurbulenceSettings& settings,
                                                     const std::vector<PatchRole>& roles,
                                                     std::vector<double> wallDistance);

/// A model's factory (each model file defines its own with makeModel<Model>).
using MakeModel = std::unique_ptr<TurbulenceModel> (*)(const Mesh&, const TurbulenceSettings&,
                                                       const std::vector<PatchRole>&,
                                                       std::vector<double>);
template <class Model>
std::unique_ptr<TurbulenceModel> makeModel(const Mesh& m, const TurbulenceSettings& s,
                                           const std::vector<PatchRole>& roles,
                                           std::vector<double> wallDistance) {
    return std::make_unique<Model>(m, s, roles, std::move(wallDistance));
}
extern const MakeModel makeSpalartAllmaras; ///< SpalartAllmaras.cpp
extern const MakeModel makeKOmegaSST;       ///< KOmegaSST.cpp

} // namespace freerun::turbulence

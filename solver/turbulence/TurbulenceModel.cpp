#include "TurbulenceModel.hpp"

#include "solver/core/Threading.hpp"

#include <cmath>
#include <stdexcept>

namespace freerun::turbulence {

using namespace core;

double strainRate(const Eigen::Matrix3d& G) {
    const Eigen::Matrix3d S = 0.5 * (G + G.transpose());
    return std::sqrt(2.0 * S.squaredNorm());
}

double vorticity(const Eigen::Matrix3d& G) {
    const Eigen::Matrix3d W = 0.5 * (G - G.transpose());
    return std::sqrt(2.0 * W.squaredNorm());
}

namespace {
std::vector<std::size_t> wallPatchesOf(const std::vector<PatchRole>& roles) {
    std::vector<std::size_t> w;
    for (std::size_t p = 0; p < roles.size(); ++p)
        if (roles[p] == PatchRole::wall) w.push_back(p);
    return w;
}
} // namespace

TurbulenceModel::TurbulenceModel(const Mesh& mesh, TurbulenceSettings settings,
                                 const std::vector<PatchRole>& roles,
                                 std::vector<double> wallDistance, WallLaw law)
    : mesh_(mesh), s_(std::move(settings)), roles_(roles), y_(std::move(wallDistance)),
      shapeVersion_(mesh.shapeVersion), grad_(mesh, s_.gradient),
      wall_(mesh, wallPatchesOf(roles), s_.nu, law),
      nut_(static_cast<std::size_t>(mesh.nCellsWithGhosts()), 0.0),
      nutBoundary_(static_cast<std::size_t>(mesh.nFaces() - mesh.nInternalFaces()), 0.0) {
    if (roles_.size() != mesh.patches.size())
        throw std::invalid_argument("turbulence: one patch role per mesh patch expected");
    if (y_.size() != static_cast<std::size_t>(mesh.nCellsWithGhosts()))
        throw std::invalid_argument("turbulence: one wall distance per cell expected");
}

ScalarField TurbulenceModel::makeField(const std::string& name, double freestream,
                                       double wallValue) {
    ScalarField f(name, mesh_, freestream);
    for (std::size_t p = 0; p < mesh_.patches.size(); ++p) {
        switch (roles_[p]) {
        case PatchRole::wall:
            if (std::isnan(wallValue))
                f.setPatch(p, BcKind::zeroGradient);
            else
                f.setPatch(p, BcKind::fixedValue, wallValue);
            break;
        case PatchRole::freestream:
            f.setPatch(p, BcKind::inletOutlet, freestream);
            break;
        case PatchRole::zeroGradient:
            f.setPatch(p, BcKind::zeroGradient);
            break;
        case PatchRole::empty:
            break; // VolField made empty patches `empty`
        }
    }
    return f;
}

void TurbulenceModel::registerField(ScalarField& f) {
    fields_.push_back(&f);
    old_.push_back(f.cells);
    oldOld_.push_back(f.cells);
}

std::vector<ScalarField*> TurbulenceModel::fields() {
    return fields_;
}

std::vector<std::vector<double>*> TurbulenceModel::oldFields() {
    std::vector<std::vector<double>*> v;
    for (std::size_t i = 0; i < old_.size(); ++i) {
        v.push_back(&old_[i]);
        v.push_back(&oldOld_[i]);
    }
    return v;
}

void TurbulenceModel::storeOldTime() {
    for (std::size_t i = 0; i < fields_.size(); ++i) {
        oldOld_[i] = old_[i];
        old_[i] = fields_[i]->cells;
    }
}

std::vector<TransportResidual> TurbulenceModel::correct(const VectorField& U,
                                                        const std::vector<double>& phi,
                                                        const core::TimeStep& ts,
                                                        std::vector<Eigen::Matrix3d>* gradUOut) {
    if (mesh_.shapeVersion != shapeVersion_)
        throw std::logic_error("turbulence: the mesh changed shape since the wall distance was "
                               "computed (only rigid motion of the whole mesh is supported)");
    auto gradU = grad_(U);
    wall_.update(U);
    auto res = solve(U, gradU, phi, ts);
    computeViscosity(U, gradU);
    finishViscosity();
    if (gradUOut) *gradUOut = std::move(gradU);
    return res;
}

void TurbulenceModel::updateViscosity(const VectorField& U) {
    for (ScalarField* f : fields_) {
        f->updateGhosts();
        f->correctBoundary();
    }
    const auto gradU = grad_(U);
    wall_.update(U);
    computeViscosity(U, gradU);
    finishViscosity();
}

void TurbulenceModel::setViscosity(std::vector<double> nutCells, std::vector<double> nutBoundary,
                                   const VectorField& U) {
    if (nutCells.size() != nut_.size() || nutBoundary.size() != nutBoundary_.size())
        throw std::invalid_argument("turbulence: eddy viscosity of the wrong size");
    nut_ = std::move(nutCells);
    nutBoundary_ = std::move(nutBoundary);
    wall_.update(U);
}

void TurbulenceModel::finishViscosity() {
    mesh_.halo.exchange(nut_);
    const Label ni = mesh_.nInternalFaces();
    for (Label f = ni; f < mesh_.nFaces(); ++f) nutBoundary_[f - ni] = nut_[mesh_.owner[f]];
    for (std::size_t i = 0; i < wall_.faces.size(); ++i)
        nutBoundary_[wall_.faces[i] - ni] = wall_.nutWall[i];
}

std::vector<double> TurbulenceModel::faceDiffusivity(const std::vector<double>& g,
                                                     double wallValue) const {
    const Mesh& m = mesh_;
    const Label ni = m.nInternalFaces(), nf = m.nFaces();
    std::vector<double> gf(static_cast<std::size_t>(nf));
    parallelFor(ni, [&](Label f) {
        const double w = m.weight[f];
        gf[f] = w * g[m.owner[f]] + (1 - w) * g[m.neighbour[f]];
    });
    for (Label f = ni; f < nf; ++f) {
        const auto p = static_cast<std::size_t>(m.boundaryFacePatch[f - ni]);
        gf[f] = roles_[p] == PatchRole::wall ? wallValue : g[m.owner[f]];
    }
    return gf;
}

namespace {
// Cells with prescribed values (OpenFOAM's setValues): the row becomes diag x = diag value,
// and every neighbour row moves its coefficient times the value to the source, so the
// matrix keeps its pattern and the prescribed cells act as Dirichlet data.
void setValues(FvMatrix<double>& eqn, const std::vector<Label>& cells,
               const std::vector<double>& values) {
    const Mesh& m = eqn.A.mesh();
    std::vector<double> fixed(static_cast<std::size_t>(m.nCellsWithGhosts()), 0.0),
        value(fixed.size(), 0.0);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        fixed[cells[i]] = 1.0;
        value[cells[i]] = values[i];
    }
    m.halo.exchange(fixed);
    m.halo.exchange(value);
    auto& A = eqn.A;
    const Label nc = m.nCells;
    for (Label f = 0; f < m.nInternalFaces(); ++f) {
        const Label o = m.owner[f], n = m.neighbour[f];
        const bool fo = fixed[o] > 0, fn = fixed[n] > 0;
        if (!fo && !fn) continue;
        if (fn && !fo) eqn.source[o] -= A.upper[f] * value[n];
        if (fo && !fn && n < nc) eqn.source[n] -= A.lower[f] * value[o];
        A.upper[f] = 0.0;
        A.lower[f] = 0.0;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const Label c = cells[i];
        eqn.source[c] = A.diag[c] * values[i];
    }
}
} // namespace

TransportResidual TurbulenceModel::solveTransport(
    ScalarField& x, const std::vector<Vec3>& gradX, std::size_t fieldIndex,
    const std::vector<double>& phi, const std::vector<double>& gammaFace,
    const std::vector<double>& Su, const std::vector<double>& Sp, const core::TimeStep& ts,
    double floor, const std::vector<Label>& fixedCells, const std::vector<double>& fixedValues) {
    const Mesh& m = mesh_;
    const Label nc = m.nCells;
    FvMatrix<double> eqn =
        fvm::div(phi, x, s_.convection, gradX) - fvm::laplacian(gammaFace, x, gradX);
    if (ts.transient()) eqn += fvm::ddt(x, old_[fieldIndex], oldOld_[fieldIndex], ts);
    // div(phi x) - x div(phi): the convection of an incompressible flow, bounded while the
    // iterations have not yet made div(phi) zero
    const std::vector<double> divPhi = fvc::div(m, phi);
    parallelFor(nc, [&](Label c) {
        eqn.A.diag[c] += eqn.bDiag[c] - divPhi[c] - m.V[c] * Sp[c];
        eqn.bDiag[c] = 0.0;
        eqn.source[c] += m.V[c] * Su[c];
    });
    if (external_) {
        std::vector<double> su(static_cast<std::size_t>(nc), 0.0), sp(su);
        external_(x.name(), su, sp);
        parallelFor(nc, [&](Label c) {
            eqn.A.diag[c] -= m.V[c] * sp[c];
            eqn.source[c] += m.V[c] * su[c];
        });
    }
    eqn.relax(s_.relaxation, x.cells);
    if (!fixedCells.empty()) setValues(eqn, fixedCells, fixedValues);
    SolverStats st;
    try {
        st = core::solve(eqn.A, x.cells, eqn.source, s_.linear);
    } catch (const SolverError& e) {
        throw SolverError("turbulence equation " + x.name() + ": " + e.what(), e.row());
    }
    // bound from below as OpenFOAM's bound(): a value under the floor (an undershoot of the
    // deferred correction, where omega varies as 1/y^2) takes the average of its
    // neighbours' values above the floor, so it stays near its surroundings instead of
    // dropping to the floor, where nu_t = k/omega and the 1/omega terms would blow up
    const std::vector<double> solved = x.cells;
    parallelFor(nc, [&](Label c) {
        if (solved[c] >= floor) return;
        double sum = 0;
        int count = 0;
        forEachCellFace(m, c, [&](Label f, bool owned) {
            if (f >= m.nInternalFaces()) return;
            const double v = solved[owned ? m.neighbour[f] : m.owner[f]];
            if (v > floor) {
                sum += v;
                ++count;
            }
        });
        x.cells[c] = std::max(count > 0 ? sum / count : floor, floor);
    });
    x.updateGhosts();
    x.correctBoundary(&phi);
    return {x.name(), st.initialResidual, st.iterations};
}

const std::vector<TurbulenceModelType>& turbulenceModels() {
    static const std::vector<TurbulenceModelType> models{
        {"spalart_allmaras",
         "Spalart-Allmaras one-equation model, NASA TMR \"SA\" form (ft2 selectable).",
         makeSpalartAllmaras},
        {"sst", "Menter SST k-omega, NASA TMR \"SST-2003\" form (SST-V production selectable).",
         makeKOmegaSST},
    };
    return models;
}

std::unique_ptr<TurbulenceModel> makeTurbulenceModel(const Mesh& mesh,
                                                     const TurbulenceSettings& settings,
                                                     const std::vector<PatchRole>& roles,
                                                     std::vector<double> wallDistance) {
    for (const auto& t : turbulenceModels())
        if (t.name == settings.model) return t.make(mesh, settings, roles, std::move(wallDistance));
    throw std::invalid_argument("unknown turbulence model '" + settings.model + "'");
}

} // namespace freerun::turbulence

#include "BoundaryConditions.hpp"

#include <stdexcept>

namespace freerun::flow {

using core::BcKind;
using mesh::PatchType;

namespace {

// Fixed static pressure p (Pa) as kinematic p_rgh on each face of the patch.
void fixPressure(IncompressibleFlow& fl, std::size_t patch, double pStatic) {
    const Mesh& m = fl.mesh();
    const auto& pa = m.patches[patch];
    const auto& s = fl.settings();
    fl.p.setPatch(patch, BcKind::fixedValue);
    for (Label i = 0; i < pa.size; ++i) {
        const Label f = pa.start + i;
        fl.p.patches[patch].value[static_cast<std::size_t>(i)] =
            pStatic / s.density - s.gravity.dot(m.Cf[f] - s.referencePoint);
    }
}

void wall(IncompressibleFlow& fl, std::size_t p, const BoundarySpec& b) {
    fl.U.setPatch(p, BcKind::fixedValue, b.velocity);
    fl.p.setPatch(p, BcKind::zeroGradient);
}
void velocityInlet(IncompressibleFlow& fl, std::size_t p, const BoundarySpec& b) {
    fl.U.setPatch(p, BcKind::fixedValue, b.velocity);
    fl.p.setPatch(p, BcKind::zeroGradient);
}
void pressureOutlet(IncompressibleFlow& fl, std::size_t p, const BoundarySpec& b) {
    fl.U.setPatch(p, BcKind::inletOutlet);
    fixPressure(fl, p, b.pressure.value_or(0.0));
}
void symmetry(IncompressibleFlow& fl, std::size_t p, const BoundarySpec&) {
    fl.U.setPatch(p, BcKind::symmetry);
    fl.p.setPatch(p, BcKind::zeroGradient);
}
void zeroGradient(IncompressibleFlow& fl, std::size_t p, const BoundarySpec&) {
    fl.U.setPatch(p, BcKind::zeroGradient);
    fl.p.setPatch(p, BcKind::zeroGradient);
}
void fixedValue(IncompressibleFlow& fl, std::size_t p, const BoundarySpec& b) {
    fl.U.setPatch(p, BcKind::fixedValue, b.velocity);
    if (b.pressure)
        fixPressure(fl, p, *b.pressure);
    else
        fl.p.setPatch(p, BcKind::zeroGradient);
}
void coupled(IncompressibleFlow&, std::size_t, const BoundarySpec&) {
    // cyclic faces are internal faces; empty faces are skipped by every operator
}

} // namespace

const std::vector<BoundaryType>& boundaryTypes() {
    static const std::vector<BoundaryType> table{
        {"wall",
         "no-slip wall; moving if `velocity` is non-zero; zero-gradient pressure",
         {},
         wall},
        {"velocity_inlet", "fixed velocity; zero-gradient pressure", {}, velocityInlet},
        {"pressure_outlet",
         "fixed static pressure; zero-gradient velocity, inflow limited to the normal component",
         {},
         pressureOutlet},
        {"symmetry", "symmetry plane: no normal velocity, zero tangential stress", {}, symmetry},
        {"slip", "free-slip wall (same as symmetry)", {}, symmetry},
        {"zero_gradient", "zero normal gradient of velocity and pressure", {}, zeroGradient},
        {"fixed_value",
         "fixed velocity, and fixed pressure where `pressure` is given",
         {},
         fixedValue},
        {"cyclic", "periodic pair (the mesh patch must be cyclic)", {PatchType::cyclic}, coupled},
        {"empty",
         "the non-solved direction of a 2D mesh (the mesh patch must be empty)",
         {PatchType::empty},
         coupled},
    };
    return table;
}

const BoundaryType& boundaryType(const std::string& name) {
    for (const auto& t : boundaryTypes())
        if (t.name == name) return t;
    throw std::invalid_argument("unknown boundary type '" + name + "'");
}

bool boundaryFitsPatch(const BoundaryType& bc, mesh::PatchType pt, std::string& expected) {
    if (bc.patchTypes.empty()) {
        if (pt == PatchType::cyclic || pt == PatchType::empty) {
            expected = std::string("type ") + mesh::toString(pt) + " for a " + mesh::toString(pt) +
                       " mesh patch";
            return false;
        }
        return true;
    }
    for (auto t : bc.patchTypes)
        if (t == pt) return true;
    expected = std::string("a mesh patch of type ") + mesh::toString(bc.patchTypes.front());
    return false;
}

} // namespace freerun::flow

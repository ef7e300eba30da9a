#pragma once
// The discretisation uncertainty of manoeuvring derivatives: the same captive matrix fitted
// on three grids (`freerun captive` with captive.grids), and the grid convergence index of
// every derivative by the procedure of Gci.hpp (Celik et al. 2008). A derivative is a
// quantity like any other there: its three fitted values are phi1, phi2, phi3.

#include "CaptiveRegression.hpp"
#include "Gci.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace freerun::postproc {

struct DerivativeGci {
    std::string name; ///< as in vehicle files, e.g. "Yv"
    CaptiveEquation equation = CaptiveEquation::Y;
    GciResult result; ///< result.grids[i].phi is the value fitted on grid i + 1
};

/// The GCI of every derivative of `fits` (grid 1 the finest, one model on all three), with h,
/// cells and source of each grid from `grids` (their phi is ignored). A derivative whose
/// values give no GCI (divergent, degenerate) is returned with that convergence type and
/// NaN estimates, as gridConvergenceIndex gives it. Throws GciError as that does (h or known
/// cell counts not ordered fine to coarse), std::invalid_argument when the fits do not have
/// the same derivatives.
std::vector<DerivativeGci> derivativeGci(const std::array<CaptiveFit, 3>& fits,
                                         const std::array<GciGrid, 3>& grids,
                                         const GciOptions& options = {});

/// derivatives_gci.json: the method, `source`, the grids (source, cells, h), then per
/// derivative its equation, `values` [phi1, phi2, phi3] and `gci`, the whole result as
/// toJson(GciResult) gives it (fractions, NaN as null).
void writeDerivativeGciJson(const std::filesystem::path& path,
                            const std::vector<DerivativeGci>& gci, std::string_view source);

/// derivatives_gci.csv: one row a derivative with the columns derivative, phi1, phi2, phi3,
/// p, phi_ext21, gci_fine21_percent (GCI_fine21 in %) and convergence; an undefined value is
/// nan, as in freerun's other CSV files.
void writeDerivativeGciCsv(const std::filesystem::path& path,
                           const std::vector<DerivativeGci>& gci);

/// The same table as text for the console, with the grids' cells and refinement ratios.
std::string formatDerivativeGciTable(const std::vector<DerivativeGci>& gci);

} // namespace freerun::postproc

#pragma once
// The keys that set a wall's first cell height in a mesh deck, shared by the hull mesh
// (`mesh.first_cell_height`) and the propeller's prism layers (`mesh.layers.first_height`):
// the height itself, or `target_yplus` with `speed`, from which the mesh generator derives it
// (mesh::firstCellHeightForYPlus, a flat plate's skin friction). Exactly one of the two ways.

#include "solver/io/Schema.hpp"

#include <string>

namespace freerun::io {

class DeckNode;

/// The three optional fields, in the order the deck reference lists them.
struct FirstCellHeightFields {
    Field height, targetYPlus, speed;
};

/// `heightKey` (m) with `heightDoc`; `target_yplus` whose Reynolds number is
/// speed `reynoldsLength` / fluid.kinematic_viscosity; `speed` (m/s) with `speedDoc`.
FirstCellHeightFields firstCellHeightFields(const std::string& heightKey,
                                            const std::string& heightDoc,
                                            const std::string& reynoldsLength,
                                            const std::string& speedDoc);

/// Refuses a `block` with both or neither of `heightKey` and target_yplus (at `choiceNode`),
/// or with target_yplus and speed not together (at the one given). `path` is the block's key
/// path with its dot ("mesh.") for the expected text.
void checkFirstCellHeightChoice(const DeckNode& block, const DeckNode& choiceNode,
                                const std::string& heightKey, const std::string& path);

} // namespace freerun::io

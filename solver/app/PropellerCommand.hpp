#pragma once
// `freerun propeller DECK.yaml`: a propeller deck (solver/io/PropellerDeck.hpp) built as a
// CAD solid with Gmsh/OpenCASCADE and written as STEP and STL, with summary.json of the
// geometry measured back from the blade (docs/propellers.md).

#include <ostream>
#include <string>
#include <vector>

namespace freerun::app {

/// The usage text of `freerun propeller --help`.
const char* propellerUsage();

/// Validates the deck (io::DeckError before anything is written: exit code 2), builds the
/// solid, writes <case>.step, <case>.stl and summary.json to output.directory (each
/// atomically) and reports on `out`. Returns 0; mesh::MeshError when OpenCASCADE fails.
int runPropellerDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                     std::ostream& out);

/// `--check`: the same validation and the geometry summary on `out`; nothing is written.
int checkPropellerDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                       std::ostream& out);

} // namespace freerun::app

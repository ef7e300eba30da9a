#pragma once
// The propeller deck of `freerun propeller DECK.yaml` (issue 17): a propeller described the
// way drawings give it (a Wageningen B-series or a radial blade table, hub, optional duct)
// and how its CAD files are written. The same deck machinery as `freerun run`: file:line,
// key path, found vs expected; keys and units in docs/propeller-deck-reference.md. Loading
// validates everything, the blade table and the hub and duct against the blades included,
// before any file is written. Nothing here prints or exits.

#include "mesh/generators/PropellerMesh.hpp"
#include "solver/io/Schema.hpp"

#include <filesystem>
#include <string>

namespace freerun::io {

/// The `propeller` block (diameter, blades, hand, hub, blade, duct): the schema a case
/// deck's propeller mesh will share.
Schema propellerSchema();
/// The `cad` block: how the blades are lofted (sections, chord points), and with `stl` the
/// STL surface's size.
Schema propellerCadSchema(bool stl);
/// The `mesh` fields of `mesh.type: propeller` (the propeller, cad, rotating_region, domain,
/// sizes blocks) for the case deck's mesh table.
std::vector<Field> propellerMeshFields();

/// The propeller of a validated `propeller` block lofted as `cad` says, the hub and duct
/// checked against the blades. Throws DeckError at the key to blame.
mesh::PropellerModel readPropellerModel(const DeckNode& propeller, const DeckNode& cad);
/// The propeller mesh of a validated `mesh` node of type propeller, defaults filled in and
/// checked (mesh::validate); the kinematic viscosity (m^2/s) turns a y+ target of the layers
/// into a height. Throws DeckError at the key to blame.
mesh::PropellerMeshSpec readPropellerMesh(const DeckNode& mesh, double kinematicViscosity);

/// The schema of a propeller deck (built once).
const Schema& propellerDeckSchema();
/// The full text of docs/propeller-deck-reference.md, generated from propellerDeckSchema().
std::string propellerDeckReferenceMarkdown();

struct PropellerDeck {
    std::filesystem::path file;
    std::string name;
    mesh::PropellerModel model;
    double stlSize = 0; ///< m; 0: D / 60
    std::filesystem::path outputDirectory;
    bool step = true, stl = true;
};

/// Reads and validates a propeller deck. Throws DeckError: bad keys, values out of range,
/// a blade row that cannot be used (at the row's line), a hub or duct that does not fit the
/// blades (at the key).
/// `overrides`: "key.path=value" as `--set` gives them.
PropellerDeck loadPropellerDeck(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides = {});

} // namespace freerun::io

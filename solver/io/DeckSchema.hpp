#pragma once
// freerun's case deck: the schema table that validates decks and generates
// docs/deck-reference.md. New keys are added here, one line each with their doc string.

#include "solver/io/Schema.hpp"

#include <string>

namespace freerun::io {

/// The schema of a freerun case deck (built once).
const Schema& deckSchema();

/// The full text of docs/deck-reference.md, generated from deckSchema().
std::string deckReferenceMarkdown();

} // namespace freerun::io

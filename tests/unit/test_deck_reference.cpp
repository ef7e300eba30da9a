// docs/deck-reference.md and docs/manoeuvre-deck-reference.md are generated from the schema
// tables (solver/io/DeckSchema.cpp, solver/manoeuvring/ManoeuvreDeck.cpp); these tests fail
// when a committed file differs from what its table produces. FREERUN_UPDATE_DOCS=1
// rewrites them.
#include "solver/io/AtomicFile.hpp"
#include "solver/io/DeckSchema.hpp"
#include "solver/io/PropellerDeck.hpp"
#include "solver/manoeuvring/HydroDerivatives.hpp"
#include "solver/manoeuvring/ManoeuvreDeck.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace freerun::io;

namespace {
const fs::path docs = fs::path(FREERUN_SOURCE_DIR) / "docs";

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void expectCommittedFileMatches(const fs::path& referenceFile, const std::string& generated,
                                const char* schemaSource) {
    const char* update = std::getenv("FREERUN_UPDATE_DOCS");
    if (update && std::string(update) == "1") {
        fs::create_directories(referenceFile.parent_path());
        writeTextAtomically(referenceFile, [&](std::ostream& out) { out << generated; });
        SUCCEED() << "rewrote " << referenceFile;
        return;
    }
    ASSERT_TRUE(fs::exists(referenceFile))
        << referenceFile << " is missing; run FREERUN_UPDATE_DOCS=1 ./test_deck_reference";
    EXPECT_TRUE(readFile(referenceFile) == generated)
        << referenceFile << " is out of date with " << schemaSource
        << "; regenerate it with FREERUN_UPDATE_DOCS=1 ./test_deck_reference (in the build's "
           "tests folder) and commit it";
}
} // namespace

TEST(DeckReference, DocumentsEveryKeyWithTypeUnitDefaultAndBounds) {
    const std::string md = deckReferenceMarkdown();
    // Rows carry key path | type | unit | default | allowed | description.
    EXPECT_TRUE(contains(md, "| `fluid.kinematic_viscosity` | number | m^2/s | **required** | "
                             "> 0 | Kinematic viscosity nu. |"));
    EXPECT_TRUE(contains(md, "| `solver.relaxation.U` | number |  | `0.7` | in (0, 1] |"));
    EXPECT_TRUE(contains(md, "| `solver.algorithm` | choice |  | `simple` | one of: simple, "
                             "simplec, pimple |"));
    EXPECT_TRUE(contains(md, "| `case` | string |  | the deck file's stem |"));
    EXPECT_TRUE(contains(md, "| `time.write_interval` | number | s | `time.end` | > 0 |"));
    EXPECT_TRUE(contains(md, "| `forces.<i>.reference.area` | number | m^2 | `1` | > 0 |"));
    // Variants are listed per type, with their own keys.
    EXPECT_TRUE(contains(md, "### `mesh` with `type: cylinder`"));
    EXPECT_TRUE(
        contains(md, "| `mesh.cells_around` | integer |  | `128` | >= 8, a multiple of 4 |"));
    EXPECT_TRUE(contains(md, "### `boundary.<patch>` with `type: velocity_inlet`"));
    EXPECT_TRUE(contains(md, "| `boundary.<patch>.velocity` | vec3 | m/s | **required** |"));
    EXPECT_TRUE(contains(md, "| `mesh.patch_types.<patch>` | choice |"));
}

TEST(DeckReference, CommittedFileMatchesTheSchema) {
    expectCommittedFileMatches(docs / "deck-reference.md", deckReferenceMarkdown(),
                               "solver/io/DeckSchema.cpp");
}

TEST(ManoeuvreDeckReference, DocumentsKeysWithUnitsAndDefaults) {
    const std::string md = freerun::manoeuvring::manoeuvreDeckReferenceMarkdown();
    EXPECT_TRUE(contains(md, "### `manoeuvres.<i>` with `type: turning_circle`")) << md;
    EXPECT_TRUE(contains(md, "| `manoeuvres.<i>.speed` | number | m/s | **required** | > 0 |"));
    EXPECT_TRUE(contains(md, "| `manoeuvres.<i>.rudder_deg` | number | deg | **required** |"));
    EXPECT_TRUE(contains(md, "| `manoeuvres.<i>.time_step` | number | s | `0.05` | > 0 |"));
    EXPECT_TRUE(contains(md, "| `manoeuvres.<i>.current` | vec3 | m/s | **required** |"));
    EXPECT_TRUE(contains(md, "| `output.directory` | string |  | `results` |"));
}

TEST(ManoeuvreDeckReference, CommittedFileMatchesTheSchema) {
    expectCommittedFileMatches(docs / "manoeuvre-deck-reference.md",
                               freerun::manoeuvring::manoeuvreDeckReferenceMarkdown(),
                               "solver/manoeuvring/ManoeuvreDeck.cpp");
}

TEST(PropellerDeckReference, DocumentsKeysWithUnitsAndDefaults) {
    const std::string md = freerun::io::propellerDeckReferenceMarkdown();
    EXPECT_TRUE(contains(md, "| `propeller.diameter` | number | m | **required** | > 0 |")) << md;
    EXPECT_TRUE(contains(md, "`propeller.blade` with `type: bseries`")) << md;
    EXPECT_TRUE(contains(md, "| `cad.sections` | integer |  | `17` |")) << md;
}

TEST(PropellerDeckReference, CommittedFileMatchesTheSchema) {
    expectCommittedFileMatches(docs / "propeller-deck-reference.md",
                               freerun::io::propellerDeckReferenceMarkdown(),
                               "solver/io/PropellerDeck.cpp");
}

// docs/manoeuvring.md carries the list of every hydrodynamic term between two markers; the
// list is HydroDerivatives' own table, so the page cannot drift from the code.
TEST(HydroTermsReference, ManoeuvringPageListsEveryTerm) {
    const fs::path page = docs / "manoeuvring.md";
    const std::string begin = "<!-- hydrodynamic terms: generated from "
                              "solver/manoeuvring/HydroDerivatives.cpp; do not edit. Regenerate "
                              "with FREERUN_UPDATE_DOCS=1 ./test_deck_reference -->\n";
    const std::string end = "<!-- end of the hydrodynamic terms -->";
    const std::string text = readFile(page);
    const auto a = text.find(begin), b = text.find(end);
    ASSERT_NE(a, std::string::npos) << page << " has no line " << begin;
    ASSERT_NE(b, std::string::npos) << page << " has no line " << end;
    ASSERT_LT(a, b);
    const std::string generated = freerun::manoeuvring::HydroDerivatives::termsMarkdown();
    const std::string updated = text.substr(0, a + begin.size()) + generated + text.substr(b);
    expectCommittedFileMatches(page, updated, "solver/manoeuvring/HydroDerivatives.cpp");
}

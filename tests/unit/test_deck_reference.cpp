// docs/deck-reference.md is generated from the schema table; this test fails when the
// committed file differs from what the table produces. FREERUN_UPDATE_DOCS=1 rewrites it.
#include "solver/io/AtomicFile.hpp"
#include "solver/io/DeckSchema.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace freerun::io;

namespace {
const fs::path referenceFile = fs::path(FREERUN_SOURCE_DIR) / "docs" / "deck-reference.md";

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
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
    const std::string generated = deckReferenceMarkdown();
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
        << referenceFile << " is out of date with solver/io/DeckSchema.cpp; regenerate it with "
        << "FREERUN_UPDATE_DOCS=1 ./test_deck_reference (in the build's tests folder) and commit "
           "it";
}

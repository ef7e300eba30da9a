#include "solver/io/FirstCellHeight.hpp"

#include "solver/io/Deck.hpp"

namespace freerun::io {

FirstCellHeightFields firstCellHeightFields(const std::string& heightKey,
                                            const std::string& heightDoc,
                                            const std::string& reynoldsLength,
                                            const std::string& speedDoc) {
    return {
        optional(heightKey, number("m").gt(0), "from target_yplus",
                 heightDoc + "; give this or target_yplus."),
        optional("target_yplus", number().gt(0), heightKey + " given",
                 "y+ of the first cell, dimensionless: the height follows from a flat plate's "
                 "skin friction (Schlichting) at Re = speed " +
                     reynoldsLength + " / fluid.kinematic_viscosity."),
        optional("speed", number("m/s").gt(0), "needed with target_yplus only", speedDoc),
    };
}

void checkFirstCellHeightChoice(const DeckNode& block, const DeckNode& choiceNode,
                                const std::string& heightKey, const std::string& path) {
    const bool h = block.has(heightKey), y = block.has("target_yplus");
    if (h == y)
        throw choiceNode.error((h ? "both " + heightKey + " and target_yplus"
                                  : "neither " + heightKey + " nor target_yplus"),
                               "exactly one of " + path + heightKey + " and " + path +
                                   "target_yplus (with " + path + "speed)");
    if (y && !block.has("speed"))
        throw block["target_yplus"].error("target_yplus without speed",
                                          path + "speed (m/s) for the Reynolds number");
    if (!y && block.has("speed"))
        throw block["speed"].error("speed without target_yplus",
                                   path + "speed only with " + path + "target_yplus");
}

} // namespace freerun::io

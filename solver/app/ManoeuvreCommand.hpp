#pragma once
// `freerun manoeuvre DECK.yaml`: the manoeuvres of a manoeuvre deck (ManoeuvreDeck.hpp)
// through the coefficient-based simulator; histories as CSV and summary.json.

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::app {

/// A manoeuvre failed while running (non-finite state): exit code 3, like a diverged run.
class ManoeuvreFailed : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The usage text of `freerun manoeuvre --help`.
const char* manoeuvreUsage();

/// Validates the deck and its vehicle (io::DeckError / ManoeuvringError before anything is
/// written: exit code 2), runs each manoeuvre with a progress line on `out`, writes
/// `<output.directory>/<name>.csv` and summary.json atomically. Returns 0; throws
/// ManoeuvreFailed when a simulation fails.
int runManoeuvreDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                     std::ostream& out);

/// `overrides`: "key.path=value" as `--set` gives them (io::Deck).
/// `freerun manoeuvre DECK.yaml --check`: the same validation (deck, vehicle, trims), the
/// manoeuvres listed on `out`, nothing written. Returns 0.
int checkManoeuvreDeck(const std::string& deckFile, const std::vector<std::string>& overrides,
                       std::ostream& out);

} // namespace freerun::app

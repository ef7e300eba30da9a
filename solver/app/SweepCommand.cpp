#include "SweepCommand.hpp"
#include "ChildRun.hpp"
#include "solver/run/PythonScript.hpp"

#include "postproc/Gci.hpp"
#include "postproc/GciStudy.hpp"
#include "solver/io/AtomicFile.hpp"
#include "solver/io/Csv.hpp"
#include "solver/io/Deck.hpp"
#include "solver/io/Json.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace freerun::app {

using run::postprocScript;
using run::runPythonScript;

namespace fs = std::filesystem;

const char* sweepUsage() {
    return R"(freerun sweep: run a case deck once per value of a key, collect numbers from each
run's summary.json into sweep.csv and plot them to sweep.png

usage:
  freerun sweep DECK.yaml --key KEY.PATH (--values v1,v2,... | --range a:b:n)
                [--collect PATH[,PATH...]] [--np N] [--threads T] [--reference FILE.csv]
                [--output DIR] [--set key.path=value ...]

Each value runs as
  freerun run DECK.yaml --set ... --set KEY.PATH=value --set output.directory=DIR/KEY.PATH=value
one after the other. The deck is validated with every value set, and the keys, values,
collect paths and reference curve are checked, before anything runs or is written.

options:
  --key KEY.PATH     the deck key to vary, a key path as --set takes it, e.g.
                     fluid.kinematic_viscosity or boundary.inlet.velocity.0 (a number
                     indexes a list: .0 is the x component of a vector). Several keys
                     separated by commas (or --key repeated) all take each value, e.g. an
                     inlet speed and the force reference speed:
                     --key boundary.inlet.velocity.0,forces.0.reference.speed; the first
                     names the sweep.csv column and the run folders. Units are the key's
                     own, as docs/deck-reference.md gives them (SI: m/s, m^2/s, ...)
  --values v1,v2,... the values, in the order they run; numbers when the key is a number
                     (whole numbers for an integer key), else names the key accepts
  --range a:b:n      n >= 2 evenly spaced numbers from a to b, both included
                     (a + (b - a) i / (n - 1), i = 0 ... n-1), in the key's unit
  --collect PATHS    comma-separated dotted paths of numbers in each run's summary.json
                     (repeatable), e.g. forces.hull.force.x (N), forces.hull.coefficient.x,
                     forces.hull.moment.z (N m), forces.hull.wetted_area (m^2),
                     y_plus.hull.mean, iterations, residuals.p; a whole number indexes a
                     list, x, y, z the components of a vector. Default: the first force
                     group's force x component, forces.<group>.force.x (N). Force groups
                     are checked against the deck's forces before running; a path missing
                     from a run's summary.json stops the sweep after that run (exit 2)
                     naming the keys found at the last level
  --np N             each run on N MPI ranks (as freerun run --np N)
  --threads T        OpenMP threads per rank of each run
  --reference FILE   a curve to compare with: a CSV with a header line and two columns,
                     x (in the key's unit) and y (in the first collected path's unit),
                     drawn with the first collected quantity in sweep.png (sweep.csv does
                     not get it)
  --output DIR       the sweep's folder (default: sweep/ beside the deck's output
                     directory, i.e. next to the deck for the default results/)
  --set k=v          a deck override for every run (repeatable), as for freerun run

writes DIR/sweep.csv (columns: the key, then each collected path; one row per run in the
order run, numbers in shortest round-trip form), DIR/sweep.png (postproc/plot_sweep.py,
Python 3 with matplotlib, FREERUN_PYTHON names the interpreter; skipped with a message
without it) and each run's results in DIR/KEY.PATH=value/.

exit codes: 0 every run succeeded, 2 bad input (deck, keys, values, options, a collect
            path missing from a summary.json), else the exit code of the first run that
            failed (3 diverged, 4 interrupted, ...): the sweep stops there and sweep.csv
            keeps the runs before it
)";
}

namespace {

struct SweepArgs {
    std::string deck;
    std::vector<std::string> keys;
    std::optional<std::string> values, range;
    std::vector<std::string> collect;
    std::vector<std::string> sets;
    int np = 0, threads = 0;
    std::string reference, output;
    bool help = false;
};

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = text.find(sep, start);
        parts.push_back(text.substr(start, at == std::string::npos ? at : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

/// "a,b,c" as items; an empty item is an error naming the option.
std::vector<std::string> listItems(const std::string& opt, const std::string& text,
                                   const std::string& expected) {
    auto items = split(text, ',');
    for (const auto& i : items)
        if (i.empty())
            throw SweepError(opt + ": found an empty item in '" + text + "', expected " + expected);
    return items;
}

std::optional<double> parseNumber(std::string t) {
    if (!t.empty() && t[0] == '+') t.erase(0, 1);
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

SweepArgs parseSweep(const std::vector<std::string>& v) {
    SweepArgs a;
    for (std::size_t i = 0; i < v.size(); ++i) {
        std::string s = v[i];
        std::optional<std::string> inlineValue; // --opt=value
        if (s.rfind("--", 0) == 0 && s.find('=') != std::string::npos) {
            inlineValue = s.substr(s.find('=') + 1);
            s = s.substr(0, s.find('='));
        }
        auto value = [&]() {
            if (inlineValue) return *inlineValue;
            if (i + 1 >= v.size()) throw SweepError(s + " needs a value");
            return v[++i];
        };
        auto once = [&](std::optional<std::string>& slot) {
            if (slot) throw SweepError(s + " is given twice, expected it once");
            slot = value();
        };
        auto count = [&](long most) {
            const std::string t = value();
            char* end = nullptr;
            const long n = std::strtol(t.c_str(), &end, 10);
            if (t.empty() || *end || n < 1 || n > most)
                throw SweepError(s + ": found '" + t + "', expected a whole number >= 1");
            return static_cast<int>(n);
        };
        if (s == "--help" || s == "-h")
            a.help = true;
        else if (s == "--key") {
            for (auto& k : listItems(s, value(), "key paths separated by commas"))
                a.keys.push_back(k);
        } else if (s == "--values")
            once(a.values);
        else if (s == "--range")
            once(a.range);
        else if (s == "--collect") {
            for (auto& c : listItems(s, value(), "summary.json paths separated by commas"))
                a.collect.push_back(c);
        } else if (s == "--set")
            a.sets.push_back(value());
        else if (s == "--np")
            a.np = count(65536);
        else if (s == "--threads")
            a.threads = count(4096);
        else if (s == "--reference")
            a.reference = value();
        else if (s == "--output")
            a.output = value();
        else if (!s.empty() && s[0] == '-')
            throw SweepError("unknown option '" + s + "'");
        else if (a.deck.empty())
            a.deck = s;
        else
            throw SweepError("unexpected argument '" + s + "' (one deck per sweep)");
    }
    return a;
}

/// The node at a key path of a validated deck, if the deck has it (given or by default).
std::optional<io::DeckNode> nodeAt(const io::DeckNode& root, const std::string& path) {
    io::DeckNode n = root;
    for (const auto& part : split(path, '.')) {
        if (n.isMap()) {
            if (!n.has(part)) return std::nullopt;
            n = n[part];
        } else if (n.isList()) {
            if (part.empty() || part.size() > 9 ||
                part.find_first_not_of("0123456789") != std::string::npos)
                return std::nullopt;
            const std::size_t i = std::stoul(part);
            if (i >= n.size()) return std::nullopt;
            n = n.at(i);
        } else {
            return std::nullopt;
        }
    }
    return n;
}

enum class KeyKind { number, integer, text };

/// One swept key: its type, and when it is an item of a list the deck leaves at its
/// default (initial.U.0), that list, which is then set whole (--set initial.U=[v, 0, 0]):
/// --set of one item would start a list of one.
struct SweptKey {
    std::string path;
    KeyKind kind = KeyKind::number;
    std::string listPath;               ///< non-empty: set the whole list
    std::vector<std::string> listItems; ///< its items from the deck, as YAML
    std::size_t index = 0;              ///< the key's item in it

    std::string override(const std::string& value) const {
        if (listPath.empty()) return path + "=" + value;
        std::string s = listPath + "=[";
        for (std::size_t i = 0; i < listItems.size(); ++i)
            s += (i ? ", " : "") + (i == index ? value : listItems[i]);
        return s + "]";
    }
};

/// The items of a list of numbers as YAML text; nothing if an item is not a number.
std::vector<std::string> numberItems(const io::DeckNode& list) {
    std::vector<std::string> items;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const io::DeckNode n = list.at(i);
        if (!n.isNumber()) return {};
        items.push_back(n.isInteger() ? std::to_string(n.integer()) : io::formatNumber(n.number()));
    }
    return items;
}

std::string describeNode(const io::DeckNode& n) {
    if (n.isMap())
        return "a map (keys: " + [&] {
            std::string s;
            for (const auto& k : n.keys()) s += (s.empty() ? "" : ", ") + k;
            return s;
        }() + ")";
    return "a list of " + std::to_string(n.size()) + " items";
}

/// " (the deck's <part> has: a, b, c)" for the deepest map on `path` that the deck has: what a
/// mistyped part of the path could have been (a patch name of boundary, ...).
std::string deepestKeys(const io::DeckNode& root, const std::string& path) {
    io::DeckNode n = root;
    std::string walked;
    for (const auto& part : split(path, '.')) {
        if (!n.isMap() || !n.has(part)) break;
        n = n[part];
        walked += (walked.empty() ? "" : ".") + part;
    }
    if (!n.isMap() || n.size() == 0) return {};
    std::string keys;
    for (const auto& k : n.keys()) keys += (keys.empty() ? "" : ", ") + k;
    return " (the deck's " + (walked.empty() ? std::string("top level") : walked) +
           " has: " + keys + ")";
}

/// Where a DeckError of `--set key=value` points: at the key path itself (or below it) and
/// not about an unknown key, it is the value's fault.
bool isValueError(const io::DeckError& e, const std::string& key) {
    return e.found().rfind("unknown key", 0) != 0 && e.keyPath().rfind(key, 0) == 0;
}

SweptKey resolveKey(const std::string& path, const io::Deck& deck, const SweepArgs& a,
                    const std::string& probeValue, const std::string& valuesOption) {
    SweptKey k;
    k.path = path;
    if (path.rfind("output.directory", 0) == 0)
        throw SweepError("--key " + path +
                         ": found output.directory, expected any other key (the sweep sets "
                         "each run's output.directory; give the sweep's folder with --output)");
    for (const auto& part : split(path, '.'))
        if (part.empty())
            throw SweepError("--key " + path +
                             ": found an empty part, expected names separated by single dots, "
                             "e.g. boundary.inlet.velocity.0");
    std::optional<io::DeckNode> node = nodeAt(deck.root(), path);
    std::optional<io::Deck> probed;
    if (!node) {
        // not in the deck (an optional key left out, or no key at all): --set decides
        std::vector<std::string> sets = a.sets;
        sets.push_back(path + "=" + probeValue);
        try {
            probed = io::Deck::load(deck.file(), sets);
        } catch (const io::DeckError& e) {
            if (isValueError(e, path))
                throw SweepError(valuesOption + ": " + path + " = " + probeValue + ": " + e.what());
            throw SweepError("--key " + path + ": not a key of the deck: " + e.what() +
                             deepestKeys(deck.root(), path));
        }
        node = nodeAt(probed->root(), path);
        if (!node)
            throw SweepError("--key " + path +
                             ": found no such key in the validated deck, "
                             "expected a key path of the deck");
    }
    if (node->isMap() || node->isList())
        throw SweepError("--key " + path + ": found " + describeNode(*node) +
                         ", expected a key of one value (a number or a name)" +
                         (node->isList() ? ", e.g. " + path + ".0 for its first item" : ""));
    k.kind = node->isInteger()  ? KeyKind::integer
             : node->isNumber() ? KeyKind::number
                                : KeyKind::text;
    // an item of a list the deck does not write: the whole list is set
    const std::size_t dot = path.rfind('.');
    if (dot != std::string::npos && !probed) {
        const auto parent = nodeAt(deck.root(), path.substr(0, dot));
        if (parent && parent->isList() && parent->isDefault()) {
            k.listItems = numberItems(*parent);
            if (!k.listItems.empty()) {
                k.listPath = path.substr(0, dot);
                k.index = std::stoul(path.substr(dot + 1));
            }
        }
    }
    return k;
}

const char* kindWord(KeyKind k) {
    return k == KeyKind::integer ? "an integer" : k == KeyKind::number ? "a number" : "a name";
}

/// A number as the text the runs get, the folders are named by and sweep.csv holds:
/// shortest round-trip form; an integer key's value as a whole number.
std::string numberText(double x, bool integer) {
    if (integer) return std::to_string(static_cast<long long>(x));
    return io::formatNumber(x);
}

/// The values, checked against the keys' type, as the text each run gets.
std::vector<std::string> sweepValues(const SweepArgs& a, const std::vector<SweptKey>& keys,
                                     const std::string& keyNames) {
    const bool numeric = keys.front().kind != KeyKind::text;
    const bool integer = std::any_of(keys.begin(), keys.end(),
                                     [](const SweptKey& k) { return k.kind == KeyKind::integer; });
    const std::string what = integer ? "whole numbers" : "numbers";
    std::vector<double> xs;
    std::vector<std::string> texts;
    const std::string option = a.values ? "--values" : "--range";
    if (a.range) {
        const std::string expected =
            "a:b:n with numbers a and b and a whole number n >= 2 (n evenly spaced values "
            "from a to b, both included)";
        const std::string head = "--range " + *a.range + " (values of " + keyNames + "): ";
        if (!numeric)
            throw SweepError(head + "found " + keys.front().path +
                             ", a name, expected --values for a key that is not a number");
        const auto parts = split(*a.range, ':');
        if (parts.size() != 3)
            throw SweepError(head + "found " + std::to_string(parts.size()) +
                             " parts separated by ':', expected " + expected);
        const auto lo = parseNumber(parts[0]), hi = parseNumber(parts[1]);
        if (!lo || !hi)
            throw SweepError(head + "found '" + (!lo ? parts[0] : parts[1]) +
                             "' (not a number), expected " + expected);
        char* end = nullptr;
        const long n = std::strtol(parts[2].c_str(), &end, 10);
        if (parts[2].empty() || *end)
            throw SweepError(head + "found n = '" + parts[2] + "' (not a whole number), expected " +
                             expected);
        if (n < 2) throw SweepError(head + "found n = " + parts[2] + ", expected " + expected);
        if (n > 10000)
            throw SweepError(head + "found n = " + parts[2] +
                             ", expected at most 10000 runs in one sweep");
        if (*lo == *hi) throw SweepError(head + "found a = b, expected two different ends");
        for (long i = 0; i < n; ++i)
            xs.push_back(i + 1 == n ? *hi : *lo + (*hi - *lo) * double(i) / double(n - 1));
    } else {
        for (const auto& t : listItems("--values", *a.values, "values separated by commas")) {
            if (!numeric) {
                if (t.find('/') != std::string::npos || t == "." || t == "..")
                    throw SweepError("--values: found '" + t + "' for " + keyNames +
                                     ", expected a name without '/' (it names a run folder)");
                texts.push_back(t);
                continue;
            }
            const auto x = parseNumber(t);
            if (!x)
                throw SweepError("--values: found '" + t + "' (not a number) in '" + *a.values +
                                 "', expected " + what + " separated by commas: " + keyNames +
                                 (keys.size() > 1 ? " take " : " takes ") +
                                 kindWord(keys.front().kind));
            xs.push_back(*x);
        }
    }
    if (numeric) {
        for (double x : xs) {
            if (integer && (x != std::floor(x) || std::abs(x) > 2147483647.0))
                throw SweepError(option + ": found " + io::formatNumber(x) + " for " + keyNames +
                                 ", expected whole numbers (an integer key)");
            texts.push_back(numberText(x, integer));
        }
    }
    for (std::size_t i = 0; i < texts.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (texts[i] == texts[j])
                throw SweepError(option + ": found the value " + texts[i] +
                                 " twice, expected each value once (each run has its folder)");
    return texts;
}

/// The summary.json paths to collect, checked as far as the deck tells: parts, and the
/// force group of forces.<group>.* (summary.json has one entry per deck force group).
std::vector<std::string> collectPaths(const SweepArgs& a, const io::Deck& deck,
                                      const std::string& keyColumn) {
    std::vector<std::string> groups;
    if (deck.root().has("forces"))
        for (std::size_t i = 0; i < deck.root()["forces"].size(); ++i)
            groups.push_back(deck.root()["forces"].at(i)["name"].string());
    std::vector<std::string> paths = a.collect;
    if (paths.empty()) {
        if (groups.empty())
            throw SweepError("--collect: the deck has no force groups (forces), so there is no "
                             "default; expected --collect PATH[,PATH...] of numbers in "
                             "summary.json, e.g. iterations or residuals.p");
        paths.push_back("forces." + groups.front() + ".force.x");
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string& p = paths[i];
        const auto parts = split(p, '.');
        for (const auto& part : parts)
            if (part.empty())
                throw SweepError("--collect " + p +
                                 ": found an empty part, expected names separated by single "
                                 "dots, e.g. forces.hull.force.x");
        if (p == keyColumn ||
            std::find(paths.begin(), paths.begin() + long(i), p) != paths.begin() + long(i))
            throw SweepError("--collect " + p +
                             ": found it twice (or as the key), expected each column once");
        if (parts[0] != "forces") continue;
        std::string list;
        for (const auto& g : groups) list += (list.empty() ? "" : ", ") + g;
        if (parts.size() < 2 || std::find(groups.begin(), groups.end(), parts[1]) == groups.end())
            throw SweepError(
                "--collect " + p + ": found " +
                (parts.size() < 2 ? std::string("no force group")
                                  : "no force group '" + parts[1] + "' in the deck") +
                (groups.empty() ? " (it has none)" : " (its force groups: " + list + ")") +
                ", expected forces.<group>.<quantity>, e.g. forces." +
                (groups.empty() ? std::string("hull") : groups.front()) + ".force.x");
    }
    return paths;
}

void checkReference(const std::string& file) {
    io::CsvTable t;
    try {
        t = io::readCsv(file);
    } catch (const io::CsvError& e) {
        throw SweepError("--reference " + file + ": " + e.what() +
                         " (expected a CSV with a header line and two columns, x and y)");
    }
    if (t.columns.size() != 2 || t.rows.empty())
        throw SweepError("--reference " + file + ": found " + std::to_string(t.columns.size()) +
                         " columns and " + std::to_string(t.rows.size()) +
                         " rows, expected two columns (x, y) and at least one row");
}

fs::path defaultDirectory(const io::Deck& deck) {
    fs::path results = deck.resolve(deck.root()["output"]["directory"].string());
    if (!results.has_filename()) results = results.parent_path(); // "results/"
    return fs::absolute(results.parent_path() / "sweep").lexically_normal();
}

std::string csvField(const std::string& s) {
    return io::csvHeader({s});
}

void writeSweepCsv(const fs::path& file, const std::vector<std::string>& columns,
                   const std::vector<std::string>& keyTexts,
                   const std::vector<std::vector<double>>& rows) {
    io::writeTextAtomically(file, [&](std::ostream& os) {
        os << io::csvHeader(columns) << "\n";
        for (std::size_t r = 0; r < rows.size(); ++r) {
            os << csvField(keyTexts[r]);
            for (double v : rows[r]) os << "," << io::formatNumber(v);
            os << "\n";
        }
    });
}

} // namespace

int runSweep(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const SweepArgs a = parseSweep(args);
    if (a.help) {
        out << sweepUsage();
        return 0;
    }
    if (a.deck.empty()) throw SweepError("expected a case deck: freerun sweep DECK.yaml ...");
    if (a.keys.empty()) throw SweepError("expected --key KEY.PATH, the deck key to vary");
    if (a.values && a.range) throw SweepError("found both --values and --range, expected one");
    if (!a.values && !a.range)
        throw SweepError("expected the values: --values v1,v2,... or --range a:b:n");
    // ---- everything is checked before anything runs or is written ----
    const io::Deck deck = io::Deck::load(a.deck, a.sets);
    const std::string valuesOption = a.values ? "--values" : "--range";
    // a value to try a key that the deck leaves out with (--set decides whether it exists)
    std::string probe = a.values ? split(*a.values, ',').front() : split(*a.range, ':').front();
    if (!a.values && !parseNumber(probe)) probe = "1";
    std::vector<SweptKey> keys;
    for (const auto& k : a.keys) {
        if (std::any_of(keys.begin(), keys.end(), [&](const SweptKey& s) { return s.path == k; }))
            throw SweepError("--key " + k + ": found it twice, expected each key once");
        keys.push_back(resolveKey(k, deck, a, probe, valuesOption));
        if ((keys.back().kind == KeyKind::text) != (keys.front().kind == KeyKind::text))
            throw SweepError("--key: found " + keys.front().path + ", " +
                             kindWord(keys.front().kind) + ", and " + k + ", " +
                             kindWord(keys.back().kind) +
                             ", expected keys that take the same values (all numbers, or all "
                             "names)");
    }
    std::string keyNames;
    for (const auto& k : keys) keyNames += (keyNames.empty() ? "" : ",") + k.path;
    const std::vector<std::string> values = sweepValues(a, keys, keyNames);
    const std::string column = keys.front().path;
    const std::vector<std::string> collect = collectPaths(a, deck, column);
    if (!a.reference.empty()) checkReference(a.reference);
    const fs::path dir =
        a.output.empty() ? defaultDirectory(deck) : fs::absolute(a.output).lexically_normal();
    if (fs::exists(dir) && !fs::is_directory(dir))
        throw SweepError("--output " + dir.string() + ": found a file, expected a folder");
    std::vector<fs::path> runDirs;
    std::vector<std::vector<std::string>> runSets; // the --set list of each run
    for (const auto& v : values) {
        runDirs.push_back(dir / (column + "=" + v));
        std::vector<std::string> sets = a.sets;
        for (const auto& k : keys) sets.push_back(k.override(v));
        sets.push_back("output.directory=" + io::yamlQuote(runDirs.back().string()));
        try {
            (void)io::Deck::load(a.deck, sets);
        } catch (const io::DeckError& e) {
            throw SweepError(valuesOption + ": " + keyNames + " = " + v + ": " + e.what());
        }
        runSets.push_back(std::move(sets));
    }

    // ---- the runs, one after the other ----
    const fs::path self = selfExecutable();
    fs::create_directories(dir);
    const fs::path csv = dir / "sweep.csv";
    std::vector<std::string> columns{column};
    columns.insert(columns.end(), collect.begin(), collect.end());
    std::vector<std::string> done;
    std::vector<std::vector<double>> rows;
    writeSweepCsv(csv, columns, done, rows);
    forwardStopSignals();
    out << "freerun sweep: " << keyNames << " over " << values.size() << " values, "
        << collect.size() << " collected, results in " << dir.string() << "\n";
    const std::string keep = "; " + csv.string() + " keeps the runs before it";
    for (std::size_t i = 0; i < values.size(); ++i) {
        const std::string label = column + " = " + values[i];
        if (stopRequested()) {
            err << "freerun sweep: interrupted before the run with " << label << keep << "\n";
            return 4;
        }
        out << "freerun sweep: [" << i + 1 << "/" << values.size() << "] " << label << " -> "
            << runDirs[i].string() << "\n";
        std::vector<std::string> run{"run", a.deck};
        for (const auto& s : runSets[i]) run.insert(run.end(), {"--set", s});
        if (a.np > 0) run.insert(run.end(), {"--np", std::to_string(a.np)});
        if (a.threads > 0) run.insert(run.end(), {"--threads", std::to_string(a.threads)});
        const int code = runChild(self, run, out);
        if (code != 0) {
            err << "freerun sweep: the run with " << label << " failed with exit code " << code
                << exitMeaning(code) << " (its output: " << runDirs[i].string() << ")" << keep
                << "\n";
            return code;
        }
        const fs::path summaryFile = runDirs[i] / "summary.json";
        const io::Json summary = readRunSummary<SweepError>(summaryFile);
        std::vector<double> row;
        for (const auto& p : collect) {
            try {
                row.push_back(postproc::numberAt(summary, p, summaryFile.string()));
            } catch (const postproc::GciError& e) {
                throw SweepError("--collect " + p + ": " + e.what() + " (after the run with " +
                                 label + keep + ")");
            }
        }
        done.push_back(values[i]);
        rows.push_back(row);
        writeSweepCsv(csv, columns, done, rows);
        out << "freerun sweep: " << label;
        for (std::size_t c = 0; c < collect.size(); ++c)
            out << (c ? ", " : ": ") << collect[c] << " = " << io::formatNumber(row[c]);
        if (summary.contains("status") && summary["status"].is_string()) {
            const std::string status = summary["status"].get<std::string>();
            out << " (" << status
                << (status == "max_iterations"
                        ? ": solver.max_iterations reached before solver.tolerance"
                        : "")
                << ")";
        }
        out << "\n";
    }
    const fs::path png = dir / "sweep.png";
    std::vector<std::string> plotArgs{csv.string(), "--out", png.string(), "--title",
                                      deck.root()["case"].string() + ": sweep of " + keyNames};
    if (!a.reference.empty()) plotArgs.insert(plotArgs.end(), {"--reference", a.reference});
    const fs::path log = dir / "plot.log";
    const std::string failed = runPythonScript(postprocScript("plot_sweep.py"), plotArgs, log);
    if (failed.empty()) fs::remove(log);
    out << "freerun sweep: wrote " << csv.string() << " (" << rows.size() << " runs)"
        << (failed.empty() ? " and " + png.string() : "; sweep.png skipped: " + failed) << "\n";
    return 0;
}

} // namespace freerun::app

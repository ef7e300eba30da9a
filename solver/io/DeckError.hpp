#pragma once
// A user mistake in a case deck (docs/architecture.md, "Reliability rules": "names the file, line,
// key path, what was found and what was expected"). The app turns it into exit code 2.

#include <stdexcept>
#include <string>
#include <utility>

namespace freerun::io {

class DeckError : public std::runtime_error {
public:
    /// `source` is set instead of a file position when the value came from the command line
    /// (e.g. "--set fluid.density=abc"); line/column are 1-based, 0 when unknown.
    DeckError(std::string file, int line, int column, std::string keyPath, std::string found,
              std::string expected, std::string source = {})
        : std::runtime_error(format(file, line, column, keyPath, found, expected, source)),
          file_(std::move(file)), line_(line), column_(column), keyPath_(std::move(keyPath)),
          found_(std::move(found)), expected_(std::move(expected)), source_(std::move(source)) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& keyPath() const { return keyPath_; }
    const std::string& found() const { return found_; }
    const std::string& expected() const { return expected_; }
    /// The command-line override the value came from, empty for values from the file.
    const std::string& source() const { return source_; }

    /// "file:line:column", "file" or the override text: the prefix of what().
    std::string location() const { return formatLocation(file_, line_, column_, source_); }

private:
    static std::string formatLocation(const std::string& file, int line, int column,
                                      const std::string& source) {
        if (!source.empty()) return source;
        std::string loc = file;
        if (line > 0) {
            loc += ":" + std::to_string(line);
            if (column > 0) loc += ":" + std::to_string(column);
        }
        return loc;
    }
    static std::string format(const std::string& file, int line, int column,
                              const std::string& keyPath, const std::string& found,
                              const std::string& expected, const std::string& source) {
        std::string msg = formatLocation(file, line, column, source) + ": ";
        if (!keyPath.empty()) msg += keyPath + ": ";
        msg += "found " + found + ", expected " + expected;
        return msg;
    }

    std::string file_;
    int line_;
    int column_;
    std::string keyPath_;
    std::string found_;
    std::string expected_;
    std::string source_;
};

} // namespace freerun::io

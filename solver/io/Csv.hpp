#pragma once
// CSV histories (residuals.csv, forces.csv, motion.csv, ...): one header line, then one row
// of numbers per step, appended and flushed as the run goes so a plot of a running or
// killed case is always up to date. Numbers use the shortest text that reads back to the
// same double; NaN and Inf are written as nan, inf, -inf.

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::io {

class CsvError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class CsvWriter {
public:
    enum class Mode {
        truncate, ///< start a new file (the header is written at once)
        append    ///< continue an existing file whose header must equal `columns` (restart);
                  ///< a missing or empty file is started as with truncate
    };

    /// Opens the file and writes the header; throws CsvError if it cannot, if `columns` is
    /// empty or has duplicates, or (append) if the existing header differs.
    CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
              Mode mode = Mode::truncate);

    /// Appends one row (one value per column, else CsvError) and flushes it.
    void row(std::span<const double> values);
    void row(std::initializer_list<double> values) {
        row(std::span<const double>(values.begin(), values.size()));
    }

    const std::vector<std::string>& columns() const { return columns_; }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::vector<std::string> columns_;
    std::ofstream out_;
    std::string line_; // reused buffer: no allocation per row once it has grown
};

struct CsvTable {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    /// Index of a column by name; throws CsvError if absent.
    std::size_t column(const std::string& name) const;
};

/// Reads a file written by CsvWriter (header fields may be quoted; every row must have one
/// number per column). Throws CsvError naming the file and line on malformed input.
CsvTable readCsv(const std::filesystem::path& path);

/// The header line for `columns`, without the newline (fields quoted when needed).
std::string csvHeader(const std::vector<std::string>& columns);

} // namespace freerun::io

#include "Csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <set>

namespace freerun::io {

namespace {

bool needsQuotes(const std::string& s) {
    return s.empty() || s.find_first_of(",\"\r\n") != std::string::npos || s.front() == ' ' ||
           s.back() == ' ';
}

void appendNumber(std::string& out, double x) {
    if (std::isnan(x)) {
        out += "nan";
        return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x); // shortest round trip; inf, -inf
    out.append(buf, r.ptr);
}

/// Splits one CSV line into fields (RFC 4180 quoting); throws on an unterminated quote.
std::vector<std::string> splitLine(const std::string& line, const std::string& where) {
    std::vector<std::string> fields;
    std::string cur;
    bool quoted = false, wasQuoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < line.size() && line[i + 1] == '"') {
                    cur += '"';
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                cur += c;
            }
        } else if (c == '"' && cur.empty() && !wasQuoted) {
            quoted = wasQuoted = true;
        } else if (c == ',') {
            fields.push_back(std::move(cur));
            cur.clear();
            wasQuoted = false;
        } else {
            cur += c;
        }
    }
    if (quoted) throw CsvError(where + ": unterminated quoted field");
    fields.push_back(std::move(cur));
    return fields;
}

} // namespace

std::string csvHeader(const std::vector<std::string>& columns) {
    std::string h;
    for (std::size_t k = 0; k < columns.size(); ++k) {
        if (k) h += ',';
        const std::string& c = columns[k];
        if (!needsQuotes(c)) {
            h += c;
            continue;
        }
        h += '"';
        for (char ch : c) {
            if (ch == '"') h += '"';
            h += ch;
        }
        h += '"';
    }
    return h;
}

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, Mode mode)
    : path_(path), columns_(std::move(columns)) {
    if (columns_.empty()) throw CsvError(path_.string() + ": a CSV file needs at least one column");
    std::set<std::string> seen;
    for (const auto& c : columns_)
        if (!seen.insert(c).second)
            throw CsvError(path_.string() + ": column '" + c + "' given twice");
    const std::string header = csvHeader(columns_);

    std::error_code ec;
    const bool exists = std::filesystem::exists(path_, ec);
    const auto size = exists ? std::filesystem::file_size(path_, ec) : 0;
    if (mode == Mode::append && exists && size > 0) {
        std::string first, content;
        {
            std::ifstream in(path_, std::ios::binary);
            if (!in) throw CsvError("cannot read " + path_.string());
            content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        const auto eol = content.find('\n');
        first = content.substr(0, eol);
        if (!first.empty() && first.back() == '\r') first.pop_back();
        if (first != header)
            throw CsvError(path_.string() + ": existing header '" + first +
                           "' differs from the expected '" + header + "'");
        // A run killed mid-row leaves a partial last line: drop it before appending.
        if (content.back() != '\n') {
            const auto keep = content.rfind('\n');
            std::filesystem::resize_file(path_, keep == std::string::npos ? 0 : keep + 1, ec);
            if (ec) throw CsvError("cannot repair " + path_.string() + ": " + ec.message());
            if (keep == std::string::npos) {
                out_.open(path_, std::ios::binary | std::ios::trunc);
                if (!out_) throw CsvError("cannot write " + path_.string());
                out_ << header << '\n';
                out_.flush();
                return;
            }
        }
        out_.open(path_, std::ios::binary | std::ios::app);
        if (!out_) throw CsvError("cannot append to " + path_.string());
        return;
    }
    out_.open(path_, std::ios::binary | std::ios::trunc);
    if (!out_) throw CsvError("cannot write " + path_.string());
    out_ << header << '\n';
    out_.flush();
    if (!out_) throw CsvError("failed writing " + path_.string());
}

void CsvWriter::row(std::span<const double> values) {
    if (values.size() != columns_.size())
        throw CsvError(path_.string() + ": row has " + std::to_string(values.size()) +
                       " values for " + std::to_string(columns_.size()) + " columns");
    line_.clear();
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (k) line_ += ',';
        appendNumber(line_, values[k]);
    }
    line_ += '\n';
    // one write per row, so an interrupted run loses at most its last, partial line
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    out_.flush();
    if (!out_) throw CsvError("failed writing " + path_.string());
}

std::size_t CsvTable::column(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
        if (columns[k] == name) return k;
    throw CsvError("CSV table has no column '" + name + "'");
}

CsvTable readCsv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CsvError("cannot read " + path.string());
    CsvTable t;
    std::string line;
    std::size_t lineNo = 0;
    auto where = [&] { return path.string() + ":" + std::to_string(lineNo); };
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1) {
            t.columns = splitLine(line, where());
            continue;
        }
        if (line.empty()) continue;
        std::vector<double> r;
        r.reserve(t.columns.size());
        const char* p = line.data();
        const char* end = line.data() + line.size();
        for (;;) {
            const char* comma = std::find(p, end, ',');
            double x = 0;
            const auto res = std::from_chars(p, comma, x);
            if (res.ec != std::errc() || res.ptr != comma)
                throw CsvError(where() + ": '" + std::string(p, comma) + "' is not a number");
            r.push_back(x);
            if (comma == end) break;
            p = comma + 1;
        }
        if (r.size() != t.columns.size())
            throw CsvError(where() + ": " + std::to_string(r.size()) + " values for " +
                           std::to_string(t.columns.size()) + " columns");
        t.rows.push_back(std::move(r));
    }
    if (lineNo == 0) throw CsvError(path.string() + ": empty file, expected a header line");
    return t;
}

} // namespace freerun::io

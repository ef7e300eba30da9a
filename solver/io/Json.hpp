#pragma once
// A small JSON value for summary.json and similar outputs (docs/architecture.md, "Interfaces users
// touch"). Objects keep insertion order, so files read in the order they were written and
// diff cleanly between runs. Numbers are doubles, written in shortest round-trip form
// (parsing the text gives back the same bits); NaN and Inf have no JSON spelling and are
// written as null.

#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace freerun::io {

/// Wrong type, missing key, index out of range, or text that is not JSON (the message of a
/// parse error starts with "line L, column C:").
class JsonError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Json {
public:
    enum class Type { null, boolean, number, string, array, object };
    using Array = std::vector<Json>;
    using Member = std::pair<std::string, Json>;
    using Object = std::vector<Member>;

    Json() = default;
    Json(std::nullptr_t) {}
    Json(bool b) : v_(b) {}
    Json(double x) : v_(x) {}
    template <class T>
    requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, double>)
        Json(T x)
        : v_(static_cast<double>(x)) {}
    Json(std::string s) : v_(std::move(s)) {}
    Json(std::string_view s) : v_(std::string(s)) {}
    Json(const char* s) : v_(std::string(s)) {}

    static Json array() { return Json(Array{}); }
    static Json object() { return Json(Object{}); }
    /// An array of numbers.
    static Json numbers(std::span<const double> xs);

    /// Parses one JSON document (surrounding whitespace allowed); throws JsonError with
    /// line and column of the first offending character. Duplicate object keys are an error.
    static Json parse(std::string_view text);

    Type type() const { return static_cast<Type>(v_.index()); }
    /// "null", "a boolean", "a number", "a string", "an array", "an object": for messages.
    static const char* typeName(Type t);
    bool isNull() const { return type() == Type::null; }
    bool isBool() const { return type() == Type::boolean; }
    bool isNumber() const { return type() == Type::number; }
    bool isString() const { return type() == Type::string; }
    bool isArray() const { return type() == Type::array; }
    bool isObject() const { return type() == Type::object; }

    bool asBool() const;
    double asNumber() const;
    const std::string& asString() const;

    /// Object member, created as null when missing; a null value becomes an object first.
    Json& operator[](std::string_view key);
    /// Appends to an array; a null value becomes an array first.
    Json& push_back(Json value);

    /// Object member; throws JsonError when missing or not an object.
    const Json& at(std::string_view key) const;
    Json& at(std::string_view key);
    /// Array element; throws JsonError when out of range or not an array.
    const Json& at(std::size_t i) const;
    Json& at(std::size_t i);
    bool contains(std::string_view key) const;
    /// Elements of an array or members of an object; 0 for null; throws for scalars.
    std::size_t size() const;
    /// Members in insertion order; throws unless an object.
    const Object& items() const;
    const Array& elements() const;

    /// indent < 0: one line; otherwise members and elements on their own lines, indented by
    /// `indent` spaces per level.
    std::string dump(int indent = 2) const;

    friend bool operator==(const Json& a, const Json& b) { return a.v_ == b.v_; }

private:
    explicit Json(Array a) : v_(std::move(a)) {}
    explicit Json(Object o) : v_(std::move(o)) {}
    void dumpTo(std::string& out, int indent, int level) const;

    std::variant<std::nullptr_t, bool, double, std::string, Array, Object> v_;
};

/// Writes `json.dump(indent)` plus a newline to a temporary file and renames it to `path`.
void writeJsonAtomically(const std::filesystem::path& path, const Json& json, int indent = 2);

} // namespace freerun::io

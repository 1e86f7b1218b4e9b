#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace waymark {

// Returns `token` escaped for use in a JSON pointer (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string escapePointerToken(std::string_view token);

// Returns the type name used in messages: "null", "boolean", "number", "string", "array" or
// "object".
std::string describeJsonValue(const nlohmann::ordered_json& value);

// A read position in a parsed JSON document: the value plus its source and JSON pointer, so
// that every error names the exact field ("file: /corridors/nodes/B/1: expected a number, got
// string"). Cheap to copy; the document must outlive the cursor. Every failure throws
// InputError.
class JsonCursor {
  public:
    JsonCursor(const nlohmann::ordered_json& value, std::string source, std::string pointer = "");
    // A cursor keeps a pointer to the value: a temporary (also one made by converting an
    // nlohmann::json) would dangle at once, so it is refused at compile time.
    JsonCursor(nlohmann::ordered_json&& value, std::string source,
               std::string pointer = "") = delete;

    const nlohmann::ordered_json& value() const { return *value_; }
    const std::string& source() const { return source_; }
    const std::string& pointer() const { return pointer_; }

    // Returns the pointer of member `key` of this value.
    std::string pointerTo(std::string_view key) const;
    // Returns the pointer of element `index` of this value.
    std::string pointerTo(std::size_t index) const;

    // Throws InputError at this value's pointer.
    [[noreturn]] void fail(const std::string& problem) const;
    // Throws InputError at the pointer of member `key`.
    [[noreturn]] void failAt(std::string_view key, const std::string& problem) const;

    // --- Checks of this value itself.
    // Throws unless this value is an object; returns *this for chaining.
    const JsonCursor& expectObject() const;
    // Throws unless this value is an array; returns *this for chaining.
    const JsonCursor& expectArray() const;
    // Returns this value as a number.
    double number() const;
    // Returns this value as a number > 0.
    double positive() const;
    // Returns this value as a number >= 0.
    double nonNegative() const;
    // Returns this value as an integer (a JSON number without fraction or exponent).
    std::int64_t integer() const;
    // Returns this value as an integer in [lo, hi]; one outside fails "expected an integer from
    // lo to hi", so a value for an int field is never stored wrapped.
    int integerIn(int lo, int hi) const;
    // Returns this value as a string.
    std::string string() const;
    // Returns this value as a boolean.
    bool boolean() const;

    // Returns the number of elements (arrays) or members (objects), 0 for other values.
    std::size_t size() const { return value_->size(); }
    // Returns element `index` of this array; throws when out of range.
    JsonCursor at(std::size_t index) const;
    // Returns the elements of this array; throws unless it is an array.
    std::vector<JsonCursor> items() const;
    // Returns the members of this object in document order; throws unless it is an object.
    std::vector<std::pair<std::string, JsonCursor>> members() const;

    // --- Members of this object (each throws unless this value is an object).
    // Returns whether member `key` is present (a null value counts as present).
    bool has(std::string_view key) const;
    // Returns member `key`; throws "missing required field" when absent.
    JsonCursor child(std::string_view key) const;
    // Returns member `key`, or nothing when absent.
    std::optional<JsonCursor> optionalChild(std::string_view key) const;

    // Returns number member `key` (required).
    double requireNumber(std::string_view key) const;
    // Returns number member `key`, or `fallback` when absent.
    double optionalNumber(std::string_view key, double fallback) const;
    // Returns number member `key`, which must be > 0 (required).
    double requirePositive(std::string_view key) const;
    // Returns number member `key`, which must be > 0, or `fallback` when absent.
    double optionalPositive(std::string_view key, double fallback) const;
    // Returns number member `key`, which must be >= 0 (required).
    double requireNonNegative(std::string_view key) const;
    // Returns number member `key`, which must be >= 0, or `fallback` when absent.
    double optionalNonNegative(std::string_view key, double fallback) const;
    // Returns integer member `key` (required).
    std::int64_t requireInteger(std::string_view key) const;
    // Returns integer member `key`, or `fallback` when absent.
    std::int64_t optionalInteger(std::string_view key, std::int64_t fallback) const;
    // Returns integer member `key`, which must lie in [lo, hi] (required).
    int requireIntegerIn(std::string_view key, int lo, int hi) const;
    // Returns integer member `key`, which must lie in [lo, hi], or `fallback` when absent.
    int optionalIntegerIn(std::string_view key, int fallback, int lo, int hi) const;
    // Returns string member `key` (required).
    std::string requireString(std::string_view key) const;
    // Returns string member `key`, which must not be empty (required).
    std::string requireNonEmptyString(std::string_view key) const;
    // Returns string member `key`, or `fallback` when absent.
    std::string optionalString(std::string_view key, const std::string& fallback) const;
    // Returns boolean member `key` (required).
    bool requireBool(std::string_view key) const;
    // Returns boolean member `key`, or `fallback` when absent.
    bool optionalBool(std::string_view key, bool fallback) const;
    // Returns array member `key` (required).
    JsonCursor requireArray(std::string_view key) const;
    // Returns array member `key`, or nothing when absent.
    std::optional<JsonCursor> optionalArray(std::string_view key) const;
    // Returns object member `key` (required).
    JsonCursor requireObject(std::string_view key) const;
    // Returns object member `key`, or nothing when absent.
    std::optional<JsonCursor> optionalObject(std::string_view key) const;

    // Throws "unknown field (allowed: a, b, c)" at the first member not in `allowed`, so that a
    // misspelt optional field is reported instead of silently taking its default.
    void rejectUnknownKeys(std::initializer_list<std::string_view> allowed) const;

  private:
    const nlohmann::ordered_json* value_;
    std::string source_;
    std::string pointer_;
};

} // namespace waymark

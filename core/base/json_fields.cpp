#include "base/json_fields.hpp"

#include "base/input_error.hpp"

#include <algorithm>

namespace waymark {

namespace {

using Json = nlohmann::ordered_json;

// "expected a number, got string": the article makes the messages read naturally.
std::string expected(std::string_view what, const Json& got) {
    return "expected " + std::string(what) + ", got " + describeJsonValue(got);
}

} // namespace

std::string escapePointerToken(std::string_view token) {
    std::string out;
    out.reserve(token.size());
    for (const char c : token) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

std::string describeJsonValue(const Json& value) {
    return value.type_name();
}

JsonCursor::JsonCursor(const Json& value, std::string source, std::string pointer)
    : value_(&value), source_(std::move(source)), pointer_(std::move(pointer)) {}

std::string JsonCursor::pointerTo(std::string_view key) const {
    return pointer_ + "/" + escapePointerToken(key);
}

std::string JsonCursor::pointerTo(std::size_t index) const {
    return pointer_ + "/" + std::to_string(index);
}

void JsonCursor::fail(const std::string& problem) const {
    throw InputError(source_, pointer_, problem);
}

void JsonCursor::failAt(std::string_view key, const std::string& problem) const {
    throw InputError(source_, pointerTo(key), problem);
}

const JsonCursor& JsonCursor::expectObject() const {
    if (!value_->is_object())
        fail(expected("an object", *value_));
    return *this;
}

const JsonCursor& JsonCursor::expectArray() const {
    if (!value_->is_array())
        fail(expected("an array", *value_));
    return *this;
}

double JsonCursor::number() const {
    if (!value_->is_number())
        fail(expected("a number", *value_));
    return value_->get<double>();
}

double JsonCursor::positive() const {
    const double v = number();
    if (!(v > 0.0))
        fail("must be > 0, got " + value_->dump());
    return v;
}

double JsonCursor::nonNegative() const {
    const double v = number();
    // A literal -0 passes: it equals 0, and rejecting it would puzzle anyone.
    if (v < 0.0)
        fail("must be >= 0, got " + value_->dump());
    return v;
}

std::int64_t JsonCursor::integer() const {
    if (value_->is_number_unsigned()) {
        const auto u = value_->get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(INT64_MAX))
            fail("integer too large: " + value_->dump());
        return static_cast<std::int64_t>(u);
    }
    // For a fractional number its type name ("number") would not say what is wrong.
    if (!value_->is_number_integer())
        fail("expected an integer, got " +
             (value_->is_number() ? value_->dump() : describeJsonValue(*value_)));
    return value_->get<std::int64_t>();
}

int JsonCursor::integerIn(int lo, int hi) const {
    const std::int64_t v = integer();
    if (v < lo || v > hi)
        fail("expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
             ", got " + std::to_string(v));
    return static_cast<int>(v);
}

std::string JsonCursor::string() const {
    if (!value_->is_string())
        fail(expected("a string", *value_));
    return value_->get<std::string>();
}

bool JsonCursor::boolean() const {
    if (!value_->is_boolean())
        fail(expected("a boolean", *value_));
    return value_->get<bool>();
}

JsonCursor JsonCursor::at(std::size_t index) const {
    expectArray();
    if (index >= value_->size())
        fail("index " + std::to_string(index) + " out of range (" + std::to_string(value_->size()) +
             " items)");
    return JsonCursor((*value_)[index], source_, pointerTo(index));
}

std::vector<JsonCursor> JsonCursor::items() const {
    expectArray();
    std::vector<JsonCursor> out;
    out.reserve(value_->size());
    for (std::size_t i = 0; i < value_->size(); ++i)
        out.emplace_back((*value_)[i], source_, pointerTo(i));
    return out;
}

std::vector<std::pair<std::string, JsonCursor>> JsonCursor::members() const {
    expectObject();
    std::vector<std::pair<std::string, JsonCursor>> out;
    out.reserve(value_->size());
    for (auto it = value_->begin(); it != value_->end(); ++it)
        out.emplace_back(it.key(), JsonCursor(it.value(), source_, pointerTo(it.key())));
    return out;
}

bool JsonCursor::has(std::string_view key) const {
    expectObject();
    return value_->contains(key);
}

JsonCursor JsonCursor::child(std::string_view key) const {
    if (auto c = optionalChild(key))
        return *c;
    failAt(key, "missing required field");
}

std::optional<JsonCursor> JsonCursor::optionalChild(std::string_view key) const {
    expectObject();
    const auto it = value_->find(key);
    if (it == value_->end())
        return std::nullopt;
    return JsonCursor(*it, source_, pointerTo(key));
}

double JsonCursor::requireNumber(std::string_view key) const {
    return child(key).number();
}

double JsonCursor::optionalNumber(std::string_view key, double fallback) const {
    const auto c = optionalChild(key);
    return c ? c->number() : fallback;
}

double JsonCursor::requirePositive(std::string_view key) const {
    return child(key).positive();
}

double JsonCursor::optionalPositive(std::string_view key, double fallback) const {
    const auto c = optionalChild(key);
    return c ? c->positive() : fallback;
}

double JsonCursor::requireNonNegative(std::string_view key) const {
    return child(key).nonNegative();
}

double JsonCursor::optionalNonNegative(std::string_view key, double fallback) const {
    const auto c = optionalChild(key);
    return c ? c->nonNegative() : fallback;
}

std::int64_t JsonCursor::requireInteger(std::string_view key) const {
    return child(key).integer();
}

std::int64_t JsonCursor::optionalInteger(std::string_view key, std::int64_t fallback) const {
    const auto c = optionalChild(key);
    return c ? c->integer() : fallback;
}

int JsonCursor::requireIntegerIn(std::string_view key, int lo, int hi) const {
    return child(key).integerIn(lo, hi);
}

int JsonCursor::optionalIntegerIn(std::string_view key, int fallback, int lo, int hi) const {
    const auto c = optionalChild(key);
    return c ? c->integerIn(lo, hi) : fallback;
}

std::string JsonCursor::requireString(std::string_view key) const {
    return child(key).string();
}

std::string JsonCursor::requireNonEmptyString(std::string_view key) const {
    const JsonCursor c = child(key);
    std::string s = c.string();
    if (s.empty())
        c.fail("must not be empty");
    return s;
}

std::string JsonCursor::optionalString(std::string_view key, const std::string& fallback) const {
    const auto c = optionalChild(key);
    return c ? c->string() : fallback;
}

bool JsonCursor::requireBool(std::string_view key) const {
    return child(key).boolean();
}

bool JsonCursor::optionalBool(std::string_view key, bool fallback) const {
    const auto c = optionalChild(key);
    return c ? c->boolean() : fallback;
}

JsonCursor JsonCursor::requireArray(std::string_view key) const {
    JsonCursor c = child(key);
    c.expectArray();
    return c;
}

std::optional<JsonCursor> JsonCursor::optionalArray(std::string_view key) const {
    auto c = optionalChild(key);
    if (c)
        c->expectArray();
    return c;
}

JsonCursor JsonCursor::requireObject(std::string_view key) const {
    JsonCursor c = child(key);
    c.expectObject();
    return c;
}

std::optional<JsonCursor> JsonCursor::optionalObject(std::string_view key) const {
    auto c = optionalChild(key);
    if (c)
        c->expectObject();
    return c;
}

void JsonCursor::rejectUnknownKeys(std::initializer_list<std::string_view> allowed) const {
    expectObject();
    for (auto it = value_->begin(); it != value_->end(); ++it) {
        if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end())
            continue;
        std::string list;
        for (const auto a : allowed) {
            if (!list.empty())
                list += ", ";
            list += a;
        }
        failAt(it.key(), "unknown field (allowed: " + list + ")");
    }
}

} // namespace waymark

#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace waymark {

// Parses JSON text; `source` names it in messages. Throws InputError with line:col on a syntax
// error and when the top level is not an object.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

// Same as parseJsonText, but keeps object keys in the order they appear in the text.
nlohmann::ordered_json parseOrderedJsonText(const std::string& text, const std::string& source);

// Reads a JSON file whose top level is an object. Throws InputError naming `path`.
nlohmann::json readJsonFile(const std::string& path);

// Same as readJsonFile, but keeps object keys in file order (world nodes are ordered).
nlohmann::ordered_json readOrderedJsonFile(const std::string& path);

// Replaces `path` with `content` atomically (temporary file in the same directory, flushed to
// disk, then renamed). Throws std::runtime_error and leaves no temporary file on failure.
void writeFileAtomic(const std::string& path, const std::string& content);

// Writes `j` pretty-printed (indent 2, trailing newline) with writeFileAtomic.
void writeJsonFileAtomic(const std::string& path, const nlohmann::json& j);

// Same as writeJsonFileAtomic, for key-ordered JSON.
void writeJsonFileAtomic(const std::string& path, const nlohmann::ordered_json& j);

// Checks that `j` is an object with "format" equal to `format` and an integer "version" equal
// to `supportedMajorVersion`. Throws InputError; pointers start with `pointerPrefix`.
void checkFormat(const nlohmann::json& j, const std::string& source, const std::string& format,
                 int supportedMajorVersion, const std::string& pointerPrefix = "");

// Same as checkFormat, for key-ordered JSON.
void checkFormat(const nlohmann::ordered_json& j, const std::string& source,
                 const std::string& format, int supportedMajorVersion,
                 const std::string& pointerPrefix = "");

} // namespace waymark

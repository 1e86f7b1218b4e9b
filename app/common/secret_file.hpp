#pragma once

#include <QString>

#include <optional>

namespace waymark::app {

// Reads a secret (a token, a password) from `path`: the file's content with surrounding
// whitespace removed. Nothing, with `error` "<what>: <path>: <why>", when the file cannot be
// read or holds only whitespace.
std::optional<QString> readSecretFile(const QString& path, const QString& what, QString& error);

} // namespace waymark::app

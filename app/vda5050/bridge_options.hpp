#pragma once

#include "bridge.hpp"

#include <QString>
#include <QStringList>

#include <optional>

namespace waymark::vda5050 {

// Parses waymark-vda5050's command line (and reads the user map, token and password files it
// names). Nothing with `error` set on a bad option (exit 2), nothing with `output` set for
// --help and --version (exit 0).
std::optional<BridgeOptions> parseBridgeOptions(const QStringList& arguments, QString& error,
                                                QString& output);

} // namespace waymark::vda5050

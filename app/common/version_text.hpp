#pragma once

#include <QString>

namespace waymark::app {

// The project version (CMake's project VERSION), e.g. "0.1.0".
QString projectVersion();
// The git commit the program was built from (git describe), "unknown" outside a git tree.
QString gitCommit();
// What `--version` prints for `program`: "waymark-cli 0.1.0 (git 58d6563a1f)".
QString versionText(const QString& program);

} // namespace waymark::app

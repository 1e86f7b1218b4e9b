#include "version_text.hpp"

#include "waymark_version.hpp" // generated at build time (cmake/git_version.cmake)

namespace waymark::app {

QString projectVersion() {
    return QStringLiteral(WAYMARK_VERSION);
}

QString gitCommit() {
    return QStringLiteral(WAYMARK_GIT_COMMIT);
}

QString versionText(const QString& program) {
    return program + " " + projectVersion() + " (git " + gitCommit() + ")";
}

} // namespace waymark::app

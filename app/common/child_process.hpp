#pragma once

class QProcess;

namespace waymark::app {

// Makes the child `process` starts next receive SIGTERM when this process ends, however it
// ends (SIGKILL included; Linux parent-death signal); call before QProcess::start.
void endWithParent(QProcess& process);

} // namespace waymark::app

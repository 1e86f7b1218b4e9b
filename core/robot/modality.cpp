#include "robot/modality.hpp"

namespace waymark {

void ModalityHost::log(const std::string& level, const std::string& message) const {
    events.push_back(protocol::LogEvent{
        protocol::logLevelFromString(level).value_or(protocol::LogLevel::Info), message});
}

} // namespace waymark

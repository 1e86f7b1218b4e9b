#include "robot/modality.hpp"

#include "base/input_error.hpp"

namespace waymark {

void ModalityHost::log(const std::string& level, const std::string& message) const {
    events.push_back(protocol::LogEvent{
        protocol::logLevelFromString(level).value_or(protocol::LogLevel::Info), message});
}

void Modality::restoreMap(const protocol::MapGetReply&) {
    throw InputError("saved map", "",
                     "the " + std::string(name()) + " modality keeps no saved maps");
}

} // namespace waymark

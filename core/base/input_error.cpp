#include "base/input_error.hpp"

#include <utility>

namespace waymark {

namespace {

// Joins the known parts with ": " so that a message never shows empty slots like ": : ".
std::string composeMessage(const std::string& source, const std::string& pointer,
                           const std::string& problem, int line, int column) {
    std::string out;
    const auto append = [&out](const std::string& part) {
        if (part.empty())
            return;
        if (!out.empty())
            out += ": ";
        out += part;
    };
    append(source);
    if (line > 0)
        append(column > 0 ? std::to_string(line) + ":" + std::to_string(column)
                          : std::to_string(line));
    append(pointer);
    append(problem);
    return out;
}

} // namespace

InputError::InputError(std::string source, std::string pointer, std::string problem, int line,
                       int column)
    : std::runtime_error(composeMessage(source, pointer, problem, line, column)),
      source_(std::move(source)), pointer_(std::move(pointer)), problem_(std::move(problem)),
      line_(line), column_(column) {}

} // namespace waymark

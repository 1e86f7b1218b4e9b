#pragma once

#include <stdexcept>
#include <string>

namespace waymark {

// Raised for any bad input file or message. what() reads
// "<source>: <line>:<col>: <field pointer>: <what is wrong>" (parts that are unknown are left
// out), e.g. "ladder.world.json: /corridors/nodes/B/1: expected a number, got string".
class InputError : public std::runtime_error {
  public:
    InputError(std::string source, std::string pointer, std::string problem, int line = 0,
               int column = 0);

    const std::string& source() const { return source_; }
    const std::string& pointer() const { return pointer_; }
    const std::string& problem() const { return problem_; }
    int line() const { return line_; }
    int column() const { return column_; }

  private:
    std::string source_, pointer_, problem_;
    int line_ = 0, column_ = 0;
};

} // namespace waymark

#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace waymark::cli {

// A usage error: the CLI prints it with the command's usage and exits with status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parsed command-line words: positional arguments and `--name value` / `-o value` options.
struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    bool help = false;

    // Returns the value of an option, or nothing.
    std::optional<std::string> get(const std::string& name) const;
    // Returns the value of an option; throws UsageError when absent.
    std::string require(const std::string& name) const;
};

// Splits argv words into Args. `valueOptions` lists options that take a value (e.g. "-o",
// "--report"), `flagOptions` those that do not; anything else starting with '-' is a UsageError.
Args parseArgs(const std::vector<std::string>& words, const std::vector<std::string>& valueOptions,
               const std::vector<std::string>& flagOptions = {});

} // namespace waymark::cli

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
// Every value an option was given is kept, in order: repeatable options read them all.
struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::vector<std::string>> options;
    bool help = false;

    // Returns the value of an option, or nothing; throws UsageError when it was given twice
    // (a second value silently replacing the first would hide a typo).
    std::optional<std::string> get(const std::string& name) const;
    // Returns the value of an option; throws UsageError when absent or given twice.
    std::string require(const std::string& name) const;
    // Returns every value of a repeatable option, in command-line order (empty when absent).
    std::vector<std::string> all(const std::string& name) const;
};

// Splits argv words into Args. `valueOptions` lists options that take a value (e.g. "-o",
// "--report"), `flagOptions` those that do not; anything else starting with '-' is a UsageError.
Args parseArgs(const std::vector<std::string>& words, const std::vector<std::string>& valueOptions,
               const std::vector<std::string>& flagOptions = {});

// Returns `text`, the value of `option`, as a finite length > 0 in metres; else a UsageError
// "<option> needs a positive length in metres<hint>, got '<text>'".
double parsePositiveLength(const std::string& option, const std::string& text,
                           const std::string& hint = "");

} // namespace waymark::cli

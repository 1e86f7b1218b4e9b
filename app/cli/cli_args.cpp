#include "cli_args.hpp"

#include <algorithm>

namespace waymark::cli {

std::optional<std::string> Args::get(const std::string& name) const {
    const auto it = options.find(name);
    if (it == options.end() || it->second.empty())
        return std::nullopt;
    if (it->second.size() > 1)
        throw UsageError("option " + name + " given " + std::to_string(it->second.size()) +
                         " times; it takes one value");
    return it->second.front();
}

std::vector<std::string> Args::all(const std::string& name) const {
    const auto it = options.find(name);
    return it == options.end() ? std::vector<std::string>{} : it->second;
}

std::string Args::require(const std::string& name) const {
    if (auto v = get(name))
        return *v;
    throw UsageError("missing option " + name);
}

Args parseArgs(const std::vector<std::string>& words, const std::vector<std::string>& valueOptions,
               const std::vector<std::string>& flagOptions) {
    Args args;
    auto contains = [](const std::vector<std::string>& v, const std::string& s) {
        return std::find(v.begin(), v.end(), s) != v.end();
    };
    for (size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        if (w == "--help" || w == "-h") {
            args.help = true;
        } else if (contains(valueOptions, w)) {
            if (i + 1 >= words.size())
                throw UsageError("option " + w + " needs a value");
            args.options[w].push_back(words[++i]);
        } else if (contains(flagOptions, w)) {
            args.options[w] = {"1"}; // a flag given twice is still one flag
        } else if (w.size() > 1 && w[0] == '-') {
            throw UsageError("unknown option " + w);
        } else {
            args.positional.push_back(w);
        }
    }
    return args;
}

} // namespace waymark::cli

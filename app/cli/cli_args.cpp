#include "cli_args.hpp"

#include <QCommandLineParser>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <string>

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

namespace {

// QCommandLineParser names options without their dashes ("report" for "--report").
QString bare(const std::string& dashed) {
    return QString::fromStdString(dashed.substr(dashed.find_first_not_of('-')));
}

} // namespace

// Qt's parser splits the words (repeated values in order, "--name=value", "--" ending the
// options); the messages stay the CLI's own, naming the word as the user typed it.
Args parseArgs(const std::vector<std::string>& words, const std::vector<std::string>& valueOptions,
               const std::vector<std::string>& flagOptions) {
    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser.addOption(QCommandLineOption(QStringList{"h", "help"}));
    for (const auto& o : valueOptions)
        parser.addOption(QCommandLineOption(bare(o), QString(), "value"));
    for (const auto& o : flagOptions)
        parser.addOption(QCommandLineOption(bare(o)));
    // A value option as the last word: the value is missing (elsewhere the next word is it).
    if (!words.empty() &&
        std::find(valueOptions.begin(), valueOptions.end(), words.back()) != valueOptions.end())
        throw UsageError("option " + words.back() + " needs a value");
    QStringList argv{"waymark-cli"};
    for (const auto& w : words)
        argv << QString::fromStdString(w);
    if (!parser.parse(argv)) {
        for (const QString& name : parser.unknownOptionNames())
            for (const auto& w : words)
                if (w.size() > 1 && w[0] == '-' && bare(w.substr(0, w.find('='))) == name)
                    throw UsageError("unknown option " + w);
        throw UsageError(parser.errorText().toStdString());
    }
    Args args;
    args.help = parser.isSet("help");
    for (const QString& p : parser.positionalArguments())
        args.positional.push_back(p.toStdString());
    for (const auto& o : valueOptions)
        for (const QString& v : parser.values(bare(o)))
            args.options[o].push_back(v.toStdString());
    for (const auto& o : flagOptions)
        if (parser.isSet(bare(o)))
            args.options[o] = {"1"}; // a flag given twice is still one flag
    return args;
}

double parsePositiveLength(const std::string& option, const std::string& text,
                           const std::string& hint) {
    try {
        size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v) && v > 0)
            return v;
    } catch (const std::exception&) {
    }
    throw UsageError(option + " needs a positive length in metres" + hint + ", got '" + text + "'");
}

} // namespace waymark::cli

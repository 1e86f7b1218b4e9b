#include "markers/code_labels.hpp"

#include <set>
#include <stdexcept>

namespace waymark {

namespace {

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos)
        return {};
    const auto last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

// A label is printed and read back byte for byte; the detector reports ISO 8859-1, so only
// printable ASCII round-trips unchanged. Spaces would be invisible on the sheet.
void checkLabel(const std::string& label, const std::string& item) {
    for (const char ch : label) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == ' ' || c == '\t')
            throw std::invalid_argument(item + ": a label cannot contain spaces");
        if (c < 0x21 || c > 0x7E)
            throw std::invalid_argument(item +
                                        ": labels use printable ASCII only (letters, digits, "
                                        "punctuation)");
    }
}

// One end of a range: the text before the trailing digits, and the digits.
struct RangeEnd {
    std::string prefix, digits;
};

RangeEnd splitEnd(const std::string& end, const std::string& item) {
    size_t i = end.size();
    while (i > 0 && end[i - 1] >= '0' && end[i - 1] <= '9')
        --i;
    RangeEnd r{end.substr(0, i), end.substr(i)};
    if (r.digits.empty())
        throw std::invalid_argument(item + ": '" + end +
                                    "' does not end in a number (a range looks like A01-A40)");
    if (r.digits.size() > 9)
        throw std::invalid_argument(item + ": '" + end + "' has a number of more than 9 digits");
    return r;
}

std::string padded(long long n, size_t width) {
    std::string s = std::to_string(n);
    if (s.size() < width)
        s.insert(0, width - s.size(), '0');
    return s;
}

} // namespace

std::vector<std::string> parseCodeLabels(const std::string& text) {
    if (trim(text).empty())
        throw std::invalid_argument("no labels given (e.g. A01-A40 or A01,A05,B10-B12)");
    std::vector<std::string> labels;
    std::set<std::string> seen;
    auto add = [&](const std::string& label, const std::string& item) {
        if (!seen.insert(label).second)
            throw std::invalid_argument(item + ": label " + label +
                                        " is listed twice (each code on the walls must be unique)");
        if (static_cast<int>(labels.size()) >= kMaxCodeLabels)
            throw std::invalid_argument("the list expands to more than " +
                                        std::to_string(kMaxCodeLabels) + " labels");
        labels.push_back(label);
    };

    size_t start = 0;
    int index = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        const std::string item = trim(
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        ++index;
        if (item.empty())
            throw std::invalid_argument("item " + std::to_string(index) +
                                        " of the list is empty (two commas in a row, or a "
                                        "comma at an end)");
        const size_t dash = item.find('-');
        if (dash == std::string::npos) {
            checkLabel(item, item);
            add(item, item);
        } else {
            if (item.find('-', dash + 1) != std::string::npos)
                throw std::invalid_argument(item + ": a range has exactly one '-' (e.g. A01-A40)");
            const std::string from = trim(item.substr(0, dash));
            const std::string to = trim(item.substr(dash + 1));
            if (from.empty() || to.empty())
                throw std::invalid_argument(item + ": a range needs both ends (e.g. A01-A40)");
            checkLabel(from, item);
            checkLabel(to, item);
            const RangeEnd a = splitEnd(from, item);
            const RangeEnd b = splitEnd(to, item);
            if (a.prefix != b.prefix)
                throw std::invalid_argument(item + ": the ends have different prefixes ('" +
                                            a.prefix + "' and '" + b.prefix + "')");
            const long long lo = std::stoll(a.digits);
            const long long hi = std::stoll(b.digits);
            if (hi < lo)
                throw std::invalid_argument(item + ": range runs backwards");
            // A01-A40 pads to two digits; A8-A12 is unpadded. A zero-padded end of another
            // width (A01-A0040) is ambiguous, so it is refused rather than guessed.
            const bool b_padded = b.digits.size() > 1 && b.digits[0] == '0';
            if (b.digits.size() != a.digits.size() &&
                (b_padded || b.digits.size() < a.digits.size()))
                throw std::invalid_argument(item + ": the ends are padded to different widths (" +
                                            std::to_string(a.digits.size()) + " and " +
                                            std::to_string(b.digits.size()) + " digits)");
            if (hi - lo >= kMaxCodeLabels)
                throw std::invalid_argument(item + ": range of " + std::to_string(hi - lo + 1) +
                                            " labels; at most " + std::to_string(kMaxCodeLabels));
            for (long long n = lo; n <= hi; ++n)
                add(a.prefix + padded(n, a.digits.size()), item);
        }
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    return labels;
}

} // namespace waymark

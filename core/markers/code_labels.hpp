#pragma once

#include <string>
#include <vector>

namespace waymark {

// Upper bound on the labels one list may expand to: a typo such as A1-A99999 should fail
// at once rather than lay out thousands of pages.
inline constexpr int kMaxCodeLabels = 10000;

// Expands a label list as an operator types it: comma-separated items, each a single label
// ("B10") or a range of one prefix and a number ("A01-A40" -> A01, A02, ..., A40; the start's
// zero padding is kept). Whitespace around items and around '-' is ignored. Returns the labels
// in the order given; throws std::invalid_argument naming the offending item when the list is
// empty, an item is empty, a range runs backwards or mixes prefixes or paddings, a label is not
// printable ASCII, a label repeats, or the list expands to more than kMaxCodeLabels.
std::vector<std::string> parseCodeLabels(const std::string& text);

} // namespace waymark

#include "markers/code_labels.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace waymark {
namespace {

using Labels = std::vector<std::string>;

// The message of the std::invalid_argument `text` raises, or "" when it parses.
std::string errorOf(const std::string& text) {
    try {
        parseCodeLabels(text);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return {};
}

TEST(CodeLabels, RangeKeepsThePadding) {
    const Labels l = parseCodeLabels("A01-A40");
    ASSERT_EQ(l.size(), 40u);
    EXPECT_EQ(l.front(), "A01");
    EXPECT_EQ(l[8], "A09");
    EXPECT_EQ(l[9], "A10");
    EXPECT_EQ(l.back(), "A40");
}

TEST(CodeLabels, CommaListMixesSinglesAndRanges) {
    EXPECT_EQ(parseCodeLabels("A01,A05,B10-B12"), (Labels{"A01", "A05", "B10", "B11", "B12"}));
    EXPECT_EQ(parseCodeLabels(" A01 , B1 - B3 "), (Labels{"A01", "B1", "B2", "B3"}));
}

TEST(CodeLabels, SingleLabelsAndDegenerateRanges) {
    EXPECT_EQ(parseCodeLabels("X"), (Labels{"X"}));
    EXPECT_EQ(parseCodeLabels("C7-C7"), (Labels{"C7"}));
    EXPECT_EQ(parseCodeLabels("17-19"), (Labels{"17", "18", "19"})); // empty prefix
}

TEST(CodeLabels, UnpaddedRangeGrowsInWidth) {
    EXPECT_EQ(parseCodeLabels("A8-A11"), (Labels{"A8", "A9", "A10", "A11"}));
    EXPECT_EQ(parseCodeLabels("A098-A101"), (Labels{"A098", "A099", "A100", "A101"}));
}

TEST(CodeLabels, PreciseErrors) {
    EXPECT_EQ(errorOf("A40-A01"), "A40-A01: range runs backwards");
    EXPECT_EQ(errorOf("A10-A9"), "A10-A9: range runs backwards");
    EXPECT_EQ(errorOf("A01-B05"), "A01-B05: the ends have different prefixes ('A' and 'B')");
    EXPECT_EQ(errorOf("A01-A0040"), "A01-A0040: the ends are padded to different widths (2 and 4 "
                                    "digits)");
    EXPECT_EQ(errorOf("A01-A1"),
              "A01-A1: the ends are padded to different widths (2 and 1 digits)");
    EXPECT_NE(errorOf("").find("no labels given"), std::string::npos);
    EXPECT_NE(errorOf("  ").find("no labels given"), std::string::npos);
    EXPECT_NE(errorOf("A01,,A02").find("item 2 of the list is empty"), std::string::npos);
    EXPECT_NE(errorOf("A01,").find("item 2 of the list is empty"), std::string::npos);
    EXPECT_NE(errorOf("A01-").find("A01-: a range needs both ends"), std::string::npos);
    EXPECT_NE(errorOf("A-B").find("A-B: 'A' does not end in a number"), std::string::npos);
    EXPECT_NE(errorOf("A1-A2-A3").find("exactly one '-'"), std::string::npos);
    EXPECT_NE(errorOf("A01,A01").find("label A01 is listed twice"), std::string::npos);
    EXPECT_NE(errorOf("A01-A05,A03").find("A03: label A03 is listed twice"), std::string::npos);
    EXPECT_NE(errorOf("A 1").find("cannot contain spaces"), std::string::npos);
    EXPECT_NE(errorOf("\xc3\xa9t\xc3\xa9").find("printable ASCII"), std::string::npos);
    EXPECT_NE(errorOf("A1-A99999").find("at most 10000"), std::string::npos);
    EXPECT_NE(errorOf("A1-A1234567890").find("more than 9 digits"), std::string::npos);
}

} // namespace
} // namespace waymark

// waymark-cli's option parsing (QCommandLineParser underneath): repeated values kept in order,
// "--name=value", "--" ending the options, and the CLI's own messages naming the typed word.
#include "cli_args.hpp"

#include <gtest/gtest.h>

using namespace waymark::cli;

namespace {

std::string usageError(const std::vector<std::string>& words) {
    try {
        parseArgs(words, {"--route", "-o"}, {"--json"});
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(CliArgs, RepeatedValuesAreKeptInOrderBesidePositionals) {
    const Args a = parseArgs(
        {"in.json", "--route", "A,B", "-o", "out.json", "--route=C,D", "-", "--json", "--json"},
        {"--route", "-o"}, {"--json"});
    EXPECT_EQ(a.positional, (std::vector<std::string>{"in.json", "-"}));
    EXPECT_EQ(a.all("--route"), (std::vector<std::string>{"A,B", "C,D"}));
    EXPECT_EQ(a.require("-o"), "out.json");
    EXPECT_EQ(a.all("--json"), std::vector<std::string>{"1"}); // a flag twice is one flag
    EXPECT_FALSE(a.help);
    EXPECT_THROW(a.get("--route"), UsageError); // one value wanted, two given
    EXPECT_EQ(a.get("--missing"), std::nullopt);
}

TEST(CliArgs, AValueMayLookLikeAnOptionAndDoubleDashEndsTheOptions) {
    const Args a =
        parseArgs({"--route", "--json", "--", "--not-an-option"}, {"--route"}, {"--json"});
    EXPECT_EQ(a.require("--route"), "--json");
    EXPECT_EQ(a.positional, std::vector<std::string>{"--not-an-option"});
    EXPECT_TRUE(parseArgs({"-h"}, {}).help);
    EXPECT_TRUE(parseArgs({"x", "--help"}, {}).help);
}

TEST(CliArgs, MessagesNameTheWordAsTyped) {
    EXPECT_EQ(usageError({"--rout", "A"}), "unknown option --rout");
    EXPECT_EQ(usageError({"-x"}), "unknown option -x");
    EXPECT_EQ(usageError({"--nope=3"}), "unknown option --nope=3");
    EXPECT_EQ(usageError({"in.json", "-o"}), "option -o needs a value");
    EXPECT_NE(usageError({"--json=yes"}).find("json"), std::string::npos);
    try {
        parseArgs({}, {}).require("--report");
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "missing option --report");
    }
}

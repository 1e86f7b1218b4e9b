#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace waymark {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// A fresh directory per test, removed afterwards, so that tests never see each other's files.
class JsonFileTest : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("waymark_json_file_test_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name), std::ios::binary) << text;
    }
    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_))
            names.push_back(e.path().filename());
        std::sort(names.begin(), names.end());
        return names;
    }
    static std::string slurp(const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    fs::path dir_;
};

// Returns what() of the InputError `f` throws, or a marker when it throws nothing.
template <class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "<no InputError>";
}

TEST(InputErrorTest, MessageLeavesOutUnknownParts) {
    EXPECT_STREQ(InputError("w.json", "/a/b", "bad", 3, 7).what(), "w.json: 3:7: /a/b: bad");
    EXPECT_STREQ(InputError("w.json", "/a/b", "bad").what(), "w.json: /a/b: bad");
    EXPECT_STREQ(InputError("w.json", "", "bad", 3, 7).what(), "w.json: 3:7: bad");
    EXPECT_STREQ(InputError("w.json", "", "bad", 3).what(), "w.json: 3: bad");
    EXPECT_STREQ(InputError("", "/x", "bad").what(), "/x: bad");
    const InputError e("s", "/p", "problem", 2, 5);
    EXPECT_EQ(e.source(), "s");
    EXPECT_EQ(e.pointer(), "/p");
    EXPECT_EQ(e.problem(), "problem");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 5);
}

TEST_F(JsonFileTest, ReadsObject) {
    write("a.json", R"({"z": 1, "a": [true, "x"]})");
    const nlohmann::json j = readJsonFile(path("a.json"));
    EXPECT_EQ(j["z"], 1);
    const Json o = readOrderedJsonFile(path("a.json"));
    EXPECT_EQ(o.begin().key(), "z"); // file order kept
}

TEST_F(JsonFileTest, MissingFile) {
    EXPECT_EQ(errorOf([&] { readJsonFile(path("nope.json")); }),
              path("nope.json") + ": cannot open file: No such file or directory");
}

TEST_F(JsonFileTest, DirectoryIsNotAFile) {
    EXPECT_EQ(errorOf([&] { readJsonFile(dir_.string()); }),
              dir_.string() + ": cannot open file: it is a directory");
}

TEST_F(JsonFileTest, SyntaxErrorHasLineAndColumn) {
    write("s.json", "{\n  \"a\": 1,\n  \"b\": }\n");
    EXPECT_EQ(errorOf([&] { readJsonFile(path("s.json")); }),
              path("s.json") + ": 3:8: syntax error while parsing value - unexpected '}'; "
                               "expected '[', '{', or a literal");
    // A bad literal is reported just after its last character, on its own line.
    EXPECT_EQ(errorOf([] { parseJsonText("{\n  \"a\": tru\n}", "t"); }),
              "t: 2:11: syntax error while parsing value - invalid literal; last read: "
              "'\"a\": tru<U+000A>'");
    EXPECT_EQ(errorOf([] { parseOrderedJsonText("", "t"); }),
              "t: 1:1: syntax error while parsing value - unexpected end of input; expected "
              "'[', '{', or a literal");
}

TEST_F(JsonFileTest, SyntaxErrorKeepsLineAndColumnFields) {
    try {
        parseJsonText("{\"a\": 1", "t");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 1);
        EXPECT_EQ(e.column(), 8);
        EXPECT_EQ(e.source(), "t");
        EXPECT_EQ(e.pointer(), "");
    }
}

TEST_F(JsonFileTest, TopLevelMustBeAnObject) {
    write("arr.json", "[1, 2]");
    EXPECT_EQ(errorOf([&] { readJsonFile(path("arr.json")); }),
              path("arr.json") + ": expected a JSON object at the top level, got array");
}

TEST_F(JsonFileTest, WriteFileAtomicWritesAndLeavesNoTemporary) {
    writeFileAtomic(path("out.txt"), "hello");
    EXPECT_EQ(slurp(path("out.txt")), "hello");
    writeFileAtomic(path("out.txt"), "replaced");
    EXPECT_EQ(slurp(path("out.txt")), "replaced");
    EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"});
}

TEST_F(JsonFileTest, WriteFileAtomicIntoMissingDirectoryThrows) {
    const std::string target = path("no/such/dir/out.txt");
    try {
        writeFileAtomic(target, "x");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + target +
                                             ": cannot create temporary file in " +
                                             path("no/such/dir") + ": No such file or directory");
    }
    EXPECT_FALSE(fs::exists(path("no")));
    EXPECT_TRUE(listing().empty());
}

TEST_F(JsonFileTest, WriteFileAtomicFailedRenameRemovesTemporary) {
    // A directory cannot be replaced by a file: rename() fails after the temporary exists.
    fs::create_directory(path("target"));
    EXPECT_THROW(writeFileAtomic(path("target"), "x"), std::runtime_error);
    EXPECT_EQ(listing(), std::vector<std::string>{"target"});
    EXPECT_TRUE(fs::is_empty(path("target")));
}

TEST_F(JsonFileTest, WriteJsonFileAtomicIsPrettyWithTrailingNewline) {
    writeJsonFileAtomic(path("j.json"), nlohmann::json{{"a", 1}});
    EXPECT_EQ(slurp(path("j.json")), "{\n  \"a\": 1\n}\n");
    writeJsonFileAtomic(path("o.json"), Json{{"z", 1}, {"a", 2}});
    EXPECT_EQ(slurp(path("o.json")), "{\n  \"z\": 1,\n  \"a\": 2\n}\n");
}

TEST(CheckFormatTest, AcceptsAndRejects) {
    const auto check = [](const std::string& text, const std::string& prefix = "") {
        return errorOf(
            [&] { checkFormat(nlohmann::json::parse(text), "f.json", "waymark-x", 1, prefix); });
    };
    EXPECT_EQ(check(R"({"format": "waymark-x", "version": 1})"), "<no InputError>");
    EXPECT_EQ(check(R"({"version": 1})"), "f.json: /format: missing required field");
    EXPECT_EQ(check(R"({"format": 3, "version": 1})"),
              "f.json: /format: expected a string, got number");
    EXPECT_EQ(check(R"({"format": "waymark-y", "version": 1})"),
              "f.json: /format: expected \"waymark-x\", got \"waymark-y\"");
    EXPECT_EQ(check(R"({"format": "waymark-x"})"), "f.json: /version: missing required field");
    EXPECT_EQ(check(R"({"format": "waymark-x", "version": "1"})"),
              "f.json: /version: expected an integer, got string");
    EXPECT_EQ(check(R"({"format": "waymark-x", "version": 1.5})"),
              "f.json: /version: expected an integer, got 1.5");
    EXPECT_EQ(check(R"({"format": "waymark-x", "version": 2})"),
              "f.json: /version: unsupported version 2 (this reader supports version 1)");
    EXPECT_EQ(check(R"({"format": "waymark-x", "version": 2})", "/world"),
              "f.json: /world/version: unsupported version 2 (this reader supports version 1)");
    EXPECT_EQ(check(R"([1])", "/world"), "f.json: /world: expected an object, got array");
}

TEST(JsonCursorTest, PointerEscaping) {
    EXPECT_EQ(escapePointerToken("a/b~c"), "a~1b~0c");
    EXPECT_EQ(escapePointerToken("~1"), "~01"); // "~" first, so "~1" does not become "/"
    const Json j = Json::parse(R"({"a/b": {"~x": "s"}})");
    const JsonCursor root(j, "f");
    EXPECT_EQ(errorOf([&] { root.child("a/b").requireNumber("~x"); }),
              "f: /a~1b/~0x: expected a number, got string");
    // The escaped pointer finds the value again.
    EXPECT_EQ(j.at(Json::json_pointer("/a~1b/~0x")), "s");
}

TEST(JsonCursorTest, TypedAccess) {
    const Json j = Json::parse(
        R"({"n": 2.5, "neg": -1, "zero": 0, "s": "t", "b": false, "i": 7, "arr": [1, "x"],
            "obj": {"k": 1}})");
    const JsonCursor c(j, "f", "/p");
    EXPECT_EQ(c.requireNumber("n"), 2.5);
    EXPECT_EQ(c.optionalNumber("missing", 4.0), 4.0);
    EXPECT_EQ(c.requirePositive("n"), 2.5);
    EXPECT_EQ(c.optionalPositive("missing", 1.0), 1.0);
    EXPECT_EQ(c.requireNonNegative("zero"), 0.0);
    EXPECT_EQ(c.requireInteger("i"), 7);
    EXPECT_EQ(c.optionalInteger("missing", 3), 3);
    EXPECT_EQ(c.requireString("s"), "t");
    EXPECT_EQ(c.optionalString("missing", "d"), "d");
    EXPECT_FALSE(c.requireBool("b"));
    EXPECT_TRUE(c.optionalBool("missing", true));
    EXPECT_EQ(c.requireArray("arr").size(), 2u);
    EXPECT_EQ(c.requireArray("arr").at(1).pointer(), "/p/arr/1");
    EXPECT_EQ(c.requireObject("obj").members().at(0).first, "k");
    EXPECT_FALSE(c.optionalArray("missing").has_value());
    EXPECT_TRUE(c.has("s"));

    EXPECT_EQ(errorOf([&] { c.requireNumber("missing"); }),
              "f: /p/missing: missing required field");
    EXPECT_EQ(errorOf([&] { c.requireNumber("s"); }), "f: /p/s: expected a number, got string");
    EXPECT_EQ(errorOf([&] { c.requirePositive("neg"); }), "f: /p/neg: must be > 0, got -1");
    EXPECT_EQ(errorOf([&] { c.requirePositive("zero"); }), "f: /p/zero: must be > 0, got 0");
    EXPECT_EQ(errorOf([&] { c.requireNonNegative("neg"); }), "f: /p/neg: must be >= 0, got -1");
    EXPECT_EQ(errorOf([&] { c.requireInteger("n"); }), "f: /p/n: expected an integer, got 2.5");
    EXPECT_EQ(errorOf([&] { c.requireString("b"); }), "f: /p/b: expected a string, got boolean");
    EXPECT_EQ(errorOf([&] { c.requireBool("s"); }), "f: /p/s: expected a boolean, got string");
    EXPECT_EQ(errorOf([&] { c.requireArray("obj"); }), "f: /p/obj: expected an array, got object");
    EXPECT_EQ(errorOf([&] { c.requireObject("arr"); }), "f: /p/arr: expected an object, got array");
    EXPECT_EQ(errorOf([&] { c.requireArray("arr").at(5); }),
              "f: /p/arr: index 5 out of range (2 items)");
    EXPECT_EQ(errorOf([&] { c.child("s").requireNumber("x"); }),
              "f: /p/s: expected an object, got string");
}

// An int field reads through a range check: a 64-bit value is never stored wrapped (the
// marker_map fuzz campaign found samples 3333733333 stored as -961233963).
TEST(JsonCursorTest, IntegerInRange) {
    const Json j = Json::parse(R"({"big": 3333733333, "neg": -1, "i": 7, "f": 1.5})");
    const JsonCursor c(j, "f", "/p");
    EXPECT_EQ(c.requireIntegerIn("i", 0, 7), 7);
    EXPECT_EQ(c.requireIntegerIn("neg", -1, 0), -1);
    EXPECT_EQ(c.optionalIntegerIn("missing", 42, 0, 10), 42); // the fallback is not checked
    EXPECT_EQ(errorOf([&] { c.requireIntegerIn("big", 0, std::numeric_limits<int>::max()); }),
              "f: /p/big: expected an integer from 0 to 2147483647, got 3333733333");
    EXPECT_EQ(errorOf([&] { c.optionalIntegerIn("neg", 0, 0, 5); }),
              "f: /p/neg: expected an integer from 0 to 5, got -1");
    EXPECT_EQ(errorOf([&] { c.requireIntegerIn("i", 8, 9); }),
              "f: /p/i: expected an integer from 8 to 9, got 7");
    EXPECT_EQ(errorOf([&] { c.requireIntegerIn("f", 0, 9); }),
              "f: /p/f: expected an integer, got 1.5");
    EXPECT_EQ(errorOf([&] { c.requireIntegerIn("missing", 0, 9); }),
              "f: /p/missing: missing required field");
}

TEST(JsonCursorTest, RejectUnknownKeys) {
    const Json j = Json::parse(R"({"a": 1, "b": 2, "cc": 3})");
    const JsonCursor c(j, "f");
    EXPECT_EQ(errorOf([&] {
                  c.rejectUnknownKeys({"a", "b", "c"});
              }),
              "f: /cc: unknown field (allowed: a, b, c)");
    EXPECT_EQ(errorOf([&] { c.rejectUnknownKeys({"a", "b", "cc"}); }), "<no InputError>");
}

} // namespace
} // namespace waymark

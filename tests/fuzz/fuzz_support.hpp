#pragma once
// Shared checks of the libFuzzer targets (tests/fuzz/README.md). A target returns normally on
// input its reader refuses with InputError; anything else escaping (another exception type, a
// sanitizer report, a failed property) is a finding.

#include "base/input_error.hpp"
#include "base/json_file.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace waymark::fuzz {

// Reports a broken property and aborts, so that libFuzzer keeps the input as a crash.
[[noreturn]] inline void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz property broken: %s\n", what.c_str());
    std::abort();
}

// Returns the bytes as a string (the readers take text).
inline std::string text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs one JSON reader on `bytes`: `parse(json, source)` must accept the input or throw
// InputError, and what it accepts must survive writing and reading back unchanged
// (`write(parse(write(x)))` equals `write(x)`), which is what a saved file relies on.
template <class Parse, class Write>
void checkJsonReader(const std::string& bytes, Parse parse, Write write) {
    nlohmann::ordered_json doc;
    try {
        doc = parseOrderedJsonText(bytes, "fuzz");
    } catch (const InputError&) {
        return;
    }
    nlohmann::ordered_json written;
    try {
        written = write(parse(doc, "fuzz"));
    } catch (const InputError&) {
        return;
    }
    try {
        const auto again = write(parse(written, "written"));
        if (again != written)
            fail("written and read back differs:\n" + written.dump() + "\n" + again.dump());
    } catch (const InputError& e) {
        fail(std::string("the written form is refused: ") + e.what() + "\n" + written.dump());
    }
}

} // namespace waymark::fuzz

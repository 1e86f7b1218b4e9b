// The studio's `.waymark` project reader: refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "project_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    studio::ProjectData project;
    try {
        project = studio::parseProject(fuzz::text(data, size), "fuzz");
    } catch (const InputError&) {
        return 0;
    }
    const std::string written = studio::projectToJsonText(project);
    try {
        if (studio::projectToJsonText(studio::parseProject(written, "written")) != written)
            fuzz::fail("a project does not survive saving:\n" + written);
    } catch (const InputError& e) {
        fuzz::fail(std::string("a saved project is refused: ") + e.what() + "\n" + written);
    }
    return 0;
}

// The known-robots list (protocol/known_robots.hpp): refuses with InputError or reads back
// what it writes.
#include "fuzz_support.hpp"
#include "protocol/known_robots.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    using namespace waymark::protocol;
    std::vector<KnownRobot> robots;
    try {
        robots = parseKnownRobots(fuzz::text(data, size), "fuzz");
    } catch (const InputError&) {
        return 0;
    }
    const std::string written = formatKnownRobots(robots);
    std::vector<KnownRobot> again;
    try {
        again = parseKnownRobots(written, "written");
    } catch (const InputError& e) {
        fuzz::fail(std::string("the written list is refused: ") + e.what());
    }
    if (formatKnownRobots(again) != written)
        fuzz::fail("the list changed on the way back");
    for (const KnownRobot& r : robots)
        if (checkPin(again, r.address, r.fingerprint) != PinCheck::Trusted &&
            checkPin(again, r.address, r.fingerprint) != PinCheck::Changed)
            fuzz::fail("a listed robot is unknown after the round trip: " + r.address);
    return 0;
}

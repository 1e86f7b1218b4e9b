#include "base/input_error.hpp"
#include "protocol/learn_events.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace waymark::protocol {
namespace {

// What a client reads of `e` after the wire: serialised, then parsed by parseServerMessage.
LearnEvent overTheWire(const LearnEvent& e) {
    const std::string text = serializeEvent(e);
    const ServerMessageParse back = parseServerMessage(text);
    const auto* event = std::get_if<Event>(&back);
    EXPECT_NE(event, nullptr) << text;
    const auto* learn = event ? std::get_if<LearnEvent>(event) : nullptr;
    EXPECT_NE(learn, nullptr) << text;
    return learn ? *learn : LearnEvent{};
}

TEST(LearnEvents, ALightIsWrittenWithTheDocumentedFieldsAndReadBackWhole) {
    const LearnedLight light{"l4", 41.25, 12.5, -3.75, std::nullopt};
    EXPECT_EQ(serializeEvent(learnEvent(light)),
              R"({"type":"event.learn","state":"light","id":"l4","t":41.25,"x":12.5,"y":-3.75})");
    EXPECT_EQ(learnedLight(overTheWire(learnEvent(light))), light);
    const LearnedLight labelled{"l9", 2.0, 0.5, 1.0, std::string("C")};
    EXPECT_EQ(learnedLight(overTheWire(learnEvent(labelled))), labelled);
}

TEST(LearnEvents, EachReaderAnswersOnlyForItsOwnState) {
    const LearnEvent junction = learnEvent(LearnedJunction{3, "Y4", "left", 5, 1});
    EXPECT_FALSE(learnedLight(junction));
    EXPECT_FALSE(markersExplored(junction));
    EXPECT_FALSE(learnedObservationPoint(junction));
    EXPECT_EQ(learnedJunction(overTheWire(junction)), (LearnedJunction{3, "Y4", "left", 5, 1}));
    EXPECT_FALSE(learnedJunction(learnEvent(kLearnTourDone)));
    EXPECT_EQ(serializeEvent(learnEvent(kLearnTourDone)),
              R"({"type":"event.learn","state":"tour-done"})");
}

TEST(LearnEvents, ExploredCarriesCountsFromMarkersAndNoneFromTopo) {
    MarkersExplored m{13, 2, 14, std::string("the walk limit")};
    EXPECT_EQ(markersExplored(overTheWire(learnEvent(m))), m);
    m.stopped.reset();
    EXPECT_EQ(serializeEvent(learnEvent(m)),
              R"({"type":"event.learn","state":"explored","observation_points":13,)"
              R"("global_maps":2,"codes":14})");
    // The topological explorer's "explored" is the same state without counts.
    EXPECT_FALSE(markersExplored(overTheWire(learnEvent(kLearnExplored))));
}

TEST(LearnEvents, AnObservationPointIsItsLearnMarkReply) {
    LearnMarkReply r;
    r.observation_point = "O1";
    r.codes = {"A01", "A02"};
    r.rejected = {{"A03", "too few images: 2 usable, 5 needed"}};
    r.images = 67;
    r.global_maps = 1;
    EXPECT_EQ(learnedObservationPoint(overTheWire(learnEvent(r))), r);
}

TEST(LearnEvents, AMalformedPayloadOfAKnownStateNamesTheField) {
    const LearnEvent noId{"light", nlohmann::ordered_json{{"t", 1.0}, {"x", 0.0}, {"y", 0.0}}};
    try {
        learnedLight(noId);
        FAIL() << "accepted a light without id";
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), "event.learn light");
        EXPECT_NE(std::string(e.what()).find("id"), std::string::npos) << e.what();
    }
    const LearnEvent badType{"junction", nlohmann::ordered_json{{"junction", "three"},
                                                                {"corridor", "Y4"},
                                                                {"action", "left"},
                                                                {"nodes", 5},
                                                                {"loop_closures", 1}}};
    EXPECT_THROW(learnedJunction(badType), InputError);
    const LearnEvent badCount{"explored", nlohmann::ordered_json{{"codes", 1.5}}};
    EXPECT_THROW(markersExplored(badCount), InputError);
}

} // namespace
} // namespace waymark::protocol

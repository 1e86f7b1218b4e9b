// Automatic learning through a door (link_spot): the spot beside the walk out of a room that
// reads codes of both sides through the door, which the robot knows only as the gap its walk
// crossed.
#include "markers/link_spot.hpp"
#include "synthetic_marker_world.hpp"

#include <gtest/gtest.h>

namespace waymark {
namespace {

using testing::mappedCode;

// A wall along y = 0 with a door round x = 0; the room below, the hall above. RA is on the
// room's west wall facing east, seen through the door only from the hall's east side; H1 and
// H2 are on the hall's far wall facing the door.
std::map<std::string, MappedCode> codes() {
    std::map<std::string, MappedCode> c;
    for (const MappedCode& m :
         {mappedCode("RA", -1.0, -0.6, 0.0), mappedCode("RB", 0.0, -2.5, kPi / 2),
          mappedCode("H1", 0.0, 2.5, -kPi / 2), mappedCode("H2", 1.0, 2.5, -kPi / 2)})
        c[m.label] = m;
    return c;
}

const std::set<std::string> kRoom = {"RA", "RB"};

// The walk out: two stops in the room, two in the hall, none reading both sides.
std::vector<LinkStop> walkOut() {
    return {{"S0", {0.0, -1.2}, {"RA", "RB"}},
            {"S1", {0.0, -0.6}, {"RB"}},
            {"S2", {0.0, 0.6}, {"H1"}},
            {"S3", {0.0, 1.2}, {"H1", "H2"}}};
}

TEST(LinkSpot, StandsWhereTheDoorShowsARoomCodeBesideTheHalls) {
    const auto spot = findLinkSpot(walkOut(), kRoom, codes());
    ASSERT_TRUE(spot);
    // Hand-worked: no code lies in the door's wall, so the wall is square to the walk (y = 0)
    // with the gap |x| < 0.3. From (x, y) RA's line of sight crosses y = 0 at
    // -1 + (x + 1) 0.6 / (y + 0.6): from (0.3, 0.35) at -0.18, inside, 1.61 m off and 36 deg
    // from its face, with H1 and H2 2.2 m ahead. Of the spots reading those three (four read
    // no more: RB is 2.85 m from the nearest), it lies nearest S2 (0.39 m).
    EXPECT_NEAR(spot->spot.x(), 0.3, 1e-9);
    EXPECT_NEAR(spot->spot.y(), 0.35, 1e-9);
    EXPECT_EQ(spot->near_stop, "S2");
    EXPECT_EQ(spot->room, std::vector<std::string>{"RA"});
    EXPECT_EQ(spot->others, (std::vector<std::string>{"H1", "H2"}));
}

TEST(LinkSpot, TakesTheWallFromACodeBesideTheDoorWhenTheWalkCrossedAtASlant) {
    // The same door walked through diagonally; W1 hangs on the hall side of its wall.
    auto c = codes();
    c["W1"] = mappedCode("W1", 1.0, 0.0, kPi / 2);
    const std::vector<LinkStop> stops = {{"S0", {-0.6, -0.8}, {"RB"}},
                                         {"S1", {-0.3, -0.4}, {"RB"}},
                                         {"S2", {0.3, 0.4}, {"H1"}},
                                         {"S3", {0.6, 0.8}, {"H1", "H2", "W1"}}};
    const auto spot = findLinkSpot(stops, kRoom, c);
    ASSERT_TRUE(spot);
    // The wall is W1's (y = 0), not square to the walk: from (0.6, 0.6) RA's line crosses it
    // at -0.2, inside the gap, and W1 is 0.72 m off, 34 deg from its face: four codes, and of
    // the spots that read four ((0.9, 0.6) does too) it lies nearest S2. A wall square to the
    // walk has no spot there at all.
    EXPECT_NEAR(spot->spot.x(), 0.6, 1e-9);
    EXPECT_NEAR(spot->spot.y(), 0.6, 1e-9);
    EXPECT_EQ(spot->room, std::vector<std::string>{"RA"});
    EXPECT_EQ(spot->others, (std::vector<std::string>{"H1", "H2", "W1"}));
}

TEST(LinkSpot, CountsOnlyTheRestsCodesAStopBeyondTheDoorRead) {
    // H2 is mapped (from elsewhere, maybe behind a wall the robot does not know) but no stop
    // beyond the door read it: the spot counts RA and H1 only.
    auto stops = walkOut();
    stops[3].codes = {"H1"};
    const auto spot = findLinkSpot(stops, kRoom, codes());
    ASSERT_TRUE(spot);
    EXPECT_EQ(spot->room, std::vector<std::string>{"RA"});
    EXPECT_EQ(spot->others, std::vector<std::string>{"H1"});
}

TEST(LinkSpot, NothingWhenAStopAlreadyReadBothSides) {
    auto stops = walkOut();
    stops[2].codes = {"RB", "H1", "H2"};
    EXPECT_FALSE(findLinkSpot(stops, kRoom, codes()));
}

TEST(LinkSpot, NothingWithoutADoorBetweenTheStops) {
    auto stops = walkOut();
    stops[2].codes = stops[3].codes = {"RB"}; // never out of the room
    EXPECT_FALSE(findLinkSpot(stops, kRoom, codes()));
    stops = walkOut();
    stops[0].codes = stops[1].codes = {"H1"}; // never in it
    EXPECT_FALSE(findLinkSpot(stops, kRoom, codes()));
}

TEST(LinkSpot, ASpotMustBeatTheBestStop) {
    // A stop that read one code of each side (2) is beaten by the spot that reads three.
    auto stops = walkOut();
    stops[2].codes = {"H1", "H2"};
    stops[3].codes = {"RB", "H1"};
    const auto spot = findLinkSpot(stops, kRoom, codes());
    ASSERT_TRUE(spot);
    EXPECT_EQ(spot->room.size() + spot->others.size(), 3u);
    // With RA gone from the map no spot reads a room code: nothing.
    auto fewer = codes();
    fewer.erase("RA");
    EXPECT_FALSE(findLinkSpot(walkOut(), kRoom, fewer));
}

} // namespace
} // namespace waymark

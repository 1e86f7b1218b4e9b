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

// The best spot found, nothing when none is.
std::optional<LinkSpot> best(const std::vector<LinkStop>& stops,
                             const std::map<std::string, MappedCode>& c) {
    const auto spots = findLinkSpots(stops, kRoom, c);
    if (spots.empty())
        return std::nullopt;
    return spots.front();
}

TEST(LinkSpot, StandsWhereTheDoorShowsARoomCodeBesideTheHalls) {
    const auto spot = best(walkOut(), codes());
    ASSERT_TRUE(spot);
    // Hand-worked: no code lies in the door's wall, so the wall is square to the walk (y = 0)
    // with the gap |x| < 0.3. From (x, y) RA's line of sight crosses y = 0 at
    // -1 + (x + 1) 0.6 / (y + 0.6). Four spots read RA, H1 and H2 (none reads more: RB is
    // 2.85 m from the nearest). From (0.6, 0.35) RA's line crosses at 0.01, 0.29 m inside the
    // gap's ends, RA 1.86 m off and 31 deg from its face, H1 and H2 2.23 and 2.19 m ahead; the
    // others' lines pass nearer an end: (0.9, 0.6) 0.25 m, (0.3, 0.35) 0.12 m, (0.6, 0.6)
    // 0.1 m. Its approach, 0.5 m straight out, (0.6, 0.85), lies nearest S2 (0.65 m).
    EXPECT_NEAR(spot->spot.x(), 0.6, 1e-9);
    EXPECT_NEAR(spot->spot.y(), 0.35, 1e-9);
    EXPECT_NEAR(spot->gap_margin_m, 0.3 - (-1.0 + 1.6 * 0.6 / 0.95), 1e-9);
    EXPECT_EQ(spot->near_stop, "S2");
    EXPECT_EQ(spot->room, std::vector<std::string>{"RA"});
    EXPECT_EQ(spot->others, (std::vector<std::string>{"H1", "H2"}));
}

TEST(LinkSpot, IsApproachedHeadOnFromOutOfTheWall) {
    // Straight out from the spot, 0.5 m farther from the wall: the line to the spot heads at
    // the wall, which stands ahead of the sonars 0.35 m past it, not beside the way.
    for (const LinkSpot& s : findLinkSpots(walkOut(), kRoom, codes())) {
        const Eigen::Vector2d out = s.approach - s.spot;
        EXPECT_NEAR(out.norm(), 0.5, 1e-9);
        EXPECT_NEAR(out.x(), 0.0, 1e-9) << s.spot.transpose();
        EXPECT_GT(out.y() * s.spot.y(), 0.0) << s.spot.transpose(); // away from y = 0
    }
}

TEST(LinkSpot, TakesTheWallFromACodeBesideTheDoorWhenTheWalkCrossedAtASlant) {
    // The same door walked through diagonally; W1 hangs on the hall side of its wall.
    auto c = codes();
    c["W1"] = mappedCode("W1", 1.0, 0.0, kPi / 2);
    const std::vector<LinkStop> stops = {{"S0", {-0.6, -0.8}, {"RB"}},
                                         {"S1", {-0.3, -0.4}, {"RB"}},
                                         {"S2", {0.3, 0.4}, {"H1"}},
                                         {"S3", {0.6, 0.8}, {"H1", "H2", "W1"}}};
    const auto spot = best(stops, c);
    ASSERT_TRUE(spot);
    // The wall is W1's (y = 0), not square to the walk, the gap centred where the walk
    // crossed it, (0, 0). From (0.9, 0.6) RA's line crosses it at -0.05, 0.25 m inside the
    // gap's ends, and W1 is 0.61 m off, 9 deg from its face: four codes, through the gap
    // farther from its ends than from any other spot reading four ((0.6, 0.6): 0.1 m). Its
    // approach, (0.9, 1.1), lies nearest S3 (0.42 m). A wall square to the walk has no spot there
    // at all.
    EXPECT_NEAR(spot->spot.x(), 0.9, 1e-9);
    EXPECT_NEAR(spot->spot.y(), 0.6, 1e-9);
    EXPECT_EQ(spot->near_stop, "S3");
    EXPECT_EQ(spot->room, std::vector<std::string>{"RA"});
    EXPECT_EQ(spot->others, (std::vector<std::string>{"H1", "H2", "W1"}));
}

TEST(LinkSpot, CentresTheDoorWhereTheWalkCrossedTheWall) {
    // A slanting walk from (-0.7, -0.3) to (0.5, 0.5) crosses W1's wall (y = 0) at x = -0.25,
    // 0.15 m from below its stops' middle (-0.1, 0.1): the door is centred there, and every
    // spot lies a multiple of 0.3 m along the wall from it.
    auto c = codes();
    c["W1"] = mappedCode("W1", 1.0, 0.0, kPi / 2);
    const std::vector<LinkStop> stops = {{"S0", {-0.7, -0.3}, {"RB"}}, {"S1", {0.5, 0.5}, {"H1"}}};
    const auto spots = findLinkSpots(stops, kRoom, c);
    ASSERT_FALSE(spots.empty());
    for (const LinkSpot& s : spots) {
        const double steps = (s.spot.x() + 0.25) / 0.3;
        EXPECT_NEAR(steps, std::round(steps), 1e-9) << s.spot.transpose();
    }
}

TEST(LinkSpot, CountsTheMapsCodesBeyondTheDoorsWallButNotOthersOnTheRoomsSide) {
    // H2 is mapped past the door's wall although no stop beyond the door read it: it counts.
    // X1, mapped from elsewhere on the room's side but not the room's (behind a wall the robot
    // does not know, maybe), does not, though the spot's line to it is clear.
    auto stops = walkOut();
    stops[3].codes = {"H1"};
    auto c = codes();
    c["X1"] = mappedCode("X1", 1.4, -0.8, kPi);
    const auto spot = best(stops, c);
    ASSERT_TRUE(spot);
    EXPECT_EQ(spot->room, std::vector<std::string>{"RA"});
    EXPECT_EQ(spot->others, (std::vector<std::string>{"H1", "H2"}));
    // The codes that count beyond the door are the same with or without X1.
    const auto without = best(stops, codes());
    ASSERT_TRUE(without);
    EXPECT_EQ(without->spot, spot->spot);
}

TEST(LinkSpot, SetsOutFromAStopClearOfTheDoorsWall) {
    // D, 0.22 m out from the wall east of the gap, is nearer the best spot's approach
    // (0.6, 0.85) than S2 (0.63 m to 0.65 m), but a robot sent there stands within the wall's
    // reach (and reaches a point to within the navigator's tolerance only): the robot sets out
    // from S2.
    auto stops = walkOut();
    stops.insert(stops.begin() + 2, LinkStop{"D", {0.6, 0.22}, {}});
    const auto spot = best(stops, codes());
    ASSERT_TRUE(spot);
    EXPECT_EQ(spot->near_stop, "S2");
    EXPECT_NEAR(spot->spot.x(), 0.6, 1e-9);
    EXPECT_NEAR(spot->spot.y(), 0.35, 1e-9);
    // Without the clearance D is taken.
    LinkSpotParams anywhere;
    anywhere.stop_clear_m = 0.0;
    const auto spots = findLinkSpots(stops, kRoom, codes(), anywhere);
    ASSERT_FALSE(spots.empty());
    EXPECT_EQ(spots.front().near_stop, "D");
}

TEST(LinkSpot, RanksEverySpotThatBeatsTheBestStopBestFirst) {
    const auto spots = findLinkSpots(walkOut(), kRoom, codes());
    ASSERT_GE(spots.size(), 2u);
    for (size_t k = 0; k < spots.size(); ++k) {
        EXPECT_FALSE(spots[k].room.empty());
        EXPECT_FALSE(spots[k].others.empty());
        EXPECT_GT(spots[k].gap_margin_m, 0.0);
        if (k > 0) {
            const size_t before = spots[k - 1].room.size() + spots[k - 1].others.size();
            const size_t here = spots[k].room.size() + spots[k].others.size();
            EXPECT_GE(before, here);
            // Among as many codes, the wider margin first (5 cm steps).
            if (before == here) {
                EXPECT_GT(spots[k - 1].gap_margin_m, spots[k].gap_margin_m - 0.05);
            }
        }
    }
}

TEST(LinkSpot, NothingWhenAStopAlreadyReadBothSides) {
    auto stops = walkOut();
    stops[2].codes = {"RB", "H1", "H2"};
    EXPECT_TRUE(findLinkSpots(stops, kRoom, codes()).empty());
}

TEST(LinkSpot, NothingWithoutADoorBetweenTheStops) {
    auto stops = walkOut();
    stops[2].codes = stops[3].codes = {"RB"}; // never out of the room
    EXPECT_TRUE(findLinkSpots(stops, kRoom, codes()).empty());
    stops = walkOut();
    stops[0].codes = stops[1].codes = {"H1"}; // never in it
    EXPECT_TRUE(findLinkSpots(stops, kRoom, codes()).empty());
}

TEST(LinkSpot, ASpotMustBeatTheBestStop) {
    // A stop that read one code of each side (2) is beaten by the spot that reads three.
    auto stops = walkOut();
    stops[2].codes = {"H1", "H2"};
    stops[3].codes = {"RB", "H1"};
    const auto spot = best(stops, codes());
    ASSERT_TRUE(spot);
    EXPECT_EQ(spot->room.size() + spot->others.size(), 3u);
    // With RA gone from the map no spot reads a room code: nothing.
    auto fewer = codes();
    fewer.erase("RA");
    EXPECT_TRUE(findLinkSpots(walkOut(), kRoom, fewer).empty());
}

} // namespace
} // namespace waymark

// VDA 5050 orders as the spec's rules take them (§6.6), the route they become on the user map,
// and the messages the vehicle publishes.
#include "vda5050/order_book.hpp"
#include "vda5050/order_route.hpp"
#include "vda5050/vda_messages.hpp"
#include "vda5050/vda_order.hpp"

#include "route/open_cycle_map.hpp"

#include <gtest/gtest.h>

using namespace waymark;
using namespace waymark::vda;
using json = nlohmann::ordered_json;

namespace {

json header() {
    return {{"headerId", 1},
            {"timestamp", "2026-12-24T10:00:00.00Z"},
            {"version", "2.0.0"},
            {"manufacturer", "Waymark"},
            {"serialNumber", "r1"}};
}

// An order of nodes n<first>.. at (x, 0) on map "m", the first `released` of them released.
json order(const std::string& id, int update, std::vector<std::string> names, size_t released,
           std::int64_t firstSeq = 0, const std::string& mapId = "m") {
    json o = header();
    o["orderId"] = id;
    o["orderUpdateId"] = update;
    o["nodes"] = json::array();
    o["edges"] = json::array();
    for (size_t i = 0; i < names.size(); ++i) {
        o["nodes"].push_back({{"nodeId", names[i]},
                              {"sequenceId", firstSeq + 2 * std::int64_t(i)},
                              {"released", i < released},
                              {"nodePosition", {{"x", double(i)}, {"y", 0.0}, {"mapId", mapId}}},
                              {"actions", json::array()}});
        if (i > 0)
            o["edges"].push_back({{"edgeId", names[i - 1] + "-" + names[i]},
                                  {"sequenceId", firstSeq + 2 * std::int64_t(i) - 1},
                                  {"released", i < released},
                                  {"startNodeId", names[i - 1]},
                                  {"endNodeId", names[i]},
                                  {"actions", json::array()}});
    }
    return o;
}

VdaError rejection(const json& message) {
    try {
        parseOrder(message);
    } catch (const VdaRejection& r) {
        return r.error();
    }
    return {"(accepted)", "", {}, false};
}

std::vector<std::string> ids(const json& states, const char* key) {
    std::vector<std::string> out;
    for (const auto& s : states)
        out.push_back(s[key].get<std::string>());
    return out;
}

} // namespace

TEST(VdaOrder, ReadsBaseAndHorizon) {
    const Order o = parseOrder(order("o1", 0, {"a", "b", "c", "d"}, 3));
    EXPECT_EQ(o.order_id, "o1");
    ASSERT_EQ(o.nodes.size(), 4u);
    ASSERT_EQ(o.edges.size(), 3u);
    EXPECT_EQ(o.lastBaseIndex(), 2u);
    EXPECT_EQ(o.nodes[3].sequence_id, 6);
    EXPECT_FALSE(o.nodes[3].released);
    ASSERT_TRUE(o.nodes[1].position);
    EXPECT_DOUBLE_EQ(o.nodes[1].position->xy.x(), 1.0);
    EXPECT_EQ(o.nodes[1].position->map_id, "m");
    EXPECT_EQ(o.edges[2].start_node, "c");
}

TEST(VdaOrder, MalformedOrdersAreValidationErrorsNamingTheField) {
    json o = order("o1", 0, {"a", "b"}, 2);
    o["nodes"][1].erase("released");
    auto e = rejection(o);
    EXPECT_EQ(e.type, "validationError");
    EXPECT_EQ(e.description, "order: /nodes/1/released: missing required field");

    o = order("o1", 0, {"a", "b"}, 2);
    o["orderUpdateId"] = "zero";
    e = rejection(o);
    EXPECT_EQ(e.description, "order: /orderUpdateId: expected an integer, got string");

    o = order("o1", 0, {"a", "b", "c"}, 3);
    o["edges"].erase(1);
    e = rejection(o);
    EXPECT_EQ(e.type, "validationError");
    EXPECT_EQ(e.description, "an order of 3 nodes needs 2 edges, it has 1");

    o = order("o1", 0, {"a", "b", "c"}, 3);
    o["edges"][1]["startNodeId"] = "a";
    e = rejection(o);
    EXPECT_EQ(e.description, "edge b-c joins a to c, but stands between nodes b and c");
    ASSERT_EQ(e.references.size(), 2u);
    EXPECT_EQ(e.references[1], std::make_pair(std::string("edgeId"), std::string("b-c")));

    o = order("o1", 0, {"a", "b", "c"}, 3);
    o["nodes"][2]["sequenceId"] = 5;
    EXPECT_EQ(rejection(o).description, "node c has sequenceId 5, expected 4");

    o = order("o1", 0, {"a", "b", "c"}, 1);
    o["nodes"][2]["released"] = true;
    o["edges"][1]["released"] = true;
    EXPECT_EQ(rejection(o).description,
              "node c is released after the horizon began (base before horizon)");

    o = order("o1", 0, {"a", "b"}, 2);
    o["edges"][0]["released"] = false;
    EXPECT_EQ(rejection(o).description, "edge a-b is not released but its end node is");

    o = order("o1", 0, {"a", "b"}, 0);
    EXPECT_EQ(rejection(o).description, "the first node must be released (the base starts there)");
}

TEST(VdaOrder, WhatAWaymarkRobotCannotDoIsAnOrderError) {
    json o = order("o1", 0, {"a", "b"}, 2);
    o["nodes"][1]["actions"].push_back(
        {{"actionType", "pick"}, {"actionId", "x"}, {"blockingType", "HARD"}});
    auto e = rejection(o);
    EXPECT_EQ(e.type, "orderError");
    EXPECT_EQ(e.description, "node b carries actions; a Waymark robot has none");
    EXPECT_EQ(e.references.back(), std::make_pair(std::string("nodeId"), std::string("b")));

    o = order("o1", 0, {"a", "b"}, 2);
    o["edges"][0]["trajectory"] = {
        {"degree", 1}, {"knotVector", json::array()}, {"controlPoints", json::array()}};
    EXPECT_EQ(rejection(o).type, "orderError");

    o = order("o1", 0, {"a", "b"}, 2);
    o["nodes"][1].erase("nodePosition");
    e = rejection(o);
    EXPECT_EQ(e.type, "orderError");
    EXPECT_EQ(e.description, "node b has no nodePosition; a Waymark robot drives to positions");
}

TEST(VdaOrder, InstantActionsReadActionTypeOrTheSchemasActionName) {
    json m = header();
    m["actions"] = {{{"actionType", "cancelOrder"}, {"actionId", "c1"}, {"blockingType", "HARD"}},
                    {{"actionName", "stateRequest"}, {"actionId", "s1"}, {"blockingType", "NONE"}}};
    const auto a = parseInstantActions(m);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].type, "cancelOrder");
    EXPECT_EQ(a[1].type, "stateRequest");
    m["actions"][1]["blockingType"] = "SOMETIMES";
    try {
        parseInstantActions(m);
        FAIL() << "accepted";
    } catch (const VdaRejection& r) {
        EXPECT_EQ(r.error().type, "validationError");
        EXPECT_EQ(r.error().description, "instantActions: /actions/1/blockingType: expected NONE, "
                                         "SOFT or HARD, got \"SOMETIMES\"");
    }
}

TEST(OrderBook, ANewOrderStandsOnItsFirstNodeAndDrivesItsBase) {
    OrderBook book;
    const Order o = parseOrder(order("o1", 0, {"a", "b", "c", "d"}, 3));
    ASSERT_EQ(book.classify(o), OrderBook::Kind::New);
    book.take(o, OrderBook::Kind::New);
    EXPECT_EQ(book.lastNodeId(), "a");
    EXPECT_EQ(book.lastNodeSequenceId(), 0);
    EXPECT_EQ(ids(book.nodeStates(), "nodeId"), (std::vector<std::string>{"b", "c", "d"}));
    EXPECT_EQ(ids(book.edgeStates(), "edgeId"), (std::vector<std::string>{"a-b", "b-c", "c-d"}));
    const auto drive = book.nextDrive();
    ASSERT_EQ(drive.size(), 2u); // the horizon is not driven
    EXPECT_EQ(drive[1].id, "c");
    EXPECT_TRUE(book.active());
    book.handedOver(4);
    EXPECT_TRUE(book.driving());
    EXPECT_TRUE(book.nextDrive().empty());
    book.traversed(2);
    EXPECT_EQ(book.lastNodeId(), "b");
    EXPECT_EQ(ids(book.edgeStates(), "edgeId"), (std::vector<std::string>{"b-c", "c-d"}));
    book.traversed(4);
    EXPECT_EQ(book.lastNodeId(), "c");
    EXPECT_EQ(ids(book.nodeStates(), "nodeId"), (std::vector<std::string>{"d"}));
    EXPECT_FALSE(book.active());
    EXPECT_FALSE(book.driving());
}

TEST(OrderBook, AnUpdateStitchesAtTheBasesLastNodeAndReplacesTheHorizon) {
    OrderBook book;
    const Order o = parseOrder(order("o1", 0, {"a", "b", "c", "d"}, 3));
    book.take(o, book.classify(o));
    // An update from c (sequence 4): d released now, e beyond it the new horizon.
    const Order u = parseOrder(order("o1", 1, {"c", "d", "e"}, 2, 4));
    ASSERT_EQ(book.classify(u), OrderBook::Kind::Update);
    book.take(u, OrderBook::Kind::Update);
    EXPECT_EQ(book.orderUpdateId(), 1);
    EXPECT_EQ(ids(book.nodeStates(), "nodeId"), (std::vector<std::string>{"b", "c", "d", "e"}));
    const auto drive = book.nextDrive();
    ASSERT_EQ(drive.size(), 3u);
    EXPECT_EQ(drive.back().id, "d");
    // The same update again is ignored; an older one or one not at the base's end refused.
    EXPECT_EQ(book.classify(u), OrderBook::Kind::Duplicate);
    const auto updateError = [&](const json& m) {
        try {
            book.classify(parseOrder(m));
        } catch (const VdaRejection& r) {
            EXPECT_EQ(r.error().type, "orderUpdateError");
            return r.error().description;
        }
        return std::string("(accepted)");
    };
    EXPECT_EQ(updateError(order("o1", 0, {"c", "d"}, 2, 4)),
              "orderUpdateId 0 is older than the one held, 1");
    EXPECT_EQ(updateError(order("o1", 2, {"c", "d", "e"}, 2, 4)),
              "the update starts at node c (sequenceId 4), not at the base's last node d "
              "(sequenceId 6)");
    EXPECT_EQ(updateError(order("o2", 0, {"x", "y"}, 2)),
              "order o1 is still being driven: cancel it (cancelOrder) or send it an update");
}

TEST(OrderBook, CancelDropsTheRestAndKeepsTheIds) {
    OrderBook book;
    EXPECT_FALSE(book.cancel()); // no order: noOrderToCancel
    const Order o = parseOrder(order("o1", 3, {"a", "b", "c"}, 3));
    book.take(o, book.classify(o));
    book.handedOver(4);
    book.traversed(2);
    EXPECT_TRUE(book.cancel());
    EXPECT_EQ(book.orderId(), "o1");
    EXPECT_EQ(book.orderUpdateId(), 3);
    EXPECT_EQ(book.lastNodeId(), "b");
    EXPECT_TRUE(book.nodeStates().empty());
    EXPECT_FALSE(book.driving());
    EXPECT_FALSE(book.cancel()); // cancelled already
    // A cancelled order is not updated, and a new one is taken.
    EXPECT_THROW(book.classify(parseOrder(order("o1", 4, {"c", "d"}, 2, 4))), VdaRejection);
    EXPECT_EQ(book.classify(parseOrder(order("o2", 0, {"b", "x"}, 2))), OrderBook::Kind::New);
}

TEST(OrderBook, ALostDriveGoesToTheNextDriveAgain) {
    OrderBook book;
    const Order o = parseOrder(order("o1", 0, {"a", "b", "c"}, 3));
    book.take(o, book.classify(o));
    book.handedOver(4);
    book.traversed(2);
    book.driveLost();
    const auto drive = book.nextDrive();
    ASSERT_EQ(drive.size(), 1u);
    EXPECT_EQ(drive[0].id, "c");
}

// --- Nodes on the user map, driven on the robot map.

namespace {

class OrderOnMap : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        map = std::make_unique<test_maps::OpenCycleMap>(test_maps::openCycleMap());
        graph = std::make_unique<InstanceGraph>(map->robot(), map->user);
    }
    static void TearDownTestSuite() {
        graph.reset();
        map.reset();
    }
    static std::unique_ptr<test_maps::OpenCycleMap> map;
    static std::unique_ptr<InstanceGraph> graph;

    OrderNode node(const std::string& id, const Eigen::Vector2d& onUser) const {
        OrderNode n{id, 0, true, "",
                    NodePosition{onUser, std::nullopt, std::nullopt, map->user.robot_map_id}};
        return n;
    }
    // The robot standing on the (first) record of light `truth`.
    Pose2 robotAt(const std::string& truth) const {
        return map->robot().findLight(map->records(truth).front())->pose;
    }
};
std::unique_ptr<test_maps::OpenCycleMap> OrderOnMap::map;
std::unique_ptr<InstanceGraph> OrderOnMap::graph;

const SegmentStep& lastSegmentOf(const Mission& m) {
    for (auto it = m.steps.rbegin(); it != m.steps.rend(); ++it)
        if (const auto* s = std::get_if<SegmentStep>(&*it))
            return *s;
    throw std::invalid_argument("no segment");
}

} // namespace

TEST_F(OrderOnMap, EachNodeEndsWhereTheUserMapPutsIt) {
    // From E through A to a point 1.5 m beside B: each node's drive ends where, carried back
    // onto the user map, it is the node.
    const Eigen::Vector2d a = map->light("N:A").pose.t;
    const Eigen::Vector2d nearB = map->light("N:B").pose.t + Eigen::Vector2d(0.5, 1.5);
    const std::vector<OrderNode> nodes = {node("A", a), node("B'", nearB)};
    const Pose2 start = robotAt("N:E");
    const Mission m = missionForNodes(nodes, start, map->robot(), map->user, *graph, "o1");
    EXPECT_EQ(m.map_id, map->robot().map_id);
    const auto& first = std::get<SegmentStep>(m.steps.front());
    EXPECT_LT((first.from - start.t).norm(), 1e-9); // from where the robot stands
    const auto end = robotPoseOnUserMap(*graph, Pose2(lastSegmentOf(m).to, 0.0));
    ASSERT_TRUE(end);
    EXPECT_LT((end->t - nearB).norm(), 1e-6);
    // The route's waypoint 1 (A) is a segment's end, also at A on the user map.
    bool atA = false;
    for (const auto& s : m.steps)
        if (const auto* seg = std::get_if<SegmentStep>(&s); seg && seg->waypoint == 1)
            atA = (robotPoseOnUserMap(*graph, Pose2(seg->to, 0.0))->t - a).norm() < 1e-6;
    EXPECT_TRUE(atA);
}

TEST_F(OrderOnMap, UnreachableNodesAreNoRouteErrorsNamingTheNode) {
    const Pose2 start = robotAt("N:E");
    const auto refusal = [&](const OrderNode& n) {
        try {
            missionForNodes({n}, start, map->robot(), map->user, *graph, "o1");
        } catch (const VdaRejection& r) {
            EXPECT_EQ(r.error().type, "noRouteError");
            EXPECT_EQ(r.error().references.at(0).second, n.id);
            return r.error().description;
        }
        return std::string("(accepted)");
    };
    EXPECT_EQ(refusal(node("far", Eigen::Vector2d(200, 200))).substr(0, 11), "node far is");
    OrderNode other = node("elsewhere", map->light("N:A").pose.t);
    other.position->map_id = "another-map";
    EXPECT_EQ(refusal(other), "node elsewhere lies on map another-map, the robot holds map " +
                                  map->user.robot_map_id);
}

TEST_F(OrderOnMap, TheFirstNodeMustBeTriviallyReachable) {
    const OrderNode a = node("A", map->light("N:A").pose.t);
    EXPECT_NO_THROW(checkFirstNodeReachable(a, a.position->xy + Eigen::Vector2d(0.6, 0), "o1"));
    try {
        checkFirstNodeReachable(a, a.position->xy + Eigen::Vector2d(3, 0), "o1");
        FAIL() << "accepted";
    } catch (const VdaRejection& r) {
        EXPECT_EQ(r.error().type, "noRouteError");
        EXPECT_EQ(r.error().description, "the first node A is not trivially reachable: the robot "
                                         "stands 3.00 m from it, more than 1.00 m");
    }
}

// --- Messages

TEST(VdaMessages, HeadersCountPerTopicAndStampInUtc) {
    HeaderCounter h({"uagv", "Waymark", "r1"});
    const auto t = std::chrono::system_clock::time_point(std::chrono::milliseconds(1492256403120));
    EXPECT_EQ(isoTimestamp(t), "2017-04-15T11:40:03.120Z");
    EXPECT_EQ(h.next("state", t)["headerId"], 0);
    EXPECT_EQ(h.next("state", t)["headerId"], 1);
    const json c = h.next("connection", t);
    EXPECT_EQ(c["headerId"], 0);
    EXPECT_EQ(c["serialNumber"], "r1");
    EXPECT_EQ(c["version"], "2.0.0");
    EXPECT_EQ(topicOf(h.vehicle(), "order"), "uagv/v2/Waymark/r1/order");
    EXPECT_EQ(topicLevelProblem("robot/1"), "holds '/' (allowed: A-Z a-z 0-9 _ . : -)");
    EXPECT_EQ(topicLevelProblem("sim-1.a:b_c"), "");
}

TEST(VdaMessages, StateCarriesTheOrdersProgressAndTheRobot) {
    OrderBook book;
    const Order o = parseOrder(order("o1", 0, {"a", "b"}, 2));
    book.take(o, book.classify(o));
    RobotView robot;
    robot.connected = true;
    robot.pose_on_user_map = Pose2(1.0, 2.0, 0.5);
    robot.map_id = "m";
    robot.driving = true;
    robot.estop = true;
    const json s = stateMessage(header(), book, robot, {{"c1", "cancelOrder", "FINISHED", ""}},
                                {VdaError{"noRouteError", "why", {{"nodeId", "x"}}, false}});
    EXPECT_EQ(s["orderId"], "o1");
    EXPECT_EQ(s["lastNodeId"], "a");
    EXPECT_EQ(s["nodeStates"].size(), 1u);
    EXPECT_EQ(s["agvPosition"]["x"], 1.0);
    EXPECT_EQ(s["agvPosition"]["positionInitialized"], true);
    EXPECT_EQ(s["driving"], true);
    EXPECT_EQ(s["safetyState"]["eStop"], "REMOTE");
    EXPECT_EQ(s["actionStates"][0]["actionStatus"], "FINISHED");
    EXPECT_EQ(s["errors"][0]["errorType"], "noRouteError");
    EXPECT_EQ(s["errors"][0]["errorLevel"], "WARNING");
    EXPECT_EQ(s["errors"][0]["errorReferences"][0]["referenceValue"], "x");
}

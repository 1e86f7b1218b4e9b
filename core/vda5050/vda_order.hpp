#pragma once

#include "vda5050/vda_error.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace waymark::vda {

// Where a node lies: metres in the map `map_id` (for a Waymark robot, its user map's frame).
struct NodePosition {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    std::optional<double> theta;
    std::optional<double> allowed_deviation_xy; // m; absent: the vehicle decides
    std::string map_id;
};

struct OrderNode {
    std::string id;
    std::int64_t sequence_id = 0;
    bool released = false;
    std::string description;
    std::optional<NodePosition> position;
};

struct OrderEdge {
    std::string id;
    std::int64_t sequence_id = 0;
    bool released = false;
    std::string description;
    std::string start_node, end_node;
};

// An order message (VDA 5050 §6.7): nodes and edges alternate, the released ones (the base)
// first, then the horizon.
struct Order {
    std::string order_id;
    std::int64_t order_update_id = 0;
    std::vector<OrderNode> nodes;
    std::vector<OrderEdge> edges;

    // Returns the index of the last released node (the base's end); 0 for a valid order.
    size_t lastBaseIndex() const;
};

// Parses an order and checks the spec's rules: the fields and types of order.schema, one edge
// fewer than nodes, each edge joining its neighbours, sequence ids counting up by one over
// nodes and edges, a base that starts at the first node and is followed only by the horizon.
// Throws VdaRejection: "validationError" for a malformed order, "orderError" for one a Waymark
// robot cannot carry out (node or edge actions, edge trajectories, a node without a position);
// its references name the order and the node or edge.
Order parseOrder(const nlohmann::ordered_json& message);

// One action of an instantActions message.
struct InstantAction {
    std::string id, type, blocking_type;
    nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
};

// Parses an instantActions message. The spec's text names an action's type `actionType`, its
// 2.0.0 schema `actionName`: either is read. Throws VdaRejection ("validationError").
std::vector<InstantAction> parseInstantActions(const nlohmann::ordered_json& message);

} // namespace waymark::vda

#include "vda5050/vda_order.hpp"

#include "base/input_error.hpp"
#include "base/json_fields.hpp"

namespace waymark::vda {
namespace {

using json = nlohmann::ordered_json;

[[noreturn]] void reject(const std::string& type, const std::string& description,
                         std::vector<std::pair<std::string, std::string>> refs) {
    throw VdaRejection(VdaError{type, description, std::move(refs), false});
}

OrderNode readNode(const JsonCursor& c) {
    c.expectObject();
    OrderNode n;
    n.id = c.requireNonEmptyString("nodeId");
    n.sequence_id = c.requireInteger("sequenceId");
    if (n.sequence_id < 0)
        c.failAt("sequenceId", "expected an integer >= 0");
    n.released = c.requireBool("released");
    n.description = c.optionalString("nodeDescription", "");
    c.requireArray("actions");
    if (const auto p = c.optionalObject("nodePosition")) {
        NodePosition pos;
        pos.xy = {p->requireNumber("x"), p->requireNumber("y")};
        if (p->has("theta"))
            pos.theta = p->requireNumber("theta");
        if (p->has("allowedDeviationXy"))
            pos.allowed_deviation_xy = p->requireNonNegative("allowedDeviationXy");
        if (p->has("allowedDeviationTheta"))
            p->requireNonNegative("allowedDeviationTheta");
        pos.map_id = p->requireString("mapId");
        p->optionalString("mapDescription", "");
        n.position = pos;
    }
    return n;
}

OrderEdge readEdge(const JsonCursor& c) {
    c.expectObject();
    OrderEdge e;
    e.id = c.requireNonEmptyString("edgeId");
    e.sequence_id = c.requireInteger("sequenceId");
    if (e.sequence_id < 0)
        c.failAt("sequenceId", "expected an integer >= 0");
    e.released = c.requireBool("released");
    e.description = c.optionalString("edgeDescription", "");
    e.start_node = c.requireNonEmptyString("startNodeId");
    e.end_node = c.requireNonEmptyString("endNodeId");
    c.requireArray("actions");
    for (const char* k :
         {"maxSpeed", "maxHeight", "minHeight", "orientation", "maxRotationSpeed", "length"})
        if (c.has(k))
            c.requireNumber(k);
    return e;
}

void readHeader(const JsonCursor& c) {
    c.expectObject();
    if (c.requireInteger("headerId") < 0)
        c.failAt("headerId", "expected an integer >= 0");
    c.requireString("timestamp");
    c.requireString("version");
    c.requireString("manufacturer");
    c.requireString("serialNumber");
}

// The rules the schema cannot express (§6.6.1, §6.6.2).
void checkStructure(const Order& o) {
    const auto ref = [&](const char* key, const std::string& value) {
        return std::vector<std::pair<std::string, std::string>>{{"orderId", o.order_id},
                                                                {key, value}};
    };
    if (o.nodes.empty())
        reject("validationError", "an order needs at least one node", {{"orderId", o.order_id}});
    if (o.edges.size() + 1 != o.nodes.size())
        reject("validationError",
               "an order of " + std::to_string(o.nodes.size()) + " nodes needs " +
                   std::to_string(o.nodes.size() - 1) + " edges, it has " +
                   std::to_string(o.edges.size()),
               {{"orderId", o.order_id}});
    if (!o.nodes.front().released)
        reject("validationError", "the first node must be released (the base starts there)",
               ref("nodeId", o.nodes.front().id));
    const std::int64_t first = o.nodes.front().sequence_id;
    bool horizon = false;
    for (size_t i = 0; i < o.nodes.size(); ++i) {
        const OrderNode& n = o.nodes[i];
        if (n.sequence_id != first + 2 * std::int64_t(i))
            reject("validationError",
                   "node " + n.id + " has sequenceId " + std::to_string(n.sequence_id) +
                       ", expected " + std::to_string(first + 2 * std::int64_t(i)),
                   ref("nodeId", n.id));
        if (n.released && horizon)
            reject("validationError",
                   "node " + n.id + " is released after the horizon began (base before horizon)",
                   ref("nodeId", n.id));
        horizon = horizon || !n.released;
        if (i == 0)
            continue;
        const OrderEdge& e = o.edges[i - 1];
        if (e.sequence_id != first + 2 * std::int64_t(i) - 1)
            reject("validationError",
                   "edge " + e.id + " has sequenceId " + std::to_string(e.sequence_id) +
                       ", expected " + std::to_string(first + 2 * std::int64_t(i) - 1),
                   ref("edgeId", e.id));
        if (e.start_node != o.nodes[i - 1].id || e.end_node != n.id)
            reject("validationError",
                   "edge " + e.id + " joins " + e.start_node + " to " + e.end_node +
                       ", but stands between nodes " + o.nodes[i - 1].id + " and " + n.id,
                   ref("edgeId", e.id));
        if (e.released != n.released)
            reject("validationError",
                   "edge " + e.id +
                       (e.released ? " is released but its end node is not"
                                   : " is not released but its end node is"),
                   ref("edgeId", e.id));
    }
}

} // namespace

size_t Order::lastBaseIndex() const {
    size_t last = 0;
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].released)
            last = i;
    return last;
}

Order parseOrder(const json& message) {
    Order o;
    std::vector<std::pair<std::string, std::string>> unusable; // (key, id): orderError
    try {
        const JsonCursor c(message, "order");
        readHeader(c);
        o.order_id = c.requireNonEmptyString("orderId");
        o.order_update_id = c.requireInteger("orderUpdateId");
        if (o.order_update_id < 0)
            c.failAt("orderUpdateId", "expected an integer >= 0");
        c.optionalString("zoneSetId", "");
        for (const auto& n : c.requireArray("nodes").items()) {
            o.nodes.push_back(readNode(n));
            if (n.child("actions").size() > 0)
                unusable.emplace_back("nodeId", o.nodes.back().id);
            else if (!o.nodes.back().position)
                unusable.emplace_back("nodeId", o.nodes.back().id);
        }
        for (const auto& e : c.requireArray("edges").items()) {
            o.edges.push_back(readEdge(e));
            if (e.child("actions").size() > 0 || e.has("trajectory"))
                unusable.emplace_back("edgeId", o.edges.back().id);
        }
    } catch (const InputError& e) {
        reject("validationError", e.what(),
               o.order_id.empty()
                   ? std::vector<std::pair<std::string, std::string>>{}
                   : std::vector<std::pair<std::string, std::string>>{{"orderId", o.order_id}});
    }
    checkStructure(o);
    if (!unusable.empty()) {
        const auto& [key, id] = unusable.front();
        std::string why;
        if (key == "nodeId") {
            for (const auto& n : o.nodes)
                if (n.id == id)
                    why = n.position ? "node " + id + " carries actions; a Waymark robot has none"
                                     : "node " + id +
                                           " has no nodePosition; a Waymark robot "
                                           "drives to positions";
        } else {
            why = "edge " + id +
                  " carries actions or a trajectory; a Waymark robot plans its "
                  "own path and has no actions";
        }
        reject("orderError", why, {{"orderId", o.order_id}, {key, id}});
    }
    return o;
}

std::vector<InstantAction> parseInstantActions(const json& message) {
    std::vector<InstantAction> out;
    try {
        const JsonCursor c(message, "instantActions");
        readHeader(c);
        for (const auto& a : c.requireArray("actions").items()) {
            a.expectObject();
            InstantAction act;
            act.id = a.requireNonEmptyString("actionId");
            if (a.has("actionType"))
                act.type = a.requireNonEmptyString("actionType");
            else if (a.has("actionName"))
                act.type = a.requireNonEmptyString("actionName");
            else
                a.failAt("actionType", "missing required field (or actionName)");
            act.blocking_type = a.requireString("blockingType");
            if (act.blocking_type != "NONE" && act.blocking_type != "SOFT" &&
                act.blocking_type != "HARD")
                a.failAt("blockingType",
                         "expected NONE, SOFT or HARD, got \"" + act.blocking_type + "\"");
            if (const auto p = a.optionalArray("actionParameters"))
                act.parameters = p->value();
            a.optionalString("actionDescription", "");
            out.push_back(std::move(act));
        }
    } catch (const InputError& e) {
        reject("validationError", e.what(), {});
    }
    return out;
}

} // namespace waymark::vda

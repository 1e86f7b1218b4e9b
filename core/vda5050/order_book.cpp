#include "vda5050/order_book.hpp"

#include <algorithm>

namespace waymark::vda {
namespace {

[[noreturn]] void updateError(const Order& o, const std::string& why) {
    throw VdaRejection(
        VdaError{"orderUpdateError",
                 why,
                 {{"orderId", o.order_id}, {"orderUpdateId", std::to_string(o.order_update_id)}},
                 false});
}

} // namespace

OrderBook::Kind OrderBook::classify(const Order& o) const {
    if (o.order_id != orderId_) {
        if (active())
            updateError(o, "order " + orderId_ +
                               " is still being driven: cancel it (cancelOrder) "
                               "or send it an update");
        return Kind::New;
    }
    if (o.order_update_id < orderUpdateId_)
        updateError(o, "orderUpdateId " + std::to_string(o.order_update_id) +
                           " is older than the one held, " + std::to_string(orderUpdateId_));
    if (o.order_update_id == orderUpdateId_)
        return Kind::Duplicate; // sent again (§6.6.4.3): ignored
    const OrderNode& first = o.nodes.front();
    if (!hasBase_)
        updateError(o, "order " + orderId_ + " was cancelled: it cannot be updated");
    if (first.id != baseEndId_ || first.sequence_id != baseEndSeq_)
        updateError(o, "the update starts at node " + first.id + " (sequenceId " +
                           std::to_string(first.sequence_id) + "), not at the base's last node " +
                           baseEndId_ + " (sequenceId " + std::to_string(baseEndSeq_) + ")");
    return Kind::Update;
}

void OrderBook::take(const Order& o, Kind kind) {
    if (kind == Kind::Duplicate)
        return;
    if (kind == Kind::New) {
        orderId_ = o.order_id;
        nodes_.assign(o.nodes.begin() + 1, o.nodes.end());
        edges_ = o.edges;
        lastNodeId_ = o.nodes.front().id;
        lastNodeSeq_ = o.nodes.front().sequence_id;
        handedUpTo_ = lastNodeSeq_;
    } else {
        // The old horizon goes; the stitching node stays as first sent.
        std::erase_if(nodes_, [](const OrderNode& n) { return !n.released; });
        std::erase_if(edges_, [](const OrderEdge& e) { return !e.released; });
        nodes_.insert(nodes_.end(), o.nodes.begin() + 1, o.nodes.end());
        edges_.insert(edges_.end(), o.edges.begin(), o.edges.end());
    }
    orderUpdateId_ = o.order_update_id;
    const OrderNode& end = o.nodes[o.lastBaseIndex()];
    hasBase_ = true;
    baseEndId_ = end.id;
    baseEndSeq_ = end.sequence_id;
}

std::vector<OrderNode> OrderBook::nextDrive() const {
    std::vector<OrderNode> out;
    for (const auto& n : nodes_)
        if (n.released && n.sequence_id > handedUpTo_)
            out.push_back(n);
    return out;
}

std::vector<OrderNode> OrderBook::remainingBase() const {
    std::vector<OrderNode> out;
    for (const auto& n : nodes_)
        if (n.released)
            out.push_back(n);
    return out;
}

void OrderBook::handedOver(std::int64_t until) {
    handedUpTo_ = std::max(handedUpTo_, until);
}

void OrderBook::traversed(std::int64_t seq) {
    while (!nodes_.empty() && nodes_.front().sequence_id <= seq) {
        lastNodeId_ = nodes_.front().id;
        lastNodeSeq_ = nodes_.front().sequence_id;
        nodes_.erase(nodes_.begin());
    }
    std::erase_if(edges_, [&](const OrderEdge& e) { return e.sequence_id < seq; });
    handedUpTo_ = std::max(handedUpTo_, lastNodeSeq_);
}

void OrderBook::driveLost() {
    handedUpTo_ = lastNodeSeq_;
}

bool OrderBook::cancel() {
    if (nodes_.empty() && edges_.empty())
        return false;
    nodes_.clear();
    edges_.clear();
    hasBase_ = false;
    handedUpTo_ = lastNodeSeq_;
    return true;
}

bool OrderBook::active() const {
    return std::any_of(nodes_.begin(), nodes_.end(), [](const OrderNode& n) { return n.released; });
}

nlohmann::ordered_json OrderBook::nodeStates() const {
    auto out = nlohmann::ordered_json::array();
    for (const auto& n : nodes_) {
        nlohmann::ordered_json s = {
            {"nodeId", n.id}, {"sequenceId", n.sequence_id}, {"released", n.released}};
        if (!n.description.empty())
            s["nodeDescription"] = n.description;
        if (n.position)
            s["nodePosition"] = {{"x", n.position->xy.x()},
                                 {"y", n.position->xy.y()},
                                 {"theta", n.position->theta.value_or(0.0)},
                                 {"mapId", n.position->map_id}};
        out.push_back(std::move(s));
    }
    return out;
}

nlohmann::ordered_json OrderBook::edgeStates() const {
    auto out = nlohmann::ordered_json::array();
    for (const auto& e : edges_) {
        nlohmann::ordered_json s = {
            {"edgeId", e.id}, {"sequenceId", e.sequence_id}, {"released", e.released}};
        if (!e.description.empty())
            s["edgeDescription"] = e.description;
        out.push_back(std::move(s));
    }
    return out;
}

} // namespace waymark::vda

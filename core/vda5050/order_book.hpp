#pragma once

#include "vda5050/vda_order.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace waymark::vda {

// The vehicle's side of an order (VDA 5050 §6.6 and §6.10.2): which order it holds, the nodes
// and edges it still has to traverse (what `nodeStates` and `edgeStates` report), the last node
// it passed, and how much of the base it has handed to the robot as a drive.
class OrderBook {
  public:
    enum class Kind { New, Update, Duplicate };

    // Decides how `order` is to be taken (the spec's Figure 8) without changing anything.
    // Throws VdaRejection "orderUpdateError" for a lower orderUpdateId than held, for an update
    // whose first node is not the base's last node (nodeId and sequenceId), and for a new order
    // while released nodes of the held one remain to be traversed.
    Kind classify(const Order& order) const;
    // Takes an order classify() accepted. A new order's first node counts as traversed (the
    // vehicle stands on it, §6.6.1); an update keeps what remains of the base, drops the old
    // horizon and appends the update after its stitching node, whose content is not changed.
    void take(const Order& order, Kind kind);

    // Returns the released nodes not yet handed to the robot, in order: the next drive.
    std::vector<OrderNode> nextDrive() const;
    // Returns every released node not yet traversed (handed over or not), in order.
    std::vector<OrderNode> remainingBase() const;
    // Records that the nodes of nextDrive() up to sequence id `until` were handed over.
    void handedOver(std::int64_t until);
    // The robot passed node `sequenceId`: it and every node and edge before it are done.
    void traversed(std::int64_t sequenceId);
    // The robot stopped short of what it was handed (a drive aborted or failed): the nodes not
    // traversed go to the next drive again.
    void driveLost();
    // cancelOrder (§6.6.3): drops the rest of the order, keeps orderId and orderUpdateId.
    // Returns false when there is nothing to cancel (no order, or it is done or cancelled).
    bool cancel();

    // Whether released nodes remain to be traversed.
    bool active() const;
    // Whether some handed-over node is not traversed yet (a drive is under way).
    bool driving() const { return handedUpTo_ > lastNodeSeq_; }
    const std::string& orderId() const { return orderId_; }
    std::int64_t orderUpdateId() const { return orderUpdateId_; }
    const std::string& lastNodeId() const { return lastNodeId_; }
    std::int64_t lastNodeSequenceId() const { return lastNodeSeq_; }
    // The nodes still to traverse, as the state's `nodeStates`.
    nlohmann::ordered_json nodeStates() const;
    // The edges still to traverse, as the state's `edgeStates`.
    nlohmann::ordered_json edgeStates() const;

  private:
    std::string orderId_;
    std::int64_t orderUpdateId_ = 0;
    std::string lastNodeId_;
    std::int64_t lastNodeSeq_ = 0;
    std::vector<OrderNode> nodes_; // not yet traversed, base then horizon
    std::vector<OrderEdge> edges_; // not yet left
    bool hasBase_ = false;         // the base's last node below is meaningful (for stitching)
    std::string baseEndId_;
    std::int64_t baseEndSeq_ = 0;
    std::int64_t handedUpTo_ = 0; // sequence id of the last node handed to the robot
};

} // namespace waymark::vda

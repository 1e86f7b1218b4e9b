// VDA 5050 orders and instant actions from the broker: refused with VdaRejection or taken by
// the order book, whose states then stay consistent while the order is driven and cancelled.
#include "fuzz_support.hpp"
#include "vda5050/order_book.hpp"
#include "vda5050/vda_order.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    nlohmann::ordered_json doc;
    try {
        doc = parseOrderedJsonText(fuzz::text(data, size), "fuzz");
    } catch (const InputError&) {
        return 0;
    }
    try {
        vda::parseInstantActions(doc);
    } catch (const vda::VdaRejection&) {
    }
    vda::Order order;
    try {
        order = vda::parseOrder(doc);
    } catch (const vda::VdaRejection&) {
        return 0;
    }
    vda::OrderBook book;
    book.take(order, book.classify(order));
    if (book.lastNodeId() != order.nodes.front().id)
        fuzz::fail("a new order does not stand on its first node");
    // The same order again is a duplicate; driving it node by node empties its base.
    if (book.classify(order) != vda::OrderBook::Kind::Duplicate)
        fuzz::fail("the same order again is not a duplicate");
    size_t left = book.nodeStates().size();
    for (const auto& n : book.nextDrive()) {
        book.handedOver(n.sequence_id);
        book.traversed(n.sequence_id);
        if (book.nodeStates().size() >= left)
            fuzz::fail("traversing a node left nodeStates as long");
        left = book.nodeStates().size();
    }
    if (book.active())
        fuzz::fail("released nodes remain after driving every one");
    book.cancel();
    if (!book.nodeStates().empty() || !book.edgeStates().empty())
        fuzz::fail("nodes remain after cancelOrder");
    return 0;
}

#include "topo/topo_belief.hpp"

#include <cmath>

namespace waymark {

double arrivalLikelihood(const TopoMap& map, const TopoState& s, CorridorType o, double length,
                         const BeliefModel& model) {
    const TopoBranch& b = map.branches[size_t(s.branch)];
    const BranchEnd& head = b.ends[size_t(s.toward)];
    if (head.open())
        return 0.0; // the map does not say what is there
    if (map.typeSeen(head.node, map.arrivalHeading(s)) != o)
        return 0.0;
    if (!model.fuse || std::isnan(length) || std::isnan(b.length))
        return 1.0;
    const double sd = model.base_m + model.per_m * b.length;
    const double z = (length - b.length) / sd;
    return std::abs(z) > 3.0 ? 0.0 : std::exp(-0.5 * z * z);
}

std::optional<TopoState> hypothesisTransition(const TopoMap& map, const BeliefHypothesis& h,
                                              TurnAction a) {
    if (h.link_node >= 0 && map.headNode(h.now) == h.link_node &&
        turnedHeading(map.arrivalHeading(h.now), a) == h.link_port)
        return h.link_state;
    return map.transition(h.now, a);
}

void TopoBelief::reset(const std::vector<TopoState>& starts) {
    hyps_.clear();
    for (const TopoState& s : starts) {
        BeliefHypothesis h;
        h.start = h.now = s;
        hyps_.push_back(h);
    }
}

void TopoBelief::observe(const TopoMap& map, CorridorType o, double length) {
    for (BeliefHypothesis& h : hyps_) {
        if (h.weight <= 0.0)
            continue;
        h.weight *= arrivalLikelihood(map, h.now, o, length, model_);
        ++h.observations;
        h.trail.push_back(h.now);
    }
}

void TopoBelief::act(const TopoMap& map, TurnAction a) {
    for (BeliefHypothesis& h : hyps_) {
        if (h.weight <= 0.0)
            continue;
        const auto next = hypothesisTransition(map, h, a);
        if (next)
            h.now = *next;
        else
            h.weight = 0.0;
    }
}

std::vector<double> TopoBelief::beliefs() const {
    double sum = 0.0;
    for (const BeliefHypothesis& h : hyps_)
        sum += h.weight;
    std::vector<double> out(hyps_.size(), 0.0);
    if (sum > 0.0)
        for (size_t i = 0; i < hyps_.size(); ++i)
            out[i] = hyps_[i].weight / sum;
    return out;
}

std::optional<size_t> TopoBelief::decided(int minObservations) const {
    if (model_.fuse) {
        const auto b = beliefs();
        const auto lead = leader();
        if (lead && b[*lead] >= model_.decide_at && hyps_[*lead].observations >= minObservations)
            return lead;
        return std::nullopt;
    }
    std::optional<size_t> only;
    for (size_t i = 0; i < hyps_.size(); ++i) {
        if (hyps_[i].weight <= 0.0)
            continue;
        if (only)
            return std::nullopt; // two states still explain everything: Bel < 1
        only = i;
    }
    if (only && hyps_[*only].observations >= minObservations)
        return only;
    return std::nullopt;
}

bool TopoBelief::allZero() const {
    for (const BeliefHypothesis& h : hyps_)
        if (h.weight > 0.0)
            return false;
    return true;
}

std::optional<size_t> TopoBelief::leader() const {
    std::optional<size_t> best;
    for (size_t i = 0; i < hyps_.size(); ++i)
        if (hyps_[i].weight > 0.0 && (!best || hyps_[i].weight > hyps_[*best].weight))
            best = i;
    return best;
}

} // namespace waymark

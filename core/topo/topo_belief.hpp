#pragma once

#include "topo/topo_map.hpp"

#include <optional>
#include <vector>

namespace waymark {

// What enters P(o|s) beside the corridor type (Remark 2's "other geometric information"). With
// `fuse` the branch length measured by odometry: a tolerance that grows with distance,
// sd = base_m + per_m * L, and zero likelihood beyond 3 sd so that wrong states are ruled out
// and Bel can reach 1. With `heading` a loop-closing hypothesis must keep the heading the
// robot's own turns give (a branch has no turns, so a new node reached going north is entered
// by its south port). Both false: the paper's rule, corridor types alone.
struct BeliefModel {
    bool fuse = true;
    double base_m = 0.6;
    double per_m = 0.05;
    bool heading = true;
    double decide_at = 0.999; // with `fuse`: the belief taken as 1 (types alone: exactly 1)
};

// P(o | s): the likelihood of arriving in state `s` and seeing corridor type `o` after driving
// `length` m along its branch (NaN when the drive did not cover the whole branch). The type
// relation is deterministic (paper §IV-B); the length factor applies when fused and known.
double arrivalLikelihood(const TopoMap& map, const TopoState& s, CorridorType o, double length,
                         const BeliefModel& model);

// One initial state s_ij of eq. 10 and where the actions taken since lead it (T^l(s_ij, ...)),
// with its unnormalised belief (the product of eq. 11) and the number of observations it has
// explained. `trail` holds the state at each observation. A hypothesis about a new node that
// would close a loop also carries the link the loop would make: leaving `link_node` by
// `link_port` leads onto `link_state`.
struct BeliefHypothesis {
    TopoState start, now;
    double weight = 1.0;
    int observations = 0;
    std::vector<TopoState> trail;
    int link_node = -1, link_port = -1;
    TopoState link_state;
};

// The belief over states of eq. 10-12 with deterministic transitions: each hypothesis is an
// initial state propagated by the actions; the belief of a state is its product of arrival
// likelihoods normalised over all (eq. 12, equal priors). Markov localisation and the loop
// closing test of §IV-B both use it.
class TopoBelief {
  public:
    TopoBelief() = default;
    explicit TopoBelief(BeliefModel model) : model_(model) {}

    // Starts over with one hypothesis per state, equal priors.
    void reset(const std::vector<TopoState>& starts);
    // Adds a hypothesis (loop closing builds them one by one); its weight is kept.
    void add(BeliefHypothesis h) { hyps_.push_back(std::move(h)); }
    // The robot arrived at a junction seeing `o` after `length` m: multiplies each weight by
    // P(o | its state) (eq. 11).
    void observe(const TopoMap& map, CorridorType o, double length);
    // The robot took action `a`: every hypothesis moves by T(s, a); one without that corridor
    // gets weight 0.
    void act(const TopoMap& map, TurnAction a);
    // Returns the normalised beliefs (eq. 12), all 0 when every weight is 0.
    std::vector<double> beliefs() const;
    // Returns the index of the hypothesis whose belief is 1 (all others 0) after at least
    // `minObservations` observations, nothing otherwise. With fused lengths the likelihood is
    // Gaussian within 3 sd and no state may ever reach exactly 1: then a belief of at least
    // `BeliefModel::decide_at` counts as 1.
    std::optional<size_t> decided(int minObservations) const;
    // Returns whether every hypothesis has weight 0 (no state explains what was seen).
    bool allZero() const;
    // Returns the index of the largest belief, nothing when all are 0.
    std::optional<size_t> leader() const;
    const std::vector<BeliefHypothesis>& hypotheses() const { return hyps_; }
    std::vector<BeliefHypothesis>& hypotheses() { return hyps_; }
    const BeliefModel& model() const { return model_; }

  private:
    BeliefModel model_;
    std::vector<BeliefHypothesis> hyps_;
};

// Returns the state after action `a` for hypothesis `h`: the map's transition, or its loop
// link when it leaves by the link's port.
std::optional<TopoState> hypothesisTransition(const TopoMap& map, const BeliefHypothesis& h,
                                              TurnAction a);

} // namespace waymark

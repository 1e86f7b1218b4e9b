#include "topo/topo_explorer.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

namespace waymark {
namespace {

constexpr TurnAction kActions[] = {TurnAction::Left, TurnAction::Forward, TurnAction::Right,
                                   TurnAction::Back};

void foldLength(TopoBranch& into, const TopoBranch& from) {
    if (std::isnan(from.length))
        return;
    if (std::isnan(into.length)) {
        into.length = from.length;
        into.traversals = from.traversals;
        return;
    }
    const int n = into.traversals + from.traversals;
    into.length = (into.length * into.traversals + from.length * from.traversals) / n;
    into.traversals = n;
}

} // namespace

TopoExplorer::TopoExplorer(ExplorerParams params) : params_(params), rng_(params.seed) {}

TurnAction TopoExplorer::arrive(CorridorType type, double length, const Eigen::Vector2d& sketch) {
    const int h = heading_;
    bool fresh = false;
    // A new node gets a stub for every outlet but the one it was reached by.
    const auto addOutlets = [&](int node) {
        if (type & 4)
            map_.addStub(node, (h + 1) % 4);
        if (type & 2)
            map_.addStub(node, h);
        if (type & 1)
            map_.addStub(node, (h + 3) % 4);
    };
    if (state_.branch < 0) {
        // The first junction: the corridor behind the robot is a stub like any other.
        atNode_ = map_.addNode(sketch);
        const int back = map_.addStub(atNode_, (h + 2) % 4);
        state_ = {back, 0};
        addOutlets(atNode_);
    } else {
        TopoBranch& b = map_.branches[size_t(state_.branch)];
        BranchEnd& head = b.ends[size_t(state_.toward)];
        if (!head.open()) {
            atNode_ = head.node;
            if (map_.typeSeen(atNode_, h) != type)
                ++surprises_;
            if (!std::isnan(length)) {
                TopoBranch once;
                once.length = length;
                once.traversals = 1;
                foldLength(b, once);
            }
        } else {
            atNode_ = map_.addNode(sketch);
            head = {atNode_, (h + 2) % 4};
            map_.nodes[size_t(atNode_)].ports[size_t((h + 2) % 4)] = state_.branch;
            if (!std::isnan(length)) {
                b.length = length;
                b.traversals = 1;
            }
            addOutlets(atNode_);
            fresh = true;
        }
    }

    for (ClosingTest& t : tests_) {
        t.belief.observe(map_, type, length);
        t.trail.push_back(state_);
    }
    if (fresh)
        startTest(atNode_, state_.branch, type);

    // Settle the tests, oldest first: all zero keeps the node; belief 1 closes the loop.
    for (size_t i = 0; i < tests_.size();) {
        if (tests_[i].belief.allZero()) {
            tests_.erase(tests_.begin() + long(i));
            continue;
        }
        if (const auto d = tests_[i].belief.decided(params_.min_closing_observations)) {
            if (close(i, *d))
                i = 0; // close() drops tests; start over
            continue;
        }
        ++i;
    }

    const TurnAction a = chooseAction(atNode_, type);
    for (ClosingTest& t : tests_)
        t.belief.act(map_, a);
    heading_ = turnedHeading(heading_, a);
    const int out = map_.nodes[size_t(atNode_)].ports[size_t(heading_)];
    const TopoBranch& ob = map_.branches[size_t(out)];
    const int from = (ob.ends[0].node == atNode_ && ob.ends[0].port == heading_) ? 0 : 1;
    state_ = {out, 1 - from};
    return a;
}

void TopoExplorer::startTest(int node, int arrivalBranch, CorridorType type) {
    ClosingTest t;
    t.node = node;
    t.belief = TopoBelief(params_.model);
    const TopoBranch& cur = map_.branches[size_t(arrivalBranch)];
    const int back = cur.ends[0].node == node ? 1 : 0; // cur's end the robot came from
    for (size_t b = 0; b < map_.branches.size(); ++b) {
        const TopoBranch& br = map_.branches[b];
        if (int(b) == arrivalBranch || !map_.inUse(int(b)) || br.explored())
            continue;
        const int known = br.ends[0].open() ? 1 : 0;
        const BranchEnd& e = br.ends[size_t(known)];
        if (e.node == node)
            continue; // the new node's own outlets
        if (params_.model.heading && e.port != cur.ends[size_t(1 - back)].port)
            continue; // the robot's turns say it entered the new node by another direction
        // Hypothesis: the new node is e.node, reached through its unexplored port e.port.
        BeliefHypothesis hyp;
        hyp.start = hyp.now = {int(b), known};
        hyp.link_node = e.node;
        hyp.link_port = e.port;
        hyp.link_state = {arrivalBranch, back};
        t.belief.add(hyp);
    }
    t.belief.observe(map_, type, std::numeric_limits<double>::quiet_NaN());
    t.trail.push_back(state_);
    if (!t.belief.allZero())
        tests_.push_back(std::move(t));
}

bool TopoExplorer::close(size_t ti, size_t hi) {
    const ClosingTest test = tests_[ti];
    const BeliefHypothesis hyp = test.belief.hypotheses()[hi];
    const int stub = hyp.start.branch;
    const BranchEnd anchor = map_.branches[size_t(stub)].ends[size_t(hyp.start.toward)];
    const int cur = test.trail[0].branch;
    const int curEnd = test.trail[0].toward;
    const int r = (anchor.port - map_.branches[size_t(cur)].ends[size_t(curEnd)].port + 4) % 4;

    // Which of the robot's nodes is which of the map's, read before anything changes.
    std::map<int, int> same; // robot's node -> map node
    for (size_t i = 0; i < test.trail.size(); ++i)
        same.emplace(map_.headNode(test.trail[i]), map_.headNode(hyp.trail[i]));
    same[test.node] = anchor.node;
    // A hypothesis that predicts the robot onto its own new nodes or branches cannot be merged:
    // it explains the observations only by going in circles through what is being removed.
    std::set<int> driven;
    for (size_t i = 1; i < test.trail.size(); ++i)
        if (test.trail[i].branch != hyp.trail[i].branch && test.trail[i].branch != cur)
            driven.insert(test.trail[i].branch);
    bool consistent = !driven.count(hyp.now.branch);
    for (const auto& [a, p] : same) {
        const auto it = same.find(p);
        consistent = consistent && (it == same.end() || it->second == p);
        (void)a;
    }
    for (size_t i = 0; i < hyp.trail.size(); ++i)
        consistent = consistent && !driven.count(hyp.trail[i].branch);
    if (!consistent) {
        tests_[ti].belief.hypotheses()[hi].weight = 0.0;
        return false;
    }

    // The branches driven since the new node are branches the map already has.
    for (size_t i = 1; i < test.trail.size(); ++i) {
        const int ab = test.trail[i].branch, pb = hyp.trail[i].branch;
        if (ab == pb || ab == cur || !map_.inUse(ab))
            continue;
        foldLength(map_.branches[size_t(pb)], map_.branches[size_t(ab)]);
        map_.removeBranch(ab);
    }
    // The stub the robot came along is the map's unexplored port at the anchor.
    map_.removeBranch(stub);
    map_.branches[size_t(cur)].ends[size_t(curEnd)] = anchor;
    map_.nodes[size_t(anchor.node)].ports[size_t(anchor.port)] = cur;
    // The robot's new nodes go: their explored branches move to the map's node, stubs vanish.
    for (const auto& [a, p] : same) {
        if (a == p)
            continue;
        for (int d = 0; d < 4; ++d) {
            const int b = map_.nodes[size_t(a)].ports[size_t(d)];
            if (b < 0 || !map_.inUse(b))
                continue;
            TopoBranch& br = map_.branches[size_t(b)];
            if (!br.explored()) {
                map_.removeBranch(b);
                continue;
            }
            const int pd = (d + r) % 4;
            for (BranchEnd& e : br.ends)
                if (e.node == a && e.port == d) {
                    const int there = map_.nodes[size_t(p)].ports[size_t(pd)];
                    if (there >= 0 && there != b && !map_.branches[size_t(there)].explored())
                        map_.removeBranch(there);
                    e = {p, pd};
                    map_.nodes[size_t(p)].ports[size_t(pd)] = b;
                }
        }
        map_.nodes[size_t(a)].ports = {-1, -1, -1, -1};
    }
    atNode_ = map_.headNode(hyp.now);
    heading_ = (heading_ + r) % 4;
    state_ = hyp.now;
    closures_.push_back({test.node, anchor.node, hyp.observations});

    // Tests of the nodes just merged are over; others lose hypotheses on removed branches.
    std::vector<ClosingTest> kept;
    for (ClosingTest& t : tests_) {
        if (same.count(t.node) != 0)
            continue;
        for (BeliefHypothesis& h : t.belief.hypotheses())
            if (h.weight > 0 && !map_.inUse(h.now.branch))
                h.weight = 0;
        kept.push_back(std::move(t));
    }
    tests_ = std::move(kept);
    return true;
}

TurnAction TopoExplorer::chooseAction(int node, CorridorType type) {
    std::vector<TurnAction> possible;
    for (TurnAction a : kActions)
        if (typeAllows(type, a) &&
            map_.nodes[size_t(node)].ports[size_t(turnedHeading(heading_, a))] >= 0)
            possible.push_back(a);
    if (possible.empty())
        return TurnAction::Back;
    const auto pick = [this](const std::vector<TurnAction>& from) {
        std::uniform_int_distribution<size_t> k(0, from.size() - 1);
        return from[k(rng_)];
    };

    // Testing a loop: go where the likeliest hypothesis knows what comes next, so that the
    // next observation can confirm or refute it.
    if (!tests_.empty()) {
        const TopoBelief& belief = tests_.front().belief;
        if (const auto lead = belief.leader()) {
            const BeliefHypothesis& h = belief.hypotheses()[*lead];
            std::vector<TurnAction> informative;
            for (TurnAction a : possible) {
                const auto next = hypothesisTransition(map_, h, a);
                if (next && !map_.branches[size_t(next->branch)].ends[size_t(next->toward)].open())
                    informative.push_back(a);
            }
            // Prefer going on over turning back, which tells little.
            std::vector<TurnAction> onward;
            for (TurnAction a : informative)
                if (a != TurnAction::Back)
                    onward.push_back(a);
            if (!onward.empty())
                return pick(onward);
            if (!informative.empty())
                return pick(informative);
        }
    }

    // Exploring: an unexplored corridor here, else the way to the nearest one.
    std::vector<TurnAction> unexplored;
    for (TurnAction a : possible) {
        const int b = map_.nodes[size_t(node)].ports[size_t(turnedHeading(heading_, a))];
        if (!map_.branches[size_t(b)].explored())
            unexplored.push_back(a);
    }
    if (!unexplored.empty())
        return pick(unexplored);

    std::deque<std::pair<TopoState, TurnAction>> queue;
    std::set<std::pair<int, int>> seen;
    for (TurnAction a : possible)
        if (const auto s = map_.transition(state_, a))
            queue.emplace_back(*s, a);
    while (!queue.empty()) {
        const auto [s, first] = queue.front();
        queue.pop_front();
        if (!seen.insert({s.branch, s.toward}).second)
            continue;
        const BranchEnd& head = map_.branches[size_t(s.branch)].ends[size_t(s.toward)];
        if (head.open())
            return first;
        for (int b : map_.nodes[size_t(head.node)].ports)
            if (b >= 0 && !map_.branches[size_t(b)].explored())
                return first;
        for (TurnAction a : kActions)
            if (const auto n = map_.transition(s, a))
                queue.emplace_back(*n, first);
    }
    for (TurnAction a : possible)
        if (a == TurnAction::Forward)
            return a;
    return possible.front();
}

bool TopoExplorer::complete() const {
    return state_.branch >= 0 && map_.openStubs() == 0 && tests_.empty();
}

TopoMap TopoExplorer::finishedMap() const {
    TopoMap m = map_;
    m.compact();
    return m;
}

} // namespace waymark

#include "lights/loop_closing.hpp"

#include "geometry/light_pose_mean.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace waymark {
namespace {

Eigen::Matrix2d rot(double a) {
    return Eigen::Rotation2Dd(a).toRotationMatrix();
}

// Applies eq. 2 to one axis of the free segments so that their sum drops by `residual`:
// positive and negative components are scaled apart. Where eq. 2 would reverse or nearly erase
// components (an axis the free part barely moves along, e.g. a straight corridor's lateral
// axis), the residual is instead spread over the free segments in proportion to their length.
void scaleAxis(std::vector<Eigen::Vector2d>& d, const std::vector<char>& free, int axis,
               double residual) {
    if (std::abs(residual) < 1e-15)
        return;
    double pos = 0, neg = 0, length = 0;
    for (size_t i = 0; i < d.size(); ++i) {
        if (!free[i])
            continue;
        (d[i][axis] > 0 ? pos : neg) += d[i][axis];
        length += d[i].norm();
    }
    constexpr double kMinFactor = 0.5;
    if (pos > 0 && neg < 0) {
        const double kPos = 1 - residual / (2 * pos), kNeg = 1 - residual / (2 * neg);
        if (kPos >= kMinFactor && kNeg >= kMinFactor) {
            for (size_t i = 0; i < d.size(); ++i)
                if (free[i])
                    d[i][axis] *= d[i][axis] > 0 ? kPos : kNeg;
            return;
        }
    }
    for (size_t i = 0; i < d.size(); ++i)
        if (free[i])
            d[i][axis] -= residual * d[i].norm() / length;
}

struct UnionFind {
    std::vector<size_t> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    size_t find(size_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
    void unite(size_t a, size_t b) {
        a = find(a), b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    }
};

// Odometry arc length at every trajectory row.
std::vector<double> arcLengths(const RobotMap& map) {
    std::vector<double> arc(map.trajectory.size(), 0.0);
    for (size_t i = 1; i < arc.size(); ++i)
        arc[i] = arc[i - 1] + (map.trajectory[i].pose.t - map.trajectory[i - 1].pose.t).norm();
    return arc;
}

// Returns whether the crossing labels of these records, in row order, read the same backwards.
bool crossingsMirror(const RobotMap& map, const std::vector<size_t>& records) {
    std::vector<std::string> labels;
    for (size_t i : records)
        if (map.lights[i].crossing)
            labels.push_back(*map.lights[i].crossing);
    return std::equal(labels.begin(), labels.begin() + labels.size() / 2, labels.rbegin());
}

// Row spans [s, e] of closed cycles.
using Span = std::pair<size_t, size_t>;

// A dead end with closed cycles inside it (spurs off its corridor, a loop at its far end),
// seen as if those were not driven: the cycle's own records, and each one's odometry arc
// length from the start with the inner cycles' arcs taken out. Mirroring arc lengths over
// the inner cycles too would pair the way into one spur with the way out of another.
struct ContractedCycle {
    std::vector<size_t> records; // by row; records strictly inside an inner cycle left out
    std::vector<double> at;      // contracted arc length of each, from the cycle's start
    double length = 0;           // contracted arc length of the whole cycle
    std::vector<Span> inner;     // the inner cycles taken out (disjoint, outermost)
};

// Returns cycle [s, e] with the closed cycles it strictly contains (in `closed`) taken out;
// `interior` holds the records between s and e by row.
ContractedCycle contract(const RobotMap& map, const std::vector<double>& arc, size_t s, size_t e,
                         const std::vector<size_t>& interior, const std::vector<Span>& closed) {
    std::vector<Span> inner;
    for (const auto& span : closed)
        if (span.first >= s && span.second <= e && span != Span{s, e})
            inner.push_back(span);
    std::sort(inner.begin(), inner.end());
    std::vector<Span> merged; // disjoint, outermost
    for (const auto& span : inner)
        if (!merged.empty() && span.first < merged.back().second)
            merged.back().second = std::max(merged.back().second, span.second);
        else
            merged.push_back(span);
    ContractedCycle out;
    auto cut = [&](size_t row) { // arc of the inner cycles that end at or before `row`
        double c = 0;
        for (const auto& [a, b] : merged)
            if (b <= row)
                c += arc[b] - arc[a];
        return c;
    };
    for (size_t i : interior) {
        const size_t row = map.lights[i].index;
        if (std::any_of(merged.begin(), merged.end(),
                        [&](const Span& m) { return m.first < row && row < m.second; }))
            continue;
        out.records.push_back(i);
        out.at.push_back(arc[row] - arc[s] - cut(row));
    }
    out.length = arc[e] - arc[s] - cut(e);
    out.inner = std::move(merged);
    return out;
}

// Pairs the records of corridor legs driven more than once (see closeLoops). Legs run between
// anchors: records of lights seen more than once, or, with `crossings`, only records of the
// lights that close cycles (a dead end's mirror pairing also makes lights seen twice, and
// those cut a leg driven a third time into pieces with nothing between their ends).
template <class Groups>
void mergeRepeatedLegs(const RobotMap& map, const std::vector<double>& arc,
                       const std::vector<Pose2>& rel, const std::vector<size_t>& byRow,
                       Groups& groups, const LoopClosingParams& params,
                       const std::vector<size_t>* crossings = nullptr) {
    const size_t rows = map.trajectory.size();
    std::vector<double> h(rows, 0.0); // unwrapped odometry heading
    for (size_t i = 1; i < rows; ++i)
        h[i] = h[i - 1] + angleDiff(map.trajectory[i].pose.theta, map.trajectory[i - 1].pose.theta);
    std::map<size_t, int> groupSize;
    for (size_t i = 0; i < map.lights.size(); ++i)
        ++groupSize[groups.find(i)];
    if (crossings) { // only the groups of cycle extremities count as seen more than once
        std::map<size_t, int> only;
        for (size_t i : *crossings)
            only[groups.find(i)] = groupSize[groups.find(i)];
        groupSize = std::move(only);
    }
    struct Leg {
        size_t p, q; // anchor records at its ends
        std::vector<size_t> interior;
    };
    // Anchors are a subsequence of byRow: a leg's interior is what byRow holds between two.
    std::vector<Leg> legs;
    Leg leg{0, 0, {}};
    bool open = false;
    for (size_t i : byRow) {
        if (groupSize[groups.find(i)] <= 1) {
            if (open)
                leg.interior.push_back(i);
            continue;
        }
        if (open && !leg.interior.empty() && groups.find(leg.p) != groups.find(i))
            legs.push_back({leg.p, i, std::move(leg.interior)});
        leg = {i, 0, {}};
        open = true;
    }
    // Legs between the same two lights, whichever way driven, are the only ones to compare.
    std::map<std::pair<size_t, size_t>, std::vector<size_t>> byEnds;
    std::vector<std::pair<size_t, size_t>> ends(legs.size());
    for (size_t k = 0; k < legs.size(); ++k) {
        const size_t a = groups.find(legs[k].p), b = groups.find(legs[k].q);
        ends[k] = {std::min(a, b), std::max(a, b)};
        byEnds[ends[k]].push_back(k);
    }
    auto row = [&](size_t light) { return map.lights[light].index; };
    // The heading once the robot has left an anchor (at a crossing it may turn on the spot).
    auto leaving = [&](size_t from, int dir) {
        size_t r = row(from);
        while (r > 0 && r + 1 < rows && std::abs(arc[r] - arc[row(from)]) < 1.5)
            r = dir > 0 ? r + 1 : r - 1;
        return h[r];
    };
    // The corridor a leg takes at an anchor, as the robot's heading there relative to the
    // anchor's tube (modulo pi, drift-free): two corridors from one crossing to another differ
    // here even when they turn alike later (a square's two halves).
    auto corridorAt = [&](size_t anchor, int dir) {
        return wrapHalfTurn(leaving(anchor, dir) - h[row(anchor)] - rel[anchor].theta);
    };
    for (size_t a = 0; a < legs.size(); ++a)
        for (size_t b : byEnds.at(ends[a])) {
            if (b <= a)
                continue;
            const Leg& x = legs[a];
            const Leg& y = legs[b];
            const bool same =
                groups.find(x.p) == groups.find(y.p) && groups.find(x.q) == groups.find(y.q);
            const bool reversed =
                groups.find(x.p) == groups.find(y.q) && groups.find(x.q) == groups.find(y.p);
            if (!same && !reversed)
                continue;
            const double lx = arc[row(x.q)] - arc[row(x.p)], ly = arc[row(y.q)] - arc[row(y.p)];
            if (std::abs(lx - ly) > params.dead_end_arc_tolerance + 0.03 * std::max(lx, ly))
                continue;
            // The same corridors out of both ends (y's ends swapped when driven the other way).
            const size_t yStart = same ? y.p : y.q, yEnd = same ? y.q : y.p;
            const int yDir = same ? +1 : -1;
            if (std::abs(halfTurnDiff(corridorAt(x.p, +1), corridorAt(yStart, yDir))) >=
                    params.dead_end_angle ||
                std::abs(halfTurnDiff(corridorAt(x.q, -1), corridorAt(yEnd, -yDir))) >=
                    params.dead_end_angle)
                continue;
            const double hx0 = leaving(x.p, +1), hy0 = leaving(yStart, yDir);
            // Position along x's direction of travel, scaled to x's length.
            auto ux = [&](size_t i) { return arc[row(i)] - arc[row(x.p)]; };
            auto uy = [&](size_t i) {
                const double u = arc[row(i)] - arc[row(y.p)];
                return (same ? u : ly - u) * lx / ly;
            };
            // y's records in x's direction of travel.
            std::vector<size_t> ys = y.interior;
            if (!same)
                std::reverse(ys.begin(), ys.end());
            size_t i = 0, j = 0;
            while (i < x.interior.size() && j < ys.size()) {
                const size_t r = x.interior[i], t = ys[j];
                const double mismatch = uy(t) - ux(r);
                // Turned alike since leaving the leg's start (a corner on one pass only is
                // another corridor), and the tube seen alike from the robot.
                const double turnX = h[row(r)] - hx0;
                const double turnY = h[row(t)] - hy0;
                // Each pass's heading drifts as a random walk along the leg: the tolerance
                // grows with the square root of the distance from the leg's start.
                const double allowed =
                    params.leg_turn + params.leg_turn_per_sqrt_m * std::sqrt(std::max(0.0, ux(r)));
                const bool alikeTurn = std::abs(wrapAngle(turnX - turnY)) < allowed;
                if (std::abs(mismatch) <= params.dead_end_arc_tolerance && alikeTurn &&
                    std::abs(halfTurnDiff(rel[r].theta, rel[t].theta)) < params.dead_end_angle) {
                    groups.unite(r, t);
                    ++i, ++j;
                } else if (mismatch > 0) {
                    ++i; // r lies before t's place: seen on x's pass only
                } else {
                    ++j;
                }
            }
        }
}

} // namespace

bool turnsAroundHalfway(const RobotMap& map, const std::vector<double>& arc, size_t s, size_t e,
                        const LoopClosingParams& params, const std::vector<Span>& inner,
                        const std::vector<double>* heading) {
    if (e <= s || e >= map.trajectory.size())
        return false;
    // The rows kept and their arc with the inner cycles taken out. Rows strictly inside an
    // inner cycle are left out, and so are those of the turn_around_length before and after
    // it: at its last record the robot still heads the way it came back from the inner cycle
    // (south, back from a spur), not the way the outer cycle goes on (west, after the
    // crossing's turn), and before its first it may already be cutting the corner into it.
    // The rows on either side of what is left out are one step apart, of no length.
    const double around = params.turn_around_length;
    std::vector<size_t> rows;
    std::vector<double> a;
    bool skipped = false;
    double resume = -1; // arc below which rows after an inner cycle are left out
    for (size_t r = s; r <= e; ++r) {
        const auto in = std::find_if(inner.begin(), inner.end(), [&](const Span& m) {
            return m.first >= s && m.second <= e && m.first < r && r < m.second;
        });
        if (in != inner.end()) {
            r = in->second;
            resume = arc[r] + around;
            skipped = true;
        }
        const bool arriving = std::any_of(inner.begin(), inner.end(), [&](const Span& m) {
            return m.first >= s && m.second <= e && r <= m.first && arc[m.first] - arc[r] < around;
        });
        if ((arc[r] < resume || arriving) && r != e && r != s) {
            skipped = true;
            continue;
        }
        a.push_back(rows.empty() ? 0.0 : a.back() + (skipped ? 0.0 : arc[r] - arc[rows.back()]));
        rows.push_back(r);
        skipped = false;
    }
    // Heading unwrapped along the cycle: over a few metres odometry heading is still good, so a
    // half turn there is the robot turning round, whatever drift the whole cycle gathered.
    // Across an inner cycle the step is the heading change from entering it to leaving it,
    // wrapped (with `heading`, the inner cycle's drift closed away).
    auto theta = [&](size_t r) { return heading ? (*heading)[r] : map.trajectory[r].pose.theta; };
    std::vector<double> h(rows.size(), 0.0);
    for (size_t i = 1; i < rows.size(); ++i)
        h[i] = h[i - 1] + angleDiff(theta(rows[i]), theta(rows[i - 1]));
    const double length = a.back();
    size_t j = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
        j = std::max(j, i);
        while (j + 1 < rows.size() && a[j + 1] - a[i] <= params.turn_around_length)
            ++j;
        for (size_t k = i; k <= j; ++k)
            if (std::abs(h[k] - h[i]) >= params.turn_around_angle) {
                const double at = 0.5 * (a[i] + a[k]);
                return std::abs(at - 0.5 * length) <=
                       std::max(params.turn_around_length, 0.1 * length);
            }
    }
    return false;
}

std::vector<CyclePair> cyclesFromCrossings(const RobotMap& map) {
    std::map<std::string, const RobotMapLight*> last;
    std::vector<const RobotMapLight*> byRow;
    for (const auto& l : map.lights)
        byRow.push_back(&l);
    std::stable_sort(byRow.begin(), byRow.end(),
                     [](auto* a, auto* b) { return a->index < b->index; });
    std::vector<CyclePair> pairs;
    for (const auto* l : byRow) {
        if (!l->crossing)
            continue;
        if (auto it = last.find(*l->crossing); it != last.end())
            pairs.push_back({it->second->id, l->id});
        last[*l->crossing] = l;
    }
    return pairs;
}

std::optional<ChainClosure>
closeChain(const ChainInput& in, int maxHalfTurns,
           const std::function<Eigen::Vector2d(double endRotation)>& targetForRotation) {
    auto& P = *in.points;
    auto& H = *in.heading;
    const auto& locked = *in.locked;
    if (in.e <= in.s || in.e >= P.size())
        return std::nullopt;
    const size_t n = in.e - in.s;
    std::vector<Eigen::Vector2d> seg(n);
    std::vector<char> free(n);
    double l = 0, whole = 0;
    for (size_t i = 0; i < n; ++i) {
        seg[i] = P[in.s + i + 1] - P[in.s + i];
        free[i] = !(locked[in.s + i] && locked[in.s + i + 1]);
        whole += seg[i].norm();
        if (free[i])
            l += seg[i].norm();
    }
    if (l <= 0)
        return std::nullopt;

    // Eq. 1 for one p: the rotated segments' sum and the residual to the target.
    auto rotated = [&](double total, std::vector<Eigen::Vector2d>* out, std::vector<double>* phi) {
        const double k = total / l;
        double theta = 0;
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        for (size_t i = 0; i < n; ++i) {
            const Eigen::Vector2d d = rot(theta) * seg[i];
            if (out)
                (*out)[i] = d;
            sum += d;
            if (free[i])
                theta += k * seg[i].norm();
            if (phi)
                (*phi)[i] = theta; // heading change of row s + i + 1
        }
        return sum;
    };
    const double base = in.thetaS - in.thetaE;
    // The paper picks the p with the smallest end offset. Loops of symmetric shape also close
    // for p that add whole turns spread along the cycle, so p is searched only where the heading
    // change is one odometry can produce, and always includes the least. Heading error grows as
    // a random walk, with the square root of the distance: a per-metre bound alone let a 120 m
    // grid loop at 1.5 % noise take 4.1 rad (p = 1) over the 1.0 rad it had drifted.
    // The bound runs over the whole cycle, locked segments included: their headings came from
    // earlier closures that spread each loop's error evenly, so they carry a share of the walk
    // too (grid at 2 %: a 120 m cycle, 40 m of it free, needed 1.91 rad; bounded by its free
    // part to 1.90 rad it kept the wrong half turn, 58 m open, the user map 15 m rms).
    const double bound =
        std::min(in.maxDriftPerMetre * whole, in.maxWalkPerSqrtMetre * std::sqrt(whole));
    int bestP = 0;
    double bestOffset = INFINITY, leastRotation = INFINITY;
    int leastP = 0;
    for (int p = -maxHalfTurns; p <= maxHalfTurns; ++p)
        if (std::abs(base + p * kPi) < leastRotation)
            leastRotation = std::abs(base + p * kPi), leastP = p;
    const auto offsetFor = [&](int p) {
        const double total = base + p * kPi;
        return (rotated(total, nullptr, nullptr) - (targetForRotation(total) - P[in.s])).norm();
    };
    for (int p = -maxHalfTurns; p <= maxHalfTurns; ++p) {
        const double total = base + p * kPi;
        if (std::abs(total) > bound && p != leastP)
            continue;
        const double offset = offsetFor(p);
        if (offset < bestOffset - 1e-9)
            bestOffset = offset, bestP = p;
    }
    // A half turn more than the least rotation is rare, and a loop's shape can make a wrong
    // phase land its end closer by chance: keep the least rotation unless another phase closes
    // the loop clearly better.
    if (bestP != leastP) {
        const double least = offsetFor(leastP);
        if (bestOffset > in.phaseEvidence * least)
            bestP = leastP, bestOffset = least;
    }
    const double total = base + bestP * kPi;
    std::vector<Eigen::Vector2d> d(n);
    std::vector<double> phi(n);
    const Eigen::Vector2d residual =
        rotated(total, &d, &phi) - (targetForRotation(total) - P[in.s]);
    scaleAxis(d, free, 0, residual.x());
    scaleAxis(d, free, 1, residual.y());

    const Eigen::Vector2d oldEnd = P[in.e];
    for (size_t i = 0; i < n; ++i) {
        P[in.s + i + 1] = P[in.s + i] + d[i];
        H[in.s + i + 1] = wrapAngle(H[in.s + i + 1] + phi[i]);
    }
    // Everything driven after the cycle stays attached to its end.
    const Eigen::Matrix2d r = rot(total);
    const Pose2 suffix(P[in.e] - r * oldEnd, total);
    if (in.moveSuffix)
        for (size_t j = in.e + 1; j < P.size(); ++j) {
            P[j] = suffix * P[j];
            H[j] = wrapAngle(H[j] + total);
        }
    return ChainClosure{bestP, total, bestOffset, suffix};
}

UserMap closeLoops(const RobotMap& map, const std::vector<CyclePair>& pairs,
                   const LoopClosingParams& params) {
    std::map<std::string, size_t> lightIndex;
    for (size_t i = 0; i < map.lights.size(); ++i)
        lightIndex[map.lights[i].id] = i;
    const size_t rows = map.trajectory.size();
    for (const auto& l : map.lights)
        if (l.index >= rows)
            throw std::invalid_argument("light " + l.id + " names a missing row");

    // Cycles in driven order, each as (earlier light, later light).
    struct Cycle {
        size_t a, b;
    };
    std::vector<Cycle> cycles;
    for (const auto& p : pairs) {
        const auto ia = lightIndex.find(p.first), ib = lightIndex.find(p.second);
        if (ia == lightIndex.end() || ib == lightIndex.end())
            throw std::invalid_argument("cycle " + p.first + " - " + p.second + ": unknown light " +
                                        (ia == lightIndex.end() ? p.first : p.second));
        size_t a = ia->second, b = ib->second;
        if (map.lights[a].index > map.lights[b].index)
            std::swap(a, b);
        if (a == b || map.lights[a].index == map.lights[b].index)
            throw std::invalid_argument("cycle " + p.first + " - " + p.second +
                                        ": both ends are the same record");
        cycles.push_back({a, b});
    }
    std::stable_sort(cycles.begin(), cycles.end(), [&](const Cycle& x, const Cycle& y) {
        return map.lights[x.b].index < map.lights[y.b].index;
    });

    std::vector<Eigen::Vector2d> P(rows);
    std::vector<double> H(rows);
    for (size_t i = 0; i < rows; ++i)
        P[i] = map.trajectory[i].pose.t, H[i] = map.trajectory[i].pose.theta;
    // Each light relative to the robot pose it was recorded from.
    std::vector<Pose2> rel(map.lights.size());
    for (size_t i = 0; i < map.lights.size(); ++i)
        rel[i] = map.trajectory[map.lights[i].index].pose.inverse() * map.lights[i].pose;
    auto lightPose = [&](size_t i) {
        const size_t row = map.lights[i].index;
        return Pose2(P[row], H[row]) * rel[i];
    };

    std::vector<size_t> byRow(map.lights.size()); // light indices sorted by trajectory row
    std::iota(byRow.begin(), byRow.end(), 0);
    std::stable_sort(byRow.begin(), byRow.end(),
                     [&](size_t x, size_t y) { return map.lights[x].index < map.lights[y].index; });
    std::vector<char> locked(rows, 0);
    const std::vector<double> arc = arcLengths(map);
    UserMap user;
    user.robot_map_id = map.map_id;
    UnionFind groups(map.lights.size());
    std::vector<ContractedCycle> deadEnds;
    std::vector<size_t> extremities; // records at the ends of closed cycles
    std::vector<Span> closedSpans;
    // Rows after the last closed cycle owe it a rigid motion; it is applied lazily, once per
    // row, so that N rows and C cycles cost O(N + sum of cycle lengths), not O(N C).
    Pose2 pending;
    size_t materialised = 0; // rows [0, materialised) are up to date
    auto materialise = [&](size_t upTo) {
        for (; materialised < std::min(upTo, rows); ++materialised) {
            P[materialised] = pending * P[materialised];
            H[materialised] = wrapAngle(H[materialised] + pending.theta);
        }
    };
    for (const auto& c : cycles) {
        const size_t s = map.lights[c.a].index, e = map.lights[c.b].index;
        materialise(e + 1);
        const Pose2 ls = lightPose(c.a);
        ChainInput in{&P,
                      &H,
                      &locked,
                      s,
                      e,
                      wrapHalfTurn(ls.theta),
                      wrapHalfTurn(lightPose(c.b).theta),
                      params.max_heading_drift,
                      false};
        const Pose2 relE = rel[c.b];
        const double headE = H[e];
        const auto closure = closeChain(in, params.max_half_turns, [&](double rotation) {
            return Eigen::Vector2d(ls.t - rot(headE + rotation) * relE.t);
        });
        ClosedCycle out{map.lights[c.a].id, map.lights[c.b].id, CycleKind::Loop, 0, 0, 0};
        if (closure) {
            out.p = closure->p;
            out.heading_change = closure->rotation;
            out.offset_m = closure->offset;
            for (size_t i = s; i <= e; ++i)
                locked[i] = 1;
            groups.unite(c.a, c.b);
            extremities.push_back(c.a), extremities.push_back(c.b);
            pending = closure->suffix * pending;
        } else {
            throw std::runtime_error("cycle " + out.from + " - " + out.to +
                                     " cannot be closed: no free segment can absorb the offset");
        }
        // Out and back along one corridor encloses (almost) no area.
        double area = 0, length = 0;
        for (size_t i = s; i < e; ++i) {
            area += P[i].x() * P[i + 1].y() - P[i + 1].x() * P[i].y();
            length += (P[i + 1] - P[i]).norm();
        }
        area += P[e].x() * P[s].y() - P[s].x() * P[e].y();
        const bool flat = length > 0 && std::abs(area) / 2 / (length / 2) < params.dead_end_width;
        const auto first =
            std::upper_bound(byRow.begin(), byRow.end(), s,
                             [&](size_t row, size_t i) { return row < map.lights[i].index; });
        const auto last =
            std::lower_bound(byRow.begin(), byRow.end(), e,
                             [&](size_t i, size_t row) { return map.lights[i].index < row; });
        const std::vector<size_t> interior(first, std::max(first, last));
        ContractedCycle own = contract(map, arc, s, e, interior, closedSpans);
        closedSpans.push_back({s, e});
        // Drift-free test for cycles the drift left wide open: the robot turned round halfway
        // and the crossings it labelled on the way back are those of the way out, reversed (a
        // loop with a dead-end spur also turns round halfway, but passes other crossings).
        if (flat || (turnsAroundHalfway(map, arc, s, e, params, own.inner, &H) &&
                     crossingsMirror(map, own.records))) {
            out.kind = CycleKind::DeadEnd;
            deadEnds.push_back(std::move(own));
        }
        user.cycles.push_back(out);
    }

    materialise(rows);
    std::vector<Pose2> finalPose(map.lights.size());
    for (size_t i = 0; i < map.lights.size(); ++i)
        finalPose[i] = lightPose(i);
    auto alike = [&](size_t x, size_t y, double dist) {
        return (finalPose[x].t - finalPose[y].t).norm() < dist &&
               std::abs(halfTurnDiff(finalPose[x].theta, finalPose[y].theta)) < params.merge_angle;
    };
    // Dead ends: the way out and the way back pass the same lights in reverse order, and at
    // mirrored distances from the turn. Odometry distance drifts little (heading is what drifts),
    // so a record at arc length u from the cycle's start pairs with one at L - u on the way
    // back: this holds however far eq. 1-2 left the two legs apart.
    // Closed cycles inside a dead end are set aside (contract): its legs pair over them.
    for (const auto& [interior, arcAt, length, inner] : deadEnds) {
        if (interior.size() < 2)
            continue;
        auto at = [&arcs = arcAt](size_t k) {
            return arcs[k];
        }; // clang 14 cannot capture a binding
        size_t i = 0, j = interior.size() - 1;
        while (i < j) {
            const double mismatch = at(i) + at(j) - length; // 0 for a light and its mirror
            const auto& ci = map.lights[interior[i]].crossing;
            const auto& cj = map.lights[interior[j]].crossing;
            if (std::abs(mismatch) <= params.dead_end_arc_tolerance && (!ci || !cj || *ci == *cj) &&
                // Seen from the robot, a tube passed the other way looks the same modulo pi:
                // a drift-free check (after closing, headings can still be a radian off).
                std::abs(halfTurnDiff(rel[interior[i]].theta, rel[interior[j]].theta)) <
                    params.dead_end_angle) {
                groups.unite(interior[i], interior[j]);
                ++i, --j;
            } else if (mismatch > 0) {
                --j; // j lies nearer the cycle's end than i's mirror: seen only on the way back
            } else {
                ++i; // i's mirror lies beyond j: seen only on the way out
            }
        }
    }
    // Corridors driven twice between two crossings already joined (a leg of one cycle driven
    // again in a later one): the drift can leave the two passes metres apart, but odometry
    // distance along each pass holds, so their records pair by arc length from the leg's ends,
    // as in dead ends. Legs run between consecutive anchors (records of lights seen twice).
    mergeRepeatedLegs(map, arc, rel, byRow, groups, params);
    // A leg driven three times, the third time back out of a dead end (A-B out, round a loop,
    // A-B again, then back B-A to the start): the dead end's pairs cut the second and third
    // passes into empty pieces, and the first pass found no leg to pair with (grid of three
    // blocks at 1.5 %: E:A-B:3 left twice). Between crossings only, the passes pair whole.
    mergeRepeatedLegs(map, arc, rel, byRow, groups, params, &extremities);
    // Corridors driven twice in a cycle leave coinciding records: one light each.
    // A grid of merge_distance cells: only neighbouring cells can hold coinciding records.
    std::map<std::pair<long, long>, std::vector<size_t>> grid;
    auto cellOf = [&](const Eigen::Vector2d& p) {
        return std::pair<long, long>{static_cast<long>(std::floor(p.x() / params.merge_distance)),
                                     static_cast<long>(std::floor(p.y() / params.merge_distance))};
    };
    for (size_t x = 0; x < map.lights.size(); ++x)
        grid[cellOf(finalPose[x].t)].push_back(x);
    for (size_t x = 0; x < map.lights.size(); ++x) {
        const auto [cx, cy] = cellOf(finalPose[x].t);
        for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy) {
                const auto it = grid.find({cx + dx, cy + dy});
                if (it == grid.end())
                    continue;
                for (size_t y : it->second)
                    if (y > x && groups.find(x) != groups.find(y) &&
                        alike(x, y, params.merge_distance))
                        groups.unite(x, y);
            }
    }

    user.trajectory.resize(rows);
    for (size_t i = 0; i < rows; ++i)
        user.trajectory[i] = {map.trajectory[i].t, Pose2(P[i], H[i])};
    std::map<size_t, size_t> groupToUser;
    std::vector<std::vector<size_t>> members;
    std::vector<size_t> order(map.lights.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t x, size_t y) { return map.lights[x].index < map.lights[y].index; });
    for (size_t i : order) {
        const size_t g = groups.find(i);
        if (!groupToUser.count(g)) {
            groupToUser[g] = members.size();
            members.emplace_back();
        }
        members[groupToUser[g]].push_back(i);
    }
    for (size_t u = 0; u < members.size(); ++u) {
        UserLight light;
        light.id = "u" + std::to_string(u + 1);
        std::vector<Pose2> poses;
        std::map<std::string, int> truthVotes;
        for (size_t i : members[u]) {
            poses.push_back(finalPose[i]);
            light.instances.push_back(map.lights[i].id);
            if (map.lights[i].truth)
                ++truthVotes[*map.lights[i].truth];
        }
        light.pose = meanLightPose(poses);
        int best = 0;
        for (const auto& [id, votes] : truthVotes)
            if (votes > best)
                best = votes, light.truth = id;
        user.lights.push_back(light);
    }
    return user;
}

} // namespace waymark

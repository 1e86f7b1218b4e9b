#include "markers/code_placement.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace waymark {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BSegment = bg::model::segment<BPoint>;

BPoint toB(const Eigen::Vector2d& p) {
    return {p.x(), p.y()};
}

BSegment toB(const PlacementWall& w) {
    return {toB(w.a), toB(w.b)};
}

bool crossesWall(const std::vector<BSegment>& walls, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b) {
    const BSegment s(toB(a), toB(b));
    return std::any_of(walls.begin(), walls.end(),
                       [&](const BSegment& w) { return bg::intersects(s, w); });
}

std::vector<BSegment> toB(const std::vector<PlacementWall>& walls) {
    std::vector<BSegment> out;
    out.reserve(walls.size());
    for (const auto& w : walls)
        out.push_back(toB(w));
    return out;
}

// A code sits on its wall: its sight line starts this far in front of the face, so the wall it
// is stuck to does not hide it.
constexpr double kFaceOffset = 0.01;

bool readable(const std::vector<BSegment>& walls, const Eigen::Vector2d& place,
              const PlacedCode& code, const CodeVisibility& vis) {
    const Eigen::Vector2d normal(std::cos(code.yaw), std::sin(code.yaw));
    const Eigen::Vector2d to_place = place - code.position;
    const double d = to_place.norm();
    if (d > vis.range_m || d < vis.min_range_m)
        return false;
    if (to_place.dot(normal) < d * std::cos(vis.max_angle))
        return false;
    return !crossesWall(walls, code.position + kFaceOffset * normal, place);
}

} // namespace

bool crossesWall(const std::vector<PlacementWall>& walls, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b) {
    return crossesWall(toB(walls), a, b);
}

bool codeReadable(const std::vector<PlacementWall>& walls, const Eigen::Vector2d& place,
                  const PlacedCode& code, const CodeVisibility& vis) {
    return readable(toB(walls), place, code, vis);
}

std::vector<Eigen::Vector2d> reachablePlaces(const std::vector<PlacementWall>& walls,
                                             const std::vector<Eigen::Vector2d>& seeds, double step,
                                             double clearance) {
    if (seeds.empty() || step <= 0)
        return {};
    const auto bwalls = toB(walls);
    Eigen::Vector2d lo = seeds.front(), hi = seeds.front();
    for (const auto& w : walls)
        for (const auto& p : {w.a, w.b})
            lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    for (const auto& s : seeds)
        lo = lo.cwiseMin(s), hi = hi.cwiseMax(s);
    // Cells centred on the half steps from the lower corner: a wall on a whole-metre line lies
    // between cells, never through a centre.
    const int nx = int(std::ceil((hi.x() - lo.x()) / step)) + 1;
    const int ny = int(std::ceil((hi.y() - lo.y()) / step)) + 1;
    const auto centre = [&](int i, int j) {
        return Eigen::Vector2d(lo.x() + (i + 0.5) * step, lo.y() + (j + 0.5) * step);
    };
    std::vector<signed char> free(size_t(nx) * size_t(ny), -1); // -1 unknown, 0 blocked, 1 free
    const auto isFree = [&](int i, int j) {
        signed char& f = free[size_t(j) * size_t(nx) + size_t(i)];
        if (f < 0) {
            const BPoint c = toB(centre(i, j));
            f = std::all_of(bwalls.begin(), bwalls.end(),
                            [&](const BSegment& w) { return bg::distance(c, w) >= clearance; });
        }
        return f == 1;
    };
    std::vector<char> seen(free.size(), 0);
    std::queue<std::pair<int, int>> todo;
    for (const auto& s : seeds) {
        const int si = int(std::floor((s.x() - lo.x()) / step));
        const int sj = int(std::floor((s.y() - lo.y()) / step));
        // The free cell nearest the seed that it sees (a node may sit near a wall; one on a wall
        // sees none and seeds nothing, since either side may be the inside).
        double best = std::numeric_limits<double>::infinity();
        std::pair<int, int> pick{-1, -1};
        for (int j = sj - 2; j <= sj + 2; ++j)
            for (int i = si - 2; i <= si + 2; ++i) {
                if (i < 0 || j < 0 || i >= nx || j >= ny || !isFree(i, j))
                    continue;
                const double d = (centre(i, j) - s).norm();
                if (d < best && !crossesWall(bwalls, s, centre(i, j)))
                    best = d, pick = {i, j};
            }
        if (pick.first < 0)
            continue;
        char& mark = seen[size_t(pick.second) * size_t(nx) + size_t(pick.first)];
        if (!mark)
            mark = 1, todo.push(pick);
    }
    std::vector<Eigen::Vector2d> out;
    while (!todo.empty()) {
        const auto [i, j] = todo.front();
        todo.pop();
        out.push_back(centre(i, j));
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int n = 0; n < 4; ++n) {
            const int a = i + di[n], b = j + dj[n];
            if (a < 0 || b < 0 || a >= nx || b >= ny)
                continue;
            char& mark = seen[size_t(b) * size_t(nx) + size_t(a)];
            if (mark || !isFree(a, b) || crossesWall(bwalls, centre(i, j), centre(a, b)))
                continue;
            mark = 1;
            todo.push({a, b});
        }
    }
    // Row-major order: the same places whatever the seeds' order.
    std::sort(out.begin(), out.end(), [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
        return p.y() != q.y() ? p.y() < q.y() : p.x() < q.x();
    });
    return out;
}

std::vector<int> coverageCounts(const std::vector<PlacementWall>& walls,
                                const std::vector<Eigen::Vector2d>& places,
                                const std::vector<PlacedCode>& codes, const CodeVisibility& vis) {
    const auto bwalls = toB(walls);
    std::vector<int> counts(places.size(), 0);
    for (size_t p = 0; p < places.size(); ++p)
        for (const auto& c : codes)
            counts[p] += readable(bwalls, places[p], c, vis);
    return counts;
}

std::optional<PlacedCode> snapToWall(const std::vector<PlacementWall>& walls,
                                     const Eigen::Vector2d& p) {
    std::optional<PlacedCode> best;
    double bestD = std::numeric_limits<double>::infinity();
    for (const auto& w : walls) {
        const Eigen::Vector2d e = w.b - w.a;
        const double len2 = e.squaredNorm();
        if (len2 <= 0)
            continue;
        const double t = std::clamp((p - w.a).dot(e) / len2, 0.0, 1.0);
        const Eigen::Vector2d q = w.a + t * e;
        const double d = (p - q).norm();
        if (d >= bestD)
            continue;
        bestD = d;
        // The face looks to the side of the wall the point is on.
        Eigen::Vector2d n(-e.y(), e.x());
        if (n.dot(p - q) < 0)
            n = -n;
        best = PlacedCode{q, wrapAngle(std::atan2(n.y(), n.x()))};
    }
    return best;
}

CodePlacement planCodePlacement(const std::vector<PlacementWall>& walls,
                                const std::vector<Eigen::Vector2d>& places,
                                const CodePlacementParams& params) {
    const auto bwalls = toB(walls);
    const int k = std::max(1, params.k);
    // Candidates and the places each is read from.
    std::vector<PlacedCode> cands;
    std::vector<std::vector<int>> seenFrom;
    std::vector<double> nearness; // tie-break: sum over its places of 1 / (1 + distance)
    for (const auto& w : walls) {
        const Eigen::Vector2d e = w.b - w.a;
        const double len = e.norm();
        if (len < 2 * params.corner_margin_m)
            continue;
        const Eigen::Vector2d u = e / len;
        const int n = std::max(
            1, int(std::floor((len - 2 * params.corner_margin_m) / params.wall_step_m)) + 1);
        const double start = (len - (n - 1) * params.wall_step_m) / 2.0;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d pos = w.a + (start + i * params.wall_step_m) * u;
            for (const double side : {1.0, -1.0}) {
                // Yaw in [-pi, pi), as a world file reads it back: places on the grid meet
                // candidates exactly at 45 degrees, where the sign of sin(pi) would decide.
                const PlacedCode c{pos, wrapAngle(std::atan2(side * u.x(), -side * u.y()))};
                std::vector<int> from;
                double near = 0;
                for (size_t p = 0; p < places.size(); ++p)
                    if (readable(bwalls, places[p], c, params.visibility)) {
                        from.push_back(int(p));
                        near += 1.0 / (1.0 + (places[p] - pos).norm());
                    }
                if (from.empty())
                    continue;
                cands.push_back(c);
                seenFrom.push_back(std::move(from));
                nearness.push_back(near);
            }
        }
    }
    CodePlacement out;
    out.counts.assign(places.size(), 0);
    std::vector<int> chosen;
    std::vector<char> used(cands.size(), 0);
    while (!params.max_codes || int(chosen.size()) < *params.max_codes) {
        int best = -1, bestGain = 0;
        double bestNear = -1;
        for (size_t c = 0; c < cands.size(); ++c) {
            if (used[c])
                continue;
            int gain = 0;
            for (int p : seenFrom[c])
                gain += out.counts[size_t(p)] < k;
            if (gain > bestGain || (gain == bestGain && gain > 0 && nearness[c] > bestNear))
                best = int(c), bestGain = gain, bestNear = nearness[c];
        }
        if (best < 0)
            break;
        used[size_t(best)] = 1;
        chosen.push_back(best);
        for (int p : seenFrom[size_t(best)])
            ++out.counts[size_t(p)];
    }
    // Drop codes the later ones made redundant, earliest first.
    for (auto it = chosen.begin(); it != chosen.end();) {
        const bool needed = std::any_of(seenFrom[size_t(*it)].begin(), seenFrom[size_t(*it)].end(),
                                        [&](int p) { return out.counts[size_t(p)] <= k; });
        if (needed) {
            ++it;
            continue;
        }
        for (int p : seenFrom[size_t(*it)])
            --out.counts[size_t(p)];
        it = chosen.erase(it);
    }
    for (int c : chosen)
        out.codes.push_back(cands[size_t(c)]);
    // Labels follow this order: left to right, then bottom to top, as a person reads the plan.
    std::stable_sort(out.codes.begin(), out.codes.end(),
                     [](const PlacedCode& a, const PlacedCode& b) {
                         return a.position.x() != b.position.x() ? a.position.x() < b.position.x()
                                                                 : a.position.y() < b.position.y();
                     });
    out.covered =
        int(std::count_if(out.counts.begin(), out.counts.end(), [&](int n) { return n >= k; }));
    return out;
}

} // namespace waymark

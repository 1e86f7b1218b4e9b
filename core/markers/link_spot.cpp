#include "markers/link_spot.hpp"

#include "markers/code_placement.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

struct Counts {
    int room = 0, others = 0;
    int both() const { return room > 0 && others > 0 ? room + others : 0; }
};

Counts countSides(const std::set<std::string>& read, const std::set<std::string>& room) {
    Counts c;
    for (const auto& label : read)
        ++(room.count(label) ? c.room : c.others);
    return c;
}

} // namespace

std::vector<LinkSpot> findLinkSpots(const std::vector<LinkStop>& stops,
                                    const std::set<std::string>& room,
                                    const std::map<std::string, MappedCode>& codes,
                                    const LinkSpotParams& params) {
    int bestStop = 0;
    for (const LinkStop& s : stops)
        bestStop = std::max(bestStop, countSides(s.codes, room).both());
    if (bestStop >= 3)
        return {};
    // The door: between the first stop that reads the rest's codes and the last before it
    // that reads the room's.
    size_t out = 0;
    while (out < stops.size() && countSides(stops[out].codes, room).others == 0)
        ++out;
    if (out == 0 || out == stops.size())
        return {};
    size_t in = out;
    while (in > 0 && countSides(stops[in - 1].codes, room).room == 0)
        --in;
    if (in == 0)
        return {};
    --in;
    const Eigen::Vector2d a = stops[in].position, b = stops[out].position;
    if ((b - a).norm() < 1e-6)
        return {};
    const Eigen::Vector2d u = (b - a).normalized(); // out of the room
    const Eigen::Vector2d mid = 0.5 * (a + b);
    Eigen::Vector2d door = mid;
    // The wall: that of the nearest code beside the door whose face looks along the walk
    // (either way), else square to the walk. A walk may cross a door at a slant.
    Eigen::Vector2d normal = u; // out of the room
    double nearest = params.wall_code_m;
    for (const auto& [label, code] : codes) {
        const Eigen::Vector2d f(std::cos(code.pose.theta), std::sin(code.pose.theta));
        const double d = (code.pose.t - mid).norm();
        // The walk crossed the code's wall between the two stops (either may stand in the
        // doorway, a little short of it).
        const double da = (a - code.pose.t).dot(f), db = (b - code.pose.t).dot(f);
        const bool crossed = std::min(da, db) <= 0.1 && std::max(da, db) >= -0.1;
        if (d < nearest && std::abs(f.dot(u)) > 0.5 && crossed) {
            nearest = d;
            normal = f.dot(u) > 0 ? f : Eigen::Vector2d(-f);
            // Where the walk crossed that wall (a slanting walk crosses it off its stops'
            // middle).
            const double t = (code.pose.t - a).dot(normal) / (b - a).dot(normal);
            door = a + std::clamp(t, 0.0, 1.0) * (b - a);
            door -= (door - code.pose.t).dot(normal) * normal;
        }
    }
    // The codes beyond the door: those a stop out there read, and those the map places past
    // the door's wall or on it facing out (a code on the room's side that is not the room's,
    // mapped from elsewhere, may hang behind a wall the robot does not know).
    std::set<std::string> outside;
    for (size_t k = out; k < stops.size(); ++k)
        for (const auto& label : stops[k].codes)
            if (!room.count(label))
                outside.insert(label);
    for (const auto& [label, code] : codes) {
        const double beyond = (code.pose.t - door).dot(normal);
        const Eigen::Vector2d f(std::cos(code.pose.theta), std::sin(code.pose.theta));
        if (!room.count(label) && (beyond > 0.1 || (beyond > -0.1 && f.dot(normal) > 0.5)))
            outside.insert(label);
    }
    const Eigen::Vector2d along(-normal.y(), normal.x());
    const double far = 2.0 * params.view_distance_m + 1.0;
    const std::vector<PlacementWall> walls = {
        {door + params.door_half_m * along, door + far * along},
        {door - params.door_half_m * along, door - far * along}};
    CodeVisibility vis;
    vis.range_m = params.view_distance_m;
    vis.min_range_m = params.min_range_m;
    vis.max_angle = params.view_angle;
    struct Ranked {
        LinkSpot spot;
        int score;
        double walk;
    };
    std::vector<Ranked> ranked;
    for (const double sideSign : {1.0, -1.0}) {
        const Eigen::Vector2d away = sideSign * normal;
        for (const double off : params.away_m)
            for (const double side : params.along_m) {
                const Eigen::Vector2d p = door + off * away + side * along;
                const Eigen::Vector2d approach = p + params.approach_m * away;
                // The stop the robot sets out from: the nearest on this side clear of the wall
                // (one in the doorway stands in the jamb's reach, and the robot reaches it to
                // within the navigator's tolerance only).
                const LinkStop* from = nullptr;
                for (const LinkStop& s : stops)
                    if ((s.position - door).dot(away) > 0 &&
                        (snapToWall(walls, s.position)->position - s.position).norm() >=
                            params.stop_clear_m &&
                        (!from ||
                         (s.position - approach).norm() < (from->position - approach).norm()))
                        from = &s;
                if (!from)
                    continue;
                LinkSpot s{p, approach, from->name, {}, {}};
                for (const auto& [label, code] : codes)
                    if ((room.count(label) || outside.count(label)) &&
                        codeReadable(walls, p, PlacedCode{code.pose.t, code.pose.theta}, vis))
                        (room.count(label) ? s.room : s.others).push_back(label);
                const int score =
                    !s.room.empty() && !s.others.empty() ? int(s.room.size() + s.others.size()) : 0;
                if (score <= bestStop)
                    continue;
                // How far inside the gap's ends its lines of sight through the door pass: the
                // room's codes are placed by the join still to be made, and the door's ends are
                // not known.
                s.gap_margin_m = params.door_half_m;
                for (const auto* labels : {&s.room, &s.others})
                    for (const std::string& label : *labels) {
                        const Eigen::Vector2d c = codes.at(label).pose.t;
                        const double dp = (p - door).dot(away), dc = (c - door).dot(away);
                        if (dc > -0.05)
                            continue; // on the spot's side
                        const Eigen::Vector2d q = p + dp / (dp - dc) * (c - p);
                        s.gap_margin_m = std::min(
                            s.gap_margin_m, params.door_half_m - std::abs((q - door).dot(along)));
                    }
                const double walk = (approach - from->position).norm() + params.approach_m;
                ranked.push_back({std::move(s), score, walk});
            }
    }
    // Most codes first, then the widest margin (in 5 cm steps), then the shortest walk.
    const auto step = [](const Ranked& r) { return std::floor(r.spot.gap_margin_m / 0.05 + 1e-9); };
    std::stable_sort(ranked.begin(), ranked.end(), [&](const Ranked& x, const Ranked& y) {
        if (x.score != y.score)
            return x.score > y.score;
        if (step(x) != step(y))
            return step(x) > step(y);
        return x.walk < y.walk;
    });
    std::vector<LinkSpot> spots;
    for (Ranked& r : ranked)
        spots.push_back(std::move(r.spot));
    return spots;
}

} // namespace waymark

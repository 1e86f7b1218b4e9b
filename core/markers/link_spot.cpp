#include "markers/link_spot.hpp"

#include "markers/code_placement.hpp"

#include <algorithm>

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

std::optional<LinkSpot> findLinkSpot(const std::vector<LinkStop>& stops,
                                     const std::set<std::string>& room,
                                     const std::map<std::string, MappedCode>& codes,
                                     const LinkSpotParams& params) {
    int bestStop = 0;
    for (const LinkStop& s : stops)
        bestStop = std::max(bestStop, countSides(s.codes, room).both());
    if (bestStop >= 3)
        return std::nullopt;
    // The door: between the first stop that reads the rest's codes and the last before it
    // that reads the room's.
    size_t out = 0;
    while (out < stops.size() && countSides(stops[out].codes, room).others == 0)
        ++out;
    if (out == 0 || out == stops.size())
        return std::nullopt;
    size_t in = out;
    while (in > 0 && countSides(stops[in - 1].codes, room).room == 0)
        --in;
    if (in == 0)
        return std::nullopt;
    --in;
    // The rest's codes that count: those a stop beyond the door read (the robot knows no other
    // wall, and a code it mapped from elsewhere may hang behind one).
    std::set<std::string> outside;
    for (size_t k = out; k < stops.size(); ++k)
        for (const auto& label : stops[k].codes)
            if (!room.count(label))
                outside.insert(label);
    const Eigen::Vector2d a = stops[in].position, b = stops[out].position;
    if ((b - a).norm() < 1e-6)
        return std::nullopt;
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
        if (d < nearest && std::abs(f.dot(u)) > 0.5 &&
            std::abs((mid - code.pose.t).dot(f)) < 2.0 * params.door_half_m) {
            nearest = d;
            normal = f.dot(u) > 0 ? f : Eigen::Vector2d(-f);
            door = mid - (mid - code.pose.t).dot(normal) * normal;
        }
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
    std::optional<LinkSpot> best;
    int bestScore = bestStop;
    double bestWalk = 0.0;
    for (const double sideSign : {1.0, -1.0}) {
        const Eigen::Vector2d away = sideSign * normal;
        // The stop the robot sets out from: the nearest on this side.
        const LinkStop* from = nullptr;
        for (const LinkStop& s : stops)
            if ((s.position - door).dot(away) > 0 &&
                (!from || (s.position - door).norm() < (from->position - door).norm()))
                from = &s;
        if (!from)
            continue;
        for (const double off : params.away_m)
            for (const double side : params.along_m) {
                const Eigen::Vector2d p = door + off * away + side * along;
                LinkSpot s{p, from->name, {}, {}};
                for (const auto& [label, code] : codes)
                    if ((room.count(label) || outside.count(label)) &&
                        codeReadable(walls, p, PlacedCode{code.pose.t, code.pose.theta}, vis))
                        (room.count(label) ? s.room : s.others).push_back(label);
                const int score =
                    !s.room.empty() && !s.others.empty() ? int(s.room.size() + s.others.size()) : 0;
                const double walk = (p - from->position).norm();
                if (score > bestScore || (best && score == bestScore && walk < bestWalk)) {
                    best = s;
                    bestScore = score;
                    bestWalk = walk;
                }
            }
    }
    return best;
}

} // namespace waymark

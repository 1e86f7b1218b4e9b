#include "markers/free_space.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace waymark {
namespace {

// The footprint of a robot standing at an observation point: free, whatever it saw.
constexpr double kStandingRadius = 0.3;

Eigen::Vector2d faceNormal(const Pose2& code) {
    return {std::cos(code.theta), std::sin(code.theta)};
}

// Two codes read from `from` on one wall: faces parallel, each on the other's plane, both
// facing `from`, not too far apart.
bool onOneWall(const Pose2& a, const Pose2& b, const Eigen::Vector2d& from,
               const FreeSpaceParams& p) {
    const Eigen::Vector2d na = faceNormal(a), nb = faceNormal(b);
    if (std::abs(angleDiff(a.theta, b.theta)) > p.same_wall_angle)
        return false;
    if (std::abs(na.dot(b.t - a.t)) > p.same_wall_offset_m ||
        std::abs(nb.dot(a.t - b.t)) > p.same_wall_offset_m)
        return false;
    if ((a.t - b.t).norm() > p.max_chord_m)
        return false;
    return na.dot(from - a.t) > 0 && nb.dot(from - b.t) > 0;
}

} // namespace

FreeSpace freeSpaceOf(const MarkerMap& map, const GlobalMap& g, const FreeSpaceParams& p) {
    FreeSpace f;
    f.cell_m = p.cell_m;
    // What each point saw, placed where the global map has the codes.
    struct View {
        Eigen::Vector2d from;
        std::vector<Pose2> codes;
        std::map<std::string, Eigen::Vector2d> labelled; // the same codes by label
    };
    std::vector<View> views;
    for (const LocalMap& m : map.local_maps) {
        const auto at = g.observation_points.find(m.observation_point);
        if (at == g.observation_points.end())
            continue;
        View v{at->second.t, {}};
        for (const MappedCode& c : m.codes) {
            const auto placed = g.codes.find(c.label);
            v.codes.push_back(placed != g.codes.end() ? placed->second.pose : at->second * c.pose);
            v.labelled[c.label] = v.codes.back().t;
        }
        views.push_back(std::move(v));
    }
    if (views.empty())
        return f;
    Eigen::Vector2d lo = views[0].from, hi = views[0].from;
    for (const View& v : views) {
        lo = lo.cwiseMin(v.from), hi = hi.cwiseMax(v.from);
        for (const Pose2& c : v.codes)
            lo = lo.cwiseMin(c.t), hi = hi.cwiseMax(c.t);
    }
    // A border of unknown cells all round, so the distance transform sees an edge.
    const double pad = 0.5;
    f.origin = lo - Eigen::Vector2d::Constant(pad);
    const int cols = int(std::ceil((hi.x() - lo.x() + 2 * pad) / p.cell_m)) + 1;
    const int rows = int(std::ceil((hi.y() - lo.y() + 2 * pad) / p.cell_m)) + 1;
    // A map spanning more than a few hundred metres (a code placed far off by a bad read)
    // would need gigabytes: no free floor then, and the navigator keeps the point graph.
    if (double(cols) * rows > 64e6)
        return f;
    cv::Mat free = cv::Mat::zeros(rows, cols, CV_8U);
    const auto px = [&](const Eigen::Vector2d& q) {
        return cv::Point(int(std::floor((q.x() - f.origin.x()) / p.cell_m)),
                         int(std::floor((q.y() - f.origin.y()) / p.cell_m)));
    };
    for (const View& v : views) {
        cv::circle(free, px(v.from), int(std::round(kStandingRadius / p.cell_m)), 255, cv::FILLED);
        for (size_t i = 0; i < v.codes.size(); ++i)
            for (size_t j = i + 1; j < v.codes.size(); ++j)
                if (onOneWall(v.codes[i], v.codes[j], v.from, p)) {
                    const cv::Point tri[3] = {px(v.from), px(v.codes[i].t), px(v.codes[j].t)};
                    cv::fillConvexPoly(free, tri, 3, 255);
                }
    }
    // A walk between two points (a passage: the robot learning on its own walked from one to
    // the other in a straight line) swept its body along the line: as free as the footprint
    // it stood on at either end. Without it an automatic map's rooms meet only where a door
    // point's footprint does, and plans fall back to the zigzag of the exploration.
    for (const auto& [from, to] : g.passages) {
        const auto a = g.observation_points.find(from), b = g.observation_points.find(to);
        if (a != g.observation_points.end() && b != g.observation_points.end())
            cv::line(free, px(a->second.t), px(b->second.t), 255,
                     2 * int(std::round(kStandingRadius / p.cell_m)));
    }
    // Two points that read the same codes on both sides of the line between them: the
    // triangles from that line to those codes are clear (a wall crossing the line would have
    // to cross a line of sight on one side or the other, unless it floats: a pillar).
    for (size_t i = 0; i < views.size(); ++i)
        for (size_t j = i + 1; j < views.size(); ++j) {
            const Eigen::Vector2d a = views[i].from, b = views[j].from;
            if ((a - b).norm() > p.max_pair_m || (a - b).norm() == 0)
                continue;
            std::vector<Eigen::Vector2d> shared;
            bool left = false, right = false;
            for (const auto& [label, c] : views[i].labelled)
                if (views[j].labelled.count(label)) {
                    const Eigen::Vector2d d = b - a, e = c - a;
                    const double side = d.x() * e.y() - d.y() * e.x();
                    (side > 0 ? left : right) = true;
                    shared.push_back(c);
                }
            if (!left || !right)
                continue;
            for (const Eigen::Vector2d& c : shared) {
                const cv::Point tri[3] = {px(a), px(b), px(c)};
                cv::fillConvexPoly(free, tri, 3, 255);
            }
        }
    cv::Mat dist;
    cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    f.clearance = dist * p.cell_m;
    return f;
}

double clearanceAt(const FreeSpace& f, const Eigen::Vector2d& p) {
    if (f.clearance.empty())
        return 0.0;
    const int c = int(std::floor((p.x() - f.origin.x()) / f.cell_m));
    const int r = int(std::floor((p.y() - f.origin.y()) / f.cell_m));
    if (r < 0 || c < 0 || r >= f.clearance.rows || c >= f.clearance.cols)
        return 0.0;
    return f.clearance.at<float>(r, c);
}

double segmentClearance(const FreeSpace& f, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int n = std::max(1, int(std::ceil((b - a).norm() / f.cell_m)));
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i)
        least = std::min(least, clearanceAt(f, a + (b - a) * (double(i) / n)));
    return least;
}

bool segmentIsFree(const FreeSpace& f, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double clearance_m, double end_clearance_m) {
    const double ca = clearanceAt(f, a), cb = clearanceAt(f, b);
    if (ca <= 0 || cb <= 0)
        return false;
    const double len = (b - a).norm();
    const int n = std::max(1, int(std::ceil(len / f.cell_m)));
    for (int i = 0; i <= n; ++i) {
        const double s = len * i / n;
        // Leaving or reaching a point the robot stood on, its body's room is enough: the
        // free floor narrows toward the points the images were taken from (a door's point
        // has the door's width, the images show less). The full room 0.6 m away.
        const double ramp = end_clearance_m + (clearance_m - end_clearance_m) *
                                                  std::min(1.0, std::min(s, len - s) / 0.6);
        const double need = std::min(clearance_m, ramp) - f.cell_m;
        if (clearanceAt(f, a + (b - a) * (double(i) / n)) < need)
            return false;
    }
    return true;
}

std::vector<std::pair<size_t, size_t>> freePointEdges(const FreeSpace& f, const GlobalMap& g,
                                                      double clearance_m) {
    std::vector<Eigen::Vector2d> at;
    for (const auto& [name, pose] : g.observation_points)
        at.push_back(pose.t);
    std::vector<std::pair<size_t, size_t>> edges;
    for (size_t i = 0; i < at.size(); ++i)
        for (size_t j = i + 1; j < at.size(); ++j)
            if (segmentIsFree(f, at[i], at[j], clearance_m))
                edges.emplace_back(i, j);
    return edges;
}

std::optional<std::vector<Eigen::Vector2d>>
planThroughFreeSpace(const FreeSpace& f, const GlobalMap& g, const Eigen::Vector2d& from,
                     const Eigen::Vector2d& to, double clearance_m,
                     const std::vector<std::pair<size_t, size_t>>* point_edges) {
    using Graph =
        boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                              boost::property<boost::edge_weight_t, double>>;
    std::vector<Eigen::Vector2d> at{from, to};
    for (const auto& [name, pose] : g.observation_points)
        at.push_back(pose.t);
    Graph graph(at.size());
    const auto edge = [&](size_t i, size_t j) {
        boost::add_edge(i, j, (at[i] - at[j]).norm(), graph);
    };
    // The robot's and the goal's segments change with every plan; the points' do not.
    for (size_t i = 0; i < 2; ++i)
        for (size_t j = i + 1; j < at.size(); ++j)
            if (segmentIsFree(f, at[i], at[j], clearance_m))
                edge(i, j);
    // A robot or a goal off the known floor (a goal in a corner no image cleared, a robot a
    // drift away from it) is joined to its nearest point, as the point graph joins them: else
    // the floor is given up for the point graph, whose walks zigzag as the exploration did.
    for (size_t i = 0; i < 2 && at.size() > 2; ++i)
        if (boost::out_degree(i, graph) == 0) {
            size_t nearest = 2;
            for (size_t j = 3; j < at.size(); ++j)
                if ((at[j] - at[i]).norm() < (at[nearest] - at[i]).norm())
                    nearest = j;
            edge(i, nearest);
            // A goal off the floor is walked to straight from where the robot stands when that
            // is no farther than from its nearest point: else the robot, next to its goal,
            // walks back to the point and out again.
            if (i == 1 && (at[0] - at[1]).norm() <= (at[nearest] - at[1]).norm())
                edge(0, 1);
        }
    const std::vector<std::pair<size_t, size_t>> own =
        point_edges ? std::vector<std::pair<size_t, size_t>>{} : freePointEdges(f, g, clearance_m);
    for (const auto& [i, j] : point_edges ? *point_edges : own)
        edge(i + 2, j + 2);
    std::vector<Graph::vertex_descriptor> pred(at.size());
    std::vector<double> dist(at.size());
    boost::dijkstra_shortest_paths(graph, 0,
                                   boost::predecessor_map(pred.data()).distance_map(dist.data()));
    if (pred[1] == 1)
        return std::nullopt;
    std::vector<Eigen::Vector2d> path;
    for (Graph::vertex_descriptor v = 1; v != 0; v = pred[v])
        path.push_back(at[v]);
    std::reverse(path.begin(), path.end());
    return path;
}

} // namespace waymark

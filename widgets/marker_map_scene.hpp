#pragma once

#include "geometry/pose2.hpp"
#include "markers/marker_map.hpp"

#include <Eigen/Core>
#include <QColor>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

class QGraphicsLineItem;

namespace waymark::widgets {

class RobotPoseItem;

// A DataMatrix code: a short bar for the printed face and an arrow along the face yaw (the way
// the face looks), with its label kept upright beside it once it can be read.
class CodeArrowItem : public QGraphicsItem {
  public:
    CodeArrowItem(const MappedCode& code, const QColor& color, QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    const QString& label() const { return label_; }
    // Draws the label only from `pixelsPerMetre` on (at least kLabelZoom): the scene raises it
    // where labels of close codes would overlap.
    void setLabelZoom(double pixelsPerMetre);
    double labelZoom() const { return labelZoom_; }

    static constexpr double kBar = 0.30;       // metres: the face bar, wider than a printed code
    static constexpr double kArrow = 0.40;     // metres: the arrow along the face direction
    static constexpr double kLabelZoom = 25.0; // px per metre from which labels are drawn
  private:
    QColor color_;
    QString label_;
    double labelZoom_ = kLabelZoom;
};

// An observation point: a ring with a tick for the robot's heading there, and its name.
class ObservationPointItem : public QGraphicsItem {
  public:
    ObservationPointItem(const QString& name, const Pose2& pose, const QColor& color,
                         QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    const QString& name() const { return name_; }
    // Draws the name only from `pixelsPerMetre` on (at least kLabelZoom), as for codes, above
    // the ring or `below` it.
    void setLabelPlace(double pixelsPerMetre, bool below);
    double labelZoom() const { return labelZoom_; }
    bool labelBelow() const { return labelBelow_; }

    static constexpr double kRadius = 0.18;    // metres
    static constexpr double kLabelZoom = 12.0; // px per metre from which names are drawn
  private:
    QString name_;
    QColor color_;
    double labelZoom_ = kLabelZoom;
    bool labelBelow_ = false;
};

// An annotation: a small flag (drawn in pixels) with its text.
class AnnotationFlagItem : public QGraphicsItem {
  public:
    AnnotationFlagItem(const Annotation& annotation, QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    const QString& text() const { return text_; }

  private:
    QString text_;
};

// The frame of one global map in the scene: a tinted box around its content, shifted so that
// maps sit side by side, with its name ("map 1") at the top left. Children use map coordinates.
class GlobalMapFrameItem : public QGraphicsItem {
  public:
    GlobalMapFrameItem(const QRectF& content, const QColor& color, const QString& title,
                       QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    QRectF box_;
    QColor color_;
    QString title_;
};

// Builds the marker-map scene (paper §III-B) from plain data: every global map in its own
// colour, side by side (their frames are unrelated), with its codes, observation points, the
// links between points that see a common code and the annotations; then the planned path and
// the robot's pose. Each setter replaces only its own layer.
class MarkerMapScene : public QGraphicsScene {
    Q_OBJECT
  public:
    explicit MarkerMapScene(QObject* parent = nullptr);

    // Shows `maps` (not kept; null entries are skipped). Clears the path and the robot pose.
    void setMaps(const std::vector<const GlobalMap*>& maps);
    // Shows every global map of `map`, or nothing when null.
    void setMarkerMap(const MarkerMap* map);
    // The path in the frame of map `mapIndex`: dots for the points, a ring for the last one
    // (the destination). An empty path or a bad index clears it.
    void setPlannedPath(const std::vector<Eigen::Vector2d>& path, int mapIndex = 0);
    // The robot's pose in the frame of map `mapIndex`, or nothing to hide it.
    void setRobotPose(const std::optional<Pose2>& pose, int mapIndex = 0);

    int mapCount() const { return static_cast<int>(frames_.size()); }
    // The colour map `index` is drawn in.
    static QColor mapColor(int index);
    // Where map `index`'s origin lies in the scene (maps are shifted along x only).
    QPointF mapOffset(int index) const;
    // Returns the map a scene point falls on (inside its box, or the nearest box) and the
    // point in that map's frame; nothing when no map is shown.
    std::optional<std::pair<int, Eigen::Vector2d>> sceneToMap(const QPointF& scenePos) const;
    // Returns a point of map `mapIndex`'s frame in scene coordinates.
    QPointF mapToScene(int mapIndex, const Eigen::Vector2d& p) const;

    // The items of each layer, for tests and owners.
    const std::vector<CodeArrowItem*>& codeItems() const { return codes_; }
    const std::vector<ObservationPointItem*>& pointItems() const { return points_; }
    const std::vector<QGraphicsLineItem*>& linkItems() const { return links_; }
    const std::vector<AnnotationFlagItem*>& annotationItems() const { return annotations_; }
    const std::vector<QGraphicsItem*>& pathItems() const { return path_; }
    RobotPoseItem* robotItem() const { return robot_; }

    static constexpr double kGap = 4.0; // metres between the boxes of maps drawn side by side

  private:
    void clearPath();
    void updateSceneRect();

    std::vector<GlobalMapFrameItem*> frames_;
    std::vector<CodeArrowItem*> codes_;
    std::vector<ObservationPointItem*> points_;
    std::vector<QGraphicsLineItem*> links_;
    std::vector<AnnotationFlagItem*> annotations_;
    std::vector<QGraphicsItem*> path_;
    RobotPoseItem* robot_ = nullptr;
};

} // namespace waymark::widgets

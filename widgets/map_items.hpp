#pragma once

#include <QColor>
#include <QGraphicsItem>
#include <QGraphicsObject>
#include <QString>

namespace waymark::widgets {

// Colours shared by the map views.
namespace palette {
inline const QColor kLight{214, 160, 0};          // a light recorded once
inline const QColor kRepeatedLight{200, 40, 140}; // a light recorded several times
inline const QColor kRoute{30, 110, 220};
inline const QColor kJump{220, 60, 30};
inline const QColor kRobot{20, 150, 60};
inline const QColor kWarning{211, 47, 47}; // a route segment too long without a light
} // namespace palette

// Draws a light's label with its top-left near `at` (device pixels, untransformed painter):
// the id, and a crossing tag (" [C]") on its own line above it.
void drawLightLabel(QPainter* painter, const QPointF& at, const QString& label,
                    const QColor& color);

// A ceiling light: a small bar along its orientation, with an optional label kept upright.
class LightItem : public QGraphicsItem {
  public:
    LightItem(double x, double y, double theta, const QColor& color, const QString& label,
              QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr double kLength = 1.2;    // metres, the tube length of the sample worlds
    static constexpr double kLabelZoom = 4.0; // px per metre from which labels are drawn
    static constexpr double kMinZoom = 0.5;   // px per metre from which the tube is drawn
  private:
    QColor color_;
    QPointF half_; // half the bar, along the light's orientation
    QString label_;
};

// A route point on the user map: a fuzzy blob (paper §4.2: the user map gives no exact
// geometry, so the point is drawn as a soft disc) with its number.
class FuzzyWaypointItem : public QGraphicsItem {
  public:
    FuzzyWaypointItem(const QPointF& centre, int number, QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr double kRadius = 2.4; // metres
};

// A waypoint drawn exactly (local view, robot map): a dot with its number.
class WaypointDotItem : public QGraphicsItem {
  public:
    WaypointDotItem(const QPointF& centre, int number, QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
};

// A jump of the mission: from one record of a light to another (dashed link, ringed ends).
class JumpMarkerItem : public QGraphicsItem {
  public:
    JumpMarkerItem(const QPointF& from, const QPointF& to, QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    QPointF to_; // relative to pos()
};

// The robot: an oriented triangle. A ghost is drawn pale (the true pose in simulation).
class RobotPoseItem : public QGraphicsItem {
  public:
    explicit RobotPoseItem(bool ghost, QGraphicsItem* parent = nullptr);
    void setPose(double x, double y, double theta);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    bool ghost_;
};

// The local-view window drawn on the user map. Dragging it does not move the observation point
// by itself: on release it asks for the move (the owner applies it and then calls setFrame).
class LocalViewFrameItem : public QGraphicsObject {
    Q_OBJECT
  public:
    explicit LocalViewFrameItem(QGraphicsItem* parent = nullptr);
    void setFrame(const QPointF& centre, const QSizeF& halfSize);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  signals:
    void moveRequested(QPointF centre);

  protected:
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;

  private:
    QSizeF half_{10, 10};
};

} // namespace waymark::widgets

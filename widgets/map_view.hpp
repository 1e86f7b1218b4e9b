#pragma once

#include <QGraphicsView>
#include <QPointF>

namespace waymark::widgets {

// A map view in metres with the y axis up. It only zooms around the cursor (wheel) and pans
// (middle drag, or left drag on empty space); a left click that does not drag is reported as
// sceneClicked so that owners can turn it into a request. Items flagged movable or selectable
// receive the mouse themselves.
class MapView : public QGraphicsView {
    Q_OBJECT
  public:
    explicit MapView(QWidget* parent = nullptr);

    // Scales and scrolls so that every item of the scene is visible, with a small margin.
    void fitToContent();
    // The same content redrawn (a loop pair, a re-derived user map): fits again only while
    // the user has not zoomed or panned since the last fit; their view is kept otherwise.
    void refitUnlessZoomed();
    // Whether the view still follows its content (no zoom or pan since the last fit).
    bool followsContent() const { return autoFit_ || fitPending_; }
    // Returns the current zoom in pixels per metre.
    double pixelsPerMetre() const;

  signals:
    // A left click at `scenePos` (map coordinates) that did not pan.
    void sceneClicked(QPointF scenePos, Qt::KeyboardModifiers modifiers);
    // The mouse moved over the map (no button held) to `scenePos`: hover linking.
    void sceneHovered(QPointF scenePos);
    // The mouse left the view.
    void hoverLeft();
    // A pan by dragging ended; `sceneCentre` is the map point now at the viewport's centre.
    void panFinished(QPointF sceneCentre);

  protected:
    void wheelEvent(QWheelEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    bool fitPending_ = false;
    bool autoFit_ = false; // refit on resize until the user zooms or pans
    bool itemWantsMouse(const QPoint& viewPos) const;

    enum class Gesture { None, MaybeClick, Panning, ItemDrag };
    Gesture gesture_ = Gesture::None;
    QPoint pressPos_, lastPos_;
    Qt::MouseButton pressButton_ = Qt::NoButton;
};

} // namespace waymark::widgets

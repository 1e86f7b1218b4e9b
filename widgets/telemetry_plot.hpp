#pragma once

#include <QWidget>

#include <memory>
#include <optional>

namespace waymark::widgets {

// Returns the version of the plotting library (QCustomPlot), for About boxes.
QString plotLibraryVersion();

// Robot telemetry over time: pose error (when the true pose is known), landmark corrections and
// speed. Wraps the plotting library so that nothing else includes it.
class TelemetryPlot : public QWidget {
    Q_OBJECT
  public:
    explicit TelemetryPlot(QWidget* parent = nullptr);
    ~TelemetryPlot() override;

    // Appends one sample at robot time `t` (s). Samples older than the window are dropped.
    void addSample(double t, std::optional<double> poseErrorM, double corrections, double speed);
    void clear();
    // Returns the number of samples held (for tests).
    int sampleCount() const;
    // Seconds of history kept and shown.
    void setWindow(double seconds);

  private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace waymark::widgets

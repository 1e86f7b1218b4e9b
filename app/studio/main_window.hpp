#pragma once

#include <QMainWindow>

#include <string>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QLineEdit;
class QListWidget;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QTableView;

namespace waymark::widgets {
class LocalViewWidget;
class MapView;
class MissionStepsModel;
class RobotMapScene;
class RouteTableModel;
class TelemetryPlot;
class UserMapScene;
} // namespace waymark::widgets

namespace waymark::studio {

class CodePlacementWindow;
class DemoSession;
class DocumentViews;
class LiveLearning;
class ViewLinker;
class MarkerMapDock;
class ProjectDocument;
class RecentFiles;
class RobotConsole;
class RobotStatusBar;
class RobotLink;
class RobotMapDock;
class RouteDock;
class TopoMapDock;

// The studio window: the user map (central) with the local-view frame between the robot map
// (with the converted mission) and the local view, all three visible at once; below them the
// route table, the robot console, telemetry and the log. It wires views to the document; the views
// themselves only draw and request.
class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    ProjectDocument* document() const { return doc_; }
    RobotLink* link() const { return link_; }
    widgets::LocalViewWidget* localView() const { return localView_; }
    widgets::MapView* userMapView() const { return userView_; }
    widgets::UserMapScene* userMapScene() const { return userScene_; }
    class RobotsDock* robotsDock() const {
        return robots_;
    }
    MarkerMapDock* markerMapDock() const { return markerDock_; }
    TopoMapDock* topoMapDock() const { return topoDock_; }
    RobotMapDock* robotMapDock() const { return robotDock_; }
    LiveLearning* liveLearning() const { return live_; }
    ViewLinker* viewLinker() const { return linker_; }
    QTableView* routeTable() const;
    // Opens `path`; on failure shows the error (status bar and log) and returns false.
    bool openProject(const QString& path);
    bool saveProjectAs(const QString& path);
    // File → Export → GeoJSON: writes the user map and routes to `path`; errors are shown.
    bool exportGeoJson(const QString& path);
    // Runs the demo: simulated robot, learning tour, maps. `speed` is the simulation speed-up.
    // Starts the demo robot on `scenario` (a path; empty: the bundled tsukuba sample).
    void startDemo(double speed, const QString& scenario = QString());
    // The last error or notice shown in the status bar.
    QString lastMessage() const { return lastMessage_; }
    // Writes the window's geometry and dock layout to QSettings (restored at the next start).
    void saveLayout();
    // File → Plan code placement…: shows the placement window (one per studio), opening
    // `world` in it when given. Returns the window.
    CodePlacementWindow* showCodePlacement(const QString& world = QString());

  protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

  private:
    CodePlacementWindow* placement_ = nullptr;
    void buildActions();
    void buildDocks();
    // Puts every dock back where it starts: robot map left, local view right, the user map
    // between them, route / console and telemetry / log below (View → Reset layout).
    void applyDefaultLayout();
    void sizeDefaultLayout();
    // Fits the user, robot, marker and topological map views to their content.
    void fitAllViews();
    // The status line for the converted mission (counts and length, or why it is missing).
    void showMissionSummary();
    void updateTitle();
    void showMessage(const QString& text, bool error = false);
    void log(const QString& level, const QString& text);
    bool maybeSave();
    bool save();
    bool saveAs();

    ProjectDocument* doc_;
    RobotLink* link_;
    DemoSession* demo_ = nullptr;
    LiveLearning* live_ = nullptr;
    ViewLinker* linker_ = nullptr;
    widgets::UserMapScene* userScene_;
    widgets::MapView* userView_;
    widgets::LocalViewWidget* localView_;
    widgets::TelemetryPlot* plot_;
    RobotConsole* console_;
    MarkerMapDock* markerDock_;
    TopoMapDock* topoDock_;
    RobotMapDock* robotDock_;
    RouteDock* routeDock_;
    QDockWidget* localDock_;
    QDockWidget* consoleDock_;
    class RobotsDock* robots_;
    QDockWidget* robotsDock_;
    QDockWidget* plotDock_;
    QDockWidget* logDock_;
    QPlainTextEdit* log_;
    RobotStatusBar* robotStatus_ = nullptr;
    RecentFiles* recent_ = nullptr;
    DocumentViews* views_ = nullptr;
    QAction* followRobot_ = nullptr;
    QString lastMessage_;
    bool layoutRestored_ = false; // the saved layout was restored (its sizes too)
    bool shown_ = false;
};

} // namespace waymark::studio

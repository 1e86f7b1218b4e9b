#include "studio_app.hpp"

#include "demo_session.hpp"
#include "main_window.hpp"
#include "marker_map_dock.hpp"
#include "topo_map_dock.hpp"
#include "unix_signals.hpp"
#include "version_text.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

#include <cstdio>

namespace waymark::studio {

int runStudio(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Waymark"));
    QApplication::setApplicationName(QStringLiteral("waymark"));
    // The desktop entry (packaging/desktop) and its icon: window managers match them by name.
    QGuiApplication::setDesktopFileName(QStringLiteral("io.waymark.Studio"));
    QIcon icon(QStringLiteral(":/icons/io.waymark.Studio-256.png"));
    icon.addFile(QStringLiteral(":/icons/io.waymark.Studio-48.png"));
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("io.waymark.Studio"), icon));
    // --version prints "waymark 0.1.0 (git …)": the name comes from the application name.
    QApplication::setApplicationVersion(waymark::app::projectVersion() + " (git " +
                                        waymark::app::gitCommit() + ")");

    // The language comes before the parser so that --help is translated too.
    QString lang;
    const QStringList args = app.arguments();
    if (const qsizetype k = args.indexOf(QStringLiteral("--lang")); k >= 0 && k + 1 < args.size())
        lang = args[k + 1];
    const QLocale locale = lang.isEmpty() ? QLocale::system() : QLocale(lang);
    QLocale::setDefault(locale);
    auto* qtTr = new QTranslator(&app);
    if (qtTr->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                   QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QApplication::installTranslator(qtTr);
    auto* ours = new QTranslator(&app);
    // Installed: <prefix>/share/waymark/translations; in the build tree, next to the program.
    const QString bin = QCoreApplication::applicationDirPath();
    for (const QString& dir : {bin + "/../share/waymark/translations", bin})
        if (ours->load(locale, QStringLiteral("waymark"), QStringLiteral("_"), dir)) {
            QApplication::installTranslator(ours);
            break;
        }

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate(
        "main", "Waymark studio: map editor and mission console for landmark robots."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption demo(
        QStringLiteral("demo"),
        QApplication::translate("main", "Start a simulated robot, learn its map and connect."));
    const QCommandLineOption speed(
        QStringLiteral("speed"),
        QApplication::translate("main", "Simulation speed-up for --demo (default 10)."),
        QStringLiteral("X"), QStringLiteral("10"));
    const QCommandLineOption langOpt(
        QStringLiteral("lang"),
        QApplication::translate("main", "User interface language (fr, ja, en)."),
        QStringLiteral("xx"));
    const QCommandLineOption markerMap(
        QStringLiteral("marker-map"),
        QApplication::translate("main", "A marker map (waymark-marker-map JSON) to show."),
        QStringLiteral("FILE"));
    const QCommandLineOption topoMap(
        QStringLiteral("topo-map"),
        QApplication::translate("main", "A topological map (waymark-topo-map JSON) to show."),
        QStringLiteral("FILE"));
    const QCommandLineOption demoScenario(
        QStringLiteral("demo-scenario"),
        QApplication::translate("main", "Run --demo on this scenario (a file, or a sample's name "
                                        "such as topo-doors) instead of tsukuba."),
        QStringLiteral("SCENARIO"));
    const QCommandLineOption placeCodes(
        QStringLiteral("place-codes"),
        QApplication::translate("main", "Open the code placement window on this world file."),
        QStringLiteral("WORLD"));
    parser.addOptions({demo, demoScenario, speed, langOpt, markerMap, topoMap, placeCodes});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QApplication::translate("main", "A .waymark project to open."),
                                 QStringLiteral("[PROJECT.waymark]"));
    if (!parser.parse(args)) {
        std::fprintf(stderr, "waymark: %s\n", qPrintable(parser.errorText()));
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        // The man page is made from this text (tools/manpages), exit status included.
        std::fputs(qPrintable(parser.helpText() + "\n" +
                              QApplication::translate(
                                  "main", "Exit status: 0 the studio was closed, 2 bad usage or "
                                          "a file that cannot be opened.") +
                              "\n"),
                   stdout);
        return 0;
    }
    if (parser.isSet(QStringLiteral("version")))
        parser.showVersion();
    bool ok = false;
    const double speedUp = parser.value(speed).toDouble(&ok);
    if (!ok || speedUp <= 0 || speedUp > 1000) {
        std::fprintf(stderr, "waymark: --speed: expected a number in (0, 1000]\n");
        return 2;
    }
    if (parser.positionalArguments().size() > 1) {
        std::fprintf(stderr, "waymark: at most one project file\n");
        return 2;
    }

    MainWindow window;
    // SIGTERM, SIGINT, SIGHUP (a logout): leave the event loop, so that the window and its demo
    // robot are destroyed in order rather than the process vanishing with a child left behind.
    waymark::app::UnixSignals unixSignals;
    QObject::connect(&unixSignals, &waymark::app::UnixSignals::terminate, &app, [&window](int sig) {
        std::fprintf(stderr, "waymark: signal %d: quitting\n", sig);
        // The layout is kept as on a normal quit (the project's unsaved edits are not).
        window.saveLayout();
        // exit, not quit: quit closes the windows first, and an unsaved project would open a
        // dialog nobody answers (a logout).
        QCoreApplication::exit(0);
    });
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openProject(parser.positionalArguments().front());
    if (parser.isSet(markerMap))
        window.markerMapDock()->openMarkerMap(parser.value(markerMap));
    if (parser.isSet(topoMap))
        window.topoMapDock()->openTopoMap(parser.value(topoMap));
    if (parser.isSet(placeCodes))
        window.showCodePlacement(parser.value(placeCodes));
    QString scenario;
    if (parser.isSet(demoScenario)) {
        scenario = parser.value(demoScenario);
        if (!QFileInfo::exists(scenario)) // a sample's name
            scenario = DemoSession::resourceDir() + QStringLiteral("/scenarios/") + scenario +
                       QStringLiteral(".scenario.json");
        if (!QFileInfo::exists(scenario)) {
            std::fprintf(stderr, "waymark: --demo-scenario: no such file or sample: %s\n",
                         qPrintable(parser.value(demoScenario)));
            return 2;
        }
    }
    if (parser.isSet(demo) || parser.isSet(demoScenario))
        QTimer::singleShot(0, &window,
                           [&window, speedUp, scenario] { window.startDemo(speedUp, scenario); });
    return app.exec();
}

} // namespace waymark::studio

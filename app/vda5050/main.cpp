// waymark-vda5050: the VDA 5050 bridge between an MQTT broker and one waymarkd (docs/vda5050.md).
#include "bridge.hpp"
#include "bridge_options.hpp"
#include "unix_signals.hpp"
#include "version_text.hpp"

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("waymark-vda5050"));
    QCoreApplication::setApplicationVersion(waymark::app::projectVersion());
    QString error, output;
    auto options = waymark::vda5050::parseBridgeOptions(app.arguments(), error, output);
    if (!options) {
        if (!output.isEmpty()) {
            std::fputs(qPrintable(output), stdout);
            return 0;
        }
        std::fprintf(stderr, "waymark-vda5050: %s\n", qPrintable(error));
        return 2;
    }
    waymark::vda5050::Bridge bridge(std::move(*options));
    if (!bridge.start(error)) {
        std::fprintf(stderr, "waymark-vda5050: %s\n", qPrintable(error));
        return 1;
    }
    waymark::app::UnixSignals unixSignals;
    QObject::connect(&unixSignals, &waymark::app::UnixSignals::terminate, &app, [&](int) {
        bridge.stop(); // OFFLINE, then a clean disconnect: no last will
        app.quit();
    });
    return app.exec();
}

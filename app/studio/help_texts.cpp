#include "help_texts.hpp"

#include "telemetry_plot.hpp"

#include "markers/code_detector.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QKeySequence>
#include <QMap>
#include <QWidget>

#include <opencv2/core/utility.hpp>

namespace waymark::studio {

QString aboutText() {
    return QCoreApplication::translate(
               "waymark::studio::Help",
               "<h3>Waymark studio %1</h3>"
               "<p>Teach indoor robots their routes: the robot map beside "
               "the corrected user map, routes, missions, the robot live.</p>"
               "<table><tr><td>Qt</td><td>%2</td></tr>"
               "<tr><td>OpenCV</td><td>%3</td></tr>"
               "<tr><td>libdmtx</td><td>%4</td></tr>"
               "<tr><td>QCustomPlot</td><td>%5</td></tr></table>")
        .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion()),
             QString::fromStdString(cv::getVersionString()),
             QString::fromStdString(dmtxLibraryVersion()), widgets::plotLibraryVersion());
}

QString shortcutsText(const QWidget* window) {
    QMap<QString, QString> rows; // action text (no '&') -> shortcut
    for (const QAction* a : window->findChildren<QAction*>()) {
        if (a->shortcut().isEmpty())
            continue;
        QString name = a->text();
        name.remove(QLatin1Char('&'));
        rows.insert(name, a->shortcut().toString(QKeySequence::NativeText));
    }
    QString html = QStringLiteral("<table cellpadding=\"3\">");
    for (auto it = rows.cbegin(); it != rows.cend(); ++it)
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(it.value().toHtmlEscaped(), it.key().toHtmlEscaped());
    return html + QStringLiteral("</table>");
}

} // namespace waymark::studio

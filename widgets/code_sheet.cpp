#include "code_sheet.hpp"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageLayout>
#include <QPagedPaintDevice>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace waymark::widgets {

namespace {

// Printers cannot print to the paper's edge (typically 3-6 mm); 8 mm clears them all while
// still fitting two 8 cm codes across A4 and Letter.
constexpr double kMarginMm = 8.0;
constexpr double kFooterFontMm = 3.0;
constexpr double kFooterBandMm = 6.0;
// Below this a laser printer's dot gain and a camera's blur eat the modules.
constexpr double kMinModuleMm = 0.25;
// Past this many module runs the outline union costs more than it is worth (large symbols).
constexpr int kMaxRunsForOutline = 1500;

// Label text height: readable from arm's length on an 8 cm code, never tiny on small ones.
double labelFontMm(double side_mm) {
    return std::clamp(side_mm * 0.08, 3.0, 8.0);
}

double labelBandMm(double side_mm) {
    return labelFontMm(side_mm) * 1.7;
}

QSizeF cellSizeMm(double side_mm, int modules) {
    const double quiet = side_mm / modules;
    return {side_mm + 2 * quiet, side_mm + 2 * quiet + labelBandMm(side_mm)};
}

QSizeF paperMm(SheetPaper paper) {
    return sheetPageSize(paper).size(QPageSize::Millimeter);
}

// The area cells may use: inside the margins, above the footer.
QSizeF gridAreaMm(SheetPaper paper) {
    const QSizeF p = paperMm(paper);
    return {p.width() - 2 * kMarginMm, p.height() - 2 * kMarginMm - kFooterBandMm};
}

bool fits(double side_mm, int modules, SheetPaper paper) {
    const QSizeF cell = cellSizeMm(side_mm, modules);
    const QSizeF area = gridAreaMm(paper);
    return cell.width() <= area.width() + 1e-9 && cell.height() <= area.height() + 1e-9;
}

// "8.0" or "8.25": one decimal unless the side needs more.
QString formatCm(double side_m) {
    const double cm = side_m * 100.0;
    const bool one = std::abs(cm * 10.0 - std::round(cm * 10.0)) < 1e-6;
    return QLocale().toString(cm, 'f', one ? 1 : 2);
}

std::string cmText(double side_m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", side_m * 100.0);
    return buf;
}

// Pixel edge k of a run of `n` equal steps from `start`: rounding the edges (not the widths)
// makes neighbouring modules share an edge, so there is neither a gap nor an overlap.
int edge(double start, double step, int k) {
    return static_cast<int>(std::lround(start + step * k));
}

void paintSymbol(QPainter& painter, const CodeModules& m, const QRectF& px) {
    const double step_x = px.width() / m.cols;
    const double step_y = px.height() / m.rows;
    std::vector<QRect> runs;
    for (int r = 0; r < m.rows; ++r) {
        const int y0 = edge(px.top(), step_y, r), y1 = edge(px.top(), step_y, r + 1);
        for (int c = 0; c < m.cols;) {
            if (!m.isDark(r, c)) {
                ++c;
                continue;
            }
            int end = c;
            while (end < m.cols && m.isDark(r, end))
                ++end;
            const int x0 = edge(px.left(), step_x, c), x1 = edge(px.left(), step_x, end);
            runs.emplace_back(x0, y0, x1 - x0, y1 - y0);
            c = end;
        }
    }
    // One outline per dark area: PDF viewers antialias each filled shape on its own, which
    // shows hairline seams between separately filled rows.
    if (static_cast<int>(runs.size()) <= kMaxRunsForOutline) {
        QPainterPath dark;
        for (const QRect& run : runs) {
            QPainterPath p;
            p.addRect(QRectF(run));
            dark = dark.united(p);
        }
        painter.fillPath(dark, Qt::black);
    } else {
        for (const QRect& run : runs)
            painter.fillRect(run, Qt::black);
    }
}

} // namespace

QRectF CodeSheetLayout::cellRect(int index) const {
    const int slot = index % per_page;
    const int row = slot / columns, col = slot % columns;
    return {grid_origin_mm.x() + col * cell_mm.width(), grid_origin_mm.y() + row * cell_mm.height(),
            cell_mm.width(), cell_mm.height()};
}

QRectF CodeSheetLayout::symbolRect(int index) const {
    const QRectF cell = cellRect(index);
    return {cell.left() + quiet_mm, cell.top() + quiet_mm, side_mm, side_mm};
}

QRectF CodeSheetLayout::labelRect(int index) const {
    const QRectF cell = cellRect(index);
    const double top = cell.top() + 2 * quiet_mm + side_mm;
    return {cell.left(), top, cell.width(), cell.bottom() - top};
}

QRectF CodeSheetLayout::footerRect() const {
    return {margin_mm, paper_mm.height() - margin_mm - kFooterBandMm,
            paper_mm.width() - 2 * margin_mm, kFooterBandMm};
}

QPageSize sheetPageSize(SheetPaper paper) {
    return QPageSize(paper == SheetPaper::Letter ? QPageSize::Letter : QPageSize::A4);
}

QString sheetPaperName(SheetPaper paper) {
    return paper == SheetPaper::Letter ? QStringLiteral("Letter") : QStringLiteral("A4");
}

double maxCodeSide(SheetPaper paper, int modules) {
    double lo = 0.0, hi = paperMm(paper).width();
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid, modules, paper) ? lo : hi) = mid;
    }
    return lo / 1000.0;
}

const std::vector<int>& squareSymbolSizes() {
    static const std::vector<int> sizes{10, 12, 14, 16, 18, 20, 22, 24, 26,  32,  36,  40,
                                        44, 48, 52, 64, 72, 80, 88, 96, 104, 120, 132, 144};
    return sizes;
}

CodeSheet makeCodeSheet(const CodeSheetRequest& request) {
    const auto& sizes = squareSymbolSizes();
    if (request.symbol_size != 0 &&
        std::find(sizes.begin(), sizes.end(), request.symbol_size) == sizes.end())
        throw CodeSheetError(CodeSheetError::Field::Symbol,
                             "no square DataMatrix symbol has " +
                                 std::to_string(request.symbol_size) +
                                 " modules per side (10, 12, 14, ... 144; 0 picks the smallest "
                                 "that fits each label)");
    if (request.labels.empty())
        throw CodeSheetError(CodeSheetError::Field::Labels, "no labels to print");
    if (!(request.side_m > 0.0) || !std::isfinite(request.side_m))
        throw CodeSheetError(CodeSheetError::Field::Side,
                             "the code side must be a positive length in metres, got " +
                                 std::to_string(request.side_m));
    CodeSheet sheet;
    sheet.labels = request.labels;
    for (const std::string& label : request.labels) {
        try {
            sheet.symbols.push_back(encodeDataMatrix(label, request.symbol_size));
        } catch (const std::invalid_argument& e) {
            if (request.symbol_size == 0 || label.empty())
                throw CodeSheetError(CodeSheetError::Field::Labels, e.what());
            const std::string n = std::to_string(request.symbol_size);
            throw CodeSheetError(
                CodeSheetError::Field::Labels,
                "label \"" + label + "\" does not fit a " + n + "x" + n + " DataMatrix symbol" +
                    (request.symbol_size == 10
                         ? std::string(" (it holds 3 characters, a pair of digits counting as one)")
                         : std::string()) +
                    ": use shorter labels, or a larger symbol size (0 picks the smallest that "
                    "fits)");
        }
    }
    int min_modules = sheet.symbols.front().cols, max_modules = min_modules;
    for (const CodeModules& m : sheet.symbols) {
        min_modules = std::min(min_modules, m.cols);
        max_modules = std::max(max_modules, m.cols);
    }
    const double side_mm = request.side_m * 1000.0;
    if (side_mm / max_modules < kMinModuleMm)
        throw CodeSheetError(CodeSheetError::Field::Side,
                             "a " + cmText(request.side_m) + " cm code of " +
                                 std::to_string(max_modules) + " modules has modules of " +
                                 std::to_string(side_mm / max_modules).substr(0, 4) +
                                 " mm, too small to print and read; the side must be at least " +
                                 cmText(kMinModuleMm * max_modules / 1000.0) + " cm");
    if (!fits(side_mm, min_modules, request.paper)) {
        const double max_m = std::floor(maxCodeSide(request.paper, min_modules) * 1000.0) / 1000.0;
        throw CodeSheetError(CodeSheetError::Field::Side,
                             "a " + cmText(request.side_m) +
                                 " cm code, with its quiet zone and label, does not fit on " +
                                 (request.paper == SheetPaper::A4 ? "an A4" : "a Letter") +
                                 " page: at most " + cmText(max_m) + " cm");
    }

    CodeSheetLayout& l = sheet.layout;
    l.paper = request.paper;
    l.paper_mm = paperMm(request.paper);
    l.margin_mm = kMarginMm;
    l.side_mm = side_mm;
    l.quiet_mm = side_mm / min_modules;
    l.label_font_mm = labelFontMm(side_mm);
    l.footer_font_mm = kFooterFontMm;
    l.cell_mm = cellSizeMm(side_mm, min_modules);
    const QSizeF area = gridAreaMm(request.paper);
    l.columns = static_cast<int>(std::floor(area.width() / l.cell_mm.width() + 1e-9));
    l.rows = static_cast<int>(std::floor(area.height() / l.cell_mm.height() + 1e-9));
    l.per_page = l.columns * l.rows;
    l.count = static_cast<int>(sheet.labels.size());
    l.pages = (l.count + l.per_page - 1) / l.per_page;
    // Centred across the page, from the top margin down, so every page has the same grid.
    l.grid_origin_mm = {(l.paper_mm.width() - l.columns * l.cell_mm.width()) / 2.0, kMarginMm};
    return sheet;
}

QString codeSheetFooter(const CodeSheet& sheet, int page) {
    return QCoreApplication::translate("CodeSheet", "Waymark codes — page %1/%2 — side %3 cm")
        .arg(page + 1)
        .arg(sheet.layout.pages)
        .arg(formatCm(sheet.layout.side_mm / 1000.0));
}

void paintCodeSheetPage(QPainter& painter, const CodeSheet& sheet, int page, double dots_per_mm_x,
                        double dots_per_mm_y, QPointF paper_origin_px) {
    const CodeSheetLayout& l = sheet.layout;
    auto toPx = [&](const QRectF& mm) {
        return QRectF(paper_origin_px.x() + mm.left() * dots_per_mm_x,
                      paper_origin_px.y() + mm.top() * dots_per_mm_y, mm.width() * dots_per_mm_x,
                      mm.height() * dots_per_mm_y);
    };
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);

    const int first = page * l.per_page;
    const int last = std::min(l.count, first + l.per_page);
    // Cut guides: thin grey crosses where cell corners meet, not a closed frame. A frame around
    // every cell would join into one grid whose outline encloses all the codes, and the
    // detector, which looks for the outer contours of code-like blobs, would then miss them on a
    // sheet photographed or hung uncut.
    QPen guide(QColor(150, 150, 150));
    guide.setWidthF(0.15 * dots_per_mm_x);
    guide.setCapStyle(Qt::FlatCap);
    painter.setPen(guide);
    const double arm_mm = std::min(4.0, 0.2 * std::min(l.cell_mm.width(), l.cell_mm.height()));
    std::set<std::pair<int, int>> corners; // (column, row) of grid corners, each drawn once
    for (int i = first; i < last; ++i) {
        const int slot = i % l.per_page;
        for (int dr = 0; dr <= 1; ++dr)
            for (int dc = 0; dc <= 1; ++dc)
                corners.insert({slot % l.columns + dc, slot / l.columns + dr});
    }
    for (const auto& [col, row] : corners) {
        const double x = l.grid_origin_mm.x() + col * l.cell_mm.width();
        const double y = l.grid_origin_mm.y() + row * l.cell_mm.height();
        const QRectF h = toPx(QRectF(x - arm_mm, y, 2 * arm_mm, 0));
        const QRectF v = toPx(QRectF(x, y - arm_mm, 0, 2 * arm_mm));
        painter.drawLine(h.topLeft(), h.topRight());
        painter.drawLine(v.topLeft(), v.bottomLeft());
    }

    for (int i = first; i < last; ++i)
        paintSymbol(painter, sheet.symbols[static_cast<size_t>(i)], toPx(l.symbolRect(i)));

    painter.setRenderHint(QPainter::TextAntialiasing, true);
    painter.setPen(Qt::black);
    for (int i = first; i < last; ++i) {
        const QRectF band = toPx(l.labelRect(i));
        const QString text = QString::fromLatin1(sheet.labels[static_cast<size_t>(i)].c_str());
        QFont font;
        font.setStyleHint(QFont::SansSerif);
        font.setBold(true);
        font.setPixelSize(std::max(1, int(std::lround(l.label_font_mm * dots_per_mm_y))));
        // A long label on a small code shrinks rather than spills into the next cell.
        const double width = QFontMetricsF(font, painter.device()).horizontalAdvance(text);
        if (width > band.width() * 0.92)
            font.setPixelSize(std::max(1, int(font.pixelSize() * band.width() * 0.92 / width)));
        painter.setFont(font);
        painter.drawText(band, Qt::AlignHCenter | Qt::AlignTop, text);
    }

    QFont small;
    small.setStyleHint(QFont::SansSerif);
    small.setPixelSize(std::max(1, int(std::lround(l.footer_font_mm * dots_per_mm_y))));
    painter.setFont(small);
    painter.setPen(QColor(90, 90, 90));
    painter.drawText(toPx(l.footerRect()), Qt::AlignHCenter | Qt::AlignBottom,
                     codeSheetFooter(sheet, page));
    painter.restore();
}

bool printCodeSheet(const CodeSheet& sheet, QPagedPaintDevice& device, QString* error) {
    device.setPageSize(sheetPageSize(sheet.layout.paper));
    device.setPageOrientation(QPageLayout::Portrait);
    QPainter painter;
    if (!painter.begin(&device)) {
        if (error)
            *error = QCoreApplication::translate("CodeSheet", "cannot paint on the output device");
        return false;
    }
    // The painter's origin is the paintable area's corner (the paper's corner in full-page
    // mode): shift by it so that the layout's paper millimetres land where they belong.
    const QPageLayout layout = device.pageLayout();
    const QPointF paint_origin_mm = layout.paintRect(QPageLayout::Millimeter).topLeft();
    const double dpm_x = device.logicalDpiX() / 25.4;
    const double dpm_y = device.logicalDpiY() / 25.4;
    const QPointF origin_px(-paint_origin_mm.x() * dpm_x, -paint_origin_mm.y() * dpm_y);
    for (int page = 0; page < sheet.layout.pages; ++page) {
        if (page > 0 && !device.newPage()) {
            if (error)
                *error = QCoreApplication::translate("CodeSheet",
                                                     "the output device refused a new page");
            return false;
        }
        paintCodeSheetPage(painter, sheet, page, dpm_x, dpm_y, origin_px);
    }
    painter.end();
    return true;
}

} // namespace waymark::widgets

// Printable code sheets: the layout, a page rendered at a known resolution read back by
// Waymark's own detector (every label, the symbol side in pixels), the PDF's page count, and
// the studio's Print codes dialog opened from the File menu.
#include "test_support.hpp"

#include "code_sheet.hpp"
#include "main_window.hpp"
#include "markers/code_detector.hpp"
#include "markers/code_labels.hpp"
#include "print_codes_dialog.hpp"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <set>

using namespace waymark;
using namespace waymark::widgets;

namespace {

// Page `page` of `sheet` as an 8-bit grey image of `dpi` dots per inch.
QImage renderPage(const CodeSheet& sheet, int page, double dpi) {
    const double dpm = dpi / 25.4;
    QImage image(int(std::lround(sheet.layout.paper_mm.width() * dpm)),
                 int(std::lround(sheet.layout.paper_mm.height() * dpm)), QImage::Format_Grayscale8);
    image.setDotsPerMeterX(int(std::lround(dpi / 0.0254)));
    image.setDotsPerMeterY(int(std::lround(dpi / 0.0254)));
    image.fill(Qt::white);
    QPainter painter(&image);
    paintCodeSheetPage(painter, sheet, page, dpm, dpm);
    return image;
}

// The detector on a grey image, with work enough for a page of many codes (the cut guides join
// them into one blob: the whole-image pass reads them, one libdmtx region each).
CodeDetectionResult detect(const cv::Mat& gray) {
    CodeDetectorParams params;
    params.max_candidates = 200;
    params.fallback_max_regions = 0; // every region
    params.fallback_max_steps = 5'000'000;
    return detectCodes(gray, params);
}

cv::Mat asMat(const QImage& image) {
    return cv::Mat(image.height(), image.width(), CV_8UC1, const_cast<uchar*>(image.bits()),
                   size_t(image.bytesPerLine()));
}

// Checks that every side of `code` is `side_px` long, within 2 px.
void checkSide(const DetectedCode& code, double side_px) {
    for (size_t k = 0; k < 4; ++k) {
        const double side = (code.corners[k] - code.corners[(k + 1) % 4]).norm();
        QVERIFY2(std::abs(side - side_px) <= 2.0,
                 qPrintable(QStringLiteral("%1: side %2 px, expected %3 px")
                                .arg(QString::fromStdString(code.label))
                                .arg(side)
                                .arg(side_px)));
    }
}

// Renders `page` at `dpi`, cuts every cell out of it as a user would, and checks that the
// detector reads the cell's label, with the symbol side the layout promises.
void checkCellsReadBack(const CodeSheet& sheet, int page, double dpi) {
    const QImage image = renderPage(sheet, page, dpi);
    const cv::Mat gray = asMat(image);
    const double dpm = dpi / 25.4, side_px = sheet.layout.side_mm * dpm;
    const int first = page * sheet.layout.per_page;
    const int last = std::min(sheet.layout.count, first + sheet.layout.per_page);
    for (int i = first; i < last; ++i) {
        const QRectF mm = sheet.layout.cellRect(i);
        const cv::Rect cell(int(std::ceil(mm.left() * dpm)), int(std::ceil(mm.top() * dpm)),
                            int(std::floor(mm.width() * dpm)) - 1,
                            int(std::floor(mm.height() * dpm)) - 1);
        const CodeDetectionResult result = detect(gray(cell).clone());
        const QString label = QString::fromStdString(sheet.labels[size_t(i)]);
        QVERIFY2(
            result.codes.size() == 1,
            qPrintable(QStringLiteral("cell %1: %2 codes").arg(label).arg(result.codes.size())));
        QCOMPARE(QString::fromStdString(result.codes[0].label), label);
        checkSide(result.codes[0], side_px);
        if (QTest::currentTestFailed())
            return;
    }
}

// Runs the detector on the whole of `page` at `dpi` and checks that it reads exactly that
// page's labels, each with the promised side.
void checkPageReadsBack(const CodeSheet& sheet, int page, double dpi) {
    const QImage image = renderPage(sheet, page, dpi);
    const CodeDetectionResult result = detect(asMat(image));
    const int first = page * sheet.layout.per_page;
    const int last = std::min(sheet.layout.count, first + sheet.layout.per_page);
    const std::set<std::string> expected(sheet.labels.begin() + first, sheet.labels.begin() + last);
    std::set<std::string> found;
    for (const DetectedCode& code : result.codes) {
        found.insert(code.label);
        checkSide(code, sheet.layout.side_mm * dpi / 25.4);
        if (QTest::currentTestFailed())
            return;
    }
    QVERIFY2(found == expected,
             qPrintable(QStringLiteral("decoded %1 of %2 codes (%3 candidates, %4 regions)")
                            .arg(found.size())
                            .arg(expected.size())
                            .arg(result.candidates_tried)
                            .arg(result.regions_tried)));
}

} // namespace

class CodeSheetTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        test_support::isolateSettings();
        QLocale::setDefault(QLocale::c()); // the footer's number format is the locale's
    }
    void layoutOfFortyCodesOnA4();
    void refusesWhatCannotBePrinted();
    void cellsOfLargeCodesReadBack();
    void cellsOfSmallCodesReadBack();
    void wholePageReadsBack();
    void modulesFillExactPixels();
    void pdfHasOnePagePerLayoutPage();
    void printCodesDialogValidates();
};

void CodeSheetTest::layoutOfFortyCodesOnA4() {
    const CodeSheet sheet = makeCodeSheet({parseCodeLabels("A01-A40"), 0.08, 10, SheetPaper::A4});
    const CodeSheetLayout& l = sheet.layout;
    QCOMPARE(l.columns, 2);
    QCOMPARE(l.rows, 2);
    QCOMPARE(l.pages, 10);
    QCOMPARE(l.symbolRect(0).width(), 80.0);
    QVERIFY(l.quiet_mm >= 8.0 - 1e-9); // one module of 8 mm
    for (int i = 0; i < l.per_page; ++i) {
        const QRectF cell = l.cellRect(i);
        QVERIFY(cell.left() >= l.margin_mm && cell.right() <= l.paper_mm.width() - l.margin_mm);
        QVERIFY(cell.bottom() <= l.footerRect().top() + 1e-9);
        QVERIFY(cell.contains(l.symbolRect(i)) && cell.contains(l.labelRect(i)));
    }
    QCOMPARE(codeSheetFooter(sheet, 2), QStringLiteral("Waymark codes — page 3/10 — side 8.0 cm"));

    const CodeSheet letter =
        makeCodeSheet({parseCodeLabels("A01-A40"), 0.08, 10, SheetPaper::Letter});
    QCOMPARE(letter.layout.pages, 10);
    QCOMPARE(letter.layout.paper_mm.width(), 215.9);
}

void CodeSheetTest::refusesWhatCannotBePrinted() {
    auto errorOf = [](CodeSheetRequest r) -> QString {
        try {
            makeCodeSheet(r);
        } catch (const CodeSheetError& e) {
            return QString::fromStdString(e.what());
        }
        return {};
    };
    QVERIFY(errorOf({{"A01"}, 0.30, 10, SheetPaper::A4}).contains("does not fit on an A4 page"));
    QVERIFY(errorOf({{"A01"}, 0.0, 10, SheetPaper::A4}).contains("positive"));
    QVERIFY(errorOf({{"A01"}, 0.001, 10, SheetPaper::A4}).contains("too small"));
    QVERIFY(errorOf({{"A01", "ABCDEF"}, 0.08, 10, SheetPaper::A4})
                .contains("label \"ABCDEF\" does not fit a 10x10 DataMatrix symbol"));
    QVERIFY(errorOf({{"A01"}, 0.08, 11, SheetPaper::A4}).contains("no square DataMatrix symbol"));
    QVERIFY(errorOf({{}, 0.08, 10, SheetPaper::A4}).contains("no labels"));
    // The largest side the paper takes is accepted, a little more is not.
    const double max_side = maxCodeSide(SheetPaper::A4);
    QVERIFY(errorOf({{"A01"}, max_side - 1e-6, 10, SheetPaper::A4}).isEmpty());
    QVERIFY(!errorOf({{"A01"}, max_side + 1e-4, 10, SheetPaper::A4}).isEmpty());
    // Automatic symbols take longer labels.
    QVERIFY(errorOf({{"ABCDEF"}, 0.08, 0, SheetPaper::A4}).isEmpty());
}

void CodeSheetTest::cellsOfLargeCodesReadBack() {
    const CodeSheet sheet = makeCodeSheet({parseCodeLabels("A01-A40"), 0.08, 10, SheetPaper::A4});
    checkCellsReadBack(sheet, 0, 150.0);
    if (QTest::currentTestFailed())
        return;
    checkCellsReadBack(sheet, 9, 150.0);
}

void CodeSheetTest::cellsOfSmallCodesReadBack() {
    const CodeSheet sheet =
        makeCodeSheet({parseCodeLabels("A01,A05,B10-B40"), 0.03, 10, SheetPaper::Letter});
    QCOMPARE(sheet.layout.per_page, 30);
    checkCellsReadBack(sheet, 0, 200.0);
}

// The whole page in one image, as a camera sees a sheet hung uncut: at camera-like module sizes
// (6-7 px). The detector's candidate stage is tuned for such frames; on clean renders with
// large modules it can take a sparse symbol's finder L alone for too empty a blob.
void CodeSheetTest::wholePageReadsBack() {
    const CodeSheet large = makeCodeSheet({parseCodeLabels("A01-A40"), 0.08, 10, SheetPaper::A4});
    checkPageReadsBack(large, 0, 20.0);
    if (QTest::currentTestFailed())
        return;
    const CodeSheet small = makeCodeSheet({parseCodeLabels("A01-A40"), 0.03, 10, SheetPaper::A4});
    checkPageReadsBack(small, 0, 40.0);
}

void CodeSheetTest::modulesFillExactPixels() {
    // At 254 dpi an 8 cm symbol of 10 modules is 800 px: 80 px per module, on pixel edges.
    const CodeSheet sheet = makeCodeSheet({{"A01"}, 0.08, 10, SheetPaper::A4});
    const QImage image = renderPage(sheet, 0, 254.0);
    const QRectF mm = sheet.layout.symbolRect(0);
    const int x0 = int(std::lround(mm.left() * 10.0)), y0 = int(std::lround(mm.top() * 10.0));
    const CodeModules& m = sheet.symbols[0];
    for (int r = 0; r < m.rows; ++r)
        for (int c = 0; c < m.cols; ++c)
            for (const auto& [dy, dx] : {std::pair{0, 0}, {79, 0}, {0, 79}, {79, 79}, {40, 40}}) {
                const int v = qGray(image.pixel(x0 + c * 80 + dx, y0 + r * 80 + dy));
                QCOMPARE(v, m.isDark(r, c) ? 0 : 255);
            }
    // The label is written under it (a font was found, even headless).
    const QRectF band = sheet.layout.labelRect(0);
    int ink = 0;
    for (int y = int(band.top() * 10.0); y < int(band.bottom() * 10.0); ++y)
        for (int x = int(band.left() * 10.0); x < int(band.right() * 10.0); ++x)
            ink += qGray(image.pixel(x, y)) < 128;
    QVERIFY2(ink > 500, qPrintable(QStringLiteral("%1 dark pixels in the label band").arg(ink)));
    // The quiet zone around it is white.
    for (int k = 0; k < 800; k += 7) {
        QCOMPARE(qGray(image.pixel(x0 - 40, y0 + k)), 255);
        QCOMPARE(qGray(image.pixel(x0 + 840, y0 + k)), 255);
        QCOMPARE(qGray(image.pixel(x0 + k, y0 - 40)), 255);
    }
}

void CodeSheetTest::pdfHasOnePagePerLayoutPage() {
    QTemporaryDir dir;
    const CodeSheet sheet = makeCodeSheet({parseCodeLabels("A01-A09"), 0.08, 10, SheetPaper::A4});
    QCOMPARE(sheet.layout.pages, 3);
    const QString path = dir.filePath(QStringLiteral("codes.pdf"));
    {
        QPdfWriter pdf(path);
        pdf.setResolution(600);
        QString error;
        QVERIFY2(printCodeSheet(sheet, pdf, &error), qPrintable(error));
    }
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    // Page objects, not the /Pages tree node.
    const QRegularExpression page(QStringLiteral("/Type\\s*/Page(?![a-zA-Z])"));
    int pages = 0;
    for (auto it = page.globalMatch(QString::fromLatin1(bytes)); it.hasNext(); it.next())
        ++pages;
    QCOMPARE(pages, 3);
}

void CodeSheetTest::printCodesDialogValidates() {
    studio::MainWindow window;
    window.show();
    QAction* action = window.findChild<QAction*>(QStringLiteral("printCodesAction"));
    QVERIFY(action);
    QMenu* file = nullptr;
    for (QMenu* menu : window.menuBar()->findChildren<QMenu*>())
        if (menu->title() == QStringLiteral("&File"))
            file = menu;
    QVERIFY(file && file->actions().contains(action));

    bool checked = false;
    QTimer::singleShot(0, this, [&] {
        auto* dialog = qobject_cast<studio::PrintCodesDialog*>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        auto finish = qScopeGuard([&] { dialog->reject(); });
        // The defaults: the paper's forty 8 cm codes on A4.
        QCOMPARE(dialog->labelsEdit()->text(), QStringLiteral("A01-A40"));
        QCOMPARE(dialog->sideSpin()->value(), 8.0);
        QVERIFY(dialog->sheet().has_value());
        QCOMPARE(dialog->sheet()->layout.pages, 10);
        QVERIFY(dialog->printButton()->isEnabled());

        dialog->labelsEdit()->setText(QStringLiteral("A40-A01"));
        QVERIFY(!dialog->sheet());
        QVERIFY(dialog->problem().contains(QStringLiteral("range runs backwards")));
        QVERIFY(!dialog->printButton()->isEnabled());
        QVERIFY(!dialog->previewButton()->isEnabled());

        dialog->labelsEdit()->setText(QStringLiteral("ABCD"));
        QVERIFY(dialog->problem().contains(QStringLiteral("does not fit a 10 × 10 code")));
        dialog->symbolCombo()->setCurrentIndex(1); // automatic
        QVERIFY(dialog->sheet().has_value());

        // The side cannot exceed what the paper takes.
        dialog->labelsEdit()->setText(QStringLiteral("A01,A05,B10-B12"));
        dialog->sideSpin()->setValue(100.0);
        QVERIFY(dialog->sideSpin()->value() < 20.0);
        QVERIFY(dialog->sheet().has_value());
        QCOMPARE(dialog->sheet()->labels.size(), size_t(5));
        dialog->paperCombo()->setCurrentIndex(1);
        QCOMPARE(dialog->sheet()->layout.paper, SheetPaper::Letter);
        checked = true;
    });
    action->trigger();
    QVERIFY(checked);
}

QTEST_MAIN(CodeSheetTest)
#include "code_sheet_test.moc"

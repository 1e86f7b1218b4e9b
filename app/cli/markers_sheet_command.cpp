// `waymark-cli markers sheet`: a printable PDF of DataMatrix codes at an exact size.
#include "cli_app.hpp"
#include "cli_args.hpp"

#include "code_sheet_pdf.hpp"
#include "markers/code_labels.hpp"

#include <QGuiApplication>
#include <QPdfWriter>
#include <QSaveFile>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

namespace waymark::cli {

namespace {
constexpr const char* kSheetUsage =
    R"(usage: waymark-cli markers sheet --labels LIST -o FILE.pdf [--size M] [--paper a4|letter]
                                  [--symbol N]

Writes a printable PDF of DataMatrix codes to stick on walls: as many codes per page as fit,
each with its label printed under it and thin grey crosses at the cell corners to cut along
(cutting there leaves the light quiet zone of one module around the symbol), and a footer "Waymark codes — page i/n —
side 8.0 cm" on every page. Print at 100 % ("actual size", not "fit to page") so that the
printed side is exact; measure one code to check.

options:
  --labels LIST   the labels: comma-separated labels and ranges, e.g. A01-A40 or
                  A01,A05,B10-B12 (a range keeps the start's zero padding; each label once)
  --size M        side of the printed symbol itself in metres, quiet zone excluded
                  (default 0.08, the paper's 8 cm codes); world files' "size" is this side
  --paper P       a4 (default) or letter
  --symbol N      modules per side: 10 (default, the paper's 10x10 codes, which hold 3
                  characters, a pair of digits counting as one), another square size (12, 14,
                  ... 144), or 0 for the smallest symbol that holds each label
  -o FILE         the PDF to write (written whole or not at all)

Exit status: 0 written, 1 the file could not be written, 2 bad labels or options (a label that
does not fit the symbol, a size that is not positive or does not fit the paper).
)";

int parseSymbol(const std::string& text) {
    try {
        size_t used = 0;
        const int v = std::stoi(text, &used);
        if (used == text.size() && v >= 0)
            return v;
    } catch (const std::exception&) {
    }
    throw UsageError("--symbol needs a number of modules per side (10, 12, ... 144) or 0, got '" +
                     text + "'");
}

// QPdfWriter needs fonts, hence a QGuiApplication. A PDF needs no screen: the offscreen
// platform is used unless the caller chose one, so that a stale or missing DISPLAY (CI, ssh)
// neither aborts nor slows the command.
std::unique_ptr<QGuiApplication> guiApplication() {
    if (QCoreApplication::instance())
        return nullptr;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "waymark-cli";
    static char* argv[] = {name, nullptr};
    return std::make_unique<QGuiApplication>(argc, argv);
}
} // namespace

void writeCodeSheetPdf(const widgets::CodeSheet& sheet, const std::string& output,
                       const std::string& creator) {
    const auto app = guiApplication();
    const QString path = QString::fromStdString(output);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw std::runtime_error("cannot write " + output + ": " +
                                 file.errorString().toStdString());
    {
        QPdfWriter pdf(&file);
        // 1200 dpi: module edges land within 0.02 mm of where they belong.
        pdf.setResolution(1200);
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
        pdf.setTitle(QStringLiteral("Waymark codes"));
        pdf.setCreator(QString::fromStdString(creator));
        QString error;
        if (!widgets::printCodeSheet(sheet, pdf, &error)) {
            file.cancelWriting();
            throw std::runtime_error("cannot write " + output + ": " + error.toStdString());
        }
    }
    if (!file.commit())
        throw std::runtime_error("cannot write " + output + ": " +
                                 file.errorString().toStdString());
}

int markersSheetCommand(const std::vector<std::string>& words, Io io) {
    const Args args =
        parseArgs(words, {"--labels", "--size", "--paper", "--symbol", "-o", "--output"});
    if (args.help) {
        io.out << kSheetUsage;
        return kExitOk;
    }
    if (!args.positional.empty())
        throw UsageError("unexpected argument '" + args.positional[0] + "'");
    const std::string labels_text = args.require("--labels");
    const auto output = args.get("-o") ? args.get("-o") : args.get("--output");
    if (!output || output->empty())
        throw UsageError("missing option -o FILE.pdf");

    widgets::CodeSheetRequest request;
    try {
        request.labels = parseCodeLabels(labels_text);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--labels: ") + e.what());
    }
    if (const auto size = args.get("--size"))
        request.side_m = parsePositiveLength("--size", *size, " (0.08 for 8 cm)");
    if (const auto paper = args.get("--paper")) {
        if (*paper == "a4" || *paper == "A4")
            request.paper = widgets::SheetPaper::A4;
        else if (*paper == "letter" || *paper == "Letter")
            request.paper = widgets::SheetPaper::Letter;
        else
            throw UsageError("--paper is a4 or letter, got '" + *paper + "'");
    }
    if (const auto symbol = args.get("--symbol"))
        request.symbol_size = parseSymbol(*symbol);

    widgets::CodeSheet sheet;
    try {
        sheet = widgets::makeCodeSheet(request);
    } catch (const widgets::CodeSheetError& e) {
        using Field = widgets::CodeSheetError::Field;
        const std::string option = e.field == Field::Labels ? "--labels"
                                   : e.field == Field::Side
                                       ? "--size " + args.get("--size").value_or("0.08")
                                       : "--symbol";
        throw UsageError(option + ": " + e.what());
    }

    writeCodeSheetPdf(sheet, *output, "waymark-cli markers sheet");
    io.err << "wrote " << *output << ": " << sheet.labels.size() << " codes on "
           << sheet.layout.pages << (sheet.layout.pages == 1 ? " page" : " pages") << " ("
           << sheet.layout.columns << "x" << sheet.layout.rows << " per "
           << widgets::sheetPaperName(sheet.layout.paper).toStdString() << " page), side "
           << std::fixed << std::setprecision(1) << sheet.layout.side_mm / 10.0 << " cm\n";
    return kExitOk;
}

} // namespace waymark::cli

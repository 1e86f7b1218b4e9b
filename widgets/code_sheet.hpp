#pragma once

#include "markers/code_encoder.hpp"

#include <QPageSize>
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include <stdexcept>
#include <string>
#include <vector>

class QPainter;
class QPagedPaintDevice;

namespace waymark::widgets {

// The papers a code sheet is laid out for (portrait).
enum class SheetPaper { A4, Letter };

// What to print: the labels, the printed side of each symbol and the paper.
struct CodeSheetRequest {
    std::vector<std::string> labels;
    double side_m =
        0.08; // side of the symbol itself (finder pattern included), quiet zone excluded
    int symbol_size = 10; // modules per side; 0: the smallest square symbol holding each label
    SheetPaper paper = SheetPaper::A4;
};

// Where everything goes on a page, in millimetres from the paper's top-left corner. Codes fill
// a grid of touching cells, row by row, page after page; crosses at the cell corners guide the
// cuts.
struct CodeSheetLayout {
    SheetPaper paper = SheetPaper::A4;
    QSizeF paper_mm;
    double margin_mm = 0;
    double side_mm = 0;       // the symbol
    double quiet_mm = 0;      // light border around the symbol, >= 1 module of every code
    double label_font_mm = 0; // pixel size of the label under each symbol
    double footer_font_mm = 0;
    QSizeF cell_mm;         // symbol + quiet zone on every side + label band
    QPointF grid_origin_mm; // top-left of the first cell of a page
    int columns = 0, rows = 0, per_page = 0, pages = 0, count = 0;

    // Returns the page (0-based) code `index` is printed on.
    int pageOf(int index) const { return index / per_page; }
    // Returns the cell of code `index` on its page (cut along its edges).
    QRectF cellRect(int index) const;
    // Returns the rectangle of the symbol of code `index` on its page (exactly side_mm square).
    QRectF symbolRect(int index) const;
    // Returns the band under the symbol of code `index` where its label is written.
    QRectF labelRect(int index) const;
    // Returns the band at the bottom of every page holding the footer line.
    QRectF footerRect() const;
};

// A request checked, encoded and laid out: ready to paint.
struct CodeSheet {
    std::vector<std::string> labels;
    std::vector<CodeModules> symbols; // one per label
    CodeSheetLayout layout;
};

// Returns the paper's size (portrait).
QPageSize sheetPageSize(SheetPaper paper);
// Returns the paper's short name as printed in messages ("A4", "Letter").
QString sheetPaperName(SheetPaper paper);

// Returns the largest symbol side, in metres, whose cell still fits `paper` for symbols of
// `modules` modules per side (the quiet zone is one module).
double maxCodeSide(SheetPaper paper, int modules = 10);

// Why a request was refused: the message, and which part of the request is at fault (so that
// a command line can name the option and a dialog the field).
struct CodeSheetError : std::invalid_argument {
    enum class Field { Labels, Side, Symbol };
    Field field;
    CodeSheetError(Field f, const std::string& what) : std::invalid_argument(what), field(f) {}
};

// Returns the modules per side of DataMatrix's square symbols (10, 12, ..., 144).
const std::vector<int>& squareSymbolSizes();

// Encodes every label and lays the sheet out. Throws CodeSheetError with a precise message when
// there is no label, the symbol size is not a square DataMatrix size, the side is not positive,
// too small to print or too large for the paper, or a label does not fit the symbol size.
CodeSheet makeCodeSheet(const CodeSheetRequest& request);

// Returns the translated footer line of `page` (0-based), e.g.
// "Waymark codes — page 1/10 — side 8.0 cm".
QString codeSheetFooter(const CodeSheet& sheet, int page);

// Paints page `page` (0-based) with `painter`, whose coordinates are device pixels of
// `dots_per_mm_x` x `dots_per_mm_y` pixels per millimetre, the paper's top-left corner at
// `paper_origin_px`. Modules are filled without antialiasing on pixel edges, so a symbol is
// exactly as many pixels wide as its side at that resolution (to the nearest pixel).
void paintCodeSheetPage(QPainter& painter, const CodeSheet& sheet, int page, double dots_per_mm_x,
                        double dots_per_mm_y, QPointF paper_origin_px = {});

// Prints every page onto `device` (a QPdfWriter, a QPrinter): sets its paper to the sheet's,
// portrait, and paints at the device's own resolution so printed sizes are exact. Returns false
// with a message in `error` when the device cannot be painted on.
bool printCodeSheet(const CodeSheet& sheet, QPagedPaintDevice& device, QString* error = nullptr);

} // namespace waymark::widgets

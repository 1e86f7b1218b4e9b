#include "print_codes_dialog.hpp"

#include "markers/code_encoder.hpp"
#include "markers/code_labels.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPrintDialog>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <cmath>

namespace waymark::studio {

namespace {
const char* kLabelsKey = "printCodes/labels";
const char* kSideKey = "printCodes/sideCm";
const char* kPaperKey = "printCodes/paper";
const char* kSymbolKey = "printCodes/symbol";

// A printer at its own high resolution, margins ignored: the renderer places everything from
// the paper's corner.
void preparePrinter(QPrinter& printer, const widgets::CodeSheet& sheet) {
    printer.setFullPage(true);
    printer.setPageSize(widgets::sheetPageSize(sheet.layout.paper));
    printer.setPageOrientation(QPageLayout::Portrait);
    printer.setDocName(QStringLiteral("Waymark codes"));
}
} // namespace

PrintCodesDialog::PrintCodesDialog(QWidget* parent) : QDialog(parent) {
    setObjectName(QStringLiteral("printCodesDialog"));
    setWindowTitle(tr("Print codes"));
    const QSettings settings;

    labels_ = new QLineEdit(settings.value(kLabelsKey, QStringLiteral("A01-A40")).toString());
    labels_->setPlaceholderText(tr("A01-A40 or A01,A05,B10-B12"));
    labels_->setToolTip(tr("Labels separated by commas; a range such as A01-A40 keeps the zero "
                           "padding. Each label once."));

    side_ = new QDoubleSpinBox;
    side_->setDecimals(1);
    side_->setSingleStep(0.5);
    side_->setMinimum(1.0);
    side_->setSuffix(tr(" cm"));
    side_->setToolTip(tr("Side of the printed symbol itself, without its white border (the "
                         "“size” of the codes in a world file)."));

    symbol_ = new QComboBox;
    symbol_->addItem(tr("10 × 10 (up to 3 characters)"), 10);
    symbol_->addItem(tr("Automatic (smallest that fits each label)"), 0);
    symbol_->setCurrentIndex(settings.value(kSymbolKey, 10).toInt() == 0 ? 1 : 0);

    paper_ = new QComboBox;
    paper_->addItem(tr("A4"), int(widgets::SheetPaper::A4));
    paper_->addItem(tr("Letter"), int(widgets::SheetPaper::Letter));
    paper_->setCurrentIndex(settings.value(kPaperKey).toString() == QLatin1String("letter") ? 1
                                                                                            : 0);

    auto* form = new QFormLayout;
    form->addRow(tr("&Labels:"), labels_);
    form->addRow(tr("&Side:"), side_);
    form->addRow(tr("S&ymbol:"), symbol_);
    form->addRow(tr("P&aper:"), paper_);

    status_ = new QLabel;
    status_->setObjectName(QStringLiteral("printCodesStatus"));
    status_->setWordWrap(true);
    auto* hint = new QLabel(tr("Print at actual size (100 %), not “fit to page”, so that the "
                               "codes have exactly this side."));
    hint->setWordWrap(true);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
    previewButton_ = buttons->addButton(tr("Pre&view…"), QDialogButtonBox::ActionRole);
    printButton_ = buttons->addButton(tr("&Print…"), QDialogButtonBox::AcceptRole);
    printButton_->setDefault(true);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(previewButton_, &QPushButton::clicked, this, &PrintCodesDialog::preview);
    connect(printButton_, &QPushButton::clicked, this, &PrintCodesDialog::print);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(status_);
    layout->addWidget(hint);
    layout->addWidget(buttons);

    // The largest side depends on the paper, so the spin box's range follows it; the value is
    // set after the range so that a remembered side is not clamped against the default range.
    auto updateRange = [this] {
        const auto paper = widgets::SheetPaper(paper_->currentData().toInt());
        side_->setMaximum(std::floor(widgets::maxCodeSide(paper, 10) * 1000.0) / 10.0);
    };
    updateRange();
    side_->setValue(settings.value(kSideKey, 8.0).toDouble());

    connect(labels_, &QLineEdit::textChanged, this, &PrintCodesDialog::revalidate);
    connect(side_, &QDoubleSpinBox::valueChanged, this, &PrintCodesDialog::revalidate);
    connect(symbol_, &QComboBox::currentIndexChanged, this, &PrintCodesDialog::revalidate);
    connect(paper_, &QComboBox::currentIndexChanged, this, [this, updateRange] {
        updateRange();
        revalidate();
    });
    revalidate();
}

widgets::CodeSheetRequest PrintCodesDialog::request() const {
    widgets::CodeSheetRequest r;
    r.side_m = side_->value() / 100.0;
    r.symbol_size = symbol_->currentData().toInt();
    r.paper = widgets::SheetPaper(paper_->currentData().toInt());
    return r;
}

std::optional<widgets::CodeSheet> PrintCodesDialog::sheet() const {
    return sheet_;
}

void PrintCodesDialog::revalidate() {
    sheet_.reset();
    problem_.clear();
    widgets::CodeSheetRequest r = request();
    try {
        r.labels = parseCodeLabels(labels_->text().toStdString());
    } catch (const std::invalid_argument& e) {
        // The parser's detail names the faulty item; it comes from core, in English.
        problem_ = tr("Labels: %1").arg(QString::fromStdString(e.what()));
    }
    if (problem_.isEmpty() && r.symbol_size != 0) {
        for (const std::string& label : r.labels) {
            try {
                encodeDataMatrix(label, r.symbol_size);
            } catch (const std::invalid_argument&) {
                problem_ = tr("Label %1 does not fit a 10 × 10 code. Use shorter labels (3 "
                              "characters, a pair of digits counting as one) or the automatic "
                              "symbol size.")
                               .arg(QString::fromStdString(label));
                break;
            }
        }
    }
    if (problem_.isEmpty()) {
        try {
            sheet_ = widgets::makeCodeSheet(r);
        } catch (const std::invalid_argument& e) {
            problem_ = QString::fromStdString(e.what());
        }
    }
    if (sheet_) {
        const auto& l = sheet_->layout;
        status_->setText(
            tr("Codes: %1 — per page: %2 — pages: %3").arg(l.count).arg(l.per_page).arg(l.pages));
        status_->setStyleSheet({});
    } else {
        status_->setText(problem_);
        status_->setStyleSheet(QStringLiteral("color: #b00020;"));
    }
    previewButton_->setEnabled(sheet_.has_value());
    printButton_->setEnabled(sheet_.has_value());
}

void PrintCodesDialog::remember() const {
    QSettings settings;
    settings.setValue(kLabelsKey, labels_->text());
    settings.setValue(kSideKey, side_->value());
    settings.setValue(kSymbolKey, symbol_->currentData().toInt());
    settings.setValue(kPaperKey, paper_->currentIndex() == 1 ? QStringLiteral("letter")
                                                             : QStringLiteral("a4"));
}

void PrintCodesDialog::preview() {
    if (!sheet_)
        return;
    remember();
    const widgets::CodeSheet sheet = *sheet_;
    QPrinter printer(QPrinter::HighResolution);
    preparePrinter(printer, sheet);
    QPrintPreviewDialog dialog(&printer, this);
    dialog.setWindowTitle(tr("Print codes"));
    connect(&dialog, &QPrintPreviewDialog::paintRequested, this,
            [&sheet](QPrinter* p) { widgets::printCodeSheet(sheet, *p); });
    dialog.exec();
}

void PrintCodesDialog::print() {
    if (!sheet_)
        return;
    remember();
    QPrinter printer(QPrinter::HighResolution);
    preparePrinter(printer, *sheet_);
    QPrintDialog dialog(&printer, this);
    dialog.setWindowTitle(tr("Print codes"));
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString error;
    if (!widgets::printCodeSheet(*sheet_, printer, &error)) {
        QMessageBox::warning(this, tr("Print codes"), tr("Printing failed: %1").arg(error));
        return;
    }
    accept();
}

} // namespace waymark::studio

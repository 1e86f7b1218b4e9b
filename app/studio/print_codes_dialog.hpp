#pragma once

#include "code_sheet.hpp"

#include <QDialog>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace waymark::studio {

// File → Print codes: the labels, the printed side and the paper of a code sheet, checked as
// they are typed, then a print preview or the print dialog. The sheet itself is drawn by
// widgets::printCodeSheet, the same renderer as `waymark-cli markers sheet`.
class PrintCodesDialog : public QDialog {
    Q_OBJECT
  public:
    explicit PrintCodesDialog(QWidget* parent = nullptr);

    // Returns the sheet the fields describe, or nothing when a field is wrong (see problem()).
    std::optional<widgets::CodeSheet> sheet() const;
    // Returns what is wrong with the fields (translated), or an empty string.
    QString problem() const { return problem_; }

    QLineEdit* labelsEdit() const { return labels_; }
    QDoubleSpinBox* sideSpin() const { return side_; }
    QComboBox* symbolCombo() const { return symbol_; }
    QComboBox* paperCombo() const { return paper_; }
    QPushButton* previewButton() const { return previewButton_; }
    QPushButton* printButton() const { return printButton_; }
    // The line under the fields: the page count, or the problem.
    QLabel* statusLabel() const { return status_; }

  private:
    void revalidate();
    void preview();
    void print();
    void remember() const;
    widgets::CodeSheetRequest request() const;

    QLineEdit* labels_;
    QDoubleSpinBox* side_;
    QComboBox* symbol_;
    QComboBox* paper_;
    QLabel* status_;
    QPushButton* previewButton_;
    QPushButton* printButton_;
    std::optional<widgets::CodeSheet> sheet_;
    QString problem_;
};

} // namespace waymark::studio

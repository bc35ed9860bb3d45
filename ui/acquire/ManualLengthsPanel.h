#pragma once

#include "ui/acquire/MachineRunSetup.h"

#include <QLocale>
#include <QString>
#include <QWidget>

#include <expected>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;

namespace hc::ui {

/// A cell of pasted or typed text that was refused: its row and column (1-based, in the pasted
/// block) and why.
struct CellProblem {
    int row = 0, column = 0;
    QString message;
};

/// Lengths pasted from a spreadsheet: one row per pose, cells separated by tabs or semicolons;
/// either the length alone or the pose number then the length. Numbers in the C locale or in
/// `locale` (a German decimal comma). Each row gives (pose index 0-based, length mm).
std::expected<std::vector<std::pair<int, double>>, CellProblem> parsePastedLengths(const QString& text, const QLocale& locale, int poses,
                                                                                  int firstPose, double nominalMm, double rangeMm);

/// One length cell as typed: a number in the C locale or `locale`, within `rangeMm` of the
/// nominal bar length; or why not.
std::expected<double, QString> parseLengthCell(const QString& text, const QLocale& locale, double nominalMm, double rangeMm);

/// For shops without logging: the plan's poses in a table whose lengths the operator types or
/// pastes from a spreadsheet, each cell checked, the bad one highlighted and named.
class ManualLengthsPanel final : public QWidget {
    Q_OBJECT
public:
    explicit ManualLengthsPanel(QWidget* parent = nullptr);

    void setSetup(const MachineRunSetup& setup);
    /// Paste `text` at the current row (the first one when none is current); refused whole
    /// when a cell is bad. True when taken.
    bool paste(const QString& text);
    /// The session of the plan's poses with the lengths entered, or why not.
    std::expected<MeasuredSession, QString> session() const;
    QTableWidget* table() const { return m_table; }
    QString messageText() const;
    /// The ball-bar's measuring range about its calibrated length (QC10/QC20: ±1 mm).
    static constexpr double kRangeMm = 1.0;

signals:
    void accepted(const hc::ui::MeasuredSession& measured);

private:
    void fill();
    void check(int row);
    void message(const QString& text, bool error);

    MachineRunSetup m_setup;
    QTableWidget* m_table;
    QLabel* m_message;
    QPushButton *m_paste, *m_accept;
    bool m_filling = false;
};

} // namespace hc::ui

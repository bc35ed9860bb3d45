#pragma once

#include "solver/Tolerances.h"
#include "ui/CircularFiguresModel.h"

#include <QAbstractTableModel>
#include <QColor>
#include <QList>
#include <QStringList>

namespace hc::ui {

/// "pass", "FAIL", "unknown" (translated); empty for no verdict.
QString verdictStateText(solver::VerdictState state);
/// The background of a verdict cell (the text says the same: never colour only).
QColor verdictColour(solver::VerdictState state);
/// A judged figure as the window names it: "G", "Backlash of θ4", "Servo lag of d2", …
QString verdictFigureName(const std::string& figure);
/// The unit of a judged figure's value, limit and margin: µm, arcsec (backlash of an angle), ms.
QString verdictUnit(const std::string& figure);
/// One figure's verdict as a cell reads: "pass, margin 1.20 µm", "FAIL, 0.40 µm over",
/// "unknown: no reversal of θ4".
QString figureVerdictText(const solver::FigureVerdict& verdict);
/// A test's overall verdict: "pass (closest margin 0.20 µm)", "FAIL (2 of 5 figures)", "unknown (…)".
QString testVerdictText(const solver::TestVerdict& verdict);

/// The verdict table of the report viewer (issue 11, "Tolerances"): the first row is the test's
/// overall verdict, then one row per figure that has a limit, one column per test. Each cell
/// reads pass / FAIL / unknown with its margin, coloured as well; its tooltip gives value and
/// limit, or why the figure is unknown. No limit set: no rows (the viewer hides the table).
class VerdictModel final : public QAbstractTableModel {
    Q_OBJECT
public:
    explicit VerdictModel(QObject* parent = nullptr);

    void setEntries(const QList<CircularReportEntry>& entries);
    /// Whether any test has a verdict (some limit is set).
    bool hasVerdicts() const { return !m_figures.isEmpty(); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    QString rowName(int row) const;
    QString cellText(int row, int column) const;
    solver::VerdictState cellState(int row, int column) const;

private:
    const solver::FigureVerdict* figureAt(int row, int column) const;

    QList<CircularReportEntry> m_entries;
    QList<std::string> m_figures; ///< the judged figures over all tests, in their order
};

} // namespace hc::ui

#pragma once

#include "ui/CircularFiguresModel.h"

#include <QAbstractTableModel>
#include <QList>
#include <QStringList>

namespace hc::ui {

/// The diagnostics table of the report viewer (diagnostics.md): one row per plane figure and
/// per figure of the five machine axes, one column per test. A value reads "2.98 ± 0.03 µm"; a
/// figure the test cannot see reads "—" and its tooltip says why.
class DiagnosticsModel final : public QAbstractTableModel {
    Q_OBJECT
public:
    enum PlaneRow {
        RadiusDeviation, CentreOffsetX, CentreOffsetY, Squareness, ScaleMismatch, BacklashX, BacklashY, ServoMismatch,
        ResidualS, ResidualD, PlaneRowCount
    };
    /// The figures of each axis, after the plane rows: backlash, lag, cyclic (d axes only).
    enum AxisFigure { Backlash, Lag, Cyclic, AxisFigureCount };

    explicit DiagnosticsModel(QObject* parent = nullptr);

    void setEntries(const QList<CircularReportEntry>& entries);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The text of one cell (also used by the PDF report) and, for a null figure, why.
    QString cellText(int row, int column) const;
    QString cellReason(int row, int column) const;
    QString rowName(int row) const;
    /// Why the cells that read "—" are empty, one line per reason: "rows: reason" (with the
    /// tests named when the reason does not hold for all of them). For the PDF reports.
    QStringList missingNotes() const;

    /// Compact (the viewer's side table, 1024 px wide): short row names, values without their
    /// unit where every test has the same (named in the row unless it is µm), the full name in
    /// the row's tooltip.
    void setCompact(bool compact);
    /// The row name as the compact table shows it, and the unit every value of the row shares
    /// (empty when the tests' units differ or nothing is shown).
    QString shortRowName(int row) const;
    QString commonUnit(int row) const;

private:
    QString name(int row, bool compact) const;
    /// The figure of `row` in `column`, or nullptr when the row has none there.
    const solver::DiagnosticFigure* figureAt(int row, int column, QString* unit) const;

    QString valueText(int row, int column, bool withUnit) const;
    static bool isCyclicRow(int row);

    QList<CircularReportEntry> m_entries;
    bool m_compact = false;
    /// Axis names of the rows: those of the first diagnosed test ("d1 / theta1" when the modes differ).
    std::array<QString, 5> m_axisNames;
};

} // namespace hc::ui

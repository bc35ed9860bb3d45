#pragma once

#include "ui/CircularFiguresModel.h"

#include <QAbstractTableModel>
#include <QList>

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

private:
    /// The figure of `row` in `column`, or nullptr when the row has none there.
    const solver::DiagnosticFigure* figureAt(int row, int column, QString* unit) const;

    QList<CircularReportEntry> m_entries;
    /// Axis names of the rows: those of the first diagnosed test ("d1 / theta1" when the modes differ).
    std::array<QString, 5> m_axisNames;
};

} // namespace hc::ui

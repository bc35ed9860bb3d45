#pragma once

#include "solver/CircularAnalysis.h"
#include "solver/Diagnostics.h"
#include "solver/Tolerances.h"
#include "storage/Records.h"

#include <QAbstractTableModel>
#include <QList>

#include <optional>

namespace hc::ui {

/// A circular test as the report viewer shows it: the stored record, its ISO 230-4 analysis and
/// its diagnostics.
struct CircularReportEntry {
    storage::CircularTestRecord record;
    solver::CircularAnalysis analysis;
    std::optional<solver::TraceDiagnostics> diagnostics; ///< diagnostics.md; absent when the trace cannot be diagnosed
    QString diagnosticsError;                            ///< why not
    /// Against the machine profile's tolerances (solver::judge); overall None without limits.
    solver::TestVerdict verdict;
};

/// The figures table of the report viewer: one row per ISO 230-4 figure or test condition, one
/// column per test (before, after, …). Every value carries its unit.
class CircularFiguresModel final : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Row {
        FMax, FMin, GCcw, GCw, GBidirectional, MinimumZoneG, Hysteresis, CentreOffsetX, CentreOffsetY,
        Radius, Plane, Centre, Feed, Samples, Mode, Date, Instrument, Temperature, RowCount
    };

    explicit CircularFiguresModel(QObject* parent = nullptr);

    void setEntries(const QList<CircularReportEntry>& entries);
    const QList<CircularReportEntry>& entries() const { return m_entries; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The text of one cell (also used by the PDF report).
    QString cellText(int row, int column) const;
    static QString rowName(int row);

private:
    QList<CircularReportEntry> m_entries;
};

/// "3.21 µm" with two decimals (the figures' resolution on a QC10).
QString micrometres(double um);

} // namespace hc::ui

#pragma once

#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QHash>
#include <QWidget>

#include <expected>

class QAction;
class QTextBrowser;

namespace hc::storage {
class Database;
}

namespace hc::ui {

class RecordBrowser;
struct CompensationSource;

using CalibrationTableModel = RecordTableModel<storage::CalibrationRecord>;

/// The stored calibrations: their table and, beside it, the selected one's ranks, residuals and
/// the 47 estimates with their standard deviations.
class CalibrationsPage final : public QWidget {
    Q_OBJECT
public:
    explicit CalibrationsPage(QWidget* parent = nullptr);

    /// The database the page reads (not owned; null: none open).
    void setDatabase(storage::Database* database) { m_db = database; }
    /// Where workers open their own connection (the comparison); empty: none.
    void setDatabaseLocation(const QString& location) { m_location = location; }
    std::expected<void, QString> reload();

    CalibrationTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    QTextBrowser* detail() const { return m_detail; }
    /// "Compensate a program…" for the selected calibration (toolbar and the table's context menu).
    QAction* compensateAction() const { return m_compensate; }

    /// The model of a listed calibration: its profile's geometry and the estimates, and the
    /// prototype's true errors when its session was simulated.
    std::expected<CompensationSource, QString> compensationSource(int row) const;
    /// Open the compensation dialog for the selected calibration.
    void compensateSelected();
    /// "Compare with…": what the selected calibration and another one predict (ComparisonDialog).
    QAction* compareAction() const { return m_compare; }
    /// Compare the selected calibration with `otherId` (0: ask which).
    void compareSelected(qint64 otherId = 0);
    /// The machine profile of a listed calibration's session (the table's Machine column).
    QString machineOf(const storage::CalibrationRecord& calibration) const { return m_machineOfSession.value(calibration.sessionId); }

    /// One sentence on a calibration: its session, ranks of the two stages and residuals.
    static QString summary(const storage::CalibrationRecord& calibration);

private:
    void showDetail(int row);

    storage::Database* m_db = nullptr;
    CalibrationTableModel* m_model = nullptr;
    QTextBrowser* m_detail = nullptr;
    RecordBrowser* m_browser = nullptr;
    QAction* m_compensate = nullptr;
    QAction* m_compare = nullptr;
    QString m_location;
    QHash<qint64, QString> m_machineOfSession;
};

} // namespace hc::ui

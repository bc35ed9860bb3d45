#pragma once

#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QHash>
#include <QWidget>

#include <expected>
#include <functional>
#include <optional>

class QAction;
class QTextBrowser;
class QToolBar;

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

    /// The database the page reads (not owned; null: none open) and where it is, for the jobs
    /// that read it on their own connection (the PDF report).
    void setDatabase(storage::Database* database, const QString& location = {})
    {
        m_db = database;
        m_location = location;
    }
    /// Where workers open their own connection (the comparison, the report); empty: none.
    void setDatabaseLocation(const QString& location) { m_location = location; }
    std::expected<void, QString> reload();

    CalibrationTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    QTextBrowser* detail() const { return m_detail; }
    /// "Compensate a program…" for the selected calibration (toolbar and the table's context menu).
    QAction* compensateAction() const { return m_compensate; }
    /// "Export PDF report…" for the selected calibration (toolbar, context menu, File menu).
    QAction* reportAction() const { return m_report; }
    /// "Open in wizard…": continue the selected calibration in the guided calibration at its next
    /// step (toolbar, context menu, and what a double-click on a calibration does: openRequested).
    QAction* openAction() const { return m_open; }
    /// The steps of a stored calibration (toolbar, context menu): write its parameter file,
    /// verify it with a stored trace, reject it.
    QAction* exportParametersAction() const { return m_exportParameters; }
    QAction* verifyAction() const { return m_verify; }
    QAction* rejectAction() const { return m_reject; }
    /// The action of the listed calibration's next step on this page (storage::nextStep), null
    /// when none is left.
    QAction* nextStepAction(int row) const;

    /// What the actions do once the user has answered (tests call these directly). Each stores
    /// the calibration's new state, reloads the list and keeps the calibration selected.
    std::expected<void, QString> exportParameters(int row, const QString& path);
    std::expected<void, QString> verifyWith(int row, qint64 testId);
    std::expected<void, QString> reject(int row, const QString& reason);
    /// The stored tests that can verify the listed calibration: of its machine, not verifying
    /// another calibration; newest first.
    std::expected<QList<storage::CircularTestRecord>, QString> verificationCandidates(int row) const;
    /// The listed calibration's row by id, −1 when not listed.
    int rowOf(qint64 calibrationId) const;
    /// Replace the questions the actions ask (tests): a file to write, a test among the
    /// candidates (its id), a reason. std::nullopt = the user cancelled.
    void setPrompts(std::function<std::optional<QString>(const QString& suggested)> parameterPath,
                    std::function<std::optional<qint64>(const QList<storage::CircularTestRecord>& candidates)> test,
                    std::function<std::optional<QString>()> reason);

    /// The state as the list shows it (translated).
    static QString stateText(storage::CalibrationState state);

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

    /// Ask where, then write the complete PDF report of the selected calibration.
    void exportReportSelected();
    /// Write the report of calibration `id` to `path`: the records are read by a job (the window
    /// stays responsive), the pages drawn when they are in. The outcome goes to statusMessage and
    /// reportFinished.
    void exportReport(qint64 id, const QString& path);

    /// One sentence on a calibration: its session, ranks of the two stages and residuals.
    static QString summary(const storage::CalibrationRecord& calibration);

signals:
    void statusMessage(const QString& text);
    /// A report export ended: `error` is empty when the file was written.
    void reportFinished(const QString& path, const QString& error);
    /// A calibration's state changed (other pages show it: the circular tests, the sessions).
    void calibrationChanged(qint64 calibrationId);
    /// Open in wizard (or a double-click): the main window opens the wizard at its next step, or
    /// says why not (a rejected calibration).
    void openRequested(qint64 calibrationId);

private:
    /// The listed calibration at `row` (a database open, the row listed), or "no calibration is
    /// selected".
    std::expected<storage::CalibrationRecord, QString> recordAt(int row) const;
    /// The selected calibration, as recordAt().
    std::expected<storage::CalibrationRecord, QString> selectedRecord() const { return recordAt(selectedRow()); }
    int selectedRow() const;
    /// One action on the selected calibration: `act` asks what it needs and does it (std::nullopt:
    /// the user cancelled, nothing to say); a failure is shown once, under `title`, as
    /// "`failure`: why".
    using Outcome = std::optional<std::expected<void, QString>>;
    void guarded(const QString& title, const QString& failure, const std::function<Outcome(int row)>& act);
    void showDetail(int row);
    /// The actions of a stored calibration's steps, added to `tools` and the table's context menu
    /// in one place (other pages' work adds its own beside them).
    void addCalibrationActions(QToolBar* tools);
    void updateActions();
    void exportSelected();
    void verifySelected();
    void rejectSelected();
    void openSelected();
    /// After a state change: reload, select `calibrationId` again, tell the others.
    std::expected<void, QString> changed(qint64 calibrationId, const QString& message);

    storage::Database* m_db = nullptr;
    CalibrationTableModel* m_model = nullptr;
    QTextBrowser* m_detail = nullptr;
    RecordBrowser* m_browser = nullptr;
    QAction* m_compensate = nullptr;
    QAction* m_report = nullptr;
    QAction* m_compare = nullptr;
    QString m_location;
    QObject* m_reportJob = nullptr; ///< the running report job, if any
    QHash<qint64, QString> m_machineOfSession;
    QAction* m_open = nullptr;
    QAction* m_exportParameters = nullptr;
    QAction* m_verify = nullptr;
    QAction* m_reject = nullptr;
    std::function<std::optional<QString>(const QString&)> m_askPath;
    std::function<std::optional<qint64>(const QList<storage::CircularTestRecord>&)> m_askTest;
    std::function<std::optional<QString>()> m_askReason;
};

} // namespace hc::ui

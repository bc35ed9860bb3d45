#pragma once

#include "storage/Records.h"
#include "ui/RecordTableModel.h"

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

    /// The database the page reads (not owned; null: none open).
    void setDatabase(storage::Database* database) { m_db = database; }
    std::expected<void, QString> reload();

    CalibrationTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    QTextBrowser* detail() const { return m_detail; }
    /// "Compensate a program…" for the selected calibration (toolbar and the table's context menu).
    QAction* compensateAction() const { return m_compensate; }
    /// The steps of a stored calibration (toolbar, context menu; double-click runs the next one):
    /// write its parameter file, verify it with a stored trace, reject it.
    QAction* exportParametersAction() const { return m_exportParameters; }
    QAction* verifyAction() const { return m_verify; }
    QAction* rejectAction() const { return m_reject; }
    /// The action of the listed calibration's next step (storage::nextStep), null when none is left.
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

    /// One sentence on a calibration: its session, ranks of the two stages and residuals.
    static QString summary(const storage::CalibrationRecord& calibration);

signals:
    /// A calibration's state changed (other pages show it: the circular tests, the sessions).
    void calibrationChanged(qint64 calibrationId);
    void statusMessage(const QString& text);

private:
    void showDetail(int row);
    /// The actions of a stored calibration's steps, added to `tools` and the table's context menu
    /// in one place (other pages' work adds its own beside them).
    void addCalibrationActions(QToolBar* tools);
    void updateActions();
    void exportSelected();
    void verifySelected();
    void rejectSelected();
    void continueSelected();
    /// After a state change: reload, select `calibrationId` again, tell the others.
    std::expected<void, QString> changed(qint64 calibrationId, const QString& message);

    storage::Database* m_db = nullptr;
    CalibrationTableModel* m_model = nullptr;
    QTextBrowser* m_detail = nullptr;
    RecordBrowser* m_browser = nullptr;
    QAction* m_compensate = nullptr;
    QAction* m_exportParameters = nullptr;
    QAction* m_verify = nullptr;
    QAction* m_reject = nullptr;
    std::function<std::optional<QString>(const QString&)> m_askPath;
    std::function<std::optional<qint64>(const QList<storage::CircularTestRecord>&)> m_askTest;
    std::function<std::optional<QString>()> m_askReason;
};

} // namespace hc::ui

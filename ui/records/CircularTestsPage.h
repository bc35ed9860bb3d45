#pragma once

#include "core/LoadTestsJob.h"
#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QPointer>
#include <QWidget>

#include <expected>
#include <functional>
#include <optional>

class QAction;

namespace hc::storage {
class Database;
}

namespace hc::ui {

class CircularReportViewer;
class RecordBrowser;

using CircularTestTableModel = RecordTableModel<storage::CircularTestRecord>;

/// The stored circular tests: their table and the report viewer of the selected ones (up to
/// four, e.g. before and after a calibration).
class CircularTestsPage final : public QWidget {
    Q_OBJECT
public:
    /// Tests shown together at most.
    static constexpr int kMaxShown = 4;

    explicit CircularTestsPage(QWidget* parent = nullptr);

    /// The database the page reads (not owned; null: none open) and its location, where the
    /// workers that load samples open their own connections.
    void setDatabase(storage::Database* database, const QString& location)
    {
        m_db = database;
        m_location = location;
    }
    std::expected<void, QString> reload();
    /// The machine named in a report, by profile id (the profiles page knows them).
    void setMachineNames(std::function<QString(qint64)> machineName) { m_machineName = std::move(machineName); }
    /// The machine profiles by id: their tolerances give the Verdict column and the viewer's
    /// verdicts, their geometry and screw pitch the viewer's diagnostics.
    void setMachineProfiles(std::function<std::optional<storage::MachineProfile>(qint64)> profiles);
    /// The Verdict column's text of a stored test against `profile`'s tolerances: its ISO figures
    /// (G, G(b), H) pass / FAIL with the closest margin; the axis limits need the samples, which
    /// the list does not load ("axes: open the test"). Empty without limits.
    static QString listVerdict(const storage::CircularTestRecord& test, const storage::MachineProfile& profile);

    /// Show stored tests in the report viewer: their samples are loaded off the UI thread, then
    /// testsOpened(count) or statusMessage(reason) follows.
    void openTests(const QList<qint64>& ids);

    /// "Link to calibration…": the selected test verifies a stored calibration of its machine
    /// (a trace imported days after the calibration). Table context menu.
    QAction* linkAction() const { return m_link; }
    /// The calibrations the listed test can verify: of its machine, not rejected; newest first.
    std::expected<QList<storage::CalibrationRecord>, QString> linkCandidates(int row) const;
    /// Link the listed test to calibration `calibrationId` (it is verified); reloads the list.
    std::expected<void, QString> linkToCalibration(int row, qint64 calibrationId);
    /// Replace the question of the link action (tests): a calibration among the candidates.
    void setCalibrationPrompt(std::function<std::optional<qint64>(const QList<storage::CalibrationRecord>&)> prompt)
    {
        m_askCalibration = std::move(prompt);
    }

    CircularTestTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    CircularReportViewer* viewer() const { return m_viewer; }

signals:
    void statusMessage(const QString& text);
    /// The viewer's toolbar chose the trace file `path`: the owner reads, analyses and stores
    /// it in one job, then shows the stored test with viewer()->addImportedTrace. `*handled`
    /// false (the default when nobody sets it): the viewer reads and shows it without storing.
    void importRequested(const QString& path, bool* handled);
    void testsOpened(int count);
    /// A test now verifies calibration `calibrationId` (the calibrations page shows its state).
    void testLinked(qint64 calibrationId);

private:
    void openSelected();
    void linkSelected();
    void show(const core::LoadedTests& loaded);

    storage::Database* m_db = nullptr;
    QString m_location;
    QPointer<core::LoadTestsJob> m_loading;
    CircularTestTableModel* m_model = nullptr;
    CircularReportViewer* m_viewer = nullptr;
    RecordBrowser* m_browser = nullptr;
    std::function<QString(qint64)> m_machineName;
    std::function<std::optional<storage::MachineProfile>(qint64)> m_profiles;
    QAction* m_link = nullptr;
    std::function<std::optional<qint64>(const QList<storage::CalibrationRecord>&)> m_askCalibration;
};

} // namespace hc::ui

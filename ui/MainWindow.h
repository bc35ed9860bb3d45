#pragma once

#include "core/ImportJob.h"
#include "storage/Database.h"
#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QMainWindow>
#include <QPointer>

#include <functional>
#include <optional>

class QAction;
class QLabel;
class QListWidget;
class QStackedWidget;
class QTextBrowser;

namespace hc::ui {

class CircularReportViewer;
class ProfileEditor;
class RecordBrowser;

using ProfileTableModel = RecordTableModel<storage::MachineProfile>;
using SessionTableModel = RecordTableModel<storage::SessionSummary>;
using CalibrationTableModel = RecordTableModel<storage::CalibrationRecord>;
using CircularTestTableModel = RecordTableModel<storage::CircularTestRecord>;

ProfileTableModel* makeProfileTableModel(QObject* parent);
SessionTableModel* makeSessionTableModel(QObject* parent);
CalibrationTableModel* makeCalibrationTableModel(QObject* parent);
CircularTestTableModel* makeCircularTestTableModel(QObject* parent);

/// The workstation: machine profiles, sessions, calibrations and circular tests, each a
/// filterable table with a detail pane; the guided calibration and the report viewer.
class MainWindow final : public QMainWindow {
    Q_OBJECT
public:
    enum class Page { Profiles, Sessions, Calibrations, CircularTests };

    /// Opens `databaseLocation` (default: Database::defaultLocation()).
    explicit MainWindow(const QString& databaseLocation = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Open (or create) an SQLite file or a postgresql:// URL; on failure the current database
    /// stays open and the reason is returned.
    std::expected<void, QString> openDatabase(const QString& location);
    storage::Database* database() { return m_db ? &*m_db : nullptr; }
    void reload();
    void showPage(Page page);
    Page currentPage() const;

    ProfileEditor* profileEditor() const { return m_profileEditor; }
    ProfileTableModel* profilesModel() const { return m_profiles; }
    SessionTableModel* sessionsModel() const { return m_sessions; }
    CalibrationTableModel* calibrationsModel() const { return m_calibrations; }
    CircularTestTableModel* circularTestsModel() const { return m_tests; }
    RecordBrowser* browser(Page page) const;
    CircularReportViewer* reportViewer() const { return m_viewer; }
    QAction* calibrationAction() const { return m_calibrate; }

    /// Asked before destructive actions; tests replace it (default: a message box).
    void setConfirmation(std::function<bool(const QString&)> confirm) { m_confirm = std::move(confirm); }

    /// Store operations behind the editor buttons (also used by tests).
    std::expected<qint64, QString> saveProfile(const storage::MachineProfile& profile);
    std::expected<qint64, QString> duplicateProfile(qint64 id);
    std::expected<void, QString> deleteProfile(qint64 id);
    /// Import a session or trace file off the UI thread (ImportJob, its own connection):
    /// importFinished(id) or importFailed(reason) follows.
    void startImport(core::ImportJobParams::Kind kind, const QString& path, qint64 profileId);
    /// Show stored tests in the report viewer (loads their samples).
    std::expected<void, QString> openTests(const QList<qint64>& ids);
    /// The guided calibration for the selected profile.
    void startCalibration();

signals:
    void databaseChanged(const QString& location);
    void importFinished(qint64 id);
    void importFailed(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void showMessage(const QString& text);
    void warn(const QString& text);
    void showSessionDetail(int row);
    void showCalibrationDetail(int row);
    qint64 currentProfileId() const;
    void newDatabaseInteractively();
    void openDatabaseInteractively();
    void connectPostgresInteractively();
    void importSessionInteractively();
    void importTraceInteractively();
    /// Ask before unsaved profile edits are lost; true when there are none left to lose.
    bool discardProfileEdits();
    void selectProfile(qint64 id);

    std::optional<storage::Database> m_db;
    QString m_connectionLocation; ///< as opened, including a PostgreSQL password (never shown)
    QPointer<core::ImportJob> m_import;
    QListWidget* m_navigation = nullptr;
    QStackedWidget* m_pages = nullptr;
    ProfileTableModel* m_profiles = nullptr;
    SessionTableModel* m_sessions = nullptr;
    CalibrationTableModel* m_calibrations = nullptr;
    CircularTestTableModel* m_tests = nullptr;
    RecordBrowser* m_profileBrowser = nullptr;
    RecordBrowser* m_sessionBrowser = nullptr;
    RecordBrowser* m_calibrationBrowser = nullptr;
    RecordBrowser* m_testBrowser = nullptr;
    ProfileEditor* m_profileEditor = nullptr;
    QTextBrowser* m_sessionDetail = nullptr;
    QTextBrowser* m_calibrationDetail = nullptr;
    CircularReportViewer* m_viewer = nullptr;
    QLabel* m_databaseLabel = nullptr;
    QAction* m_calibrate = nullptr;
    std::function<bool(const QString&)> m_confirm;
};

} // namespace hc::ui

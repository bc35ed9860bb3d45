#pragma once

#include "core/ImportJob.h"
#include "storage/Database.h"
#include "storage/Records.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/records/CircularTestsPage.h"
#include "ui/records/ProfilesPage.h"
#include "ui/records/SessionsPage.h"
#include "ui/history/HistoryPage.h"

#include <QMainWindow>
#include <QPointer>

#include <functional>
#include <optional>

class QAction;
class QLabel;
class QToolButton;
class QListWidget;
class QStackedWidget;

namespace hc::ui {

class CalibrationWizard;
class CircularReportViewer;
class ImportDialog;
class ProfileEditor;
class RecordBrowser;

/// The workstation: navigation between the record pages (machine profiles, sessions,
/// calibrations, circular tests; each owns its table and detail view), the menus, the open
/// database, imports and the status bar; the guided calibration is started from here.
class MainWindow final : public QMainWindow {
    Q_OBJECT
public:
    enum class Page { Profiles, Sessions, Calibrations, CircularTests, History };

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

    ProfilesPage* profilesPage() const { return m_profilesPage; }
    SessionsPage* sessionsPage() const { return m_sessionsPage; }
    CalibrationsPage* calibrationsPage() const { return m_calibrationsPage; }
    CircularTestsPage* circularTestsPage() const { return m_testsPage; }
    HistoryPage* historyPage() const { return m_historyPage; }

    ProfileEditor* profileEditor() const;
    ProfileTableModel* profilesModel() const { return m_profilesPage->model(); }
    SessionTableModel* sessionsModel() const { return m_sessionsPage->model(); }
    CalibrationTableModel* calibrationsModel() const { return m_calibrationsPage->model(); }
    CircularTestTableModel* circularTestsModel() const { return m_testsPage->model(); }
    RecordBrowser* browser(Page page) const;
    CircularReportViewer* reportViewer() const { return m_testsPage->viewer(); }
    QAction* calibrationAction() const { return m_calibrate; }

    /// Asked before destructive actions; tests replace it (default: a message box).
    void setConfirmation(std::function<bool(const QString&)> confirm);
    /// Asked when unsaved profile edits would be lost: Save, Discard or Cancel (ProfilesPage).
    void setUnsavedChoice(std::function<ProfilesPage::UnsavedChoice(const QString&)> choose);

    /// Store operations behind the editor buttons (also used by tests).
    std::expected<qint64, QString> saveProfile(const storage::MachineProfile& profile);
    std::expected<qint64, QString> duplicateProfile(qint64 id);
    std::expected<void, QString> deleteProfile(qint64 id);
    /// Import a session or trace file off the UI thread (ImportJob, its own connection):
    /// importFinished(id) or importFailed(reason) follows.
    /// `showInViewer`: also show the stored trace in the circular-test viewer; `foreignMapping`: a
    /// trace from another instrument's file, read with this column mapping.
    void startImport(core::ImportJobParams::Kind kind, const QString& path, qint64 profileId, bool showInViewer = false,
                     std::optional<storage::ForeignTraceMapping> foreignMapping = std::nullopt, const QString& secondPath = {},
                     const QString& operatorName = {});
    /// The interactive import of `path` (File menu): asks the profile (and a session's operator)
    /// and, when the same file (SHA-256) is already stored, offers to open the stored record
    /// instead. `ask` replaces the dialog (tests): it gets the dialog, returns its result.
    void importWithQuestions(core::ImportJobParams::Kind kind, const QString& path,
                             std::optional<storage::ForeignTraceMapping> foreignMapping = std::nullopt,
                             const QString& secondPath = {});
    void setImportPrompt(std::function<int(ImportDialog&)> ask) { m_askImport = std::move(ask); }
    /// The stored sessions or tests imported from a file with the same bytes as `path`; for a
    /// session file assembled from recordings also those stored with its `# recordings_sha256:`.
    std::expected<QList<qint64>, QString> storedCopiesOf(core::ImportJobParams::Kind kind, const QString& path);
    /// Show stored tests in the report viewer (loads their samples).
    void openTests(const QList<qint64>& ids);
    /// The guided calibration for the selected profile.
    void startCalibration();
    /// The guided calibration of stored session `sessionId`, opened at its identify page (null
    /// and a warning when the session cannot be read).
    CalibrationWizard* calibrateStoredSession(qint64 sessionId);
    /// The guided calibration continuing stored calibration `calibrationId` at its next step
    /// (CalibrationWizard::openStoredCalibration); null and a warning when refused (rejected,
    /// unreadable).
    CalibrationWizard* openStoredCalibration(qint64 calibrationId);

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
    /// Reload the pages that show records of profiles (after a profile was stored or removed).
    void reloadDependentPages();
    /// The history page's profiles follow the profiles page.
    void updateHistoryProfiles();
    void setPagesDatabase(storage::Database* database);
    void newDatabaseInteractively();
    void openDatabaseInteractively();
    void connectPostgresInteractively();
    void importSessionInteractively();
    void importTraceInteractively();
    void importForeignTraceInteractively();

    std::optional<storage::Database> m_db;
    QString m_connectionLocation; ///< as opened, including a PostgreSQL password (never shown)
    QPointer<core::ImportJob> m_import;
    QToolButton* m_cancelImport = nullptr;
    QListWidget* m_navigation = nullptr;
    QStackedWidget* m_pages = nullptr;
    ProfilesPage* m_profilesPage = nullptr;
    SessionsPage* m_sessionsPage = nullptr;
    CalibrationsPage* m_calibrationsPage = nullptr;
    CircularTestsPage* m_testsPage = nullptr;
    HistoryPage* m_historyPage = nullptr;
    QLabel* m_databaseLabel = nullptr;
    QAction* m_calibrate = nullptr;
    std::function<bool(const QString&)> m_confirm;
    std::function<int(ImportDialog&)> m_askImport;
};

} // namespace hc::ui

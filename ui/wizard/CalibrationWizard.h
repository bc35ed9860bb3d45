#pragma once

#include "storage/Records.h"
#include "ui/wizard/CalibrationState.h"

#include <QList>
#include <QPointer>
#include <QWizard>

#include <expected>
#include <functional>
#include <vector>

namespace hc::storage {
class Database;
}

namespace hc::ui {

class HelpBrowser;
class IdentifyPage;
class VerifyPage;

/// The guided calibration (QWizard): set-up, plan, acquire, identify, review, verify, save.
/// It holds the state the pages share and their order; each page is its own class.
class CalibrationWizard final : public QWizard {
    Q_OBJECT
public:
    /// The pages in their order (QWizard page ids).
    enum PageId { Setup, Plan, Acquire, Identify, Review, Verify, Save };

    CalibrationWizard(const QList<storage::MachineProfile>& profiles, storage::Database* db, QWidget* parent = nullptr);

    void selectProfile(qint64 id);
    /// Calibrate a stored session: its profile, set-up and measurements (its excluded rows left
    /// out of the fit) become the wizard's, and the wizard starts at the identify page. Call
    /// before show(). Refused when the session's profile is not among the wizard's.
    std::expected<void, QString> openStoredSession(const storage::SessionRecord& session);
    /// Continue a stored calibration at its next step (storage::nextStep): its session, profile,
    /// stored report (the review's tables and residuals) and circular tests become the wizard's.
    /// Identified: the review page (the compensation is exported on the save page); compensation
    /// exported: the verify page, where a stored or imported after-trace is linked to it;
    /// verified: the save page (its report and files). Refused for a rejected calibration (with
    /// its reason) and when its records cannot be read. Call before show().
    std::expected<void, QString> openStoredCalibration(const storage::CalibrationRecord& calibration);
    CalibrationState& state() { return m_state; }
    const CalibrationState& state() const { return m_state; }
    const QList<storage::MachineProfile>& profiles() const { return m_profiles; }
    storage::Database* database() const { return m_db; }
    /// Where the workers that store the calibration open their own connection (default: the
    /// database's own location; the main window sets the full connection string).
    const QString& databaseLocation() const { return m_databaseLocation; }
    void setDatabaseLocation(const QString& location) { m_databaseLocation = location; }
    /// Asks before an unsaved calibration is thrown away (tests replace the message box).
    void setConfirmation(std::function<bool(const QString&)> confirm) { m_confirm = std::move(confirm); }

    /// Closing never blocks: a running solve is cancelled and its job deletes itself when the
    /// worker returns; an unsaved calibration is discarded only after the user confirms.
    void reject() override;

    /// The manual's section of a page ("workflow.html#plan"), shown by the Help button and F1.
    static QString helpTopic(int pageId);
    /// Open (or bring up) the manual at the current page's section.
    void showHelp();
    /// The help window opened by showHelp(), if any.
    HelpBrowser* helpBrowser() const;

    /// The review page's explicit refit: leave these session rows (1-based) out as well, go back
    /// to the identify page and solve again.
    void refitExcluding(const std::vector<int>& rows);

signals:
    void saved(qint64 sessionId, qint64 calibrationId);

private:
    QList<storage::MachineProfile> m_profiles;
    storage::Database* m_db = nullptr;
    QString m_databaseLocation;
    CalibrationState m_state;
    std::function<bool(const QString&)> m_confirm;
    IdentifyPage* m_identifyPage = nullptr;
    QPointer<HelpBrowser> m_help;
    VerifyPage* m_verifyPage = nullptr;
};

} // namespace hc::ui

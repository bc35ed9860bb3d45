#pragma once

#include <QPointer>
#include <QWizardPage>

class QLabel;
class QPushButton;

#include "core/LinkAfterTestJob.h"
#include "core/VerificationJob.h"
#include "storage/Records.h"

#include <expected>
#include <functional>
#include <optional>

namespace hc::ui {

class CalibrationWizard;
class CircularReportViewer;

/// 6. Verify: the ISO 230-4 circular test before and after compensation, overlaid. Simulated
/// on the virtual prototype for a simulated session (VerificationJob); for a measured session
/// the user imports the traces recorded on the machine.
class VerifyPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit VerifyPage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    bool isComplete() const override;
    /// A reopened calibration: the tests added here are linked to it (analysed and stored first
    /// when imported from a file) by a job (LinkAfterTestJob); the page is left when it has
    /// committed, a failure keeps the page with the reason. Returns false while it runs.
    bool validatePage() override;
    /// The stored tests of a reopened calibration join the page's tests (shown, not stored again).
    void showStoredTests(const QList<storage::CircularTestRecord>& tests);

    /// The viewer with the before/after tests (the Save page exports its PDF report).
    CircularReportViewer* viewer() const { return m_viewer; }
    /// The wizard closes: a running verification is left to delete itself when its worker
    /// returns, without calling this page again.
    void retireRunningJob();

    /// "Use a stored trace…": a circular test already in the database (imported days later,
    /// say) joins the page's tests as if imported; it is linked, not stored again, on save.
    QPushButton* storedTraceButton() const { return m_useStored; }
    /// Add stored test `testId` (of the wizard's profile, verifying no calibration yet).
    std::expected<void, QString> useStoredTrace(qint64 testId);
    /// Replace the question of the button (tests): a test among the candidates.
    void setStoredTracePrompt(std::function<std::optional<qint64>(const QList<storage::CircularTestRecord>&)> prompt)
    {
        m_askStored = std::move(prompt);
    }

    /// The link started by Next on a reopened calibration, while it runs (tests).
    core::LinkAfterTestJob* linkJob() const { return m_linkJob; }

private:
    void startLink();
    void finishLink(core::LinkAfterTestJob* job);
    void setAddingTests(bool on);
    /// Each job deletes only itself: a newer one may already be running.
    void finish(core::VerificationJob* job);
    void showResult(const core::VerificationResult& result);
    void showProblem(const QString& problem);

    CalibrationWizard& m_wizard;
    CircularReportViewer* m_viewer;
    QLabel* m_status;
    QPushButton* m_useStored = nullptr;
    std::function<std::optional<qint64>(const QList<storage::CircularTestRecord>&)> m_askStored;
    QPointer<core::VerificationJob> m_job;
    QPointer<core::LinkAfterTestJob> m_linkJob;
    bool m_linked = false; ///< the link has committed: validatePage() lets the page go
    int m_jobGeneration = 0;
};

} // namespace hc::ui

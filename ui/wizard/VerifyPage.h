#pragma once

#include <QPointer>
#include <QWizardPage>

class QLabel;

#include "core/VerificationJob.h"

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

    /// The viewer with the before/after tests (the Save page exports its PDF report).
    CircularReportViewer* viewer() const { return m_viewer; }
    /// The wizard closes: a running verification is left to delete itself when its worker
    /// returns, without calling this page again.
    void retireRunningJob();

private:
    /// Each job deletes only itself: a newer one may already be running.
    void finish(core::VerificationJob* job);
    void showResult(const core::VerificationResult& result);

    CalibrationWizard& m_wizard;
    CircularReportViewer* m_viewer;
    QLabel* m_status;
    QPointer<core::VerificationJob> m_job;
    int m_jobGeneration = 0;
};

} // namespace hc::ui

#pragma once

#include <QPointer>
#include <QWizardPage>

class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;

#include "core/CalibrationJob.h"

namespace hc::ui {

class CalibrationWizard;

/// 4. Identify: both stages solved in the background (CalibrationJob), with the cost per
/// iteration plotted as it comes; cancel and solve again at any time.
class IdentifyPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit IdentifyPage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;

    /// The wizard closes: a running solve is cancelled and left to delete itself when its worker
    /// returns, without calling this page again.
    void retireRunningJob();
    /// Solve (again) with the state's session and options.
    void start();

private:
    void done(const QString& text);
    void showProgress(const core::CalibrationProgress& progress);

    CalibrationWizard& m_wizard;
    QPointer<core::CalibrationJob> m_job;
    QCustomPlot* m_costPlot;
    QLabel *m_status, *m_cost;
    QProgressBar* m_progress;
    QPushButton *m_cancel, *m_restart;
};

} // namespace hc::ui

#pragma once

#include "core/PlanJob.h"

#include <QPointer>
#include <QWizardPage>

class QCPAxisRect;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace hc::ui {

class CalibrationWizard;

/// 2. Measurement plan: the paper's hemisphere or a D-optimal plan, computed off the UI thread,
/// with a top and side view of the poses and the observability indices.
class PlanPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit PlanPage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    bool isComplete() const override;

private:
    void computePlan();
    void showPlan(const core::Result<solver::MeasurementPlan>& plan);

    CalibrationWizard& m_wizard;
    QCustomPlot* m_preview;
    QCPAxisRect* m_rects[2] = {};
    QRadioButton *m_paper, *m_optimal;
    QSpinBox* m_points;
    QDoubleSpinBox* m_tilt;
    QPushButton* m_update;
    QLabel* m_indices;
    QPointer<core::PlanJob> m_job;
};

} // namespace hc::ui

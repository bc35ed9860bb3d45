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
class QTimer;

namespace hc::ui {

class CalibrationWizard;

/// 2. Measurement plan: the paper's hemisphere or a D-optimal plan, computed off the UI thread,
/// with a top and side view of the poses, the observability indices and the accuracy predicted
/// after calibration (machine-io §2). Changing the plan kind, the pose count or the tilt limit
/// recomputes both (the count and the tilt after a short pause in typing); the page never shows
/// figures of another plan than the one chosen.
class PlanPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit PlanPage(CalibrationWizard& wizard, QWidget* parent = nullptr);

    void initializePage() override;
    bool isComplete() const override;

private:
    void computePlan();
    void showPlan(const core::Result<solver::MeasurementPlan>& plan);
    void predict(const solver::MeasurementPlan& plan);
    void clearPreview();

    CalibrationWizard& m_wizard;
    QCustomPlot* m_preview;
    QCPAxisRect* m_rects[2] = {};
    QRadioButton *m_paper, *m_optimal;
    QSpinBox* m_points;
    QDoubleSpinBox* m_tilt;
    QPushButton* m_update;
    QLabel* m_indices;
    QLabel* m_prediction;
    QTimer* m_retype;
    QPointer<core::PlanJob> m_job;
    QPointer<core::PredictionJob> m_predictionJob;
};

} // namespace hc::ui

#pragma once

#include "core/PlanJob.h"

#include <QPointer>
#include <QWizardPage>

class QCPAxisRect;
class QCPLegend;
class QCheckBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTimer;

namespace hc::ui {

class CalibrationWizard;

/// 2. Measurement plan: the paper's hemisphere, a D-optimal or a task plan (issue 14: for the
/// default circular test), computed off the UI thread; beside a D-optimal or task plan the other
/// one's prediction, so that the choice is visible. The plan is shown
/// with a top and side view of the poses, the observability indices and the accuracy predicted
/// after calibration (machine-io §2). Changing the plan kind, the pose count or the tilt limit
/// recomputes both (the count and the tilt after a short pause in typing); the page never shows
/// figures of another plan than the one chosen. With "use the profile's bars" (a profile with
/// several) the optimal and task plans may run across the bars (solver::PlanOptions::bars): the
/// plot shows each pose's bar and the page says which was kept.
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
    void compareWithOther();
    /// The profile's distinct bars (ascending); the option is offered when there are several.
    std::vector<double> profileBars() const;
    void updateBarsOption();

    CalibrationWizard& m_wizard;
    QCustomPlot* m_preview;
    QCPAxisRect* m_rects[2] = {};
    QCPLegend* m_legend = nullptr; ///< the bars of the poses (top view), shown on several bars
    QRadioButton *m_paper, *m_optimal, *m_task;
    QSpinBox* m_points;
    QDoubleSpinBox* m_tilt;
    QCheckBox* m_bars;          ///< "use the profile's bars" (optimal and task plans)
    QLabel* m_barChoice;        ///< which bars the plan kept, in words
    QPushButton* m_update;
    QLabel* m_indices;
    QLabel* m_prediction;
    QLabel* m_comparison;
    QTimer* m_retype;
    QPointer<core::PlanJob> m_job;
    QPointer<core::PredictionJob> m_predictionJob;
    QPointer<core::PlanJob> m_otherJob;               ///< the plan compared with the chosen one
    QPointer<core::PredictionJob> m_otherPrediction;
};

} // namespace hc::ui

#pragma once

#include "solver/Planning.h"
#include "solver/SolverError.h"

#include <QFutureWatcher>
#include <QWizardPage>

#include <expected>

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
    using PlanResult = std::expected<solver::MeasurementPlan, solver::SolverError>;

    void computePlan();
    void showPlan(const PlanResult& plan);

    CalibrationWizard& m_wizard;
    QCustomPlot* m_preview;
    QCPAxisRect* m_rects[2] = {};
    QRadioButton *m_paper, *m_optimal;
    QSpinBox* m_points;
    QDoubleSpinBox* m_tilt;
    QPushButton* m_update;
    QLabel* m_indices;
    QFutureWatcher<PlanResult> m_watcher;
};

} // namespace hc::ui

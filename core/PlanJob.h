#pragma once

#include "core/Job.h"
#include "solver/Planning.h"
#include "solver/Prediction.h"

namespace hc::core {

/// A measurement plan (paper or D-optimal) for a machine: the wizard's plan page computes it
/// off the UI thread, because the optimal plan searches 2 000 candidate poses. Cancel stops the
/// search.
struct PlanJobParams {
    model::MachineGeometry geometry;
    solver::PlanOptions options; ///< `cancel` is set by the job
};

using PlanJob = Job<solver::MeasurementPlan, JobProgress>;
PlanJob* makePlanJob(PlanJobParams params, QObject* parent = nullptr);

/// The accuracy a plan predicts after calibration (machine-io §2: G of the default circular
/// test at the ball-bar's noise), off the UI thread: the plan page shows it beside the plan.
struct PredictionJobParams {
    model::MachineGeometry geometry;
    std::vector<model::JointReadings> readings; ///< the plan's nominal readings
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500);
    solver::PredictionOptions options;
};

using PredictionJob = Job<solver::AccuracyPrediction, JobProgress>;
PredictionJob* makePredictionJob(PredictionJobParams params, QObject* parent = nullptr);

} // namespace hc::core

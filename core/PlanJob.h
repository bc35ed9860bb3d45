#pragma once

#include "core/Job.h"
#include "solver/Planning.h"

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

} // namespace hc::core

#pragma once

#include "core/Job.h"
#include "solver/Identification.h"

#include <vector>

namespace hc::core {

/// What a calibration job solves: the nominal geometry, the session and the solver options
/// (their `cancel` member is set by the job; a `progress` given here is still called, on the
/// worker thread, after the job's own progress has been recorded).
struct CalibrationJobParams {
    model::MachineGeometry geometry;
    model::MeasurementSession session;
    solver::IdentificationOptions options;
};

/// Every iteration reported so far (stage, iteration, cost), so that a receiver told of only some
/// of them (progress is throttled) can still draw the whole convergence.
struct CalibrationProgress {
    std::vector<solver::IterationProgress> iterations;
    const solver::IterationProgress* latest() const { return iterations.empty() ? nullptr : &iterations.back(); }
};

/// Both identification stages; progress is every iteration so far. A refused session or
/// invalid options succeed with a summary of status InputRejected whose findings say why (as
/// data, for the window to word); a solve that did not converge succeeds with a summary that
/// says so. On cancel, result() holds what the solver returned
/// (its status says it stopped on the request).
using CalibrationJob = Job<solver::CalibrationSummary, CalibrationProgress>;
CalibrationJob* makeCalibrationJob(CalibrationJobParams params, QObject* parent = nullptr);

} // namespace hc::core

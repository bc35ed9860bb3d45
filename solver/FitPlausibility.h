#pragma once

// Internal to solver/ (not included elsewhere): whether a converged two-stage fit is a model to
// compensate a machine with, and if not, what is wrong in the user's terms -- a nominal centre
// that is off, estimates beyond any kinematic error, or the few poses inconsistent with the
// others (found by leave-one-out refits).

#include "model/Measurement.h"
#include "solver/Identification.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hc::solver::detail {

/// Both stages fitted on the given session rows (1-based, sorted), judged only for convergence
/// and rank: the identification's own fit of a subset of the session.
using RowsFit = std::function<CalibrationSummary(const std::vector<int>& rows, const IdentificationOptions& options)>;

/// Why a fit of both stages is no model to compensate with, with poses named by `rowOf` (the
/// session row of each fitted pose): residuals far above noise, estimates or 1σ beyond any
/// kinematic error. Nothing when plausible. Only for a summary whose stages converged.
std::optional<Finding> plausibilityProblem(const CalibrationSummary& fit, const std::vector<int>& rowOf);

/// The nominal centre, checked against the centre the poses themselves give. Nothing when fine.
std::optional<Finding> centreProblem(const model::MachineGeometry& geometry, const model::MeasurementSession& session);

/// How far pose `m` is from what the model `estimate` predicts: the ball-bar length, and the
/// actuator readings (norm), both in µm.
struct PoseMisfit {
    double lengthUm = 0;
    double actuatorsUm = 0;
    int worstActuator = 0; ///< 0..2: the actuator reading furthest off
};

/// The poses to blame for an implausible fit, with how far the refit without them predicts
/// each (same order), and the misfit beyond which a channel counts as off.
struct Suspects {
    std::vector<int> rows;
    std::vector<PoseMisfit> misfits;
    double lengthThresholdUm = 0, actuatorThresholdUm = 0;
};

/// Look for the few poses that make an implausible fit plausible when left out (greedy
/// leave-one-out refits of `rows` through `fit`). Empty rows: the fault is not in single poses.
/// `cancelled` is set when options.cancel stopped the search.
Suspects findSuspects(const model::MachineGeometry& geometry, const model::MeasurementSession& session, std::vector<int> rows,
                      const IdentificationOptions& options, const RowsFit& fit, bool& cancelled);

/// One InconsistentPose finding per suspect ("pose 27 is inconsistent with the others by
/// 776 µm in the bar length; remove it or check its θ4 and θ5 readings and the bar length").
std::vector<Finding> suspectFindings(const Suspects& suspects);

} // namespace hc::solver::detail

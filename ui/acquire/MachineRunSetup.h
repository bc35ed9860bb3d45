#pragma once

#include "solver/Planning.h"
#include "storage/Records.h"

#include <QString>

#include <map>
#include <optional>

namespace hc::ui {

/// What "Measure on the machine" works from: the profile, the set-up and the plan of the guided
/// calibration (set by the acquire page whenever it is shown).
struct MachineRunSetup {
    storage::MachineProfile profile;
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500);
    double barLengthMm = 150.0;
    solver::PlanOptions planOptions;
    std::optional<solver::MeasurementPlan> plan;
    std::optional<double> predictedP95Um; ///< the plan page's prediction (the program header's)
};

/// A session measured on the machine, accepted by the operator.
struct MeasuredSession {
    model::MeasurementSession session;
    storage::SessionSource source;
    /// Session rows (1-based) the operator excluded, with why (stored as excluded rows).
    std::map<int, QString> excludedReasons;
};

} // namespace hc::ui

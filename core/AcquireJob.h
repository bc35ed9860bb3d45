#pragma once

#include "core/Job.h"
#include "core/TruthPresets.h"
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "storage/Records.h"

#include <optional>

namespace hc::core {

/// A session for the guided calibration: a measured session read from its file, or one
/// simulated on a virtual prototype with preset errors along the plan's poses.
struct AcquireJobParams {
    enum class Kind { Import, Simulate };
    Kind kind = Kind::Import;
    QString path;                          ///< Import: the session CSV
    model::MachineGeometry geometry;       ///< Simulate: the profile's nominal geometry
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500);
    std::vector<solver::TargetPose> poses; ///< Simulate: the plan
    TruthPreset preset = TruthPreset::Paper;
    std::uint64_t seed = 1;
    double noiseUm = 0.5;                  ///< ball-bar and actuators, uniform ±
    double barLengthMm = 150.0;
};

struct AcquiredSession {
    model::MeasurementSession session;
    storage::SessionSource source;
    /// Why the session cannot be identified (solver::checkSession, as data for the window to
    /// word), empty when it can.
    std::optional<solver::Finding> problem;
};

/// A refused file or a failed simulation fails with the reason; a session that was read but
/// cannot be identified succeeds with `problem` set, so that its rows can still be shown.
using AcquireJob = Job<AcquiredSession, JobProgress>;
AcquireJob* makeAcquireJob(AcquireJobParams params, QObject* parent = nullptr);

} // namespace hc::core

#pragma once

// What the window shows of a compensated program (issue 10, "In the window"): the path's intended
// tool tips (at most a few thousand, evenly thinned on any length) and along them the predicted
// deviation -- on the virtual prototype, when the calibration came from one, of the
// uncompensated (nominal inverse kinematics) and the compensated program at the input points;
// otherwise the model-to-nominal correction: how far the uncompensated program would leave the
// path on the calibrated model. Also the range the axis words span against the limits.

#include "core/Job.h"
#include "model/ErrorParameters.h"
#include "model/Kinematics.h"
#include "solver/ToolPathCompensation.h"

#include <Eigen/Core>
#include <QString>

#include <array>
#include <atomic>
#include <optional>
#include <vector>

namespace hc::ui {

struct CompensationPreviewParams {
    QString input;                                 ///< the tool path
    model::Machine model;                          ///< the calibrated model
    std::optional<model::ErrorParameters> truth;   ///< the prototype's true errors, when simulated
    solver::WorkpieceFrame frame;
    int maxPoints = 2000;                          ///< points kept for the view
};

struct CompensationPreview {
    bool onPrototype = false;          ///< before/after on the prototype; otherwise the correction
    std::vector<Eigen::Vector3d> tips; ///< intended tool tips in frame A (mm), thinned
    std::vector<double> beforeUm;      ///< prototype: uncompensated program's error; else: correction
    std::vector<double> afterUm;       ///< prototype: compensated program's error (else empty)
    std::int64_t pathPoints = 0;       ///< points of the whole path
    int stride = 1;                    ///< every stride-th point is kept
    int skipped = 0;                   ///< kept points where an inverse kinematics failed
    double maxBeforeUm = 0, maxAfterUm = 0;
    double rmsBeforeUm = 0, rmsAfterUm = 0;
    /// The same after the best rigid alignment of the reached onto the intended tips (the set-up).
    double alignedBeforeUm = 0, alignedAfterUm = 0;
    /// Range of the compensated axis words at the kept points: d1, d2, d3 (mm), θ4, θ5 (deg).
    std::array<double, 5> axisMin{}, axisMax{};
};

/// Reads the path again (streaming) and evaluates the kept points. `cancel` stops it.
core::Result<CompensationPreview> computeCompensationPreview(const CompensationPreviewParams& params,
                                                             const std::function<void(int perMille)>& onProgress = {},
                                                             const std::atomic_bool* cancel = nullptr);

using CompensationPreviewJob = core::Job<CompensationPreview, core::JobProgress>;
CompensationPreviewJob* makeCompensationPreviewJob(CompensationPreviewParams params, QObject* parent = nullptr);

} // namespace hc::ui

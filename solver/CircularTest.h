#pragma once

// Circular test on the virtual prototype (conventions §5 `circle`), before compensation
// (nominal commands) or after (commands from an identified model).

#include "model/CircularTrace.h"
#include "model/Kinematics.h"
#include "solver/CircularAnalysis.h"
#include "solver/Diagnostics.h"
#include "solver/Prototype.h"

#include <cstdint>
#include <expected>
#include <optional>
#include <vector>

namespace hc::solver {

struct CircleOptions {
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1550); ///< test centre (instrument centre ball)
    double radius = 150.0;
    model::TestPlane plane = model::TestPlane::XY; ///< the tool stays vertical in every plane
    int points = 360;                 ///< per direction
    ServoMode mode = ServoMode::Actuators;
    bool allowOutOfStroke = false;    ///< simulation only: report instead of refusing
    /// Axis errors (diagnostics.md §3), applied to the commanded axes before the true machine's
    /// kinematics. Lags need a feed; backlash and cyclic errors act without one.
    AxisErrorModel axisErrors;
    std::optional<double> feedMmPerMin; ///< written to the trace as # feed_mm_per_min
    double noiseUm = 0;               ///< ball-bar noise, uniform in ±a on every reading
    std::uint64_t seed = 1;           ///< of the noise
    std::string validate() const;
};

struct CircleSimulation {
    model::CircularTrace trace;       ///< what a ball-bar at the test centre reads, ccw then cw
    CircularAnalysis analysis;
    std::vector<Eigen::Vector3d> commanded; ///< nominal tool tips, trace order
    std::vector<Eigen::Vector3d> actual;    ///< where the true machine put the tool tip
    double rawMaxUm = 0;              ///< max ‖actual − commanded‖
    double rigidMaxUm = 0;            ///< the same after the best rigid alignment
    std::vector<model::LimitViolation> violations; ///< only with allowOutOfStroke
    double firstViolationDeg = 0;
};

/// Simulate the test on `truth`. Commands come from `compensation` (an identified model) when
/// given, else from nominal inverse kinematics. A circle that leaves the strokes or wrist
/// limits is refused with the first violating angle unless `allowOutOfStroke`.
std::expected<CircleSimulation, SolverError> simulateCircle(const model::Machine& truth,
                                                            const model::Machine* compensation,
                                                            const CircleOptions& options = {});

} // namespace hc::solver

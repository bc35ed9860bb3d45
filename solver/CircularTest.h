#pragma once

// Circular test on the virtual prototype (conventions §5 `circle`), before compensation
// (nominal commands) or after (commands from an identified model).

#include "model/CircularTrace.h"
#include "model/Kinematics.h"
#include "solver/CircularAnalysis.h"
#include "solver/Prototype.h"

#include <expected>
#include <optional>
#include <vector>

namespace hc::solver {

struct CircleOptions {
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1550); ///< test centre (instrument centre ball)
    double radius = 150.0;
    int points = 360;                 ///< per direction
    ServoMode mode = ServoMode::Actuators;
    bool allowOutOfStroke = false;    ///< simulation only: report instead of refusing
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

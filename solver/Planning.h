#pragma once

// Measurement planning: the paper's hemisphere plan, an optimal (D-optimal) plan and a task plan
// (I-optimal on the task region: the circular test), with the observability indices O1–O5 of
// any plan.

#include "model/Kinematics.h"
#include "solver/CircularTest.h"
#include "solver/Prototype.h"
#include "solver/SolverError.h"

#include <atomic>
#include <cstdint>
#include <expected>
#include <optional>
#include <vector>

namespace hc::solver {

enum class PlanKind { Paper, Optimal, Task };

/// What the task plan aims at: the circular test after calibration, with the noise of the
/// session that will identify the machine (and the error bounds, for the predicted figures).
struct TaskOptions {
    CircleOptions circle = [] {
        CircleOptions c;
        c.points = 90; // samples of the task's radial deviation
        return c;
    }();
    NoiseOptions noise;
    ErrorBounds bounds;
    int maxPasses = 20; ///< exchange passes over the chosen poses
};

struct PlanOptions {
    PlanKind kind = PlanKind::Paper;
    int points = 32;
    double radius = 150.0;                          ///< mm
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal ball-bar centre
    double tiltLimitDeg = 30.0;
    int candidates = 2000;                          ///< pool size for the optimal and task plans
    TaskOptions task;                               ///< the task plan's region and noise
    std::uint64_t seed = 1;                         ///< candidate pool
    const std::atomic_bool* cancel = nullptr;       ///< the optimal plan stops when set (error "cancelled")
    std::string validate() const;                   ///< empty when valid
};

/// Observability of a plan from the scaled stage-1 Jacobian at zero errors (analysis.md).
struct ObservabilityIndices {
    int rank = 0;
    std::vector<double> singularValues;
    double O1 = 0, O2 = 0, O3 = 0, O4 = 0, O5 = 0;
};

/// What the task plan predicts for its task.
struct TaskFigures {
    double criterionUm2 = 0;      ///< mean variance of the centred radial deviation (µm²), kept by low-rank updates
    int exchanges = 0;            ///< poses exchanged after the D-optimal start
    int passes = 0;
    double startCriterionUm2 = 0; ///< the D-optimal start's
    double gMedianUm = 0, gP95Um = 0; ///< predicted G after calibration (predictAccuracy, 4000 draws)
};

struct MeasurementPlan {
    std::vector<TargetPose> poses;
    std::vector<model::JointReadings> readings; ///< nominal IK of each pose
    ObservabilityIndices indices;
    std::vector<std::string> notes; ///< poses adjusted to stay within the limits, and why
    std::optional<TaskFigures> task; ///< the task plan's
};

/// Every pose is within the strokes and wrist limits; a plan that cannot be filled is an error.
std::expected<MeasurementPlan, SolverError> planMeasurements(const model::MachineGeometry& geometry,
                                                             const PlanOptions& options);

/// The scaled stage-1 Jacobian at zero errors (µm per arcsec / µm; rows: poses, columns: the 23
/// serial errors then δc): the matrix the observability indices and the prediction are built on.
Eigen::MatrixXd stage1Jacobian(const model::MachineGeometry& geometry, const std::vector<model::JointReadings>& readings,
                               const Eigen::Vector3d& centre);

/// Observability of nominal readings `readings` for one ball-bar centre.
ObservabilityIndices observability(const model::MachineGeometry& geometry,
                                   const std::vector<model::JointReadings>& readings,
                                   const Eigen::Vector3d& centre, double rankTolerance = 1e-6);

} // namespace hc::solver

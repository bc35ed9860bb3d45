#pragma once

// Measurement planning: the paper's hemisphere plan and an optimal (D-optimal) plan, with the
// observability indices O1–O5 of any plan.

#include "model/Kinematics.h"
#include "solver/Prototype.h"
#include "solver/SolverError.h"

#include <atomic>
#include <cstdint>
#include <expected>
#include <vector>

namespace hc::solver {

enum class PlanKind { Paper, Optimal };

struct PlanOptions {
    PlanKind kind = PlanKind::Paper;
    int points = 32;
    double radius = 150.0;                          ///< mm
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1500); ///< nominal ball-bar centre
    double tiltLimitDeg = 30.0;
    int candidates = 2000;                          ///< pool size for the optimal plan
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

struct MeasurementPlan {
    std::vector<TargetPose> poses;
    std::vector<model::JointReadings> readings; ///< nominal IK of each pose
    ObservabilityIndices indices;
    std::vector<std::string> notes; ///< poses adjusted to stay within the limits, and why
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

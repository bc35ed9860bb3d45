#pragma once

// Accuracy predicted before measuring (machine-io §2): the ISO G of the default circular test
// after calibrating with a plan, from the two-stage identification linearised at the nominal.

#include "solver/CircularTest.h"
#include "solver/MonteCarlo.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"

#include <cstdint>
#include <expected>
#include <vector>

namespace hc::solver {

struct PredictionOptions {
    /// Ball-bar and actuator noise (uniform ±a or Gaussian σ = a), as in a simulated session.
    /// Angle and linear encoder noise of the central leg are not part of the prediction.
    NoiseOptions noise;
    /// The machine's errors before calibration, uniform within these bounds: the part of them
    /// that the plan cannot identify stays after calibration. Zero bounds: noise only.
    ErrorBounds bounds;
    CircleOptions circle;           ///< the test predicted (default: conventions §5)
    int samples = 4000;             ///< draws of the linearised estimation error
    std::uint64_t seed = 1;
    double rankTolerance = 1e-6;    ///< as the identification's
    std::string validate() const;
};

struct AccuracyPrediction {
    double gMedianUm = 0, gP95Um = 0; ///< G after calibration
    double sigmaG = 0;                ///< standard deviation of the sampled G (µm)
    int stage1Rank = 0, stage2Rank = 0;
};

/// Predicted G after calibrating with nominal readings `readings` at the ball-bar centre
/// `centre`. The estimation error of both stages is linear in the errors and the noise to first
/// order: stage 1 e₁ = (I − P₁) δ₁ − J₁⁺ ε_b, stage 2 e_L = (I − P₂) δ_L − J₂⁺ (J_p e₁ + ε_a) with
/// the minimum-norm pseudo-inverses, J_p the stage-1 model's effect on the actuator readings
/// through the platform pose. The compensated circle's radial deviations are linear in e (the
/// tool-tip error at the commanded axes, less the least-squares centre); G is the range of each
/// draw of (δ, ε_b, ε_a) from their own distributions, and the median and 95th percentile of G are
/// reported.
std::expected<AccuracyPrediction, SolverError> predictAccuracy(const model::MachineGeometry& geometry,
                                                               const std::vector<model::JointReadings>& readings,
                                                               const Eigen::Vector3d& centre,
                                                               const PredictionOptions& options = {});

/// The linearisation of one pose at the nominal, shared by the prediction and the task plan
/// (µm per arcsec / µm): the stage-1 row (ball-bar length per serial error and δc), the
/// actuator readings per leg error, and the actuator readings per stage-1 error through the
/// platform pose the stage-1 model gives (central differences; the δc columns are zero).
struct PoseLinearisation {
    Eigen::Matrix<double, 1, model::kStage1Count> stage1;
    Eigen::Matrix<double, 3, model::kLegCount> legs;
    Eigen::Matrix<double, 3, model::kStage1Count> platform;
};
PoseLinearisation linearisePose(const model::Machine& nominal, const model::JointReadings& readings, const Eigen::Vector3d& centre);

/// The compensated circle's radial deviation (µm) per error of the machine (N × 47, catalogue
/// order, δc columns zero) at the commanded axes, less its least-squares centre and mean: the
/// error that matters on the circular test.
std::expected<Eigen::MatrixXd, SolverError> circleTaskMap(const model::MachineGeometry& geometry, const CircleOptions& circle);

/// The tool-tip error (µm, three rows x y z per pose) per error of the machine (3N × 47, as
/// circleTaskMap) at the commanded axes of each pose, less the best rigid motion of the whole set
/// (linearised: a translation and a small rotation about the poses' centroid, least squares): the
/// error a work piece set up on the machine sees. Every pose must be within the limits.
std::expected<Eigen::MatrixXd, SolverError> rigidTaskMap(const model::MachineGeometry& geometry, const std::vector<TargetPose>& poses);

/// Predicted largest rigid-aligned 3-D tool-tip error over a rigidTaskMap's poses after
/// calibrating with `readings` (median and 95th percentile of draws as predictAccuracy's).
struct RigidErrorPrediction {
    double medianUm = 0, p95Um = 0;
};
std::expected<RigidErrorPrediction, SolverError> predictRigidError(const model::MachineGeometry& geometry,
                                                                  const std::vector<model::JointReadings>& readings,
                                                                  const Eigen::Vector3d& centre, const Eigen::MatrixXd& rigidMap,
                                                                  const PredictionOptions& options = {});

/// A task map T (rows × 47) composed with the two-stage estimation error: `task` = T S, with
/// e = S u, u = [δ (47), ε_b (n), ε_a (3n)] as in predictAccuracy.
struct ErrorPropagation {
    Eigen::MatrixXd task;
    int stage1Rank = 0, stage2Rank = 0;
};
std::expected<ErrorPropagation, SolverError> propagateErrors(const model::MachineGeometry& geometry,
                                                             const std::vector<model::JointReadings>& readings,
                                                             const Eigen::Vector3d& centre, const Eigen::MatrixXd& taskMap,
                                                             double rankTolerance = 1e-6);

/// Mean variance (µm²) over the task map's rows of the task error after calibration, from
/// scratch (minimum-norm pseudo-inverses): `noiseUm2` from the ball-bar and actuator noise (the
/// task plan's criterion), `unidentifiedUm2` from the part of uniform errors within `bounds`
/// that no plan identifies.
struct TaskVariance {
    double noiseUm2 = 0, unidentifiedUm2 = 0;
    int stage1Rank = 0, stage2Rank = 0;
};
std::expected<TaskVariance, SolverError> taskVariance(const model::MachineGeometry& geometry,
                                                      const std::vector<model::JointReadings>& readings,
                                                      const Eigen::Vector3d& centre, const Eigen::MatrixXd& taskMap,
                                                      const NoiseOptions& noise, const ErrorBounds& bounds = {},
                                                      double rankTolerance = 1e-6);

struct TargetSearch {
    MeasurementPlan plan;
    AccuracyPrediction prediction;
    int evaluations = 0;            ///< plans predicted
};

/// The smallest pose count in [plan.points's lower limit 20, maxPoints] whose predicted p95 is at
/// most `targetP95Um`, by bisection on the pose count (the prediction falls with the pose count
/// as ~1/√n; each bisection step plans and predicts once). Error when even `maxPoints` poses miss
/// the target.
std::expected<TargetSearch, SolverError> smallestPlanForTarget(const model::MachineGeometry& geometry, PlanOptions plan,
                                                               const PredictionOptions& options, double targetP95Um,
                                                               int maxPoints = 200);

} // namespace hc::solver

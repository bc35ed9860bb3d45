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

/// A part of the work the task plan aims at. Circle: the radial deviation of a circular test
/// after removing its least-squares circle. Box and Poses: the 3-D tool-tip error at the
/// region's poses after the best rigid set-up of the whole region (a work piece aligned on the
/// machine), a box sampled at random within its tilt cone or given poses (a tool path, sampled).
struct TaskRegion {
    enum class Kind { Circle, Box, Poses };
    Kind kind = Kind::Circle;
    double weight = 1.0; ///< share of the criterion (relative to the other regions')
    CircleOptions circle = [] {
        CircleOptions c;
        c.points = 90; // samples of the task's radial deviation
        return c;
    }();
    Eigen::Vector3d boxMin = Eigen::Vector3d(-100, -100, 1450), boxMax = Eigen::Vector3d(100, 100, 1600); ///< mm
    double boxTiltDeg = 0;  ///< the box's tool directions: within this of vertical
    int samples = 240;      ///< box poses drawn (reachable ones kept); tool-path poses kept at most
    std::uint64_t seed = 1; ///< of the box's poses
    std::vector<TargetPose> poses; ///< Poses: the region (e.g. a tool path's points in frame A)
    std::string validate() const;  ///< empty when valid
};

/// What the task plan aims at: the circular test after calibration (or the regions), with the
/// noise of the session that will identify the machine (and the error bounds, for the predicted
/// figures).
struct TaskOptions {
    CircleOptions circle = TaskRegion{}.circle; ///< the default task: the default circular test
    std::vector<TaskRegion> regions;            ///< empty: `circle` alone
    NoiseOptions noise;
    ErrorBounds bounds;
    int maxPasses = 20; ///< exchange passes over the chosen poses
    /// Task poses whose projections onto the ball-bar sphere join the candidate pool (tool as in
    /// the task and tilted by half and all of the limit four ways); 0: the random pool only.
    int nearCandidates = 0;
    /// After the exchange over the pool, rounds of the continuous refinement (each pose in turn
    /// replaced by the best of its small moves on its sphere, tip or tool turned by the step,
    /// within the same limits, when the criterion drops; the step halves after a round without
    /// gain, down to 1/32 of refineStepDeg); 0: the pool's plan as it is.
    int refineRounds = 64;
    double refineStepDeg = 4.0;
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
    /// The ball-bars the optimal and task plans may use (mm; a QC10 ships 100, 150 and 300):
    /// empty or one length: `radius` (or that length) alone. With several, the candidate pool
    /// holds `candidates` poses on each bar's sphere and the plan over all of them is kept only
    /// when it predicts a smaller p95 of G than the best plan on a single one of the bars
    /// (MeasurementPlan::bars). The paper plan takes one bar.
    std::vector<double> bars;
    const std::atomic_bool* cancel = nullptr;       ///< the optimal plan stops when set (error "cancelled")
    std::string validate() const;                   ///< empty when valid
};

/// Observability of a plan from the scaled stage-1 Jacobian at zero errors (analysis.md).
struct ObservabilityIndices {
    int rank = 0;
    std::vector<double> singularValues;
    double O1 = 0, O2 = 0, O3 = 0, O4 = 0, O5 = 0;
};

/// A task region's predicted figures after calibrating with the plan (linearised, 4000 draws):
/// G for a circle, the largest rigid-aligned 3-D tool-tip error over the region's poses else.
struct TaskRegionFigures {
    TaskRegion::Kind kind = TaskRegion::Kind::Circle;
    double weight = 1;
    int poses = 0;              ///< task poses the region was sampled to
    double criterionUm2 = 0;    ///< mean variance of its error (per radial sample / per pose in 3-D)
    double medianUm = 0, p95Um = 0;
};

/// What the task plan predicts for its task.
struct TaskFigures {
    double criterionUm2 = 0;      ///< mean variance of the centred radial deviation (µm²), kept by low-rank updates
    int exchanges = 0;            ///< poses exchanged after the D-optimal start
    int passes = 0;
    double startCriterionUm2 = 0; ///< the D-optimal start's
    double poolCriterionUm2 = 0;  ///< after the exchange over the pool (before the refinement; what taskCriterionBound bounds)
    int refinedMoves = 0;         ///< pose moves the refinement kept
    int refineRounds = 0;
    double gMedianUm = 0, gP95Um = 0; ///< predicted G of the default circular test (TaskOptions::circle) after calibration
    std::vector<TaskRegionFigures> regions; ///< the task's regions (the circle alone by default)
};

/// How a plan offered several bars chose between them: the predicted G (default circular test,
/// the task options' noise and error bounds) of the best single-bar plan and of the plan across
/// the bars; the plan kept is the multi-bar one only when its p95 is smaller.
struct BarChoice {
    std::vector<double> offeredMm;     ///< the bars offered, ascending
    double singleBarMm = 0;            ///< the best single bar
    double singleGMedianUm = 0, singleGP95Um = 0;
    double multiGMedianUm = 0, multiGP95Um = 0;
    bool multiBar = false;             ///< the plan kept is the one across the bars
};

struct MeasurementPlan {
    std::vector<TargetPose> poses;
    std::vector<model::JointReadings> readings; ///< nominal IK of each pose
    std::vector<double> barLengths;             ///< each pose's ball-bar length (mm, the sphere it lies on)
    std::optional<BarChoice> bars;              ///< when several bars were offered
    ObservabilityIndices indices;
    std::vector<std::string> notes; ///< poses adjusted to stay within the limits, and why
    std::optional<TaskFigures> task; ///< the task plan's
};

/// The distinct bar lengths of `options` (ascending): `bars`, or `radius` alone.
std::vector<double> planBars(const PlanOptions& options);

/// A session measured (or simulated) on `plan`: when several bars were offered, each measurement
/// names its pose's bar and the session's nominal length is the first pose's (as `simulate`
/// writes it); otherwise the session is left as it is.
void attachPlanBars(const MeasurementPlan& plan, model::MeasurementSession& session);

/// Every pose is within the strokes and wrist limits; a plan that cannot be filled is an error.
std::expected<MeasurementPlan, SolverError> planMeasurements(const model::MachineGeometry& geometry,
                                                             const PlanOptions& options);

/// The scaled stage-1 Jacobian at zero errors (µm per arcsec / µm; rows: poses, columns: the 23
/// serial errors then δc): the matrix the observability indices and the prediction are built on.
Eigen::MatrixXd stage1Jacobian(const model::MachineGeometry& geometry, const std::vector<model::JointReadings>& readings,
                               const Eigen::Vector3d& centre);

/// The poses a task region is sampled to, all within the machine's limits: the circle's points
/// (tool vertical), the box's reachable draws, the given poses' reachable ones (at most
/// `samples`, evenly spread over the list). Error when none is reachable.
std::expected<std::vector<TargetPose>, SolverError> taskRegionPoses(const model::MachineGeometry& geometry, const TaskRegion& region);

/// A lower bound of the task criterion (TaskFigures::criterionUm2, µm²) over every plan of
/// `options.points` poses from the task plan's candidate pool: the two-stage estimate is linear
/// and unbiased, so (Gauss–Markov) its covariance is no smaller than that of the best linear
/// unbiased estimate of both stages together, and the joint estimate's criterion tr(W M⁻¹) is
/// convex in the poses' weights; its minimum over real weights w ≥ 0, Σw = points (any plan is
/// one such w) is bounded from below at every iterate of the multiplicative algorithm by the
/// gradient inequality. Stops when the relaxed value is within 0.1 % of the bound.
struct TaskCriterionBound {
    double lowerUm2 = 0;   ///< certified: no plan of `points` poses from the pool has a smaller criterion
    double relaxedUm2 = 0; ///< the relaxation at the last weights (≥ its minimum ≥ lowerUm2)
    int iterations = 0;
    int support = 0;       ///< candidates holding more than 1 % of a pose
};
std::expected<TaskCriterionBound, SolverError> taskCriterionBound(const model::MachineGeometry& geometry, const PlanOptions& options,
                                                                  int maxIterations = 2000);

/// Observability of nominal readings `readings` for one ball-bar centre.
ObservabilityIndices observability(const model::MachineGeometry& geometry,
                                   const std::vector<model::JointReadings>& readings,
                                   const Eigen::Vector3d& centre, double rankTolerance = 1e-6);

} // namespace hc::solver

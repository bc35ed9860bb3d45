#pragma once

// Measurement programs (machine-io §2): a plan's poses as an axis program on the nominal model,
// in a short-travel order, with the ball-bar attached along every transit.

#include "model/AxisProgram.h"
#include "solver/Planning.h"
#include "solver/SolverError.h"

#include <Eigen/Core>

#include <expected>
#include <string>
#include <vector>

namespace hc::solver {

/// The machine-profile fields of a measurement program and the transit tolerance.
struct ProgramOptions {
    double dwellSeconds = 2.0;       ///< G04 at each pose
    double rangeMm = 0.5;            ///< |centre→tip| stays within this of the bar length on every transit
    double feedMmPerMin = 1000.0;    ///< tool-tip feed of the transits (inverse-time F from it)
    std::string captureCode = "M100"; ///< the M word that makes the instrument record a pose
    model::RapidRates rapid;         ///< the axes' rates: a block never asks more of an axis
    int checkPoints = 31;            ///< interior points checked on each output segment
    std::string validate() const;    ///< empty when usable
};

/// One pose of the program, in run order.
struct ProgramPose {
    int planIndex = 0;               ///< 0-based index of the pose in the plan
    TargetPose pose;                 ///< tool tip (mm) and approach
    model::JointReadings readings;   ///< nominal readings (rad/mm), θ4 as commanded (unwrapped)
    model::AxisValues axes;          ///< the commanded axis values
    double barMm = 0;                ///< the ball-bar the pose is measured with
};

struct MeasurementProgram {
    std::vector<model::AxisBlock> blocks; ///< the program body (no header, no M30)
    std::vector<ProgramPose> poses;       ///< run order; "(pose k)" is poses[k-1]
    /// Tool-tip path after the first operator stop: the transits with the ball-bar attached and,
    /// on several bars, each bar change's rapid from the last pose on one bar to the first on the
    /// next (the tip's path under linear interpolation of the axis words).
    double pathMm = 0;
    /// Feed blocks, dwells, captures and the bar changes' rapids: the run after the first operator
    /// stop (the first rapid starts from wherever the machine is). The operator stops (M00) last
    /// as long as the operator needs and are not in it: see barChanges and operatorStops.
    double runSeconds = 0;
    int barChanges = 0;                   ///< bar changes (each: M00 remove, a rapid, M00 change to)
    int operatorStops = 0;                ///< M00 blocks: attach the (first) bar, and two per bar change
    double barChangePathMm = 0;           ///< the part of pathMm on the bar changes' rapids
    double barChangeSeconds = 0;          ///< the part of runSeconds on the bar changes' rapids
    int motionBlocks = 0;
    int insertedBlocks = 0;               ///< intermediate transit blocks
    int detours = 0;                      ///< transits routed over the top of the sphere (a direct one left the limits)
    double maxRangeDeviationMm = 0;       ///< largest ||centre→tip| − bar| found on the checked motion
    double travelMetric = 0;              ///< the ordering metric of the chosen order
    double nearestNeighbourMetric = 0;    ///< the same for the plain nearest-neighbour order
};

/// Axis-travel distance between two poses used for ordering: Σ|Δd_i| (mm) + L2·(|Δθ4| + |Δθ5|)
/// (deg as the tip's arc at the tool length; Δθ4 taken mod 360°).
double axisTravel(const model::MachineGeometry& geometry, const model::AxisValues& a, const model::AxisValues& b);

/// A short open path through the points (nearest neighbour from several starts, then 2-opt on
/// `distance`): the visiting order, indices into 0..n-1.
std::vector<int> shortTravelOrder(const std::vector<model::AxisValues>& axes, const model::MachineGeometry& geometry);

/// The program of `plan` on the nominal model of `geometry` with the ball-bar centre `centre`
/// and bar length `barLengthMm`. Blocks: a rapid to pose 1 (nothing attached yet), `M00 (attach
/// the ball-bar)`, then per pose the motion blocks, `G04 P<dwell>` and the capture code with
/// `(pose k)`. Transits follow the sphere (great circle of the tip about the centre, tool axis by
/// spherical linear interpolation) with blocks inserted by bisection until linear interpolation of
/// the axis words keeps the tip within `rangeMm` of the bar length at every checked point (99 % of
/// it, for the rounding of the words and between the checked points). The strokes and the wrist
/// limit are bounds on the axis words themselves, so a block whose ends are within them stays
/// within them all along its interpolation: every block is checked. A transit that would leave
/// the strokes or the wrist limit goes over the top of the sphere (tip above the centre, tool
/// vertical) instead; one that still cannot, or cannot be kept in range, is an error naming the
/// poses. A plan on several bars (MeasurementPlan::barLengths) runs bar by bar, shortest bar
/// first, each group in its own short-travel order and every transit kept within range of its
/// own bar; between two groups `M00 (remove the L mm bar)`, a rapid to the next group's first
/// pose and `M00 (change to the L' mm bar)`. `barLengthMm` is the bar of a plan without lengths.
std::expected<MeasurementProgram, SolverError> buildMeasurementProgram(const model::MachineGeometry& geometry,
                                                                       const MeasurementPlan& plan,
                                                                       const Eigen::Vector3d& centre, double barLengthMm,
                                                                       const ProgramOptions& options = {});

} // namespace hc::solver

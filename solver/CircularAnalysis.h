#pragma once

// ISO 230-4 analysis of a circular-test trace (analysis.md, "Circular test").

#include "model/CircularTrace.h"
#include "solver/SolverError.h"

#include <Eigen/Core>

#include <expected>
#include <span>
#include <vector>

namespace hc::solver {

/// Geometric least-squares circle: minimise Σ (‖p_k − c‖ − r)² (Gauss–Newton from the
/// algebraic fit). Correct on arcs from 180° to 360°.
struct CircleFit {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0;
    int iterations = 0;
    bool converged = false;
};
std::expected<CircleFit, SolverError> fitCircle(std::span<const Eigen::Vector2d> points);

/// Minimum-zone circular deviation: the centre minimising max − min of the radii, i.e. the two
/// concentric circles of least radial separation that enclose the points. Returns the
/// deviation in the units of the points, and the centre. Sequential linear programming from
/// `start`: each step solves the linear programme in the radii linearised about the current
/// centre exactly, by constraint generation over a small working set of extreme points (linear
/// time per step in practice), and the iteration ends where that programme offers no further
/// gain, which is the optimality (KKT) condition of the minimum zone itself. `optimal` says
/// that it ended there. Fewer than 3 points, non-finite input or a point on a centre:
/// `start`, the spread about it and `optimal` false.
struct MinimumZone {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double deviation = 0;
    bool optimal = false;
    int iterations = 0;  ///< linearisations
    double gain = 0;     ///< relative gain the last linearisation offered (≤ 1e-10 when optimal)
};
MinimumZone minimumZone(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& start);

/// Figures of one direction (µm).
struct DirectionFigures {
    model::Direction direction = model::Direction::Ccw;
    int samples = 0;
    double spanDeg = 0;             ///< angular span covered: 360° − the largest gap between sample angles
    double G_um = 0;                ///< circular deviation about the LSQ centre
    double minimumZoneG_um = 0;
    double F_max_um = 0, F_min_um = 0; ///< radial deviation about the nominal centre
    Eigen::Vector2d centreOffsetUm = Eigen::Vector2d::Zero(); ///< LSQ centre − nominal centre
    double fittedRadiusMm = 0;
};

/// ISO 230-4 figures of a trace.
struct CircularAnalysis {
    std::vector<DirectionFigures> directions;  ///< ccw first, then cw (those present)
    double G_um = 0;                 ///< the larger of the directions' G
    double G_bidirectional_um = 0;   ///< about one LSQ centre of both directions
    double minimumZoneG_um = 0;      ///< the larger of the directions' minimum-zone G
    double F_max_um = 0, F_min_um = 0;
    Eigen::Vector2d centreOffsetUm = Eigen::Vector2d::Zero(); ///< common LSQ centre − nominal
    double hysteresis_um = 0;        ///< H, 0 when only one direction
    int samples = 0;
};

/// Analyse a trace; needs at least 8 samples per direction over ≥ 180°. Hysteresis compares the
/// radial readings (about the nominal centre) of both directions, each interpolated linearly
/// over the arc both cover, at every sample angle of either.
std::expected<CircularAnalysis, SolverError> analyseTrace(const model::CircularTrace& trace);

/// In-plane points (mm, relative to the nominal centre) of the samples of one direction.
std::vector<Eigen::Vector2d> tracePoints(const model::CircularTrace& trace, model::Direction direction);

/// Best rigid motion (Eigen::umeyama without scaling) of `actual` onto `commanded`; returns the largest
/// remaining distance (same units) and the rotation/translation, R·actual + t ≈ commanded.
/// A reflection is never returned (det R = +1). Empty or unequal-sized inputs: identity and
/// NaN errors. With fewer than 3 non-collinear points the rotation is not unique; one minimiser
/// is returned and the errors are still the smallest possible.
struct RigidAlignment {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    double maxError = 0;
    double rmsError = 0;
};
RigidAlignment alignRigidly(std::span<const Eigen::Vector3d> actual, std::span<const Eigen::Vector3d> commanded);

} // namespace hc::solver

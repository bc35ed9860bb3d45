#pragma once

// Comparing two calibrations of one machine (issue 12, "Machine history"). The raw parameters
// cannot be compared: each estimate is one minimum-norm representative of what its session
// determines. What can be compared is what they predict over the workspace: the actuator
// readings at the same encoder readings, and the tool-tip positions after the best rigid
// alignment (ball-bar lengths fix the tool tip only up to a rigid motion). Each prediction's
// uncertainty comes from its calibration's covariance, linearised at its estimate on its own
// session (the store keeps only the 1σ, not the covariance).

#include "model/ErrorParameters.h"
#include "model/Geometry.h"
#include "model/Kinematics.h"
#include "model/Measurement.h"
#include "solver/CircularAnalysis.h"
#include "solver/SolverError.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <expected>
#include <string>
#include <vector>

namespace hc::solver {

// The rigid alignment is solver::alignRigidly (CircularAnalysis.h), as for the circular test's
// rigid-aligned tool-tip error.
/// A calibration's covariance (catalogue order, arcsec / µm squared), recomputed from its session
/// by linearising both stages at its estimate: stage 1 σ̂₁² J₁⁺J₁⁺ᵀ (minimum-norm
/// pseudo-inverse, the identification's rank rule), stage 2 the leg errors' J₂⁺ with the
/// actuator noise σ̂₂ and stage 1's error carried through the platform pose. σ̂ from the
/// residuals at the estimate.
struct CalibrationCovariance {
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(model::kParameterCount, model::kParameterCount);
    /// The parts from the ball-bar noise (σ̂₁) and from the actuator noise (σ̂₂): their sum is `covariance`.
    Eigen::MatrixXd fromBallbar, fromActuators;
    int stage1Rank = 0, stage2Rank = 0;
    double sigmaHat1Um = 0, sigmaHat2Um = 0;
    int degreesOfFreedom1 = 0, degreesOfFreedom2 = 0; ///< of σ̂₁, σ̂₂: residuals less rank
    int poses = 0;
};
std::expected<CalibrationCovariance, SolverError> linearisedCovariance(const model::MachineGeometry& geometry,
                                                                       const model::ErrorParameters& estimate,
                                                                       const model::MeasurementSession& session,
                                                                       const std::vector<int>& excludedRows = {},
                                                                       double rankTolerance = 1e-6);

/// The workspace the predictions are compared over: a box of tool-tip positions around `centre`
/// (nx × ny × nz points), each with a vertical tool and tilted by `tiltDeg` towards ±x and ±y;
/// the poses the nominal machine cannot reach (strokes, wrist) are left out.
struct WorkspaceGrid {
    Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 1550);
    Eigen::Vector3d halfSizeMm = Eigen::Vector3d(200, 200, 100);
    int nx = 5, ny = 5, nz = 3;
    double tiltDeg = 20.0;
    std::string validate() const;
};
std::vector<model::JointReadings> workspacePoses(const model::MachineGeometry& geometry, const WorkspaceGrid& grid);

/// A stored calibration as the comparison takes it.
struct ComparedCalibration {
    model::ErrorParameters estimate;
    model::MeasurementSession session; ///< the session it was identified from
    std::vector<int> excludedRows;     ///< 1-based rows left out of its fit
};

/// When a difference exceeds the uncertainty: the largest |B − A| / σ over every quantity and
/// pose is compared with its `confidence` quantile under "the same machine" (both predictions
/// drawn from their linearised distributions, `draws` times from `seed`, each σ̂ drawn from its
/// χ² with its degrees of freedom: stage 1 has few): a simultaneous bound, as a per-point k = 3
/// would flag some point of a large grid by chance.
struct ComparisonOptions {
    WorkspaceGrid grid;
    double confidence = 0.99;
    int draws = 2000;
    std::uint64_t seed = 1;
    double rankTolerance = 1e-6;
    std::string validate() const;
};

/// One predicted quantity over the grid (µm): d1 d2 d3, or the tool tip's x y z after alignment.
struct ComparedQuantity {
    std::string name;
    double maxUm = 0;           ///< max |B − A|
    double rmsUm = 0;
    double maxSigmaUm = 0;      ///< the largest combined 1σ over the grid
    double maxRatio = 0;        ///< max |B − A| / combined σ over the grid
    bool exceeds = false;       ///< maxRatio beyond the simultaneous bound
};

struct ComparisonPose {
    model::JointReadings readings;
    Eigen::Vector3d tipMm;                  ///< nominal tool tip
    Eigen::Vector3d actuatorDifferenceUm;   ///< B − A
    Eigen::Vector3d tipDifferenceUm;        ///< B aligned onto A, minus A
    Eigen::Vector3d actuatorSigmaUm, tipSigmaUm; ///< combined 1σ of the differences
};

struct CalibrationComparisonResult {
    std::vector<ComparisonPose> poses;
    std::array<ComparedQuantity, 3> actuators, tip;
    RigidAlignment alignment;               ///< B's tool tips onto A's (t, errors in µm)
    double rotationArcsec = 0;              ///< the alignment's rotation angle
    CalibrationCovariance covarianceA, covarianceB;
    double confidence = 0.99;
    double bound = 0;                       ///< the simultaneous bound on |B − A| / σ at that confidence
    bool exceeds = false;                   ///< any quantity exceeds
};

/// Compare calibration `b` with `a` of the machine of nominal `geometry` over the grid's poses:
/// the differences of the predictions and their combined uncertainty (independent sessions:
/// Σ = F_A C_A F_Aᵀ + F_B C_B F_Bᵀ, each F the predictions' Jacobian at that estimate; for the
/// tool tip projected off the rigid motions the alignment removes).
std::expected<CalibrationComparisonResult, SolverError> compareCalibrations(const model::MachineGeometry& geometry,
                                                                            const ComparedCalibration& a,
                                                                            const ComparedCalibration& b,
                                                                            const ComparisonOptions& options = {});

} // namespace hc::solver

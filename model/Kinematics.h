#pragma once

// Double-precision kinematics of the hybrid machine on top of the templated chain in
// SerialChain.h: forward kinematics, closed-form and compensated inverse kinematics,
// actuator readings (Eq. 12), parallel forward kinematics, limits and Jacobians.

#include "model/ErrorParameters.h"
#include "model/Geometry.h"
#include "model/SerialChain.h"

#include <Eigen/Core>

#include <expected>
#include <optional>
#include <string>
#include <vector>

namespace hc::model {

/// A machine: nominal geometry plus its error parameters (an immutable description).
struct Machine {
    MachineGeometry geometry;
    ErrorParameters errors;
};

/// Encoder readings of the serial chain: θ1, θ2 (rad), t3 (mm), θ4, θ5 (rad).
using JointReadings = Eigen::Matrix<double, 5, 1>;

struct ToolPose {
    Eigen::Vector3d q;  ///< tool tip (mm)
    Eigen::Vector3d w;  ///< approach vector (unit)
    Eigen::Matrix3d R;  ///< full orientation of the tool frame
};

/// Why a kinematic computation could not give an answer.
struct ModelError {
    enum class Code { InvalidInput, Unreachable, NoConvergence, OutsideWorkspace };
    Code code = Code::InvalidInput;
    std::string message;
};

enum class Branch { Positive, Negative }; ///< θ5 ≥ 0 (default) or θ5 < 0 (θ4 + 180°)

struct IkOptions {
    Branch branch = Branch::Positive;
    double preferredTheta4 = 0.0;    ///< rad; used where θ4 is free (sin θ5 ≈ 0)
    double positionTolerance = 1e-9; ///< mm, compensated IK
    double approachTolerance = 1e-10;
    int maxIterations = 30;
    /// Compensated minus nominal joints of a nearby pose (IkSolution::correction): the refinement
    /// starts from the nominal solution plus it (one Newton step fewer along a path), and from
    /// the nominal solution alone when that does not reach the requested branch.
    std::optional<JointReadings> seedCorrection;
};

/// One violated limit: which, the value and the allowed range, and by how much it is exceeded.
struct LimitViolation {
    std::string limit; ///< "d1", "d2", "d3" (mm) or "theta5" (deg)
    double value = 0;
    double min = 0;
    double max = 0;
    double excess = 0; ///< distance outside [min, max], same unit as value
};

struct IkSolution {
    JointReadings joints;          ///< encoder readings to command
    Eigen::Vector3d actuators;     ///< actuator readings to command (mm)
    std::vector<LimitViolation> violations;
    int iterations = 0;
    double positionError = 0;      ///< mm, achieved on the model
    double approachError = 0;
    JointReadings correction = JointReadings::Zero(); ///< joints minus the nominal solution (θ4 wrapped): a seed for a nearby pose
};

struct ParallelSolution {
    Eigen::Vector3d centralLeg;    ///< central-leg readings θ1, θ2 (rad), t3 (mm)
    int iterations = 0;
    double residual = 0;           ///< max |actuator reading − target| (mm)
};

/// Tool pose by successive screw displacements (Eq. 2) with the actual axes of Table 2.
ToolPose forwardKinematics(const Machine& machine, const JointReadings& readings);
/// Platform pose from the central-leg readings θ1, θ2, t3 (Eq. 12).
RigidTransform<double> platformPose(const Machine& machine, const JointReadings& readings);
/// Actuator encoder readings d1..d3 (mm) for the central-leg readings in `readings` (Eq. 12).
Eigen::Vector3d actuatorReadings(const Machine& machine, const JointReadings& readings);
Eigen::Vector3d actuatorReadings(const Machine& machine, const RigidTransform<double>& platform);

/// Closed-form nominal inverse kinematics (Eqs. 3–11) for tool tip q and unit approach w.
std::expected<JointReadings, ModelError> nominalInverseKinematics(const MachineGeometry& geometry,
                                                                  const Eigen::Vector3d& q,
                                                                  const Eigen::Vector3d& w,
                                                                  const IkOptions& options = {});

/// Inverse kinematics on the erroneous model: Gauss–Newton from the closed-form seed, then
/// the actuator readings from the model's legs. Fails rather than returning a wrong answer.
/// The requested branch is kept (θ5 ≥ 0 or < 0) wherever a solution on it exists. Within the
/// errors' reach of the singularity (|θ5| of a few arc seconds to arc minutes) the errors fix θ4
/// and the sign of θ5: there `preferredTheta4` only seeds the iteration, and the solution
/// returned is the converged one nearest the seed.
std::expected<IkSolution, ModelError> compensatedInverseKinematics(const Machine& machine,
                                                                   const Eigen::Vector3d& q,
                                                                   const Eigen::Vector3d& w,
                                                                   const IkOptions& options = {});

/// Parallel forward kinematics: actuator readings → central-leg readings θ1, θ2, t3 by Newton
/// to ≤ 1e-9 mm. Readings outside the stroke or without a solution give an error.
std::expected<ParallelSolution, ModelError> parallelForwardKinematics(
    const Machine& machine, const Eigen::Vector3d& actuators,
    const std::optional<Eigen::Vector3d>& seed = std::nullopt, bool allowOutOfStroke = false);

/// Strokes (actuator readings) and wrist limit |θ5|; empty when all are respected.
std::vector<LimitViolation> checkLimits(const MachineGeometry& geometry, const JointReadings& readings,
                                        const Eigen::Vector3d& actuators);

/// ∂(q, w)/∂readings: rows q (mm) then w, columns θ1, θ2 (per rad), t3 (per mm), θ4, θ5.
Eigen::Matrix<double, 6, 5> jointJacobian(const Machine& machine, const JointReadings& readings);
/// ∂(q, w)/∂(23 serial errors): rows q (mm) then w, per arcsec or per µm.
Eigen::Matrix<double, 6, kSerialCount> serialParameterJacobian(const Machine& machine,
                                                               const JointReadings& readings);
/// ∂(actuator readings)/∂(21 leg errors) in mm per µm, at the given central-leg readings.
Eigen::Matrix<double, 3, kLegCount> legParameterJacobian(const Machine& machine,
                                                         const JointReadings& readings);

/// Readings in degrees/mm → radians/mm and back (command line and files use degrees).
JointReadings readingsFromDegrees(const Eigen::Matrix<double, 5, 1>& degrees);
Eigen::Matrix<double, 5, 1> readingsToDegrees(const JointReadings& readings);
/// Angle wrapped to (−π, π].
double wrapAngle(double angle);

} // namespace hc::model

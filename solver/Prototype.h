#pragma once

// Virtual prototype: a "true" machine with known errors, and what its sensors would read.

#include "model/Kinematics.h"
#include "model/Measurement.h"
#include "solver/SolverError.h"

#include <Eigen/Core>

#include <cstdint>
#include <expected>
#include <random>
#include <vector>

namespace hc::solver {

/// Error bounds of a random prototype (paper: ±25 arcsec, ±25 µm).
struct ErrorBounds {
    double angleArcsec = 25.0;
    double lengthUm = 25.0;
};

/// All 47 errors uniform in ±bounds.
model::ErrorParameters randomErrors(std::mt19937_64& rng, const ErrorBounds& bounds = {});
/// The paper's Table 4 "assumed" serial and centre errors; leg errors drawn from `seed`.
model::ErrorParameters paperErrors(std::uint64_t seed, const ErrorBounds& bounds = {});

enum class NoiseModel { Uniform, Gaussian };

/// Sensor noise of a simulated session. Uniform: ±a; Gaussian: σ = a.
struct NoiseOptions {
    NoiseModel model = NoiseModel::Uniform;
    double ballbarUm = 0.5;   ///< ball-bar length (QC10 accuracy ±0.5 µm)
    double actuatorUm = 0.5;  ///< actuator encoders
    double encoderArcsec = 0; ///< central-leg and wrist angle encoders
    double linearEncoderUm = 0; ///< central-leg linear encoder t3
};

/// A target pose of the tool: tip position (mm) and unit approach vector.
struct TargetPose {
    Eigen::Vector3d q;
    Eigen::Vector3d w;
};

/// How the machine is driven: the actuators and wrist (platform follows from the true legs),
/// or servoing on the central-leg sensors (the paper's output-shaft measurement).
enum class ServoMode { Actuators, CentralLeg };

/// Where the true machine actually is when commanded with encoder readings `command`
/// (serial readings; in Actuators mode the actuator readings in `actuators` are what is driven).
struct ActualPose {
    model::JointReadings readings; ///< what the serial encoders read at the actual pose
    Eigen::Vector3d actuators;     ///< what the actuator encoders read
    model::ToolPose tool;          ///< the actual tool pose
};
std::expected<ActualPose, SolverError> driveMachine(const model::Machine& truth, const model::JointReadings& command,
                                                    const Eigen::Vector3d& actuators, ServoMode mode,
                                                    const std::optional<Eigen::Vector3d>& seed = std::nullopt);

struct SimulationOptions {
    NoiseOptions noise;
    ServoMode mode = ServoMode::Actuators;
    std::uint64_t seed = 1;
};

/// Simulate a ball-bar session on the true machine: each pose is commanded by nominal inverse
/// kinematics, the machine moves to where its true geometry takes it, and the encoders and the
/// ball-bar (to the true centre c̄ + δc) are read with noise. An unreachable pose is an error.
std::expected<model::MeasurementSession, SolverError> simulateSession(const model::Machine& truth,
                                                                      const Eigen::Vector3d& nominalCentre,
                                                                      const std::vector<TargetPose>& plan,
                                                                      const SimulationOptions& options);

} // namespace hc::solver

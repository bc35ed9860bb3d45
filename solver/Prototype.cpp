#include "solver/Prototype.h"

#include <fmt/format.h>
#include "model/Units.h"

#include <cmath>

namespace hc::solver {

using model::ParameterUnit;

model::ErrorParameters randomErrors(std::mt19937_64& rng, const ErrorBounds& bounds)
{
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    model::ErrorParameters e;
    const auto catalogue = model::parameterCatalogue();
    for (int i = 0; i < model::kParameterCount; ++i) {
        const bool angle = catalogue[static_cast<std::size_t>(i)].unit == ParameterUnit::Arcsec;
        e.at(i) = unit(rng) * (angle ? bounds.angleArcsec : bounds.lengthUm);
    }
    return e;
}

model::ErrorParameters paperErrors(std::uint64_t seed, const ErrorBounds& bounds)
{
    // Paper Table 4, the "assumed" column (arcsec, µm), in conventions §3 order.
    static constexpr std::array<double, model::kSerialCount> kSerial{
        22.5065, -13.4431, -16.1867, -4.7147, 5.7716,   // joint 1
        5.3421,  -0.7009,  21.7735,  20.8452, 14.5969,  // joint 2
        19.5649, 13.1048,  15.6583,                     // joint 3
        -2.1766, -24.0748, -4.4865,  19.6825, 21.0906,  // joint 4
        16.0704, -2.7648,  -22.1054, -7.3566, 11.9104}; // joint 5
    static constexpr std::array<double, model::kCentreCount> kCentre{-15.5173, -15.3284, 9.1112};
    model::ErrorParameters e;
    e.serial = kSerial;
    e.centre = kCentre;
    // The paper leaves the legs for later: draw them within the same bounds.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (double& v : e.legs)
        v = unit(rng) * bounds.lengthUm;
    return e;
}

std::expected<ActualPose, SolverError> driveMachine(const model::Machine& truth, const model::JointReadings& command,
                                                    const Eigen::Vector3d& actuators, ServoMode mode,
                                                    const std::optional<Eigen::Vector3d>& seed)
{
    ActualPose actual;
    actual.readings = command;
    if (mode == ServoMode::Actuators) {
        // The actuators hold their commanded readings; the platform settles where the true legs
        // put it, and the central-leg sensors read that pose.
        const Eigen::Vector3d start = seed ? *seed : Eigen::Vector3d(command.head<3>());
        const auto central = model::parallelForwardKinematics(truth, actuators, start,
                                                              /*allowOutOfStroke=*/true);
        if (!central)
            return std::unexpected(SolverError{central.error().message});
        actual.readings.head<3>() = central->centralLeg;
        actual.actuators = actuators;
    } else {
        actual.actuators = model::actuatorReadings(truth, command);
    }
    actual.tool = model::forwardKinematics(truth, actual.readings);
    return actual;
}

std::expected<model::MeasurementSession, SolverError> simulateSession(const model::Machine& truth,
                                                                      const Eigen::Vector3d& nominalCentre,
                                                                      const std::vector<TargetPose>& plan,
                                                                      const SimulationOptions& options)
{
    if (plan.empty())
        return std::unexpected(SolverError{"the measurement plan has no poses"});
    std::mt19937_64 rng(options.seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::normal_distribution<double> gaussian(0.0, 1.0);
    auto noise = [&](double amplitude) {
        if (amplitude <= 0)
            return 0.0;
        return amplitude * (options.noise.model == NoiseModel::Uniform ? uniform(rng) : gaussian(rng));
    };
    const model::Machine nominal{truth.geometry, {}};
    const Eigen::Vector3d centre =
        nominalCentre + model::kMmPerUm * Eigen::Vector3d(truth.errors.centre[0], truth.errors.centre[1], truth.errors.centre[2]);

    model::MeasurementSession session;
    session.centre = nominalCentre;
    session.measurements.reserve(plan.size());
    for (std::size_t k = 0; k < plan.size(); ++k) {
        const TargetPose& target = plan[k];
        const auto command = model::nominalInverseKinematics(truth.geometry, target.q, target.w);
        if (!command)
            return std::unexpected(SolverError{fmt::format("pose {}: {}", k + 1, command.error().message)});
        const Eigen::Vector3d actuators = model::actuatorReadings(nominal, *command);
        const auto violations = model::checkLimits(truth.geometry, *command, actuators);
        if (!violations.empty())
            return std::unexpected(SolverError{fmt::format("pose {} is outside the machine's limits ({} = {:.3f})", k + 1,
                                                           violations.front().limit, violations.front().value)});
        const auto actual = driveMachine(truth, *command, actuators, options.mode);
        if (!actual)
            return std::unexpected(SolverError{fmt::format("pose {}: {}", k + 1, actual.error().message)});

        model::Measurement m;
        model::JointReadings readings = actual->readings;
        const double angleNoise = options.noise.encoderArcsec * model::kRadPerArcsec;
        readings[model::Theta1] += noise(angleNoise);
        readings[model::Theta2] += noise(angleNoise);
        readings[model::T3] += noise(options.noise.linearEncoderUm * model::kMmPerUm);
        readings[model::Theta4] += noise(angleNoise);
        readings[model::Theta5] += noise(angleNoise);
        m.setReadings(readings);
        for (int i = 0; i < 3; ++i)
            m.actuators[i] = actual->actuators[i] + noise(options.noise.actuatorUm * model::kMmPerUm);
        m.length = (actual->tool.q - centre).norm() + noise(options.noise.ballbarUm * model::kMmPerUm);
        session.measurements.push_back(m);
    }
    return session;
}

} // namespace hc::solver

#include "solver/CircularTest.h"

#include <fmt/format.h>
#include "model/Units.h"

#include <cmath>
#include <random>

namespace hc::solver {

std::string CircleOptions::validate() const
{
    if (!centre.allFinite())
        return "the test centre is not finite";
    if (!(radius > 0 && radius <= 1000))
        return fmt::format("radius must be in (0, 1000] mm (got {:g})", radius);
    if (points < 8 || points > 100000)
        return fmt::format("points per direction must be between 8 and 100000 (got {})", points);
    if (feedMmPerMin && !(*feedMmPerMin > 0 && *feedMmPerMin <= 1e6))
        return fmt::format("the feed must be in (0, 1e6] mm/min (got {:g})", *feedMmPerMin);
    if (!(noiseUm >= 0 && noiseUm <= 1000))
        return fmt::format("the noise amplitude must be in [0, 1000] µm (got {:g})", noiseUm);
    if (const std::string why = axisErrors.validate(mode); !why.empty())
        return why;
    if (axisErrors.hasLag() && !feedMmPerMin)
        return "a servo lag acts through the axis rates: give the feed (--feed-mm-per-min)";
    return {};
}

std::expected<CircleSimulation, SolverError> simulateCircle(const model::Machine& truth, const model::Machine* compensation,
                                                            const CircleOptions& options)
{
    if (const std::string why = options.validate(); !why.empty())
        return std::unexpected(SolverError{why});
    const model::Machine nominal{truth.geometry, {}};
    const Eigen::Vector3d w(0, 0, 1); // tool vertical
    CircleSimulation sim;
    sim.trace.centre = options.centre;
    sim.trace.radius = options.radius;
    sim.trace.plane = options.plane;
    sim.trace.feed = options.feedMmPerMin;
    sim.trace.notes.emplace_back("mode", options.mode == ServoMode::Actuators ? "actuators" : "central-leg");
    sim.trace.notes.emplace_back("commands", compensation ? "compensated" : "nominal");
    const bool axisErrors = !options.axisErrors.isZero();
    const double feedMmPerS = options.feedMmPerMin ? *options.feedMmPerMin / 60.0 : 0.0;
    const auto [e1, e2] = planeAxes(options.plane);
    std::mt19937_64 rng(options.seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const int n = options.points;
    const std::size_t total = 2 * static_cast<std::size_t>(n);
    sim.trace.samples.reserve(total);
    sim.commanded.reserve(total);
    sim.actual.reserve(total);
    bool violated = false;
    std::optional<Eigen::Vector3d> seed;
    for (const model::Direction direction : {model::Direction::Ccw, model::Direction::Cw}) {
        for (int k = 0; k < n; ++k) {
            // CCW runs 0° → 360°, CW runs back from 360° (ISO 230-4: both directions over the full circle).
            const double deg = direction == model::Direction::Ccw ? 360.0 * k / n : 360.0 * (n - k) / n;
            const double phi = deg * model::kRadPerDeg;
            const Eigen::Vector3d q = circlePoint(options.plane, options.centre, options.radius, phi);
            model::JointReadings command;
            Eigen::Vector3d actuators;
            if (compensation) {
                const auto c = model::compensatedInverseKinematics(*compensation, q, w);
                if (!c)
                    return std::unexpected(SolverError{fmt::format("at {:.2f}°: {}", deg, c.error().message)});
                command = c->joints;
                actuators = c->actuators;
            } else {
                const auto c = model::nominalInverseKinematics(truth.geometry, q, w);
                if (!c)
                    return std::unexpected(SolverError{fmt::format("at {:.2f}°: {}", deg, c.error().message)});
                command = *c;
                actuators = model::actuatorReadings(nominal, command);
            }
            const auto violations = model::checkLimits(truth.geometry, command, actuators);
            if (!violations.empty()) {
                if (!options.allowOutOfStroke)
                    return std::unexpected(SolverError{fmt::format(
                        "the circle leaves the machine's limits at {:.2f}° ({}): {} = {:.3f}, allowed [{:g}, {:g}]", deg,
                        model::directionName(direction), violations.front().limit, violations.front().value,
                        violations.front().min, violations.front().max)});
                if (!violated) {
                    sim.firstViolationDeg = deg;
                    violated = true;
                }
                sim.violations.insert(sim.violations.end(), violations.begin(), violations.end());
            }
            if (axisErrors) {
                // The axis errors act on what the controller drives: the actuators and the wrist,
                // or the five serial axes when it servos on the central leg.
                const auto state = commandedAxes(truth.geometry, options.plane, options.centre, options.radius, phi, options.mode);
                if (!state)
                    return std::unexpected(SolverError{fmt::format("at {:.2f}°: {}", deg, state.error().message)});
                AxisVector commanded = command;
                if (options.mode == ServoMode::Actuators)
                    commanded.head<3>() = actuators;
                const AxisVector delta = axisDeviation(options.axisErrors, options.mode, commanded, *state,
                                                       direction == model::Direction::Ccw ? 1 : -1, feedMmPerS, options.radius);
                if (options.mode == ServoMode::Actuators) {
                    actuators += delta.head<3>();
                    command.tail<2>() += delta.tail<2>();
                } else {
                    command += delta;
                }
            }
            const auto actual = driveMachine(truth, command, actuators, options.mode, seed);
            if (!actual)
                return std::unexpected(SolverError{fmt::format("at {:.2f}°: {}", deg, actual.error().message)});
            seed = actual->readings.head<3>();
            // The sample in the test plane (analysis.md): the actual tool tip about the nominal
            // centre, by its own polar angle and radius, so the trace holds the in-plane path exactly.
            const Eigen::Vector3d offset = actual->tool.q - options.centre;
            const Eigen::Vector2d inPlane(offset.dot(e1), offset.dot(e2));
            double angle = std::atan2(inPlane.y(), inPlane.x()) * model::kDegPerRad;
            if (angle < 0)
                angle += 360.0;
            double deviation = (inPlane.norm() - options.radius) / model::kMmPerUm;
            if (options.noiseUm > 0)
                deviation += options.noiseUm * uniform(rng);
            sim.trace.samples.push_back({angle, deviation, direction});
            sim.commanded.push_back(q);
            sim.actual.push_back(actual->tool.q);
        }
    }
    double raw = 0;
    for (std::size_t k = 0; k < sim.actual.size(); ++k)
        raw = std::max(raw, (sim.actual[k] - sim.commanded[k]).norm());
    sim.rawMaxUm = raw / model::kMmPerUm;
    sim.rigidMaxUm = alignRigidly(sim.actual, sim.commanded).maxError / model::kMmPerUm;
    auto analysis = analyseTrace(sim.trace);
    if (!analysis)
        return std::unexpected(analysis.error());
    sim.analysis = *analysis;
    return sim;
}

} // namespace hc::solver

// Speed of the kinematic model and the calibration engine (README "Benchmarks").
//   build/bin/hybridcal-bench
#include "model/Kinematics.h"
#include "solver/Identification.h"
#include "solver/Prototype.h"
#include "storage/ParameterFile.h"
#include "storage/SessionFile.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace hc;

namespace {

const QString kReference = QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/");

model::Machine truth()
{
    const auto p = storage::readParameterFile(kReference + QStringLiteral("truth-paper.json"));
    return {model::MachineGeometry{}, p ? p->values : model::ErrorParameters{}};
}

std::vector<model::JointReadings> randomReadings(int n)
{
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<model::JointReadings> r(static_cast<std::size_t>(n));
    for (auto& x : r)
        x << 0.2 * u(rng), 0.2 * u(rng), 150 + 100 * u(rng), 3 * u(rng), 0.1 + 0.5 * (1 + u(rng));
    return r;
}

void forwardKinematics(benchmark::State& state)
{
    const model::Machine m = truth();
    const auto readings = randomReadings(1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(model::forwardKinematics(m, readings[i++ & 1023]));
    }
}
BENCHMARK(forwardKinematics);

void compensatedInverseKinematics(benchmark::State& state)
{
    const model::Machine m = truth();
    std::vector<model::ToolPose> targets;
    for (const auto& r : randomReadings(1024))
        targets.push_back(model::forwardKinematics(m, r));
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& t = targets[i++ & 1023];
        benchmark::DoNotOptimize(model::compensatedInverseKinematics(m, t.q, t.w));
    }
}
BENCHMARK(compensatedInverseKinematics);

void parallelForwardKinematics(benchmark::State& state)
{
    const model::Machine m = truth();
    std::vector<Eigen::Vector3d> actuators;
    for (const auto& r : randomReadings(1024))
        actuators.push_back(model::actuatorReadings(m, r));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(model::parallelForwardKinematics(m, actuators[i++ & 1023], std::nullopt, true));
    }
}
BENCHMARK(parallelForwardKinematics);

model::MeasurementSession referenceSession()
{
    const auto s = storage::readSessionFile(kReference + QStringLiteral("session-paper-32.csv"));
    return s ? *s : model::MeasurementSession{};
}

/// Ceres' solve of stage 1 alone (26 parameters, 32 measurements), as `solve_seconds` reports it.
void stage1Solve(benchmark::State& state)
{
    const auto session = referenceSession();
    solver::IdentificationOptions o;
    o.identifyLegs = false;
    o.computeUncertainty = false;
    for (auto _ : state) {
        const auto fit = solver::calibrate(model::MachineGeometry{}, session, o);
        state.SetIterationTime(fit.stage1.solveSeconds);
    }
}
BENCHMARK(stage1Solve)->UseManualTime()->Unit(benchmark::kMillisecond);

/// The whole `calibrate` of a 32-pose session: both stages, identifiability and covariance.
void calibrateSession(benchmark::State& state)
{
    const auto session = referenceSession();
    for (auto _ : state)
        benchmark::DoNotOptimize(solver::calibrate(model::MachineGeometry{}, session));
}
BENCHMARK(calibrateSession)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();

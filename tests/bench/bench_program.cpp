// Measurement programs (machine-io §2): a 200-pose program and the accuracy prediction.
// Run: build/bin/hybridcal-bench-program (figures in README; never a timed unit test).

#include "solver/MeasurementProgram.h"
#include "solver/Planning.h"
#include "solver/Prediction.h"

#include <benchmark/benchmark.h>

#include <stdexcept>

namespace {

using namespace hc;

solver::MeasurementPlan planOf(solver::PlanKind kind, int points)
{
    solver::PlanOptions o;
    o.kind = kind;
    o.points = points;
    auto plan = solver::planMeasurements(model::MachineGeometry{}, o);
    if (!plan)
        throw std::runtime_error(plan.error().message);
    return *plan;
}

/// Order, transits with adaptive blocks and their checks, for a plan of state.range(0) poses.
void BM_MeasurementProgram(benchmark::State& state, solver::PlanKind kind)
{
    const solver::MeasurementPlan plan = planOf(kind, static_cast<int>(state.range(0)));
    const solver::PlanOptions o;
    std::size_t blocks = 0;
    for (auto _ : state) {
        const auto program = solver::buildMeasurementProgram(model::MachineGeometry{}, plan, o.centre, o.radius);
        if (!program) {
            state.SkipWithError(program.error().message.c_str());
            return;
        }
        blocks = program->blocks.size();
        benchmark::DoNotOptimize(program->pathMm);
    }
    state.counters["blocks"] = static_cast<double>(blocks);
}
BENCHMARK_CAPTURE(BM_MeasurementProgram, paper, solver::PlanKind::Paper)->Arg(32)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MeasurementProgram, optimal, solver::PlanKind::Optimal)->Arg(200)->Unit(benchmark::kMillisecond);

/// The prediction of G after calibration (4000 draws, 360-point default circle).
void BM_Prediction(benchmark::State& state)
{
    const solver::MeasurementPlan plan = planOf(solver::PlanKind::Paper, static_cast<int>(state.range(0)));
    const solver::PlanOptions o;
    for (auto _ : state) {
        const auto p = solver::predictAccuracy(model::MachineGeometry{}, plan.readings, o.centre);
        benchmark::DoNotOptimize(p->gP95Um);
    }
}
BENCHMARK(BM_Prediction)->Arg(32)->Arg(200)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();

// Choosing a plan from 2 000 candidates (issue 14): D-optimal, and the task plan (D-optimal start,
// then the I-optimal exchange on the circular test with low-rank updates, and its prediction).
// Run: build/bin/hybridcal-bench-taskplan (figures in README; never a timed unit test).

#include "solver/Planning.h"

#include <benchmark/benchmark.h>

namespace {

using namespace hc;

void BM_ChoosePlan(benchmark::State& state, solver::PlanKind kind, int nearCandidates)
{
    solver::PlanOptions o;
    o.kind = kind;
    o.task.nearCandidates = nearCandidates; // task poses whose projections join the 2 000 random candidates
    o.points = static_cast<int>(state.range(0));
    o.candidates = 2000;
    int exchanges = 0;
    for (auto _ : state) {
        const auto plan = solver::planMeasurements(model::MachineGeometry{}, o);
        if (!plan) {
            state.SkipWithError(plan.error().message.c_str());
            return;
        }
        exchanges = plan->task ? plan->task->exchanges : 0;
        benchmark::DoNotOptimize(plan->indices.O1);
    }
    state.counters["exchanges"] = exchanges;
    state.counters["near_task_poses"] = nearCandidates;
}
BENCHMARK_CAPTURE(BM_ChoosePlan, optimal, solver::PlanKind::Optimal, 0)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(3);
// The default: the 2 000 random candidates alone.
BENCHMARK_CAPTURE(BM_ChoosePlan, task, solver::PlanKind::Task, solver::TaskOptions{}.nearCandidates)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(3);
// With the circle's 90 samples projected onto the sphere, up to 9 candidates each (≈ 2 800 in all).
BENCHMARK_CAPTURE(BM_ChoosePlan, task_with_near_candidates, solver::PlanKind::Task, 90)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

BENCHMARK_MAIN();

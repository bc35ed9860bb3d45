#include "solver/MonteCarlo.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

namespace hc::solver {

namespace {

/// Independent, reproducible stream per run whatever the thread count (SplitMix64).
std::uint64_t runSeed(std::uint64_t seed, int run)
{
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(run + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

struct RunResult {
    bool ok = false;
    bool cancelled = false;
    std::string failure; ///< why the run gave no figures
    double gBefore = 0, gAfter = 0, rigidBefore = 0, rigidAfter = 0;
};

RunResult runOnce(const model::MachineGeometry& geometry, const MeasurementPlan& plan, const MonteCarloOptions& o, int run)
{
    RunResult result;
    std::mt19937_64 rng(runSeed(o.seed, run));
    const model::Machine truth{geometry, randomErrors(rng, o.bounds)};
    SimulationOptions sim;
    sim.noise = o.noise;
    sim.seed = rng();
    auto session = simulateSession(truth, o.plan.centre, plan.poses, sim);
    if (!session) {
        result.failure = "simulation: " + session.error().message;
        return result;
    }
    attachPlanBars(plan, *session); // a plan on several bars: each length is checked against its own bar
    IdentificationOptions id;
    id.computeUncertainty = false;
    id.cancel = o.cancel;
    const CalibrationSummary calibration = calibrate(geometry, *session, id);
    if (!calibration.ok()) {
        result.cancelled = calibration.status == CalibrationStatus::Cancelled;
        result.failure = "calibration: " + calibration.message;
        return result;
    }
    const model::Machine identified{geometry, calibration.estimate};
    const auto before = simulateCircle(truth, nullptr, o.circle);
    const auto after = simulateCircle(truth, &identified, o.circle);
    if (!before || !after) {
        result.failure = "circular test: " + (before ? after.error() : before.error()).message;
        return result;
    }
    result.ok = true;
    result.gBefore = before->analysis.G_um;
    result.gAfter = after->analysis.G_um;
    result.rigidBefore = before->rigidMaxUm;
    result.rigidAfter = after->rigidMaxUm;
    return result;
}

} // namespace

std::string MonteCarloOptions::validate() const
{
    if (runs < 1)
        return fmt::format("runs must be at least 1 (got {})", runs);
    if (threads < 1 || threads > 256)
        return fmt::format("threads must be between 1 and 256 (got {})", threads);
    if (std::string why = plan.validate(); !why.empty())
        return "plan: " + why;
    if (std::string why = circle.validate(); !why.empty())
        return "circle: " + why;
    return {};
}

Distribution distributionOf(std::vector<double> v)
{
    Distribution d;
    if (v.empty())
        return d;
    std::sort(v.begin(), v.end());
    auto quantile = [&](double p) {
        // Linear interpolation between order statistics.
        const double pos = p * static_cast<double>(v.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    d.median = quantile(0.5);
    d.p95 = quantile(0.95);
    d.max = v.back();
    return d;
}

MonteCarloSummary runMonteCarlo(const model::MachineGeometry& geometry, const MonteCarloOptions& o)
{
    MonteCarloSummary summary;
    if (std::string why = o.validate(); !why.empty()) {
        summary.message = why;
        return summary;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto plan = planMeasurements(geometry, o.plan);
    if (!plan) {
        summary.message = plan.error().message;
        return summary;
    }
    summary.planIndices = plan->indices;
    summary.plan = *plan;
    std::vector<RunResult> results(static_cast<std::size_t>(o.runs));
    std::atomic_int next{0};
    std::atomic_int done{0};
    auto worker = [&] {
        while (true) {
            if (o.cancel && o.cancel->load())
                return;
            const int run = next.fetch_add(1);
            if (run >= o.runs)
                return;
            RunResult& slot = results[static_cast<std::size_t>(run)];
            try {
                slot = runOnce(geometry, *plan, o, run);
            } catch (const std::exception& e) { // an escaping exception would end the process
                slot.failure = e.what();
            }
            const int finished = done.fetch_add(1) + 1;
            if (o.progress)
                o.progress(finished, o.runs);
        }
    };
    const int threads = std::min(o.threads, o.runs);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool)
        t.join();

    summary.cancelled = o.cancel && o.cancel->load();
    std::vector<double> gb, ga, rb, ra;
    std::string firstFailure;
    const int completed = std::min(next.load(), o.runs); // every run taken was finished before join
    for (int r = 0; r < completed; ++r) {
        const RunResult& x = results[static_cast<std::size_t>(r)];
        if (x.cancelled)
            continue;
        if (!x.ok) {
            if (summary.failures++ == 0)
                firstFailure = fmt::format("run {}: {}", r + 1, x.failure);
            continue;
        }
        gb.push_back(x.gBefore);
        ga.push_back(x.gAfter);
        rb.push_back(x.rigidBefore);
        ra.push_back(x.rigidAfter);
    }
    summary.runs = static_cast<int>(gb.size());
    summary.gBefore = distributionOf(gb);
    summary.gAfter = distributionOf(ga);
    summary.rigidBefore = distributionOf(rb);
    summary.rigidAfter = distributionOf(ra);
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    summary.message = fmt::format("{} prototypes calibrated ({} failed){}{}{}", summary.runs, summary.failures,
                                  summary.cancelled ? ", cancelled" : "", firstFailure.empty() ? "" : "; first failure: ",
                                  firstFailure);
    return summary;
}

} // namespace hc::solver

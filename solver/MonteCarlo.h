#pragma once

// Monte Carlo of the whole procedure: N random prototypes, each simulated, calibrated and
// circle-tested before and after compensation.

#include "solver/CircularTest.h"
#include "solver/Identification.h"
#include "solver/Planning.h"

#include <atomic>
#include <cstdint>
#include <functional>

namespace hc::solver {

struct MonteCarloOptions {
    int runs = 100;
    int threads = 2;
    std::uint64_t seed = 1;
    PlanOptions plan;
    NoiseOptions noise;
    ErrorBounds bounds;
    CircleOptions circle;            ///< its `points` defaults to 72 here (set by the caller)
    const std::atomic_bool* cancel = nullptr;
    std::function<void(int done, int total)> progress; ///< from worker threads
    std::string validate() const;
};

struct Distribution {
    double median = 0, p95 = 0, max = 0;
};

struct MonteCarloSummary {
    int runs = 0;           ///< completed
    int failures = 0;       ///< runs whose calibration or circle failed
    bool cancelled = false;
    Distribution gBefore, gAfter, rigidBefore, rigidAfter; ///< µm
    double seconds = 0;
    ObservabilityIndices planIndices;
    MeasurementPlan plan;   ///< the plan every run measured (with the task plan's figures)
    std::string message;
};

MonteCarloSummary runMonteCarlo(const model::MachineGeometry& geometry, const MonteCarloOptions& options);
Distribution distributionOf(std::vector<double> values);

} // namespace hc::solver

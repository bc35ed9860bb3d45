#pragma once

#include "core/Job.h"
#include "solver/MonteCarlo.h"

namespace hc::core {

struct MonteCarloJobParams {
    model::MachineGeometry geometry;
    solver::MonteCarloOptions options; ///< `cancel` and `progress` are set by the job
};

/// The Monte Carlo study (it spreads over `options.threads` itself); progress is runs done of
/// runs asked, never decreasing although the runs finish on several threads.
using MonteCarloJob = Job<solver::MonteCarloSummary, JobProgress>;
MonteCarloJob* makeMonteCarloJob(MonteCarloJobParams params, QObject* parent = nullptr);

} // namespace hc::core

#include "core/MonteCarloJob.h"

#include <mutex>

namespace hc::core {

MonteCarloJob* makeMonteCarloJob(MonteCarloJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<solver::MonteCarloSummary> {
        solver::MonteCarloOptions options = params.options;
        options.cancel = context.cancelFlag();
        std::mutex mutex;
        int reported = 0;
        options.progress = [&](int done, int total) {
            const std::lock_guard lock(mutex);
            if (done > reported) {
                reported = done;
                context.report({done, total, {}});
            }
        };
        if (const std::string invalid = options.validate(); !invalid.empty())
            return std::unexpected(QString::fromStdString(invalid));
        return solver::runMonteCarlo(params.geometry, options);
    };
    auto* job = new MonteCarloJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("monteCarloJob"));
    return job;
}

} // namespace hc::core

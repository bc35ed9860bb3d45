#include "core/CalibrationJob.h"

namespace hc::core {

CalibrationJob* makeCalibrationJob(CalibrationJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<CalibrationProgress>& context) -> Result<solver::CalibrationSummary> {
        solver::IdentificationOptions options = params.options;
        options.cancel = context.cancelFlag();
        CalibrationProgress progress; // the solver reports from this thread only
        options.progress = [&context, &progress, chained = params.options.progress](const solver::IterationProgress& p) {
            progress.iterations.push_back(p);
            context.report(progress);
            if (chained)
                chained(p);
        };
        if (const std::string invalid = options.validate(); !invalid.empty())
            return std::unexpected(QString::fromStdString(invalid));
        if (const std::string bad = solver::validateSession(params.session, options); !bad.empty())
            return std::unexpected(QString::fromStdString(bad));
        return solver::calibrate(params.geometry, params.session, options);
    };
    auto* job = new CalibrationJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("calibrationJob"));
    return job;
}

} // namespace hc::core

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
        // Invalid options and a refused session come back as the summary's findings (status
        // InputRejected), so that the window words them in its language.
        return solver::calibrate(params.geometry, params.session, options);
    };
    auto* job = new CalibrationJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("calibrationJob"));
    return job;
}

} // namespace hc::core

#include "core/PlanJob.h"

namespace hc::core {

PlanJob* makePlanJob(PlanJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<solver::MeasurementPlan> {
        solver::PlanOptions options = params.options;
        options.cancel = context.cancelFlag();
        if (const std::string invalid = options.validate(); !invalid.empty())
            return std::unexpected(QString::fromStdString(invalid));
        auto plan = solver::planMeasurements(params.geometry, options);
        if (!plan)
            return std::unexpected(QString::fromStdString(plan.error().message));
        return std::move(*plan);
    };
    auto* job = new PlanJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("planJob"));
    return job;
}

PredictionJob* makePredictionJob(PredictionJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>&) -> Result<solver::AccuracyPrediction> {
        auto predicted = solver::predictAccuracy(params.geometry, params.readings, params.centre, params.options);
        if (!predicted)
            return std::unexpected(QString::fromStdString(predicted.error().message));
        return *predicted;
    };
    auto* job = new PredictionJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("predictionJob"));
    return job;
}

} // namespace hc::core

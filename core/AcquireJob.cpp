#include "core/AcquireJob.h"

#include "core/Tr.h"
#include "solver/Identification.h"
#include "solver/Prototype.h"
#include "storage/Importers.h"

namespace hc::core {

namespace {

Result<AcquiredSession> acquire(const AcquireJobParams& p)
{
    AcquiredSession acquired;
    if (p.kind == AcquireJobParams::Kind::Import) {
        auto record = storage::readSessionForImport(p.path);
        if (!record)
            return std::unexpected(record.error().toString());
        acquired.session = storage::toMeasurementSession(*record);
        acquired.source = record->source;
    } else {
        if (p.poses.empty())
            return std::unexpected(Tr::tr("there is no plan to simulate"));
        const model::Machine truth{p.geometry, truthPresetErrors(p.preset, p.seed)};
        solver::SimulationOptions options;
        options.seed = p.seed;
        options.noise.ballbarUm = p.noiseUm;
        options.noise.actuatorUm = p.noiseUm;
        auto session = solver::simulateSession(truth, p.centre, p.poses, options);
        if (!session)
            return std::unexpected(Tr::tr("the simulation failed: %1").arg(QString::fromStdString(session.error().message)));
        session->nominalLength = p.barLengthMm;
        acquired.session = std::move(*session);
        acquired.source.kind = storage::SessionSource::Kind::Simulated;
        acquired.source.seed = p.seed;
        acquired.source.truth = truth.errors;
    }
    acquired.problem = solver::checkSession(acquired.session, solver::IdentificationOptions{});
    return acquired;
}

} // namespace

AcquireJob* makeAcquireJob(AcquireJobParams params, QObject* parent)
{
    auto* job = new AcquireJob([params = std::move(params)](JobContext<JobProgress>&) { return acquire(params); }, parent);
    job->setObjectName(QStringLiteral("acquireJob"));
    return job;
}

} // namespace hc::core

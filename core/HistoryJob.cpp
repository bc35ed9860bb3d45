#include "core/HistoryJob.h"

#include "core/Tr.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <QSet>

#include <algorithm>

namespace hc::core {

namespace {

template <class Record>
void sortByDate(QList<Record>& records)
{
    std::ranges::stable_sort(records, [](const Record& a, const Record& b) { return a.created < b.created || (a.created == b.created && a.id < b.id); });
}

} // namespace

TestTrend trendOf(const storage::CircularTestRecord& test, const model::MachineGeometry& geometry)
{
    TestTrend t;
    solver::DiagnosticsOptions options;
    options.geometry = geometry;
    options.mode = test.mode == QStringLiteral("central-leg") ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
    const auto d = solver::diagnoseTrace(test.trace, options);
    if (!d) {
        t.reason = QString::fromStdString(d.error().message);
        return t;
    }
    for (std::size_t a = 0; a < 5; ++a) {
        const solver::AxisDiagnostics& axis = d->axes[a];
        t.axisNames[a] = QString::fromStdString(axis.name);
        t.angle[a] = axis.angle;
        t.backlash[a] = axis.backlash.value;
        t.lagMs[a] = axis.lagMs.value;
        if (axis.cyclicApplies)
            t.cyclicUm[a] = axis.cyclicUm.value;
    }
    t.squarenessUmPerM = d->plane.squarenessUmPerM.value;
    t.servoMismatchUm = d->plane.servoMismatchUm.value;
    return t;
}

Result<MachineHistory> loadHistory(storage::Database& db, qint64 profileId, const std::atomic_bool* cancel)
{
    MachineHistory h;
    auto profile = storage::ProfileRepository(db).get(profileId);
    if (!profile)
        return std::unexpected(profile.error().toString());
    h.profile = std::move(*profile);
    auto sessions = storage::SessionRepository(db).list(profileId);
    if (!sessions)
        return std::unexpected(sessions.error().toString());
    h.sessions = std::move(*sessions);
    sortByDate(h.sessions);
    QSet<qint64> sessionIds;
    for (const auto& s : h.sessions)
        sessionIds.insert(s.id);
    auto calibrations = storage::CalibrationRepository(db).list();
    if (!calibrations)
        return std::unexpected(calibrations.error().toString());
    for (auto& c : *calibrations)
        if (sessionIds.contains(c.sessionId))
            h.calibrations << std::move(c);
    sortByDate(h.calibrations);
    storage::CircularTestRepository repository(db);
    auto tests = repository.list(profileId);
    if (!tests)
        return std::unexpected(tests.error().toString());
    sortByDate(*tests);
    for (const auto& listed : *tests) {
        if (cancel && cancel->load())
            return std::unexpected(Tr::tr("canceled"));
        auto full = repository.get(listed.id);
        if (!full)
            return std::unexpected(full.error().toString());
        h.trends << trendOf(*full, h.profile.geometry);
        full->trace.samples.clear(); // the page plots figures; a trace can be megabytes
        h.tests << std::move(*full);
    }
    return h;
}

HistoryJob* makeHistoryJob(HistoryJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<MachineHistory> {
        context.report({0, 1, Tr::tr("reading the machine's history")});
        storage::Database::Options options;
        options.createIfMissing = false;
        auto db = storage::Database::open(params.databaseLocation, options);
        if (!db)
            return std::unexpected(db.error().message);
        return loadHistory(*db, params.profileId, context.cancelFlag());
    };
    auto* job = new HistoryJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("historyJob"));
    return job;
}

} // namespace hc::core

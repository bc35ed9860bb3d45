#include "core/CalibrationReportData.h"

#include "core/Tr.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <algorithm>

namespace hc::core {

Result<CalibrationReportData> loadCalibrationReportData(storage::Database& db, qint64 calibrationId)
{
    CalibrationReportData data;
    auto calibration = storage::CalibrationRepository(db).get(calibrationId);
    if (!calibration) {
        if (calibration.error().code == storage::StorageError::Code::NotFound)
            return std::unexpected(Tr::tr("unknown calibration id %1").arg(calibrationId));
        return std::unexpected(calibration.error().toString());
    }
    data.calibration = std::move(*calibration);
    auto session = storage::SessionRepository(db).get(data.calibration.sessionId);
    if (!session)
        return std::unexpected(session.error().toString());
    data.session = std::move(*session);
    auto profile = storage::ProfileRepository(db).get(data.session.profileId);
    if (!profile)
        return std::unexpected(profile.error().toString());
    data.profile = std::move(*profile);

    storage::CircularTestRepository tests(db);
    auto pair = tests.pairForCalibration(calibrationId);
    if (!pair)
        return std::unexpected(pair.error().toString());
    if (pair->before) {
        auto full = tests.get(pair->before->id); // with its samples
        if (!full)
            return std::unexpected(full.error().toString());
        data.before = std::move(*full);
    }
    auto listed = tests.list(data.profile.id);
    if (!listed)
        return std::unexpected(listed.error().toString());
    for (const storage::CircularTestRecord& t : *listed) {
        if (t.calibrationId != calibrationId)
            continue;
        auto full = tests.get(t.id);
        if (!full)
            return std::unexpected(full.error().toString());
        data.after.append(std::move(*full));
    }
    return data;
}

CalibrationReportJob* makeCalibrationReportJob(CalibrationReportJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<CalibrationReportData> {
        storage::Database::Options options;
        options.createIfMissing = false;
        auto db = storage::Database::open(params.databaseLocation, options);
        if (!db)
            return std::unexpected(db.error().message);
        if (context.isCanceled())
            return std::unexpected(Tr::tr("canceled"));
        return loadCalibrationReportData(*db, params.calibrationId);
    };
    auto* job = new CalibrationReportJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("calibrationReportJob"));
    return job;
}

} // namespace hc::core

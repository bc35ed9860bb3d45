#include "core/StoreCalibrationJob.h"

#include "core/Tr.h"
#include "storage/Database.h"

namespace hc::core {

StoreCalibrationJob* makeStoreCalibrationJob(StoreCalibrationJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<StoredCalibration> {
        storage::Database::Options options;
        options.createIfMissing = false; // the wizard saves into the database it was opened on
        auto db = storage::Database::open(params.databaseLocation, options);
        if (!db)
            return std::unexpected(db.error().message);
        if (context.isCanceled())
            return std::unexpected(Tr::tr("canceled; nothing was stored"));
        return storeCalibration(*db, params.profileId, params.session, params.summary, params.report, params.tests, params.beforeCommit,
                                    params.compensationExported);
    };
    auto* job = new StoreCalibrationJob(std::move(work), JobBase::CancelPolicy::KeepCommitted, parent);
    job->setObjectName(QStringLiteral("storeCalibrationJob"));
    return job;
}

} // namespace hc::core

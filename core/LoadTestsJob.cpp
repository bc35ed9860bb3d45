#include "core/LoadTestsJob.h"

#include "core/Tr.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"

namespace hc::core {

LoadTestsJob* makeLoadTestsJob(LoadTestsJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<LoadedTests> {
        storage::Database::Options options;
        options.createIfMissing = false;
        auto db = storage::Database::open(params.databaseLocation, options);
        if (!db)
            return std::unexpected(db.error().message);
        storage::CircularTestRepository tests(*db);
        storage::CalibrationRepository calibrations(*db);
        LoadedTests loaded;
        const int total = int(params.testIds.size());
        for (int i = 0; i < total; ++i) {
            if (context.isCanceled())
                return std::unexpected(Tr::tr("canceled"));
            context.report({i, total, {}});
            auto t = tests.get(params.testIds[i]);
            if (!t)
                return std::unexpected(t.error().toString());
            std::optional<storage::CalibrationRecord> calibration;
            if (t->calibrationId)
                if (auto c = calibrations.get(*t->calibrationId))
                    calibration = std::move(*c);
            loaded.tests << std::move(*t);
            loaded.calibrations << std::move(calibration);
        }
        return loaded;
    };
    auto* job = new LoadTestsJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("loadTestsJob"));
    return job;
}

} // namespace hc::core

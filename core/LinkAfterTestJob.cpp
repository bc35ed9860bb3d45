#include "core/LinkAfterTestJob.h"

#include "core/TraceImport.h"
#include "core/Tr.h"
#include "solver/CircularAnalysis.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"

namespace hc::core {

Result<QList<storage::CircularTestRecord>> linkAfterTests(const LinkAfterTestParams& params, const std::atomic_bool* cancel)
{
    // The analysis first, outside the transaction: a test without figures is not a verification.
    QList<storage::CircularTestRecord> tests = params.tests;
    for (storage::CircularTestRecord& test : tests) {
        if (test.id != 0)
            continue;
        const auto analysis = solver::analyseTrace(test.trace);
        if (!analysis)
            return std::unexpected(Tr::tr("The after-test “%1” cannot be analysed, so it is not linked to calibration %2: %3")
                                       .arg(test.label)
                                       .arg(params.calibrationId)
                                       .arg(QString::fromStdString(analysis.error().message)));
        test.figures = circularFigures(*analysis);
        test.profileId = params.profileId;
        test.calibrationId = params.calibrationId;
    }
    if (cancel && cancel->load())
        return std::unexpected(Tr::tr("canceled; nothing was linked"));
    storage::Database::Options options;
    options.createIfMissing = false; // the wizard links in the database it was opened on
    auto db = storage::Database::open(params.databaseLocation, options);
    if (!db)
        return std::unexpected(db.error().message);
    QString failedLabel;
    auto stored = db->write([&]() -> std::expected<void, storage::StorageError> {
        storage::CircularTestRepository repo(*db);
        for (storage::CircularTestRecord& test : tests) {
            failedLabel = test.label;
            if (test.id != 0) {
                if (auto linked = repo.linkToCalibration(test.id, params.calibrationId); !linked)
                    return linked;
            } else {
                auto id = repo.add(test);
                if (!id)
                    return std::unexpected(id.error());
                test.id = *id;
            }
            test.calibrationId = params.calibrationId;
        }
        return {};
    });
    if (!stored)
        return std::unexpected(Tr::tr("The after-test “%1” was not linked to calibration %2: %3")
                                   .arg(failedLabel)
                                   .arg(params.calibrationId)
                                   .arg(stored.error().toString()));
    return tests;
}

LinkAfterTestJob* makeLinkAfterTestJob(LinkAfterTestParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<QList<storage::CircularTestRecord>> {
        context.report({0, 1, Tr::tr("linking the circular test after compensation")});
        return linkAfterTests(params, context.cancelFlag());
    };
    auto* job = new LinkAfterTestJob(std::move(work), JobBase::CancelPolicy::KeepCommitted, parent);
    job->setObjectName(QStringLiteral("linkAfterTestJob"));
    return job;
}

} // namespace hc::core

#include "core/CalibrationStore.h"

#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/SessionRepository.h"

#include <QJsonDocument>

namespace hc::core {

storage::CalibrationRecord calibrationRecord(qint64 sessionId, const solver::CalibrationSummary& summary, const QJsonObject& report)
{
    storage::CalibrationRecord record;
    record.sessionId = sessionId;
    record.estimate = summary.estimate;
    record.sigma = summary.sigma;
    record.stage1Rank = summary.stage1.rank;
    record.stage2Rank = summary.stage2.rank;
    record.stage1ResidualRmsUm = summary.stage1.residualRmsUm;
    record.stage2ResidualRmsUm = summary.stage2.residualRmsUm;
    record.reportJson = QJsonDocument(report).toJson(QJsonDocument::Compact);
    return record;
}

std::expected<StoredCalibration, QString> storeCalibration(storage::Database& db, qint64 profileId, const SessionToStore& session,
                                                           const solver::CalibrationSummary& summary, const QJsonObject& report,
                                                           const QList<CircularTestToStore>& tests, const BeforeCommit& beforeCommit,
                                                           bool compensationExported)
{
    StoredCalibration stored;
    // The repositories' own writes join this transaction, so a failure at any step rolls back
    // the steps before it.
    auto written = db.write([&]() -> std::expected<void, storage::StorageError> {
        stored = {};
        if (const auto* existing = std::get_if<qint64>(&session)) {
            stored.sessionId = *existing;
        } else {
            storage::SessionRecord record = std::get<storage::SessionRecord>(session);
            record.profileId = profileId;
            auto id = storage::SessionRepository(db).add(record);
            if (!id)
                return std::unexpected(id.error());
            stored.sessionId = *id;
        }
        auto calibrationId = storage::CalibrationRepository(db).add(calibrationRecord(stored.sessionId, summary, report));
        if (!calibrationId)
            return std::unexpected(calibrationId.error());
        stored.calibrationId = *calibrationId;
        storage::CircularTestRepository circularTests(db);
        for (const auto& test : tests) {
            if (test.record.id != 0) {
                // Already stored (imported before): linked as the after-test, never copied.
                if (test.verifiesCalibration)
                    if (auto linked = circularTests.linkToCalibration(test.record.id, stored.calibrationId); !linked)
                        return std::unexpected(linked.error());
                stored.circularTestIds.append(test.record.id);
                continue;
            }
            storage::CircularTestRecord record = test.record;
            record.profileId = profileId;
            if (test.verifiesCalibration)
                record.calibrationId = stored.calibrationId;
            auto id = circularTests.add(record);
            if (!id)
                return std::unexpected(id.error());
            stored.circularTestIds.append(*id);
        }
        if (compensationExported)
            if (auto applied = storage::CalibrationRepository(db).apply(stored.calibrationId, storage::CalibrationEvent::CompensationExported);
                !applied)
                return std::unexpected(applied.error());
        if (beforeCommit)
            if (auto done = beforeCommit(); !done)
                return std::unexpected(storage::StorageError{storage::StorageError::Code::InvalidInput, done.error()});
        return {};
    });
    if (!written)
        return std::unexpected(written.error().toString());
    return stored;
}

} // namespace hc::core

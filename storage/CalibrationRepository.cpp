#include "storage/CalibrationRepository.h"

#include "storage/Database.h"
#include "storage/SqlValues.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

const QString kSelect = u"SELECT id, session_id, created, software_version, estimate, sigma, stage1_rank, stage2_rank, "
                        "stage1_rms_um, stage2_rms_um, report_json FROM calibrations "_s;

CalibrationRecord recordFrom(const QSqlQuery& q)
{
    CalibrationRecord r;
    r.id = q.value(0).toLongLong();
    r.sessionId = q.value(1).toLongLong();
    r.created = sql::timestamp(q.value(2));
    r.softwareVersion = q.value(3).toString();
    r.estimate = sql::parameters(q.value(4).toString()).value_or(model::ErrorParameters{});
    r.sigma = sql::parameters(q.value(5).toString()).value_or(model::ErrorParameters{});
    r.stage1Rank = q.value(6).toInt();
    r.stage2Rank = q.value(7).toInt();
    r.stage1ResidualRmsUm = q.value(8).toDouble();
    r.stage2ResidualRmsUm = q.value(9).toDouble();
    r.reportJson = q.value(10).toString().toUtf8();
    return r;
}

} // namespace

std::expected<qint64, StorageError> CalibrationRepository::add(const CalibrationRecord& r)
{
    return m_db.write([&]() -> std::expected<qint64, StorageError> {
        auto session = m_db.run(u"SELECT id FROM sessions WHERE id = ?"_s, {r.sessionId});
        if (!session)
            return std::unexpected(session.error());
        if (!session->next())
            return std::unexpected(StorageError{StorageError::Code::NotFound,
                                                u"there is no session with id %1 to store the calibration with"_s.arg(r.sessionId), std::nullopt});
        session->finish();
        const QString version = r.softwareVersion.isEmpty() ? QStringLiteral(HYBRIDCAL_VERSION) : r.softwareVersion;
        return m_db.insert(u"INSERT INTO calibrations (session_id, created, software_version, estimate, sigma, stage1_rank, "
                           "stage2_rank, stage1_rms_um, stage2_rms_um, report_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
                           {r.sessionId, r.created.isValid() ? sql::timestamp(r.created) : sql::now(), version,
                            sql::parameters(r.estimate), sql::parameters(r.sigma), r.stage1Rank, r.stage2Rank,
                            r.stage1ResidualRmsUm, r.stage2ResidualRmsUm, sql::text(QString::fromUtf8(r.reportJson))});
    });
}

std::expected<QList<CalibrationRecord>, StorageError> CalibrationRepository::listForSession(qint64 sessionId)
{
    auto q = m_db.run(kSelect + u"WHERE session_id = ? ORDER BY id"_s, {sessionId});
    if (!q)
        return std::unexpected(q.error());
    QList<CalibrationRecord> out;
    while (q->next())
        out.append(recordFrom(*q));
    return out;
}

std::expected<std::optional<CalibrationRecord>, StorageError> CalibrationRepository::latest(qint64 sessionId)
{
    auto q = m_db.run(kSelect + u"WHERE session_id = ? ORDER BY id DESC LIMIT 1"_s, {sessionId});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::optional<CalibrationRecord>();
    return std::optional<CalibrationRecord>(recordFrom(*q));
}

std::expected<CalibrationRecord, StorageError> CalibrationRepository::get(qint64 id)
{
    auto q = m_db.run(kSelect + u"WHERE id = ?"_s, {id});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::unexpected(StorageError{StorageError::Code::NotFound, u"there is no calibration with id %1"_s.arg(id), std::nullopt});
    return recordFrom(*q);
}

} // namespace hc::storage

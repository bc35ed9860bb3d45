#include "storage/CalibrationRepository.h"

#include "storage/Database.h"
#include "storage/SqlValues.h"

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

const QString kSelect = u"SELECT id, session_id, created, software_version, estimate, sigma, stage1_rank, stage2_rank, "
                        "stage1_rms_um, stage2_rms_um, report_json, state, state_reason, state_changed FROM calibrations "_s;

StorageError damaged(qint64 id, const QString& what)
{
    return {StorageError::Code::Sql, u"calibration %1 is damaged: %2; restore a backup or calibrate the session again"_s.arg(id).arg(what),
            std::nullopt};
}

/// A stored calibration, or why it cannot be read: an unreadable estimate or σ is an error,
/// never a model of zeros that would pass for "nominal".
std::expected<CalibrationRecord, StorageError> recordFrom(const QSqlQuery& q)
{
    CalibrationRecord r;
    r.id = q.value(0).toLongLong();
    r.sessionId = q.value(1).toLongLong();
    r.created = sql::timestamp(q.value(2));
    r.softwareVersion = q.value(3).toString();
    const auto estimate = sql::parameters(q.value(4).toString());
    if (!estimate)
        return std::unexpected(damaged(r.id, u"the estimate: "_s + estimate.error()));
    const auto sigma = sql::parameters(q.value(5).toString());
    if (!sigma)
        return std::unexpected(damaged(r.id, u"the 1σ uncertainty: "_s + sigma.error()));
    r.estimate = *estimate;
    r.sigma = *sigma;
    r.stage1Rank = q.value(6).toInt();
    r.stage2Rank = q.value(7).toInt();
    r.stage1ResidualRmsUm = q.value(8).toDouble();
    r.stage2ResidualRmsUm = q.value(9).toDouble();
    r.reportJson = q.value(10).toString().toUtf8();
    const auto state = stateFromName(q.value(11).toString());
    if (!state || *state == CalibrationState::Measured)
        return std::unexpected(damaged(r.id, u"its state '%1' is not one a calibration can be in"_s.arg(q.value(11).toString())));
    r.state = *state;
    r.stateReason = q.value(12).toString();
    if (!q.value(13).isNull())
        r.stateChanged = sql::timestamp(q.value(13));
    if (!std::isfinite(r.stage1ResidualRmsUm) || !std::isfinite(r.stage2ResidualRmsUm))
        return std::unexpected(damaged(r.id, u"a residual RMS is not a finite number"_s));
    return r;
}

std::expected<void, StorageError> validate(const CalibrationRecord& r)
{
    auto refused = [](const QString& field) {
        return std::unexpected(StorageError{StorageError::Code::InvalidInput,
                                            u"the calibration was not stored: %1 is not a finite number"_s.arg(field), std::nullopt});
    };
    if (const auto bad = sql::firstNonFinite(r.estimate))
        return refused(u"estimate of %1"_s.arg(*bad));
    if (const auto bad = sql::firstNonFinite(r.sigma))
        return refused(u"1σ of %1"_s.arg(*bad));
    if (!std::isfinite(r.stage1ResidualRmsUm))
        return refused(u"stage1 residual RMS"_s);
    if (!std::isfinite(r.stage2ResidualRmsUm))
        return refused(u"stage2 residual RMS"_s);
    return {};
}

} // namespace

std::expected<qint64, StorageError> CalibrationRepository::add(const CalibrationRecord& r)
{
    if (auto valid = validate(r); !valid)
        return std::unexpected(valid.error());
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
    return listWhere(u"WHERE session_id = ? ORDER BY id"_s, {sessionId});
}

std::expected<QList<CalibrationRecord>, StorageError> CalibrationRepository::list()
{
    return listWhere(u"ORDER BY session_id, id"_s, {});
}

std::expected<QList<CalibrationRecord>, StorageError> CalibrationRepository::listWhere(const QString& clause,
                                                                                      std::initializer_list<QVariant> values)
{
    auto q = m_db.run(kSelect + clause, values);
    if (!q)
        return std::unexpected(q.error());
    QList<CalibrationRecord> out;
    while (q->next()) {
        auto r = recordFrom(*q);
        if (!r)
            return std::unexpected(r.error());
        out.append(std::move(*r));
    }
    return out;
}

std::expected<std::optional<CalibrationRecord>, StorageError> CalibrationRepository::latest(qint64 sessionId)
{
    auto q = m_db.run(kSelect + u"WHERE session_id = ? ORDER BY id DESC LIMIT 1"_s, {sessionId});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::optional<CalibrationRecord>();
    auto r = recordFrom(*q);
    if (!r)
        return std::unexpected(r.error());
    return std::optional<CalibrationRecord>(std::move(*r));
}

std::expected<CalibrationState, StorageError> CalibrationRepository::apply(qint64 id, CalibrationEvent event, const QString& reason)
{
    return m_db.write([&]() -> std::expected<CalibrationState, StorageError> {
        auto q = m_db.run(u"SELECT state FROM calibrations WHERE id = ?"_s, {id});
        if (!q)
            return std::unexpected(q.error());
        if (!q->next())
            return std::unexpected(StorageError{StorageError::Code::NotFound, u"there is no calibration with id %1"_s.arg(id), std::nullopt});
        const auto from = stateFromName(q->value(0).toString());
        q->finish();
        if (!from)
            return std::unexpected(damaged(id, u"its state is unreadable"_s));
        const auto to = transition(id, *from, event, reason);
        if (!to)
            return std::unexpected(StorageError{StorageError::Code::InvalidInput, to.error(), std::nullopt});
        if (*to == *from)
            return *to;
        auto updated = m_db.run(u"UPDATE calibrations SET state = ?, state_reason = ?, state_changed = ? WHERE id = ?"_s,
                                {stateName(*to), sql::text(*to == CalibrationState::Rejected ? reason.trimmed() : QString()), sql::now(), id});
        if (!updated)
            return std::unexpected(updated.error());
        return *to;
    });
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

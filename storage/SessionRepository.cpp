#include "storage/SessionRepository.h"

#include "storage/Database.h"
#include "storage/SqlValues.h"

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

QString sourceKind(SessionSource::Kind k)
{
    switch (k) {
    case SessionSource::Kind::Simulated: return u"simulated"_s;
    case SessionSource::Kind::Machine: return u"machine"_s;
    case SessionSource::Kind::Imported: break;
    }
    return u"imported"_s;
}

/// The stored text of source_kind; anything else (there is nothing else) reads as imported, as
/// every database before 'machine' held only 'imported' and 'simulated'.
SessionSource::Kind sourceKind(const QString& text)
{
    if (text == u"simulated")
        return SessionSource::Kind::Simulated;
    if (text == u"machine")
        return SessionSource::Kind::Machine;
    return SessionSource::Kind::Imported;
}

QString sourceText(const QString& kind, const QString& file, const QString& seed)
{
    switch (sourceKind(kind)) {
    case SessionSource::Kind::Simulated: return u"simulated: seed "_s + seed;
    case SessionSource::Kind::Machine: return u"machine: "_s + file;
    case SessionSource::Kind::Imported: break;
    }
    return u"imported: "_s + file;
}

StorageError notFound(qint64 id)
{
    return {StorageError::Code::NotFound, u"there is no session with id %1 (see 'hybridcal sessions')"_s.arg(id), std::nullopt};
}

std::expected<void, StorageError> validate(const SessionRecord& s)
{
    using Code = StorageError::Code;
    if (s.rows.isEmpty())
        return std::unexpected(StorageError{Code::InvalidInput, u"a session needs at least one measurement"_s, std::nullopt});
    auto finite = [](double v) { return std::isfinite(v); };
    auto refused = [](const QString& field) {
        return std::unexpected(StorageError{Code::InvalidInput, u"the session was not stored: %1 is not a finite number"_s.arg(field), std::nullopt});
    };
    if (!finite(s.centre.x()) || !finite(s.centre.y()) || !finite(s.centre.z()))
        return refused(u"the centre"_s);
    if (!finite(s.barLengthMm))
        return refused(u"the bar length"_s);
    if (s.temperatureC && !finite(*s.temperatureC))
        return refused(u"the temperature"_s);
    if (!finite(s.planning.radiusMm))
        return refused(u"the planning radius"_s);
    if (!finite(s.planning.tiltLimitDeg))
        return refused(u"the planning tilt limit"_s);
    for (const double bar : s.planning.barsMm)
        if (!finite(bar))
            return refused(u"a bar of the plan"_s);
    if (s.source.truth)
        if (const auto bad = sql::firstNonFinite(*s.source.truth))
            return refused(u"the simulated truth of %1"_s.arg(*bad));
    for (qsizetype i = 0; i < s.rows.size(); ++i) {
        const model::Measurement& m = s.rows[i].measurement;
        if (!m.encodersDeg.allFinite() || !m.actuators.allFinite() || !finite(m.length))
            return std::unexpected(StorageError{Code::InvalidInput, u"measurement %1 holds a non-finite number"_s.arg(i + 1), std::nullopt});
    }
    return {};
}

} // namespace

std::expected<qint64, StorageError> SessionRepository::add(const SessionRecord& s)
{
    if (auto valid = validate(s); !valid)
        return std::unexpected(valid.error());
    return m_db.write([&]() -> std::expected<qint64, StorageError> {
        auto profile = m_db.run(u"SELECT id FROM profiles WHERE id = ?"_s, {s.profileId});
        if (!profile)
            return std::unexpected(profile.error());
        if (!profile->next())
            return std::unexpected(StorageError{StorageError::Code::NotFound,
                                                u"there is no machine profile with id %1"_s.arg(s.profileId), std::nullopt});
        profile->finish();
        const QString truth = s.source.truth ? sql::parameters(*s.source.truth) : QString();
        auto id = m_db.insert(
            u"INSERT INTO sessions (profile_id, created, operator_name, centre_x_mm, centre_y_mm, centre_z_mm, bar_length_mm, "
            "temperature_c, plan, plan_points, plan_radius_mm, plan_tilt_limit_deg, source_kind, source_file, source_sha256, "
            "source_seed, source_truth, measurement_count, clock_offset_s, plan_bars_mm) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
            {s.profileId, s.created.isValid() ? sql::timestamp(s.created) : sql::now(), sql::text(s.operatorName),
             s.centre.x(), s.centre.y(), s.centre.z(), s.barLengthMm, sql::optionalNumber(s.temperatureC),
             sql::text(s.planning.plan), s.planning.points, s.planning.radiusMm, s.planning.tiltLimitDeg,
             sourceKind(s.source.kind), sql::text(s.source.fileName), sql::text(s.source.sha256),
             QString::number(s.source.seed), s.source.truth ? QVariant(truth) : QVariant(QMetaType::fromType<QString>()),
             static_cast<int>(s.rows.size()), sql::optionalNumber(s.clockOffsetSeconds), sql::text(sql::numberList(s.planning.barsMm))});
        if (!id)
            return id;
        auto row = m_db.prepare(
            u"INSERT INTO measurements (session_id, idx, theta1_deg, theta2_deg, t3_mm, theta4_deg, theta5_deg, "
            "d1_mm, d2_mm, d3_mm, length_mm, excluded, excluded_reason, length_std_um, samples, bar_nominal_mm) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s);
        if (!row)
            return std::unexpected(row.error());
        for (qsizetype i = 0; i < s.rows.size(); ++i) {
            const MeasurementRow& r = s.rows[i];
            const auto& e = r.measurement.encodersDeg;
            const auto& d = r.measurement.actuators;
            if (auto done = m_db.exec(*row, {*id, static_cast<int>(i), e[0], e[1], e[2], e[3], e[4], d[0], d[1], d[2],
                                             r.measurement.length, r.excluded ? 1 : 0, sql::text(r.excludedReason),
                                             sql::optionalNumber(r.measurement.lengthStdUm),
                                             r.measurement.samples ? QVariant(static_cast<qlonglong>(*r.measurement.samples))
                                                                   : QVariant(QMetaType::fromType<qlonglong>()),
                                             sql::optionalNumber(r.measurement.barNominalMm)});
                !done)
                return std::unexpected(done.error());
        }
        if (!s.notes.isEmpty()) {
            auto note = m_db.prepare(u"INSERT INTO session_notes (session_id, ord, note_key, note_value) VALUES (?, ?, ?, ?)"_s);
            if (!note)
                return std::unexpected(note.error());
            for (qsizetype i = 0; i < s.notes.size(); ++i)
                if (auto done = m_db.exec(*note, {*id, static_cast<int>(i), sql::text(s.notes[i].first), sql::text(s.notes[i].second)}); !done)
                    return std::unexpected(done.error());
        }
        return id;
    });
}

std::expected<QList<SessionSummary>, StorageError> SessionRepository::list(std::optional<qint64> profileId)
{
    // The latest calibration is the one with the highest id (ids only grow).
    const QString select =
        u"SELECT s.id, p.name, s.created, s.operator_name, s.source_kind, s.source_file, s.source_seed, s.measurement_count, "
        "c.id, c.created FROM sessions s JOIN profiles p ON p.id = s.profile_id "
        "LEFT JOIN calibrations c ON c.id = (SELECT max(id) FROM calibrations WHERE session_id = s.id) "_s;
    auto q = profileId ? m_db.run(select + u"WHERE s.profile_id = ? ORDER BY s.id"_s, {*profileId})
                       : m_db.run(select + u"ORDER BY s.id"_s);
    if (!q)
        return std::unexpected(q.error());
    QList<SessionSummary> out;
    while (q->next()) {
        SessionSummary s;
        s.id = q->value(0).toLongLong();
        s.profileName = q->value(1).toString();
        s.created = sql::timestamp(q->value(2));
        s.operatorName = q->value(3).toString();
        s.source = sourceText(q->value(4).toString(), q->value(5).toString(), q->value(6).toString());
        s.measurements = q->value(7).toInt();
        s.latestCalibrationId = sql::optionalId(q->value(8));
        if (s.latestCalibrationId)
            s.latestCalibrationAt = sql::timestamp(q->value(9));
        out.append(std::move(s));
    }
    return out;
}

std::expected<QList<qint64>, StorageError> SessionRepository::findBySha256(const QString& sha256)
{
    return m_db.ids(u"SELECT id FROM sessions WHERE source_sha256 = ? AND source_sha256 <> '' ORDER BY id"_s, {sql::text(sha256)});
}

std::expected<SessionRecord, StorageError> SessionRepository::get(qint64 id)
{
    auto q = m_db.run(
        u"SELECT s.profile_id, p.name, s.created, s.operator_name, s.centre_x_mm, s.centre_y_mm, s.centre_z_mm, "
        "s.bar_length_mm, s.temperature_c, s.plan, s.plan_points, s.plan_radius_mm, s.plan_tilt_limit_deg, "
        "s.source_kind, s.source_file, s.source_sha256, s.source_seed, s.source_truth, s.measurement_count, s.clock_offset_s, "
        "s.plan_bars_mm FROM sessions s JOIN profiles p ON p.id = s.profile_id WHERE s.id = ?"_s,
        {id});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::unexpected(notFound(id));
    SessionRecord s;
    s.id = id;
    s.profileId = q->value(0).toLongLong();
    s.profileName = q->value(1).toString();
    s.created = sql::timestamp(q->value(2));
    s.operatorName = q->value(3).toString();
    s.centre = Eigen::Vector3d(q->value(4).toDouble(), q->value(5).toDouble(), q->value(6).toDouble());
    s.barLengthMm = q->value(7).toDouble();
    s.temperatureC = sql::optionalNumber(q->value(8));
    s.planning.plan = q->value(9).toString();
    s.planning.points = q->value(10).toInt();
    s.planning.radiusMm = q->value(11).toDouble();
    s.planning.tiltLimitDeg = q->value(12).toDouble();
    s.source.kind = sourceKind(q->value(13).toString());
    s.source.fileName = q->value(14).toString();
    s.source.sha256 = q->value(15).toString();
    s.source.seed = q->value(16).toString().toULongLong();
    if (!q->value(17).isNull()) {
        auto truth = sql::parameters(q->value(17).toString());
        if (!truth)
            return std::unexpected(StorageError{StorageError::Code::Sql,
                                                u"session %1 is damaged: its simulated truth: %2; restore a backup"_s.arg(id).arg(truth.error()),
                                                std::nullopt});
        s.source.truth = *truth;
    }
    const int expected = q->value(18).toInt();
    s.clockOffsetSeconds = sql::optionalNumber(q->value(19));
    const auto bars = sql::numberList(q->value(20).toString());
    if (!bars)
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"session %1 is damaged: the bars of its plan: %2; restore a backup"_s.arg(id).arg(bars.error()),
                                            std::nullopt});
    s.planning.barsMm = *bars;
    q->finish();

    auto rows = m_db.run(u"SELECT theta1_deg, theta2_deg, t3_mm, theta4_deg, theta5_deg, d1_mm, d2_mm, d3_mm, length_mm, "
                         "excluded, excluded_reason, length_std_um, samples, bar_nominal_mm FROM measurements WHERE session_id = ? ORDER BY idx"_s,
                         {id});
    if (!rows)
        return std::unexpected(rows.error());
    s.rows.reserve(expected);
    while (rows->next()) {
        MeasurementRow r;
        r.measurement.encodersDeg << rows->value(0).toDouble(), rows->value(1).toDouble(), rows->value(2).toDouble(),
            rows->value(3).toDouble(), rows->value(4).toDouble();
        r.measurement.actuators = Eigen::Vector3d(rows->value(5).toDouble(), rows->value(6).toDouble(), rows->value(7).toDouble());
        r.measurement.length = rows->value(8).toDouble();
        r.excluded = rows->value(9).toInt() != 0;
        r.excludedReason = rows->value(10).toString();
        r.measurement.lengthStdUm = sql::optionalNumber(rows->value(11));
        if (!rows->value(12).isNull())
            r.measurement.samples = rows->value(12).toLongLong();
        r.measurement.barNominalMm = sql::optionalNumber(rows->value(13));
        s.rows.append(std::move(r));
    }
    rows->finish();
    if (s.rows.size() != expected)
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"session %1 should hold %2 measurements but %3 are stored; the database is damaged"_s.arg(id).arg(expected).arg(s.rows.size()),
                                            std::nullopt});

    auto notes = m_db.run(u"SELECT note_key, note_value FROM session_notes WHERE session_id = ? ORDER BY ord"_s, {id});
    if (!notes)
        return std::unexpected(notes.error());
    while (notes->next())
        s.notes.append({notes->value(0).toString(), notes->value(1).toString()});
    return s;
}

std::expected<void, StorageError> SessionRepository::setExcluded(qint64 sessionId, int index, bool excluded, const QString& reason)
{
    return m_db.write([&]() -> std::expected<void, StorageError> {
        auto q = m_db.run(u"UPDATE measurements SET excluded = ?, excluded_reason = ? WHERE session_id = ? AND idx = ?"_s,
                          {excluded ? 1 : 0, sql::text(excluded ? reason : QString()), sessionId, index});
        if (!q)
            return std::unexpected(q.error());
        if (q->numRowsAffected() != 1)
            return std::unexpected(StorageError{StorageError::Code::NotFound,
                                                u"session %1 has no measurement %2"_s.arg(sessionId).arg(index + 1), std::nullopt});
        return {};
    });
}

std::expected<void, StorageError> SessionRepository::remove(qint64 id)
{
    return m_db.write([&]() -> std::expected<void, StorageError> {
        auto q = m_db.run(u"DELETE FROM sessions WHERE id = ?"_s, {id});
        if (!q)
            return std::unexpected(q.error());
        if (q->numRowsAffected() != 1)
            return std::unexpected(notFound(id));
        return {};
    });
}

} // namespace hc::storage

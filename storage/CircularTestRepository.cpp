#include "storage/CircularTestRepository.h"

#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/SqlValues.h"
#include "storage/TraceFile.h"

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

const QString kColumns =
    u"id, profile_id, calibration_id, label, created, mode, temperature_c, instrument, centre_x_mm, centre_y_mm, "
    "centre_z_mm, radius_mm, plane, feed_mm_per_min, notes, source_file, source_sha256, sample_count, g_um, "
    "g_bidirectional_um, minimum_zone_g_um, f_max_um, f_min_um, centre_offset_x_um, centre_offset_y_um, hysteresis_um"_s;

model::TestPlane planeFrom(const QString& s)
{
    return s == u"YZ" ? model::TestPlane::YZ : s == u"ZX" ? model::TestPlane::ZX : model::TestPlane::XY;
}

CircularTestRecord recordFrom(const QSqlQuery& q)
{
    CircularTestRecord r;
    r.id = q.value(0).toLongLong();
    r.profileId = q.value(1).toLongLong();
    r.calibrationId = sql::optionalId(q.value(2));
    r.label = q.value(3).toString();
    r.created = sql::timestamp(q.value(4));
    r.mode = q.value(5).toString();
    r.temperatureC = sql::optionalNumber(q.value(6));
    r.instrument = q.value(7).toString();
    r.trace.centre = Eigen::Vector3d(q.value(8).toDouble(), q.value(9).toDouble(), q.value(10).toDouble());
    r.trace.radius = q.value(11).toDouble();
    r.trace.plane = planeFrom(q.value(12).toString());
    r.trace.feed = sql::optionalNumber(q.value(13));
    r.trace.notes = sql::notes(q.value(14).toString());
    r.sourceFileName = q.value(15).toString();
    r.sha256 = q.value(16).toString();
    r.sampleCount = q.value(17).toInt();
    r.figures.G_um = q.value(18).toDouble();
    r.figures.G_bidirectional_um = q.value(19).toDouble();
    r.figures.minimumZoneG_um = q.value(20).toDouble();
    r.figures.F_max_um = q.value(21).toDouble();
    r.figures.F_min_um = q.value(22).toDouble();
    r.figures.centreOffsetXUm = q.value(23).toDouble();
    r.figures.centreOffsetYUm = q.value(24).toDouble();
    r.figures.hysteresis_um = q.value(25).toDouble();
    return r;
}

std::expected<void, StorageError> validate(const CircularTestRecord& t)
{
    using Code = StorageError::Code;
    if (t.trace.samples.empty())
        return std::unexpected(StorageError{Code::InvalidInput, u"a circular test needs at least one sample"_s, std::nullopt});
    if (t.trace.samples.size() > kMaxTraceSamples)
        return std::unexpected(StorageError{Code::InvalidInput,
                                            u"a circular test holds at most %1 samples, this one has %2"_s.arg(kMaxTraceSamples).arg(t.trace.samples.size()),
                                            std::nullopt});
    for (const auto& s : t.trace.samples)
        if (!std::isfinite(s.angleDeg) || !std::isfinite(s.deviationUm))
            return std::unexpected(StorageError{Code::InvalidInput, u"a circular-test sample holds a non-finite number"_s, std::nullopt});
    if (!(t.trace.radius > 0) || !t.trace.centre.allFinite())
        return std::unexpected(StorageError{Code::InvalidInput, u"a circular test needs a positive radius and a finite centre"_s, std::nullopt});
    auto refused = [](const QString& field) {
        return std::unexpected(StorageError{Code::InvalidInput, u"the circular test was not stored: %1 is not a finite number"_s.arg(field), std::nullopt});
    };
    if (!std::isfinite(t.trace.radius))
        return refused(u"the radius"_s);
    if (t.trace.feed && !std::isfinite(*t.trace.feed))
        return refused(u"the feed"_s);
    if (t.temperatureC && !std::isfinite(*t.temperatureC))
        return refused(u"the temperature"_s);
    const CircularFigures& f = t.figures;
    const std::pair<const char16_t*, double> figures[] = {
        {u"G_um", f.G_um}, {u"G_bidirectional_um", f.G_bidirectional_um}, {u"minimum_zone_G_um", f.minimumZoneG_um},
        {u"F_max_um", f.F_max_um}, {u"F_min_um", f.F_min_um}, {u"centre_offset_x_um", f.centreOffsetXUm},
        {u"centre_offset_y_um", f.centreOffsetYUm}, {u"hysteresis_um", f.hysteresis_um}};
    for (const auto& [name, value] : figures)
        if (!std::isfinite(value))
            return refused(u"the figure "_s + QString::fromUtf16(name));
    return {};
}

/// A test of profile `profileId` may verify calibration `calibrationId`: it exists and belongs
/// to a session of the same machine.
std::expected<void, StorageError> checkCalibration(Database& db, qint64 calibrationId, qint64 profileId)
{
    // A test verifies a calibration of its own machine only.
    auto cal = db.run(u"SELECT s.profile_id FROM calibrations c JOIN sessions s ON s.id = c.session_id WHERE c.id = ?"_s, {calibrationId});
    if (!cal)
        return std::unexpected(cal.error());
    if (!cal->next())
        return std::unexpected(StorageError{StorageError::Code::NotFound,
                                            u"there is no calibration with id %1 for the test to verify"_s.arg(calibrationId), std::nullopt});
    const qint64 calibrationProfile = cal->value(0).toLongLong();
    cal->finish();
    if (calibrationProfile != profileId)
        return std::unexpected(StorageError{StorageError::Code::InvalidInput,
                                            u"calibration %1 belongs to another machine profile (id %2), not to the test's profile (id %3)"_s.arg(
                                                calibrationId)
                                                .arg(calibrationProfile)
                                                .arg(profileId),
                                            std::nullopt});
    return {};
}

} // namespace

std::expected<qint64, StorageError> CircularTestRepository::add(const CircularTestRecord& t)
{
    if (auto valid = validate(t); !valid)
        return std::unexpected(valid.error());
    const QByteArray blob = sql::samples(t.trace.samples);
    return m_db.write([&]() -> std::expected<qint64, StorageError> {
        auto profile = m_db.run(u"SELECT id FROM profiles WHERE id = ?"_s, {t.profileId});
        if (!profile)
            return std::unexpected(profile.error());
        if (!profile->next())
            return std::unexpected(StorageError{StorageError::Code::NotFound,
                                                u"there is no machine profile with id %1"_s.arg(t.profileId), std::nullopt});
        profile->finish();
        if (t.calibrationId)
            if (auto checked = checkCalibration(m_db, *t.calibrationId, t.profileId); !checked)
                return std::unexpected(checked.error());
        auto id = insertTest(t, blob);
        if (!id)
            return id;
        if (t.calibrationId)
            if (auto verified = CalibrationRepository(m_db).apply(*t.calibrationId, CalibrationEvent::AfterTestLinked); !verified)
                return std::unexpected(verified.error());
        return id;
    });
}

std::expected<qint64, StorageError> CircularTestRepository::insertTest(const CircularTestRecord& t, const QByteArray& blob)
{
    const CircularFigures& f = t.figures;
    return m_db.insert(
            u"INSERT INTO circular_tests (profile_id, calibration_id, label, created, mode, temperature_c, instrument, "
            "centre_x_mm, centre_y_mm, centre_z_mm, radius_mm, plane, feed_mm_per_min, notes, source_file, source_sha256, "
            "sample_count, samples, g_um, g_bidirectional_um, minimum_zone_g_um, f_max_um, f_min_um, centre_offset_x_um, "
            "centre_offset_y_um, hysteresis_um, role) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
            {t.profileId, sql::optionalId(t.calibrationId), sql::text(t.label),
             t.created.isValid() ? sql::timestamp(t.created) : sql::now(), sql::text(t.mode), sql::optionalNumber(t.temperatureC),
             sql::text(t.instrument), t.trace.centre.x(), t.trace.centre.y(), t.trace.centre.z(), t.trace.radius,
             QString::fromLatin1(model::planeName(t.trace.plane)), sql::optionalNumber(t.trace.feed),
             sql::text(sql::notes(t.trace.notes)), sql::text(t.sourceFileName), sql::text(t.sha256),
             static_cast<int>(t.trace.samples.size()), blob, f.G_um, f.G_bidirectional_um, f.minimumZoneG_um, f.F_max_um,
             f.F_min_um, f.centreOffsetXUm, f.centreOffsetYUm, f.hysteresis_um, t.calibrationId ? u"after"_s : u"before"_s});
}

std::expected<QList<CircularTestRecord>, StorageError> CircularTestRepository::list(std::optional<qint64> profileId)
{
    const QString select = u"SELECT "_s + kColumns + u" FROM circular_tests "_s;
    auto q = profileId ? m_db.run(select + u"WHERE profile_id = ? ORDER BY id"_s, {*profileId}) : m_db.run(select + u"ORDER BY id"_s);
    if (!q)
        return std::unexpected(q.error());
    QList<CircularTestRecord> out;
    while (q->next())
        out.append(recordFrom(*q));
    return out;
}

std::expected<CircularTestRecord, StorageError> CircularTestRepository::get(qint64 id)
{
    auto q = m_db.run(u"SELECT "_s + kColumns + u", samples FROM circular_tests WHERE id = ?"_s, {id});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::unexpected(StorageError{StorageError::Code::NotFound, u"there is no circular test with id %1"_s.arg(id), std::nullopt});
    CircularTestRecord r = recordFrom(*q);
    auto samples = sql::samples(q->value(26).toByteArray());
    if (!samples || static_cast<int>(samples->size()) != r.sampleCount)
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"the samples of circular test %1 are damaged in the database"_s.arg(id), std::nullopt});
    r.trace.samples = std::move(*samples);
    return r;
}

std::expected<void, StorageError> CircularTestRepository::linkToCalibration(qint64 testId, qint64 calibrationId)
{
    return m_db.write([&]() -> std::expected<void, StorageError> {
        auto test = m_db.run(u"SELECT profile_id, calibration_id FROM circular_tests WHERE id = ?"_s, {testId});
        if (!test)
            return std::unexpected(test.error());
        if (!test->next())
            return std::unexpected(StorageError{StorageError::Code::NotFound, u"there is no circular test with id %1"_s.arg(testId), std::nullopt});
        const qint64 profileId = test->value(0).toLongLong();
        const auto linked = sql::optionalId(test->value(1));
        test->finish();
        if (linked && *linked != calibrationId)
            return std::unexpected(StorageError{StorageError::Code::Conflict,
                                                u"circular test %1 already verifies calibration %2"_s.arg(testId).arg(*linked), std::nullopt});
        if (auto checked = checkCalibration(m_db, calibrationId, profileId); !checked)
            return checked;
        if (auto updated = m_db.run(u"UPDATE circular_tests SET calibration_id = ?, role = 'after' WHERE id = ?"_s, {calibrationId, testId});
            !updated)
            return std::unexpected(updated.error());
        if (auto verified = CalibrationRepository(m_db).apply(calibrationId, CalibrationEvent::AfterTestLinked); !verified)
            return std::unexpected(verified.error());
        return {};
    });
}

std::expected<QList<qint64>, StorageError> CircularTestRepository::findBySha256(const QString& sha256)
{
    return m_db.ids(u"SELECT id FROM circular_tests WHERE source_sha256 = ? AND source_sha256 <> '' ORDER BY id"_s, {sql::text(sha256)});
}

std::expected<std::optional<CircularTestRecord>, StorageError> CircularTestRepository::first(const QString& where,
                                                                                          std::initializer_list<QVariant> values)
{
    auto q = m_db.run(u"SELECT id FROM circular_tests WHERE "_s + where + u" ORDER BY id DESC LIMIT 1"_s, values);
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::optional<CircularTestRecord>();
    const qint64 id = q->value(0).toLongLong();
    q->finish();
    auto record = get(id);
    if (!record)
        return std::unexpected(record.error());
    return std::optional<CircularTestRecord>(std::move(*record));
}

std::expected<CircularTestPair, StorageError> CircularTestRepository::pairForCalibration(qint64 calibrationId)
{
    auto cal = m_db.run(u"SELECT c.created, s.profile_id FROM calibrations c JOIN sessions s ON s.id = c.session_id WHERE c.id = ?"_s,
                        {calibrationId});
    if (!cal)
        return std::unexpected(cal.error());
    if (!cal->next())
        return std::unexpected(StorageError{StorageError::Code::NotFound, u"there is no calibration with id %1"_s.arg(calibrationId), std::nullopt});
    const QString created = cal->value(0).toString();
    const qint64 profileId = cal->value(1).toLongLong();
    cal->finish();
    CircularTestPair pair;
    auto after = first(u"calibration_id = ?"_s, {calibrationId});
    if (!after)
        return std::unexpected(after.error());
    pair.after = std::move(*after);
    auto before = first(u"profile_id = ? AND role = 'before' AND created <= ?"_s, {profileId, created});
    if (!before)
        return std::unexpected(before.error());
    pair.before = std::move(*before);
    return pair;
}

} // namespace hc::storage

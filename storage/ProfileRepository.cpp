#include "storage/ProfileRepository.h"

#include "storage/Database.h"
#include "storage/DisplayText.h"
#include "storage/ProfileFile.h"
#include "storage/SqlValues.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QSqlRecord>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

const QString kColumns = u"id, name, ra_mm, rb_mm, l0_mm, l1_mm, l2_mm, d0_mm, stroke_mm, wrist_limit_deg, "
                         "ballbar_model, ballbar_accuracy_um, ballbar_lengths_mm, notes, created, updated, "
                         "program_axis_letters, program_capture_code, program_dwell_s, program_feed_mm_per_min, tolerances, screw_pitch_mm"_s;

QString tolerancesText(const model::Tolerances& t)
{
    return QString::fromUtf8(QJsonDocument(tolerancesJson(t)).toJson(QJsonDocument::Compact));
}

std::expected<MachineProfile, StorageError> profileFrom(const QSqlQuery& q)
{
    MachineProfile p;
    p.id = q.value(0).toLongLong();
    p.name = q.value(1).toString();
    p.geometry.ra = q.value(2).toDouble();
    p.geometry.rb = q.value(3).toDouble();
    p.geometry.L0 = q.value(4).toDouble();
    p.geometry.L1 = q.value(5).toDouble();
    p.geometry.L2 = q.value(6).toDouble();
    p.geometry.d0 = q.value(7).toDouble();
    p.geometry.stroke = q.value(8).toDouble();
    p.geometry.wristLimitDeg = q.value(9).toDouble();
    p.ballbar.model = q.value(10).toString();
    p.ballbar.accuracyUm = q.value(11).toDouble();
    auto lengths = sql::numberList(q.value(12).toString());
    if (!lengths)
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"machine profile %1 is damaged: its ball-bar lengths: %2; edit the profile or restore a backup"_s.arg(p.id).arg(lengths.error()),
                                            std::nullopt});
    p.ballbar.nominalLengthsMm = *lengths;
    p.notes = q.value(13).toString();
    p.created = sql::timestamp(q.value(14));
    p.updated = sql::timestamp(q.value(15));
    p.program.axisLetters = q.value(16).toString();
    p.program.captureCode = q.value(17).toString();
    p.program.dwellSeconds = q.value(18).toDouble();
    p.program.feedMmPerMin = q.value(19).toDouble();
    if (const QString why = p.program.problem(); !why.isEmpty())
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"machine profile %1 is damaged: its program settings: %2; edit the profile or restore a backup"_s.arg(p.id).arg(why),
                                            std::nullopt});
    const auto damaged = [&](const QString& what) {
        return std::unexpected(StorageError{StorageError::Code::Sql,
                                            u"machine profile %1 is damaged: %2; edit the profile or restore a backup"_s.arg(p.id).arg(what),
                                            std::nullopt});
    };
    QJsonParseError parseError;
    const QJsonDocument limits = QJsonDocument::fromJson(q.value(20).toString().toUtf8(), &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return damaged(u"its tolerances are not JSON (%1)"_s.arg(parseError.errorString()));
    const auto tolerances = tolerancesFromJson(limits.isObject() ? QJsonValue(limits.object()) : QJsonValue());
    if (!tolerances)
        return damaged(u"its tolerances: %1"_s.arg(tolerances.error()));
    p.tolerances = *tolerances;
    p.screwPitchMm = q.value(21).toDouble();
    if (!(p.screwPitchMm > 0 && p.screwPitchMm <= kMaxScrewPitchMm))
        return damaged(u"its screw pitch is %1 mm"_s.arg(p.screwPitchMm));
    return p;
}

std::expected<void, StorageError> validate(const MachineProfile& p)
{
    using Code = StorageError::Code;
    if (p.name.trimmed().isEmpty())
        return std::unexpected(StorageError{Code::InvalidInput, u"a machine profile needs a name"_s, std::nullopt});
    const auto& g = p.geometry;
    for (const double v : {g.ra, g.rb, g.L0, g.L1, g.L2, g.d0, g.stroke, g.wristLimitDeg, p.ballbar.accuracyUm})
        if (!(v > 0) || v > 1e9)
            return std::unexpected(StorageError{Code::InvalidInput,
                                                u"profile '%1': lengths, stroke, wrist limit and ball-bar accuracy must be positive finite numbers"_s.arg(p.name),
                                                std::nullopt});
    if (const QString why = p.program.problem(); !why.isEmpty())
        return std::unexpected(StorageError{Code::InvalidInput, u"profile '%1': %2"_s.arg(p.name, why), std::nullopt});
    if (!(p.screwPitchMm > 0 && p.screwPitchMm <= kMaxScrewPitchMm))
        return std::unexpected(StorageError{Code::InvalidInput,
                                            u"profile '%1': the screw pitch must be in (0, %2] mm (got %3)"_s.arg(p.name).arg(kMaxScrewPitchMm).arg(p.screwPitchMm),
                                            std::nullopt});
    if (const std::string why = p.tolerances.validate(); !why.empty())
        return std::unexpected(StorageError{Code::InvalidInput, u"profile '%1': %2"_s.arg(p.name, QString::fromStdString(why)), std::nullopt});
    for (const double l : p.ballbar.nominalLengthsMm)
        if (!(l > 0) || l > 1e9)
            return std::unexpected(StorageError{Code::InvalidInput,
                                                u"profile '%1': the ball-bar nominal lengths must be positive finite numbers"_s.arg(p.name),
                                                std::nullopt});
    return {};
}

StorageError notFound(qint64 id)
{
    return {StorageError::Code::NotFound, u"there is no machine profile with id %1"_s.arg(id), std::nullopt};
}

} // namespace

std::expected<QList<MachineProfile>, StorageError> ProfileRepository::list()
{
    auto q = m_db.run(u"SELECT "_s + kColumns + u" FROM profiles ORDER BY name"_s);
    if (!q)
        return std::unexpected(q.error());
    QList<MachineProfile> profiles;
    while (q->next()) {
        auto p = profileFrom(*q);
        if (!p)
            return std::unexpected(p.error());
        profiles.append(std::move(*p));
    }
    return profiles;
}

std::expected<MachineProfile, StorageError> ProfileRepository::get(qint64 id)
{
    auto q = m_db.run(u"SELECT "_s + kColumns + u" FROM profiles WHERE id = ?"_s, {id});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next())
        return std::unexpected(notFound(id));
    return profileFrom(*q);
}

std::expected<MachineProfile, StorageError> ProfileRepository::findByName(const QString& name)
{
    auto q = m_db.run(u"SELECT "_s + kColumns + u" FROM profiles WHERE name = ?"_s, {sql::text(name)});
    if (!q)
        return std::unexpected(q.error());
    if (!q->next()) {
        // One short line: the name as given (it may be a pasted file) and a few of the profiles.
        QStringList names;
        if (auto all = list())
            for (const MachineProfile& p : *all)
                names << p.name;
        return std::unexpected(StorageError{StorageError::Code::NotFound,
                                            u"there is no machine profile named '%1' (profiles: %2)"_s.arg(
                                                displayText(QStringView(name)), names.isEmpty() ? u"none"_s : displayList(names)),
                                            std::nullopt});
    }
    return profileFrom(*q);
}

std::expected<qint64, StorageError> ProfileRepository::add(const MachineProfile& p)
{
    if (auto valid = validate(p); !valid)
        return std::unexpected(valid.error());
    const QString now = sql::now();
    const QString created = p.created.isValid() ? sql::timestamp(p.created) : now;
    auto id = m_db.write([&] {
        return m_db.insert(
            u"INSERT INTO profiles (name, ra_mm, rb_mm, l0_mm, l1_mm, l2_mm, d0_mm, stroke_mm, wrist_limit_deg, "
            "ballbar_model, ballbar_accuracy_um, ballbar_lengths_mm, notes, created, updated, "
            "program_axis_letters, program_capture_code, program_dwell_s, program_feed_mm_per_min, tolerances, screw_pitch_mm) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
            {sql::text(p.name), p.geometry.ra, p.geometry.rb, p.geometry.L0, p.geometry.L1, p.geometry.L2, p.geometry.d0,
             p.geometry.stroke, p.geometry.wristLimitDeg, sql::text(p.ballbar.model), p.ballbar.accuracyUm,
             sql::numberList(p.ballbar.nominalLengthsMm), sql::text(p.notes), created, now, sql::text(p.program.axisLetters),
             sql::text(p.program.captureCode), p.program.dwellSeconds, p.program.feedMmPerMin, tolerancesText(p.tolerances),
             p.screwPitchMm});
    });
    if (!id && id.error().code == StorageError::Code::Conflict)
        return std::unexpected(StorageError{StorageError::Code::Conflict,
                                            u"a machine profile named '%1' already exists; choose another name"_s.arg(p.name), std::nullopt});
    return id;
}

std::expected<void, StorageError> ProfileRepository::update(const MachineProfile& p)
{
    if (auto valid = validate(p); !valid)
        return valid;
    auto done = m_db.write([&]() -> std::expected<void, StorageError> {
        auto q = m_db.run(u"UPDATE profiles SET name = ?, ra_mm = ?, rb_mm = ?, l0_mm = ?, l1_mm = ?, l2_mm = ?, d0_mm = ?, "
                          "stroke_mm = ?, wrist_limit_deg = ?, ballbar_model = ?, ballbar_accuracy_um = ?, "
                          "ballbar_lengths_mm = ?, notes = ?, updated = ?, program_axis_letters = ?, program_capture_code = ?, "
                          "program_dwell_s = ?, program_feed_mm_per_min = ?, tolerances = ?, screw_pitch_mm = ? WHERE id = ?"_s,
                          {sql::text(p.name), p.geometry.ra, p.geometry.rb, p.geometry.L0, p.geometry.L1, p.geometry.L2,
                           p.geometry.d0, p.geometry.stroke, p.geometry.wristLimitDeg, sql::text(p.ballbar.model),
                           p.ballbar.accuracyUm, sql::numberList(p.ballbar.nominalLengthsMm), sql::text(p.notes), sql::now(),
                           sql::text(p.program.axisLetters), sql::text(p.program.captureCode), p.program.dwellSeconds,
                           p.program.feedMmPerMin, tolerancesText(p.tolerances), p.screwPitchMm, p.id});
        if (!q)
            return std::unexpected(q.error());
        if (q->numRowsAffected() != 1)
            return std::unexpected(notFound(p.id));
        return {};
    });
    if (!done && done.error().code == StorageError::Code::Conflict)
        return std::unexpected(StorageError{StorageError::Code::Conflict,
                                            u"a machine profile named '%1' already exists; choose another name"_s.arg(p.name), std::nullopt});
    return done;
}

std::expected<qint64, StorageError> ProfileRepository::duplicate(qint64 id, const QString& newName)
{
    auto original = get(id);
    if (!original)
        return std::unexpected(original.error());
    MachineProfile copy = *original;
    copy.id = 0;
    copy.name = newName;
    copy.created = QDateTime();
    return add(copy);
}

std::expected<void, StorageError> ProfileRepository::remove(qint64 id, Removal removal)
{
    return m_db.write([&]() -> std::expected<void, StorageError> {
        auto profile = get(id);
        if (!profile)
            return std::unexpected(profile.error());
        auto sessions = m_db.run(u"SELECT count(*) FROM sessions WHERE profile_id = ?"_s, {id});
        if (!sessions || !sessions->next())
            return std::unexpected(sessions ? m_db.sqlError(sessions->lastError(), u"counting sessions"_s) : sessions.error());
        const qint64 sessionCount = sessions->value(0).toLongLong();
        sessions->finish();
        auto tests = m_db.run(u"SELECT count(*) FROM circular_tests WHERE profile_id = ?"_s, {id});
        if (!tests || !tests->next())
            return std::unexpected(tests ? m_db.sqlError(tests->lastError(), u"counting circular tests"_s) : tests.error());
        const qint64 testCount = tests->value(0).toLongLong();
        tests->finish();
        if ((sessionCount > 0 || testCount > 0) && removal == Removal::RefuseWhileUsed)
            return std::unexpected(StorageError{StorageError::Code::InUse,
                                                u"machine profile '%1' still has %2 session(s) and %3 circular test(s); delete them first or remove with cascade"_s.arg(
                                                    profile->name)
                                                    .arg(sessionCount)
                                                    .arg(testCount),
                                                std::nullopt});
        // Measurements, notes and calibrations follow their sessions (ON DELETE CASCADE).
        for (const QString& statement : {u"DELETE FROM circular_tests WHERE profile_id = ?"_s,
                                         u"DELETE FROM sessions WHERE profile_id = ?"_s, u"DELETE FROM profiles WHERE id = ?"_s})
            if (auto r = m_db.run(statement, {id}); !r)
                return std::unexpected(r.error());
        return {};
    });
}

} // namespace hc::storage

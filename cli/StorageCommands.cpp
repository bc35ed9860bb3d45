// Storage commands (conventions §5): profiles, import, sessions, export, import-trace.

#include "cli/Commands.h"
#include "storage/DateText.h"

#include "core/CommandDatabase.h"
#include "core/TraceImport.h"

#include "solver/CircularAnalysis.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <QFileInfo>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {


std::expected<qint64, CommandError> positiveId(const Arguments& args, const QString& name)
{
    const auto text = args.required(name);
    if (!text)
        return std::unexpected(text.error());
    bool ok = false;
    const qint64 id = text->toLongLong(&ok);
    if (!ok || id <= 0)
        return std::unexpected(CommandError{u"--%1 '%2' is not a record id (a positive integer)"_s.arg(name, *text)});
    return id;
}

/// The one rule for times in files and JSON (storage/DateText.h).
QString timeText(const QDateTime& t) { return storage::isoTime(t); }

QJsonObject profileJson(const storage::MachineProfile& p)
{
    const auto& g = p.geometry;
    QJsonArray lengths;
    for (const double l : p.ballbar.nominalLengthsMm)
        lengths.append(l);
    return QJsonObject{
        {u"id"_s, p.id},
        {u"name"_s, p.name},
        {u"geometry"_s, QJsonObject{{u"ra_mm"_s, g.ra}, {u"rb_mm"_s, g.rb}, {u"L0_mm"_s, g.L0}, {u"L1_mm"_s, g.L1},
                                    {u"L2_mm"_s, g.L2}, {u"d0_mm"_s, g.d0}, {u"stroke_mm"_s, g.stroke},
                                    {u"wrist_limit_deg"_s, g.wristLimitDeg}}},
        {u"ballbar"_s, QJsonObject{{u"model"_s, p.ballbar.model}, {u"accuracy_um"_s, p.ballbar.accuracyUm},
                                   {u"nominal_lengths_mm"_s, lengths}}},
        {u"program"_s, QJsonObject{{u"axis_letters"_s, p.program.axisLetters}, {u"capture_code"_s, p.program.captureCode},
                                   {u"dwell_s"_s, p.program.dwellSeconds}, {u"feed_mm_per_min"_s, p.program.feedMmPerMin}}},
        {u"notes"_s, p.notes},
        {u"created"_s, timeText(p.created)},
        {u"updated"_s, timeText(p.updated)},
    };
}
CommandResult runProfiles(const Arguments& args)
{
    auto db = openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());
    const auto profiles = storage::ProfileRepository(*db).list();
    if (!profiles)
        return std::unexpected(storageFailure(profiles.error()));
    QJsonArray list;
    for (const storage::MachineProfile& p : *profiles)
        list.append(profileJson(p));
    return list;
}

CommandResult runImportSession(const Arguments& args)
{
    if (args.positionals().size() != 1)
        return std::unexpected(CommandError{u"give one session file: import S.csv --profile NAME"_s});
    const auto profileName = args.required(u"profile"_s);
    if (!profileName)
        return std::unexpected(profileName.error());
    // Validate before opening the database: a refused file creates and changes nothing.
    auto record = storage::readSessionForImport(args.positionals().front());
    if (!record)
        return std::unexpected(storageFailure(storage::fileRefused(record.error())));
    auto opened = openProfile(args, *profileName, core::DatabaseCreation::MayCreate, ProfileCheck::BeforeOpening);
    if (!opened)
        return std::unexpected(opened.error());
    const auto imported = storage::storeSession(opened->db, std::move(*record), opened->profile.id, args.value(u"operator"_s));
    if (!imported)
        return std::unexpected(storageFailure(imported.error()));
    return QJsonObject{{u"session_id"_s, imported->sessionId}, {u"measurements"_s, imported->measurements}};
}

CommandResult runSessions(const Arguments& args)
{
    auto db = openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());
    std::optional<qint64> profileId;
    if (args.has(u"profile"_s)) {
        const auto profile = storage::ProfileRepository(*db).findByName(args.value(u"profile"_s));
        if (!profile)
            return std::unexpected(storageFailure(profile.error()));
        profileId = profile->id;
    }
    const auto sessions = storage::SessionRepository(*db).list(profileId);
    if (!sessions)
        return std::unexpected(storageFailure(sessions.error()));
    QJsonArray list;
    for (const storage::SessionSummary& s : *sessions) {
        QJsonObject o{{u"id"_s, s.id},
                      {u"profile"_s, s.profileName},
                      {u"created"_s, timeText(s.created)},
                      {u"operator"_s, s.operatorName},
                      {u"source"_s, s.source},
                      {u"measurements"_s, s.measurements}};
        if (s.latestCalibrationId)
            o.insert(u"latest_calibration"_s, QJsonObject{{u"id"_s, *s.latestCalibrationId},
                                                          {u"created"_s, timeText(s.latestCalibrationAt.value_or(QDateTime()))}});
        else
            o.insert(u"latest_calibration"_s, QJsonValue::Null);
        list.append(o);
    }
    return list;
}

CommandResult runExportSession(const Arguments& args)
{
    const auto id = positiveId(args, u"session"_s);
    if (!id)
        return std::unexpected(id.error());
    const auto out = args.required(u"out"_s);
    if (!out)
        return std::unexpected(out.error());
    if (const auto target = checkOutputTargets(args, {u"out"_s}); !target)
        return std::unexpected(target.error());
    auto db = openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());
    const auto written = storage::exportSessionFile(*db, *id, *out);
    if (!written)
        return std::unexpected(storageFailure(written.error()));
    return QJsonObject{{u"session_id"_s, *id}, {u"measurements"_s, *written}, {u"out"_s, *out}};
}

/// A number option that is absent unless given.
OptionSpec withoutDefault(OptionSpec option)
{
    option.defaultValue.clear();
    return option;
}

/// The options of another instrument's layout (all but --deviation-column, which turns it on).
const QStringList& foreignOptionNames()
{
    static const QStringList names{u"delimiter"_s, u"decimal-comma"_s, u"skip-lines"_s, u"angle-column"_s, u"time-column"_s,
                                   u"start-angle"_s, u"unit"_s, u"direction-column"_s, u"ccw-value"_s, u"cw-value"_s,
                                   u"direction"_s, u"second-file"_s, u"centre"_s, u"radius"_s, u"plane"_s, u"feed-mm-per-min"_s};
    return names;
}

std::expected<storage::ForeignTraceMapping, CommandError> foreignMapping(const Arguments& args)
{
    storage::ForeignTraceMapping m;
    const QString delimiter = args.value(u"delimiter"_s);
    m.delimiter = delimiter == u"semicolon"_s ? ';' : delimiter == u"tab"_s ? '\t' : delimiter == u"blanks"_s ? ' ' : ',';
    m.decimalComma = args.has(u"decimal-comma"_s);
    const auto skip = args.integer(u"skip-lines"_s);
    const auto angle = args.integer(u"angle-column"_s);
    const auto time = args.integer(u"time-column"_s);
    const auto deviation = args.integer(u"deviation-column"_s);
    const auto direction = args.integer(u"direction-column"_s);
    const auto start = args.number(u"start-angle"_s);
    const auto radius = args.number(u"radius"_s);
    const auto centre = args.numbers(u"centre"_s, 3);
    for (const auto* e : {&skip, &angle, &time, &deviation, &direction})
        if (!*e)
            return std::unexpected(e->error());
    for (const auto* e : {&start, &radius})
        if (!*e)
            return std::unexpected(e->error());
    if (!centre)
        return std::unexpected(centre.error());
    m.skipLines = *skip;
    m.angleColumn = *angle;
    m.timeColumn = *time;
    if (m.timeColumn > 0 && !args.has(u"angle-column"_s))
        m.angleColumn = 0; // a time column replaces the default angle column
    m.deviationColumn = *deviation;
    m.directionColumn = *direction;
    if (args.has(u"direction"_s) && !args.has(u"direction-column"_s))
        m.directionColumn = 0; // the whole file is one direction
    m.startAngleDeg = *start;
    m.radius = *radius;
    m.centre = Eigen::Vector3d((*centre)[0], (*centre)[1], (*centre)[2]);
    const QString unit = args.value(u"unit"_s);
    m.unit = unit == u"mm"_s ? storage::DeviationUnit::Millimetre : unit == u"inch"_s ? storage::DeviationUnit::Inch
                                                                                      : storage::DeviationUnit::Micrometre;
    m.ccwValue = args.value(u"ccw-value"_s);
    m.cwValue = args.value(u"cw-value"_s);
    m.fileDirection = args.value(u"direction"_s) == u"cw"_s ? model::Direction::Cw : model::Direction::Ccw;
    const QString plane = args.value(u"plane"_s);
    m.plane = plane == u"YZ"_s ? model::TestPlane::YZ : plane == u"ZX"_s ? model::TestPlane::ZX : model::TestPlane::XY;
    if (args.has(u"feed-mm-per-min"_s)) {
        const auto feed = args.number(u"feed-mm-per-min"_s);
        if (!feed)
            return std::unexpected(feed.error());
        m.feed = *feed;
    }
    if (args.has(u"second-file"_s) && m.directionColumn > 0)
        return std::unexpected(CommandError{u"--second-file holds the other direction: give --direction (the first file's) instead of a direction column"_s});
    if (const auto problem = storage::mappingProblem(m))
        return std::unexpected(CommandError{u"the column mapping: "_s + *problem});
    return m;
}

CommandResult runImportTrace(const Arguments& args)
{
    if (args.positionals().size() != 1)
        return std::unexpected(CommandError{u"give one trace file: import-trace T.csv --profile NAME"_s});
    const auto profileName = args.required(u"profile"_s);
    if (!profileName)
        return std::unexpected(profileName.error());
    std::optional<qint64> calibrationId;
    if (args.has(u"calibration"_s)) {
        const auto id = positiveId(args, u"calibration"_s);
        if (!id)
            return std::unexpected(id.error());
        calibrationId = *id;
    }
    // Validate and analyse before opening the database: a refused trace changes nothing.
    const QString path = args.positionals().front();
    std::expected<storage::CircularTestRecord, QString> record;
    if (args.has(u"deviation-column"_s)) {
        const auto mapping = foreignMapping(args);
        if (!mapping)
            return std::unexpected(mapping.error());
        record = core::prepareForeignTraceImport(path, *mapping, args.has(u"second-file"_s) ? args.value(u"second-file"_s) : QString());
    } else {
        for (const QString& name : foreignOptionNames())
            if (args.has(name))
                return std::unexpected(CommandError{u"--%1 reads another instrument's layout: give --deviation-column too"_s.arg(name)});
        record = core::prepareTraceImport(path);
    }
    if (!record)
        return std::unexpected(CommandError{record.error()});
    record->calibrationId = calibrationId;
    if (args.has(u"label"_s))
        record->label = args.value(u"label"_s);

    auto opened = openProfile(args, *profileName, calibrationId ? core::DatabaseCreation::MustExist : core::DatabaseCreation::MayCreate,
                              ProfileCheck::BeforeOpening);
    if (!opened)
        return std::unexpected(opened.error());
    record->profileId = opened->profile.id;
    const auto id = storage::CircularTestRepository(opened->db).add(*record);
    if (!id)
        return std::unexpected(storageFailure(id.error()));
    const storage::CircularFigures& f = record->figures;
    return QJsonObject{{u"test_id"_s, *id},
                       {u"samples"_s, record->sampleCount},
                       {u"G_um"_s, f.G_um},
                       {u"G_bidirectional_um"_s, f.G_bidirectional_um},
                       {u"minimum_zone_G_um"_s, f.minimumZoneG_um},
                       {u"F_max_um"_s, f.F_max_um},
                       {u"F_min_um"_s, f.F_min_um},
                       {u"centre_offset_um"_s, QJsonArray{f.centreOffsetXUm, f.centreOffsetYUm}},
                       {u"hysteresis_um"_s, f.hysteresis_um}};
}

/// `calibration-state --calibration ID`: show, or move on, where a stored calibration stands.
CommandResult runCalibrationState(const Arguments& args)
{
    if (!args.positionals().isEmpty())
        return std::unexpected(CommandError{u"calibration-state takes no file: calibration-state --calibration ID"_s});
    const auto id = positiveId(args, u"calibration"_s);
    if (!id)
        return std::unexpected(id.error());
    const int actions = int(args.has(u"reject"_s)) + int(args.has(u"exported"_s)) + int(args.has(u"verified-by"_s));
    if (actions > 1)
        return std::unexpected(CommandError{u"give one of --reject, --exported and --verified-by"_s});
    std::optional<qint64> testId;
    if (args.has(u"verified-by"_s)) {
        const auto test = positiveId(args, u"verified-by"_s);
        if (!test)
            return std::unexpected(test.error());
        testId = *test;
    }
    if (args.has(u"reject"_s) && args.value(u"reject"_s).trimmed().isEmpty())
        return std::unexpected(CommandError{u"--reject needs the reason, e.g. --reject \"bar slipped at pose 7\""_s});
    auto db = openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());
    storage::CalibrationRepository calibrations(*db);
    std::expected<void, storage::StorageError> changed;
    if (args.has(u"reject"_s)) {
        if (auto r = calibrations.apply(*id, storage::CalibrationEvent::Rejected, args.value(u"reject"_s)); !r)
            changed = std::unexpected(r.error());
    } else if (args.has(u"exported"_s)) {
        if (auto r = calibrations.apply(*id, storage::CalibrationEvent::CompensationExported); !r)
            changed = std::unexpected(r.error());
    } else if (testId) {
        changed = storage::CircularTestRepository(*db).linkToCalibration(*testId, *id);
    }
    if (!changed)
        return std::unexpected(storageFailure(changed.error()));
    const auto record = calibrations.get(*id);
    if (!record)
        return std::unexpected(storageFailure(record.error()));
    QJsonObject json{{u"calibration_id"_s, record->id},
                     {u"session_id"_s, record->sessionId},
                     {u"state"_s, storage::stateName(record->state)},
                     {u"reason"_s, record->stateReason},
                     {u"state_changed"_s, record->stateChanged.isValid() ? QJsonValue(timeText(record->stateChanged)) : QJsonValue()}};
    const auto pair = storage::CircularTestRepository(*db).pairForCalibration(*id);
    if (!pair)
        return std::unexpected(storageFailure(pair.error()));
    json.insert(u"after_test_id"_s, pair->after ? QJsonValue(pair->after->id) : QJsonValue());
    return json;
}

} // namespace

OptionSpec databaseOption()
{
    return valueOption(u"db"_s, u"DB"_s,
                       u"FILE.sqlite or postgresql://user@host:port/name (default $HYBRIDCAL_DB, else the SQLite file in the "
                       u"application-data folder)"_s);
}

CommandError storageFailure(const storage::StorageError& e)
{
    using Code = storage::StorageError::Code;
    return CommandError{e.message, e.code == Code::Sql || e.code == Code::Busy ? 1 : 2};
}

std::expected<storage::Database, CommandError> openDatabase(const Arguments& args, core::DatabaseCreation creation)
{
    auto db = core::openCommandDatabase(args.has(u"db"_s) ? std::optional(args.value(u"db"_s)) : std::nullopt, creation);
    if (!db)
        return std::unexpected(storageFailure(db.error()));
    return std::move(*db);
}

std::expected<ProfileInDatabase, CommandError> openProfile(const Arguments& args, const QString& profileName,
                                                           core::DatabaseCreation creation, ProfileCheck check)
{
    if (check == ProfileCheck::BeforeOpening) {
        const QString location = args.has(u"db"_s) ? args.value(u"db"_s) : storage::Database::defaultLocation();
        if (auto known = storage::checkImportProfile(location, profileName); !known)
            return std::unexpected(storageFailure(known.error())); // an unknown profile creates no database
    }
    auto db = openDatabase(args, creation);
    if (!db)
        return std::unexpected(db.error());
    auto profile = storage::ProfileRepository(*db).findByName(profileName);
    if (!profile)
        return std::unexpected(storageFailure(profile.error()));
    return ProfileInDatabase{std::move(*db), std::move(*profile)};
}

CommandInfo profilesCommand()
{
    return {{.name = u"profiles"_s,
             .summary = u"list the machine profiles (the paper's prototype exists in every new database)"_s,
             .options = {databaseOption()}},
            &runProfiles};
}

CommandInfo importSessionCommand()
{
    return {{.name = u"import"_s,
             .summary = u"store a session file atomically (creates the database if needed)"_s,
             .positional = u"S.csv"_s,
             .options = {requiredOption(u"profile"_s, u"NAME"_s, u"the machine profile it was measured on"_s),
                         valueOption(u"operator"_s, u"X"_s, u"who measured it"_s), databaseOption()}},
            &runImportSession};
}

CommandInfo sessionsCommand()
{
    return {{.name = u"sessions"_s,
             .summary = u"list the stored sessions with their latest calibration"_s,
             .options = {valueOption(u"profile"_s, u"NAME"_s, u"only this machine profile's sessions"_s), databaseOption()}},
            &runSessions};
}

CommandInfo exportSessionCommand()
{
    return {{.name = u"export"_s,
             .summary = u"write a stored session back to a session file"_s,
             .options = {requiredOption(u"session"_s, u"ID"_s, u"the session's id"_s),
                         requiredOption(u"out"_s, u"S.csv"_s, u"the session file to write"_s), databaseOption()}},
            &runExportSession};
}

CommandInfo calibrationStateCommand()
{
    return {{.name = u"calibration-state"_s,
             .summary = u"show where a stored calibration stands, or reject it, mark it exported or link its verification test"_s,
             .options = {requiredOption(u"calibration"_s, u"ID"_s, u"the stored calibration"_s),
                         valueOption(u"reject"_s, u"REASON"_s, u"reject it, saying why"_s),
                         flagOption(u"exported"_s, u"its compensation was loaded into the controller by other means"_s),
                         valueOption(u"verified-by"_s, u"TEST_ID"_s, u"link this stored circular test as its \"after\" test (verified)"_s),
                         databaseOption()}},
            &runCalibrationState};
}

CommandInfo importTraceCommand()
{
    return {{.name = u"import-trace"_s,
             .summary = u"store a circular-test trace with its ISO 230-4 figures"_s,
             .positional = u"T.csv"_s,
             .options = {requiredOption(u"profile"_s, u"NAME"_s, u"the machine profile it was measured on"_s),
                         valueOption(u"calibration"_s, u"ID"_s, u"the stored calibration it verifies"_s),
                         valueOption(u"label"_s, u"L"_s, u"a label for the test"_s), databaseOption(),
                         // Another instrument's text file: --deviation-column turns the mapping on.
                         withoutDefault(integerOption(u"deviation-column"_s, u"N"_s,
                                                      u"read another instrument's file: the 1-based column of the radial deviation"_s, 0, 1, 1000)),
                         choiceOption(u"delimiter"_s, {u"comma"_s, u"semicolon"_s, u"tab"_s, u"blanks"_s}, u"the column separator"_s),
                         flagOption(u"decimal-comma"_s, u"numbers are written with a decimal comma (1,5)"_s),
                         integerOption(u"skip-lines"_s, u"N"_s, u"header lines before the first row"_s, 0, 0, 100000),
                         integerOption(u"angle-column"_s, u"N"_s, u"the column of the angle in degrees"_s, 1, 1, 1000),
                         integerOption(u"time-column"_s, u"N"_s,
                                       u"instead of an angle: the column of the time in s (angle = feed x time / radius)"_s, 0, 0, 1000),
                         realOption(u"start-angle"_s, u"DEG"_s, u"with --time-column: the angle of each direction's first row"_s, 0, -360, 360),
                         choiceOption(u"unit"_s, {u"um"_s, u"mm"_s, u"inch"_s}, u"the unit of the deviation column"_s),
                         integerOption(u"direction-column"_s, u"N"_s, u"the column of the direction"_s, 3, 1, 1000),
                         valueOption(u"ccw-value"_s, u"TEXT"_s, u"the direction column's text of a ccw row"_s, u"ccw"_s),
                         valueOption(u"cw-value"_s, u"TEXT"_s, u"the direction column's text of a cw row"_s, u"cw"_s),
                         choiceOption(u"direction"_s, {u"ccw"_s, u"cw"_s}, u"the file has no direction column: all of it is this direction"_s),
                         valueOption(u"second-file"_s, u"FILE"_s, u"with --direction: a second file with the other direction"_s),
                         valueOption(u"centre"_s, u"x,y,z"_s, u"the ball-bar centre in mm"_s, u"0,0,1550"_s),
                         realOption(u"radius"_s, u"mm"_s, u"the nominal radius"_s, 150, 1e-3, 10000),
                         choiceOption(u"plane"_s, {u"XY"_s, u"YZ"_s, u"ZX"_s}, u"the test plane"_s),
                         withoutDefault(realOption(u"feed-mm-per-min"_s, u"F"_s, u"the feed in mm/min (required by --time-column)"_s, 0, 1e-6, 1e6))}},
            &runImportTrace};
}

} // namespace hc::cli

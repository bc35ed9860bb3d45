#include "cli/Commands.h"

#include "core/CalibrationStore.h"
#include "core/ReportJson.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <QJsonArray>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

CommandResult runCalibrateStored(const Arguments& args)
{
    bool ok = false;
    const qint64 sessionId = args.value(u"session"_s).toLongLong(&ok);
    if (!ok || sessionId <= 0)
        return std::unexpected(CommandError{u"--session '%1' is not a session id"_s.arg(args.value(u"session"_s))});
    if (!args.positionals().isEmpty())
        return std::unexpected(CommandError{u"give either a session file or --session ID, not both"_s});
    // Options first: a bad option must not touch the database.
    const auto options = identificationOptions(args);
    if (!options)
        return std::unexpected(options.error());
    const auto repeat = args.integer(u"repeat"_s);
    if (!repeat)
        return std::unexpected(repeat.error());
    // A mistyped --db must not create an empty database.
    auto db = openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());

    storage::SessionRepository sessions(*db);
    const auto record = sessions.get(sessionId);
    if (!record)
        return std::unexpected(storageFailure(record.error()));
    storage::ProfileRepository profiles(*db);
    const auto profile = profiles.get(record->profileId);
    if (!profile)
        return std::unexpected(storageFailure(profile.error()));

    // Rows excluded in the database stay there with their reason and take no part in the fit,
    // nor do the rows --exclude names; all row numbers are the session's own.
    model::MeasurementSession session;
    session.centre = record->centre;
    session.nominalLength = record->barLengthMm;
    solver::IdentificationOptions identification = *options;
    for (qsizetype i = 0; i < record->rows.size(); ++i) {
        session.measurements.push_back(record->rows[i].measurement);
        if (record->rows[i].excluded)
            identification.excludedRows.push_back(static_cast<int>(i) + 1);
    }

    auto summary = calibrateRepeated(profile->geometry, session, identification, *repeat);
    if (!summary.ok())
        return std::unexpected(calibrationFailure(summary));
    QJsonObject report = core::calibrationReportJson(summary);
    report.insert(u"session_id"_s, sessionId);

    // Files before the database: a calibration is stored only once everything asked for is written.
    if (const auto written = writeCalibrationOutputs(args, summary, report, QJsonObject{{u"session_id"_s, sessionId}}); !written)
        return std::unexpected(written.error());
    const auto stored = core::storeCalibration(*db, record->profileId, sessionId, summary, report);
    if (!stored)
        return std::unexpected(CommandError{stored.error(), 1});
    report.insert(u"calibration_id"_s, stored->calibrationId);
    return report;
}

} // namespace hc::cli

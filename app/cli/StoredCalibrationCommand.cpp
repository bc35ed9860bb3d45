#include "app/cli/Commands.h"

#include "app/jobs/ReportJson.h"
#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/ParameterFile.h"
#include "storage/SessionFile.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"

#include <QJsonDocument>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

CommandResult runCalibrateStored(const Arguments& args)
{
    bool ok = false;
    const qint64 sessionId = args.value(u"session"_s).toLongLong(&ok);
    if (!ok || sessionId <= 0)
        return std::unexpected(CommandError{u"--session '%1' is not a session id"_s.arg(args.value(u"session"_s))});
    if (!args.positionals().isEmpty())
        return std::unexpected(CommandError{u"give either a session file or --session ID, not both"_s});
    // A mistyped --db must not create an empty database (as the storage commands: only the
    // built-in default location is created on first use).
    storage::Database::Options openOptions;
    openOptions.createIfMissing = !args.has(u"db"_s) && qEnvironmentVariableIsEmpty("HYBRIDCAL_DB");
    auto db = storage::Database::open(args.value(u"db"_s, storage::Database::defaultLocation()), openOptions);
    if (!db)
        return std::unexpected(CommandError{db.error().message});
    const auto options = identificationOptions(args);
    if (!options)
        return std::unexpected(options.error());
    const auto repeat = args.integer(u"repeat"_s, 1, 1, 100000);
    if (!repeat)
        return std::unexpected(repeat.error());

    storage::SessionRepository sessions(*db);
    const auto record = sessions.get(sessionId);
    if (!record)
        return std::unexpected(CommandError{record.error().message});
    storage::ProfileRepository profiles(*db);
    const auto profile = profiles.get(record->profileId);
    if (!profile)
        return std::unexpected(CommandError{profile.error().message});

    // Excluded rows stay in the database with their reason but take no part in the fit.
    model::MeasurementSession session;
    session.centre = record->centre;
    session.nominalLength = record->barLengthMm;
    for (const storage::MeasurementRow& row : record->rows)
        if (!row.excluded)
            session.measurements.push_back(row.measurement);

    const auto summary = calibrateRepeated(profile->geometry, session, *options, *repeat);
    if (!summary.ok)
        return std::unexpected(CommandError{QString::fromStdString(summary.message), summary.cancelled ? 1 : 2});
    QJsonObject report = calibrationReportJson(summary);

    storage::CalibrationRecord result;
    result.sessionId = sessionId;
    result.estimate = summary.estimate;
    result.sigma = summary.sigma;
    result.stage1Rank = summary.stage1.rank;
    result.stage2Rank = summary.stage2.rank;
    result.stage1ResidualRmsUm = summary.stage1.residualRmsUm;
    result.stage2ResidualRmsUm = summary.stage2.residualRmsUm;
    result.reportJson = QJsonDocument(report).toJson(QJsonDocument::Compact);
    storage::CalibrationRepository calibrations(*db);
    const auto id = calibrations.add(result);
    if (!id)
        return std::unexpected(CommandError{id.error().message, 1});
    report.insert(u"calibration_id"_s, *id);
    report.insert(u"session_id"_s, sessionId);

    if (args.has(u"out"_s)) {
        storage::ParameterFileContent model{summary.estimate, summary.sigma,
                                            QJsonObject{{u"kind"_s, u"identified model"_s}, {u"session_id"_s, sessionId},
                                                        {u"calibration_id"_s, *id}, {u"solution"_s, u"minimum-norm"_s}}};
        if (const auto written = storage::writeParameterFile(args.value(u"out"_s), model); !written)
            return std::unexpected(CommandError{written.error().toString()});
    }
    if (args.has(u"report"_s))
        if (const auto written = storage::writeFileAtomically(args.value(u"report"_s), QJsonDocument(report).toJson()); !written)
            return std::unexpected(CommandError{written.error().toString()});
    return report;
}

} // namespace hc::app

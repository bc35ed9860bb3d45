// `hybridcal report --calibration ID --out R.pdf [--db DB]` (conventions §5): the complete PDF
// report of a stored calibration. Compiled into the executable, not into hybridcal_cli, so that
// the command-line library does not depend on QtGui (the report is drawn by ui/report).

#include "app/ReportCommand.h"
#include "cli/Commands.h"

#include "core/CalibrationReportData.h"
#include "storage/AtomicFile.h"
#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "ui/Language.h"
#include "ui/report/CalibrationReport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

namespace {

cli::CommandResult runReport(const cli::Arguments& args)
{
    const QString idText = args.value(u"calibration"_s);
    bool ok = false;
    const qint64 id = idText.toLongLong(&ok);
    if (!ok || id <= 0)
        return std::unexpected(cli::CommandError{u"--calibration '%1' is not a record id (a positive integer)"_s.arg(idText)});
    const QString out = args.value(u"out"_s);
    // Refused before any work: a folder, FIFO or device, or a file in a folder that does not exist.
    if (const auto target = storage::checkOutputTarget(out); !target)
        return std::unexpected(cli::CommandError{u"cannot write the report '%1': %2"_s.arg(QDir::toNativeSeparators(out), target.error().message)});
    if (const QFileInfo info(out); !info.absoluteDir().exists())
        return std::unexpected(cli::CommandError{u"cannot write the report '%1': the folder '%2' does not exist"_s.arg(
            QDir::toNativeSeparators(out), QDir::toNativeSeparators(info.absolutePath()))});
    auto db = cli::openDatabase(args, core::DatabaseCreation::MustExist);
    if (!db)
        return std::unexpected(db.error());
    // The one exit-code rule of the storage commands: 2 for an id the user can correct, 1 when
    // the database itself failed.
    if (const auto known = storage::CalibrationRepository(*db).get(id); !known) {
        if (known.error().code == storage::StorageError::Code::NotFound)
            return std::unexpected(cli::CommandError{u"unknown calibration id %1 (hybridcal sessions lists each session's latest calibration)"_s.arg(id)});
        return std::unexpected(cli::storageFailure(known.error()));
    }
    auto data = core::loadCalibrationReportData(*db, id);
    if (!data)
        return std::unexpected(cli::CommandError{data.error(), 1});
    // The window's language, as the workstation chooses it (Settings, else the system's locale).
    const QString language = args.value(u"language"_s);
    ui::installTranslations(*QCoreApplication::instance(), language == u"system" ? QString() : language);
    // A language asked for by name also writes its numbers and dates (21,4 °C in German).
    if (language == u"en"_s || language == u"de"_s)
        QLocale::setDefault(QLocale(language));
    const auto pages = ui::writeCalibrationReportPdf(out, *data);
    if (!pages)
        return std::unexpected(cli::CommandError{pages.error(), 1});
    return QJsonObject{{u"calibration"_s, id},
                       {u"profile"_s, data->profile.name},
                       {u"out"_s, QDir::toNativeSeparators(QFileInfo(out).absoluteFilePath())},
                       {u"pages"_s, *pages},
                       {u"circular_tests"_s, int(data->after.size()) + (data->before ? 1 : 0)}};
}

} // namespace

cli::CommandInfo reportCommand()
{
    return {{.name = u"report"_s,
             .summary = u"write the complete PDF report of a stored calibration (headless)"_s,
             .options = {cli::requiredOption(u"calibration"_s, u"ID"_s, u"the stored calibration's id"_s),
                         cli::requiredOption(u"out"_s, u"R.pdf"_s, u"the PDF file to write"_s), cli::databaseOption(),
                         cli::choiceOption(u"language"_s, {u"system"_s, u"en"_s, u"de"_s},
                                           u"the report's language (system: Settings, else the locale, e.g. LANG=de_DE.UTF-8)"_s)}},
            &runReport};
}

} // namespace hc::app

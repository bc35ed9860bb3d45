#include "core/ImportJob.h"

#include "core/TraceImport.h"
#include "core/Tr.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"

#include <QFileInfo>

namespace hc::core {

namespace {

/// The database to store into, opened once the file was read and checked; an error when the
/// import was canceled before or while it opened (nothing is stored then).
Result<storage::Database> openForStoring(const ImportJobParams& p, JobContext<JobProgress>& context, const QString& fileName)
{
    const auto canceled = []() { return std::unexpected(Tr::tr("the import was canceled; nothing was stored")); };
    if (context.isCanceled())
        return canceled();
    auto db = storage::Database::open(p.databaseLocation);
    if (!db)
        return std::unexpected(db.error().message);
    if (context.isCanceled())
        return canceled();
    context.report({1, 2, Tr::tr("storing %1").arg(fileName)});
    return std::move(*db);
}

Result<ImportJobResult> runImport(const ImportJobParams& p, JobContext<JobProgress>& context)
{
    ImportJobResult result;
    result.fileName = QFileInfo(p.path).fileName();
    context.report({0, 2, Tr::tr("reading %1").arg(result.fileName)});
    if (p.kind == ImportJobParams::Kind::Trace) {
        // Parse and analyse before connecting: a refused trace never touches the database.
        auto record = p.foreignMapping ? prepareForeignTraceImport(p.path, *p.foreignMapping, p.secondPath) : prepareTraceImport(p.path);
        if (!record)
            return std::unexpected(record.error());
        record->profileId = p.profileId;
        auto db = openForStoring(p, context, result.fileName);
        if (!db)
            return std::unexpected(db.error());
        const auto id = storage::CircularTestRepository(*db).add(*record);
        if (!id)
            return std::unexpected(id.error().toString());
        result.id = *id;
        result.rows = static_cast<int>(record->trace.samples.size());
        record->id = *id;
        result.trace = std::move(*record);
        return result;
    }
    auto record = storage::readSessionForImport(p.path);
    if (!record)
        return std::unexpected(storage::fileRefused(record.error()).toString());
    auto db = openForStoring(p, context, result.fileName);
    if (!db)
        return std::unexpected(db.error());
    const auto imported = storage::storeSession(*db, std::move(*record), p.profileId, p.operatorName);
    if (!imported)
        return std::unexpected(imported.error().toString());
    result.id = imported->sessionId;
    result.rows = imported->measurements;
    return result;
}

} // namespace

ImportJob* makeImportJob(ImportJobParams params, QObject* parent)
{
    auto* job = new ImportJob([params = std::move(params)](JobContext<JobProgress>& context) { return runImport(params, context); },
                              JobBase::CancelPolicy::KeepCommitted, parent);
    job->setObjectName(QStringLiteral("importJob"));
    return job;
}

} // namespace hc::core

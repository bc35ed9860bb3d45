#include "core/ImportJob.h"

#include "core/TraceImport.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"

#include <QFileInfo>
#include <QtConcurrent>

#include <exception>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

namespace {

std::expected<ImportJobResult, QString> runImport(const ImportJobParams& p)
{
    ImportJobResult result;
    result.fileName = QFileInfo(p.path).fileName();
    if (p.kind == ImportJobParams::Kind::Trace) {
        // Parse and analyse before connecting: a refused trace never touches the database.
        auto record = prepareTraceImport(p.path);
        if (!record)
            return std::unexpected(record.error());
        record->profileId = p.profileId;
        auto db = storage::Database::open(p.databaseLocation);
        if (!db)
            return std::unexpected(db.error().message);
        const auto id = storage::CircularTestRepository(*db).add(*record);
        if (!id)
            return std::unexpected(id.error().toString());
        result.id = *id;
        result.rows = static_cast<int>(record->trace.samples.size());
        return result;
    }
    auto db = storage::Database::open(p.databaseLocation);
    if (!db)
        return std::unexpected(db.error().message);
    const auto imported = storage::importSessionFile(*db, p.path, p.profileId);
    if (!imported)
        return std::unexpected(imported.error().toString());
    result.id = imported->sessionId;
    result.rows = imported->measurements;
    return result;
}

} // namespace

ImportJob::ImportJob(ImportJobParams params, QObject* parent) : QObject(parent), m_params(std::move(params)) {}

ImportJob::~ImportJob()
{
    wait();
}

void ImportJob::start()
{
    if (m_running)
        return;
    m_running = true;
    m_future = QtConcurrent::run([this, params = m_params]() {
        std::expected<ImportJobResult, QString> result = std::unexpected(QString());
        try {
            result = runImport(params);
        } catch (const std::exception& e) {
            result = std::unexpected(tr("the import stopped unexpectedly: %1").arg(QString::fromLocal8Bit(e.what())));
        }
        QMetaObject::invokeMethod(this, [this, result]() {
            m_running = false;
            if (result)
                emit finished(*result);
            else
                emit failed(result.error());
        }, Qt::QueuedConnection);
    });
}

void ImportJob::wait()
{
    m_future.waitForFinished();
}

} // namespace hc::core

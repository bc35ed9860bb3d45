#pragma once

#include "core/Job.h"
#include "storage/Records.h"

#include "storage/ForeignTrace.h"

#include <QString>

#include <optional>

namespace hc::core {

/// A file to import into the database at `databaseLocation` (an SQLite file or a
/// postgresql:// URL): a measurement session or a circular-test trace.
struct ImportJobParams {
    enum class Kind { Session, Trace };
    Kind kind = Kind::Session;
    QString databaseLocation;
    QString path;
    qint64 profileId = 0;
    /// A trace from another instrument's file, read with this column mapping.
    std::optional<storage::ForeignTraceMapping> foreignMapping = {};
    /// With a mapping whose direction is given by the file: a second file of the same layout
    /// holding the other direction (empty: one file).
    QString secondPath = {};
    /// A session: who measured it, replacing the file's `# operator:` (empty: the file's own).
    QString operatorName = {};
};

struct ImportJobResult {
    qint64 id = 0;       ///< the new session or circular test
    int rows = 0;        ///< measurements or samples
    QString fileName;
    /// A trace import: the test as stored (with its id and figures), for a viewer to show
    /// without reading the file again.
    std::optional<storage::CircularTestRecord> trace;
};

/// An import on a worker thread with its own database connection (each thread its own named
/// connection), so that a 200 000-sample trace never stalls the window. The file is read,
/// validated (and a trace analysed) before the database is opened, and stored in one
/// transaction: a refused file changes nothing. Cancel stops it before that transaction; once
/// the transaction has committed the import is reported as done (CancelPolicy::KeepCommitted).
using ImportJob = Job<ImportJobResult, JobProgress>;
ImportJob* makeImportJob(ImportJobParams params, QObject* parent = nullptr);

} // namespace hc::core

#pragma once

// Validated import and export of session and trace files (conventions §4). Importers check
// everything before anything is written: a refused file changes nothing.

#include "model/Measurement.h"
#include "storage/FileError.h"
#include "storage/ForeignTrace.h"
#include "storage/Records.h"
#include "storage/SessionFile.h"
#include "storage/StorageError.h"
#include "storage/TraceFile.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

#include <expected>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hc::storage {

class Database;

static_assert(kSessionFileLimits.maxBytes == kTraceFileLimits.maxBytes, "ImportLimits has one byte limit for both kinds");
/// By default the file kinds' own limits (kSessionFileLimits, kTraceFileLimits), which every
/// other reader applies too; smaller ones may be given (never larger: the parsers clamp).
struct ImportLimits {
    qint64 maxBytes = kSessionFileLimits.maxBytes;                 ///< larger files are refused unread
    std::size_t maxMeasurements = kSessionFileLimits.maxRows;      ///< rows of a session file
    std::size_t maxTraceSamples = kTraceFileLimits.maxRows;        ///< rows of a trace file
};

/// SHA-256 of `bytes`, lower-case hex.
QString sha256Hex(const QByteArray& bytes);

/// A session record (profile not set) from the bytes of a session CSV: rows, centre, bar length,
/// notes, and the source (file name, checksum). `# operator:` metadata fills the operator.
std::expected<SessionRecord, FileError> sessionFromBytes(const QByteArray& bytes, const QString& fileName,
                                                         const ImportLimits& limits = {});
std::expected<SessionRecord, FileError> readSessionForImport(const QString& path, const ImportLimits& limits = {});

/// The date a trace file records, `# date:` in ISO 8601 (2026-12-16, 2026-12-16T14:30:00Z,
/// 2026-12-16 14:30+01:00; without a zone it is the local time), in UTC; none when the file has
/// no date; an error naming the file when the value is not such a date.
std::expected<std::optional<QDateTime>, FileError> recordedDate(const std::vector<std::pair<std::string, std::string>>& notes,
                                                               const QString& fileName);

/// A circular-test record (profile not set, figures zero) from the bytes of a trace CSV. Two
/// samples of one direction at the same angle are refused as duplicate rows. Its date
/// (`created`) is the file's recorded date, else the time of the read -- the one rule of every
/// import (storage/DateText.h).
std::expected<CircularTestRecord, FileError> traceFromBytes(const QByteArray& bytes, const QString& fileName,
                                                            const ImportLimits& limits = {});
std::expected<CircularTestRecord, FileError> readTraceForImport(const QString& path, const ImportLimits& limits = {});
/// A circular-test record from another instrument's file read with `mapping`; with
/// `secondPath`, a second file holding the other direction (the mapping's fileDirection is then
/// the first file's, the second file is the opposite one). The checksum covers both files.
std::expected<CircularTestRecord, FileError> readForeignTraceForImport(const QString& path, const ForeignTraceMapping& mapping,
                                                                       const QString& secondPath = {});

/// The stored session as the file model; formatSession() of it is the export. The notes come back
/// in order, the stored operator as the `# operator:` note (so that export → import keeps it).
model::MeasurementSession toMeasurementSession(const SessionRecord& session);

struct SessionImport {
    qint64 sessionId = 0;
    int measurements = 0;
};
/// Read, validate and store a session file for `profileId` in one transaction.
std::expected<SessionImport, StorageError> importSessionFile(Database& db, const QString& path, qint64 profileId,
                                                             const QString& operatorName = {}, const ImportLimits& limits = {});
/// Store an already validated session record (readSessionForImport) for `profileId` in one
/// transaction; `operatorName`, when given, replaces the file's `# operator:`.
std::expected<SessionImport, StorageError> storeSession(Database& db, SessionRecord record, qint64 profileId,
                                                        const QString& operatorName = {});
/// Write session `sessionId` as a session CSV (atomically).
std::expected<int, StorageError> exportSessionFile(Database& db, qint64 sessionId, const QString& path);

/// Whether an import for profile `profileName` may open (and so perhaps create) the database at
/// `location`: refused with Code::NotFound, creating nothing (no file, no folder, no tables),
/// when the database does not exist yet and the profile is not one a new database holds (the
/// paper prototype). An existing database is not opened here: its profiles are checked when
/// the import opens it.
std::expected<void, StorageError> checkImportProfile(const QString& location, const QString& profileName);

/// A refused file as a storage error (code InvalidInput, with the location).
StorageError fileRefused(const FileError& error);

} // namespace hc::storage
